//! The Magic Formula DSL functions (`vehicle::tire::magic_formula`, through the bench
//! model `MagicFormulaTire`) against an independent transcription, written here as plain
//! Rust, of the steady-state equations of Pacejka, *Tire and Vehicle Dynamics*, 3rd ed.
//! (2012), §4.3.2 (4.E1–4.E78, no turn slip: every ζ = 1, λ_μV = 0), with the PAC2002
//! (MF 5.2) forms where that formula differs (see the DSL module's documentation).
//! F_x, F_y and M_z, pure and combined, at 0.5, 1 and 1.5 F_z0 and camber 0 and 3°, agree
//! to 1e-9 relative (absolute below 1 N or N·m): the two differ only in the order of
//! floating-point operations. Also: USE_MODE, low speed and standstill, and the HMMWV
//! variant's mirroring of the side opposite TYRESIDE.

use std::collections::HashMap;
use std::f64::consts::PI;

use vehicle::nalgebra::SVector;
use vehicle::tire::tir;
use vehicle::tire::MagicFormulaTire;
use vehicle::Model;

const SAMPLE: &str = include_str!("../assets/HMMWV_Pac02Tire.tir");

/// The book's sgn: 0 at 0.
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The coefficients and the formula, and the transcription.
struct Reference {
    c: HashMap<String, f64>,
    mf61: bool,
}

/// One operating point.
#[derive(Clone, Copy, Debug)]
struct Point {
    kappa: f64,
    alpha: f64,
    gamma: f64,
    fz: f64,
    speed: f64,
    friction: f64,
}

/// The pure lateral quantities at one camber.
struct Lateral {
    fy0: f64,
    by: f64,
    cy: f64,
    shy: f64,
    svy: f64,
    kya: f64,
    muy: f64,
}

impl Reference {
    fn k(&self, key: &str) -> f64 {
        *self.c.get(key).unwrap_or_else(|| panic!("{key}"))
    }

    /// λ'_μ of the vertical shifts (4.E8, A_μ = 10); PAC2002 uses λ_μ.
    fn prime(&self, lambda: f64) -> f64 {
        if self.mf61 {
            10.0 * lambda / (1.0 + 9.0 * lambda)
        } else {
            lambda
        }
    }

    /// Camber measures γ_x, γ_y, γ_z.
    fn cambers(&self, gamma: f64) -> (f64, f64, f64) {
        if self.mf61 {
            (gamma.sin(), gamma.sin(), gamma.sin())
        } else {
            (
                gamma * self.k("lgax"),
                gamma * self.k("lgay"),
                gamma * self.k("lgaz"),
            )
        }
    }

    /// Low-speed reduction (VXLOW).
    fn reduction(&self, speed: f64) -> f64 {
        let vxlow = self.k("vxlow");
        if speed.abs() < vxlow {
            0.5 * (1.0 - (PI * speed.abs() / vxlow).cos())
        } else {
            1.0
        }
    }

    fn lateral(&self, p: Point, gamma: f64, red: f64) -> Lateral {
        let k = |n: &str| self.k(n);
        let fz0p = k("fnomin") * k("lfzo");
        let dfz = (p.fz - fz0p) / fz0p;
        let dpi = (k("inflpres") - k("nompres")) / k("nompres");
        let (_, gy, _) = self.cambers(gamma);
        let lmuy = k("lmuy") * p.friction;
        let ta = p.alpha.tan();
        // 4.E25
        let kya = k("pky1")
            * fz0p
            * (1.0 + k("ppy1") * dpi)
            * (1.0 - k("pky3") * gy.abs())
            * (k("pky4")
                * ((p.fz / fz0p) / ((k("pky2") + k("pky5") * gy * gy) * (1.0 + k("ppy2") * dpi)))
                    .atan())
            .sin()
            * k("lky");
        // 4.E28, 4.E29
        let lkyc = if self.mf61 { k("lkyc") } else { 1.0 };
        let svyg = p.fz * (k("pvy3") + k("pvy4") * dfz) * gy * lkyc * self.prime(lmuy);
        let svy = p.fz * (k("pvy1") + k("pvy2") * dfz) * k("lvy") * self.prime(lmuy) + svyg;
        // 4.E27, 4.E30
        let shy = if self.mf61 {
            let kyg0 = p.fz * (k("pky6") + k("pky7") * dfz) * (1.0 + k("ppy5") * dpi) * k("lkyc");
            (k("phy1") + k("phy2") * dfz) * k("lhy") + (kyg0 * gy - svyg) / (kya + 1e-6)
        } else {
            (k("phy1") + k("phy2") * dfz) * k("lhy") + k("phy3") * gy
        };
        // 4.E19–4.E24, 4.E26
        let ay = ta + shy;
        let cy = k("pcy1") * k("lcy");
        let muy = (k("pdy1") + k("pdy2") * dfz)
            * (1.0 + k("ppy3") * dpi + k("ppy4") * dpi * dpi)
            * (1.0 - k("pdy3") * gy * gy)
            * lmuy;
        let dy = muy * p.fz;
        let ey = ((k("pey1") + k("pey2") * dfz)
            * (1.0 + k("pey5") * gy * gy - (k("pey3") + k("pey4") * gy) * sgn(ay))
            * k("ley"))
        .min(1.0);
        let by = kya / (cy * dy + 1e-6);
        let fy0 =
            dy * (cy * (by * ay - ey * (by * ay - (by * ay).atan())).atan()).sin() + svy * red;
        Lateral {
            fy0,
            by,
            cy,
            shy,
            svy,
            kya,
            muy,
        }
    }

    /// G_yκ and S_Vyκ at one camber (4.E59–4.E67).
    fn lateral_combined(&self, p: Point, gamma: f64, muy: f64, red: f64) -> (f64, f64) {
        let k = |n: &str| self.k(n);
        let fz0p = k("fnomin") * k("lfzo");
        let dfz = (p.fz - fz0p) / fz0p;
        let (_, gy, _) = self.cambers(gamma);
        let ta = p.alpha.tan();
        let dvyk = muy
            * p.fz
            * (k("rvy1") + k("rvy2") * dfz + k("rvy3") * gy)
            * (k("rvy4") * ta).atan().cos();
        let svyk = dvyk * (k("rvy5") * (k("rvy6") * p.kappa).atan()).sin() * k("lvyka") * red;
        let shyk = k("rhy1") + k("rhy2") * dfz;
        let ks = p.kappa + shyk;
        let byk = (k("rby1") + k("rby4") * gy * gy)
            * (k("rby2") * (ta - k("rby3"))).atan().cos()
            * k("lyka");
        let cyk = k("rcy1");
        let eyk = (k("rey1") + k("rey2") * dfz).min(1.0);
        let g = |x: f64| (cyk * (byk * x - eyk * (byk * x - (byk * x).atan())).atan()).cos();
        (g(ks) / g(shyk), svyk)
    }

    /// F_x, F_y, M_z of combined slip (the pure values where the other slip is 0).
    fn forces(&self, p: Point) -> [f64; 3] {
        self.forces_and_arm(p).0
    }

    /// [`Self::forces`] and the arm s of F_x in M_z (4.E76): the pure M_z0 (4.E31) is
    /// M_z at κ = 0 less s F_x.
    fn forces_and_arm(&self, p: Point) -> ([f64; 3], f64) {
        let k = |n: &str| self.k(n);
        let red = self.reduction(p.speed);
        let fz0p = k("fnomin") * k("lfzo");
        let r0 = k("unloaded_radius");
        let dfz = (p.fz - fz0p) / fz0p;
        let dpi = (k("inflpres") - k("nompres")) / k("nompres");
        let (gx, _, gz) = self.cambers(p.gamma);
        let lmux = k("lmux") * p.friction;
        let lmuy = k("lmuy") * p.friction;
        let ta = p.alpha.tan();

        // pure longitudinal, 4.E9–4.E18
        let kx = p.kappa + (k("phx1") + k("phx2") * dfz) * k("lhx");
        let cx = k("pcx1") * k("lcx");
        let mux = (k("pdx1") + k("pdx2") * dfz)
            * (1.0 + k("ppx3") * dpi + k("ppx4") * dpi * dpi)
            * (1.0 - k("pdx3") * gx * gx)
            * lmux;
        let dx = mux * p.fz;
        let ex = ((k("pex1") + k("pex2") * dfz + k("pex3") * dfz * dfz)
            * (1.0 - k("pex4") * sgn(kx))
            * k("lex"))
        .min(1.0);
        let kxk = p.fz
            * (k("pkx1") + k("pkx2") * dfz)
            * (k("pkx3") * dfz).exp()
            * (1.0 + k("ppx1") * dpi + k("ppx2") * dpi * dpi)
            * k("lkx");
        let bx = kxk / (cx * dx + 1e-6);
        let svx = p.fz * (k("pvx1") + k("pvx2") * dfz) * k("lvx") * self.prime(lmux) * red;
        let fx0 = dx * (cx * (bx * kx - ex * (bx * kx - (bx * kx).atan())).atan()).sin() + svx;

        // combined longitudinal, 4.E50–4.E57
        let bxa =
            (k("rbx1") + k("rbx3") * gx * gx) * (k("rbx2") * p.kappa).atan().cos() * k("lxal");
        let cxa = k("rcx1");
        let exa = (k("rex1") + k("rex2") * dfz).min(1.0);
        let shxa = k("rhx1");
        let gxa_of = |x: f64| (cxa * (bxa * x - exa * (bxa * x - (bxa * x).atan())).atan()).cos();
        let fx = gxa_of(ta + shxa) / gxa_of(shxa) * fx0;

        // lateral, pure and combined
        let lat = self.lateral(p, p.gamma, red);
        let (gyk, svyk) = self.lateral_combined(p, p.gamma, lat.muy, red);
        let fy = gyk * lat.fy0 + svyk;

        // aligning moment, 4.E31–4.E49 and 4.E71–4.E78
        let sht = k("qhz1") + k("qhz2") * dfz + (k("qhz3") + k("qhz4") * dfz) * gz;
        let at = ta + sht;
        let bt_camber = if self.mf61 {
            k("qbz5") * gz.abs() + k("qbz6") * gz * gz
        } else {
            k("qbz4") * gz + k("qbz5") * gz.abs()
        };
        let bt =
            (k("qbz1") + k("qbz2") * dfz + k("qbz3") * dfz * dfz) * (1.0 + bt_camber) * k("lky")
                / lmuy;
        let ct = k("qcz1");
        let dt_camber = if self.mf61 {
            k("qdz3") * gz.abs()
        } else {
            k("qdz3") * gz
        };
        let dt = p.fz
            * (r0 / fz0p)
            * (k("qdz1") + k("qdz2") * dfz)
            * (1.0 - k("ppz1") * dpi)
            * (1.0 + dt_camber + k("qdz4") * gz * gz)
            * k("ltr");
        let et = ((k("qez1") + k("qez2") * dfz + k("qez3") * dfz * dfz)
            * (1.0 + (k("qez4") + k("qez5") * gz) * (2.0 / PI) * (bt * ct * at).atan()))
        .min(1.0);
        let kyap = lat.kya + 1e-6;
        let ratio = kxk / kyap;
        let ateq = (at * at + ratio * ratio * p.kappa * p.kappa).sqrt() * sgn(at);
        let cos_alpha = p.alpha.cos();
        let t = dt
            * (ct * (bt * ateq - et * (bt * ateq - (bt * ateq).atan())).atan()).cos()
            * cos_alpha
            * red;
        let ar = ta + lat.shy + lat.svy / kyap;
        let areq = (ar * ar + ratio * ratio * p.kappa * p.kappa).sqrt() * sgn(ar);
        let br = k("qbz9") * k("lky") / lmuy + k("qbz10") * lat.by * lat.cy;
        let lkzc = if self.mf61 { k("lkzc") } else { 1.0 };
        let dr = p.fz
            * r0
            * ((k("qdz6") + k("qdz7") * dfz) * k("lres")
                + ((k("qdz8") + k("qdz9") * dfz) * (1.0 + k("ppz2") * dpi)
                    + (k("qdz10") + k("qdz11") * dfz) * gz.abs())
                    * gz
                    * lkzc)
            * lmuy
            * cos_alpha;
        let mzr = dr * (br * areq).atan().cos() * red;
        let s =
            r0 * (k("ssz1") + k("ssz2") * fy / fz0p + (k("ssz3") + k("ssz4") * dfz) * gz) * k("ls");
        let fy_prime = if self.mf61 {
            let upright = self.lateral(p, 0.0, red);
            let (gyk0, _) = self.lateral_combined(p, 0.0, upright.muy, red);
            gyk0 * upright.fy0
        } else {
            fy - svyk
        };
        let mz = -t * fy_prime + mzr + s * fx;
        ([fx, fy, mz], s)
    }
}

/// The bench model and the reference for the sample's coefficients, with `overrides`.
fn tires(mf61: bool, overrides: &[(&str, f64)]) -> (MagicFormulaTire, Reference) {
    let mut c: HashMap<String, f64> = tir::read(SAMPLE)
        .unwrap()
        .parameters()
        .into_iter()
        .collect();
    c.insert("mf_version".into(), if mf61 { 1.0 } else { 0.0 });
    for (name, value) in overrides {
        c.insert((*name).to_owned(), *value);
    }
    let mut model = MagicFormulaTire::default();
    for (name, value) in &c {
        if model.param(name).is_some() {
            model
                .set_param(name, *value)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }
    (model, Reference { c, mf61 })
}

/// The bench model's F_x, F_y, M_z at `p`.
fn bench(model: &MagicFormulaTire, p: Point) -> [f64; 3] {
    let mut u = SVector::<f64, { MagicFormulaTire::NU }>::zeros();
    u[MagicFormulaTire::IN_KAPPA] = p.kappa;
    u[MagicFormulaTire::IN_ALPHA] = p.alpha;
    u[MagicFormulaTire::IN_GAMMA] = p.gamma;
    u[MagicFormulaTire::IN_LOAD] = p.fz;
    u[MagicFormulaTire::IN_SPEED] = p.speed;
    u[MagicFormulaTire::IN_FRICTION] = p.friction;
    let y = model.outputs(0.0, &SVector::zeros(), &u);
    [
        y[MagicFormulaTire::OUT_FX],
        y[MagicFormulaTire::OUT_FY],
        y[MagicFormulaTire::OUT_MZ],
    ]
}

/// Slips of the checks: pure longitudinal, pure lateral and combined (κ, α in degrees).
const SLIPS: [(f64, f64); 14] = [
    (-0.4, 0.0),
    (-0.05, 0.0),
    (0.01, 0.0),
    (0.08, 0.0),
    (0.6, 0.0),
    (0.0, -12.0),
    (0.0, -1.5),
    (0.0, 0.5),
    (0.0, 4.0),
    (0.0, 25.0),
    (-0.1, 3.0),
    (0.05, -6.0),
    (0.3, 10.0),
    (-0.6, -20.0),
];

fn check(mf61: bool, overrides: &[(&str, f64)], speed: f64, friction: f64) -> usize {
    let (model, reference) = tires(mf61, overrides);
    let fnomin = reference.k("fnomin");
    let mut checked = 0;
    for load in [0.5, 1.0, 1.5] {
        for camber_deg in [0.0, 3.0] {
            for (kappa, alpha_deg) in SLIPS {
                let p = Point {
                    kappa,
                    alpha: alpha_deg.to_radians(),
                    gamma: f64::to_radians(camber_deg),
                    fz: load * fnomin,
                    speed,
                    friction,
                };
                let got = bench(&model, p);
                let want = reference.forces(p);
                for (i, name) in ["Fx", "Fy", "Mz"].iter().enumerate() {
                    let tolerance = 1e-9 * want[i].abs().max(1.0);
                    assert!(
                        (got[i] - want[i]).abs() <= tolerance,
                        "{name} at {p:?} (MF 6.1: {mf61}): DSL {} vs book {}",
                        got[i],
                        want[i]
                    );
                    assert!(want[i].is_finite());
                }
                checked += 1;
            }
        }
    }
    checked
}

#[test]
fn pac2002_matches_the_transcription() {
    assert_eq!(check(false, &[], 20.0, 1.0), 84);
}

/// MF 6.1 with the pressure terms and the MF 6.1-only coefficients switched on, so that
/// every term of the book's equations counts.
#[test]
fn mf61_with_pressure_and_camber_stiffness_matches_the_transcription() {
    let overrides = [
        ("inflpres", 880000.0),
        ("ppx1", -0.3),
        ("ppx2", 0.2),
        ("ppx3", -0.1),
        ("ppx4", 0.05),
        ("ppy1", -0.4),
        ("ppy2", 0.6),
        ("ppy3", -0.07),
        ("ppy4", 0.02),
        ("ppy5", 0.3),
        ("ppz1", -0.2),
        ("ppz2", 0.15),
        ("pky5", 0.5),
        ("pky6", -0.9),
        ("pky7", -0.2),
        ("pey5", -2.0),
        ("rbx3", 1.5),
        ("rby4", 2.0),
        ("qbz6", -1.0),
        ("qdz10", 0.1),
        ("qdz11", -0.05),
        ("lkyc", 0.8),
        ("lkzc", 1.2),
        ("lmux", 0.9),
        ("lmuy", 1.1),
    ];
    assert_eq!(check(true, &overrides, 20.0, 1.0), 84);
}

/// Below VXLOW the shifts, trail and residual torque fade, and road friction scales λ_μ.
#[test]
fn low_speed_and_road_friction_match_the_transcription() {
    check(false, &[], 0.4, 0.6);
    check(true, &[], 0.7, 1.2);
}

#[test]
fn the_formula_differs_between_pac2002_and_mf61() {
    let p = Point {
        kappa: 0.05,
        alpha: 0.05,
        gamma: 0.05,
        fz: 30000.0,
        speed: 20.0,
        friction: 1.0,
    };
    let (pac, _) = tires(false, &[]);
    let (mf, _) = tires(true, &[]);
    let (a, b) = (bench(&pac, p), bench(&mf, p));
    assert!(
        (a[1] - b[1]).abs() > 1.0,
        "the camber shift differs: {a:?} {b:?}"
    );
    assert!(
        (a[2] - b[2]).abs() > 1.0,
        "the aligning moment differs: {a:?} {b:?}"
    );
}

/// USE_MODE: each force of its own slip (uncombined), or one direction only.
#[test]
fn use_mode_switches_forces_and_combination() {
    let p = Point {
        kappa: 0.1,
        alpha: 0.08,
        gamma: 0.0,
        fz: 35000.0,
        speed: 20.0,
        friction: 1.0,
    };
    let pure_x = Point { alpha: 0.0, ..p };
    let pure_y = Point { kappa: 0.0, ..p };
    let (combined, reference) = tires(false, &[]);
    let (uncombined, _) = tires(false, &[("use_mode", 2.0)]);
    let (longitudinal, _) = tires(false, &[("use_mode", 0.0)]);
    let (lateral, _) = tires(false, &[("use_mode", 1.0)]);
    let c = bench(&combined, p);
    assert!(
        (c[0] - reference.forces(pure_x)[0]).abs() > 100.0,
        "combined slip reduces F_x"
    );
    let u = bench(&uncombined, p);
    assert!((u[0] - reference.forces(pure_x)[0]).abs() < 1e-6);
    assert!((u[1] - reference.forces(pure_y)[1]).abs() < 1e-6);
    let ([fx_y, _, mz_y], arm) = reference.forces_and_arm(pure_y);
    assert!(
        (u[2] - (mz_y - arm * fx_y)).abs() < 1e-6,
        "M_z0 has no s F_x"
    );
    let l = bench(&longitudinal, p);
    assert_eq!((l[1], l[2]), (0.0, 0.0));
    assert!((l[0] - u[0]).abs() < 1e-9);
    let y = bench(&lateral, p);
    assert_eq!(y[0], 0.0);
    assert!((y[1] - u[1]).abs() < 1e-9);
}

/// At standstill the forces and their Jacobians stay finite, and the trail and the
/// residual torque vanish: M_z is the arm of F_x alone (F_x and F_y keep the horizontal
/// shifts' force, as the formula has it).
#[test]
fn finite_at_zero_speed() {
    let (model, _) = tires(false, &[]);
    for (kappa, alpha) in [(0.0, 0.0), (1.0, 0.5), (-1.0, -1.2), (20.0, 1.5)] {
        let p = Point {
            kappa,
            alpha,
            gamma: 0.03,
            fz: 20000.0,
            speed: 0.0,
            friction: 1.0,
        };
        let y = bench(&model, p);
        assert!(y.iter().all(|v| v.is_finite()), "{p:?}: {y:?}");
    }
    let p = Point {
        kappa: 0.0,
        alpha: 0.0,
        gamma: 0.0,
        fz: 35000.0,
        speed: 0.0,
        friction: 1.0,
    };
    let mut u = SVector::<f64, { MagicFormulaTire::NU }>::zeros();
    u[MagicFormulaTire::IN_LOAD] = p.fz;
    u[MagicFormulaTire::IN_FRICTION] = 1.0;
    let x = SVector::zeros();
    assert!(model.jacobian_u(0.0, &x, &u).iter().all(|v| v.is_finite()));
    assert!(model
        .output_jacobian_u(0.0, &x, &u)
        .iter()
        .all(|v| v.is_finite()));
    let (model, reference) = tires(false, &[]);
    let y = bench(&model, p);
    let ([fx, _, _], arm) = reference.forces_and_arm(p);
    assert!((y[0] - fx).abs() < 1e-9 * fx.abs().max(1.0));
    assert!(
        (y[2] - arm * fx).abs() < 1e-9,
        "no trail or residual torque at standstill: {y:?}"
    );
}

/// The HMMWV's tires on the side opposite TYRESIDE are mirrored: at straight running the
/// shifts' lateral forces are equal and opposite across each axle, so the vehicle neither
/// yaws nor drifts, whichever side the file is for.
#[test]
fn the_mirrored_side_keeps_straight_running_straight() {
    use vehicle::hmmwv::study::straight_running_state;
    use vehicle::hmmwv::Hmmwv14Mf;
    for side in [0.0, 1.0] {
        let mut model = Hmmwv14Mf::default();
        model.set_param("tyreside", side).unwrap();
        let x = straight_running_state(&model, 20.0);
        let u = SVector::<f64, { Hmmwv14Mf::NU }>::zeros();
        let y = model.outputs(0.0, &x, &u);
        let fy = Hmmwv14Mf::OUT_TIRE_FY.map(|i| y[i]);
        assert!(
            fy[0].abs() > 10.0,
            "the shifts give a lateral force: {fy:?}"
        );
        assert!(
            (fy[0] + fy[1]).abs() < 1e-9 && (fy[2] + fy[3]).abs() < 1e-9,
            "{fy:?}"
        );
        let rates = model.rhs(0.0, &x, &u);
        assert!(rates[Hmmwv14Mf::IDX_R].abs() < 1e-9 && rates[Hmmwv14Mf::IDX_VY].abs() < 1e-9);
    }
}
