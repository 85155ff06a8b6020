//! The 7-DOF ride model (an index set, per-member lets, per-member outputs) compiles and evaluates.

include!("../../models/ride7.rs");

fn main() {
    use vehicle::nalgebra::SVector;
    use vehicle::Model;
    let model = Ride7::default();
    let x = SVector::from_fn(|i, _| 0.01 * (i as f64 + 1.0));
    let u = SVector::from_fn(|i, _| 0.001 * (i as f64 + 1.0));
    let dx = model.rhs(0.0, &x, &u);
    assert!(dx.iter().all(|v| v.is_finite()));
    assert_eq!(Ride7::STATE_NAMES.len(), Ride7::NX);
}
