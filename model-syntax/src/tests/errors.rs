//! Mistakes in a model are errors with a message that says what to do, at the token
//! that is wrong.

use model_dsl::mechanics::System;
use proc_macro2::{LineColumn, Span};

use super::{parse, parse_ok};
use crate::spans::to_syn_error;

/// Where `needle`, which occurs once in `source`, starts.
pub(super) fn position_of(source: &str, needle: &str) -> LineColumn {
    assert_eq!(
        source.matches(needle).count(),
        1,
        "`{needle}` occurs once in {source}"
    );
    let offset = source.find(needle).expect("found");
    let before = &source[..offset];
    let line_start = before.rfind('\n').map_or(0, |n| n + 1);
    LineColumn {
        line: before.matches('\n').count() + 1,
        column: before[line_start..].chars().count(),
    }
}

/// The messages and positions of the errors of `error`.
pub(super) fn located(error: syn::Error) -> Vec<(String, LineColumn)> {
    error
        .into_iter()
        .map(|e| (e.to_string(), e.span().start()))
        .collect()
}

/// Asserts that parsing `source` fails with one error that starts at `at` and whose
/// message contains `message`.
#[track_caller]
pub(super) fn assert_error(source: &str, at: &str, message: &str) {
    let Err(error) = parse(source) else {
        panic!("parsed: {source}")
    };
    let errors = located(error);
    assert_eq!(errors.len(), 1, "{errors:?}");
    let (text, position) = &errors[0];
    assert!(text.contains(message), "`{text}` lacks `{message}`");
    assert_eq!(*position, position_of(source, at), "{text}");
    assert_style(text);
}

/// Messages are lower case and have no trailing period.
#[track_caller]
fn assert_style(message: &str) {
    assert!(!message.ends_with('.'), "{message}");
    let first = message.chars().next().expect("a message");
    assert!(!first.is_uppercase(), "{message}");
}

#[test]
fn caret_is_not_a_power() {
    assert_error(
        "M { output y = zs ^ 2 * a; }",
        "^ 2",
        "`^` is XOR in Rust and binds weaker than `*`, so it cannot be a power; write `x.powi(2)`, `x.powf(y)` or `pow(x, 2)`",
    );
}

#[test]
fn unknown_item_lists_the_items() {
    assert_error(
        "M { parameter ms: kg = 1.0; }",
        "parameter",
        "unknown item `parameter`; start each item with `index`, `param`, `input`, `coord`, `state`, `speed`, `assume`, `frame`, `point`, `body`, `spring`, `damper`, `force`, `torque`, `gravity`, `let`, `fn`, `table` or `output`",
    );
    assert_error(
        "M { + }",
        "+",
        "expected an item; start each item with `index`",
    );
}

#[test]
fn unsupported_expressions() {
    let cases = [
        (
            "M { output y = |a| a; }",
            "|a|",
            "closures are not part of a model",
        ),
        (
            "M { output y = \"zs\"; }",
            "\"zs\"",
            "a string is not a value of a model",
        ),
        (
            "M { output y = true; }",
            "true",
            "`true` and `false` are not values",
        ),
        ("M { output y = a::b; }", "a::b", "write a single name"),
        ("M { output y = zs as f64; }", "zs as", "remove the cast"),
        (
            "M { output y = 1.0f32; }",
            "1.0f32",
            "remove the `f32` suffix",
        ),
        (
            "M { output y = zu[0]; }",
            "0]",
            "index with an index variable or a member",
        ),
        (
            "M { output y = (a + b)[c]; }",
            "(a + b)",
            "only a declared name can be indexed",
        ),
        (
            "M { output y = a % b; }",
            "%",
            "`%` is not an operator of a model",
        ),
        (
            "M { output y = a && b; }",
            "&&",
            "`&&` and `||` are not supported",
        ),
        (
            "M { output y = a < b; }",
            "<",
            "a comparison goes only in the condition",
        ),
        (
            "M { output y = !a; }",
            "!",
            "`!` is not part of the expression language",
        ),
        (
            "M { output y = { a }; }",
            "{ a }",
            "braces group nothing in an expression",
        ),
        (
            "M { output y = (a, b); }",
            "(a, b)",
            "a tuple is not a value",
        ),
        (
            "M { output y = a.b; }",
            "a.b",
            "fields are not part of a model",
        ),
        (
            "M { output y = vec![a]; }",
            "vec!",
            "macros are not expanded inside `model!`",
        ),
        (
            "M { output y = [a, b]; }",
            "[a, b]",
            "a list of values goes only where an item takes one",
        ),
        (
            "M { output y = match a { _ => b }; }",
            "match",
            "instead of `match`",
        ),
        (
            "M { output y = return; }",
            "return",
            "this is not part of the expression language of a model; write numbers",
        ),
    ];
    for (source, at, message) in cases {
        assert_error(source, at, message);
    }
}

#[test]
fn conditionals() {
    let cases = [
        (
            "M { output y = if a == 0.0 { 1.0 } else { 0.0 }; }",
            "==",
            "`==` is not supported: real numbers are rarely exactly equal; compare with `<`, `<=`, `>` or `>=`",
        ),
        (
            "M { output y = if a < 0.0 { 1.0 }; }",
            "if",
            "add an `else { .. }` branch",
        ),
        (
            "M { output y = if a < 0.0 { let b = 1.0; b } else { 0.0 }; }",
            "let b",
            "a branch holds one expression; declare intermediate values as model `let` items",
        ),
        (
            "M { output y = if a < 0.0 { 1.0; } else { 0.0 }; }",
            "; } else",
            "remove the `;`: a branch ends with its value",
        ),
        (
            "M { output y = if a < 0.0 { 1.0 } else {}; }",
            "{};",
            "write the branch's value in the braces",
        ),
        (
            "M { output y = if a { 1.0 } else { 0.0 }; }",
            "a {",
            "the condition of an `if` is one comparison",
        ),
        (
            "M { output y = if let a = b { 1.0 } else { 0.0 }; }",
            "let",
            "`if let` is not supported",
        ),
    ];
    for (source, at, message) in cases {
        assert_error(source, at, message);
    }
}

#[test]
fn conditionals_that_are_accepted() {
    let parsed = parse_ok(
        "M { output y = if (a <= 0.0) { 1.0 } else if a >= 1.0 { 2.0 } else { (a).min(b) }; }",
    );
    let output = &parsed.model.outputs[0].value;
    assert!(matches!(output.kind, model_dsl::ir::ExprKind::If { .. }));
}

#[test]
fn methods() {
    let cases = [
        (
            "M { output y = zs.cosh(); }",
            "cosh",
            "unknown method `.cosh()`; use one of `.sin()`",
        ),
        (
            "M { output y = zs.sin(1.0); }",
            "(1.0)",
            "`.sin()` takes no arguments: `x.sin()`",
        ),
        (
            "M { output y = zs.powi(); }",
            "()",
            "`.powi()` takes one argument: `x.powi(y)`",
        ),
        (
            "M { output y = zs.max::<f64>(a); }",
            "::<f64>",
            "remove the type arguments",
        ),
        (
            "M { output y = pow(zs); }",
            "pow",
            "`pow` takes a base and an exponent",
        ),
        (
            "M { output y = (f)(zs); }",
            "(f)",
            "call a function by its name",
        ),
    ];
    for (source, at, message) in cases {
        assert_error(source, at, message);
    }
}

#[test]
fn items() {
    let cases = [
        (
            "M { param ms: kg = 1.0 param mu: kg = 2.0; }",
            "param mu",
            "end the `param` item with `;`",
        ),
        (
            "M { param ms = 1.0; }",
            "= 1.0",
            "give the param a unit after a colon: `param name: m`",
        ),
        (
            "M { param ms: kg; }",
            "; }",
            "give the parameter a default value",
        ),
        (
            "M { param ms: 2 = 1.0; }",
            "2 =",
            "write a unit like `kg`, `N*s/m`, `kg*m^2` or `1`",
        ),
        (
            "M { param ms: m^2.5 = 1.0; }",
            "2.5",
            "write a whole-number power",
        ),
        (
            "M { param ms: m^2u8 = 1.0; }",
            "2u8",
            "write a whole-number power without a suffix",
        ),
        (
            "M { input zr[]: m; }",
            "]",
            "write one index name in the brackets",
        ),
        (
            "M { coord x: m, speed: v; }",
            "speed",
            "give the rate after the comma",
        ),
        (
            "M { assume large(phi); }",
            "large",
            "the only assumption is `small`",
        ),
        ("M { index corner [fl]; }", "[fl]", "list the members"),
        (
            "M { point p in body = [0, 0, 0]; }",
            "= [",
            "give the point's position",
        ),
        (
            "M { point p in body at [0, 0]; }",
            "[0, 0]",
            "write exactly three components `[x, y, z]`; found 2",
        ),
        (
            "M { force f at p = [0, 0, 0]; }",
            "= [",
            "give the frame of the components",
        ),
        (
            "M { torque t at p in f = [0, 0, 0]; }",
            "at p",
            "give the frame the torque acts on",
        ),
        ("M { fn f(x: m) -> m { x; } }", "; }", "remove the `;`"),
        (
            "M { fn f(x: m) -> m { let y = x; } }",
            "} }",
            "end the function body with its value",
        ),
        (
            "M { fn f(x) -> m { x } }",
            ") ->",
            "give the argument a unit",
        ),
    ];
    for (source, at, message) in cases {
        assert_error(source, at, message);
    }
}

#[test]
fn fields() {
    let cases = [
        (
            "M { body b in ground { mass: m, inertial: [1, 1, 1] } }",
            "inertial",
            "unknown field `inertial` of a body; use `mass`, `at` or `inertia`",
        ),
        (
            "M { body b in ground { mass: m, mass: n } }",
            "mass: n",
            "`mass` is given twice; keep one",
        ),
        (
            "M { body b in ground { at: [0, 0, 0] } }",
            "b in",
            "give the body a mass",
        ),
        (
            "M { body b in ground { mass m } }",
            "m }",
            "write `mass: value`",
        ),
        (
            "M { body b in ground { mass: m at: [0, 0, 0] } }",
            "at:",
            "separate the fields with `,`",
        ),
        (
            "M { body b in ground { mass: m, inertia: [[1, 0, 0], [0, 1, 0]] } }",
            "[[1",
            "write exactly three components `[x, y, z]`; found 2",
        ),
        (
            "M { spring s { stretch: x, k: k1, force: f } }",
            "force",
            "an element has one law, `k` or `force`; remove one of them",
        ),
        (
            "M { spring s { stretch: x, c: c1 } }",
            "c:",
            "unknown field `c` of a spring; use `stretch`, `k` or `force`",
        ),
        (
            "M { damper d { c: c1 } }",
            "d {",
            "give the damper its stretch",
        ),
        (
            "M { spring s { stretch: x } }",
            "s {",
            "give the spring a law: `k` or `force`",
        ),
        (
            "M { frame f in ground { planar: [x, y, psi] } }",
            "f in",
            "a planar frame needs both",
        ),
        (
            "M { frame f in ground { planar: [x, y, psi], speeds: [u, v, r], at: [0, 0, 0] } }",
            "f in",
            "remove `at` and `rotate`",
        ),
        (
            "M { frame f in ground { rotate: [w(psi)] } }",
            "w(",
            "write a rotation as `x(angle)`",
        ),
        (
            "M { frame f in ground { planar: [x, y], speeds: [u, v, r] } }",
            "[x, y]",
            "found 2",
        ),
        (
            "M { frame f in ground; }",
            "; }",
            "give the frame's fields in braces",
        ),
    ];
    for (source, at, message) in cases {
        assert_error(source, at, message);
    }
}

#[test]
fn doc_comments_and_attributes() {
    assert_error(
        "M { #[allow(dead_code)] param ms: kg = 1.0; }",
        "#[allow",
        "only `///` doc comments may precede a model item; remove this attribute",
    );
    assert_error(
        "M {\n/// Gravity of the earth\ngravity g; }",
        "/// Gravity",
        "a doc comment on `gravity` is not kept anywhere; use `//` for a comment here",
    );
}

#[test]
fn the_model_itself() {
    assert_error("pub { }", "{", "name the model");
    assert_error("M;", ";", "declare the model's items in braces");
    assert_error(
        "M { } N { }",
        "N {",
        "`model!` declares one model; remove what follows its braces",
    );
}

#[test]
fn gravity_is_given_once() {
    assert_error(
        "M { gravity g; gravity 9.81; }",
        "gravity 9.81",
        "gravity is given twice; keep one `gravity` item",
    );
}

#[test]
fn per_member_values_need_an_index_set() {
    assert_error(
        "M { let x = [a, b]; }",
        "[a, b]",
        "one value per member needs an index set: declare `x[set]`, or give one value",
    );
}

#[test]
fn expression_errors_of_a_model_are_reported_together() {
    let source = "M { output a = x ^ 2; body b in ground { mass: \"m\" } }";
    let errors = located(parse(source).expect_err("two errors"));
    let positions: Vec<LineColumn> = errors.iter().map(|(_, p)| *p).collect();
    assert_eq!(
        positions,
        [position_of(source, "^"), position_of(source, "\"m\"")]
    );
}

#[test]
fn resolution_errors_point_at_their_tokens() {
    let source = "M { coord zs: m; output y = 2.0 * zss; body b in chassis { mass: 1.0 } }";
    let parsed = parse_ok(source);
    let diags = System::from_model(&parsed.model).expect_err("unknown names");
    let error = to_syn_error(&diags, &parsed.spans, Span::call_site()).expect("errors");
    let mut errors = located(error);
    errors.sort_by_key(|(_, p)| p.column);
    let expected = [
        ("unknown name `zss`; did you mean `zs`?", "zss"),
        (
            "unknown frame `chassis`; frames must be declared before they are used",
            "chassis",
        ),
    ];
    assert_eq!(errors.len(), expected.len(), "{errors:?}");
    for ((text, position), (message, at)) in errors.iter().zip(expected) {
        assert_eq!(text, message);
        assert_eq!(*position, position_of(source, at));
    }
}

#[test]
fn recursive_functions_and_points_are_errors() {
    let cases = [
        (
            "M { param a: 1 = 1.0; fn f(x: 1) -> 1 { g(x) } fn g(x: 1) -> 1 { 2.0 * f(x) } output y = f(a); }",
            "f(x) }",
            "`f` calls itself; a model function cannot be recursive",
        ),
        (
            "M { point p in ground at [pos_x(q), 0, 0]; point q in ground at [pos_x(p), 0, 0]; }",
            "p in",
            "the position of point `p` depends on itself",
        ),
    ];
    for (source, at, message) in cases {
        let parsed = parse_ok(source);
        let diags = System::from_model(&parsed.model).expect_err("a cycle");
        let error = to_syn_error(&diags, &parsed.spans, Span::call_site()).expect("errors");
        let errors = located(error);
        assert_eq!(errors.len(), 1, "{errors:?}");
        assert!(errors[0].0.starts_with(message), "{errors:?}");
        assert_eq!(errors[0].1, position_of(source, at));
    }
}

#[test]
fn an_error_in_an_indexed_item_is_reported_once() {
    let source =
        "M { index corner in [fl, fr]; coord zu[corner]: m; output y[corner] = zu[corner] * kss; }";
    let parsed = parse_ok(source);
    let diags = System::from_model(&parsed.model).expect_err("an unknown name");
    // the resolver reports an error in an expression copied per member once
    assert_eq!(diags.len(), 1, "{diags:?}");
    let error = to_syn_error(&diags, &parsed.spans, Span::call_site()).expect("an error");
    let errors = located(error);
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(errors[0].1, position_of(source, "kss"));
}
