//! Dividing by the literal 0 is refused at the 0.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z / 0.0 }
    }
}

fn main() {}
