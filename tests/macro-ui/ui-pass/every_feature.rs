//! One model using every feature of the language: index sets, per-member values, a
//! planar frame, rotations, points, `pos_`/`vel_` builtins, a general force law with
//! `if`, a torque, gravity, `let`, `fn`, a table, first-order states, numbers with units,
//! `assume small` and outputs with `der()`.

vehicle::model! {
    /// A four-wheel vehicle: planar motion with body-fixed speeds, heave, pitch and
    /// roll of the body on its suspension, and the hop of each wheel.
    pub Vehicle {
        index corner in [fl, fr, rl, rr];

        /// Sprung mass.
        param ms: kg = 1500.0;
        param ixx: kg*m^2 = 500.0;
        param iyy: kg*m^2 = 2500.0;
        param izz: kg*m^2 = 2800.0;
        param mu[corner]: kg = [40.0, 40.0, 45.0, 45.0];
        param x[corner]: m = [1.2, 1.2, -1.5, -1.5];
        param y[corner]: m = [0.8, -0.8, 0.8, -0.8];
        param ks: N/m = 2.0e4;
        param cs: N*s/m = 1.5e3;
        param kt: N/m = 2.0e5;
        /// Static load of each tyre.
        param fz0[corner]: N = [4000.0, 4000.0, 3500.0, 3500.0];
        param cy: N/rad = 6.0e4;
        param g: m/s^2 = 9.81;
        /// Relaxation length of the tyres.
        param sigma: m = 0.5;

        /// Road height under each wheel.
        input zr[corner]: m;
        input steer: rad;
        input fx[corner]: N;
        input mz: N*m;

        coord zs: m;
        coord theta: rad;
        coord phi: rad;
        coord zu[corner]: m;
        assume small(theta, phi);

        frame vehicle in ground { planar: [xg, yg, psi], speeds: [vx, vy, r] }
        frame chassis in vehicle { at: [0, 0, zs], rotate: [x(phi), y(theta)] }
        point top[corner] in chassis at [x[corner], y[corner], 0];
        point contact[corner] in vehicle at [x[corner], y[corner], zu[corner]];
        body sprung in chassis { mass: ms, inertia: [ixx, iyy, izz] }
        body wheel[corner] in vehicle { mass: mu[corner], at: [x[corner], y[corner], zu[corner]] }

        spring susp[corner] { k: ks, stretch: pos_z(top[corner], vehicle) - zu[corner] }
        damper damp[corner] { c: cs, stretch: pos_z(top[corner], vehicle) - zu[corner] }
        /// The tyre pushes the wheel up but never pulls it down.
        spring tire[corner] {
            stretch: zu[corner] - zr[corner],
            force: if stretch < 0.0 { kt * stretch } else { 0.0 },
        }

        let fz[corner] = fz0[corner] + kt * (zr[corner] - zu[corner]);
        let delta[corner] = [steer, steer, 0.0, 0.0];
        let alpha[corner] = delta[corner] - vel_y(contact[corner], vehicle) / vx;
        /// The slip angle the tyre builds up over its relaxation length.
        state slip[corner]: rad, rate: (alpha[corner] - slip[corner]) * vx / sigma;
        /// Rebound stop: nothing below 5 cm of extension, then 10 kN/m.
        table bump(s: m) -> N = linear {
            s: [0.05, 0.1] (hold, linear),
            values: [0.0, 500.0],
        }
        spring stop[corner] { stretch: pos_z(top[corner], vehicle) - zu[corner], force: bump(stretch) }
        point cg in vehicle at [0, 0, 0];
        force drag at cg in vehicle = [-2.0 [N*s/m] * vx, 0, 0];
        /// Lateral tyre force, saturating at 0.9 times the load.
        fn lateral(alpha: rad, fz: N) -> N {
            let peak = 0.9 * fz;
            peak * (cy * alpha / peak).tanh()
        }
        force tyre[corner] at contact[corner] in vehicle =
            [fx[corner], lateral(slip[corner], fz[corner]), 0];
        torque yaw_moment on vehicle in vehicle = [0, 0, mz];
        gravity g;

        output lateral_accel = der(vy) + vx * r;
        output load[corner] = fz[corner];
        output roll = phi;
    }
}

fn main() {
    use vehicle::nalgebra::SVector;
    use vehicle::Model;
    let model = Vehicle::default();
    let mut x = SVector::from_fn(|i, _| 0.01 * (i as f64 + 1.0));
    let vx = Vehicle::STATE_NAMES.iter().position(|&n| n == "vx").unwrap();
    x[vx] = 10.0;
    let u = SVector::from_fn(|i, _| 0.001 * (i as f64 + 1.0));
    let dx = model.rhs(0.0, &x, &u);
    assert!(dx.iter().all(|v| v.is_finite()));
    assert!(model.outputs(0.0, &x, &u).iter().all(|v| v.is_finite()));
}
