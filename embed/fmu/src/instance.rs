//! One FMU instance: which interface it was instantiated for, where it is in the FMI 2.0
//! state machine, the model with its parameters, time, state and inputs, and the
//! checks every call makes before it changes anything. A call that fails a check
//! returns the reason and leaves the instance as it was; [`crate::fmi2`] logs the
//! reason and returns `fmi2Error`.

use vehicle::integrate::rk4_step_dyn;
use vehicle::DynModel;

use crate::description::variable_name;
use crate::layout::{Layout, Variable};
use crate::model::{internal_step, stiffest_mode, substeps, NewModel, MAX_SUBSTEPS};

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
pub struct Instance {
    /// The interface it was instantiated for.
    pub interface: Interface,
    /// Where it is in the state machine.
    pub mode: Mode,
    new_model: NewModel,
    model: Box<dyn DynModel>,
    layout: Layout,
    time: f64,
    x: Vec<f64>,
    u: Vec<f64>,
    /// Co-Simulation's internal RK4 step, chosen when initialisation ends.
    step: f64,
}

impl Instance {
    /// A new instance of the model `new_model` makes, with its default parameters, zero
    /// state and inputs at `t = 0`.
    pub fn new(interface: Interface, new_model: NewModel) -> Self {
        let model = new_model();
        let layout = Layout::of(model.as_ref());
        Self {
            interface,
            mode: Mode::Instantiated,
            new_model,
            x: vec![0.0; layout.nx],
            u: vec![0.0; layout.nu],
            model,
            layout,
            time: 0.0,
            step: f64::NAN,
        }
    }

    /// The model, with the parameters set so far.
    pub fn model(&self) -> &dyn DynModel {
        self.model.as_ref()
    }

    /// The layout of the model's variables.
    pub fn layout(&self) -> Layout {
        self.layout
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

    /// Ends initialisation (`fmi2ExitInitializationMode`): Model Exchange goes to event
    /// mode; Co-Simulation chooses its internal step from the stiffest mode at the
    /// start ([`internal_step`]) and waits for `fmi2DoStep`.
    pub fn exit_initialization(&mut self) -> Outcome<String> {
        match self.interface {
            Interface::ModelExchange => {
                self.enter(Mode::Event);
                Ok("initialised for Model Exchange".to_owned())
            }
            Interface::CoSimulation => {
                let lambda = stiffest_mode(self.model(), self.time, &self.x, &self.u)?;
                self.step = internal_step(lambda);
                self.enter(Mode::StepComplete);
                Ok(format!(
                    "Co-Simulation steps with RK4 at {:e} s (stiffest mode |λ| = {lambda:.4e} 1/s)",
                    self.step
                ))
            }
        }
    }

    /// Co-Simulation's internal step, s (NaN before initialisation ends).
    pub fn internal_step(&self) -> f64 {
        self.step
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
        let variables = self.resolve(references)?;
        let needs_rhs = variables
            .iter()
            .any(|v| matches!(v, Variable::Derivative(_)));
        let needs_outputs = variables.iter().any(|v| matches!(v, Variable::Output(_)));
        let derivatives = needs_rhs.then(|| self.derivatives()).transpose()?;
        let outputs = needs_outputs.then(|| self.outputs()).transpose()?;
        let params = self.model.param_table();
        for (value, variable) in values.iter_mut().zip(variables) {
            *value = match variable {
                Variable::Param(i) => self.model.param_value(params[i].name).unwrap_or(f64::NAN),
                Variable::State(i) => self.x[i],
                Variable::Input(i) => self.u[i],
                Variable::Derivative(i) => derivatives.as_ref().map_or(f64::NAN, |d| d[i]),
                Variable::Output(i) => outputs.as_ref().map_or(f64::NAN, |y| y[i]),
            };
        }
        Ok(())
    }

    /// Sets the variables `references`; every one is checked before any is set.
    pub fn set_real(&mut self, references: &[u32], values: &[f64]) -> Outcome {
        let variables = self.resolve(references)?;
        for (&variable, &value) in variables.iter().zip(values) {
            self.check_settable(variable, value)?;
        }
        for (variable, &value) in variables.into_iter().zip(values) {
            match variable {
                Variable::Param(i) => {
                    let name = self.model.param_table()[i].name;
                    self.model
                        .set_param_value(name, value)
                        .map_err(|error| error.to_string())?;
                }
                Variable::State(i) => self.x[i] = value,
                Variable::Input(i) => self.u[i] = value,
                // refused by `check_settable`
                Variable::Derivative(_) | Variable::Output(_) => {}
            }
        }
        Ok(())
    }

    /// The choice parameters `references` (enumerations), for `fmi2GetInteger`.
    pub fn get_choices(&self, references: &[u32], values: &mut [i32]) -> Outcome {
        self.require("fmi2GetInteger", INITIALISED)?;
        let indices = self.choices(references)?;
        for (value, i) in values.iter_mut().zip(indices) {
            let param = &self.model.param_table()[i];
            *value = self.model.param_value(param.name).map_or(-1, |v| v as i32);
        }
        Ok(())
    }

    /// Sets the choice parameters `references` to the items numbered `values`
    /// (`fmi2SetInteger`); every one is checked before any is set.
    pub fn set_choices(&mut self, references: &[u32], values: &[i32]) -> Outcome {
        let reals: Vec<f64> = values.iter().map(|&v| f64::from(v)).collect();
        self.choices(references)?;
        self.set_real(references, &reals)
    }

    /// The parameter indices of `references`, each of which must be a choice parameter.
    fn choices(&self, references: &[u32]) -> Outcome<Vec<usize>> {
        self.resolve(references)?
            .into_iter()
            .map(|variable| match variable {
                Variable::Param(i) if self.model.param_table()[i].is_choice() => Ok(i),
                other => Err(format!(
                    "`{}` is not an Integer or Enumeration variable (only choice parameters are)",
                    variable_name(self.model(), other)
                )),
            })
            .collect()
    }

    fn check_settable(&self, variable: Variable, value: f64) -> Outcome {
        let allowed: &[Mode] = match variable {
            Variable::Param(_) | Variable::Input(_) => &[
                Mode::Instantiated,
                Mode::Initialization,
                Mode::Event,
                Mode::ContinuousTime,
                Mode::StepComplete,
            ],
            Variable::State(_) => &[Mode::Instantiated, Mode::Initialization],
            Variable::Derivative(_) | Variable::Output(_) => &[],
        };
        let name = variable_name(self.model(), variable);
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
            return self.model.param_table()[i]
                .check(value)
                .map_err(|error| error.to_string());
        }
        if !value.is_finite() {
            return Err(format!("value {value} for `{name}` is not finite"));
        }
        Ok(())
    }

    /// The continuous states.
    pub fn states(&self) -> &[f64] {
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
    pub fn derivatives(&self) -> Outcome<Vec<f64>> {
        let mut out = vec![0.0; self.layout.nx];
        self.model
            .rhs_into(self.time, &self.x, &self.u, &mut out)
            .map_err(|error| error.to_string())?;
        finite(&out, "the derivative of", self.model.state_names())?;
        Ok(out)
    }

    /// The outputs `y = g(t, x, u)`, refused when one is not finite, naming it.
    pub fn outputs(&self) -> Outcome<Vec<f64>> {
        let mut out = vec![0.0; self.layout.ny];
        self.model
            .outputs_into(self.time, &self.x, &self.u, &mut out)
            .map_err(|error| error.to_string())?;
        finite(&out, "output", self.model.output_names())?;
        Ok(out)
    }

    /// `Σ_j ∂v_i/∂k_j · dk_j` for state derivatives or outputs `unknowns` and states or
    /// inputs `knowns`, from the model's exact Jacobians.
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        result: &mut [f64],
    ) -> Outcome {
        self.require("fmi2GetDirectionalDerivative", INITIALISED)?;
        let rows = self.resolve(unknowns)?;
        for &row in &rows {
            if !matches!(row, Variable::Derivative(_) | Variable::Output(_)) {
                return Err(format!(
                    "directional derivatives are provided for state derivatives and outputs, not for `{}`",
                    variable_name(self.model(), row)
                ));
            }
        }
        let columns = self.resolve(knowns)?;
        for &column in &columns {
            if !matches!(column, Variable::State(_) | Variable::Input(_)) {
                return Err(format!(
                    "`{}` is not a known (a state or an input) of the derivatives and outputs",
                    variable_name(self.model(), column)
                ));
            }
        }
        let Layout { nx, nu, ny, .. } = self.layout;
        let (t, x, u) = (self.time, &self.x[..], &self.u[..]);
        let size = |error: vehicle::SizeError| error.to_string();
        let mut fx = vec![0.0; nx * nx];
        let mut fu = vec![0.0; nx * nu];
        let mut gx = vec![0.0; ny * nx];
        let mut gu = vec![0.0; ny * nu];
        self.model.jacobian_x_into(t, x, u, &mut fx).map_err(size)?;
        self.model.jacobian_u_into(t, x, u, &mut fu).map_err(size)?;
        self.model
            .output_jacobian_x_into(t, x, u, &mut gx)
            .map_err(size)?;
        self.model
            .output_jacobian_u_into(t, x, u, &mut gu)
            .map_err(size)?;
        for (out, &row) in result.iter_mut().zip(&rows) {
            // the rows of the Jacobians with respect to the states and to the inputs
            let (by_state, by_input) = match row {
                Variable::Derivative(i) => (&fx[i * nx..][..nx], &fu[i * nu..][..nu]),
                Variable::Output(i) => (&gx[i * nx..][..nx], &gu[i * nu..][..nu]),
                _ => unreachable!("checked above"),
            };
            *out = columns
                .iter()
                .zip(seed)
                .map(|(column, &dk)| match *column {
                    Variable::State(j) => by_state[j] * dk,
                    Variable::Input(j) => by_input[j] * dk,
                    _ => 0.0,
                })
                .sum();
        }
        Ok(())
    }

    /// Co-Simulation step from `current` over `step` with the inputs held: the fewest
    /// equal RK4 steps no longer than the internal step. A step that would need more
    /// than [`MAX_SUBSTEPS`] of them is refused before any work, and so is a step whose
    /// end state is not finite; either leaves the instance as it was.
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
        let internal = self.step;
        let substeps = substeps(step, internal);
        if substeps > MAX_SUBSTEPS as f64 {
            return Err(format!(
                "communication step {step} s would take {substeps:e} internal RK4 steps of \
                 {internal:e} s; one fmi2DoStep takes at most {MAX_SUBSTEPS} ({} s): split the step",
                MAX_SUBSTEPS as f64 * internal
            ));
        }
        let dt = step / substeps;
        let nx = self.layout.nx;
        let mut x = self.x.clone();
        let mut next = vec![0.0; nx];
        let mut work = vec![0.0; 5 * nx];
        for k in 0..substeps as u64 {
            let t = current + k as f64 * dt;
            rk4_step_dyn(self.model(), t, &x, &self.u, dt, &mut next, &mut work)
                .map_err(|error| error.to_string())?;
            if let Some(bad) = next.iter().position(|v| !v.is_finite()) {
                return Err(format!(
                    "state `{}` became non-finite at t = {} in the step to t = {}; the \
                     instance stays at t = {current}",
                    self.model.state_names()[bad],
                    t + dt,
                    current + step
                ));
            }
            std::mem::swap(&mut x, &mut next);
        }
        self.x = x;
        self.time = current + step;
        Ok(())
    }

    /// Back to the defaults (`fmi2Reset`).
    pub fn reset(&mut self) {
        *self = Self::new(self.interface, self.new_model);
    }

    /// The variables of `references`, or the first reference that names none.
    fn resolve(&self, references: &[u32]) -> Outcome<Vec<Variable>> {
        references
            .iter()
            .map(|&vr| {
                self.layout
                    .variable(vr)
                    .ok_or_else(|| format!("no variable has value reference {vr}"))
            })
            .collect()
    }
}

/// Refuses `values` if one is not finite: "`what` `name` is inf at this state and time".
fn finite(values: &[f64], what: &str, names: &[&str]) -> Outcome {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(bad) => Err(format!(
            "{what} `{}` is {} at this state and time",
            names[bad], values[bad]
        )),
    }
}
