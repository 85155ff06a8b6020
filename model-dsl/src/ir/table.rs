//! The declaration side of `table` items: the checks a table must pass before it is
//! used (numbers for breakpoints and values, strictly ascending breakpoints, as many
//! values as grid points, the axes its interpolation takes, units that parse), and the
//! parameters its values become. How a lookup is computed is [`crate::table`].

use super::{Decl, Extrapolation, Param, Table, Value};
use crate::diag::Diagnostic;
use crate::mechanics::constant_value;
use crate::units::Dim;

impl Table {
    /// The name of the parameter holding the value at grid point `index` (`damper_3`,
    /// `map_0_2`).
    pub fn value_name(&self, index: &[usize]) -> String {
        let mut name = self.decl.name.clone();
        for i in index {
            name.push_str(&format!("_{i}"));
        }
        name
    }

    /// The breakpoints of axis `axis` as numbers (0 where one is not a number, which
    /// [`Table::check`] reports).
    pub fn breakpoint_values(&self, axis: usize) -> Vec<f64> {
        self.axes[axis]
            .breakpoints
            .iter()
            .map(|b| constant_value(b).unwrap_or(0.0))
            .collect()
    }

    /// The grid index of every value, row-major (`[i]`, or `[i, j]` for 2-D), beside the
    /// value's expression.
    pub fn grid(&self) -> Vec<(Vec<usize>, &super::Expr)> {
        let two_d = self.axes.len() == 2;
        self.values
            .iter()
            .enumerate()
            .flat_map(|(i, row)| {
                row.iter().enumerate().map(move |(j, v)| {
                    let index = if two_d { vec![i, j] } else { vec![j] };
                    (index, v)
                })
            })
            .collect()
    }

    /// The parameters the values become: the table's unit, the declared value as the
    /// default, any finite value allowed.
    pub fn value_params(&self) -> Vec<Param> {
        self.grid()
            .into_iter()
            .map(|(index, value)| {
                let at: Vec<String> = index
                    .iter()
                    .zip(&self.axes)
                    .map(|(&i, axis)| {
                        let b = constant_value(&axis.breakpoints[i]).unwrap_or(0.0);
                        format!("{} = {b} {}", axis.name, axis.unit)
                    })
                    .collect();
                Param {
                    decl: Decl {
                        name: self.value_name(&index),
                        doc: format!("Table `{}` at {}.", self.decl.name, at.join(", ")),
                        span: value.span.or(self.values_span),
                        over: None,
                        refs: Vec::new(),
                    },
                    unit: self.result_unit.clone(),
                    default: Value::One(value.clone()),
                    range: None,
                    choices: Vec::new(),
                }
            })
            .collect()
    }

    /// Everything wrong with the declaration, each at the part concerned.
    pub fn check(&self) -> Vec<Diagnostic> {
        let name = &self.decl.name;
        let mut errors = Vec::new();
        if self.decl.over.is_some() {
            errors.push(
                Diagnostic::error(format!(
                    "table `{name}` cannot range over an index set; declare one table and \
                     call it with each member's argument"
                ))
                .at(self.decl.span),
            );
        }
        let wanted = self.method.axes();
        if self.axes.len() != wanted {
            errors.push(
                Diagnostic::error(format!(
                    "a `{}` table takes {wanted} argument{}, but `{name}` declares {}",
                    self.method.keyword(),
                    if wanted == 1 { "" } else { "s" },
                    self.axes.len()
                ))
                .at(self.decl.span),
            );
            return errors;
        }
        for (what, unit) in std::iter::once(("its values", &self.result_unit))
            .chain(self.axes.iter().map(|a| ("an argument", &a.unit)))
        {
            if let Err(e) = Dim::parse(unit) {
                errors.push(
                    Diagnostic::error(format!("unit of {what} of table `{name}`: {}", e.message))
                        .at(self.decl.span),
                );
            }
        }
        for axis in &self.axes {
            errors.extend(self.check_axis(axis));
        }
        // one segment continued both ways on every axis is a polynomial in the arguments,
        // not a table: its lookup would have no comparison to tie it to the table's unit
        let single = self.axes.iter().all(|a| {
            a.breakpoints.len() == 2 && a.ends == [Extrapolation::Linear, Extrapolation::Linear]
        });
        if single {
            errors.push(
                Diagnostic::error(format!(
                    "table `{name}` is one segment continued both ways, a polynomial of its \
                     arguments; write it as an expression, add a breakpoint, or `hold` an end"
                ))
                .at(self.decl.span),
            );
        }
        errors.extend(self.check_values());
        errors
    }

    fn check_axis(&self, axis: &super::TableAxis) -> Vec<Diagnostic> {
        let (name, arg) = (&self.decl.name, &axis.name);
        let mut errors = Vec::new();
        if axis.breakpoints.len() < 2 {
            errors.push(
                Diagnostic::error(format!(
                    "`{arg}` of table `{name}` needs at least 2 breakpoints, found {}",
                    axis.breakpoints.len()
                ))
                .at(axis.span),
            );
        }
        let mut previous: Option<f64> = None;
        for b in &axis.breakpoints {
            let Some(value) = constant_value(b).filter(|v| v.is_finite()) else {
                errors.push(
                    Diagnostic::error(format!(
                        "the breakpoints of `{arg}` in table `{name}` must be finite numbers"
                    ))
                    .at(b.span.or(axis.span)),
                );
                return errors;
            };
            if let Some(p) = previous.filter(|&p| value <= p) {
                errors.push(
                    Diagnostic::error(format!(
                        "the breakpoints of `{arg}` in table `{name}` must be strictly \
                         ascending: {value} follows {p}"
                    ))
                    .at(b.span.or(axis.span)),
                );
            }
            previous = Some(value);
        }
        errors
    }

    fn check_values(&self) -> Vec<Diagnostic> {
        let name = &self.decl.name;
        let mut errors = Vec::new();
        let counts: Vec<usize> = self.axes.iter().map(|a| a.breakpoints.len()).collect();
        let (rows, per_row) = match counts[..] {
            [n] => (1, n),
            [n, m] => (n, m),
            _ => return errors,
        };
        let shape = if rows == 1 {
            format!("{per_row} values, one per breakpoint")
        } else {
            format!(
                "{rows} rows (one per breakpoint of `{}`) of {per_row} values (one per \
                 breakpoint of `{}`)",
                self.axes[0].name, self.axes[1].name
            )
        };
        let bad_shape = self.values.len() != rows || self.values.iter().any(|r| r.len() != per_row);
        if bad_shape {
            let found = if self.values.len() == 1 {
                format!("{} values", self.values[0].len())
            } else {
                let lengths: Vec<String> =
                    self.values.iter().map(|r| r.len().to_string()).collect();
                format!(
                    "{} rows of [{}] values",
                    self.values.len(),
                    lengths.join(", ")
                )
            };
            errors.push(
                Diagnostic::error(format!("table `{name}` needs {shape}, found {found}"))
                    .at(self.values_span.or(self.decl.span)),
            );
        }
        for (_, value) in self.grid() {
            if constant_value(value).filter(|v| v.is_finite()).is_none() {
                errors.push(
                    Diagnostic::error(format!(
                        "the values of table `{name}` must be finite numbers"
                    ))
                    .at(value.span.or(self.values_span)),
                );
            }
        }
        errors
    }
}
