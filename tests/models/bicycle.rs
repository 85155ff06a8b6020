// The planar single-track (bicycle) model, declared once for the bicycle example and its
// FMU and C library (embed/models/bicycle).

vehicle::model! {
    /// Planar single-track vehicle with linear tires.
    pub Bicycle {
        /// Mass.
        param m: kg = 1500.0;
        /// Yaw inertia.
        param iz: kg*m^2 = 2500.0;
        /// CG to front axle.
        param a: m = 1.2;
        /// CG to rear axle.
        param b: m = 1.6;
        /// Front axle cornering stiffness.
        param cf: N/rad = 80000.0;
        /// Rear axle cornering stiffness.
        param cr: N/rad = 100000.0;
        /// Front wheel steer angle.
        input delta: rad;
        /// Drive force at the rear contact (what holds the speed in a turn).
        input drive: N;

        frame vehicle in ground { planar: [xg, yg, psi], speeds: [vx, vy, r] }
        body chassis in vehicle { mass: m, inertia: [0, 0, iz] }
        frame front_wheel in vehicle { at: [a, 0, 0], rotate: [z(delta)] }
        point front_contact in front_wheel at [0, 0, 0];
        point rear_contact in vehicle at [-b, 0, 0];
        /// Slip angles from the contact points' velocities in the wheel frames.
        let alpha_f = -vel_y(front_contact, front_wheel) / vel_x(front_contact, front_wheel);
        let alpha_r = -vel_y(rear_contact, vehicle) / vx;
        force front_tire at front_contact in front_wheel = [0, cf * alpha_f, 0];
        force rear_tire at rear_contact in vehicle = [drive, cr * alpha_r, 0];

        /// Lateral acceleration at the CG.
        output lateral_accel = der(vy) + vx * r;
        /// Vehicle sideslip angle at the CG.
        output sideslip = vy.atan2(vx);
    }
}
