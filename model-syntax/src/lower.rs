//! From the syntax tree of `model!` ([`crate::ast`]) to the model IR
//! ([`model_dsl::ir::Model`]), giving every declaration and expression node a
//! [`SpanId`] of its tokens. Errors in expressions do not stop the lowering: all of them
//! are reported together.

use model_dsl::diag::SpanId;
use model_dsl::ir::{
    Body, Coord, CoordRate, Decl, Element, Expr, Frame, FrameMotion, Function, Gravity, IndexSet,
    Input, Law, Let, Load, LoadKind, Model, Output, Param, ParamRange, Point, Rotation, Speed,
    State, Table, TableAxis, Value, Vec3,
};
use proc_macro2::{Span, TokenStream};
use syn::spanned::Spanned;

use crate::ast::{
    doc_line, BodyDef, CoordDef, ElementDef, FnDef, FrameDef, FrameMotionDef, GravityDef, IndexDef,
    IndexedName, InertiaDef, InputDef, ItemKind, LawDef, LetDef, LoadDef, LoadTargetDef, ModelDef,
    OutputDef, ParamDef, ParamKind, PointDef, SpeedDef, StateDef, TableDef, ValueDef, Vec3Def,
};
use crate::expr::lower_expr;
use crate::spans::SpanTable;

/// A parsed `model!` input.
#[derive(Debug)]
pub struct Parsed {
    /// The attributes before the model's name (its doc comments among them).
    pub attrs: Vec<syn::Attribute>,
    pub vis: syn::Visibility,
    pub ident: syn::Ident,
    pub model: Model,
    /// The spans behind the [`SpanId`]s in `model`.
    pub spans: SpanTable,
}

/// Parses the input of `model!` into the model IR.
pub fn parse_model(tokens: TokenStream) -> syn::Result<Parsed> {
    let def: ModelDef = syn::parse2(tokens)?;
    Lowering::default().model(def)
}

/// The spans recorded and the errors found so far.
#[derive(Default)]
struct Lowering {
    spans: SpanTable,
    errors: Option<syn::Error>,
}

impl Lowering {
    fn model(mut self, def: ModelDef) -> syn::Result<Parsed> {
        let mut model = Model::new(&def.ident.to_string());
        model.doc = def
            .attrs
            .iter()
            .filter_map(doc_line)
            .collect::<Vec<_>>()
            .join("\n");
        for item in def.items {
            self.item(&mut model, item.kind, item.doc);
        }
        match self.errors {
            Some(errors) => Err(errors),
            None => Ok(Parsed {
                attrs: def.attrs,
                vis: def.vis,
                ident: def.ident,
                model,
                spans: self.spans,
            }),
        }
    }

    fn item(&mut self, model: &mut Model, kind: ItemKind, doc: String) {
        match kind {
            ItemKind::Index(def) => model.index_sets.push(self.index_set(def)),
            ItemKind::Param(def) => model.params.push(self.param(def, doc)),
            ItemKind::Input(def) => model.inputs.push(self.input(def, doc)),
            ItemKind::Coord(def) => model.coords.push(self.coord(def, doc)),
            ItemKind::State(def) => model.states.push(self.state(def, doc)),
            ItemKind::Speed(def) => model.speeds.push(self.speed(def, doc)),
            ItemKind::Assume(def) => {
                for name in &def.small {
                    model.small.push(self.located(name));
                }
            }
            ItemKind::Frame(def) => model.frames.push(self.frame(def, doc)),
            ItemKind::Point(def) => model.points.push(self.point(def, doc)),
            ItemKind::Body(def) => model.bodies.push(self.body(def, doc)),
            ItemKind::Element(def) => model.elements.push(self.element(def, doc)),
            ItemKind::Load(def) => model.loads.push(self.load(def, doc)),
            ItemKind::Gravity(def) => {
                if model.gravity.is_some() {
                    self.fail(syn::Error::new(
                        def.span,
                        "gravity is given twice; keep one `gravity` item",
                    ));
                }
                model.gravity = Some(self.gravity(def));
            }
            ItemKind::Let(def) => model.lets.push(self.let_item(def, doc)),
            ItemKind::Fn(def) => model.functions.push(self.function(def, doc)),
            ItemKind::Table(def) => model.tables.push(self.table(def, doc)),
            ItemKind::Output(def) => model.outputs.push(self.output(def, doc)),
        }
    }

    // ----- pieces -------------------------------------------------------------------

    fn span(&mut self, span: Span) -> Option<SpanId> {
        Some(self.spans.insert(span))
    }

    fn fail(&mut self, error: syn::Error) {
        match &mut self.errors {
            Some(errors) => errors.combine(error),
            None => self.errors = Some(error),
        }
    }

    /// A name and the id of its span.
    fn located(&mut self, ident: &syn::Ident) -> (String, Option<SpanId>) {
        (ident.to_string(), self.span(ident.span()))
    }

    /// The declaration `name` or `name[set]`, located at the name.
    fn decl(&mut self, name: &IndexedName, doc: String) -> Decl {
        Decl {
            name: name.ident.to_string(),
            doc,
            span: self.span(name.ident.span()),
            over: name.index.as_ref().map(ToString::to_string),
            refs: Vec::new(),
        }
    }

    /// A declaration without index set or doc (a coordinate of a planar frame).
    fn plain_decl(&mut self, ident: &syn::Ident) -> Decl {
        let (name, span) = self.located(ident);
        Decl {
            name,
            doc: String::new(),
            span,
            over: None,
            refs: Vec::new(),
        }
    }

    /// A reference to a frame or point: `wheel` or `wheel[corner]`, as the IR spells it;
    /// where it is written is recorded in the declaration of the item that names it.
    fn reference(&mut self, decl: &mut Decl, name: &IndexedName) -> String {
        let text = match &name.index {
            Some(index) => format!("{}[{index}]", name.ident),
            None => name.ident.to_string(),
        };
        let span = self.span(name.ident.span());
        decl.refs.push((text.clone(), span));
        text
    }

    /// The IR expression of `expr`; on error a located zero, the error kept for later.
    fn expr(&mut self, expr: &syn::Expr) -> Expr {
        match lower_expr(expr, &mut self.spans) {
            Ok(e) => e,
            Err(error) => {
                self.fail(error);
                self.zero(expr.span())
            }
        }
    }

    /// A `0` the model did not write (a default), located at `span`.
    fn zero(&mut self, span: Span) -> Expr {
        Expr::num(0.0).at(self.span(span))
    }

    fn zeros(&mut self, span: Span) -> Vec3 {
        [self.zero(span), self.zero(span), self.zero(span)]
    }

    fn vec3(&mut self, v: &Vec3Def) -> Vec3 {
        let [x, y, z] = &*v.components;
        [self.expr(x), self.expr(y), self.expr(z)]
    }

    fn value(&mut self, value: &ValueDef, decl: &Decl) -> Value {
        match value {
            ValueDef::One(e) => Value::One(self.expr(e)),
            ValueDef::PerMember { span, values } => {
                if decl.over.is_none() {
                    self.fail(syn::Error::new(
                        *span,
                        format!(
                            "one value per member needs an index set: declare `{}[set]`, or give one value",
                            decl.name
                        ),
                    ));
                }
                Value::PerMember(values.iter().map(|v| self.expr(v)).collect())
            }
        }
    }

    // ----- items --------------------------------------------------------------------

    fn index_set(&mut self, def: IndexDef) -> IndexSet {
        IndexSet {
            name: def.name.to_string(),
            members: def.members.iter().map(ToString::to_string).collect(),
            span: self.span(def.name.span()),
        }
    }

    fn param(&mut self, def: ParamDef, doc: String) -> Param {
        let decl = self.decl(&def.name, doc);
        let range = def.range.as_ref().map(|r| ParamRange {
            min: r.min.as_ref().map(|e| self.expr(e)),
            max: r.max.as_ref().map(|e| self.expr(e)),
            span: self.span(r.span),
        });
        match def.kind {
            ParamKind::Number(unit) => Param {
                default: self.value(&def.default, &decl),
                decl,
                unit: unit.text,
                range,
                choices: Vec::new(),
            },
            ParamKind::Choice(choices) => {
                let names: Vec<String> = choices.iter().map(ToString::to_string).collect();
                if let Some(r) = &def.range {
                    self.fail(syn::Error::new(
                        r.span,
                        "a choice takes one of its names; it has no range",
                    ));
                }
                if names.is_empty() {
                    self.fail(syn::Error::new(
                        def.name.ident.span(),
                        "name at least one choice: `choice { calspan, dugoff }`",
                    ));
                }
                let default = self.choice_default(&def.default, &names);
                Param {
                    decl,
                    unit: "1".to_owned(),
                    default,
                    range: None,
                    choices: names,
                }
            }
        }
    }

    /// The default of a choice parameter: the index of the name it gives.
    fn choice_default(&mut self, default: &ValueDef, names: &[String]) -> Value {
        let span = match default {
            ValueDef::One(e) => e.span(),
            ValueDef::PerMember { span, .. } => *span,
        };
        let chosen = match default {
            ValueDef::One(e) => match &**e {
                syn::Expr::Path(p) => p.path.get_ident().map(ToString::to_string),
                _ => None,
            },
            ValueDef::PerMember { .. } => None,
        };
        match chosen.and_then(|c| names.iter().position(|n| *n == c)) {
            Some(index) => Value::One(Expr::num(index as f64).at(self.span(span))),
            None => {
                self.fail(syn::Error::new(
                    span,
                    format!(
                        "the default must be one of the choices: {}",
                        names.join(", ")
                    ),
                ));
                Value::One(self.zero(span))
            }
        }
    }

    fn input(&mut self, def: InputDef, doc: String) -> Input {
        Input {
            decl: self.decl(&def.name, doc),
            unit: def.unit.text,
        }
    }

    fn coord(&mut self, def: CoordDef, doc: String) -> Coord {
        Coord {
            decl: self.decl(&def.name, doc),
            unit: def.unit.text,
            rate: match &def.rate {
                Some(rate) => CoordRate::Expr(self.expr(rate)),
                None => CoordRate::OwnSpeed,
            },
        }
    }

    fn state(&mut self, def: StateDef, doc: String) -> State {
        State {
            decl: self.decl(&def.name, doc),
            unit: def.unit.text,
            rate: self.expr(&def.rate),
        }
    }

    fn speed(&mut self, def: SpeedDef, doc: String) -> Speed {
        Speed {
            decl: self.decl(&def.name, doc),
            unit: def.unit.text,
        }
    }

    fn frame(&mut self, def: FrameDef, doc: String) -> Frame {
        let mut decl = self.decl(&def.name, doc);
        let parent = self.reference(&mut decl, &def.parent);
        let motion = match &def.motion {
            FrameMotionDef::Relative { at, rotate } => FrameMotion::Relative {
                origin: match at {
                    Some(at) => self.vec3(at),
                    None => self.zeros(def.name.ident.span()),
                },
                rotations: rotate
                    .iter()
                    .map(|r| Rotation {
                        axis: r.axis,
                        angle: self.expr(&r.angle),
                    })
                    .collect(),
            },
            FrameMotionDef::Planar { coords, speeds } => {
                let [x, y, yaw] = coords;
                let [vx, vy, yaw_rate] = speeds;
                FrameMotion::Planar {
                    x: self.plain_decl(x),
                    y: self.plain_decl(y),
                    yaw: self.plain_decl(yaw),
                    vx: self.plain_decl(vx),
                    vy: self.plain_decl(vy),
                    yaw_rate: self.plain_decl(yaw_rate),
                }
            }
            FrameMotionDef::Free { coords, speeds } => FrameMotion::Free {
                coords: coords.each_ref().map(|name| self.plain_decl(name)),
                speeds: speeds.each_ref().map(|name| self.plain_decl(name)),
            },
        };
        Frame {
            decl,
            parent,
            motion,
        }
    }

    fn point(&mut self, def: PointDef, doc: String) -> Point {
        let mut decl = self.decl(&def.name, doc);
        let frame = self.reference(&mut decl, &def.frame);
        Point {
            decl,
            frame,
            position: self.vec3(&def.at),
        }
    }

    fn body(&mut self, def: BodyDef, doc: String) -> Body {
        let mut decl = self.decl(&def.name, doc);
        let frame = self.reference(&mut decl, &def.frame);
        let at = match &def.at {
            Some(at) => self.vec3(at),
            None => self.zeros(def.name.ident.span()),
        };
        let inertia = def.inertia.as_ref().map(|inertia| self.inertia(inertia));
        Body {
            decl,
            frame,
            mass: self.expr(&def.mass),
            at,
            inertia,
        }
    }

    /// The inertia tensor's rows; a diagonal has located zeros off the diagonal.
    fn inertia(&mut self, inertia: &InertiaDef) -> [Vec3; 3] {
        match inertia {
            InertiaDef::Full(rows) => {
                let [r0, r1, r2] = rows;
                [self.vec3(r0), self.vec3(r1), self.vec3(r2)]
            }
            InertiaDef::Diagonal(diagonal) => {
                let [xx, yy, zz] = self.vec3(diagonal);
                let span = diagonal.span;
                [
                    [xx, self.zero(span), self.zero(span)],
                    [self.zero(span), yy, self.zero(span)],
                    [self.zero(span), self.zero(span), zz],
                ]
            }
        }
    }

    fn element(&mut self, def: ElementDef, doc: String) -> Element {
        Element {
            decl: self.decl(&def.name, doc),
            stretch: self.expr(&def.stretch),
            law: match &def.law {
                LawDef::Stiffness(k) => Law::Stiffness(self.expr(k)),
                LawDef::Damping(c) => Law::Damping(self.expr(c)),
                LawDef::Force(f) => Law::Force(self.expr(f)),
            },
        }
    }

    fn load(&mut self, def: LoadDef, doc: String) -> Load {
        let mut decl = self.decl(&def.name, doc);
        let kind = match &def.target {
            LoadTargetDef::Point(point) => LoadKind::Force {
                point: self.reference(&mut decl, point),
            },
            LoadTargetDef::Frame(frame) => LoadKind::Torque {
                on: self.reference(&mut decl, frame),
            },
        };
        let frame = self.reference(&mut decl, &def.frame);
        Load {
            decl,
            kind,
            frame,
            vector: self.vec3(&def.vector),
        }
    }

    fn gravity(&mut self, def: GravityDef) -> Gravity {
        Gravity {
            g: self.expr(&def.g),
            span: self.span(def.span),
        }
    }

    fn let_item(&mut self, def: LetDef, doc: String) -> Let {
        let decl = self.decl(&def.name, doc);
        let value = self.value(&def.value, &decl);
        Let { decl, value }
    }

    fn function(&mut self, def: FnDef, doc: String) -> Function {
        let (name, span) = self.located(&def.name);
        Function {
            decl: Decl {
                name,
                doc,
                span,
                over: None,
                refs: Vec::new(),
            },
            args: def
                .args
                .into_iter()
                .map(|arg| (arg.name.to_string(), arg.unit.text))
                .collect(),
            result_unit: def.result_unit.text,
            lets: def
                .lets
                .iter()
                .map(|l| (l.name.to_string(), self.expr(&l.value)))
                .collect(),
            body: self.expr(&def.body),
        }
    }

    fn table(&mut self, def: TableDef, doc: String) -> Table {
        use model_dsl::ir::{Extrapolation, Interpolation};
        let (name, span) = self.located(&def.name);
        let method = match def.method.to_string().as_str() {
            "pchip" => Interpolation::Pchip,
            "bilinear" => Interpolation::Bilinear,
            _ => Interpolation::Linear,
        };
        let end = |e: &syn::Ident| {
            if e == "hold" {
                Extrapolation::Hold
            } else {
                Extrapolation::Linear
            }
        };
        let axes = def
            .args
            .iter()
            .zip(&def.axes)
            .map(|(arg, axis)| TableAxis {
                name: arg.name.to_string(),
                unit: arg.unit.text.clone(),
                breakpoints: axis.breakpoints.iter().map(|b| self.expr(b)).collect(),
                ends: [end(&axis.ends[0]), end(&axis.ends[1])],
                span: self.span(axis.name.span()),
            })
            .collect();
        Table {
            decl: Decl {
                name,
                doc,
                span,
                over: None,
                refs: Vec::new(),
            },
            method,
            axes,
            result_unit: def.result_unit.text,
            values: def
                .values
                .iter()
                .map(|row| row.iter().map(|v| self.expr(v)).collect())
                .collect(),
            values_span: self.span(def.values_span),
        }
    }

    fn output(&mut self, def: OutputDef, doc: String) -> Output {
        Output {
            decl: self.decl(&def.name, doc),
            value: self.expr(&def.value),
        }
    }
}
