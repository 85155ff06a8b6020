//! Kinematics of frames and points: angular velocities, velocities and accelerations
//! (components in the moving frame), partial velocities, and rotations between frames.
//!
//! Velocities are built the way Kane's method wants them (`v_P = v_O + ω × r + ṙ`, with
//! the origin velocity of a planar vehicle frame given by body-fixed speeds), not by
//! differentiating inertial positions; [`super::lagrange`] uses the other route, so the
//! two derivations check each other.

use super::vector::{transpose, Mat3, Vec3, VectorOps};
use super::{FrameData, FrameId, System};
use crate::expr::{ExprId, Graph, SymId};

/// `R` with `v_ancestor = R v_frame`, walking up the frame tree.
pub fn rotation_to_ancestor(
    graph: &mut Graph,
    frames: &[FrameData],
    frame: FrameId,
    ancestor: FrameId,
) -> Mat3 {
    let mut res = graph.identity3();
    let mut current = frame;
    while current != ancestor {
        let f = &frames[current.0];
        res = graph.mat_mul(&f.rotation, &res);
        match f.parent {
            Some(p) => current = p,
            None => break,
        }
    }
    res
}

fn ancestors(frames: &[FrameData], frame: FrameId) -> Vec<FrameId> {
    let mut res = vec![frame];
    let mut current = frame;
    while let Some(p) = frames[current.0].parent {
        res.push(p);
        current = p;
    }
    res
}

/// The lowest common ancestor of two frames.
pub fn common_ancestor(frames: &[FrameData], a: FrameId, b: FrameId) -> FrameId {
    let of_b = ancestors(frames, b);
    ancestors(frames, a)
        .into_iter()
        .find(|f| of_b.contains(f))
        .unwrap_or(FrameId::GROUND)
}

/// `R` with `v_to = R v_from`, through the lowest common ancestor (so that rotations the
/// two frames share, such as the vehicle's yaw, never appear).
pub fn rotation_between(
    graph: &mut Graph,
    frames: &[FrameData],
    from: FrameId,
    to: FrameId,
) -> Mat3 {
    let ancestor = common_ancestor(frames, from, to);
    let up = rotation_to_ancestor(graph, frames, from, ancestor);
    let down = rotation_to_ancestor(graph, frames, to, ancestor);
    graph.mat_mul(&transpose(&down), &up)
}

/// Coordinates, in frame `target`, of the point at `position` (coordinates of `frame`),
/// measured from `target`'s origin.
pub fn position_in(
    graph: &mut Graph,
    frames: &[FrameData],
    frame: FrameId,
    position: &Vec3,
    target: FrameId,
) -> Vec3 {
    let ancestor = common_ancestor(frames, frame, target);
    let from_ancestor = position_in_ancestor(graph, frames, frame, position, ancestor);
    let zero = graph.zero3();
    let target_origin = position_in_ancestor(graph, frames, target, &zero, ancestor);
    let minus_one = graph.int(-1);
    let back = graph.scale3(minus_one, &target_origin);
    let relative = graph.add3(&from_ancestor, &back);
    let down = rotation_to_ancestor(graph, frames, target, ancestor);
    graph.mat_vec(&transpose(&down), &relative)
}

fn position_in_ancestor(
    graph: &mut Graph,
    frames: &[FrameData],
    frame: FrameId,
    position: &Vec3,
    ancestor: FrameId,
) -> Vec3 {
    let mut p = *position;
    let mut current = frame;
    while current != ancestor {
        let f = &frames[current.0];
        let rotated = graph.mat_vec(&f.rotation, &p);
        p = graph.add3(&f.origin, &rotated);
        match f.parent {
            Some(parent) => current = parent,
            None => break,
        }
    }
    p
}

/// Angular velocities and origin velocities of every frame (in the frame's own
/// coordinates), and the rates used to differentiate in time.
pub struct Kinematics {
    pub omega: Vec<Vec3>,
    pub origin_velocity: Vec<Vec3>,
    /// `(q, q̇)` pairs: differentiate a position, get a velocity linear in `u`.
    pub coordinate_rates: Vec<(SymId, ExprId)>,
    /// `(q, q̇)`, `(u, u̇)` and `(t, 1)`: differentiate a velocity, get an acceleration.
    pub state_rates: Vec<(SymId, ExprId)>,
}

impl Kinematics {
    pub fn new(sys: &mut System) -> Kinematics {
        let coordinate_rates = sys.coordinate_rates();
        let state_rates = sys.state_rates();
        Kinematics::from_frames(&mut sys.graph, &sys.frames, coordinate_rates, state_rates)
    }

    /// Kinematics of `frames` (parents before children) with the given rates.
    pub fn from_frames(
        graph: &mut Graph,
        frames: &[FrameData],
        coordinate_rates: Vec<(SymId, ExprId)>,
        state_rates: Vec<(SymId, ExprId)>,
    ) -> Kinematics {
        let mut kin = Kinematics {
            omega: Vec::new(),
            origin_velocity: Vec::new(),
            coordinate_rates,
            state_rates,
        };
        for frame in frames {
            let (omega, velocity) = kin.frame_motion(graph, frame);
            kin.omega.push(omega);
            kin.origin_velocity.push(velocity);
        }
        kin
    }

    /// ω and the origin velocity of `frame`, from its parent's (already computed).
    fn frame_motion(&self, g: &mut Graph, f: &FrameData) -> (Vec3, Vec3) {
        let Some(parent) = f.parent else {
            let zero = g.zero3();
            return (zero, zero);
        };
        let to_frame = transpose(&f.rotation);
        let parent_omega = g.mat_vec(&to_frame, &self.omega[parent.0]);
        let omega = g.add3(&parent_omega, &f.omega_rel);
        let velocity = match f.origin_velocity {
            Some(v) => v,
            None => {
                let in_parent = self.point_velocity_with(
                    g,
                    &self.omega[parent.0],
                    &self.origin_velocity[parent.0],
                    &f.origin,
                );
                g.mat_vec(&to_frame, &in_parent)
            }
        };
        (omega, velocity)
    }

    fn point_velocity_with(
        &self,
        g: &mut Graph,
        omega: &Vec3,
        origin_velocity: &Vec3,
        position: &Vec3,
    ) -> Vec3 {
        let rotating = g.cross3(omega, position);
        let relative = g.total_derivative3(position, &self.coordinate_rates);
        let sum = g.add3(origin_velocity, &rotating);
        g.add3(&sum, &relative)
    }

    /// Velocity of the point at `position` (fixed or moving in `frame`), in `frame`'s
    /// coordinates: `v_O + ω × r + ṙ`.
    pub fn point_velocity(&self, g: &mut Graph, frame: FrameId, position: &Vec3) -> Vec3 {
        self.point_velocity_with(
            g,
            &self.omega[frame.0],
            &self.origin_velocity[frame.0],
            position,
        )
    }

    /// Acceleration of a point whose velocity in `frame` coordinates is `velocity`:
    /// `d/dt v + ω × v`.
    pub fn point_acceleration(&self, g: &mut Graph, frame: FrameId, velocity: &Vec3) -> Vec3 {
        let rate = g.total_derivative3(velocity, &self.state_rates);
        let transport = g.cross3(&self.omega[frame.0], velocity);
        g.add3(&rate, &transport)
    }

    /// Angular acceleration of `frame` in its own coordinates (`d/dt ω`, as `ω × ω = 0`).
    pub fn angular_acceleration(&self, g: &mut Graph, frame: FrameId) -> Vec3 {
        g.total_derivative3(&self.omega[frame.0], &self.state_rates)
    }
}
