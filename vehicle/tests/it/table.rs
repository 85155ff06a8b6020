//! Handwheel tables: interpolation, validation, and CSV files with their errors.

use std::io::Write;

use vehicle::maneuver::{
    HandwheelProfile, HandwheelTable, LineProblem, SampleProblem, TableError, TableFileError,
    TableSample,
};

fn sample(time_s: f64, handwheel_deg: f64) -> TableSample {
    TableSample {
        time_s,
        handwheel_deg,
    }
}

#[test]
fn a_table_interpolates_linearly_and_holds_its_end_values() {
    let samples = [sample(1.0, 0.0), sample(2.0, 10.0), sample(4.0, -10.0)];
    let table = HandwheelTable::new(&samples[..]).expect("valid samples");
    for (t, expected) in [
        (0.0, 0.0),
        (1.0, 0.0),
        (1.5, 5.0),
        (2.0, 10.0),
        (3.0, 0.0),
        (3.5, -5.0),
        (4.0, -10.0),
        (9.0, -10.0),
    ] {
        assert!(
            (table.handwheel_deg(t) - expected).abs() < 1e-12,
            "at {t}: {}",
            table.handwheel_deg(t)
        );
    }
    let single = [sample(1.0, 7.0)];
    assert_eq!(
        HandwheelTable::new(&single[..])
            .expect("one sample")
            .handwheel_deg(0.0),
        7.0
    );
}

#[test]
fn bad_samples_do_not_make_a_table() {
    assert_eq!(HandwheelTable::new(&[][..]), Err(TableError::Empty));
    let repeated = [sample(0.0, 0.0), sample(1.0, 1.0), sample(1.0, 2.0)];
    assert_eq!(
        HandwheelTable::new(&repeated[..]),
        Err(TableError::Sample {
            index: 2,
            problem: SampleProblem::TimeNotIncreasing {
                previous_s: 1.0,
                time_s: 1.0
            }
        })
    );
    let not_finite = [sample(0.0, f64::INFINITY)];
    assert!(matches!(
        HandwheelTable::new(&not_finite[..]),
        Err(TableError::Sample {
            index: 0,
            problem: SampleProblem::NotFinite { .. }
        })
    ));
}

#[test]
fn a_csv_table_reads_with_comments_and_whitespace() {
    let text = "time_s,handwheel_deg\n# recorded trace\n0.0, 0.0\n 0.5 ,15\n1.0,-15.0\n";
    let table = HandwheelTable::from_csv(text.as_bytes()).expect("a good file");
    assert_eq!(
        table.samples(),
        &[sample(0.0, 0.0), sample(0.5, 15.0), sample(1.0, -15.0)]
    );
    assert!((table.handwheel_deg(0.75) - 0.0).abs() < 1e-12);
}

/// The error for `text`, which must be bad.
fn csv_error(text: &str) -> TableFileError {
    HandwheelTable::from_csv(text.as_bytes()).expect_err("a bad file")
}

#[test]
fn a_bad_csv_line_is_reported_with_its_number_and_problem() {
    let error = csv_error("time_s,handwheel_deg\n0,0\n0.1,abc\n");
    assert_eq!(
        error.to_string(),
        "line 3: handwheel_deg `abc` is not a number"
    );

    let error = csv_error("time_s,handwheel_deg\n0,0\n0.1\n");
    assert!(
        matches!(
            error,
            TableFileError::Line {
                line: 3,
                problem: LineProblem::FieldCount { found: 1 }
            }
        ),
        "{error}"
    );

    let error = csv_error("time_s,handwheel_deg\n0,0\n0.5,1\n0.5,2\n");
    assert_eq!(
        error.to_string(),
        "line 4: time 0.5 s does not follow 0.5 s; times must strictly increase"
    );

    let error = csv_error("time_s,handwheel_deg\n0,NaN\n");
    assert!(
        matches!(
            error,
            TableFileError::Line {
                line: 2,
                problem: LineProblem::Sample(SampleProblem::NotFinite { .. })
            }
        ),
        "{error}"
    );
}

#[test]
fn a_csv_file_needs_the_header_and_samples() {
    let error = csv_error("t,delta\n0,0\n");
    assert_eq!(
        error.to_string(),
        "line 1: header is `t,delta`; expected `time_s,handwheel_deg`"
    );
    assert!(matches!(
        csv_error("time_s,handwheel_deg\n"),
        TableFileError::NoSamples
    ));
}

#[test]
fn a_csv_file_is_read_from_disk_and_a_missing_one_is_named() {
    let path = std::env::temp_dir().join(format!("handwheel-table-{}.csv", std::process::id()));
    std::fs::File::create(&path)
        .and_then(|mut file| file.write_all(b"time_s,handwheel_deg\n0,0\n2,20\n"))
        .expect("a temporary file");
    let table = HandwheelTable::from_csv_file(&path);
    std::fs::remove_file(&path).expect("removing the temporary file");
    assert_eq!(table.expect("a good file").handwheel_deg(1.0), 10.0);

    let error = HandwheelTable::from_csv_file(&path).expect_err("the file is gone");
    assert!(matches!(error, TableFileError::Open { .. }));
    assert!(
        error.to_string().contains(&path.display().to_string()),
        "{error}"
    );
}
