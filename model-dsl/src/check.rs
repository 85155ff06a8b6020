//! Checks of a resolved model, each a diagnostic tied to the declaration it concerns.
//!
//! Name errors (unknown, duplicate, wrong arity) are found while resolving
//! ([`crate::mechanics::System::from_model`]); the rules here need the resolved model or
//! its equations. Each rule says why it exists.

use crate::diag::Diagnostic;
use crate::expr::SymKind;
use crate::mechanics::{ElementLaw, Equations, System};

/// Every check that needs only the resolved model.
pub fn check_system(sys: &System) -> Vec<Diagnostic> {
    let mut res = Vec::new();
    res.extend(check_unused(sys));
    res.extend(check_small_angles(sys));
    res.extend(check_kinematics(sys));
    res.extend(check_damper_inputs(sys));
    res
}

/// Every check that needs the equations of motion.
pub fn check_equations(sys: &System, eq: &Equations) -> Vec<Diagnostic> {
    check_inertia(sys, eq)
}

/// A parameter or input nobody uses is usually a typo or a forgotten term: warn.
fn check_unused(sys: &System) -> Vec<Diagnostic> {
    sys.unused
        .iter()
        .map(|(name, span)| {
            Diagnostic::warning(format!(
                "`{name}` is declared but never used; remove it or use it"
            ))
            .at(*span)
        })
        .collect()
}

/// Small-angle expansion (`sin φ ≈ φ`) only makes sense for angles.
fn check_small_angles(sys: &System) -> Vec<Diagnostic> {
    sys.coords
        .iter()
        .filter(|c| c.small && c.scalar.unit.trim() != "rad")
        .map(|c| {
            Diagnostic::error(format!(
                "`assume small` needs an angle, but `{}` has unit {}; declare it in rad or drop the assumption",
                c.scalar.name, c.scalar.unit
            ))
            .at(c.scalar.span)
        })
        .collect()
}

/// A coordinate whose rate involves no speed can never move: its kinematic equation is
/// missing or wrong.
fn check_kinematics(sys: &System) -> Vec<Diagnostic> {
    sys.coords
        .iter()
        .filter(|c| {
            let free = sys.graph.free_symbols(&[c.rate]);
            !free
                .iter()
                .any(|&s| sys.graph.symbol_info(s).kind == SymKind::Speed)
        })
        .map(|c| {
            Diagnostic::error(format!(
                "coordinate `{}` has no kinematic equation in terms of speeds; give it `rate: <expression of speeds>` or its own speed",
                c.scalar.name
            ))
            .at(c.scalar.span)
        })
        .collect()
}

/// A damper's force needs the rate of its stretch; inputs have no known rate.
fn check_damper_inputs(sys: &System) -> Vec<Diagnostic> {
    let inputs: Vec<_> = sys.inputs.iter().map(|i| (i.sym, &i.name)).collect();
    let mut res = Vec::new();
    for e in &sys.elements {
        if matches!(e.law, ElementLaw::Stiffness(_)) {
            continue;
        }
        for (sym, name) in &inputs {
            if sys.graph.depends_on(e.stretch, *sym) {
                res.push(
                    Diagnostic::error(format!(
                        "the stretch of `{}` depends on input `{name}`, whose rate is unknown; a damper needs the rate of its stretch",
                        e.name
                    ))
                    .at(e.span),
                );
            }
        }
    }
    res
}

/// A speed that moves no mass and no inertia makes the mass matrix singular.
fn check_inertia(sys: &System, eq: &Equations) -> Vec<Diagnostic> {
    eq.mass_matrix
        .iter()
        .zip(&sys.speeds)
        .filter(|(row, _)| row.iter().all(|&m| sys.graph.is_zero(m)))
        .map(|(_, s)| {
            Diagnostic::error(format!(
                "speed `{}` has no inertia: no body moves when it changes; attach a body to it or remove it",
                s.scalar.name
            ))
            .at(s.scalar.span)
        })
        .collect()
}
