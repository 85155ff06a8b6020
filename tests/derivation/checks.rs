//! Each check triggers on a model with exactly that mistake, and names the declaration.

use model_dsl::ir::Model;
use model_dsl::{derive, Diagnostic, Method, Severity, SpanId};

use crate::models::{e, quarter_car, v};

fn diagnostics(model: &Model) -> Vec<Diagnostic> {
    match derive(model, Method::Kane) {
        Ok(d) => d.warnings,
        Err(d) => d,
    }
}

/// The only error (or warning) of `model`, asserting its text contains `needle`.
fn single(model: &Model, severity: Severity, needle: &str) -> Diagnostic {
    let found: Vec<Diagnostic> = diagnostics(model)
        .into_iter()
        .filter(|d| d.severity == severity)
        .collect();
    assert_eq!(found.len(), 1, "expected one {severity:?}, got {found:#?}");
    assert!(
        found[0].message.contains(needle),
        "`{}` lacks `{needle}`",
        found[0].message
    );
    found[0].clone()
}

#[test]
fn unknown_name_suggests_the_closest() {
    let mut m = quarter_car();
    m.elements[0].stretch = e("zs - zuu").at(Some(SpanId(9)));
    let d = single(
        &m,
        Severity::Error,
        "unknown name `zuu`; did you mean `zu`?",
    );
    assert_eq!(d.span, Some(SpanId(9)));
}

#[test]
fn duplicate_declaration() {
    let mut m = quarter_car();
    m.param("ks", "N/m", 1.0);
    m.params.last_mut().unwrap().decl.span = Some(SpanId(4));
    let d = single(&m, Severity::Error, "`ks` is declared more than once");
    assert_eq!(d.span, Some(SpanId(4)));
}

#[test]
fn unused_parameter_is_a_warning() {
    let mut m = quarter_car();
    m.param("unused_rate", "N/m", 1.0);
    m.params.last_mut().unwrap().decl.span = Some(SpanId(2));
    let d = single(
        &m,
        Severity::Warning,
        "`unused_rate` is declared but never used",
    );
    assert_eq!(d.span, Some(SpanId(2)));
    assert!(
        derive(&m, Method::Kane).is_ok(),
        "a warning must not stop the derivation"
    );
}

#[test]
fn small_angle_on_a_length() {
    let mut m = quarter_car();
    m.assume_small("zs");
    m.coords[0].decl.span = Some(SpanId(1));
    let d = single(
        &m,
        Severity::Error,
        "`assume small` needs an angle, but `zs` has unit m",
    );
    assert_eq!(d.span, Some(SpanId(1)));
}

#[test]
fn small_angle_on_a_non_coordinate() {
    let mut m = quarter_car();
    m.small.push(("ks".to_owned(), Some(SpanId(6))));
    let d = single(&m, Severity::Error, "`ks` is not a coordinate");
    assert_eq!(d.span, Some(SpanId(6)));
}

#[test]
fn coordinate_without_kinematic_equation() {
    let mut m = quarter_car();
    m.coord_with_rate("drift", "m", e("0"));
    m.coords.last_mut().unwrap().decl.span = Some(SpanId(3));
    let d = single(
        &m,
        Severity::Error,
        "coordinate `drift` has no kinematic equation",
    );
    assert_eq!(d.span, Some(SpanId(3)));
}

#[test]
fn speed_without_inertia() {
    let mut m = quarter_car();
    m.speed("spin", "rad/s");
    m.coord_with_rate("angle", "rad", e("spin"));
    m.speeds.last_mut().unwrap().decl.span = Some(SpanId(8));
    let d = single(&m, Severity::Error, "speed `spin` has no inertia");
    assert_eq!(d.span, Some(SpanId(8)));
}

#[test]
fn structurally_singular_mass_matrix() {
    // two coordinates that only ever move one body together
    let mut m = Model::new("Singular");
    m.param("m", "kg", 1.0)
        .param("k", "N/m", 1.0)
        .coord("a", "m")
        .coord("b", "m")
        .body("mass", "ground", e("m"), v("0", "0", "a + b"), None)
        .spring("spring", e("a + b"), e("k"));
    single(
        &m,
        Severity::Error,
        "the mass matrix of the speeds `a_dot`, `b_dot` is singular",
    );
}

#[test]
fn damper_on_an_input() {
    let mut m = quarter_car();
    m.damper("tire_damper", e("zu - zr"), e("cs"));
    m.elements.last_mut().unwrap().decl.span = Some(SpanId(5));
    let d = single(
        &m,
        Severity::Error,
        "the stretch of `tire_damper` depends on input `zr`",
    );
    assert_eq!(d.span, Some(SpanId(5)));
}

#[test]
fn unknown_frame() {
    let mut m = quarter_car();
    m.bodies[0].frame = "chassis".to_owned();
    single(&m, Severity::Error, "unknown frame `chassis`");
}

#[test]
fn wrong_arity_and_unknown_function() {
    let mut m = quarter_car();
    m.elements[0].stretch = e("atan2(zs) - zu");
    single(&m, Severity::Error, "`atan2` takes 2 arguments, found 1");
    let mut m = quarter_car();
    m.elements[0].stretch = e("squash(zs) - zu");
    single(&m, Severity::Error, "unknown function `squash`");
}

#[test]
fn circular_let() {
    let mut m = quarter_car();
    m.let_value("p", e("q + zs")).let_value("q", e("p"));
    m.elements[0].stretch = e("p - zu");
    single(&m, Severity::Error, "is defined in terms of itself");
}

#[test]
fn der_of_a_parameter() {
    let mut m = quarter_car();
    m.output("bad", e("der(ks)"));
    single(
        &m,
        Severity::Error,
        "`der` takes the name of a coordinate or a speed",
    );
}

#[test]
fn index_set_errors() {
    let mut m = quarter_car();
    m.let_per_member("x[corner]", vec![e("1"), e("2")]);
    single(&m, Severity::Error, "unknown index set `corner`");
    let mut m = quarter_car();
    m.index_set("corner", &["fl", "fr", "rl", "rr"]);
    m.let_per_member("x[corner]", vec![e("1"), e("2")]);
    let errors = diagnostics(&m);
    assert!(
        errors.iter().any(|d| d
            .message
            .contains("`x` needs one value per member of `corner` (4), found 2")),
        "{errors:?}"
    );
    let mut m = quarter_car();
    m.elements[0].stretch = e("zs[fl] - zu");
    single(&m, Severity::Error, "`zs` is not indexed; remove `[fl]`");
}

#[test]
fn load_nonlinear_in_accelerations() {
    let mut m = quarter_car();
    m.param("aref", "m/s^2", 1.0);
    m.point("hub", "ground", v("0", "0", "zu"));
    m.force(
        "odd",
        "hub",
        "ground",
        v("0", "0", "ms*der(zs_dot)*der(zs_dot)/aref"),
    );
    single(&m, Severity::Error, "is not linear in the accelerations");
}
