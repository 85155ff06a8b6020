//! The tire laws and coefficient sets a user can choose (reference §3): the Calspan law
//! with the HMMWV set (the default), Calspan with the thesis' passenger-car set, and the
//! Dugoff law with the HMMWV cornering and slip stiffnesses. A choice is a set of
//! parameter values, so it also works through a parameter file.

use super::ParamSet;
use crate::meta::ParamError;

/// A tire law and its coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "std", derive(clap::ValueEnum))]
pub enum TireChoice {
    /// Calspan, HMMWV set fitted to the Chrono/SBEL HMMWV tire data (§3.1) [default].
    CalspanHmmwv,
    /// Calspan, the Ahmad/Hudha passenger-car set the thesis most likely used (§3.1).
    CalspanThesis,
    /// Dugoff with the HMMWV C_α(F_z) and C_s(F_z) (§3.2).
    Dugoff,
}

/// Calspan coefficients of the HMMWV set: A0 [N/rad], A1 [1/rad], A2 [N], CS/FZ.
const HMMWV_SET: [(&str, f64); 4] = [
    ("calspan_a0", 0.0),
    ("calspan_a1", 6.39),
    ("calspan_a2", 123_800.0),
    ("calspan_cs_fz", 18.6),
];

/// The thesis set: 914.02 lb/rad and 2028.24 lb in newtons (× 4.448).
const THESIS_SET: [(&str, f64); 4] = [
    ("calspan_a0", 4066.0),
    ("calspan_a1", 12.9),
    ("calspan_a2", 9022.0),
    ("calspan_cs_fz", 18.7),
];

impl TireChoice {
    /// Sets the tire law and its coefficients in `params` and returns what it set; an
    /// error if the model's parameter table refuses one of them (a variant with
    /// narrower ranges).
    pub fn apply<P: ParamSet>(
        self,
        params: &mut P,
    ) -> Result<[(&'static str, f64); 5], ParamError> {
        let values = self.values();
        for (name, value) in values {
            params.set(name, value)?;
        }
        Ok(values)
    }

    /// The parameter values of the choice: the tire law and its coefficients.
    pub fn values(self) -> [(&'static str, f64); 5] {
        let (law, set) = match self {
            TireChoice::CalspanHmmwv => (0.0, HMMWV_SET),
            TireChoice::CalspanThesis => (0.0, THESIS_SET),
            TireChoice::Dugoff => (1.0, HMMWV_SET),
        };
        let [a, b, c, d] = set;
        [("tire_law", law), a, b, c, d]
    }
}
