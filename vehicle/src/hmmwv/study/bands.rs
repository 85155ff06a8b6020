//! The expected bands of reference §5.4 (and of the linear-range variants of §5.1),
//! and how a recorded run is measured against them: the largest magnitude over the run
//! (peak) or the mean over its last second (steady). Magnitudes are compared, since the
//! bands are given for either turning direction; the signed value is reported.

/// A measured quantity of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Lateral acceleration at the CG, g.
    LateralAccelG,
    /// Roll angle, degrees.
    RollDeg,
    /// Yaw rate, degrees per second.
    YawRateDegS,
}

impl Quantity {
    /// Name and unit, for tables.
    pub fn label(&self) -> &'static str {
        match self {
            Self::LateralAccelG => "a_y [g]",
            Self::RollDeg => "roll [deg]",
            Self::YawRateDegS => "yaw rate [deg/s]",
        }
    }
}

/// How a quantity is taken from a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    /// The value of largest magnitude.
    Peak,
    /// The mean over the last second.
    Steady,
}

/// An expected band for one quantity of one study run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    /// The [`StudyRun`](super::StudyRun) name.
    pub run: &'static str,
    /// What is measured.
    pub quantity: Quantity,
    /// How.
    pub measure: Measure,
    /// Lowest expected magnitude.
    pub low: f64,
    /// Highest expected magnitude.
    pub high: f64,
    /// Whether a run that diverges (spins) also meets the band, as §5.4 allows for
    /// the yaw rate of the saturated step.
    pub divergence_allowed: bool,
    /// Where the band comes from.
    pub basis: &'static str,
}

const fn band(
    run: &'static str,
    quantity: Quantity,
    measure: Measure,
    low: f64,
    high: f64,
    basis: &'static str,
) -> Band {
    Band {
        run,
        quantity,
        measure,
        low,
        high,
        divergence_allowed: false,
        basis,
    }
}

use Measure::{Peak, Steady};
use Quantity::{LateralAccelG, RollDeg, YawRateDegS};

/// The bands, in table order. The linear-range variants have single values in the
/// reference; their bands are those values ±10 %.
pub const STUDY_BANDS: [Band; 15] = [
    band(
        "step-90deg-120kmh",
        LateralAccelG,
        Steady,
        0.75,
        0.85,
        "5.4",
    ),
    band("step-90deg-120kmh", RollDeg, Steady, 1.9, 2.2, "5.4"),
    Band {
        divergence_allowed: true,
        ..band(
            "step-90deg-120kmh",
            YawRateDegS,
            Steady,
            12.5,
            14.5,
            "5.4 or spin",
        )
    },
    band(
        "step-90deg-50kmh",
        LateralAccelG,
        Steady,
        0.45,
        0.55,
        "5.4 0.50 +-10%",
    ),
    band(
        "step-90deg-50kmh",
        RollDeg,
        Steady,
        1.08,
        1.32,
        "5.4 1.2 +-10%",
    ),
    band(
        "step-90deg-50kmh",
        YawRateDegS,
        Steady,
        18.2,
        22.2,
        "5.4 20.2 +-10%",
    ),
    band(
        "step-20deg-120kmh",
        LateralAccelG,
        Steady,
        0.53,
        0.65,
        "5.1 0.59 +-10%",
    ),
    band(
        "step-20deg-120kmh",
        RollDeg,
        Steady,
        1.30,
        1.58,
        "2.44 deg/g x 0.59 g +-10%",
    ),
    band(
        "step-20deg-120kmh",
        YawRateDegS,
        Steady,
        9.0,
        11.0,
        "5.1 10 +-10%",
    ),
    band("double-lane-change", LateralAccelG, Peak, 0.45, 0.5, "5.4"),
    band("double-lane-change", RollDeg, Peak, 1.1, 1.6, "5.4"),
    band("double-lane-change", YawRateDegS, Peak, 11.0, 13.0, "5.4"),
    band("slalom", LateralAccelG, Peak, 0.25, 0.27, "5.4"),
    band("slalom", RollDeg, Peak, 0.6, 0.9, "5.4"),
    band("slalom", YawRateDegS, Peak, 12.0, 13.0, "5.4"),
];

#[cfg(feature = "std")]
pub use evaluation::{evaluate, BandResult};

#[cfg(feature = "std")]
mod evaluation {
    use super::{Band, Measure, Quantity};
    use crate::hmmwv::study::{Sample, Trajectory};

    /// The length of the window a steady value is averaged over, s.
    const STEADY_WINDOW_S: f64 = 1.0;

    /// A band with the value measured on a run.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct BandResult {
        /// The band.
        pub band: Band,
        /// The signed value (`None` when the run diverged before it could be measured).
        pub value: Option<f64>,
        /// Whether the magnitude lies in the band (or the run diverged where allowed).
        pub pass: bool,
    }

    fn quantity_of(sample: &Sample, quantity: Quantity) -> f64 {
        match quantity {
            Quantity::LateralAccelG => sample.lateral_accel_g,
            Quantity::RollDeg => sample.roll_deg,
            Quantity::YawRateDegS => sample.yaw_rate_deg_s,
        }
    }

    /// Measures `band` on `trajectory`; `diverged` tells whether the run stopped early.
    pub fn evaluate(band: &Band, trajectory: &Trajectory, diverged: bool) -> BandResult {
        let values = trajectory
            .samples()
            .iter()
            .map(|sample| (sample.time_s, quantity_of(sample, band.quantity)));
        let value = match band.measure {
            // A diverged run never reached the steady state the band describes.
            Measure::Steady if diverged => None,
            Measure::Steady => {
                let end = trajectory.samples().last().map_or(0.0, |s| s.time_s);
                let window: Vec<f64> = values
                    .filter(|(t, _)| *t >= end - STEADY_WINDOW_S)
                    .map(|(_, v)| v)
                    .collect();
                (!window.is_empty()).then(|| window.iter().sum::<f64>() / window.len() as f64)
            }
            Measure::Peak => values
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                .map(|(_, v)| v),
        };
        let pass = match value {
            Some(value) if !diverged => (band.low..=band.high).contains(&value.abs()),
            _ => diverged && band.divergence_allowed,
        };
        BandResult {
            band: *band,
            value,
            pass,
        }
    }
}
