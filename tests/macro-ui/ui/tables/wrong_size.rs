//! A table needs one value per breakpoint (per grid point for 2-D): the error is at the
//! values.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        table curve(s: m) -> N = pchip {
            s: [0.0, 0.1, 0.2] (linear, linear),
            values: [0.0, 1.0],
        }
        table map(s: m, v: m/s) -> N = bilinear {
            s: [0.0, 0.1] (hold, hold),
            v: [0.0, 1.0] (hold, hold),
            values: [[0.0, 1.0], [2.0]],
        }
        spring s { stretch: z, force: curve(stretch) + map(stretch, der(z)) }
    }
}

fn main() {}
