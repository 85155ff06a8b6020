//! A table is called with one argument per axis.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        table curve(s: m) -> N = linear {
            s: [0.0, 1.0] (hold, hold),
            values: [0.0, 10.0],
        }
        spring s { stretch: z, force: curve(stretch, z) }
    }
}

fn main() {}
