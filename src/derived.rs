//! A model derived at run time (model-dsl), with numeric evaluation of its state-space
//! form for tests: `ẋ`, Jacobians and outputs at given states, inputs and parameters.

use std::collections::HashMap;

use model_dsl::ir::Model;
use model_dsl::mechanics::{Equations, StateSpace, System};
pub use model_dsl::Method;
use model_dsl::{ExprId, SymId};

use crate::rng::Rng;

/// A derived model and its state-space form.
pub struct Derived {
    pub system: System,
    pub equations: Equations,
    pub state_space: StateSpace,
}

impl Derived {
    /// Resolves and derives `model`; panics with the diagnostics if it fails.
    pub fn new(model: &Model, method: Method) -> Derived {
        let derivation = model_dsl::derive(model, method).unwrap_or_else(|d| panic!("{d:?}"));
        Derived::from_derivation(derivation)
    }

    /// The parts of a finished derivation (e.g. of a model found in Rust source).
    pub fn from_derivation(derivation: model_dsl::Derivation) -> Derived {
        Derived {
            system: derivation.system,
            equations: derivation.equations,
            state_space: derivation.state_space,
        }
    }

    /// Names of the states, in state-vector order.
    pub fn state_names(&self) -> Vec<String> {
        self.names(&self.state_space.states)
    }

    /// Names of the inputs, in input-vector order.
    pub fn input_names(&self) -> Vec<String> {
        self.names(&self.state_space.inputs)
    }

    fn names(&self, syms: &[SymId]) -> Vec<String> {
        syms.iter()
            .map(|&s| self.system.graph.symbol_info(s).name.clone())
            .collect()
    }

    /// Index of a state by symbol name (`zs`, `zs_dot`).
    pub fn state_index(&self, name: &str) -> usize {
        let sym = self
            .system
            .graph
            .find_symbol(name)
            .unwrap_or_else(|| panic!("no symbol `{name}`"));
        self.state_space
            .states
            .iter()
            .position(|&s| s == sym)
            .unwrap_or_else(|| panic!("`{name}` is not a state"))
    }

    /// Parameter defaults, states and inputs as one symbol assignment.
    pub fn assignment(&self, x: &[f64], inputs: &[f64]) -> HashMap<SymId, f64> {
        let mut values: HashMap<SymId, f64> = self
            .system
            .params
            .iter()
            .map(|p| (p.scalar.sym, p.default))
            .collect();
        values.extend(
            self.state_space
                .states
                .iter()
                .copied()
                .zip(x.iter().copied()),
        );
        values.extend(
            self.state_space
                .inputs
                .iter()
                .copied()
                .zip(inputs.iter().copied()),
        );
        values.insert(self.system.time, 0.0);
        values
    }

    /// Evaluates expressions of this derivation at a state.
    pub fn eval(&self, exprs: &[ExprId], x: &[f64], inputs: &[f64]) -> Vec<f64> {
        let values = self.assignment(x, inputs);
        self.system.graph.eval_many(exprs, |s| {
            *values.get(&s).unwrap_or_else(|| {
                panic!("no value for `{}`", self.system.graph.symbol_info(s).name)
            })
        })
    }

    /// `ẋ` at a state.
    pub fn rhs(&self, x: &[f64], inputs: &[f64]) -> Vec<f64> {
        self.eval(&self.state_space.rhs, x, inputs)
    }

    /// `∂ẋ/∂x` at a state, row-major.
    pub fn jacobian_x(&self, x: &[f64], inputs: &[f64]) -> Vec<Vec<f64>> {
        self.state_space
            .jacobian_x
            .iter()
            .map(|row| self.eval(row, x, inputs))
            .collect()
    }

    /// `∂ẋ/∂inputs` at a state, row-major.
    pub fn jacobian_u(&self, x: &[f64], inputs: &[f64]) -> Vec<Vec<f64>> {
        self.state_space
            .jacobian_u
            .iter()
            .map(|row| self.eval(row, x, inputs))
            .collect()
    }

    /// A matrix of expressions of this derivation at a state, row-major.
    pub fn eval_matrix(&self, matrix: &[Vec<ExprId>], x: &[f64], inputs: &[f64]) -> Vec<Vec<f64>> {
        matrix.iter().map(|row| self.eval(row, x, inputs)).collect()
    }

    /// `∂ẋ/∂p` at a state, row-major (columns in parameter order).
    pub fn jacobian_p(&self, x: &[f64], inputs: &[f64]) -> Vec<Vec<f64>> {
        self.state_space
            .jacobian_p
            .iter()
            .map(|row| self.eval(row, x, inputs))
            .collect()
    }

    /// `∂y/∂p` at a state, row-major.
    pub fn output_jacobian_p(&self, x: &[f64], inputs: &[f64]) -> Vec<Vec<f64>> {
        self.state_space
            .output_jacobian_p
            .iter()
            .map(|row| self.eval(row, x, inputs))
            .collect()
    }

    /// `exprs` at a state with parameter `param` (an index into `system.params`) set to
    /// `value` instead of its default.
    pub fn eval_with_param(
        &self,
        exprs: &[ExprId],
        x: &[f64],
        inputs: &[f64],
        param: usize,
        value: f64,
    ) -> Vec<f64> {
        let mut values = self.assignment(x, inputs);
        values.insert(self.system.params[param].scalar.sym, value);
        self.system.graph.eval_many(exprs, |s| values[&s])
    }

    /// The outputs at a state.
    pub fn outputs(&self, x: &[f64], inputs: &[f64]) -> Vec<f64> {
        self.eval(&self.state_space.outputs, x, inputs)
    }

    /// A random state with every component in `[-scale, scale]`.
    pub fn random_state(&self, rng: &mut Rng, scale: f64) -> Vec<f64> {
        (0..self.state_space.states.len())
            .map(|_| rng.uniform(-scale, scale))
            .collect()
    }

    /// Random inputs in `[-scale, scale]`.
    pub fn random_inputs(&self, rng: &mut Rng, scale: f64) -> Vec<f64> {
        (0..self.state_space.inputs.len())
            .map(|_| rng.uniform(-scale, scale))
            .collect()
    }
}

/// `|a - b| <= tol * max(1, |a|, |b|)`.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * 1f64.max(a.abs()).max(b.abs())
}
