//! Value references: parameters first, then states, state derivatives, inputs and
//! outputs, each block in the model's own order. The description lists the variables
//! in this order too, so a variable's 1-based index in `ModelVariables` is its value
//! reference plus one.

use vehicle::DynModel;

/// What a value reference refers to, with its index within its block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variable {
    /// Parameter `i` (`PARAMS[i]`).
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

/// The sizes of a model's blocks of variables.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Parameters.
    pub np: usize,
    /// States (and derivatives).
    pub nx: usize,
    /// Inputs.
    pub nu: usize,
    /// Outputs.
    pub ny: usize,
}

impl Layout {
    /// The layout of `model`'s variables.
    pub fn of(model: &dyn DynModel) -> Self {
        Self {
            np: model.param_table().len(),
            nx: model.nx(),
            nu: model.nu(),
            ny: model.ny(),
        }
    }

    fn states(&self) -> usize {
        self.np
    }
    fn derivatives(&self) -> usize {
        self.states() + self.nx
    }
    fn inputs(&self) -> usize {
        self.derivatives() + self.nx
    }
    fn outputs(&self) -> usize {
        self.inputs() + self.nu
    }

    /// Number of variables.
    pub fn count(&self) -> usize {
        self.outputs() + self.ny
    }

    /// The variable with value reference `vr`, if there is one.
    pub fn variable(&self, vr: u32) -> Option<Variable> {
        let vr = vr as usize;
        Some(match vr {
            _ if vr < self.states() => Variable::Param(vr),
            _ if vr < self.derivatives() => Variable::State(vr - self.states()),
            _ if vr < self.inputs() => Variable::Derivative(vr - self.derivatives()),
            _ if vr < self.outputs() => Variable::Input(vr - self.inputs()),
            _ if vr < self.count() => Variable::Output(vr - self.outputs()),
            _ => return None,
        })
    }

    /// The value reference of `variable`.
    pub fn reference(&self, variable: Variable) -> u32 {
        let vr = match variable {
            Variable::Param(i) => i,
            Variable::State(i) => self.states() + i,
            Variable::Derivative(i) => self.derivatives() + i,
            Variable::Input(i) => self.inputs() + i,
            Variable::Output(i) => self.outputs() + i,
        };
        vr as u32
    }

    /// The 1-based index in `ModelVariables` that `ModelStructure` refers to.
    pub fn index(&self, variable: Variable) -> usize {
        self.reference(variable) as usize + 1
    }

    /// Every variable, in value-reference order.
    pub fn all(self) -> impl Iterator<Item = Variable> {
        (0..self.count() as u32).filter_map(move |vr| self.variable(vr))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references_round_trip_and_end_at_count() {
        let layout = Layout {
            np: 3,
            nx: 2,
            nu: 1,
            ny: 4,
        };
        for vr in 0..layout.count() as u32 {
            let variable = layout.variable(vr).expect("in range");
            assert_eq!(layout.reference(variable), vr);
        }
        assert_eq!(layout.count(), 3 + 2 + 2 + 1 + 4);
        assert_eq!(layout.variable(layout.count() as u32), None);
        assert_eq!(layout.variable(3), Some(Variable::State(0)));
        assert_eq!(layout.variable(5), Some(Variable::Derivative(0)));
        assert_eq!(layout.all().count(), layout.count());
    }
}
