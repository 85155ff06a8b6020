//! Physical units: SI dimension vectors, unit strings, and a dimension check over the
//! expression DAG.
//!
//! A [`Dim`] holds integer exponents of the seven SI base units (kg, m, s, A, K, mol, cd)
//! and, separately, of the radian. Radians are dimensionless, so compatibility ignores
//! them: `m*rad` (an arc length `r θ`) may be added to `m`, and `N*m/rad * rad` is a
//! torque. They are kept so that units print the way an engineer writes them and so
//! that a length added to a pure angle is reported as mixing m and rad.
//!
//! [`dimension`] infers the unit of an expression from the units of its symbols,
//! bottom-up in id order. Its rules:
//! - a sum, `min`, `max`, `atan2`, the two sides of a comparison and the two branches of
//!   a select need compatible units; where they differ only in radians the radians are
//!   dropped (`rad + 1` is `1`);
//! - a product adds exponents, `x^(p/q)` scales them and needs them divisible by `q`;
//!   any other exponent needs a plain-number base and exponent;
//! - `sin`, `cos`, `tan` take an angle or a dimensionless number; `exp`, `ln`, `tanh`
//!   and `atan` take a plain number (no radians); `atan` and `atan2` give radians;
//!   `abs` keeps the unit and `sign` gives a plain number;
//! - constants are plain numbers, except that the constant 0 fits every unit, so that
//!   `select(v < 0, 0, f)` and `max(x, 0)` check.

use std::collections::HashMap;
use std::fmt;
use std::str::FromStr;

use crate::builtins::{self, UnitsRule};
use crate::diag::Diagnostic;
use crate::expr::{ExprId, Func1, Graph, Node, SymId};
use crate::num::Num;

/// Symbols of the SI base units, in the order of [`Dim`]'s exponents.
const BASE_SYMBOLS: [&str; 7] = ["kg", "m", "s", "A", "K", "mol", "cd"];

/// A physical dimension: exponents of kg, m, s, A, K, mol, cd, and of the radian.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Dim {
    base: [i32; 7],
    rad: i32,
}

impl Dim {
    /// A plain number.
    pub const ONE: Dim = Dim::of([0, 0, 0, 0, 0, 0, 0], 0);
    pub const KG: Dim = Dim::of([1, 0, 0, 0, 0, 0, 0], 0);
    pub const M: Dim = Dim::of([0, 1, 0, 0, 0, 0, 0], 0);
    pub const S: Dim = Dim::of([0, 0, 1, 0, 0, 0, 0], 0);
    pub const A: Dim = Dim::of([0, 0, 0, 1, 0, 0, 0], 0);
    pub const K: Dim = Dim::of([0, 0, 0, 0, 1, 0, 0], 0);
    pub const MOL: Dim = Dim::of([0, 0, 0, 0, 0, 1, 0], 0);
    pub const CD: Dim = Dim::of([0, 0, 0, 0, 0, 0, 1], 0);
    pub const RAD: Dim = Dim::of([0, 0, 0, 0, 0, 0, 0], 1);
    /// Newton, `kg*m/s^2`.
    pub const N: Dim = Dim::of([1, 1, -2, 0, 0, 0, 0], 0);
    /// Joule, `kg*m^2/s^2` (prints as `N*m`).
    pub const J: Dim = Dim::of([1, 2, -2, 0, 0, 0, 0], 0);
    /// Watt, `kg*m^2/s^3`.
    pub const W: Dim = Dim::of([1, 2, -3, 0, 0, 0, 0], 0);
    /// Pascal, `kg/(m*s^2)`.
    pub const PA: Dim = Dim::of([1, -1, -2, 0, 0, 0, 0], 0);
    /// Hertz, `1/s`.
    pub const HZ: Dim = Dim::of([0, 0, -1, 0, 0, 0, 0], 0);

    const fn of(base: [i32; 7], rad: i32) -> Dim {
        Dim { base, rad }
    }

    /// Parses a unit string: named units (`kg m s A K mol cd rad N J W Pa Hz`, and `1`)
    /// joined by `*` and `/`, with integer powers `^n` and parentheses, e.g. `N*s/m`,
    /// `kg*m^2`, `m/s^2`, `kg/(m*s^2)`.
    pub fn parse(text: &str) -> Result<Dim, Diagnostic> {
        let mut parser = UnitParser { text, pos: 0 };
        let dim = parser.product()?;
        parser.skip_spaces();
        if parser.pos < text.len() {
            return Err(parser.error("unexpected text"));
        }
        Ok(dim)
    }

    /// The unit of a product, `None` if an exponent overflows.
    pub fn checked_mul(self, other: Dim) -> Option<Dim> {
        self.combine(other, i32::checked_add)
    }

    /// The unit of a quotient, `None` if an exponent overflows.
    pub fn checked_div(self, other: Dim) -> Option<Dim> {
        self.combine(other, i32::checked_sub)
    }

    /// The unit of `x^(num/den)`: `None` if an exponent times `num` is not a multiple of
    /// `den` (`sqrt` of `m^3`) or overflows.
    pub fn checked_pow(self, num: i64, den: i64) -> Option<Dim> {
        let scale = |e: i32| -> Option<i32> {
            let scaled = i64::from(e).checked_mul(num)?;
            if den == 0 || scaled % den != 0 {
                return None;
            }
            i32::try_from(scaled / den).ok()
        };
        let mut base = [0; 7];
        for (out, &e) in base.iter_mut().zip(&self.base) {
            *out = scale(e)?;
        }
        Some(Dim::of(base, scale(self.rad)?))
    }

    /// Whether quantities of the two units may be added: equal up to radians.
    pub fn is_compatible(self, other: Dim) -> bool {
        self.base == other.base
    }

    /// Whether the unit is a plain number or an angle.
    pub fn is_dimensionless(self) -> bool {
        self.is_compatible(Dim::ONE)
    }

    fn combine(self, other: Dim, op: fn(i32, i32) -> Option<i32>) -> Option<Dim> {
        let mut base = [0; 7];
        for (out, (&a, &b)) in base.iter_mut().zip(self.base.iter().zip(&other.base)) {
            *out = op(a, b)?;
        }
        Some(Dim::of(base, op(self.rad, other.rad)?))
    }

    /// The unit of a sum of compatible units: radians kept where both agree.
    fn merge(self, other: Dim) -> Dim {
        let rad = if self.rad == other.rad { self.rad } else { 0 };
        Dim::of(self.base, rad)
    }

    /// Every exponent as `(symbol, exponent)`, base units then `rad`.
    fn factors(self) -> impl Iterator<Item = (&'static str, i32)> {
        BASE_SYMBOLS
            .into_iter()
            .zip(self.base)
            .chain(std::iter::once(("rad", self.rad)))
    }

    /// A word for what the unit measures, for messages: "a length", "a force".
    fn quantity(self) -> Option<&'static str> {
        const QUANTITIES: &[(Dim, &str)] = &[
            (Dim::M, "a length"),
            (Dim::KG, "a mass"),
            (Dim::S, "a time"),
            (Dim::RAD, "an angle"),
            (Dim::N, "a force"),
            (Dim::J, "a torque or energy"),
            (Dim::W, "a power"),
            (Dim::PA, "a pressure"),
            (Dim::HZ, "a rate"),
            (Dim::of([0, 1, -1, 0, 0, 0, 0], 0), "a speed"),
            (Dim::of([0, 1, -2, 0, 0, 0, 0], 0), "an acceleration"),
            (Dim::of([0, 0, -1, 0, 0, 0, 0], 1), "an angular speed"),
            (Dim::of([1, 0, -2, 0, 0, 0, 0], 0), "a stiffness"),
            (Dim::of([1, 0, -1, 0, 0, 0, 0], 0), "a damping"),
            (Dim::of([1, 2, 0, 0, 0, 0, 0], 0), "an inertia"),
        ];
        QUANTITIES
            .iter()
            .find(|(dim, _)| *dim == self)
            .map(|&(_, word)| word)
    }
}

/// Prints the unit canonically: `1` for a plain number, otherwise factors in the order
/// kg, m, s, A, K, mol, cd, rad, with `N` factored out of units with `kg^1` and a
/// negative power of `s`, so that the usual suspension and tyre units read naturally
/// (`N/m`, `N*s/m`, `N*m/rad`; a joule prints as `N*m`, a watt as `N*m/s`).
impl fmt::Display for Dim {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let newton_like = self.base[0] == 1 && self.base[2] < 0;
        let (lead, rest) = match newton_like.then(|| self.checked_div(Dim::N)).flatten() {
            Some(rest) => (Some("N"), rest),
            None => (None, *self),
        };
        let power = |(symbol, e): (&str, i32)| match e.abs() {
            1 => symbol.to_owned(),
            n => format!("{symbol}^{n}"),
        };
        let numerator: Vec<String> = lead
            .map(str::to_owned)
            .into_iter()
            .chain(rest.factors().filter(|&(_, e)| e > 0).map(power))
            .collect();
        let denominator: Vec<String> = rest.factors().filter(|&(_, e)| e < 0).map(power).collect();
        if numerator.is_empty() {
            f.write_str("1")?;
        } else {
            f.write_str(&numerator.join("*"))?;
        }
        match denominator.len() {
            0 => Ok(()),
            1 => write!(f, "/{}", denominator[0]),
            _ => write!(f, "/({})", denominator.join("*")),
        }
    }
}

impl FromStr for Dim {
    type Err = Diagnostic;

    fn from_str(text: &str) -> Result<Dim, Diagnostic> {
        Dim::parse(text)
    }
}

/// The unit named `name`, if it is one [`Dim::parse`] knows.
fn named_unit(name: &str) -> Option<Dim> {
    let dim = match name {
        "1" => Dim::ONE,
        "kg" => Dim::KG,
        "m" => Dim::M,
        "s" => Dim::S,
        "A" => Dim::A,
        "K" => Dim::K,
        "mol" => Dim::MOL,
        "cd" => Dim::CD,
        "rad" => Dim::RAD,
        "N" => Dim::N,
        "J" => Dim::J,
        "W" => Dim::W,
        "Pa" => Dim::PA,
        "Hz" => Dim::HZ,
        _ => return None,
    };
    Some(dim)
}

/// Recursive-descent parser of unit strings: `product = power (('*' | '/') power)*`,
/// `power = atom ('^' integer)?`, `atom = name | '(' product ')'`.
struct UnitParser<'a> {
    text: &'a str,
    pos: usize,
}

impl<'a> UnitParser<'a> {
    fn product(&mut self) -> Result<Dim, Diagnostic> {
        let mut dim = self.power()?;
        loop {
            self.skip_spaces();
            let divide = match self.peek() {
                Some('*') => false,
                Some('/') => true,
                _ => return Ok(dim),
            };
            self.pos += 1;
            let factor = self.power()?;
            let combined = if divide {
                dim.checked_div(factor)
            } else {
                dim.checked_mul(factor)
            };
            dim = combined.ok_or_else(|| self.error("exponent too large"))?;
        }
    }

    fn power(&mut self) -> Result<Dim, Diagnostic> {
        let atom = self.atom()?;
        self.skip_spaces();
        if self.peek() != Some('^') {
            return Ok(atom);
        }
        self.pos += 1;
        self.skip_spaces();
        let digits = self.take_while(|c| c == '-' || c.is_ascii_digit());
        let exponent: i64 = digits
            .parse()
            .map_err(|_| self.error("expected an integer exponent"))?;
        atom.checked_pow(exponent, 1)
            .ok_or_else(|| self.error("exponent too large"))
    }

    fn atom(&mut self) -> Result<Dim, Diagnostic> {
        self.skip_spaces();
        if self.peek() == Some('(') {
            self.pos += 1;
            let inner = self.product()?;
            self.skip_spaces();
            if self.peek() != Some(')') {
                return Err(self.error("expected `)`"));
            }
            self.pos += 1;
            return Ok(inner);
        }
        let start = self.pos;
        let name = self.take_while(|c| c.is_ascii_alphanumeric());
        named_unit(name).ok_or_else(|| {
            self.pos = start;
            if name.is_empty() {
                self.error("expected a unit")
            } else {
                self.error(&format!("unknown unit `{name}`"))
            }
        })
    }

    fn peek(&self) -> Option<char> {
        self.text[self.pos..].chars().next()
    }

    fn skip_spaces(&mut self) {
        self.take_while(char::is_whitespace);
    }

    fn take_while(&mut self, accept: impl Fn(char) -> bool) -> &'a str {
        let start = self.pos;
        let rest = &self.text[start..];
        let len = rest.find(|c| !accept(c)).unwrap_or(rest.len());
        self.pos += len;
        &self.text[start..start + len]
    }

    fn error(&self, what: &str) -> Diagnostic {
        Diagnostic::error(format!(
            "{what} at position {} of unit `{}` (write units like `N*s/m` or `kg*m^2`)",
            self.pos, self.text
        ))
    }
}

/// The unit of a node while checking. A number written without a unit (`0.05` in
/// `stretch - 0.05`, `0` in a vector) adopts the unit of what it is added to, compared
/// with or selected against, as in Modelica; in a product it is a plain number.
#[derive(Clone, Copy)]
enum Unit {
    Literal,
    Of(Dim),
}

impl Unit {
    fn dim(self) -> Dim {
        match self {
            Unit::Literal => Dim::ONE,
            Unit::Of(dim) => dim,
        }
    }
}

/// The unit of `expr`, given the units of its symbols; an error names the first
/// subexpression (in id order, so the innermost) whose units do not fit.
///
/// A number written without a unit fits every unit in sums, comparisons and branches;
/// an expression that is just a number is reported as a plain number.
pub fn dimension(
    graph: &Graph,
    expr: ExprId,
    dim_of: impl Fn(SymId) -> Option<Dim>,
) -> Result<Dim, Diagnostic> {
    dimension_with(graph, expr, dim_of, &HashMap::new())
}

/// [`dimension`], with the nodes of `fixed` taken to be in their given unit without
/// looking inside them (a table lookup, whose nodes are built in the table's units).
pub fn dimension_with(
    graph: &Graph,
    expr: ExprId,
    dim_of: impl Fn(SymId) -> Option<Dim>,
    fixed: &HashMap<ExprId, Dim>,
) -> Result<Dim, Diagnostic> {
    // the nodes reachable from `expr` without entering a fixed node
    let mut seen = vec![false; expr.index() + 1];
    let mut stack = vec![expr];
    while let Some(id) = stack.pop() {
        if std::mem::replace(&mut seen[id.index()], true) || fixed.contains_key(&id) {
            continue;
        }
        graph.for_each_child(id, |c| stack.push(c));
    }
    // Entries of unreachable nodes stay at the placeholder and are never read.
    let mut checker = Checker {
        graph,
        units: vec![Unit::Literal; expr.index() + 1],
    };
    for index in (0..=expr.index()).filter(|&i| seen[i]) {
        let id = ExprId(index as u32);
        checker.units[index] = match fixed.get(&id) {
            Some(&dim) => Unit::Of(dim),
            None => checker.node_unit(id, &dim_of)?,
        };
    }
    Ok(checker.units[expr.index()].dim())
}

/// The units found so far, indexed by node id.
struct Checker<'g> {
    graph: &'g Graph,
    units: Vec<Unit>,
}

impl Checker<'_> {
    fn node_unit(
        &self,
        id: ExprId,
        dim_of: &impl Fn(SymId) -> Option<Dim>,
    ) -> Result<Unit, Diagnostic> {
        match self.graph.node(id) {
            Node::Const(_) => Ok(Unit::Literal),
            Node::Sym(s) => dim_of(*s).map(Unit::Of).ok_or_else(|| {
                let name = &self.graph.symbol_info(*s).name;
                Diagnostic::error(format!("unknown unit of `{name}`"))
            }),
            Node::Add(terms) => self.sum(terms),
            Node::Mul(factors) => self.product(id, factors),
            Node::Pow(base, exponent) => self.power(id, *base, *exponent),
            Node::Fn1(func, x) => self.function(*func, *x),
            Node::Fn2(func, a, b) => {
                let common = self.common(&format!("cannot take {} of", func.name()), *a, *b)?;
                match builtins::of_fn2(*func).units {
                    UnitsRule::CompatibleToAngle => Ok(Unit::Of(Dim::RAD)),
                    _ => Ok(common),
                }
            }
            Node::Select(_, [lhs, rhs, then, otherwise]) => {
                self.common("cannot compare", *lhs, *rhs)?;
                self.common("cannot select between", *then, *otherwise)
            }
        }
    }

    fn sum(&self, terms: &[ExprId]) -> Result<Unit, Diagnostic> {
        let mut first: Option<(ExprId, Dim)> = None;
        let mut total = Unit::Literal;
        for &term in terms {
            let Unit::Of(dim) = self.units[term.index()] else {
                continue;
            };
            match first {
                None => first = Some((term, dim)),
                Some((lead, lead_dim)) if !lead_dim.is_compatible(dim) => {
                    return Err(self.mismatch("cannot add", lead, term));
                }
                Some(_) => {}
            }
            total = Unit::Of(match total {
                Unit::Literal => dim,
                Unit::Of(sum) => sum.merge(dim),
            });
        }
        Ok(total)
    }

    fn product(&self, id: ExprId, factors: &[ExprId]) -> Result<Unit, Diagnostic> {
        factors
            .iter()
            .try_fold(Dim::ONE, |dim, f| {
                dim.checked_mul(self.units[f.index()].dim())
            })
            .map(Unit::Of)
            .ok_or_else(|| self.overflow(id))
    }

    fn power(&self, id: ExprId, base: ExprId, exponent: ExprId) -> Result<Unit, Diagnostic> {
        let base_dim = self.units[base.index()].dim();
        if let Some(Num::Rational(num, den)) = self.graph.as_const(exponent) {
            return match base_dim.checked_pow(num, den) {
                Some(dim) => Ok(Unit::Of(dim)),
                None if den == 1 => Err(self.overflow(id)),
                None => Err(Diagnostic::error(format!(
                    "cannot raise `{}` ({base_dim}) to the power {num}/{den}: \
                     its unit has no exact root of order {den}",
                    display(self.graph, base)
                ))),
            };
        }
        for (part, role) in [(base, "base"), (exponent, "exponent")] {
            let dim = self.units[part.index()].dim();
            if !dim.is_dimensionless() {
                return Err(Diagnostic::error(format!(
                    "the {role} `{}` of `{}` is {} ({dim}); a power with a variable or \
                     irrational exponent needs a plain-number base and exponent",
                    display(self.graph, part),
                    display(self.graph, id),
                    describe(dim),
                )));
            }
        }
        Ok(Unit::Of(Dim::ONE))
    }

    fn function(&self, func: Func1, x: ExprId) -> Result<Unit, Diagnostic> {
        let dim = self.units[x.index()].dim();
        let rule = builtins::of_fn1(func).units;
        let unmet = match rule {
            UnitsRule::AngleToPlain => {
                (!dim.is_dimensionless()).then_some("an angle or a plain number")
            }
            // radians are a plain number in SI: `tanh(c α / F)` with `c` in N/rad is fine
            UnitsRule::PlainToPlain | UnitsRule::PlainToAngle => {
                (!dim.is_dimensionless()).then_some("a plain number")
            }
            _ => None,
        };
        if let Some(wanted) = unmet {
            return Err(Diagnostic::error(format!(
                "{} of {} `{}` ({dim}): the argument must be {wanted}",
                func.name(),
                describe(dim),
                display(self.graph, x),
            )));
        }
        let result = match rule {
            UnitsRule::Same => dim,
            UnitsRule::PlainToAngle => Dim::RAD,
            _ => Dim::ONE,
        };
        Ok(Unit::Of(result))
    }

    /// The common unit of two operands that must be compatible.
    fn common(&self, what: &str, a: ExprId, b: ExprId) -> Result<Unit, Diagnostic> {
        match (self.units[a.index()], self.units[b.index()]) {
            (Unit::Literal, other) | (other, Unit::Literal) => Ok(other),
            (Unit::Of(x), Unit::Of(y)) if x.is_compatible(y) => Ok(Unit::Of(x.merge(y))),
            _ => Err(self.mismatch(what, a, b)),
        }
    }

    fn mismatch(&self, what: &str, a: ExprId, b: ExprId) -> Diagnostic {
        let (da, db) = (self.units[a.index()].dim(), self.units[b.index()].dim());
        Diagnostic::error(format!(
            "{what} `{}` ({da}) and `{}` ({db}): the expression mixes {da} and {db}",
            display(self.graph, a),
            display(self.graph, b),
        ))
    }

    fn overflow(&self, id: ExprId) -> Diagnostic {
        Diagnostic::error(format!(
            "the unit of `{}` has an exponent too large to represent",
            display(self.graph, id)
        ))
    }
}

/// "a length" for a known kind of quantity, otherwise "a quantity".
fn describe(dim: Dim) -> &'static str {
    dim.quantity().unwrap_or("a quantity")
}

/// Longest text [`display`] produces before eliding the rest.
const DISPLAY_LIMIT: usize = 80;

/// Compact infix text of an expression for messages, e.g. `zs - l*phi`, cut after about
/// 80 characters with `...`. Shared subexpressions are printed at every use; the limit
/// also bounds the work (and the recursion depth) on large DAGs.
pub fn display(graph: &Graph, expr: ExprId) -> String {
    let mut printer = Printer {
        graph,
        out: String::new(),
    };
    printer.expr(expr, Prec::Sum);
    if printer.out.len() > DISPLAY_LIMIT {
        let mut cut = DISPLAY_LIMIT;
        while !printer.out.is_char_boundary(cut) {
            cut -= 1;
        }
        printer.out.truncate(cut);
        printer.out.push_str("...");
    }
    printer.out
}

/// Binding strength of printed operators, weakest first.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
    Power,
    Atom,
}

struct Printer<'g> {
    graph: &'g Graph,
    out: String,
}

impl Printer<'_> {
    fn full(&self) -> bool {
        self.out.len() > DISPLAY_LIMIT
    }

    /// Prints `id`, in parentheses if it binds more weakly than `min`.
    fn expr(&mut self, id: ExprId, min: Prec) {
        if self.full() {
            return;
        }
        let parens = self.prec(id) < min;
        if parens {
            self.out.push('(');
        }
        match self.graph.node(id) {
            Node::Const(c) => self.out.push_str(&c.to_string()),
            Node::Sym(s) => self.out.push_str(&self.graph.symbol_info(*s).name),
            Node::Add(terms) => self.sum(terms),
            Node::Mul(factors) => self.product(factors, false),
            Node::Pow(base, exponent) => self.power(*base, *exponent),
            Node::Fn1(func, x) => self.call(func.name(), &[*x]),
            Node::Fn2(func, a, b) => self.call(func.name(), &[*a, *b]),
            Node::Select(cmp, [lhs, rhs, then, otherwise]) => {
                self.out.push_str("select(");
                self.expr(*lhs, Prec::Product);
                self.out.push_str(&format!(" {} ", cmp.symbol()));
                self.expr(*rhs, Prec::Product);
                self.out.push_str(", ");
                self.expr(*then, Prec::Sum);
                self.out.push_str(", ");
                self.expr(*otherwise, Prec::Sum);
                self.out.push(')');
            }
        }
        if parens {
            self.out.push(')');
        }
    }

    fn prec(&self, id: ExprId) -> Prec {
        match self.graph.node(id) {
            Node::Const(c) if c.is_negative() => Prec::Sum,
            Node::Const(Num::Rational(_, den)) if *den != 1 => Prec::Product,
            Node::Add(_) => Prec::Sum,
            Node::Mul(_) if self.is_negative_term(id) => Prec::Sum,
            Node::Mul(_) => Prec::Product,
            Node::Pow(_, exponent) => match self.graph.as_const(*exponent) {
                Some(e) if e == Num::rational(1, 2) => Prec::Atom,
                Some(e) if e.is_negative() => Prec::Product,
                _ => Prec::Power,
            },
            _ => Prec::Atom,
        }
    }

    /// Whether a term prints with a leading minus (a negative coefficient).
    fn is_negative_term(&self, id: ExprId) -> bool {
        match self.graph.node(id) {
            Node::Const(c) => c.is_negative(),
            Node::Mul(factors) => factors
                .iter()
                .any(|&f| self.graph.as_const(f).is_some_and(Num::is_negative)),
            _ => false,
        }
    }

    fn sum(&mut self, terms: &[ExprId]) {
        for (i, &term) in terms.iter().enumerate() {
            let negative = self.is_negative_term(term);
            if i == 0 {
                self.expr(term, Prec::Sum);
                continue;
            }
            self.out.push_str(if negative { " - " } else { " + " });
            match (negative, self.graph.node(term)) {
                (true, Node::Mul(factors)) => self.product(factors, true),
                (true, Node::Const(c)) => self.out.push_str(&(-*c).to_string()),
                _ => self.expr(term, Prec::Sum),
            }
        }
    }

    /// Prints a product as `coefficient*numerator/denominator`; `negate` drops the sign
    /// of a negative coefficient (the caller printed ` - `).
    fn product(&mut self, factors: &[ExprId], negate: bool) {
        let mut coefficient = Num::int(1);
        let mut numerator: Vec<(ExprId, Option<Num>)> = Vec::new();
        let mut denominator: Vec<(ExprId, Option<Num>)> = Vec::new();
        for &factor in factors {
            match self.graph.node(factor) {
                Node::Const(c) => coefficient = *c,
                Node::Pow(base, exponent) => match self.graph.as_const(*exponent) {
                    Some(e) if e.is_negative() => denominator.push((*base, Some(-e))),
                    _ => numerator.push((factor, None)),
                },
                _ => numerator.push((factor, None)),
            }
        }
        if coefficient.is_negative() {
            coefficient = -coefficient;
            if !negate {
                self.out.push('-');
            }
        }
        let (top, bottom) = match coefficient {
            Num::Rational(n, d) => (Num::int(n), Num::int(d)),
            float => (float, Num::int(1)),
        };
        let top_text = (!top.is_one()).then(|| top.to_string());
        let bottom_text = (!bottom.is_one()).then(|| bottom.to_string());
        self.factors(top_text, &numerator, true);
        if bottom_text.is_some() || !denominator.is_empty() {
            self.out.push('/');
            let grouped = usize::from(bottom_text.is_some()) + denominator.len() > 1;
            if grouped {
                self.out.push('(');
            }
            self.factors(bottom_text, &denominator, false);
            if grouped {
                self.out.push(')');
            }
        }
    }

    /// Prints `number*f1*f2...`, each factor a node or `base^exponent`; `1` if empty and
    /// `one_if_empty`.
    fn factors(
        &mut self,
        number: Option<String>,
        factors: &[(ExprId, Option<Num>)],
        one_if_empty: bool,
    ) {
        let mut first = true;
        if let Some(text) = number {
            self.out.push_str(&text);
            first = false;
        }
        for &(id, exponent) in factors {
            if !first {
                self.out.push('*');
            }
            first = false;
            match exponent {
                Some(e) => self.const_power(id, e),
                None => self.expr(id, Prec::Power),
            }
        }
        if first && one_if_empty {
            self.out.push('1');
        }
    }

    fn power(&mut self, base: ExprId, exponent: ExprId) {
        match self.graph.as_const(exponent) {
            Some(e) if e.is_negative() => {
                self.out.push_str("1/");
                self.const_power(base, -e);
            }
            Some(e) => self.const_power(base, e),
            None => {
                self.expr(base, Prec::Atom);
                self.out.push('^');
                self.expr(exponent, Prec::Atom);
            }
        }
    }

    /// `base^e` for a positive constant `e`: `sqrt(base)` for 1/2, `base` for 1.
    fn const_power(&mut self, base: ExprId, e: Num) {
        if e == Num::rational(1, 2) {
            return self.call("sqrt", &[base]);
        }
        self.expr(base, Prec::Atom);
        match e {
            _ if e.is_one() => {}
            Num::Rational(_, 1) => self.out.push_str(&format!("^{e}")),
            _ => self.out.push_str(&format!("^({e})")),
        }
    }

    fn call(&mut self, name: &str, args: &[ExprId]) {
        self.out.push_str(name);
        self.out.push('(');
        for (i, &arg) in args.iter().enumerate() {
            if i > 0 {
                self.out.push_str(", ");
            }
            self.expr(arg, Prec::Sum);
        }
        self.out.push(')');
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{Cmp, SymKind};

    fn unit(text: &str) -> Dim {
        Dim::parse(text).unwrap()
    }

    /// A graph whose symbols have units: `(name, unit)` pairs.
    struct Units {
        graph: Graph,
        dims: Vec<Dim>,
    }

    impl Units {
        fn new(symbols: &[(&str, &str)]) -> Units {
            let mut graph = Graph::new();
            let dims = symbols
                .iter()
                .map(|&(name, text)| {
                    graph.symbol(name, SymKind::Param);
                    unit(text)
                })
                .collect();
            Units { graph, dims }
        }

        fn sym(&mut self, name: &str) -> ExprId {
            let id = self.graph.find_symbol(name).unwrap();
            self.graph.sym(id)
        }

        fn check(&self, expr: ExprId) -> Result<Dim, Diagnostic> {
            dimension(&self.graph, expr, |s| self.dims.get(s.index()).copied())
        }

        fn error(&self, expr: ExprId) -> String {
            self.check(expr).unwrap_err().message
        }
    }

    #[test]
    fn parses_base_derived_and_compound_units() {
        assert_eq!(unit("kg"), Dim::KG);
        assert_eq!(unit("1"), Dim::ONE);
        assert_eq!(unit("N"), unit("kg*m/s^2"));
        assert_eq!(unit("N/m"), unit("kg/s^2"));
        assert_eq!(unit("N*s/m"), unit("kg/s"));
        assert_eq!(unit("kg*m^2"), unit("kg * m * m"));
        assert_eq!(unit("N*m/rad"), unit("kg*m^2*rad^-1/s^2"));
        assert_eq!(unit("m/s^2"), unit("m*s^-2"));
        assert_eq!(unit("rad/s"), unit("rad*Hz"));
        assert_eq!(unit("J"), unit("N*m"));
        assert_eq!(unit("W"), unit("J/s"));
        assert_eq!(unit("Pa"), unit("N/(m*m)"));
        assert_eq!(unit("1/s"), Dim::HZ);
        assert_eq!(unit("m/s/s"), unit("m/s^2"));
    }

    #[test]
    fn rejects_malformed_units_with_the_position() {
        let message = |text: &str| Dim::parse(text).unwrap_err().message;
        assert!(message("N*furlong").contains("unknown unit `furlong` at position 2"));
        assert!(message("m^x").contains("integer exponent"));
        assert!(message("(m").contains("expected `)`"));
        assert!(message("m/").contains("expected a unit"));
        assert!(message("m s").contains("unexpected text"));
        assert!(message("m^4000000000").contains("exponent"));
    }

    #[test]
    fn prints_readable_stable_units_that_parse_back() {
        let cases = [
            ("1", "1"),
            ("kg", "kg"),
            ("m/s^2", "m/s^2"),
            ("rad/s", "rad/s"),
            ("kg*m^2", "kg*m^2"),
            ("N", "N"),
            ("N/m", "N/m"),
            ("N*s/m", "N*s/m"),
            ("N*m", "N*m"),
            ("J", "N*m"),
            ("N*m/rad", "N*m/rad"),
            ("N*m*s/rad", "N*m*s/rad"),
            ("W", "N*m/s"),
            ("Pa", "N/m^2"),
            ("Hz", "1/s"),
            ("m*rad", "m*rad"),
            ("1/(m*rad)", "1/(m*rad)"),
            ("kg^2", "kg^2"),
        ];
        for (text, printed) in cases {
            let dim = unit(text);
            assert_eq!(dim.to_string(), printed, "{text}");
            assert_eq!(unit(printed), dim, "{printed} parses back");
        }
    }

    #[test]
    fn adding_a_force_to_a_length_names_both_sides() {
        let mut u = Units::new(&[("x", "m"), ("f", "N")]);
        let (x, f) = (u.sym("x"), u.sym("f"));
        let sum = u.graph.add2(x, f);
        assert_eq!(
            u.error(sum),
            "cannot add `x` (m) and `f` (N): the expression mixes m and N"
        );
    }

    #[test]
    fn a_length_minus_an_angle_mixes_m_and_rad() {
        let mut u = Units::new(&[("zs", "m"), ("phi", "rad")]);
        let (zs, phi) = (u.sym("zs"), u.sym("phi"));
        let diff = u.graph.sub(zs, phi);
        let message = u.error(diff);
        assert!(
            message.starts_with("cannot add `zs` (m) and `-phi` (rad)"),
            "{message}"
        );
        assert!(message.contains("mixes m and rad"), "{message}");
    }

    #[test]
    fn an_arc_length_adds_to_a_length() {
        let mut u = Units::new(&[("r", "m"), ("theta", "rad"), ("x", "m")]);
        let (r, theta, x) = (u.sym("r"), u.sym("theta"), u.sym("x"));
        let arc = u.graph.mul2(r, theta);
        assert_eq!(u.check(arc), Ok(unit("m*rad")));
        let sum = u.graph.add2(arc, x);
        assert_eq!(u.check(sum), Ok(Dim::M));
        let twice = u.graph.add2(arc, arc);
        assert_eq!(u.check(twice), Ok(unit("m*rad")), "equal radians are kept");
    }

    #[test]
    fn torsional_stiffness_times_angle_is_a_torque() {
        let mut u = Units::new(&[("k", "N*m/rad"), ("phi", "rad")]);
        let (k, phi) = (u.sym("k"), u.sym("phi"));
        let torque = u.graph.mul2(k, phi);
        assert_eq!(u.check(torque), Ok(unit("N*m")));
    }

    #[test]
    fn sine_of_a_length_is_an_error_and_of_an_angle_is_not() {
        let mut u = Units::new(&[("x", "m"), ("phi", "rad"), ("w", "rad/s"), ("t", "s")]);
        let (x, phi, w, t) = (u.sym("x"), u.sym("phi"), u.sym("w"), u.sym("t"));
        let sin_x = u.graph.sin(x);
        let message = u.error(sin_x);
        assert!(message.starts_with("sin of a length `x` (m)"), "{message}");
        let sin_phi = u.graph.sin(phi);
        assert_eq!(u.check(sin_phi), Ok(Dim::ONE));
        let wt = u.graph.mul2(w, t);
        let cos_wt = u.graph.cos(wt);
        assert_eq!(u.check(cos_wt), Ok(Dim::ONE));
    }

    #[test]
    fn exp_ln_tanh_atan_take_plain_numbers_and_radians() {
        let mut u = Units::new(&[("x", "m"), ("l", "m"), ("phi", "rad")]);
        let (x, l, phi) = (u.sym("x"), u.sym("l"), u.sym("phi"));
        let ratio = u.graph.div(x, l);
        for func in [Func1::Exp, Func1::Ln, Func1::Tanh, Func1::Atan] {
            let ok = u.graph.fn1(func, ratio);
            let want = if func == Func1::Atan {
                Dim::RAD
            } else {
                Dim::ONE
            };
            assert_eq!(u.check(ok), Ok(want), "{func:?}");
            // radians are a plain number in SI (`tanh(c α / F)` with `c` in N/rad)
            let of_angle = u.graph.fn1(func, phi);
            assert!(u.check(of_angle).is_ok(), "{func:?} of an angle");
            let of_length = u.graph.fn1(func, x);
            assert!(u.error(of_length).contains("of a length `x` (m)"));
        }
    }

    #[test]
    fn abs_keeps_the_unit_and_sign_drops_it() {
        let mut u = Units::new(&[("v", "m/s")]);
        let v = u.sym("v");
        let abs = u.graph.abs(v);
        assert_eq!(u.check(abs), Ok(unit("m/s")));
        let sign = u.graph.sign(v);
        assert_eq!(u.check(sign), Ok(Dim::ONE));
    }

    #[test]
    fn roots_need_divisible_exponents() {
        let mut u = Units::new(&[("a", "m^2"), ("v", "m^3"), ("k", "N/m"), ("m", "kg")]);
        let (a, v, k, m) = (u.sym("a"), u.sym("v"), u.sym("k"), u.sym("m"));
        let side = u.graph.sqrt(a);
        assert_eq!(u.check(side), Ok(Dim::M));
        let bad = u.graph.sqrt(v);
        assert_eq!(
            u.error(bad),
            "cannot raise `v` (m^3) to the power 1/2: its unit has no exact root of order 2"
        );
        let ratio = u.graph.div(k, m);
        let omega = u.graph.sqrt(ratio);
        assert_eq!(u.check(omega), Ok(Dim::HZ));
        let three_halves = u.graph.num(Num::rational(3, 2));
        let power = u.graph.pow(a, three_halves);
        assert_eq!(u.check(power), Ok(unit("m^3")));
        let inverse = u.graph.powi(v, -2);
        assert_eq!(u.check(inverse), Ok(unit("1/m^6")));
    }

    #[test]
    fn variable_exponents_need_plain_numbers() {
        let mut u = Units::new(&[("x", "m"), ("l", "m"), ("n", "1"), ("phi", "rad")]);
        let (x, l, n, phi) = (u.sym("x"), u.sym("l"), u.sym("n"), u.sym("phi"));
        let ratio = u.graph.div(x, l);
        let ok = u.graph.pow(ratio, n);
        assert_eq!(u.check(ok), Ok(Dim::ONE));
        let bad_base = u.graph.pow(x, n);
        let message = u.error(bad_base);
        assert!(
            message.starts_with("the base `x` of `x^n` is a length (m)"),
            "{message}"
        );
        let angle_exponent = u.graph.pow(n, phi);
        assert!(
            u.check(angle_exponent).is_ok(),
            "radians are a plain number"
        );
        let bad_exponent = u.graph.pow(n, l);
        let message = u.error(bad_exponent);
        assert!(
            message.starts_with("the exponent `l` of `n^l` is a length"),
            "{message}"
        );
        let pi = u.graph.constant(std::f64::consts::PI);
        let irrational = u.graph.pow(x, pi);
        assert!(u.error(irrational).starts_with("the base `x`"));
    }

    #[test]
    fn atan2_gives_an_angle_of_compatible_sides() {
        let mut u = Units::new(&[("y", "m"), ("x", "m"), ("t", "s")]);
        let (y, x, t) = (u.sym("y"), u.sym("x"), u.sym("t"));
        let angle = u.graph.atan2(y, x);
        assert_eq!(u.check(angle), Ok(Dim::RAD));
        let bad = u.graph.atan2(y, t);
        assert!(u
            .error(bad)
            .starts_with("cannot take atan2 of `y` (m) and `t` (s)"));
    }

    #[test]
    fn min_max_and_select_need_compatible_operands() {
        let mut u = Units::new(&[("f", "N"), ("g", "N"), ("x", "m"), ("v", "m/s")]);
        let (f, g, x, v) = (u.sym("f"), u.sym("g"), u.sym("x"), u.sym("v"));
        let low = u.graph.min(f, g);
        assert_eq!(u.check(low), Ok(Dim::N));
        let bad = u.graph.max(f, x);
        assert!(u.error(bad).starts_with("cannot take max of"));
        let zero = u.graph.int(0);
        let branch = u.graph.select(Cmp::Lt, v, zero, zero, f);
        assert_eq!(u.check(branch), Ok(Dim::N), "0 fits every unit");
        let clamp = u.graph.max(f, zero);
        assert_eq!(u.check(clamp), Ok(Dim::N));
        let bad_cmp = u.graph.select(Cmp::Lt, v, x, f, g);
        assert!(u
            .error(bad_cmp)
            .starts_with("cannot compare `v` (m/s) and `x` (m)"));
        let bad_branch = u.graph.select(Cmp::Lt, v, zero, f, x);
        assert!(u.error(bad_branch).starts_with("cannot select between"));
    }

    #[test]
    fn numbers_without_units_adopt_the_unit_of_their_sum() {
        let mut u = Units::new(&[("x", "m"), ("n", "1")]);
        let (x, n) = (u.sym("x"), u.sym("n"));
        let zero = u.graph.int(0);
        assert_eq!(u.graph.add2(x, zero), x);
        assert_eq!(u.check(zero), Ok(Dim::ONE));
        let one = u.graph.int(1);
        let shifted = u.graph.add2(n, one);
        assert_eq!(u.check(shifted), Ok(Dim::ONE));
        // Modelica's convention: `x - 0.05` reads as 0.05 in the unit of x
        let offset = u.graph.add2(x, one);
        assert_eq!(u.check(offset), Ok(Dim::M));
        // in a product a number is a plain number: 2 x is still a length
        let two = u.graph.int(2);
        let doubled = u.graph.mul2(two, x);
        assert_eq!(u.check(doubled), Ok(Dim::M));
        let bad = u.graph.add2(doubled, n);
        let message = u.error(bad);
        assert!(
            message.contains("mixes 1 and m") || message.contains("mixes m and 1"),
            "{message}"
        );
    }

    #[test]
    fn a_symbol_without_a_unit_is_reported() {
        let mut u = Units::new(&[("x", "m")]);
        let x = u.sym("x");
        let y = u.graph.symbol("y", SymKind::Input);
        let sum = u.graph.add2(x, y);
        assert_eq!(u.error(sum), "unknown unit of `y`");
    }

    #[test]
    fn the_innermost_mismatch_is_reported_on_a_deep_expression() {
        let mut u = Units::new(&[("x", "m"), ("t", "s")]);
        let (x, t) = (u.sym("x"), u.sym("t"));
        let mut expr = u.graph.add2(x, t);
        for _ in 0..100_000 {
            expr = u.graph.sin(expr);
        }
        assert!(u.error(expr).starts_with("cannot add `x` (m) and `t` (s)"));
    }

    #[test]
    fn display_prints_compact_infix() {
        let mut g = Graph::new();
        let x = g.symbol("x", SymKind::Coord);
        let y = g.symbol("y", SymKind::Coord);
        let two = g.int(2);
        let x2 = g.powi(x, 2);
        let twice_y = g.mul2(two, y);
        let sum = g.sub(x2, twice_y);
        assert_eq!(display(&g, sum), "x^2 - 2*y");
        let half = g.num(Num::rational(1, 2));
        let hx = g.mul2(half, x);
        let ratio = g.div(hx, y);
        assert_eq!(display(&g, ratio), "x/(2*y)");
        let root = g.sqrt(sum);
        let s = g.sin(root);
        assert_eq!(display(&g, s), "sin(sqrt(x^2 - 2*y))");
        let xy = g.add2(x, y);
        let p = g.powi(xy, -2);
        assert_eq!(display(&g, p), "1/(x + y)^2");
        let neg = g.neg(xy);
        assert_eq!(display(&g, neg), "-x - y");
        let m = g.mul2(neg, s);
        assert_eq!(display(&g, m), "sin(sqrt(x^2 - 2*y))*(-x - y)");
        let xy_product = g.mul2(x, y);
        let minus_xy = g.neg(xy_product);
        assert_eq!(display(&g, minus_xy), "-x*y");
        let shifted = g.add2(minus_xy, two);
        assert_eq!(display(&g, shifted), "2 - x*y");
        let exp = g.exp(minus_xy);
        assert_eq!(display(&g, exp), "exp(-x*y)");
        let e = g.pow(x, y);
        let prod = g.mul2(e, xy);
        assert_eq!(display(&g, prod), "(x + y)*x^y");
    }

    #[test]
    fn display_elides_long_expressions_cheaply() {
        let mut g = Graph::new();
        let mut e = g.symbol("x", SymKind::Coord);
        for _ in 0..200 {
            let s = g.sin(e);
            e = g.add2(s, e);
        }
        let text = display(&g, e);
        assert!(
            text.ends_with("...") && text.len() <= DISPLAY_LIMIT + 3,
            "{text}"
        );
    }
}
