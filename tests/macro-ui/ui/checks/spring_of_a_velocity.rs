//! A spring whose stretch is a velocity is a damper written as a spring: the error at
//! the stretch suggests a `damper`.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        param c: N*s/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
        spring d { force: c * stretch, stretch: der(z) }
    }
}

fn main() {}
