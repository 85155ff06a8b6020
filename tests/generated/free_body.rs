//! The `free` frame at run time: a torque-free box with a full inertia tensor conserves
//! its angular momentum in the ground frame and its kinetic energy to the integrator's
//! tolerance; it moves exactly as the same box declared with Euler-angle coordinates
//! (`rotate: [z(yaw), y(pitch), x(roll)]`); the 7-DOF ride body on a free frame, with
//! exact rotations, agrees with the small-angle `Ride7` in the linear range; and a run
//! at the kinematic singularity (90° pitch) stops as diverged.

use vehicle::integrate::{simulate, DormandPrince54, IntegrationError, Rk4, Span, Tolerances};
use vehicle::nalgebra::{Matrix3, Rotation3, SVector, Vector3};
use vehicle::sim::{describe_stop, run, Method, Recorder, RunEnd, RunSpec, SampleRef, Stops};
use vehicle::Model;

use crate::models::Ride7;

mod declared {
    include!("../models/free_box.rs");
    include!("../models/free_ride7.rs");
}
use declared::{EulerBox, FreeBox, FreeRide7};

/// The box's inertia tensor in its frame, from the model's parameters.
fn inertia(model: &FreeBox) -> Matrix3<f64> {
    let p = model.params();
    Matrix3::new(
        p.ixx, -p.ixy, -p.ixz, //
        -p.ixy, p.iyy, -p.iyz, //
        -p.ixz, -p.iyz, p.izz,
    )
}

/// `R = Rz(yaw) Ry(pitch) Rx(roll)`, frame to ground.
fn rotation(roll: f64, pitch: f64, yaw: f64) -> Matrix3<f64> {
    *Rotation3::from_euler_angles(roll, pitch, yaw).matrix()
}

fn orientation(x: &SVector<f64, 12>) -> Matrix3<f64> {
    rotation(
        x[FreeBox::IDX_ROLL],
        x[FreeBox::IDX_PITCH],
        x[FreeBox::IDX_YAW],
    )
}

fn body_rates(x: &SVector<f64, 12>) -> Vector3<f64> {
    Vector3::new(x[FreeBox::IDX_P], x[FreeBox::IDX_Q], x[FreeBox::IDX_R])
}

fn body_velocity(x: &SVector<f64, 12>) -> Vector3<f64> {
    Vector3::new(x[FreeBox::IDX_U], x[FreeBox::IDX_V], x[FreeBox::IDX_W])
}

/// Angular momentum about the mass centre in ground axes, `R I ω`, and kinetic energy.
fn momentum_and_energy(model: &FreeBox, x: &SVector<f64, 12>) -> (Vector3<f64>, f64) {
    let (i, omega, v) = (inertia(model), body_rates(x), body_velocity(x));
    let momentum = orientation(x) * i * omega;
    let energy = 0.5 * model.params().m * v.norm_squared() + 0.5 * omega.dot(&(i * omega));
    (momentum, energy)
}

/// A tumbling start: rates about no principal axis, the origin moving.
fn tumbling_start() -> SVector<f64, 12> {
    let mut x = SVector::<f64, 12>::zeros();
    for (index, value) in [
        (FreeBox::IDX_ROLL, 0.2),
        (FreeBox::IDX_PITCH, -0.3),
        (FreeBox::IDX_YAW, 0.5),
        (FreeBox::IDX_U, 0.3),
        (FreeBox::IDX_V, -0.2),
        (FreeBox::IDX_W, 0.1),
        (FreeBox::IDX_P, 0.4),
        (FreeBox::IDX_Q, 0.3),
        (FreeBox::IDX_R, 2.0),
    ] {
        x[index] = value;
    }
    x
}

/// The largest relative drift of `|R I ω|`'s vector and of the kinetic energy over a
/// 20 s run of the box with `integrator`, and the range of the body rate `p` (to show
/// that the box tumbles).
fn conservation_drift<G: vehicle::integrate::Integrator<12>>(
    integrator: &mut G,
) -> (f64, f64, f64) {
    let model = FreeBox::default();
    let x0 = tumbling_start();
    let (l0, e0) = momentum_and_energy(&model, &x0);
    let (mut momentum_drift, mut energy_drift) = (0.0_f64, 0.0_f64);
    let (mut p_min, mut p_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let span = Span {
        t0: 0.0,
        t1: 20.0,
        sample_interval: 0.01,
    };
    let mut no_inputs = |_: f64, _: &SVector<f64, 12>| SVector::<f64, 0>::zeros();
    simulate(
        integrator,
        &model,
        &mut no_inputs,
        x0,
        &span,
        |_, _| false,
        |_, x, _| {
            let (l, e) = momentum_and_energy(&model, x);
            momentum_drift = momentum_drift.max((l - l0).norm() / l0.norm());
            energy_drift = energy_drift.max((e - e0).abs() / e0);
            p_min = p_min.min(x[FreeBox::IDX_P]);
            p_max = p_max.max(x[FreeBox::IDX_P]);
        },
    )
    .expect("the box stays finite");
    (momentum_drift, energy_drift, p_max - p_min)
}

#[test]
fn torque_free_box_conserves_ground_angular_momentum_and_energy() {
    // DP5(4) at rtol 1e-10 holds each step's local error to ~1e-10 relative; over the
    // ~2000 steps of 20 s the errors do not add up coherently, and the drift measures
    // 6e-11 (momentum) and 4e-11 (energy). The bound leaves a factor of 15.
    let mut dopri = DormandPrince54::new(Tolerances::new(1e-10, 1e-12));
    let (momentum, energy, p_range) = conservation_drift(&mut dopri);
    assert!(
        p_range > 0.3,
        "the box tumbles: p ranges over {p_range} rad/s"
    );
    assert!(momentum < 1e-9, "DP5 momentum drift {momentum}");
    assert!(energy < 1e-9, "DP5 energy drift {energy}");
    // RK4 at a fixed step: the drift is its truncation error (1e-9 and 1e-11 measured at
    // 5 ms), of at least fourth order in the step: halving it divides the drift by 16
    // or more.
    let (momentum_coarse, energy_coarse, _) = conservation_drift(&mut Rk4::new(0.01));
    let (momentum_fine, energy_fine, _) = conservation_drift(&mut Rk4::new(0.005));
    assert!(momentum_fine < 5e-9, "RK4 momentum drift {momentum_fine}");
    assert!(energy_fine < 5e-9, "RK4 energy drift {energy_fine}");
    for (coarse, fine, what) in [
        (momentum_coarse, momentum_fine, "momentum"),
        (energy_coarse, energy_fine, "energy"),
    ] {
        let order = (coarse / fine).log2();
        assert!(
            order > 3.8,
            "RK4 {what} drift {coarse} at 0.01 s, {fine} at 0.005 s: order {order}"
        );
    }
}

#[test]
fn free_box_derives_eulers_equations() {
    // ω̇ = I⁻¹(−ω × Iω), v̇ = −ω × v in body axes, at several states.
    let model = FreeBox::default();
    let i = inertia(&model);
    let i_inv = i.try_inverse().expect("a positive definite inertia");
    let u = SVector::<f64, 0>::zeros();
    for k in 0..5 {
        let mut x = tumbling_start();
        x[FreeBox::IDX_P] += 0.3 * k as f64;
        x[FreeBox::IDX_PITCH] += 0.2 * k as f64;
        let rates = model.rhs(0.0, &x, &u);
        let (omega, v) = (body_rates(&x), body_velocity(&x));
        let omega_dot = i_inv * (-omega.cross(&(i * omega)));
        let v_dot = -omega.cross(&v);
        for (index, expected) in [
            (FreeBox::IDX_P, omega_dot[0]),
            (FreeBox::IDX_Q, omega_dot[1]),
            (FreeBox::IDX_R, omega_dot[2]),
            (FreeBox::IDX_U, v_dot[0]),
            (FreeBox::IDX_V, v_dot[1]),
            (FreeBox::IDX_W, v_dot[2]),
        ] {
            assert!(
                (rates[index] - expected).abs() < 1e-12,
                "state {}: {} vs {expected}",
                FreeBox::STATE_NAMES[index],
                rates[index]
            );
        }
    }
}

/// The Euler-angle box's state equivalent to the free box's state `x`: the same
/// coordinates, the ground velocity `R v` and the Euler rates of `ω`.
fn euler_state(x: &SVector<f64, 12>) -> SVector<f64, 12> {
    let (roll, pitch) = (x[FreeBox::IDX_ROLL], x[FreeBox::IDX_PITCH]);
    let (p, q, r) = (x[FreeBox::IDX_P], x[FreeBox::IDX_Q], x[FreeBox::IDX_R]);
    let velocity = orientation(x) * body_velocity(x);
    let lateral = q * roll.sin() + r * roll.cos();
    let mut e = SVector::<f64, 12>::zeros();
    for (index, value) in [
        (EulerBox::IDX_X, x[FreeBox::IDX_X]),
        (EulerBox::IDX_Y, x[FreeBox::IDX_Y]),
        (EulerBox::IDX_Z, x[FreeBox::IDX_Z]),
        (EulerBox::IDX_ROLL, roll),
        (EulerBox::IDX_PITCH, pitch),
        (EulerBox::IDX_YAW, x[FreeBox::IDX_YAW]),
        (EulerBox::IDX_X_DOT, velocity[0]),
        (EulerBox::IDX_Y_DOT, velocity[1]),
        (EulerBox::IDX_Z_DOT, velocity[2]),
        (EulerBox::IDX_ROLL_DOT, p + lateral * pitch.tan()),
        (EulerBox::IDX_PITCH_DOT, q * roll.cos() - r * roll.sin()),
        (EulerBox::IDX_YAW_DOT, lateral / pitch.cos()),
    ] {
        e[index] = value;
    }
    e
}

/// Samples of a 5 s run at 0.05 s, at DP5(4) rtol 1e-11.
fn samples<M: Model<12, 0, 0>>(model: &M, x0: SVector<f64, 12>) -> Vec<SVector<f64, 12>> {
    let span = Span {
        t0: 0.0,
        t1: 5.0,
        sample_interval: 0.05,
    };
    let mut out = Vec::new();
    let mut no_inputs = |_: f64, _: &SVector<f64, 12>| SVector::<f64, 0>::zeros();
    simulate(
        &mut DormandPrince54::new(Tolerances::new(1e-11, 1e-13)),
        model,
        &mut no_inputs,
        x0,
        &span,
        |_, _| false,
        |_, x, _| out.push(*x),
    )
    .expect("the box stays finite");
    out
}

#[test]
fn free_box_moves_as_the_euler_angle_box() {
    let x0 = tumbling_start();
    let free = samples(&FreeBox::default(), x0);
    let euler = samples(&EulerBox::default(), euler_state(&x0));
    assert_eq!(free.len(), euler.len());
    let mut worst = 0.0_f64;
    for (f, e) in free.iter().zip(&euler) {
        // the same motion: origin position, orientation and the same state in the other
        // form (the rates mapped as at the start)
        let mapped = euler_state(f);
        worst = worst.max((mapped - e).amax());
        let r_euler = rotation(
            e[EulerBox::IDX_ROLL],
            e[EulerBox::IDX_PITCH],
            e[EulerBox::IDX_YAW],
        );
        worst = worst.max((orientation(f) - r_euler).amax());
    }
    // Each run is held to ~1e-11 relative per step; the two differ by 5e-12 measured
    // (the integration errors of two different state equations of one motion).
    assert!(worst < 1e-9, "largest difference {worst}");
}

/// The heave, pitch and roll histories (1 ms samples over 3 s) of `Ride7` and
/// `FreeRide7` released from heave `scale · 1 cm`, pitch and roll `scale · 0.01 rad`.
fn ride_histories(scale: f64) -> [(Vec<f64>, Vec<f64>); 3] {
    let span = Span {
        t0: 0.0,
        t1: 3.0,
        sample_interval: 0.001,
    };
    let tolerances = Tolerances::new(1e-10, 1e-13);
    let mut small = SVector::<f64, 14>::zeros();
    small[Ride7::IDX_ZS] = 0.01 * scale;
    small[Ride7::IDX_THETA] = 0.01 * scale;
    small[Ride7::IDX_PHI] = 0.01 * scale;
    let mut free = SVector::<f64, 20>::zeros();
    free[FreeRide7::IDX_ZS] = 0.01 * scale;
    free[FreeRide7::IDX_THETA] = 0.01 * scale;
    free[FreeRide7::IDX_PHI] = 0.01 * scale;
    let mut histories: [(Vec<f64>, Vec<f64>); 3] = Default::default();
    let mut flat = |_: f64, _: &SVector<f64, 14>| SVector::<f64, 4>::zeros();
    simulate(
        &mut DormandPrince54::new(tolerances),
        &Ride7::default(),
        &mut flat,
        small,
        &span,
        |_, _| false,
        |_, x, _| {
            for (k, index) in [Ride7::IDX_ZS, Ride7::IDX_THETA, Ride7::IDX_PHI]
                .into_iter()
                .enumerate()
            {
                histories[k].0.push(x[index]);
            }
        },
    )
    .expect("Ride7 stays finite");
    let mut flat = |_: f64, _: &SVector<f64, 20>| SVector::<f64, 4>::zeros();
    simulate(
        &mut DormandPrince54::new(tolerances),
        &FreeRide7::default(),
        &mut flat,
        free,
        &span,
        |_, _| false,
        |_, x, _| {
            for (k, index) in [FreeRide7::IDX_ZS, FreeRide7::IDX_THETA, FreeRide7::IDX_PHI]
                .into_iter()
                .enumerate()
            {
                histories[k].1.push(x[index]);
            }
        },
    )
    .expect("FreeRide7 stays finite");
    histories
}

/// The largest difference of each history pair relative to the small-angle history's
/// peak.
fn relative_differences(scale: f64) -> [f64; 3] {
    ride_histories(scale).map(|(small, free)| {
        let peak = small.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let difference = small
            .iter()
            .zip(&free)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        difference / peak
    })
}

#[test]
fn free_ride_body_agrees_with_the_small_angle_ride_model_in_the_linear_range() {
    // The two models share their linearisation, and their difference starts at third
    // order in the release ε: the exact corner heights `z − x sin θ + y cos θ sin φ`
    // and `z − x cos φ sin θ + y sin φ` have no quadratic terms, and every quadratic
    // term of the exact dynamics and of the Euler-rate kinematics (gyroscopic ω × Iω,
    // the Coriolis terms of the body-fixed speeds, r tan θ in the roll rate) multiplies
    // surge, sway or yaw, which the linear response does not excite. So the responses
    // differ by a fraction of order ε² of their peaks (1e-5 to 3e-5 measured at
    // ε = 0.01), and halving the release divides that fraction by four, which a first-
    // or second-order difference between the models would not do.
    let at_full = relative_differences(1.0);
    let at_half = relative_differences(0.5);
    for (k, what) in ["heave", "pitch", "roll"].into_iter().enumerate() {
        assert!(at_full[k] < 1e-4, "{what}: {} of the peak", at_full[k]);
        let ratio = at_full[k] / at_half[k];
        assert!(
            (3.5..4.5).contains(&ratio),
            "{what}: {} at full, {} at half the release: ratio {ratio}",
            at_full[k],
            at_half[k]
        );
    }
}

/// A recorder that keeps nothing (the singularity tests look at how the run ends).
struct Discard;

impl Recorder<12, 0, 0> for Discard {
    fn record(&mut self, _: &SampleRef<'_, 12, 0, 0>) -> std::io::Result<()> {
        Ok(())
    }
}

/// The box released at `pitch` with body rates `q` and `r`, run for 2 s by the generic
/// runner with `method`.
fn run_box_from_pitch(pitch: f64, q: f64, r: f64, method: Method) -> RunEnd<12> {
    let mut x = SVector::<f64, 12>::zeros();
    x[FreeBox::IDX_PITCH] = pitch;
    x[FreeBox::IDX_Q] = q;
    x[FreeBox::IDX_R] = r;
    let spec = RunSpec {
        method,
        duration_s: 2.0,
        sample_s: 0.01,
    };
    let mut no_inputs = |_: f64, _: &SVector<f64, 12>| SVector::<f64, 0>::zeros();
    run(
        &FreeBox::default(),
        &mut no_inputs,
        x,
        &spec,
        Stops::default(),
        &mut Discard,
    )
    .expect("a valid run spec")
    .end
}

#[test]
fn a_run_at_the_pitch_singularity_stops_as_diverged() {
    use core::f64::consts::FRAC_PI_2;
    let dopri = Method::DormandPrince54 {
        rtol: 1e-8,
        atol: 1e-10,
    };
    for pitch in [FRAC_PI_2, -FRAC_PI_2] {
        // the adaptive method cannot take a step: the stop names the state, pitch ±90°
        let RunEnd::Diverged(error) = run_box_from_pitch(pitch, 1.0, 0.5, dopri) else {
            panic!("DP5 at pitch {pitch} ran on");
        };
        let message = describe_stop::<FreeBox, 12, 0, 0>(&error);
        let expected = format!("pitch={:.6}", pitch);
        assert!(message.contains(&expected), "{message}");
        assert!(message.contains("at t = 0 s"), "{message}");
        // the fixed step stops after one step, its state non-finite; the stop names
        // the last finite state, pitch ±90° at t = 0
        let end = run_box_from_pitch(pitch, 1.0, 0.5, Method::Rk4 { dt: 1e-3 });
        let RunEnd::Diverged(error @ IntegrationError::NonFiniteState { t, .. }) = end else {
            panic!("RK4 at pitch {pitch}: {end:?}");
        };
        assert!(t <= 1e-3, "RK4 at pitch {pitch} stopped at {t}");
        let message = describe_stop::<FreeBox, 12, 0, 0>(&error);
        assert!(
            message.contains("the last finite state, at t = 0 s"),
            "{message}"
        );
        assert!(message.contains(&expected), "{message}");
    }
    // Passing near it is motion like any other: released at 86° pitching up, with some
    // yaw rate, the box passes near 90° and the run completes.
    for method in [dopri, Method::Rk4 { dt: 1e-3 }] {
        let end = run_box_from_pitch(1.5, 1.0, 0.2, method);
        assert!(
            matches!(end, RunEnd::Completed { .. }),
            "{method:?}: {end:?}"
        );
    }
}
