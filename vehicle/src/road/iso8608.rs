//! Random roads of the ISO 8608 classes A–H: the displacement PSD
//! `G_d(n) = G_d(n0) (n / n0)^−2` (waviness 2, `n0` = 0.1 cycles/m) between
//! [`ISO8608_N_MIN`] and [`ISO8608_N_MAX`], realised as a sum of harmonics with the
//! amplitudes of the PSD and seeded random phases, by one inverse FFT over a periodic
//! profile sampled every [`SPACING_M`].
//!
//! The same seed gives the same road on every platform: the phases come from ChaCha20
//! (RFC 8439 stream, `chacha20` crate), drawn in a fixed order. The right track is
//! `ρ` × the left track plus `√(1 − ρ²)` × an independent realisation, per harmonic, so
//! both tracks have the class PSD and their coherence is `ρ` at every frequency.

use core::f64::consts::TAU;

use chacha20::ChaCha20Rng;
use rand_core::{Rng, SeedableRng};
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use super::{RoadProfile, Track};

/// Reference spatial frequency `n0`, cycles/m.
pub const ISO8608_N0: f64 = 0.1;
/// Lowest spatial frequency of the classification, cycles/m (91 m wavelength).
pub const ISO8608_N_MIN: f64 = 0.011;
/// Highest spatial frequency of the classification, cycles/m (0.35 m wavelength).
pub const ISO8608_N_MAX: f64 = 2.83;
/// Distance between profile samples, m (Nyquist 10 cycles/m, well above `N_MAX`).
const SPACING_M: f64 = 0.05;

/// An ISO 8608 road class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Iso8608Class {
    A,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
}

impl Iso8608Class {
    /// The classes, best road first.
    pub const ALL: [Self; 8] = [
        Self::A,
        Self::B,
        Self::C,
        Self::D,
        Self::E,
        Self::F,
        Self::G,
        Self::H,
    ];

    /// The class of a letter `A`–`H` (either case).
    pub fn from_letter(letter: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|class| class.letter().eq_ignore_ascii_case(letter))
    }

    /// The class letter.
    pub fn letter(self) -> &'static str {
        ["A", "B", "C", "D", "E", "F", "G", "H"][self as usize]
    }

    /// The geometric mean `G_d(n0)` of the class, m³ (A: 16·10⁻⁶, ×4 per class).
    pub fn gd_n0_m3(self) -> f64 {
        16e-6 * f64::from(4_u32.pow(self as u32))
    }

    /// The class displacement PSD at spatial frequency `n`, m³.
    pub fn gd_m3(self, n: f64) -> f64 {
        self.gd_n0_m3() * (n / ISO8608_N0).powi(-2)
    }
}

/// A generated random road: both tracks sampled on a periodic grid.
#[derive(Clone, Debug, PartialEq)]
pub struct RandomRoad {
    left_m: Vec<f64>,
    right_m: Vec<f64>,
}

impl RandomRoad {
    /// A road of `class` at least `length_m` long (and never shorter than the longest
    /// wavelength of the band), left/right coherence `coherence` in [0, 1], from `seed`.
    pub fn generate(class: Iso8608Class, length_m: f64, coherence: f64, seed: u64) -> Self {
        let wanted = (length_m.max(1.0 / ISO8608_N_MIN) / SPACING_M).ceil() as usize;
        let count = wanted.next_power_of_two();
        let dn = 1.0 / (count as f64 * SPACING_M);
        let mut seed_bytes = [0_u8; 32];
        seed_bytes[..8].copy_from_slice(&seed.to_le_bytes());
        let mut rng = ChaCha20Rng::from_seed(seed_bytes);
        let mut phase = || TAU * (rng.next_u64() >> 11) as f64 * f64::EPSILON / 2.0;
        let half = count / 2;
        let amplitudes: Vec<f64> = (0..half)
            .map(|k| {
                let n = k as f64 * dn;
                if (ISO8608_N_MIN..=ISO8608_N_MAX).contains(&n) {
                    (2.0 * class.gd_m3(n) * dn).sqrt()
                } else {
                    0.0
                }
            })
            .collect();
        let left: Vec<Complex<f64>> = amplitudes
            .iter()
            .map(|&a| Complex::from_polar(0.5 * a, phase()))
            .collect();
        let independent: Vec<Complex<f64>> = amplitudes
            .iter()
            .map(|&a| Complex::from_polar(0.5 * a, phase()))
            .collect();
        let rho = coherence.clamp(0.0, 1.0);
        let mix = (1.0 - rho * rho).sqrt();
        let right: Vec<Complex<f64>> = left
            .iter()
            .zip(&independent)
            .map(|(l, i)| l * rho + i * mix)
            .collect();
        Self {
            left_m: synthesise(&left, count),
            right_m: synthesise(&right, count),
        }
    }

    /// The heights of `track` every [`RandomRoad::spacing_m`], one period.
    pub fn samples_m(&self, track: Track) -> &[f64] {
        match track {
            Track::Left => &self.left_m,
            Track::Right => &self.right_m,
        }
    }

    /// Distance between samples, m.
    pub fn spacing_m(&self) -> f64 {
        SPACING_M
    }

    /// The length after which the road repeats, m.
    pub fn period_m(&self) -> f64 {
        self.left_m.len() as f64 * SPACING_M
    }
}

/// The real profile `Σ_k 2 Re(X_k e^{2πi jk/N})` of the one-sided spectrum `X_k`
/// (`k < N/2`), by an inverse FFT of the Hermitian-symmetric full spectrum.
fn synthesise(one_sided: &[Complex<f64>], count: usize) -> Vec<f64> {
    let mut spectrum = vec![Complex::new(0.0, 0.0); count];
    for (k, &value) in one_sided.iter().enumerate().skip(1) {
        spectrum[k] = value;
        spectrum[count - k] = value.conj();
    }
    FftPlanner::new()
        .plan_fft_inverse(count)
        .process(&mut spectrum);
    spectrum.iter().map(|value| value.re).collect()
}

impl RoadProfile for RandomRoad {
    fn height_m(&self, track: Track, distance_m: f64) -> f64 {
        let samples = self.samples_m(track);
        let position = distance_m / SPACING_M;
        let below = position.floor();
        let fraction = position - below;
        let count = samples.len() as i64;
        let index = (below as i64).rem_euclid(count) as usize;
        let next = (index + 1) % samples.len();
        samples[index] + fraction * (samples[next] - samples[index])
    }
}
