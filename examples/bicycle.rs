//! A planar single-track (bicycle) model declared in the DSL: one body moving in the
//! ground plane with body-fixed speeds `vx, vy, r`, a steered front wheel frame, and
//! linear tires whose slip angles come from the derived contact-point velocities.
//!
//! The program is the model's command line with its handling roles
//! (`vehicle::cli::handling`): `run`, `linearize`, `equilibrium`, `params`, `eom`,
//! `trim` and `test iso4138|iso7401|sine-dwell`. Its tests run held steers at several
//! speeds through the generic run path as one batch and check the steady yaw-rate gain
//! against the textbook `r/δ = u / (L + K u²)` with understeer gradient
//! `K = m (b/C_f − a/C_r) / L`, and check the handling tests against the same formulas
//! and the model's exact linearisation.
//!
//! `cargo run --release --example bicycle -- run --initial given --state vx=20
//! --input delta=0.01 --duration 6 --out out/bicycle.csv --plot r,vy`
//!
//! `cargo run --release --example bicycle -- test iso4138 --out out/bicycle-iso4138.csv`

use std::process::ExitCode;

use vehicle::handling::{Handling, Roles, Signal, Steer, SteerRatio};

include!("../tests/models/bicycle.rs");

/// The handling roles: the road-wheel steer, `vx`, the CG's lateral acceleration, the
/// yaw rate, the sideslip and the rear drive force.
impl Handling<6, 2, 2> for Bicycle {
    const ROLES: Roles = Roles {
        steer: Steer {
            input: Bicycle::IN_DELTA,
            ratio: SteerRatio::Fixed(1.0),
        },
        speed: Bicycle::IDX_VX,
        lateral_accel: Signal::Output(Bicycle::OUT_LATERAL_ACCEL),
        yaw_rate: Signal::State(Bicycle::IDX_R),
        sideslip: Some(Signal::Output(Bicycle::OUT_SIDESLIP)),
        roll: None,
        wheel_loads: &[],
        axles: &[],
        drive: &[(Bicycle::IN_DRIVE, 1.0)],
    };

    fn wheelbase(&self) -> f64 {
        self.params().a + self.params().b
    }
}

fn main() -> ExitCode {
    vehicle::cli::handling::main(Bicycle::default())
}

#[cfg(test)]
mod tests {
    use super::*;
    use vehicle::batch::Batch;
    use vehicle::nalgebra::SVector;
    use vehicle::sim::{run, MemoryRecorder, Method, RunSpec, Stops};
    use vehicle::Model as _;

    /// The steer step, rad.
    const STEER_RAD: f64 = 0.01;

    /// Steady yaw rate per steer angle after 6 s of a held steer at `speed` m/s, 1/s:
    /// the generic run path, RK4 at 1 ms, keeping only the last sample.
    fn simulated_yaw_gain(model: &Bicycle, speed: f64) -> f64 {
        let mut x0 = SVector::<f64, 6>::zeros();
        x0[Bicycle::IDX_VX] = speed;
        let mut steer = |t: f64, _: &SVector<f64, 6>| {
            SVector::<f64, 2>::new(STEER_RAD * (t / 0.1).min(1.0), 0.0)
        };
        let spec = RunSpec {
            method: Method::Rk4 { dt: 1e-3 },
            duration_s: 6.0,
            sample_s: 6.0,
        };
        let mut last = MemoryRecorder::with_capacity(1);
        let report = run(model, &mut steer, x0, &spec, Stops::default(), &mut last)
            .expect("a valid run spec");
        assert!(
            report.completed(),
            "the bicycle stays finite: {:?}",
            report.end
        );
        let samples = last.samples();
        let end = samples.last().expect("a run records its last sample");
        end.state[Bicycle::IDX_R] / STEER_RAD
    }

    /// The textbook steady yaw-rate gain at `speed` m/s, 1/s.
    fn textbook_yaw_gain(model: &Bicycle, speed: f64) -> f64 {
        let p = model.params();
        speed / (p.a + p.b + textbook_understeer(model) * speed * speed)
    }

    /// The textbook understeer gradient `K = m (b/C_f − a/C_r) / L`, rad per m/s².
    fn textbook_understeer(model: &Bicycle) -> f64 {
        let p = model.params();
        p.m * (p.b / p.cf - p.a / p.cr) / (p.a + p.b)
    }

    #[test]
    fn trimmed_steer_is_the_textbook_ackermann_plus_understeer() {
        use vehicle::handling::{trim, TrimSpec, TrimTarget};
        let model = Bicycle::default();
        let p = model.params();
        let wheelbase = p.a + p.b;
        for (speed, lateral_accel) in [(20.0, 2.0), (30.0, -3.0), (15.0, 1.0)] {
            let spec = TrimSpec {
                speed,
                target: TrimTarget::LateralAccel(lateral_accel),
            };
            let found = trim(
                &model,
                &spec,
                model.straight_running(speed),
                SVector::zeros(),
            )
            .expect("the bicycle trims");
            let radius = speed * speed / lateral_accel;
            let textbook = wheelbase / radius + textbook_understeer(&model) * lateral_accel;
            assert!(
                (found.road_wheel_angle / textbook - 1.0).abs() < 0.01,
                "{speed} m/s, {lateral_accel} m/s²: {} vs {textbook}",
                found.road_wheel_angle
            );
            assert!(
                found.drive_torque > 0.0,
                "holding speed in a turn takes drive"
            );
            // The same turn given by its radius trims to the same steer.
            let by_radius = TrimSpec {
                speed,
                target: TrimTarget::Radius(speed / found.state[Bicycle::IDX_R]),
            };
            let again = trim(
                &model,
                &by_radius,
                model.straight_running(speed),
                SVector::zeros(),
            )
            .expect("the bicycle trims to a radius");
            assert!((again.steer - found.steer).abs() < 1e-9 * found.steer.abs().max(1.0));
        }
    }

    #[test]
    fn iso_4138_understeer_gradient_is_the_textbook_formula() {
        use vehicle::handling::{steady_state_circle, CircleSpec, STANDARD_GRAVITY};
        let model = Bicycle::default();
        let spec = CircleSpec {
            speed: 20.0,
            step: 0.05 * STANDARD_GRAVITY,
            max_lateral_accel: 0.5 * STANDARD_GRAVITY,
        };
        let circle = steady_state_circle(&model, &spec).expect("the bicycle circles");
        let textbook = textbook_understeer(&model);
        assert!(
            (circle.understeer_gradient / textbook - 1.0).abs() < 0.01,
            "{} vs {textbook}",
            circle.understeer_gradient
        );
        assert!(
            circle.limit_lateral_accel >= spec.max_lateral_accel,
            "linear tires have no limit"
        );
        // The steer gradient is the understeer gradient plus the kinematic L/V².
        let p = model.params();
        let kinematic = (p.a + p.b) / (spec.speed * spec.speed);
        assert!((circle.steer_gradient - kinematic - circle.understeer_gradient).abs() < 1e-12);
        let report = circle.report(Bicycle::NAME, spec.speed);
        let dir = std::env::temp_dir().join("bicycle-iso4138");
        let [csv, toml, png] = report.write(&dir.join("circle.csv")).expect("the files");
        assert_eq!(
            std::fs::read_to_string(&csv)
                .expect("the CSV")
                .lines()
                .count(),
            circle.points.len() + 1
        );
        assert!(std::fs::read_to_string(&toml)
            .expect("the TOML")
            .contains("[understeer_gradient]"));
        assert!(std::fs::metadata(&png).expect("the PNG").len() > 0);
    }

    /// The yaw-rate and lateral-acceleration responses of the model linearised at
    /// straight running (`StateSpace`, exact A, B, C, D) to the input history `u(t)` of
    /// the step, by RK4 at `dt`: time and the two responses.
    fn linear_step(
        model: &Bicycle,
        step: &vehicle::handling::StepSteer<6, 2>,
        speed: f64,
        dt: f64,
    ) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        use vehicle::sim::StateSpace;
        let x0 = model.straight_running(speed);
        let u0 = SVector::<f64, 2>::zeros();
        let linear = StateSpace::of(model, &x0, &u0);
        let (t_start, ramp) = (step.t50 - 0.5 * step.ramp, step.ramp);
        let du = step.trim.input;
        let input = |t: f64| du * ((t - t_start) / ramp).clamp(0.0, 1.0);
        let f = |t: f64, x: &SVector<f64, 6>| linear.a * x + linear.b * input(t);
        let mut x = SVector::<f64, 6>::zeros();
        let (mut times, mut yaw, mut ay) = (vec![], vec![], vec![]);
        let end = step.samples.last().expect("samples")[0];
        let n = (end / dt).round() as usize;
        for k in 0..=n {
            let t = k as f64 * dt;
            let y = linear.c * x + linear.d * input(t);
            times.push(t);
            yaw.push(x[Bicycle::IDX_R]);
            ay.push(y[Bicycle::OUT_LATERAL_ACCEL]);
            let k1 = f(t, &x);
            let k2 = f(t + dt / 2.0, &(x + k1 * (dt / 2.0)));
            let k3 = f(t + dt / 2.0, &(x + k2 * (dt / 2.0)));
            let k4 = f(t + dt, &(x + k3 * dt));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        }
        (times, yaw, ay)
    }

    #[test]
    fn iso_7401_step_steer_matches_the_linear_bicycle() {
        use vehicle::handling::{step_response, step_steer, StepSteerSpec};
        let model = Bicycle::default();
        let speed = 80.0 / 3.6;
        let spec = StepSteerSpec {
            speed,
            lateral_accel: 4.0,
            steer_rate: 200_f64.to_radians(),
            start: 0.2,
            duration: 3.0,
            dt: 1e-3,
        };
        let step = step_steer(&model, &spec).expect("the step runs");
        // Steady yaw-rate gain at the run's end against the textbook gain.
        let end = step.samples.last().expect("samples");
        let gain = end[2] / step.steer_amplitude;
        let textbook = textbook_yaw_gain(&model, speed);
        assert!((gain / textbook - 1.0).abs() < 0.01, "{gain} vs {textbook}");
        // Response times against the linear model's response to the same input.
        let (times, yaw, ay) = linear_step(&model, &step, speed, spec.dt);
        for (name, measured, linear, initial) in [
            ("yaw rate", step.yaw_rate, &yaw, 0.0),
            ("lateral acceleration", step.lateral_accel, &ay, 0.0),
        ] {
            let reference = step_response(&times, linear, step.t50, initial, measured.steady);
            assert!(
                (measured.response_time / reference.response_time - 1.0).abs() < 0.01,
                "{name}: {} vs linear {}",
                measured.response_time,
                reference.response_time
            );
            assert!(
                (measured.overshoot - reference.overshoot).abs() < 0.01,
                "{name} overshoot: {} vs linear {}",
                measured.overshoot,
                reference.overshoot
            );
        }
        let report = step.report(Bicycle::NAME, &spec);
        assert_eq!(
            report.metric("yaw_rate_response_time"),
            Some(step.yaw_rate.response_time)
        );
    }

    #[test]
    fn sine_with_dwell_is_linear_in_amplitude_and_its_displacement_is_the_position() {
        use vehicle::handling::{sine_dwell, sine_with_dwell, SineDwellSpec};
        let model = Bicycle::default();
        let speed = 80.0 / 3.6;
        let spec = SineDwellSpec {
            speed,
            multiples: vec![0.1, 0.2, 1.5],
            gvwr_kg: 2000.0,
            dt: 2e-3,
        };
        let test = sine_dwell(&model, &spec).expect("the test runs");
        let first = test.runs[0];
        assert!(test.runs.iter().all(|run| run.completed));
        // Small amplitudes, where the bicycle is linear (small heading, slip and speed
        // change): the ratios do not depend on the amplitude, the displacement is
        // proportional to it.
        let second = test.runs[1];
        assert!((second.yaw_rate_ratio_1_00 - first.yaw_rate_ratio_1_00).abs() < 1e-5);
        assert!((second.yaw_rate_ratio_1_75 - first.yaw_rate_ratio_1_75).abs() < 1e-5);
        let scaled = first.lateral_displacement * second.multiple / first.multiple;
        assert!((second.lateral_displacement / scaled - 1.0).abs() < 1e-3);
        // The peak is the second one: against the first half-wave's direction.
        assert!(first.peak_yaw_rate < 0.0 && first.amplitude > 0.0);
        // The displacement from the roles (yaw rate, sideslip, speed) is the model's
        // own ground position `yg` 1.07 s after the beginning of steer.
        let checked = test.runs[2];
        let amplitude = checked.amplitude;
        let mut steer = |t: f64, _: &SVector<f64, 6>| {
            SVector::<f64, 2>::new(amplitude * sine_with_dwell(t), 0.0)
        };
        let run_spec = RunSpec {
            method: Method::Rk4 { dt: 1e-3 },
            duration_s: 1.07,
            sample_s: 1.07,
        };
        let mut last = MemoryRecorder::with_capacity(1);
        run(
            &model,
            &mut steer,
            model.straight_running(speed),
            &run_spec,
            Stops::default(),
            &mut last,
        )
        .expect("a valid run spec");
        let yg = last.samples().last().expect("the last sample").state[Bicycle::IDX_YG];
        assert!(
            (checked.lateral_displacement / yg - 1.0).abs() < 0.01,
            "{} vs yg {yg}",
            checked.lateral_displacement
        );
        assert!(test.displacement_limit == 1.83, "GVWR up to 3500 kg");
    }

    #[test]
    fn the_handling_commands_run_on_the_bicycle() {
        let dir = std::env::temp_dir().join("bicycle-handling-cli");
        let csv = dir.join("step.csv");
        let args = |rest: &[&str]| {
            std::iter::once("bicycle".to_owned())
                .chain(rest.iter().map(|a| a.to_string()))
                .collect::<Vec<_>>()
        };
        let model = Bicycle::default();
        let csv_arg = csv.display().to_string();
        vehicle::cli::handling::main_with_args(
            &model,
            args(&[
                "test",
                "--set",
                "m=1600",
                "iso7401",
                "--duration",
                "2",
                "--out",
                &csv_arg,
            ]),
        )
        .expect("the step steer runs");
        let metrics = std::fs::read_to_string(csv.with_extension("toml")).expect("the metrics");
        let gain: f64 = metrics
            .split("[yaw_rate_gain]\nvalue = ")
            .nth(1)
            .and_then(|rest| rest.lines().next())
            .and_then(|value| value.parse().ok())
            .expect("the yaw-rate gain in the metrics");
        let mut heavier = Bicycle::default();
        heavier.set_param("m", 1600.0).expect("an allowed mass");
        let textbook = textbook_yaw_gain(&heavier, 80.0 / 3.6);
        assert!(
            (gain / textbook - 1.0).abs() < 0.01,
            "--set reaches the test: {gain} vs {textbook}"
        );
        vehicle::cli::handling::main_with_args(
            &model,
            args(&["trim", "--speed", "72", "--radius", "100"]),
        )
        .expect("the trim");
        let refused = vehicle::cli::handling::main_with_args(
            &model,
            args(&["trim", "--speed", "0", "--radius", "100"]),
        )
        .expect_err("a speed of 0 is refused");
        assert!(refused.to_string().contains("[1, 200] km/h"), "{refused}");
        // The generic commands are still there.
        vehicle::cli::handling::main_with_args(&model, args(&["eom"])).expect("eom");
    }

    #[test]
    fn the_fishhook_without_roll_or_wheel_loads_dwells_the_fixed_time() {
        use vehicle::handling::{fishhook, FishhookSpec, FIXED_DWELL_S};
        let spec = FishhookSpec {
            speed: 20.0,
            multiple: 2.0,
            steer_rate: 720_f64.to_radians(),
            dt: 2e-3,
            counter_steer: true,
        };
        let test = fishhook(&Bicycle::default(), &spec).expect("the fishhook runs");
        assert_eq!(test.dwell, FIXED_DWELL_S);
        assert!(test.static_stability_factor.is_nan() && test.peak_roll.is_nan());
        assert!(test.peak_load_transfer.is_empty() && test.first_wheel_lift.is_none());
    }

    #[test]
    fn iso_7401_frequency_response_is_the_textbook_transfer_function() {
        use vehicle::handling::{frequency_response, FrequencySpec};
        use vehicle::nalgebra::Complex;
        let model = Bicycle::default();
        let u = 80.0 / 3.6;
        let spec = FrequencySpec {
            speed: u,
            min_hz: 0.05,
            max_hz: 3.0,
            points: 12,
        };
        let response = frequency_response(&model, &spec).expect("the response");
        // r/δ = (b1 s + b0) / (s² + a1 s + a0) of the linear two-degree-of-freedom bicycle.
        let p = model.params();
        let (m, iz, a, b, cf, cr) = (p.m, p.iz, p.a, p.b, p.cf, p.cr);
        let l = a + b;
        let a1 = (cf + cr) / (m * u) + (a * a * cf + b * b * cr) / (iz * u);
        let a0 = cf * cr * l * l / (m * iz * u * u) + (b * cr - a * cf) / iz;
        let (b1, b0) = (a * cf / iz, cf * cr * l / (m * iz * u));
        for (f, h) in response.frequency_hz.iter().zip(&response.yaw_rate) {
            let s = Complex::new(0.0, std::f64::consts::TAU * f);
            let textbook = (s * b1 + b0) / (s * s + s * a1 + a0);
            assert!(
                (h - textbook).norm() < 0.01 * textbook.norm(),
                "{f} Hz: {h} vs {textbook}"
            );
        }
        let low = response.yaw_rate[0].norm();
        assert!((low / textbook_yaw_gain(&model, u) - 1.0).abs() < 0.01);
    }

    #[test]
    fn iso_4138_ramp_steer_understeer_gradient_is_the_textbook_formula() {
        use vehicle::handling::{ramp_steer_circle, RampSteerSpec};
        let model = Bicycle::default();
        // 0.5 °/s of road-wheel angle to 3°: about 0.5 g at 20 m/s, quasi-steady.
        let spec = RampSteerSpec {
            speed: 20.0,
            steer_rate: 0.5_f64.to_radians(),
            max_steer: 3_f64.to_radians(),
            dt: 2e-3,
        };
        let circle = ramp_steer_circle(&model, &spec).expect("the ramp runs");
        let textbook = textbook_understeer(&model);
        assert!(
            (circle.understeer_gradient / textbook - 1.0).abs() < 0.01,
            "{} vs {textbook}",
            circle.understeer_gradient
        );
        // The speed hold keeps the speed.
        assert!(circle.points.iter().all(|p| p.drive >= 0.0));
    }

    #[test]
    fn steady_yaw_rate_gain_is_the_textbook_understeer_formula() {
        let model = Bicycle::default();
        let speeds = [10.0, 20.0, 35.0];
        let simulated = Batch::new().map(&speeds, |&speed| simulated_yaw_gain(&model, speed));
        for (speed, simulated) in speeds.into_iter().zip(simulated) {
            let textbook = textbook_yaw_gain(&model, speed);
            assert!(
                (simulated / textbook - 1.0).abs() < 0.01,
                "{speed} m/s: {simulated} vs {textbook}"
            );
        }
    }

    #[test]
    fn the_command_line_runs_a_moving_start_into_a_csv_with_the_models_names() {
        let dir = std::env::temp_dir().join("bicycle-example-cli");
        let csv = dir.join("turn.csv");
        let args = [
            "bicycle",
            "run",
            "--initial",
            "given",
            "--state",
            "vx=20",
            "--input",
            "delta=0.01",
            "--duration",
            "2",
            "--sample",
            "0.5",
            "--out",
        ];
        let args = args
            .iter()
            .map(|a| a.to_string())
            .chain([csv.display().to_string()]);
        vehicle::cli::main_with_args(&Bicycle::default(), args).expect("the run succeeds");
        let text = std::fs::read_to_string(&csv).expect("the CSV");
        let mut lines = text.lines();
        let header = lines.next().expect("a header");
        for column in [
            "time[s]",
            "vx[m/s]",
            "r[rad/s]",
            "delta[rad]",
            "lateral_accel[m/s^2]",
        ] {
            assert!(
                header.split(',').any(|c| c == column),
                "{column} in {header}"
            );
        }
        assert_eq!(lines.count(), 5, "rows at 0, 0.5, 1, 1.5 and 2 s");
    }
}
