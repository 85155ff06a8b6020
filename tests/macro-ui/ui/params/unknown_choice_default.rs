//! A choice parameter's default must be one of its names.

vehicle::model! {
    pub M {
        param law: choice { linear, cubic } = quadratic;
        param m: kg = 1.0;
        coord x: m;
        body b in ground { mass: m * (1.0 + law), at: [x, 0, 0] }
    }
}

fn main() {}
