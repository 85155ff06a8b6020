//! The `hmmwv` program as a user runs it: every subcommand, the CSV header, the
//! parameter file round trip, and exit code 2 with a message naming the problem for bad
//! arguments and bad files (1 for a diverged run, whose CSV is kept).

use std::fs;
use std::io::Read;
use std::process::{Command, Stdio};

mod support;
use support::{hmmwv, path_str, scratch, stderr, stdout};

const HEADER: &str = "time_s,handwheel_deg,road_wheel_deg,vx_mps,vy_mps,lateral_accel_g,\
yaw_rate_deg_s,roll_deg,pitch_deg,sideslip_deg,x_m,y_m,fz_fl_n,fz_fr_n,fz_rl_n,fz_rr_n,\
longitudinal_accel_g,slip_angle_fl_deg,slip_angle_fr_deg,slip_angle_rl_deg,slip_angle_rr_deg,\
slip_ratio_fl,slip_ratio_fr,slip_ratio_rl,slip_ratio_rr,fx_fl_n,fx_fr_n,fx_rl_n,fx_rr_n,\
fy_fl_n,fy_fr_n,fy_rl_n,fy_rr_n";

#[test]
fn run_step_steer_writes_the_csv_with_the_specified_header_and_a_png() {
    let dir = scratch("step");
    let csv = dir.join("step.csv");
    let output = hmmwv(&[
        "run",
        "step-steer",
        "--duration",
        "2",
        "--out",
        path_str(&csv),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = fs::read_to_string(&csv).expect("CSV written");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(HEADER));
    let rows: Vec<Vec<f64>> = lines
        .map(|line| {
            line.split(',')
                .map(|v| v.parse().expect("number"))
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 201, "2 s at the default 10 ms sample");
    assert!(dir.join("step.png").exists());
    // The tire channels: in the published form's planar equations the four tire
    // forces, turned into the body frame by the road-wheel angle at the front, are the
    // whole vehicle's mass (2086.5 kg body, 2 × 127.9 and 2 × 130 kg wheels) times
    // a_x and a_y at every sample; each slip angle has its lateral force's sign.
    let column = |name: &str| HEADER.split(',').position(|h| h == name).expect(name);
    let mass = 2086.5 + 2.0 * (127.9 + 130.0);
    for row in &rows[101..] {
        let delta = row[column("road_wheel_deg")].to_radians();
        let (mut x, mut y) = (0.0, 0.0);
        for corner in ["fl", "fr", "rl", "rr"] {
            let steer = if corner.starts_with('f') { delta } else { 0.0 };
            let fx = row[column(&format!("fx_{corner}_n"))];
            let fy = row[column(&format!("fy_{corner}_n"))];
            x += fx * steer.cos() - fy * steer.sin();
            y += fx * steer.sin() + fy * steer.cos();
            let alpha = row[column(&format!("slip_angle_{corner}_deg"))];
            assert!(alpha * fy > 0.0, "{corner}: {alpha} deg, {fy} N");
        }
        let ax = mass * 9.81 * row[column("longitudinal_accel_g")];
        let ay = mass * 9.81 * row[column("lateral_accel_g")];
        assert!(
            (x - ax).hypot(y - ay) < 1e-9 * ax.hypot(ay),
            "t = {}: forces ({x}, {y}) N, m a = ({ax}, {ay}) N",
            row[0]
        );
    }
    // The default RK4 step at 120 km/h (the wheel spins allow the speed hold's period).
    assert!(
        stdout(&output).contains("integrator: RK4, step 10 ms"),
        "{}",
        stdout(&output)
    );
}

#[test]
fn the_other_manoeuvres_and_integrators_run() {
    let dir = scratch("manoeuvres");
    let steer = dir.join("steer.csv");
    fs::write(&steer, "time_s,handwheel_deg\n0,0\n0.5,10\n1,0\n").expect("steer file");
    let runs: [&[&str]; 3] = [
        &[
            "double-lane-change",
            "--duration",
            "1",
            "--integrator",
            "dp54",
        ],
        &[
            "slalom",
            "--duration",
            "1",
            "--integrator",
            "implicit",
            "--speed-control",
            "coast",
        ],
        &[
            "steer-file",
            "--steer-file",
            path_str(&steer),
            "--speed",
            "60",
        ],
    ];
    for (index, run) in runs.iter().enumerate() {
        let csv = dir.join(format!("run{index}.csv"));
        let mut args = vec!["run"];
        args.extend_from_slice(run);
        args.extend_from_slice(&["--out", path_str(&csv)]);
        let output = hmmwv(&args);
        assert!(output.status.success(), "{run:?}: {}", stderr(&output));
        assert!(fs::read_to_string(&csv).expect("CSV").starts_with(HEADER));
    }
}

#[test]
fn iso_lane_change_reports_each_lane() {
    let dir = scratch("iso-lane-change");
    let csv = dir.join("iso.csv");
    let output = hmmwv(&[
        "run",
        "iso-lane-change",
        "--speed",
        "50",
        "--out",
        path_str(&csv),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let report = stdout(&output);
    for lane in ["entry lane", "offset lane", "exit lane"] {
        let line = report
            .lines()
            .find(|line| line.contains(lane))
            .unwrap_or_else(|| panic!("{lane} missing: {report}"));
        assert!(line.ends_with("clean"), "{line}");
    }
    assert!(fs::read_to_string(&csv).expect("CSV").starts_with(HEADER));
    assert!(dir.join("iso.course.png").exists(), "{report}");
}

#[test]
fn validate_writes_every_run_and_prints_the_band_table_and_strict_gates_on_it() {
    let dir = scratch("validate");
    let output = hmmwv(&["validate", "--strict", "--out", path_str(&dir)]);
    let table = stdout(&output);
    // --strict: exit code 1 exactly when a row is outside its band.
    let misses = table.lines().filter(|line| line.ends_with("FAIL")).count();
    let expected_code = if misses == 0 { 0 } else { 1 };
    assert_eq!(
        output.status.code(),
        Some(expected_code),
        "{table}{}",
        stderr(&output)
    );
    for run in ["step-90deg-120kmh", "double-lane-change", "slalom"] {
        assert!(table.contains(run), "{table}");
        assert!(dir.join(format!("{run}.csv")).exists());
        assert!(dir.join(format!("{run}.png")).exists());
    }
    assert!(table.contains("rows in their bands"), "{table}");
}

#[test]
fn eom_prints_the_equations_and_operation_counts() {
    for format in ["markdown", "latex"] {
        let output = hmmwv(&["eom", "--format", format]);
        assert!(output.status.success(), "{}", stderr(&output));
        let text = stdout(&output);
        assert!(
            text.contains("rhs:") && text.contains("jacobian_x:"),
            "{text}"
        );
    }
    let latex = stdout(&hmmwv(&["eom", "--format", "latex"]));
    assert!(
        latex.starts_with("\\documentclass") && latex.trim_end().ends_with("\\end{document}"),
        "a complete document"
    );
    // the tire loads are named subexpressions, not expanded at every use (730 KB)
    assert!(latex.contains("f_{z,fl} &="), "fz_fl defined once");
    assert!(latex.len() < 200_000, "{} bytes", latex.len());
}

#[test]
fn a_reader_that_stops_early_ends_eom_quietly() {
    // The equations (some 700 kB) outgrow the pipe's buffer, so the writer meets the
    // closed pipe.
    let mut child = Command::new(env!("CARGO_BIN_EXE_hmmwv"))
        .arg("eom")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the hmmwv binary runs");
    let mut first = [0_u8; 16];
    child
        .stdout
        .take()
        .expect("piped stdout")
        .read_exact(&mut first)
        .expect("the first bytes");
    // The pipe's reading end is closed here, like `hmmwv eom | head -c 16`.
    let output = child.wait_with_output().expect("hmmwv ends");
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stderr(&output).is_empty(), "{}", stderr(&output));
}

#[test]
fn linearize_prints_the_ride_modes() {
    let output = hmmwv(&["linearize", "--speed", "50"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    for mode in ["heave", "roll", "pitch", "wheel hop"] {
        assert!(text.contains(mode), "{text}");
    }
}

#[test]
fn the_printed_parameter_file_reads_back() {
    let dir = scratch("params");
    let output = hmmwv(&["params"]);
    assert!(output.status.success());
    let text = stdout(&output);
    assert!(
        text.contains("# unit: kg; allowed: [500, 10000]\nms = 2086.5"),
        "{text}"
    );
    let file = dir.join("params.toml");
    fs::write(&file, &text).expect("params file");
    let output = hmmwv(&["linearize", "--speed", "50", "--params", path_str(&file)]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert_eq!(
        stdout(&output),
        stdout(&hmmwv(&["linearize", "--speed", "50"]))
    );
}

/// Runs `linearize` with the default parameter file edited by `edit`; returns stderr
/// after checking exit code 2.
fn refused_params(test: &str, edit: impl Fn(String) -> String) -> String {
    let dir = scratch(test);
    let file = dir.join("params.toml");
    fs::write(&file, edit(stdout(&hmmwv(&["params"])))).expect("params file");
    let output = hmmwv(&["linearize", "--speed", "50", "--params", path_str(&file)]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    stderr(&output)
}

#[test]
fn bad_parameter_files_are_refused_naming_the_field() {
    let unknown = refused_params("unknown", |text| text + "wheel_count = 4\n");
    assert!(
        unknown.contains("unknown parameter `wheel_count`"),
        "{unknown}"
    );
    let negative = refused_params("negative", |text| text.replace("ms = 2086.5", "ms = -1.0"));
    assert!(
        negative.contains("`ms`") && negative.contains("[500, 10000] kg"),
        "{negative}"
    );
    let nan = refused_params("nan", |text| text.replace("kt = 411121.0", "kt = nan"));
    assert!(nan.contains("`kt`") && nan.contains("NaN"), "{nan}");
    let radius = refused_params("radius", |text| text.replace("re = 0.454", "re = 0.0"));
    assert!(radius.contains("`re`"), "{radius}");
    let syntax = refused_params("syntax", |text| text + "this is not toml\n");
    assert!(syntax.contains("TOML"), "{syntax}");
}

#[test]
fn bad_arguments_exit_2_naming_the_problem() {
    let cases: [(&[&str], &str); 7] = [
        (&["run", "warp-drive"], "warp-drive"),
        (&["run", "step-steer", "--speed", "-5"], "--speed"),
        (&["run", "step-steer", "--integrator", "euler"], "euler"),
        (&["run", "step-steer", "--model", "coupled2"], "coupled2"),
        (&["run", "steer-file"], "--steer-file"),
        (
            &["run", "step-steer", "--course-scale", "2"],
            "iso-lane-change",
        ),
        (
            &["run", "iso-lane-change", "--preview-s", "0"],
            "--preview-s",
        ),
    ];
    for (args, named) in cases {
        let output = hmmwv(args);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert!(
            stderr(&output).contains(named),
            "{args:?}: {}",
            stderr(&output)
        );
    }
}

#[test]
fn a_bad_steer_file_exits_2_with_its_line() {
    let dir = scratch("steer");
    let steer = dir.join("steer.csv");
    fs::write(&steer, "time_s,handwheel_deg\n0,0\n0,5\n").expect("steer file");
    let output = hmmwv(&["run", "steer-file", "--steer-file", path_str(&steer)]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("line 3"), "{}", stderr(&output));
}

#[test]
fn a_diverged_run_exits_1_with_time_and_state_keeps_its_csv_and_marks_its_manifest() {
    let dir = scratch("diverged");
    let csv = dir.join("spin.csv");
    let output = hmmwv(&[
        "run",
        "step-steer",
        "--duration",
        "3",
        "--max-sideslip-deg",
        "0.5",
        "--out",
        path_str(&csv),
    ]);
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    let message = stderr(&output);
    assert!(
        message.contains("sideslip") && message.contains("t = 1."),
        "{message}"
    );
    assert!(message.contains("vx="), "{message}");
    let rows = fs::read_to_string(&csv).expect("CSV kept").lines().count();
    assert!(rows > 100 && rows < 301, "{rows} rows");
    // the manifest beside it says how the run ended
    let manifest: toml::Table = fs::read_to_string(dir.join("spin.run.toml"))
        .expect("manifest")
        .parse()
        .expect("TOML");
    assert_eq!(manifest["status"].as_str(), Some("diverged"));
    assert!(manifest["stop_reason"]
        .as_str()
        .unwrap()
        .contains("sideslip"));
}

#[test]
fn ride_over_a_bump_writes_the_ride_csv_and_both_plots_and_prints_the_metrics() {
    let dir = scratch("ride");
    let output = hmmwv(&[
        "ride",
        "--road",
        "bump:0.05,3",
        "--speed",
        "30",
        "--duration",
        "3",
        "--out",
        path_str(&dir),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = fs::read_to_string(dir.join("ride.csv")).expect("ride CSV written");
    let header = text.lines().next().expect("header");
    assert!(header.starts_with("time_s,distance_m,body_vertical_accel_mps2,pitch_accel_radps2"));
    assert!(header.ends_with("travel_rr_m,fz_fl_n,fz_fr_n,fz_rl_n,fz_rr_n"));
    assert_eq!(text.lines().count(), 1 + 3001, "3 s every 1 ms");
    assert!(dir.join("ride.png").exists() && dir.join("ride-psd.png").exists());
    let printed = stdout(&output);
    for metric in ["a_wz (Wk)", "VDV_z", "dynamic load coeff.", "wheel lift"] {
        assert!(
            printed.contains(metric),
            "{metric} missing from:\n{printed}"
        );
    }
}

#[test]
fn ride_on_a_random_road_is_reproducible_from_its_seed() {
    let run = |name: &str, seed: &str| {
        let dir = scratch(name);
        let args = [
            "ride",
            "--road",
            "iso8608:C",
            "--speed",
            "50",
            "--duration",
            "1",
        ];
        let output = hmmwv(&[&args[..], &["--seed", seed, "--out", path_str(&dir)]].concat());
        assert!(output.status.success(), "{}", stderr(&output));
        fs::read_to_string(dir.join("ride.csv")).expect("ride CSV written")
    };
    assert_eq!(run("ride-seed-a", "7"), run("ride-seed-b", "7"));
    assert_ne!(run("ride-seed-a", "7"), run("ride-seed-c", "8"));
}

#[test]
fn ride_refuses_bad_arguments_naming_the_argument_and_its_range() {
    let dir = scratch("ride-bad");
    for (args, expected) in [
        (
            vec!["--road", "bump:0.9,2", "--speed", "30"],
            "height 0.9 m is outside",
        ),
        (
            vec!["--road", "iso8608:Q", "--speed", "30"],
            "not one of A..H",
        ),
        (
            vec!["--road", "gravel", "--speed", "30"],
            "expected one of bump:H,L",
        ),
        (
            vec!["--road", "bump:0.1,2", "--speed", "400"],
            "--speed 400 is outside 1..=150 km/h",
        ),
        (
            vec!["--road", "iso8608:C", "--speed", "30", "--coherence", "2"],
            "--coherence 2",
        ),
        (
            vec!["--road", "file:/nonexistent.csv", "--speed", "30"],
            "cannot open",
        ),
    ] {
        let output = hmmwv(&[&["ride"][..], &args, &["--out", path_str(&dir)]].concat());
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert!(
            stderr(&output).contains(expected),
            "{args:?}: {}",
            stderr(&output)
        );
    }
}

#[test]
fn linearize_prints_the_transmissibility_table_and_draws_its_plot() {
    let dir = scratch("transmissibility");
    let png = dir.join("transmissibility.png");
    let output = hmmwv(&["linearize", "--speed", "60", "--plot", path_str(&png)]);
    assert!(output.status.success(), "{}", stderr(&output));
    let printed = stdout(&output);
    assert!(printed.contains("Ride transmissibility"), "{printed}");
    let rows = printed
        .lines()
        .skip_while(|line| !line.trim_start().starts_with("f [Hz]"))
        .skip(1)
        .take_while(|line| line.split_whitespace().count() == 9)
        .count();
    assert_eq!(rows, 19, "one-third octaves 0.5 to 31.5 Hz:\n{printed}");
    assert!(png.exists());
}

/// The rows of a study CSV as numbers.
fn csv_rows(path: &std::path::Path) -> Vec<Vec<f64>> {
    fs::read_to_string(path)
        .expect("CSV written")
        .lines()
        .skip(1)
        .map(|line| {
            line.split(',')
                .map(|v| v.parse().expect("number"))
                .collect()
        })
        .collect()
}

#[test]
fn the_damper_table_model_runs_and_with_linear_curves_is_the_published_run() {
    let dir = scratch("damper_table");
    let params = stdout(&hmmwv(&["params", "--model", "damper-table"]));
    for name in ["front_damper_0", "front_damper_2", "rear_damper_1"] {
        assert!(params.contains(name), "{name} in\n{params}");
    }
    let run = |name: &str, model: &str, set: &[&str]| {
        let csv = dir.join(format!("{name}.csv"));
        let mut args = vec![
            "run",
            "step-steer",
            "--duration",
            "1.5",
            "--model",
            model,
            "--out",
            path_str(&csv),
        ];
        for s in set {
            args.extend(["--set", s]);
        }
        let output = hmmwv(&args);
        assert!(output.status.success(), "{name}: {}", stderr(&output));
        csv_rows(&csv)
    };
    let published = run("published", "published", &[]);
    let linear = run(
        "linear",
        "damper-table",
        &[
            "front_damper_0=-1",
            "front_damper_2=1",
            "rear_damper_0=-1",
            "rear_damper_2=1",
        ],
    );
    let asymmetric = run("asymmetric", "damper-table", &[]);
    assert_eq!(published.len(), linear.len());
    let roll = HEADER.split(',').position(|h| h == "roll_deg").unwrap();
    let mut largest_difference: f64 = 0.0;
    for ((p, l), a) in published.iter().zip(&linear).zip(&asymmetric) {
        for (x, y) in p.iter().zip(l) {
            assert!((x - y).abs() <= 1e-6 * (1.0 + x.abs()), "{x} vs {y}");
        }
        largest_difference = largest_difference.max((a[roll] - p[roll]).abs());
    }
    assert!(
        largest_difference > 1e-4,
        "the asymmetric dampers change the roll response"
    );
}
