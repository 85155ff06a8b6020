//! The state-space form `ẋ = f(x, inputs, p)` with `x = (q, u)`, outputs
//! `y = g(x, ẋ, inputs, p)`, and exact Jacobians `∂f/∂x`, `∂f/∂inputs`, `∂f/∂p`, `∂g/∂x`,
//! `∂g/∂inputs`, `∂g/∂p`.
//!
//! The mass matrix is split into its coupled blocks (speeds that share an off-diagonal
//! entry); wheel spins and other decoupled speeds become 1×1 blocks, i.e. a division.
//! Each block is factorised symbolically by Gaussian elimination without pivoting — safe
//! because a mass matrix is symmetric positive definite — so the factors are shared
//! nodes and no symbolic inverse is formed. The Jacobian of the accelerations is
//! `M⁻¹ (∂F/∂x − (∂M/∂x) u̇)`, each column a solve with the same shared factors; the
//! parameter sensitivities `∂f/∂p` are the same columns for the parameters.

use std::collections::HashMap;

use super::{Equations, System};
use crate::chain_rule::ChainRule;
use crate::diag::Diagnostic;
use crate::expr::{ExprId, Graph, SymId};

/// One coupled block of the mass matrix, factorised.
#[derive(Clone, Debug)]
pub struct MassBlock {
    /// Speed indices of the block, ascending.
    pub speeds: Vec<usize>,
    /// Elimination multipliers `l[row][col]` (below the diagonal).
    lower: Vec<Vec<ExprId>>,
    /// The eliminated upper-triangular matrix (diagonal = pivots).
    upper: Vec<Vec<ExprId>>,
}

/// `ẋ = f`, its Jacobians and the outputs.
#[derive(Clone, Debug)]
pub struct StateSpace {
    /// `x = (q, u)`.
    pub states: Vec<SymId>,
    pub inputs: Vec<SymId>,
    /// The parameters, in declaration order.
    pub params: Vec<SymId>,
    /// `ẋ`, one entry per state.
    pub rhs: Vec<ExprId>,
    /// `∂ẋ_i/∂x_j`.
    pub jacobian_x: Vec<Vec<ExprId>>,
    /// `∂ẋ_i/∂input_k`.
    pub jacobian_u: Vec<Vec<ExprId>>,
    /// `∂ẋ_i/∂p_k`: the parameter sensitivities.
    pub jacobian_p: Vec<Vec<ExprId>>,
    /// Outputs with `u̇` replaced by the accelerations.
    pub outputs: Vec<ExprId>,
    /// `∂y_i/∂x_j`.
    pub output_jacobian_x: Vec<Vec<ExprId>>,
    /// `∂y_i/∂input_k`: the direct feedthrough.
    pub output_jacobian_u: Vec<Vec<ExprId>>,
    /// `∂y_i/∂p_k`, through `ẋ`.
    pub output_jacobian_p: Vec<Vec<ExprId>>,
    /// The coupled blocks of the mass matrix.
    pub blocks: Vec<MassBlock>,
}

impl StateSpace {
    /// Builds the state-space form; fails if a block of the mass matrix is structurally
    /// singular (a pivot that is identically zero).
    pub fn new(sys: &mut System, eq: &Equations) -> Result<StateSpace, Diagnostic> {
        let blocks = factorise_blocks(sys, &eq.mass_matrix)?;
        let n_speeds = sys.speeds.len();
        let g = &mut sys.graph;
        let accelerations = solve(g, &blocks, &eq.forcing, n_speeds);
        let rates: HashMap<SymId, ExprId> = sys
            .speeds
            .iter()
            .map(|s| s.rate_sym)
            .zip(accelerations.iter().copied())
            .collect();
        let states: Vec<SymId> = sys
            .coords
            .iter()
            .map(|c| c.scalar.sym)
            .chain(sys.speeds.iter().map(|s| s.scalar.sym))
            .collect();
        let inputs: Vec<SymId> = sys.inputs.iter().map(|i| i.sym).collect();
        let params: Vec<SymId> = sys.params.iter().map(|p| p.scalar.sym).collect();
        let named: Vec<ExprId> = sys.names.iter().map(|&(_, e)| e).collect();
        let mut rhs = eq.kinematics.clone();
        rhs.extend(&accelerations);
        let column = |g: &mut Graph, chain: Option<&ChainRule>, wrt: SymId| -> Vec<ExprId> {
            let derivative = |g: &mut Graph, e: ExprId| match chain {
                Some(chain) => chain.derivative(g, e, wrt),
                None => g.derivative(e, wrt),
            };
            let mut res: Vec<ExprId> = eq.kinematics.iter().map(|&w| derivative(g, w)).collect();
            let load: Vec<ExprId> = (0..n_speeds)
                .map(|r| {
                    let df = derivative(g, eq.forcing[r]);
                    let mut terms = vec![df];
                    for (s, &acc) in accelerations.iter().enumerate() {
                        let dm = derivative(g, eq.mass_matrix[r][s]);
                        if !g.is_zero(dm) {
                            let product = g.mul2(dm, acc);
                            terms.push(g.neg(product));
                        }
                    }
                    g.add(&terms)
                })
                .collect();
            res.extend(solve(g, &blocks, &load, n_speeds));
            res
        };
        let columns_x: Vec<Vec<ExprId>> = states.iter().map(|&x| column(g, None, x)).collect();
        let columns_u: Vec<Vec<ExprId>> = inputs.iter().map(|&u| column(g, None, u)).collect();
        // the parameters, many, are differentiated through the named subexpressions'
        // local gradients; states and inputs node by node (`chain_rule` has the counts)
        let chain = ChainRule::new(g, &named);
        let columns_p: Vec<Vec<ExprId>> =
            params.iter().map(|&p| column(g, Some(&chain), p)).collect();
        let outputs: Vec<ExprId> = sys.outputs.iter().map(|o| o.value).collect();
        let outputs = g.substitute(&outputs, &rates);
        let output_jacobian_x = g.jacobian(&outputs, &states);
        let output_jacobian_u = g.jacobian(&outputs, &inputs);
        let output_jacobian_p = chain.jacobian(g, &outputs, &params);
        Ok(StateSpace {
            jacobian_x: transpose(&columns_x, rhs.len()),
            jacobian_u: transpose(&columns_u, rhs.len()),
            jacobian_p: transpose(&columns_p, rhs.len()),
            states,
            inputs,
            params,
            rhs,
            outputs,
            output_jacobian_x,
            output_jacobian_u,
            output_jacobian_p,
            blocks,
        })
    }

    /// `true` where `∂ẋ_i/∂x_j` is not identically zero.
    pub fn sparsity_x(&self, graph: &Graph) -> Vec<Vec<bool>> {
        sparsity(graph, &self.jacobian_x)
    }

    /// `true` where `∂ẋ_i/∂input_k` is not identically zero.
    pub fn sparsity_u(&self, graph: &Graph) -> Vec<Vec<bool>> {
        sparsity(graph, &self.jacobian_u)
    }
}

fn sparsity(graph: &Graph, matrix: &[Vec<ExprId>]) -> Vec<Vec<bool>> {
    matrix
        .iter()
        .map(|row| row.iter().map(|&e| !graph.is_zero(e)).collect())
        .collect()
}

fn transpose(columns: &[Vec<ExprId>], n_rows: usize) -> Vec<Vec<ExprId>> {
    (0..n_rows)
        .map(|i| columns.iter().map(|c| c[i]).collect())
        .collect()
}

/// Groups speeds coupled by non-zero off-diagonal mass entries (union-find), then
/// factorises each group.
fn factorise_blocks(sys: &mut System, mass: &[Vec<ExprId>]) -> Result<Vec<MassBlock>, Diagnostic> {
    let n = mass.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for (r, row) in mass.iter().enumerate() {
        for (s, &m) in row.iter().enumerate() {
            if r != s && !sys.graph.is_zero(m) {
                let (a, b) = (root(&mut parent, r), root(&mut parent, s));
                parent[a.max(b)] = a.min(b);
            }
        }
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut group_of: HashMap<usize, usize> = HashMap::new();
    for i in 0..n {
        let r = root(&mut parent, i);
        let g = *group_of.entry(r).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[g].push(i);
    }
    groups
        .into_iter()
        .map(|speeds| factorise(sys, mass, speeds))
        .collect()
}

fn factorise(
    sys: &mut System,
    mass: &[Vec<ExprId>],
    speeds: Vec<usize>,
) -> Result<MassBlock, Diagnostic> {
    let g = &mut sys.graph;
    let k = speeds.len();
    let mut upper: Vec<Vec<ExprId>> = speeds
        .iter()
        .map(|&r| speeds.iter().map(|&s| mass[r][s]).collect())
        .collect();
    let zero = g.int(0);
    let mut lower = vec![vec![zero; k]; k];
    for col in 0..k {
        let pivot = upper[col][col];
        if g.is_zero(pivot) {
            let names: Vec<String> = speeds
                .iter()
                .map(|&s| format!("`{}`", sys.speeds[s].scalar.name))
                .collect();
            let speed = &sys.speeds[speeds[col]].scalar;
            let message = if k == 1 {
                format!(
                    "speed `{}` has no inertia: no body moves when it changes; attach a body or remove the speed",
                    speed.name
                )
            } else {
                format!(
                    "the mass matrix of the speeds {} is singular at `{}`; some speed has no independent inertia",
                    names.join(", "),
                    speed.name
                )
            };
            return Err(Diagnostic::error(message).at(speed.span));
        }
        for row in col + 1..k {
            if g.is_zero(upper[row][col]) {
                continue;
            }
            let l = g.div(upper[row][col], pivot);
            lower[row][col] = l;
            for j in col..k {
                let product = g.mul2(l, upper[col][j]);
                upper[row][j] = g.sub(upper[row][j], product);
            }
        }
    }
    Ok(MassBlock {
        speeds,
        lower,
        upper,
    })
}

/// `M⁻¹ b` with the block factors (forward elimination, back substitution).
fn solve(g: &mut Graph, blocks: &[MassBlock], b: &[ExprId], n: usize) -> Vec<ExprId> {
    let zero = g.int(0);
    let mut res = vec![zero; n];
    for block in blocks {
        let k = block.speeds.len();
        let mut y: Vec<ExprId> = block.speeds.iter().map(|&s| b[s]).collect();
        for col in 0..k {
            for row in col + 1..k {
                if !g.is_zero(block.lower[row][col]) {
                    let product = g.mul2(block.lower[row][col], y[col]);
                    y[row] = g.sub(y[row], product);
                }
            }
        }
        let mut x = vec![zero; k];
        for i in (0..k).rev() {
            let mut terms = vec![y[i]];
            for j in i + 1..k {
                if !g.is_zero(block.upper[i][j]) {
                    let product = g.mul2(block.upper[i][j], x[j]);
                    terms.push(g.neg(product));
                }
            }
            let numerator = g.add(&terms);
            x[i] = g.div(numerator, block.upper[i][i]);
        }
        for (i, &s) in block.speeds.iter().enumerate() {
            res[s] = x[i];
        }
    }
    res
}
