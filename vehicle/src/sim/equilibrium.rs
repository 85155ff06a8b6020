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

use crate::{DynModel, Model, SizeError};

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
    let x = newton(
        |x| {
            DVector::from_column_slice(
                model
                    .rhs(0.0, &SVector::from_column_slice(x.as_slice()), u)
                    .as_slice(),
            )
        },
        |x| {
            let jacobian: SMatrix<f64, NX, NX> =
                model.jacobian_x(0.0, &SVector::from_column_slice(x.as_slice()), u);
            DMatrix::from_column_slice(NX, NX, jacobian.as_slice())
        },
        DVector::from_column_slice(guess.as_slice()),
        &M::STATE_NAMES,
        tolerance,
    )?;
    Ok(SVector::from_column_slice(x.as_slice()))
}

/// [`equilibrium`] of a [`DynModel`] on slices: `u` has `nu` values, `guess` `nx`.
pub fn equilibrium_dyn(
    model: &dyn DynModel,
    u: &[f64],
    guess: &[f64],
    tolerance: EquilibriumTolerance,
) -> Result<Vec<f64>, DynEquilibriumError> {
    let nx = model.nx();
    crate::dyn_model::check_len("u", u, model.nu())?;
    crate::dyn_model::check_len("x", guess, nx)?;
    let x = newton(
        |x| {
            let mut f = DVector::zeros(nx);
            // the lengths were checked above
            let _ = model.rhs_into(0.0, x.as_slice(), u, f.as_mut_slice());
            f
        },
        |x| {
            let mut rows = vec![0.0; nx * nx];
            let _ = model.jacobian_x_into(0.0, x.as_slice(), u, &mut rows);
            DMatrix::from_row_slice(nx, nx, &rows)
        },
        DVector::from_column_slice(guess),
        model.state_names(),
        tolerance,
    )?;
    Ok(x.as_slice().to_vec())
}

/// Why [`equilibrium_dyn`] found no equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub enum DynEquilibriumError {
    /// `u` or the guess has the wrong length.
    Size(SizeError),
    /// As for [`equilibrium`].
    Equilibrium(EquilibriumError),
}

impl From<SizeError> for DynEquilibriumError {
    fn from(error: SizeError) -> Self {
        Self::Size(error)
    }
}

impl From<EquilibriumError> for DynEquilibriumError {
    fn from(error: EquilibriumError) -> Self {
        Self::Equilibrium(error)
    }
}

impl fmt::Display for DynEquilibriumError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Size(error) => error.fmt(f),
            Self::Equilibrium(error) => error.fmt(f),
        }
    }
}

impl std::error::Error for DynEquilibriumError {}

/// Newton's method with least-norm steps and step halving on `residual` with its
/// `jacobian` from `guess`, the states named by `names`: the one loop of
/// [`equilibrium`] and [`equilibrium_dyn`].
fn newton(
    residual: impl Fn(&DVector<f64>) -> DVector<f64>,
    jacobian: impl Fn(&DVector<f64>) -> DMatrix<f64>,
    guess: DVector<f64>,
    names: &[&'static str],
    tolerance: EquilibriumTolerance,
) -> Result<DVector<f64>, EquilibriumError> {
    let nx = guess.len();
    let mut x = guess;
    let mut f = residual(&x);
    if let Some(row) = f.iter().position(|value| !value.is_finite()) {
        return Err(EquilibriumError::NotFinite {
            derivative_of: names[row],
        });
    }
    let mut iterations = 0;
    for iteration in 0..MAX_NEWTON_ITERATIONS {
        iterations = iteration;
        if converged(&f, tolerance) {
            return Ok(x);
        }
        let jacobian = jacobian(&x);
        if let Some(entry) = jacobian.iter().position(|value| !value.is_finite()) {
            // column-major: the entry's row
            return Err(EquilibriumError::NotFinite {
                derivative_of: names[entry % nx],
            });
        }
        let step =
            least_norm_solve(jacobian, &f).ok_or(EquilibriumError::Decomposition { iteration })?;
        let norm = f.amax();
        let mut scale = 1.0;
        let mut accepted = false;
        for _ in 0..MAX_HALVINGS {
            let trial = &x - &step * scale;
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
        derivative_of: names[worst],
        residual: f[worst],
    })
}

fn converged(f: &DVector<f64>, tolerance: EquilibriumTolerance) -> bool {
    f.amax() <= tolerance.abs
}

/// The least-norm least-squares solution `s` of `J s = f` for any shape of `J`,
/// singular values below [`RANK_TOLERANCE`] of the largest dropped; `None` if the SVD
/// does not converge. Shared with trim (`crate::handling`).
pub(crate) fn least_norm_solve(jacobian: DMatrix<f64>, f: &DVector<f64>) -> Option<DVector<f64>> {
    let svd = SVD::try_new(jacobian, true, true, f64::EPSILON, MAX_SVD_ITERATIONS)?;
    let largest = svd.singular_values.max();
    svd.solve(f, RANK_TOLERANCE * largest).ok()
}
