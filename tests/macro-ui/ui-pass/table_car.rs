//! The quarter car given by tables compiles and evaluates.

include!("../../models/table_car.rs");

fn main() {
    use vehicle::nalgebra::SVector;
    use vehicle::Model;
    let model = TableCar::default();
    let x = SVector::from_fn(|i, _| 0.01 * (i as f64 + 1.0));
    let u = SVector::from_fn(|i, _| 0.001 * (i as f64 + 1.0));
    assert!(model.rhs(0.0, &x, &u).iter().all(|v| v.is_finite()));
    assert!(model.jacobian_x(0.0, &x, &u).iter().all(|v| v.is_finite()));
}
