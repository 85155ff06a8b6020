//! Value references: parameters first, then states, state derivatives, inputs and
//! outputs, each block in the model's own order. The description lists the variables
//! in this order too, so a variable's 1-based index in `ModelVariables` is its value
//! reference plus one.

use crate::exported::{NP, NU, NX, NY};

/// What a value reference refers to, with its index within its block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variable {
    /// Parameter `i` (`Params::NAMES[i]`).
    Param(usize),
    /// State `x[i]`.
    State(usize),
    /// Derivative `ẋ[i]`.
    Derivative(usize),
    /// Input `u[i]`.
    Input(usize),
    /// Output `y[i]`.
    Output(usize),
}

const STATES: usize = NP;
const DERIVATIVES: usize = STATES + NX;
const INPUTS: usize = DERIVATIVES + NX;
const OUTPUTS: usize = INPUTS + NU;
/// Number of variables.
pub const COUNT: usize = OUTPUTS + NY;

impl Variable {
    /// The variable with value reference `vr`, if there is one.
    pub fn from_reference(vr: u32) -> Option<Self> {
        let vr = vr as usize;
        Some(match vr {
            _ if vr < STATES => Self::Param(vr),
            _ if vr < DERIVATIVES => Self::State(vr - STATES),
            _ if vr < INPUTS => Self::Derivative(vr - DERIVATIVES),
            _ if vr < OUTPUTS => Self::Input(vr - INPUTS),
            _ if vr < COUNT => Self::Output(vr - OUTPUTS),
            _ => return None,
        })
    }

    /// The value reference of the variable.
    pub fn reference(self) -> u32 {
        let vr = match self {
            Self::Param(i) => i,
            Self::State(i) => STATES + i,
            Self::Derivative(i) => DERIVATIVES + i,
            Self::Input(i) => INPUTS + i,
            Self::Output(i) => OUTPUTS + i,
        };
        vr as u32
    }

    /// The 1-based index in `ModelVariables` that `ModelStructure` refers to.
    pub fn index(self) -> usize {
        self.reference() as usize + 1
    }
}

/// Every variable, in value-reference order.
pub fn all() -> impl Iterator<Item = Variable> {
    (0..COUNT as u32).filter_map(Variable::from_reference)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_round_trip_and_end_at_count() {
        for vr in 0..COUNT as u32 {
            let variable = Variable::from_reference(vr).expect("in range");
            assert_eq!(variable.reference(), vr);
        }
        assert_eq!(Variable::from_reference(COUNT as u32), None);
        assert_eq!(
            Variable::from_reference(NP as u32),
            Some(Variable::State(0))
        );
        assert_eq!(all().count(), COUNT);
    }
}
