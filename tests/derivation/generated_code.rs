//! The code `model!` emits for the quarter car, without the macro: the IR of the
//! derivation tests, derived, generated with `model_items` and pretty-printed, as an
//! insta snapshot (`snapshots/`) that reviews read like ordinary Rust.
//!
//! Regenerate with `INSTA_UPDATE=always cargo test --test derivation generated_code`.

use model_dsl::generate::{model_items, Runtime, Surface};
use model_dsl::Method;
use quote::{format_ident, quote};

use crate::models::quarter_car;

#[test]
fn quarter_car_items() {
    let derivation = model_dsl::derive(&quarter_car(), Method::Kane).expect("derives");
    let surface = Surface {
        ident: format_ident!("QuarterCar"),
        vis: quote!(pub),
        attrs: quote!(#[doc = " Two-mass quarter car."]),
        source: "QuarterCar { ... }".to_owned(),
    };
    let runtime = Runtime {
        path: quote!(::vehicle),
    };
    let tokens = model_items(&derivation, &surface, &runtime);
    let file = syn::parse2::<syn::File>(tokens).expect("the items parse as a file");
    insta::assert_snapshot!(prettyplease::unparse(&file));
}
