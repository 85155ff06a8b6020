//! The example of the language's specification and the example of the crate
//! documentation parse into the IR they describe; the documented one resolves and
//! derives.

use model_dsl::ir::{Axis, BinOp, CoordRate, ExprKind, FrameMotion, Law, LoadKind, Value};
use model_dsl::mechanics::System;
use model_dsl::Cmp;
use vehicle_dynamics::derived::{Derived, Method};

use super::ir_parts::unlocated;
use super::sources::SPECIFICATION;
use super::{invocation_input, parse_ok};
use crate::lower::parse_model;

/// The `model! { ... }` example of the language documentation (`model-macros`' `lib.rs`).
fn documented_example() -> String {
    let lib = include_str!("../../../model-macros/src/lib.rs");
    let docs: Vec<&str> = lib
        .lines()
        .filter_map(|line| line.strip_prefix("//!"))
        .map(|line| line.strip_prefix(' ').unwrap_or(line))
        .collect();
    let start = docs
        .iter()
        .position(|l| *l == "```rust,ignore")
        .expect("a rust example")
        + 1;
    let length = docs[start..]
        .iter()
        .position(|l| *l == "```")
        .expect("its end");
    docs[start..start + length].join("\n")
}

#[test]
fn documented_example_parses_resolves_and_is_located() {
    let parsed = parse_model(invocation_input(&documented_example())).expect("parses");
    assert!(unlocated(&parsed.model, &parsed.spans).is_empty());
    if let Err(diags) = System::from_model(&parsed.model) {
        panic!("{diags:?}");
    }
}

#[test]
fn specification_example_parses_and_is_located() {
    let parsed = parse_model(invocation_input(SPECIFICATION)).expect("parses");
    assert_eq!(parsed.ident, "QuarterCar");
    assert!(matches!(parsed.vis, syn::Visibility::Public(_)));
    assert_eq!(parsed.attrs.len(), 1);
    assert_eq!(
        parsed.model.doc,
        "Doc comment of the model (any number of /// lines, kept as attrs)"
    );
    assert!(unlocated(&parsed.model, &parsed.spans).is_empty());
}

#[test]
fn specification_example_declarations() {
    let model = parse_model(invocation_input(SPECIFICATION))
        .expect("parses")
        .model;
    assert_eq!(model.index_sets[0].members, ["fl", "fr", "rl", "rr"]);
    let ms = &model.params[0];
    assert_eq!(
        ms.decl.doc,
        "sprung mass (doc comments on items go into Decl.doc)"
    );
    assert_eq!(ms.unit, "kg");
    assert!(matches!(&ms.default, Value::One(e) if e.kind == ExprKind::Num(400.0)));
    let x = &model.params[1];
    assert_eq!(
        (x.decl.name.as_str(), x.decl.over.as_deref()),
        ("x", Some("corner"))
    );
    assert!(matches!(&x.default, Value::PerMember(v) if v.len() == 4));
    assert_eq!(model.inputs[1].decl.over.as_deref(), Some("corner"));
    assert_eq!(model.coords[0].rate, CoordRate::OwnSpeed);
    assert!(matches!(&model.coords[1].rate, CoordRate::Expr(e)
        if matches!(e.kind, ExprKind::Binary(BinOp::Sub, _, _))));
    assert_eq!(model.speeds[0].unit, "m/s");
    let small: Vec<&str> = model.small.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(small, ["phi", "theta"]);
}

#[test]
fn specification_example_geometry() {
    let model = parse_model(invocation_input(SPECIFICATION))
        .expect("parses")
        .model;
    let FrameMotion::Relative { rotations, .. } = &model.frames[0].motion else {
        panic!("a relative frame")
    };
    let axes: Vec<Axis> = rotations.iter().map(|r| r.axis).collect();
    assert_eq!(axes, [Axis::X, Axis::Y]);
    let FrameMotion::Planar { x, yaw_rate, .. } = &model.frames[1].motion else {
        panic!("a planar frame")
    };
    assert_eq!((x.name.as_str(), yaw_rate.name.as_str()), ("X", "r"));
    assert_eq!(model.points[0].frame, "body");
    let inertia = model.bodies[0].inertia.as_ref().expect("an inertia");
    assert_eq!(inertia[0][1].kind, ExprKind::Num(0.0));
    assert_eq!(inertia[2][2].kind, ExprKind::Name("izz".into()));
    assert_eq!(
        model.bodies[1].mass.kind,
        ExprKind::Index("mu".into(), "corner".into())
    );
}

#[test]
fn specification_example_elements_and_loads() {
    let model = parse_model(invocation_input(SPECIFICATION))
        .expect("parses")
        .model;
    assert!(matches!(model.elements[0].law, Law::Stiffness(_)));
    assert!(matches!(model.elements[1].law, Law::Damping(_)));
    assert!(matches!(&model.elements[2].law, Law::Force(e)
        if matches!(e.kind, ExprKind::If { cmp: Cmp::Gt, .. })));
    let tire = &model.loads[0];
    assert_eq!(
        tire.kind,
        LoadKind::Force {
            point: "contact[corner]".into()
        }
    );
    assert_eq!(tire.frame, "wheel[corner]");
    assert_eq!(
        model.loads[1].kind,
        LoadKind::Torque {
            on: "hub[corner]".into()
        }
    );
    assert_eq!(
        model.gravity.as_ref().map(|g| &g.g.kind),
        Some(&ExprKind::Name("g".into()))
    );
}

#[test]
fn specification_example_lets_functions_outputs() {
    let model = parse_model(invocation_input(SPECIFICATION))
        .expect("parses")
        .model;
    assert!(matches!(model.lets[0].value, Value::One(_)));
    assert!(matches!(&model.lets[1].value, Value::PerMember(v) if v.len() == 4));
    let lateral = &model.functions[0];
    let args: Vec<(&str, &str)> = lateral
        .args
        .iter()
        .map(|(n, u)| (n.as_str(), u.as_str()))
        .collect();
    assert_eq!(args, [("alpha", "rad"), ("fz", "N")]);
    assert_eq!(lateral.result_unit, "N");
    assert_eq!(lateral.lets[0].0, "c");
    assert!(matches!(
        lateral.body.kind,
        ExprKind::Binary(BinOp::Mul, _, _)
    ));
    let ExprKind::Call(name, args) = &model.outputs[0].value.kind else {
        panic!("a call")
    };
    assert_eq!(name, "der");
    assert_eq!(args[0].kind, ExprKind::Name("zs_dot".into()));
    assert_eq!(model.outputs[1].value.kind, ExprKind::Name("phi".into()));
}

#[test]
fn units_are_normalised() {
    let parsed = parse_ok(
        "Units {
            param a: N * s / m = 1.0;
            param b: kg*m ^ 2 = 1.0;
            param c: m/s^2 = 1.0;
            param d: N*m/rad = 1.0;
            param e: 1 = 1.0;
            param f: 1/s = 1.0;
            param g: kg/(m*s) = 1.0;
            param h: s^-1 = 1.0;
        }",
    );
    let units: Vec<&str> = parsed
        .model
        .params
        .iter()
        .map(|p| p.unit.as_str())
        .collect();
    assert_eq!(
        units,
        ["N*s/m", "kg*m^2", "m/s^2", "N*m/rad", "1", "1/s", "kg/(m*s)", "s^-1"]
    );
}

#[test]
fn documented_example_derives_equations_of_motion() {
    let parsed = parse_model(invocation_input(&documented_example())).expect("parses");
    let derived = Derived::new(&parsed.model, Method::Kane);
    // xg, yg, psi, zs, theta, phi and four wheel hops; vx, vy, r and seven own speeds.
    assert_eq!(derived.equations.kinematics.len(), 10);
    assert_eq!(derived.equations.mass_matrix.len(), 10);
}
