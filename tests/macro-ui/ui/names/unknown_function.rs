//! Calling a function that is neither a builtin nor a model `fn` is an error at the call.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { stretch: z, force: k * cube(stretch) }
    }
}

fn main() {}
