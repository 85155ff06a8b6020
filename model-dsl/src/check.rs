//! Checks of a resolved model, each a diagnostic tied to the declaration it concerns.
//!
//! Name errors (unknown, duplicate, wrong arity) are found while resolving
//! ([`crate::mechanics::System::from_model`]); the rules here need the resolved model or
//! its equations. Each rule says why it exists.

use std::collections::HashMap;

use crate::diag::{Diagnostic, SpanId};
use crate::expr::{ExprId, SymId, SymKind};
use crate::mechanics::{ElementData, ElementLaw, Equations, LoadTarget, System};
use crate::units::{dimension_with, display, Dim};

/// Every check that needs only the resolved model.
pub fn check_system(sys: &System) -> Vec<Diagnostic> {
    let mut res = Vec::new();
    res.extend(check_unused(sys));
    res.extend(check_small_angles(sys));
    res.extend(check_kinematics(sys));
    res.extend(check_states_outside_geometry(sys));
    res.extend(check_damper_inputs(sys));
    res.extend(check_units(sys));
    res
}

/// The unit of each output, from the dimension of its expression (`1` where it cannot
/// be found, which [`check_system`] reports as an error).
pub fn output_units(sys: &System) -> Vec<String> {
    if let Some(units) = &sys.output_units {
        return units.clone();
    }
    let mut errors = Vec::new();
    let dims = symbol_dims(sys, &mut errors);
    let fixed = table_units(sys);
    sys.outputs
        .iter()
        .map(|o| {
            dimension_with(&sys.graph, o.value, |s| dims.get(&s).copied(), &fixed)
                .map_or_else(|_| "1".to_owned(), |d| d.to_string())
        })
        .collect()
}

/// Every check that needs the equations of motion.
pub fn check_equations(sys: &System, eq: &Equations) -> Vec<Diagnostic> {
    check_inertia(sys, eq)
}

/// A parameter or input nobody uses is usually a typo or a forgotten term: warn.
fn check_unused(sys: &System) -> Vec<Diagnostic> {
    sys.unused
        .iter()
        .map(|(name, span)| {
            Diagnostic::warning(format!(
                "`{name}` is declared but never used; remove it or use it"
            ))
            .at(*span)
        })
        .collect()
}

/// Small-angle expansion (`sin φ ≈ φ`) only makes sense for angles.
fn check_small_angles(sys: &System) -> Vec<Diagnostic> {
    sys.coords
        .iter()
        .filter(|c| c.small && c.scalar.unit.trim() != "rad")
        .map(|c| {
            Diagnostic::error(format!(
                "`assume small` needs an angle, but `{}` has unit {}; declare it in rad or drop the assumption",
                c.scalar.name, c.scalar.unit
            ))
            .at(c.small_span.or(c.scalar.span))
        })
        .collect()
}

/// A coordinate whose rate involves no speed can never move: its kinematic equation is
/// missing or wrong.
fn check_kinematics(sys: &System) -> Vec<Diagnostic> {
    sys.coords
        .iter()
        .filter(|c| !c.first_order)
        .filter(|c| {
            let free = sys.graph.free_symbols(&[c.rate]);
            !free
                .iter()
                .any(|&s| sys.graph.symbol_info(s).kind == SymKind::Speed)
        })
        .map(|c| {
            Diagnostic::error(format!(
                "coordinate `{}` has no kinematic equation in terms of speeds; give it `rate: <expression of speeds>` or its own speed",
                c.scalar.name
            ))
            .at(c.scalar.span)
        })
        .collect()
}

/// A first-order `state` has no speed: velocities, built from the coordinates' rates
/// `W(q) u`, would miss its rate, and Kane's partial velocities would be wrong. It may
/// drive forces and torques, not positions, orientations, masses or inertias.
fn check_states_outside_geometry(sys: &System) -> Vec<Diagnostic> {
    let states: Vec<(SymId, &str)> = sys
        .coords
        .iter()
        .filter(|c| c.first_order)
        .map(|c| (c.scalar.sym, c.scalar.name.as_str()))
        .collect();
    if states.is_empty() {
        return Vec::new();
    }
    let mut items: Vec<(String, Vec<ExprId>, Option<SpanId>)> = Vec::new();
    for f in sys.frames.iter().skip(1) {
        let mut exprs = f.origin.to_vec();
        exprs.extend(f.rotation.iter().flatten());
        items.push((format!("frame `{}`", f.name), exprs, f.span));
    }
    for p in &sys.points {
        items.push((format!("point `{}`", p.name), p.position.to_vec(), p.span));
    }
    for b in &sys.bodies {
        let mut exprs = vec![b.mass];
        exprs.extend(b.at);
        exprs.extend(b.inertia.iter().flatten());
        items.push((format!("body `{}`", b.name), exprs, b.span));
    }
    let mut res = Vec::new();
    for (what, exprs, span) in items {
        let free = sys.graph.free_symbols(&exprs);
        for (sym, name) in &states {
            if free.contains(sym) {
                res.push(
                    Diagnostic::error(format!(
                        "{what} depends on state `{name}`; a first-order state may drive \
                         forces and torques but not the geometry or the masses (declare a \
                         `coord` for a position)"
                    ))
                    .at(span),
                );
            }
        }
    }
    res
}

/// A damper's force needs the rate of its stretch; inputs have no known rate.
fn check_damper_inputs(sys: &System) -> Vec<Diagnostic> {
    let inputs: Vec<_> = sys.inputs.iter().map(|i| (i.sym, &i.name)).collect();
    let mut res = Vec::new();
    for e in sys.elements.iter().filter(|e| e.uses_rate) {
        for (sym, name) in &inputs {
            if sys.graph.depends_on(e.stretch, *sym) {
                res.push(
                    Diagnostic::error(format!(
                        "the stretch of `{}` depends on input `{name}`, whose rate is unknown; a damper needs the rate of its stretch",
                        e.name
                    ))
                    .at(e.stretch_span),
                );
            }
        }
    }
    res
}

/// A speed that moves no mass and no inertia makes the mass matrix singular.
fn check_inertia(sys: &System, eq: &Equations) -> Vec<Diagnostic> {
    eq.mass_matrix
        .iter()
        .zip(&sys.speeds)
        .filter(|(row, _)| row.iter().all(|&m| sys.graph.is_zero(m)))
        .map(|(_, s)| {
            Diagnostic::error(format!(
                "speed `{}` has no inertia: no body moves when it changes; attach a body to it or remove it",
                s.scalar.name
            ))
            .at(s.scalar.span)
        })
        .collect()
}

/// The unit of each table call's value (the table's declared unit).
fn table_units(sys: &System) -> HashMap<ExprId, Dim> {
    sys.table_calls
        .iter()
        .filter_map(|c| Dim::parse(&c.unit).ok().map(|d| (c.value, d)))
        .collect()
}

/// Declared units, parsed, for every symbol of the model (speed rates: speed unit / s;
/// `fn` arguments: their declared units). Unparsable unit texts are reported.
fn symbol_dims(sys: &System, errors: &mut Vec<Diagnostic>) -> HashMap<SymId, Dim> {
    let mut dims = HashMap::new();
    let mut declare =
        |sym: SymId, unit: &str, name: &str, span: Option<SpanId>, errors: &mut Vec<Diagnostic>| {
            match Dim::parse(unit) {
                Ok(d) => {
                    dims.insert(sym, d);
                }
                Err(e) => errors
                    .push(Diagnostic::error(format!("unit of `{name}`: {}", e.message)).at(span)),
            }
        };
    for p in &sys.params {
        declare(
            p.scalar.sym,
            &p.scalar.unit,
            &p.scalar.name,
            p.scalar.span,
            errors,
        );
    }
    for i in &sys.inputs {
        declare(i.sym, &i.unit, &i.name, i.span, errors);
    }
    for c in &sys.coords {
        declare(
            c.scalar.sym,
            &c.scalar.unit,
            &c.scalar.name,
            c.scalar.span,
            errors,
        );
    }
    for s in &sys.speeds {
        declare(
            s.scalar.sym,
            &s.scalar.unit,
            &s.scalar.name,
            s.scalar.span,
            errors,
        );
        declare(
            s.rate_sym,
            &format!("{}/s", s.scalar.unit),
            &s.scalar.name,
            s.scalar.span,
            errors,
        );
    }
    for f in &sys.functions {
        for (sym, unit) in &f.args {
            declare(*sym, unit, &f.name, f.span, errors);
        }
    }
    for (sym, unit, span) in &sys.literal_units {
        declare(*sym, unit, &format!("[{unit}]"), *span, errors);
    }
    dims.insert(sys.time, Dim::S);
    dims
}

/// Units of every term: a spring force in N, a torque in N·m, a stretch consistent with
/// its stiffness, a mass in kg, positions in m, rotation angles in rad, rates in the
/// coordinate's unit per second, `fn` bodies in their declared unit. Mixing m and rad in
/// one sum, or taking the sine of a length, is the kind of slip this catches.
fn check_units(sys: &System) -> Vec<Diagnostic> {
    let mut errors = Vec::new();
    let dims = symbol_dims(sys, &mut errors);
    if !errors.is_empty() {
        return errors;
    }
    let fixed = table_units(sys);
    let mut units = Units {
        sys,
        dims,
        fixed,
        errors,
    };
    // the arguments of `fn`s and tables are checked where they are written (swapped
    // arguments of different units are caught at the call, not inside the body)
    for arg in &sys.call_args {
        units.expect(
            arg.value,
            &arg.unit,
            &format!("argument `{}` of {}", arg.name, arg.callee),
            arg.span,
        );
    }
    for c in &sys.coords {
        let expected = format!("{}/s", c.scalar.unit);
        units.expect(
            c.rate,
            &expected,
            &format!(
                "the rate of {} `{}`",
                if c.first_order { "state" } else { "coordinate" },
                c.scalar.name
            ),
            c.scalar.span,
        );
    }
    for b in &sys.bodies {
        let what = format!("body `{}`", b.name);
        units.expect(b.mass, "kg", &format!("the mass of {what}"), b.span);
        for &p in &b.at {
            units.expect(p, "m", &format!("the position of {what}"), b.span);
        }
        for &i in b.inertia.iter().flatten() {
            units.expect(i, "kg*m^2", &format!("the inertia of {what}"), b.span);
        }
    }
    for p in &sys.points {
        for &x in &p.position {
            units.expect(
                x,
                "m",
                &format!("the position of point `{}`", p.name),
                p.span,
            );
        }
    }
    for f in sys.frames.iter().skip(1) {
        for &x in &f.origin {
            units.expect(x, "m", &format!("the origin of frame `{}`", f.name), f.span);
        }
    }
    for e in &sys.elements {
        units.element(e);
    }
    for l in &sys.loads {
        let (kind, unit) = match l.target {
            LoadTarget::Point(_) => ("force", "N"),
            LoadTarget::Frame(_) => ("torque", "N*m"),
        };
        for (&x, &span) in l.vector.iter().zip(&l.vector_spans) {
            units.expect(x, unit, &format!("{kind} `{}`", l.name), span);
        }
    }
    if let Some(g) = sys.gravity {
        units.expect(g, "m/s^2", "gravity", None);
    }
    for o in &sys.outputs {
        units.dim(o.value, &format!("output `{}`", o.name), o.value_span);
    }
    for f in &sys.functions {
        units.expect(
            f.body,
            &f.result_unit,
            &format!("the result of `fn {}`", f.name),
            f.span,
        );
    }
    // a call inside a `fn` body is resolved with the body and again at each call
    let mut seen = Vec::new();
    units.errors.retain(|e| {
        let new = !seen.contains(e);
        seen.push(e.clone());
        new
    });
    units.errors
}

struct Units<'s> {
    sys: &'s System,
    dims: HashMap<SymId, Dim>,
    fixed: HashMap<ExprId, Dim>,
    errors: Vec<Diagnostic>,
}

impl Units<'_> {
    /// The dimension of `expr`, or an error about `what`.
    fn dim(&mut self, expr: ExprId, what: &str, span: Option<SpanId>) -> Option<Dim> {
        match dimension_with(
            &self.sys.graph,
            expr,
            |s| self.dims.get(&s).copied(),
            &self.fixed,
        ) {
            Ok(d) => Some(d),
            Err(e) => {
                self.errors
                    .push(Diagnostic::error(format!("in {what}: {}", e.message)).at(span));
                None
            }
        }
    }

    /// Checks that `expr` has the unit `expected` (a unit text).
    fn expect(&mut self, expr: ExprId, expected: &str, what: &str, span: Option<SpanId>) {
        let Ok(want) = Dim::parse(expected) else {
            return;
        };
        if let Some(found) = self.dim(expr, what, span) {
            // a bare number takes the unit its place asks for (`at: [0, 0, 1.2]`)
            let literal = self.sys.graph.as_const(expr).is_some();
            if !found.is_compatible(want) && !literal {
                self.errors.push(
                    Diagnostic::error(format!(
                        "{what} has unit {found} but must be {want}: `{}`",
                        display(&self.sys.graph, expr)
                    ))
                    .at(span),
                );
            }
        }
    }

    /// A spring or damper: the stretch must check, and coefficient × stretch (or its
    /// rate) must be a force or, for an angular stretch, a torque.
    fn element(&mut self, e: &ElementData) {
        let (name, stretch, tension, law) = (e.name.as_str(), e.stretch, e.tension, e.law);
        let span = e.law_span;
        let Some(stretch_dim) =
            self.dim(stretch, &format!("the stretch of `{name}`"), e.stretch_span)
        else {
            return;
        };
        // the tension acts along the stretch by virtual work (`δW = -tension δs`): a
        // stretch that is a velocity is a damper written as a spring
        let velocity = Dim::M.checked_div(Dim::S).unwrap_or(Dim::M);
        if stretch_dim.is_compatible(velocity) || stretch_dim.is_compatible(Dim::HZ) {
            self.errors.push(
                Diagnostic::error(format!(
                    "the stretch of `{name}` is a velocity ({stretch_dim}), but a stretch is \
                     a length or an angle that the force acts along; for a force of a \
                     velocity declare a `damper` whose stretch is the length (its `c` \
                     multiplies the stretch's rate, and `force:` may use `stretch_rate`)"
                ))
                .at(e.stretch_span),
            );
            return;
        }
        // a force along a length or a torque about an angle does work in N·m
        let work = Dim::N.checked_mul(Dim::M).unwrap_or(Dim::N);
        let expected = work.checked_div(stretch_dim).unwrap_or(Dim::N);
        let (coefficient, word, rate) = match law {
            ElementLaw::Stiffness(k) => (Some(k), "stiffness", ""),
            ElementLaw::Damping(c) => (Some(c), "damping", " rate"),
            ElementLaw::General => (None, "", ""),
        };
        let graph = &self.sys.graph;
        let Some(found) = self.dim(tension, &format!("the force of `{name}`"), span) else {
            return;
        };
        if found.is_compatible(expected) || graph.as_const(tension).is_some() {
            return;
        }
        let message = match coefficient {
            Some(k) => {
                let k_dim = dimension_with(graph, k, |s| self.dims.get(&s).copied(), &self.fixed).map(|d| d.to_string()).unwrap_or_default();
                format!(
                    "{word} `{}` of `{name}` has unit {k_dim} but the stretch{rate} `{}` is in {stretch_dim}{}: their product must be {expected}",
                    display(graph, k),
                    display(graph, stretch),
                    if rate.is_empty() { "" } else { "/s" },
                )
            }
            None => format!(
                "the force of `{name}` has unit {found} but its stretch `{}` is in {stretch_dim}, so it must be {expected}",
                display(graph, stretch)
            ),
        };
        self.errors.push(Diagnostic::error(message).at(span));
    }
}
