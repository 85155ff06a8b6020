//! Kane with body-fixed speeds (the compiled `Hmmwv14`) against Kane and Lagrange in
//! inertial coordinates: the same declarations with the vehicle frame placed by
//! `(xg, yg, psi)` and their rates as speeds, derived at run time from the source.

use model_dsl::ir::{
    parse_expr, Axis, Coord, CoordRate, Decl, FrameMotion, Model, Rotation, Value,
};
use vehicle::hmmwv::Hmmwv14;
use vehicle::nalgebra::SVector;
use vehicle::Model as _;
use vehicle_dynamics::derived::{close, Derived, Method};
use vehicle_dynamics::rng::Rng;

/// `Hmmwv14`'s declarations with the planar frame replaced by a frame at `(xg, yg, 0)`
/// rotated by `psi` about z, and `vx`, `vy`, `r` defined from the inertial rates.
fn inertial_model() -> Model {
    let mut model = model_syntax::parse_model_text(Hmmwv14::SOURCE)
        .expect("the model")
        .model;
    let vehicle = model
        .frames
        .iter_mut()
        .find(|f| f.decl.name == "vehicle")
        .expect("vehicle frame");
    let e = |text: &str| parse_expr(text).expect(text);
    vehicle.motion = FrameMotion::Relative {
        origin: [e("xg"), e("yg"), e("0")],
        rotations: vec![Rotation {
            axis: Axis::Z,
            angle: e("psi"),
        }],
    };
    for (name, unit) in [("xg", "m"), ("yg", "m"), ("psi", "rad")] {
        model.coords.push(Coord {
            decl: Decl::new(name),
            unit: unit.to_owned(),
            rate: CoordRate::OwnSpeed,
        });
    }
    for (name, value) in [
        ("vx", "xg_dot*cos(psi) + yg_dot*sin(psi)"),
        ("vy", "-xg_dot*sin(psi) + yg_dot*cos(psi)"),
        ("r", "psi_dot"),
    ] {
        model.let_value(name, e(value));
    }
    // a_y = v̇y + vx r in inertial terms
    let ay = model
        .lets
        .iter_mut()
        .find(|l| l.decl.name == "ay")
        .expect("ay");
    ay.value = Value::One(e("-der(xg_dot)*sin(psi) + der(yg_dot)*cos(psi)"));
    // outputs use der() of body-fixed speeds; the comparison is on ẋ
    model.outputs.clear();
    model
}

/// The inertial state equivalent to a body-fixed state of `Hmmwv14`.
fn inertial_state(d: &Derived, x: &SVector<f64, 28>) -> Vec<f64> {
    let mut res = vec![0.0; d.state_space.states.len()];
    let (vx, vy, r, psi) = (
        x[Hmmwv14::IDX_VX],
        x[Hmmwv14::IDX_VY],
        x[Hmmwv14::IDX_R],
        x[Hmmwv14::IDX_PSI],
    );
    for (i, name) in Hmmwv14::STATE_NAMES.iter().enumerate() {
        if !["vx", "vy", "r"].contains(name) {
            res[d.state_index(name)] = x[i];
        }
    }
    res[d.state_index("xg_dot")] = vx * psi.cos() - vy * psi.sin();
    res[d.state_index("yg_dot")] = vx * psi.sin() + vy * psi.cos();
    res[d.state_index("psi_dot")] = r;
    res
}

#[test]
fn body_fixed_kane_equals_inertial_kane_and_lagrange() {
    let model = inertial_model();
    let kane = Derived::new(&model, Method::Kane);
    let lagrange = Derived::new(&model, Method::Lagrange);
    let compiled = Hmmwv14::default();
    let mut rng = Rng::new(8);
    for _ in 0..10 {
        let mut x = SVector::<f64, 28>::zeros();
        for (i, name) in Hmmwv14::STATE_NAMES.iter().enumerate() {
            x[i] = match *name {
                "vx" => rng.uniform(5.0, 30.0),
                "vy" | "r" => rng.uniform(-0.5, 0.5),
                n if n.starts_with("omega") => rng.uniform(10.0, 60.0),
                "psi" => rng.uniform(-3.0, 3.0),
                _ => rng.uniform(-0.02, 0.02),
            };
        }
        let mut u = SVector::<f64, { vehicle::hmmwv::Hmmwv14::NU }>::zeros();
        u[Hmmwv14::IN_HANDWHEEL] = rng.uniform(-1.0, 1.0);
        let xi = inertial_state(&kane, &x);
        let ui: Vec<f64> = u.iter().copied().collect();
        let (fk, fl) = (kane.rhs(&xi, &ui), lagrange.rhs(&xi, &ui));
        for i in 0..fk.len() {
            assert!(
                close(fk[i], fl[i], 1e-9),
                "Kane vs Lagrange, state {i}: {} vs {}",
                fk[i],
                fl[i]
            );
        }
        let f = compiled.rhs(0.0, &x, &u);
        let psi = x[Hmmwv14::IDX_PSI];
        let (vx, vy, r) = (x[Hmmwv14::IDX_VX], x[Hmmwv14::IDX_VY], x[Hmmwv14::IDX_R]);
        let (ax, ay) = (
            fk[kane.state_index("xg_dot")],
            fk[kane.state_index("yg_dot")],
        );
        // v̇x = Ẍ cos ψ + Ÿ sin ψ + r vy, v̇y = −Ẍ sin ψ + Ÿ cos ψ − r vx
        let vx_rate = ax * psi.cos() + ay * psi.sin() + r * vy;
        let vy_rate = -ax * psi.sin() + ay * psi.cos() - r * vx;
        assert!(
            close(f[Hmmwv14::IDX_VX], vx_rate, 1e-9),
            "v̇x {} vs {vx_rate}",
            f[Hmmwv14::IDX_VX]
        );
        assert!(
            close(f[Hmmwv14::IDX_VY], vy_rate, 1e-9),
            "v̇y {} vs {vy_rate}",
            f[Hmmwv14::IDX_VY]
        );
        assert!(close(
            f[Hmmwv14::IDX_R],
            fk[kane.state_index("psi_dot")],
            1e-9
        ));
        for name in ["zs_dot", "theta_dot", "phi_dot", "zu_fl_dot", "omega_rr"] {
            let i = Hmmwv14::STATE_NAMES
                .iter()
                .position(|n| *n == name)
                .unwrap();
            assert!(
                close(f[i], fk[kane.state_index(name)], 1e-9),
                "{name}: {} vs {}",
                f[i],
                fk[kane.state_index(name)]
            );
        }
    }
}
