//! A stretch that subtracts an angle from a length is a unit error at the operator.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param i: kg*m^2 = 1.0;
        param ks: N/m = 1.0;
        coord zs: m;
        coord phi: rad;
        frame body in ground { at: [0, 0, zs], rotate: [x(phi)] }
        body b in body { mass: m, inertia: [i, i, i] }
        spring s { k: ks, stretch: zs - phi }
    }
}

fn main() {}
