//! Models written in the `model!` language: the textbook models of
//! `tests/derivation/models.rs` and the example of the language's specification.

/// The quarter car of `builder_models::quarter_car`.
pub(super) const QUARTER_CAR: &str = r#"
QuarterCar {
    param ms: kg = 400.0;
    param mu: kg = 40.0;
    param ks: N/m = 2.0e4;
    param cs: N*s/m = 1.5e3;
    param kt: N/m = 2.0e5;
    input zr: m;
    coord zs: m;
    coord zu: m;
    body sprung in ground { mass: ms, at: [0, 0, zs] }
    body wheel in ground { mass: mu, at: [0, 0, zu] }
    spring suspension { stretch: zs - zu, k: ks }
    damper suspension_damper { stretch: zs - zu, c: cs }
    spring tire { stretch: zu - zr, k: kt }
}
"#;

/// The half car of `builder_models::half_car` (the sprung body's `at` left to default).
pub(super) const HALF_CAR: &str = r#"
HalfCar {
    param ms: kg = 1000.0;
    param iyy: kg * m^2 = 1500.0;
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
    spring susp_f { stretch: pos_z(front) - zuf, k: ksf }
    damper damp_f { stretch: pos_z(front) - zuf, c: csf }
    spring susp_r { stretch: pos_z(rear) - zur, k: ksr }
    damper damp_r { stretch: pos_z(rear) - zur, c: csr }
    spring tire_f { stretch: zuf - zrf, k: kt }
    spring tire_r { stretch: zur - zrr, k: kt }
}
"#;

/// The 7-DOF ride model of `builder_models::ride7`, with the values of
/// `Ride7Params::default()`.
pub(super) const RIDE7: &str = r#"
Ride7 {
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
    param ksf: N/m = 33_400.0;
    param ksr: N/m = 73_800.0;
    param csf: N*s/m = 3_500.0;
    param csr: N*s/m = 4_960.0;
    param kt: N/m = 411_121.0;
    input zr[corner]: m;
    coord zs: m;
    coord theta: rad;
    coord phi: rad;
    coord zu[corner]: m;
    assume small(theta, phi);
    let x[corner] = [a, a, -b, -b];
    let y[corner] = [tf / 2, -tf / 2, tr / 2, -tr / 2];
    let mu[corner] = [muf, muf, mur, mur];
    let ks[corner] = [ksf, ksf, ksr, ksr];
    let cs[corner] = [csf, csf, csr, csr];
    frame body in ground { at: [0, 0, zs], rotate: [x(phi), y(theta)] }
    point top[corner] in body at [x[corner], y[corner], 0];
    body sprung in body { mass: ms, at: [0, 0, 0], inertia: [ixx, iyy, 0] }
    body wheel[corner] in ground { mass: mu[corner], at: [x[corner], y[corner], zu[corner]] }
    spring susp[corner] { stretch: pos_z(top[corner]) - zu[corner], k: ks[corner] }
    damper damp[corner] { stretch: pos_z(top[corner]) - zu[corner], c: cs[corner] }
    spring tire[corner] { stretch: zu[corner] - zr[corner], k: kt }
}
"#;

/// The planar body of `builder_models::planar_body`.
pub(super) const PLANAR_BODY: &str = r#"
PlanarBody {
    param m: kg = 1500.0;
    param iz: kg*m^2 = 2500.0;
    input fx: N;
    input fy: N;
    input mz: N*m;
    frame vehicle in ground { planar: [x, y, psi], speeds: [vx, vy, r] }
    point cg in vehicle at [0, 0, 0];
    param cx: m = 1.2;
    param cy: m = 0.8;
    param cz: m = 0.3;
    point corner in vehicle at [cx, -cy, cz];
    body chassis in vehicle { mass: m, at: [0, 0, 0], inertia: [0, 0, iz] }
    force push at cg in vehicle = [fx, fy, 0];
    torque yaw_moment on vehicle in vehicle = [0, 0, mz];
    output corner_vx = vel_x(corner, vehicle);
    output corner_vy = vel_y(corner, vehicle);
}
"#;

/// The pendulum of `builder_models::pendulum` (the arm's origin left to default).
pub(super) const PENDULUM: &str = r#"
Pendulum {
    param m: kg = 2.0;
    param l: m = 0.8;
    param g: m/s^2 = 9.81;
    coord theta: rad;
    frame arm in ground { rotate: [y(theta)] }
    body bob in arm { mass: m, at: [0, 0, -l] }
    gravity g;
}
"#;

/// The double pendulum of `builder_models::double_pendulum`.
pub(super) const DOUBLE_PENDULUM: &str = r#"
DoublePendulum {
    param m1: kg = 2.0;
    param m2: kg = 1.5;
    param l1: m = 0.8;
    param l2: m = 0.6;
    param g: m/s^2 = 9.81;
    coord th1: rad;
    coord th2: rad;
    frame arm1 in ground { at: [0, 0, 0], rotate: [y(th1)] }
    point elbow in arm1 at [0, 0, -l1];
    frame arm2 in ground { at: [pos_x(elbow), 0, pos_z(elbow)], rotate: [y(th2)] };
    body bob1 in arm1 { mass: m1, at: [0, 0, -l1] }
    body bob2 in arm2 { mass: m2, at: [0, 0, -l2] };
    gravity g;
}
"#;

/// The example of the language's specification, verbatim. It shows every form but is
/// not a consistent model (`x` is declared twice, `ixx` never, ...), so it only parses.
pub(super) const SPECIFICATION: &str = r#"
model! {
    /// Doc comment of the model (any number of /// lines, kept as attrs)
    pub QuarterCar {
        index corner in [fl, fr, rl, rr];
        /// sprung mass (doc comments on items go into Decl.doc)
        param ms: kg = 400.0;
        param x[corner]: m = [1.2, 1.2, -1.5, -1.5];       // per-member defaults -> Value::PerMember
        input zr: m;
        input zr[corner]: m;
        coord zs: m;                                        // CoordRate::OwnSpeed
        coord X: m, rate: vx * cos(psi) - vy * sin(psi);    // CoordRate::Expr
        speed vx: m/s;
        assume small(phi, theta);
        frame body in ground { at: [0, 0, zs], rotate: [x(phi), y(theta)] }     // origin optional (default [0,0,0]), rotate optional
        frame vehicle in ground { planar: [X, Y, psi], speeds: [vx, vy, r] }   // FrameMotion::Planar
        point top[corner] in body at [x[corner], y[corner], 0];
        body sprung in body { mass: ms, at: [0, 0, 0], inertia: [ixx, iyy, izz] }   // at optional; inertia optional; diagonal [a,b,c] or full [[..],[..],[..]]
        body wheel[corner] in ground { mass: mu[corner], at: [x[corner], y[corner], zu[corner]] }
        spring susp[corner] { k: ks[corner], stretch: pos_z(top[corner]) - zu[corner] }     // Law::Stiffness
        damper susp[corner] { c: cs[corner], stretch: pos_z(top[corner]) - zu[corner] }     // Law::Damping
        spring bump { stretch: zs - zu, force: if stretch > 0.05 { kb * (stretch - 0.05) } else { 0.0 } }  // Law::Force
        force tire[corner] at contact[corner] in wheel[corner] = [fx[corner], fy[corner], 0];  // LoadKind::Force; frame/point refs keep "name[corner]" strings as the IR expects
        torque drive[corner] on hub[corner] in hub[corner] = [0, td[corner], 0];               // LoadKind::Torque
        gravity g;                      // Gravity { g: Expr }
        let fz[corner] = fz0[corner] + kt * (zr[corner] - zu[corner]);     // Value::One
        let x[corner] = [a, a, -b, -b];                                    // Value::PerMember
        fn lateral(alpha: rad, fz: N) -> N { let c = c0 * fz; c * alpha }  // Function (lets + body)
        output body_accel = der(zs_dot);
        output roll = phi;
    }
}
"#;

/// Every model above that resolves, with the builder's version of it.
pub(super) fn textbook() -> [(&'static str, model_dsl::ir::Model); 6] {
    use super::builder_models as b;
    [
        (QUARTER_CAR, b::quarter_car()),
        (HALF_CAR, b::half_car()),
        (RIDE7, b::ride7()),
        (PLANAR_BODY, b::planar_body()),
        (PENDULUM, b::pendulum()),
        (DOUBLE_PENDULUM, b::double_pendulum()),
    ]
}
