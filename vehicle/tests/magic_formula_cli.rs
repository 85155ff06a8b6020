//! `hmmwv --model mf --tire mf:FILE.tir`: the study's three manoeuvres run with the Magic
//! Formula tire of the sample file, stay finite and physically plausible (lateral
//! acceleration inside the tire's friction limit, the turn's direction as the
//! handwheel's, close to the Calspan runs), the file's values reach the parameters, and
//! bad files or a model without the tire are refused.

use std::fs;

mod support;
use support::{hmmwv, path_str, scratch, stderr, stdout};

const SAMPLE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/HMMWV_Pac02Tire.tir");

/// The columns of a run's CSV.
fn columns(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header: Vec<String> = lines
        .next()
        .expect("a header")
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|line| {
            line.split(',')
                .map(|v| v.parse::<f64>().expect("a number"))
                .collect()
        })
        .collect();
    (header, rows)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let index = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("{name}"));
    rows.iter().map(|row| row[index]).collect()
}

/// Runs `manoeuvre` with `tire_args` and returns its lateral acceleration (g) and the
/// time (s).
fn run(
    dir: &std::path::Path,
    manoeuvre: &str,
    name: &str,
    tire_args: &[&str],
) -> (Vec<f64>, Vec<f64>) {
    let out = dir.join(format!("{name}.csv"));
    let mut args = vec!["run", manoeuvre, "--out", path_str(&out)];
    args.extend_from_slice(tire_args);
    let output = hmmwv(&args);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{args:?}: {}",
        stderr(&output)
    );
    let (header, rows) = columns(&fs::read_to_string(&out).unwrap());
    assert!(rows.len() > 100, "{manoeuvre}: {} rows", rows.len());
    assert!(
        rows.iter().flatten().all(|v| v.is_finite()),
        "{manoeuvre}: every value finite"
    );
    (
        column(&header, &rows, "lateral_accel_g"),
        column(&header, &rows, "time_s"),
    )
}

/// The tire's largest lateral friction coefficient over the loads: μ_y = PDY1 + PDY2 df_z
/// at the lightest load (df_z = −1; PDY2 < 0), camber 0 (the sample's LMUY is 1).
fn peak_friction() -> f64 {
    let tire = vehicle::tire::tir::read(&fs::read_to_string(SAMPLE).unwrap()).unwrap();
    let (pdy1, pdy2) = (tire.get("PDY1").unwrap(), tire.get("PDY2").unwrap());
    assert!(pdy2 < 0.0);
    pdy1 - pdy2
}

#[test]
fn the_three_manoeuvres_run_with_the_magic_formula_tire() {
    let dir = scratch("three_manoeuvres");
    let limit = peak_friction();
    let mf = ["--model", "mf", "--tire", &format!("mf:{SAMPLE}")].map(str::to_owned);
    let mf: Vec<&str> = mf.iter().map(String::as_str).collect();
    for manoeuvre in ["step-steer", "double-lane-change", "slalom"] {
        let (ay, time) = run(&dir, manoeuvre, &format!("mf-{manoeuvre}"), &mf);
        let (ay_calspan, _) = run(&dir, manoeuvre, &format!("calspan-{manoeuvre}"), &[]);
        let peak = ay.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let peak_calspan = ay_calspan.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            peak < limit,
            "{manoeuvre}: |a_y| {peak} g within the tire's friction {limit}"
        );
        assert!(peak > 0.1, "{manoeuvre}: the vehicle turns ({peak} g)");
        assert!(
            (peak - peak_calspan).abs() < 0.25 * peak_calspan,
            "{manoeuvre}: peak a_y {peak} g near the Calspan tire's {peak_calspan} g"
        );
        if manoeuvre == "step-steer" {
            // a right turn (handwheel -90 deg) held from 1.2 s, steady in its last 2 s
            let steady: Vec<f64> = time
                .iter()
                .zip(&ay)
                .filter(|(t, _)| **t > 8.0)
                .map(|(_, a)| *a)
                .collect();
            let mean = steady.iter().sum::<f64>() / steady.len() as f64;
            assert!(mean < -0.3, "steady right turn: {mean} g");
            // the speed hold's slow swing (the Calspan run's is 2 % of its a_y)
            let spread = steady.iter().fold(f64::MIN, |m, a| m.max(*a))
                - steady.iter().fold(f64::MAX, |m, a| m.min(*a));
            assert!(
                spread < 0.05 * mean.abs(),
                "steady: a_y spans {spread} g about {mean} g"
            );
        }
    }
}

#[test]
fn the_files_values_reach_the_parameters() {
    let dir = scratch("values");
    let text = fs::read_to_string(SAMPLE).unwrap();
    let changed = text
        .replace("PCX1                       = 1.7204", "PCX1 = 1.65")
        .replace("TYRESIDE                   = 'LEFT'", "TYRESIDE = 'RIGHT'");
    let file = dir.join("changed.tir");
    fs::write(&file, changed).unwrap();
    let tire = format!("mf:{}", path_str(&file));
    let output = hmmwv(&["params", "--model", "mf", "--tire", &tire]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let params = stdout(&output);
    assert!(params.contains("pcx1 = 1.65\n"), "{params}");
    assert!(params.contains("tyreside = 1.0\n"), "{params}");
    assert!(params.contains("fnomin = 35000.0\n"), "{params}");
}

#[test]
fn bad_files_and_models_without_the_tire_are_refused() {
    let dir = scratch("refused");
    let other = dir.join("fiala.tir");
    fs::write(&other, "[MODEL]\nPROPERTY_FILE_FORMAT = 'FIALA'\n").unwrap();
    let other_arg = format!("mf:{}", path_str(&other));
    let sample_arg = format!("mf:{SAMPLE}");
    let missing_arg = format!("mf:{}", path_str(&dir.join("missing.tir")));
    let out = dir.join("run.csv");
    let cases: [(&[&str], i32, &[&str]); 4] = [
        (
            &["--model", "mf", "--tire", &other_arg],
            2,
            &["line 2", "'FIALA'"],
        ),
        (&["--tire", &sample_arg], 2, &["--model mf"]),
        (
            &["--model", "mf", "--tire", &missing_arg],
            3,
            &["cannot read"],
        ),
        (&["--model", "mf", "--tire", "mf:"], 2, &["mf:FILE.tir"]),
    ];
    for (extra, code, named) in cases {
        let mut args = vec!["run", "step-steer", "--out", path_str(&out)];
        args.extend_from_slice(extra);
        let output = hmmwv(&args);
        let message = stderr(&output);
        assert_eq!(output.status.code(), Some(code), "{args:?}: {message}");
        for name in named {
            assert!(
                message.contains(name),
                "{args:?}: `{name}` not in {message}"
            );
        }
    }
    assert!(!out.exists(), "nothing is written for a refused tire");
}
