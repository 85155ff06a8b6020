//! One FMU instance: which interface it was instantiated for, where it is in the FMI 2.0
//! state machine, the model with its parameters, time, state and inputs, and the
//! checks every call makes before it changes anything. A call that fails a check
//! returns the reason and leaves the instance as it was; [`crate::fmi2`] logs the
//! reason and returns `fmi2Error`.

use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::{SMatrix, SVector};
use vehicle::Model;

use crate::exported::{
    param_values, set_param, Exported, CO_SIMULATION_MAX_STEP, CO_SIMULATION_MAX_SUBSTEPS, NU, NX,
    NY,
};
use crate::layout::Variable;

/// The result of a call: the reason it was refused or failed.
pub type Outcome<T = ()> = Result<T, String>;

/// The interface an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// Model Exchange: the importer integrates.
    ModelExchange,
    /// Co-Simulation: `fmi2DoStep` integrates with fixed-step RK4.
    CoSimulation,
}

/// The states of the FMI 2.0 state machine this FMU distinguishes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    Initialization,
    /// Model Exchange event mode.
    Event,
    /// Model Exchange continuous-time mode.
    ContinuousTime,
    /// Co-Simulation, initialised and between steps.
    StepComplete,
    /// After `fmi2Terminate`.
    Terminated,
}

/// Modes in which values can be read.
pub const INITIALISED: &[Mode] = &[
    Mode::Initialization,
    Mode::Event,
    Mode::ContinuousTime,
    Mode::StepComplete,
    Mode::Terminated,
];

/// An instance of the exported model.
#[derive(Clone, Debug)]
pub struct Instance {
    /// The interface it was instantiated for.
    pub interface: Interface,
    /// Where it is in the state machine.
    pub mode: Mode,
    model: Exported,
    time: f64,
    x: SVector<f64, NX>,
    u: SVector<f64, NU>,
}

impl Instance {
    /// A new instance with the default parameters, zero state and inputs at `t = 0`.
    pub fn new(interface: Interface) -> Self {
        Self {
            interface,
            mode: Mode::Instantiated,
            model: Exported::default(),
            time: 0.0,
            x: SVector::zeros(),
            u: SVector::zeros(),
        }
    }

    /// Refuses the call `function` unless the instance is in one of `allowed`.
    pub fn require(&self, function: &str, allowed: &[Mode]) -> Outcome {
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            Err(format!(
                "{function} is not allowed in {:?} mode (allowed in {allowed:?})",
                self.mode
            ))
        }
    }

    /// Refuses the call `function` unless the instance was made for `interface`.
    pub fn require_interface(&self, function: &str, interface: Interface) -> Outcome {
        if self.interface == interface {
            Ok(())
        } else {
            Err(format!(
                "{function} belongs to {interface:?}, but the instance is {:?}",
                self.interface
            ))
        }
    }

    /// Moves to `mode`.
    pub fn enter(&mut self, mode: Mode) {
        self.mode = mode;
    }

    /// Sets the start time (`fmi2SetupExperiment`).
    pub fn set_time(&mut self, time: f64) -> Outcome {
        if !time.is_finite() {
            return Err(format!("time {time} is not finite"));
        }
        self.time = time;
        Ok(())
    }

    /// The current time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The values of the variables `references`.
    pub fn get_real(&self, references: &[u32], values: &mut [f64]) -> Outcome {
        self.require("fmi2GetReal", INITIALISED)?;
        let variables = resolve(references)?;
        let needs_rhs = variables
            .iter()
            .any(|v| matches!(v, Variable::Derivative(_)));
        let needs_outputs = variables.iter().any(|v| matches!(v, Variable::Output(_)));
        let derivatives = needs_rhs.then(|| self.derivatives()).transpose()?;
        let outputs = needs_outputs.then(|| self.outputs()).transpose()?;
        let params = param_values(&self.model);
        for (value, variable) in values.iter_mut().zip(variables) {
            *value = match variable {
                Variable::Param(i) => params[i],
                Variable::State(i) => self.x[i],
                Variable::Input(i) => self.u[i],
                Variable::Derivative(i) => derivatives.map_or(f64::NAN, |d| d[i]),
                Variable::Output(i) => outputs.map_or(f64::NAN, |y| y[i]),
            };
        }
        Ok(())
    }

    /// Sets the variables `references`; every one is checked before any is set.
    pub fn set_real(&mut self, references: &[u32], values: &[f64]) -> Outcome {
        let variables = resolve(references)?;
        for (&variable, &value) in variables.iter().zip(values) {
            self.check_settable(variable, value)?;
        }
        for (variable, &value) in variables.into_iter().zip(values) {
            match variable {
                Variable::Param(i) => set_param(&mut self.model, i, value),
                Variable::State(i) => self.x[i] = value,
                Variable::Input(i) => self.u[i] = value,
                // refused by `check_settable`
                Variable::Derivative(_) | Variable::Output(_) => {}
            }
        }
        Ok(())
    }

    fn check_settable(&self, variable: Variable, value: f64) -> Outcome {
        let allowed: &[Mode] = match variable {
            Variable::Param(_) => &[
                Mode::Instantiated,
                Mode::Initialization,
                Mode::Event,
                Mode::ContinuousTime,
                Mode::StepComplete,
            ],
            Variable::State(_) => &[Mode::Instantiated, Mode::Initialization],
            Variable::Input(_) => &[
                Mode::Instantiated,
                Mode::Initialization,
                Mode::Event,
                Mode::ContinuousTime,
                Mode::StepComplete,
            ],
            Variable::Derivative(_) | Variable::Output(_) => &[],
        };
        let name = crate::description::variable_name(variable);
        if allowed.is_empty() {
            return Err(format!("`{name}` is calculated and cannot be set"));
        }
        if !allowed.contains(&self.mode) {
            return Err(format!(
                "`{name}` cannot be set in {:?} mode (allowed in {allowed:?})",
                self.mode
            ));
        }
        if let Variable::Param(i) = variable {
            // the model's parameter table: finite, inside the declared range, a choice
            return <Exported as Model<NX, NU, NY>>::PARAMS[i]
                .check(value)
                .map_err(|error| error.to_string());
        }
        if !value.is_finite() {
            return Err(format!("value {value} for `{name}` is not finite"));
        }
        Ok(())
    }

    /// The continuous states.
    pub fn states(&self) -> &SVector<f64, NX> {
        &self.x
    }

    /// Sets the continuous states (`fmi2SetContinuousStates`).
    pub fn set_states(&mut self, x: &[f64]) -> Outcome {
        if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!("state {bad} = {} is not finite", x[bad]));
        }
        self.x.copy_from_slice(x);
        Ok(())
    }

    /// `ẋ = f(t, x, u)`, refused when a component is not finite (a state far outside
    /// the model's range), naming it.
    pub fn derivatives(&self) -> Outcome<SVector<f64, NX>> {
        let derivatives = self.model.rhs(self.time, &self.x, &self.u);
        finite(&derivatives, "the derivative of", &Exported::STATE_NAMES)?;
        Ok(derivatives)
    }

    /// `Σ_j ∂v_i/∂k_j · dk_j` for derivatives `unknowns` and states or inputs `knowns`,
    /// from the exact Jacobians.
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        result: &mut [f64],
    ) -> Outcome {
        self.require("fmi2GetDirectionalDerivative", INITIALISED)?;
        let rows = resolve(unknowns)?
            .into_iter()
            .map(|variable| match variable {
                Variable::Derivative(i) => Ok(i),
                other => Err(format!(
                    "directional derivatives are provided for state derivatives only, not for `{}`",
                    crate::description::variable_name(other)
                )),
            })
            .collect::<Outcome<Vec<usize>>>()?;
        let columns = resolve(knowns)?;
        for &column in &columns {
            if !matches!(column, Variable::State(_) | Variable::Input(_)) {
                return Err(format!(
                    "`{}` is not a known (a state or an input) of the derivatives",
                    crate::description::variable_name(column)
                ));
            }
        }
        let jx: SMatrix<f64, NX, NX> = self.model.jacobian_x(self.time, &self.x, &self.u);
        let ju: SMatrix<f64, NX, NU> = self.model.jacobian_u(self.time, &self.x, &self.u);
        for (out, &row) in result.iter_mut().zip(&rows) {
            *out = columns
                .iter()
                .zip(seed)
                .map(|(column, &dk)| match *column {
                    Variable::State(j) => jx[(row, j)] * dk,
                    Variable::Input(j) => ju[(row, j)] * dk,
                    _ => 0.0,
                })
                .sum();
        }
        Ok(())
    }

    /// Co-Simulation step from `current` over `step` with the inputs held: the fewest
    /// equal RK4 steps no longer than [`CO_SIMULATION_MAX_STEP`]. A step that would need
    /// more than [`CO_SIMULATION_MAX_SUBSTEPS`] of them is refused before any work, and
    /// so is a step whose end state is not finite; either leaves the instance as it was.
    pub fn do_step(&mut self, current: f64, step: f64) -> Outcome {
        self.require_interface("fmi2DoStep", Interface::CoSimulation)?;
        self.require("fmi2DoStep", &[Mode::StepComplete])?;
        if !(step.is_finite() && step > 0.0) {
            return Err(format!(
                "communication step {step} is not positive and finite"
            ));
        }
        if (current - self.time).abs() > 1e-9 * self.time.abs().max(1.0) {
            return Err(format!(
                "communication point {current} is not the instance's time {}",
                self.time
            ));
        }
        let substeps = (step / CO_SIMULATION_MAX_STEP - 1e-9).ceil().max(1.0);
        if substeps > CO_SIMULATION_MAX_SUBSTEPS as f64 {
            return Err(format!(
                "communication step {step} s would take {substeps:e} internal RK4 steps of at \
                 most {CO_SIMULATION_MAX_STEP} s; one fmi2DoStep takes at most \
                 {CO_SIMULATION_MAX_SUBSTEPS} ({} s): split the step",
                CO_SIMULATION_MAX_SUBSTEPS as f64 * CO_SIMULATION_MAX_STEP
            ));
        }
        let dt = step / substeps;
        let mut x = self.x;
        for k in 0..substeps as u64 {
            let t = current + k as f64 * dt;
            x = rk4_step(&Driven::new(&self.model, &self.u), t, &x, dt);
            if let Some(bad) = x.iter().position(|v| !v.is_finite()) {
                return Err(format!(
                    "state `{}` became non-finite at t = {} in the step to t = {}; the \
                     instance stays at t = {current}",
                    <Exported as Model<NX, NU, NY>>::STATE_NAMES[bad],
                    t + dt,
                    current + step
                ));
            }
        }
        self.x = x;
        self.time = current + step;
        Ok(())
    }

    /// Back to the defaults (`fmi2Reset`).
    pub fn reset(&mut self) {
        *self = Self::new(self.interface);
    }

    /// The outputs `y = g(t, x, u)`, refused when one is not finite, naming it.
    pub fn outputs(&self) -> Outcome<SVector<f64, NY>> {
        let outputs = self.model.outputs(self.time, &self.x, &self.u);
        finite(&outputs, "output", &Exported::OUTPUT_NAMES)?;
        Ok(outputs)
    }
}

/// Refuses `values` if one is not finite: "`what` `name` is not finite at this state".
fn finite<const N: usize>(values: &SVector<f64, N>, what: &str, names: &[&str; N]) -> Outcome {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(bad) => Err(format!(
            "{what} `{}` is {} at this state and time",
            names[bad], values[bad]
        )),
    }
}

/// The variables of `references`, or the first reference that names none.
fn resolve(references: &[u32]) -> Outcome<Vec<Variable>> {
    references
        .iter()
        .map(|&vr| {
            Variable::from_reference(vr)
                .ok_or_else(|| format!("no variable has value reference {vr}"))
        })
        .collect()
}
