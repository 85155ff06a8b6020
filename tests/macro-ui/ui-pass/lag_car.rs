//! The model with first-order states compiles and evaluates.

include!("../../models/lag_car.rs");

fn main() {
    use vehicle::nalgebra::SVector;
    use vehicle::Model;
    let model = LagCar::default();
    let x = SVector::from_fn(|i, _| 0.01 * (i as f64 + 1.0));
    let u = SVector::from_fn(|i, _| 0.001 * (i as f64 + 1.0));
    assert!(model.rhs(0.0, &x, &u).iter().all(|v| v.is_finite()));
}
