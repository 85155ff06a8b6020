//! A state's rate may take `der` only of the states declared before it.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        param tau: s = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
        state first: m, rate: der(second);
        state second: m, rate: (z - second) / tau;
        output y = first;
    }
}

fn main() {}
