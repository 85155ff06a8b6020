// A quarter car whose suspension is given by tables, declared once for the
// generated-code tests (tables, C source) and the compile-pass suite.

vehicle::model! {
    /// Quarter car with a tabulated spring (bump stop), a digressive damper curve and a
    /// 2-D map of stretch and stretch rate as an output.
    pub TableCar {
        param ms: kg = 400.0;
        param mu: kg = 40.0;
        param kt: N/m = 2.0e5;
        /// Road height under the tire.
        input zr: m;
        coord zs: m;
        coord zu: m;
        body sprung in ground { mass: ms, at: [0, 0, zs] }
        body wheel in ground { mass: mu, at: [0, 0, zu] }
        /// Suspension spring with a bump stop from 0.08 m, held beyond 0.1 m.
        table spring_curve(s: m) -> N = linear {
            s: [-0.1, 0.0, 0.08, 0.1] (linear, hold),
            values: [-3000.0, 0.0, 1600.0, 4000.0],
        }
        /// Digressive damper: force against stretch rate.
        table damper_curve(v: m/s) -> N = pchip {
            v: [-1.0, -0.3, -0.1, 0.0, 0.1, 0.3, 1.0] (linear, linear),
            values: [-2400.0, -1200.0, -600.0, 0.0, 900.0, 1800.0, 3600.0],
        }
        /// A map over stretch and stretch rate (rows: stretch).
        table load_map(s: m, v: m/s) -> N = bilinear {
            s: [-0.1, 0.0, 0.1] (hold, linear),
            v: [-0.5, 0.5] (linear, hold),
            values: [[1.0, 2.0], [3.0, 5.0], [4.0, 9.0]],
        }
        spring suspension { stretch: zs - zu, force: spring_curve(stretch) }
        damper shock { stretch: zs - zu, force: damper_curve(stretch_rate) }
        spring tire { k: kt, stretch: zu - zr }
        output spring_force = spring_curve(zs - zu);
        output damper_force = damper_curve(der(zs) - der(zu));
        output map = load_map(zs - zu, der(zs) - der(zu));
    }
}
