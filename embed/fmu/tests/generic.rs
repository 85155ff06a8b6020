//! The generic FMU code on a model that is not the HMMWV (the quarter car of
//! `tests/models/quarter_car.rs`): the description's variables, ranges, units and
//! dependencies follow the model's tables, directional derivatives are the exact
//! Jacobians' entries, and Co-Simulation steps equal the native RK4.

use model_fmu::description::model_description;
use model_fmu::instance::{Instance, Interface, Mode};
use model_fmu::layout::{Layout, Variable};
use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;
use vehicle::{DynModel, Model};

include!("../../../tests/models/quarter_car.rs");

fn new_model() -> Box<dyn DynModel> {
    Box::new(QuarterCar::default())
}

fn layout() -> Layout {
    Layout::of(&QuarterCar::default())
}

fn reference(name: &str) -> u32 {
    let model = QuarterCar::default();
    let layout = layout();
    layout
        .all()
        .find(|&v| model_fmu::description::variable_name(&model, v) == name)
        .map(|v| layout.reference(v))
        .expect(name)
}

#[test]
fn the_description_lists_the_models_variables_and_the_dependencies_of_its_sparsity() {
    let xml = model_description(&QuarterCar::default()).expect("description");
    for name in [
        "ms",
        "kt",
        "zs",
        "zu_dot",
        "der(zs_dot)",
        "zr",
        "body_accel",
    ] {
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name} missing");
    }
    assert!(xml.contains(r#"<Unit name="m/s">"#) && xml.contains(r#"name="km/h" factor="3.6""#));
    // der(zs) = zs_dot: one dependency, the index of zs_dot
    let layout = layout();
    let zs_dot = layout.index(Variable::State(QuarterCar::IDX_ZS_DOT));
    let der_zs = layout.index(Variable::Derivative(QuarterCar::IDX_ZS));
    assert!(
        xml.contains(&format!(
            r#"<Unknown index="{der_zs}" dependencies="{zs_dot}"/>"#
        )),
        "{xml}"
    );
    // the body's acceleration does not depend on the road, the wheel's does
    let zr = layout.index(Variable::Input(0));
    let body_accel = layout.index(Variable::Output(0));
    let dependencies = |index: usize| -> Vec<usize> {
        let line = xml
            .lines()
            .find(|l| l.contains(&format!(r#"<Unknown index="{index}" dependencies="#)))
            .expect("an unknown with dependencies");
        line.split("dependencies=\"")
            .nth(1)
            .expect("attribute")
            .split('"')
            .next()
            .expect("value")
            .split_whitespace()
            .map(|i| i.parse().expect("an index"))
            .collect()
    };
    assert!(!dependencies(body_accel).contains(&zr));
    let der_zu_dot = layout.index(Variable::Derivative(QuarterCar::IDX_ZU_DOT));
    assert!(dependencies(der_zu_dot).contains(&zr));
    assert!(xml.contains("generationTool=\"model-fmu"));
    assert!(xml.contains(&format!("{:016x}", QuarterCar::SOURCE_HASH)));
}

#[test]
fn directional_derivatives_are_the_exact_jacobians_entries() {
    let mut instance = Instance::new(Interface::ModelExchange, new_model);
    instance
        .set_real(
            &[reference("zs"), reference("zu"), reference("zr")],
            &[0.01, -0.02, 0.03],
        )
        .expect("settable");
    instance.enter(Mode::Initialization);
    let model = QuarterCar::default();
    let x = SVector::from_column_slice(instance.states());
    let u = SVector::from([0.03]);
    let fx = model.jacobian_x(0.0, &x, &u);
    let gu = model.output_jacobian_u(0.0, &x, &u);
    let mut value = [0.0];
    instance
        .directional_derivative(
            &[reference("der(zs_dot)")],
            &[reference("zu")],
            &[1.0],
            &mut value,
        )
        .expect("derivative row");
    assert_eq!(value[0], fx[(QuarterCar::IDX_ZS_DOT, QuarterCar::IDX_ZU)]);
    instance
        .directional_derivative(
            &[reference("body_accel")],
            &[reference("zr")],
            &[2.0],
            &mut value,
        )
        .expect("output row");
    assert_eq!(value[0], 2.0 * gu[(0, 0)]);
}

#[test]
fn co_simulation_steps_equal_the_native_rk4_at_the_chosen_step() {
    let mut instance = Instance::new(Interface::CoSimulation, new_model);
    instance
        .set_real(&[reference("zs"), reference("zr")], &[0.05, 0.02])
        .expect("settable");
    instance.enter(Mode::Initialization);
    instance.exit_initialization().expect("initialised");
    let internal = instance.internal_step();
    assert!(internal > 0.0 && internal < model_fmu::model::MAX_INTERNAL_STEP);
    instance.do_step(0.0, 0.1).expect("a step");
    let model = QuarterCar::default();
    let substeps = model_fmu::model::substeps(0.1, internal);
    let dt = 0.1 / substeps;
    let u = SVector::from([0.02]);
    let mut x = SVector::<f64, 4>::zeros();
    x[QuarterCar::IDX_ZS] = 0.05;
    for k in 0..substeps as u64 {
        x = rk4_step(&Driven::new(&model, &u), k as f64 * dt, &x, dt);
    }
    assert_eq!(instance.states(), x.as_slice());
    assert!(x[QuarterCar::IDX_ZS] != 0.05, "the state moved");
}
