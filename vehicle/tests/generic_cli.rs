//! `vehicle::cli` for a model declared here, called as a user's binary would call it
//! (`main_with_args` is `main` without the process): `run` with constant or table
//! inputs from the equilibrium, its CSV, manifest and plot; `linearize`,
//! `equilibrium`, `eom`; and refusals naming the option (exit code 2).

use std::fs;
use std::path::PathBuf;

use vehicle::cli::{main_with_args, Failure};

vehicle::model! {
    /// Two-mass quarter car on a road input, with gravity.
    pub QuarterCar {
        param ms: kg = 400.0 in 100.0..2000.0;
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
    }
}

fn scratch(test: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("generic_cli")
        .join(test);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn cli(args: &[&str]) -> Result<(), Failure> {
    let model = QuarterCar::default();
    main_with_args(
        &model,
        std::iter::once("quarter").chain(args.iter().copied()),
    )
}

fn bad_input(args: &[&str], named: &[&str]) {
    match cli(args) {
        Err(Failure::BadInput(message)) => {
            for name in named {
                assert!(
                    message.contains(name),
                    "{args:?}: `{name}` not in {message}"
                );
            }
        }
        other => panic!("{args:?}: {other:?}"),
    }
}

#[test]
fn run_streams_the_models_columns_from_the_equilibrium_with_a_manifest_and_a_plot() {
    let dir = scratch("run");
    let csv = dir.join("q.csv");
    cli(&[
        "run",
        "--input",
        "zr=0.01",
        "--duration",
        "1",
        "--sample",
        "0.1",
        "--plot",
        "zs,body_accel",
        "--out",
        csv.to_str().unwrap(),
    ])
    .expect("runs");
    let text = fs::read_to_string(&csv).expect("CSV");
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(
        header.starts_with("time[s],zs[m],zu[m],zs_dot[m/s],zu_dot[m/s],zr[m],body_accel"),
        "{header}"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|line| line.split(',').map(|f| f.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 11);
    assert_eq!(rows[3][0], 0.3);
    // the run starts at the static equilibrium on the raised road and stays there
    let first = &rows[0];
    let last = &rows[10];
    assert_eq!(first[5], 0.01);
    for column in 1..5 {
        assert!(
            (first[column] - last[column]).abs() < 1e-9,
            "column {column}"
        );
    }
    assert!(first[3].abs() < 1e-12 && first[6].abs() < 1e-9);
    let manifest: toml::Table = fs::read_to_string(dir.join("q.run.toml"))
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(manifest["model"].as_str(), Some("QuarterCar"));
    assert_eq!(manifest["status"].as_str(), Some("complete"));
    assert_eq!(manifest["samples"].as_integer(), Some(11));
    assert!(dir.join("q.png").exists());
}

#[test]
fn run_takes_inputs_from_a_table_of_named_columns() {
    let dir = scratch("table");
    let table = dir.join("road.csv");
    fs::write(&table, "time[s],zr[m]\n0,0\n0.5,0.02\n").unwrap();
    let csv = dir.join("t.csv");
    cli(&[
        "run",
        "--inputs",
        table.to_str().unwrap(),
        "--sample",
        "0.25",
        "--integrator",
        "dp54",
        "--out",
        csv.to_str().unwrap(),
    ])
    .expect("runs");
    let text = fs::read_to_string(&csv).unwrap();
    let zr: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(5).unwrap())
        .collect();
    // the table's last time is the default duration
    assert_eq!(zr, ["0", "0.01", "0.02"]);
    bad_input(
        &["run", "--inputs", dir.join("missing.csv").to_str().unwrap()],
        &["--inputs", "missing.csv"],
    );
}

#[test]
fn bad_options_are_refused_naming_them() {
    bad_input(&["run", "--input", "zq=1"], &["zq", "zr"]);
    bad_input(&["run", "--input", "zr=NaN"], &["zr", "finite"]);
    bad_input(
        &["run", "--duration", "NaN"],
        &["--duration", "[0.000001, 1000000] s"],
    );
    bad_input(
        &["run", "--integrator", "dp54", "--dt", "0.001"],
        &["--dt", "rk4 only"],
    );
    bad_input(&["run", "--rtol", "1e-3"], &["--rtol", "dp54"]);
    bad_input(
        &["run", "--dt", "0.1", "--sample", "0.01"],
        &["--dt", "--sample"],
    );
    bad_input(&["run", "--plot", "nope"], &["--plot", "nope"]);
    bad_input(&["run", "--out", "x.png"], &["--out", ".csv"]);
    bad_input(&["run", "--duration", "1e6", "--sample", "1e-6"], &["rows"]);
    bad_input(&["fly"], &["fly"]);
}

#[test]
fn parameters_come_from_partial_files_and_set_checked_by_the_models_table() {
    let dir = scratch("params");
    let file = dir.join("heavy.toml");
    fs::write(&file, "ms = 800.0\n").unwrap();
    let csv = dir.join("p.csv");
    cli(&[
        "run",
        "--params",
        file.to_str().unwrap(),
        "--set",
        "kt=250000",
        "--duration",
        "0.1",
        "--out",
        csv.to_str().unwrap(),
    ])
    .expect("runs");
    let manifest: toml::Table = fs::read_to_string(dir.join("p.run.toml"))
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(
        manifest["parameter_overrides"]["kt"].as_float(),
        Some(250000.0)
    );
    let defaulted: Vec<&str> = manifest["parameters_defaulted"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(defaulted, ["mu", "ks", "cs", "g"]);
    // the heavier body sits lower: zs at equilibrium is -(ms+mu) g/kt - ms g/ks
    let text = fs::read_to_string(&csv).unwrap();
    let zs: f64 = text
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    let expected = -(800.0 + 40.0) * 9.81 / 250000.0 - 800.0 * 9.81 / 2.0e4;
    assert!((zs - expected).abs() < 1e-12, "{zs} vs {expected}");
    bad_input(
        &["run", "--set", "ms=5000"],
        &["--set", "`ms`", "[100, 2000]"],
    );
    bad_input(
        &["linearize", "--set", "wheels=4"],
        &["--set", "unknown parameter `wheels`"],
    );
    let bad = dir.join("bad.toml");
    fs::write(&bad, "ms = 5000.0\nwheels = 4\n").unwrap();
    bad_input(
        &["equilibrium", "--params", bad.to_str().unwrap()],
        &["2 problems", "`ms`", "`wheels`"],
    );
    cli(&["params", "--set", "ms=500"]).expect("params");
}

#[test]
fn linearize_equilibrium_and_eom_run() {
    cli(&["linearize"]).expect("linearize");
    cli(&["linearize", "--input", "zr=0.05"]).expect("linearize on a raised road");
    cli(&[
        "linearize",
        "--state",
        "zs=0.01",
        "--response",
        "zr:body_accel",
    ])
    .expect("linearize at a given point with a response table");
    bad_input(
        &["linearize", "--state", "zq=1"],
        &["--state", "zq", "zs_dot"],
    );
    bad_input(
        &["linearize", "--response", "zr:zs"],
        &["--response", "`zs` is not an output"],
    );
    bad_input(
        &["linearize", "--response", "zr"],
        &["--response", "INPUT:OUTPUT"],
    );
    bad_input(
        &["equilibrium", "--response", "zr:body_accel"],
        &["--response", "linearize"],
    );
    cli(&["equilibrium", "--state", "zs=-0.2"]).expect("equilibrium from a guess");
    cli(&["equilibrium"]).expect("equilibrium");
    cli(&["eom"]).expect("eom");
    cli(&["--help"]).expect("help is not an error");
}

#[test]
fn export_c_writes_the_models_header_and_source_and_refuses_a_file_as_directory() {
    let dir = scratch("export-c").join("c");
    cli(&["export-c", dir.to_str().unwrap()]).expect("export-c");
    let c = <QuarterCar as vehicle::Model<4, 1, 1>>::C_SOURCE.expect("C source");
    assert_eq!(c.stem, "quarter_car");
    let header = fs::read_to_string(dir.join("quarter_car.h")).expect("the header");
    let source = fs::read_to_string(dir.join("quarter_car.c")).expect("the source");
    assert_eq!((header.as_str(), source.as_str()), (c.header, c.source));
    assert!(header.contains("void quarter_car_rhs(const QuarterCarModel *model"));
    assert!(source.contains("#include \"quarter_car.h\""));
    let file = dir.join("quarter_car.h");
    bad_input(
        &["export-c", file.to_str().unwrap()],
        &["export-c", "not a directory"],
    );
}
