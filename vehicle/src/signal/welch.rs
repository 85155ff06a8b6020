//! Welch's estimate of a one-sided power spectral density: Hann-windowed segments with
//! 50 % overlap, each with its mean removed, periodograms averaged.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

/// A one-sided PSD: `density[k]` (signal unit² per frequency unit) at `frequency[k]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Psd {
    /// Frequencies, from 0 to the Nyquist frequency.
    pub frequency: Vec<f64>,
    /// Spectral density at each frequency.
    pub density: Vec<f64>,
}

/// The PSD of `signal` sampled at `sample_rate` (samples per unit of time or distance)
/// from segments of `segment_len` samples (the whole signal if it is shorter).
pub fn welch_psd(signal: &[f64], sample_rate: f64, segment_len: usize) -> Psd {
    let len = segment_len.min(signal.len()).max(2);
    let window: Vec<f64> = (0..len)
        .map(|i| 0.5 - 0.5 * (core::f64::consts::TAU * i as f64 / len as f64).cos())
        .collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(len);
    let half = len / 2;
    let mut sum = vec![0.0; half + 1];
    let mut segments = 0_usize;
    let mut start = 0;
    while start + len <= signal.len() {
        let segment = &signal[start..start + len];
        let mean = segment.iter().sum::<f64>() / len as f64;
        let mut buffer: Vec<Complex<f64>> = segment
            .iter()
            .zip(&window)
            .map(|(x, w)| Complex::new((x - mean) * w, 0.0))
            .collect();
        fft.process(&mut buffer);
        for (k, total) in sum.iter_mut().enumerate() {
            *total += buffer[k].norm_sqr();
        }
        segments += 1;
        start += len / 2;
    }
    let scale = 1.0 / (sample_rate * window_power * segments.max(1) as f64);
    let density = sum
        .iter()
        .enumerate()
        .map(|(k, total)| {
            let one_sided = if k == 0 || 2 * k == len { 1.0 } else { 2.0 };
            one_sided * total * scale
        })
        .collect();
    let frequency = (0..=half)
        .map(|k| k as f64 * sample_rate / len as f64)
        .collect();
    Psd { frequency, density }
}
