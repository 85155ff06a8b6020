//! Braking and road friction as a user runs them: straight-line stops on two road
//! frictions land between the hand values of a locked-wheel stop at the tire's peak and
//! at its sliding friction, split-μ pulls the vehicle towards the grippier side, braking
//! in a turn reports its figures, friction files and options are checked.

use std::fs;

mod support;
use support::{hmmwv, path_str, scratch, stderr, stdout};

/// The number after `label` in `text`.
fn figure(text: &str, label: &str) -> f64 {
    let start = text
        .find(label)
        .unwrap_or_else(|| panic!("`{label}` in {text}"))
        + label.len();
    text[start..]
        .trim_start()
        .split(|c: char| c != '-' && c != '.' && !c.is_ascii_digit())
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("a number after `{label}` in {text}"))
}

/// Stopping distance from `v0` when the deceleration rises linearly to `a` over
/// `ramp_s` and then stays: `v0 τ − a τ²/6 + (v0 − a τ/2)² / (2a)`.
fn hand_stopping_distance(v0: f64, a: f64, ramp_s: f64) -> f64 {
    v0 * ramp_s - a * ramp_s.powi(2) / 6.0 + (v0 - a * ramp_s / 2.0).powi(2) / (2.0 * a)
}

#[test]
fn straight_stops_lie_between_peak_and_sliding_friction() {
    let dir = scratch("straight");
    // The HMMWV's Calspan tire: μ0 = 0.85 at small slip, μ0 (1 − K_μ) = μ0 × 0.876 when
    // the wheel slides; 4000 N·m per wheel locks every wheel, so the stop lies between
    // the hand values of those two frictions (g = 9.81, brakes ramped over 0.2 s).
    for mu in [0.85, 0.4] {
        let csv = dir.join(format!("mu{mu}.csv"));
        let output = hmmwv(&[
            "run",
            "straight-braking",
            "--road-mu",
            &mu.to_string(),
            "--out",
            path_str(&csv),
        ]);
        assert!(output.status.success(), "{}", stderr(&output));
        let text = stdout(&output);
        let distance = figure(&text, "stopped in");
        let v0 = 100.0 / 3.6;
        let peak = hand_stopping_distance(v0, mu * 9.81, 0.2);
        let sliding = hand_stopping_distance(v0, mu * (1.0 - 0.124) * 9.81, 0.2);
        assert!(
            peak < distance && distance < sliding,
            "μ {mu}: {distance} m outside [{peak}, {sliding}] m"
        );
        assert!(figure(&text, "lateral drift").abs() < 0.05, "{text}");
        assert!(figure(&text, "peak yaw rate").abs() < 1.0, "{text}");
        // The run ends at the stop, as completed, with the stop in its samples.
        let manifest = fs::read_to_string(dir.join(format!("mu{mu}.run.toml"))).unwrap();
        assert!(manifest.contains("status = \"complete\""), "{manifest}");
    }
}

#[test]
fn split_mu_pulls_towards_the_grippier_side() {
    let dir = scratch("split");
    let mut drifts = Vec::new();
    for split in ["0.9:0.3", "0.3:0.9"] {
        let output = hmmwv(&[
            "run",
            "straight-braking",
            "--road-mu",
            split,
            "--brake-torque-front",
            "1500",
            "--brake-torque-rear",
            "700",
            "--out",
            path_str(&dir.join("split.csv")),
        ]);
        assert!(output.status.success(), "{}", stderr(&output));
        let text = stdout(&output);
        drifts.push((
            figure(&text, "peak yaw rate"),
            figure(&text, "lateral drift"),
        ));
    }
    let ((yaw_left, drift_left), (yaw_right, drift_right)) = (drifts[0], drifts[1]);
    // A grippier left side yaws the vehicle left (positive, ISO 8855) and mirrored.
    assert!(yaw_left > 1.0 && drift_left > 1.0, "{drifts:?}");
    assert!((yaw_left + yaw_right).abs() < 1e-6 * yaw_left, "{drifts:?}");
    assert!(
        (drift_left + drift_right).abs() < 1e-6 * drift_left,
        "{drifts:?}"
    );
}

#[test]
fn friction_along_the_road_comes_from_a_file() {
    let dir = scratch("table");
    let table = dir.join("ice.csv");
    // Dry road, then ice from 40 m on: the stop is longer than on the dry road alone.
    fs::write(
        &table,
        "distance_m,mu_left,mu_right\n0,0.85,0.85\n40,0.85,0.85\n41,0.2,0.2\n",
    )
    .unwrap();
    let output = hmmwv(&[
        "run",
        "straight-braking",
        "--road-mu",
        path_str(&table),
        "--duration",
        "40",
        "--out",
        path_str(&dir.join("ice.csv.csv")),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let distance = figure(&stdout(&output), "stopped in");
    let dry = hand_stopping_distance(100.0 / 3.6, 0.85 * 9.81, 0.2);
    assert!(distance > 1.5 * dry, "{distance} m vs {dry} m dry");
    fs::write(
        &table,
        "distance_m,mu_left,mu_right\n0,0.85,0.85\n10,2.5,0.85\n",
    )
    .unwrap();
    let output = hmmwv(&["run", "straight-braking", "--road-mu", path_str(&table)]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(
        message.contains("line 3") && message.contains("[0.05, 1.5]"),
        "{message}"
    );
}

#[test]
fn braking_in_a_turn_reports_its_figures() {
    let dir = scratch("turn");
    let output = hmmwv(&[
        "run",
        "brake-in-turn",
        "--out",
        path_str(&dir.join("turn.csv")),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let deceleration = figure(&text, "mean deceleration");
    assert!((0.1..0.6).contains(&deceleration), "{text}");
    assert!(figure(&text, "a_y") > 0.2, "{text}");
    assert!(text.contains("the circle"), "{text}");
}

#[test]
fn braking_and_friction_options_are_checked() {
    for (args, named) in [
        (
            &["run", "step-steer", "--brake-at", "2"][..],
            "only used by",
        ),
        (
            &["run", "straight-braking", "--road-mu", "2.0"][..],
            "[0.05, 1.5]",
        ),
        (
            &["run", "straight-braking", "--road-mu", "0.9:x"][..],
            "`x` is not a number",
        ),
        (
            &["run", "straight-braking", "--brake-torque-front", "5000"][..],
            "4000",
        ),
        (
            &[
                "run",
                "straight-braking",
                "--brake-at",
                "20",
                "--duration",
                "10",
            ][..],
            "not before",
        ),
        (
            &["run", "brake-in-turn", "--brake-at", "1"][..],
            "--brake-at >= 2",
        ),
        (
            &["run", "straight-braking", "--handwheel-deg", "10"][..],
            "held straight",
        ),
    ] {
        let output = hmmwv(args);
        assert_eq!(
            output.status.code(),
            Some(2),
            "{args:?}: {}",
            stderr(&output)
        );
        assert!(
            stderr(&output).contains(named),
            "{args:?}: {}",
            stderr(&output)
        );
    }
}
