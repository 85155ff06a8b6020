//! The handling procedures on the HMMWV through the library API and the `hmmwv trim`
//! and `hmmwv test` commands: steady cornering trim at 0.3 g and 80 km/h converges and
//! a run started from it stays in the turn; the ISO 4138 circle, the ISO 7401 step, the
//! sine with dwell and the fishhook give their metrics; the static stability factor is
//! the hand calculation; a model without a drive trims at a held speed.

use vehicle::handling::{states_that_matter, trim, Handling, TrimError, TrimSpec, TrimTarget};
use vehicle::hmmwv::study::{NU, NX, NY};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::nalgebra::SVector;
use vehicle::sim::{run, MemoryRecorder, Method, RunSpec, Stops};
use vehicle::Model;

type Hmmwv = Hmmwv14Published;

const G: f64 = vehicle::handling::STANDARD_GRAVITY;
const SPEED: f64 = 80.0 / 3.6;

fn trim_at(
    model: &Hmmwv,
    lateral_accel: f64,
) -> Result<vehicle::handling::Trim<NX, NU>, TrimError> {
    let spec = TrimSpec {
        speed: SPEED,
        target: TrimTarget::LateralAccel(lateral_accel),
    };
    trim(
        model,
        &spec,
        model.straight_running(SPEED),
        SVector::zeros(),
    )
}

#[test]
fn the_free_states_are_positions_heading_and_wheel_angles() {
    let matter = states_that_matter::<Hmmwv, NX, NU, NY>();
    let free: Vec<&str> = (0..NX)
        .filter(|&i| !matter[i])
        .map(|i| Hmmwv::STATE_NAMES[i])
        .collect();
    let mut expected = vec!["xg", "yg", "psi"];
    expected.extend(Hmmwv::IDX_SPIN.map(|i| Hmmwv::STATE_NAMES[i]));
    let mut free_sorted = free.clone();
    free_sorted.sort_unstable();
    expected.sort_unstable();
    assert_eq!(free_sorted, expected);
}

#[test]
fn trim_at_0_3_g_and_80_kmh_converges_and_a_run_from_it_stays_steady() {
    let model = Hmmwv::default();
    let found = trim_at(&model, 0.3 * G).expect("the HMMWV trims at 0.3 g");
    let ay = found.read(&model, Hmmwv::ROLES.lateral_accel);
    assert!((ay - 0.3 * G).abs() < 1e-6, "a_y = {ay}");
    assert!(found.state[Hmmwv::IDX_VX] == SPEED);
    assert!(found.road_wheel_angle > 0.0, "a left turn steers left");
    assert!(
        found.drive_torque > 0.0,
        "holding speed in a turn takes drive torque"
    );
    assert!(
        found.state[Hmmwv::IDX_PHI] > 0.0,
        "the body rolls out of the left turn (ISO: positive)"
    );
    let rates = model.rhs(0.0, &found.state, &found.input);
    let matter = states_that_matter::<Hmmwv, NX, NU, NY>();
    for i in (0..NX).filter(|&i| matter[i]) {
        assert!(
            rates[i].abs() < 1e-8,
            "{}' = {}",
            Hmmwv::STATE_NAMES[i],
            rates[i]
        );
    }

    let spec = RunSpec {
        method: Method::Rk4 { dt: 1e-3 },
        duration_s: 2.0,
        sample_s: 2.0,
    };
    let mut last = MemoryRecorder::with_capacity(1);
    let mut inputs = found.input;
    let report = run(
        &model,
        &mut inputs,
        found.state,
        &spec,
        Stops::default(),
        &mut last,
    )
    .expect("a valid run spec");
    assert!(report.completed(), "{:?}", report.end);
    let end = last.samples().last().expect("the last sample").clone();
    for (name, index) in [
        ("vx", Hmmwv::IDX_VX),
        ("vy", Hmmwv::IDX_VY),
        ("r", Hmmwv::IDX_R),
        ("phi", Hmmwv::IDX_PHI),
    ] {
        let drift = (end.state[index] - found.state[index]).abs();
        assert!(
            drift < 1e-6 * found.state[index].abs().max(1.0),
            "{name} drifted by {drift}"
        );
    }
}

#[test]
fn trim_beyond_the_grip_limit_is_a_clear_error() {
    let model = Hmmwv::default();
    let error = trim_at(&model, 1.5 * G).expect_err("no steady turn at 1.5 g on μ = 0.85");
    let text = error.to_string();
    assert!(text.starts_with("no trim"), "{text}");
}

#[test]
fn iso_4138_on_the_hmmwv_understeers_rolls_out_and_ends_below_the_friction_limit() {
    use vehicle::handling::{steady_state_circle, CircleSpec, STANDARD_GRAVITY};
    let model = Hmmwv::default();
    let spec = CircleSpec {
        speed: SPEED,
        step: 0.05 * STANDARD_GRAVITY,
        max_lateral_accel: 1.2 * STANDARD_GRAVITY,
    };
    let circle = steady_state_circle(&model, &spec).expect("the HMMWV circles");
    assert!(
        circle.understeer_gradient > 0.0,
        "{}",
        circle.understeer_gradient
    );
    assert!(circle.roll_gradient > 0.0, "{}", circle.roll_gradient);
    assert!(
        circle.sideslip_gradient < 0.0,
        "{}",
        circle.sideslip_gradient
    );
    let limit_g = circle.limit_lateral_accel / STANDARD_GRAVITY;
    let mu = model.params().mu0;
    assert!(limit_g > 0.4 && limit_g < mu, "limit {limit_g} g, μ = {mu}");
    assert!(
        circle.limit_reason.contains("no trim"),
        "{}",
        circle.limit_reason
    );
}

fn hmmwv(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_hmmwv"))
        .args(args)
        .output()
        .expect("the hmmwv binary runs")
}

#[test]
fn the_trim_command_prints_the_turn_and_refuses_what_it_cannot_trim() {
    let dir = std::env::temp_dir().join("hmmwv-trim-command");
    std::fs::create_dir_all(&dir).expect("a temporary directory");
    let toml = dir.join("trim.toml");
    let toml_arg = toml.display().to_string();
    let ok = hmmwv(&[
        "trim",
        "--speed",
        "80",
        "--lateral-accel-g",
        "0.3",
        "--out",
        &toml_arg,
    ]);
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
    let text = String::from_utf8_lossy(&ok.stdout);
    for key in ["steer_deg", "drive", "roll_deg", "tire_load_rr"] {
        assert!(text.contains(key), "{key} in {text}");
    }
    let written = std::fs::read_to_string(&toml).expect("the TOML");
    let parsed: toml::Table = written.parse().expect("valid TOML");
    let ay = parsed["lateral_accel"]["value"]
        .as_float()
        .expect("a number");
    assert!((ay - 0.3 * G).abs() < 1e-6, "{ay}");

    let beyond = hmmwv(&["trim", "--speed", "80", "--lateral-accel-g", "1.2"]);
    assert_eq!(beyond.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&beyond.stderr).contains("no trim"));

    let bad = hmmwv(&["trim", "--speed", "80", "--lateral-accel-g", "3"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("[-1.5, 1.5] g"));
    let neither = hmmwv(&["trim", "--speed", "80"]);
    assert_eq!(neither.status.code(), Some(2));
}

#[test]
fn the_test_commands_write_metrics_curve_and_plot_side_by_side() {
    let dir = std::env::temp_dir().join("hmmwv-test-commands");
    for (test, extra) in [
        ("iso4138", &["--step-g", "0.05"][..]),
        ("iso7401", &["--duration", "2"][..]),
        (
            "sine-dwell",
            &["--multiples", "1.5,5", "--gvwr-kg", "3493"][..],
        ),
    ] {
        let csv = dir.join(format!("{test}.csv"));
        let csv_arg = csv.display().to_string();
        let mut args = vec!["test", test, "--out", &csv_arg];
        args.extend_from_slice(extra);
        let out = hmmwv(&args);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{test}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let metrics: toml::Table = std::fs::read_to_string(csv.with_extension("toml"))
            .expect("the metrics")
            .parse()
            .expect("valid TOML");
        let (key, fewest_rows) = match test {
            "iso4138" => ("understeer_gradient", 10),
            "iso7401" => ("yaw_rate_response_time", 10),
            "fishhook" => ("static_stability_factor", 10),
            "iso7401-frequency" => ("yaw_rate_gain_low", 21),
            "j-turn" => ("peak_load_transfer_rear", 10),
            "iso4138-ramp" => ("understeer_gradient", 10),
            _ => ("reference_steer", 3),
        };
        let value = metrics[key]["value"].as_float().expect("a number");
        assert!(value.is_finite() && value > 0.0, "{test}: {key} = {value}");
        let rows = std::fs::read_to_string(&csv)
            .expect("the CSV")
            .lines()
            .count();
        assert!(rows >= fewest_rows, "{test}: {rows} rows");
        assert!(
            std::fs::metadata(csv.with_extension("png"))
                .expect("the PNG")
                .len()
                > 0
        );
    }
    let none = hmmwv(&[
        "test",
        "sine-dwell",
        "--multiples",
        "0",
        "--gvwr-kg",
        "3493",
    ]);
    assert_eq!(none.status.code(), Some(2));
    let slow = hmmwv(&["test", "iso7401", "--steer-rate-deg-s", "100"]);
    assert_eq!(slow.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&slow.stderr).contains("[200, 2000] deg/s"));
}

#[test]
fn sine_with_dwell_on_the_hmmwv_references_the_0_3_g_trim_and_meets_the_ratios_at_small_amplitude()
{
    use vehicle::handling::{sine_dwell, SineDwellSpec};
    let model = Hmmwv::default();
    let spec = SineDwellSpec {
        speed: SPEED,
        multiples: vec![1.5],
        gvwr_kg: 4000.0,
        dt: 2e-3,
    };
    let test = sine_dwell(&model, &spec).expect("the test runs");
    let reference = trim_at(&model, 0.3 * G).expect("the 0.3 g trim");
    assert!((test.reference_steer - reference.steer).abs() < 1e-9);
    assert_eq!(test.displacement_limit, 1.52, "GVWR above 3500 kg");
    let run = test.runs[0];
    assert!(run.completed && run.peak_yaw_rate < 0.0);
    assert!(
        run.yaw_rate_ratio_1_00 < 0.35 && run.yaw_rate_ratio_1_75 < 0.20,
        "{run:?}"
    );
    assert!(run.lateral_displacement > 0.0);
}

#[test]
fn iso_7401_on_the_hmmwv_ends_in_its_trim() {
    use vehicle::handling::{step_steer, StepSteerSpec};
    let model = Hmmwv::default();
    let spec = StepSteerSpec {
        speed: SPEED,
        lateral_accel: 4.0,
        steer_rate: 400_f64.to_radians(),
        start: 0.2,
        duration: 3.0,
        dt: 2e-3,
    };
    let step = step_steer(&model, &spec).expect("the step runs");
    assert!((step.lateral_accel.steady - 4.0).abs() < 1e-6);
    let ramp_deg_s = step.steer_amplitude.abs().to_degrees() / step.ramp;
    assert!((ramp_deg_s - 400.0).abs() < 1e-6, "{ramp_deg_s}");
    let end = step.samples.last().expect("samples");
    assert!(
        (end[2] / step.yaw_rate.steady - 1.0).abs() < 0.02,
        "yaw rate {} settles near the trim's {}",
        end[2],
        step.yaw_rate.steady
    );
    assert!(step.yaw_rate.response_time > 0.0 && step.yaw_rate.response_time < 1.0);
    assert!(
        step.lateral_accel.response_time > step.yaw_rate.response_time,
        "a_y lags r"
    );
}

#[test]
fn the_static_stability_factor_is_the_hand_calculation() {
    use vehicle::handling::static_stability_factor;
    // Track 1.82 m; CG of the 2086.5 kg sprung mass at 0.713 m and of the four
    // unsprung masses (2 × 127.9 + 2 × 130.0 kg) at the wheel centres, 0.454 m.
    let unsprung = 2.0 * 127.9 + 2.0 * 130.0;
    let height = (2086.5 * 0.713 + unsprung * 0.454) / (2086.5 + unsprung);
    let hand = 1.82 / (2.0 * height);
    let model = Hmmwv::default();
    let ssf = static_stability_factor(&model).expect("the HMMWV has a track and CG height");
    assert!((ssf - hand).abs() < 1e-12, "{ssf} vs {hand}");
    assert!((ssf - 1.375).abs() < 1e-3, "{ssf}");
}

#[test]
fn the_fishhook_stays_on_its_wheels_at_the_default_cg_and_reports_lift_with_a_raised_one() {
    use vehicle::handling::{fishhook, FishhookSpec};
    let spec = FishhookSpec {
        speed: 72.0 / 3.6,
        multiple: 6.5,
        steer_rate: 720_f64.to_radians(),
        dt: 2e-3,
        counter_steer: true,
    };
    let model = Hmmwv::default();
    let test = fishhook(&model, &spec).expect("the fishhook runs");
    assert_eq!(test.end, Ok(()));
    assert!(test.first_wheel_lift.is_none() && test.two_wheel_lift.is_none());
    assert_eq!(test.peak_load_transfer.len(), 2);
    assert!(test
        .peak_load_transfer
        .iter()
        .all(|&ltr| ltr > 0.2 && ltr < 1.0));
    assert!(test.dwell > 0.0 && test.dwell < 2.0);
    let at_72 = TrimSpec {
        speed: spec.speed,
        target: TrimTarget::LateralAccel(0.3 * G),
    };
    let reference = trim(
        &model,
        &at_72,
        model.straight_running(spec.speed),
        SVector::zeros(),
    )
    .expect("the 0.3 g trim at 72 km/h");
    assert!((test.amplitude - 6.5 * reference.steer).abs() < 1e-9);

    let mut raised = Hmmwv::default();
    raised.set_param("hs", 1.5).expect("an allowed CG height");
    raised.set_param("mu0", 1.3).expect("an allowed friction");
    let tipping = fishhook(&raised, &spec).expect("the fishhook runs");
    let lift = tipping.first_wheel_lift.expect("a wheel lifts");
    let two = tipping.two_wheel_lift.expect("both wheels of a side lift");
    assert!(lift <= two);
    let report = tipping.report(Hmmwv::NAME, &spec, 2);
    assert_eq!(report.metric("valid"), Some(0.0));

    // The J-turn holds the first steer: the steer never reverses.
    let j_turn = FishhookSpec {
        counter_steer: false,
        ..spec
    };
    let held = fishhook(&model, &j_turn).expect("the J-turn runs");
    assert!(held.samples.iter().all(|row| row[1] >= 0.0));
    assert!(held.samples.last().expect("samples")[1] == held.amplitude);
}

vehicle::model! {
    /// A single-track vehicle without a drive input (the speed is held by assumption).
    pub Coasting {
        param m: kg = 1500.0;
        param iz: kg*m^2 = 2500.0;
        param a: m = 1.2;
        param b: m = 1.6;
        param cf: N/rad = 80000.0;
        param cr: N/rad = 100000.0;
        input delta: rad;
        frame vehicle in ground { planar: [xg, yg, psi], speeds: [vx, vy, r] }
        body chassis in vehicle { mass: m, inertia: [0, 0, iz] }
        frame front_wheel in vehicle { at: [a, 0, 0], rotate: [z(delta)] }
        point front_contact in front_wheel at [0, 0, 0];
        point rear_contact in vehicle at [-b, 0, 0];
        let alpha_f = -vel_y(front_contact, front_wheel) / vel_x(front_contact, front_wheel);
        let alpha_r = -vel_y(rear_contact, vehicle) / vx;
        force front_tire at front_contact in front_wheel = [0, cf * alpha_f, 0];
        force rear_tire at rear_contact in vehicle = [0, cr * alpha_r, 0];
        output lateral_accel = der(vy) + vx * r;
    }
}

impl Handling<6, 1, 1> for Coasting {
    const ROLES: vehicle::handling::Roles = vehicle::handling::Roles {
        steer: vehicle::handling::Steer {
            input: Coasting::IN_DELTA,
            ratio: vehicle::handling::SteerRatio::Fixed(1.0),
        },
        speed: Coasting::IDX_VX,
        lateral_accel: vehicle::handling::Signal::Output(Coasting::OUT_LATERAL_ACCEL),
        yaw_rate: vehicle::handling::Signal::State(Coasting::IDX_R),
        sideslip: None,
        roll: None,
        wheel_loads: &[],
        axles: &[],
        drive: &[],
    };

    fn wheelbase(&self) -> f64 {
        self.params().a + self.params().b
    }
}

#[test]
fn a_model_without_drive_trims_at_a_held_speed_and_reports_the_speed_rate() {
    let model = Coasting::default();
    let spec = TrimSpec {
        speed: 20.0,
        target: TrimTarget::LateralAccel(2.0),
    };
    let found = trim(
        &model,
        &spec,
        model.straight_running(20.0),
        SVector::zeros(),
    )
    .expect("trim at a held speed");
    assert_eq!(found.drive_torque, 0.0);
    let rate = found.speed_rate.expect("the speed's rate is reported");
    // The front tire's force tilted by the steer slows the car: v̇_x = r v_y − F_f sin δ / m < 0.
    let rates = model.rhs(0.0, &found.state, &found.input);
    assert_eq!(rate, rates[Coasting::IDX_VX]);
    assert!(rate < 0.0, "{rate}");
    // The held-speed trim is the same turn as with a drive: δ = L/R + K a_y.
    let p = model.params();
    let understeer = p.m * (p.b / p.cf - p.a / p.cr) / (p.a + p.b);
    let textbook = (p.a + p.b) * 2.0 / 400.0 + understeer * 2.0;
    assert!((found.road_wheel_angle / textbook - 1.0).abs() < 0.01);
}
