//! The HMMWV's FMU given hostile calls, in Rust against the instance the library's
//! functions drive: parameter values the model's table refuses, a Co-Simulation step
//! far too long for the bounded internal RK4, a step whose state becomes non-finite,
//! derivatives and outputs that overflow (and the description's `min`/`max` of each
//! parameter);
//! and the library cargo built for this crate, packaged with the description it
//! returns itself.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use model_fmu::instance::{Instance, Interface, Mode};
use model_fmu::layout::{Layout, Variable};
use model_fmu::model::MAX_SUBSTEPS;
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::DynModel;

fn new_model() -> Box<dyn DynModel> {
    Box::new(Hmmwv14Published::default())
}

fn layout() -> Layout {
    Layout::of(&Hmmwv14Published::default())
}

/// A Co-Simulation instance, initialised at `t = 0`, moving at 20 m/s.
fn stepping_instance() -> Instance {
    let mut instance = Instance::new(Interface::CoSimulation, new_model);
    instance
        .set_real(&[state_reference("vx")], &[20.0])
        .expect("vx settable before initialisation");
    instance.enter(Mode::Initialization);
    instance.exit_initialization().expect("initialised");
    instance
}

fn state_reference(name: &str) -> u32 {
    let index = Hmmwv14Published::default()
        .state_names()
        .iter()
        .position(|&state| state == name)
        .expect("a state of the model");
    layout().reference(Variable::State(index))
}

#[test]
fn parameters_outside_their_declared_ranges_are_refused_and_nothing_changes() {
    let mut instance = Instance::new(Interface::ModelExchange, new_model);
    let param = |name: &str| {
        let index = Hmmwv14Published::default()
            .param_table()
            .iter()
            .position(|p| p.name == name)
            .expect(name);
        layout().reference(Variable::Param(index))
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
    let (time, states) = (instance.time(), instance.states().to_vec());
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
    assert_eq!(instance.time(), time);
    assert_eq!(instance.states(), states);
    // the largest step allowed is still taken, in the bounded number of substeps
    let longest = MAX_SUBSTEPS as f64 * instance.internal_step();
    let refusal = instance
        .do_step(0.0, longest * 1.001)
        .expect_err("just beyond the bound");
    assert!(refusal.contains("split the step"), "{refusal}");
    instance.do_step(0.0, 0.5).expect("an ordinary step");
    assert!((instance.time() - 0.5).abs() < 1e-12);
}

#[test]
fn a_step_whose_state_becomes_non_finite_is_refused_naming_the_state() {
    let mut instance = Instance::new(Interface::CoSimulation, new_model);
    instance.enter(Mode::Initialization);
    instance.exit_initialization().expect("initialised");
    instance.enter(Mode::Initialization);
    instance
        .set_real(&[state_reference("vx")], &[1e200])
        .expect("finite, so settable");
    instance.enter(Mode::StepComplete);
    let before = instance.states().to_vec();
    let refusal = instance.do_step(0.0, 0.01).expect_err("overflows");
    assert!(refusal.contains("non-finite"), "{refusal}");
    assert!(refusal.contains("stays at t = 0"), "{refusal}");
    assert_eq!(instance.time(), 0.0);
    assert_eq!(instance.states(), before);
}

#[test]
fn the_description_gives_each_parameter_its_range() {
    let model = Hmmwv14Published::default();
    let xml = model_fmu::description::model_description(&model).expect("description");
    let at = xml.find("name=\"ms\"").expect("ms in the description");
    let element = &xml[at..at + xml[at..].find("</ScalarVariable>").expect("closed")];
    let info = model
        .param_table()
        .iter()
        .find(|info| info.name == "ms")
        .expect("ms");
    assert!(
        element.contains(&format!("min=\"{:?}\"", info.range.min))
            && element.contains(&format!("max=\"{:?}\"", info.range.max)),
        "{element}"
    );
}

#[test]
fn non_finite_derivatives_and_outputs_are_refused_naming_them() {
    let mut instance = Instance::new(Interface::ModelExchange, new_model);
    instance
        .set_real(&[state_reference("vx")], &[1e200])
        .expect("finite, so settable");
    instance.enter(Mode::Initialization);
    let refusal = instance.derivatives().expect_err("overflows");
    assert!(refusal.contains("derivative of `"), "{refusal}");
    let der = layout().reference(Variable::Derivative(0));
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

#[test]
fn co_simulation_steps_at_the_stiffest_modes_time_scale_not_a_fixed_step() {
    let instance = stepping_instance();
    let model = Hmmwv14Published::default();
    let mut x = vec![0.0; model.nx()];
    x[model
        .state_names()
        .iter()
        .position(|&s| s == "vx")
        .expect("vx")] = 20.0;
    let lambda = model_fmu::model::stiffest_mode(&model, 0.0, &x, &vec![0.0; model.nu()])
        .expect("finite Jacobian");
    assert!(lambda > 10.0, "the HMMWV has fast modes: |λ| = {lambda}");
    assert_eq!(
        instance.internal_step(),
        model_fmu::model::internal_step(lambda)
    );
    assert!(instance.internal_step() < model_fmu::model::MAX_INTERNAL_STEP);
}

/// `target/<profile>/deps`, where cargo puts this crate's cdylib for the tests.
fn deps_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    exe.parent()
        .expect("test executable in target/<profile>/deps")
        .to_path_buf()
}

#[test]
fn the_library_cargo_built_is_packaged_with_the_description_it_returns() {
    let library = deps_dir().join("libhmmwv_fmu.so");
    assert!(library.exists(), "no cdylib at {}", library.display());
    let from_library =
        model_fmu::package::library_description(&library).expect("the library describes itself");
    let expected = model_fmu::description::model_description(&Hmmwv14Published::default())
        .expect("description");
    assert_eq!(from_library, expected);
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("hmmwv-fmu-package");
    let _ = std::fs::remove_dir_all(&out);
    let path = model_fmu::package::write_fmu(&out, &library).expect("packaged");
    assert_eq!(path, out.join("Hmmwv14Published.fmu"));
    assert!(path.is_file());
}
