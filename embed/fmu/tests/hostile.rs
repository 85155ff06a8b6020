//! The FMU given hostile calls, in Rust against the library itself: parameter values the
//! model's table refuses (and the description's `min`/`max` of each), a Co-Simulation
//! step far too long for the bounded internal RK4, a step whose state becomes
//! non-finite, derivatives and outputs that overflow, and the packager given files that are not an FMU library (README.md, a shared library
//! without the FMI functions) beside the library cargo built.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use hmmwv_fmu::exported::{CO_SIMULATION_MAX_STEP, CO_SIMULATION_MAX_SUBSTEPS, PARAM_NAMES};
use hmmwv_fmu::instance::{Instance, Interface, Mode};
use hmmwv_fmu::layout::Variable;

/// A Co-Simulation instance, initialised at `t = 0`, moving at 20 m/s.
fn stepping_instance() -> Instance {
    let mut instance = Instance::new(Interface::CoSimulation);
    instance
        .set_real(&[state_reference("vx")], &[20.0])
        .expect("vx settable before initialisation");
    instance.enter(Mode::Initialization);
    instance.enter(Mode::StepComplete);
    instance
}

fn state_reference(name: &str) -> u32 {
    let index = <vehicle::hmmwv::Hmmwv14Published as vehicle::Model<28, 13, 19>>::STATE_NAMES
        .iter()
        .position(|&state| state == name)
        .expect("a state of the model");
    Variable::State(index).reference()
}

#[test]
fn parameters_outside_their_declared_ranges_are_refused_and_nothing_changes() {
    let mut instance = Instance::new(Interface::ModelExchange);
    let param = |name: &str| {
        let index = PARAM_NAMES.iter().position(|&p| p == name).expect(name);
        Variable::Param(index).reference()
    };
    for (name, value, expected) in [
        (
            "ms",
            -2000.0,
            "`ms` = -2000 is outside its range [500, 10000] kg",
        ),
        ("kt", 0.0, "`kt` = 0 is outside its range"),
        ("tire_law", 0.3, "`tire_law` must be one of calspan, dugoff"),
    ] {
        let refused = instance
            .set_real(&[param("ksf"), param(name)], &[40_000.0, value])
            .expect_err(name);
        assert!(refused.contains(expected), "{refused}");
    }
    // a refused call sets none of its values, the allowed one included
    instance.enter(Mode::Initialization);
    let mut values = [0.0];
    instance
        .get_real(&[param("ksf")], &mut values)
        .expect("parameters readable");
    assert_eq!(values[0], 33_400.0);
}

#[test]
fn a_huge_communication_step_is_refused_at_once_and_leaves_the_instance_as_it_was() {
    let mut instance = stepping_instance();
    let before = instance.clone();
    let started = Instant::now();
    let refusal = instance
        .do_step(0.0, 1e9)
        .expect_err("a 1e9 s step is refused");
    assert!(
        started.elapsed() < Duration::from_secs(1),
        "it computed first: {:?}",
        started.elapsed()
    );
    assert!(
        refusal.contains("1000000000") && refusal.contains("at most"),
        "{refusal}"
    );
    assert_eq!(instance.time(), before.time());
    assert_eq!(instance.states(), before.states());
    // the largest step allowed is still taken, in the bounded number of substeps
    let longest = CO_SIMULATION_MAX_SUBSTEPS as f64 * CO_SIMULATION_MAX_STEP;
    let refusal = instance
        .do_step(0.0, longest * 1.001)
        .expect_err("just beyond the bound");
    assert!(refusal.contains("split the step"), "{refusal}");
    instance.do_step(0.0, 0.5).expect("an ordinary step");
    assert!((instance.time() - 0.5).abs() < 1e-12);
}

#[test]
fn a_step_whose_state_becomes_non_finite_is_refused_naming_the_state() {
    let mut instance = Instance::new(Interface::CoSimulation);
    instance
        .set_real(&[state_reference("vx")], &[1e200])
        .expect("finite, so settable");
    instance.enter(Mode::Initialization);
    instance.enter(Mode::StepComplete);
    let before = instance.states().clone_owned();
    let refusal = instance.do_step(0.0, 0.01).expect_err("overflows");
    assert!(refusal.contains("non-finite"), "{refusal}");
    assert!(refusal.contains("stays at t = 0"), "{refusal}");
    assert_eq!(instance.time(), 0.0);
    assert_eq!(instance.states(), &before);
    assert!(PARAM_NAMES.contains(&"ms"));
}

#[test]
fn the_description_gives_each_parameter_its_range() {
    let table = <vehicle::hmmwv::Hmmwv14Published as vehicle::Model<28, 13, 19>>::PARAMS;
    let names: Vec<&str> = table.iter().map(|info| info.name).collect();
    assert_eq!(
        names, PARAM_NAMES,
        "value references follow the table's order"
    );
    let xml = hmmwv_fmu::description::model_description().expect("description");
    let at = xml.find("name=\"ms\"").expect("ms in the description");
    let element = &xml[at..at + xml[at..].find("</ScalarVariable>").expect("closed")];
    let info = table.iter().find(|info| info.name == "ms").expect("ms");
    assert!(
        element.contains(&format!("min=\"{:?}\"", info.range.min))
            && element.contains(&format!("max=\"{:?}\"", info.range.max)),
        "{element}"
    );
}

#[test]
fn non_finite_derivatives_and_outputs_are_refused_naming_them() {
    let mut instance = Instance::new(Interface::ModelExchange);
    instance
        .set_real(&[state_reference("vx")], &[1e200])
        .expect("finite, so settable");
    instance.enter(Mode::Initialization);
    let refusal = instance.derivatives().expect_err("overflows");
    assert!(refusal.contains("derivative of `"), "{refusal}");
    let der = Variable::Derivative(0).reference();
    let mut value = [0.0];
    let refusal = instance
        .get_real(&[der], &mut value)
        .expect_err("a derivative that overflows is not handed out");
    assert!(
        refusal.contains("is inf") || refusal.contains("is NaN"),
        "{refusal}"
    );
    assert_eq!(value, [0.0], "nothing written");
    assert!(instance.outputs().is_err());
}

/// `target/<profile>/deps`, where cargo puts the library's cdylib for the tests.
fn deps_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    exe.parent()
        .expect("test executable in target/<profile>/deps")
        .to_path_buf()
}

fn package(library: &Path, test: &str) -> (std::process::Output, PathBuf) {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("fmu-package")
        .join(test);
    let _ = std::fs::remove_dir_all(&out);
    let output = Command::new(env!("CARGO_BIN_EXE_hmmwv-fmu"))
        .arg("--out")
        .arg(&out)
        .arg("--library")
        .arg(library)
        .output()
        .expect("the packager runs");
    (output, out)
}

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
    let executable = PathBuf::from(env!("CARGO_BIN_EXE_hmmwv-fmu"));
    let cases = [
        (readme, "not an ELF shared library"),
        (libm, "fmi2GetTypesPlatform"),
        (executable, "FMI 2.0 functions"),
    ];
    for (i, (library, expected)) in cases.iter().enumerate() {
        let (output, out) = package(library, &format!("refused-{i}"));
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

#[test]
fn the_packager_accepts_the_library_cargo_built() {
    let library = deps_dir().join("libhmmwv_fmu.so");
    assert!(library.exists(), "no cdylib at {}", library.display());
    let (output, out) = package(&library, "accepted");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(out.join("Hmmwv14Published.fmu").is_file());
}
