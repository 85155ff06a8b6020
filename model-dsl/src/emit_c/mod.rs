//! C99 source of a derived model: a header `<stem>.h` and a source `<stem>.c` printing
//! the same [`Schedules`] the Rust items print ([`crate::generate`]): the same
//! temporaries with the DSL's names, the same lazy `if` blocks, the same invariant cache
//! and the one lowering of powers and reciprocals ([`crate::cse`]). Nothing is lowered
//! or scheduled again here; [`statements`] prints a [`crate::cse::Schedule`] as C.
//!
//! The source needs only `<math.h>`: no allocation, no recursion, no global mutable
//! state (every table is `const`), `extern "C"` guards in the header. For a model
//! `Bicycle` (stem `bicycle`, prefix `bicycle_`, macros `BICYCLE_*`):
//! - sizes `BICYCLE_NX`, `_NU`, `_NY`, `_NP`, the index macros `BICYCLE_IDX_VX`, ...,
//!   the non-zero counts `BICYCLE_JACOBIAN_X_NNZ`, `BICYCLE_JACOBIAN_U_NNZ`;
//! - `BicycleParams` (one `double` per parameter, documented with unit, default and
//!   range), `bicycle_default_params`, the declared ranges `bicycle_param_min`/`_max`
//!   and `bicycle_params_check` (the first refused index, as `ParamInfo::check` refuses);
//! - `BicycleModel` (the parameters and their invariant cache), `bicycle_init` (checks,
//!   then fills the cache: Modelica's bound parameters);
//! - `bicycle_rhs`, `bicycle_jacobian_x`/`_u` (dense row-major) and their values-only
//!   forms `_values` in the order of the compressed-row sparsity
//!   (`bicycle_jacobian_x_row_start`, `bicycle_jacobian_x_columns`), `bicycle_outputs`,
//!   `bicycle_output_jacobian_x`/`_u`, `bicycle_rk4_step` (the stages and order of
//!   operations of the Rust `rk4_step`);
//! - names and units of parameters, states, inputs and outputs as `const` tables.
//!
//! Compiled without contraction of `a * b + c` into fused multiply-adds
//! (`-ffp-contract=off`, the default of `gcc -std=c99`; `#pragma STDC FP_CONTRACT OFF`
//! is in the source for compilers that honour it) and with the platform's `<math.h>`,
//! the functions return bitwise what the generated Rust returns with `std` (which calls
//! the same C library).

mod names;
mod statements;

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write;

use crate::check::output_units;
use crate::cse::Schedule;
use crate::derive::Derivation;
use crate::emitted::{state_names, Schedules};
use crate::expr::{SymId, SymKind};
use crate::generate::{constant_names, identifier};
use crate::print::to_text;

use names::{c_identifier, snake_case};
use statements::{double_literal, statements, Helpers};

/// The C header and source of a model.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CSource {
    /// The file stem, the model's name in snake case (`hmmwv14_published`): the files
    /// are `<stem>.h` and `<stem>.c`, every C name starts with `<stem>_`.
    pub stem: String,
    pub header: String,
    pub source: String,
}

/// The C header and source of model `name`, printed from the schedules of its
/// generated functions.
pub fn c_source(d: &Derivation, schedules: &Schedules, name: &str) -> CSource {
    Files::new(d, schedules, name).write()
}

/// The arguments every generated function takes, and what else a local may not be
/// called.
const ARGUMENTS: &[&str] = &[
    "model",
    "params",
    "invariants",
    "t",
    "x",
    "u",
    "dx",
    "jac",
    "values",
    "y",
    "i",
];

/// Where a symbol's value comes from in a generated function.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Read {
    Param(usize),
    Invariant(usize),
    State(usize),
    Input(usize),
    Time,
}

/// One generated function over a schedule.
struct Function<'s> {
    /// Its name without the prefix.
    name: &'static str,
    /// Its comment: what it computes.
    what: &'static str,
    schedule: &'s Schedule,
    /// The array written and its length (as C text).
    result: &'static str,
    result_len: String,
    /// Where each output goes: `res[...]` index as text.
    target: Box<dyn Fn(usize) -> String + 's>,
    /// Entries written before the outputs (`0.0` for the dense matrices' zeros).
    zeros: Option<usize>,
}

struct Files<'a> {
    d: &'a Derivation,
    s: &'a Schedules,
    name: &'a str,
    stem: String,
    upper: String,
    /// The C name of each symbol: locals, parameter fields, invariant fields.
    locals: BTreeMap<SymId, String>,
    states: Vec<String>,
    inputs: Vec<String>,
    outputs: Vec<String>,
    nx: usize,
    nu: usize,
    ny: usize,
}

impl<'a> Files<'a> {
    fn new(d: &'a Derivation, s: &'a Schedules, name: &'a str) -> Files<'a> {
        let stem = snake_case(name);
        let temporaries: BTreeSet<&str> = [
            &s.invariants,
            &s.rhs,
            &s.jacobian_x,
            &s.jacobian_u,
            &s.outputs,
            &s.output_jacobian_x,
            &s.output_jacobian_u,
        ]
        .iter()
        .flat_map(|s| s.temporaries().iter().map(|t| t.name.as_str()))
        .collect();
        let prefix = format!("{stem}_");
        let taken =
            |n: &str| temporaries.contains(n) || ARGUMENTS.contains(&n) || n.starts_with(&prefix);
        let locals = s
            .graph
            .symbols()
            .map(|(sym, info)| {
                let name = if info.kind == SymKind::Time {
                    "t".to_owned()
                } else {
                    c_identifier(&identifier(&info.name), taken)
                };
                (sym, name)
            })
            .collect();
        Files {
            d,
            s,
            name,
            upper: stem.to_uppercase(),
            stem,
            locals,
            states: state_names(d),
            inputs: d.system.inputs.iter().map(|i| i.name.clone()).collect(),
            outputs: d.system.outputs.iter().map(|o| o.name.clone()).collect(),
            nx: d.state_space.states.len(),
            nu: d.state_space.inputs.len(),
            ny: d.system.outputs.len(),
        }
    }

    fn camel(&self) -> &str {
        self.name
    }

    fn write(&self) -> CSource {
        CSource {
            stem: self.stem.clone(),
            header: self.header(),
            source: self.source(),
        }
    }

    fn read_of(&self, sym: SymId) -> Option<Read> {
        let ss = &self.d.state_space;
        if let Some(i) = ss.states.iter().position(|&s| s == sym) {
            return Some(Read::State(i));
        }
        if let Some(i) = ss.inputs.iter().position(|&s| s == sym) {
            return Some(Read::Input(i));
        }
        if let Some(i) = self
            .d
            .system
            .params
            .iter()
            .position(|p| p.scalar.sym == sym)
        {
            return Some(Read::Param(i));
        }
        match self.s.graph.symbol_info(sym).kind {
            SymKind::Invariant => Some(Read::Invariant(sym.index())),
            SymKind::Time => Some(Read::Time),
            _ => None,
        }
    }

    fn used(&self, schedule: &Schedule) -> Vec<(Read, SymId)> {
        let roots: Vec<_> = schedule.outputs().iter().map(|o| o.root).collect();
        let mut used: Vec<(Read, SymId)> = self
            .s
            .graph
            .free_symbols(&roots)
            .into_iter()
            .filter_map(|sym| self.read_of(sym).map(|r| (r, sym)))
            .collect();
        used.sort();
        used
    }

    /// The invariant symbols, in the order of the cache's fields.
    fn invariant_fields(&self) -> Vec<(String, String)> {
        self.s
            .invariants
            .outputs()
            .iter()
            .map(|o| {
                let sym = self
                    .s
                    .graph
                    .find_symbol(&o.name)
                    .expect("an invariant's output is named as its symbol");
                (self.locals[&sym].clone(), to_text(&self.s.graph, o.root))
            })
            .collect()
    }

    fn header(&self) -> String {
        let (p, up, camel) = (&self.stem, &self.upper, self.camel());
        let d = self.d;
        let mut h = String::new();
        let _ = writeln!(
            h,
            "/* {camel}: C99 source generated by model-dsl {} from the model! declaration of\n * {camel}; regenerate it rather than edit it.{}\n */",
            env!("CARGO_PKG_VERSION"),
            doc_lines(&d.system.doc, " * ")
        );
        let _ = writeln!(h, "#ifndef {up}_H\n#define {up}_H\n");
        let _ = writeln!(h, "#ifdef __cplusplus\nextern \"C\" {{\n#endif\n");
        let np = d.system.params.len();
        let _ = writeln!(h, "/* Sizes. */");
        for (what, name, n) in [
            ("states", "NX", self.nx),
            ("inputs", "NU", self.nu),
            ("outputs", "NY", self.ny),
            ("parameters", "NP", np),
            (
                "non-zero entries of d(dx/dt)/dx",
                "JACOBIAN_X_NNZ",
                self.s.jacobian_x_entries.len(),
            ),
            (
                "non-zero entries of d(dx/dt)/du",
                "JACOBIAN_U_NNZ",
                self.s.jacobian_u_entries.len(),
            ),
        ] {
            let _ = writeln!(h, "#define {up}_{name} {n} /* {what} */");
        }
        for (prefix, what, names) in [
            ("IDX", "state", &self.states),
            ("IN", "input", &self.inputs),
            ("OUT", "output", &self.outputs),
        ] {
            let _ = writeln!(h, "\n/* Index of each {what}. */");
            for (i, c) in constant_names(prefix, names).iter().enumerate() {
                let _ = writeln!(h, "#define {up}_{c} {i} /* {} */", names[i]);
            }
        }
        let _ = writeln!(
            h,
            "\n/* Parameters, in declaration order; {p}_params_check says which values are allowed. */\ntypedef struct {{"
        );
        for param in &d.system.params {
            let range = if !param.choices.is_empty() {
                let choices: Vec<String> = param
                    .choices
                    .iter()
                    .enumerate()
                    .map(|(i, c)| format!("{i} = {c}"))
                    .collect();
                format!("one of {}", choices.join(", "))
            } else if param.min == f64::NEG_INFINITY && param.max == f64::INFINITY {
                "any finite value".to_owned()
            } else {
                format!("in [{}, {}]", param.min, param.max)
            };
            let _ = writeln!(
                h,
                "    /* {}{}[{}], default {}, {range}. */\n    double {};",
                comment(param.scalar.doc.trim()),
                if param.scalar.doc.trim().is_empty() {
                    ""
                } else {
                    " "
                },
                param.scalar.unit,
                param.default,
                self.locals[&param.scalar.sym]
            );
        }
        if np == 0 {
            let _ = writeln!(h, "    double unused; /* the model has no parameters */");
        }
        let _ = writeln!(h, "}} {camel}Params;\n");
        let _ = writeln!(
            h,
            "/* The parameter-only subexpressions of the functions, computed once per parameter\n * set by {p}_init. */\ntypedef struct {{"
        );
        let fields = self.invariant_fields();
        for (field, definition) in &fields {
            let _ = writeln!(h, "    double {field}; /* {} */", comment(definition));
        }
        if fields.is_empty() {
            let _ = writeln!(h, "    double unused; /* the model has no invariants */");
        }
        let _ = writeln!(h, "}} {camel}Invariants;\n");
        let _ = writeln!(
            h,
            "/* A model: its parameters with their invariants, kept together by {p}_init. */\ntypedef struct {{\n    {camel}Params params;\n    {camel}Invariants invariants;\n}} {camel}Model;\n"
        );
        let _ = writeln!(
            h,
            "/* The declared parameter values. */\nextern const {camel}Params {p}_default_params;"
        );
        let _ = writeln!(
            h,
            "/* Smallest and largest allowed value of each parameter (a choice: 0 and the last index). */\nextern const double {p}_param_min[{}];\nextern const double {p}_param_max[{}];",
            np.max(1),
            np.max(1)
        );
        let _ = writeln!(h, "\n/* Names and units (SI), in index order. */");
        for (what, n) in [
            ("param", np),
            ("state", self.nx),
            ("input", self.nu),
            ("output", self.ny),
        ] {
            let _ = writeln!(
                h,
                "extern const char *const {p}_{what}_names[{}];\nextern const char *const {p}_{what}_units[{}];",
                n.max(1),
                n.max(1)
            );
        }
        let _ = writeln!(
            h,
            "\n/* Sparsity of the Jacobians as compressed rows: the non-zero entries of row i are\n * columns[row_start[i]] .. columns[row_start[i + 1] - 1], in the order of the _values\n * functions. */"
        );
        for (what, nnz, rows) in [
            ("x", self.s.jacobian_x_entries.len(), self.nx),
            ("u", self.s.jacobian_u_entries.len(), self.nx),
        ] {
            let _ = writeln!(
                h,
                "extern const int {p}_jacobian_{what}_row_start[{}];\nextern const int {p}_jacobian_{what}_columns[{}];",
                rows + 1,
                nnz.max(1)
            );
        }
        let model = format!("const {camel}Model *model");
        let txu = "double t, const double *x, const double *u";
        let _ = writeln!(
            h,
            "\n/* -1 if every value of params is allowed (finite, inside its range, a choice's\n * index), else the index of the first that is not. */\nint {p}_params_check(const {camel}Params *params);\n\n/* Checks params ({p}_params_check's result), and if every value is allowed, sets\n * model's parameters and fills its invariants; a refused set leaves model unchanged. */\nint {p}_init({camel}Model *model, const {camel}Params *params);\n\n/* The invariants of params. */\nvoid {p}_invariants(const {camel}Params *params, {camel}Invariants *invariants);\n"
        );
        for f in self.functions() {
            let _ = writeln!(
                h,
                "/* {} ({} values). */\nvoid {p}_{}({model}, {txu}, double *{});\n",
                f.what, f.result_len, f.name, f.result
            );
        }
        let _ = writeln!(
            h,
            "/* One RK4 step of length dt from (t, x) with the inputs u held, into x_next (which\n * may be x): the stages and order of operations of the Rust rk4_step. */\nvoid {p}_rk4_step({model}, {txu}, double dt, double *x_next);\n"
        );
        let _ = writeln!(h, "#ifdef __cplusplus\n}}\n#endif\n\n#endif /* {up}_H */");
        h
    }

    fn functions(&self) -> Vec<Function<'a>> {
        let (nx, nu, ny) = (self.nx, self.nu, self.ny);
        let s = self.s;
        let dense = |entries: &'a [(usize, usize)], columns: usize| {
            Box::new(move |k: usize| {
                let (i, j) = entries[k];
                (i * columns + j).to_string()
            }) as Box<dyn Fn(usize) -> String + 'a>
        };
        let compressed = |entries: &'a [(usize, usize)]| {
            let position = compressed_positions(entries);
            Box::new(move |k: usize| position[k].to_string()) as Box<dyn Fn(usize) -> String + 'a>
        };
        let plain = || Box::new(|k: usize| k.to_string()) as Box<dyn Fn(usize) -> String + 'a>;
        let zeros = |entries: &[(usize, usize)], n: usize| (entries.len() < n).then_some(n);
        vec![
            Function {
                name: "rhs",
                what: "The state derivatives dx/dt = f(t, x, u)",
                schedule: &s.rhs,
                result: "dx",
                result_len: format!("{}_NX", self.upper),
                target: plain(),
                zeros: None,
            },
            Function {
                name: "jacobian_x",
                what: "The exact Jacobian d(dx/dt)/dx, dense row-major, every entry written",
                schedule: &s.jacobian_x,
                result: "jac",
                result_len: format!("{0}_NX * {0}_NX", self.upper),
                target: dense(&s.jacobian_x_entries, nx),
                zeros: zeros(&s.jacobian_x_entries, nx * nx),
            },
            Function {
                name: "jacobian_x_values",
                what: "The non-zero entries of d(dx/dt)/dx in the order of its compressed rows",
                schedule: &s.jacobian_x,
                result: "values",
                result_len: format!("{}_JACOBIAN_X_NNZ", self.upper),
                target: compressed(&s.jacobian_x_entries),
                zeros: None,
            },
            Function {
                name: "jacobian_u",
                what: "The exact Jacobian d(dx/dt)/du, dense row-major, every entry written",
                schedule: &s.jacobian_u,
                result: "jac",
                result_len: format!("{0}_NX * {0}_NU", self.upper),
                target: dense(&s.jacobian_u_entries, nu),
                zeros: zeros(&s.jacobian_u_entries, nx * nu),
            },
            Function {
                name: "jacobian_u_values",
                what: "The non-zero entries of d(dx/dt)/du in the order of its compressed rows",
                schedule: &s.jacobian_u,
                result: "values",
                result_len: format!("{}_JACOBIAN_U_NNZ", self.upper),
                target: compressed(&s.jacobian_u_entries),
                zeros: None,
            },
            Function {
                name: "outputs",
                what: "The outputs y = g(t, x, u)",
                schedule: &s.outputs,
                result: "y",
                result_len: format!("{}_NY", self.upper),
                target: plain(),
                zeros: None,
            },
            Function {
                name: "output_jacobian_x",
                what: "The exact output Jacobian dy/dx, dense row-major, every entry written",
                schedule: &s.output_jacobian_x,
                result: "jac",
                result_len: format!("{0}_NY * {0}_NX", self.upper),
                target: dense(&s.output_jacobian_x_entries, nx),
                zeros: zeros(&s.output_jacobian_x_entries, ny * nx),
            },
            Function {
                name: "output_jacobian_u",
                what: "The exact output Jacobian dy/du, dense row-major, every entry written",
                schedule: &s.output_jacobian_u,
                result: "jac",
                result_len: format!("{0}_NY * {0}_NU", self.upper),
                target: dense(&s.output_jacobian_u_entries, nu),
                zeros: zeros(&s.output_jacobian_u_entries, ny * nu),
            },
        ]
    }

    /// `const double name = read;` for each symbol `schedule` reads, parameters read
    /// through `params` (`model->params.`, `params->`).
    fn reads(&self, schedule: &Schedule, params: &str) -> (String, BTreeSet<&'static str>) {
        let mut text = String::new();
        let mut args = BTreeSet::new();
        for (read, sym) in self.used(schedule) {
            let local = &self.locals[&sym];
            let value = match read {
                Read::Param(_) => {
                    args.insert("model");
                    format!("{params}{local}")
                }
                Read::Invariant(_) => {
                    args.insert("model");
                    format!("model->invariants.{local}")
                }
                Read::State(i) => {
                    args.insert("x");
                    format!("x[{i}]")
                }
                Read::Input(i) => {
                    args.insert("u");
                    format!("u[{i}]")
                }
                Read::Time => {
                    args.insert("t");
                    continue;
                }
            };
            let _ = writeln!(text, "    const double {local} = {value};");
        }
        (text, args)
    }

    fn function(&self, f: &Function<'_>, helpers: &mut Helpers) -> String {
        let (p, camel) = (&self.stem, self.camel());
        let (reads, args) = self.reads(f.schedule, "model->params.");
        let mut text = format!(
            "/* {camel} (from its model! declaration, Model::SOURCE): {}; {} temporaries,\n * {}. */\nvoid {p}_{}(const {camel}Model *model, double t, const double *x, const double *u, double *{}) {{\n",
            f.what,
            f.schedule.temporaries().len(),
            f.schedule.costs(),
            f.name,
            f.result
        );
        for arg in ["model", "t", "x", "u"] {
            if !args.contains(arg) {
                let _ = writeln!(text, "    (void){arg};");
            }
        }
        if f.zeros.is_none() && f.schedule.outputs().is_empty() {
            // nothing to write (no outputs, or a matrix with no entries)
            let _ = writeln!(text, "    (void){};", f.result);
        }
        if let Some(n) = f.zeros {
            let _ = writeln!(
                text,
                "    for (int i = 0; i < {n}; ++i) {{\n        {}[i] = 0.0;\n    }}",
                f.result
            );
        }
        text.push_str(&reads);
        let symbol = |s: SymId| self.locals[&s].clone();
        let result = f.result;
        let target = &f.target;
        text.push_str(&statements(
            f.schedule,
            p,
            4,
            symbol,
            |k, _, value| format!("{result}[{}] = {value};", target(k)),
            helpers,
        ));
        text.push_str("}\n\n");
        text
    }

    fn source(&self) -> String {
        let (p, up, camel) = (&self.stem, &self.upper, self.camel());
        let d = self.d;
        let mut helpers = Helpers::new();
        let mut functions = String::new();
        // the invariant cache
        let fields = self.invariant_fields();
        let (reads, _) = self.reads(&self.s.invariants, "params->");
        let _ = writeln!(
            functions,
            "/* The invariants of params ({}). */\nvoid {p}_invariants(const {camel}Params *params, {camel}Invariants *invariants) {{",
            self.s.invariants.op_count()
        );
        if reads.is_empty() {
            let _ = writeln!(functions, "    (void)params;");
        }
        if fields.is_empty() {
            let _ = writeln!(functions, "    invariants->unused = 0.0;");
        }
        functions.push_str(&reads);
        let symbol = |s: SymId| self.locals[&s].clone();
        functions.push_str(&statements(
            &self.s.invariants,
            p,
            4,
            symbol,
            |k, _, value| format!("invariants->{} = {value};", fields[k].0),
            &mut helpers,
        ));
        functions.push_str("}\n\n");
        for f in self.functions() {
            functions.push_str(&self.function(&f, &mut helpers));
        }

        let mut c = String::new();
        let _ = writeln!(
            c,
            "/* {camel}: C99 source generated by model-dsl {} from the model! declaration of\n * {camel}; regenerate it rather than edit it. Needs only <math.h>; no allocation,\n * no recursion, no mutable global state. */\n",
            env!("CARGO_PKG_VERSION")
        );
        let _ = writeln!(c, "#include <math.h>\n\n#include \"{p}.h\"\n");
        let _ = writeln!(
            c,
            "/* a * b + c stays two roundings, as in the generated Rust */\n#ifdef __clang__\n#pragma STDC FP_CONTRACT OFF\n#endif\n"
        );
        // tables
        let np = d.system.params.len();
        let params = &d.system.params;
        let defaults: Vec<String> = params
            .iter()
            .map(|q| format!("    {}, /* {} */", double_literal(q.default), q.scalar.name))
            .collect();
        let _ = writeln!(
            c,
            "const {camel}Params {p}_default_params = {{\n{}\n}};\n",
            if np == 0 {
                "    0.0".to_owned()
            } else {
                defaults.join("\n")
            }
        );
        let bound = |choice_bound: f64, value: f64, q: &crate::mechanics::Parameter| {
            if q.choices.is_empty() {
                double_literal(value)
            } else {
                double_literal(choice_bound)
            }
        };
        let mins: Vec<String> = params.iter().map(|q| bound(0.0, q.min, q)).collect();
        let maxs: Vec<String> = params
            .iter()
            .map(|q| bound(q.choices.len() as f64 - 1.0, q.max, q))
            .collect();
        let _ = writeln!(
            c,
            "const double {p}_param_min[{}] = {};",
            np.max(1),
            initializer(&mins, "0.0")
        );
        let _ = writeln!(
            c,
            "const double {p}_param_max[{}] = {};\n",
            np.max(1),
            initializer(&maxs, "0.0")
        );
        let units_of = |v: &[String]| v.iter().map(|s| c_string(s)).collect::<Vec<_>>();
        let param_names: Vec<String> = params.iter().map(|q| q.scalar.name.clone()).collect();
        let param_units: Vec<String> = params.iter().map(|q| q.scalar.unit.clone()).collect();
        let state_units: Vec<String> = d
            .system
            .coords
            .iter()
            .map(|q| q.scalar.unit.clone())
            .chain(d.system.speeds.iter().map(|s| s.scalar.unit.clone()))
            .collect();
        let input_units: Vec<String> = d.system.inputs.iter().map(|i| i.unit.clone()).collect();
        for (what, names, units) in [
            ("param", &param_names, &param_units),
            ("state", &self.states, &state_units),
            ("input", &self.inputs, &input_units),
            ("output", &self.outputs, &output_units(&d.system)),
        ] {
            let n = names.len().max(1);
            let _ = writeln!(
                c,
                "const char *const {p}_{what}_names[{n}] = {};\nconst char *const {p}_{what}_units[{n}] = {};",
                initializer(&units_of(names), "0"),
                initializer(&units_of(units), "0")
            );
        }
        for (what, entries) in [
            ("x", &self.s.jacobian_x_entries),
            ("u", &self.s.jacobian_u_entries),
        ] {
            let mut sorted = entries.clone();
            sorted.sort();
            let mut starts = vec![0usize; self.nx + 1];
            for &(i, _) in &sorted {
                starts[i + 1] += 1;
            }
            for i in 0..self.nx {
                starts[i + 1] += starts[i];
            }
            let starts: Vec<String> = starts.iter().map(usize::to_string).collect();
            let columns: Vec<String> = sorted.iter().map(|&(_, j)| j.to_string()).collect();
            let _ = writeln!(
                c,
                "\nconst int {p}_jacobian_{what}_row_start[{}] = {};\nconst int {p}_jacobian_{what}_columns[{}] = {};",
                self.nx + 1,
                initializer(&starts, "0"),
                columns.len().max(1),
                initializer(&columns, "0")
            );
        }
        c.push('\n');
        c.push_str(&self.helper_definitions(&helpers));
        // checks and init
        let _ = writeln!(c, "int {p}_params_check(const {camel}Params *params) {{");
        for (i, q) in params.iter().enumerate() {
            let v = format!("params->{}", self.locals[&q.scalar.sym]);
            let allowed = if q.choices.is_empty() {
                format!("isfinite({v}) && {v} >= {p}_param_min[{i}] && {v} <= {p}_param_max[{i}]")
            } else {
                format!(
                    "isfinite({v}) && {v} >= 0.0 && {v} == floor({v}) && {v} < {}",
                    double_literal(q.choices.len() as f64)
                )
            };
            let _ = writeln!(c, "    if (!({allowed})) {{\n        return {i};\n    }}");
        }
        if np == 0 {
            let _ = writeln!(c, "    (void)params;");
        }
        let _ = writeln!(c, "    return -1;\n}}\n");
        let _ = writeln!(
            c,
            "int {p}_init({camel}Model *model, const {camel}Params *params) {{\n    const int refused = {p}_params_check(params);\n    if (refused >= 0) {{\n        return refused;\n    }}\n    model->params = *params;\n    {p}_invariants(params, &model->invariants);\n    return -1;\n}}\n"
        );
        c.push_str(&functions);
        let _ = writeln!(
            c,
            "void {p}_rk4_step(const {camel}Model *model, double t, const double *x, const double *u, double dt, double *x_next) {{
    double k1[{up}_NX], k2[{up}_NX], k3[{up}_NX], k4[{up}_NX], stage[{up}_NX];
    const double half = 0.5 * dt;
    {p}_rhs(model, t, x, u, k1);
    for (int i = 0; i < {up}_NX; ++i) {{
        stage[i] = x[i] + k1[i] * half;
    }}
    {p}_rhs(model, t + half, stage, u, k2);
    for (int i = 0; i < {up}_NX; ++i) {{
        stage[i] = x[i] + k2[i] * half;
    }}
    {p}_rhs(model, t + half, stage, u, k3);
    for (int i = 0; i < {up}_NX; ++i) {{
        stage[i] = x[i] + k3[i] * dt;
    }}
    {p}_rhs(model, t + dt, stage, u, k4);
    for (int i = 0; i < {up}_NX; ++i) {{
        x_next[i] = x[i] + (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * (dt / 6.0);
    }}
}}"
        );
        c
    }

    /// The `static` functions the bodies call, each as the Rust code computes it.
    fn helper_definitions(&self, helpers: &Helpers) -> String {
        let p = &self.stem;
        let mut text = String::new();
        for &helper in helpers {
            let definition = match helper {
                "sign" => format!(
                    "/* -1, 0 or 1 (NaN for NaN), as vehicle::math::sign */\nstatic double {p}_sign(double x) {{\n    return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : x * 0.0;\n}}"
                ),
                "min" => format!(
                    "/* the smaller value, the other one when one is NaN, as f64::min */\nstatic double {p}_min(double a, double b) {{\n    return (a < b || isnan(b)) ? a : b;\n}}"
                ),
                "max" => format!(
                    "/* the larger value, the other one when one is NaN, as f64::max */\nstatic double {p}_max(double a, double b) {{\n    return (a > b || isnan(b)) ? a : b;\n}}"
                ),
                "powi" => format!(
                    "/* x^n by binary powering, the reciprocal last, as f64::powi (LLVM's powi) */\nstatic double {p}_powi(double x, int n) {{\n    unsigned int m = n < 0 ? 0u - (unsigned int)n : (unsigned int)n;\n    double r = 1.0;\n    double square = x;\n    while (m != 0u) {{\n        if (m & 1u) {{\n            r = r * square;\n        }}\n        m >>= 1;\n        if (m != 0u) {{\n            square = square * square;\n        }}\n    }}\n    return n < 0 ? 1.0 / r : r;\n}}"
                ),
                other => unreachable!("no helper {other}"),
            };
            let _ = writeln!(text, "{definition}\n");
        }
        text
    }
}

/// For each entry of a row-major list (in the schedule's order), its position in the
/// compressed rows (sorted by row, then column).
fn compressed_positions(entries: &[(usize, usize)]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..entries.len()).collect();
    order.sort_by_key(|&k| entries[k]);
    let mut position = vec![0; entries.len()];
    for (rank, &k) in order.iter().enumerate() {
        position[k] = rank;
    }
    position
}

/// `{ a, b, c }`, or `{ empty }` for no items (C arrays have at least one element).
fn initializer(items: &[String], empty: &str) -> String {
    if items.is_empty() {
        format!("{{ {empty} }}")
    } else {
        format!("{{ {} }}", items.join(", "))
    }
}

/// `text` as a C string literal.
fn c_string(text: &str) -> String {
    let mut res = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => res.push_str("\\\""),
            '\\' => res.push_str("\\\\"),
            '\n' => res.push_str("\\n"),
            c if (c as u32) < 0x20 => {
                let _ = write!(res, "\\{:03o}", c as u32);
            }
            c => res.push(c),
        }
    }
    res.push('"');
    res
}

/// `text` safe inside a C comment.
fn comment(text: &str) -> String {
    text.replace("*/", "* /")
        .replace("/*", "/ *")
        .replace('\n', " ")
}

/// Each line of a doc comment prefixed, on lines of their own after the first.
fn doc_lines(doc: &str, prefix: &str) -> String {
    let doc = doc.trim();
    if doc.is_empty() {
        return String::new();
    }
    doc.lines()
        .map(|l| {
            format!("\n{prefix}{}", comment(l.trim()))
                .trim_end()
                .to_owned()
        })
        .collect()
}
