//! An index set without members declares nothing: an error at the set.

vehicle::model! {
    pub M {
        index corner in [];
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
    }
}

fn main() {}
