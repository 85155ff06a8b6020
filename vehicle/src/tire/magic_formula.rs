//! The Magic Formula tire (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., 2012, ch. 4)
//! as DSL functions: steady-state pure and combined slip F_x, F_y and M_z with load,
//! camber and (MF 6.1) inflation pressure dependence, no turn slip, for PAC2002 (MF 5.2)
//! and MF 6.1 coefficients. The coefficients are model parameters named as the `.tir`
//! keys in lower case (`pcx1`, `lmuy`, ...), with the values of the sample file
//! `vehicle/assets/HMMWV_Pac02Tire.tir` as defaults; [`super::tir`] reads a file into them.
//!
//! The functions work in the tire's ISO-W axes: x forward along the wheel heading, y to
//! the left, z up; longitudinal slip κ = (Ω R_e − V_x)/|V_x| (traction positive), slip
//! angle with tan α = V_sy/|V_x| (a positive α gives a negative F_y with the usual,
//! negative PKY1), camber γ in radians. `mf_force_x`, `mf_force_y` and `mf_moment_z`
//! give the forces USE_MODE switches on. Where the two formulas differ:
//! - camber: PAC2002 uses γ λ_γx, γ λ_γy, γ λ_γz; MF 6.1 γ* = sin γ with λ_Kyγ, λ_Kzγ;
//! - S_Hy: PAC2002 `PHY3 γ`, MF 6.1 through the camber stiffness `PKY6`, `PKY7`;
//! - the vertical shifts: λ_μ (PAC2002) or λ'_μ = 10 λ_μ/(1 + 9 λ_μ) (MF 6.1);
//! - B_t: `QBZ4 γ + QBZ5 |γ|` (PAC2002) or `QBZ5 |γ| + QBZ6 γ²`; D_t: `QDZ3 γ` or `QDZ3 |γ|`;
//! - M_z's lateral force: F_y − S_Vyκ (PAC2002) or F_y at γ = 0 without S_Vyκ (MF 6.1).
//!
//! The pressure terms (`PPX*`, `PPY*`, `PPZ*`) enter both (PAC2002 files carry them as 0).
//! Low speed: below VXLOW the vertical shifts S_Vx, S_Vy, S_Vyκ, the trail t and the
//! residual torque M_zr are scaled by ½ (1 − cos(π |V_x|/VXLOW)), so that the tire gives
//! no force at standstill without slip (the slips' own denominators are the model's).
//! The small ε of the book's divisions are 1e-6 (in N where they guard a force).

/// Declares a model with the Magic Formula parameters and functions of this module
/// added to its items (`rig`), or an HMMWV published-form variant with this tire
/// (`hmmwv_published { params { .. } laws { .. } } Name { .. }`, the tire-law
/// declarations of [`hmmwv_model!`](crate::hmmwv_model)).
#[macro_export]
macro_rules! magic_formula_tire {
    (@emit rig [$(#[$attr:meta])* pub $name:ident { $($items:tt)* }] { $($mf:tt)* }) => {
        $crate::model! { $(#[$attr])* pub $name { $($items)* $($mf)* } }
    };
    (@emit hmmwv_published [{ params { $($params:tt)* } laws { $($laws:tt)* } } $($rest:tt)*] { $($mf:tt)* }) => {
        $crate::hmmwv_published_model! {
            @tire { params { $($params)* } laws { $($laws)* $($mf)* } }
            $($rest)*
        }
    };
    ($target:ident $($args:tt)*) => {
        $crate::magic_formula_tire! { @emit $target [$($args)*] {
                /// Nominal wheel load F_z0 (FNOMIN).
                param fnomin: N = 35000.0 in 1.0..10000000.0;
                /// Free tire radius R_0 (UNLOADED_RADIUS).
                param unloaded_radius: m = 0.4699 in 0.01..10.0;
                /// Speed below which the shifts, trail and residual torque fade to 0 (VXLOW).
                param vxlow: m/s = 1.0 in 0.01..100.0;
                /// Inflation pressure p_i (INFLPRES, or IP).
                param inflpres: Pa = 800000.0 in 1.0..100000000.0;
                /// Nominal inflation pressure p_i0 (NOMPRES, or IP_NOM).
                param nompres: Pa = 800000.0 in 1.0..100000000.0;
                /// Scale factor of the nominal load (LFZO).
                param lfzo: 1 = 0.580904846 in 0.001..1000.0;
                /// Scale factor of the F_x shape factor (LCX).
                param lcx: 1 = 1.0;
                /// Scale factor of the F_x peak friction (LMUX).
                param lmux: 1 = 1.0;
                /// Scale factor of the F_x curvature (LEX).
                param lex: 1 = 1.0;
                /// Scale factor of the F_x slip stiffness (LKX).
                param lkx: 1 = 1.0;
                /// Scale factor of the F_x horizontal shift (LHX).
                param lhx: 1 = 1.0;
                /// Scale factor of the F_x vertical shift (LVX).
                param lvx: 1 = 1.0;
                /// Scale factor of the camber for F_x (PAC2002) (LGAX).
                param lgax: 1 = 1.0;
                /// Scale factor of the F_y shape factor (LCY).
                param lcy: 1 = 1.0;
                /// Scale factor of the F_y peak friction (LMUY).
                param lmuy: 1 = 1.0 in 0.001..1000.0;
                /// Scale factor of the F_y curvature (LEY).
                param ley: 1 = 1.0;
                /// Scale factor of the cornering stiffness (LKY).
                param lky: 1 = 1.0;
                /// Scale factor of the camber stiffness (MF 6.1) (LKYC).
                param lkyc: 1 = 1.0;
                /// Scale factor of the camber moment stiffness (MF 6.1) (LKZC).
                param lkzc: 1 = 1.0;
                /// Scale factor of the F_y horizontal shift (LHY).
                param lhy: 1 = 1.0;
                /// Scale factor of the F_y vertical shift (LVY).
                param lvy: 1 = 1.0;
                /// Scale factor of the camber for F_y (PAC2002) (LGAY).
                param lgay: 1 = 1.0;
                /// Scale factor of the pneumatic trail peak (LTR).
                param ltr: 1 = 1.0;
                /// Scale factor of the residual torque offset (LRES).
                param lres: 1 = 1.0;
                /// Scale factor of the camber for M_z (PAC2002) (LGAZ).
                param lgaz: 1 = 1.0;
                /// Scale factor of the α influence on F_x (LXAL).
                param lxal: 1 = 1.0;
                /// Scale factor of the κ influence on F_y (LYKA).
                param lyka: 1 = 1.0;
                /// Scale factor of the κ-induced F_y (LVYKA).
                param lvyka: 1 = 1.0;
                /// Scale factor of the moment arm of F_x (LS).
                param ls: 1 = 1.0;
                /// Shape factor C_x (PCX1).
                param pcx1: 1 = 1.7204;
                /// Longitudinal friction μ_x at F_z0 (PDX1).
                param pdx1: 1 = 0.77751;
                /// Variation of μ_x with load (PDX2).
                param pdx2: 1 = -0.24431;
                /// Variation of μ_x with camber squared (PDX3).
                param pdx3: 1 = -0.00015908;
                /// Curvature E_x at F_z0 (PEX1).
                param pex1: 1 = 0.46659;
                /// Variation of E_x with load (PEX2).
                param pex2: 1 = 0.393;
                /// Variation of E_x with load squared (PEX3).
                param pex3: 1 = 0.076024;
                /// E_x while driving (PEX4).
                param pex4: 1 = 2.6509e-06;
                /// Slip stiffness K_xκ/F_z at F_z0 (PKX1).
                param pkx1: 1 = 14.848;
                /// Variation of K_xκ/F_z with load (PKX2).
                param pkx2: 1 = -9.8161;
                /// Exponent of K_xκ/F_z with load (PKX3).
                param pkx3: 1 = 0.15818;
                /// Horizontal shift S_Hx at F_z0 (PHX1).
                param phx1: 1 = -0.00088873;
                /// Variation of S_Hx with load (PHX2).
                param phx2: 1 = -0.00067818;
                /// Vertical shift S_Vx/F_z at F_z0 (PVX1).
                param pvx1: 1 = -5.5714e-07;
                /// Variation of S_Vx/F_z with load (PVX2).
                param pvx2: 1 = 6.2972e-06;
                /// Variation of K_xκ with pressure (PPX1).
                param ppx1: 1 = 0.0;
                /// Variation of K_xκ with pressure squared (PPX2).
                param ppx2: 1 = 0.0;
                /// Variation of μ_x with pressure (PPX3).
                param ppx3: 1 = 0.0;
                /// Variation of μ_x with pressure squared (PPX4).
                param ppx4: 1 = 0.0;
                /// Slope of the combined F_x reduction (RBX1).
                param rbx1: 1 = 11.13;
                /// Variation of that slope with κ (RBX2).
                param rbx2: 1 = -12.494;
                /// Variation of that slope with camber squared (MF 6.1) (RBX3).
                param rbx3: 1 = 0.0;
                /// Shape of the combined F_x reduction (RCX1).
                param rcx1: 1 = 0.97505;
                /// Curvature of the combined F_x reduction (REX1).
                param rex1: 1 = -0.37196;
                /// Its variation with load (REX2).
                param rex2: 1 = 0.0017379;
                /// Shift of the combined F_x reduction (RHX1).
                param rhx1: 1 = 0.0045181;
                /// Shape factor C_y (PCY1).
                param pcy1: 1 = 1.5874;
                /// Lateral friction μ_y at F_z0 (PDY1).
                param pdy1: 1 = 0.73957;
                /// Variation of μ_y with load (PDY2).
                param pdy2: 1 = -0.075004;
                /// Variation of μ_y with camber squared (PDY3).
                param pdy3: 1 = -8.0362;
                /// Curvature E_y at F_z0 (PEY1).
                param pey1: 1 = 0.37562;
                /// Variation of E_y with load (PEY2).
                param pey2: 1 = -0.069325;
                /// Zero-order camber dependence of E_y (PEY3).
                param pey3: 1 = 0.29168;
                /// Variation of E_y with camber (PEY4).
                param pey4: 1 = 11.559;
                /// Variation of E_y with camber squared (MF 6.1) (PEY5).
                param pey5: 1 = 0.0;
                /// Maximum of K_yα/F_z0 (PKY1).
                param pky1: 1 = -10.289;
                /// Load at which K_yα peaks, over F_z0 (PKY2).
                param pky2: 1 = 3.3343;
                /// Variation of K_yα with camber (PKY3).
                param pky3: 1 = -0.25732;
                /// Curvature of K_yα over load (2 in PAC2002) (PKY4).
                param pky4: 1 = 2.0;
                /// Peak load of K_yα with camber squared (MF 6.1) (PKY5).
                param pky5: 1 = 0.0;
                /// Camber stiffness K_yγ0/F_z at F_z0 (MF 6.1) (PKY6).
                param pky6: 1 = 0.0;
                /// Variation of K_yγ0/F_z with load (MF 6.1) (PKY7).
                param pky7: 1 = 0.0;
                /// Horizontal shift S_Hy at F_z0 (PHY1).
                param phy1: 1 = 0.0056509;
                /// Variation of S_Hy with load (PHY2).
                param phy2: 1 = -0.0020257;
                /// Variation of S_Hy with camber (PAC2002) (PHY3).
                param phy3: 1 = -0.038716;
                /// Vertical shift S_Vy/F_z at F_z0 (PVY1).
                param pvy1: 1 = 0.015216;
                /// Variation of S_Vy/F_z with load (PVY2).
                param pvy2: 1 = -0.010365;
                /// Variation of S_Vy/F_z with camber (PVY3).
                param pvy3: 1 = -0.31373;
                /// Variation of S_Vy/F_z with camber and load (PVY4).
                param pvy4: 1 = -0.055766;
                /// Variation of K_yα with pressure (PPY1).
                param ppy1: 1 = 0.0;
                /// Variation of the K_yα peak load with pressure (PPY2).
                param ppy2: 1 = 0.0;
                /// Variation of μ_y with pressure (PPY3).
                param ppy3: 1 = 0.0;
                /// Variation of μ_y with pressure squared (PPY4).
                param ppy4: 1 = 0.0;
                /// Variation of K_yγ0 with pressure (MF 6.1) (PPY5).
                param ppy5: 1 = 0.0;
                /// Slope of the combined F_y reduction (RBY1).
                param rby1: 1 = 13.271;
                /// Variation of that slope with α (RBY2).
                param rby2: 1 = 5.2405;
                /// Shift of α in that slope (RBY3).
                param rby3: 1 = 1.1547e-05;
                /// Variation of that slope with camber squared (MF 6.1) (RBY4).
                param rby4: 1 = 0.0;
                /// Shape of the combined F_y reduction (RCY1).
                param rcy1: 1 = 1.01;
                /// Curvature of the combined F_y reduction (REY1).
                param rey1: 1 = 0.010513;
                /// Its variation with load (REY2).
                param rey2: 1 = 5.9816e-05;
                /// Shift of the combined F_y reduction (RHY1).
                param rhy1: 1 = 0.028005;
                /// Its variation with load (RHY2).
                param rhy2: 1 = -4.8794e-05;
                /// κ-induced side force S_Vyκ/(μ_y F_z) at F_z0 (RVY1).
                param rvy1: 1 = 0.0066878;
                /// Variation of S_Vyκ/(μ_y F_z) with load (RVY2).
                param rvy2: 1 = -0.042813;
                /// Variation of S_Vyκ/(μ_y F_z) with camber (RVY3).
                param rvy3: 1 = -0.16227;
                /// Variation of S_Vyκ/(μ_y F_z) with α (RVY4).
                param rvy4: 1 = -0.019796;
                /// Variation of S_Vyκ/(μ_y F_z) with κ (RVY5).
                param rvy5: 1 = 1.9;
                /// Variation of S_Vyκ/(μ_y F_z) with atan(κ) (RVY6).
                param rvy6: 1 = -7.8097;
                /// Trail slope B_t at F_z0 (QBZ1).
                param qbz1: 1 = 5.8978;
                /// Variation of B_t with load (QBZ2).
                param qbz2: 1 = -0.1535;
                /// Variation of B_t with load squared (QBZ3).
                param qbz3: 1 = -2.0052;
                /// Variation of B_t with camber (PAC2002) (QBZ4).
                param qbz4: 1 = 0.62731;
                /// Variation of B_t with absolute camber (QBZ5).
                param qbz5: 1 = -0.92709;
                /// Variation of B_t with camber squared (MF 6.1) (QBZ6).
                param qbz6: 1 = 0.0;
                /// Slope B_r of the residual torque (QBZ9).
                param qbz9: 1 = 10.637;
                /// Slope B_r of the residual torque over B_y C_y (QBZ10).
                param qbz10: 1 = 0.0;
                /// Shape C_t of the pneumatic trail (QCZ1).
                param qcz1: 1 = 1.4982;
                /// Peak trail D_t/R_0 at F_z0 (QDZ1).
                param qdz1: 1 = 0.085549;
                /// Variation of the peak trail with load (QDZ2).
                param qdz2: 1 = -0.025298;
                /// Variation of the peak trail with camber (QDZ3).
                param qdz3: 1 = 0.21486;
                /// Variation of the peak trail with camber squared (QDZ4).
                param qdz4: 1 = -3.9098;
                /// Peak residual torque D_r/(F_z R_0) (QDZ6).
                param qdz6: 1 = -0.0013373;
                /// Variation of D_r with load (QDZ7).
                param qdz7: 1 = 0.0013869;
                /// Variation of D_r with camber (QDZ8).
                param qdz8: 1 = -0.053513;
                /// Variation of D_r with camber and load (QDZ9).
                param qdz9: 1 = 0.025817;
                /// Variation of D_r with camber squared (MF 6.1) (QDZ10).
                param qdz10: 1 = 0.0;
                /// Variation of D_r with camber squared and load (MF 6.1) (QDZ11).
                param qdz11: 1 = 0.0;
                /// Trail curvature E_t at F_z0 (QEZ1).
                param qez1: 1 = -0.0084519;
                /// Variation of E_t with load (QEZ2).
                param qez2: 1 = 0.0097389;
                /// Variation of E_t with load squared (QEZ3).
                param qez3: 1 = 0.0;
                /// Variation of E_t with the sign of α_t (QEZ4).
                param qez4: 1 = 4.3583;
                /// Variation of E_t with camber and the sign of α_t (QEZ5).
                param qez5: 1 = -645.04;
                /// Trail horizontal shift S_Ht at F_z0 (QHZ1).
                param qhz1: 1 = 0.0085657;
                /// Variation of S_Ht with load (QHZ2).
                param qhz2: 1 = -0.0042922;
                /// Variation of S_Ht with camber (QHZ3).
                param qhz3: 1 = 0.14763;
                /// Variation of S_Ht with camber and load (QHZ4).
                param qhz4: 1 = -0.29999;
                /// Variation of the peak trail with pressure (PPZ1).
                param ppz1: 1 = 0.0;
                /// Variation of the residual torque with pressure (PPZ2).
                param ppz2: 1 = 0.0;
                /// Arm s/R_0 of F_x in M_z (SSZ1).
                param ssz1: 1 = -0.019408;
                /// Variation of s/R_0 with F_y/F_z0 (SSZ2).
                param ssz2: 1 = 0.025786;
                /// Variation of s/R_0 with camber (SSZ3).
                param ssz3: 1 = 0.31908;
                /// Variation of s/R_0 with load and camber (SSZ4).
                param ssz4: 1 = -0.50765;

                /// Which equations the coefficients are for: PAC2002 (MF 5.2) or MF 6.1 (FITTYP).
                param mf_version: choice { pac2002, mf61 } = pac2002;
                /// The forces USE_MODE switches on (relaxation is not modelled).
                param use_mode: choice { longitudinal, lateral, uncombined, combined } = combined;

                /// Load increment df_z = (F_z − F'_z0)/F'_z0, F'_z0 = λ_Fz0 F_z0 (4.E1, 4.E2a).
                fn mf_dfz(fz: N) -> 1 {
                    (fz - fnomin * lfzo) / (fnomin * lfzo)
                }
                /// Pressure increment dp_i = (p_i − p_i0)/p_i0 (4.E2b).
                fn mf_dpi() -> 1 {
                    (inflpres - nompres) / nompres
                }
                /// Camber measure for F_x: γ λ_γx (PAC2002) or γ* = sin γ (MF 6.1, 4.E4).
                fn mf_gamma_x(gamma: rad) -> 1 {
                    if mf_version < 0.5 { gamma * lgax } else { gamma.sin() }
                }
                /// Camber measure for F_y: γ λ_γy (PAC2002) or γ* = sin γ (MF 6.1).
                fn mf_gamma_y(gamma: rad) -> 1 {
                    if mf_version < 0.5 { gamma * lgay } else { gamma.sin() }
                }
                /// Camber measure for M_z: γ λ_γz (PAC2002) or γ* = sin γ (MF 6.1).
                fn mf_gamma_z(gamma: rad) -> 1 {
                    if mf_version < 0.5 { gamma * lgaz } else { gamma.sin() }
                }
                /// λ'_μ = A_μ λ*_μ/(1 + (A_μ − 1) λ*_μ), A_μ = 10, of the vertical shifts (MF 6.1,
                /// 4.E8); PAC2002 uses λ_μ itself.
                fn mf_lambda_prime(lambda: 1) -> 1 {
                    if mf_version < 0.5 { lambda } else { 10.0 * lambda / (1.0 + 9.0 * lambda) }
                }
                /// The Magic Formula D sin[C atan{B x − E (B x − atan(B x))}] (4.E9).
                fn mf_sine(b: 1, c: 1, d: N, e: 1, x: 1) -> N {
                    d * (c * (b * x - e * (b * x - (b * x).atan())).atan()).sin()
                }
                /// The weighting cos[C atan{B x − E (B x − atan(B x))}] of combined slip (4.E51).
                fn mf_cosine(b: 1, c: 1, e: 1, x: 1) -> 1 {
                    (c * (b * x - e * (b * x - (b * x).atan())).atan()).cos()
                }
                /// Low-speed factor: 1 above VXLOW, ½ (1 − cos(π |V_x|/VXLOW)) below it, so that
                /// the shifts, the trail and the residual torque vanish at standstill.
                fn mf_low_speed(vx: m/s) -> 1 {
                    if vx.abs() < vxlow { 0.5 * (1.0 - (3.141592653589793 * vx.abs() / vxlow).cos()) } else { 1.0 }
                }

                /// Longitudinal slip stiffness K_xκ (4.E15).
                fn mf_kxk(fz: N) -> N {
                    fz * (pkx1 + pkx2 * mf_dfz(fz)) * (pkx3 * mf_dfz(fz)).exp()
                        * (1.0 + ppx1 * mf_dpi() + ppx2 * mf_dpi().powi(2)) * lkx
                }
                /// Pure longitudinal force F_x0 (4.E9–4.E18); `fmu` scales λ_μx (road friction),
                /// `low` is the low-speed factor of the vertical shift.
                fn mf_fx0(kappa: 1, gamma: rad, fz: N, fmu: 1, low: 1) -> N {
                    let dfz = mf_dfz(fz);
                    let gx = mf_gamma_x(gamma);
                    let lmux_star = lmux * fmu;
                    let kx = kappa + (phx1 + phx2 * dfz) * lhx;
                    let cx = pcx1 * lcx;
                    let dx = (pdx1 + pdx2 * dfz) * (1.0 + ppx3 * mf_dpi() + ppx4 * mf_dpi().powi(2))
                        * (1.0 - pdx3 * gx.powi(2)) * lmux_star * fz;
                    let ex = ((pex1 + pex2 * dfz + pex3 * dfz.powi(2)) * (1.0 - pex4 * kx.signum()) * lex).min(1.0);
                    let bx = mf_kxk(fz) / (cx * dx + 0.000001);
                    let svx = fz * (pvx1 + pvx2 * dfz) * lvx * mf_lambda_prime(lmux_star);
                    mf_sine(bx, cx, dx, ex, kx) + low * svx
                }
                /// Lateral friction coefficient μ_y (4.E23).
                fn mf_muy(gamma: rad, fz: N, fmu: 1) -> 1 {
                    (pdy1 + pdy2 * mf_dfz(fz)) * (1.0 + ppy3 * mf_dpi() + ppy4 * mf_dpi().powi(2))
                        * (1.0 - pdy3 * mf_gamma_y(gamma).powi(2)) * lmuy * fmu
                }
                /// Cornering stiffness K_yα (4.E25; PAC2002 has PKY4 = 2, PKY5 = 0 and no pressure).
                fn mf_kya(gamma: rad, fz: N) -> N {
                    let gy = mf_gamma_y(gamma);
                    pky1 * fnomin * lfzo * (1.0 + ppy1 * mf_dpi()) * (1.0 - pky3 * gy.abs())
                        * (pky4 * (fz / (fnomin * lfzo) / ((pky2 + pky5 * gy.powi(2)) * (1.0 + ppy2 * mf_dpi()))).atan()).sin()
                        * lky
                }
                /// Camber-induced vertical shift S_Vyγ (4.E28).
                fn mf_svyg(gamma: rad, fz: N, fmu: 1) -> N {
                    let lkyg = if mf_version < 0.5 { 1.0 } else { lkyc };
                    fz * (pvy3 + pvy4 * mf_dfz(fz)) * mf_gamma_y(gamma) * lkyg * mf_lambda_prime(lmuy * fmu)
                }
                /// Vertical shift S_Vy (4.E29), before the low-speed factor.
                fn mf_svy(gamma: rad, fz: N, fmu: 1) -> N {
                    fz * (pvy1 + pvy2 * mf_dfz(fz)) * lvy * mf_lambda_prime(lmuy * fmu) + mf_svyg(gamma, fz, fmu)
                }
                /// Horizontal shift S_Hy: PAC2002 (PHY1 + PHY2 df_z) λ_Hy + PHY3 γ_y; MF 6.1 with
                /// the camber stiffness K_yγ0 = F_z (PKY6 + PKY7 df_z)(1 + PPY5 dp_i) λ_Kyγ (4.E27, 4.E30).
                fn mf_shy(gamma: rad, fz: N, fmu: 1) -> 1 {
                    let kyg0 = fz * (pky6 + pky7 * mf_dfz(fz)) * (1.0 + ppy5 * mf_dpi()) * lkyc;
                    let camber = if mf_version < 0.5 {
                        phy3 * mf_gamma_y(gamma)
                    } else {
                        (kyg0 * mf_gamma_y(gamma) - mf_svyg(gamma, fz, fmu)) / (mf_kya(gamma, fz) + 0.000001)
                    };
                    (phy1 + phy2 * mf_dfz(fz)) * lhy + camber
                }
                /// B_y = K_yα/(C_y D_y + ε_y) (4.E26).
                fn mf_by(gamma: rad, fz: N, fmu: 1) -> 1 {
                    mf_kya(gamma, fz) / (pcy1 * lcy * mf_muy(gamma, fz, fmu) * fz + 0.000001)
                }
                /// Pure lateral force F_y0 (4.E19–4.E30), `ta` = tan α* (ISO-W).
                fn mf_fy0(ta: 1, gamma: rad, fz: N, fmu: 1, low: 1) -> N {
                    let gy = mf_gamma_y(gamma);
                    let ay = ta + mf_shy(gamma, fz, fmu);
                    let ey = ((pey1 + pey2 * mf_dfz(fz)) * (1.0 + pey5 * gy.powi(2) - (pey3 + pey4 * gy) * ay.signum()) * ley).min(1.0);
                    mf_sine(mf_by(gamma, fz, fmu), pcy1 * lcy, mf_muy(gamma, fz, fmu) * fz, ey, ay) + low * mf_svy(gamma, fz, fmu)
                }
                /// Combined-slip weighting G_xα of F_x (4.E51–4.E57).
                fn mf_gxa(kappa: 1, ta: 1, gamma: rad, fz: N) -> 1 {
                    let bxa = (rbx1 + rbx3 * mf_gamma_x(gamma).powi(2)) * (rbx2 * kappa).atan().cos() * lxal;
                    let exa = (rex1 + rex2 * mf_dfz(fz)).min(1.0);
                    mf_cosine(bxa, rcx1, exa, ta + rhx1) / mf_cosine(bxa, rcx1, exa, rhx1)
                }
                /// Combined-slip weighting G_yκ of F_y (4.E59–4.E65).
                fn mf_gyk(kappa: 1, ta: 1, gamma: rad, fz: N) -> 1 {
                    let byk = (rby1 + rby4 * mf_gamma_y(gamma).powi(2)) * (rby2 * (ta - rby3)).atan().cos() * lyka;
                    let eyk = (rey1 + rey2 * mf_dfz(fz)).min(1.0);
                    let shyk = rhy1 + rhy2 * mf_dfz(fz);
                    mf_cosine(byk, rcy1, eyk, kappa + shyk) / mf_cosine(byk, rcy1, eyk, shyk)
                }
                /// κ-induced side force S_Vyκ (4.E66, 4.E67), before the low-speed factor.
                fn mf_svyk(kappa: 1, ta: 1, gamma: rad, fz: N, fmu: 1) -> N {
                    mf_muy(gamma, fz, fmu) * fz * (rvy1 + rvy2 * mf_dfz(fz) + rvy3 * mf_gamma_y(gamma))
                        * (rvy4 * ta).atan().cos() * (rvy5 * (rvy6 * kappa).atan()).sin() * lvyka
                }
                /// Combined longitudinal force F_x = G_xα F_x0 (4.E50).
                fn mf_fx(kappa: 1, ta: 1, gamma: rad, fz: N, fmu: 1, low: 1) -> N {
                    mf_gxa(kappa, ta, gamma, fz) * mf_fx0(kappa, gamma, fz, fmu, low)
                }
                /// Combined lateral force F_y = G_yκ F_y0 + S_Vyκ (4.E58).
                fn mf_fy(kappa: 1, ta: 1, gamma: rad, fz: N, fmu: 1, low: 1) -> N {
                    mf_gyk(kappa, ta, gamma, fz) * mf_fy0(ta, gamma, fz, fmu, low) + low * mf_svyk(kappa, ta, gamma, fz, fmu)
                }
                /// Trail slope B_t (4.E40): camber terms QBZ4 γ_z + QBZ5 |γ_z| (PAC2002) or
                /// QBZ5 |γ*| + QBZ6 γ*² (MF 6.1).
                fn mf_bt(gamma: rad, fz: N, fmu: 1) -> 1 {
                    let gz = mf_gamma_z(gamma);
                    let camber = if mf_version < 0.5 { qbz4 * gz + qbz5 * gz.abs() } else { qbz5 * gz.abs() + qbz6 * gz.powi(2) };
                    (qbz1 + qbz2 * mf_dfz(fz) + qbz3 * mf_dfz(fz).powi(2)) * (1.0 + camber) * lky / (lmuy * fmu)
                }
                /// Peak trail D_t (4.E42, 4.E43): camber terms QDZ3 γ_z (PAC2002) or QDZ3 |γ*|
                /// (MF 6.1), plus QDZ4 γ².
                fn mf_dt(gamma: rad, fz: N) -> m {
                    let gz = mf_gamma_z(gamma);
                    let linear = if mf_version < 0.5 { qdz3 * gz } else { qdz3 * gz.abs() };
                    fz * unloaded_radius / (fnomin * lfzo) * (qdz1 + qdz2 * mf_dfz(fz)) * (1.0 - ppz1 * mf_dpi())
                        * (1.0 + linear + qdz4 * gz.powi(2)) * ltr
                }
                /// Equivalent slip sqrt(x² + (K_xκ/K'_yα)² κ²) sgn(x) of combined slip (4.E77, 4.E78).
                fn mf_equivalent(x: 1, kappa: 1, gamma: rad, fz: N) -> 1 {
                    (x.powi(2) + (mf_kxk(fz) / (mf_kya(gamma, fz) + 0.000001)).powi(2) * kappa.powi(2) + 0.000000000000000000000000000001).sqrt()
                        * x.signum()
                }
                /// Aligning moment M_z = −t F'_y + M_zr + s F_x (4.E71–4.E78, with 4.E31–4.E49) of
                /// the forces `fx`, `fy` at that slip: F'_y = F_y − S_Vyκ (PAC2002) or F_y at γ = 0
                /// without S_Vyκ (MF 6.1).
                fn mf_mz(kappa: 1, ta: 1, gamma: rad, fz: N, fmu: 1, low: 1, fx: N, fy: N) -> N*m {
                    let gz = mf_gamma_z(gamma);
                    let cos_alpha = 1.0 / (1.0 + ta.powi(2)).sqrt();
                    let at = ta + qhz1 + qhz2 * mf_dfz(fz) + (qhz3 + qhz4 * mf_dfz(fz)) * gz;
                    let bt = mf_bt(gamma, fz, fmu);
                    let et = ((qez1 + qez2 * mf_dfz(fz) + qez3 * mf_dfz(fz).powi(2))
                        * (1.0 + (qez4 + qez5 * gz) * 2.0 / 3.141592653589793 * (bt * qcz1 * at).atan())).min(1.0);
                    let trail = low * mf_dt(gamma, fz) * mf_cosine(bt, qcz1, et, mf_equivalent(at, kappa, gamma, fz)) * cos_alpha;
                    let ar = ta + mf_shy(gamma, fz, fmu) + mf_svy(gamma, fz, fmu) / (mf_kya(gamma, fz) + 0.000001);
                    let br = qbz9 * lky / (lmuy * fmu) + qbz10 * mf_by(gamma, fz, fmu) * pcy1 * lcy;
                    let dr = fz * unloaded_radius * ((qdz6 + qdz7 * mf_dfz(fz)) * lres
                        + ((qdz8 + qdz9 * mf_dfz(fz)) * (1.0 + ppz2 * mf_dpi()) + (qdz10 + qdz11 * mf_dfz(fz)) * gz.abs()) * gz
                            * (if mf_version < 0.5 { 1.0 } else { lkzc }))
                        * lmuy * fmu * cos_alpha;
                    let residual = low * dr * (br * mf_equivalent(ar, kappa, gamma, fz)).atan().cos();
                    let arm = unloaded_radius * (ssz1 + ssz2 * fy / (fnomin * lfzo) + (ssz3 + ssz4 * mf_dfz(fz)) * gz) * ls;
                    let fy_prime = if mf_version < 0.5 {
                        fy - low * mf_svyk(kappa, ta, gamma, fz, fmu)
                    } else {
                        mf_gyk(kappa, ta, 0.0, fz) * mf_fy0(ta, 0.0, fz, fmu, low)
                    };
                    -trail * fy_prime + residual + arm * fx
                }
                /// 1 where USE_MODE has F_x (longitudinal, uncombined, combined), else 0.
                fn mf_has_fx() -> 1 {
                    if use_mode < 0.5 { 1.0 } else { if use_mode < 1.5 { 0.0 } else { 1.0 } }
                }
                /// 1 where USE_MODE has F_y and M_z (lateral, uncombined, combined), else 0.
                fn mf_has_fy() -> 1 {
                    if use_mode < 0.5 { 0.0 } else { 1.0 }
                }
                /// 1 where USE_MODE combines the slips, 0 where each force sees its own slip only.
                fn mf_combines() -> 1 {
                    if use_mode < 2.5 { 0.0 } else { 1.0 }
                }
                /// Longitudinal force as USE_MODE has it (ISO-W, traction positive).
                fn mf_force_x(kappa: 1, ta: 1, gamma: rad, fz: N, fmu: 1, low: 1) -> N {
                    mf_has_fx() * mf_fx(kappa, mf_combines() * ta, gamma, fz, fmu, low)
                }
                /// Lateral force as USE_MODE has it (ISO-W).
                fn mf_force_y(kappa: 1, ta: 1, gamma: rad, fz: N, fmu: 1, low: 1) -> N {
                    mf_has_fy() * mf_fy(mf_combines() * kappa, ta, gamma, fz, fmu, low)
                }
                /// Aligning moment as USE_MODE has it (ISO-W, about the upward normal).
                fn mf_moment_z(kappa: 1, ta: 1, gamma: rad, fz: N, fmu: 1, low: 1) -> N*m {
                    mf_has_fy() * mf_mz(
                        mf_combines() * kappa, ta, gamma, fz, fmu, low,
                        mf_combines() * mf_force_x(kappa, ta, gamma, fz, fmu, low),
                        mf_force_y(kappa, ta, gamma, fz, fmu, low),
                    )
                }
        } }
    };
}

magic_formula_tire! { rig
    /// A Magic Formula tire on a test bench: slip, camber, load and speed as inputs, the
    /// forces and moment of the tire (ISO-W) as outputs; the bench carriage is pushed by
    /// F_x. For plotting the tire's curves and testing the functions.
    pub MagicFormulaTire {
        /// Mass of the bench carriage.
        param bench_mass: kg = 100.0 in 1.0..1000000.0;
        /// Longitudinal slip κ (ISO-W, traction positive).
        input kappa: 1;
        /// Slip angle α (ISO-W).
        input alpha: rad;
        /// Camber γ (ISO-W).
        input gamma: rad;
        /// Normal load.
        input load: N;
        /// Forward speed of the wheel centre (for the low-speed factor).
        input speed: m/s;
        /// Road friction over the tire's own (scales λ_μx, λ_μy).
        input friction: 1;
        coord x: m;
        frame bench in ground { at: [x, 0.0, 0.0] }
        body carriage in bench { mass: bench_mass }
        point contact in bench at [0.0, 0.0, 0.0];
        let low = mf_low_speed(speed);
        let ta = alpha.tan();
        force tire at contact in bench =
            [mf_force_x(kappa, ta, gamma, load, friction, low), 0.0, 0.0];
        /// Longitudinal force F_x.
        output fx = mf_force_x(kappa, ta, gamma, load, friction, low);
        /// Lateral force F_y.
        output fy = mf_force_y(kappa, ta, gamma, load, friction, low);
        /// Aligning moment M_z.
        output mz = mf_moment_z(kappa, ta, gamma, load, friction, low);
    }
}
