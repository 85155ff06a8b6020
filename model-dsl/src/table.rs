//! Table lookups as expressions of the graph: a balanced tree of comparisons of the
//! argument with the breakpoints ([`crate::expr::Node::Select`]), with at each leaf the
//! polynomial of one segment (or cell) in the argument. The back end needs nothing of its
//! own for tables: the derivative of a select is the derivative of the branch taken, so
//! the Jacobians get each segment's exact slope, and the Rust and C printers print the
//! selects they print anyway.
//!
//! The segment coefficients are expressions of the values, which are parameters, so the
//! invariant cache ([`crate::invariants`]) computes them once per parameter set and a
//! lookup costs its comparisons and one polynomial.
//!
//! Conventions:
//! - a breakpoint belongs to the segment on its right (`x < b_k` goes left), so at a
//!   breakpoint the value is continuous and the slope is the right segment's;
//! - beyond an end, `hold` gives the end value (slope 0) and `linear` continues the end
//!   segment with its slope at the end breakpoint (for PCHIP the end slope `d_0` or
//!   `d_{n-1}`, so the curve stays C¹);
//! - PCHIP slopes are Fritsch–Carlson's as SciPy's `PchipInterpolator` computes them:
//!   0 where the secants change sign or one is 0, else the weighted harmonic mean
//!   `(w1 + w2) / (w1/δ_{k-1} + w2/δ_k)` with `w1 = 2h_k + h_{k-1}`, `w2 = h_k + 2h_{k-1}`;
//!   at the ends the shape-preserving three-point formula; a 2-point table is linear.

use crate::expr::{Cmp, ExprId, Graph};
use crate::ir::{Extrapolation, Interpolation};

/// One axis of a lookup: breakpoints (strictly ascending) and what it does beyond them.
pub struct Axis<'a> {
    pub breakpoints: &'a [f64],
    pub ends: [Extrapolation; 2],
}

/// The value of a table at `args`, given the expressions of its values (row-major, as
/// [`crate::ir::Table::grid`] orders them).
pub fn lookup(
    g: &mut Graph,
    method: Interpolation,
    axes: &[Axis<'_>],
    args: &[ExprId],
    values: &[ExprId],
) -> ExprId {
    match method {
        Interpolation::Linear => {
            let (axis, x) = (&axes[0], args[0]);
            let n = axis.breakpoints.len();
            pieces(g, x, axis.breakpoints, 0, n, &mut |g, p| {
                let (k, xe) = segment(g, axis, x, p);
                let b = axis.breakpoints;
                let slope = secant(g, values, b, k);
                let u = offset(g, xe, b[k]);
                let rise = g.mul2(slope, u);
                g.add2(values[k], rise)
            })
        }
        Interpolation::Pchip => pchip(g, &axes[0], args[0], values),
        Interpolation::Bilinear => bilinear(g, axes, args, values),
    }
}

/// The tree over pieces `lo..=hi` of an axis: piece 0 is below the first breakpoint,
/// piece `p` (1 ≤ p ≤ n-1) the segment from breakpoint `p-1` to `p`, piece `n` above the
/// last. Pieces `p` and `p+1` meet at breakpoint `p`.
fn pieces(
    g: &mut Graph,
    x: ExprId,
    breakpoints: &[f64],
    lo: usize,
    hi: usize,
    leaf: &mut dyn FnMut(&mut Graph, usize) -> ExprId,
) -> ExprId {
    if lo == hi {
        return leaf(g, lo);
    }
    let mid = (lo + hi).div_ceil(2);
    let left = pieces(g, x, breakpoints, lo, mid - 1, leaf);
    let right = pieces(g, x, breakpoints, mid, hi, leaf);
    let bound = g.constant(breakpoints[mid - 1]);
    g.select(Cmp::Lt, x, bound, left, right)
}

/// The segment whose polynomial piece `p` uses, and the coordinate it is evaluated at:
/// the argument, or the end breakpoint where the table holds beyond that end.
fn segment(g: &mut Graph, axis: &Axis<'_>, x: ExprId, p: usize) -> (usize, ExprId) {
    let n = axis.breakpoints.len();
    let k = p.saturating_sub(1).min(n - 2);
    let held = (p == 0 && axis.ends[0] == Extrapolation::Hold)
        || (p == n && axis.ends[1] == Extrapolation::Hold);
    let coordinate = if held {
        g.constant(axis.breakpoints[if p == 0 { 0 } else { n - 1 }])
    } else {
        x
    };
    (k, coordinate)
}

/// `x - b`.
fn offset(g: &mut Graph, x: ExprId, b: f64) -> ExprId {
    let minus_b = g.constant(-b);
    g.add2(x, minus_b)
}

/// The secant `(y_{k+1} - y_k) / (b_{k+1} - b_k)` of segment `k`.
fn secant(g: &mut Graph, y: &[ExprId], b: &[f64], k: usize) -> ExprId {
    let rise = g.sub(y[k + 1], y[k]);
    weighted(g, &[(1.0 / (b[k + 1] - b[k]), rise)])
}

fn pchip(g: &mut Graph, axis: &Axis<'_>, x: ExprId, y: &[ExprId]) -> ExprId {
    let b = axis.breakpoints;
    let n = b.len();
    let delta: Vec<ExprId> = (0..n - 1).map(|k| secant(g, y, b, k)).collect();
    let slopes = pchip_slopes(g, b, &delta);
    pieces(g, x, b, 0, n, &mut |g, p| {
        let end = if p == 0 {
            Some(0)
        } else if p == n {
            Some(n - 1)
        } else {
            None
        };
        if let Some(i) = end {
            let rule = axis.ends[usize::from(p == n)];
            return match rule {
                Extrapolation::Hold => y[i],
                Extrapolation::Linear => {
                    let u = offset(g, x, b[i]);
                    let rise = g.mul2(slopes[i], u);
                    g.add2(y[i], rise)
                }
            };
        }
        // y_k + d_k u + c2 u² + c3 u³ with u = x - b_k, the Hermite cubic of the segment
        let k = p - 1;
        let h = b[k + 1] - b[k];
        let (d0, d1) = (slopes[k], slopes[k + 1]);
        let c2 = weighted(g, &[(3.0 / h, delta[k]), (-2.0 / h, d0), (-1.0 / h, d1)]);
        let c3 = weighted(
            g,
            &[
                (1.0 / (h * h), d0),
                (1.0 / (h * h), d1),
                (-2.0 / (h * h), delta[k]),
            ],
        );
        let u = offset(g, x, b[k]);
        let (u2, u3) = (g.powi(u, 2), g.powi(u, 3));
        let terms = [y[k], g.mul2(d0, u), g.mul2(c2, u2), g.mul2(c3, u3)];
        g.add(&terms)
    })
}

/// `Σ c_i x_i`.
fn weighted(g: &mut Graph, terms: &[(f64, ExprId)]) -> ExprId {
    let scaled: Vec<ExprId> = terms
        .iter()
        .map(|&(c, x)| {
            let c = g.constant(c);
            g.mul2(c, x)
        })
        .collect();
    g.add(&scaled)
}

/// The PCHIP slope at every breakpoint (see the module documentation).
fn pchip_slopes(g: &mut Graph, b: &[f64], delta: &[ExprId]) -> Vec<ExprId> {
    let n = b.len();
    if n == 2 {
        return vec![delta[0], delta[0]];
    }
    let h: Vec<f64> = b.windows(2).map(|w| w[1] - w[0]).collect();
    let zero = g.int(0);
    let mut slopes = Vec::with_capacity(n);
    slopes.push(end_slope(g, h[0], h[1], delta[0], delta[1]));
    for k in 1..n - 1 {
        let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
        // (w1 + w2) δ_{k-1} δ_k / (w1 δ_k + w2 δ_{k-1}): the harmonic mean without a
        // division by a secant that may be 0 on the branch not taken
        let product = g.mul2(delta[k - 1], delta[k]);
        let numerator = weighted(g, &[(w1 + w2, product)]);
        let denominator = weighted(g, &[(w1, delta[k]), (w2, delta[k - 1])]);
        let mean = g.div(numerator, denominator);
        slopes.push(g.select(Cmp::Gt, product, zero, mean, zero));
    }
    slopes.push(end_slope(g, h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]));
    slopes
}

/// The shape-preserving three-point slope at an end: `((2h0 + h1) δ0 - h0 δ1) / (h0 + h1)`,
/// 0 if its sign differs from `δ0`'s, `3 δ0` if `δ0` and `δ1` differ in sign and it is
/// larger than `3 |δ0|` (`h0`, `δ0` of the end segment, `h1`, `δ1` of its neighbour).
fn end_slope(g: &mut Graph, h0: f64, h1: f64, delta0: ExprId, delta1: ExprId) -> ExprId {
    let zero = g.int(0);
    let d = weighted(
        g,
        &[
            ((2.0 * h0 + h1) / (h0 + h1), delta0),
            (-h0 / (h0 + h1), delta1),
        ],
    );
    let three_delta = weighted(g, &[(3.0, delta0)]);
    let (abs_d, abs_three) = (g.abs(d), g.abs(three_delta));
    let limited = g.select(Cmp::Gt, abs_d, abs_three, three_delta, d);
    let turns = g.mul2(delta0, delta1);
    let shaped = g.select(Cmp::Lt, turns, zero, limited, d);
    let agrees = g.mul2(d, delta0);
    g.select(Cmp::Gt, agrees, zero, shaped, zero)
}

fn bilinear(g: &mut Graph, axes: &[Axis<'_>], args: &[ExprId], v: &[ExprId]) -> ExprId {
    let (first, second) = (&axes[0], &axes[1]);
    let (n, m) = (first.breakpoints.len(), second.breakpoints.len());
    let (x, y) = (args[0], args[1]);
    pieces(g, x, first.breakpoints, 0, n, &mut |g, p| {
        let (i, xe) = segment(g, first, x, p);
        pieces(g, y, second.breakpoints, 0, m, &mut |g, q| {
            let (j, ye) = segment(g, second, y, q);
            let (a, b) = (first.breakpoints, second.breakpoints);
            let at = |r: usize, c: usize| v[r * m + c];
            let (v00, v10, v01, v11) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
            // v00 + (v10 - v00) s + (v01 - v00) t + (v11 - v10 - v01 + v00) s t
            let dx = offset(g, xe, a[i]);
            let s = weighted(g, &[(1.0 / (a[i + 1] - a[i]), dx)]);
            let dy = offset(g, ye, b[j]);
            let t = weighted(g, &[(1.0 / (b[j + 1] - b[j]), dy)]);
            let along_x = g.sub(v10, v00);
            let along_y = g.sub(v01, v00);
            let twist = weighted(g, &[(1.0, v11), (-1.0, v10), (-1.0, v01), (1.0, v00)]);
            let st = g.mul2(s, t);
            let terms = [
                v00,
                g.mul2(along_x, s),
                g.mul2(along_y, t),
                g.mul2(twist, st),
            ];
            g.add(&terms)
        })
    })
}
