//! The road friction of the `road_mu` option: `MU` (a uniform road), `LEFT:RIGHT`
//! (split-μ) or a CSV file `distance_m,mu_left,mu_right` along X, each μ within the
//! range of the model's `mu0`.

use std::path::Path;

use super::options::{OptionName, Spelling};
use super::VehicleModel;
use crate::road::{FrictionTable, RoadFriction, SplitFriction, UniformFriction};

/// A road's friction that runs on several threads at once.
pub type SharedFriction = Box<dyn RoadFriction + Send + Sync>;

/// The road friction of `spec` for model `M`; a message naming the option (as
/// `spelling` names it) and what is wrong.
pub fn road_friction<M: VehicleModel>(
    spec: &str,
    spelling: Spelling,
) -> Result<SharedFriction, String> {
    let flag = spelling.name(OptionName::RoadMu);
    let range = M::PARAMS
        .iter()
        .find(|p| p.name == "mu0")
        .map_or((0.0, f64::INFINITY), |p| (p.range.min, p.range.max));
    let bad = |why: String| format!("{flag} `{spec}`: {why}");
    let mu = |text: &str| {
        let value: f64 = text.trim().parse().map_err(|_| {
            bad(format!(
                "`{text}` is not a number; give MU, LEFT:RIGHT or a CSV file"
            ))
        })?;
        if (range.0..=range.1).contains(&value) {
            Ok(value)
        } else {
            Err(bad(format!(
                "μ {value} is outside the allowed range [{}, {}]",
                range.0, range.1
            )))
        }
    };
    let looks_numeric = |text: &str| {
        text.trim()
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit() || c == '.' || c == '-')
    };
    if let Some((left, right)) = spec.split_once(':').filter(|(l, _)| looks_numeric(l)) {
        return Ok(Box::new(SplitFriction {
            left: mu(left)?,
            right: mu(right)?,
        }));
    }
    if looks_numeric(spec) {
        return Ok(Box::new(UniformFriction(mu(spec)?)));
    }
    let path = Path::new(spec);
    FrictionTable::from_csv_file(path, range)
        .map(|table| Box::new(table) as SharedFriction)
        .map_err(|error| format!("{flag} {}: {error}", path.display()))
}
