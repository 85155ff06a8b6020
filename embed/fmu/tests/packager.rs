//! `fmu-package` given files that are not an FMU library (README.md, a shared library
//! without the FMI functions, an executable): exit code 2, a message naming the library
//! and what it lacks, nothing written.

use std::path::{Path, PathBuf};
use std::process::Command;

#[test]
fn the_packager_refuses_files_that_are_not_an_fmu_library() {
    let readme = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md");
    // a shared library, but without the FMI functions: the C library's math
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
    ]
    .into_iter()
    .map(PathBuf::from)
    .find(|path| path.exists())
    .expect("the system's libm");
    // an executable: the packager itself
    let executable = PathBuf::from(env!("CARGO_BIN_EXE_fmu-package"));
    let cases = [
        (readme, "not an ELF shared library"),
        (libm, "fmi2GetTypesPlatform"),
        (executable, "FMI 2.0 functions"),
    ];
    for (i, (library, expected)) in cases.iter().enumerate() {
        let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
            .join("fmu-package")
            .join(format!("refused-{i}"));
        let _ = std::fs::remove_dir_all(&out);
        let output = Command::new(env!("CARGO_BIN_EXE_fmu-package"))
            .arg("--out")
            .arg(&out)
            .arg("--library")
            .arg(library)
            .output()
            .expect("the packager runs");
        let message = String::from_utf8_lossy(&output.stderr);
        assert_eq!(
            output.status.code(),
            Some(2),
            "{}: {message}",
            library.display()
        );
        assert!(
            message.contains("--library") && message.contains(expected),
            "{}: {message}",
            library.display()
        );
        assert!(!out.exists(), "wrote {} anyway", out.display());
    }
}
