//! Generated code, pretty-printed: a quarter-car snapshot and the exact forms of
//! powers and constants.

use model_dsl::codegen::float_literal;
use model_dsl::{emit, to_pretty_string, Cmp, ExprId, Graph, Num, Schedule, SymKind};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// Symbols as generated code reads them: states from `x`, inputs from `u`, the rest
/// from the parameter struct `p`.
fn read_symbol(g: &Graph) -> impl Fn(model_dsl::SymId) -> TokenStream + '_ {
    |sym| {
        let info = g.symbol_info(sym);
        let name = Ident::new(&info.name, Span::call_site());
        match info.kind {
            SymKind::Coord | SymKind::Speed => {
                let index = Literal::usize_unsuffixed(state_index(&info.name));
                quote!(x[#index])
            }
            SymKind::Input => quote!(u.#name),
            _ => quote!(p.#name),
        }
    }
}

fn state_index(name: &str) -> usize {
    ["z_s", "z_u", "v_s", "v_u"]
        .iter()
        .position(|&s| s == name)
        .expect("a quarter-car state")
}

/// `dx[i] = value;`
fn write_output(index: usize, _: &model_dsl::Output, value: TokenStream) -> TokenStream {
    let index = Literal::usize_unsuffixed(index);
    quote!(dx[#index] = #value;)
}

/// A quarter car: linear spring and damper, a progressive bump stop past `gap`, a tire
/// that lifts off (`max(0, ...)`), gravity. Returns the state derivatives.
fn quarter_car(g: &mut Graph) -> Vec<(&'static str, ExprId)> {
    let [z_s, z_u] = ["z_s", "z_u"].map(|n| g.symbol(n, SymKind::Coord));
    let [v_s, v_u] = ["v_s", "v_u"].map(|n| g.symbol(n, SymKind::Speed));
    let [m_s, m_u, k_s, c_s, k_t, k_b, gap, grav] =
        ["m_s", "m_u", "k_s", "c_s", "k_t", "k_b", "gap", "g"].map(|n| g.symbol(n, SymKind::Param));
    let z_r = g.symbol("z_r", SymKind::Input);

    let compression = g.sub(z_u, z_s);
    let travel = g.sub(v_s, v_u);
    let spring = g.mul2(k_s, compression);
    let damper = g.mul2(c_s, travel);
    let past_gap = g.sub(compression, gap);
    let squared = g.powi(past_gap, 2);
    let stop_force = g.mul2(k_b, squared);
    let zero = g.int(0);
    let bump = g.select(Cmp::Gt, compression, gap, stop_force, zero);
    let tire_compression = g.sub(z_r, z_u);
    let tire_spring = g.mul2(k_t, tire_compression);
    let tire = g.max(zero, tire_spring);

    let suspension = g.add(&[spring, bump]);
    let on_body = g.sub(suspension, damper);
    let body_acc = g.div(on_body, m_s);
    let a_s = g.sub(body_acc, grav);
    let on_wheel = g.sub(tire, on_body);
    let wheel_acc = g.div(on_wheel, m_u);
    let a_u = g.sub(wheel_acc, grav);
    vec![("z_s", v_s), ("z_u", v_u), ("v_s", a_s), ("v_u", a_u)]
}

#[test]
fn quarter_car_code() {
    let mut g = Graph::new();
    let outputs = quarter_car(&mut g);
    let schedule = Schedule::new(&g, outputs);
    let code = emit(
        &schedule,
        &quote!(::vehicle::math),
        read_symbol(&g),
        write_output,
    );
    let pretty = to_pretty_string(&code).expect("generated code is valid Rust");
    insta::assert_snapshot!(format!("// {}\n{pretty}", schedule.costs()));
}

/// The single output of `expr` as pretty-printed code, without the wrapper.
fn code_of(g: &Graph, expr: ExprId) -> String {
    let schedule = Schedule::from_roots(g, &[expr]);
    let symbol = |s| {
        let name = Ident::new(&g.symbol_info(s).name, Span::call_site());
        quote!(#name)
    };
    let code = emit(&schedule, &quote!(m), symbol, |_, _, v| quote!(out = #v;));
    let pretty = to_pretty_string(&code).expect("generated code is valid Rust");
    let body: Vec<&str> = pretty.lines().map(str::trim).collect();
    body[1..body.len() - 1].join(" ")
}

#[test]
fn powers_are_multiplications_roots_or_calls() {
    let mut g = Graph::new();
    let x = g.symbol("x", SymKind::Coord);
    let y = g.symbol("y", SymKind::Coord);
    let cases: [(Num, &str); 9] = [
        (Num::int(2), "out = x * x;"),
        (Num::int(3), "out = x * x * x;"),
        (Num::int(-1), "out = 1.0 / x;"),
        (Num::int(-2), "out = 1.0 / (x * x);"),
        (Num::int(5), "out = m::powi(x, 5);"),
        (Num::int(-7), "out = m::powi(x, -7);"),
        (Num::rational(1, 2), "out = m::sqrt(x);"),
        (Num::rational(-1, 2), "out = 1.0 / m::sqrt(x);"),
        (Num::rational(1, 3), "out = m::pow(x, 0.3333333333333333);"),
    ];
    for (exponent, expected) in cases {
        let e = g.num(exponent);
        let power = g.pow(x, e);
        assert_eq!(code_of(&g, power), expected, "x^{exponent}");
    }
    let x_to_y = g.pow(x, y);
    assert_eq!(code_of(&g, x_to_y), "out = m::pow(x, y);");
    let sum = g.add2(x, y);
    let squared_sum = g.powi(sum, 2);
    assert_eq!(
        code_of(&g, squared_sum),
        "let t0: f64 = x + y; out = t0 * t0;",
        "the base of a square is computed once"
    );
}

#[test]
fn negative_terms_are_subtracted_and_negative_constants_parenthesised() {
    let mut g = Graph::new();
    let a = g.symbol("a", SymKind::Coord);
    let b = g.symbol("b", SymKind::Coord);
    let two = g.int(2);
    let minus_two = g.int(-2);
    let two_b = g.mul2(two, b);
    let difference = g.sub(a, two_b);
    assert_eq!(code_of(&g, difference), "out = a - (2.0 * b);");
    let scaled = g.mul2(minus_two, b);
    assert_eq!(code_of(&g, scaled), "out = (-2.0) * b;");
    let negated_product = g.mul(&[minus_two, a, b]);
    let one_third = g.num(Num::rational(1, 3));
    let sum = g.add(&[negated_product, one_third]);
    assert_eq!(
        code_of(&g, sum),
        "out = 0.3333333333333333 - (a * b * 2.0);"
    );
    let minus_a = g.neg(a);
    let minus_b = g.neg(b);
    let both_negative = g.add2(minus_a, minus_b);
    assert_eq!(code_of(&g, both_negative), "out = -a - b;");
    let lt = g.select(Cmp::Lt, difference, b, a, minus_b);
    assert_eq!(
        code_of(&g, lt),
        "out = if (a - (2.0 * b)) < b { a } else { -b };"
    );
}

#[test]
fn float_literals_read_back_exactly() {
    let values = [
        1.0 / 3.0,
        0.1,
        std::f64::consts::PI,
        1e300,
        1e-300,
        5e-324,
        -2.5,
        123456789.0,
    ];
    for value in values {
        let text = float_literal(value).to_string().replace(' ', "");
        assert_eq!(text.parse::<f64>().ok(), Some(value), "{text}");
    }
    assert_eq!(float_literal(f64::NAN).to_string(), "f64 :: NAN");
    assert_eq!(
        float_literal(f64::NEG_INFINITY).to_string(),
        "- f64 :: INFINITY"
    );
}
