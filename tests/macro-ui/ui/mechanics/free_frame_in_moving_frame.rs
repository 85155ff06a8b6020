//! A free frame's speeds are absolute: it moves in `ground`.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        coord h: m;
        frame base in ground { at: [0, 0, h] }
        frame f in base { free: [x, y, z, roll, pitch, yaw], speeds: [u, v, w, p, q, r] }
        body carrier in base { mass: m }
        body b in f { mass: m, inertia: [1, 1, 1] }
    }
}

fn main() {}
