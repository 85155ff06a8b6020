//! A damper across an input needs the input's rate, which the model does not have.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        param c: N*s/m = 1.0;
        input zr: m;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z - zr }
        damper d { c: c, stretch: z - zr }
    }
}

fn main() {}
