//! A parameter's declared value must lie inside its declared range.

vehicle::model! {
    pub M {
        param m: kg = 0.5 in 1.0..100.0;
        coord x: m;
        body b in ground { mass: m, at: [x, 0, 0] }
    }
}

fn main() {}
