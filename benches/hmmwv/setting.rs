//! The point the model is evaluated at and the runs the simulation benches make: the
//! double lane change at 120 km/h as `hmmwv run double-lane-change` runs it by default,
//! and a realistic mid-manoeuvre state and input taken from it.

use vehicle::hmmwv::study::{
    run, straight_running_state, DriverInputs, RunOutcome, RunSettings, SpeedControl, StudyRun,
    STUDY_RUNS,
};
use vehicle::sim::Method;
use vehicle_dynamics::reference::model_order::{Hmmwv, Input, State};

/// Time of the double lane change the benches evaluate the model at: in the first lane
/// change, tires well into their non-linear range.
const EVALUATION_TIME_S: f64 = 2.0;

/// The study's double lane change (30°, 2.5 s period, 120 km/h, 10 s).
pub fn double_lane_change() -> StudyRun {
    *STUDY_RUNS
        .iter()
        .find(|run| run.name == "double-lane-change")
        .expect("the study has a double lane change")
}

/// Runs `study_run` on the default model with the speed held, as `hmmwv run` does,
/// recording every 10 ms (the program's default sample interval).
pub fn simulate(model: &Hmmwv, study_run: &StudyRun, method: Method) -> RunOutcome {
    let mut driver = DriverInputs::<Hmmwv>::new(
        study_run.steering.profile(),
        SpeedControl::hold(study_run.speed_mps(), 0.0),
    );
    let settings = RunSettings {
        method,
        duration_s: study_run.duration_s,
        sample_s: 0.01,
        max_sideslip_rad: 30f64.to_radians(),
    };
    let x0 = straight_running_state(model, study_run.speed_mps());
    let outcome = run(model, &mut driver, x0, &settings);
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    outcome
}

/// The state and input of the default double lane change at [`EVALUATION_TIME_S`].
pub fn evaluation_point() -> (State, Input) {
    let outcome = simulate(&Hmmwv::default(), &double_lane_change(), Method::RK4_STUDY);
    let sample = outcome
        .trajectory
        .samples()
        .iter()
        .find(|s| s.time_s >= EVALUATION_TIME_S)
        .expect("the run reaches the evaluation time");
    (sample.state, sample.inputs)
}
