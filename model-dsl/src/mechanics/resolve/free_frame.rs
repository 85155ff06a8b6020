//! The free (6-DOF) frame: `frame chassis in ground { free: [x, y, z, roll, pitch, yaw],
//! speeds: [u, v, w, p, q, r] }`.
//!
//! Axes as ISO 8855 (x forward, y left, z up); orientation by Z-Y-X Euler angles,
//! `R = Rz(yaw) Ry(pitch) Rx(roll)` with `v_ground = R v_frame`. The speeds are
//! body-fixed: `[u, v, w]` is the origin's velocity and `[p, q, r]` the angular
//! velocity, both in the frame's own axes. The kinematic equations are
//!
//! ```text
//! [ẋ, ẏ, ż] = R [u, v, w]
//! roll'  = p + (q sin roll + r cos roll) tan pitch
//! pitch' = q cos roll − r sin roll
//! yaw'   = (q sin roll + r cos roll) / cos pitch
//! ```
//!
//! They are singular at `pitch = ±90°` (gimbal lock: roll and yaw turn about the same
//! axis there): the rates of roll and yaw grow as `1 / cos pitch`. A motion that passes
//! near it is still represented (roll and yaw swing by up to 180° while it passes), but
//! within [`SINGULAR_COS`] of it (`|cos pitch| < 1e-6`, 1e-6 rad from ±90°) the Euler
//! angles have lost six digits, and the equations divide by zero there instead: the
//! rates of roll and yaw become non-finite, so any integrator stops the run as
//! diverged, with the time and the state, pitch ±1.570796 in it.

use super::super::vector::{Mat3, VectorOps};
use super::super::{Coordinate, FrameData, FrameId};
use super::Resolver;
use crate::diag::Diagnostic;
use crate::expr::{Cmp, ExprId, SymKind};
use crate::ir::{self, Axis, Decl};

/// `|cos pitch|` below which the kinematic equations are refused (divide by zero).
const SINGULAR_COS: f64 = 1e-6;

/// Units of the coordinates `[x, y, z, roll, pitch, yaw]`.
const COORD_UNITS: [&str; 6] = ["m", "m", "m", "rad", "rad", "rad"];
/// Units of the speeds `[u, v, w, p, q, r]`.
const SPEED_UNITS: [&str; 6] = ["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"];

impl Resolver<'_> {
    /// Declares the frame's six coordinates and six speeds (rates resolved later).
    pub(super) fn declare_free_frame(&mut self, coords: &[Decl; 6], speeds: &[Decl; 6]) {
        let placeholder = self.graph.int(0);
        for (decl, unit) in coords.iter().zip(COORD_UNITS) {
            let scalar = self.declare(decl, unit, SymKind::Coord);
            self.coords.push(Coordinate {
                scalar,
                rate: placeholder,
                first_order: false,
                small: false,
                small_span: None,
            });
        }
        for (decl, unit) in speeds.iter().zip(SPEED_UNITS) {
            self.declare_speed(decl, unit, None);
        }
    }

    /// The kinematic equations of the free frame whose coordinates start at `coord` and
    /// whose speeds start at `speed`.
    pub(super) fn resolve_free_frame_rates(&mut self, coord: usize, speed: usize) {
        let [_, _, _, roll, pitch, yaw] = self.coordinate_symbols(coord);
        let [u, v, w, p, q, r] = self.speed_symbols(speed);
        let rotation = self.free_rotation(roll, pitch, yaw);
        let velocity = self.graph.mat_vec(&rotation, &[u, v, w]);
        let g = &mut self.graph;
        let (sin_roll, cos_roll) = (g.sin(roll), g.cos(roll));
        let (sin_pitch, cos_pitch) = (g.sin(pitch), g.cos(pitch));
        let q_sin = g.mul2(q, sin_roll);
        let r_cos = g.mul2(r, cos_roll);
        // q sin roll + r cos roll: the angular velocity about the yaw axis projected
        // onto the plane normal to the pitch axis
        let lateral = g.add2(q_sin, r_cos);
        // 1 / cos pitch, and a division by zero within SINGULAR_COS of the singularity
        let abs_cos = g.abs(cos_pitch);
        let threshold = g.constant(SINGULAR_COS);
        let zero = g.int(0);
        let divisor = g.select(Cmp::Lt, abs_cos, threshold, zero, cos_pitch);
        let yaw_rate = g.div(lateral, divisor);
        let roll_extra = g.mul2(yaw_rate, sin_pitch);
        let roll_rate = g.add2(p, roll_extra);
        let q_cos = g.mul2(q, cos_roll);
        let r_sin = g.mul2(r, sin_roll);
        let pitch_rate = g.sub(q_cos, r_sin);
        let rates = [
            velocity[0],
            velocity[1],
            velocity[2],
            roll_rate,
            pitch_rate,
            yaw_rate,
        ];
        for (k, rate) in rates.into_iter().enumerate() {
            self.coords[coord + k].rate = rate;
        }
    }

    /// The frame data of free frame `f`. A free frame moves in `ground`: its speeds are
    /// absolute (an inertial origin velocity and angular velocity).
    pub(super) fn free_frame_data(
        &mut self,
        f: &ir::Frame,
        parent: FrameId,
        coord: usize,
        speed: usize,
    ) -> FrameData {
        if parent != FrameId::GROUND {
            self.errors.push(
                Diagnostic::error(format!(
                    "free frame `{}` must move in `ground` (its speeds are absolute); \
                     declare it `frame {} in ground {{ ... }}`",
                    f.decl.name, f.decl.name
                ))
                .at(f.decl.ref_span(&f.parent)),
            );
        }
        let [x, y, z, roll, pitch, yaw] = self.coordinate_symbols(coord);
        let [u, v, w, p, q, r] = self.speed_symbols(speed);
        FrameData {
            name: f.decl.name.clone(),
            parent: Some(FrameId::GROUND),
            origin: [x, y, z],
            rotation: self.free_rotation(roll, pitch, yaw),
            omega_rel: [p, q, r],
            origin_velocity: Some([u, v, w]),
            span: f.decl.span,
        }
    }

    /// `Rz(yaw) Ry(pitch) Rx(roll)`.
    fn free_rotation(&mut self, roll: ExprId, pitch: ExprId, yaw: ExprId) -> Mat3 {
        let rz = self.graph.rotation(Axis::Z, yaw);
        let ry = self.graph.rotation(Axis::Y, pitch);
        let rx = self.graph.rotation(Axis::X, roll);
        let rzy = self.graph.mat_mul(&rz, &ry);
        self.graph.mat_mul(&rzy, &rx)
    }

    fn coordinate_symbols(&mut self, start: usize) -> [ExprId; 6] {
        [0, 1, 2, 3, 4, 5].map(|k| self.graph.sym(self.coords[start + k].scalar.sym))
    }

    fn speed_symbols(&mut self, start: usize) -> [ExprId; 6] {
        [0, 1, 2, 3, 4, 5].map(|k| self.graph.sym(self.speeds[start + k].scalar.sym))
    }
}
