//! Two coordinates that move the same body the same way make the mass matrix singular.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z1: m;
        coord z2: m;
        body b in ground { mass: m, at: [0, 0, z1 + z2] }
        spring s1 { k: k, stretch: z1 }
        spring s2 { k: k, stretch: z2 }
    }
}

fn main() {}
