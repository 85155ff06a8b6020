//! The number type the hand-written references are generic over: `f64` for values and
//! [`Dual`] for derivatives by forward-mode automatic differentiation, so the same
//! source gives both the reference right-hand side and its exact Jacobian columns.

use std::ops::{Add, Div, Mul, Neg, Sub};

use crate::dual::Dual;

/// A real number with the operations the reference equations use.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A constant (zero derivative).
    fn constant(value: f64) -> Self;
    /// The value (the real part of a dual number).
    fn value(self) -> f64;
    fn sqrt(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn tanh(self) -> Self;
    /// `self` where it is above `bound`, `bound` otherwise (derivative zero there).
    fn max_const(self, bound: f64) -> Self {
        if self.value() >= bound {
            self
        } else {
            Self::constant(bound)
        }
    }
    /// `self` where it is below `bound`, `bound` otherwise (derivative zero there).
    fn min_const(self, bound: f64) -> Self {
        if self.value() <= bound {
            self
        } else {
            Self::constant(bound)
        }
    }
}

impl Scalar for f64 {
    fn constant(value: f64) -> f64 {
        value
    }
    fn value(self) -> f64 {
        self
    }
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    fn sin(self) -> f64 {
        f64::sin(self)
    }
    fn cos(self) -> f64 {
        f64::cos(self)
    }
    fn tanh(self) -> f64 {
        f64::tanh(self)
    }
}

impl Scalar for Dual {
    fn constant(value: f64) -> Dual {
        Dual::constant(value)
    }
    fn value(self) -> f64 {
        self.re
    }
    fn sqrt(self) -> Dual {
        Dual::sqrt(self)
    }
    fn sin(self) -> Dual {
        Dual::sin(self)
    }
    fn cos(self) -> Dual {
        Dual::cos(self)
    }
    fn tanh(self) -> Dual {
        Dual::tanh(self)
    }
}
