//! Signal roles: which state, input or output of a model plays which part in the
//! handling procedures (steer, speed, lateral acceleration, yaw rate, roll, sideslip,
//! wheel loads, drive torques), declared once per model by implementing [`Handling`].

use nalgebra::{SMatrix, SVector};

use crate::Model;

/// Where a signal is read: a state or an output, by index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Signal {
    /// The state at this index.
    State(usize),
    /// The output at this index.
    Output(usize),
}

impl Signal {
    /// The signal's value at `(x, u)`.
    pub fn value<M, const NX: usize, const NU: usize, const NY: usize>(
        self,
        model: &M,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
    ) -> f64
    where
        M: Model<NX, NU, NY>,
    {
        match self {
            Self::State(i) => x[i],
            Self::Output(i) => model.outputs(0.0, x, u)[i],
        }
    }

    /// The signal's value in a recorded sample.
    pub fn sampled<const NX: usize, const NY: usize>(
        self,
        x: &SVector<f64, NX>,
        y: &SVector<f64, NY>,
    ) -> f64 {
        match self {
            Self::State(i) => x[i],
            Self::Output(i) => y[i],
        }
    }

    /// The signal's gradient with respect to the states and the inputs, exact.
    pub fn gradient<M, const NX: usize, const NU: usize, const NY: usize>(
        self,
        model: &M,
        x: &SVector<f64, NX>,
        u: &SVector<f64, NU>,
    ) -> (SMatrix<f64, 1, NX>, SMatrix<f64, 1, NU>)
    where
        M: Model<NX, NU, NY>,
    {
        match self {
            Self::State(i) => {
                let mut row = SMatrix::<f64, 1, NX>::zeros();
                row[i] = 1.0;
                (row, SMatrix::zeros())
            }
            Self::Output(i) => (
                model.output_jacobian_x(0.0, x, u).row(i).into_owned(),
                model.output_jacobian_u(0.0, x, u).row(i).into_owned(),
            ),
        }
    }

    /// The signal's name as the model declares it.
    pub fn name<const NX: usize, const NU: usize, const NY: usize, M: Model<NX, NU, NY>>(
        self,
    ) -> &'static str {
        match self {
            Self::State(i) => M::STATE_NAMES[i],
            Self::Output(i) => M::OUTPUT_NAMES[i],
        }
    }
}

/// The ratio between the steer input and the road-wheel angle (`δ = input / ratio`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SteerRatio {
    /// The input is the road-wheel angle (ratio 1) or a fixed multiple of it.
    Fixed(f64),
    /// The ratio is the named model parameter (e.g. a handwheel's steering ratio).
    Param(&'static str),
}

/// The steer input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Steer {
    /// Index of the steer input.
    pub input: usize,
    /// Input per road-wheel angle.
    pub ratio: SteerRatio,
}

/// The roles of a model's signals in the handling procedures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Roles {
    /// The steer input (handwheel or road wheel), rad.
    pub steer: Steer,
    /// The longitudinal speed state, m/s.
    pub speed: usize,
    /// The lateral acceleration at the CG, m/s².
    pub lateral_accel: Signal,
    /// The yaw rate, rad/s.
    pub yaw_rate: Signal,
    /// The sideslip angle at the CG, rad, if the model has one.
    pub sideslip: Option<Signal>,
    /// The body roll angle, rad, if the model has one.
    pub roll: Option<Signal>,
    /// The tire normal loads, N (empty if the model has none).
    pub wheel_loads: &'static [Signal],
    /// The axles as (left, right) indices into `wheel_loads` (for load transfer and
    /// wheel lift; empty if the model has no wheel loads).
    pub axles: &'static [(usize, usize)],
    /// The drive-torque inputs and the share of the total each one takes (the shares
    /// sum to 1); empty if the model has no drive, and then trim holds the speed
    /// without solving for the force that would.
    pub drive: &'static [(usize, f64)],
}

/// A model whose signals are mapped to [`Roles`], with its straight-running state.
pub trait Handling<const NX: usize, const NU: usize, const NY: usize>: Model<NX, NU, NY> {
    /// The roles of the model's signals.
    const ROLES: Roles;

    /// The state of straight running at `speed` m/s (the starting guess of trim):
    /// by default every state zero but the speed.
    fn straight_running(&self, speed: f64) -> SVector<f64, NX> {
        let mut x = SVector::zeros();
        x[Self::ROLES.speed] = speed;
        x
    }

    /// The wheelbase, m (the kinematic steer of a turn of radius `R` is `L/R`).
    fn wheelbase(&self) -> f64;

    /// The track and the whole vehicle's CG height above ground, m, for the static
    /// stability factor `t / (2 h)`; `None` for a model without them.
    fn track_and_cg_height(&self) -> Option<(f64, f64)> {
        None
    }

    /// Input per road-wheel angle (the steering ratio).
    fn steer_ratio(&self) -> f64 {
        match Self::ROLES.steer.ratio {
            SteerRatio::Fixed(ratio) => ratio,
            SteerRatio::Param(name) => self.param(name).unwrap_or(f64::NAN),
        }
    }
}
