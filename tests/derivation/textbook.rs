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
        assert_rate(&mut d, "zs_dot", "(-ks*(zs - zu) - cs*(zs_dot - zu_dot))/ms");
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
        assert_rate(&mut d, "theta_dot", &format!("(-a*{f_front} + b*{f_rear})/iyy"));
        assert_rate(&mut d, "zuf_dot", &format!("(kt*(zrf - zuf) - {f_front})/muf"));
        assert_rate(&mut d, "zur_dot", &format!("(kt*(zrr - zur) - {f_rear})/mur"));
    }
}
