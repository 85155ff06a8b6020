//! The builtin functions of the model language, in one table ([`BUILTINS`]): each one's
//! name, the `f64` methods that spell it, how many arguments it takes, what it becomes in
//! the expression graph, its units rule, its derivative, what generated code calls, and
//! its line of the language reference.
//!
//! The parser (`model-syntax`: which methods are builtins), the resolver
//! ([`crate::mechanics::resolve`]: arity and meaning), the unit check ([`crate::units`]),
//! code generation (the math function of each [`Func1`]/[`Func2`] is its name here) and
//! the language reference (`model-macros`, whose table [`reference_table`] writes and a
//! test compares) all read it, so a builtin added here is known everywhere at once.

use crate::expr::{Func1, Func2};

/// What a builtin becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A unary function node.
    Fn1(Func1),
    /// A binary function node.
    Fn2(Func2),
    /// `x^(1/2)`, a power, so that powers collect.
    Sqrt,
    /// `x^y`.
    Pow,
    /// `der(q)`: the rate of a coordinate or speed.
    Der,
    /// `pos_x(point[, frame])`: a coordinate (0, 1, 2) of a point's position.
    Position(usize),
    /// `vel_x(point, frame)`: a component of a point's velocity in a frame.
    Velocity(usize),
    /// `sum(set, expr)`: the terms of an index set, unrolled by [`crate::ir::expand`].
    Sum,
}

/// The units rule of a builtin (what its arguments must be, what it gives).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnitsRule {
    /// An angle or a plain number in, a plain number out (`sin`, `cos`, `tan`).
    AngleToPlain,
    /// A plain number in and out (`exp`, `ln`, `tanh`); radians count as plain.
    PlainToPlain,
    /// A plain number in, radians out (`atan`).
    PlainToAngle,
    /// Any unit, kept (`abs`).
    Same,
    /// Any unit in, a plain number out (`sign`).
    AnyToPlain,
    /// The argument's exponents halved, which must be exact (`sqrt`).
    HalfExponents,
    /// A constant rational exponent scales the base's exponents; otherwise base and
    /// exponent are plain numbers (`pow`).
    Power,
    /// Two compatible arguments, radians out (`atan2`).
    CompatibleToAngle,
    /// Two compatible arguments, their common unit out (`min`, `max`).
    Compatible,
    /// The unit of the coordinate or speed per second (`der`).
    Rate,
    /// Metres (`pos_*`).
    Length,
    /// Metres per second (`vel_*`).
    Speed,
    /// The terms' common unit (`sum`).
    Terms,
}

impl UnitsRule {
    /// The rule in words, for the language reference.
    pub fn describe(self) -> &'static str {
        match self {
            UnitsRule::AngleToPlain => "angle or plain → plain",
            UnitsRule::PlainToPlain => "plain → plain",
            UnitsRule::PlainToAngle => "plain → rad",
            UnitsRule::Same => "any → same",
            UnitsRule::AnyToPlain => "any → plain",
            UnitsRule::HalfExponents => "exponents halved (exact)",
            UnitsRule::Power => "rational exponent scales the unit; else plain",
            UnitsRule::CompatibleToAngle => "compatible pair → rad",
            UnitsRule::Compatible => "compatible pair → common",
            UnitsRule::Rate => "unit of `q` per s",
            UnitsRule::Length => "m",
            UnitsRule::Speed => "m/s",
            UnitsRule::Terms => "common unit of the terms",
        }
    }
}

/// What generated C source calls for a builtin.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CCall {
    /// The `<math.h>` function of this name (`log` for `ln`, `fabs` for `abs`).
    Math(&'static str),
    /// A `static` function of this name the generated source defines (with the model's
    /// prefix), where `<math.h>` has none with the Rust code's behaviour: `sign`, and
    /// `min`/`max` (as `f64::min`/`f64::max`, inline where `fmin` would be a call).
    Helper(&'static str),
    /// Not a call (the builtin becomes other expressions before code is generated).
    None,
}

/// One builtin function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Builtin {
    /// The name it is called by, `sin(x)`.
    pub name: &'static str,
    /// The `f64` methods that spell it (`x.sin()`, `y.atan2(x)`, `x.powi(2)`): the
    /// receiver is the first argument.
    pub methods: &'static [&'static str],
    /// Fewest and most arguments.
    pub arity: (usize, usize),
    pub kind: Kind,
    pub units: UnitsRule,
    /// The derivative with respect to the (first) argument, as the engine takes it.
    pub derivative: &'static str,
    /// What generated code computes for it.
    pub lowering: &'static str,
    /// What generated C calls for it ([`crate::emit_c`]).
    pub c: CCall,
    /// Its line in the language reference.
    pub doc: &'static str,
}

/// Every builtin, in the language reference's order.
pub const BUILTINS: &[Builtin] = &[
    fn1(
        "sin",
        &["sin"],
        Func1::Sin,
        UnitsRule::AngleToPlain,
        "cos(x)",
        "sine",
    ),
    fn1(
        "cos",
        &["cos"],
        Func1::Cos,
        UnitsRule::AngleToPlain,
        "-sin(x)",
        "cosine",
    ),
    fn1(
        "tan",
        &["tan"],
        Func1::Tan,
        UnitsRule::AngleToPlain,
        "1 + tan(x)^2",
        "tangent",
    ),
    fn1(
        "atan",
        &["atan"],
        Func1::Atan,
        UnitsRule::PlainToAngle,
        "1 / (1 + x^2)",
        "arc tangent",
    ),
    fn1(
        "exp",
        &["exp"],
        Func1::Exp,
        UnitsRule::PlainToPlain,
        "exp(x)",
        "exponential",
    ),
    fn1(
        "ln",
        &["ln"],
        Func1::Ln,
        UnitsRule::PlainToPlain,
        "1 / x",
        "natural logarithm",
    ),
    fn1(
        "abs",
        &["abs"],
        Func1::Abs,
        UnitsRule::Same,
        "sign(x)",
        "absolute value",
    ),
    fn1(
        "tanh",
        &["tanh"],
        Func1::Tanh,
        UnitsRule::PlainToPlain,
        "1 - tanh(x)^2",
        "hyperbolic tangent",
    ),
    fn1(
        "sign",
        &["signum"],
        Func1::Sign,
        UnitsRule::AnyToPlain,
        "0",
        "-1, 0 or 1 (`sign(0) = 0`)",
    ),
    Builtin {
        name: "sqrt",
        methods: &["sqrt"],
        arity: (1, 1),
        kind: Kind::Sqrt,
        units: UnitsRule::HalfExponents,
        derivative: "1 / (2 sqrt(x))",
        lowering: "`sqrt` (shared by the half powers of `x`)",
        c: CCall::Math("sqrt"),
        doc: "square root, the power `x^(1/2)`",
    },
    fn2(
        "atan2",
        Func2::Atan2,
        UnitsRule::CompatibleToAngle,
        "(x dy - y dx) / (x^2 + y^2)",
        "angle of the point `(x, y)`: `atan2(y, x)`",
    ),
    fn2(
        "min",
        Func2::Min,
        UnitsRule::Compatible,
        "one-sided: the smaller one's",
        "the smaller of two values",
    ),
    fn2(
        "max",
        Func2::Max,
        UnitsRule::Compatible,
        "one-sided: the larger one's",
        "the larger of two values",
    ),
    Builtin {
        name: "pow",
        methods: &["powi", "powf"],
        arity: (2, 2),
        kind: Kind::Pow,
        units: UnitsRule::Power,
        derivative: "y x^(y-1) (+ x^y ln(x) dy)",
        lowering: "products, `sqrt`, shared reciprocals, `powi` or `pow` (`cse` lowering)",
        c: CCall::Math("pow"),
        doc: "power `x^y`",
    },
    Builtin {
        name: "der",
        methods: &[],
        arity: (1, 1),
        kind: Kind::Der,
        units: UnitsRule::Rate,
        derivative: "the rate's own",
        lowering: "the coordinate's rate `W(q) u`, or the speed's rate",
        c: CCall::None,
        doc: "`der(q)`: the time derivative of a coordinate or a speed",
    },
    position("pos_x", 0),
    position("pos_y", 1),
    position("pos_z", 2),
    velocity("vel_x", 0),
    velocity("vel_y", 1),
    velocity("vel_z", 2),
    Builtin {
        name: "sum",
        methods: &[],
        arity: (2, 2),
        kind: Kind::Sum,
        units: UnitsRule::Terms,
        derivative: "the sum of the terms'",
        lowering: "the terms, unrolled",
        c: CCall::None,
        doc: "`sum(set, expr)`: `expr` added over the members of an index set",
    },
];

const fn fn1(
    name: &'static str,
    methods: &'static [&'static str],
    func: Func1,
    units: UnitsRule,
    derivative: &'static str,
    doc: &'static str,
) -> Builtin {
    Builtin {
        name,
        methods,
        arity: (1, 1),
        kind: Kind::Fn1(func),
        units,
        derivative,
        lowering: "the math module's function of that name",
        c: match func {
            Func1::Ln => CCall::Math("log"),
            Func1::Abs => CCall::Math("fabs"),
            Func1::Sign => CCall::Helper("sign"),
            _ => CCall::Math(name),
        },
        doc,
    }
}

const fn fn2(
    name: &'static str,
    func: Func2,
    units: UnitsRule,
    derivative: &'static str,
    doc: &'static str,
) -> Builtin {
    Builtin {
        name,
        methods: match func {
            Func2::Atan2 => &["atan2"],
            Func2::Min => &["min"],
            Func2::Max => &["max"],
        },
        arity: (2, 2),
        kind: Kind::Fn2(func),
        units,
        derivative,
        lowering: "the math module's function of that name",
        c: match func {
            Func2::Atan2 => CCall::Math("atan2"),
            Func2::Min => CCall::Helper("min"),
            Func2::Max => CCall::Helper("max"),
        },
        doc,
    }
}

const fn position(name: &'static str, axis: usize) -> Builtin {
    Builtin {
        name,
        methods: &[],
        arity: (1, 2),
        kind: Kind::Position(axis),
        units: UnitsRule::Length,
        derivative: "through the kinematics",
        lowering: "the position's expression",
        c: CCall::None,
        doc: "`(point)` or `(point, frame)`: the `x`, `y` or `z` coordinate (by the suffix) of a point's position in the ground frame or in `frame`",
    }
}

const fn velocity(name: &'static str, axis: usize) -> Builtin {
    Builtin {
        name,
        methods: &[],
        arity: (2, 2),
        kind: Kind::Velocity(axis),
        units: UnitsRule::Speed,
        derivative: "through the kinematics",
        lowering: "the velocity's expression",
        c: CCall::None,
        doc: "`(point, frame)`: the `x`, `y` or `z` component (by the suffix) of a point's velocity relative to the ground, along `frame`'s axes",
    }
}

/// The builtin called `name`.
pub fn find(name: &str) -> Option<&'static Builtin> {
    BUILTINS.iter().find(|b| b.name == name)
}

/// The builtin the `f64` method `method` spells.
pub fn by_method(method: &str) -> Option<&'static Builtin> {
    BUILTINS.iter().find(|b| b.methods.contains(&method))
}

/// The builtin that is the unary function `func`.
pub fn of_fn1(func: Func1) -> &'static Builtin {
    BUILTINS
        .iter()
        .find(|b| b.kind == Kind::Fn1(func))
        .expect("every unary function is a builtin")
}

/// The builtin that is the binary function `func`.
pub fn of_fn2(func: Func2) -> &'static Builtin {
    BUILTINS
        .iter()
        .find(|b| b.kind == Kind::Fn2(func))
        .expect("every binary function is a builtin")
}

/// The language reference's table of builtins, as Markdown: one row per builtin with its
/// methods, arguments, units rule, derivative and description.
pub fn reference_table() -> String {
    let mut table = String::from(
        "| builtin | method | arguments | units | derivative | meaning |\n|---|---|---|---|---|---|\n",
    );
    for b in BUILTINS {
        let methods: Vec<String> = b.methods.iter().map(|m| format!("`.{m}()`")).collect();
        let arguments = match b.arity {
            (lo, hi) if lo == hi => lo.to_string(),
            (lo, hi) => format!("{lo} or {hi}"),
        };
        table.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            b.name,
            methods.join(", "),
            arguments,
            b.units.describe(),
            b.derivative,
            b.doc
        ));
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_of_the_graph_is_a_builtin_of_its_name() {
        for func in Func1::ALL {
            assert_eq!(of_fn1(func).name, func.name());
        }
        for func in [Func2::Atan2, Func2::Min, Func2::Max] {
            assert_eq!(of_fn2(func).name, func.name());
        }
    }

    #[test]
    fn names_and_methods_are_unique() {
        for (i, a) in BUILTINS.iter().enumerate() {
            for b in &BUILTINS[i + 1..] {
                assert_ne!(a.name, b.name);
                assert!(
                    a.methods.iter().all(|m| !b.methods.contains(m)),
                    "{}",
                    a.name
                );
            }
        }
    }
}
