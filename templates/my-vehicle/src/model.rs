// The template's vehicle model, declared once: `src/lib.rs` includes it for the FMU and
// C library, and the workspace's FMU checks include it for their native reference run.
// Change it to your vehicle; the export lines in `src/lib.rs` stay as they are.

vehicle::model! {
    /// Quarter car with a two-setting damper: the template's example model.
    pub MyQuarterCar {
        /// Sprung mass (a quarter of the body).
        param ms: kg = 400.0 in 100.0..2000.0;
        /// Unsprung mass (wheel, hub, brake).
        param mu: kg = 40.0 in 5.0..200.0;
        /// Suspension spring rate.
        param ks: N/m = 2.0e4 in 1.0e3..2.0e5;
        /// Damping rate of the soft setting.
        param cs_soft: N*s/m = 1.0e3 in 0.0..2.0e4;
        /// Damping rate of the firm setting.
        param cs_firm: N*s/m = 3.0e3 in 0.0..2.0e4;
        /// Damper setting.
        param setting: choice { soft, firm } = soft;
        /// Tire vertical stiffness.
        param kt: N/m = 2.0e5 in 1.0e4..1.0e6;
        /// Road height under the tire.
        input zr: m;
        coord zs: m;
        coord zu: m;
        body sprung in ground { mass: ms, at: [0, 0, zs] }
        body wheel in ground { mass: mu, at: [0, 0, zu] }
        spring suspension { k: ks, stretch: zs - zu }
        damper suspension_damper { c: cs_soft + setting * (cs_firm - cs_soft), stretch: zs - zu }
        spring tire { k: kt, stretch: zu - zr }
        /// Body vertical acceleration.
        output body_accel = der(zs_dot);
        /// Suspension travel.
        output travel = zs - zu;
    }
}
