//! The integration methods a run can use, with their settings.

use core::fmt;

/// An integration method with its settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Fixed-step RK4 (the study's setting: 1 ms).
    Rk4 { dt: f64 },
    /// Adaptive Dormand–Prince 5(4).
    DormandPrince54 { rtol: f64, atol: f64 },
    /// Adaptive, linearly implicit ROS34PW2.
    Ros34pw2 { rtol: f64, atol: f64 },
}

impl Method {
    /// RK4 at 1 ms, the study's step (`hmmwv validate`); `hmmwv run` takes
    /// `default_rk4_step` unless given `--dt`.
    pub const RK4_STUDY: Self = Self::Rk4 { dt: 1e-3 };
    /// Dormand–Prince with rtol 1e-6, atol 1e-8.
    pub const DP54_DEFAULT: Self = Self::DormandPrince54 {
        rtol: 1e-6,
        atol: 1e-8,
    };
    /// ROS34PW2 with rtol 1e-5, atol 1e-7 (order 3: tighter costs many steps).
    pub const IMPLICIT_DEFAULT: Self = Self::Ros34pw2 {
        rtol: 1e-5,
        atol: 1e-7,
    };
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Rk4 { dt } => write!(f, "RK4, step {} ms", dt * 1e3),
            Self::DormandPrince54 { rtol, atol } => {
                write!(f, "Dormand-Prince 5(4), rtol {rtol:e}, atol {atol:e}")
            }
            Self::Ros34pw2 { rtol, atol } => write!(f, "ROS34PW2, rtol {rtol:e}, atol {atol:e}"),
        }
    }
}
