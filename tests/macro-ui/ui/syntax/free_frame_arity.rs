//! A free frame has six coordinates `[x, y, z, roll, pitch, yaw]`.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        frame f in ground { free: [x, y, z, roll, pitch], speeds: [u, v, w, p, q, r] }
        body b in f { mass: m, inertia: [1, 1, 1] }
    }
}

fn main() {}
