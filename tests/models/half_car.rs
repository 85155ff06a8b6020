// The half car, declared once for the generated-code tests and the compile-pass suite.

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
