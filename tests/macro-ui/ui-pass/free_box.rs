//! The free box (a `free` frame, a full inertia tensor) and its Euler-angle twin compile
//! and evaluate.

include!("../../models/free_box.rs");

fn main() {
    use vehicle::nalgebra::SVector;
    use vehicle::Model;
    let x = SVector::from_fn(|i, _| 0.1 * (i as f64 + 1.0));
    let u = SVector::zeros();
    assert!(FreeBox::default().rhs(0.0, &x, &u).iter().all(|v| v.is_finite()));
    assert!(EulerBox::default().rhs(0.0, &x, &u).iter().all(|v| v.is_finite()));
    assert_eq!(FreeBox::STATE_NAMES[4], "pitch");
    assert_eq!(FreeBox::STATE_NAMES[10], "q");
}
