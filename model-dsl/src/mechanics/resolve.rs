//! Name resolution: an expanded [`ir::Model`] becomes a [`System`] whose expressions are
//! nodes of one [`Graph`]. Unknown and duplicate names, wrong arities, and misuse of
//! `der` and `pos_*` are reported here, each at the expression or declaration concerned.

use std::collections::{BTreeSet, HashMap};

use super::vector::{Mat3, Vec3, VectorOps};
use super::{
    BodyData, CallArg, Coordinate, ElementData, ElementLaw, FrameData, FrameId, FunctionData,
    GenSpeed, LoadData, LoadTarget, OutputData, Parameter, PointData, Scalar, System, TableCall,
};
use crate::builtins::{self, Kind, BUILTINS};
use crate::diag::{Diagnostic, SpanId};
use crate::expr::{ExprId, Graph, SymId, SymKind};
use crate::ir::{self, BinOp, CoordRate, Decl, Expr, ExprKind, FrameMotion, Law, LoadKind, Value};

mod free_frame;

/// Names generated code and the resolver reserve.
const RESERVED: [&str; 4] = ["t", "ground", "stretch", "stretch_rate"];

/// What a scalar name refers to.
#[derive(Clone, Copy, Debug)]
enum Binding {
    Symbol(ExprId),
    Let(usize),
}

/// Resolution state of a `let`.
#[derive(Clone, Copy, Debug)]
enum LetState {
    Pending,
    InProgress,
    Done(ExprId),
}

struct Resolver<'m> {
    model: &'m ir::Model,
    graph: Graph,
    globals: HashMap<String, Binding>,
    lets: Vec<LetState>,
    functions: HashMap<&'m str, &'m ir::Function>,
    tables: HashMap<&'m str, &'m ir::Table>,
    /// Every table call resolved so far, for the unit check.
    table_calls: Vec<TableCall>,
    /// The arguments of every `fn` and `table` call so far, for the unit check.
    call_args: Vec<CallArg>,
    /// The functions being expanded, to report recursion instead of overflowing the stack.
    calling: Vec<String>,
    frames: Vec<FrameData>,
    frame_index: HashMap<String, FrameId>,
    /// Points, resolved on first use (a frame's origin may sit on an earlier frame's point).
    points: Vec<Option<PointData>>,
    point_index: HashMap<String, usize>,
    /// The points being resolved, to report a point placed relative to itself.
    resolving_points: BTreeSet<usize>,
    coords: Vec<Coordinate>,
    speeds: Vec<GenSpeed>,
    used: BTreeSet<String>,
    /// The DSL name of each model `let` value, then of each `fn` result and `fn`-local
    /// `let`, for [`System::names`].
    names: Vec<(String, ExprId)>,
    function_names: Vec<(String, ExprId)>,
    errors: Vec<Diagnostic>,
    /// Velocities of the frames, built on first use of `vel_*` (after the frames).
    kinematics: Option<super::kinematics::Kinematics>,
    /// Whether every frame is resolved (velocities need the whole frame tree).
    frames_resolved: bool,
    /// Whether a number's unit (`1500.0 [N]`) becomes a factor `[N]` for the unit
    /// check ([`System::for_checks`]) or is dropped (the system that is derived).
    literal_units: bool,
    literal_unit_syms: Vec<(SymId, String, Option<SpanId>)>,
    /// Whether a coordinate's rate is being lowered (before any geometry exists).
    in_coordinate_rate: bool,
    /// The `state`s whose rates are not resolved yet.
    pending_states: BTreeSet<String>,
    /// Span of the innermost located expression or declaration being lowered, for
    /// errors in subexpressions that carry no span of their own.
    context: Option<SpanId>,
}

impl System {
    /// Resolves a model (index sets are expanded first). Errors are returned together;
    /// unused parameters and inputs are listed in [`System::unused`].
    pub fn from_model(model: &ir::Model) -> Result<System, Vec<Diagnostic>> {
        System::resolve(model, false)
    }

    /// The model resolved for the checks: as [`System::from_model`], with each number's
    /// unit (`1500.0 [N]`) a factor `[N]` (a symbol of that unit, listed in
    /// [`System::literal_units`]), so that the unit check sees it. Not for deriving:
    /// the factors are no quantity of the model.
    pub fn for_checks(model: &ir::Model) -> Result<System, Vec<Diagnostic>> {
        System::resolve(model, true)
    }

    fn resolve(model: &ir::Model, literal_units: bool) -> Result<System, Vec<Diagnostic>> {
        let expanded = model.expand()?;
        let mut resolver = Resolver::new(&expanded);
        resolver.literal_units = literal_units;
        let mut system = resolver.run()?;
        system.index_sets = model
            .index_sets
            .iter()
            .map(|set| (set.name.clone(), set.members.clone()))
            .collect();
        Ok(system)
    }
}

impl<'m> Resolver<'m> {
    fn new(model: &'m ir::Model) -> Resolver<'m> {
        Resolver {
            model,
            graph: Graph::new(),
            globals: HashMap::new(),
            lets: vec![LetState::Pending; model.lets.len()],
            functions: HashMap::new(),
            tables: HashMap::new(),
            table_calls: Vec::new(),
            call_args: Vec::new(),
            calling: Vec::new(),
            frames: Vec::new(),
            frame_index: HashMap::new(),
            points: Vec::new(),
            point_index: HashMap::new(),
            resolving_points: BTreeSet::new(),
            coords: Vec::new(),
            speeds: Vec::new(),
            used: BTreeSet::new(),
            names: Vec::new(),
            function_names: Vec::new(),
            errors: Vec::new(),
            context: None,
            kinematics: None,
            frames_resolved: false,
            in_coordinate_rate: false,
            literal_units: false,
            literal_unit_syms: Vec::new(),
            pending_states: BTreeSet::new(),
        }
    }

    fn run(mut self) -> Result<System, Vec<Diagnostic>> {
        let time = self.graph.symbol_id("t", SymKind::Time);
        let params = self.declare_params();
        let inputs = self.declare_scalars(
            &self
                .model
                .inputs
                .iter()
                .map(|i| (&i.decl, &i.unit))
                .collect::<Vec<_>>(),
            SymKind::Input,
        );
        self.declare_coordinates();
        self.declare_lets_and_functions();
        self.resolve_coordinate_rates();
        self.declare_points();
        self.resolve_frames();
        self.frames_resolved = true;
        self.resolve_points();
        self.resolve_state_rates();
        self.mark_small();
        let bodies = self.resolve_bodies();
        self.check_element_names();
        let elements = self.resolve_elements();
        let loads = self.resolve_loads();
        let gravity = self.model.gravity.as_ref().map(|g| {
            self.context = g.span;
            self.lower(&g.g)
        });
        let outputs = self.resolve_outputs();
        let functions = self.resolve_function_bodies();
        if !self.errors.is_empty() {
            // an error in a `fn` body is found once per call: report it once
            let mut seen = Vec::new();
            self.errors.retain(|e| {
                let new = !seen.contains(e);
                seen.push(e.clone());
                new
            });
            return Err(self.errors);
        }
        // a table's values are used with the table: an unused table is reported once
        let table_values: BTreeSet<String> = self
            .model
            .tables
            .iter()
            .flat_map(|t| t.grid().into_iter().map(|(i, _)| t.value_name(&i)))
            .collect();
        let unused = params
            .iter()
            .map(|p| &p.scalar)
            .chain(inputs.iter())
            .filter(|s| !self.used.contains(&s.name) && !table_values.contains(&s.name))
            .map(|s| (s.name.clone(), s.span))
            .chain(
                self.model
                    .tables
                    .iter()
                    .filter(|t| !self.used.contains(&t.decl.name))
                    .map(|t| (t.decl.name.clone(), t.decl.span)),
            )
            .collect();
        Ok(System {
            name: self.model.name.clone(),
            doc: self.model.doc.clone(),
            index_sets: Vec::new(),
            graph: self.graph,
            time,
            params,
            inputs,
            coords: self.coords,
            speeds: self.speeds,
            frames: self.frames,
            points: self.points.into_iter().flatten().collect(),
            bodies,
            elements,
            loads,
            gravity,
            outputs,
            functions,
            table_calls: self.table_calls,
            call_args: self.call_args,
            literal_units: self.literal_unit_syms,
            output_units: None,
            unused,
            names: self.names.into_iter().chain(self.function_names).collect(),
        })
    }

    // ----- declarations -------------------------------------------------------------

    fn bind(&mut self, decl: &Decl, binding: Binding) {
        if RESERVED.contains(&decl.name.as_str()) || builtins::find(&decl.name).is_some() {
            self.errors.push(
                Diagnostic::error(format!(
                    "`{}` is a reserved name; choose another",
                    decl.name
                ))
                .at(decl.span),
            );
        } else if self.globals.insert(decl.name.clone(), binding).is_some() {
            self.errors.push(
                Diagnostic::error(format!("`{}` is declared more than once", decl.name))
                    .at(decl.span),
            );
        }
    }

    fn declare(&mut self, decl: &Decl, unit: &str, kind: SymKind) -> Scalar {
        let sym = self.graph.symbol_id(&decl.name, kind);
        let expr = self.graph.sym(sym);
        self.bind(decl, Binding::Symbol(expr));
        Scalar {
            name: decl.name.clone(),
            sym,
            unit: unit.to_owned(),
            doc: decl.doc.clone(),
            span: decl.span,
        }
    }

    fn declare_scalars(&mut self, decls: &[(&Decl, &String)], kind: SymKind) -> Vec<Scalar> {
        decls
            .iter()
            .map(|(d, u)| self.declare(d, u, kind))
            .collect()
    }

    fn declare_params(&mut self) -> Vec<Parameter> {
        let mut res = Vec::new();
        for p in &self.model.params {
            let scalar = self.declare(&p.decl, &p.unit, SymKind::Param);
            let default = match &p.default {
                Value::One(e) => constant_value(e),
                Value::PerMember(_) => None,
            };
            let default = default.unwrap_or_else(|| {
                self.errors.push(
                    Diagnostic::error(format!(
                        "the default of parameter `{}` must be a number",
                        p.decl.name
                    ))
                    .at(p.decl.span),
                );
                0.0
            });
            let (min, max) = self.param_range(p, default);
            res.push(Parameter {
                scalar,
                default,
                min,
                max,
                choices: p.choices.clone(),
            });
        }
        res
    }

    /// The closed range of `p` (a choice's is its indices), checked to hold its default.
    fn param_range(&mut self, p: &crate::ir::Param, default: f64) -> (f64, f64) {
        if !p.choices.is_empty() {
            return (0.0, (p.choices.len() - 1) as f64);
        }
        let Some(range) = &p.range else {
            return (f64::NEG_INFINITY, f64::INFINITY);
        };
        let mut bound = |e: &Option<crate::ir::Expr>, unbounded: f64| match e {
            None => unbounded,
            Some(e) => constant_value(e).unwrap_or_else(|| {
                self.errors.push(
                    Diagnostic::error(format!(
                        "the range of parameter `{}` must be given by numbers",
                        p.decl.name
                    ))
                    .at(e.span.or(range.span)),
                );
                unbounded
            }),
        };
        let min = bound(&range.min, f64::NEG_INFINITY);
        let max = bound(&range.max, f64::INFINITY);
        if min > max {
            self.errors.push(
                Diagnostic::error(format!(
                    "the range of parameter `{}` is empty: {min} is above {max}",
                    p.decl.name
                ))
                .at(range.span),
            );
        } else if !(min..=max).contains(&default) {
            self.errors.push(
                Diagnostic::error(format!(
                    "the default {default} of parameter `{}` is outside its range {min}..{max}",
                    p.decl.name
                ))
                .at(range.span),
            );
        }
        (min, max)
    }

    fn declare_speed(&mut self, decl: &Decl, unit: &str, of_coord: Option<usize>) {
        let scalar = self.declare(decl, unit, SymKind::Speed);
        let rate_sym = self
            .graph
            .symbol_id(&format!("{}'", decl.name), SymKind::SpeedRate);
        self.speeds.push(GenSpeed {
            scalar,
            rate_sym,
            of_coord,
        });
    }

    /// Coordinates, their own speeds, explicit speeds and the planar and free frames'
    /// coordinates and speeds.
    /// Rates written as expressions are resolved later, once every name is known.
    fn declare_coordinates(&mut self) {
        let placeholder = self.graph.int(0);
        for c in &self.model.coords {
            let scalar = self.declare(&c.decl, &c.unit, SymKind::Coord);
            let index = self.coords.len();
            self.coords.push(Coordinate {
                scalar,
                rate: placeholder,
                first_order: false,
                small: false,
                small_span: None,
            });
            if c.rate == CoordRate::OwnSpeed {
                let speed = Decl {
                    name: format!("{}_dot", c.decl.name),
                    ..c.decl.clone()
                };
                self.declare_speed(&speed, &format!("{}/s", c.unit), Some(index));
            }
        }
        for s in &self.model.speeds {
            self.declare_speed(&s.decl, &s.unit, None);
        }
        for f in &self.model.frames {
            if let FrameMotion::Planar {
                x,
                y,
                yaw,
                vx,
                vy,
                yaw_rate,
            } = &f.motion
            {
                for (decl, unit) in [(x, "m"), (y, "m"), (yaw, "rad")] {
                    let scalar = self.declare(decl, unit, SymKind::Coord);
                    self.coords.push(Coordinate {
                        scalar,
                        rate: placeholder,
                        first_order: false,
                        small: false,
                        small_span: None,
                    });
                }
                for (decl, unit) in [(vx, "m/s"), (vy, "m/s"), (yaw_rate, "rad/s")] {
                    self.declare_speed(decl, unit, None);
                }
            } else if let FrameMotion::Free { coords, speeds } = &f.motion {
                self.declare_free_frame(coords, speeds);
            }
        }
        // first-order states follow the coordinates; their rates are resolved after the
        // geometry ([`Resolver::resolve_state_rates`])
        for st in &self.model.states {
            let scalar = self.declare(&st.decl, &st.unit, SymKind::Coord);
            self.pending_states.insert(st.decl.name.clone());
            self.coords.push(Coordinate {
                scalar,
                rate: placeholder,
                first_order: true,
                small: false,
                small_span: None,
            });
        }
    }

    /// The rates of the `state` items, in declaration order, once frames and points are
    /// known (so that they may use `pos_*` and `vel_*`).
    fn resolve_state_rates(&mut self) {
        let first = self.coords.len() - self.model.states.len();
        for (k, st) in self.model.states.iter().enumerate() {
            self.context = st.decl.span;
            let rate = self.lower(&st.rate);
            self.coords[first + k].rate = rate;
            self.pending_states.remove(&st.decl.name);
        }
        self.context = None;
    }

    fn declare_lets_and_functions(&mut self) {
        for (i, l) in self.model.lets.iter().enumerate() {
            self.bind(&l.decl, Binding::Let(i));
        }
        for f in &self.model.functions {
            if builtins::find(&f.decl.name).is_some()
                || self.functions.insert(&f.decl.name, f).is_some()
            {
                self.errors.push(
                    Diagnostic::error(format!(
                        "function `{}` is declared more than once or shadows a builtin",
                        f.decl.name
                    ))
                    .at(f.decl.span),
                );
            }
        }
        for t in &self.model.tables {
            if builtins::find(&t.decl.name).is_some()
                || self.functions.contains_key(t.decl.name.as_str())
                || self.tables.insert(&t.decl.name, t).is_some()
            {
                self.errors.push(
                    Diagnostic::error(format!(
                        "table `{}` has the name of another table, a `fn` or a builtin",
                        t.decl.name
                    ))
                    .at(t.decl.span),
                );
            }
        }
    }

    fn resolve_coordinate_rates(&mut self) {
        let declared: Vec<(usize, &CoordRate)> = self
            .model
            .coords
            .iter()
            .map(|c| &c.rate)
            .enumerate()
            .collect();
        for (index, rate) in declared {
            let expr = match rate {
                CoordRate::OwnSpeed => {
                    let speed = self.speeds.iter().find(|s| s.of_coord == Some(index));
                    match speed {
                        Some(s) => self.graph.sym(s.scalar.sym),
                        None => self.graph.int(0),
                    }
                }
                CoordRate::Expr(e) => {
                    self.in_coordinate_rate = true;
                    let rate = self.lower(e);
                    self.in_coordinate_rate = false;
                    rate
                }
            };
            self.coords[index].rate = expr;
        }
        // planar frames: Ẋ = vx cos ψ − vy sin ψ, Ẏ = vx sin ψ + vy cos ψ, ψ̇ = r
        let mut coord_index = self.model.coords.len();
        let mut speed_index =
            self.speeds.iter().filter(|s| s.of_coord.is_some()).count() + self.model.speeds.len();
        for f in &self.model.frames {
            if let FrameMotion::Planar { .. } = f.motion {
                let yaw = self.graph.sym(self.coords[coord_index + 2].scalar.sym);
                let [vx, vy, r] =
                    [0, 1, 2].map(|k| self.graph.sym(self.speeds[speed_index + k].scalar.sym));
                let rot = self.graph.rotation(ir::Axis::Z, yaw);
                let zero = self.graph.int(0);
                let velocity = self.graph.mat_vec(&rot, &[vx, vy, zero]);
                self.coords[coord_index].rate = velocity[0];
                self.coords[coord_index + 1].rate = velocity[1];
                self.coords[coord_index + 2].rate = r;
                coord_index += 3;
                speed_index += 3;
            } else if let FrameMotion::Free { .. } = f.motion {
                self.resolve_free_frame_rates(coord_index, speed_index);
                coord_index += 6;
                speed_index += 6;
            }
        }
    }

    fn mark_small(&mut self) {
        self.context = None;
        for (name, span) in &self.model.small {
            match self.coords.iter_mut().find(|c| &c.scalar.name == name) {
                Some(c) => {
                    c.small = true;
                    c.small_span = *span;
                }
                None => self.errors.push(
                    Diagnostic::error(format!(
                        "`{name}` is not a coordinate; `assume small(...)` takes angle coordinates"
                    ))
                    .at(*span),
                ),
            }
        }
    }

    // ----- geometry -----------------------------------------------------------------

    fn frame_ref(&mut self, name: &str, span: Option<SpanId>) -> FrameId {
        if name == "ground" {
            return FrameId::GROUND;
        }
        match self.frame_index.get(name) {
            Some(&f) => f,
            None => {
                self.errors.push(
                    Diagnostic::error(format!(
                        "unknown frame `{name}`; frames must be declared before they are used"
                    ))
                    .at(span),
                );
                FrameId::GROUND
            }
        }
    }

    fn lower3(&mut self, v: &ir::Vec3) -> Vec3 {
        [self.lower(&v[0]), self.lower(&v[1]), self.lower(&v[2])]
    }

    fn resolve_frames(&mut self) {
        let zero = self.graph.zero3();
        let identity = self.graph.identity3();
        self.frames.push(FrameData {
            name: "ground".to_owned(),
            parent: None,
            origin: zero,
            rotation: identity,
            omega_rel: zero,
            origin_velocity: None,
            span: None,
        });
        self.frame_index
            .insert("ground".to_owned(), FrameId::GROUND);
        let mut planar_coord = self.model.coords.len();
        let mut planar_speed = self.speeds.len() - self.frame_speed_count();
        for f in &self.model.frames {
            self.context = f.decl.span;
            let parent = self.frame_ref(&f.parent, f.decl.ref_span(&f.parent));
            let data = match &f.motion {
                FrameMotion::Relative { origin, rotations } => {
                    let origin = self.lower3(origin);
                    let mut rotation: Mat3 = identity;
                    let mut omega_rel: Vec3 = zero;
                    let coordinate_rates: Vec<(SymId, ExprId)> =
                        self.coords.iter().map(|c| (c.scalar.sym, c.rate)).collect();
                    for r in rotations {
                        let angle = self.lower(&r.angle);
                        let step = self.graph.rotation(r.axis, angle);
                        rotation = self.graph.mat_mul(&rotation, &step);
                        // ω_new = stepᵀ ω_old + θ̇ e_axis (in the new frame)
                        let step_t = super::vector::transpose(&step);
                        omega_rel = self.graph.mat_vec(&step_t, &omega_rel);
                        let angle_rate = self.graph.total_derivative(angle, &coordinate_rates);
                        let k = r.axis.index();
                        omega_rel[k] = self.graph.add2(omega_rel[k], angle_rate);
                    }
                    FrameData {
                        name: f.decl.name.clone(),
                        parent: Some(parent),
                        origin,
                        rotation,
                        omega_rel,
                        origin_velocity: None,
                        span: f.decl.span,
                    }
                }
                FrameMotion::Planar { .. } => {
                    let [x, y, yaw] =
                        [0, 1, 2].map(|k| self.graph.sym(self.coords[planar_coord + k].scalar.sym));
                    let [vx, vy, r] =
                        [0, 1, 2].map(|k| self.graph.sym(self.speeds[planar_speed + k].scalar.sym));
                    planar_coord += 3;
                    planar_speed += 3;
                    let z = self.graph.int(0);
                    FrameData {
                        name: f.decl.name.clone(),
                        parent: Some(parent),
                        origin: [x, y, z],
                        rotation: self.graph.rotation(ir::Axis::Z, yaw),
                        omega_rel: [z, z, r],
                        origin_velocity: Some([vx, vy, z]),
                        span: f.decl.span,
                    }
                }
                FrameMotion::Free { .. } => {
                    let data = self.free_frame_data(f, parent, planar_coord, planar_speed);
                    planar_coord += 6;
                    planar_speed += 6;
                    data
                }
            };
            if self
                .frame_index
                .insert(f.decl.name.clone(), FrameId(self.frames.len()))
                .is_some()
            {
                self.errors.push(
                    Diagnostic::error(format!(
                        "frame `{}` is declared more than once",
                        f.decl.name
                    ))
                    .at(f.decl.span),
                );
            }
            self.frames.push(data);
        }
    }

    /// The speeds the planar and free frames declare (after every other speed).
    fn frame_speed_count(&self) -> usize {
        self.model
            .frames
            .iter()
            .map(|f| match f.motion {
                FrameMotion::Relative { .. } => 0,
                FrameMotion::Planar { .. } => 3,
                FrameMotion::Free { .. } => 6,
            })
            .sum()
    }

    fn declare_points(&mut self) {
        for (index, p) in self.model.points.iter().enumerate() {
            if self
                .point_index
                .insert(p.decl.name.clone(), index)
                .is_some()
            {
                self.errors.push(
                    Diagnostic::error(format!(
                        "point `{}` is declared more than once",
                        p.decl.name
                    ))
                    .at(p.decl.span),
                );
            }
        }
        self.points = vec![None; self.model.points.len()];
    }

    fn resolve_points(&mut self) {
        self.context = None;
        for index in 0..self.model.points.len() {
            self.point(index);
        }
    }

    /// The resolved point `index` (resolving it now if needed).
    fn point(&mut self, index: usize) -> PointData {
        if let Some(p) = &self.points[index] {
            return p.clone();
        }
        let p = &self.model.points[index];
        if !self.resolving_points.insert(index) {
            self.errors.push(
                Diagnostic::error(format!(
                    "the position of point `{}` depends on itself; place it without `pos_*` of itself",
                    p.decl.name
                ))
                .at(p.decl.span),
            );
            let origin = self.graph.zero3();
            return PointData {
                name: p.decl.name.clone(),
                frame: FrameId::GROUND,
                position: origin,
                span: p.decl.span,
            };
        }
        let outer = std::mem::replace(&mut self.context, p.decl.span);
        let frame = self.frame_ref(&p.frame, p.decl.ref_span(&p.frame));
        let position = self.lower3(&p.position);
        self.resolving_points.remove(&index);
        let data = PointData {
            name: p.decl.name.clone(),
            frame,
            position,
            span: p.decl.span,
        };
        self.points[index] = Some(data.clone());
        self.context = outer;
        data
    }

    fn resolve_bodies(&mut self) -> Vec<BodyData> {
        self.context = None;
        let mut names = BTreeSet::new();
        let mut res = Vec::new();
        for b in &self.model.bodies {
            if !names.insert(b.decl.name.clone()) {
                self.errors.push(
                    Diagnostic::error(format!("body `{}` is declared more than once", b.decl.name))
                        .at(b.decl.span),
                );
            }
            self.context = b.decl.span;
            let frame = self.frame_ref(&b.frame, b.decl.ref_span(&b.frame));
            let mass = self.lower(&b.mass);
            let at = self.lower3(&b.at);
            let inertia = match &b.inertia {
                Some(rows) => [
                    self.lower3(&rows[0]),
                    self.lower3(&rows[1]),
                    self.lower3(&rows[2]),
                ],
                None => {
                    let zero = self.graph.zero3();
                    [zero; 3]
                }
            };
            res.push(BodyData {
                name: b.decl.name.clone(),
                frame,
                mass,
                at,
                inertia,
                span: b.decl.span,
            });
        }
        res
    }

    /// Springs, dampers, forces and torques share one namespace, apart from the
    /// quantities': a second element of a name would act beside the first unnoticed, and
    /// an element named like a parameter or coordinate reads as the quantity.
    fn check_element_names(&mut self) {
        let mut seen = BTreeSet::new();
        let decls = self
            .model
            .elements
            .iter()
            .map(|e| &e.decl)
            .chain(self.model.loads.iter().map(|l| &l.decl));
        for decl in decls {
            if !seen.insert(decl.name.clone()) {
                self.errors.push(
                    Diagnostic::error(format!(
                        "element `{}` is declared more than once (springs, dampers, forces \
                         and torques share one namespace; both would act)",
                        decl.name
                    ))
                    .at(decl.span),
                );
            } else if self.globals.contains_key(&decl.name) {
                self.errors.push(
                    Diagnostic::error(format!(
                        "element `{}` has the name of a declared quantity (a parameter, \
                         input, coordinate, speed or let); give the element a name of its own",
                        decl.name
                    ))
                    .at(decl.span),
                );
            }
        }
    }

    fn resolve_elements(&mut self) -> Vec<ElementData> {
        self.context = None;
        let rates: Vec<(SymId, ExprId)> =
            self.coords.iter().map(|c| (c.scalar.sym, c.rate)).collect();
        let mut res = Vec::new();
        for e in &self.model.elements {
            self.context = e.decl.span;
            let stretch = self.lower(&e.stretch);
            let stretch_rate = self.graph.total_derivative(stretch, &rates);
            let (tension, law) = match &e.law {
                Law::Stiffness(k) => {
                    let k = self.lower(k);
                    (self.graph.mul2(k, stretch), ElementLaw::Stiffness(k))
                }
                Law::Damping(c) => {
                    let c = self.lower(c);
                    (self.graph.mul2(c, stretch_rate), ElementLaw::Damping(c))
                }
                Law::Force(f) => {
                    let locals = HashMap::from([
                        ("stretch".to_owned(), stretch),
                        ("stretch_rate".to_owned(), stretch_rate),
                    ]);
                    (self.lower_in(f, &locals), ElementLaw::General)
                }
            };
            let uses_rate = match &e.law {
                Law::Stiffness(_) => false,
                Law::Damping(_) => true,
                Law::Force(f) => {
                    let mut named = false;
                    f.walk(&mut |x| named |= x.kind == ExprKind::Name("stretch_rate".to_owned()));
                    named
                }
            };
            res.push(ElementData {
                name: e.decl.name.clone(),
                stretch,
                stretch_rate,
                tension,
                law,
                uses_rate,
                span: e.decl.span,
                stretch_span: e.stretch.span.or(e.decl.span),
                law_span: match &e.law {
                    Law::Stiffness(x) | Law::Damping(x) | Law::Force(x) => x.span,
                }
                .or(e.decl.span),
            });
        }
        res
    }

    fn resolve_loads(&mut self) -> Vec<LoadData> {
        self.context = None;
        let mut res = Vec::new();
        for l in &self.model.loads {
            self.context = l.decl.span;
            let target = match &l.kind {
                LoadKind::Force { point } => match self.point_index.get(point) {
                    Some(&p) => LoadTarget::Point(p),
                    None => {
                        self.errors.push(
                            Diagnostic::error(format!(
                                "unknown point `{point}` in load `{}`",
                                l.decl.name
                            ))
                            .at(l.decl.ref_span(point)),
                        );
                        LoadTarget::Frame(FrameId::GROUND)
                    }
                },
                LoadKind::Torque { on } => {
                    LoadTarget::Frame(self.frame_ref(on, l.decl.ref_span(on)))
                }
            };
            let frame = self.frame_ref(&l.frame, l.decl.ref_span(&l.frame));
            let vector = self.lower3(&l.vector);
            res.push(LoadData {
                name: l.decl.name.clone(),
                target,
                frame,
                vector,
                span: l.decl.span,
                vector_spans: [0, 1, 2].map(|i| l.vector[i].span.or(l.decl.span)),
            });
        }
        res
    }

    fn resolve_outputs(&mut self) -> Vec<OutputData> {
        self.context = None;
        let mut names = BTreeSet::new();
        let mut res = Vec::new();
        for o in &self.model.outputs {
            if !names.insert(o.decl.name.clone()) {
                self.errors.push(
                    Diagnostic::error(format!(
                        "output `{}` is declared more than once",
                        o.decl.name
                    ))
                    .at(o.decl.span),
                );
            }
            self.context = o.decl.span;
            let value = self.lower(&o.value);
            res.push(OutputData {
                name: o.decl.name.clone(),
                value,
                doc: o.decl.doc.clone(),
                span: o.decl.span,
                value_span: o.value.span.or(o.decl.span),
            });
        }
        res
    }

    /// Each `fn` body over symbols for its arguments (named `fn::arg`), for unit checks.
    fn resolve_function_bodies(&mut self) -> Vec<FunctionData> {
        let mut res = Vec::new();
        let used = self.used.clone();
        for f in &self.model.functions {
            self.context = f.decl.span;
            // a function the model calls has had its body's errors reported at the call
            let reported = self.used.contains(&f.decl.name);
            let errors_before = self.errors.len();
            let mut locals = HashMap::new();
            let mut args = Vec::new();
            for (name, unit) in &f.args {
                let sym = self
                    .graph
                    .symbol_id(&format!("{}::{name}", f.decl.name), SymKind::Intermediate);
                locals.insert(name.clone(), self.graph.sym(sym));
                args.push((sym, unit.clone()));
            }
            for (name, value) in &f.lets {
                let value = self.lower_in(value, &locals);
                locals.insert(name.clone(), value);
            }
            let body = self.lower_in(&f.body, &locals);
            if reported {
                self.errors.truncate(errors_before);
            }
            res.push(FunctionData {
                name: f.decl.name.clone(),
                args,
                body,
                result_unit: f.result_unit.clone(),
                span: f.decl.span,
            });
        }
        // a function body by itself does not make a parameter used
        self.used = used;
        self.context = None;
        res
    }

    // ----- expressions --------------------------------------------------------------

    fn lower(&mut self, e: &Expr) -> ExprId {
        self.lower_in(e, &HashMap::new())
    }

    fn lower_in(&mut self, e: &Expr, locals: &HashMap<String, ExprId>) -> ExprId {
        let outer = self.context;
        self.context = e.span.or(outer);
        let res = self.lower_kind(e, locals);
        self.context = outer;
        res
    }

    /// Records an error at `span`, or at the expression being lowered.
    fn error(&mut self, message: String, span: Option<SpanId>) {
        self.errors
            .push(Diagnostic::error(message).at(span.or(self.context)));
    }

    fn lower_kind(&mut self, e: &Expr, locals: &HashMap<String, ExprId>) -> ExprId {
        match &e.kind {
            ExprKind::Num(x) => self.graph.constant(*x),
            ExprKind::Quantity(x, unit) => {
                let value = self.graph.constant(*x);
                if !self.literal_units {
                    return value;
                }
                // the unit as a symbol `[N]` of that unit, for the unit check only
                let name = format!("[{unit}]");
                let sym = self.graph.symbol_id(&name, SymKind::Intermediate);
                if !self.literal_unit_syms.iter().any(|(s, _, _)| *s == sym) {
                    self.literal_unit_syms
                        .push((sym, unit.clone(), e.span.or(self.context)));
                }
                let unit = self.graph.sym(sym);
                self.graph.mul2(value, unit)
            }
            ExprKind::Name(name) => self.name(name, e.span, locals),
            ExprKind::Index(name, index) => {
                self.error(
                    format!("`{name}[{index}]` is not inside an item over an index set"),
                    e.span,
                );
                self.graph.int(0)
            }
            ExprKind::Neg(x) => {
                let x = self.lower_in(x, locals);
                self.graph.neg(x)
            }
            ExprKind::Binary(op, a, b) => {
                if *op == BinOp::Div && matches!(b.kind, ExprKind::Num(n) if n == 0.0) {
                    self.error(
                        "division by the literal 0; the expression is infinite or undefined \
                         everywhere"
                            .to_owned(),
                        b.span.or(e.span),
                    );
                }
                let (a, b) = (self.lower_in(a, locals), self.lower_in(b, locals));
                match op {
                    BinOp::Add => self.graph.add2(a, b),
                    BinOp::Sub => self.graph.sub(a, b),
                    BinOp::Mul => self.graph.mul2(a, b),
                    BinOp::Div => self.graph.div(a, b),
                    BinOp::Pow => self.graph.pow(a, b),
                }
            }
            ExprKind::Call(f, args) => self.call(f, args, e.span, locals),
            ExprKind::If {
                cmp,
                lhs,
                rhs,
                then,
                otherwise,
            } => {
                let [l, r, t, o] = [lhs, rhs, then, otherwise].map(|x| self.lower_in(x, locals));
                self.graph.select(*cmp, l, r, t, o)
            }
        }
    }

    fn name(
        &mut self,
        name: &str,
        span: Option<SpanId>,
        locals: &HashMap<String, ExprId>,
    ) -> ExprId {
        if let Some(&x) = locals.get(name) {
            return x;
        }
        if name == "t" {
            let t = self.graph.find_symbol("t").expect("time is declared first");
            return self.graph.sym(t);
        }
        match self.globals.get(name).copied() {
            Some(Binding::Symbol(x)) => {
                self.used.insert(name.to_owned());
                x
            }
            Some(Binding::Let(i)) => self.let_value(i, span),
            None => {
                let hint = match self.closest_name(name) {
                    Some(c) => format!("; did you mean `{c}`?"),
                    None => String::new(),
                };
                self.error(format!("unknown name `{name}`{hint}"), span);
                self.graph.int(0)
            }
        }
    }

    /// The builtin or model `fn` closest to the unknown function `name`.
    fn closest_function(&self, name: &str) -> Option<String> {
        let mut candidates: Vec<&str> = BUILTINS
            .iter()
            .map(|b| b.name)
            .chain(self.functions.keys().copied())
            .collect();
        candidates.sort();
        candidates
            .into_iter()
            .map(|c| (edit_distance(name, c), c))
            .filter(|&(d, c)| d <= 2 && d < c.len())
            .min()
            .map(|(_, c)| c.to_owned())
    }

    fn closest_name(&self, name: &str) -> Option<&str> {
        let mut candidates: Vec<&str> = self.globals.keys().map(String::as_str).collect();
        candidates.sort();
        candidates
            .into_iter()
            .map(|c| (edit_distance(name, c), c))
            .filter(|&(d, c)| d <= 2 && d < c.len())
            .min()
            .map(|(_, c)| c)
    }

    fn let_value(&mut self, index: usize, span: Option<SpanId>) -> ExprId {
        match self.lets[index] {
            LetState::Done(x) => x,
            LetState::InProgress => {
                let name = &self.model.lets[index].decl.name;
                self.error(format!("`{name}` is defined in terms of itself"), span);
                self.graph.int(0)
            }
            LetState::Pending => {
                self.lets[index] = LetState::InProgress;
                let decl = &self.model.lets[index];
                let outer = std::mem::replace(&mut self.context, decl.decl.span);
                self.used.insert(decl.decl.name.clone());
                let value = match &decl.value {
                    Value::One(e) => self.lower(e),
                    Value::PerMember(_) => self.graph.int(0),
                };
                self.lets[index] = LetState::Done(value);
                self.names.push((decl.decl.name.clone(), value));
                self.context = outer;
                value
            }
        }
    }

    fn call(
        &mut self,
        f: &str,
        args: &[Expr],
        span: Option<SpanId>,
        locals: &HashMap<String, ExprId>,
    ) -> ExprId {
        if let Some(builtin) = builtins::find(f) {
            let arity = builtin.arity.0..=builtin.arity.1;
            if !arity.contains(&args.len()) {
                self.error(
                    format!(
                        "`{f}` takes {}, found {}",
                        describe_arity(arity),
                        args.len()
                    ),
                    span,
                );
                return self.graph.int(0);
            }
            return match builtin.kind {
                Kind::Der => self.der(&args[0]),
                Kind::Position(axis) => self.position(f, axis, args, span),
                Kind::Velocity(axis) => self.velocity(f, axis, args, span),
                Kind::Sum => {
                    // `ir::expand` unrolls every `sum` of an index set
                    self.error(
                        "`sum` takes an index set declared with `index`".to_owned(),
                        span,
                    );
                    self.graph.int(0)
                }
                kind => {
                    let lowered: Vec<ExprId> =
                        args.iter().map(|a| self.lower_in(a, locals)).collect();
                    self.builtin(kind, &lowered)
                }
            };
        }
        if let Some(table) = self.tables.get(f).copied() {
            return self.table(table, args, span, locals);
        }
        let Some(function) = self.functions.get(f).copied() else {
            let hint = match self.closest_function(f) {
                Some(c) => format!("did you mean `{c}`?"),
                None => "call a builtin or a `fn` of the model".to_owned(),
            };
            self.error(format!("unknown function `{f}`; {hint}"), span);
            return self.graph.int(0);
        };
        if function.args.len() != args.len() {
            self.error(
                format!(
                    "`{f}` takes {}, found {}",
                    describe_arity(function.args.len()..=function.args.len()),
                    args.len()
                ),
                span,
            );
            return self.graph.int(0);
        }
        if self.calling.iter().any(|c| c == f) {
            self.errors.push(
                Diagnostic::error(format!(
                    "`{f}` calls itself; a model function cannot be recursive"
                ))
                .at(span),
            );
            return self.graph.int(0);
        }
        let mut inner: HashMap<String, ExprId> = HashMap::new();
        for ((name, unit), a) in function.args.iter().zip(args) {
            let value = self.lower_in(a, locals);
            inner.insert(name.clone(), value);
            self.call_args.push(CallArg {
                callee: format!("fn `{f}`"),
                name: name.clone(),
                value,
                unit: unit.clone(),
                span: a.span.or(span),
            });
        }
        self.calling.push(f.to_owned());
        self.used.insert(f.to_owned());
        for (name, value) in &function.lets {
            let value = self.lower_in(value, &inner);
            self.function_names.push((name.clone(), value));
            inner.insert(name.clone(), value);
        }
        let value = self.lower_in(&function.body, &inner);
        self.function_names.push((f.to_owned(), value));
        self.calling.pop();
        value
    }

    /// A call of a `table`: its arguments lowered, its values read from their
    /// parameters, the lookup built by [`crate::table::lookup`].
    fn table(
        &mut self,
        table: &'m ir::Table,
        args: &[Expr],
        span: Option<SpanId>,
        locals: &HashMap<String, ExprId>,
    ) -> ExprId {
        let name = &table.decl.name;
        if table.axes.len() != args.len() {
            self.error(
                format!(
                    "table `{name}` takes {}, found {}",
                    describe_arity(table.axes.len()..=table.axes.len()),
                    args.len()
                ),
                span,
            );
            return self.graph.int(0);
        }
        let lowered: Vec<ExprId> = args.iter().map(|a| self.lower_in(a, locals)).collect();
        let mut values = Vec::new();
        for (index, _) in table.grid() {
            let value_name = table.value_name(&index);
            match self.globals.get(&value_name) {
                Some(Binding::Symbol(x)) => values.push(*x),
                _ => return self.graph.int(0),
            }
        }
        self.used.insert(name.clone());
        let breakpoints: Vec<Vec<f64>> = (0..table.axes.len())
            .map(|a| table.breakpoint_values(a))
            .collect();
        let axes: Vec<crate::table::Axis<'_>> = table
            .axes
            .iter()
            .zip(&breakpoints)
            .map(|(a, b)| crate::table::Axis {
                breakpoints: b,
                ends: a.ends,
            })
            .collect();
        let value = crate::table::lookup(&mut self.graph, table.method, &axes, &lowered, &values);
        self.function_names.push((name.clone(), value));
        self.table_calls.push(TableCall {
            table: name.clone(),
            value,
            unit: table.result_unit.clone(),
        });
        for ((axis, &value), arg) in table.axes.iter().zip(&lowered).zip(args) {
            self.call_args.push(CallArg {
                callee: format!("table `{name}`"),
                name: axis.name.clone(),
                value,
                unit: axis.unit.clone(),
                span: arg.span.or(span),
            });
        }
        value
    }

    /// The node of a builtin function of `a` (those that read their arguments' values).
    fn builtin(&mut self, kind: Kind, a: &[ExprId]) -> ExprId {
        let g = &mut self.graph;
        match kind {
            Kind::Fn1(func) => g.fn1(func, a[0]),
            Kind::Fn2(func) => g.fn2(func, a[0], a[1]),
            Kind::Sqrt => g.sqrt(a[0]),
            Kind::Pow => g.pow(a[0], a[1]),
            Kind::Der | Kind::Position(_) | Kind::Velocity(_) | Kind::Sum => g.int(0),
        }
    }

    /// `der(q)` is the coordinate's rate `W(q) u`; `der(u)` is the speed's rate symbol.
    fn der(&mut self, arg: &Expr) -> ExprId {
        if let ExprKind::Name(name) = &arg.kind {
            if self.pending_states.contains(name) {
                self.error(
                    format!(
                        "`der({name})` is used before the rate of state `{name}` is known: a \
                         state's rate may take `der` of the states declared before it only"
                    ),
                    arg.span,
                );
                return self.graph.int(0);
            }
            if let Some(c) = self.coords.iter().find(|c| &c.scalar.name == name) {
                self.used.insert(name.clone());
                return c.rate;
            }
            if let Some(s) = self.speeds.iter().find(|s| &s.scalar.name == name) {
                self.used.insert(name.clone());
                return self.graph.sym(s.rate_sym);
            }
        }
        let message = match &arg.kind {
            ExprKind::Name(name) if self.model.inputs.iter().any(|i| &i.decl.name == name) => {
                format!(
                    "`{name}` is an input, and inputs have no derivative in the model; give \
                     its rate as an input of its own"
                )
            }
            ExprKind::Name(name) => {
                let hint = self
                    .closest_state(name)
                    .map_or(String::new(), |c| format!("; did you mean `{c}`?"));
                format!("`der` takes the name of a coordinate or a speed, not `{name}`{hint}")
            }
            _ => "`der` takes the name of a coordinate or a speed".to_owned(),
        };
        self.error(message, arg.span);
        self.graph.int(0)
    }

    /// The coordinate or speed closest to `name`.
    fn closest_state(&self, name: &str) -> Option<String> {
        self.coords
            .iter()
            .map(|c| &c.scalar.name)
            .chain(self.speeds.iter().map(|s| &s.scalar.name))
            .map(|c| (edit_distance(name, c), c))
            .filter(|&(d, c)| d <= 2 && d < c.len())
            .min()
            .map(|(_, c)| c.clone())
    }

    /// `pos_z(point)` (ground coordinates) or `pos_z(point, frame)`.
    fn position(&mut self, f: &str, axis: usize, args: &[Expr], span: Option<SpanId>) -> ExprId {
        if self.in_coordinate_rate {
            return self.not_in_coordinate_rate(f, span);
        }
        let Some((point, frame)) = self.point_and_frame(f, args, span) else {
            return self.graph.int(0);
        };
        let position = super::kinematics::position_in(
            &mut self.graph,
            &self.frames,
            point.frame,
            &point.position,
            frame,
        );
        position[axis]
    }

    /// `vel_x(point, frame)`: velocity of a point (relative to the ground) in the
    /// coordinates of `frame`, linear in the speeds.
    fn velocity(&mut self, f: &str, axis: usize, args: &[Expr], span: Option<SpanId>) -> ExprId {
        if self.in_coordinate_rate {
            return self.not_in_coordinate_rate(f, span);
        }
        let Some((point, frame)) = self.point_and_frame(f, args, span) else {
            return self.graph.int(0);
        };
        if !self.frames_resolved {
            self.error(format!("`{f}` cannot be used in frame declarations"), span);
            return self.graph.int(0);
        }
        if self.kinematics.is_none() {
            let coordinate_rates: Vec<(SymId, ExprId)> =
                self.coords.iter().map(|c| (c.scalar.sym, c.rate)).collect();
            let kin = super::kinematics::Kinematics::from_frames(
                &mut self.graph,
                &self.frames,
                coordinate_rates,
                Vec::new(),
            );
            self.kinematics = Some(kin);
        }
        let Some(kin) = &self.kinematics else {
            return self.graph.int(0);
        };
        let g = &mut self.graph;
        let in_own_frame = kin.point_velocity(g, point.frame, &point.position);
        let rotation = super::kinematics::rotation_between(g, &self.frames, point.frame, frame);
        g.mat_vec(&rotation, &in_own_frame)[axis]
    }

    /// `pos_*` and `vel_*` in a coordinate's rate: the kinematic equations come before
    /// the geometry (which the velocities are built from).
    fn not_in_coordinate_rate(&mut self, f: &str, span: Option<SpanId>) -> ExprId {
        self.error(
            format!(
                "`{f}` cannot be used in a coordinate's rate: the kinematic equations \
                 `q̇ = W(q) u` come before the geometry, whose velocities are built from \
                 them; write the rate with speeds, or declare a first-order `state` \
                 (`state x: m, rate: ...;`), whose rate may use `{f}`"
            ),
            span,
        );
        self.graph.int(0)
    }

    /// The point (first argument) and frame (second argument, ground by default) of a
    /// `pos_*` or `vel_*` call.
    fn point_and_frame(
        &mut self,
        f: &str,
        args: &[Expr],
        span: Option<SpanId>,
    ) -> Option<(PointData, FrameId)> {
        let name_of = |e: &Expr| match &e.kind {
            ExprKind::Name(n) => Some(n.clone()),
            _ => None,
        };
        let Some(point) = name_of(&args[0]).and_then(|n| self.point_index.get(&n).copied()) else {
            self.error(
                format!("`{f}` takes the name of a declared point"),
                args[0].span.or(span),
            );
            return None;
        };
        let frame = match args.get(1) {
            Some(a) => match name_of(a) {
                Some(name) => self.frame_ref(&name, a.span),
                None => {
                    self.error(
                        format!("`{f}` takes a frame name as its second argument"),
                        a.span,
                    );
                    FrameId::GROUND
                }
            },
            None => FrameId::GROUND,
        };
        if frame.0 >= self.frames.len() {
            self.error(
                format!("`{f}` cannot be used before the frames are declared"),
                span,
            );
            return None;
        }
        Some((self.point(point), frame))
    }
}

/// `1 argument`, `2 arguments`, `1 or 2 arguments`.
fn describe_arity(r: std::ops::RangeInclusive<usize>) -> String {
    let count = if r.start() == r.end() {
        r.start().to_string()
    } else {
        format!("{} or {}", r.start(), r.end())
    };
    let noun = if count == "1" {
        "argument"
    } else {
        "arguments"
    };
    format!("{count} {noun}")
}

/// The value of a constant expression (`-2.5e3`, `1/3`), if it is one.
pub(crate) fn constant_value(e: &Expr) -> Option<f64> {
    match &e.kind {
        ExprKind::Num(x) => Some(*x),
        ExprKind::Neg(x) => constant_value(x).map(|v| -v),
        ExprKind::Binary(op, a, b) => {
            let (a, b) = (constant_value(a)?, constant_value(b)?);
            Some(match op {
                BinOp::Add => a + b,
                BinOp::Sub => a - b,
                BinOp::Mul => a * b,
                BinOp::Div => a / b,
                BinOp::Pow => a.powf(b),
            })
        }
        _ => None,
    }
}

/// Levenshtein distance, for "did you mean" hints.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let substitution = previous + usize::from(ca != cb);
            previous = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(previous + 1);
        }
    }
    row[b.len()]
}
