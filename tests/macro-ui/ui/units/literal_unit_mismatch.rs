//! A number with a unit (`0.1 [s]`) is checked like any quantity: a time subtracted
//! from a length is an error.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z - 0.1 [s] }
    }
}

fn main() {}
