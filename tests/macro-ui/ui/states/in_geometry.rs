//! A first-order state has no speed, so it cannot place a point (or a frame or body):
//! the error is at the point.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        state lag: m, rate: z - lag;
        point p in ground at [0, 0, lag];
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z - pos_z(p) }
    }
}

fn main() {}
