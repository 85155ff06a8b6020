//! A coordinate's rate is a kinematic equation of speeds, which the velocities are
//! built from: `vel_*` there is an error that points to a `state`.

vehicle::model! {
    pub M {
        param m: kg = 1.0;
        param k: N/m = 1.0;
        speed v: m/s;
        coord x: m, rate: vel_x(p, ground);
        frame f in ground { at: [x, 0, 0] }
        point p in f at [0, 0, 0];
        body b in f { mass: m }
        spring s { k: k, stretch: x }
        force push at p in ground = [v, 0, 0];
    }
}

fn main() {}
