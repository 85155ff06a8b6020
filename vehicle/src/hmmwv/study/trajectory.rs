//! A recorded run: per output sample the time, state, inputs and outputs, and the
//! derived channels the CSV file, the plots and the bands use (ISO 8855 signs, degrees
//! and g).

use core::marker::PhantomData;
use std::io;

use nalgebra::SVector;

use super::{VehicleModel, NU, NX, NY};
use crate::sim::{Recorder, SampleRef, Thinned};

/// Standard gravity used to express accelerations in g, m/s².
pub const STANDARD_GRAVITY: f64 = 9.81;

/// One output sample of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Handwheel angle, degrees (left positive).
    pub handwheel_deg: f64,
    /// Road-wheel steer angle, degrees.
    pub road_wheel_deg: f64,
    /// Longitudinal speed, m/s.
    pub vx_mps: f64,
    /// Lateral speed, m/s (left positive).
    pub vy_mps: f64,
    /// Lateral acceleration at the CG, `(v̇_y + v_x r)/g`.
    pub lateral_accel_g: f64,
    /// Yaw rate, degrees per second (left positive).
    pub yaw_rate_deg_s: f64,
    /// Roll angle, degrees (right side down positive).
    pub roll_deg: f64,
    /// Pitch angle, degrees (nose down positive).
    pub pitch_deg: f64,
    /// Sideslip at the CG, degrees.
    pub sideslip_deg: f64,
    /// Global X, m.
    pub x_m: f64,
    /// Global Y, m.
    pub y_m: f64,
    /// Heading (yaw angle), rad.
    pub heading_rad: f64,
    /// Tire normal loads fl, fr, rl, rr, N.
    pub tire_load_n: [f64; 4],
    /// Longitudinal acceleration at the CG, `(v̇_x − v_y r)/g`.
    pub longitudinal_accel_g: f64,
    /// Tire slip angles fl, fr, rl, rr, degrees.
    pub slip_angle_deg: [f64; 4],
    /// Tire braking slip ratios fl, fr, rl, rr.
    pub slip_ratio: [f64; 4],
    /// Longitudinal tire forces fl, fr, rl, rr (wheel frame, traction positive), N.
    pub tire_fx_n: [f64; 4],
    /// Lateral tire forces fl, fr, rl, rr (wheel frame, leftward positive), N.
    pub tire_fy_n: [f64; 4],
    /// The full state.
    pub state: SVector<f64, NX>,
    /// The inputs.
    pub inputs: SVector<f64, NU>,
    /// The model's outputs.
    pub outputs: SVector<f64, NY>,
}

impl Sample {
    /// The sample of model `M` at `time_s`.
    pub fn new<M: VehicleModel>(
        time_s: f64,
        state: SVector<f64, NX>,
        inputs: SVector<f64, NU>,
        outputs: SVector<f64, NY>,
    ) -> Self {
        Self {
            time_s,
            handwheel_deg: inputs[M::IN_HANDWHEEL].to_degrees(),
            road_wheel_deg: outputs[M::OUT_ROAD_WHEEL_ANGLE].to_degrees(),
            vx_mps: state[M::IDX_VX],
            vy_mps: state[M::IDX_VY],
            lateral_accel_g: outputs[M::OUT_LATERAL_ACCEL] / STANDARD_GRAVITY,
            yaw_rate_deg_s: outputs[M::OUT_YAW_RATE].to_degrees(),
            roll_deg: outputs[M::OUT_ROLL].to_degrees(),
            pitch_deg: outputs[M::OUT_PITCH].to_degrees(),
            sideslip_deg: outputs[M::OUT_SIDESLIP].to_degrees(),
            x_m: state[M::IDX_XG],
            y_m: state[M::IDX_YG],
            heading_rad: state[M::IDX_PSI],
            tire_load_n: M::OUT_TIRE_LOAD.map(|index| outputs[index]),
            longitudinal_accel_g: outputs[M::OUT_LONGITUDINAL_ACCEL] / STANDARD_GRAVITY,
            slip_angle_deg: M::OUT_SLIP_ANGLE.map(|index| outputs[index].to_degrees()),
            slip_ratio: M::OUT_SLIP_RATIO.map(|index| outputs[index]),
            tire_fx_n: M::OUT_TIRE_FX.map(|index| outputs[index]),
            tire_fy_n: M::OUT_TIRE_FY.map(|index| outputs[index]),
            state,
            inputs,
            outputs,
        }
    }
}

/// Records the samples of a run of model `M` as a [`Trajectory`], evenly thinned into
/// a bound if it has one ([`Thinned`]).
pub struct TrajectoryRecorder<M> {
    samples: Thinned<Sample>,
    model: PhantomData<fn() -> M>,
}

impl<M: VehicleModel> TrajectoryRecorder<M> {
    /// Keeps at most `capacity` samples and the last.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            samples: Thinned::with_capacity(capacity),
            model: PhantomData,
        }
    }

    /// Keeps every sample (for runs of a known, short length).
    pub fn unbounded() -> Self {
        Self::with_capacity(usize::MAX)
    }

    /// The trajectory recorded.
    pub fn into_trajectory(self) -> Trajectory {
        Trajectory {
            samples: self.samples.into_vec(),
        }
    }
}

impl<M: VehicleModel> Recorder<NX, NU, NY> for TrajectoryRecorder<M> {
    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        self.samples.push(Sample::new::<M>(
            sample.time_s,
            *sample.state,
            *sample.inputs,
            *sample.outputs,
        ));
        Ok(())
    }
}

/// The samples of a run, in time order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trajectory {
    samples: Vec<Sample>,
}

impl Trajectory {
    /// The samples.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }
}
