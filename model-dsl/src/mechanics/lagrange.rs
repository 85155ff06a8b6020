//! Lagrange's equations, as an independent second derivation for models whose speeds are
//! the coordinates' rates (`u = q̇`):
//! `d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q + ∂D/∂q̇ = Q`.
//!
//! Unlike [`super::kane`], velocities come from differentiating inertial positions and
//! angular velocities from `[ω]× = Rᵀ Ṙ`; linear springs and gravity enter through the
//! potential `V`, linear dampers through Rayleigh's dissipation function `D`, and every
//! other element and load through virtual work `Q`.

use super::kinematics::{position_in, rotation_between, rotation_to_ancestor, Kinematics};
use super::vector::{transpose, Vec3, VectorOps};
use super::{ElementLaw, Equations, FrameId, LoadTarget, System};
use crate::diag::Diagnostic;
use crate::expr::{ExprId, Graph, SymId};

/// Derives `M(q) u̇ = F` by Lagrange's equations.
pub fn lagrange(sys: &mut System) -> Result<Equations, Vec<Diagnostic>> {
    // q̇ = u: a coordinate's own speed, or a declared speed that is its whole rate
    let q_dot: Vec<SymId> = sys
        .coords
        .iter()
        .map(|c| {
            sys.graph
                .as_symbol(c.rate)
                .filter(|&s| sys.speeds.iter().any(|u| u.scalar.sym == s))
                .ok_or_else(|| {
                    vec![Diagnostic::error(format!(
                        "Lagrange's equations need every coordinate's rate to be a speed; `{}` has `{}`",
                        c.scalar.name,
                        crate::print::to_text(&sys.graph, c.rate)
                    ))]
                })
        })
        .collect::<Result<_, _>>()?;
    let mut distinct = q_dot.clone();
    distinct.sort();
    distinct.dedup();
    if sys.speeds.len() != q_dot.len() || distinct.len() != q_dot.len() {
        return Err(vec![Diagnostic::error(
            "Lagrange's equations need exactly one speed per coordinate",
        )]);
    }
    let kin = Kinematics::new(sys);
    let q: Vec<SymId> = sys.coords.iter().map(|c| c.scalar.sym).collect();
    let frames = sys.frames.clone();
    let g = &mut sys.graph;
    let mut kinetic = Vec::new();
    let mut potential = Vec::new();
    let mut dissipation = Vec::new();
    let mut generalized: Vec<Vec<ExprId>> = vec![Vec::new(); q.len()];
    let half = g.constant(0.5);
    for body in &sys.bodies {
        let p = position_in(g, &frames, body.frame, &body.at, FrameId::GROUND);
        let v = g.total_derivative3(&p, &kin.coordinate_rates);
        let v2 = g.dot3(&v, &v);
        kinetic.push(g.mul(&[half, body.mass, v2]));
        let omega = body_angular_velocity(g, &frames, body.frame, &kin.coordinate_rates);
        let i_omega = g.mat_vec(&body.inertia, &omega);
        let rotational = g.dot3(&omega, &i_omega);
        kinetic.push(g.mul2(half, rotational));
        if let Some(gravity) = sys.gravity {
            potential.push(g.mul(&[body.mass, gravity, p[2]]));
        }
    }
    for element in &sys.elements {
        match element.law {
            ElementLaw::Stiffness(k) => {
                let s2 = g.powi(element.stretch, 2);
                potential.push(g.mul(&[half, k, s2]));
            }
            ElementLaw::Damping(c) => {
                let r2 = g.powi(element.stretch_rate, 2);
                dissipation.push(g.mul(&[half, c, r2]));
            }
            ElementLaw::General => {
                for (i, &qi) in q.iter().enumerate() {
                    let ds = g.derivative(element.stretch, qi);
                    let work = g.mul(&[element.tension, ds]);
                    generalized[i].push(g.neg(work));
                }
            }
        }
    }
    for load in &sys.loads {
        let to_ground = rotation_between(g, &frames, load.frame, FrameId::GROUND);
        let vector = g.mat_vec(&to_ground, &load.vector);
        // virtual work: force · ∂p/∂q for a point, torque · ∂ω/∂q̇ for a frame
        let (lever, wrt): (Vec3, &[SymId]) = match load.target {
            LoadTarget::Point(index) => {
                let point = &sys.points[index];
                let p = position_in(g, &frames, point.frame, &point.position, FrameId::GROUND);
                (p, &q)
            }
            LoadTarget::Frame(f) => {
                let omega = body_angular_velocity(g, &frames, f, &kin.coordinate_rates);
                let to_ground = rotation_to_ancestor(g, &frames, f, FrameId::GROUND);
                (g.mat_vec(&to_ground, &omega), &q_dot)
            }
        };
        for (i, &s) in wrt.iter().enumerate() {
            let d = g.derivative3(&lever, s);
            generalized[i].push(g.dot3(&vector, &d));
        }
    }
    let kinetic = g.add(&kinetic);
    let potential = g.add(&potential);
    let dissipation = g.add(&dissipation);
    let mut residuals = Vec::with_capacity(q.len());
    for (i, (&qi, &ui)) in q.iter().zip(&q_dot).enumerate() {
        let momentum = g.derivative(kinetic, ui);
        let momentum_rate = g.total_derivative(momentum, &kin.state_rates);
        let dt_dq = g.derivative(kinetic, qi);
        let dv_dq = g.derivative(potential, qi);
        let dd_du = g.derivative(dissipation, ui);
        let q_i = g.add(&generalized[i]);
        let losses = g.add(&[momentum_rate, dv_dq, dd_du]);
        let gains = g.add2(q_i, dt_dq);
        residuals.push(g.sub(gains, losses));
    }
    // one equation per speed, in the speeds' order (coordinates may list them otherwise)
    let by_speed: Vec<ExprId> = sys
        .speeds
        .iter()
        .map(|s| {
            let i = q_dot
                .iter()
                .position(|&u| u == s.scalar.sym)
                .unwrap_or_default();
            residuals[i]
        })
        .collect();
    super::assemble(sys, by_speed)
}

/// `ω` of a frame in its own coordinates from `[ω]× = Rᵀ Ṙ` (R: frame → ground).
fn body_angular_velocity(
    g: &mut Graph,
    frames: &[super::FrameData],
    frame: FrameId,
    rates: &[(SymId, ExprId)],
) -> Vec3 {
    let rotation = rotation_to_ancestor(g, frames, frame, FrameId::GROUND);
    let rate = rotation.map(|row| g.total_derivative3(&row, rates));
    let w = g.mat_mul(&transpose(&rotation), &rate);
    [w[2][1], w[0][2], w[1][0]]
}
