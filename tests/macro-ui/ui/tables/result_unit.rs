//! A table's value has the table's unit: a force table as a length is an error.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        body b in ground { mass: m, at: [0, 0, z] }
        table curve(s: m) -> N = linear {
            s: [0.0, 0.5, 1.0] (linear, linear),
            values: [0.0, 4.0, 10.0],
        }
        spring s { k: k, stretch: z - curve(z) }
    }
}

fn main() {}
