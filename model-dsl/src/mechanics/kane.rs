//! Kane's method: generalized active forces `F_r` and generalized inertia forces `F_r*`
//! from partial velocities, giving `F_r + F_r* = 0` for every generalized speed `u_r`.
//!
//! - body `B` (mass `m`, mass centre `G`, inertia `I` about `G`):
//!   `F_r* += −m a_G · ∂v_G/∂u_r − (I α + ω × I ω) · ∂ω/∂u_r`;
//! - gravity: `F_r += m g_vec · ∂v_G/∂u_r`;
//! - force `f` at point `P`: `F_r += f · ∂v_P/∂u_r`; torque `τ` on frame `A`:
//!   `F_r += τ · ∂ω_A/∂u_r`;
//! - spring/damper/element with tension `T` along stretch `s`: `F_r += −T ∂ṡ/∂u_r`
//!   (the principle of virtual work).
//!
//! All dot products are taken in the frame the body or point lives in, so rotations the
//! vectors share (the vehicle's yaw) never appear.

use super::kinematics::{rotation_between, Kinematics};
use super::vector::{Vec3, VectorOps};
use super::{Equations, FrameId, LoadTarget, System};
use crate::diag::Diagnostic;
use crate::expr::{ExprId, Graph};

/// Derives `M(q) u̇ = F` by Kane's method.
pub fn kane(sys: &mut System) -> Result<Equations, Vec<Diagnostic>> {
    let residuals = kane_residuals(sys);
    super::assemble(sys, residuals)
}

/// `F_r + F_r*` for every speed, before small-angle truncation.
pub fn kane_residuals(sys: &mut System) -> Vec<ExprId> {
    let kin = Kinematics::new(sys);
    let speeds: Vec<_> = sys.speeds.iter().map(|s| s.scalar.sym).collect();
    let mut terms: Vec<Vec<ExprId>> = vec![Vec::new(); speeds.len()];
    let add_power = |g: &mut Graph, force: &Vec3, velocity: &Vec3, terms: &mut Vec<Vec<ExprId>>| {
        for (r, &u) in speeds.iter().enumerate() {
            let partial = g.derivative3(velocity, u);
            let power = g.dot3(force, &partial);
            if !g.is_zero(power) {
                terms[r].push(power);
            }
        }
    };
    for body in sys.bodies.clone() {
        let g = &mut sys.graph;
        let velocity = kin.point_velocity(g, body.frame, &body.at);
        let acceleration = kin.point_acceleration(g, body.frame, &velocity);
        let minus_m = g.neg(body.mass);
        let inertia_force = g.scale3(minus_m, &acceleration);
        add_power(g, &inertia_force, &velocity, &mut terms);
        let omega = kin.omega[body.frame.0];
        let alpha = kin.angular_acceleration(g, body.frame);
        let i_alpha = g.mat_vec(&body.inertia, &alpha);
        let i_omega = g.mat_vec(&body.inertia, &omega);
        let gyroscopic = g.cross3(&omega, &i_omega);
        let sum = g.add3(&i_alpha, &gyroscopic);
        let minus_one = g.int(-1);
        let inertia_torque = g.scale3(minus_one, &sum);
        add_power(g, &inertia_torque, &omega, &mut terms);
        if let Some(gravity) = sys.gravity {
            let zero = g.int(0);
            let weight = g.mul2(body.mass, gravity);
            let down = g.neg(weight);
            let to_body = rotation_between(g, &sys.frames, FrameId::GROUND, body.frame);
            let force = g.mat_vec(&to_body, &[zero, zero, down]);
            add_power(g, &force, &velocity, &mut terms);
        }
    }
    for load in sys.loads.clone() {
        let g = &mut sys.graph;
        let (frame, velocity) = match load.target {
            LoadTarget::Point(p) => {
                let point = &sys.points[p];
                (
                    point.frame,
                    kin.point_velocity(g, point.frame, &point.position),
                )
            }
            LoadTarget::Frame(f) => (f, kin.omega[f.0]),
        };
        let to_frame = rotation_between(g, &sys.frames, load.frame, frame);
        let vector = g.mat_vec(&to_frame, &load.vector);
        add_power(g, &vector, &velocity, &mut terms);
    }
    for element in sys.elements.clone() {
        let g = &mut sys.graph;
        let minus_t = g.neg(element.tension);
        let zero = g.int(0);
        add_power(
            g,
            &[minus_t, zero, zero],
            &[element.stretch_rate, zero, zero],
            &mut terms,
        );
    }
    terms.iter().map(|t| sys.graph.add(t)).collect()
}
