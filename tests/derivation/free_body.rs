//! The `free` frame derived: the kinematic equations of the Z-Y-X Euler angles and of the
//! origin, at random states; the Euler-angle box that the free box is compared with at
//! run time derives the same equations by Kane's method and by Lagrange's; and Lagrange's
//! method, which needs speeds that are coordinate rates, refuses the free frame.

use vehicle::Model;
use vehicle_dynamics::derived::{close, Derived, Method};
use vehicle_dynamics::rng::Rng;

mod declared {
    include!("../models/free_box.rs");
}
use declared::{EulerBox, FreeBox};

fn derive(source: &str, method: Method) -> Result<Derived, Vec<model_dsl::Diagnostic>> {
    let parsed = model_syntax::parse_model_text(source).expect("the model parses");
    model_dsl::derive(&parsed.model, method).map(Derived::from_derivation)
}

#[test]
fn free_frame_kinematic_equations() {
    let d = derive(FreeBox::SOURCE, Method::Kane).expect("Kane derives the free box");
    let index = |name: &str| d.state_index(name);
    let mut rng = Rng::new(11);
    for _ in 0..50 {
        let x = d.random_state(&mut rng, 1.0);
        let rhs = d.rhs(&x, &[]);
        let [roll, pitch, yaw] = ["roll", "pitch", "yaw"].map(|n| x[index(n)]);
        let [u, v, w, p, q, r] = ["u", "v", "w", "p", "q", "r"].map(|n| x[index(n)]);
        let (sf, cf) = roll.sin_cos();
        let (st, ct) = pitch.sin_cos();
        let (sp, cp) = yaw.sin_cos();
        // R = Rz(yaw) Ry(pitch) Rx(roll), written out
        let rotation = [
            [cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
            [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
            [-st, ct * sf, ct * cf],
        ];
        let expected = [
            (
                "x",
                rotation[0][0] * u + rotation[0][1] * v + rotation[0][2] * w,
            ),
            (
                "y",
                rotation[1][0] * u + rotation[1][1] * v + rotation[1][2] * w,
            ),
            (
                "z",
                rotation[2][0] * u + rotation[2][1] * v + rotation[2][2] * w,
            ),
            ("roll", p + (q * sf + r * cf) * st / ct),
            ("pitch", q * cf - r * sf),
            ("yaw", (q * sf + r * cf) / ct),
        ];
        for (name, value) in expected {
            assert!(
                close(rhs[index(name)], value, 1e-12),
                "rate of {name}: {} vs {value}",
                rhs[index(name)]
            );
        }
    }
}

#[test]
fn euler_angle_box_kane_and_lagrange_agree() {
    let kane = derive(EulerBox::SOURCE, Method::Kane).expect("Kane derives it");
    let lagrange = derive(EulerBox::SOURCE, Method::Lagrange).expect("Lagrange derives it");
    let mut rng = Rng::new(13);
    for _ in 0..20 {
        let x = kane.random_state(&mut rng, 0.8);
        let (a, b) = (kane.rhs(&x, &[]), lagrange.rhs(&x, &[]));
        for (i, (k, l)) in a.iter().zip(&b).enumerate() {
            assert!(close(*k, *l, 1e-10), "state {i}: {k} vs {l}");
        }
    }
}

#[test]
fn lagrange_refuses_the_free_frame() {
    let Err(errors) = derive(FreeBox::SOURCE, Method::Lagrange) else {
        panic!("Lagrange derived body-fixed speeds");
    };
    let messages: Vec<String> = errors.iter().map(|e| e.message.clone()).collect();
    assert!(
        messages
            .iter()
            .any(|m| m.contains("Lagrange's equations need every coordinate's rate to be a speed")),
        "{messages:?}"
    );
}
