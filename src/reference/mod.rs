//! Independent hand-written implementations of the reference equations
//! (`shared/reference/model-reference.md`), written straight from the formulas, with no
//! symbolic engine involved: what derived models are compared with and timed against.
//! [`hmmwv`] is the published 14-DOF HMMWV model, generic over [`scalar::Scalar`] so it
//! also gives exact derivatives through dual numbers; [`model_order`] maps the generated
//! model's parameters, states and inputs onto it.

pub mod hmmwv;
pub mod model_order;
pub mod scalar;

/// Parameters of the 7-DOF ride model (§2.1 without the handling coupling).
#[derive(Clone, Copy, Debug)]
pub struct Ride7Params {
    pub ms: f64,
    pub ixx: f64,
    pub iyy: f64,
    pub muf: f64,
    pub mur: f64,
    pub a: f64,
    pub b: f64,
    pub tf: f64,
    pub tr: f64,
    pub ksf: f64,
    pub ksr: f64,
    pub csf: f64,
    pub csr: f64,
    pub kt: f64,
}

impl Default for Ride7Params {
    /// The HMMWV values of §4 (wheel rates).
    fn default() -> Ride7Params {
        Ride7Params {
            ms: 2086.5,
            ixx: 1078.5,
            iyy: 2955.7,
            muf: 127.9,
            mur: 130.0,
            a: 1.633,
            b: 1.745,
            tf: 1.82,
            tr: 1.82,
            ksf: 33_400.0,
            ksr: 73_800.0,
            csf: 3_500.0,
            csr: 4_960.0,
            kt: 411_121.0,
        }
    }
}

/// `ẋ` of the 7-DOF ride model, §2.1 eqs. (1)–(7) with `J = 0` and no handling loads.
///
/// `x = [zs, θ, φ, zu_fl, zu_fr, zu_rl, zu_rr, żs, θ̇, φ̇, żu_fl, żu_fr, żu_rl, żu_rr]`,
/// `zr` the road height under each corner (fl, fr, rl, rr).
pub fn ride7_rhs(p: &Ride7Params, x: &[f64; 14], zr: &[f64; 4]) -> [f64; 14] {
    let (zs, theta, phi) = (x[0], x[1], x[2]);
    let (zs_dot, theta_dot, phi_dot) = (x[7], x[8], x[9]);
    let xi = [p.a, p.a, -p.b, -p.b];
    let yj = [p.tf / 2.0, -p.tf / 2.0, p.tr / 2.0, -p.tr / 2.0];
    let ks = [p.ksf, p.ksf, p.ksr, p.ksr];
    let cs = [p.csf, p.csf, p.csr, p.csr];
    let mu = [p.muf, p.muf, p.mur, p.mur];
    let mut suspension = [0.0; 4];
    let mut res = [0.0; 14];
    for c in 0..4 {
        let body_z = zs - xi[c] * theta + yj[c] * phi;
        let body_z_dot = zs_dot - xi[c] * theta_dot + yj[c] * phi_dot;
        suspension[c] = ks[c] * (x[3 + c] - body_z) + cs[c] * (x[10 + c] - body_z_dot);
        let tire = p.kt * (zr[c] - x[3 + c]);
        res[10 + c] = (tire - suspension[c]) / mu[c];
    }
    res[..7].copy_from_slice(&x[7..]);
    let [fl, fr, rl, rr] = suspension;
    res[7] = (fl + fr + rl + rr) / p.ms;
    res[8] = (-p.a * (fl + fr) + p.b * (rl + rr)) / p.iyy;
    res[9] = (p.tf / 2.0 * (fl - fr) + p.tr / 2.0 * (rl - rr)) / p.ixx;
    res
}
