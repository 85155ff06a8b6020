//! The generic run path on a small model declared here: a run agrees with an
//! independent integration of the same equations, the CSV carries the model's names
//! and units with noise-free times, table inputs interpolate and hold, the static
//! equilibrium is the one the springs and gravity give, the memory recorder stays
//! bounded, and the modal table lists every eigenvalue once.

use std::sync::atomic::AtomicBool;

use vehicle::integrate::rk4_step;
use vehicle::nalgebra::{SMatrix, SVector, Vector1};
use vehicle::sim::{
    csv_header, equilibrium, modal_table, modes, run, CsvRecorder, EquilibriumError,
    EquilibriumTolerance, InputTable, InputTableError, MemoryRecorder, Method, ModeKind, RunEnd,
    RunSpec, StateSpace, Stops,
};
use vehicle::Model;

vehicle::model! {
    /// Two-mass quarter car on a road input, with gravity.
    pub QuarterCar {
        param ms: kg = 400.0;
        param mu: kg = 40.0;
        param ks: N/m = 2.0e4;
        param cs: N*s/m = 1.5e3;
        param kt: N/m = 2.0e5;
        param g: m/s^2 = 9.81;
        /// Road height under the tire.
        input zr: m;
        coord zs: m;
        coord zu: m;
        gravity g;
        body sprung in ground { mass: ms, at: [0, 0, zs] }
        body wheel in ground { mass: mu, at: [0, 0, zu] }
        spring suspension { k: ks, stretch: zs - zu }
        damper suspension_damper { c: cs, stretch: zs - zu }
        spring tire { k: kt, stretch: zu - zr }
        /// Body vertical acceleration.
        output body_accel = der(zs_dot);
        /// Tire deflection.
        output tire_deflection = zu - zr;
    }
}

/// The quarter car's equations written out by hand: x = (zs, zu, zs_dot, zu_dot).
fn by_hand(x: &SVector<f64, 4>, zr: f64) -> SVector<f64, 4> {
    let p = QuarterCarParams::default();
    let suspension = p.ks * (x[0] - x[1]) + p.cs * (x[2] - x[3]);
    let tire = p.kt * (x[1] - zr);
    SVector::from([
        x[2],
        x[3],
        (-suspension - p.ms * p.g) / p.ms,
        (suspension - tire - p.mu * p.g) / p.mu,
    ])
}

vehicle::model! {
    /// A mass pushed along x by a force: no static equilibrium unless the force is 0.
    pub PushedMass {
        param m: kg = 10.0;
        input push: N;
        coord x: m;
        body mass in ground { mass: m, at: [x, 0, 0] }
        point centre in ground at [x, 0, 0];
        force thrust at centre in ground = [push, 0, 0];
    }
}

struct ByHand<F: Fn(f64) -> f64>(F);

impl<F: Fn(f64) -> f64> vehicle::integrate::Ode<4> for ByHand<F> {
    fn rhs(&self, t: f64, x: &SVector<f64, 4>) -> SVector<f64, 4> {
        by_hand(x, (self.0)(t))
    }
    fn jacobian(&self, _t: f64, _x: &SVector<f64, 4>) -> SMatrix<f64, 4, 4> {
        SMatrix::zeros()
    }
}

fn road(t: f64) -> f64 {
    0.02 * (7.0 * t).sin()
}

#[test]
fn a_run_matches_an_independent_integration() {
    let model = QuarterCar::default();
    assert_eq!(QuarterCar::STATE_NAMES, ["zs", "zu", "zs_dot", "zu_dot"]);
    let x0 = SVector::from([0.01, 0.0, 0.0, 0.0]);
    let spec = RunSpec {
        method: Method::Rk4 { dt: 1e-3 },
        duration_s: 2.0,
        sample_s: 0.01,
    };
    let mut inputs = |t: f64, _x: &SVector<f64, 4>| Vector1::new(road(t));
    let mut recorder = MemoryRecorder::with_capacity(1000);
    let report = run(
        &model,
        &mut inputs,
        x0,
        &spec,
        Stops::default(),
        &mut recorder,
    )
    .unwrap();
    assert!(report.completed(), "{:?}", report.end);
    assert_eq!(report.samples, 201);
    assert!((report.steps.largest_s - 1e-3).abs() < 1e-12);
    // the same RK4 on the hand-written equations
    let ode = ByHand(road);
    let mut x = x0;
    for k in 0..2000 {
        x = rk4_step(&ode, f64::from(k) * 1e-3, &x, 1e-3);
    }
    let last = recorder.samples().last().cloned().unwrap();
    assert_eq!(last.time_s, 2.0);
    assert!((last.state - x).amax() < 1e-9, "{} vs {}", last.state, x);
    // the outputs are the model's: body acceleration = zs_ddot of the hand equations
    let accel = by_hand(&last.state, road(2.0))[2];
    assert!((last.outputs[0] - accel).abs() < 1e-9 * accel.abs().max(1.0));
}

#[test]
fn the_csv_has_the_models_names_units_and_clean_times() {
    let header = csv_header::<QuarterCar, 4, 1, 2>();
    assert_eq!(header[0], "time[s]");
    assert_eq!(
        &header[1..5],
        ["zs[m]", "zu[m]", "zs_dot[m/s]", "zu_dot[m/s]"]
    );
    assert_eq!(header[5], "zr[m]");
    assert!(header[6].starts_with("body_accel"), "{}", header[6]);
    assert!(header[7].starts_with("tire_deflection"), "{}", header[7]);

    let model = QuarterCar::default();
    let spec = RunSpec {
        method: Method::DP54_DEFAULT,
        duration_s: 0.37,
        sample_s: 0.05,
    };
    let mut recorder = CsvRecorder::new::<QuarterCar, 4, 1, 2>(Vec::new(), spec.sample_s);
    let report = run(
        &model,
        &mut Vector1::new(0.0),
        SVector::zeros(),
        &spec,
        Stops::default(),
        &mut recorder,
    )
    .unwrap();
    assert!(report.completed());
    let text = String::from_utf8(recorder.into_inner().unwrap()).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], header.join(","));
    let times: Vec<&str> = lines[1..]
        .iter()
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(
        times,
        ["0", "0.05", "0.1", "0.15", "0.2", "0.25", "0.3", "0.35", "0.37"]
    );
    assert!(!text.contains("-0,") && !text.contains(",-0\n"));
    for line in &lines[1..] {
        assert_eq!(line.split(',').count(), header.len());
        assert!(
            line.split(',').all(|field| field.parse::<f64>().is_ok()),
            "{line}"
        );
    }
}

#[test]
fn table_inputs_interpolate_linearly_and_hold_at_the_ends() {
    let csv = "time[s],zr[m]\n0.5,0\n1.5,0.1\n";
    let table =
        InputTable::from_reader::<QuarterCar, _, 4, 2>(csv.as_bytes(), Vector1::new(0.0)).unwrap();
    assert_eq!(table.at_time(0.0)[0], 0.0);
    assert!((table.at_time(1.0)[0] - 0.05).abs() < 1e-15);
    assert_eq!(table.at_time(9.0)[0], 0.1);
    assert_eq!(table.last_time_s(), 1.5);

    let refused = |csv: &str| {
        InputTable::from_reader::<QuarterCar, _, 4, 2>(csv.as_bytes(), Vector1::new(0.0))
            .unwrap_err()
    };
    assert!(matches!(
        refused("time,zq\n0,1\n"),
        InputTableError::UnknownColumn { .. }
    ));
    assert!(refused("time,zq\n0,1\n").to_string().contains("`zr[m]`"));
    assert!(matches!(
        refused("time,zr[mm]\n0,1\n"),
        InputTableError::WrongUnit { .. }
    ));
    assert!(matches!(
        refused("time,zr\n0,1\n0,2\n"),
        InputTableError::TimeNotIncreasing { line: 3, .. }
    ));
    assert!(matches!(
        refused("time,zr\n0,NaN\n"),
        InputTableError::NotANumber { line: 2, .. }
    ));
    assert!(matches!(
        refused("time,zr\n-2,0\n-1,1\n"),
        InputTableError::EndsBeforeStart { .. }
    ));
    assert!(matches!(refused("time,zr\n"), InputTableError::NoRows));
    assert!(matches!(
        refused("t,zr\n0,0\n"),
        InputTableError::NoTimeColumn { .. }
    ));
}

#[test]
fn the_static_equilibrium_balances_gravity_with_the_springs() {
    let model = QuarterCar::default();
    let p = QuarterCarParams::default();
    let x = equilibrium(
        &model,
        &Vector1::new(0.0),
        SVector::zeros(),
        EquilibriumTolerance::default(),
    )
    .unwrap();
    // tire carries both masses, suspension the sprung one
    let zu = -(p.ms + p.mu) * p.g / p.kt;
    let zs = zu - p.ms * p.g / p.ks;
    assert!(
        (x[1] - zu).abs() < 1e-12 && (x[0] - zs).abs() < 1e-12,
        "{x}"
    );
    assert!(x[2].abs() < 1e-12 && x[3].abs() < 1e-12);
    assert!(model.rhs(0.0, &x, &Vector1::new(0.0)).amax() < 1e-9);
}

#[test]
fn a_model_without_an_equilibrium_is_a_clear_bounded_error() {
    let model = PushedMass::default();
    // no force: every position is an equilibrium, and the guess's is kept
    let x = equilibrium(
        &model,
        &Vector1::new(0.0),
        SVector::from([3.0, 0.0]),
        EquilibriumTolerance::default(),
    )
    .unwrap();
    assert_eq!(x, SVector::from([3.0, 0.0]));
    // a constant force: x_dot_dot = push / m never vanishes
    let error = equilibrium(
        &model,
        &Vector1::new(5.0),
        SVector::zeros(),
        EquilibriumTolerance::default(),
    )
    .unwrap_err();
    match &error {
        EquilibriumError::NoConvergence {
            derivative_of,
            residual,
            ..
        } => {
            assert_eq!(*derivative_of, PushedMass::STATE_NAMES[1]);
            assert!((residual - 0.5).abs() < 1e-12, "{residual}");
        }
        other => panic!("{other:?}"),
    }
    assert!(
        error.to_string().contains("give an initial state"),
        "{error}"
    );
}

#[test]
fn the_memory_recorder_thins_a_long_run_into_its_bound() {
    let model = QuarterCar::default();
    let spec = RunSpec {
        method: Method::Rk4 { dt: 1e-3 },
        duration_s: 50.0,
        sample_s: 1e-3,
    };
    let mut recorder = MemoryRecorder::with_capacity(64);
    let report = run(
        &model,
        &mut Vector1::new(0.0),
        SVector::zeros(),
        &spec,
        Stops::default(),
        &mut recorder,
    )
    .unwrap();
    assert_eq!(report.samples, 50_001);
    let kept = recorder.samples();
    assert!(kept.len() <= 65, "{}", kept.len());
    assert!(kept.len() > 32, "{}", kept.len());
    assert_eq!(kept.first().unwrap().time_s, 0.0);
    assert_eq!(kept.last().unwrap().time_s, 50.0);
    // evenly thinned
    let gaps: Vec<f64> = kept.windows(2).map(|w| w[1].time_s - w[0].time_s).collect();
    let stride = recorder.stride() as f64 * 1e-3;
    assert!(gaps[..gaps.len() - 1]
        .iter()
        .all(|gap| (gap - stride).abs() < 1e-9));
}

#[test]
fn a_cancelled_run_stops_and_says_so() {
    let model = QuarterCar::default();
    let spec = RunSpec {
        method: Method::Rk4 { dt: 1e-3 },
        duration_s: 10.0,
        sample_s: 0.01,
    };
    let cancel = AtomicBool::new(true);
    let stops = Stops {
        cancel: Some(&cancel),
        ..Stops::default()
    };
    let mut recorder = MemoryRecorder::with_capacity(10);
    let report = run(
        &model,
        &mut Vector1::new(0.0),
        SVector::zeros(),
        &spec,
        stops,
        &mut recorder,
    )
    .unwrap();
    assert!(
        matches!(report.end, RunEnd::Interrupted { .. }),
        "{:?}",
        report.end
    );
    assert!(report.samples <= 1);
}

#[test]
fn a_bad_spec_is_refused_naming_the_field() {
    let model = QuarterCar::default();
    for (spec, field) in [
        (
            RunSpec {
                method: Method::Rk4 { dt: f64::NAN },
                duration_s: 1.0,
                sample_s: 0.1,
            },
            "dt",
        ),
        (
            RunSpec {
                method: Method::Rk4 { dt: 0.1 },
                duration_s: -1.0,
                sample_s: 0.1,
            },
            "duration_s",
        ),
        (
            RunSpec {
                method: Method::Rk4 { dt: 0.1 },
                duration_s: 1.0,
                sample_s: 0.0,
            },
            "sample_s",
        ),
    ] {
        let mut recorder = MemoryRecorder::with_capacity(10);
        let error = run(
            &model,
            &mut Vector1::new(0.0),
            SVector::zeros(),
            &spec,
            Stops::default(),
            &mut recorder,
        )
        .unwrap_err();
        assert_eq!(error.field, field);
    }
}

#[test]
fn the_modal_table_lists_every_eigenvalue_once() {
    let model = QuarterCar::default();
    let u = Vector1::new(0.0);
    let x = equilibrium(
        &model,
        &u,
        SVector::zeros(),
        EquilibriumTolerance::default(),
    )
    .unwrap();
    let linear = StateSpace::of(&model, &x, &u);
    let found = modes::<QuarterCar, 4, 1, 2>(&linear.a).unwrap();
    let total: usize = found.iter().map(|mode| mode.multiplicity()).sum();
    assert_eq!(total, 4);
    // body bounce and wheel hop: two oscillatory pairs, about 1 Hz and 10 Hz
    assert!(found.iter().all(|mode| mode.kind == ModeKind::Pair));
    let frequencies: Vec<f64> = found
        .iter()
        .filter_map(|m| m.natural_frequency_hz())
        .collect();
    assert!((0.8..1.5).contains(&frequencies[0]), "{frequencies:?}");
    assert!((9.0..13.0).contains(&frequencies[1]), "{frequencies:?}");
    assert_eq!(found[0].dominant_state.map(|s| &s[..2]), Some("zs"));
    let table = modal_table(&found, |_| "-");
    assert!(
        table.starts_with("4 eigenvalues: 0 zero, 0 real, 2 complex pairs"),
        "{table}"
    );
    assert!(!table.contains("NaN"), "{table}");
}

#[test]
fn real_and_zero_modes_have_no_frequency() {
    // ẋ1 = x2 (an integrator), ẋ2 = -3 x2, plus the quarter car's states zeroed out:
    // a Jacobian with a zero and a real eigenvalue and the quarter car's names.
    let mut a = SMatrix::<f64, 4, 4>::zeros();
    a[(0, 2)] = 1.0;
    a[(2, 2)] = -3.0;
    a[(1, 3)] = 1.0;
    a[(3, 1)] = -4.0;
    let found = modes::<QuarterCar, 4, 1, 2>(&a).unwrap();
    let kinds: Vec<ModeKind> = found.iter().map(|mode| mode.kind).collect();
    assert_eq!(kinds, [ModeKind::Zero, ModeKind::Real, ModeKind::Pair]);
    assert_eq!(found[1].natural_frequency_hz(), None);
    assert_eq!(found[1].damping_ratio(), None);
    assert!((found[1].time_constant_s().unwrap() - 1.0 / 3.0).abs() < 1e-12);
    assert_eq!(found[0].natural_frequency_hz(), None);
    assert!((found[2].natural_frequency_hz().unwrap() - 2.0 / std::f64::consts::TAU).abs() < 1e-12);
    let table = modal_table(&found, |_| "-");
    assert!(
        table.starts_with("4 eigenvalues: 1 zero, 1 real, 1 complex pairs"),
        "{table}"
    );
    let mut bad = a;
    bad[(3, 0)] = f64::NAN;
    assert!(modes::<QuarterCar, 4, 1, 2>(&bad).is_err());
}

#[test]
fn extreme_jacobians_end_in_bounded_time() {
    // entries spanning 300 orders of magnitude: the bounded Schur iteration gives modes
    // or an error, never a hang
    let mut a = SMatrix::<f64, 4, 4>::zeros();
    for (k, value) in [1e150, -1e-150, 3e100, -7e-120, 1e-300, 2e200]
        .iter()
        .enumerate()
    {
        a[(k % 4, (k * 3 + 1) % 4)] = *value;
    }
    a[(3, 3)] = -1e100;
    match modes::<QuarterCar, 4, 1, 2>(&a) {
        Ok(found) => assert_eq!(found.iter().map(|m| m.multiplicity()).sum::<usize>(), 4),
        Err(error) => assert!(error.to_string().contains("did not converge"), "{error}"),
    }
}

/// A writer whose disk is full after `room` bytes.
struct FullDisk {
    room: usize,
}

impl std::io::Write for FullDisk {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if buf.len() > self.room {
            return Err(std::io::Error::other("no space left on device"));
        }
        self.room -= buf.len();
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

#[test]
fn a_recorder_that_cannot_write_stops_the_run_with_the_error() {
    let model = QuarterCar::default();
    let spec = RunSpec {
        method: Method::Rk4 { dt: 1e-3 },
        duration_s: 10.0,
        sample_s: 0.01,
    };
    let mut recorder = CsvRecorder::new::<QuarterCar, 4, 1, 2>(FullDisk { room: 2000 }, 0.01);
    let report = run(
        &model,
        &mut Vector1::new(0.0),
        SVector::zeros(),
        &spec,
        Stops::default(),
        &mut recorder,
    )
    .unwrap();
    match &report.end {
        RunEnd::RecorderFailed(error) => assert!(error.to_string().contains("no space")),
        other => panic!("{other:?}"),
    }
    // it stopped at once, not after simulating the remaining 10 s
    assert!(report.samples < 30, "{}", report.samples);
    assert!(
        report.stats.accepted_steps < 300,
        "{}",
        report.stats.accepted_steps
    );
}
