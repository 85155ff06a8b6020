//! The whole derivation as one call: resolve, check, derive (Kane or Lagrange), and
//! form the state space. This is what the `model!` macro runs at compile time.

use crate::check;
use crate::diag::Diagnostic;
use crate::ir::Model;
use crate::mechanics::{kane, lagrange, Equations, StateSpace, System};

/// Which method derives the equations of motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    Kane,
    Lagrange,
}

/// A derived model.
#[derive(Clone, Debug)]
pub struct Derivation {
    pub system: System,
    pub equations: Equations,
    pub state_space: StateSpace,
    /// Warnings (the model was derived anyway).
    pub warnings: Vec<Diagnostic>,
}

/// Derives `model`; on failure every error found is returned (warnings included).
pub fn derive(model: &Model, method: Method) -> Result<Derivation, Vec<Diagnostic>> {
    // numbers with units are checked with their units as factors, then derived without
    let checked = System::for_checks(model)?;
    let mut diagnostics = check::check_system(&checked);
    if diagnostics.iter().any(Diagnostic::is_error) {
        return Err(diagnostics);
    }
    let output_units = check::output_units(&checked);
    let mut system = if checked.literal_units.is_empty() {
        checked
    } else {
        System::from_model(model)?
    };
    system.output_units = Some(output_units);
    let equations = match method {
        Method::Kane => kane::kane(&mut system),
        Method::Lagrange => lagrange::lagrange(&mut system),
    }
    .map_err(|mut errors| {
        errors.extend(diagnostics.clone());
        errors
    })?;
    diagnostics.extend(check::check_equations(&system, &equations));
    if diagnostics.iter().any(Diagnostic::is_error) {
        return Err(diagnostics);
    }
    let state_space = StateSpace::new(&mut system, &equations).map_err(|e| {
        let mut errors = vec![e];
        errors.extend(diagnostics.clone());
        errors
    })?;
    Ok(Derivation {
        system,
        equations,
        state_space,
        warnings: diagnostics,
    })
}
