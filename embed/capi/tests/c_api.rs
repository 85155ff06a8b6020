//! The C ABI from C: the committed header is what the library produces,
//! and a C program (`tests/step_steer.c`), compiled with the machine's `cc` against the
//! static library, checks the error codes and runs a 2 s step steer whose final state
//! must equal the same run in Rust to 1e-12.

use std::path::{Path, PathBuf};
use std::process::Command;

use vehicle::hmmwv::Hmmwv14Published;
use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;

const CRATE_DIR: &str = env!("CARGO_MANIFEST_DIR");

/// `target/<profile>/deps`, where this test executable is and where cargo leaves the
/// static library it builds for the test (it is copied up to `target/<profile>` only when
/// the library itself is what was asked for, as in `cargo build`).
fn deps_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    exe.parent()
        .expect("test executable in target/<profile>/deps")
        .to_path_buf()
}

#[test]
fn committed_header_is_what_the_library_produces() {
    let path = Path::new(CRATE_DIR).join("include/hmmwv.h");
    let generated = hmmwv_capi::c_header();
    if std::env::var_os("UPDATE_HEADER").is_some() {
        std::fs::write(&path, &generated).expect("write include/hmmwv.h");
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "include/hmmwv.h is stale: regenerate it with UPDATE_HEADER=1 cargo test -p hmmwv-capi"
    );
}

/// The step steer of `step_steer.c` in Rust: 120 km/h, handwheel −90° from t = 0,
/// coasting, RK4 at 1 ms for 2 s.
fn rust_step_steer() -> SVector<f64, { Hmmwv14Published::NX }> {
    let model = Hmmwv14Published::default();
    let speed = 120.0 / 3.6;
    let dt = 1e-3;
    let mut x = SVector::zeros();
    x[Hmmwv14Published::IDX_VX] = speed;
    for index in [
        Hmmwv14Published::IDX_OMEGA_FL,
        Hmmwv14Published::IDX_OMEGA_FR,
        Hmmwv14Published::IDX_OMEGA_RL,
        Hmmwv14Published::IDX_OMEGA_RR,
    ] {
        x[index] = speed / model.params().re;
    }
    let mut u = SVector::<f64, { Hmmwv14Published::NU }>::zeros();
    u[Hmmwv14Published::IN_HANDWHEEL] = -90.0 * std::f64::consts::PI / 180.0;
    for k in 0..2000 {
        x = rk4_step(&Driven::new(&model, &u), k as f64 * dt, &x, dt);
    }
    x
}

#[test]
fn c_program_step_steer_matches_rust() {
    let out_dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("capi");
    std::fs::create_dir_all(&out_dir).expect("test output directory");
    let program = out_dir.join("step_steer");
    let library = deps_dir().join("libhmmwv_capi.a");
    assert!(
        library.exists(),
        "no static library at {}",
        library.display()
    );
    let compile = Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-I"])
        .arg(Path::new(CRATE_DIR).join("include"))
        .arg(Path::new(CRATE_DIR).join("tests/step_steer.c"))
        .arg(&library)
        .args(["-lm", "-lpthread", "-ldl", "-o"])
        .arg(&program)
        .output()
        .expect("run cc");
    assert!(
        compile.status.success(),
        "cc failed:\n{}",
        String::from_utf8_lossy(&compile.stderr)
    );
    let run = Command::new(&program).output().expect("run the C program");
    assert!(
        run.status.success(),
        "the C program failed its checks:\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let from_c: Vec<f64> = String::from_utf8_lossy(&run.stdout)
        .lines()
        .map(|line| line.parse().expect("a number per line"))
        .collect();
    let from_rust = rust_step_steer();
    assert_eq!(from_c.len(), from_rust.len());
    // the run has turned: the comparison is not between two untouched states
    assert!(from_rust[Hmmwv14Published::IDX_R] < -0.1);
    for (i, (c, rust)) in from_c.iter().zip(from_rust.iter()).enumerate() {
        assert!(
            (c - rust).abs() <= 1e-12 * rust.abs().max(1.0),
            "state {i}: C {c} vs Rust {rust}"
        );
    }
}
