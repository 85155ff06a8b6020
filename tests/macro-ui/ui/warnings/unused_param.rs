//! A parameter nothing uses is a warning at its declaration; denied here so that the
//! case fails to compile and its message is checked.

#![deny(warnings)]

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        param c: N*s/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
    }
}

fn main() {}
