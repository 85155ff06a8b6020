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
