//! ISO 2631-1:1997 frequency weightings (Annex A) as the product of the standard's
//! filters — band-limiting high-pass and low-pass (second-order Butterworth), the
//! acceleration–velocity transition and the upward step — both as the analogue gain
//! `|H(j2πf)|` and as a cascade of biquads (bilinear transform, each section prewarped
//! at its own corner frequency) that weights a sampled acceleration.

use core::f64::consts::{FRAC_1_SQRT_2, TAU};

use nalgebra::Complex;

/// The parameters of one weighting (frequencies in Hz; no upward step when `step` is
/// `None`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Weighting {
    /// High-pass corner `f1`.
    pub f1: f64,
    /// Low-pass corner `f2`.
    pub f2: f64,
    /// Transition numerator corner `f3`.
    pub f3: f64,
    /// Transition denominator corner `f4` with its quality factor `Q4`.
    pub f4: f64,
    pub q4: f64,
    /// Upward step `(f5, Q5, f6, Q6)`.
    pub step: Option<(f64, f64, f64, f64)>,
}

impl Weighting {
    /// `W_k`: vertical (z) whole-body vibration, seated, standing or recumbent.
    pub const WK: Self = Self {
        f1: 0.4,
        f2: 100.0,
        f3: 12.5,
        f4: 12.5,
        q4: 0.63,
        step: Some((2.37, 0.91, 3.35, 0.91)),
    };
    /// `W_d`: horizontal (x, y) whole-body vibration.
    pub const WD: Self = Self {
        f1: 0.4,
        f2: 100.0,
        f3: 2.0,
        f4: 2.0,
        q4: 0.63,
        step: None,
    };

    /// The sections as `s`-domain biquads `(b0 + b1 s + b2 s²)/(a0 + a1 s + a2 s²)` with
    /// the angular frequency each is prewarped at.
    fn sections(&self) -> [(AnalogBiquad, f64); 4] {
        let w1 = TAU * self.f1;
        let w2 = TAU * self.f2;
        let w3 = TAU * self.f3;
        let w4 = TAU * self.f4;
        let q = FRAC_1_SQRT_2;
        let high_pass = ([0.0, 0.0, 1.0], [w1 * w1, w1 / q, 1.0]);
        let low_pass = ([w2 * w2, 0.0, 0.0], [w2 * w2, w2 / q, 1.0]);
        let transition = (
            [1.0, 1.0 / w3, 0.0],
            [1.0, 1.0 / (self.q4 * w4), 1.0 / (w4 * w4)],
        );
        let (step, w_step) = match self.step {
            Some((f5, q5, f6, q6)) => {
                let (w5, w6) = (TAU * f5, TAU * f6);
                let gain = (w5 / w6) * (w5 / w6);
                (
                    (
                        [gain, gain / (q5 * w5), gain / (w5 * w5)],
                        [1.0, 1.0 / (q6 * w6), 1.0 / (w6 * w6)],
                    ),
                    w6,
                )
            }
            None => (([1.0, 0.0, 0.0], [1.0, 0.0, 0.0]), w4),
        };
        [
            (high_pass, w1),
            (low_pass, w2),
            (transition, w4),
            (step, w_step),
        ]
    }

    /// The weighting factor `|H(j2πf)|` at `frequency_hz`.
    pub fn gain(&self, frequency_hz: f64) -> f64 {
        let s = Complex::new(0.0, TAU * frequency_hz);
        self.sections()
            .iter()
            .map(|((b, a), _)| {
                let num = Complex::new(b[0], 0.0) + s * b[1] + s * s * b[2];
                let den = Complex::new(a[0], 0.0) + s * a[1] + s * s * a[2];
                let ratio = num / den;
                libm::hypot(ratio.re, ratio.im)
            })
            .product()
    }
}

/// Numerator and denominator coefficients in ascending powers of `s`.
type AnalogBiquad = ([f64; 3], [f64; 3]);

/// One digital biquad in transposed direct form II.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    state: [f64; 2],
}

impl Biquad {
    /// The bilinear transform of `(b, a)` at `sample_rate_hz`, exact at `prewarp` rad/s.
    fn bilinear((b, a): AnalogBiquad, prewarp: f64, sample_rate_hz: f64) -> Self {
        let k = prewarp / libm::tan(prewarp / (2.0 * sample_rate_hz));
        let k2 = k * k;
        let digital = |c: [f64; 3]| {
            [
                c[0] + c[1] * k + c[2] * k2,
                2.0 * c[0] - 2.0 * c[2] * k2,
                c[0] - c[1] * k + c[2] * k2,
            ]
        };
        let (num, den) = (digital(b), digital(a));
        Self {
            b: num.map(|value| value / den[0]),
            a: [den[1] / den[0], den[2] / den[0]],
            state: [0.0; 2],
        }
    }

    fn step(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.state[0];
        self.state[0] = self.b[1] * x - self.a[0] * y + self.state[1];
        self.state[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// A weighting applied sample by sample at a fixed sample rate.
#[derive(Clone, Debug, PartialEq)]
pub struct WeightingFilter {
    sections: [Biquad; 4],
}

impl WeightingFilter {
    /// The filter of `weighting` for samples at `sample_rate_hz` (well above `f2`).
    pub fn new(weighting: &Weighting, sample_rate_hz: f64) -> Self {
        Self {
            sections: weighting
                .sections()
                .map(|(section, prewarp)| Biquad::bilinear(section, prewarp, sample_rate_hz)),
        }
    }

    /// The weighted value of the next sample `x`.
    pub fn step(&mut self, x: f64) -> f64 {
        self.sections
            .iter_mut()
            .fold(x, |value, section| section.step(value))
    }
}

/// Root mean square of `values` (0 for none).
pub fn rms(values: &[f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    libm::sqrt(values.iter().map(|v| v * v).sum::<f64>() / values.len() as f64)
}

/// Vibration dose value `(∫ a⁴ dt)^¼` of samples `values` taken every `dt_s`, m/s^1.75.
pub fn vibration_dose_value(values: &[f64], dt_s: f64) -> f64 {
    libm::pow(
        values.iter().map(|v| (v * v) * (v * v)).sum::<f64>() * dt_s,
        0.25,
    )
}
