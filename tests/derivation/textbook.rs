//! Textbook equations derived exactly: symbolic equality after expansion, and numeric
//! equality at random states to 1e-12 relative.

use vehicle_dynamics::derived::{close, Derived, Method};
use vehicle_dynamics::rng::Rng;
use vehicle_dynamics::text::expr;

use crate::models;

/// Asserts that state `name`'s rate is `expected` symbolically and numerically.
fn assert_rate(d: &mut Derived, name: &str, expected: &str) {
    let index = d.state_index(name);
    let derived = d.state_space.rhs[index];
    let expected_id = expr(&mut d.system.graph, expected);
    let graph = &mut d.system.graph;
    assert!(
        graph.equivalent(derived, expected_id),
        "rate of `{name}` differs from {expected}"
    );
    let mut rng = Rng::new(7);
    for _ in 0..20 {
        let x = d.random_state(&mut rng, 0.3);
        let u = d.random_inputs(&mut rng, 0.05);
        let values = d.eval(&[derived, expected_id], &x, &u);
        assert!(close(values[0], values[1], 1e-12), "{name}: {values:?}");
    }
}

#[test]
fn quarter_car_derives_the_seed_equations_2_1_and_2_2() {
    for method in [Method::Kane, Method::Lagrange] {
        let mut d = Derived::new(&models::quarter_car(), method);
        assert_rate(&mut d, "zs", "zs_dot");
        assert_rate(
            &mut d,
            "zs_dot",
            "(-ks*(zs - zu) - cs*(zs_dot - zu_dot))/ms",
        );
        assert_rate(
            &mut d,
            "zu_dot",
            "(ks*(zs - zu) + cs*(zs_dot - zu_dot) - kt*(zu - zr))/mu",
        );
    }
}

#[test]
fn half_car_derives_the_seed_equations_2_3_to_2_6() {
    for method in [Method::Kane, Method::Lagrange] {
        let mut d = Derived::new(&models::half_car(), method);
        // suspension forces, positive in compression: F = k (zu - z_corner) + c (...)
        let f_front = "(ksf*(zuf - (zs - a*theta)) + csf*(zuf_dot - (zs_dot - a*theta_dot)))";
        let f_rear = "(ksr*(zur - (zs + b*theta)) + csr*(zur_dot - (zs_dot + b*theta_dot)))";
        assert_rate(&mut d, "zs_dot", &format!("({f_front} + {f_rear})/ms"));
        assert_rate(
            &mut d,
            "theta_dot",
            &format!("(-a*{f_front} + b*{f_rear})/iyy"),
        );
        assert_rate(
            &mut d,
            "zuf_dot",
            &format!("(kt*(zrf - zuf) - {f_front})/muf"),
        );
        assert_rate(
            &mut d,
            "zur_dot",
            &format!("(kt*(zrr - zur) - {f_rear})/mur"),
        );
    }
}

#[test]
fn ride7_matches_the_hand_written_ride_equations() {
    use vehicle_dynamics::reference::{ride7_rhs, Ride7Params};
    let d = Derived::new(&models::ride7(), Method::Kane);
    let names = [
        "zs",
        "theta",
        "phi",
        "zu_fl",
        "zu_fr",
        "zu_rl",
        "zu_rr",
        "zs_dot",
        "theta_dot",
        "phi_dot",
        "zu_fl_dot",
        "zu_fr_dot",
        "zu_rl_dot",
        "zu_rr_dot",
    ];
    let order: Vec<usize> = names.iter().map(|n| d.state_index(n)).collect();
    let inputs: Vec<usize> = ["zr_fl", "zr_fr", "zr_rl", "zr_rr"]
        .iter()
        .map(|n| {
            let sym = d.system.graph.find_symbol(n).unwrap();
            d.state_space.inputs.iter().position(|&s| s == sym).unwrap()
        })
        .collect();
    let mut rng = Rng::new(11);
    for _ in 0..50 {
        let x_ref: [f64; 14] = std::array::from_fn(|_| rng.uniform(-0.2, 0.2));
        let zr: [f64; 4] = std::array::from_fn(|_| rng.uniform(-0.05, 0.05));
        let mut x = vec![0.0; 14];
        let mut u = vec![0.0; 4];
        for (k, &i) in order.iter().enumerate() {
            x[i] = x_ref[k];
        }
        for (k, &i) in inputs.iter().enumerate() {
            u[i] = zr[k];
        }
        let derived = d.rhs(&x, &u);
        let expected = ride7_rhs(&Ride7Params::default(), &x_ref, &zr);
        for (k, &i) in order.iter().enumerate() {
            assert!(
                close(derived[i], expected[k], 1e-12),
                "{}: {} vs {}",
                names[k],
                derived[i],
                expected[k]
            );
        }
    }
}

#[test]
fn planar_body_with_body_fixed_speeds() {
    let mut d = Derived::new(&models::planar_body(), Method::Kane);
    assert_rate(&mut d, "x", "vx*cos(psi) - vy*sin(psi)");
    assert_rate(&mut d, "y", "vx*sin(psi) + vy*cos(psi)");
    assert_rate(&mut d, "psi", "r");
    assert_rate(&mut d, "vx", "fx/m + vy*r");
    assert_rate(&mut d, "vy", "fy/m - vx*r");
    assert_rate(&mut d, "r", "mz/iz");
    let outputs = d.state_space.outputs.clone();
    let expected_vx = expr(&mut d.system.graph, "vx + cy*r");
    let expected_vy = expr(&mut d.system.graph, "vy + cx*r");
    assert_eq!(
        outputs,
        vec![expected_vx, expected_vy],
        "velocity of a corner in body axes"
    );
}

#[test]
fn pendulum_matches_the_textbook() {
    for method in [Method::Kane, Method::Lagrange] {
        let mut d = Derived::new(&models::pendulum(), method);
        assert_rate(&mut d, "theta_dot", "-g/l*sin(theta)");
    }
}

#[test]
fn double_pendulum_matches_the_textbook() {
    for method in [Method::Kane, Method::Lagrange] {
        let d = Derived::new(&models::double_pendulum(), method);
        let (m1, m2, l1, l2, g) = (2.0, 1.5, 0.8, 0.6, 9.81);
        let idx = ["th1", "th2", "th1_dot", "th2_dot"].map(|n| d.state_index(n));
        let mut rng = Rng::new(3);
        for _ in 0..30 {
            let s: [f64; 4] = std::array::from_fn(|_| rng.uniform(-2.0, 2.0));
            let mut x = vec![0.0; 4];
            for k in 0..4 {
                x[idx[k]] = s[k];
            }
            let [t1, t2, w1, w2] = s;
            let delta = t1 - t2;
            // (m1+m2) l1 α1 + m2 l2 cos δ α2 = −m2 l2 w2² sin δ − (m1+m2) g sin θ1
            // m2 l1 cos δ α1 + m2 l2 α2     =  m2 l1 w1² sin δ − m2 g sin θ2
            let (a11, a12) = ((m1 + m2) * l1, m2 * l2 * delta.cos());
            let (a21, a22) = (m2 * l1 * delta.cos(), m2 * l2);
            let b1 = -m2 * l2 * w2 * w2 * delta.sin() - (m1 + m2) * g * t1.sin();
            let b2 = m2 * l1 * w1 * w1 * delta.sin() - m2 * g * t2.sin();
            let det = a11 * a22 - a12 * a21;
            let alpha1 = (b1 * a22 - a12 * b2) / det;
            let alpha2 = (a11 * b2 - a21 * b1) / det;
            let rhs = d.rhs(&x, &[]);
            assert!(
                close(rhs[idx[2]], alpha1, 1e-12),
                "{method:?}: {} vs {alpha1}",
                rhs[idx[2]]
            );
            assert!(
                close(rhs[idx[3]], alpha2, 1e-12),
                "{method:?}: {} vs {alpha2}",
                rhs[idx[3]]
            );
        }
    }
}

#[test]
fn kane_and_lagrange_agree_wherever_both_apply() {
    for model in [
        models::quarter_car(),
        models::half_car(),
        models::ride7(),
        models::pendulum(),
        models::double_pendulum(),
    ] {
        let kane = Derived::new(&model, Method::Kane);
        let lagrange = Derived::new(&model, Method::Lagrange);
        let mut rng = Rng::new(5);
        for _ in 0..20 {
            let x = kane.random_state(&mut rng, 0.5);
            let u = kane.random_inputs(&mut rng, 0.05);
            let (a, b) = (kane.rhs(&x, &u), lagrange.rhs(&x, &u));
            for (i, (p, q)) in a.iter().zip(&b).enumerate() {
                assert!(
                    close(*p, *q, 1e-12),
                    "{}: state {i}: {p} vs {q}",
                    model.name
                );
            }
        }
    }
}
