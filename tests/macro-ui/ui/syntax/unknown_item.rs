//! Items start with a known keyword.

vehicle::model! {
    pub M {
        parameter m: kg = 1.0;
    }
}

fn main() {}
