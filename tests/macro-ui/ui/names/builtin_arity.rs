//! A builtin called with the wrong number of arguments is an error at the call.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
        output y = atan2(z);
    }
}

fn main() {}
