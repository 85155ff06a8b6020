//! What `model!` costs at compile time for the largest model, the 28-state HMMWV
//! published form: (a) parsing its source and deriving it (resolution, Kane's method,
//! small-angle truncation, state space), (b) the same plus generating the tokens of its
//! items (`model_items`: CSE schedules of `rhs`, Jacobians and outputs, and the code).
//! The operation counts of the generated functions after CSE are printed once.

use std::hint::black_box;

use criterion::Criterion;
use model_dsl::generate::{figures, model_items, Runtime, Surface};
use model_dsl::{Derivation, Method};
use quote::quote;
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::Model;

const NAME: &str = "Hmmwv14Published";

/// Parses the model's declaration and derives it.
fn parse_and_derive() -> Derivation {
    let source = <Hmmwv14Published as Model<
        { Hmmwv14Published::NX },
        { Hmmwv14Published::NU },
        { Hmmwv14Published::NY },
    >>::SOURCE;
    let parsed = model_syntax::parse_model_text(black_box(source)).expect("the model parses");
    model_dsl::derive(&parsed.model, Method::Kane).expect("the model derives")
}

/// Parses, derives and generates the model's items, as the macro does.
fn expand() -> proc_macro2::TokenStream {
    let derivation = parse_and_derive();
    let surface = Surface {
        ident: quote::format_ident!("{}", NAME),
        vis: quote!(pub),
        attrs: quote!(),
        source: String::new(),
    };
    let runtime = Runtime {
        path: quote!(::vehicle),
    };
    model_items(&derivation, &surface, &runtime)
}

pub fn bench(c: &mut Criterion) {
    let counts = figures(&parse_and_derive());
    eprintln!("{NAME} after CSE:");
    eprintln!("  rhs:        {}", counts.rhs);
    eprintln!("  jacobian_x: {}", counts.jacobian_x);
    eprintln!("  jacobian_u: {}", counts.jacobian_u);
    eprintln!("  outputs:    {}", counts.outputs);
    let mut group = c.benchmark_group("derive");
    group.bench_function("parse + derive", |b| b.iter(parse_and_derive));
    group.bench_function("parse + derive + generate", |b| b.iter(expand));
    group.finish();
}
