//! A literal `powi` exponent beyond ±64 is refused at the exponent.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
        output z_power = (z / 1.0).powi(100);
    }
}

fn main() {}
