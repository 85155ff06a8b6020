//! The `model!` macro's diagnostics and accepted models, through trybuild: every check
//! of the language fails to compile with its message at the offending token
//! (`ui/<category>/<case>.rs`, expected output in the `.stderr` next to each), and
//! the textbook models and a model using every feature compile and evaluate
//! (`ui-pass/`). One `TestCases`, so trybuild builds all cases in one crate.
//!
//! Regenerate the snapshots with `TRYBUILD=overwrite cargo test -p macro-ui`.

#[test]
fn model_macro() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui/*/*.rs");
    t.pass("ui-pass/*.rs");
}
