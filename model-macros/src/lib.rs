//! The `model!` procedural macro: a vehicle (or any multibody system) declared as
//! parameters, coordinates, frames, bodies, springs, dampers and loads; `model-dsl`
//! derives its equations of motion.
//!
//! This crate is thin: `model-syntax` parses the macro input and lowers it into the
//! model IR with a span on every declaration and expression, `model-dsl` checks and
//! derives the model and generates its code, and [`expand`] puts the pieces together,
//! mapping every diagnostic back to a compile error (or warning) at the tokens it
//! concerns. Use the macro through `vehicle::model!`: generated code refers to the
//! `vehicle` crate (the example below is compiled in `vehicle`'s documentation).
//!
//! # Example
//!
//! ```rust,ignore
//! vehicle::model! {
//!     /// A four-wheel vehicle: planar motion with body-fixed speeds, heave, pitch and
//!     /// roll of the body on its suspension, and the hop of each wheel.
//!     pub Vehicle {
//!         index corner in [fl, fr, rl, rr];
//!
//!         /// Sprung mass.
//!         param ms: kg = 1500.0;
//!         param ixx: kg*m^2 = 500.0;
//!         param iyy: kg*m^2 = 2500.0;
//!         param izz: kg*m^2 = 2800.0;
//!         param mu[corner]: kg = [40.0, 40.0, 45.0, 45.0];
//!         param x[corner]: m = [1.2, 1.2, -1.5, -1.5];
//!         param y[corner]: m = [0.8, -0.8, 0.8, -0.8];
//!         param ks: N/m = 2.0e4;
//!         param cs: N*s/m = 1.5e3;
//!         param kt: N/m = 2.0e5;
//!         /// Static load of each tyre.
//!         param fz0[corner]: N = [4000.0, 4000.0, 3500.0, 3500.0];
//!         param cy: N/rad = 6.0e4;
//!         param g: m/s^2 = 9.81;
//!
//!         /// Road height under each wheel.
//!         input zr[corner]: m;
//!         input steer: rad;
//!         input fx[corner]: N;
//!         input mz: N*m;
//!
//!         speed vx: m/s;
//!         speed vy: m/s;
//!         speed r: rad/s;
//!         coord xg: m, rate: vx * psi.cos() - vy * psi.sin();
//!         coord yg: m, rate: vx * psi.sin() + vy * psi.cos();
//!         coord psi: rad, rate: r;
//!         coord zs: m;
//!         coord theta: rad;
//!         coord phi: rad;
//!         coord zu[corner]: m;
//!         assume small(theta, phi);
//!
//!         frame vehicle in ground { at: [xg, yg, 0], rotate: [z(psi)] }
//!         frame chassis in vehicle { at: [0, 0, zs], rotate: [x(phi), y(theta)] }
//!         point top[corner] in chassis at [x[corner], y[corner], 0];
//!         point contact[corner] in vehicle at [x[corner], y[corner], zu[corner]];
//!         body sprung in chassis { mass: ms, inertia: [ixx, iyy, izz] }
//!         body wheel[corner] in vehicle { mass: mu[corner], at: [x[corner], y[corner], zu[corner]] }
//!
//!         spring susp[corner] { k: ks, stretch: pos_z(top[corner], vehicle) - zu[corner] }
//!         damper damp[corner] { c: cs, stretch: pos_z(top[corner], vehicle) - zu[corner] }
//!         /// The tyre pushes the wheel up but never pulls it down.
//!         spring tire[corner] {
//!             stretch: zu[corner] - zr[corner],
//!             force: if stretch < 0.0 { kt * stretch } else { 0.0 },
//!         }
//!
//!         let fz[corner] = fz0[corner] + kt * (zr[corner] - zu[corner]);
//!         let delta[corner] = [steer, steer, 0.0, 0.0];
//!         let alpha[corner] = delta[corner] - (vy + x[corner] * r) / vx;
//!         /// Lateral tyre force, saturating at 0.9 times the load.
//!         fn lateral(alpha: rad, fz: N) -> N {
//!             let peak = 0.9 * fz;
//!             peak * (cy * alpha / peak).tanh()
//!         }
//!         force tyre[corner] at contact[corner] in vehicle =
//!             [fx[corner], lateral(alpha[corner], fz[corner]), 0];
//!         torque yaw_moment on vehicle in vehicle = [0, 0, mz];
//!         gravity g;
//!
//!         output lateral_accel = der(vy) + vx * r;
//!         output load[corner] = fz[corner];
//!         output roll = phi;
//!     }
//! }
//! ```
//!
//! # Grammar
//!
//! ```text
//! model     := outer-attr* visibility IDENT '{' item* '}'
//! item      := '///'* ( index | param | input | coord | state | speed | assume | frame | point
//!                     | body | spring | damper | force | torque | gravity | let | fn
//!                     | table | output )
//!
//! index     := 'index' IDENT 'in' '[' IDENT,* ']' ';'
//! param     := 'param'  decl ':' unit '=' value ('in' range)? ';'
//!            | 'param'  decl ':' 'choice' '{' IDENT,+ '}' '=' IDENT ';'
//! range     := number '..' number | number '..' | '..' number     both ends included
//! input     := 'input'  decl ':' unit ';'
//! coord     := 'coord'  decl ':' unit (',' 'rate' ':' expr)? ';'
//! state     := 'state'  decl ':' unit ',' 'rate' ':' expr ';'
//! speed     := 'speed'  decl ':' unit ';'
//! assume    := 'assume' 'small' '(' IDENT,* ')' ';'
//! frame     := 'frame'  decl 'in' ref '{' field,* '}'
//!                  fields: 'at' ':' vec3, 'rotate' ':' '[' rotation,* ']'
//!                      or: 'planar' ':' '[' IDENT, IDENT, IDENT ']',
//!                          'speeds' ':' '[' IDENT, IDENT, IDENT ']'
//!                      or: 'free' ':' '[' IDENT,IDENT,IDENT,IDENT,IDENT,IDENT ']',
//!                          'speeds' ':' '[' IDENT,IDENT,IDENT,IDENT,IDENT,IDENT ']'
//! rotation  := ('x' | 'y' | 'z') '(' expr ')'
//! point     := 'point'  decl 'in' ref 'at' vec3 ';'
//! body      := 'body'   decl 'in' ref '{' field,* '}'
//!                  fields: 'mass' ':' expr, 'at' ':' vec3 (optional),
//!                          'inertia' ':' (vec3 | '[' vec3, vec3, vec3 ']') (optional)
//! spring    := 'spring' decl '{' field,* '}'
//!                  fields: 'stretch' ':' expr, and 'k' ':' expr or 'force' ':' expr
//! damper    := 'damper' decl '{' field,* '}'
//!                  fields: 'stretch' ':' expr, and 'c' ':' expr or 'force' ':' expr
//! force     := 'force'  decl 'at' ref 'in' ref '=' vec3 ';'
//! torque    := 'torque' decl 'on' ref 'in' ref '=' vec3 ';'
//! gravity   := 'gravity' expr ';'
//! let       := 'let' decl '=' value ';'
//! fn        := 'fn' IDENT '(' (IDENT ':' unit),* ')' '->' unit
//!                  '{' ('let' IDENT '=' expr ';')* expr '}'
//! table     := 'table' IDENT '(' (IDENT ':' unit),+ ')' '->' unit '=' method
//!                  '{' axis,+ ',' 'values' ':' values '}'
//! method    := 'linear' | 'pchip' | 'bilinear'
//! axis      := IDENT ':' '[' number,+ ']' '(' end ',' end ')'   one per argument
//! end       := 'hold' | 'linear'            below the first breakpoint, above the last
//! values    := '[' number,+ ']' | '[' ('[' number,+ ']'),+ ']'
//! output    := 'output' decl '=' expr ';'
//!
//! decl      := IDENT ('[' IDENT ']')?       the index names the item's index set
//! ref       := IDENT ('[' IDENT ']')?       the index is an index variable or a member
//! value     := expr | '[' expr,* ']'        one value, or one per member of the set
//! vec3      := '[' expr ',' expr ',' expr ']'
//! unit      := factor (('*' | '/') factor)*
//! factor    := ('1' | IDENT | '(' unit ')') ('^' '-'? INTEGER)?
//! ```
//!
//! A parameter's range is the only table of allowed values: the generated
//! `set_param` (and the CLI, C ABI and FMU through it) refuses a value outside it, NaN
//! and infinity, and the declared value must lie inside it. `lo..hi` includes both ends
//! (`..=` is refused, so that nobody reads `..` as half-open); a parameter without a
//! range takes any finite value. A `choice` parameter (`param law: choice { calspan,
//! dugoff } = calspan;`) holds the index of the chosen name (`0`, `1`, ...): expressions
//! read it as that number (`if law < 0.5 { .. } else { .. }`), and only whole indices of
//! its names are accepted. An indexed coordinate `x[set]` has the speeds `x_dot[set]`
//! (`x_dot[front]` is the state `x_front_dot`).
//!
//! # Frames, points and bodies
//!
//! - A frame names its parent, which must be declared before it (`ground` always
//!   exists); points may be declared anywhere, and a frame's origin may use `pos_*` of a
//!   point of an earlier frame.
//! - `rotate: [z(a), x(b)]` is a body-fixed (intrinsic) sequence applied in the order
//!   written: first about the parent's `z` by `a`, then about the rotated `x` by `b`, so
//!   that `v_parent = R_z(a) R_x(b) v_frame` (after `at`, the origin in parent
//!   coordinates). `rotate: [z(psi), y(theta), x(phi)]` is the yaw–pitch–roll sequence.
//! - A body's `inertia` is about its `at` point (its mass centre), along the axes of the
//!   frame it is declared in: `[ixx, iyy, izz]` are the principal moments when those
//!   axes are principal, `[[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]` the full
//!   tensor (products of inertia with their sign, `ixy = -∫xy dm`).
//!
//! # Frames with body-fixed speeds
//!
//! A frame moves relative to its parent by `at` and `rotate` (expressions of the
//! coordinates; the speeds are the coordinates' rates), or declares coordinates and
//! body-fixed speeds of its own:
//!
//! - `planar: [x, y, yaw], speeds: [vx, vy, yaw_rate]` moves in the parent's x-y plane:
//!   `ẋ = vx cos yaw − vy sin yaw`, `ẏ = vx sin yaw + vy cos yaw`, `yaw' = yaw_rate`.
//! - `free: [x, y, z, roll, pitch, yaw], speeds: [u, v, w, p, q, r]` is a rigid body's
//!   six degrees of freedom, in `ground` only (its speeds are absolute). Axes as ISO 8855
//!   (x forward, y left, z up; roll about x, pitch about y, yaw about z, right-handed).
//!   The coordinates (m, m, m, rad, rad, rad) are the origin in ground and Z-Y-X Euler
//!   angles, `R = Rz(yaw) Ry(pitch) Rx(roll)` (`v_ground = R v_frame`, the same matrix as
//!   `rotate: [z(yaw), y(pitch), x(roll)]`). The speeds (m/s, rad/s) are the origin's
//!   velocity `[u, v, w]` and the angular velocity `[p, q, r]`, both in the frame's own
//!   axes, and the kinematic equations are
//!   `[ẋ, ẏ, ż] = R [u, v, w]`,
//!   `roll' = p + (q sin roll + r cos roll) tan pitch`,
//!   `pitch' = q cos roll − r sin roll`,
//!   `yaw' = (q sin roll + r cos roll) / cos pitch`.
//!   No `assume small` is needed: the rotation is exact. The equations are singular at
//!   `pitch = ±90°` (roll and yaw then turn about one axis): passing near it is fine
//!   (roll and yaw swing quickly), but within 1e-6 rad of it they divide by zero, so a
//!   run that reaches it stops as diverged with the time and the state (pitch
//!   ±1.570796 in it; a fixed-step run stops one step later, naming the last finite
//!   state, with that pitch).
//!   Lagrange's method refuses body-fixed speeds; Kane's derives them.
//!
//! ```rust,ignore
//! vehicle::model! {
//!     /// A torque-free box spinning in 3-D.
//!     pub Box3 {
//!         param m: kg = 3.0;
//!         frame block in ground {
//!             free: [x, y, z, roll, pitch, yaw],
//!             speeds: [u, v, w, p, q, r],
//!         }
//!         body box_body in block {
//!             mass: m,
//!             inertia: [[0.52, -0.11, -0.06], [-0.11, 0.81, -0.09], [-0.06, -0.09, 1.13]],
//!         }
//!     }
//! }
//! ```
//!
//! # Springs, dampers and elements
//!
//! A `spring` or `damper` acts along its scalar `stretch` by virtual work: its tension
//! (positive pulls the stretch shorter) is `k · stretch`, `c · stretch_rate`, or any
//! `force:` expression, which may use the names `stretch` and `stretch_rate`
//! (`d(stretch)/dt` through the kinematics, linear in the speeds) besides the model's
//! names: `force: if stretch < 0.0 { kt * stretch } else { 0.0 }`,
//! `force: damper_curve(stretch_rate)`.
//!
//! # Constraints
//!
//! The language has no constraints: no kinematic loops (a four-bar linkage, a closed
//! suspension linkage), no non-holonomic joints (rolling without slip), no prescribed
//! motion. Every coordinate is independent and every speed free. The usual ways around:
//! - a loop or a joint: a stiff `spring` and `damper` across the cut (a penalty
//!   constraint), or one coordinate for the loop's one degree of freedom with the
//!   linkage's geometry written as `let`s of it (a suspension by its wheel travel and
//!   motion ratio, as the HMMWV's wheel-rate springs are);
//! - rolling: a tire force law of slip (`vel_x`/`vel_y` of the contact point against
//!   the wheel's rolling speed) with a large slip stiffness, not a velocity constraint;
//! - a prescribed motion: an `input` that the road or actuator gives, acting through an
//!   element (a tire spring on the road height), or a frame placed by an input's value
//!   when nothing with mass moves with it.
//!
//! # First-order states
//!
//! A `state` is a state of the model that is not a coordinate: a tire's relaxation, an
//! actuator or steering lag, a driver model, a controller's integral. It has its own
//! rate, any expression in the state's unit per second, which may use the kinematic
//! builtins `pos_*` and `vel_*`, `der` of coordinates, speeds and earlier states, and
//! the state itself:
//!
//! ```text
//! /// Lateral slip with relaxation length sigma: σ dα/dt + |v_x| α = -v_y.
//! state alpha: rad, rate: (-vel_y(contact, wheel) - vel_x(contact, wheel).abs() * alpha) / sigma;
//! /// First-order steering actuator.
//! state delta: rad, rate: (steer - delta) / tau;
//! force tire at contact in wheel = [0.0, cy * alpha, 0.0];
//! ```
//!
//! States come after the coordinates in the state vector (`x = [q, states, u]`) and
//! have `IDX_` constants like them. A state drives forces, torques, outputs and other
//! states; it may not place a frame, point or body or give a mass or inertia (it has no
//! speed, so velocities would miss its rate): that is an error at the item. A
//! coordinate's `rate:` is a kinematic equation `q̇ = W(q) u` of speeds and cannot use
//! `pos_*` or `vel_*` (the geometry's velocities are built from it); a rate that needs
//! them is a `state`.
//!
//! # Tables
//!
//! A `table` is a function given by numbers, called like a `fn`:
//!
//! ```text
//! /// Damper force against stretch rate, rebound positive.
//! table damper_curve(v: m/s) -> N = pchip {
//!     v: [-1.0, -0.3, 0.0, 0.3, 1.0] (linear, linear),
//!     values: [-2400.0, -1200.0, 0.0, 1800.0, 3600.0],
//! }
//! /// Engine torque over speed (rows) and throttle (columns).
//! table engine(w: rad/s, throttle: 1) -> N*m = bilinear {
//!     w: [100.0, 300.0, 500.0] (hold, hold),
//!     throttle: [0.0, 1.0] (hold, hold),
//!     values: [[-20.0, 300.0], [-30.0, 420.0], [-50.0, 380.0]],
//! }
//! damper shock { stretch: zs - zu, force: damper_curve(stretch_rate) }
//! ```
//!
//! - `linear` (one argument) joins the breakpoints by straight lines; `pchip` (one
//!   argument) is the monotone cubic of Fritsch and Carlson as SciPy's
//!   `PchipInterpolator` computes it: C¹, no overshoot between breakpoints, flat where
//!   the data turn (a 2-breakpoint `pchip` table is linear); `bilinear` (two arguments)
//!   is bilinear in each cell, its values one row per breakpoint of the first argument.
//! - Each argument lists its breakpoints, strictly ascending numbers, then what the
//!   table does below the first and above the last: `hold` keeps the end value (slope
//!   0), `linear` continues the end segment with its slope at the end (for `pchip` the
//!   end slope of the cubic, so the curve stays C¹).
//! - A breakpoint belongs to the segment on its right: there the value is continuous
//!   and the derivative is the right segment's (for `linear` ends, the continued end
//!   segment's; for `hold`, 0). The Jacobians are exact: the derivative of a lookup is
//!   the slope of the segment (cell) it is in.
//! - Arguments are checked against their axes' units at each call, and the lookup has
//!   the unit after `->`. Errors: breakpoints not ascending, fewer than 2 per axis, the
//!   wrong number of values, an interpolation with the wrong number of arguments, and a
//!   table that is one segment continued both ways on every axis (a polynomial: write it
//!   as an expression).
//! - The breakpoints are part of the declaration. The values become parameters named
//!   after the table and the grid index, `damper_curve_0` … `damper_curve_4`,
//!   `engine_1_0` (row 1, column 0), with the table's unit and the declared values as
//!   defaults: `set_param` (and the CLI, C ABI and FMU through it) replaces them at run
//!   time, and a name beyond the table's size is refused, so a table keeps its size.
//!   Coefficients of the segments are computed once per parameter set, so a lookup
//!   costs its comparisons (a balanced tree, `log2` of the breakpoints) and one
//!   polynomial.
//!
//! Items ending in `}` may be followed by a `;`. Fields are separated by commas and may
//! come in any order; `at` of a frame and a body defaults to `[0, 0, 0]`, `rotate` to no
//! rotation and `inertia` to none (a point mass). `gravity` is given at most once. Only
//! doc comments may precede an item, and `index`, `assume` and `gravity` take none (the
//! IR has no place for them). Units are kept as written without spaces (`N*s/m`,
//! `kg*m^2`); their names are not checked here.
//!
//! Expressions (`expr`) are Rust expressions restricted to numbers (with or without a
//! unit, below), names, `name[index]`,
//! unary `-`, `+ - * /`, parentheses, calls `f(args)` of the builtins below and of the
//! model's `fn`s, the builtins' methods (the receiver is the first argument: `y.atan2(x)`,
//! `x.powi(n)`), and `if a < b { e1 } else { e2 }` (with `<`, `<=`, `>`, `>=`; `else`
//! required, `else if` allowed). `^` is rejected: in Rust it is XOR and binds weaker
//! than `*`.
//!
//! A number written without a unit (`0.05` in `stretch - 0.05`) adopts the unit of what
//! it is added to, compared with or selected against; in a product it is a plain
//! number. A number may carry its unit in brackets after it, `1500.0 [N]`,
//! `2.0e4 [N/m]`, `9.81 [m/s^2]` (the unit grammar above): it is then checked like a
//! quantity of that unit, so `z - 0.1 [s]` for a length `z` is an error, and a force
//! curve needs no `param newton: N = 1` helper:
//!
//! ```text
//! force preload at nose in ground = [1500.0 [N], 0, 0];
//! output preload_accel = 1500.0 [N] / m;
//! ```
//!
//! A model's `fn`s are inlined where they are called, so the derivation differentiates
//! them exactly; they make libraries of laws. `vehicle::hmmwv` declares the Calspan and
//! Dugoff tires this way, and `vehicle::tire::magic_formula` the Magic Formula (PAC2002
//! and MF 6.1, pure and combined slip `F_x`, `F_y`, `M_z`), whose coefficients are
//! parameters that a `.tir` property file fills at run time (`vehicle::tire::tir`).
//!
//! Builtins ("plain" is a number without unit; radians count as plain):
//!
//! | builtin | method | arguments | units | derivative | meaning |
//! |---|---|---|---|---|---|
//! | `sin` | `.sin()` | 1 | angle or plain → plain | cos(x) | sine |
//! | `cos` | `.cos()` | 1 | angle or plain → plain | -sin(x) | cosine |
//! | `tan` | `.tan()` | 1 | angle or plain → plain | 1 + tan(x)^2 | tangent |
//! | `atan` | `.atan()` | 1 | plain → rad | 1 / (1 + x^2) | arc tangent |
//! | `exp` | `.exp()` | 1 | plain → plain | exp(x) | exponential |
//! | `ln` | `.ln()` | 1 | plain → plain | 1 / x | natural logarithm |
//! | `abs` | `.abs()` | 1 | any → same | sign(x) | absolute value |
//! | `tanh` | `.tanh()` | 1 | plain → plain | 1 - tanh(x)^2 | hyperbolic tangent |
//! | `sign` | `.signum()` | 1 | any → plain | 0 | -1, 0 or 1 (`sign(0) = 0`) |
//! | `sqrt` | `.sqrt()` | 1 | exponents halved (exact) | 1 / (2 sqrt(x)) | square root, the power `x^(1/2)` |
//! | `atan2` | `.atan2()` | 2 | compatible pair → rad | (x dy - y dx) / (x^2 + y^2) | angle of the point `(x, y)`: `atan2(y, x)` |
//! | `min` | `.min()` | 2 | compatible pair → common | one-sided: the smaller one's | the smaller of two values |
//! | `max` | `.max()` | 2 | compatible pair → common | one-sided: the larger one's | the larger of two values |
//! | `pow` | `.powi()`, `.powf()` | 2 | rational exponent scales the unit; else plain | y x^(y-1) (+ x^y ln(x) dy) | power `x^y` |
//! | `der` |  | 1 | unit of `q` per s | the rate's own | `der(q)`: the time derivative of a coordinate or a speed |
//! | `pos_x` |  | 1 or 2 | m | through the kinematics | `(point)` or `(point, frame)`: the `x`, `y` or `z` coordinate (by the suffix) of a point's position in the ground frame or in `frame` |
//! | `pos_y` |  | 1 or 2 | m | through the kinematics | `(point)` or `(point, frame)`: the `x`, `y` or `z` coordinate (by the suffix) of a point's position in the ground frame or in `frame` |
//! | `pos_z` |  | 1 or 2 | m | through the kinematics | `(point)` or `(point, frame)`: the `x`, `y` or `z` coordinate (by the suffix) of a point's position in the ground frame or in `frame` |
//! | `vel_x` |  | 2 | m/s | through the kinematics | `(point, frame)`: the `x`, `y` or `z` component (by the suffix) of a point's velocity relative to the ground, along `frame`'s axes |
//! | `vel_y` |  | 2 | m/s | through the kinematics | `(point, frame)`: the `x`, `y` or `z` component (by the suffix) of a point's velocity relative to the ground, along `frame`'s axes |
//! | `vel_z` |  | 2 | m/s | through the kinematics | `(point, frame)`: the `x`, `y` or `z` component (by the suffix) of a point's velocity relative to the ground, along `frame`'s axes |
//! | `sum` |  | 2 | common unit of the terms | the sum of the terms' | `sum(set, expr)`: `expr` added over the members of an index set |

mod expand;

/// Declares a model; see the crate documentation for the language.
#[proc_macro]
pub fn model(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand::expand_model(input.into()).into()
}

#[cfg(test)]
mod tests {
    /// The crate documentation (the language reference) without its `//!` markers.
    fn reference() -> String {
        include_str!("lib.rs")
            .lines()
            .filter_map(|l| l.strip_prefix("//!"))
            .map(|l| l.strip_prefix(' ').unwrap_or(l))
            .collect::<Vec<_>>()
            .join("\n")
    }

    #[test]
    fn the_reference_lists_every_builtin() {
        let table = model_dsl::builtins::reference_table();
        assert!(
            reference().contains(table.trim_end()),
            "the language reference's table of builtins is stale; it should read:\n{}",
            table
                .lines()
                .map(|l| format!("//! {l}"))
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
}
