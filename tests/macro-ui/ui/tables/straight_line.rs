//! A table of one segment continued both ways is a polynomial, not a table: an error
//! that says what to write instead.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        table curve(s: m) -> N = linear {
            s: [0.0, 1.0] (linear, linear),
            values: [0.0, 10.0],
        }
        spring s { stretch: z, force: curve(stretch) }
    }
}

fn main() {}
