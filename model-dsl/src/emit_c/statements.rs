//! A [`Schedule`] as C99 statements: the C twin of [`crate::codegen`], printing the same
//! [`Lowered`] form operation for operation, so the C performs what
//! [`Schedule::eval`] and the generated Rust perform, in the same order.
//!
//! - `const double tN = value;` per temporary;
//! - a block of selects (`Step::Branch`) as `double tA, tB;` then `if (lhs < rhs) {
//!   ..; tA = a1; tB = b1; } else { ..; tA = a2; tB = b2; }`, the temporaries of a side
//!   declared inside it;
//! - an inlined select as `(lhs < rhs ? then : otherwise)`;
//! - every compound operand parenthesised (`a - (2.0 * b)`), chains of one operator flat
//!   (`a + b - c` is `(a + b) - c` in C too);
//! - constants in the shortest digits that read back as the same `double`.
//!
//! Functions are called as the builtins table's C column says ([`CCall`]); the helpers
//! (`sign`, `min`, `max`, and `powi` for the lowering's integer powers) are `static`
//! functions of the generated source, named with the model's prefix, and the printer
//! records which ones it used ([`Helpers`]) so the source defines exactly those.

use std::collections::BTreeSet;
use std::fmt::Write;

use crate::builtins::CCall;
use crate::cse::{Branch, Lowered, Output, Schedule, SignedTerm, Step};
use crate::expr::{Cmp, SymId};

/// The helper functions a printed body calls (by their unprefixed names).
pub(crate) type Helpers = BTreeSet<&'static str>;

/// The statements computing `schedule`, each line indented by `indent` spaces: its body,
/// then `output(index, output, value)` per output (a whole statement; `value` is an
/// unparenthesised C expression). Helpers used are added to `helpers`.
pub(crate) fn statements(
    schedule: &Schedule,
    prefix: &str,
    indent: usize,
    symbol: impl Fn(SymId) -> String,
    output: impl Fn(usize, &Output, &str) -> String,
    helpers: &mut Helpers,
) -> String {
    let mut printer = Printer {
        schedule,
        prefix,
        symbol,
        helpers,
        text: String::new(),
    };
    printer.steps(schedule.body(), indent);
    for (index, out) in schedule.outputs().iter().enumerate() {
        let value = printer.expr(&out.value);
        let line = output(index, out, &value);
        printer.line(indent, &line);
    }
    printer.text
}

/// `value` as a C `double` constant that reads back as exactly `value` (`NAN` and
/// `INFINITY` from `<math.h>`; a negative value is `-` and the magnitude).
pub(crate) fn double_literal(value: f64) -> String {
    if value.is_nan() {
        return "NAN".to_owned();
    }
    let magnitude = if value.is_infinite() {
        "INFINITY".to_owned()
    } else {
        // `{:?}` is the shortest round-trip form: `0.3333333333333333`, `2.0`, `1e300`,
        // `1e-7`, each a valid C floating constant
        format!("{:?}", value.abs())
    };
    if value.is_sign_negative() {
        format!("-{magnitude}")
    } else {
        magnitude
    }
}

struct Printer<'a, F> {
    schedule: &'a Schedule,
    prefix: &'a str,
    symbol: F,
    helpers: &'a mut Helpers,
    text: String,
}

impl<F: Fn(SymId) -> String> Printer<'_, F> {
    fn line(&mut self, indent: usize, line: &str) {
        let _ = writeln!(self.text, "{:indent$}{line}", "");
    }

    fn temporary(&self, index: usize) -> &str {
        &self.schedule.temporaries()[index].name
    }

    fn steps(&mut self, steps: &[Step], indent: usize) {
        for step in steps {
            match step {
                Step::Let(i) => {
                    let value = self.expr(&self.schedule.temporaries()[*i].value);
                    let line = format!("const double {} = {value};", self.temporary(*i));
                    self.line(indent, &line);
                }
                Step::Branch(branch) => self.branch(branch, indent),
            }
        }
    }

    fn branch(&mut self, branch: &Branch, indent: usize) {
        let names: Vec<String> = branch
            .results
            .iter()
            .map(|r| self.temporary(r.temporary).to_owned())
            .collect();
        self.line(indent, &format!("double {};", names.join(", ")));
        let condition = format!(
            "{} {} {}",
            self.operand(&branch.lhs),
            comparison(branch.cmp),
            self.operand(&branch.rhs)
        );
        self.line(indent, &format!("if ({condition}) {{"));
        self.steps(&branch.then, indent + 4);
        for (name, result) in names.iter().zip(&branch.results) {
            let value = self.expr(&result.then);
            self.line(indent + 4, &format!("{name} = {value};"));
        }
        self.line(indent, "} else {");
        self.steps(&branch.otherwise, indent + 4);
        for (name, result) in names.iter().zip(&branch.results) {
            let value = self.expr(&result.otherwise);
            self.line(indent + 4, &format!("{name} = {value};"));
        }
        self.line(indent, "}");
    }

    fn helper(&mut self, name: &'static str) -> String {
        self.helpers.insert(name);
        format!("{}_{name}", self.prefix)
    }

    /// `value` as an expression, without outer parentheses.
    fn expr(&mut self, value: &Lowered) -> String {
        match value {
            Lowered::Const(c) => double_literal(c.to_f64()),
            Lowered::Sym(s) => (self.symbol)(*s),
            Lowered::Temp(i) => self.temporary(*i).to_owned(),
            Lowered::Neg(x) => format!("-{}", self.operand(x)),
            Lowered::Sum(terms) => self.sum(terms),
            Lowered::Product(factors) => {
                let factors: Vec<String> = factors.iter().map(|f| self.operand(f)).collect();
                factors.join(" * ")
            }
            Lowered::Recip(x) => format!("1.0 / {}", self.operand(x)),
            Lowered::Call(func, args) => {
                let name = match func.c_call() {
                    CCall::Math(name) => name.to_owned(),
                    CCall::Helper(name) => self.helper(name),
                    CCall::None => unreachable!("only functions are called"),
                };
                let args: Vec<String> = args.iter().map(|a| self.expr(a)).collect();
                format!("{name}({})", args.join(", "))
            }
            Lowered::Powi(x, n) => {
                let x = self.expr(x);
                format!("{}({x}, {n})", self.helper("powi"))
            }
            Lowered::Select(cmp, operands) => {
                let [lhs, rhs, then, otherwise] = &**operands;
                format!(
                    "{} {} {} ? {} : {}",
                    self.operand(lhs),
                    comparison(*cmp),
                    self.operand(rhs),
                    self.operand(then),
                    self.operand(otherwise)
                )
            }
        }
    }

    /// `value` as an operand of an operator: parenthesised unless atomic.
    fn operand(&mut self, value: &Lowered) -> String {
        let text = self.expr(value);
        if is_atomic(value) {
            text
        } else {
            format!("({text})")
        }
    }

    fn sum(&mut self, terms: &[SignedTerm]) -> String {
        let mut text = String::new();
        for (position, term) in terms.iter().enumerate() {
            let operand = self.operand(&term.value);
            match (position, term.negative) {
                (0, false) => text.push_str(&operand),
                (0, true) => {
                    text.push('-');
                    text.push_str(&operand);
                }
                (_, true) => {
                    text.push_str(" - ");
                    text.push_str(&operand);
                }
                (_, false) => {
                    text.push_str(" + ");
                    text.push_str(&operand);
                }
            }
        }
        text
    }
}

/// Whether `value` prints as one identifier, a non-negative constant or a call.
fn is_atomic(value: &Lowered) -> bool {
    match value {
        Lowered::Const(c) => !c.to_f64().is_sign_negative() || c.to_f64().is_nan(),
        Lowered::Sym(_) | Lowered::Temp(_) | Lowered::Call(..) | Lowered::Powi(..) => true,
        Lowered::Neg(_)
        | Lowered::Sum(_)
        | Lowered::Product(_)
        | Lowered::Recip(_)
        | Lowered::Select(..) => false,
    }
}

fn comparison(cmp: Cmp) -> &'static str {
    match cmp {
        Cmp::Lt => "<",
        Cmp::Le => "<=",
        Cmp::Gt => ">",
        Cmp::Ge => ">=",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_read_back_exactly() {
        for value in [0.1, 1.0 / 3.0, 2.0, 1e300, 5e-324, -0.25, 123456789.0] {
            let text = double_literal(value);
            assert_eq!(text.parse::<f64>().unwrap(), value, "{text}");
        }
        assert_eq!(double_literal(f64::NAN), "NAN");
        assert_eq!(double_literal(f64::NEG_INFINITY), "-INFINITY");
    }
}
