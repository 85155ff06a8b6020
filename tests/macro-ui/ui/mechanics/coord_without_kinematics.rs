//! A coordinate whose rate is a constant has no kinematic equation tying it to a speed.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        coord drift: m, rate: 0.0;
        body b in ground { mass: m, at: [0, 0, z + drift] }
        spring s { k: k, stretch: z }
    }
}

fn main() {}
