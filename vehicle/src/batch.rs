//! Many runs at once: a job per parameter set (and per input, or per anything else),
//! spread over the machine's cores with rayon, the results returned in the order of the
//! jobs whatever the scheduling, so a study gives the same table on every machine.
//!
//! [`grid`] builds the parameter sets of a full-factorial sweep, [`variants`] the
//! models they describe (every value checked against the model's parameter table
//! before anything runs), and [`Batch::map`] runs a closure on each. Sweeps, the
//! benches and bindings to other languages use this one runner.

use std::fmt;
use std::sync::Arc;

use rayon::prelude::*;

use crate::meta::ParamError;
use crate::Model;

/// One parameter set: values by parameter name, applied over a base model.
pub type ParamOverrides = Vec<(String, f64)>;

/// Where a batch runs: rayon's global pool, or a pool of its own with a set number of
/// threads (started once, used by every [`Batch::map`]).
#[derive(Clone, Debug, Default)]
pub struct Batch {
    pool: Option<Arc<rayon::ThreadPool>>,
}

/// Why a batch could not run; no job has run.
#[derive(Clone, Debug, PartialEq)]
pub enum BatchError {
    /// Zero threads were asked for.
    NoThreads,
    /// The operating system refused the threads.
    ThreadPool(String),
    /// Parameter set `set` gives parameter `name` a value the model refuses.
    Param {
        /// Index of the parameter set.
        set: usize,
        /// The parameter's name as given.
        name: String,
        /// Why the model refused it.
        error: ParamError,
    },
}

impl fmt::Display for BatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoThreads => f.write_str("a batch needs at least one thread"),
            Self::ThreadPool(message) => write!(f, "cannot start the batch's threads: {message}"),
            Self::Param {
                set,
                name,
                error: ParamError::Unknown,
            } => write!(
                f,
                "parameter set {set}: the model has no parameter `{name}`"
            ),
            Self::Param { set, error, .. } => write!(f, "parameter set {set}: {error}"),
        }
    }
}

impl std::error::Error for BatchError {}

impl Batch {
    /// A batch on every core rayon finds (its global pool).
    pub fn new() -> Self {
        Self::default()
    }

    /// A batch on `threads` threads of its own.
    pub fn with_threads(threads: usize) -> Result<Self, BatchError> {
        if threads == 0 {
            return Err(BatchError::NoThreads);
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|error| BatchError::ThreadPool(error.to_string()))?;
        Ok(Self {
            pool: Some(Arc::new(pool)),
        })
    }

    /// `job` applied to every item of `jobs`, in parallel; the results are in the
    /// order of `jobs`.
    pub fn map<J, R, F>(&self, jobs: &[J], job: F) -> Vec<R>
    where
        J: Sync,
        R: Send,
        F: Fn(&J) -> R + Sync,
    {
        let run = || jobs.par_iter().map(&job).collect();
        match &self.pool {
            None => run(),
            Some(pool) => pool.install(run),
        }
    }
}

/// Every combination of the axes' values (the last axis varies fastest): the parameter
/// sets of a full-factorial sweep. No axes give one empty set (the base model).
pub fn grid(axes: &[(&str, &[f64])]) -> Vec<ParamOverrides> {
    axes.iter().fold(vec![Vec::new()], |sets, &(name, values)| {
        sets.iter()
            .flat_map(|set| {
                values.iter().map(move |&value| {
                    let mut next = set.clone();
                    next.push((name.to_owned(), value));
                    next
                })
            })
            .collect()
    })
}

/// `base` with each parameter set applied, in order; the first value the model's
/// parameter table refuses stops it, so a batch never runs a model it would refuse.
pub fn variants<M, const NX: usize, const NU: usize, const NY: usize>(
    base: &M,
    sets: &[ParamOverrides],
) -> Result<Vec<M>, BatchError>
where
    M: Model<NX, NU, NY> + Clone,
{
    sets.iter()
        .enumerate()
        .map(|(set, overrides)| {
            let mut model = base.clone();
            for (name, value) in overrides {
                model
                    .set_param(name, *value)
                    .map_err(|error| BatchError::Param {
                        set,
                        name: name.clone(),
                        error,
                    })?;
            }
            Ok(model)
        })
        .collect()
}
