//! Expansion of index sets: every declaration `over` a set becomes one declaration per
//! member (`zu[corner]` → `zu_fl`, `zu_fr`, ...), `x[corner]` in its expressions becomes
//! the member's name, per-member values are picked, and `sum(corner, e)` is unrolled.

use std::collections::HashMap;

use super::{
    Body, Coord, CoordRate, Decl, Element, Expr, ExprKind, Frame, FrameMotion, Input, Law, Let,
    Load, LoadKind, Model, Output, Param, Point, Rotation, Speed, State, Value,
};
use crate::diag::Diagnostic;

/// The member an index variable stands for while one copy is being made.
type Binding<'a> = HashMap<&'a str, &'a str>;

struct Expander<'m> {
    sets: HashMap<&'m str, &'m [String]>,
    /// Name of every indexed declaration → its index set.
    indexed: HashMap<String, &'m str>,
    /// The own speed `x_dot` of every indexed coordinate `x` → `x`: its members are
    /// `x_{member}_dot`, the speeds of the members `x_{member}`.
    own_speeds: HashMap<String, String>,
    errors: Vec<Diagnostic>,
}

impl Model {
    /// The same model with every index set expanded; errors for unknown sets, wrong
    /// numbers of per-member values and indexing of names that are not indexed.
    pub fn expand(&self) -> Result<Model, Vec<Diagnostic>> {
        let mut ex = Expander {
            sets: self
                .index_sets
                .iter()
                .map(|s| (s.name.as_str(), s.members.as_slice()))
                .collect(),
            indexed: HashMap::new(),
            own_speeds: HashMap::new(),
            errors: Vec::new(),
        };
        for set in self.index_sets.iter().filter(|s| s.members.is_empty()) {
            ex.errors.push(
                Diagnostic::error(format!(
                    "index set `{}` has no members; list them (`index {} in [a, b]`) or \
                     remove it",
                    set.name, set.name
                ))
                .at(set.span),
            );
        }
        ex.collect_indexed(self);
        // a table's values are numbers over no index set: their parameters need no expansion
        let mut table_params = Vec::new();
        for table in &self.tables {
            let errors = table.check();
            if errors.is_empty() {
                table_params.extend(table.value_params());
            }
            ex.errors.extend(errors);
        }
        let mut res = Model {
            name: self.name.clone(),
            doc: self.doc.clone(),
            index_sets: Vec::new(),
            params: ex.each(&self.params, |ex, p, b| Param {
                decl: ex.decl(&p.decl, b),
                unit: p.unit.clone(),
                default: Value::One(ex.value(&p.default, &p.decl, b)),
                range: p.range.clone(),
                choices: p.choices.clone(),
            }),
            inputs: ex.each(&self.inputs, |ex, i, b| Input {
                decl: ex.decl(&i.decl, b),
                unit: i.unit.clone(),
            }),
            coords: ex.each(&self.coords, |ex, c, b| Coord {
                decl: ex.decl(&c.decl, b),
                unit: c.unit.clone(),
                rate: match &c.rate {
                    CoordRate::OwnSpeed => CoordRate::OwnSpeed,
                    CoordRate::Expr(e) => CoordRate::Expr(ex.expr(e, b)),
                },
            }),
            states: ex.each(&self.states, |ex, s, b| State {
                decl: ex.decl(&s.decl, b),
                unit: s.unit.clone(),
                rate: ex.expr(&s.rate, b),
            }),
            speeds: ex.each(&self.speeds, |ex, s, b| Speed {
                decl: ex.decl(&s.decl, b),
                unit: s.unit.clone(),
            }),
            frames: ex.each(&self.frames, |ex, f, b| Frame {
                decl: ex.decl(&f.decl, b),
                parent: ex.reference(&f.parent, b),
                motion: match &f.motion {
                    FrameMotion::Relative { origin, rotations } => FrameMotion::Relative {
                        origin: ex.vec3(origin, b),
                        rotations: rotations
                            .iter()
                            .map(|r| Rotation {
                                axis: r.axis,
                                angle: ex.expr(&r.angle, b),
                            })
                            .collect(),
                    },
                    FrameMotion::Planar {
                        x,
                        y,
                        yaw,
                        vx,
                        vy,
                        yaw_rate,
                    } => FrameMotion::Planar {
                        x: ex.decl(x, b),
                        y: ex.decl(y, b),
                        yaw: ex.decl(yaw, b),
                        vx: ex.decl(vx, b),
                        vy: ex.decl(vy, b),
                        yaw_rate: ex.decl(yaw_rate, b),
                    },
                    FrameMotion::Free { coords, speeds } => FrameMotion::Free {
                        coords: coords.each_ref().map(|d| ex.decl(d, b)),
                        speeds: speeds.each_ref().map(|d| ex.decl(d, b)),
                    },
                },
            }),
            points: ex.each(&self.points, |ex, p, b| Point {
                decl: ex.decl(&p.decl, b),
                frame: ex.reference(&p.frame, b),
                position: ex.vec3(&p.position, b),
            }),
            bodies: ex.each(&self.bodies, |ex, body, b| Body {
                decl: ex.decl(&body.decl, b),
                frame: ex.reference(&body.frame, b),
                mass: ex.expr(&body.mass, b),
                at: ex.vec3(&body.at, b),
                inertia: body.inertia.as_ref().map(|rows| {
                    [
                        ex.vec3(&rows[0], b),
                        ex.vec3(&rows[1], b),
                        ex.vec3(&rows[2], b),
                    ]
                }),
            }),
            elements: ex.each(&self.elements, |ex, e, b| Element {
                decl: ex.decl(&e.decl, b),
                stretch: ex.expr(&e.stretch, b),
                law: match &e.law {
                    Law::Stiffness(k) => Law::Stiffness(ex.expr(k, b)),
                    Law::Damping(c) => Law::Damping(ex.expr(c, b)),
                    Law::Force(f) => Law::Force(ex.expr(f, b)),
                },
            }),
            loads: ex.each(&self.loads, |ex, l, b| Load {
                decl: ex.decl(&l.decl, b),
                kind: match &l.kind {
                    LoadKind::Force { point } => LoadKind::Force {
                        point: ex.reference(point, b),
                    },
                    LoadKind::Torque { on } => LoadKind::Torque {
                        on: ex.reference(on, b),
                    },
                },
                frame: ex.reference(&l.frame, b),
                vector: ex.vec3(&l.vector, b),
            }),
            gravity: self.gravity.clone(),
            lets: ex.each(&self.lets, |ex, l, b| Let {
                decl: ex.decl(&l.decl, b),
                value: Value::One(ex.value(&l.value, &l.decl, b)),
            }),
            functions: self.functions.clone(),
            tables: self.tables.clone(),
            outputs: ex.each(&self.outputs, |ex, o, b| Output {
                decl: ex.decl(&o.decl, b),
                value: ex.expr(&o.value, b),
            }),
            small: self
                .small
                .iter()
                .flat_map(|(name, span)| ex.small_names(name).into_iter().map(move |n| (n, *span)))
                .collect(),
        };
        res.params.extend(table_params);
        if ex.errors.is_empty() {
            Ok(res)
        } else {
            Err(ex.errors)
        }
    }
}

/// Declarations that carry a [`Decl`].
trait Declared {
    fn decl(&self) -> &Decl;
}

macro_rules! declared {
    ($($ty:ty),*) => {$(impl Declared for $ty { fn decl(&self) -> &Decl { &self.decl } })*};
}
declared!(Param, Input, Coord, State, Speed, Frame, Point, Body, Element, Load, Let, Output);

impl<'m> Expander<'m> {
    fn collect_indexed(&mut self, model: &'m Model) {
        let mut add = |d: &'m Decl| {
            if let Some(set) = d.over.as_deref() {
                self.indexed.insert(d.name.clone(), set);
            }
        };
        model.params.iter().for_each(|x| add(&x.decl));
        model.inputs.iter().for_each(|x| add(&x.decl));
        model.coords.iter().for_each(|x| add(&x.decl));
        model.states.iter().for_each(|x| add(&x.decl));
        model.speeds.iter().for_each(|x| add(&x.decl));
        model.frames.iter().for_each(|x| add(&x.decl));
        model.points.iter().for_each(|x| add(&x.decl));
        model.bodies.iter().for_each(|x| add(&x.decl));
        model.lets.iter().for_each(|x| add(&x.decl));
        for coord in &model.coords {
            if let (Some(set), CoordRate::OwnSpeed) = (coord.decl.over.as_deref(), &coord.rate) {
                let speed = format!("{}_dot", coord.decl.name);
                self.indexed.insert(speed.clone(), set);
                self.own_speeds.insert(speed, coord.decl.name.clone());
            }
        }
    }

    /// Expands every declaration of a list, copying the ones over an index set.
    fn each<T: Declared, U>(
        &mut self,
        items: &'m [T],
        mut make: impl FnMut(&mut Self, &'m T, &Binding<'m>) -> U,
    ) -> Vec<U> {
        let mut res = Vec::new();
        for item in items {
            match item.decl().over.as_deref() {
                None => res.push(make(self, item, &Binding::new())),
                Some(set) => match self.sets.get(set).copied() {
                    Some(members) => {
                        for member in members {
                            let binding: Binding<'m> = [(set, member.as_str())].into();
                            res.push(make(self, item, &binding));
                        }
                    }
                    None => self.errors.push(
                        Diagnostic::error(format!(
                            "unknown index set `{set}`; declare it with `index {set} in [...]`"
                        ))
                        .at(item.decl().span),
                    ),
                },
            }
        }
        res
    }

    fn decl(&mut self, decl: &Decl, binding: &Binding<'_>) -> Decl {
        let name = match decl.over.as_deref().and_then(|set| binding.get(set)) {
            Some(member) => format!("{}_{member}", decl.name),
            None => decl.name.clone(),
        };
        let refs = decl
            .refs
            .iter()
            .map(|(r, span)| (self.reference(r, binding), *span))
            .collect();
        Decl {
            name,
            doc: decl.doc.clone(),
            span: decl.span,
            over: None,
            refs,
        }
    }

    /// A frame or point reference: `wheel[corner]` or a plain name.
    fn reference(&mut self, name: &str, binding: &Binding<'_>) -> String {
        match name.strip_suffix(']').and_then(|n| n.split_once('[')) {
            Some((base, index)) => {
                format!("{base}_{}", binding.get(index).copied().unwrap_or(index))
            }
            None => name.to_owned(),
        }
    }

    fn value(&mut self, value: &Value, decl: &Decl, binding: &Binding<'_>) -> Expr {
        match value {
            Value::One(e) => self.expr(e, binding),
            Value::PerMember(values) => {
                let set = decl.over.as_deref().unwrap_or_default();
                let members = self.sets.get(set).copied().unwrap_or_default();
                let position = binding
                    .get(set)
                    .and_then(|m| members.iter().position(|x| x == m));
                match position.and_then(|i| values.get(i)) {
                    Some(e) if values.len() == members.len() => self.expr(e, binding),
                    _ => {
                        self.errors.push(
                            Diagnostic::error(format!(
                                "`{}` needs one value per member of `{set}` ({}), found {}",
                                decl.name,
                                members.len(),
                                values.len()
                            ))
                            .at(decl.span),
                        );
                        Expr::num(0.0)
                    }
                }
            }
        }
    }

    fn vec3(&mut self, v: &[Expr; 3], binding: &Binding<'_>) -> [Expr; 3] {
        [
            self.expr(&v[0], binding),
            self.expr(&v[1], binding),
            self.expr(&v[2], binding),
        ]
    }

    fn expr(&mut self, e: &Expr, binding: &Binding<'_>) -> Expr {
        let kind = match &e.kind {
            ExprKind::Num(_) | ExprKind::Quantity(..) | ExprKind::Name(_) => e.kind.clone(),
            ExprKind::Index(name, index) => {
                let member = binding.get(index.as_str()).copied().or_else(|| {
                    let literal = self.sets.values().any(|ms| ms.iter().any(|m| m == index));
                    literal.then_some(index.as_str())
                });
                if !self.indexed.contains_key(name) {
                    self.errors.push(
                        Diagnostic::error(format!("`{name}` is not indexed; remove `[{index}]`"))
                            .at(e.span),
                    );
                    return Expr::new(ExprKind::Name(name.clone()), e.span);
                }
                match member {
                    Some(m) => ExprKind::Name(match self.own_speeds.get(name) {
                        Some(coord) => format!("{coord}_{m}_dot"),
                        None => format!("{name}_{m}"),
                    }),
                    None => {
                        self.errors.push(
                            Diagnostic::error(format!(
                                "`{index}` is neither an index variable in scope nor a member of an index set"
                            ))
                            .at(e.span),
                        );
                        ExprKind::Name(name.clone())
                    }
                }
            }
            ExprKind::Neg(x) => ExprKind::Neg(Box::new(self.expr(x, binding))),
            ExprKind::Binary(op, a, b) => ExprKind::Binary(
                *op,
                Box::new(self.expr(a, binding)),
                Box::new(self.expr(b, binding)),
            ),
            ExprKind::Call(f, args) if f == "sum" => return self.sum(e, args, binding),
            ExprKind::Call(f, args) => ExprKind::Call(
                f.clone(),
                args.iter().map(|a| self.expr(a, binding)).collect(),
            ),
            ExprKind::If {
                cmp,
                lhs,
                rhs,
                then,
                otherwise,
            } => ExprKind::If {
                cmp: *cmp,
                lhs: Box::new(self.expr(lhs, binding)),
                rhs: Box::new(self.expr(rhs, binding)),
                then: Box::new(self.expr(then, binding)),
                otherwise: Box::new(self.expr(otherwise, binding)),
            },
        };
        Expr::new(kind, e.span)
    }

    /// `sum(set, body)` → `body[m1] + body[m2] + ...`.
    fn sum(&mut self, call: &Expr, args: &[Expr], binding: &Binding<'_>) -> Expr {
        let set = match args {
            [Expr {
                kind: ExprKind::Name(set),
                ..
            }, _] => set.as_str(),
            _ => {
                self.errors.push(
                    Diagnostic::error(
                        "`sum` takes an index set and an expression: `sum(corner, f[corner])`",
                    )
                    .at(call.span),
                );
                return Expr::num(0.0);
            }
        };
        let Some(members) = self.sets.get(set).copied() else {
            self.errors
                .push(Diagnostic::error(format!("unknown index set `{set}`")).at(args[0].span));
            return Expr::num(0.0);
        };
        let mut terms = members.iter().map(|member| {
            let mut inner: HashMap<&str, &str> = binding.clone();
            inner.insert(set, member);
            inner
        });
        let first = terms.next().map(|b| self.expr(&args[1], &b));
        let rest: Vec<HashMap<&str, &str>> = terms.collect();
        let mut acc = first.unwrap_or_else(|| Expr::num(0.0));
        for b in &rest {
            let term = self.expr(&args[1], b);
            acc = Expr::new(
                ExprKind::Binary(super::BinOp::Add, Box::new(acc), Box::new(term)),
                call.span,
            );
        }
        acc
    }

    /// `small(theta)` stays; the name of an indexed coordinate stands for all its members.
    fn small_names(&self, name: &str) -> Vec<String> {
        let members = self.indexed.get(name).and_then(|set| self.sets.get(set));
        match members {
            Some(members) => members.iter().map(|m| format!("{name}_{m}")).collect(),
            None => vec![name.to_owned()],
        }
    }
}
