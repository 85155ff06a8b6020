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
        .frame(
            "body",
            "ground",
            v("0", "0", "zs"),
            vec![(Axis::Y, e("theta"))],
        )
        .point("front", "body", v("a", "0", "0"))
        .point("rear", "body", v("-b", "0", "0"))
        .body(
            "sprung",
            "body",
            e("ms"),
            v("0", "0", "0"),
            Some(v("0", "iyy", "0")),
        )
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

/// 7-DOF ride model: heave, pitch and roll of a sprung body on four corners, each with
/// an unsprung mass on a tire spring. Parameters are the HMMWV wheel rates of §4.
pub fn ride7() -> Model {
    let p = vehicle_dynamics::reference::Ride7Params::default();
    let mut m = Model::new("Ride7");
    m.index_set("corner", &["fl", "fr", "rl", "rr"])
        .param("ms", "kg", p.ms)
        .param("ixx", "kg*m^2", p.ixx)
        .param("iyy", "kg*m^2", p.iyy)
        .param("muf", "kg", p.muf)
        .param("mur", "kg", p.mur)
        .param("a", "m", p.a)
        .param("b", "m", p.b)
        .param("tf", "m", p.tf)
        .param("tr", "m", p.tr)
        .param("ksf", "N/m", p.ksf)
        .param("ksr", "N/m", p.ksr)
        .param("csf", "N*s/m", p.csf)
        .param("csr", "N*s/m", p.csr)
        .param("kt", "N/m", p.kt)
        .input("zr[corner]", "m")
        .coord("zs", "m")
        .coord("theta", "rad")
        .coord("phi", "rad")
        .coord("zu[corner]", "m")
        .assume_small("theta")
        .assume_small("phi")
        .let_per_member("x[corner]", vec![e("a"), e("a"), e("-b"), e("-b")])
        .let_per_member(
            "y[corner]",
            vec![e("tf/2"), e("-tf/2"), e("tr/2"), e("-tr/2")],
        )
        .let_per_member("mu[corner]", vec![e("muf"), e("muf"), e("mur"), e("mur")])
        .let_per_member("ks[corner]", vec![e("ksf"), e("ksf"), e("ksr"), e("ksr")])
        .let_per_member("cs[corner]", vec![e("csf"), e("csf"), e("csr"), e("csr")])
        .frame(
            "body",
            "ground",
            v("0", "0", "zs"),
            vec![(Axis::X, e("phi")), (Axis::Y, e("theta"))],
        )
        .point("top[corner]", "body", v("x[corner]", "y[corner]", "0"))
        .body(
            "sprung",
            "body",
            e("ms"),
            v("0", "0", "0"),
            Some(v("ixx", "iyy", "0")),
        )
        .body(
            "wheel[corner]",
            "ground",
            e("mu[corner]"),
            v("x[corner]", "y[corner]", "zu[corner]"),
            None,
        )
        .spring(
            "susp[corner]",
            e("pos_z(top[corner]) - zu[corner]"),
            e("ks[corner]"),
        )
        .damper(
            "damp[corner]",
            e("pos_z(top[corner]) - zu[corner]"),
            e("cs[corner]"),
        )
        .spring("tire[corner]", e("zu[corner] - zr[corner]"), e("kt"));
    m
}

/// A rigid body moving in the plane with body-fixed speeds `vx, vy, r`, pushed by
/// input forces and a yaw moment at its mass centre.
pub fn planar_body() -> Model {
    let mut m = Model::new("PlanarBody");
    m.param("m", "kg", 1500.0)
        .param("iz", "kg*m^2", 2500.0)
        .input("fx", "N")
        .input("fy", "N")
        .input("mz", "N*m")
        .planar_frame("vehicle", "ground", ["x", "y", "psi"], ["vx", "vy", "r"])
        .point("cg", "vehicle", v("0", "0", "0"))
        .param("cx", "m", 1.2)
        .param("cy", "m", 0.8)
        .param("cz", "m", 0.3)
        .point("corner", "vehicle", v("cx", "-cy", "cz"))
        .output("corner_vx", e("vel_x(corner, vehicle)"))
        .output("corner_vy", e("vel_y(corner, vehicle)"))
        .body(
            "chassis",
            "vehicle",
            e("m"),
            v("0", "0", "0"),
            Some(v("0", "0", "iz")),
        )
        .force("push", "cg", "vehicle", v("fx", "fy", "0"))
        .torque("yaw_moment", "vehicle", "vehicle", v("0", "0", "mz"));
    m
}

/// A simple pendulum swinging in the x-z plane.
pub fn pendulum() -> Model {
    let mut m = Model::new("Pendulum");
    m.param("m", "kg", 2.0)
        .param("l", "m", 0.8)
        .param("g", "m/s^2", 9.81)
        .coord("theta", "rad")
        .frame(
            "arm",
            "ground",
            v("0", "0", "0"),
            vec![(Axis::Y, e("theta"))],
        )
        .body("bob", "arm", e("m"), v("0", "0", "-l"), None)
        .gravity(e("g"));
    m
}

/// A double pendulum with absolute angles: the second arm hangs from the first bob.
pub fn double_pendulum() -> Model {
    let mut m = Model::new("DoublePendulum");
    m.param("m1", "kg", 2.0)
        .param("m2", "kg", 1.5)
        .param("l1", "m", 0.8)
        .param("l2", "m", 0.6)
        .param("g", "m/s^2", 9.81)
        .coord("th1", "rad")
        .coord("th2", "rad")
        .frame(
            "arm1",
            "ground",
            v("0", "0", "0"),
            vec![(Axis::Y, e("th1"))],
        )
        .point("elbow", "arm1", v("0", "0", "-l1"))
        .frame(
            "arm2",
            "ground",
            v("pos_x(elbow)", "0", "pos_z(elbow)"),
            vec![(Axis::Y, e("th2"))],
        )
        .body("bob1", "arm1", e("m1"), v("0", "0", "-l1"), None)
        .body("bob2", "arm2", e("m2"), v("0", "0", "-l2"), None)
        .gravity(e("g"));
    m
}
