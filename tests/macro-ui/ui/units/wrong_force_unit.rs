//! A force whose components are not in newtons is an error at the component.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        point p in ground at [0, 0, z];
        body b in ground { mass: m, at: [0, 0, z] }
        spring s { k: k, stretch: z }
        force push at p in ground = [0, 0, m];
    }
}

fn main() {}
