//! Runs of the built-in models with any integrator the CLI offers: the adaptive
//! methods (Dormand-Prince 5(4), ROS34PW2) need the model's sizes at compile time, so
//! a built-in model (the HMMWV forms, the bicycle) runs on the generic run path of its
//! own type ([`vehicle::sim::run`], as `hmmwv generic run` does), the samples collected
//! into the same [`Columns`] as the run-time-sized RK4 path gives. A model loaded from
//! a C library has no such type and runs with RK4 only.

use std::io;

use vehicle::hmmwv::{Hmmwv14, Hmmwv14DamperTable, Hmmwv14Mf, Hmmwv14Published};
use vehicle::integrate::IntegrationError;
use vehicle::nalgebra::{Const, DimMin, SVector};
use vehicle::sim::{describe_stop, error_time, run, Recorder, RunEnd, SampleRef, Stops};
use vehicle::Model;

use crate::backend::{Backend, Bicycle};
use crate::runs::{Columns, RunPlan, SampledInputs, Stop};

/// The samples of a run, column by column.
struct ColumnRecorder<'a> {
    columns: &'a mut Columns,
}

impl<const NX: usize, const NU: usize, const NY: usize> Recorder<NX, NU, NY>
    for ColumnRecorder<'_>
{
    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        self.columns.time.push(sample.time_s);
        let values = sample
            .state
            .iter()
            .chain(sample.inputs.iter())
            .chain(sample.outputs.iter());
        for (column, value) in self.columns.signals.iter_mut().zip(values) {
            column.push(*value);
        }
        Ok(())
    }
}

/// Runs `model` as `plan` says (any method) with `inputs`.
fn run_typed<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    inputs: &SampledInputs,
    plan: &RunPlan,
) -> Columns
where
    M: Model<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let mut columns = Columns::with_capacity(NX + NU + NY, plan.samples);
    let mut driven = |t: f64, _x: &SVector<f64, NX>| {
        let mut u = SVector::<f64, NU>::zeros();
        inputs.at(t, u.as_mut_slice());
        u
    };
    let limit = plan.max_abs_state;
    let diverged =
        move |_t: f64, x: &SVector<f64, NX>| limit.is_some_and(|l| x.iter().any(|v| v.abs() > l));
    let stops = Stops {
        diverged: limit.is_some().then_some(&diverged as _),
        ..Stops::default()
    };
    let x0 = SVector::<f64, NX>::from_column_slice(&plan.x0);
    let mut recorder = ColumnRecorder {
        columns: &mut columns,
    };
    let report = run(model, &mut driven, x0, &plan.spec, stops, &mut recorder);
    columns.stop = match report.map(|report| report.end) {
        Ok(RunEnd::Diverged(error)) => Some(stop_of::<M, NX, NU, NY>(&error)),
        Ok(_) => None,
        // the plan was checked and x0 has nx values
        Err(error) => unreachable!("{error}"),
    };
    columns
}

/// The state an integration error carries: the last finite one for a state that became
/// non-finite (zeros for a span that never started).
pub fn error_state<const NX: usize>(error: &IntegrationError<NX>) -> SVector<f64, NX> {
    match error {
        IntegrationError::NonFiniteState { last_state, .. } => *last_state,
        IntegrationError::Diverged { state, .. }
        | IntegrationError::StepSizeTooSmall { state, .. }
        | IntegrationError::SingularIterationMatrix { state, .. } => *state,
        IntegrationError::InvalidSpan { .. } => SVector::zeros(),
    }
}

/// The stop of an integration error of model `M`: time, state and the message naming
/// the states.
fn stop_of<M, const NX: usize, const NU: usize, const NY: usize>(
    error: &IntegrationError<NX>,
) -> Stop
where
    M: Model<NX, NU, NY>,
{
    Stop {
        t: error_time(error),
        state: error_state(error).as_slice().to_vec(),
        message: describe_stop::<M, NX, NU, NY>(error),
    }
}

/// Runs `backend` on its own type as `plan` says, if it is a built-in model.
pub fn run_builtin(
    backend: &dyn Backend,
    inputs: &SampledInputs,
    plan: &RunPlan,
) -> Option<Columns> {
    let any = backend.as_any();
    if let Some(m) = any.downcast_ref::<Hmmwv14Published>() {
        Some(run_typed(m, inputs, plan))
    } else if let Some(m) = any.downcast_ref::<Hmmwv14>() {
        Some(run_typed(m, inputs, plan))
    } else if let Some(m) = any.downcast_ref::<Hmmwv14Mf>() {
        Some(run_typed(m, inputs, plan))
    } else if let Some(m) = any.downcast_ref::<Hmmwv14DamperTable>() {
        Some(run_typed(m, inputs, plan))
    } else {
        any.downcast_ref::<Bicycle>()
            .map(|m| run_typed(m, inputs, plan))
    }
}

/// Whether `backend` is a built-in model (which runs with every method).
pub fn is_builtin(backend: &dyn Backend) -> bool {
    let any = backend.as_any();
    any.is::<Hmmwv14Published>()
        || any.is::<Hmmwv14>()
        || any.is::<Hmmwv14Mf>()
        || any.is::<Hmmwv14DamperTable>()
        || any.is::<Bicycle>()
}
