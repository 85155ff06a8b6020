//! A state's rate is in its unit per second.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
        state lag: m, rate: z - lag;
        output y = lag;
    }
}

fn main() {}
