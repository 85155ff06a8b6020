//! The small models the derivation tests share, declared as IR (no equation of motion
//! anywhere: bodies, springs, dampers and loads only).

use model_dsl::ir::{parse_expr, Axis, Expr, Model};

/// Parses an expression of a test model.
pub fn e(text: &str) -> Expr {
    parse_expr(text).unwrap_or_else(|d| panic!("{text}: {d}"))
}

pub fn v(x: &str, y: &str, z: &str) -> [Expr; 3] {
    [e(x), e(y), e(z)]
}

/// Two-mass quarter car on a road input `zr`.
pub fn quarter_car() -> Model {
    let mut m = Model::new("QuarterCar");
    m.param("ms", "kg", 400.0)
        .param("mu", "kg", 40.0)
        .param("ks", "N/m", 2.0e4)
        .param("cs", "N*s/m", 1.5e3)
        .param("kt", "N/m", 2.0e5)
        .input("zr", "m")
        .coord("zs", "m")
        .coord("zu", "m")
        .body("sprung", "ground", e("ms"), v("0", "0", "zs"), None)
        .body("wheel", "ground", e("mu"), v("0", "0", "zu"), None)
        .spring("suspension", e("zs - zu"), e("ks"))
        .damper("suspension_damper", e("zs - zu"), e("cs"))
        .spring("tire", e("zu - zr"), e("kt"));
    m
}

/// Half car: a pitching body on front and rear suspensions (small pitch, nose down
/// positive) with the body corners as points of the body frame.
pub fn half_car() -> Model {
    let mut m = Model::new("HalfCar");
    m.param("ms", "kg", 1000.0)
        .param("iyy", "kg*m^2", 1500.0)
        .param("muf", "kg", 40.0)
        .param("mur", "kg", 45.0)
        .param("a", "m", 1.2)
        .param("b", "m", 1.5)
        .param("ksf", "N/m", 2.2e4)
        .param("ksr", "N/m", 2.5e4)
        .param("csf", "N*s/m", 1.5e3)
        .param("csr", "N*s/m", 1.7e3)
        .param("kt", "N/m", 2.0e5)
        .input("zrf", "m")
        .input("zrr", "m")
        .coord("zs", "m")
        .coord("theta", "rad")
        .coord("zuf", "m")
        .coord("zur", "m")
        .assume_small("theta")
        .frame("body", "ground", v("0", "0", "zs"), vec![(Axis::Y, e("theta"))])
        .point("front", "body", v("a", "0", "0"))
        .point("rear", "body", v("-b", "0", "0"))
        .body("sprung", "body", e("ms"), v("0", "0", "0"), Some(v("0", "iyy", "0")))
        .body("wheel_f", "ground", e("muf"), v("a", "0", "zuf"), None)
        .body("wheel_r", "ground", e("mur"), v("-b", "0", "zur"), None)
        .spring("susp_f", e("pos_z(front) - zuf"), e("ksf"))
        .damper("damp_f", e("pos_z(front) - zuf"), e("csf"))
        .spring("susp_r", e("pos_z(rear) - zur"), e("ksr"))
        .damper("damp_r", e("pos_z(rear) - zur"), e("csr"))
        .spring("tire_f", e("zuf - zrf"), e("kt"))
        .spring("tire_r", e("zur - zrr"), e("kt"));
    m
}
