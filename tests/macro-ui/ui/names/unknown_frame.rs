//! A body placed in a frame that does not exist is an error at the frame's name.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        coord z: m;
        frame chassis in ground { at: [0, 0, z] }
        body b in chasis { mass: m }
        spring s { k: k, stretch: z }
    }
}

fn main() {}
