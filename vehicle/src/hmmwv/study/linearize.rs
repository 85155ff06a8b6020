//! Linearisation at straight running: the eigenvalues of `∂f/∂x` with their natural
//! frequency and damping ratio, each labelled by the state that dominates its
//! eigenvector (found by inverse iteration).

use nalgebra::{Complex, SMatrix, SVector};

use super::{straight_running_state, VehicleModel, NU, NX};

/// One eigenvalue of the linearised model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    /// The eigenvalue, 1/s.
    pub eigenvalue: Complex<f64>,
    /// Undamped natural frequency `|λ|/2π`, Hz.
    pub frequency_hz: f64,
    /// Damping ratio `−Re λ/|λ|` (1 for a real negative eigenvalue; NaN at zero).
    pub damping_ratio: f64,
    /// Name of the state with the largest eigenvector component; `None` for a zero
    /// eigenvalue (a pure integrator such as a position or wheel angle), whose
    /// eigenvectors are not unique.
    pub dominant_state: Option<&'static str>,
}

impl Mode {
    /// A readable name for the dominant state.
    pub fn label(&self) -> &'static str {
        let Some(state) = self.dominant_state else {
            return "integrator";
        };
        let state = state.trim_end_matches("_dot");
        match state {
            "zs" => "heave",
            "theta" => "pitch",
            "phi" => "roll",
            "vy" | "r" | "psi" | "yg" => "lateral/yaw",
            "vx" | "xg" => "longitudinal",
            _ if state.starts_with("zu") => "wheel hop",
            _ if state.starts_with("omega") || state.starts_with("spin") => "wheel spin",
            _ => "other",
        }
    }
}

/// Eigenvalues below this magnitude count as zero (pure integrators), 1/s.
const ZERO_EIGENVALUE: f64 = 1e-6;

/// The modes of `model` at straight running at `speed_mps`, sorted by frequency, one
/// per complex-conjugate pair (the one with positive imaginary part).
pub fn linearize<M: VehicleModel>(model: &M, speed_mps: f64) -> Vec<Mode> {
    let x = straight_running_state(model, speed_mps);
    let jacobian = model.jacobian_x(0.0, &x, &SVector::<f64, NU>::zeros());
    let mut modes: Vec<Mode> = jacobian
        .complex_eigenvalues()
        .iter()
        .filter(|lambda| lambda.im >= 0.0)
        .map(|&lambda| mode_of::<M>(&jacobian, lambda))
        .collect();
    modes.sort_by(|a, b| {
        a.frequency_hz
            .total_cmp(&b.frequency_hz)
            .then(a.eigenvalue.re.total_cmp(&b.eigenvalue.re))
    });
    modes
}

fn mode_of<M: VehicleModel>(jacobian: &SMatrix<f64, NX, NX>, lambda: Complex<f64>) -> Mode {
    let magnitude = libm::hypot(lambda.re, lambda.im);
    let damping_ratio = if magnitude < ZERO_EIGENVALUE {
        f64::NAN
    } else {
        -lambda.re / magnitude
    };
    Mode {
        eigenvalue: lambda,
        frequency_hz: magnitude / core::f64::consts::TAU,
        damping_ratio,
        dominant_state: (magnitude >= ZERO_EIGENVALUE)
            .then(|| M::STATE_NAMES[dominant_component(jacobian, lambda)]),
    }
}

/// The index of the largest component of the eigenvector of `λ`, by two steps of
/// inverse iteration with a slightly shifted `λ`.
fn dominant_component(jacobian: &SMatrix<f64, NX, NX>, lambda: Complex<f64>) -> usize {
    let shift = lambda + Complex::new(1e-7 * (1.0 + libm::hypot(lambda.re, lambda.im)), 1e-9);
    let shifted = jacobian.map(|value| Complex::new(value, 0.0))
        - SMatrix::<Complex<f64>, NX, NX>::identity() * shift;
    let lu = shifted.lu();
    let mut vector = SVector::<Complex<f64>, NX>::repeat(Complex::new(1.0, 0.0));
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
