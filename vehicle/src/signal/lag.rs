//! The delay of one uniformly sampled signal against another: the lag of the largest
//! cross-correlation of the two mean-removed signals, computed with one zero-padded
//! FFT (so it costs O(n log n) for any length), to a whole number of samples.

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

/// The lag `k` (in samples, `|k| <= max_lag`) at which `delayed[i] ≈ reference[i - k]`
/// best, by the largest cross-correlation of the mean-removed signals: positive when
/// `delayed` comes later. Both slices have the same length; an empty or constant signal
/// has no lag and gives `None`.
pub fn correlation_lag(reference: &[f64], delayed: &[f64], max_lag: usize) -> Option<i64> {
    let n = reference.len().min(delayed.len());
    if n < 2 {
        return None;
    }
    let padded = (2 * n).next_power_of_two();
    // The mean-removed signal, zero-padded, transformed.
    let spectrum = |signal: &[f64]| {
        let mean = signal[..n].iter().sum::<f64>() / n as f64;
        let mut buffer: Vec<Complex<f64>> = signal[..n]
            .iter()
            .map(|v| Complex::new(v - mean, 0.0))
            .collect();
        buffer.resize(padded, Complex::new(0.0, 0.0));
        FftPlanner::new()
            .plan_fft_forward(padded)
            .process(&mut buffer);
        buffer
    };
    let reference_spectrum = spectrum(reference);
    let mut product = spectrum(delayed);
    let mut energy = (0.0, 0.0);
    for (p, r) in product.iter_mut().zip(&reference_spectrum) {
        energy.0 += r.norm_sqr();
        energy.1 += p.norm_sqr();
        *p *= r.conj();
    }
    if energy.0 == 0.0 || energy.1 == 0.0 {
        return None;
    }
    FftPlanner::new()
        .plan_fft_inverse(padded)
        .process(&mut product);
    // product[k] is Σ delayed[i] reference[i - k]; negative lags wrap to the end.
    let max_lag = max_lag.min(n - 1) as i64;
    (-max_lag..=max_lag)
        .map(|k| (k, product[k.rem_euclid(padded as i64) as usize].re))
        .fold(None, |best: Option<(i64, f64)>, (k, value)| match best {
            Some((_, kept)) if kept >= value => best,
            _ => Some((k, value)),
        })
        .map(|(k, _)| k)
}

#[cfg(test)]
mod tests {
    use super::correlation_lag;

    fn pulse(i: usize, centre: f64) -> f64 {
        (-((i as f64 - centre) / 12.0).powi(2)).exp()
    }

    #[test]
    fn finds_a_delay_and_an_advance_to_the_sample() {
        let reference: Vec<f64> = (0..500).map(|i| pulse(i, 200.0)).collect();
        for shift in [-37.0, 0.0, 5.0, 61.0] {
            let delayed: Vec<f64> = (0..500).map(|i| pulse(i, 200.0 + shift)).collect();
            assert_eq!(
                correlation_lag(&reference, &delayed, 100),
                Some(shift as i64)
            );
        }
    }

    #[test]
    fn a_lag_beyond_the_bound_is_not_reported() {
        let reference: Vec<f64> = (0..500).map(|i| pulse(i, 150.0)).collect();
        let delayed: Vec<f64> = (0..500).map(|i| pulse(i, 300.0)).collect();
        let lag = correlation_lag(&reference, &delayed, 40).unwrap();
        assert!(lag.abs() <= 40);
    }

    #[test]
    fn constant_or_short_signals_have_no_lag() {
        assert_eq!(correlation_lag(&[1.0; 50], &[2.0; 50], 10), None);
        assert_eq!(correlation_lag(&[1.0], &[1.0], 10), None);
    }
}
