//! A speed that moves no mass has no equation of motion.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        speed v: m/s;
        coord x: m, rate: v;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z + x }
    }
}

fn main() {}
