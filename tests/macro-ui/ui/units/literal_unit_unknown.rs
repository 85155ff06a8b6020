//! The unit of a number must be a unit the language knows: the error is at the number.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z - 0.1 [furlong] }
    }
}

fn main() {}
