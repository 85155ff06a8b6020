//! A `fn`'s arguments are checked against their declared units at each call: swapped
//! arguments are an error at the argument.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        param cy: N/rad = 1.0;
        param fz0: N = 4000.0;
        input steer: rad;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        fn lateral(alpha: rad, fz: N) -> N {
            cy * alpha * fz / (fz + 1.0)
        }
        spring s { k: k, stretch: z }
        output y = lateral(fz0, steer);
    }
}

fn main() {}
