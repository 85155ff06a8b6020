//! Ranges are written `lo..hi` and include both ends; `..=` is refused so that nobody
//! reads `..` as half-open.

vehicle::model! {
    pub M {
        param m: kg = 5.0 in 1.0..=10.0;
        coord x: m;
        body b in ground { mass: m, at: [x, 0, 0] }
    }
}

fn main() {}
