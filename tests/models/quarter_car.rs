// The quarter car, declared once for the generated-code tests and the compile-pass suite.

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
