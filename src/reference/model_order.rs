//! The generated published-form HMMWV (`vehicle::hmmwv::Hmmwv14Published`) in the terms
//! of the hand-written reference [`super::hmmwv`]: its parameters as [`HmmwvParams`], and
//! the mapping between the two state and input orders (by name), so that tests and
//! benches evaluate both at the same point.

use vehicle::hmmwv::{Hmmwv14Published, Hmmwv14PublishedParams};
use vehicle::nalgebra::SVector;
use vehicle::Model;

use super::hmmwv::{self as reference, HmmwvParams};

/// Number of states.
pub const NX: usize = Hmmwv14Published::NX;
/// Number of inputs.
pub const NU: usize = Hmmwv14Published::NU;
/// Number of outputs.
pub const NY: usize = Hmmwv14Published::NY;

/// A state of the generated model.
pub type State = SVector<f64, NX>;
/// An input of the generated model.
pub type Input = SVector<f64, NU>;
/// The generated model.
pub type Hmmwv = Hmmwv14Published;

/// The generated model's state names.
pub fn state_names() -> [&'static str; NX] {
    <Hmmwv as Model<NX, NU, NY>>::STATE_NAMES
}

fn input_names() -> [&'static str; NU] {
    <Hmmwv as Model<NX, NU, NY>>::INPUT_NAMES
}

/// Index of `name` among `names`; panics with the name when it is missing.
fn position(names: &[&str], name: &str) -> usize {
    names
        .iter()
        .position(|n| *n == name)
        .unwrap_or_else(|| panic!("no `{name}` among {names:?}"))
}

/// Index of state `name` in the generated model's state vector.
pub fn state_index(name: &str) -> usize {
    position(&state_names(), name)
}

/// `model_of_reference_state[k]`: where the reference's state `k` sits in the model's.
pub fn state_map() -> [usize; NX] {
    reference::STATE_NAMES.map(state_index)
}

/// `model_of_reference_input[k]`: where the reference's input `k` sits in the model's.
pub fn input_map() -> [usize; NU] {
    reference::INPUT_NAMES.map(|name| position(&input_names(), name))
}

/// The reference's parameters, read from the generated model's parameter struct.
pub fn reference_params(p: &Hmmwv14PublishedParams) -> HmmwvParams {
    HmmwvParams {
        ms: p.ms,
        muf: p.muf,
        mur: p.mur,
        ixx: p.ixx,
        iyy: p.iyy,
        izz: p.izz,
        a: p.a,
        b: p.b,
        tf: p.tf,
        tr: p.tr,
        hs: p.hs,
        hrcf: p.hrcf,
        hrcr: p.hrcr,
        ksf: p.ksf,
        ksr: p.ksr,
        csf: p.csf,
        csr: p.csr,
        karb: p.karb,
        kt: p.kt,
        re: p.re,
        iw: p.iw,
        steering_ratio: p.steering_ratio,
        g: p.g,
        roll_gravity: p.roll_gravity,
        link_forces: p.link_forces,
        frr: p.frr,
        drag: p.drag,
        calspan_a0: p.calspan_a0,
        calspan_a1: p.calspan_a1,
        calspan_a2: p.calspan_a2,
        calspan_cs_fz: p.calspan_cs_fz,
        mu0: p.mu0,
        calspan_c1: p.calspan_c1,
        calspan_c2: p.calspan_c2,
        calspan_c3: p.calspan_c3,
        calspan_c4: p.calspan_c4,
        calspan_kmu: p.calspan_kmu,
        slip_max: p.slip_max,
        speed_guard: p.speed_guard,
        force_guard: p.force_guard,
        spin_guard: p.spin_guard,
    }
}

/// A reference-order state as a model state.
pub fn to_model_state(reference_x: &[f64; NX]) -> State {
    let mut x = State::zeros();
    for (k, &m) in state_map().iter().enumerate() {
        x[m] = reference_x[k];
    }
    x
}

/// A reference-order input as a model input.
pub fn to_model_input(reference_u: &[f64; NU]) -> Input {
    let mut u = Input::zeros();
    for (k, &m) in input_map().iter().enumerate() {
        u[m] = reference_u[k];
    }
    u
}

/// A model state in the reference's order.
pub fn to_reference_state(x: &State) -> [f64; NX] {
    state_map().map(|m| x[m])
}

/// A model input in the reference's order.
pub fn to_reference_input(u: &Input) -> [f64; NU] {
    input_map().map(|m| u[m])
}
