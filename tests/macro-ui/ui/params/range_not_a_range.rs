//! `in` takes a range of numbers.

vehicle::model! {
    pub M {
        param m: kg = 1.0 in 5.0;
        coord x: m;
        body b in ground { mass: m, at: [x, 0, 0] }
    }
}

fn main() {}
