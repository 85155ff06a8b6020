//! Small models written by hand against the `Model` trait, with known solutions or
//! known behaviour, for the integrator and manoeuvre tests.

use vehicle::nalgebra::{Matrix2, SMatrix, SVector, Vector1, Vector2};
use vehicle::Model;

/// The output sparsities and Jacobians of a model without outputs.
macro_rules! without_outputs {
    ($nx:literal, $nu:literal) => {
        const OUTPUT_JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[];
        const OUTPUT_JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[];

        fn output_jacobian_x(
            &self,
            _t: f64,
            _x: &SVector<f64, $nx>,
            _u: &SVector<f64, $nu>,
        ) -> SMatrix<f64, 0, $nx> {
            SMatrix::zeros()
        }

        fn output_jacobian_u(
            &self,
            _t: f64,
            _x: &SVector<f64, $nx>,
            _u: &SVector<f64, $nu>,
        ) -> SMatrix<f64, 0, $nu> {
            SMatrix::zeros()
        }
    };
}

/// `q̈ = −ω² q`; from `(1, 0)` the solution is `(cos ωt, −ω sin ωt)`.
///
/// `jacobian_offset` is added to the exact Jacobian, to test that the Rosenbrock–W
/// method keeps its order with a wrong one.
pub struct HarmonicOscillator {
    pub omega: f64,
    pub jacobian_offset: Matrix2<f64>,
}

impl HarmonicOscillator {
    pub fn new(omega: f64) -> Self {
        Self {
            omega,
            jacobian_offset: Matrix2::zeros(),
        }
    }

    pub fn exact(&self, t: f64) -> Vector2<f64> {
        Vector2::new((self.omega * t).cos(), -self.omega * (self.omega * t).sin())
    }
}

impl Model<2, 0, 0> for HarmonicOscillator {
    type Params = Self;
    const NAME: &'static str = "HarmonicOscillator";
    const STATE_NAMES: [&'static str; 2] = ["q", "v"];
    const STATE_UNITS: [&'static str; 2] = ["m", "m/s"];
    const INPUT_NAMES: [&'static str; 0] = [];
    const INPUT_UNITS: [&'static str; 0] = [];
    const OUTPUT_NAMES: [&'static str; 0] = [];
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[(0, 1), (1, 0)];
    const JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[];

    fn params(&self) -> &Self {
        self
    }

    fn rhs(&self, _t: f64, x: &Vector2<f64>, _u: &SVector<f64, 0>) -> Vector2<f64> {
        Vector2::new(x[1], -self.omega * self.omega * x[0])
    }

    fn jacobian_x(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> Matrix2<f64> {
        Matrix2::new(0.0, 1.0, -self.omega * self.omega, 0.0) + self.jacobian_offset
    }

    fn jacobian_u(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> SMatrix<f64, 2, 0> {
        SMatrix::zeros()
    }

    fn outputs(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> SVector<f64, 0> {
        SVector::zeros()
    }

    without_outputs!(2, 0);
}

/// `ẋ = A x` with eigenvalues `−1` (mode `[1, 1]`) and `−10⁴` (mode `[1, −1]`).
pub struct StiffLinear;

impl StiffLinear {
    pub const FAST_EIGENVALUE: f64 = -1e4;

    fn matrix() -> Matrix2<f64> {
        let (slow, fast) = (-1.0, Self::FAST_EIGENVALUE);
        let (sum, difference) = (0.5 * (slow + fast), 0.5 * (slow - fast));
        Matrix2::new(sum, difference, difference, sum)
    }

    pub fn exact(t: f64, x0: &Vector2<f64>) -> Vector2<f64> {
        let slow = 0.5 * (x0[0] + x0[1]) * (-t).exp();
        let fast = 0.5 * (x0[0] - x0[1]) * (Self::FAST_EIGENVALUE * t).exp();
        Vector2::new(slow + fast, slow - fast)
    }
}

impl Model<2, 0, 0> for StiffLinear {
    type Params = Self;
    const NAME: &'static str = "StiffLinear";
    const STATE_NAMES: [&'static str; 2] = ["x1", "x2"];
    const STATE_UNITS: [&'static str; 2] = ["1", "1"];
    const INPUT_NAMES: [&'static str; 0] = [];
    const INPUT_UNITS: [&'static str; 0] = [];
    const OUTPUT_NAMES: [&'static str; 0] = [];
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[(0, 0), (0, 1), (1, 0), (1, 1)];
    const JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[];

    fn params(&self) -> &Self {
        self
    }

    fn rhs(&self, _t: f64, x: &Vector2<f64>, _u: &SVector<f64, 0>) -> Vector2<f64> {
        Self::matrix() * x
    }

    fn jacobian_x(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> Matrix2<f64> {
        Self::matrix()
    }

    fn jacobian_u(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> SMatrix<f64, 2, 0> {
        SMatrix::zeros()
    }

    fn outputs(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> SVector<f64, 0> {
        SVector::zeros()
    }

    without_outputs!(2, 0);
}

/// Van der Pol: `ẍ − μ(1 − x²)ẋ + x = 0`.
pub struct VanDerPol {
    pub mu: f64,
}

impl Model<2, 0, 0> for VanDerPol {
    type Params = Self;
    const NAME: &'static str = "VanDerPol";
    const STATE_NAMES: [&'static str; 2] = ["x", "v"];
    const STATE_UNITS: [&'static str; 2] = ["1", "1/s"];
    const INPUT_NAMES: [&'static str; 0] = [];
    const INPUT_UNITS: [&'static str; 0] = [];
    const OUTPUT_NAMES: [&'static str; 0] = [];
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[(0, 1), (1, 0), (1, 1)];
    const JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[];

    fn params(&self) -> &Self {
        self
    }

    fn rhs(&self, _t: f64, x: &Vector2<f64>, _u: &SVector<f64, 0>) -> Vector2<f64> {
        Vector2::new(x[1], self.mu * (1.0 - x[0] * x[0]) * x[1] - x[0])
    }

    fn jacobian_x(&self, _t: f64, x: &Vector2<f64>, _u: &SVector<f64, 0>) -> Matrix2<f64> {
        Matrix2::new(
            0.0,
            1.0,
            -2.0 * self.mu * x[0] * x[1] - 1.0,
            self.mu * (1.0 - x[0] * x[0]),
        )
    }

    fn jacobian_u(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> SMatrix<f64, 2, 0> {
        SMatrix::zeros()
    }

    fn outputs(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> SVector<f64, 0> {
        SVector::zeros()
    }

    without_outputs!(2, 0);
}

/// `ṡ = −1`, `ẏ = √s`: the model leaves its domain (`√` of a negative number is NaN)
/// when `s` crosses zero.
pub struct DomainExit;

impl Model<2, 0, 0> for DomainExit {
    type Params = Self;
    const NAME: &'static str = "DomainExit";
    const STATE_NAMES: [&'static str; 2] = ["s", "y"];
    const STATE_UNITS: [&'static str; 2] = ["1", "1"];
    const INPUT_NAMES: [&'static str; 0] = [];
    const INPUT_UNITS: [&'static str; 0] = [];
    const OUTPUT_NAMES: [&'static str; 0] = [];
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[(1, 0)];
    const JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[];

    fn params(&self) -> &Self {
        self
    }

    fn rhs(&self, _t: f64, x: &Vector2<f64>, _u: &SVector<f64, 0>) -> Vector2<f64> {
        Vector2::new(-1.0, x[0].sqrt())
    }

    fn jacobian_x(&self, _t: f64, x: &Vector2<f64>, _u: &SVector<f64, 0>) -> Matrix2<f64> {
        Matrix2::new(0.0, 0.0, 0.5 / x[0].sqrt(), 0.0)
    }

    fn jacobian_u(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> SMatrix<f64, 2, 0> {
        SMatrix::zeros()
    }

    fn outputs(&self, _t: f64, _x: &Vector2<f64>, _u: &SVector<f64, 0>) -> SVector<f64, 0> {
        SVector::zeros()
    }

    without_outputs!(2, 0);
}

/// `ẋ = u`: with `u = cos t` from 0 the solution is `sin t`.
pub struct Integrator1;

impl Model<1, 1, 0> for Integrator1 {
    type Params = Self;
    const NAME: &'static str = "Integrator1";
    const STATE_NAMES: [&'static str; 1] = ["x"];
    const STATE_UNITS: [&'static str; 1] = ["1"];
    const INPUT_NAMES: [&'static str; 1] = ["u"];
    const INPUT_UNITS: [&'static str; 1] = ["1/s"];
    const OUTPUT_NAMES: [&'static str; 0] = [];
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[];
    const JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[(0, 0)];

    fn params(&self) -> &Self {
        self
    }

    fn rhs(&self, _t: f64, _x: &Vector1<f64>, u: &Vector1<f64>) -> Vector1<f64> {
        *u
    }

    fn jacobian_x(&self, _t: f64, _x: &Vector1<f64>, _u: &Vector1<f64>) -> SMatrix<f64, 1, 1> {
        SMatrix::zeros()
    }

    fn jacobian_u(&self, _t: f64, _x: &Vector1<f64>, _u: &Vector1<f64>) -> SMatrix<f64, 1, 1> {
        SMatrix::identity()
    }

    fn outputs(&self, _t: f64, _x: &Vector1<f64>, _u: &Vector1<f64>) -> SVector<f64, 0> {
        SVector::zeros()
    }

    without_outputs!(1, 1);
}

/// Lateral position and speed under a lateral acceleration proportional to the
/// handwheel angle: `ẏ = v`, `v̇ = gain · δ_sw`.
pub struct LateralPointMass {
    /// Lateral acceleration per handwheel degree, m/s² per degree.
    pub gain: f64,
}

impl Model<2, 1, 0> for LateralPointMass {
    type Params = Self;
    const NAME: &'static str = "LateralPointMass";
    const STATE_NAMES: [&'static str; 2] = ["y", "vy"];
    const STATE_UNITS: [&'static str; 2] = ["m", "m/s"];
    const INPUT_NAMES: [&'static str; 1] = ["handwheel"];
    const INPUT_UNITS: [&'static str; 1] = ["deg"];
    const OUTPUT_NAMES: [&'static str; 0] = [];
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[(0, 1)];
    const JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[(1, 0)];

    fn params(&self) -> &Self {
        self
    }

    fn rhs(&self, _t: f64, x: &Vector2<f64>, u: &Vector1<f64>) -> Vector2<f64> {
        Vector2::new(x[1], self.gain * u[0])
    }

    fn jacobian_x(&self, _t: f64, _x: &Vector2<f64>, _u: &Vector1<f64>) -> Matrix2<f64> {
        Matrix2::new(0.0, 1.0, 0.0, 0.0)
    }

    fn jacobian_u(&self, _t: f64, _x: &Vector2<f64>, _u: &Vector1<f64>) -> SMatrix<f64, 2, 1> {
        SMatrix::<f64, 2, 1>::new(0.0, self.gain)
    }

    fn outputs(&self, _t: f64, _x: &Vector2<f64>, _u: &Vector1<f64>) -> SVector<f64, 0> {
        SVector::zeros()
    }

    without_outputs!(2, 1);
}

/// A vehicle's longitudinal speed as a first-order plant driven by four wheel torques:
/// `m v̇ = ΣTᵢ / r − c v`.
pub struct LongitudinalPlant {
    pub mass_kg: f64,
    pub wheel_radius_m: f64,
    pub drag_n_per_mps: f64,
}

impl LongitudinalPlant {
    /// The total wheel torque that holds `speed_mps` against the drag.
    pub fn holding_torque_nm(&self, speed_mps: f64) -> f64 {
        self.drag_n_per_mps * speed_mps * self.wheel_radius_m
    }
}

impl Model<1, 4, 0> for LongitudinalPlant {
    type Params = Self;
    const NAME: &'static str = "LongitudinalPlant";
    const STATE_NAMES: [&'static str; 1] = ["vx"];
    const STATE_UNITS: [&'static str; 1] = ["m/s"];
    const INPUT_NAMES: [&'static str; 4] = ["t_fl", "t_fr", "t_rl", "t_rr"];
    const INPUT_UNITS: [&'static str; 4] = ["N*m", "N*m", "N*m", "N*m"];
    const OUTPUT_NAMES: [&'static str; 0] = [];
    const JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[(0, 0)];
    const JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[(0, 0), (0, 1), (0, 2), (0, 3)];

    fn params(&self) -> &Self {
        self
    }

    fn rhs(&self, _t: f64, x: &Vector1<f64>, u: &SVector<f64, 4>) -> Vector1<f64> {
        Vector1::new((u.sum() / self.wheel_radius_m - self.drag_n_per_mps * x[0]) / self.mass_kg)
    }

    fn jacobian_x(&self, _t: f64, _x: &Vector1<f64>, _u: &SVector<f64, 4>) -> SMatrix<f64, 1, 1> {
        SMatrix::<f64, 1, 1>::new(-self.drag_n_per_mps / self.mass_kg)
    }

    fn jacobian_u(&self, _t: f64, _x: &Vector1<f64>, _u: &SVector<f64, 4>) -> SMatrix<f64, 1, 4> {
        SMatrix::repeat(1.0 / (self.wheel_radius_m * self.mass_kg))
    }

    fn outputs(&self, _t: f64, _x: &Vector1<f64>, _u: &SVector<f64, 4>) -> SVector<f64, 0> {
        SVector::zeros()
    }

    without_outputs!(1, 4);
}
