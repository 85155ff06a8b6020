//! Generated code compiled and run: expressions chosen for precedence hazards
//! (subtracted sums, nested divisions, negative constants, a `select` inside a
//! product, selects of one condition computed in one `if` block, every function) are
//! generated into `generated/precedence.rs`, which this test binary compiles. The
//! compiled function must return bit for bit what [`Schedule::eval`] returns, and that
//! must agree with [`Graph::eval_many`] to rounding (the points take both sides of each
//! condition).
//!
//! The checked-in file must be what the generator writes today: after a change of the
//! code generator, regenerate it with
//! `UPDATE_GENERATED=1 cargo test -p model-dsl --test it codegen_compiled` and review the diff.

use model_dsl::eval::{apply_fn1, apply_fn2};
use model_dsl::{emit, Cmp, ExprId, Func1, Func2, Graph, Num, Schedule, SymId, SymKind};
use proc_macro2::{Ident, Literal, Span};
use quote::quote;

/// The math module the generated code calls, with the conventions of `model_dsl::eval`.
mod math {
    use super::*;

    pub fn sin(x: f64) -> f64 {
        apply_fn1(Func1::Sin, x)
    }
    pub fn cos(x: f64) -> f64 {
        apply_fn1(Func1::Cos, x)
    }
    pub fn tanh(x: f64) -> f64 {
        apply_fn1(Func1::Tanh, x)
    }
    pub fn exp(x: f64) -> f64 {
        apply_fn1(Func1::Exp, x)
    }
    pub fn ln(x: f64) -> f64 {
        apply_fn1(Func1::Ln, x)
    }
    pub fn abs(x: f64) -> f64 {
        apply_fn1(Func1::Abs, x)
    }
    pub fn sign(x: f64) -> f64 {
        apply_fn1(Func1::Sign, x)
    }
    pub fn atan2(y: f64, x: f64) -> f64 {
        apply_fn2(Func2::Atan2, y, x)
    }
    pub fn min(a: f64, b: f64) -> f64 {
        apply_fn2(Func2::Min, a, b)
    }
    pub fn max(a: f64, b: f64) -> f64 {
        apply_fn2(Func2::Max, a, b)
    }
    pub fn sqrt(x: f64) -> f64 {
        x.sqrt()
    }
    pub fn pow(x: f64, y: f64) -> f64 {
        x.powf(y)
    }
    pub fn powi(x: f64, n: i32) -> f64 {
        x.powi(n)
    }
}

mod generated {
    include!("generated/precedence.rs");
}

const GENERATED_PATH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/it/generated/precedence.rs"
);

/// The expressions of `generated::outputs(a, b, c)`.
fn hazards(g: &mut Graph) -> Vec<ExprId> {
    let [a, b, c] = ["a", "b", "c"].map(|n| g.symbol(n, SymKind::Coord));
    let one = g.int(1);
    let two = g.int(2);
    let b_minus_c = g.sub(b, c);
    let a_minus_b = g.sub(a, b);
    let bc = g.mul2(b, c);
    let ab = g.mul2(a, b);
    let sum_ab = g.add2(a, b);
    let c2 = g.powi(c, 2);
    let c2_plus_1 = g.add2(c2, one);

    let nested_difference = g.sub(a, b_minus_c);
    let nested_division = g.div(a, bc);
    let squared_sum = g.powi(sum_ab, 2);
    let negated_square = g.neg(squared_sum);
    let cube = g.powi(a_minus_b, 3);
    let root = g.sqrt(c2_plus_1);
    let cube_over_root = g.div(cube, root);
    let branch = g.select(Cmp::Lt, a, b, a_minus_b, bc);
    let branch_c = g.mul2(branch, c);
    let two_minus_branch = g.sub(two, branch_c);
    let angle = g.atan2(a_minus_b, c);
    let low = g.min(a, b);
    let high = g.max(bc, a);
    let angle_low = g.add2(angle, low);
    let angles = g.sub(angle_low, high);
    let trig = {
        let sin_a = g.sin(a);
        let sin2 = g.powi(sin_a, 2);
        let cos_b = g.cos(b);
        let wave = g.mul2(sin2, cos_b);
        let ratio = g.div(ab, c);
        let squash = g.tanh(ratio);
        let a_minus_c = g.sub(a, c);
        let magnitude = g.abs(a_minus_c);
        let direction = g.sign(b);
        let signed = g.mul2(magnitude, direction);
        let difference = g.sub(wave, squash);
        g.add2(difference, signed)
    };
    let decay = {
        let a2 = g.powi(a, 2);
        let minus_a2 = g.neg(a2);
        let e = g.exp(minus_a2);
        let l = g.ln(c2_plus_1);
        g.mul2(e, l)
    };
    let powers = {
        let inverse_cube = g.powi(a, -3);
        let third = g.num(Num::rational(1, 3));
        let cube_root = g.pow(ab, third);
        let minus_half = g.num(Num::rational(-1, 2));
        let inverse_root = g.pow(c, minus_half);
        let fifth = g.powi(b, 5);
        g.add(&[inverse_cube, cube_root, inverse_root, fifth])
    };
    let constants = {
        let tenth = g.constant(0.1);
        let third = g.num(Num::rational(1, 3));
        let tiny = g.constant(-1e-7);
        let a_tenth = g.mul2(a, tenth);
        let tiny_b = g.mul2(tiny, b);
        g.add(&[a_tenth, third, tiny_b])
    };
    let lazy = {
        // selects of one condition (another than `branch`'s, which stays inlined) whose
        // sides square or cube a value of their own
        let p = g.add2(b, c);
        let p2 = g.powi(p, 2);
        let q = g.sub(c, a);
        let q3 = g.powi(q, 3);
        let first = g.select(Cmp::Gt, c, a, p2, q3);
        let p2c = g.mul2(p2, c);
        let q3b = g.add2(q3, b);
        let second = g.select(Cmp::Gt, c, a, p2c, q3b);
        g.sub(first, second)
    };
    vec![
        nested_difference,
        nested_division,
        negated_square,
        cube_over_root,
        two_minus_branch,
        angles,
        trig,
        decay,
        powers,
        constants,
        lazy,
    ]
}

/// The source of `generated/precedence.rs`.
fn generate() -> String {
    let mut g = Graph::new();
    let roots = hazards(&mut g);
    let schedule = Schedule::from_roots(&g, &roots);
    let symbol = |s| {
        let name = Ident::new(&g.symbol_info(s).name, Span::call_site());
        quote!(#name)
    };
    let output = |index: usize, _: &model_dsl::Output, value| {
        let index = Literal::usize_unsuffixed(index);
        quote!(out[#index] = #value;)
    };
    let body = emit(&schedule, &quote!(super::math), symbol, output);
    let count = Literal::usize_unsuffixed(roots.len());
    let function = quote! {
        pub fn outputs(a: f64, b: f64, c: f64) -> [f64; #count] {
            let mut out = [0.0; #count];
            #body
            out
        }
    };
    let file: syn::File = syn::parse2(function).expect("generated code is valid Rust");
    format!(
        "// @generated by tests/it/codegen_compiled.rs: {}\n{}",
        schedule.op_count(),
        prettyplease::unparse(&file)
    )
}

#[test]
fn checked_in_code_is_current() {
    let source = generate();
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        std::fs::write(GENERATED_PATH, &source).expect("write the generated file");
        return;
    }
    assert!(
        include_str!("generated/precedence.rs") == source,
        "{GENERATED_PATH} is stale: regenerate it with UPDATE_GENERATED=1 and review the diff"
    );
}

#[test]
fn compiled_code_computes_what_eval_computes() {
    let mut g = Graph::new();
    let roots = hazards(&mut g);
    let points = [
        [0.3, -1.7, 2.2],
        [-2.5, 0.4, 0.9],
        [1.1, 1.3, -0.6],
        [0.0, 2.0, 1.0],
    ];
    let schedule = Schedule::from_roots(&g, &roots);
    for [a, b, c] in points {
        let value_of = |s: SymId| [a, b, c][s.index()];
        let scheduled = schedule.eval(value_of);
        let compiled = generated::outputs(a, b, c);
        for (i, (d, x)) in scheduled.iter().zip(&compiled).enumerate() {
            let same = d.to_bits() == x.to_bits() || (d.is_nan() && x.is_nan());
            assert!(
                same,
                "output {i} at {:?}: schedule {d:?}, compiled {x:?}",
                [a, b, c]
            );
        }
        if let Some(wrong) = g.disagreement(&roots, value_of, &scheduled) {
            panic!("at {:?}: {wrong}", [a, b, c]);
        }
    }
}
