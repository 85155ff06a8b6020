//! The `free` frame: it lowers to [`FrameMotion::Free`] with its names in order, and its
//! mistakes (arity, a missing or extra field, a moving parent) are errors at the tokens
//! concerned.

use model_dsl::ir::FrameMotion;
use model_dsl::mechanics::System;
use proc_macro2::Span;

use super::errors::{assert_error, located, position_of};
use super::parse_ok;
use crate::spans::to_syn_error;

#[test]
fn a_free_frame_lowers_with_its_names_in_order() {
    let parsed = parse_ok(
        "M { frame chassis in ground { speeds: [u, v, w, p, q, r], free: [x, y, z, roll, pitch, yaw] } }",
    );
    let FrameMotion::Free { coords, speeds } = &parsed.model.frames[0].motion else {
        panic!("a free frame")
    };
    let names = |decls: &[model_dsl::ir::Decl; 6]| decls.each_ref().map(|d| d.name.clone());
    assert_eq!(names(coords), ["x", "y", "z", "roll", "pitch", "yaw"]);
    assert_eq!(names(speeds), ["u", "v", "w", "p", "q", "r"]);
    let system = System::from_model(&parsed.model).expect("a free frame resolves");
    assert_eq!(system.coords.len(), 6);
    assert_eq!(system.speeds.len(), 6);
}

#[test]
fn free_frame_mistakes() {
    let cases = [
        (
            "M { frame f in ground { free: [x, y, z, roll, pitch], speeds: [u, v, w, p, q, r] } }",
            "[x, y",
            "a free frame has six coordinates `[x, y, z, roll, pitch, yaw]`; found 5",
        ),
        (
            "M { frame f in ground { free: [x, y, z, roll, pitch, yaw], speeds: [u, v, r] } }",
            "[u, v",
            "a free frame has six speeds `[u, v, w, p, q, r]`; found 3",
        ),
        (
            "M { frame f in ground { free: [x, y, z, roll, pitch, yaw] } }",
            "f in",
            "a free frame needs both `free: [x, y, z, roll, pitch, yaw]` and `speeds:",
        ),
        (
            "M { frame f in ground { free: [x, y, z, a, b, c], speeds: [u, v, w, p, q, r], rotate: [z(c)] } }",
            "f in",
            "remove `at`, `rotate` and `planar`",
        ),
        (
            "M { frame f in ground { free: [x, y, z, a, b, c], planar: [x, y, c], speeds: [u, v, w, p, q, r] } }",
            "f in",
            "remove `at`, `rotate` and `planar`",
        ),
        (
            "M { frame f in ground { free: x, speeds: [u, v, w, p, q, r] } }",
            "x, speeds",
            "list the names in brackets",
        ),
        (
            "M { frame f in ground { planar: [x, y, c], speeds: [u, v, w, p, q, r] } }",
            "[u, v",
            "found 6",
        ),
    ];
    for (source, at, message) in cases {
        assert_error(source, at, message);
    }
}

#[test]
fn a_free_frame_moves_in_ground() {
    let source = "M { coord h: m; frame base in ground { at: [0, 0, h] } \
        frame f in base { free: [x, y, z, a, b, c], speeds: [u, v, w, p, q, r] } }";
    let parsed = parse_ok(source);
    let diags = System::from_model(&parsed.model).expect_err("a moving parent");
    let error = to_syn_error(&diags, &parsed.spans, Span::call_site()).expect("errors");
    let errors = located(error);
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(
        errors[0]
            .0
            .starts_with("free frame `f` must move in `ground`"),
        "{errors:?}"
    );
    assert_eq!(errors[0].1, position_of(source, "base {"));
}
