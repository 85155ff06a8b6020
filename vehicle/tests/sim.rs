//! The simulation support through the library API: straight running is an equilibrium
//! (reference §6.1–6.2), the parameter file round-trips, the linearisation finds the
//! ride modes of §6.3, the tire choices give the cornering stiffness they should, and the
//! path-following driver drives the ISO 3888-1 course where it is drivable.

use vehicle::hmmwv::study::{
    lane_excursions, linearize, mode_label, run, straight_running_state, DriverInputs, RunSettings,
    SpeedControl, Steering, TireChoice, VehicleModel as _,
};
use vehicle::hmmwv::{Hmmwv14Published, Hmmwv14PublishedParams};
use vehicle::maneuver::{
    IsoLaneChangeCourse, PurePursuit, StepSteer, DEFAULT_PREDICTION_S, DEFAULT_PREVIEW_S,
};
use vehicle::nalgebra::SVector;
use vehicle::sim::{params_from_toml, params_to_toml, Method, ModeKind, ParamProblem};
use vehicle::Model as _;

type Model = Hmmwv14Published;

#[test]
fn straight_running_stays_at_equilibrium_while_coasting() {
    let model = Model::default();
    let straight = StepSteer {
        amplitude_deg: 0.0,
        ..StepSteer::default()
    };
    let mut driver = DriverInputs::<Model>::new(&straight, SpeedControl::Coast);
    let settings = RunSettings {
        method: Method::DP54_DEFAULT,
        duration_s: 5.0,
        sample_s: 0.1,
        max_sideslip_rad: 0.5,
    };
    let outcome = run(
        &model,
        &mut driver,
        straight_running_state(&model, 20.0),
        &settings,
    );
    assert!(outcome.error.is_none());
    let last = outcome.trajectory.samples().last().expect("samples");
    assert!((last.vx_mps - 20.0).abs() < 1e-9, "{}", last.vx_mps);
    assert!(last.roll_deg.abs() < 1e-9 && last.pitch_deg.abs() < 1e-9);
    assert!((last.x_m - 100.0).abs() < 1e-6, "{}", last.x_m);
    let total_load: f64 = last.tire_load_n.iter().sum();
    let p = model.params();
    let weight = (p.ms + 2.0 * p.muf + 2.0 * p.mur) * p.g;
    assert!((total_load - weight).abs() < 1e-6 * weight);
}

#[test]
fn the_parameter_file_round_trips_and_refuses_out_of_range_values() {
    let model = Model::new(Hmmwv14PublishedParams {
        mu0: 0.7,
        ..Hmmwv14PublishedParams::default()
    });
    let text = params_to_toml(&model);
    let mut read = Model::default();
    let given = params_from_toml(&mut read, &text).expect("reads back");
    assert_eq!(read.params(), model.params());
    assert_eq!(given.len(), Model::PARAMS.len());
    let bad = text
        .replace("slip_max = 0.99", "slip_max = 1.0")
        .replace("ms = 2086.5", "ms = -1.0")
        + "wheel_count = 4\n";
    let mut untouched = Model::default();
    let error = params_from_toml(&mut untouched, &bad).unwrap_err();
    assert_eq!(
        untouched.params(),
        Model::default().params(),
        "nothing set on an error"
    );
    // every problem, in file order
    let names: Vec<String> = error
        .problems
        .iter()
        .map(|problem| match problem {
            ParamProblem::Refused { name, .. } => (*name).to_owned(),
            ParamProblem::Unknown { name } => name.clone(),
            other => panic!("{other:?}"),
        })
        .collect();
    assert_eq!(names.len(), 3, "{names:?}");
    for name in ["ms", "slip_max", "wheel_count"] {
        assert!(names.iter().any(|found| found == name), "{names:?}");
    }
    // a partial file sets what it names and leaves the rest at the defaults
    let mut partial = Model::default();
    let given = params_from_toml(&mut partial, "ms = 2500.0\ntire_law = \"dugoff\"\n").unwrap();
    assert_eq!(partial.params().ms, 2500.0);
    assert_eq!(partial.params().tire_law, 1.0);
    assert_eq!(given, ["ms", "tire_law"]);
    assert_eq!(partial.params().kt, Hmmwv14PublishedParams::default().kt);
    // another model's file is named as a mismatch
    let coupled = params_to_toml(&vehicle::hmmwv::Hmmwv14::default());
    let other = params_from_toml(&mut Model::default(), &coupled).unwrap_err();
    assert!(
        other
            .to_string()
            .contains("written for model `Hmmwv14`, not `Hmmwv14Published`"),
        "{other}"
    );
}

#[test]
fn the_linearisation_finds_the_ride_modes_of_the_reference() {
    let modes = linearize(&Model::default(), 50.0 / 3.6).expect("modes");
    // every eigenvalue once: the pairs count twice
    let total: usize = modes.iter().map(|mode| mode.multiplicity()).sum();
    assert_eq!(total, 28);
    assert!(modes
        .iter()
        .filter(|mode| mode.kind != ModeKind::Pair)
        .all(|mode| mode.natural_frequency_hz().is_none() && mode.damping_ratio().is_none()));
    // §6.3: coupled heave/pitch 1.39 / 2.46 Hz, roll 2.00 Hz (suspension only; the
    // tires in series lower it slightly), all damped near 0.4.
    for (label, frequency_hz) in [("heave", 1.39), ("pitch", 2.46), ("roll", 2.00)] {
        let mode = modes
            .iter()
            .find(|mode| mode_label(mode) == label)
            .unwrap_or_else(|| panic!("no {label} mode in {modes:?}"));
        let found = mode.natural_frequency_hz().expect("an oscillatory mode");
        assert!(
            (found - frequency_hz).abs() < 0.02 * frequency_hz,
            "{label}: {found} Hz"
        );
        let damping = mode.damping_ratio().expect("an oscillatory mode");
        assert!((0.35..0.5).contains(&damping), "{label}: {damping}");
    }
    assert_eq!(
        modes
            .iter()
            .filter(|mode| mode_label(mode) == "wheel hop")
            .count(),
        4
    );
}

/// The lateral acceleration the instant a small road-wheel steer is applied in straight
/// running: the two front tires' `2 C_α tan δ` over the total mass.
fn initial_lateral_accel(tire: TireChoice) -> f64 {
    let mut model = Model::default();
    model.update_params(|p| {
        tire.apply(p).expect("the tire sets are inside the ranges");
    });
    let x = straight_running_state(&model, 20.0);
    let mut u = SVector::<f64, { vehicle::hmmwv::study::NU }>::zeros();
    u[Model::IN_HANDWHEEL] = (0.2f64 * model.params().steering_ratio).to_radians();
    model.outputs(0.0, &x, &u)[Model::OUT_LATERAL_ACCEL]
}

#[test]
fn tire_choices_give_their_cornering_stiffness() {
    let p = Hmmwv14PublishedParams::default();
    let mt = p.ms + 2.0 * p.muf + 2.0 * p.mur;
    let fz0 = p.ms * p.g * p.b / (2.0 * (p.a + p.b)) + p.muf * p.g;
    let expected = |a0: f64, a1: f64, a2: f64| {
        let c_alpha = a0 + a1 * fz0 - a1 / a2 * fz0 * fz0;
        2.0 * c_alpha * 0.2f64.to_radians().tan() / mt
    };
    // §3.1: 39.6 kN/rad per front tire with the HMMWV set, 27.3 kN/rad with the thesis set
    let hmmwv = expected(0.0, 6.39, 123_800.0);
    let thesis = expected(4066.0, 12.9, 9022.0);
    for (tire, want) in [
        (TireChoice::CalspanHmmwv, hmmwv),
        (TireChoice::CalspanThesis, thesis),
        (TireChoice::Dugoff, hmmwv),
    ] {
        let got = initial_lateral_accel(tire);
        assert!(
            (got - want).abs() < 0.01 * want,
            "{tire:?}: {got} vs {want}"
        );
    }
    assert!(
        thesis < 0.72 * hmmwv,
        "the passenger-car tire is much softer"
    );
}

/// Runs the ISO 3888-1 course at `speed_kmh` with the default path-following driver and
/// returns the largest excursion outside each lane's cones.
fn iso_lane_change_excursions(speed_kmh: f64) -> [f64; 3] {
    let model = Model::default();
    let course = IsoLaneChangeCourse::default();
    let driver = PurePursuit::new(
        course,
        model.steering_geometry(),
        DEFAULT_PREVIEW_S,
        DEFAULT_PREDICTION_S,
    );
    let speed_mps = speed_kmh / 3.6;
    let mut inputs = DriverInputs::<Model>::with_steering(
        Steering::Pose(&driver),
        SpeedControl::hold(speed_mps, 0.0),
    );
    let settings = RunSettings {
        method: Method::RK4_STUDY,
        duration_s: (course.end_m() + 10.0) / speed_mps,
        sample_s: 0.01,
        max_sideslip_rad: 0.5,
    };
    let outcome = run(
        &model,
        &mut inputs,
        straight_running_state(&model, speed_mps),
        &settings,
    );
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    lane_excursions(&model, &course, &outcome.trajectory).map(|lane| {
        assert!(lane.reached);
        lane.max_excursion_m
    })
}

#[test]
fn the_path_following_driver_clears_the_iso_course_at_50_kmh_but_not_at_120() {
    assert_eq!(iso_lane_change_excursions(50.0), [0.0; 3]);
    // At 120 km/h the 30 m transition needs about 2 g (reference §5.2): the vehicle,
    // limited near μ₀ g, runs wide of the offset lane.
    let [entry, offset, _] = iso_lane_change_excursions(120.0);
    assert!(offset > 0.5 && offset > 3.0 * entry, "{entry} {offset}");
}
