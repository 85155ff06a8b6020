//! A range whose lower end is above its upper end allows nothing.

vehicle::model! {
    pub M {
        param m: kg = 5.0 in 10.0..1.0;
        coord x: m;
        body b in ground { mass: m, at: [x, 0, 0] }
    }
}

fn main() {}
