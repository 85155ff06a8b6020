//! Schedules of larger expressions: sharing pays (the lateral force and yaw moment of
//! four tires and their Jacobian cost far fewer operations as a schedule than as the
//! trees a naive printer writes), the same model gives the same schedule, deep
//! expressions are cut into temporaries; half-integer and reciprocal powers reuse square
//! roots and reciprocals.

use model_dsl::cse::MAX_INLINE_DEPTH;
use model_dsl::{emit, ExprId, Graph, Lowered, Schedule, SymId, SymKind};
use quote::quote;

/// `(lateral force, yaw moment)` of four corners with a saturating tire law:
/// `slip = atan((vy + x r) / (vx - y r)) - steer`, `fz = fz0 ± k vx r` (load transfer),
/// `force = mu fz tanh(c slip / (mu fz))`.
fn four_tires(g: &mut Graph) -> (ExprId, ExprId) {
    let [vx, vy, r] = ["vx", "vy", "r"].map(|n| g.symbol(n, SymKind::Speed));
    let delta = g.symbol("delta", SymKind::Input);
    let [mu, c, fz0, k, a, b, w] =
        ["mu", "c", "fz0", "k", "a", "b", "w"].map(|n| g.symbol(n, SymKind::Param));
    let zero = g.int(0);
    let minus_b = g.neg(b);
    let minus_w = g.neg(w);
    let corners = [
        (a, w, delta),
        (a, minus_w, delta),
        (minus_b, w, zero),
        (minus_b, minus_w, zero),
    ];
    let transfer = g.mul(&[k, vx, r]);
    let (mut forces, mut moments) = (Vec::new(), Vec::new());
    for (x, y, steer) in corners {
        let xr = g.mul2(x, r);
        let yr = g.mul2(y, r);
        let lateral = g.add2(vy, xr);
        let longitudinal = g.sub(vx, yr);
        let ratio = g.div(lateral, longitudinal);
        let angle = g.atan(ratio);
        let slip = g.sub(angle, steer);
        let side_transfer = g.mul2(y, transfer);
        let scaled_transfer = g.div(side_transfer, w);
        let fz = g.add2(fz0, scaled_transfer);
        let peak = g.mul2(mu, fz);
        let stiffness_slip = g.mul2(c, slip);
        let normalised = g.div(stiffness_slip, peak);
        let saturation = g.tanh(normalised);
        let force = g.mul2(peak, saturation);
        let cos = g.cos(steer);
        let sin = g.sin(steer);
        let fy = g.mul2(force, cos);
        let arm_x = g.mul2(x, fy);
        let fx_like = g.mul2(force, sin);
        let arm_y = g.mul2(y, fx_like);
        forces.push(fy);
        moments.push(g.sub(arm_x, arm_y));
    }
    (g.add(&forces), g.add(&moments))
}

/// The forces, moments and their Jacobian with respect to six symbols.
fn four_tires_with_jacobian(g: &mut Graph) -> Vec<ExprId> {
    let (fy, mz) = four_tires(g);
    let wrt: Vec<SymId> = ["vx", "vy", "r", "delta", "mu", "c"]
        .map(|n| g.find_symbol(n).expect("declared"))
        .to_vec();
    let jacobian = g.jacobian(&[fy, mz], &wrt);
    let mut roots = vec![fy, mz];
    roots.extend(jacobian.into_iter().flatten());
    roots
}

#[test]
fn jacobian_of_four_tires_schedules_into_a_fraction_of_the_tree() {
    let mut g = Graph::new();
    let roots = four_tires_with_jacobian(&mut g);
    let schedule = Schedule::from_roots(&g, &roots);
    let ops = schedule.op_count();
    let tree_nodes: u64 = roots.iter().map(|&r| g.tree_size(r)).sum();
    // Measured; a change here is a change of the canonical forms or of the scheduler.
    assert_eq!(roots.len(), 14);
    assert_eq!(schedule.temporaries().len(), 41);
    assert_eq!(
        ops.to_string(),
        "632 ops: 116 add/sub, 492 mul, 9 div, 5 neg, 0 select, 10 calls \
         (atan 4, cos 1, sin 1, tanh 4)"
    );
    assert_eq!(tree_nodes, 6778);
    assert!(10 * ops.total() < tree_nodes, "sharing saves at least 90%");
    assert_eq!(
        ops.calls["tanh"], 4,
        "one tanh per tire, shared by all 14 outputs"
    );
}

#[test]
fn the_same_model_gives_the_same_schedule_and_names() {
    let build = || {
        let mut g = Graph::new();
        let roots = four_tires_with_jacobian(&mut g);
        Schedule::from_roots(&g, &roots)
    };
    let (first, second) = (build(), build());
    assert_eq!(first, second);
    let names: Vec<&str> = first.temporaries()[..4]
        .iter()
        .map(|t| t.name.as_str())
        .collect();
    assert_eq!(names, ["t0", "t1_inv", "t2", "t3"]);
}

#[test]
fn deep_chains_are_cut_into_temporaries() {
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let mut chain = x;
    for _ in 0..10_000 {
        chain = g.sin(chain);
    }
    let schedule = Schedule::from_roots(&g, &[chain]);
    assert_eq!(
        schedule.temporaries().len(),
        10_000 / (MAX_INLINE_DEPTH as usize + 1),
        "sin(...) of 12 inlined levels, then a name"
    );
    assert!(matches!(schedule.temporaries()[0].value, Lowered::Call(..)));
    let value = schedule.eval(|_| 0.5);
    assert_eq!(g.disagreement(&[chain], |_| 0.5, &value), None);
    let code = emit(
        &schedule,
        &quote!(m),
        |_| quote!(x),
        |_, _, v| quote!(out = #v;),
    );
    assert!(model_dsl::to_pretty_string(&code).is_ok());
}

/// At `x = 1.7`, `y = 0.6`: `schedule` (of `roots`) evaluates like the graph to
/// rounding and within 4 ulp of `exact`.
#[track_caller]
fn assert_evaluates_to(g: &Graph, schedule: &Schedule, roots: &[ExprId], exact: &[f64]) {
    let value_of = |s: SymId| {
        if g.symbol_info(s).name == "x" {
            1.7
        } else {
            0.6
        }
    };
    let scheduled = schedule.eval(value_of);
    assert_eq!(g.disagreement(roots, value_of, &scheduled), None);
    for (value, exact) in scheduled.iter().zip(exact) {
        assert!(
            (value - exact).abs() <= 4.0 * f64::EPSILON * exact,
            "{value} vs {exact}"
        );
    }
}

#[test]
fn half_integer_powers_reuse_the_square_root_instead_of_pow() {
    let mut g = Graph::new();
    let [x, y] = ["x", "y"].map(|n| g.symbol(n, SymKind::Coord));
    let base = g.add2(x, y);
    let root = g.sqrt(base);
    let three_halves = g.constant(1.5);
    let power = g.pow(base, three_halves);
    let minus_three_halves = g.constant(-1.5);
    let inverse_power = g.pow(base, minus_three_halves);
    let roots = [root, power, inverse_power];
    let schedule = Schedule::from_roots(&g, &roots);
    let counts = schedule.op_count();
    assert_eq!(counts.calls.get("pow"), None, "{counts}");
    assert_eq!(
        counts.calls.get("sqrt"),
        Some(&1),
        "one square root: {counts}"
    );
    let exact = [2.3f64.sqrt(), 2.3f64.powf(1.5), 2.3f64.powf(-1.5)];
    assert_evaluates_to(&g, &schedule, &roots, &exact);
}

#[test]
fn reciprocal_powers_reuse_the_reciprocal_instead_of_dividing_again() {
    let mut g = Graph::new();
    let [x, y] = ["x", "y"].map(|n| g.symbol(n, SymKind::Coord));
    let base = g.add2(x, y);
    let powers: Vec<ExprId> = [-1, -2, -3].map(|n| g.powi(base, n)).into();
    let scaled = g.mul2(y, powers[2]);
    let roots = [powers[0], powers[1], scaled];
    let schedule = Schedule::from_roots(&g, &roots);
    let counts = schedule.op_count();
    assert_eq!(
        counts.divs, 1,
        "one division for x^-1, x^-2, x^-3: {counts}"
    );
    let exact = [1.0 / 2.3, 1.0 / (2.3f64 * 2.3), 0.6 / (2.3f64 * 2.3 * 2.3)];
    assert_evaluates_to(&g, &schedule, &roots, &exact);
    // without x^-1 among the roots, x^-2 keeps its single division
    let alone = Schedule::from_roots(&g, &[powers[1]]);
    assert_eq!(alone.op_count().divs, 1);
    assert_evaluates_to(&g, &alone, &[powers[1]], &exact[1..2]);
}

#[test]
fn reciprocal_roots_reuse_the_square_root_and_each_other() {
    let mut g = Graph::new();
    let [x, y] = ["x", "y"].map(|n| g.symbol(n, SymKind::Coord));
    let base = g.add2(x, y);
    let half = g.num(model_dsl::Num::rational(1, 2));
    let [minus_half, minus_three_halves] =
        [(-1, 2), (-3, 2)].map(|(n, d)| g.num(model_dsl::Num::rational(n, d)));
    let root = g.pow(base, half);
    let reciprocal_root = g.pow(base, minus_half);
    let derivative = g.pow(base, minus_three_halves);
    let roots = [root, reciprocal_root, derivative];
    let counts = Schedule::from_roots(&g, &roots).op_count();
    assert_eq!(
        (counts.calls.get("sqrt").copied(), counts.divs, counts.muls),
        (Some(1), 1, 2),
        "sqrt(x), 1/sqrt(x) and x^(-3/2) from one root and one division: {counts}"
    );
    let schedule = Schedule::from_roots(&g, &roots);
    let r = 1.0 / 2.3f64.sqrt();
    assert_evaluates_to(&g, &schedule, &roots, &[2.3f64.sqrt(), r, r * r * r]);
}
