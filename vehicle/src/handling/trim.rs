//! Steady cornering trim of any model with [`Roles`]: at a held speed and a target
//! lateral acceleration (or radius), the state and the steer (and the drive torque
//! that holds the speed) where every state that matters is at rest.
//!
//! The unknowns are the states that matter but the speed, the steer and, if the model
//! has a drive, the total drive torque (split by the roles' shares); the residuals are
//! the rates of the states that matter and the target. The states that matter are
//! found from the structure of `∂f/∂x`: those that lie on a feedback loop or feed
//! one. The others (positions, heading, wheel spin angles) grow at constant rates in a
//! steady turn and are left where the guess put them. A model without a drive input
//! has the speed held by assumption: its rate is not a residual and is reported.
//!
//! Newton's method on the exact Jacobians (`∂f/∂x`, `∂f/∂u`, the output Jacobians of
//! the target), the least-norm step, step halving, and a bounded number of iterations
//! with an error naming the residual that stays off zero.

use core::fmt;

use nalgebra::{DMatrix, DVector, SVector};

use super::report::Metric;
use super::roles::{Handling, Signal};
use crate::sim::least_norm_solve;

/// Newton iterations at most.
pub const MAX_TRIM_ITERATIONS: usize = 50;
/// Step halvings per iteration at most.
const MAX_HALVINGS: usize = 30;
/// Largest residual accepted, in each residual's unit.
pub const TRIM_TOLERANCE: f64 = 1e-9;

/// What the turn is held to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TrimTarget {
    /// Lateral acceleration at the CG, m/s² (left turn positive).
    LateralAccel(f64),
    /// Path radius `R = v_x / r`, m (left turn positive).
    Radius(f64),
}

/// A steady turn to find.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimSpec {
    /// The longitudinal speed, m/s.
    pub speed: f64,
    /// The lateral acceleration or radius.
    pub target: TrimTarget,
}

/// A steady turn found.
#[derive(Clone, Debug, PartialEq)]
pub struct Trim<const NX: usize, const NU: usize> {
    /// The state.
    pub state: SVector<f64, NX>,
    /// The inputs (the steer and drive torques solved, the others as given).
    pub input: SVector<f64, NU>,
    /// The steer input, in its unit.
    pub steer: f64,
    /// The road-wheel angle (steer input / ratio), rad.
    pub road_wheel_angle: f64,
    /// The total drive torque, N·m (0 for a model without a drive).
    pub drive_torque: f64,
    /// The speed's rate at the trim when the model has no drive to hold it, m/s².
    pub speed_rate: Option<f64>,
    /// Newton iterations taken.
    pub iterations: usize,
}

impl<const NX: usize, const NU: usize> Trim<NX, NU> {
    /// The value of `signal` at the trim.
    pub fn read<M: Handling<NX, NU, NY>, const NY: usize>(&self, model: &M, signal: Signal) -> f64 {
        signal.value(model, &self.state, &self.input)
    }
}

/// Why no trim was found.
#[derive(Clone, Debug, PartialEq)]
pub enum TrimError {
    /// A field of the spec is not finite or out of its range.
    BadSpec {
        field: &'static str,
        value: f64,
        allowed: &'static str,
    },
    /// A residual or a Jacobian entry is not finite.
    NotFinite { residual_of: String },
    /// The iterations ran out or no step reduced the residual.
    NoConvergence {
        iterations: usize,
        residual_of: String,
        residual: f64,
    },
    /// The SVD of the Jacobian did not converge.
    Decomposition { iteration: usize },
}

impl fmt::Display for TrimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::BadSpec {
                field,
                value,
                allowed,
            } => write!(f, "trim: {field} = {value} is not {allowed}"),
            Self::NotFinite { residual_of } => {
                write!(f, "no trim: {residual_of} is not finite")
            }
            Self::NoConvergence {
                iterations,
                residual_of,
                residual,
            } => write!(
                f,
                "no trim found in {iterations} Newton iterations: {residual_of} stays at {residual:e}"
            ),
            Self::Decomposition { iteration } => write!(
                f,
                "no trim: the SVD of the Jacobian did not converge in Newton iteration {iteration}"
            ),
        }
    }
}

impl std::error::Error for TrimError {}

/// The states that matter in a steady turn: those on a loop of the structure of
/// `∂f/∂x` (`true`), and those that feed such a state, directly or not.
pub fn states_that_matter<M, const NX: usize, const NU: usize, const NY: usize>() -> [bool; NX]
where
    M: Handling<NX, NU, NY>,
{
    // reach[j][i]: state j influences the rate of state i through some path.
    let mut reach = [[false; NX]; NX];
    for &(row, column) in M::JACOBIAN_X_SPARSITY {
        reach[column][row] = true;
    }
    for k in 0..NX {
        for j in 0..NX {
            if reach[j][k] {
                for i in 0..NX {
                    if reach[k][i] {
                        reach[j][i] = true;
                    }
                }
            }
        }
    }
    let on_loop: [bool; NX] = core::array::from_fn(|i| reach[i][i]);
    core::array::from_fn(|j| on_loop[j] || (0..NX).any(|c| on_loop[c] && reach[j][c]))
}

/// The steady turn of `model` at `spec`, from `guess` (a state; its free states stay)
/// and `inputs` (the inputs that are not solved for, e.g. road heights).
pub fn trim<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    spec: &TrimSpec,
    guess: SVector<f64, NX>,
    inputs: SVector<f64, NU>,
) -> Result<Trim<NX, NU>, TrimError>
where
    M: Handling<NX, NU, NY>,
{
    check_spec(spec)?;
    let problem = Problem::<M, NX, NU, NY>::new(model, spec, inputs);
    let mut x = guess;
    x[problem.roles_speed()] = spec.speed;
    let mut z = problem.unknowns_of(&x, &inputs);
    let mut f = problem.residual(&z, &x);
    if let Some(row) = f.iter().position(|v| !v.is_finite()) {
        return Err(TrimError::NotFinite {
            residual_of: problem.residual_name(row),
        });
    }
    let mut iterations = 0;
    while iterations < MAX_TRIM_ITERATIONS && f.amax() > TRIM_TOLERANCE {
        iterations += 1;
        let jacobian = problem.jacobian(&z, &x);
        if let Some(entry) = jacobian.iter().position(|v| !v.is_finite()) {
            return Err(TrimError::NotFinite {
                residual_of: format!(
                    "the Jacobian of {}",
                    problem.residual_name(entry % jacobian.nrows())
                ),
            });
        }
        let step = least_norm_solve(jacobian, &f).ok_or(TrimError::Decomposition {
            iteration: iterations,
        })?;
        let norm = f.amax();
        let mut scale = 1.0;
        let mut accepted = false;
        for _ in 0..MAX_HALVINGS {
            let trial = &z - &step * scale;
            let f_trial = problem.residual(&trial, &x);
            if f_trial.iter().all(|v| v.is_finite()) && f_trial.amax() < norm {
                (z, f) = (trial, f_trial);
                accepted = true;
                break;
            }
            scale *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    if f.amax() > TRIM_TOLERANCE {
        let worst = f.iamax();
        return Err(TrimError::NoConvergence {
            iterations,
            residual_of: problem.residual_name(worst),
            residual: f[worst],
        });
    }
    let (state, input) = problem.apply(&z, &x);
    let speed_rate = problem
        .drive_free()
        .then(|| model.rhs(0.0, &state, &input)[problem.roles_speed()]);
    let steer = input[M::ROLES.steer.input];
    Ok(Trim {
        state,
        input,
        steer,
        road_wheel_angle: steer / model.steer_ratio(),
        drive_torque: problem.drive_of(&z),
        speed_rate,
        iterations,
    })
}

fn check_spec(spec: &TrimSpec) -> Result<(), TrimError> {
    if !(spec.speed.is_finite() && spec.speed > 0.0) {
        return Err(TrimError::BadSpec {
            field: "speed",
            value: spec.speed,
            allowed: "finite and positive",
        });
    }
    match spec.target {
        TrimTarget::LateralAccel(a) if !a.is_finite() => Err(TrimError::BadSpec {
            field: "lateral acceleration",
            value: a,
            allowed: "finite",
        }),
        TrimTarget::Radius(r) if !(r.is_finite() && r != 0.0) => Err(TrimError::BadSpec {
            field: "radius",
            value: r,
            allowed: "finite and non-zero",
        }),
        _ => Ok(()),
    }
}

/// The unknowns and residuals of one trim.
struct Problem<'a, M, const NX: usize, const NU: usize, const NY: usize> {
    model: &'a M,
    target: TrimTarget,
    inputs: SVector<f64, NU>,
    /// The states solved for.
    unknown_states: Vec<usize>,
    /// The states whose rates are residuals.
    residual_states: Vec<usize>,
}

impl<'a, M, const NX: usize, const NU: usize, const NY: usize> Problem<'a, M, NX, NU, NY>
where
    M: Handling<NX, NU, NY>,
{
    fn new(model: &'a M, spec: &TrimSpec, inputs: SVector<f64, NU>) -> Self {
        let matter = states_that_matter::<M, NX, NU, NY>();
        let speed = M::ROLES.speed;
        let dynamic = (0..NX).filter(|&i| matter[i]);
        let unknown_states = dynamic.clone().filter(|&i| i != speed).collect();
        let residual_states = if M::ROLES.drive.is_empty() {
            dynamic.filter(|&i| i != speed).collect()
        } else {
            dynamic.collect()
        };
        Self {
            model,
            target: spec.target,
            inputs,
            unknown_states,
            residual_states,
        }
    }

    fn roles_speed(&self) -> usize {
        M::ROLES.speed
    }

    fn drive_free(&self) -> bool {
        M::ROLES.drive.is_empty()
    }

    fn unknown_count(&self) -> usize {
        self.unknown_states.len() + 1 + usize::from(!self.drive_free())
    }

    fn unknowns_of(&self, x: &SVector<f64, NX>, u: &SVector<f64, NU>) -> DVector<f64> {
        let mut z = DVector::zeros(self.unknown_count());
        for (k, &i) in self.unknown_states.iter().enumerate() {
            z[k] = x[i];
        }
        let n = self.unknown_states.len();
        z[n] = u[M::ROLES.steer.input];
        if !self.drive_free() {
            z[n + 1] = M::ROLES
                .drive
                .iter()
                .map(|&(input, _)| u[input])
                .sum::<f64>();
        }
        z
    }

    fn drive_of(&self, z: &DVector<f64>) -> f64 {
        if self.drive_free() {
            0.0
        } else {
            z[self.unknown_states.len() + 1]
        }
    }

    fn apply(
        &self,
        z: &DVector<f64>,
        x: &SVector<f64, NX>,
    ) -> (SVector<f64, NX>, SVector<f64, NU>) {
        let mut x = *x;
        for (k, &i) in self.unknown_states.iter().enumerate() {
            x[i] = z[k];
        }
        let mut u = self.inputs;
        u[M::ROLES.steer.input] = z[self.unknown_states.len()];
        let total = self.drive_of(z);
        for &(input, share) in M::ROLES.drive {
            u[input] = share * total;
        }
        (x, u)
    }

    fn residual(&self, z: &DVector<f64>, x: &SVector<f64, NX>) -> DVector<f64> {
        let (x, u) = self.apply(z, x);
        let rates = self.model.rhs(0.0, &x, &u);
        let n = self.residual_states.len();
        let mut f = DVector::zeros(n + 1);
        for (k, &i) in self.residual_states.iter().enumerate() {
            f[k] = rates[i];
        }
        f[n] = match self.target {
            TrimTarget::LateralAccel(a) => M::ROLES.lateral_accel.value(self.model, &x, &u) - a,
            TrimTarget::Radius(r) => {
                M::ROLES.yaw_rate.value(self.model, &x, &u) * r - x[M::ROLES.speed]
            }
        };
        f
    }

    fn jacobian(&self, z: &DVector<f64>, x: &SVector<f64, NX>) -> DMatrix<f64> {
        let (x, u) = self.apply(z, x);
        let jx = self.model.jacobian_x(0.0, &x, &u);
        let ju = self.model.jacobian_u(0.0, &x, &u);
        let (gx, gu) = match self.target {
            TrimTarget::LateralAccel(_) => M::ROLES.lateral_accel.gradient(self.model, &x, &u),
            TrimTarget::Radius(r) => {
                let (gx, gu) = M::ROLES.yaw_rate.gradient(self.model, &x, &u);
                (gx * r, gu * r)
            }
        };
        let n = self.residual_states.len();
        let columns = self.unknown_count();
        let steer = M::ROLES.steer.input;
        let drive_column = |row: &dyn Fn(usize) -> f64| {
            M::ROLES
                .drive
                .iter()
                .map(|&(input, share)| share * row(input))
                .sum::<f64>()
        };
        let mut jacobian = DMatrix::zeros(n + 1, columns);
        for r in 0..=n {
            let dx = |j: usize| {
                if r < n {
                    jx[(self.residual_states[r], j)]
                } else {
                    gx[j]
                }
            };
            let du = |j: usize| {
                if r < n {
                    ju[(self.residual_states[r], j)]
                } else {
                    gu[j]
                }
            };
            for (k, &j) in self.unknown_states.iter().enumerate() {
                jacobian[(r, k)] = dx(j);
            }
            let m = self.unknown_states.len();
            jacobian[(r, m)] = du(steer);
            if !self.drive_free() {
                jacobian[(r, m + 1)] = drive_column(&du);
            }
        }
        jacobian
    }

    fn residual_name(&self, row: usize) -> String {
        match self.residual_states.get(row) {
            Some(&i) => format!("the derivative of `{}`", M::STATE_NAMES[i]),
            None => match self.target {
                TrimTarget::LateralAccel(_) => format!(
                    "`{}` − target",
                    M::ROLES.lateral_accel.name::<NX, NU, NY, M>()
                ),
                TrimTarget::Radius(_) => format!(
                    "`{}` · radius − speed",
                    M::ROLES.yaw_rate.name::<NX, NU, NY, M>()
                ),
            },
        }
    }
}

impl<const NX: usize, const NU: usize> Trim<NX, NU> {
    /// The trim's metrics (SI; angles also in degrees): the turn, the steer and drive,
    /// sideslip, roll and wheel loads as the roles give them, the iterations taken.
    pub fn metrics<M: Handling<NX, NU, NY>, const NY: usize>(&self, model: &M) -> Vec<Metric> {
        let roles = M::ROLES;
        let metric = |name, unit, value: f64, note: String| Metric {
            name,
            unit,
            value,
            note,
        };
        let lateral_accel = self.read(model, roles.lateral_accel);
        let yaw_rate = self.read(model, roles.yaw_rate);
        let speed = self.state[roles.speed];
        let steer_name = M::INPUT_NAMES[roles.steer.input];
        let mut metrics = vec![
            metric(
                "speed",
                "m/s",
                speed,
                format!("`{}`", M::STATE_NAMES[roles.speed]),
            ),
            metric(
                "lateral_accel",
                "m/s^2",
                lateral_accel,
                format!("`{}`", roles.lateral_accel.name::<NX, NU, NY, M>()),
            ),
            metric(
                "yaw_rate",
                "rad/s",
                yaw_rate,
                format!("`{}`", roles.yaw_rate.name::<NX, NU, NY, M>()),
            ),
            metric("radius", "m", speed / yaw_rate, "v_x / r".to_owned()),
            metric("steer", "rad", self.steer, format!("input `{steer_name}`")),
            metric(
                "steer_deg",
                "deg",
                self.steer.to_degrees(),
                format!("input `{steer_name}`"),
            ),
            metric(
                "road_wheel_angle_deg",
                "deg",
                self.road_wheel_angle.to_degrees(),
                "steer / steering ratio".to_owned(),
            ),
        ];
        let drive_unit = roles
            .drive
            .first()
            .map_or("", |&(input, _)| M::INPUT_UNITS[input]);
        metrics.push(metric(
            "drive",
            drive_unit,
            self.drive_torque,
            if roles.drive.is_empty() {
                "no drive input: the speed is held by assumption".to_owned()
            } else {
                "total over the drive inputs, holding the speed".to_owned()
            },
        ));
        if let Some(rate) = self.speed_rate {
            metrics.push(metric(
                "speed_rate",
                "m/s^2",
                rate,
                "the speed's rate the held speed leaves".to_owned(),
            ));
        }
        for (name, signal) in [("sideslip_deg", roles.sideslip), ("roll_deg", roles.roll)] {
            if let Some(signal) = signal {
                metrics.push(metric(
                    name,
                    "deg",
                    self.read(model, signal).to_degrees(),
                    format!("`{}`", signal.name::<NX, NU, NY, M>()),
                ));
            }
        }
        for &signal in roles.wheel_loads {
            metrics.push(metric(
                signal.name::<NX, NU, NY, M>(),
                "N",
                self.read(model, signal),
                "wheel load".to_owned(),
            ));
        }
        metrics.push(metric(
            "iterations",
            "",
            self.iterations as f64,
            "Newton iterations".to_owned(),
        ));
        metrics
    }
}
