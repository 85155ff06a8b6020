//! Two elements of one name are an error at the second (both would act), and so is an
//! element named like a parameter.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
        spring s { k: k, stretch: z }
        damper k { c: 1.0, stretch: z }
    }
}

fn main() {}
