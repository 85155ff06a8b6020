//! The Magic Formula HMMWV (`vehicle::hmmwv::Hmmwv14Mf`) through the generic FMU code:
//! the coefficients of a `.tir` property file (read by `vehicle::tire::tir`, as `hmmwv run
//! --tire mf:FILE.tir` and Python's `read_tir` read it) are FMU parameters like any other,
//! set through `fmi2SetReal` (the file's `USE_MODE` and `TYRESIDE` through the
//! enumeration setter), and a Co-Simulation step with them equals the native RK4 run of
//! the model with the same values set by name, bitwise.

use std::path::Path;

use model_fmu::description::{model_description, variable_name};
use model_fmu::instance::{Instance, Interface, Mode};
use model_fmu::layout::{Layout, Variable};
use vehicle::hmmwv::study::{NU, NX, NY};
use vehicle::hmmwv::Hmmwv14Mf;
use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;
use vehicle::tire::tir;
use vehicle::Model;

/// The sample property file (Project Chrono's HMMWV PAC2002 tire).
const TIR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../vehicle/assets/HMMWV_Pac02Tire.tir"
);

fn new_model() -> Box<dyn vehicle::DynModel> {
    Box::new(Hmmwv14Mf::default())
}

/// The value reference of the variable called `name` in the description.
fn reference(name: &str) -> u32 {
    let model = Hmmwv14Mf::default();
    let layout = Layout::of(&model);
    layout
        .all()
        .find(|&v| variable_name(&model, v) == name)
        .map(|v| layout.reference(v))
        .unwrap_or_else(|| panic!("no FMU variable `{name}`"))
}

#[test]
fn a_tir_files_coefficients_are_fmu_parameters_and_a_step_with_them_equals_the_native_run() {
    // the sample with less lateral friction (PDY1), so that the file's values differ
    // from the model's defaults (which are the sample's)
    let text = std::fs::read_to_string(TIR).expect("the sample");
    let text = text.replace("PDY1                       = 0.73957", "PDY1 = 0.6");
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join("low-mu.tir");
    std::fs::write(&path, text).expect("written");
    let tire = tir::read_file(&path).expect("the file reads");
    let values = tire.parameters();
    let xml = model_description(&Hmmwv14Mf::default()).expect("description");
    let mut native = Hmmwv14Mf::default();
    let mut instance = Instance::new(Interface::CoSimulation, new_model);
    let mut changed = Vec::new();
    for (name, value) in &values {
        assert!(
            xml.contains(&format!("name=\"{name}\"")),
            "{name} is no FMU variable"
        );
        let info = <Hmmwv14Mf as Model<NX, NU, NY>>::PARAMS
            .iter()
            .find(|info| info.name == name)
            .expect("a parameter of the model");
        if info.default != *value {
            changed.push(name.as_str());
        }
        Model::<NX, NU, NY>::set_param(&mut native, name, *value).expect("in range");
        let set = if info.choices.is_empty() {
            instance.set_real(&[reference(name)], &[*value])
        } else {
            instance.set_choices(&[reference(name)], &[*value as i32])
        };
        set.unwrap_or_else(|_| panic!("{name} = {value} is settable"));
    }
    assert_eq!(changed, ["pdy1"], "the file's one changed coefficient");

    // driving at 20 m/s with the handwheel turned
    let re = Model::<NX, NU, NY>::param(&native, "re").expect("re");
    let mut x = SVector::<f64, NX>::zeros();
    x[Hmmwv14Mf::IDX_VX] = 20.0;
    let wheels = [
        Hmmwv14Mf::IDX_OMEGA_FL,
        Hmmwv14Mf::IDX_OMEGA_FR,
        Hmmwv14Mf::IDX_OMEGA_RL,
        Hmmwv14Mf::IDX_OMEGA_RR,
    ];
    for k in wheels {
        x[k] = 20.0 / re;
    }
    let mut u = SVector::<f64, NU>::zeros();
    u[0] = 0.5;
    let layout = Layout::of(&native);
    let state_refs: Vec<u32> = (0..NX)
        .map(|i| layout.reference(Variable::State(i)))
        .collect();
    instance
        .set_real(&state_refs, x.as_slice())
        .expect("states");
    instance
        .set_real(
            &[reference(<Hmmwv14Mf as Model<NX, NU, NY>>::INPUT_NAMES[0])],
            &[u[0]],
        )
        .expect("the handwheel input");
    instance.enter(Mode::Initialization);
    instance.exit_initialization().expect("initialised");
    let internal = instance.internal_step();
    instance.do_step(0.0, 0.05).expect("a step");

    let substeps = model_fmu::model::substeps(0.05, internal);
    let dt = 0.05 / substeps;
    let sample = Hmmwv14Mf::default();
    let mut x_sample = x;
    for k in 0..substeps as u64 {
        let t = k as f64 * dt;
        x = rk4_step(&Driven::new(&native, &u), t, &x, dt);
        x_sample = rk4_step(&Driven::new(&sample, &u), t, &x_sample, dt);
    }
    assert!(x != x_sample, "the file's PDY1 changes the step");
    assert!(x.iter().all(|v| v.is_finite()));
    assert!(x[Hmmwv14Mf::IDX_R] != 0.0, "the handwheel yaws the vehicle");
    assert_eq!(instance.states(), x.as_slice());
}
