//! The HMMWV 14-DOF model derived consistently (Kane's method) from its bodies: the
//! sprung body rolls about its roll axis and pitches about the ground below its CG, the
//! unsprung masses sit at their corners and move with the vehicle, gravity acts on every
//! body and the springs carry their static preloads. Same parameters, inputs, tire law
//! and outputs as [`super::Hmmwv14Published`].
//!
//! The coupling terms it keeps are listed in the model's documentation ([`Hmmwv14`],
//! also printed by `hmmwv eom --model coupled`).

hmmwv_model! {
    /// HMMWV (M998) 14-DOF ride and handling model, derived consistently from its bodies
    /// (Kane's method): ride and handling coupled through the geometry of the sprung
    /// body, the unsprung masses and gravity, plus the roll-centre link forces.
    ///
    /// Coupling terms this derivation keeps and the published equations drop (all first
    /// order in the small roll and pitch, as `assume small` declares):
    /// - roll and pitch accelerations in the handling equations: `m_s h_φ φ̈` in the lateral
    ///   equation, `m_s h_s θ̈` in the longitudinal one;
    /// - the parallel-axis inertia of rolling about the roll axis and pitching about the
    ///   ground: `I_xx + m_s h_φ²`, `I_yy + m_s h_s²`;
    /// - gravity through the geometry: the destabilising `m_s g h_φ φ` in roll (the
    ///   published `roll_gravity` term, here always on) and `m_s g h_s θ` in pitch;
    /// - the unsprung masses at their corners instead of at the CG: their share of the yaw
    ///   inertia and of the static load split (understeer gradient 4.6e-5 instead of
    ///   3.24e-4 rad/(m/s²), §6.6), and their first moment `Σ m_u x_i` coupling yaw and
    ///   lateral motion;
    /// - gyroscopic and centrifugal terms of the rotating sprung body: `(I_yy − I_zz) θ̇ r`,
    ///   `m_s h_φ φ r²` and the like.
    ///
    /// Where these vanish (CG on the roll and pitch axes, `m_uf a = m_ur b`, no roll or pitch
    /// motion) the two models have the same right-hand side; the tests check that.
    Hmmwv14 {
        let hrc = hs - hphi;
        /// Static suspension force per corner (compression), so that the springs hold the
        /// body at rest where every ride state is zero.
        let spring_preload[corner] = [
            ms * g * b / (2.0 * wheelbase),
            ms * g * b / (2.0 * wheelbase),
            ms * g * a / (2.0 * wheelbase),
            ms * g * a / (2.0 * wheelbase),
        ];
        /// Yaw inertia of the sprung body alone: the whole-vehicle `izz` less the unsprung
        /// masses at their corners.
        let izz_sprung = izz - 2.0 * muf * (a.powi(2) + (tf / 2.0).powi(2))
            - 2.0 * mur * (b.powi(2) + (tr / 2.0).powi(2));

        // ----- the vehicle frame: planar motion with body-fixed speeds -----
        frame vehicle in ground { planar: [xg, yg, psi], speeds: [vx, vy, r] }
        gravity g;

        // ----- sprung body: pitches about the ground below its CG, rolls about its roll axis -----
        frame pitching in vehicle { at: [0.0, 0.0, zs], rotate: [y(theta)] }
        frame body in pitching { at: [0.0, 0.0, hrc], rotate: [x(phi)] }
        body sprung in body { mass: ms, at: [0.0, 0.0, hphi], inertia: [ixx, iyy, izz_sprung] }
        point top[corner] in body at [x[corner], y[corner], -hrc];

        // ----- unsprung masses at their corners, steered at the front, spinning wheels -----
        frame wheel[corner] in vehicle { at: [x[corner], y[corner], zu[corner]], rotate: [z(steer[corner])] }
        body unsprung[corner] in wheel[corner] { mass: mu[corner] }
        point contact[corner] in wheel[corner] at [0.0, 0.0, 0.0];
        point axle[corner] in wheel[corner] at [0.0, 0.0, 0.0];
        frame hub[corner] in wheel[corner] { rotate: [y(spin[corner])] }
        body rotor[corner] in hub[corner] { mass: 0.0, inertia: [0.0, iw, 0.0] }

        // ----- suspension and tires (springs carry their static preloads) -----
        spring suspension[corner] {
            stretch: pos_z(top[corner], vehicle) - zu[corner],
            force: ks[corner] * stretch - spring_preload[corner],
        }
        damper shock[corner] { c: cs[corner], stretch: pos_z(top[corner], vehicle) - zu[corner] }
        spring tire_spring[corner] {
            stretch: zu[corner] - road[corner],
            force: kt * stretch - fz0[corner],
        }
        spring anti_roll_bar { k: karb, stretch: phi - (zu_fl - zu_fr) / tf }

        // ----- roll-centre link forces: the geometric load transfer of the suspension -----
        let ay = der(vy) + vx * r;
        let link[corner] = [
            ms * b / wheelbase * ay * hrcf / tf,
            -ms * b / wheelbase * ay * hrcf / tf,
            ms * a / wheelbase * ay * hrcr / tr,
            -ms * a / wheelbase * ay * hrcr / tr,
        ];
        /// Roll-centre link forces J on the wheels (§2.1), as in the published form.
        force link_force[corner] at axle[corner] in vehicle = [0.0, 0.0, link_forces * link[corner]];
    }
}
