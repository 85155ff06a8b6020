//! Only angles can be assumed small.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        assume small(z);
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
    }
}

fn main() {}
