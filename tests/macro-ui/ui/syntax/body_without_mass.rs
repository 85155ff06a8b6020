//! A body must be given a mass.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { at: [0, 0, z] }
        spring s { k: k, stretch: z }
    }
}

fn main() {}
