//! The published HMMWV with its dampers given by force–velocity tables: the compression
//! and rebound rates of the Chrono HMMWV's dampers instead of their mean.
//!
//! No measured force–velocity curve of the HMMWV damper is at hand. The tables are the
//! bilinear (two-slope) curves of the reference's damper rates at the damper, mid-stroke
//! (reference §4, `[P] CH`: front 12 522 N·s/m in compression and 22 460 N·s/m in
//! rebound, rear 14 536 / 35 025 N·s/m, from Chrono's `HMMWV_DoubleWishbone.cpp`),
//! each stated as a ratio to the mean of the two, which is what the published form's
//! linear wheel-rate dampers `csf`, `csr` are (mean × motion ratio², reference §4). The
//! force of each damper is `cs · curve(v)`: the linear damper's coefficient times the
//! table's velocity-equivalent curve, so a table whose values are its breakpoints is the
//! linear damper (the tests check that this variant then equals the published model),
//! and `csf`, `csr` still scale the dampers as in the published form.
//!
//! Beyond ±1 m/s the curves continue with their end slopes (`linear`): the reference
//! gives mid-stroke rates only. Stretch rate is positive in rebound (extension).

crate::hmmwv_published_model! {
    /// HMMWV (M998) 14-DOF, published form, with asymmetric (compression/rebound)
    /// damper curves as tables.
    Hmmwv14DamperTable {
        shock {
            force: cs[corner] * (front_axle[corner] * front_damper(stretch_rate)
                + (1.0 - front_axle[corner]) * rear_damper(stretch_rate))
        }
        /// 1 at the front corners, 0 at the rear: which axle's curve a damper follows.
        let front_axle[corner] = [1.0, 1.0, 0.0, 0.0];
        /// Front damper force per unit of `csf` against stretch rate (rebound positive):
        /// compression 12 522 and rebound 22 460 N·s/m over their mean 17 491 N·s/m
        /// (reference §4, [P] CH).
        table front_damper(v: m/s) -> m/s = linear {
            v: [-1.0, 0.0, 1.0] (linear, linear),
            values: [-12522.0 / 17491.0, 0.0, 22460.0 / 17491.0],
        }
        /// Rear damper force per unit of `csr`: compression 14 536 and rebound
        /// 35 025 N·s/m over their mean 24 780.5 N·s/m (reference §4, [P] CH).
        table rear_damper(v: m/s) -> m/s = linear {
            v: [-1.0, 0.0, 1.0] (linear, linear),
            values: [-14536.0 / 24780.5, 0.0, 35025.0 / 24780.5],
        }
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::SVector;

    use super::Hmmwv14DamperTable;
    use crate::hmmwv::study::{straight_running_state, NU, NX};
    use crate::hmmwv::Hmmwv14Published;
    use crate::integrate::{rk4_step, Driven};
    use crate::Model;

    /// The variant with each curve's values set to its breakpoints: `cs · v`, the
    /// published linear damper.
    fn linear_tables() -> Hmmwv14DamperTable {
        let mut model = Hmmwv14DamperTable::default();
        for table in ["front_damper", "rear_damper"] {
            for (k, v) in [-1.0, 0.0, 1.0].into_iter().enumerate() {
                model.set_param(&format!("{table}_{k}"), v).unwrap();
            }
        }
        model
    }

    /// A running state with the body moving against the wheels at every corner.
    fn moving_state(seed: f64) -> SVector<f64, NX> {
        let mut x = straight_running_state(&Hmmwv14Published::default(), 20.0);
        for (i, name) in Hmmwv14Published::STATE_NAMES.iter().enumerate() {
            if name.ends_with("_dot") || name.starts_with("zu") || *name == "zs" {
                x[i] += 0.05 * (seed * (i as f64 + 1.0)).sin();
            }
        }
        x
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
    }

    #[test]
    fn with_the_linear_curve_it_is_the_published_model() {
        let (table, published) = (linear_tables(), Hmmwv14Published::default());
        assert_eq!(
            Hmmwv14DamperTable::STATE_NAMES,
            Hmmwv14Published::STATE_NAMES
        );
        let u = SVector::<f64, NU>::from_fn(|i, _| 0.01 * i as f64);
        for seed in [0.3, 1.1, 2.7] {
            let x = moving_state(seed);
            let (a, b) = (table.rhs(0.0, &x, &u), published.rhs(0.0, &x, &u));
            let (ja, jb) = (
                table.jacobian_x(0.0, &x, &u),
                published.jacobian_x(0.0, &x, &u),
            );
            for i in 0..NX {
                assert!(close(a[i], b[i]), "rhs[{i}]: {} vs {}", a[i], b[i]);
                for j in 0..NX {
                    assert!(close(ja[(i, j)], jb[(i, j)]), "jacobian[{i}, {j}]");
                }
            }
        }
    }

    #[test]
    fn the_curves_are_the_compression_and_rebound_rates() {
        let model = Hmmwv14DamperTable::default();
        let published = Hmmwv14Published::default();
        let u = SVector::<f64, NU>::zeros();
        let x = straight_running_state(&model, 20.0);
        let zs_dot = Hmmwv14Published::STATE_NAMES
            .iter()
            .position(|&n| n == "zs_dot")
            .unwrap();
        // the body's heave damping: the sum of the four dampers' slopes against zs_dot
        let heave = |m: &dyn Fn(&SVector<f64, NX>) -> f64, rate: f64| {
            let mut x = x;
            x[zs_dot] = rate;
            m(&x)
        };
        let table_accel = |x: &SVector<f64, NX>| model.rhs(0.0, x, &u)[zs_dot];
        let linear_accel = |x: &SVector<f64, NX>| published.rhs(0.0, x, &u)[zs_dot];
        let p = model.params();
        let mean = 2.0 * (p.csf + p.csr);
        let rebound = 2.0 * (p.csf * 22460.0 / 17491.0 + p.csr * 35025.0 / 24780.5);
        let compression = 2.0 * (p.csf * 12522.0 / 17491.0 + p.csr * 14536.0 / 24780.5);
        let rate = 0.1;
        let (up, down) = (heave(&table_accel, rate), heave(&table_accel, -rate));
        let (linear_up, linear_down) = (heave(&linear_accel, rate), heave(&linear_accel, -rate));
        // the extra deceleration against the linear damper is the extra damping force / m_s
        let ms = p.ms;
        assert!(
            close(up - linear_up, -(rebound - mean) * rate / ms),
            "rebound"
        );
        assert!(
            close(down - linear_down, (compression - mean) * rate / ms),
            "compression"
        );
    }

    #[test]
    fn it_runs_over_a_step_in_the_road() {
        let model = Hmmwv14DamperTable::default();
        let mut x = straight_running_state(&model, 20.0);
        let mut u = SVector::<f64, NU>::zeros();
        for index in Hmmwv14DamperTable::IN_ROAD {
            u[index] = 0.02;
        }
        let driven = Driven::new(&model, &u);
        for step in 0..2000 {
            x = rk4_step(&driven, step as f64 * 1e-3, &x, 1e-3);
        }
        assert!(x.iter().all(|v| v.is_finite()));
        let zs = Hmmwv14Published::STATE_NAMES
            .iter()
            .position(|&n| n == "zs")
            .unwrap();
        assert!(
            (x[zs] - 0.02).abs() < 5e-3,
            "the body follows the road: {}",
            x[zs]
        );
    }
}
