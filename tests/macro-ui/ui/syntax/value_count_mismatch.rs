//! A per-member value lists one value per member of the index set.

vehicle::model! {
    pub M {
        index corner in [fl, fr, rl, rr];
        param m[corner]: kg = [1.0, 1.0, 2.0];
        param k: N/m = 1.0;
        coord z[corner]: m;
        body b[corner] in ground { mass: m[corner], at: [0, 0, z[corner]] }
        spring s[corner] { k: k, stretch: z[corner] }
    }
}

fn main() {}
