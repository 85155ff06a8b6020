//! `hmmwv plot` and `hmmwv sweep` as a user runs them: the overlay's difference table
//! is zero for a run against itself and the known values for a shifted copy, signals of
//! different units are refused, and a sweep's runs equal the single runs of the same
//! parameters.

use std::fs;
use std::path::Path;

mod support;
use support::{hmmwv, path_str, scratch, stderr, stdout};

/// The rows of a difference table written by `plot --table`, by column name.
fn table_rows(path: &Path) -> Vec<std::collections::HashMap<String, String>> {
    let mut reader = csv::Reader::from_path(path).expect("table");
    let headers = reader.headers().expect("headers").clone();
    reader
        .records()
        .map(|record| {
            let record = record.expect("row");
            headers
                .iter()
                .zip(record.iter())
                .map(|(h, v)| (h.to_owned(), v.to_owned()))
                .collect()
        })
        .collect()
}

fn number(row: &std::collections::HashMap<String, String>, column: &str) -> f64 {
    row[column].parse().expect(column)
}

/// A ramp and a pulse centred at 5 s, sampled every 10 ms over 10 s, with the times
/// shifted by `shift_s`: the same signals delayed by `shift_s`.
fn write_signals(path: &Path, shift_s: f64) {
    let mut text = String::from("time[s],ramp[m],pulse[m]\n");
    for k in 0..=1000 {
        let t = k as f64 * 0.01;
        let pulse = (-((t - 5.0) / 0.4_f64).powi(2)).exp();
        text.push_str(&format!("{},{t},{pulse}\n", t + shift_s));
    }
    fs::write(path, text).expect("signals");
}

#[test]
fn a_run_against_itself_differs_by_nothing() {
    let dir = scratch("itself");
    let csv = dir.join("step.csv");
    let run = hmmwv(&[
        "run",
        "step-steer",
        "--duration",
        "3",
        "--out",
        path_str(&csv),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let table = dir.join("table.csv");
    let plot = dir.join("overlay.png");
    let output = hmmwv(&[
        "plot",
        path_str(&csv),
        path_str(&csv),
        "--signals",
        "yaw_rate,roll,lateral_accel",
        "--out",
        path_str(&plot),
        "--table",
        path_str(&table),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        stdout(&output).contains("NRMSE 0.0000"),
        "{}",
        stdout(&output)
    );
    assert!(fs::metadata(&plot).expect("png").len() > 10_000);
    let rows = table_rows(&table);
    assert_eq!(rows.len(), 3);
    for row in &rows {
        assert_eq!(number(row, "nrmse"), 0.0);
        assert_eq!(number(row, "peak_error"), 0.0);
        assert_eq!(number(row, "lag_s"), 0.0);
        assert!(number(row, "peak_reference").abs() > 0.1, "{row:?}");
    }
}

#[test]
fn a_shifted_copy_gives_its_lag_and_the_ramp_s_known_nrmse() {
    let dir = scratch("shifted");
    let (reference, shifted) = (dir.join("reference.csv"), dir.join("shifted.csv"));
    write_signals(&reference, 0.0);
    write_signals(&shifted, 0.3);
    let table = dir.join("table.csv");
    let output = hmmwv(&[
        "plot",
        path_str(&reference),
        path_str(&shifted),
        "--signals",
        "ramp,pulse",
        "--table",
        path_str(&table),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(dir.join("reference-compare.png").exists());
    let rows = table_rows(&table);
    // Over the common 0.3 s to 10 s the delayed ramp is 0.3 m lower everywhere, and
    // the reference ramp spans 9.7 m there.
    let ramp = &rows[0];
    assert!((number(ramp, "nrmse") - 0.3 / 9.7).abs() < 1e-9, "{ramp:?}");
    let pulse = &rows[1];
    assert!((number(pulse, "lag_s") - 0.3).abs() < 1e-9, "{pulse:?}");
    assert!(number(pulse, "peak_error").abs() < 1e-9, "{pulse:?}");
    assert!(number(pulse, "nrmse") > 0.1, "{pulse:?}");
}

#[test]
fn signals_in_different_units_or_missing_are_refused() {
    let dir = scratch("units");
    let (radians, degrees) = (dir.join("rad.csv"), dir.join("deg.csv"));
    fs::write(&radians, "time[s],roll[rad]\n0,0\n1,0.1\n").unwrap();
    fs::write(&degrees, "time_s,roll_deg\n0,0\n1,5.7\n").unwrap();
    let output = hmmwv(&[
        "plot",
        path_str(&radians),
        path_str(&degrees),
        "--signals",
        "roll",
    ]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(
        message.contains("`rad`") && message.contains("`deg`"),
        "{message}"
    );
    let output = hmmwv(&["plot", path_str(&radians), "--signals", "yaw"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("no column `yaw`"),
        "{}",
        stderr(&output)
    );
}

/// The rows of a sweep's summary.
fn summary(dir: &Path) -> Vec<std::collections::HashMap<String, String>> {
    table_rows(&dir.join("summary.csv"))
}

#[test]
fn a_sweep_s_runs_equal_the_single_runs_of_their_parameters() {
    let dir = scratch("grid");
    let sweep_dir = dir.join("sweep");
    let output = hmmwv(&[
        "sweep",
        "step-steer",
        "--duration",
        "2.5",
        "--sweep",
        "ms=1800:2400:2",
        "--sweep",
        "hs=0.9:1.2:2",
        "--out-dir",
        path_str(&sweep_dir),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let rows = summary(&sweep_dir);
    let sets: Vec<(String, String)> = rows
        .iter()
        .map(|row| (row["ms"].clone(), row["hs"].clone()))
        .collect();
    let expected = [
        ("1800", "0.9"),
        ("1800", "1.2"),
        ("2400", "0.9"),
        ("2400", "1.2"),
    ];
    assert_eq!(sets, expected.map(|(m, h)| (m.to_owned(), h.to_owned())));
    assert!(rows.iter().all(|row| row["end"] == "completed"));
    assert!(sweep_dir.join("overlay.png").exists());
    for (index, (ms, hs)) in expected.iter().enumerate() {
        let single = dir.join(format!("single_{index}.csv"));
        let run = hmmwv(&[
            "run",
            "step-steer",
            "--duration",
            "2.5",
            "--set",
            &format!("ms={ms}"),
            "--set",
            &format!("hs={hs}"),
            "--out",
            path_str(&single),
        ]);
        assert!(run.status.success(), "{}", stderr(&run));
        let swept = fs::read(sweep_dir.join(format!("run_{index:04}.csv"))).unwrap();
        assert!(
            fs::read(&single).unwrap() == swept,
            "run {index} differs from its single run"
        );
        let manifest =
            fs::read_to_string(sweep_dir.join(format!("run_{index:04}.run.toml"))).unwrap();
        assert!(manifest.contains(&format!("ms = {ms}")), "{manifest}");
    }
    // Heavier bodies roll further in the same step.
    let roll = |row: &std::collections::HashMap<String, String>| number(row, "peak_roll_deg").abs();
    assert!(roll(&rows[2]) > roll(&rows[0]) && roll(&rows[3]) > roll(&rows[1]));
}

#[test]
fn random_sweeps_repeat_with_their_seed_and_stay_in_their_intervals() {
    let dir = scratch("random");
    let run = |seed: &str, out: &str| {
        let output = hmmwv(&[
            "sweep",
            "step-steer",
            "--duration",
            "0.5",
            "--sweep",
            "ms=1900:2300",
            "--sweep",
            "kt=300000:500000",
            "--random",
            "5",
            "--seed",
            seed,
            "--threads",
            "2",
            "--out-dir",
            path_str(&dir.join(out)),
        ]);
        assert!(output.status.success(), "{}", stderr(&output));
        summary(&dir.join(out))
    };
    let first = run("7", "a");
    let again = run("7", "b");
    let other = run("8", "c");
    assert_eq!(first.len(), 5);
    let values = |rows: &[std::collections::HashMap<String, String>]| {
        rows.iter()
            .map(|row| (number(row, "ms"), number(row, "kt")))
            .collect::<Vec<_>>()
    };
    assert_eq!(values(&first), values(&again));
    assert_ne!(values(&first), values(&other));
    for (ms, kt) in values(&first) {
        assert!((1900.0..2300.0).contains(&ms) && (300000.0..500000.0).contains(&kt));
    }
}

#[test]
fn a_diverging_run_is_kept_in_the_summary_and_exits_1() {
    let dir = scratch("diverging");
    let output = hmmwv(&[
        "sweep",
        "step-steer",
        "--max-sideslip-deg",
        "0.5",
        "--sweep",
        "ms=1800:2400:2",
        "--out-dir",
        path_str(&dir),
    ]);
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("2 of 2 runs stopped early"),
        "{}",
        stderr(&output)
    );
    for row in summary(&dir) {
        assert!(row["end"].contains("t = "), "{row:?}");
        assert!(dir.join(&row["csv"]).exists());
    }
}

#[test]
fn sweeps_are_refused_before_anything_runs() {
    let dir = scratch("refused");
    for (sweep, named) in [
        ("ms=100:2000:3", "outside its range"),
        ("nothing=1:2:3", "no parameter `nothing`"),
        ("ms=1800:2400", "needs --random"),
        ("ms=1800:2400:0", "[1, 1000]"),
        ("ms=1800", "NAME=FROM:TO"),
    ] {
        let output = hmmwv(&[
            "sweep",
            "step-steer",
            "--sweep",
            sweep,
            "--out-dir",
            path_str(&dir),
        ]);
        assert_eq!(output.status.code(), Some(2), "{sweep}");
        assert!(
            stderr(&output).contains(named),
            "{sweep}: {}",
            stderr(&output)
        );
    }
    let output = hmmwv(&[
        "sweep",
        "step-steer",
        "--sweep",
        "ms=1800:2400:101",
        "--sweep",
        "hs=0.9:1.2:100",
        "--out-dir",
        path_str(&dir),
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("more than 10000 runs"),
        "{}",
        stderr(&output)
    );
    assert!(
        fs::read_dir(&dir).unwrap().next().is_none(),
        "nothing is written"
    );
}
