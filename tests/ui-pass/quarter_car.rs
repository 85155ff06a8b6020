//! The quarter car compiles and evaluates.

vehicle::model! {
    /// Two-mass quarter car.
    pub QuarterCar {
        /// Sprung mass.
        param ms: kg = 400.0;
        param mu: kg = 40.0;
        param ks: N/m = 2.0e4;
        param cs: N*s/m = 1.5e3;
        param kt: N/m = 2.0e5;
        /// Road height under the tire.
        input zr: m;
        coord zs: m;
        coord zu: m;
        body sprung in ground { mass: ms, at: [0, 0, zs] }
        body wheel in ground { mass: mu, at: [0, 0, zu] }
        spring suspension { k: ks, stretch: zs - zu }
        damper suspension_damper { c: cs, stretch: zs - zu }
        spring tire { k: kt, stretch: zu - zr }
        /// Body vertical acceleration.
        output body_accel = der(zs_dot);
    }
}

fn main() {
    use vehicle::nalgebra::SVector;
    use vehicle::Model;
    let model = QuarterCar::default();
    let x = SVector::from_fn(|i, _| 0.01 * (i as f64 + 1.0));
    let u = SVector::from_fn(|i, _| 0.001 * (i as f64 + 1.0));
    let dx = model.rhs(0.0, &x, &u);
    assert!(dx.iter().all(|v| v.is_finite()));
    assert_eq!(QuarterCar::STATE_NAMES.len(), QuarterCar::NX);
}
