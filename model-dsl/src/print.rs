//! Printers of expressions for people: Rust-like infix text ([`to_text`]), LaTeX
//! ([`to_latex`]) and Markdown for a list of labelled equations ([`to_markdown`]).
//!
//! Both notations print the tree: a shared subexpression is written at each use, so the
//! text grows like [`Graph::tree_size`] (print a [`crate::cse::Schedule`] through
//! [`crate::codegen`] to see shared code once). Parentheses are the fewest that keep
//! the reading correct under the usual precedence (`^` over unary `-` over `*`, `/`
//! over `+`, `-`). Terms with negative coefficients are subtracted, factors with
//! negative constant exponents go below a fraction bar, `x^(1/2)` is a square root.
//! In the text, `^` is a power (Rust-like, but for reading, not for `rustc`).
//!
//! Nodes are rendered bottom-up in id order, so deep expressions cost no recursion, and
//! a node's text is dropped once its last parent is rendered. [`named_subexpressions`]
//! keeps the tree small where the model names its parts: each `let` value and `fn`
//! result becomes a symbol with a definition of its own.

use std::collections::HashMap;

use crate::expr::{Cmp, ExprId, Func1, Func2, Graph, Node, SymKind};
use crate::num::Num;

/// Longest decimal form (in characters) printed for an exact fraction such as `7/20`;
/// longer ones print as fractions.
const MAX_DECIMAL_LEN: usize = 8;

/// Coefficients with a smaller denominator print as fractions (`x / 2`, `3 * x / 4`),
/// others as decimals where short (`0.35 * x`).
const DECIMAL_COEFFICIENT_DENOMINATOR: i64 = 10;

/// `expr` as Rust-like infix text: `m * g - k * (z - z0)`, `x^2 / (2 * a)`, `sin(phi)`.
pub fn to_text(graph: &Graph, expr: ExprId) -> String {
    render(graph, expr, &Text)
}

/// `expr` as LaTeX math: `\frac{x^{2}}{2 a}`, `\sin\left(\phi\right)`, `z_{u,fl}`.
pub fn to_latex(graph: &Graph, expr: ExprId) -> String {
    render(graph, expr, &Latex)
}

/// `roots` with every subexpression that `names` names (the first name of a node wins;
/// not symbols and constants) replaced by a symbol of that name, and the definitions of the names the
/// result reads, each in terms of the earlier ones, in dependency order. A name given
/// to several different nodes (a `fn`'s local `let`, once per call) is numbered
/// (`lambda_1`, `lambda_2`, ...); a name taken by a symbol of the graph gets a `_def`
/// suffix. The rewrite goes through the canonical constructors, so it is for display.
pub fn named_subexpressions(
    graph: &mut Graph,
    roots: &[ExprId],
    names: &[(String, ExprId)],
) -> (Vec<ExprId>, Vec<(String, ExprId)>) {
    let reachable = graph.reachable(roots);
    let is_named = |graph: &Graph, e: ExprId| {
        e.index() < reachable.len()
            && reachable[e.index()]
            && !matches!(graph.node(e), Node::Const(_) | Node::Sym(_))
    };
    // the first name of a node wins
    let mut name_of: HashMap<ExprId, &str> = HashMap::new();
    for (name, e) in names.iter().rev() {
        if is_named(graph, *e) {
            name_of.insert(*e, name);
        }
    }
    let mut named: Vec<ExprId> = name_of.keys().copied().collect();
    named.sort();
    let mut uses: HashMap<&str, usize> = HashMap::new();
    for e in &named {
        *uses.entry(name_of[e]).or_insert(0) += 1;
    }
    let mut numbered: HashMap<&str, usize> = HashMap::new();
    let mut symbol_of: HashMap<ExprId, (String, ExprId)> = HashMap::new();
    for &e in &named {
        let base = name_of[&e];
        let mut display = match uses[base] {
            1 => base.to_owned(),
            _ => {
                let n = numbered.entry(base).or_insert(0);
                *n += 1;
                format!("{base}_{n}")
            }
        };
        if graph.find_symbol(&display).is_some() {
            display.push_str("_def");
        }
        let sym = graph.symbol_id(&display, SymKind::Intermediate);
        symbol_of.insert(e, (display, graph.sym(sym)));
    }
    // inner: a node with its children read through the names; outer: what a parent reads
    let mut inner: HashMap<ExprId, ExprId> = HashMap::new();
    let mut outer: HashMap<ExprId, ExprId> = HashMap::new();
    for id in graph.postorder(roots, |_| false) {
        let node = graph.node(id).clone();
        let rebuilt = graph.rebuild(&node, |c| outer[&c]);
        inner.insert(id, rebuilt);
        let read = symbol_of.get(&id).map_or(rebuilt, |(_, s)| *s);
        outer.insert(id, read);
    }
    let new_roots: Vec<ExprId> = roots.iter().map(|r| outer[r]).collect();
    // the definitions the roots read, directly or through other definitions
    let by_symbol: HashMap<ExprId, ExprId> = symbol_of.iter().map(|(&e, (_, s))| (*s, e)).collect();
    let mut wanted: Vec<ExprId> = Vec::new();
    let mut stack: Vec<ExprId> = new_roots.clone();
    let mut seen: std::collections::HashSet<ExprId> = std::collections::HashSet::new();
    while let Some(e) = stack.pop() {
        for id in graph.postorder(&[e], |_| false) {
            if let Some(&original) = by_symbol.get(&id) {
                if seen.insert(original) {
                    wanted.push(original);
                    stack.push(inner[&original]);
                }
            }
        }
    }
    wanted.sort();
    let definitions = wanted
        .into_iter()
        .map(|e| (symbol_of[&e].0.clone(), inner[&e]))
        .collect();
    (new_roots, definitions)
}

/// A labelled equation `lhs = rhs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Equation<'a> {
    pub label: &'a str,
    pub lhs: ExprId,
    pub rhs: ExprId,
}

/// Markdown showing each equation as its bold label followed by a `$$ lhs = rhs $$`
/// display block, separated by blank lines.
pub fn to_markdown(graph: &Graph, equations: &[Equation<'_>]) -> String {
    let blocks: Vec<String> = equations
        .iter()
        .map(|eq| {
            let lhs = to_latex(graph, eq.lhs);
            let rhs = to_latex(graph, eq.rhs);
            format!("**{}**\n\n$$\n{lhs} = {rhs}\n$$\n", eq.label)
        })
        .collect();
    blocks.join("\n")
}

/// How tightly a rendered expression binds: an operand binding looser than its operator
/// needs parentheses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Select,
    Sum,
    Product,
    Unary,
    Power,
    #[default]
    Atom,
}

#[derive(Clone, Debug, Default)]
struct Rendered {
    text: String,
    prec: Prec,
}

impl Rendered {
    fn new(text: impl Into<String>, prec: Prec) -> Rendered {
        Rendered {
            text: text.into(),
            prec,
        }
    }
}

/// What differs between the notations; the structure is shared in [`render`].
trait Notation {
    /// A non-negative constant.
    fn number(&self, value: Num) -> Rendered;
    fn symbol(&self, name: &str) -> String;
    /// `text` in parentheses.
    fn group(&self, text: &str) -> String;
    /// `numerator / denominator`, each a list of factors (possibly empty).
    fn fraction(&self, numerator: &[Rendered], denominator: &[Rendered]) -> Rendered;
    fn sqrt(&self, arg: &Rendered) -> Rendered;
    /// `base ^ exponent`, the base already parenthesised if needed.
    fn power(&self, base: &str, exponent: &Rendered) -> Rendered;
    fn call1(&self, func: Func1, arg: &Rendered) -> Rendered;
    fn call2(&self, func: Func2, a: &Rendered, b: &Rendered) -> Rendered;
    fn select(&self, cmp: Cmp, operands: [&Rendered; 4]) -> Rendered;

    /// `text` as an operand needing at least `prec`.
    fn operand(&self, rendered: &Rendered, prec: Prec) -> String {
        if rendered.prec < prec {
            self.group(&rendered.text)
        } else {
            rendered.text.clone()
        }
    }
}

/// Renders every node reachable from `root` in id order and returns the root's text.
/// A node's forms are dropped once its last parent is rendered, so memory stays in
/// proportion to the text being built.
fn render(graph: &Graph, root: ExprId, notation: &impl Notation) -> String {
    let reachable = graph.reachable(&[root]);
    let live: Vec<ExprId> = (0..=root.index())
        .filter(|&i| reachable[i])
        .map(|i| ExprId(i as u32))
        .collect();
    let mut pending_parents = vec![0u32; root.index() + 1];
    for &id in &live {
        graph.for_each_child(id, |child| pending_parents[child.index()] += 1);
    }
    let mut renderer = Renderer {
        graph,
        notation,
        forms: vec![Forms::default(); root.index() + 1],
    };
    for &id in &live {
        renderer.forms[id.index()] = renderer.node(id);
        graph.for_each_child(id, |child| {
            pending_parents[child.index()] -= 1;
            if pending_parents[child.index()] == 0 {
                renderer.forms[child.index()] = Forms::default();
            }
        });
    }
    renderer.forms.swap_remove(root.index()).plain.text
}

/// The renderings of one node its parents may need.
#[derive(Clone, Debug, Default)]
struct Forms {
    plain: Rendered,
    /// `-x` for a negative constant or a product with a negative coefficient: a sum
    /// subtracts `x`.
    negated: Option<Rendered>,
    /// `x^n` for a power `x^-n` with a constant exponent: a product divides by it.
    inverted: Option<Rendered>,
}

impl Forms {
    fn plain(plain: Rendered) -> Forms {
        Forms {
            plain,
            ..Forms::default()
        }
    }
}

struct Renderer<'a, N> {
    graph: &'a Graph,
    notation: &'a N,
    /// The forms of the rendered nodes still needed by a parent, by id.
    forms: Vec<Forms>,
}

impl<N: Notation> Renderer<'_, N> {
    fn get(&self, id: ExprId) -> &Rendered {
        &self.forms[id.index()].plain
    }

    fn node(&self, id: ExprId) -> Forms {
        let n = self.notation;
        match self.graph.node(id) {
            Node::Const(c) => Forms {
                plain: self.signed_number(*c),
                negated: c.is_negative().then(|| n.number(-*c)),
                inverted: None,
            },
            Node::Sym(s) => {
                let name = n.symbol(&self.graph.symbol_info(*s).name);
                Forms::plain(Rendered::new(name, Prec::Atom))
            }
            Node::Add(terms) => Forms::plain(self.sum(terms)),
            Node::Mul(factors) => Forms {
                plain: self.product(factors, false),
                negated: self
                    .coefficient(factors)
                    .is_negative()
                    .then(|| self.product(factors, true)),
                inverted: None,
            },
            Node::Pow(base, exponent) => self.power(*base, *exponent),
            Node::Fn1(f, x) => Forms::plain(n.call1(*f, self.get(*x))),
            Node::Fn2(f, a, b) => Forms::plain(n.call2(*f, self.get(*a), self.get(*b))),
            Node::Select(cmp, [l, r, t, e]) => {
                let operands = [self.get(*l), self.get(*r), self.get(*t), self.get(*e)];
                Forms::plain(n.select(*cmp, operands))
            }
        }
    }

    fn signed_number(&self, value: Num) -> Rendered {
        if value.is_negative() {
            self.negate(&self.notation.number(-value))
        } else {
            self.notation.number(value)
        }
    }

    /// `-body`; `-2 * x` reads as a product, `-(a + b)` and `-x` as negations.
    fn negate(&self, body: &Rendered) -> Rendered {
        let prec = match body.prec {
            Prec::Product => Prec::Product,
            _ => Prec::Unary,
        };
        let operand = self.notation.operand(body, Prec::Product);
        Rendered::new(format!("-{operand}"), prec)
    }

    /// Terms in operand order with negative ones subtracted, the first positive term
    /// moved to the front (`b - a` rather than `-a + b`).
    fn sum(&self, terms: &[ExprId]) -> Rendered {
        let mut signed: Vec<(bool, &Rendered)> = terms
            .iter()
            .map(|&t| {
                let forms = &self.forms[t.index()];
                match &forms.negated {
                    Some(magnitude) => (true, magnitude),
                    None => (false, &forms.plain),
                }
            })
            .collect();
        if let Some(first_positive) = signed.iter().position(|(negative, _)| !negative) {
            let term = signed.remove(first_positive);
            signed.insert(0, term);
        }
        let mut text = String::new();
        for (position, (negative, term)) in signed.iter().enumerate() {
            let sign = match (position, negative) {
                (0, false) => "",
                (0, true) => "-",
                (_, false) => " + ",
                (_, true) => " - ",
            };
            text.push_str(sign);
            text.push_str(&self.notation.operand(term, Prec::Product));
        }
        Rendered::new(text, Prec::Sum)
    }

    fn coefficient(&self, factors: &[ExprId]) -> Num {
        factors
            .iter()
            .filter_map(|&f| self.graph.as_const(f))
            .fold(Num::int(1), |a, b| a * b)
    }

    /// `Π factors` (negated if `negate`) as a fraction: the coefficient's numerator and
    /// the factors above, the coefficient's denominator and the powers with negative
    /// constant exponents below.
    fn product(&self, factors: &[ExprId], negate: bool) -> Rendered {
        let mut coefficient = self.coefficient(factors);
        if negate {
            coefficient = -coefficient;
        }
        let negative = coefficient.is_negative();
        let magnitude = if negative { -coefficient } else { coefficient };
        let (mut numerator, mut denominator) = (Vec::new(), Vec::new());
        match magnitude {
            Num::Rational(n, d)
                if d >= DECIMAL_COEFFICIENT_DENOMINATOR && short_decimal(n, d).is_some() =>
            {
                numerator.push(self.notation.number(magnitude));
            }
            Num::Rational(n, d) => {
                if n != 1 {
                    numerator.push(self.notation.number(Num::int(n)));
                }
                if d != 1 {
                    denominator.push(self.notation.number(Num::int(d)));
                }
            }
            Num::Float(_) => numerator.push(self.notation.number(magnitude)),
        }
        for &factor in factors
            .iter()
            .filter(|&&f| self.graph.as_const(f).is_none())
        {
            let forms = &self.forms[factor.index()];
            match &forms.inverted {
                Some(inverted) => denominator.push(inverted.clone()),
                None => numerator.push(forms.plain.clone()),
            }
        }
        let body = self.notation.fraction(&numerator, &denominator);
        if negative {
            self.negate(&body)
        } else {
            body
        }
    }

    /// `base ^ exponent`; with a negative constant exponent, `1 / base^-exponent`.
    fn power(&self, base: ExprId, exponent: ExprId) -> Forms {
        let Some(e) = self.graph.as_const(exponent) else {
            let base = self.notation.operand(self.get(base), Prec::Atom);
            return Forms::plain(self.notation.power(&base, self.get(exponent)));
        };
        if !e.is_negative() {
            return Forms::plain(self.positive_power(base, e));
        }
        let inverted = self.positive_power(base, -e);
        Forms {
            plain: self.notation.fraction(&[], std::slice::from_ref(&inverted)),
            negated: None,
            inverted: Some(inverted),
        }
    }

    /// `base ^ exponent` for a constant positive exponent.
    fn positive_power(&self, base: ExprId, exponent: Num) -> Rendered {
        let base_rendered = self.get(base);
        if exponent.is_one() {
            return base_rendered.clone();
        }
        if exponent == Num::rational(1, 2) {
            return self.notation.sqrt(base_rendered);
        }
        let base_text = self.notation.operand(base_rendered, Prec::Atom);
        self.notation
            .power(&base_text, &self.signed_number(exponent))
    }
}

/// Whether the exact fraction `n/d` has a short decimal form (`7/20 = 0.35`).
fn short_decimal(n: i64, d: i64) -> Option<String> {
    let mut rest = d;
    for prime in [2, 5] {
        while rest % prime == 0 {
            rest /= prime;
        }
    }
    let text = format!("{:?}", n as f64 / d as f64);
    (rest == 1 && text.len() <= MAX_DECIMAL_LEN).then_some(text)
}

/// Rust-like infix text.
struct Text;

impl Notation for Text {
    fn number(&self, value: Num) -> Rendered {
        match value {
            Num::Rational(n, 1) => Rendered::new(n.to_string(), Prec::Atom),
            Num::Rational(n, d) => match short_decimal(n, d) {
                Some(text) => Rendered::new(text, Prec::Atom),
                None => Rendered::new(format!("{n}/{d}"), Prec::Product),
            },
            Num::Float(x) => Rendered::new(format!("{x:?}"), Prec::Atom),
        }
    }

    fn symbol(&self, name: &str) -> String {
        name.to_owned()
    }

    fn group(&self, text: &str) -> String {
        format!("({text})")
    }

    fn fraction(&self, numerator: &[Rendered], denominator: &[Rendered]) -> Rendered {
        let join = |factors: &[Rendered]| {
            let texts: Vec<String> = factors
                .iter()
                .map(|f| self.operand(f, Prec::Unary))
                .collect();
            texts.join(" * ")
        };
        match (numerator, denominator) {
            ([single], []) => single.clone(),
            (_, []) => Rendered::new(join(numerator), Prec::Product),
            _ => {
                let above = if numerator.is_empty() {
                    "1".to_owned()
                } else {
                    join(numerator)
                };
                let below = match denominator {
                    [single] => self.operand(single, Prec::Power),
                    _ => self.group(&join(denominator)),
                };
                Rendered::new(format!("{above} / {below}"), Prec::Product)
            }
        }
    }

    fn sqrt(&self, arg: &Rendered) -> Rendered {
        Rendered::new(format!("sqrt({})", arg.text), Prec::Atom)
    }

    fn power(&self, base: &str, exponent: &Rendered) -> Rendered {
        let exponent = self.operand(exponent, Prec::Atom);
        Rendered::new(format!("{base}^{exponent}"), Prec::Power)
    }

    fn call1(&self, func: Func1, arg: &Rendered) -> Rendered {
        Rendered::new(format!("{}({})", func.name(), arg.text), Prec::Atom)
    }

    fn call2(&self, func: Func2, a: &Rendered, b: &Rendered) -> Rendered {
        let text = format!("{}({}, {})", func.name(), a.text, b.text);
        Rendered::new(text, Prec::Atom)
    }

    fn select(&self, cmp: Cmp, [l, r, t, e]: [&Rendered; 4]) -> Rendered {
        let (l, r) = (self.operand(l, Prec::Sum), self.operand(r, Prec::Sum));
        let text = format!(
            "if {l} {} {r} {{ {} }} else {{ {} }}",
            cmp.symbol(),
            t.text,
            e.text
        );
        Rendered::new(text, Prec::Select)
    }
}

/// LaTeX math.
struct Latex;

impl Notation for Latex {
    fn number(&self, value: Num) -> Rendered {
        match value {
            Num::Rational(n, 1) => Rendered::new(n.to_string(), Prec::Atom),
            Num::Rational(n, d) => match short_decimal(n, d) {
                Some(text) => Rendered::new(text, Prec::Atom),
                None => Rendered::new(format!("\\frac{{{n}}}{{{d}}}"), Prec::Atom),
            },
            Num::Float(x) => scientific(x),
        }
    }

    fn symbol(&self, name: &str) -> String {
        latex_symbol(name)
    }

    fn group(&self, text: &str) -> String {
        format!("\\left({text}\\right)")
    }

    fn fraction(&self, numerator: &[Rendered], denominator: &[Rendered]) -> Rendered {
        let join = |factors: &[Rendered]| {
            let mut text = String::new();
            for factor in factors {
                let operand = match factors.len() {
                    1 => factor.text.clone(),
                    _ => self.operand(factor, Prec::Unary),
                };
                if !text.is_empty() {
                    let starts_with_digit = operand.starts_with(|c: char| c.is_ascii_digit());
                    text.push_str(if starts_with_digit { " \\cdot " } else { " " });
                }
                text.push_str(&operand);
            }
            text
        };
        match (numerator, denominator) {
            ([single], []) => single.clone(),
            (_, []) => Rendered::new(join(numerator), Prec::Product),
            _ => {
                let above = if numerator.is_empty() {
                    "1".to_owned()
                } else {
                    join(numerator)
                };
                let text = format!("\\frac{{{above}}}{{{}}}", join(denominator));
                Rendered::new(text, Prec::Atom)
            }
        }
    }

    fn sqrt(&self, arg: &Rendered) -> Rendered {
        Rendered::new(format!("\\sqrt{{{}}}", arg.text), Prec::Atom)
    }

    fn power(&self, base: &str, exponent: &Rendered) -> Rendered {
        Rendered::new(format!("{base}^{{{}}}", exponent.text), Prec::Power)
    }

    fn call1(&self, func: Func1, arg: &Rendered) -> Rendered {
        let arg = &arg.text;
        let name = match func {
            Func1::Exp => return Rendered::new(format!("e^{{{arg}}}"), Prec::Power),
            Func1::Abs => return Rendered::new(format!("\\left|{arg}\\right|"), Prec::Atom),
            Func1::Sin => "\\sin",
            Func1::Cos => "\\cos",
            Func1::Tan => "\\tan",
            Func1::Atan => "\\arctan",
            Func1::Ln => "\\ln",
            Func1::Tanh => "\\tanh",
            Func1::Sign => "\\operatorname{sign}",
        };
        Rendered::new(format!("{name}{}", self.group(arg)), Prec::Atom)
    }

    fn call2(&self, func: Func2, a: &Rendered, b: &Rendered) -> Rendered {
        let name = match func {
            Func2::Atan2 => "\\operatorname{atan2}",
            Func2::Min => "\\min",
            Func2::Max => "\\max",
        };
        let args = self.group(&format!("{}, {}", a.text, b.text));
        Rendered::new(format!("{name}{args}"), Prec::Atom)
    }

    fn select(&self, cmp: Cmp, [l, r, t, e]: [&Rendered; 4]) -> Rendered {
        let cmp = match cmp {
            Cmp::Lt => "<",
            Cmp::Le => "\\le",
            Cmp::Gt => ">",
            Cmp::Ge => "\\ge",
        };
        let text = format!(
            "\\begin{{cases}} {} & \\text{{if }} {} {cmp} {} \\\\ {} & \\text{{otherwise}} \\end{{cases}}",
            t.text, l.text, r.text, e.text
        );
        Rendered::new(text, Prec::Sum)
    }
}

/// A double in LaTeX: `0.35`, or `1.5 \times 10^{-7}` for `1.5e-7`.
fn scientific(x: f64) -> Rendered {
    let text = format!("{x:?}");
    match text.split_once('e') {
        Some(("1", exponent)) => Rendered::new(format!("10^{{{exponent}}}"), Prec::Power),
        Some((mantissa, exponent)) => Rendered::new(
            format!("{mantissa} \\times 10^{{{exponent}}}"),
            Prec::Product,
        ),
        None => Rendered::new(text, Prec::Atom),
    }
}

/// Greek letters with a LaTeX command (`phi` -> `\phi`, `Omega` -> `\Omega`).
const GREEK: [&str; 34] = [
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi",
    "Omega",
];

fn greek(word: &str) -> Option<String> {
    GREEK.contains(&word).then(|| format!("\\{word}"))
}

/// A symbol name in LaTeX: `z_s` -> `z_{s}`, `zu_fl` -> `z_{u,fl}`, `phi` -> `\phi`,
/// `delta_fl` -> `\delta_{fl}`, `fz0` -> `f_{z0}`, `phi_dot` -> `\dot{\phi}`, and
/// longer words upright (`mass` -> `\mathrm{mass}`). The rate of a speed (`zs_dot'`,
/// `vx'`) is one dot more: `\ddot{z}_{s}`, `\dot{v}_{x}`.
fn latex_symbol(name: &str) -> String {
    if let Some(speed) = name.strip_suffix('\'') {
        return match speed.strip_suffix("_dot") {
            Some(coordinate) => latex_symbol(&format!("{coordinate}_ddot")),
            None => format!("\\dot{{{}}}", latex_symbol(speed)),
        };
    }
    let mut parts: Vec<&str> = name.split('_').filter(|p| !p.is_empty()).collect();
    let accent = match parts.last() {
        Some(&"dot") if parts.len() > 1 => Some("\\dot"),
        Some(&"ddot") if parts.len() > 1 => Some("\\ddot"),
        _ => None,
    };
    if accent.is_some() {
        parts.pop();
    }
    let Some((head, rest)) = parts.split_first() else {
        return name.to_owned();
    };
    let (base, head_subscript) = split_head(head);
    let subscripts: Vec<String> = head_subscript
        .into_iter()
        .chain(rest.iter().map(|part| subscript(part)))
        .collect();
    let base = match accent {
        Some(accent) => format!("{accent}{{{base}}}"),
        None => base,
    };
    if subscripts.is_empty() {
        base
    } else {
        format!("{base}_{{{}}}", subscripts.join(","))
    }
}

/// The first part of a name as a base letter and an optional subscript: `phi`, `omega1`
/// (`\omega`, `1`), `zu` (`z`, `u`), `fz0` (`f`, `z0`), `x12` (`x`, `12`).
fn split_head(head: &str) -> (String, Option<String>) {
    if let Some(letter) = greek(head) {
        return (letter, None);
    }
    let letters = head.trim_end_matches(|c: char| c.is_ascii_digit());
    if let (Some(letter), false) = (greek(letters), letters.len() == head.len()) {
        return (letter, Some(head[letters.len()..].to_owned()));
    }
    let mut chars = head.chars();
    let (Some(first), tail) = (chars.next(), chars.as_str()) else {
        return (head.to_owned(), None);
    };
    let mut tail_chars = tail.chars();
    let short_tail = match tail_chars.next() {
        None => return (first.to_string(), None),
        Some(c) => c.is_ascii_alphanumeric() && tail_chars.all(|c| c.is_ascii_digit()),
    };
    match (first.is_ascii_alphabetic(), short_tail) {
        (true, true) => (first.to_string(), Some(tail.to_owned())),
        _ => (format!("\\mathrm{{{head}}}"), None),
    }
}

/// A later part of a name as a subscript: greek letters by command, words of three
/// letters or more upright.
fn subscript(part: &str) -> String {
    match greek(part) {
        Some(letter) => letter,
        None if part.len() >= 3 && part.chars().all(|c| c.is_ascii_alphabetic()) => {
            format!("\\mathrm{{{part}}}")
        }
        None => part.to_owned(),
    }
}
