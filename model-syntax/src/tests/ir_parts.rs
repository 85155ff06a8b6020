//! Every declaration, expression and location of a model, to check that the parser
//! located them all and to compare models without their locations and docs.

use model_dsl::diag::SpanId;
use model_dsl::ir::{CoordRate, Decl, Expr, ExprKind, FrameMotion, Law, Model, Value};

use crate::spans::SpanTable;

/// Mutable references to the parts of a model.
#[derive(Default)]
struct Parts<'m> {
    decls: Vec<&'m mut Decl>,
    /// Top-level expressions (their subexpressions are reached through them).
    exprs: Vec<&'m mut Expr>,
    /// Locations outside declarations and expressions.
    spans: Vec<&'m mut Option<SpanId>>,
}

impl<'m> Parts<'m> {
    fn of(model: &'m mut Model) -> Parts<'m> {
        let mut parts = Parts::default();
        for set in &mut model.index_sets {
            parts.spans.push(&mut set.span);
        }
        for p in &mut model.params {
            parts.decls.push(&mut p.decl);
            parts.value(&mut p.default);
        }
        parts
            .decls
            .extend(model.inputs.iter_mut().map(|i| &mut i.decl));
        for c in &mut model.coords {
            parts.decls.push(&mut c.decl);
            if let CoordRate::Expr(rate) = &mut c.rate {
                parts.exprs.push(rate);
            }
        }
        parts
            .decls
            .extend(model.speeds.iter_mut().map(|s| &mut s.decl));
        for f in &mut model.frames {
            parts.decls.push(&mut f.decl);
            parts.motion(&mut f.motion);
        }
        for p in &mut model.points {
            parts.decls.push(&mut p.decl);
            parts.exprs.extend(&mut p.position);
        }
        for b in &mut model.bodies {
            parts.decls.push(&mut b.decl);
            parts.exprs.push(&mut b.mass);
            parts.exprs.extend(&mut b.at);
            parts.exprs.extend(b.inertia.iter_mut().flatten().flatten());
        }
        for e in &mut model.elements {
            parts.decls.push(&mut e.decl);
            parts.exprs.push(&mut e.stretch);
            parts.exprs.push(match &mut e.law {
                Law::Stiffness(x) | Law::Damping(x) | Law::Force(x) => x,
            });
        }
        for l in &mut model.loads {
            parts.decls.push(&mut l.decl);
            parts.exprs.extend(&mut l.vector);
        }
        if let Some(g) = &mut model.gravity {
            parts.exprs.push(&mut g.g);
            parts.spans.push(&mut g.span);
        }
        for l in &mut model.lets {
            parts.decls.push(&mut l.decl);
            parts.value(&mut l.value);
        }
        for f in &mut model.functions {
            parts.decls.push(&mut f.decl);
            parts.exprs.extend(f.lets.iter_mut().map(|(_, e)| e));
            parts.exprs.push(&mut f.body);
        }
        for o in &mut model.outputs {
            parts.decls.push(&mut o.decl);
            parts.exprs.push(&mut o.value);
        }
        parts.spans.extend(model.small.iter_mut().map(|(_, s)| s));
        parts
    }

    fn value(&mut self, value: &'m mut Value) {
        match value {
            Value::One(e) => self.exprs.push(e),
            Value::PerMember(values) => self.exprs.extend(values),
        }
    }

    fn motion(&mut self, motion: &'m mut FrameMotion) {
        match motion {
            FrameMotion::Relative { origin, rotations } => {
                self.exprs.extend(origin);
                self.exprs
                    .extend(rotations.iter_mut().map(|r| &mut r.angle));
            }
            FrameMotion::Planar {
                x,
                y,
                yaw,
                vx,
                vy,
                yaw_rate,
            } => self.decls.extend([x, y, yaw, vx, vy, yaw_rate]),
            FrameMotion::Free { coords, speeds } => self
                .decls
                .extend(coords.iter_mut().chain(speeds.iter_mut())),
        }
    }
}

/// Calls `visit` on `expr` and all its subexpressions.
fn each_node(expr: &mut Expr, visit: &mut impl FnMut(&mut Expr)) {
    visit(expr);
    match &mut expr.kind {
        ExprKind::Num(_) | ExprKind::Quantity(..) | ExprKind::Name(_) | ExprKind::Index(..) => {}
        ExprKind::Neg(x) => each_node(x, visit),
        ExprKind::Binary(_, a, b) => {
            each_node(a, visit);
            each_node(b, visit);
        }
        ExprKind::Call(_, args) => args.iter_mut().for_each(|a| each_node(a, visit)),
        ExprKind::If {
            lhs,
            rhs,
            then,
            otherwise,
            ..
        } => [lhs, rhs, then, otherwise]
            .into_iter()
            .for_each(|x| each_node(x, visit)),
    }
}

/// The model without locations (reference locations included) and doc comments.
pub(super) fn without_spans_and_docs(mut model: Model) -> Model {
    model.doc.clear();
    let parts = Parts::of(&mut model);
    for decl in parts.decls {
        decl.span = None;
        decl.refs.clear();
        decl.doc.clear();
    }
    for expr in parts.exprs {
        each_node(expr, &mut |e| e.span = None);
    }
    for span in parts.spans {
        *span = None;
    }
    model
}

/// Declarations and expression nodes of `model` that have no span in `spans`.
pub(super) fn unlocated(model: &Model, spans: &SpanTable) -> Vec<String> {
    let mut model = model.clone();
    let parts = Parts::of(&mut model);
    let located = |span: Option<SpanId>| span.and_then(|id| spans.get(id)).is_some();
    let mut missing = Vec::new();
    for decl in parts.decls {
        if !located(decl.span) {
            missing.push(format!("declaration `{}`", decl.name));
        }
    }
    for expr in parts.exprs {
        each_node(expr, &mut |e| {
            if !located(e.span) {
                missing.push(format!("expression {:?}", e.kind));
            }
        });
    }
    for span in parts.spans {
        if !located(*span) {
            missing.push("an index set, gravity or small angle".to_owned());
        }
    }
    missing
}
