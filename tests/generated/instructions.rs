//! Instructions per call of the generated published-form HMMWV's `rhs` and `jacobian_x`,
//! counted by callgrind at the benches' state (`benches/hmmwv/setting.rs`: the double
//! lane change at t = 2 s), held below committed bounds. Instruction counts do not vary
//! with the machine's load, so they are the figures a test can hold; they do vary with
//! the compiler, whose version is printed beside them.
//!
//! The probe (`tests/instructions`, built here in the bench profile, as the benches run
//! the model) calls one function N and 2N times; the difference of callgrind's two
//! totals over N is one call, with start-up and argument parsing cancelled. Without
//! valgrind the test says so and passes, unless `REQUIRE_VALGRIND=1` (as `.ci/run` sets
//! after installing it), where it fails.

use std::path::PathBuf;
use std::process::Command;

#[path = "../../benches/hmmwv/setting.rs"]
#[allow(dead_code)]
mod setting;

/// Committed upper bounds of the instructions per call, a little above the counts reached
/// (rustc 1.95.0, valgrind 3.19, the published form with the road-friction inputs: rhs
/// 762 operations): rhs 1,483 and jacobian_x 5,816 (the values form scattered into a
/// dense matrix returned by value: cleared, filled, copied). The targets are
/// rhs ≤ 980 and jacobian_x ≤ 2,850.
const RHS_BOUND: u64 = 1_500;
const JACOBIAN_X_BOUND: u64 = 5_880;
/// `jacobian_x_values`: the non-zero entries only, no matrix cleared or copied (reached
/// 3,979 to 3,999 as the code around it changes).
const JACOBIAN_X_VALUES_BOUND: u64 = 4_020;

/// Calls per run: the smaller of the two runs (the other makes twice as many).
const CALLS: u64 = 200;

/// The probe's executable, built in the bench profile.
fn build_probe() -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .args([
            "build",
            "--profile",
            "bench",
            "-p",
            "instruction-probe",
            "--message-format=json-render-diagnostics",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(
        output.status.success(),
        "building the probe failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let stdout = String::from_utf8(output.stdout).expect("cargo's messages are UTF-8");
    stdout
        .lines()
        .filter(|line| line.contains("\"name\":\"instruction-probe\""))
        .find_map(|line| {
            let start = line.find("\"executable\":\"")? + "\"executable\":\"".len();
            let end = start + line[start..].find('"')?;
            Some(PathBuf::from(&line[start..end]))
        })
        .expect("cargo names the probe's executable")
}

/// Comma-separated hexadecimal bit patterns of `values`, as the probe reads them.
fn bits(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{:x}", v.to_bits()))
        .collect::<Vec<_>>()
        .join(",")
}

/// The instructions callgrind counts for `calls` calls of `function` by the probe.
fn instructions(probe: &PathBuf, function: &str, calls: u64, x: &str, u: &str) -> u64 {
    let out_dir = probe.parent().expect("the probe is in a directory");
    let out_file = out_dir.join(format!("callgrind.{function}.{calls}.out"));
    let output = Command::new("valgrind")
        .arg("--tool=callgrind")
        .arg(format!("--callgrind-out-file={}", out_file.display()))
        .arg(probe)
        .args([function, &calls.to_string(), x, u])
        .output()
        .expect("valgrind runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "the probe under callgrind failed:\n{stderr}"
    );
    let _ = std::fs::remove_file(&out_file);
    let collected = stderr
        .lines()
        .find_map(|line| line.split_once("Collected :").map(|(_, n)| n.trim()))
        .unwrap_or_else(|| panic!("no `Collected :` in callgrind's report:\n{stderr}"));
    collected
        .replace(',', "")
        .parse()
        .unwrap_or_else(|e| panic!("callgrind's total `{collected}`: {e}"))
}

/// The version line of a program, or why there is none.
fn version(program: &str) -> Result<String, String> {
    match Command::new(program).arg("--version").output() {
        Ok(output) if output.status.success() => {
            Ok(String::from_utf8_lossy(&output.stdout).trim().to_string())
        }
        Ok(output) => Err(format!(
            "`{program} --version` exited with {}",
            output.status
        )),
        Err(e) => Err(format!("`{program}` cannot be run: {e}")),
    }
}

#[test]
fn instructions_per_call_stay_below_their_bounds() {
    let valgrind = match version("valgrind") {
        Ok(version) => version,
        Err(why) => {
            assert!(
                std::env::var("REQUIRE_VALGRIND").as_deref() != Ok("1"),
                "REQUIRE_VALGRIND=1 but valgrind is missing: {why}"
            );
            println!("skipped: instruction counts need valgrind ({why}; apt-get install valgrind)");
            return;
        }
    };
    let rustc = version(&std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .unwrap_or_else(|why| why);
    let probe = build_probe();
    let (x, u) = setting::evaluation_point();
    let (x, u) = (bits(x.as_slice()), bits(u.as_slice()));
    println!("{rustc}, {valgrind}: instructions per call at the benches' state");
    let mut failures = Vec::new();
    for (function, bound) in [
        ("rhs", RHS_BOUND),
        ("jacobian_x", JACOBIAN_X_BOUND),
        ("jacobian_x_values", JACOBIAN_X_VALUES_BOUND),
    ] {
        let once = instructions(&probe, function, CALLS, &x, &u);
        let twice = instructions(&probe, function, 2 * CALLS, &x, &u);
        assert!(
            twice > once,
            "{function}: {twice} instructions for twice the calls, {once} once"
        );
        let per_call = (twice - once) as f64 / CALLS as f64;
        println!("  {function}: {per_call:.1} (bound {bound})");
        if per_call > bound as f64 {
            failures.push(format!(
                "{function}: {per_call:.1} instructions per call, bound {bound}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("; "));
}
