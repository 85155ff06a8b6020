//! A unit is a product of named units with whole-number powers.

vehicle::model! {
    pub M {
        param i: kg*m^2.5 = 1.0;
    }
}

fn main() {}
