//! `hmmwv run`, `linearize` and `params` with hostile input, as a user runs them: every
//! numeric option outside its stated range is refused with exit 2 naming the option and
//! the range, options that do not apply are refused, output paths are checked before
//! the run, runs of any length stream their CSV with a manifest beside it, the step
//! taken is reported, the modal table lists every eigenvalue once, parameter files may
//! be partial and report every problem, `--set` works on every command, a closed
//! standard output ends quietly and Ctrl-C keeps what was written (exit 130).

use std::fs;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod support;
use support::{hmmwv, path_str, scratch, stderr, stdout};

/// Asserts exit 2 with every one of `named` in the message.
fn refused(args: &[&str], named: &[&str]) {
    let output = hmmwv(args);
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {message}");
    for name in named {
        assert!(
            message.contains(name),
            "{args:?}: `{name}` not in {message}"
        );
    }
}

#[test]
fn absurd_and_non_finite_options_are_refused_naming_the_option_and_its_range() {
    let cases: [(&[&str], &[&str]); 12] = [
        (
            &["run", "step-steer", "--handwheel-deg", "NaN"],
            &["--handwheel-deg", "[-720, 720] deg"],
        ),
        (
            &["run", "step-steer", "--handwheel-deg", "1e6"],
            &["--handwheel-deg", "[-720, 720] deg"],
        ),
        (
            &["run", "step-steer", "--speed", "1e6"],
            &["--speed", "[1, 200] km/h"],
        ),
        (
            &["run", "step-steer", "--speed", "1e-9"],
            &["--speed", "[1, 200] km/h"],
        ),
        (
            &["run", "step-steer", "--duration", "1e9"],
            &["--duration", "[0.01, 3600] s"],
        ),
        (
            &["run", "step-steer", "--sample", "1e-7"],
            &["--sample", "[0.0001, 1] s"],
        ),
        (
            &["run", "step-steer", "--dt", "0.02"],
            &["--dt", "[0.00001, 0.01] s"],
        ),
        (
            &["run", "iso-lane-change", "--prediction-s", "1e6"],
            &["--prediction-s", "[0, 2] s"],
        ),
        (
            &["run", "iso-lane-change", "--course-scale", "1e-6"],
            &["--course-scale", "[0.5, 4]"],
        ),
        (
            &["run", "iso-lane-change", "--course-scale", "1e6"],
            &["--course-scale", "[0.5, 4]"],
        ),
        (
            &["linearize", "--speed", "1e300"],
            &["--speed", "[1, 200] km/h"],
        ),
        (
            &["linearize", "--speed", "inf"],
            &["--speed", "[1, 200] km/h"],
        ),
    ];
    for (args, named) in cases {
        refused(args, named);
    }
}

#[test]
fn long_runs_are_refused_before_they_start_not_killed_half_way() {
    let dir = scratch("long");
    // a steer file whose last time is 1e7 s gives a default duration beyond the range
    let steer = dir.join("late.csv");
    fs::write(&steer, "time_s,handwheel_deg\n0,0\n10000000,5\n").expect("steer file");
    refused(
        &["run", "steer-file", "--steer-file", path_str(&steer)],
        &["duration", "3600", "--duration"],
    );
    // more rows than a CSV is allowed
    refused(
        &[
            "run",
            "step-steer",
            "--duration",
            "3600",
            "--sample",
            "1e-4",
        ],
        &["--sample", "rows"],
    );
    let negative = dir.join("negative.csv");
    fs::write(&negative, "time_s,handwheel_deg\n-2,0\n-1,5\n").expect("steer file");
    refused(
        &["run", "steer-file", "--steer-file", path_str(&negative)],
        &["negative", "0 s"],
    );
}

#[test]
fn the_step_is_checked_against_the_integrator_and_the_one_taken_is_reported() {
    let dir = scratch("dt");
    refused(
        &["run", "step-steer", "--integrator", "dp54", "--dt", "0.001"],
        &["--dt", "rk4 only", "dp54"],
    );
    refused(
        &[
            "run",
            "step-steer",
            "--integrator",
            "implicit",
            "--dt",
            "0.001",
        ],
        &["--dt", "implicit"],
    );
    refused(
        &["run", "step-steer", "--dt", "0.005", "--sample", "0.002"],
        &["--dt", "--sample"],
    );
    let csv = dir.join("dt.csv");
    let output = hmmwv(&[
        "run",
        "step-steer",
        "--duration",
        "0.5",
        "--dt",
        "0.004",
        "--out",
        path_str(&csv),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    // 4 ms does not divide the 10 ms rows: steps end on every row, so some are shorter
    let report = stdout(&output);
    assert!(
        report.contains("steps from") && report.contains("to 4 ms"),
        "{report}"
    );
    let manifest = fs::read_to_string(dir.join("dt.run.toml")).expect("manifest");
    let manifest: toml::Table = manifest.parse().expect("TOML manifest");
    assert_eq!(manifest["requested_step_s"].as_float(), Some(0.004));
    let largest = manifest["steps"]["largest_s"]
        .as_float()
        .expect("largest step");
    assert!((largest - 0.004).abs() < 1e-12, "{largest}");
    assert_eq!(manifest["status"].as_str(), Some("complete"));
}

#[test]
fn output_paths_are_checked_before_the_run_and_never_overwrite_each_other() {
    let dir = scratch("paths");
    let png = dir.join("plot.png");
    refused(
        &["run", "step-steer", "--out", path_str(&png)],
        &["--out", ".csv"],
    );
    assert!(!png.exists());
    refused(
        &["run", "step-steer", "--out", "/dev/null"],
        &["--out", ".csv"],
    );
    assert!(!Path::new("/dev/null.png").exists());
    let as_dir = dir.join("dir.csv");
    fs::create_dir_all(&as_dir).expect("directory");
    refused(
        &["run", "step-steer", "--out", path_str(&as_dir)],
        &["--out", "not a regular file"],
    );
    let file = dir.join("file");
    fs::write(&file, "x").expect("file");
    let below_file = file.join("run.csv");
    refused(
        &["run", "step-steer", "--out", path_str(&below_file)],
        &["--out", "not a directory"],
    );
    refused(
        &[
            "linearize",
            "--speed",
            "50",
            "--plot",
            path_str(&dir.join("plot.svg")),
        ],
        &["--plot", ".png"],
    );
}

#[test]
fn the_csv_streams_with_clean_times_and_a_manifest_says_what_produced_it() {
    let dir = scratch("manifest");
    let csv = dir.join("run.csv");
    let params = dir.join("partial.toml");
    fs::write(&params, "ms = 2200.0\n").expect("params");
    let output = hmmwv(&[
        "run",
        "step-steer",
        "--duration",
        "1",
        "--sample",
        "0.05",
        "--params",
        path_str(&params),
        "--set",
        "kt=400000",
        "--out",
        path_str(&csv),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = fs::read_to_string(&csv).expect("CSV");
    let times: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(times.len(), 21);
    assert_eq!(times[7], "0.35");
    assert_eq!(times[20], "1");
    assert!(
        times.iter().all(|time| time.len() <= 4),
        "float noise in {times:?}"
    );
    assert!(text
        .lines()
        .all(|line| !line.split(',').any(|field| field == "-0")));
    let manifest: toml::Table = fs::read_to_string(dir.join("run.run.toml"))
        .expect("manifest")
        .parse()
        .expect("TOML");
    assert_eq!(manifest["program"].as_str(), Some("hmmwv"));
    assert_eq!(manifest["model"].as_str(), Some("Hmmwv14Published"));
    assert_eq!(manifest["status"].as_str(), Some("complete"));
    assert_eq!(manifest["samples"].as_integer(), Some(21));
    assert!(manifest["parameter_file"]
        .as_str()
        .unwrap()
        .ends_with("partial.toml"));
    assert_eq!(
        manifest["parameter_overrides"]["kt"].as_float(),
        Some(400000.0)
    );
    let defaulted: Vec<&str> = manifest["parameters_defaulted"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert!(defaulted.contains(&"iw") && !defaulted.contains(&"ms") && !defaulted.contains(&"kt"));
    assert!(manifest["command_line"].as_array().unwrap().len() > 5);
    assert!(manifest["model_source_hash"].as_str().unwrap().len() == 16);
    assert_eq!(
        manifest["settings"]["manoeuvre"].as_str(),
        Some("step-steer")
    );
}

#[test]
fn the_modal_table_lists_every_eigenvalue_once_without_nan() {
    let output = hmmwv(&["linearize", "--speed", "50"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(text.contains("28 eigenvalues"), "{text}");
    assert!(!text.contains("NaN"), "{text}");
    let rows: Vec<&str> = text
        .lines()
        .filter(|line| {
            ["zero ", "real ", "pair "]
                .iter()
                .any(|kind| line.starts_with(kind))
        })
        .collect();
    let count: usize = rows
        .iter()
        .map(|row| if row.starts_with("pair") { 2 } else { 1 })
        .sum();
    assert_eq!(count, 28, "{text}");
    // real and zero modes have no frequency or damping: f_n, f_d and zeta are "-"
    for row in rows.iter().filter(|row| !row.starts_with("pair")) {
        let fields: Vec<&str> = row.split_whitespace().collect();
        assert_eq!(&fields[3..6], ["-", "-", "-"], "{row}");
    }
    assert!(
        rows.iter()
            .any(|row| row.starts_with("pair") && row.contains("heave")),
        "{text}"
    );
}

#[test]
fn parameter_files_may_be_partial_and_report_every_problem() {
    let dir = scratch("params");
    let partial = dir.join("partial.toml");
    fs::write(&partial, "ms = 2500.0\n").expect("file");
    let output = hmmwv(&["params", "--params", path_str(&partial)]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stdout(&output).contains("\nms = 2500.0\n"));
    assert!(stdout(&output).contains("\nkt = 411121.0\n"));

    let bad = dir.join("bad.toml");
    fs::write(&bad, "wheel_count = 4\nms = -1.0\nkt = nan\ncolour = 2\n").expect("file");
    refused(
        &["linearize", "--speed", "50", "--params", path_str(&bad)],
        &["4 problems", "`wheel_count`", "`ms`", "`kt`", "`colour`"],
    );

    let coupled = dir.join("coupled.toml");
    fs::write(&coupled, stdout(&hmmwv(&["params", "--model", "coupled"]))).expect("file");
    refused(
        &["linearize", "--speed", "50", "--params", path_str(&coupled)],
        &["written for model `Hmmwv14`, not `Hmmwv14Published`"],
    );
}

#[test]
fn set_works_on_every_command_and_is_range_checked() {
    let dir = scratch("set");
    let output = hmmwv(&["params", "--set", "ms=2500"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stdout(&output).contains("\nms = 2500.0\n"));
    let heavier = hmmwv(&["linearize", "--speed", "50", "--set", "ms=3000"]);
    assert!(heavier.status.success(), "{}", stderr(&heavier));
    assert_ne!(
        stdout(&heavier),
        stdout(&hmmwv(&["linearize", "--speed", "50"]))
    );
    let csv = dir.join("set.csv");
    let run = hmmwv(&[
        "run",
        "step-steer",
        "--duration",
        "0.2",
        "--set",
        "ms=2500",
        "--out",
        path_str(&csv),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let ride = hmmwv(&[
        "ride",
        "--road",
        "bump:0.05,3",
        "--speed",
        "30",
        "--duration",
        "0.5",
        "--set",
        "ms=2500",
        "--out",
        path_str(&dir.join("ride")),
    ]);
    assert!(ride.status.success(), "{}", stderr(&ride));
    refused(
        &["params", "--set", "ms=-1"],
        &["--set", "`ms`", "[500, 10000] kg"],
    );
    refused(
        &["run", "step-steer", "--set", "wheels=4"],
        &["unknown parameter `wheels`"],
    );
    refused(
        &["linearize", "--speed", "50", "--set", "ms"],
        &["--set", "NAME=VALUE"],
    );
    refused(
        &["linearize", "--speed", "50", "--set", "ms=heavy"],
        &["--set", "`ms`", "must be a number"],
    );
}

#[test]
fn a_closed_stdout_ends_linearize_and_run_quietly() {
    let dir = scratch("closed");
    for args in [
        vec!["linearize", "--speed", "120"],
        vec![
            "run",
            "iso-lane-change",
            "--out",
            path_str(&dir.join("iso.csv")),
        ],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_hmmwv"))
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn");
        let mut first = String::new();
        BufReader::new(child.stdout.take().expect("stdout"))
            .read_line(&mut first)
            .expect("a line");
        let output = child.wait_with_output().expect("exit");
        assert_eq!(
            output.status.code(),
            Some(0),
            "{args:?}: {}",
            stderr(&output)
        );
        assert!(!stderr(&output).contains("panicked"), "{}", stderr(&output));
    }
}

#[test]
fn ctrl_c_flushes_the_csv_marks_the_manifest_and_exits_130() {
    let dir = scratch("interrupt");
    let csv = dir.join("long.csv");
    let child = Command::new(env!("CARGO_BIN_EXE_hmmwv"))
        .args([
            "run",
            "step-steer",
            "--duration",
            "3600",
            "--out",
            path_str(&csv),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let manifest = dir.join("long.run.toml");
    let started = Instant::now();
    while !(manifest.exists() && fs::metadata(&csv).is_ok_and(|m| m.len() > 0)) {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "the run did not start"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(500));
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(status.success());
    let output = child.wait_with_output().expect("exit");
    assert_eq!(output.status.code(), Some(130), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("interrupted"),
        "{}",
        stderr(&output)
    );
    let manifest: toml::Table = fs::read_to_string(&manifest)
        .expect("manifest")
        .parse()
        .expect("TOML");
    assert_eq!(manifest["status"].as_str(), Some("interrupted"));
    let samples = manifest["samples"].as_integer().expect("samples");
    let text = fs::read_to_string(&csv).expect("CSV kept");
    // every row recorded was flushed, and each is complete
    assert_eq!(text.lines().count() as i64, samples + 1);
    assert!(text.ends_with('\n'));
}

#[test]
fn both_hmmwv_forms_run_through_the_generic_command_line() {
    let dir = scratch("generic");
    for model in ["published", "coupled"] {
        let csv = dir.join(format!("{model}.csv"));
        let output = hmmwv(&[
            "generic",
            "--model",
            model,
            "run",
            "--input",
            "handwheel=0.05",
            "--duration",
            "0.2",
            "--initial",
            "zero",
            "--out",
            path_str(&csv),
        ]);
        assert!(output.status.success(), "{model}: {}", stderr(&output));
        let text = fs::read_to_string(&csv).expect("CSV");
        let header = text.lines().next().expect("header");
        // every state, input and output in SI with its declared unit
        assert!(
            header.starts_with("time[s],zs[m],theta[rad],phi[rad]"),
            "{header}"
        );
        for column in ["r[rad/s]", "handwheel[rad]", "lateral_accel[m/s^2]"] {
            assert!(
                header.split(',').any(|c| c == column),
                "{column} in {header}"
            );
        }
        assert_eq!(header.split(',').count(), 1 + 28 + 17 + 35);
        assert_eq!(text.lines().count(), 22);
        let manifest: toml::Table = fs::read_to_string(dir.join(format!("{model}.run.toml")))
            .expect("manifest")
            .parse()
            .expect("TOML");
        assert_eq!(manifest["status"].as_str(), Some("complete"));
    }
    let output = hmmwv(&["generic", "linearize"]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        stdout(&output).contains("28 eigenvalues"),
        "{}",
        stdout(&output)
    );
    refused(
        &["generic", "run", "--input", "thrust=1"],
        &["--input", "thrust", "handwheel"],
    );
    refused(
        &["generic", "run", "--set", "ms=1"],
        &["--set", "`ms`", "[500, 10000] kg"],
    );
}
