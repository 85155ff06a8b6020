//! Elementary functions for generated code: the `std` methods (the platform's math
//! library) with the `std` feature, `libm` without it so that models build without
//! `std`. Every function is `#[inline]` and follows the conventions of
//! `model_dsl::eval` (the run-time evaluator the derivations are tested with):
//! `sign(0) = 0`, `min`/`max` return the other operand when one is NaN.

/// Defines each function as the `std` method with the `std` feature (the platform's
/// math library, `sqrt` as an instruction) and as the `libm` function without it.
macro_rules! elementary {
    ($($name:ident($($arg:ident),+) = std $method:ident, libm $libm:ident;)+) => {$(
        #[inline]
        pub fn $name($($arg: f64),+) -> f64 {
            #[cfg(feature = "std")]
            {
                f64::$method($($arg),+)
            }
            #[cfg(not(feature = "std"))]
            {
                libm::$libm($($arg),+)
            }
        }
    )+};
}

elementary! {
    sin(x) = std sin, libm sin;
    cos(x) = std cos, libm cos;
    tan(x) = std tan, libm tan;
    atan(x) = std atan, libm atan;
    atan2(y, x) = std atan2, libm atan2;
    exp(x) = std exp, libm exp;
    ln(x) = std ln, libm log;
    sqrt(x) = std sqrt, libm sqrt;
    pow(x, y) = std powf, libm pow;
    tanh(x) = std tanh, libm tanh;
    abs(x) = std abs, libm fabs;
    min(a, b) = std min, libm fmin;
    max(a, b) = std max, libm fmax;
}

/// `-1`, `0` or `1` (`NaN` for `NaN`).
#[inline]
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x * 0.0
    }
}

/// `x^n`: `f64::powi` with `std`, [`powi_by_squaring`] without.
#[inline]
pub fn powi(x: f64, n: i32) -> f64 {
    #[cfg(feature = "std")]
    {
        f64::powi(x, n)
    }
    #[cfg(not(feature = "std"))]
    {
        powi_by_squaring(x, n)
    }
}

/// `x^n` by repeated squaring, as `f64::powi` (which needs `std`).
#[cfg(any(not(feature = "std"), test))]
#[inline]
fn powi_by_squaring(x: f64, n: i32) -> f64 {
    let mut base = if n < 0 { 1.0 / x } else { x };
    let mut exponent = n.unsigned_abs();
    let mut res = 1.0;
    while exponent > 0 {
        if exponent & 1 == 1 {
            res *= base;
        }
        base *= base;
        exponent >>= 1;
    }
    res
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powi_by_squaring_matches_std() {
        for n in -7..=9 {
            for x in [0.3, -1.7, 2.0, 10.0] {
                let expected = f64::powi(x, n);
                assert!(
                    (powi_by_squaring(x, n) - expected).abs() <= 1e-14 * expected.abs(),
                    "{x}^{n}"
                );
            }
        }
    }

    #[test]
    fn sign_is_zero_at_zero() {
        assert_eq!(sign(0.0), 0.0);
        assert_eq!(sign(-3.0), -1.0);
        assert!(sign(f64::NAN).is_nan());
    }
}
