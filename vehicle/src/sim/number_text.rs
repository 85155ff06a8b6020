//! How numbers are written to CSV files: sample times as `k·Δt` computed in decimal
//! from the step count (so the 7th sample at 0.05 s reads `0.35`, not the
//! `0.35000000000000003` of a floating-point product or sum), and values in their
//! shortest round-trip form without a negative zero.

use std::fmt::Write as _;

/// Sample times `k·Δt` as decimal text.
///
/// `Δt` is taken in its shortest decimal form (`0.05` is 5·10⁻²), and `k·Δt` is that
/// mantissa times `k` in integer arithmetic, with the decimal point put back: exact
/// for every `k` up to `u64::MAX`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SampleTimes {
    mantissa: u128,
    decimals: usize,
}

impl SampleTimes {
    /// The times of samples every `interval_s` (positive, finite).
    pub fn new(interval_s: f64) -> Self {
        let text = format!("{interval_s:e}");
        let (digits, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let exponent: i64 = exponent.parse().unwrap_or(0);
        let (whole, fraction) = digits.split_once('.').unwrap_or((digits, ""));
        let mantissa_text = format!("{whole}{fraction}");
        let mut mantissa: u128 = mantissa_text.parse().unwrap_or(0);
        let mut decimals = fraction.len() as i64 - exponent;
        while decimals < 0 {
            mantissa *= 10;
            decimals += 1;
        }
        Self {
            mantissa,
            decimals: decimals as usize,
        }
    }

    /// `k·Δt` as text: `0`, `0.35`, `12`.
    pub fn text(&self, k: u64) -> String {
        let digits = (self.mantissa * u128::from(k)).to_string();
        if self.decimals == 0 {
            return digits;
        }
        let padded = format!("{digits:0>width$}", width = self.decimals + 1);
        let (whole, fraction) = padded.split_at(padded.len() - self.decimals);
        let fraction = fraction.trim_end_matches('0');
        if fraction.is_empty() {
            whole.to_owned()
        } else {
            format!("{whole}.{fraction}")
        }
    }
}

/// `value` in its shortest round-trip form: plain decimals for moderate magnitudes,
/// scientific notation (`1.5e-7`, `2e300`) outside `[1e-5, 1e16)`, `0` for both zeros.
pub fn value_text(value: f64) -> String {
    let mut text = String::new();
    write_value(&mut text, value);
    text
}

/// Appends [`value_text`] of `value` to `text`.
pub fn write_value(text: &mut String, value: f64) {
    let magnitude = value.abs();
    let _ = if value == 0.0 {
        text.write_str("0")
    } else if magnitude.is_finite() && !(1e-5..1e16).contains(&magnitude) {
        write!(text, "{value:e}")
    } else {
        write!(text, "{value}")
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_times_have_no_float_noise() {
        let times = SampleTimes::new(0.05);
        assert_eq!(times.text(0), "0");
        assert_eq!(times.text(7), "0.35");
        assert_eq!(times.text(20), "1");
        assert_eq!(times.text(21), "1.05");
        assert_ne!(format!("{}", 7.0 * 0.05), "0.35", "the noise this avoids");
        assert_eq!(SampleTimes::new(1e-7).text(3), "0.0000003");
        assert_eq!(SampleTimes::new(0.001).text(123_456), "123.456");
        assert_eq!(SampleTimes::new(2.5).text(3), "7.5");
        assert_eq!(SampleTimes::new(20.0).text(3), "60");
        assert_eq!(
            SampleTimes::new(0.1).text(u64::MAX),
            "1844674407370955161.5"
        );
    }

    #[test]
    fn values_are_shortest_and_never_negative_zero() {
        assert_eq!(value_text(-0.0), "0");
        assert_eq!(value_text(0.0), "0");
        assert_eq!(value_text(-1.25), "-1.25");
        assert_eq!(value_text(1e300), "1e300");
        assert_eq!(value_text(-1.5e-7), "-1.5e-7");
        assert_eq!(value_text(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(value_text(f64::NAN), "NaN");
        for value in [0.1 + 0.2, 1e300, -1.5e-7, 123.456, 6.02e23] {
            assert_eq!(value_text(value).parse::<f64>(), Ok(value));
        }
    }
}
