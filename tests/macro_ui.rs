//! The `model!` macro's diagnostics and accepted models, through trybuild: every check
//! of the language fails to compile with its message at the offending token
//! (`tests/ui/<category>/<case>.rs`, expected output in the `.stderr` next to each), and
//! the textbook models and a model using every feature compile and evaluate
//! (`tests/ui-pass/`). One `TestCases`, so trybuild builds all cases in one crate.
//!
//! Regenerate the snapshots with `TRYBUILD=overwrite cargo test --test macro_ui`.

#[test]
fn model_macro() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*/*.rs");
    t.pass("tests/ui-pass/*.rs");
}
