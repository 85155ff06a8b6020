//! The model IR: a plain data model of a declared vehicle (or any multibody model),
//! filled by the `model!` macro and buildable directly by tests and tools.
//!
//! Nothing here is an equation of motion: the IR says what exists (parameters, inputs,
//! coordinates and speeds, frames, bodies, points, springs, dampers, loads, outputs) and
//! [`crate::mechanics`] derives the equations from it. Expressions are small syntax trees
//! ([`Expr`]) with optional [`SpanId`]s, so that every diagnostic can point at the DSL text
//! it came from. Index sets (`corner in [fl, fr, rl, rr]`) are expanded by
//! [`Model::expand`] before derivation.

mod build;
mod expand;
mod parse;
mod table;

pub use parse::parse_expr;

use crate::diag::SpanId;
use crate::expr::Cmp;

/// Binary operators of [`ExprKind::Binary`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

/// An expression of the DSL, before name resolution.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Option<SpanId>,
}

/// The forms an [`Expr`] takes.
#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    Num(f64),
    /// A number with a unit, `1500.0 [N]`: the unit as written, without spaces.
    Quantity(f64, String),
    /// A parameter, input, coordinate, speed, `let`, function argument, or `t`.
    Name(String),
    /// `name[index]`: a member of an indexed item; `index` is an index-set variable
    /// (`corner`) or a member (`fl`).
    Index(String, String),
    Neg(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// A builtin (`sin`, `atan2`, `min`, `der`, `pos_z`, ...), a DSL `fn`, or
    /// `sum(set, expr)` over an index set.
    Call(String, Vec<Expr>),
    /// `if lhs <cmp> rhs { then } else { otherwise }`.
    If {
        cmp: Cmp,
        lhs: Box<Expr>,
        rhs: Box<Expr>,
        then: Box<Expr>,
        otherwise: Box<Expr>,
    },
}

impl Expr {
    pub fn new(kind: ExprKind, span: Option<SpanId>) -> Expr {
        Expr { kind, span }
    }

    pub fn num(value: f64) -> Expr {
        Expr::new(ExprKind::Num(value), None)
    }

    pub fn name(name: &str) -> Expr {
        Expr::new(ExprKind::Name(name.to_owned()), None)
    }

    /// The same expression located at `span`.
    pub fn at(mut self, span: Option<SpanId>) -> Expr {
        self.span = span;
        self
    }

    /// Calls `visit` on this expression and every subexpression, parents first.
    pub fn walk(&self, visit: &mut impl FnMut(&Expr)) {
        visit(self);
        match &self.kind {
            ExprKind::Num(_) | ExprKind::Quantity(..) | ExprKind::Name(_) | ExprKind::Index(..) => {
            }
            ExprKind::Neg(x) => x.walk(visit),
            ExprKind::Binary(_, a, b) => {
                a.walk(visit);
                b.walk(visit);
            }
            ExprKind::Call(_, args) => args.iter().for_each(|a| a.walk(visit)),
            ExprKind::If {
                lhs,
                rhs,
                then,
                otherwise,
                ..
            } => {
                for x in [lhs, rhs, then, otherwise] {
                    x.walk(visit);
                }
            }
        }
    }
}

/// A three-component vector of expressions, in some frame.
pub type Vec3 = [Expr; 3];

/// A coordinate axis of a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// Where the name and location of a declaration are kept.
#[derive(Clone, Debug, PartialEq)]
pub struct Decl {
    pub name: String,
    pub doc: String,
    pub span: Option<SpanId>,
    /// The index set this declaration ranges over (`corner`), if any.
    pub over: Option<String>,
    /// Where the frames and points the item names (`in chassis`, `at contact[corner]`)
    /// are written, so that an unknown one is reported at its name.
    pub refs: Vec<(String, Option<SpanId>)>,
}

impl Decl {
    /// A declaration called `name`; `"zu[corner]"` declares `zu` over the set `corner`.
    pub fn new(name: &str) -> Decl {
        let (name, over) = match name.strip_suffix(']').and_then(|n| n.split_once('[')) {
            Some((base, set)) => (base, Some(set.to_owned())),
            None => (name, None),
        };
        Decl {
            name: name.to_owned(),
            doc: String::new(),
            span: None,
            over,
            refs: Vec::new(),
        }
    }

    /// Where the reference `name` is written in this item, else where the item is.
    pub fn ref_span(&self, name: &str) -> Option<SpanId> {
        self.refs
            .iter()
            .find(|(r, _)| r == name)
            .and_then(|(_, span)| *span)
            .or(self.span)
    }
}

/// An index set: `corner in [fl, fr, rl, rr]`.
#[derive(Clone, Debug, PartialEq)]
pub struct IndexSet {
    pub name: String,
    pub members: Vec<String>,
    pub span: Option<SpanId>,
}

/// A value given once, or once per member of the declaration's index set.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    One(Expr),
    PerMember(Vec<Expr>),
}

/// `param ks: N/m = 2.0e4 in 1.0e3..1.0e6;`
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    pub decl: Decl,
    /// Unit text, e.g. `N*s/m` (`1` for a choice).
    pub unit: String,
    /// Default value (a number, or per member).
    pub default: Value,
    /// The allowed values (`in lo..hi`, both ends included); every finite value when
    /// `None`.
    pub range: Option<ParamRange>,
    /// A choice parameter's names (`choice { calspan, dugoff }`); its value is the index.
    /// Empty for a numeric parameter.
    pub choices: Vec<String>,
}

/// `lo..hi`, `lo..` or `..hi`: the allowed values of a parameter, both ends included.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamRange {
    pub min: Option<Expr>,
    pub max: Option<Expr>,
    pub span: Option<SpanId>,
}

/// `input zr: m;`
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    pub decl: Decl,
    pub unit: String,
}

/// How a coordinate's rate is given.
#[derive(Clone, Debug, PartialEq)]
pub enum CoordRate {
    /// The coordinate gets its own speed `{name}_dot` with `q̇ = u` (the default).
    OwnSpeed,
    /// `q̇ = W(q) u` written as an expression of declared speeds.
    Expr(Expr),
}

/// `coord zs: m;`
#[derive(Clone, Debug, PartialEq)]
pub struct Coord {
    pub decl: Decl,
    pub unit: String,
    pub rate: CoordRate,
}

/// `state alpha: rad, rate: (vy_contact - vx * alpha) / sigma;`: a first-order state that
/// is not a coordinate (a tire's relaxation, an actuator lag, a controller's integral),
/// with its own rate, which may use the kinematic builtins.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    pub decl: Decl,
    pub unit: String,
    pub rate: Expr,
}

/// `speed vx: m/s;` (a generalized speed that is not simply a coordinate's rate).
#[derive(Clone, Debug, PartialEq)]
pub struct Speed {
    pub decl: Decl,
    pub unit: String,
}

/// One elementary rotation of a frame relative to its parent.
#[derive(Clone, Debug, PartialEq)]
pub struct Rotation {
    pub axis: Axis,
    pub angle: Expr,
}

/// How a frame moves relative to its parent.
// The planar variant names six declarations; frames are few and built once, so boxing
// them would only add noise.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum FrameMotion {
    /// Origin at `origin` (parent coordinates), then rotated by `rotations` in order
    /// (body-fixed sequence: `v_parent = R1 R2 ... v_frame`).
    Relative {
        origin: Vec3,
        rotations: Vec<Rotation>,
    },
    /// A frame moving in the parent's x-y plane with body-fixed speeds: declares the
    /// coordinates `x, y, yaw` (m, m, rad) and speeds `vx, vy, yaw_rate` (m/s, m/s,
    /// rad/s) with `ẋ = vx cos yaw − vy sin yaw`, `ẏ = vx sin yaw + vy cos yaw`,
    /// `yaw' = yaw_rate`.
    Planar {
        x: Decl,
        y: Decl,
        yaw: Decl,
        vx: Decl,
        vy: Decl,
        yaw_rate: Decl,
    },
    /// A free (6-DOF) frame with body-fixed speeds: declares the coordinates
    /// `[x, y, z, roll, pitch, yaw]` (m, m, m, rad, rad, rad) and the speeds
    /// `[u, v, w, p, q, r]` (m/s, m/s, m/s, rad/s, rad/s, rad/s): the origin velocity
    /// and the angular velocity in the frame's own axes. The rotation is Z-Y-X,
    /// `R = Rz(yaw) Ry(pitch) Rx(roll)`; the kinematic equations are singular at
    /// `pitch = ±90°` (see `mechanics::resolve::free_frame`).
    Free {
        coords: [Decl; 6],
        speeds: [Decl; 6],
    },
}

/// `frame body in vehicle { ... }`. The ground frame is called `ground` and is implicit.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    pub decl: Decl,
    pub parent: String,
    pub motion: FrameMotion,
}

/// A point fixed in a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    pub decl: Decl,
    pub frame: String,
    pub position: Vec3,
}

/// A rigid body fixed in a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub decl: Decl,
    pub frame: String,
    pub mass: Expr,
    /// Mass centre in frame coordinates.
    pub at: Vec3,
    /// Inertia tensor about the mass centre, in frame coordinates (rows).
    pub inertia: Option<[Vec3; 3]>,
}

/// The force law of a spring, damper or general two-point element.
#[derive(Clone, Debug, PartialEq)]
pub enum Law {
    /// Linear spring: tension `k · stretch`.
    Stiffness(Expr),
    /// Linear damper: tension `c · d(stretch)/dt`.
    Damping(Expr),
    /// Any tension law; may use the names `stretch` and `stretch_rate`.
    Force(Expr),
}

/// A spring, damper or general element acting along a scalar stretch by virtual work:
/// generalized force `Q_r = −tension · ∂ṡ/∂u_r`.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    pub decl: Decl,
    pub stretch: Expr,
    pub law: Law,
}

/// An applied force or torque.
#[derive(Clone, Debug, PartialEq)]
pub enum LoadKind {
    /// A force vector (components in `frame`) acting at `point`.
    Force { point: String },
    /// A torque vector (components in `frame`) acting on the bodies of frame `on`.
    Torque { on: String },
}

/// `force tire_fl at contact_fl in wheel_fl = [fx, fy, 0];`
#[derive(Clone, Debug, PartialEq)]
pub struct Load {
    pub decl: Decl,
    pub kind: LoadKind,
    /// The frame the components are given in.
    pub frame: String,
    pub vector: Vec3,
}

/// A `let` intermediate.
#[derive(Clone, Debug, PartialEq)]
pub struct Let {
    pub decl: Decl,
    pub value: Value,
}

/// A pure function `fn name(arg: unit, ...) -> unit { let ...; result }`.
#[derive(Clone, Debug, PartialEq)]
pub struct Function {
    pub decl: Decl,
    pub args: Vec<(String, String)>,
    pub result_unit: String,
    pub lets: Vec<(String, Expr)>,
    pub body: Expr,
}

/// How a [`Table`] interpolates between its breakpoints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// 1-D, straight lines between the breakpoints (C⁰).
    Linear,
    /// 1-D, monotone piecewise cubic (Fritsch–Carlson PCHIP, C¹): no overshoot between
    /// breakpoints, flat where the data turn.
    Pchip,
    /// 2-D, bilinear in each cell of the grid.
    Bilinear,
}

impl Interpolation {
    /// The keyword that declares it.
    pub fn keyword(self) -> &'static str {
        match self {
            Interpolation::Linear => "linear",
            Interpolation::Pchip => "pchip",
            Interpolation::Bilinear => "bilinear",
        }
    }

    /// How many arguments (axes) a table of this kind has.
    pub fn axes(self) -> usize {
        match self {
            Interpolation::Linear | Interpolation::Pchip => 1,
            Interpolation::Bilinear => 2,
        }
    }
}

/// What a [`Table`] gives beyond one end of an axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extrapolation {
    /// The value at the end breakpoint (slope 0).
    Hold,
    /// The end segment continued with its slope at the end breakpoint.
    Linear,
}

/// One argument of a [`Table`]: `v: m/s` with its breakpoints `v: [..] (hold, linear)`.
#[derive(Clone, Debug, PartialEq)]
pub struct TableAxis {
    pub name: String,
    pub unit: String,
    /// The breakpoints, strictly ascending numbers (checked by [`Model::expand`]).
    pub breakpoints: Vec<Expr>,
    /// Below the first breakpoint, above the last.
    pub ends: [Extrapolation; 2],
    pub span: Option<SpanId>,
}

/// `table damper(v: m/s) -> N = pchip { v: [..] (linear, linear), values: [..] }`: a
/// function given by numbers. Its breakpoints are part of the declaration; its values
/// become parameters (`damper_0`, `damper_1`, ... or `map_0_1` for row 0, column 1 of a
/// 2-D table), so they are replaced at run time like any parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub decl: Decl,
    pub method: Interpolation,
    pub axes: Vec<TableAxis>,
    pub result_unit: String,
    /// The values: one row for a 1-D table; for a 2-D table one row per breakpoint of
    /// the first axis, each with one value per breakpoint of the second.
    pub values: Vec<Vec<Expr>>,
    pub values_span: Option<SpanId>,
}

/// An output `y = g(x, ẋ, inputs, p)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    pub decl: Decl,
    pub value: Expr,
}

/// Gravity: acceleration `g` along `-z` of the ground frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Gravity {
    pub g: Expr,
    pub span: Option<SpanId>,
}

/// A declared model.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Model {
    pub name: String,
    pub doc: String,
    pub index_sets: Vec<IndexSet>,
    pub params: Vec<Param>,
    pub inputs: Vec<Input>,
    pub coords: Vec<Coord>,
    pub states: Vec<State>,
    pub speeds: Vec<Speed>,
    pub frames: Vec<Frame>,
    pub points: Vec<Point>,
    pub bodies: Vec<Body>,
    pub elements: Vec<Element>,
    pub loads: Vec<Load>,
    pub gravity: Option<Gravity>,
    pub lets: Vec<Let>,
    pub functions: Vec<Function>,
    pub tables: Vec<Table>,
    pub outputs: Vec<Output>,
    /// `assume small(phi, theta)`: names with their spans.
    pub small: Vec<(String, Option<SpanId>)>,
}
