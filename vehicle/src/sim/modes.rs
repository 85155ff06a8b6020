//! The modes of a linearised model: every eigenvalue of `A = ∂f/∂x` once, classified
//! as zero (a pure integrator such as a position or a wheel angle), real (a first-order
//! mode, with its time constant) or a complex-conjugate pair (an oscillation, with its
//! natural frequency, damped frequency and damping ratio). Each mode is labelled by the
//! state that dominates its eigenvector (two steps of inverse iteration).
//!
//! The eigenvalues come from the real Schur form with a bounded number of QR
//! iterations, so a matrix the iteration cannot reduce (extreme parameter values) gives
//! an error instead of a hang.

use core::fmt;

use nalgebra::linalg::Schur;
use nalgebra::{Complex, DMatrix, DVector, SMatrix};

use crate::Model;

/// QR iterations of the Schur decomposition at most.
pub const MAX_SCHUR_ITERATIONS: usize = 10_000;
/// Eigenvalues below this magnitude relative to the largest entry of `A` (and absolutely
/// below 1e-9 1/s for a zero `A`) count as zero. About √ε: the positions and heading of
/// a moving vehicle form defective zero eigenvalues (heading feeds the positions), which
/// a backward-stable decomposition returns only to `√ε · ‖A‖`.
const ZERO_RELATIVE: f64 = 1e-8;
/// An eigenvalue whose imaginary part is below this fraction of its magnitude is real
/// (a defective real pair splits by about √ε as well).
const REAL_RELATIVE: f64 = 1e-8;

/// What kind of mode an eigenvalue is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ModeKind {
    /// `λ = 0` (to rounding): a pure integrator.
    Zero,
    /// A real eigenvalue.
    Real,
    /// A complex-conjugate pair `σ ± jω_d` (listed once, `ω_d > 0`).
    Pair,
}

/// One mode: an eigenvalue, or a complex-conjugate pair counted as two.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    /// The kind.
    pub kind: ModeKind,
    /// The eigenvalue, 1/s (for a pair, the one with positive imaginary part).
    pub eigenvalue: Complex<f64>,
    /// Name of the state with the largest eigenvector component (`None` for a zero
    /// eigenvalue, whose eigenvectors are not unique).
    pub dominant_state: Option<&'static str>,
}

impl Mode {
    /// Undamped natural frequency `|λ|/2π` of an oscillatory mode, Hz.
    pub fn natural_frequency_hz(&self) -> Option<f64> {
        (self.kind == ModeKind::Pair).then(|| self.eigenvalue.norm() / core::f64::consts::TAU)
    }

    /// Damped frequency `Im λ/2π` of an oscillatory mode, Hz.
    pub fn damped_frequency_hz(&self) -> Option<f64> {
        (self.kind == ModeKind::Pair).then(|| self.eigenvalue.im / core::f64::consts::TAU)
    }

    /// Damping ratio `−Re λ/|λ|` of an oscillatory mode.
    pub fn damping_ratio(&self) -> Option<f64> {
        (self.kind == ModeKind::Pair).then(|| -self.eigenvalue.re / self.eigenvalue.norm())
    }

    /// Time constant `−1/λ` of a real mode, s (negative for an unstable one).
    pub fn time_constant_s(&self) -> Option<f64> {
        (self.kind == ModeKind::Real).then(|| -1.0 / self.eigenvalue.re)
    }

    /// How many eigenvalues the mode stands for (2 for a pair).
    pub fn multiplicity(&self) -> usize {
        if self.kind == ModeKind::Pair {
            2
        } else {
            1
        }
    }
}

/// Why the modes could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ModesError {
    /// `A` has a NaN or infinite entry in the row of this state's derivative.
    NotFinite { derivative_of: &'static str },
    /// The Schur decomposition did not converge.
    NoConvergence { iterations: usize },
}

impl fmt::Display for ModesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite { derivative_of } => write!(
                f,
                "the Jacobian is not finite in the row of `{derivative_of}`: the linearisation point is outside the model's domain"
            ),
            Self::NoConvergence { iterations } => write!(
                f,
                "the eigenvalue computation did not converge in {iterations} QR iterations \
                 (the Jacobian's entries span too many orders of magnitude?)"
            ),
        }
    }
}

impl std::error::Error for ModesError {}

/// The modes of `a`, the `∂f/∂x` of model `M`: every eigenvalue once (a pair as one
/// mode), sorted zero first, then real modes by |λ|, then pairs by natural frequency.
pub fn modes<M, const NX: usize, const NU: usize, const NY: usize>(
    a: &SMatrix<f64, NX, NX>,
) -> Result<Vec<Mode>, ModesError>
where
    M: Model<NX, NU, NY>,
{
    if let Some(entry) = a.iter().position(|value| !value.is_finite()) {
        // column-major storage: entry % NX is the row
        return Err(ModesError::NotFinite {
            derivative_of: M::STATE_NAMES[entry % NX],
        });
    }
    // Dynamic sizes: the decompositions need no dimension bounds on the caller.
    let a = DMatrix::from_column_slice(NX, NX, a.as_slice());
    let schur = Schur::try_new(a.clone(), f64::EPSILON, MAX_SCHUR_ITERATIONS).ok_or(
        ModesError::NoConvergence {
            iterations: MAX_SCHUR_ITERATIONS,
        },
    )?;
    let eigenvalues = schur.complex_eigenvalues();
    let zero = (ZERO_RELATIVE * a.amax()).max(1e-9);
    let mut result: Vec<Mode> = Vec::with_capacity(NX);
    for &lambda in eigenvalues.iter() {
        let magnitude = lambda.norm();
        let kind = if magnitude <= zero {
            ModeKind::Zero
        } else if lambda.im.abs() <= REAL_RELATIVE * magnitude {
            ModeKind::Real
        } else if lambda.im > 0.0 {
            ModeKind::Pair
        } else {
            // the conjugate of a pair, listed with its partner
            continue;
        };
        let eigenvalue = match kind {
            ModeKind::Zero => Complex::new(0.0, 0.0),
            ModeKind::Real => Complex::new(lambda.re, 0.0),
            ModeKind::Pair => lambda,
        };
        result.push(Mode {
            kind,
            eigenvalue,
            dominant_state: (kind != ModeKind::Zero)
                .then(|| M::STATE_NAMES[dominant_component(&a, lambda)]),
        });
    }
    let rank = |mode: &Mode| match mode.kind {
        ModeKind::Zero => 0,
        ModeKind::Real => 1,
        ModeKind::Pair => 2,
    };
    result.sort_by(|x, y| {
        rank(x)
            .cmp(&rank(y))
            .then(x.eigenvalue.norm().total_cmp(&y.eigenvalue.norm()))
            .then(x.eigenvalue.re.total_cmp(&y.eigenvalue.re))
    });
    Ok(result)
}

/// The index of the largest component of the eigenvector of `λ`, by two steps of
/// inverse iteration with a slightly shifted `λ`.
fn dominant_component(a: &DMatrix<f64>, lambda: Complex<f64>) -> usize {
    let n = a.nrows();
    let shift = lambda + Complex::new(1e-7 * (1.0 + lambda.norm()), 1e-9);
    let shifted = a.map(|value| Complex::new(value, 0.0)) - DMatrix::identity(n, n) * shift;
    let lu = shifted.lu();
    let mut vector = DVector::from_element(n, Complex::new(1.0, 0.0));
    for _ in 0..2 {
        if let Some(next) = lu.solve(&vector) {
            let norm = next.norm();
            if norm.is_finite() && norm > 0.0 {
                vector = next / Complex::new(norm, 0.0);
            }
        }
    }
    vector.icamax()
}

/// The modal table as text: a header counting the eigenvalues by kind (they add up
/// to the number of states), then one row per mode; frequencies and damping only for
/// oscillatory modes, time constants only for real ones.
pub fn modal_table(modes: &[Mode], label: impl Fn(&Mode) -> &'static str) -> String {
    use fmt::Write as _;
    let count = |kind| modes.iter().filter(|mode| mode.kind == kind).count();
    let total: usize = modes.iter().map(Mode::multiplicity).sum();
    let mut text = format!(
        "{total} eigenvalues: {} zero, {} real, {} complex pairs ({} eigenvalues)\n",
        count(ModeKind::Zero),
        count(ModeKind::Real),
        count(ModeKind::Pair),
        2 * count(ModeKind::Pair),
    );
    let _ = writeln!(
        text,
        "{:<5} {:>12} {:>12} {:>10} {:>10} {:>8} {:>10}  {:<14} dominant state",
        "kind", "Re [1/s]", "Im [1/s]", "f_n [Hz]", "f_d [Hz]", "zeta", "tau [s]", "mode"
    );
    let optional = |value: Option<f64>, width: usize, decimals: usize| match value {
        Some(value) => format!("{value:>width$.decimals$}"),
        None => format!("{:>width$}", "-"),
    };
    for mode in modes {
        let (kind, im) = match mode.kind {
            ModeKind::Zero => ("zero", "0".to_owned()),
            ModeKind::Real => ("real", "0".to_owned()),
            ModeKind::Pair => ("pair", format!("±{:.4}", mode.eigenvalue.im)),
        };
        let _ = writeln!(
            text,
            "{kind:<5} {:>12.4} {im:>12} {} {} {} {}  {:<14} {}",
            mode.eigenvalue.re,
            optional(mode.natural_frequency_hz(), 10, 4),
            optional(mode.damped_frequency_hz(), 10, 4),
            optional(mode.damping_ratio(), 8, 4),
            optional(mode.time_constant_s(), 10, 4),
            label(mode),
            mode.dominant_state.unwrap_or("-"),
        );
    }
    text
}
