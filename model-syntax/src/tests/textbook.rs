//! The textbook models written in the `model!` language parse into exactly the IR the
//! builder makes in `tests/derivation/models.rs`, and resolve.

use model_dsl::mechanics::System;

use super::ir_parts::{unlocated, without_spans_and_docs};
use super::parse_ok;
use super::sources::{textbook, QUARTER_CAR};

#[test]
fn quarter_car_is_the_builders_model() {
    let parsed = parse_ok(QUARTER_CAR);
    let built = super::builder_models::quarter_car();
    assert_eq!(without_spans_and_docs(parsed.model), built);
}

#[test]
fn every_textbook_model_is_the_builders_model() {
    for (source, built) in textbook() {
        let parsed = parse_ok(source);
        assert_eq!(
            without_spans_and_docs(parsed.model),
            built,
            "{}",
            built.name
        );
    }
}

#[test]
fn every_textbook_model_resolves() {
    for (source, built) in textbook() {
        let parsed = parse_ok(source);
        if let Err(diags) = System::from_model(&parsed.model) {
            panic!("{}: {diags:?}", built.name);
        }
    }
}

#[test]
fn every_declaration_and_expression_is_located() {
    for (source, built) in textbook() {
        let parsed = parse_ok(source);
        let missing = unlocated(&parsed.model, &parsed.spans);
        assert!(missing.is_empty(), "{}: {missing:?}", built.name);
    }
}
