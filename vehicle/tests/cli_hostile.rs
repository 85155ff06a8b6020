//! The `hmmwv` program given hostile input, as a user would: a standard output that is
//! closed before the program writes, output paths that cannot be what they are used
//! for, `ride` options out of range or that do not apply, road files with absurd
//! heights or out of reach, runs that leave the model's validity; and the README's
//! commands that use the shipped sample files.

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

mod support;
use support::{hmmwv, path_str, scratch, stderr, stdout};

/// The repository's root (the workspace), where the README and `examples/` are.
fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("vehicle/ is inside the repository")
        .to_path_buf()
}

/// Runs `hmmwv args` with its standard output closed before it writes anything (the
/// read end of the pipe is dropped at once; every command computes before it prints)
/// and returns the exit code and standard error.
fn with_closed_stdout(args: &[&str]) -> (Option<i32>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_hmmwv"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the hmmwv binary starts");
    drop(child.stdout.take());
    let mut errors = String::new();
    child
        .stderr
        .take()
        .expect("stderr piped")
        .read_to_string(&mut errors)
        .expect("stderr readable");
    let status = child.wait().expect("the program ends");
    (status.code(), errors)
}

#[test]
fn a_closed_stdout_ends_every_printing_command_quietly_with_exit_0() {
    let dir = scratch("closed-stdout");
    let csv = dir.join("step.csv");
    let ride_out = dir.join("ride");
    let validate_out = dir.join("validate");
    let commands: [&[&str]; 6] = [
        &["linearize", "--speed", "120"],
        &[
            "run",
            "step-steer",
            "--duration",
            "1.5",
            "--out",
            path_str(&csv),
        ],
        &[
            "ride",
            "--road",
            "bump:0.05,3",
            "--speed",
            "30",
            "--duration",
            "1",
            "--out",
            path_str(&ride_out),
        ],
        &["validate", "--out", path_str(&validate_out)],
        &["params"],
        &["eom"],
    ];
    for args in commands {
        let (code, errors) = with_closed_stdout(args);
        assert_eq!(code, Some(0), "hmmwv {args:?}: {errors}");
        assert!(
            errors.is_empty(),
            "hmmwv {args:?} wrote to stderr: {errors}"
        );
    }
    // the commands still wrote their files
    assert!(csv.exists() && ride_out.join("ride.csv").exists());
    assert!(validate_out.join("slalom.csv").exists());
}

#[test]
fn a_stdout_that_cannot_be_written_fails_the_command_naming_it() {
    let full = fs::File::create("/dev/full").expect("/dev/full");
    let output = Command::new(env!("CARGO_BIN_EXE_hmmwv"))
        .args(["linearize", "--speed", "60"])
        .stdout(full)
        .output()
        .expect("the hmmwv binary runs");
    // an I/O failure (exit 3), not success and not a panic (101)
    assert_eq!(output.status.code(), Some(3), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("cannot write to standard output"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn a_standard_error_that_cannot_be_written_keeps_the_exit_code() {
    // bad input (exit 2) and a ride beyond the model's validity (warnings, exit 0),
    // both with nowhere to write their messages: the codes stand, nothing panics (101)
    let dir = scratch("stderr-full");
    let out = dir.join("rough");
    for (args, code) in [
        (vec!["run", "step-steer", "--speed", "-5"], 2),
        (
            vec![
                "ride",
                "--road",
                "iso8608:H",
                "--speed",
                "150",
                "--duration",
                "3",
                "--out",
            ],
            0,
        ),
    ] {
        let mut args: Vec<&str> = args;
        if code == 0 {
            args.push(path_str(&out));
        }
        let full = fs::File::create("/dev/full").expect("/dev/full");
        let output = Command::new(env!("CARGO_BIN_EXE_hmmwv"))
            .args(&args)
            .stderr(full)
            .output()
            .expect("the hmmwv binary runs");
        assert_eq!(output.status.code(), Some(code), "hmmwv {args:?}");
    }
}

#[test]
fn linearize_refuses_a_plot_path_that_is_not_png_before_any_work() {
    let dir = scratch("plot-extension");
    for name in ["tr.jpg", "tr"] {
        let path = dir.join(name);
        let output = hmmwv(&["linearize", "--speed", "60", "--plot", path_str(&path)]);
        assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
        assert!(
            stderr(&output).contains("--plot") && stderr(&output).contains(".png"),
            "{}",
            stderr(&output)
        );
        assert!(
            stdout(&output).is_empty(),
            "worked first: {}",
            stdout(&output)
        );
        assert!(!path.exists());
    }
}

#[test]
fn an_existing_file_as_an_output_directory_is_refused_naming_it() {
    let dir = scratch("out-is-a-file");
    let file = dir.join("taken");
    fs::write(&file, "keep me").expect("a file");
    let commands: [&[&str]; 2] = [
        &["ride", "--road", "bump:0.05,3", "--speed", "30"],
        &["validate"],
    ];
    for args in commands {
        let output = hmmwv(&[args, &["--out", path_str(&file)]].concat());
        assert_eq!(
            output.status.code(),
            Some(2),
            "{args:?}: {}",
            stderr(&output)
        );
        assert!(
            stderr(&output).contains("--out") && stderr(&output).contains("not a directory"),
            "{}",
            stderr(&output)
        );
        assert_eq!(fs::read_to_string(&file).expect("still there"), "keep me");
    }
}

#[test]
fn validate_help_lists_only_options_it_has() {
    let output = hmmwv(&["validate", "--help"]);
    assert!(output.status.success());
    let help = stdout(&output);
    assert!(help.contains("--integrator"), "{help}");
    assert!(!help.contains("--dt"), "validate has no --dt: {help}");
}

#[test]
fn ride_refuses_a_negative_seed_naming_the_option_and_its_range() {
    let output = hmmwv(&[
        "ride",
        "--road",
        "iso8608:C",
        "--speed",
        "30",
        "--seed",
        "-1",
    ]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(message.contains("--seed"), "{message}");
    assert!(message.contains(&format!("0 to {}", u64::MAX)), "{message}");
    assert!(!message.contains("unexpected argument"), "{message}");
}

#[test]
fn ride_refuses_random_road_options_for_other_roads() {
    let dir = scratch("ride-options");
    let profile = dir.join("profile.csv");
    fs::write(&profile, "distance_m,left_m,right_m\n0,0,0\n50,0.01,0\n").expect("profile");
    let road_file = format!("file:{}", path_str(&profile));
    let cases: [(&str, &str, &str); 3] = [
        ("bump:0.05,3", "--seed", "3"),
        ("step:0.05", "--coherence", "0.3"),
        (&road_file, "--seed", "7"),
    ];
    for (road, option, value) in cases {
        let output = hmmwv(&[
            "ride",
            "--road",
            road,
            "--speed",
            "30",
            option,
            value,
            "--out",
            path_str(&dir),
        ]);
        assert_eq!(output.status.code(), Some(2), "{road} {option}");
        assert!(
            stderr(&output).contains(option) && stderr(&output).contains("iso8608"),
            "{}",
            stderr(&output)
        );
        assert!(!dir.join("ride.csv").exists(), "ran anyway");
    }
}

/// The `a_wx`/`a_wy` part of the printed ride metrics.
fn horizontal_weighted(text: &str) -> String {
    let line = text
        .lines()
        .find(|line| line.starts_with("ISO 2631-1 weighted RMS"))
        .expect("the weighted RMS line");
    let start = line.find("a_wx").expect("a_wx");
    let end = line.find("; VDV").expect("VDV");
    line[start..end].to_owned()
}

#[test]
fn ride_prints_n_a_for_horizontal_accelerations_the_model_does_not_compute() {
    let dir = scratch("ride-n-a");
    let run = |model: &str| {
        let output = hmmwv(&[
            "ride",
            "--road",
            "iso8608:C",
            "--speed",
            "30",
            "--duration",
            "3",
            "--model",
            model,
            "--out",
            path_str(&dir.join(model)),
        ]);
        assert!(output.status.success(), "{}", stderr(&output));
        horizontal_weighted(&stdout(&output))
    };
    assert_eq!(run("published"), "a_wx (Wd) n/a, a_wy (Wd) n/a");
    let coupled = run("coupled");
    assert!(!coupled.contains("n/a"), "{coupled}");
    // the coupled form's values are numbers, and not zero
    for part in coupled.split(", ") {
        let value: f64 = part
            .split_whitespace()
            .nth(2)
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("no number in `{part}`"));
        assert!(value > 0.0, "{coupled}");
    }
}

#[test]
fn a_ride_beyond_the_model_warns_on_stderr_and_exits_0() {
    let dir = scratch("ride-validity");
    let output = hmmwv(&[
        "ride",
        "--road",
        "iso8608:H",
        "--speed",
        "150",
        "--out",
        path_str(&dir.join("rough")),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let warnings = stderr(&output);
    assert!(warnings.contains("warning"), "{warnings}");
    assert!(warnings.contains("suspension travel"), "{warnings}");
    assert!(warnings.contains("off the ground"), "{warnings}");
    assert!(
        !stdout(&output).contains("warning"),
        "warnings go to stderr"
    );
    // and to the manifest beside the CSV, with the run counted as complete
    let manifest = fs::read_to_string(dir.join("rough").join("ride.run.toml")).expect("manifest");
    let table: toml::Table = manifest.parse().expect("the manifest is TOML");
    assert_eq!(table["status"].as_str(), Some("complete"), "{manifest}");
    assert_eq!(table["seed"].as_integer(), Some(1), "{manifest}");
    let recorded = table["warnings"].as_array().expect("warnings");
    assert!(
        recorded
            .iter()
            .any(|w| w.as_str().unwrap_or("").contains("off the ground")),
        "{manifest}"
    );
    // a gentle bump stays inside: no warning
    let output = hmmwv(&[
        "ride",
        "--road",
        "bump:0.05,3",
        "--speed",
        "30",
        "--out",
        path_str(&dir.join("gentle")),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(stderr(&output).is_empty(), "{}", stderr(&output));
    let manifest = fs::read_to_string(dir.join("gentle").join("ride.run.toml")).expect("manifest");
    assert!(!manifest.contains("warnings"), "{manifest}");
}

#[test]
fn a_long_ride_streams_every_sample_to_the_csv_and_still_plots() {
    // 30 s at 1 kHz: more samples than the plots keep, all of them in the CSV
    let dir = scratch("ride-long");
    let output = hmmwv(&[
        "ride",
        "--road",
        "iso8608:B",
        "--speed",
        "40",
        "--duration",
        "30",
        "--out",
        path_str(&dir),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = fs::read_to_string(dir.join("ride.csv")).expect("ride CSV");
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 30_001);
    assert_eq!(
        rows[12_345].split(',').next(),
        Some("12.345"),
        "times are k·Δt"
    );
    assert_eq!(
        rows.last().and_then(|row| row.split(',').next()),
        Some("30")
    );
    assert!(dir.join("ride.png").exists() && dir.join("ride-psd.png").exists());
    // the printed RMS is that of the CSV's column, every sample counted
    let column: Vec<f64> = rows
        .iter()
        .map(|row| {
            row.split(',')
                .nth(2)
                .and_then(|v| v.parse().ok())
                .expect("a number")
        })
        .collect();
    let rms = (column.iter().map(|a| a * a).sum::<f64>() / column.len() as f64).sqrt();
    let printed = format!("RMS {rms:.3} m/s^2");
    assert!(
        stdout(&output).contains(&printed),
        "{printed}: {}",
        stdout(&output)
    );
}

/// `hmmwv ride` over a profile file with `body` after the header.
fn ride_over_profile(test: &str, body: &str) -> Output {
    let dir = scratch(test);
    let profile = dir.join("profile.csv");
    fs::write(&profile, format!("distance_m,left_m,right_m\n{body}")).expect("profile");
    let road = format!("file:{}", path_str(&profile));
    hmmwv(&[
        "ride",
        "--road",
        &road,
        "--speed",
        "36",
        "--duration",
        "2",
        "--out",
        path_str(&dir.join("out")),
    ])
}

#[test]
fn road_files_with_non_finite_or_absurd_heights_are_refused_with_the_line() {
    let cases = [
        ("0,0,0\n10,NaN,0\n", "line 3", "left_m"),
        ("0,0,0\n10,0,inf\n", "line 3", "right_m"),
        // a file in millimetres
        ("0,0,0\n10,0,0\n20,25,30\n", "line 4", "left_m"),
        ("0,-1.5,0\n10,0,0\n", "line 2", "left_m"),
    ];
    for (i, (body, line, column)) in cases.iter().enumerate() {
        let output = ride_over_profile(&format!("profile-height-{i}"), body);
        assert_eq!(output.status.code(), Some(2), "{body}");
        let message = stderr(&output);
        assert!(
            message.contains(line) && message.contains(column),
            "{body}: {message}"
        );
    }
}

#[test]
fn a_road_profile_out_of_the_vehicles_reach_is_refused() {
    // 36 km/h for 2 s: the front axle gets from 1.6 m to 21.6 m
    let ahead = ride_over_profile("profile-ahead", "500,0,0\n510,0.05,0.05\n");
    assert_eq!(ahead.status.code(), Some(2));
    assert!(
        stderr(&ahead).contains("starts at 500 m") && stderr(&ahead).contains("--duration"),
        "{}",
        stderr(&ahead)
    );
    let behind = ride_over_profile("profile-behind", "-50,0,0\n-20,0.05,0.05\n");
    assert_eq!(behind.status.code(), Some(2));
    assert!(
        stderr(&behind).contains("ends at -20 m"),
        "{}",
        stderr(&behind)
    );
    // one that the front axle reaches runs
    let reached = ride_over_profile("profile-reached", "15,0,0\n16,0.02,0.02\n40,0.02,0.02\n");
    assert!(reached.status.success(), "{}", stderr(&reached));
}

/// The arguments of the README's `hmmwv` command lines that `select` picks (the program
/// name and the comment after `#` dropped).
fn readme_commands(select: impl Fn(&str) -> bool) -> Vec<Vec<String>> {
    let readme = fs::read_to_string(repository().join("README.md")).expect("README.md");
    readme
        .lines()
        .filter(|line| line.starts_with("hmmwv ") && select(line))
        .map(|line| {
            let command = line.split('#').next().unwrap_or_default();
            command
                .split_whitespace()
                .skip(1)
                .map(str::to_owned)
                .collect()
        })
        .collect()
}

#[test]
fn the_readme_commands_with_the_shipped_sample_files_work() {
    let commands = readme_commands(|line| line.contains("examples/data/"));
    assert!(
        commands.len() >= 2,
        "the README uses the sample steer file and road profile: {commands:?}"
    );
    for file in ["steer.csv", "profile.csv"] {
        assert!(
            commands.iter().flatten().any(|arg| arg.contains(file)),
            "no README command uses examples/data/{file}"
        );
        assert!(repository().join("examples/data").join(file).is_file());
    }
    for (i, args) in commands.iter().enumerate() {
        let dir = scratch(&format!("readme-{i}"));
        // the outputs go to the scratch directory: `run` takes a CSV path, `ride` a
        // directory; the command runs from the repository's root, as the README says
        let out = if args[0] == "run" {
            dir.join("run.csv")
        } else {
            dir.clone()
        };
        let mut args = args.clone();
        if let Some(at) = args.iter().position(|arg| arg == "--out") {
            args.drain(at..at + 2);
        }
        args.extend(["--out".to_owned(), path_str(&out).to_owned()]);
        let output = Command::new(env!("CARGO_BIN_EXE_hmmwv"))
            .args(&args)
            .current_dir(repository())
            .output()
            .expect("the hmmwv binary runs");
        assert!(
            output.status.success(),
            "hmmwv {}: {}",
            args.join(" "),
            stderr(&output)
        );
        assert!(stderr(&output).is_empty(), "{}", stderr(&output));
    }
}

#[test]
fn the_readme_step_steer_with_the_thesis_tires_runs_through() {
    let commands = readme_commands(|line| {
        line.starts_with("hmmwv run step-steer") && line.contains("calspan-thesis")
    });
    let [command] = commands.as_slice() else {
        panic!("the README shows one step steer with the thesis tire set: {commands:?}");
    };
    let dir = scratch("readme-thesis");
    let csv = dir.join("step.csv");
    let mut args: Vec<&str> = command.iter().map(String::as_str).collect();
    args.extend(["--out", path_str(&csv)]);
    let output = hmmwv(&args);
    assert!(output.status.success(), "{args:?}: {}", stderr(&output));
}
