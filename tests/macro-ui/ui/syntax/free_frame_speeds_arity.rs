//! A free frame has six body-fixed speeds `[u, v, w, p, q, r]`.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        frame f in ground { free: [x, y, z, roll, pitch, yaw], speeds: [u, v, r] }
        body b in f { mass: m, inertia: [1, 1, 1] }
    }
}

fn main() {}
