//! The allowed range of every HMMWV parameter, in one table: what a parameter file may
//! set. Masses, inertias, lengths, stiffnesses and guards must be positive; dampers,
//! roll-centre heights and optional terms may be zero; switches and friction reductions
//! lie in `[0, 1]`. A name not in the table only has to be finite.

use core::fmt;

/// An interval of allowed values; an open end excludes its bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamRange {
    /// Lower bound.
    pub min: f64,
    /// Whether the lower bound itself is excluded.
    pub min_open: bool,
    /// Upper bound.
    pub max: f64,
    /// Whether the upper bound itself is excluded.
    pub max_open: bool,
}

impl ParamRange {
    /// `(0, ∞)`.
    const POSITIVE: Self = Self {
        min: 0.0,
        min_open: true,
        max: f64::INFINITY,
        max_open: true,
    };
    /// `[0, ∞)`.
    const NON_NEGATIVE: Self = Self {
        min: 0.0,
        min_open: false,
        max: f64::INFINITY,
        max_open: true,
    };
    /// `[0, 1]`.
    const UNIT: Self = Self {
        min: 0.0,
        min_open: false,
        max: 1.0,
        max_open: false,
    };
    /// `(0, 1)`.
    const OPEN_UNIT: Self = Self {
        min: 0.0,
        min_open: true,
        max: 1.0,
        max_open: true,
    };
    /// Any finite value.
    const FINITE: Self = Self {
        min: f64::NEG_INFINITY,
        min_open: true,
        max: f64::INFINITY,
        max_open: true,
    };

    /// Whether `value` is finite and inside the range.
    pub fn contains(&self, value: f64) -> bool {
        let above = if self.min_open {
            value > self.min
        } else {
            value >= self.min
        };
        let below = if self.max_open {
            value < self.max
        } else {
            value <= self.max
        };
        value.is_finite() && above && below
    }
}

impl fmt::Display for ParamRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let open = if self.min_open { '(' } else { '[' };
        let close = if self.max_open { ')' } else { ']' };
        write!(f, "{open}{}, {}{close}", self.min, self.max)
    }
}

/// The allowed range of each HMMWV parameter, by name.
pub const PARAM_RANGES: &[(&str, ParamRange)] = &[
    ("ms", ParamRange::POSITIVE),
    ("muf", ParamRange::POSITIVE),
    ("mur", ParamRange::POSITIVE),
    ("ixx", ParamRange::POSITIVE),
    ("iyy", ParamRange::POSITIVE),
    ("izz", ParamRange::POSITIVE),
    ("a", ParamRange::POSITIVE),
    ("b", ParamRange::POSITIVE),
    ("tf", ParamRange::POSITIVE),
    ("tr", ParamRange::POSITIVE),
    ("hs", ParamRange::POSITIVE),
    ("hrcf", ParamRange::NON_NEGATIVE),
    ("hrcr", ParamRange::NON_NEGATIVE),
    ("ksf", ParamRange::POSITIVE),
    ("ksr", ParamRange::POSITIVE),
    ("csf", ParamRange::NON_NEGATIVE),
    ("csr", ParamRange::NON_NEGATIVE),
    ("karb", ParamRange::NON_NEGATIVE),
    ("kt", ParamRange::POSITIVE),
    ("re", ParamRange::POSITIVE),
    ("iw", ParamRange::POSITIVE),
    ("steering_ratio", ParamRange::POSITIVE),
    ("g", ParamRange::POSITIVE),
    ("roll_gravity", ParamRange::UNIT),
    ("link_forces", ParamRange::UNIT),
    ("frr", ParamRange::NON_NEGATIVE),
    ("drag", ParamRange::NON_NEGATIVE),
    ("calspan_a0", ParamRange::NON_NEGATIVE),
    ("calspan_a1", ParamRange::NON_NEGATIVE),
    ("calspan_a2", ParamRange::POSITIVE),
    ("calspan_cs_fz", ParamRange::POSITIVE),
    ("mu0", ParamRange::POSITIVE),
    ("calspan_c1", ParamRange::NON_NEGATIVE),
    ("calspan_c2", ParamRange::NON_NEGATIVE),
    ("calspan_c3", ParamRange::NON_NEGATIVE),
    ("calspan_c4", ParamRange::NON_NEGATIVE),
    ("calspan_kmu", ParamRange::UNIT),
    ("slip_max", ParamRange::OPEN_UNIT),
    ("speed_guard", ParamRange::POSITIVE),
    ("force_guard", ParamRange::POSITIVE),
    ("spin_guard", ParamRange::POSITIVE),
];

/// The allowed range of parameter `name`: its row of [`PARAM_RANGES`], or any finite
/// value.
pub fn range_of(name: &str) -> ParamRange {
    PARAM_RANGES
        .iter()
        .find(|(row, _)| *row == name)
        .map_or(ParamRange::FINITE, |(_, range)| *range)
}
