//! A table's breakpoints must be strictly ascending: the error is at the first one out
//! of order.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        table curve(s: m) -> N = linear {
            s: [0.0, 0.2, 0.1] (hold, hold),
            values: [0.0, 1.0, 2.0],
        }
        spring s { stretch: z, force: curve(stretch) }
    }
}

fn main() {}
