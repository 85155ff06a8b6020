//! Generated code agrees with the run-time derivation of the same source.

use vehicle::nalgebra::SVector;
use vehicle::Model;

use crate::models::QuarterCar;

#[test]
fn quarter_car_rhs_is_the_textbook_one() {
    let model = QuarterCar::default();
    let x = SVector::<f64, 4>::new(0.01, -0.02, 0.3, -0.1);
    let u = SVector::<f64, 1>::new(0.005);
    let p = &model.params;
    let f = model.rhs(0.0, &x, &u);
    let (zs, zu, vs, vu, zr) = (x[0], x[1], x[2], x[3], u[0]);
    let expected_s = (-p.ks * (zs - zu) - p.cs * (vs - vu)) / p.ms;
    let expected_u = (p.ks * (zs - zu) + p.cs * (vs - vu) - p.kt * (zu - zr)) / p.mu;
    assert!((f[2] - expected_s).abs() < 1e-12 * expected_s.abs());
    assert!((f[3] - expected_u).abs() < 1e-12 * expected_u.abs());
    assert_eq!(QuarterCar::STATE_NAMES, ["zs", "zu", "zs_dot", "zu_dot"]);
}
