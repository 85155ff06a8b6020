//! The HMMWV variants' signal roles for the handling procedures: the handwheel through
//! the `steering_ratio` parameter, `v_x`, the declared outputs, and the drive torque
//! split equally over the four wheels, the axles' wheel loads; straight running as the
//! trim's starting guess, the track and CG height of the static stability factor.

use nalgebra::SVector;

use super::study::{straight_running_state, NU, NX, NY};
use super::{Hmmwv14, Hmmwv14DamperTable, Hmmwv14Mf, Hmmwv14Published};
use crate::handling::{Handling, Roles, Signal, Steer, SteerRatio};

macro_rules! hmmwv_roles {
    ($model:ty) => {
        impl Handling<NX, NU, NY> for $model {
            const ROLES: Roles = Roles {
                steer: Steer {
                    input: <$model>::IN_HANDWHEEL,
                    ratio: SteerRatio::Param("steering_ratio"),
                },
                speed: <$model>::IDX_VX,
                lateral_accel: Signal::Output(<$model>::OUT_LATERAL_ACCEL),
                yaw_rate: Signal::State(<$model>::IDX_R),
                sideslip: Some(Signal::Output(<$model>::OUT_SIDESLIP)),
                roll: Some(Signal::Output(<$model>::OUT_ROLL)),
                wheel_loads: &[
                    Signal::Output(<$model>::OUT_TIRE_LOAD[0]),
                    Signal::Output(<$model>::OUT_TIRE_LOAD[1]),
                    Signal::Output(<$model>::OUT_TIRE_LOAD[2]),
                    Signal::Output(<$model>::OUT_TIRE_LOAD[3]),
                ],
                axles: &[(0, 1), (2, 3)],
                drive: &[
                    (<$model>::IN_DRIVE[0], 0.25),
                    (<$model>::IN_DRIVE[1], 0.25),
                    (<$model>::IN_DRIVE[2], 0.25),
                    (<$model>::IN_DRIVE[3], 0.25),
                ],
            };

            fn wheelbase(&self) -> f64 {
                self.params().a + self.params().b
            }

            /// The mean track, and the CG of the sprung mass at `hs` with the unsprung
            /// masses at the wheel centres (`re` above ground).
            fn track_and_cg_height(&self) -> Option<(f64, f64)> {
                let p = self.params();
                let unsprung = 2.0 * (p.muf + p.mur);
                let height = (p.ms * p.hs + unsprung * p.re) / (p.ms + unsprung);
                Some((0.5 * (p.tf + p.tr), height))
            }

            fn straight_running(&self, speed: f64) -> SVector<f64, NX> {
                straight_running_state(self, speed)
            }
        }
    };
}

hmmwv_roles!(Hmmwv14Published);
hmmwv_roles!(Hmmwv14);
hmmwv_roles!(Hmmwv14DamperTable);
hmmwv_roles!(Hmmwv14Mf);
