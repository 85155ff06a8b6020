//! From declared mechanics to equations of motion.
//!
//! The path is: an expanded [`crate::ir::Model`] is resolved ([`resolve`]) into a
//! [`System`]: symbols in a [`Graph`], frames, points, bodies, elements and loads as
//! expressions. [`kinematics`] gives velocities, accelerations and partial velocities;
//! [`kane`] assembles Kane's equations `M(q) u̇ = F(q, u, inputs, p)` (and [`lagrange`]
//! Lagrange's, as an independent cross-check); [`small_angle`] truncates them to first
//! order in the declared small coordinates; [`state_space`] turns them into
//! `ẋ = f(x, inputs, p)` with exact Jacobians.

pub mod kane;
pub mod kinematics;
pub mod lagrange;
mod resolve;
pub mod small_angle;
pub mod state_space;
pub mod vector;

pub(crate) use resolve::constant_value;
pub use state_space::StateSpace;

use crate::diag::SpanId;
use crate::expr::{ExprId, Graph, SymId};
use vector::{Mat3, Vec3};

/// Index of a frame in [`System::frames`]; frame 0 is the ground.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FrameId(pub usize);

impl FrameId {
    pub const GROUND: FrameId = FrameId(0);
}

/// A declared scalar (parameter, input, coordinate, speed) with its unit text.
#[derive(Clone, Debug, PartialEq)]
pub struct Scalar {
    pub name: String,
    pub sym: SymId,
    pub unit: String,
    pub doc: String,
    pub span: Option<SpanId>,
}

/// A parameter, its default value and its allowed values.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    pub scalar: Scalar,
    pub default: f64,
    /// Smallest allowed value (`-inf` when not declared).
    pub min: f64,
    /// Largest allowed value (`inf` when not declared).
    pub max: f64,
    /// A choice parameter's names; its value is the index. Empty for a number.
    pub choices: Vec<String>,
}

/// A generalized coordinate with its kinematic equation `q̇ = W(q) u`, or a first-order
/// `state` with its own rate (`first_order`), which is a state of the model like a
/// coordinate but no part of the geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinate {
    pub scalar: Scalar,
    pub rate: ExprId,
    /// A `state` item: its rate is any expression, not one of speeds.
    pub first_order: bool,
    /// Declared small by `assume small(...)`.
    pub small: bool,
    /// Where it was named in `assume small(...)`.
    pub small_span: Option<SpanId>,
}

/// A generalized speed and the symbol of its time derivative.
#[derive(Clone, Debug, PartialEq)]
pub struct GenSpeed {
    pub scalar: Scalar,
    pub rate_sym: SymId,
    /// The coordinate whose rate this speed is (`u = q̇`), if any.
    pub of_coord: Option<usize>,
}

/// A frame moving relative to its parent.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameData {
    pub name: String,
    pub parent: Option<FrameId>,
    /// Origin in parent coordinates.
    pub origin: Vec3,
    /// `v_parent = rotation · v_frame`.
    pub rotation: Mat3,
    /// Angular velocity relative to the parent, in this frame's coordinates.
    pub omega_rel: Vec3,
    /// Velocity of the origin in this frame's coordinates, when given by body-fixed speeds
    /// (a planar vehicle frame) instead of by differentiating `origin`.
    pub origin_velocity: Option<Vec3>,
    pub span: Option<SpanId>,
}

/// A point fixed in a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct PointData {
    pub name: String,
    pub frame: FrameId,
    pub position: Vec3,
    pub span: Option<SpanId>,
}

/// A rigid body.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyData {
    pub name: String,
    pub frame: FrameId,
    pub mass: ExprId,
    pub at: Vec3,
    pub inertia: Mat3,
    pub span: Option<SpanId>,
}

/// What kind of law an element has; Lagrange's equations use potentials and Rayleigh
/// dissipation for the linear ones.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ElementLaw {
    Stiffness(ExprId),
    Damping(ExprId),
    General,
}

/// A spring, damper or general element along a scalar stretch.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementData {
    pub name: String,
    pub stretch: ExprId,
    /// `ṡ`, with `q̇ = W(q) u` substituted.
    pub stretch_rate: ExprId,
    /// Tension (positive resists extension).
    pub tension: ExprId,
    pub law: ElementLaw,
    /// Whether the force law uses the stretch rate (a damper, or a law naming
    /// `stretch_rate`).
    pub uses_rate: bool,
    pub span: Option<SpanId>,
    /// Where the stretch and the law (`k`, `c` or `force`) are written.
    pub stretch_span: Option<SpanId>,
    pub law_span: Option<SpanId>,
}

/// Where an applied load acts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LoadTarget {
    Point(usize),
    Frame(FrameId),
}

/// An applied force (at a point) or torque (on a frame's bodies).
#[derive(Clone, Debug, PartialEq)]
pub struct LoadData {
    pub name: String,
    pub target: LoadTarget,
    /// The frame the components are given in.
    pub frame: FrameId,
    pub vector: Vec3,
    pub span: Option<SpanId>,
    /// Where each component is written.
    pub vector_spans: [Option<SpanId>; 3],
}

/// A named output expression (may contain speed-rate symbols).
#[derive(Clone, Debug, PartialEq)]
pub struct OutputData {
    pub name: String,
    pub value: ExprId,
    pub doc: String,
    pub span: Option<SpanId>,
    /// Where the value is written.
    pub value_span: Option<SpanId>,
}

/// A `fn` of the model with its body built once over symbols standing for its
/// arguments, so that its units can be checked where it is declared.
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionData {
    pub name: String,
    /// Argument symbols and their declared units.
    pub args: Vec<(SymId, String)>,
    pub body: ExprId,
    pub result_unit: String,
    pub span: Option<SpanId>,
}

/// One call of a `table`: the lookup's nodes are built by [`crate::table`] and correct
/// by construction, so the unit check takes `value` to be in the table's unit without
/// looking inside.
#[derive(Clone, Debug)]
pub struct TableCall {
    pub table: String,
    pub value: ExprId,
    pub unit: String,
}

/// An argument of a call of a `fn` or `table`, and the unit it is declared with: checked
/// where the call is written.
#[derive(Clone, Debug)]
pub struct CallArg {
    /// What is called, for messages: ``table `curve` `` or ``fn `lateral` ``.
    pub callee: String,
    /// The declared argument's name.
    pub name: String,
    pub value: ExprId,
    pub unit: String,
    pub span: Option<SpanId>,
}

/// A resolved model: everything is an expression in one [`Graph`].
#[derive(Clone, Debug)]
pub struct System {
    pub name: String,
    pub doc: String,
    /// The declared index sets and their members, in declaration order.
    pub index_sets: Vec<(String, Vec<String>)>,
    pub graph: Graph,
    pub time: SymId,
    pub params: Vec<Parameter>,
    pub inputs: Vec<Scalar>,
    pub coords: Vec<Coordinate>,
    pub speeds: Vec<GenSpeed>,
    pub frames: Vec<FrameData>,
    pub points: Vec<PointData>,
    pub bodies: Vec<BodyData>,
    pub elements: Vec<ElementData>,
    pub loads: Vec<LoadData>,
    /// Gravitational acceleration along `-z` of the ground.
    pub gravity: Option<ExprId>,
    pub outputs: Vec<OutputData>,
    pub functions: Vec<FunctionData>,
    /// Every call of a `table`, for the unit check.
    pub table_calls: Vec<TableCall>,
    /// The arguments of every call of a `fn` or `table`, for the unit check.
    pub call_args: Vec<CallArg>,
    /// The unit factors of numbers with units (`[N]` of `1500.0 [N]`), with the unit
    /// text and where it is written; only in [`System::for_checks`].
    pub literal_units: Vec<(SymId, String, Option<SpanId>)>,
    /// The outputs' units as the checks found them (with the units of numbers), set by
    /// [`crate::derive`]; [`crate::check::output_units`] computes them where unset.
    pub output_units: Option<Vec<String>>,
    /// Declarations that were resolved but never used (for warnings).
    pub unused: Vec<(String, Option<SpanId>)>,
    /// The DSL's names of subexpressions, preferred first: each model `let`'s value
    /// (`fz_fl`), then each `fn` call's result and local `let`s, in resolution order.
    /// Generated code names its temporaries after them, `eom` its definitions.
    pub names: Vec<(String, ExprId)>,
}

impl System {
    /// `(q_i, q̇_i)` pairs for total time derivatives of position-level expressions.
    pub fn coordinate_rates(&self) -> Vec<(SymId, ExprId)> {
        self.coords.iter().map(|c| (c.scalar.sym, c.rate)).collect()
    }

    /// Rates of coordinates, speeds (`u̇` symbols) and time, for accelerations.
    pub fn state_rates(&mut self) -> Vec<(SymId, ExprId)> {
        let mut rates = self.coordinate_rates();
        for s in &self.speeds {
            let rate = self.graph.sym(s.rate_sym);
            rates.push((s.scalar.sym, rate));
        }
        let one = self.graph.int(1);
        rates.push((self.time, one));
        rates
    }

    /// The speed-rate symbols `u̇`, in speed order.
    pub fn speed_rate_syms(&self) -> Vec<SymId> {
        self.speeds.iter().map(|s| s.rate_sym).collect()
    }
}

/// Equations of motion `M(q) u̇ = F`, with kinematics `q̇ = W(q) u`.
#[derive(Clone, Debug)]
pub struct Equations {
    /// `q̇_i` for each coordinate.
    pub kinematics: Vec<ExprId>,
    /// `M[r][s]`, one row per speed (Kane's equation for `u_r`).
    pub mass_matrix: Vec<Vec<ExprId>>,
    /// `F[r]`: everything in Kane's equation for `u_r` that does not multiply a `u̇`.
    pub forcing: Vec<ExprId>,
}

/// Truncates residuals `E_r = F_r + F_r*` to the declared small-angle order and splits
/// them into `M u̇ = F` (`M_rs = −∂E_r/∂u̇_s`, `F_r = E_r|_{u̇=0}`).
fn assemble(
    sys: &mut System,
    residuals: Vec<ExprId>,
) -> Result<Equations, Vec<crate::diag::Diagnostic>> {
    let small = small_angle::small_symbols(sys);
    let residuals = small_angle::first_order(&mut sys.graph, &residuals, &small);
    let kinematics: Vec<ExprId> = sys.coords.iter().map(|c| c.rate).collect();
    let kinematics = small_angle::first_order(&mut sys.graph, &kinematics, &small);
    let rates = sys.speed_rate_syms();
    let zero = sys.graph.int(0);
    let at_rest: std::collections::HashMap<SymId, ExprId> =
        rates.iter().map(|&s| (s, zero)).collect();
    let mut mass_matrix = Vec::with_capacity(residuals.len());
    let mut errors = Vec::new();
    for (r, &e) in residuals.iter().enumerate() {
        let mut row = Vec::with_capacity(rates.len());
        for &s in &rates {
            let d = sys.graph.derivative(e, s);
            if rates.iter().any(|&t| sys.graph.depends_on(d, t)) {
                errors.push(crate::diag::Diagnostic::error(format!(
                    "the equation of `{}` is not linear in the accelerations; loads may depend on `der(speed)` only linearly",
                    sys.speeds[r].scalar.name
                )).at(sys.speeds[r].scalar.span));
            }
            row.push(sys.graph.neg(d));
        }
        mass_matrix.push(row);
    }
    if !errors.is_empty() {
        return Err(errors);
    }
    let forcing = sys.graph.substitute(&residuals, &at_rest);
    Ok(Equations {
        kinematics,
        mass_matrix,
        forcing,
    })
}
