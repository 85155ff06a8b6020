//! A planar single-track (bicycle) model declared in the DSL: one body moving in the
//! ground plane with body-fixed speeds `vx, vy, r`, a steered front wheel frame, and
//! linear tires whose slip angles come from the derived contact-point velocities.
//!
//! The program is the model's command line (`vehicle::cli`): `run`, `linearize`,
//! `equilibrium`, `params`, `eom`. Its test runs held steers at several speeds through
//! the generic run path as one batch and checks the steady yaw-rate gain against the
//! textbook `r/δ = u / (L + K u²)` with understeer gradient `K = m (b/C_f − a/C_r) / L`.
//!
//! `cargo run --release --example bicycle -- run --initial given --state vx=20
//! --input delta=0.01 --duration 6 --out out/bicycle.csv --plot r,vy`

use std::process::ExitCode;

vehicle::model! {
    /// Planar single-track vehicle with linear tires.
    pub Bicycle {
        /// Mass.
        param m: kg = 1500.0;
        /// Yaw inertia.
        param iz: kg*m^2 = 2500.0;
        /// CG to front axle.
        param a: m = 1.2;
        /// CG to rear axle.
        param b: m = 1.6;
        /// Front axle cornering stiffness.
        param cf: N/rad = 80000.0;
        /// Rear axle cornering stiffness.
        param cr: N/rad = 100000.0;
        /// Front wheel steer angle.
        input delta: rad;

        frame vehicle in ground { planar: [xg, yg, psi], speeds: [vx, vy, r] }
        body chassis in vehicle { mass: m, inertia: [0, 0, iz] }
        frame front_wheel in vehicle { at: [a, 0, 0], rotate: [z(delta)] }
        point front_contact in front_wheel at [0, 0, 0];
        point rear_contact in vehicle at [-b, 0, 0];
        /// Slip angles from the contact points' velocities in the wheel frames.
        let alpha_f = -vel_y(front_contact, front_wheel) / vel_x(front_contact, front_wheel);
        let alpha_r = -vel_y(rear_contact, vehicle) / vx;
        force front_tire at front_contact in front_wheel = [0, cf * alpha_f, 0];
        force rear_tire at rear_contact in vehicle = [0, cr * alpha_r, 0];

        /// Lateral acceleration at the CG.
        output lateral_accel = der(vy) + vx * r;
    }
}

fn main() -> ExitCode {
    vehicle::cli::main(Bicycle::default())
}

#[cfg(test)]
mod tests {
    use super::*;
    use vehicle::batch::Batch;
    use vehicle::nalgebra::SVector;
    use vehicle::sim::{run, MemoryRecorder, Method, RunSpec, Stops};

    /// The steer step, rad.
    const STEER_RAD: f64 = 0.01;

    /// Steady yaw rate per steer angle after 6 s of a held steer at `speed` m/s, 1/s:
    /// the generic run path, RK4 at 1 ms, keeping only the last sample.
    fn simulated_yaw_gain(model: &Bicycle, speed: f64) -> f64 {
        let mut x0 = SVector::<f64, 6>::zeros();
        x0[Bicycle::IDX_VX] = speed;
        let mut steer =
            |t: f64, _: &SVector<f64, 6>| SVector::<f64, 1>::new(STEER_RAD * (t / 0.1).min(1.0));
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
        let wheelbase = p.a + p.b;
        let understeer = p.m * (p.b / p.cf - p.a / p.cr) / wheelbase;
        speed / (wheelbase + understeer * speed * speed)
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
