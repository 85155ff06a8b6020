//! Expected equations written as text (`"(-ks*(zs - zu) - cs*(zs_dot - zu_dot))/ms"`)
//! and built in a derivation's graph, so tests compare like with like.

use model_dsl::ir::{parse_expr, BinOp, Expr, ExprKind};
use model_dsl::{ExprId, Func1, Graph};

/// Builds `text` in `graph`; every name must already be a symbol of the graph
/// (`name'` is written `name_rate`). Panics on a malformed or unknown expression:
/// this is test support, where a panic is a failed test.
pub fn expr(graph: &mut Graph, text: &str) -> ExprId {
    let parsed = parse_expr(text).unwrap_or_else(|d| panic!("{text}: {d}"));
    lower(graph, &parsed)
}

fn lower(g: &mut Graph, e: &Expr) -> ExprId {
    match &e.kind {
        ExprKind::Num(x) => g.constant(*x),
        ExprKind::Name(name) => {
            let symbol_name = match name.strip_suffix("_rate") {
                Some(speed) => format!("{speed}'"),
                None => name.clone(),
            };
            let sym = g
                .find_symbol(&symbol_name)
                .unwrap_or_else(|| panic!("unknown symbol `{symbol_name}`"));
            g.sym(sym)
        }
        ExprKind::Neg(x) => {
            let x = lower(g, x);
            g.neg(x)
        }
        ExprKind::Binary(op, a, b) => {
            let (a, b) = (lower(g, a), lower(g, b));
            match op {
                BinOp::Add => g.add2(a, b),
                BinOp::Sub => g.sub(a, b),
                BinOp::Mul => g.mul2(a, b),
                BinOp::Div => g.div(a, b),
                BinOp::Pow => g.pow(a, b),
            }
        }
        ExprKind::Call(f, args) => {
            let args: Vec<ExprId> = args.iter().map(|a| lower(g, a)).collect();
            let func = Func1::ALL
                .into_iter()
                .find(|func| func.name() == f)
                .unwrap_or_else(|| panic!("unknown function `{f}`"));
            g.fn1(func, args[0])
        }
        other => panic!("unsupported in expected equations: {other:?}"),
    }
}
