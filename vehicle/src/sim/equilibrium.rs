//! The static equilibrium of a model at constant inputs: a state where `f(0, x, u) = 0`,
//! found by Newton's method on the exact Jacobian `∂f/∂x` from a starting guess, with
//! a bounded number of iterations.
//!
//! Vehicle models have states whose derivative nothing depends on (positions, heading,
//! wheel angles): their columns of `∂f/∂x` are zero and the Jacobian is singular. Each
//! Newton step is therefore the least-squares step of least norm (the SVD with the
//! singular values below a relative threshold dropped), which leaves such states where
//! the guess put them; a step that does not reduce the residual is halved, a bounded
//! number of times.

use core::fmt;

use nalgebra::linalg::SVD;
use nalgebra::{DMatrix, DVector, SMatrix, SVector};

use crate::Model;

/// Newton iterations at most.
pub const MAX_NEWTON_ITERATIONS: usize = 50;
/// Step halvings per iteration at most.
const MAX_HALVINGS: usize = 30;
/// Sweeps of the SVD at most.
const MAX_SVD_ITERATIONS: usize = 500;
/// Singular values below this fraction of the largest are treated as zero.
const RANK_TOLERANCE: f64 = 1e-10;

/// How close to zero the residual must come: `|f_i| ≤ abs` for every state derivative.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquilibriumTolerance {
    /// Absolute part, in each state derivative's unit.
    pub abs: f64,
}

impl Default for EquilibriumTolerance {
    fn default() -> Self {
        Self { abs: 1e-9 }
    }
}

/// Why no equilibrium was found.
#[derive(Clone, Debug, PartialEq)]
pub enum EquilibriumError {
    /// The residual (or the Jacobian) at the starting guess is not finite.
    NotFinite {
        /// The state derivative or Jacobian row that is not finite.
        derivative_of: &'static str,
    },
    /// The iterations ran out; the state derivative furthest from zero and its value.
    NoConvergence {
        iterations: usize,
        derivative_of: &'static str,
        residual: f64,
    },
    /// The SVD of the Jacobian did not converge.
    Decomposition { iteration: usize },
}

impl fmt::Display for EquilibriumError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite { derivative_of } => write!(
                f,
                "no static equilibrium: the derivative of `{derivative_of}` is not finite at the starting state"
            ),
            Self::NoConvergence {
                iterations,
                derivative_of,
                residual,
            } => write!(
                f,
                "no static equilibrium found in {iterations} Newton iterations: the derivative of \
                 `{derivative_of}` stays at {residual:e}; give an initial state instead"
            ),
            Self::Decomposition { iteration } => write!(
                f,
                "no static equilibrium: the SVD of the Jacobian did not converge in Newton iteration {iteration}"
            ),
        }
    }
}

impl std::error::Error for EquilibriumError {}

/// The static equilibrium of `model` at inputs `u`, starting from `guess`.
pub fn equilibrium<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    u: &SVector<f64, NU>,
    guess: SVector<f64, NX>,
    tolerance: EquilibriumTolerance,
) -> Result<SVector<f64, NX>, EquilibriumError>
where
    M: Model<NX, NU, NY>,
{
    let residual = |x: &SVector<f64, NX>| model.rhs(0.0, x, u);
    let mut x = guess;
    let mut f = residual(&x);
    if let Some(row) = f.iter().position(|value| !value.is_finite()) {
        return Err(EquilibriumError::NotFinite {
            derivative_of: M::STATE_NAMES[row],
        });
    }
    let mut iterations = 0;
    for iteration in 0..MAX_NEWTON_ITERATIONS {
        iterations = iteration;
        if converged(&f, tolerance) {
            return Ok(x);
        }
        let jacobian: SMatrix<f64, NX, NX> = model.jacobian_x(0.0, &x, u);
        if let Some(entry) = jacobian.iter().position(|value| !value.is_finite()) {
            return Err(EquilibriumError::NotFinite {
                derivative_of: M::STATE_NAMES[entry % NX],
            });
        }
        let step =
            least_norm_step(jacobian, &f).ok_or(EquilibriumError::Decomposition { iteration })?;
        let norm = f.amax();
        let mut scale = 1.0;
        let mut accepted = false;
        for _ in 0..MAX_HALVINGS {
            let trial = x - step * scale;
            let f_trial = residual(&trial);
            if f_trial.iter().all(|value| value.is_finite()) && f_trial.amax() < norm {
                (x, f) = (trial, f_trial);
                accepted = true;
                break;
            }
            scale *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    if converged(&f, tolerance) {
        return Ok(x);
    }
    let worst = f.iamax();
    Err(EquilibriumError::NoConvergence {
        iterations: iterations + 1,
        derivative_of: M::STATE_NAMES[worst],
        residual: f[worst],
    })
}

fn converged<const NX: usize>(f: &SVector<f64, NX>, tolerance: EquilibriumTolerance) -> bool {
    f.amax() <= tolerance.abs
}

/// The least-norm solution `s` of `J s = f`, singular values below [`RANK_TOLERANCE`]
/// of the largest dropped; `None` if the SVD does not converge.
fn least_norm_step<const NX: usize>(
    jacobian: SMatrix<f64, NX, NX>,
    f: &SVector<f64, NX>,
) -> Option<SVector<f64, NX>> {
    // Dynamic sizes: the decomposition needs no dimension bounds on the caller.
    let dynamic = DMatrix::from_column_slice(NX, NX, jacobian.as_slice());
    let step = least_norm_solve(dynamic, &DVector::from_column_slice(f.as_slice()))?;
    Some(SVector::from_column_slice(step.as_slice()))
}

/// The least-norm least-squares solution `s` of `J s = f` for any shape of `J`,
/// singular values below [`RANK_TOLERANCE`] of the largest dropped; `None` if the SVD
/// does not converge. Shared with trim (`crate::handling`).
pub(crate) fn least_norm_solve(jacobian: DMatrix<f64>, f: &DVector<f64>) -> Option<DVector<f64>> {
    let svd = SVD::try_new(jacobian, true, true, f64::EPSILON, MAX_SVD_ITERATIONS)?;
    let largest = svd.singular_values.max();
    svd.solve(f, RANK_TOLERANCE * largest).ok()
}
