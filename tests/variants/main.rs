//! The two HMMWV variants against each other: the consistent derivation (`Hmmwv14`)
//! reduces to the published form (`Hmmwv14Published`) where the coupling terms it keeps
//! vanish, and differs from it where they do not; and the consistent derivation with
//! body-fixed speeds agrees with Kane and Lagrange in inertial coordinates.

mod inertial;

use vehicle::hmmwv::{Hmmwv14, Hmmwv14Params, Hmmwv14Published, Hmmwv14PublishedParams};
use vehicle::nalgebra::SVector;
use vehicle::Model;
use vehicle_dynamics::rng::Rng;

/// Parameters under which every extra coupling of the consistent derivation vanishes:
/// CG on the roll and pitch axes (all heights zero), unsprung masses whose first moment
/// about the CG is zero (`a = b`, equal masses), equal tracks. A CG at ground height is
/// outside the declared range of `hs` (a mathematical limit, not a vehicle), so the
/// parameter structs are built directly rather than through `set_param`.
macro_rules! vanishing {
    ($params:ident) => {
        $params {
            hs: 0.0,
            hrcf: 0.0,
            hrcr: 0.0,
            a: 1.689,
            b: 1.689,
            muf: 129.0,
            mur: 129.0,
            tr: 1.82,
            ..$params::default()
        }
    };
}

/// A random driving state: speeds of a vehicle at 5–35 m/s, small ride motion.
fn random_state(rng: &mut Rng, still_body: bool) -> SVector<f64, 28> {
    let mut x = SVector::<f64, 28>::zeros();
    assert_eq!(Hmmwv14::STATE_NAMES, Hmmwv14Published::STATE_NAMES);
    for (i, name) in Hmmwv14::STATE_NAMES.iter().enumerate() {
        x[i] = match *name {
            "vx" => rng.uniform(5.0, 35.0),
            "vy" => rng.uniform(-1.0, 1.0),
            "r" => rng.uniform(-0.4, 0.4),
            "phi" | "theta" | "phi_dot" | "theta_dot" if still_body => 0.0,
            n if n.starts_with("omega") => 0.0,
            _ => rng.uniform(-0.02, 0.02),
        };
    }
    for wheel in ["omega_fl", "omega_fr", "omega_rl", "omega_rr"] {
        let i = Hmmwv14::STATE_NAMES
            .iter()
            .position(|n| *n == wheel)
            .unwrap();
        x[i] = x[Hmmwv14::IDX_VX] / 0.454 * rng.uniform(0.95, 1.05);
    }
    x
}

fn random_inputs(rng: &mut Rng) -> SVector<f64, { Hmmwv14::NU }> {
    let mut u = SVector::<f64, { Hmmwv14::NU }>::zeros();
    u[Hmmwv14::IN_HANDWHEEL] = rng.uniform(-1.0, 1.0);
    for i in Hmmwv14::IN_DRIVE.into_iter().chain(Hmmwv14::IN_BRAKE) {
        u[i] = rng.uniform(0.0, 200.0);
    }
    for i in Hmmwv14::IN_ROAD {
        u[i] = rng.uniform(-0.01, 0.01);
    }
    for i in Hmmwv14::IN_MU_CHANGE {
        u[i] = rng.uniform(-0.3, 0.3);
    }
    u
}

#[test]
fn the_variants_agree_where_the_extra_couplings_vanish() {
    let (coupled, published) = (
        Hmmwv14::new(vanishing!(Hmmwv14Params)),
        Hmmwv14Published::new(vanishing!(Hmmwv14PublishedParams)),
    );
    let mut rng = Rng::new(21);
    for _ in 0..100 {
        let x = random_state(&mut rng, true);
        let u = random_inputs(&mut rng);
        let (fc, fp) = (coupled.rhs(0.0, &x, &u), published.rhs(0.0, &x, &u));
        for i in 0..28 {
            let scale = 1f64.max(fp[i].abs());
            assert!(
                (fc[i] - fp[i]).abs() <= 1e-10 * scale,
                "{}: coupled {} vs published {}",
                Hmmwv14::STATE_NAMES[i],
                fc[i],
                fp[i]
            );
        }
    }
}

#[test]
fn the_kept_couplings_change_the_response() {
    // with the real geometry, a rolling body accelerates the handling states
    let (coupled, published) = (Hmmwv14::default(), Hmmwv14Published::default());
    let mut rng = Rng::new(4);
    let x = random_state(&mut rng, false);
    let u = random_inputs(&mut rng);
    let (fc, fp) = (coupled.rhs(0.0, &x, &u), published.rhs(0.0, &x, &u));
    let vy = Hmmwv14::IDX_VY;
    assert!(
        (fc[vy] - fp[vy]).abs() > 1e-3 * fp[vy].abs(),
        "{} vs {}",
        fc[vy],
        fp[vy]
    );
}
