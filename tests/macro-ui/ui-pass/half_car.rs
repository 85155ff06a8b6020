//! The half car (frame with a rotation, points, `pos_z`, small pitch) compiles and evaluates.

include!("../../models/half_car.rs");

fn main() {
    use vehicle::nalgebra::SVector;
    use vehicle::Model;
    let model = HalfCar::default();
    let x = SVector::from_fn(|i, _| 0.01 * (i as f64 + 1.0));
    let u = SVector::from_fn(|i, _| 0.001 * (i as f64 + 1.0));
    let dx = model.rhs(0.0, &x, &u);
    assert!(dx.iter().all(|v| v.is_finite()));
    assert_eq!(HalfCar::STATE_NAMES.len(), HalfCar::NX);
}
