//! Numeric constants of the expression graph: exact rationals where they stay small,
//! IEEE doubles otherwise.
//!
//! Exactness matters for simplification (`x/2 + x/2` must collect to `x`, `(x^2)^(1/2)`
//! keeps the exponent `1/2` exact), so integer and rational arithmetic is done in `i64`
//! with overflow checks and falls back to `f64` when a value stops being exact.

use std::cmp::Ordering;
use std::fmt;

/// A constant: an exact rational `num/den` (den > 0, reduced) or a finite-or-not double.
#[derive(Clone, Copy, Debug)]
pub enum Num {
    /// Exact rational, always normalised: `den > 0`, `gcd(num, den) == 1`.
    Rational(i64, i64),
    /// A double that is not (known to be) a small rational.
    Float(f64),
}

fn gcd(mut a: i64, mut b: i64) -> i64 {
    while b != 0 {
        let r = a % b;
        a = b;
        b = r;
    }
    a.abs()
}

impl Num {
    /// The integer `n` as an exact constant.
    pub const fn int(n: i64) -> Num {
        Num::Rational(n, 1)
    }

    /// Exact `num/den`, reduced; a double if `den == 0` or reduction overflows.
    pub fn rational(num: i64, den: i64) -> Num {
        if den == 0 {
            return Num::Float(num as f64 / 0.0);
        }
        let g = gcd(num, den);
        let (mut n, mut d) = (num / g, den / g);
        if d < 0 {
            match (n.checked_neg(), d.checked_neg()) {
                (Some(nn), Some(dd)) => {
                    n = nn;
                    d = dd;
                }
                _ => return Num::Float(num as f64 / den as f64),
            }
        }
        Num::Rational(n, d)
    }

    /// A double, turned into an exact rational when it is an integer of modest size or a
    /// simple fraction (denominator up to 64 that round-trips exactly).
    pub fn from_f64(value: f64) -> Num {
        if value.is_finite() && value.fract() == 0.0 && value.abs() < 1e15 {
            return Num::int(value as i64);
        }
        if value.is_finite() && value.abs() < 1e12 {
            for den in 2..=64i64 {
                let num = value * den as f64;
                if num.fract() == 0.0 && (num / den as f64) == value {
                    return Num::rational(num as i64, den);
                }
            }
        }
        Num::Float(value)
    }

    /// The value as a double.
    pub fn to_f64(self) -> f64 {
        match self {
            Num::Rational(n, d) => n as f64 / d as f64,
            Num::Float(x) => x,
        }
    }

    /// `Some(n)` if the constant is the exact integer `n`.
    pub fn as_int(self) -> Option<i64> {
        match self {
            Num::Rational(n, 1) => Some(n),
            _ => None,
        }
    }

    pub fn is_zero(self) -> bool {
        self.to_f64() == 0.0
    }

    pub fn is_one(self) -> bool {
        matches!(self, Num::Rational(1, 1)) || matches!(self, Num::Float(x) if x == 1.0)
    }

    pub fn is_negative(self) -> bool {
        self.to_f64() < 0.0
    }

    pub fn is_exact(self) -> bool {
        matches!(self, Num::Rational(..))
    }

    /// `self + other` over the least common denominator, so that `x + x` stays exact
    /// exactly when `2 x` does.
    fn sum(self, other: Num) -> Num {
        if let (Num::Rational(a, b), Num::Rational(c, d)) = (self, other) {
            let g = gcd(b, d);
            let exact = a
                .checked_mul(d / g)
                .zip(c.checked_mul(b / g))
                .and_then(|(x, y)| x.checked_add(y))
                .zip((b / g).checked_mul(d));
            if let Some((n, den)) = exact {
                return Num::rational(n, den);
            }
        }
        Num::from_f64(self.to_f64() + other.to_f64())
    }

    fn product(self, other: Num) -> Num {
        if let (Num::Rational(a, b), Num::Rational(c, d)) = (self, other) {
            if let Some((n, den)) = a.checked_mul(c).zip(b.checked_mul(d)) {
                return Num::rational(n, den);
            }
        }
        Num::from_f64(self.to_f64() * other.to_f64())
    }

    fn negated(self) -> Num {
        match self {
            Num::Rational(n, d) => match n.checked_neg() {
                Some(nn) => Num::Rational(nn, d),
                None => Num::Float(-(n as f64) / d as f64),
            },
            Num::Float(x) => Num::Float(-x),
        }
    }

    /// `1/self`; a double for zero.
    pub fn recip(self) -> Num {
        match self {
            Num::Rational(n, d) if n != 0 => Num::rational(d, n),
            _ => Num::from_f64(1.0 / self.to_f64()),
        }
    }

    /// `self^exp` for an integer exponent, exact where the result stays in `i64`, and
    /// otherwise the double `powi` (`powf` beyond `i32`) rounds it to (a folded constant: generated code
    /// prints it, it does not compute it).
    pub fn powi(self, exp: i64) -> Num {
        if let Num::Rational(n, d) = self {
            if exp.unsigned_abs() <= 64 && (n != 0 || exp >= 0) {
                let e = exp.unsigned_abs() as u32;
                if let Some((pn, pd)) = n.checked_pow(e).zip(d.checked_pow(e)) {
                    return if exp >= 0 {
                        Num::rational(pn, pd)
                    } else {
                        Num::rational(pd, pn)
                    };
                }
            }
        }
        match i32::try_from(exp) {
            Ok(n) => Num::from_f64(self.to_f64().powi(n)),
            Err(_) => Num::from_f64(self.to_f64().powf(exp as f64)),
        }
    }

    /// Total order used to sort constants deterministically.
    pub fn total_cmp(&self, other: &Num) -> Ordering {
        self.to_f64().total_cmp(&other.to_f64())
    }

    /// Key for hashing and equality: exact rationals compare by value, floats by bits,
    /// except that every NaN is one constant (IEEE arithmetic picks an operand's sign and
    /// payload, so `nan_a + nan_b` and `nan_b + nan_a` differ in bits).
    fn key(self) -> (u8, i64, i64) {
        match self {
            Num::Rational(n, d) => (0, n, d),
            Num::Float(x) if x.is_nan() => (2, 0, 0),
            Num::Float(x) => (1, x.to_bits() as i64, 0),
        }
    }
}

impl std::ops::Add for Num {
    type Output = Num;
    fn add(self, other: Num) -> Num {
        self.sum(other)
    }
}

impl std::ops::Mul for Num {
    type Output = Num;
    fn mul(self, other: Num) -> Num {
        self.product(other)
    }
}

impl std::ops::Neg for Num {
    type Output = Num;
    fn neg(self) -> Num {
        self.negated()
    }
}

impl PartialEq for Num {
    fn eq(&self, other: &Num) -> bool {
        self.key() == other.key()
    }
}

impl Eq for Num {}

impl std::hash::Hash for Num {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.key().hash(state);
    }
}

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Num::Rational(n, 1) => write!(f, "{n}"),
            Num::Rational(n, d) => write!(f, "{n}/{d}"),
            Num::Float(x) => write!(f, "{x:?}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rationals_stay_exact_and_reduced() {
        let half = Num::rational(2, 4);
        assert_eq!(half, Num::Rational(1, 2));
        assert_eq!(half + half, Num::int(1));
        assert_eq!(Num::rational(3, -6), Num::Rational(-1, 2));
        assert_eq!(Num::rational(2, 3).powi(-2), Num::Rational(9, 4));
        assert_eq!(Num::from_f64(0.25), Num::Rational(1, 4));
        assert_eq!(Num::from_f64(3.0), Num::int(3));
        assert_eq!(Num::from_f64(0.1), Num::Rational(1, 10));
        assert!(matches!(Num::from_f64(std::f64::consts::PI), Num::Float(_)));
    }

    #[test]
    fn sums_use_the_least_common_denominator() {
        let tiny = Num::rational(1, 1 << 54);
        assert_eq!(tiny + tiny, Num::rational(1, 1 << 53));
        assert_eq!(tiny + tiny, Num::int(2) * tiny);
        let third = Num::rational(1, 3 << 40);
        assert_eq!(third + Num::rational(1, 6 << 40), Num::rational(1, 2 << 40));
    }

    #[test]
    fn every_nan_is_one_constant() {
        let nan = Num::from_f64((-1f64).ln());
        assert_eq!(nan, Num::from_f64(nan.to_f64().abs()));
        assert_eq!(nan, Num::Float(-f64::NAN));
    }

    #[test]
    fn overflow_falls_back_to_float() {
        let big = Num::int(i64::MAX);
        assert!(matches!(big * big, Num::Float(_)));
        assert_eq!((big + big).to_f64(), 2.0 * i64::MAX as f64);
    }
}
