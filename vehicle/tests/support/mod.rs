//! What the `hmmwv` program's integration tests share: running the binary, its output as
//! text, and a fresh scratch directory per test. Each test binary uses a subset.
#![allow(dead_code)]

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `hmmwv` with `args` and waits for it.
pub fn hmmwv(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hmmwv"))
        .args(args)
        .output()
        .expect("the hmmwv binary runs")
}

/// The program's standard output as text.
pub fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// The program's standard error as text.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A fresh directory for one test's files, under the test binary's own folder.
pub fn scratch(test: &str) -> PathBuf {
    let suite = module_path!().split("::").next().unwrap_or("tests");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(suite)
        .join(test);
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// `path` as a string argument.
pub fn path_str(path: &Path) -> &str {
    path.to_str().expect("UTF-8 path")
}
