//! The HMMWV 14-DOF model in the published form of Ahmad/Hudha (reference §2): a
//! handling body of the total mass at the sprung CG, a ride subsystem (heave, pitch,
//! roll, four wheel hops) loaded by the inertial moments `m_s h_φ (a_y + g φ)` and
//! `−m_s h_θ a_x` and by the roll-centre link forces `J`, four spinning wheels, and the
//! Calspan tire (§3.1) with `K_a = 0`.
//!
//! Declared, not written as equations: the ride bodies move vertically in the ground
//! frame, the handling body moves with the planar vehicle frame, and the coupling of
//! the published form is declared as loads that depend on the handling accelerations
//! (`der(vx)`, `der(vy)`), which the derivation moves into the mass matrix.

/// Declares a variant of the published form: the structure below (handling body, ride
/// bodies, suspension, tire springs, front anti-roll bar, the published coupling loads)
/// plus the variant's own declarations `$extra` (more parameters, inputs, elements or
/// loads), on the shared declarations of [`hmmwv_model!`](crate::hmmwv_model). The
/// active-suspension example (`examples/hmmwv_active.rs`) is declared this way; a
/// leading `@tire { params { .. } laws { .. } }` replaces the Calspan/Dugoff tire laws
/// (as [`magic_formula_tire!`](crate::magic_formula_tire) does).
///
/// The dampers `shock[corner]` are linear (`c: cs[corner]`) unless the variant's
/// declarations begin with `shock { law }`, the law of its own dampers (`c: ...` or
/// `force: ...` of the stretch rate, no trailing comma), as the damper-table variant
/// does ([`Hmmwv14DamperTable`](crate::hmmwv::Hmmwv14DamperTable)).
#[macro_export]
macro_rules! hmmwv_published_model {
    (@structure { $($shock:tt)* } $(@tire $tire:tt)? $(#[$attr:meta])* $name:ident { $($extra:tt)* }) => {
        $crate::hmmwv_model! {
            $(@tire $tire)?
            $(#[$attr])*
            $name {
                /// 1 keeps the destabilising roll moment m_s g h_φ φ, 0 drops it (§2.1).
                param roll_gravity: 1 = 1.0 in 0.0..1.0;
                let mt = ms + 2.0 * muf + 2.0 * mur;

                // ----- handling: the whole vehicle as one body in the planar vehicle frame -----
                frame vehicle in ground { planar: [xg, yg, psi], speeds: [vx, vy, r] }
                body handling in vehicle { mass: mt, inertia: [0.0, 0.0, izz] }
                frame wheel[corner] in vehicle { at: [x[corner], y[corner], 0.0], rotate: [z(steer[corner])] }
                point contact[corner] in wheel[corner] at [0.0, 0.0, 0.0];
                frame hub[corner] in wheel[corner] { rotate: [y(spin[corner])] }
                body rotor[corner] in hub[corner] { mass: 0.0, inertia: [0.0, iw, 0.0] }

                // ----- ride: sprung and unsprung masses moving vertically -----
                frame body in ground { at: [0.0, 0.0, zs], rotate: [x(phi), y(theta)] }
                point top[corner] in body at [x[corner], y[corner], 0.0];
                body sprung in body { mass: ms, inertia: [ixx, iyy, 0.0] }
                point axle[corner] in ground at [x[corner], y[corner], zu[corner]];
                body unsprung[corner] in ground { mass: mu[corner], at: [x[corner], y[corner], zu[corner]] }
                spring suspension[corner] { k: ks[corner], stretch: pos_z(top[corner]) - zu[corner] }
                damper shock[corner] { $($shock)*, stretch: pos_z(top[corner]) - zu[corner] }
                spring tire_spring[corner] { k: kt, stretch: zu[corner] - road[corner] }
                spring anti_roll_bar { k: karb, stretch: phi - (zu_fl - zu_fr) / tf }

                // ----- the published coupling: inertial moments and roll-centre link forces -----
                let ax = der(vx) - vy * r;
                let ay = der(vy) + vx * r;
                /// Roll moment m_s h_φ (a_y + g φ) and pitch moment −m_s h_θ a_x (h_θ = h_s).
                torque inertial_moments on body in body =
                    [ms * hphi * (ay + roll_gravity * g * phi), -ms * hs * ax, 0.0];
                let link[corner] = [
                    ms * b / wheelbase * ay * hrcf / tf,
                    -ms * b / wheelbase * ay * hrcf / tf,
                    ms * a / wheelbase * ay * hrcr / tr,
                    -ms * a / wheelbase * ay * hrcr / tr,
                ];
                /// Roll-centre link forces J on the wheels (§2.1).
                force link_force[corner] at axle[corner] in ground = [0.0, 0.0, link_forces * link[corner]];

                $($extra)*
            }
        }
    };
    ($(@tire $tire:tt)? $(#[$attr:meta])* $name:ident { shock { $($shock:tt)* } $($extra:tt)* }) => {
        $crate::hmmwv_published_model! {
            @structure { $($shock)* } $(@tire $tire)? $(#[$attr])* $name { $($extra)* }
        }
    };
    ($(@tire $tire:tt)? $(#[$attr:meta])* $name:ident { $($extra:tt)* }) => {
        $crate::hmmwv_published_model! {
            @structure { c: cs[corner] } $(@tire $tire)? $(#[$attr])* $name { $($extra)* }
        }
    };
}

hmmwv_published_model! {
    /// HMMWV (M998) 14-DOF ride and handling model, published form (reference §2):
    /// ride and handling coupled only through the inertial roll and pitch moments,
    /// the roll-centre link forces and the tire normal loads.
    Hmmwv14Published {}
}
