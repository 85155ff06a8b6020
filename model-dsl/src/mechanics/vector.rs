//! Symbolic 3-vectors and 3×3 matrices as arrays of [`ExprId`]s, with the few operations
//! kinematics needs (dot, cross, matrix products, elementary rotations).

use crate::expr::{ExprId, Graph, SymId};
use crate::ir::Axis;

/// Components of a vector in some frame.
pub type Vec3 = [ExprId; 3];
/// A 3×3 matrix, rows first.
pub type Mat3 = [[ExprId; 3]; 3];

/// Vector and matrix arithmetic on a graph.
pub trait VectorOps {
    fn zero3(&mut self) -> Vec3;
    fn identity3(&mut self) -> Mat3;
    fn add3(&mut self, a: &Vec3, b: &Vec3) -> Vec3;
    fn scale3(&mut self, k: ExprId, a: &Vec3) -> Vec3;
    fn dot3(&mut self, a: &Vec3, b: &Vec3) -> ExprId;
    fn cross3(&mut self, a: &Vec3, b: &Vec3) -> Vec3;
    fn mat_vec(&mut self, m: &Mat3, v: &Vec3) -> Vec3;
    fn mat_mul(&mut self, a: &Mat3, b: &Mat3) -> Mat3;
    fn derivative3(&mut self, v: &Vec3, wrt: SymId) -> Vec3;
    fn total_derivative3(&mut self, v: &Vec3, rates: &[(SymId, ExprId)]) -> Vec3;
    /// `R` such that `v_parent = R v_child` for a rotation of the child by `angle`
    /// about the shared `axis`.
    fn rotation(&mut self, axis: Axis, angle: ExprId) -> Mat3;
}

/// The transpose of a matrix.
pub fn transpose(m: &Mat3) -> Mat3 {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

impl VectorOps for Graph {
    fn zero3(&mut self) -> Vec3 {
        let zero = self.int(0);
        [zero; 3]
    }

    fn identity3(&mut self) -> Mat3 {
        let (zero, one) = (self.int(0), self.int(1));
        [[one, zero, zero], [zero, one, zero], [zero, zero, one]]
    }

    fn add3(&mut self, a: &Vec3, b: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| self.add2(a[i], b[i]))
    }

    fn scale3(&mut self, k: ExprId, a: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| self.mul2(k, a[i]))
    }

    fn dot3(&mut self, a: &Vec3, b: &Vec3) -> ExprId {
        let terms = [0, 1, 2].map(|i| self.mul2(a[i], b[i]));
        self.add(&terms)
    }

    fn cross3(&mut self, a: &Vec3, b: &Vec3) -> Vec3 {
        [(1, 2), (2, 0), (0, 1)].map(|(i, j)| {
            let p = self.mul2(a[i], b[j]);
            let q = self.mul2(a[j], b[i]);
            self.sub(p, q)
        })
    }

    fn mat_vec(&mut self, m: &Mat3, v: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| self.dot3(&m[i], v))
    }

    fn mat_mul(&mut self, a: &Mat3, b: &Mat3) -> Mat3 {
        let columns = transpose(b);
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| self.dot3(&a[i], &columns[j])))
    }

    fn derivative3(&mut self, v: &Vec3, wrt: SymId) -> Vec3 {
        [0, 1, 2].map(|i| self.derivative(v[i], wrt))
    }

    fn total_derivative3(&mut self, v: &Vec3, rates: &[(SymId, ExprId)]) -> Vec3 {
        [0, 1, 2].map(|i| self.total_derivative(v[i], rates))
    }

    fn rotation(&mut self, axis: Axis, angle: ExprId) -> Mat3 {
        let (c, s) = (self.cos(angle), self.sin(angle));
        let minus_s = self.neg(s);
        let (zero, one) = (self.int(0), self.int(1));
        match axis {
            Axis::X => [[one, zero, zero], [zero, c, minus_s], [zero, s, c]],
            Axis::Y => [[c, zero, s], [zero, one, zero], [minus_s, zero, c]],
            Axis::Z => [[c, minus_s, zero], [s, c, zero], [zero, zero, one]],
        }
    }
}
