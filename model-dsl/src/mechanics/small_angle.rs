//! Small-angle assumptions: equations expanded to first order in the declared small
//! coordinates.
//!
//! What is kept, exactly: each equation `E(x)` is replaced by its first-order Taylor
//! expansion `E|₀ + Σ s ∂E/∂s|₀` in the *small set* `s`, which holds every coordinate
//! declared by `assume small(...)`, the speed that is that coordinate's rate (`φ̇`), and
//! that speed's rate (`φ̈`), all counted as first order. So `sin φ → φ`, `cos φ → 1`,
//! terms linear in small quantities are kept whatever they multiply (`m h φ̈`,
//! `m g h φ`, `(I_yy − I_zz) θ̇ r`), and products of two small quantities (`φ θ`,
//! `φ̇ θ̇`, `φ φ̈`) are dropped. Quantities that are not declared small (speeds `v_x`,
//! yaw rate, wheel travel, steer angle) are kept exactly.

use std::collections::HashMap;

use super::System;
use crate::expr::{ExprId, Graph, SymId};

/// The small set of a system: small coordinates, their own speeds and speed rates.
pub fn small_symbols(sys: &System) -> Vec<SymId> {
    let mut res = Vec::new();
    for (index, c) in sys.coords.iter().enumerate() {
        if !c.small {
            continue;
        }
        res.push(c.scalar.sym);
        for s in sys.speeds.iter().filter(|s| s.of_coord == Some(index)) {
            res.push(s.scalar.sym);
            res.push(s.rate_sym);
        }
    }
    res
}

/// First-order Taylor expansion of each expression in the symbols `small`, about zero.
pub fn first_order(graph: &mut Graph, exprs: &[ExprId], small: &[SymId]) -> Vec<ExprId> {
    if small.is_empty() {
        return exprs.to_vec();
    }
    let zero = graph.int(0);
    let at_zero: HashMap<SymId, ExprId> = small.iter().map(|&s| (s, zero)).collect();
    exprs
        .iter()
        .map(|&e| {
            let mut terms = graph.substitute(&[e], &at_zero);
            for &s in small {
                let slope = graph.derivative(e, s);
                let slope_at_zero = graph.substitute(&[slope], &at_zero)[0];
                let symbol = graph.sym(s);
                terms.push(graph.mul2(symbol, slope_at_zero));
            }
            graph.add(&terms)
        })
        .collect()
}
