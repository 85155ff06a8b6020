//! Models declared with the macro: the textbook models of the derivation tests
//! (quarter car, half car, 7-DOF ride), each with an output.

vehicle::model! {
    /// Two-mass quarter car.
    pub QuarterCar {
        /// Sprung mass.
        param ms: kg = 400.0;
        param mu: kg = 40.0;
        param ks: N/m = 2.0e4;
        param cs: N*s/m = 1.5e3;
        param kt: N/m = 2.0e5;
        /// Road height under the tire.
        input zr: m;
        coord zs: m;
        coord zu: m;
        body sprung in ground { mass: ms, at: [0, 0, zs] }
        body wheel in ground { mass: mu, at: [0, 0, zu] }
        spring suspension { k: ks, stretch: zs - zu }
        damper suspension_damper { c: cs, stretch: zs - zu }
        spring tire { k: kt, stretch: zu - zr }
        /// Body vertical acceleration.
        output body_accel = der(zs_dot);
    }
}

vehicle::model! {
    /// Half car: a pitching body on front and rear suspensions (small pitch, nose down
    /// positive) with the body corners as points of the body frame.
    pub HalfCar {
        param ms: kg = 1000.0;
        param iyy: kg*m^2 = 1500.0;
        param muf: kg = 40.0;
        param mur: kg = 45.0;
        param a: m = 1.2;
        param b: m = 1.5;
        param ksf: N/m = 2.2e4;
        param ksr: N/m = 2.5e4;
        param csf: N*s/m = 1.5e3;
        param csr: N*s/m = 1.7e3;
        param kt: N/m = 2.0e5;
        input zrf: m;
        input zrr: m;
        coord zs: m;
        coord theta: rad;
        coord zuf: m;
        coord zur: m;
        assume small(theta);
        frame body in ground { at: [0, 0, zs], rotate: [y(theta)] }
        point front in body at [a, 0, 0];
        point rear in body at [-b, 0, 0];
        body sprung in body { mass: ms, inertia: [0, iyy, 0] }
        body wheel_f in ground { mass: muf, at: [a, 0, zuf] }
        body wheel_r in ground { mass: mur, at: [-b, 0, zur] }
        spring susp_f { k: ksf, stretch: pos_z(front) - zuf }
        damper damp_f { c: csf, stretch: pos_z(front) - zuf }
        spring susp_r { k: ksr, stretch: pos_z(rear) - zur }
        damper damp_r { c: csr, stretch: pos_z(rear) - zur }
        spring tire_f { k: kt, stretch: zuf - zrf }
        spring tire_r { k: kt, stretch: zur - zrr }
        /// Pitch acceleration.
        output pitch_accel = der(theta_dot);
    }
}

vehicle::model! {
    /// 7-DOF ride model: heave, pitch and roll of a sprung body on four corners, each
    /// with an unsprung mass on a tire spring (HMMWV wheel rates).
    pub Ride7 {
        index corner in [fl, fr, rl, rr];
        param ms: kg = 2086.5;
        param ixx: kg*m^2 = 1078.5;
        param iyy: kg*m^2 = 2955.7;
        param muf: kg = 127.9;
        param mur: kg = 130.0;
        param a: m = 1.633;
        param b: m = 1.745;
        param tf: m = 1.82;
        param tr: m = 1.82;
        param ksf: N/m = 33400.0;
        param ksr: N/m = 73800.0;
        param csf: N*s/m = 3500.0;
        param csr: N*s/m = 4960.0;
        param kt: N/m = 411121.0;
        input zr[corner]: m;
        coord zs: m;
        coord theta: rad;
        coord phi: rad;
        coord zu[corner]: m;
        assume small(theta, phi);
        let x[corner] = [a, a, -b, -b];
        let y[corner] = [tf / 2.0, -tf / 2.0, tr / 2.0, -tr / 2.0];
        let mu[corner] = [muf, muf, mur, mur];
        let ks[corner] = [ksf, ksf, ksr, ksr];
        let cs[corner] = [csf, csf, csr, csr];
        frame body in ground { at: [0, 0, zs], rotate: [x(phi), y(theta)] }
        point top[corner] in body at [x[corner], y[corner], 0];
        body sprung in body { mass: ms, inertia: [ixx, iyy, 0] }
        body wheel[corner] in ground { mass: mu[corner], at: [x[corner], y[corner], zu[corner]] }
        spring susp[corner] { k: ks[corner], stretch: pos_z(top[corner]) - zu[corner] }
        damper damp[corner] { c: cs[corner], stretch: pos_z(top[corner]) - zu[corner] }
        spring tire[corner] { k: kt, stretch: zu[corner] - zr[corner] }
        /// Suspension deflection at each corner.
        output deflection[corner] = pos_z(top[corner]) - zu[corner];
    }
}
