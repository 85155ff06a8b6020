//! The HMMWV 14-DOF model in the published form with the Magic Formula tire
//! ([`crate::tire::magic_formula`]) in place of the Calspan/Dugoff laws: the same
//! structure, parameters, inputs and outputs, plus the tire's coefficients as
//! parameters (defaults: the sample `vehicle/assets/HMMWV_Pac02Tire.tir`; `hmmwv
//! --model mf --tire mf:FILE.tir` reads another file into them at run time).
//!
//! Axes: the tire's ISO-W axes are the steered wheel frame's (x along the wheel's
//! heading, y to the left, z up, origin at the contact point), so F_x, F_y act along the
//! wheel frame's x and y and M_z about its z. The shared slips map as κ = −S (the
//! braking slip ratio S with its guarded `|V_x|`) and tan α_ISO = −tan α (the study's α
//! is positive where it gives a leftward force). The wheels stay upright on the road
//! (γ = 0: the model has no camber kinematics). The file's coefficients are for one
//! side (TYRESIDE); the other side's tires are mirrored: α and γ change sign on the way
//! in, F_y and M_z on the way out. A road of friction μ scales λ_μx and λ_μy by μ/μ0.

crate::magic_formula_tire! { hmmwv_published {
    params {
        /// Nominal road friction μ0: the road of the tire file's friction; a road of
        /// friction μ scales λ_μx and λ_μy by μ/μ0.
        param mu0: 1 = 0.85 in 0.05..1.5;
        /// Largest braking slip ratio (locked-wheel clip) [P] 0.99.
        param slip_max: 1 = 0.99 in 0.5..0.999;
        /// The vehicle side the tire file is for (TYRESIDE); the other side is mirrored.
        param tyreside: choice { left, right } = left;
    }
    laws {
        /// +1 on the file's side (TYRESIDE), −1 on the mirrored side.
        let mf_mirror[corner] = [
            1.0 - 2.0 * tyreside,
            2.0 * tyreside - 1.0,
            1.0 - 2.0 * tyreside,
            2.0 * tyreside - 1.0,
        ];
        /// ISO-W longitudinal slip κ = (Ω R_e − V_x)/|V_x|.
        let mf_kappa[corner] = -slip[corner];
        /// ISO-W tan α = V_y/|V_x| on the file's side.
        let mf_tan_alpha[corner] = -mf_mirror[corner] * tan_alpha[corner];
        /// Road friction over the nominal road's.
        let mf_friction[corner] = mu_road[corner] / mu0;
        /// Low-speed factor of the Magic Formula (VXLOW).
        let mf_low[corner] = mf_low_speed(vwx[corner]);
        /// Longitudinal tire force, traction positive.
        let fx[corner] = mf_force_x(mf_kappa[corner], mf_tan_alpha[corner], 0.0, fz[corner], mf_friction[corner], mf_low[corner]);
        /// Lateral tire force, leftward positive.
        let fy[corner] = mf_mirror[corner]
            * mf_force_y(mf_kappa[corner], mf_tan_alpha[corner], 0.0, fz[corner], mf_friction[corner], mf_low[corner]);
        /// Aligning moment on the wheel about the upward normal.
        torque aligning[corner] on wheel[corner] in wheel[corner] = [
            0.0,
            0.0,
            mf_mirror[corner] * mf_moment_z(mf_kappa[corner], mf_tan_alpha[corner], 0.0, fz[corner], mf_friction[corner], mf_low[corner]),
        ];
    }
}
    /// HMMWV (M998) 14-DOF ride and handling model, published form (reference §2), with
    /// the Magic Formula tire (PAC2002 or MF 6.1 coefficients of a `.tir` file) in place
    /// of the Calspan law: steady state, no turn slip, upright wheels.
    Hmmwv14Mf {}
}
