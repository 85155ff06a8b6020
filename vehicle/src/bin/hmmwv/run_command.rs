//! `hmmwv run`: one manoeuvre with the options of the command line, on the generic
//! run path: options checked against their stated ranges and against each other
//! before anything runs, output paths checked, the CSV streamed, the manifest beside
//! it, and the step actually taken reported.

use std::path::PathBuf;

use vehicle::cli::{println, Loaded, OutputPaths};
use vehicle::hmmwv::study::{
    brake_in_turn, lane_excursions, lane_verdict, plot_course_png, straight_braking,
    BrakeApplication, LaneExcursion, ManoeuvreOptions, Plan, Spelling, Trajectory, VehicleModel,
    LANE_NAMES, NX, TURN_READING_S,
};
use vehicle::sim::{value_text, Method, RunReport};

use crate::cli::{Manoeuvre, RunArgs};
use crate::failure::Failure;
use crate::models::{load_model, with_model};
use crate::recording::{run_and_write, Written};

/// Runs `hmmwv run`.
pub fn run(args: &RunArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => run_model::<M>(args))
}

/// The steps the run took, as the summary says it.
fn steps_text(method: &Method, report: &RunReport<NX>) -> String {
    let (smallest, largest) = (report.steps.smallest_s, report.steps.largest_s);
    // to a nanosecond: the steps' own rounding is not news
    let ms = |seconds: f64| format!("{} ms", value_text((seconds * 1e6).round() / 1e3));
    let taken = if (largest - smallest).abs() <= 1e-9 * largest {
        format!("every step {}", ms(largest))
    } else {
        format!("steps from {} to {}", ms(smallest), ms(largest))
    };
    format!(
        "{method}; {taken} ({} steps, {} rejected)",
        report.stats.accepted_steps, report.stats.rejected_steps
    )
}

/// The options of `args` as the plan takes them.
fn options(args: &RunArgs) -> ManoeuvreOptions {
    ManoeuvreOptions {
        manoeuvre: args.manoeuvre,
        speed_kmh: args.speed,
        handwheel_deg: args.handwheel_deg,
        steer_file: args.steer_file.clone(),
        preview_s: args.preview_s,
        prediction_s: args.prediction_s,
        course_scale: args.course_scale,
        duration_s: args.duration,
        dt_s: args.dt,
        sample_s: args.sample,
        integrator: args.integrator,
        speed_control: args.speed_control,
        brake_at_s: args.brake_at,
        brake_torque_front_nm: args.brake_torque_front,
        brake_torque_rear_nm: args.brake_torque_rear,
        road_mu: args.road_mu.clone(),
        max_sideslip_deg: args.max_sideslip_deg,
    }
}

/// A manoeuvre of the command line checked and ready to run on a model: what `run`
/// runs once and each run of `sweep` runs on its own parameters.
pub struct Prepared {
    /// The run, from the options (`vehicle::hmmwv::study::Plan`).
    pub plan: Plan,
    /// The manoeuvre's command-line name.
    pub name: String,
    /// What the plots' titles add to the model and manoeuvre: tire, integrator and
    /// parameter file.
    conditions: String,
}

/// The manoeuvre of `args` on `model`: every option checked against its range and the
/// others, nothing run yet.
pub fn prepare<M: VehicleModel>(args: &RunArgs, model: &M) -> Result<Prepared, Failure> {
    let plan = Plan::new(&options(args), model, Spelling::Flags).map_err(Failure::BadInput)?;
    Ok(Prepared {
        name: plan.name(),
        conditions: conditions(args, &plan),
        plan,
    })
}

/// The tire set, integrator and parameter file of a run, as its plot's title says them.
fn conditions(args: &RunArgs, plan: &Plan) -> String {
    let tire = crate::tire_arg::title_of(args.params.tire.as_ref());
    let integrator = plan.integrator_text();
    let params = args
        .params
        .file
        .params
        .as_ref()
        .and_then(|path| path.file_name())
        .map_or_else(
            || "default parameters".to_owned(),
            |name| name.to_string_lossy().into_owned(),
        );
    let set = if args.params.file.set.is_empty() {
        ""
    } else {
        " + --set"
    };
    format!("{tire} tire, {integrator}, {params}{set}")
}

impl Prepared {
    /// The plots' title for model `M`.
    pub fn title<M: VehicleModel>(&self) -> String {
        format!(
            "{} {}, {} km/h; {}",
            M::NAME,
            self.name,
            self.plan.speed_kmh,
            self.conditions
        )
    }

    /// Runs it on `loaded`'s model, writing the CSV, manifest and PNG of `paths`.
    pub fn execute<M: VehicleModel>(
        &self,
        loaded: &Loaded<M>,
        args: &RunArgs,
        paths: &OutputPaths,
    ) -> Result<Written, Failure> {
        let plan = &self.plan;
        let settings = &plan.settings;
        let mut manifest =
            loaded.manifest("hmmwv", &paths.csv, settings.duration_s, settings.sample_s);
        for (key, value) in [
            ("manoeuvre", self.name.clone()),
            ("speed_kmh", plan.speed_kmh.to_string()),
            (
                "speed_control",
                format!("{:?}", args.speed_control).to_lowercase(),
            ),
            ("max_sideslip_deg", args.max_sideslip_deg.to_string()),
        ] {
            manifest.settings.insert(key.to_owned(), value);
        }
        if let Some(b) = &plan.braking {
            for (key, value) in [
                ("brake_at_s", b.start_s),
                ("brake_torque_front_nm", b.front_nm),
                ("brake_torque_rear_nm", b.rear_nm),
            ] {
                manifest.settings.insert(key.to_owned(), value.to_string());
            }
        }
        if let Some(spec) = &args.road_mu {
            manifest.settings.insert("road_mu".to_owned(), spec.clone());
        }
        run_and_write(
            &loaded.model,
            &plan.setup(),
            settings,
            paths,
            &self.title::<M>(),
            &[],
            manifest,
        )
    }
}

fn run_model<M: VehicleModel>(args: &RunArgs) -> Result<(), Failure> {
    let loaded = load_model::<M>(&args.params)?;
    let model = &loaded.model;
    let prepared = prepare(args, model)?;
    let name = &prepared.name;
    let csv_path = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{name}.csv")));
    let paths = OutputPaths::for_csv("--out", &csv_path)?;
    let written = prepared.execute(&loaded, args, &paths)?;
    let settings = &prepared.plan.settings;
    let peaks = written.peaks;
    println(format_args!(
        "{name}: {} samples to {} (manifest {}, plot {}); peak a_y {:.3} g, roll {:.2} deg, \
         yaw rate {:.2} deg/s; final vx {:.2} m/s",
        written.finished.report.samples,
        paths.csv.display(),
        paths.manifest.display(),
        paths.plot.display(),
        peaks.lateral_accel_g,
        peaks.roll_deg,
        peaks.yaw_rate_deg_s,
        peaks.final_vx_mps,
    ))?;
    println(format_args!(
        "  integrator: {}",
        steps_text(&settings.method, &written.finished.report)
    ))?;
    if let Some(driver) = prepared.plan.course_driver() {
        let title = prepared.title::<M>();
        let plan_path = paths.plot_named("course");
        let excursions = lane_excursions(model, &driver.path, &written.trajectory);
        plot_course_png(
            model,
            &written.trajectory,
            &driver.path,
            &excursions,
            &title,
            &plan_path,
        )
        .map_err(|error| Failure::Io(format!("`{}`: {error}", plan_path.display())))?;
        println(format_args!(
            "  plan view of the course: {}",
            plan_path.display()
        ))?;
        print_lane_excursions(&excursions)?;
    }
    if let Some(braking) = &prepared.plan.braking {
        print_braking(args.manoeuvre, braking, &written.trajectory)?;
    }
    written.finished.failure(&paths.csv).map_or(Ok(()), Err)
}

/// Prints the figures of a braking run.
fn print_braking(
    manoeuvre: Manoeuvre,
    braking: &BrakeApplication,
    trajectory: &Trajectory,
) -> Result<(), Failure> {
    if manoeuvre == Manoeuvre::BrakeInTurn {
        let Some(turn) = brake_in_turn(trajectory, braking.start_s) else {
            return println("  the run ended before the brake-in-turn figures could be read");
        };
        let ((v0, r0, a0), (v1, r1, a1)) = (turn.at_brakes, turn.after);
        return println(format_args!(
            "  brakes at {} s: {v0:.2} m/s, yaw rate {r0:.2} deg/s, a_y {a0:.3} g; \
             {TURN_READING_S} s later: {v1:.2} m/s, yaw rate {r1:.2} deg/s (x{:.3}), a_y \
             {a1:.3} g; mean deceleration {:.3} g; {:.2} m {} the circle",
            braking.start_s,
            r1 / r0,
            turn.mean_deceleration_g,
            turn.path_deviation_m.abs(),
            if turn.path_deviation_m >= 0.0 {
                "outside"
            } else {
                "inside"
            },
        ));
    }
    let Some(stop) = straight_braking(trajectory, braking.start_s) else {
        return println("  the run ended before the brakes");
    };
    let stopped = match (stop.stopping_distance_m, stop.stopping_time_s) {
        (Some(distance), Some(time)) => format!("stopped in {distance:.2} m and {time:.2} s"),
        _ => "not stopped by the end of the run".to_owned(),
    };
    println(format_args!(
        "  brakes at {} s from {:.2} m/s: {stopped}; mean deceleration {:.3} g; peak yaw \
         rate {:.2} deg/s; lateral drift {:.2} m",
        braking.start_s,
        stop.start_speed_mps,
        stop.mean_deceleration_g,
        stop.peak_yaw_rate_deg_s,
        stop.lateral_drift_m,
    ))
}

/// Prints how far the vehicle's footprint left each lane.
fn print_lane_excursions(excursions: &[LaneExcursion; 3]) -> Result<(), Failure> {
    for (name, lane) in LANE_NAMES.iter().zip(excursions) {
        println(format_args!(
            "  {name} lane (X {:.1}-{:.1} m, width {:.2} m): {}",
            lane.lane.start_m,
            lane.lane.end_m,
            lane.lane.width_m,
            lane_verdict(lane)
        ))?;
    }
    Ok(())
}
