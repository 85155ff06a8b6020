//! Cost of the symbolic engine on a realistic model: the right-hand side of a 14-DOF
//! vehicle (body 6 DOF, 4 wheel-hop, 4 wheel-spin: 28 states, 28 outputs) with
//! saturating tire laws, its 28 x 28 Jacobian with respect to the states, the schedule
//! of all 812 expressions, and the emitted, pretty-printed code.
//!
//! Each measured step starts from a fresh graph (`iter_batched`), as the `model!` macro
//! does. The sizes (temporaries, operations against tree nodes) are printed once.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use model_dsl::{emit, to_pretty_string, ExprId, Graph, Schedule, SymId, SymKind};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// A right-hand side and the states it is differentiated with respect to.
struct Model {
    graph: Graph,
    rhs: Vec<ExprId>,
    states: Vec<SymId>,
}

fn symbols<const N: usize>(g: &mut Graph, names: [&str; N], kind: SymKind) -> [ExprId; N] {
    names.map(|n| g.symbol(n, kind))
}

fn corner_symbols(g: &mut Graph, prefix: &str, kind: SymKind) -> [ExprId; 4] {
    ["fl", "fr", "rl", "rr"].map(|corner| g.symbol(&format!("{prefix}_{corner}"), kind))
}

/// The 14-DOF vehicle: body translations and Euler angles, unsprung heights and wheel
/// spin angles, their speeds; linear springs and dampers, tires that lift off, a
/// tanh-saturated tire law per direction, aerodynamic drag.
fn vehicle() -> Model {
    let mut graph = Graph::new();
    let g = &mut graph;
    let [x, y, z, phi, theta, psi] =
        symbols(g, ["x", "y", "z", "phi", "theta", "psi"], SymKind::Coord);
    let [vx, vy, vz, p, q, r] = symbols(g, ["vx", "vy", "vz", "p", "q", "r"], SymKind::Speed);
    let zu = corner_symbols(g, "zu", SymKind::Coord);
    let spin = corner_symbols(g, "rho", SymKind::Coord);
    let vzu = corner_symbols(g, "vzu", SymKind::Speed);
    let omega = corner_symbols(g, "omega", SymKind::Speed);
    let [m, m_u, ix, iy, iz, i_w, a, b, w, h, k_s, c_s, k_t, r_w, mu, c_x, c_y, drag, grav] =
        symbols(
            g,
            [
                "m", "m_u", "ix", "iy", "iz", "i_w", "a", "b", "w", "h", "k_s", "c_s", "k_t",
                "r_w", "mu", "c_x", "c_y", "drag", "g",
            ],
            SymKind::Param,
        );
    let delta = g.symbol("delta", SymKind::Input);
    let torque = corner_symbols(g, "torque", SymKind::Input);

    let zero = g.int(0);
    let minus_b = g.neg(b);
    let minus_w = g.neg(w);
    let positions = [(a, w), (a, minus_w), (minus_b, w), (minus_b, minus_w)];
    let (sin_phi, cos_phi) = (g.sin(phi), g.cos(phi));
    let (sin_theta, cos_theta) = (g.sin(theta), g.cos(theta));
    let (sin_delta, cos_delta) = (g.sin(delta), g.cos(delta));

    let (mut fx_body, mut fy_body, mut fz_body) = (Vec::new(), Vec::new(), Vec::new());
    let (mut roll, mut pitch, mut yaw) = (Vec::new(), Vec::new(), Vec::new());
    let mut wheel_hop = Vec::new();
    let mut wheel_spin = Vec::new();
    for (i, &(xi, yi)) in positions.iter().enumerate() {
        // Suspension: body point height over the wheel, and its rate.
        let pitch_drop = g.mul(&[xi, sin_theta]);
        let roll_rise = g.mul(&[yi, sin_phi, cos_theta]);
        let body_point = g.add(&[z, roll_rise]);
        let body_point = g.sub(body_point, pitch_drop);
        let deflection = g.sub(body_point, zu[i]);
        let pitch_rate = g.mul(&[xi, q, cos_theta]);
        let roll_rate = g.mul(&[yi, p, cos_phi]);
        let point_rate = g.add(&[vz, roll_rate]);
        let point_rate = g.sub(point_rate, pitch_rate);
        let deflection_rate = g.sub(point_rate, vzu[i]);
        let spring = g.mul2(k_s, deflection);
        let damper = g.mul2(c_s, deflection_rate);
        let suspension = g.add2(spring, damper);
        let minus_suspension = g.neg(suspension);

        // Tire: normal load with lift-off, slips, saturated forces.
        let tire_compression = g.neg(zu[i]);
        let tire_spring = g.mul2(k_t, tire_compression);
        let fz = g.max(zero, tire_spring);
        let yr = g.mul2(yi, r);
        let xr = g.mul2(xi, r);
        let v_long = g.sub(vx, yr);
        let v_lat = g.add2(vy, xr);
        let steer = if i < 2 { delta } else { zero };
        let heading = g.atan2(v_lat, v_long);
        let slip_angle = g.sub(heading, steer);
        let rolling = g.mul2(r_w, omega[i]);
        let slip_speed = g.sub(rolling, v_long);
        let v_long2 = g.powi(v_long, 2);
        let one = g.int(1);
        let v_floor = g.add2(v_long2, one);
        let v_ref = g.sqrt(v_floor);
        let slip_ratio = g.div(slip_speed, v_ref);
        let grip = g.mul2(mu, fz);
        let cx_slip = g.mul2(c_x, slip_ratio);
        let tanh_x = g.tanh(cx_slip);
        let fx_tire = g.mul2(grip, tanh_x);
        let cy_slip = g.mul2(c_y, slip_angle);
        let tanh_y = g.tanh(cy_slip);
        let grip_y = g.mul2(grip, tanh_y);
        let fy_tire = g.neg(grip_y);

        // Tire forces in the body frame (front wheels steer).
        let (cos_s, sin_s) = if i < 2 {
            (cos_delta, sin_delta)
        } else {
            (g.int(1), zero)
        };
        let fx_a = g.mul2(fx_tire, cos_s);
        let fx_b = g.mul2(fy_tire, sin_s);
        let fx = g.sub(fx_a, fx_b);
        let fy_a = g.mul2(fx_tire, sin_s);
        let fy_b = g.mul2(fy_tire, cos_s);
        let fy = g.add2(fy_a, fy_b);

        fx_body.push(fx);
        fy_body.push(fy);
        fz_body.push(minus_suspension);
        roll.push(g.mul2(yi, minus_suspension));
        let pitch_arm = g.mul2(xi, suspension);
        pitch.push(pitch_arm);
        let yaw_x = g.mul2(xi, fy);
        let yaw_y = g.mul2(yi, fx);
        yaw.push(g.sub(yaw_x, yaw_y));

        let wheel_force = g.sub(suspension, fz);
        let wheel_acc = g.div(wheel_force, m_u);
        wheel_hop.push(g.sub(wheel_acc, grav));
        let reaction = g.mul2(r_w, fx_tire);
        let spin_torque = g.sub(torque[i], reaction);
        wheel_spin.push(g.div(spin_torque, i_w));
    }
    let sum = |g: &mut Graph, terms: &[ExprId]| g.add(terms);
    let (fx, fy, fz) = (sum(g, &fx_body), sum(g, &fy_body), sum(g, &fz_body));
    let (mx, my, mz) = (sum(g, &roll), sum(g, &pitch), sum(g, &yaw));

    // Kinematics: world velocity of the body; Euler rates taken as body rates.
    let mut rhs = Vec::new();
    let (sin_psi, cos_psi) = (g.sin(psi), g.cos(psi));
    let vx_cos = g.mul2(vx, cos_psi);
    let vy_sin = g.mul2(vy, sin_psi);
    let vx_sin = g.mul2(vx, sin_psi);
    let vy_cos = g.mul2(vy, cos_psi);
    rhs.push(g.sub(vx_cos, vy_sin));
    rhs.push(g.add2(vx_sin, vy_cos));
    rhs.push(vz);
    rhs.push(p);
    rhs.push(q);
    rhs.push(r);
    rhs.extend(vzu);
    rhs.extend(omega);

    // Dynamics: body accelerations with drag and the rotating-frame terms.
    let vx2 = g.powi(vx, 2);
    let drag_force = g.mul2(drag, vx2);
    let fx_net = g.sub(fx, drag_force);
    let ax = g.div(fx_net, m);
    let vy_r = g.mul2(vy, r);
    rhs.push(g.add2(ax, vy_r));
    let ay = g.div(fy, m);
    let vx_r = g.mul2(vx, r);
    rhs.push(g.sub(ay, vx_r));
    let az = g.div(fz, m);
    rhs.push(g.sub(az, grav));
    let lateral_arm = g.mul2(h, fy);
    let roll_moment = g.add2(mx, lateral_arm);
    rhs.push(g.div(roll_moment, ix));
    let longitudinal_arm = g.mul2(h, fx);
    let pitch_moment = g.sub(my, longitudinal_arm);
    rhs.push(g.div(pitch_moment, iy));
    rhs.push(g.div(mz, iz));
    rhs.extend(wheel_hop);
    rhs.extend(wheel_spin);

    let state_exprs = [x, y, z, phi, theta, psi]
        .into_iter()
        .chain(zu)
        .chain(spin)
        .chain([vx, vy, vz, p, q, r])
        .chain(vzu)
        .chain(omega);
    let states = state_exprs
        .map(|e| g.as_symbol(e).expect("a state symbol"))
        .collect();
    Model { graph, rhs, states }
}

/// The right-hand side followed by its Jacobian, row-major.
fn with_jacobian(model: &mut Model) -> Vec<ExprId> {
    let jacobian = model.graph.jacobian(&model.rhs, &model.states);
    let mut outputs = model.rhs.clone();
    outputs.extend(jacobian.into_iter().flatten());
    outputs
}

/// The tokens computing `schedule` into `out[i]`, reading symbols from `p`.
fn emit_code(graph: &Graph, schedule: &Schedule) -> TokenStream {
    let symbol = |s: SymId| {
        let name = Ident::new(&graph.symbol_info(s).name, Span::call_site());
        quote!(p.#name)
    };
    let output = |i: usize, _: &model_dsl::Output, value: TokenStream| {
        let i = Literal::usize_unsuffixed(i);
        quote!(out[#i] = #value;)
    };
    emit(schedule, &quote!(::vehicle::math), symbol, output)
}

/// A model with its Jacobian scheduled.
fn scheduled() -> (Model, Schedule) {
    let mut model = vehicle();
    let outputs = with_jacobian(&mut model);
    let schedule = Schedule::from_roots(&model.graph, &outputs);
    (model, schedule)
}

fn print_sizes() {
    let mut model = vehicle();
    let outputs = with_jacobian(&mut model);
    let g = &model.graph;
    let nonzero = outputs.iter().filter(|&&e| !g.is_zero(e)).count();
    let tree_nodes: u64 = outputs
        .iter()
        .fold(0u64, |sum, &e| sum.saturating_add(g.tree_size(e)));
    let rhs_tree: u64 = model.rhs.iter().map(|&e| g.tree_size(e)).sum();
    let rhs_schedule = Schedule::from_roots(g, &model.rhs);
    let schedule = Schedule::from_roots(g, &outputs);
    let code = to_pretty_string(&emit_code(g, &schedule)).expect("valid Rust");
    eprintln!(
        "vehicle: {} states, {} outputs ({nonzero} nonzero), {} graph nodes",
        model.states.len(),
        outputs.len(),
        g.len()
    );
    eprintln!(
        "  rhs only:     {} temporaries, {}; trees {rhs_tree} nodes",
        rhs_schedule.temporaries().len(),
        rhs_schedule.op_count()
    );
    eprintln!(
        "  rhs+jacobian: {} temporaries, {}; trees {tree_nodes} nodes; code {} lines",
        schedule.temporaries().len(),
        schedule.op_count(),
        code.lines().count()
    );
}

fn engine(c: &mut Criterion) {
    print_sizes();
    c.bench_function("build rhs", |bench| bench.iter_with_large_drop(vehicle));
    c.bench_function("jacobian 28x28", |bench| {
        bench.iter_batched(
            vehicle,
            |mut model| {
                let outputs = with_jacobian(&mut model);
                (model, outputs)
            },
            BatchSize::SmallInput,
        )
    });
    c.bench_function("jacobian 28x28 + schedule", |bench| {
        bench.iter_batched(
            vehicle,
            |mut model| {
                let outputs = with_jacobian(&mut model);
                let schedule = Schedule::from_roots(&model.graph, &outputs);
                (model, schedule)
            },
            BatchSize::SmallInput,
        )
    });
    c.bench_function("schedule", |bench| {
        bench.iter_batched_ref(
            || {
                let mut model = vehicle();
                let outputs = with_jacobian(&mut model);
                (model, outputs)
            },
            |(model, outputs)| Schedule::from_roots(&model.graph, outputs),
            BatchSize::SmallInput,
        )
    });
    c.bench_function("emit tokens", |bench| {
        bench.iter_batched_ref(
            scheduled,
            |(model, schedule)| emit_code(&model.graph, schedule),
            BatchSize::SmallInput,
        )
    });
    c.bench_function("pretty-print", |bench| {
        bench.iter_batched_ref(
            || {
                let (model, schedule) = scheduled();
                emit_code(&model.graph, &schedule)
            },
            |tokens| to_pretty_string(black_box(tokens)),
            BatchSize::SmallInput,
        )
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = engine
}
criterion_main!(benches);
