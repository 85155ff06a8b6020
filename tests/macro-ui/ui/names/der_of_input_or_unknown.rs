//! `der()` of an input says inputs have no derivative; `der()` of a misspelt state
//! suggests the nearest coordinate or speed.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        input push: N;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
        output push_rate = der(push);
        output velocity = der(zz);
    }
}

fn main() {}
