//! A model's parameter struct as tools see it: named `f64` fields with units and doc
//! strings, read and set by name.

/// A model's parameter struct as the program sees it: named `f64` fields with units and
/// doc strings.
pub trait ParamSet: Clone + Default {
    /// Field names, in declaration order.
    const NAMES: &'static [&'static str];
    /// Units of the fields.
    const UNITS: &'static [&'static str];
    /// Doc strings of the fields (meaning and source).
    const DOCS: &'static [&'static str];
    /// The value of field `name`.
    fn get(&self, name: &str) -> Option<f64>;
    /// Sets field `name`; `false` if there is no such field.
    fn set(&mut self, name: &str, value: f64) -> bool;
}
