// The 7-DOF ride model's body on a `free` frame (no `assume small`), declared once for
// the generated-code tests.

vehicle::model! {
    /// The ride model of `Ride7` (HMMWV wheel rates) with its sprung body free in 3-D:
    /// body-fixed speeds, Z-Y-X Euler angles, exact rotations. The suspension and tire
    /// springs act vertically, so surge, sway and yaw are neutral.
    pub FreeRide7 {
        index corner in [fl, fr, rl, rr];
        param ms: kg = 2086.5;
        param ixx: kg*m^2 = 1078.5;
        param iyy: kg*m^2 = 2955.7;
        param izz: kg*m^2 = 3374.0;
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
        coord zu[corner]: m;
        let x[corner] = [a, a, -b, -b];
        let y[corner] = [tf / 2.0, -tf / 2.0, tr / 2.0, -tr / 2.0];
        let mu[corner] = [muf, muf, mur, mur];
        let ks[corner] = [ksf, ksf, ksr, ksr];
        let cs[corner] = [csf, csf, csr, csr];
        frame body in ground {
            free: [xs, ys, zs, phi, theta, psi],
            speeds: [us, vs, ws, ps, qs, rs],
        }
        point top[corner] in body at [x[corner], y[corner], 0];
        body sprung in body { mass: ms, inertia: [ixx, iyy, izz] }
        body wheel[corner] in ground { mass: mu[corner], at: [x[corner], y[corner], zu[corner]] }
        spring susp[corner] { k: ks[corner], stretch: pos_z(top[corner]) - zu[corner] }
        damper damp[corner] { c: cs[corner], stretch: pos_z(top[corner]) - zu[corner] }
        spring tire[corner] { k: kt, stretch: zu[corner] - zr[corner] }
        /// Suspension deflection at each corner.
        output deflection[corner] = pos_z(top[corner]) - zu[corner];
    }
}
