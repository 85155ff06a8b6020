//! A table's argument must be in the unit of its axis: the error is at the argument.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        table curve(v: m/s) -> N = linear {
            v: [0.0, 1.0] (hold, linear),
            values: [0.0, 10.0],
        }
        spring s { stretch: z, force: curve(stretch) }
    }
}

fn main() {}
