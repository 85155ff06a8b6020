//! The Rust items of a derived model: a params struct, index constants, names and
//! units, the derived equations as Markdown/LaTeX constants, and an `impl Model` whose
//! `rhs`, Jacobians and outputs are straight-line schedules.
//!
//! This is the last stage of the pipeline and the whole of what `model!` emits; it is
//! an ordinary function so that its output can be snapshot-tested without the macro.
//! Items refer to the runtime crate through [`Runtime::path`] (`::vehicle`), which
//! provides `Model`, `nalgebra`, `math` (elementary functions without `std`) and the
//! `model_params!` helper (adds serde derives when its `std` feature is on).
//! Output is deterministic: same derivation, byte-identical tokens.

use std::collections::{BTreeMap, BTreeSet};

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use crate::check::output_units;
use crate::codegen::{emit, float_literal};
use crate::cse::Schedule;
use crate::derive::Derivation;
use crate::emitted::{state_names, Schedules};
use crate::expr::{ExprId, SymId, SymKind};
use crate::mechanics::Parameter;
use crate::print::{named_subexpressions, to_latex, to_markdown, to_text, Equation};

pub use crate::emitted::{emitted, figures, Emitted, Figures, FunctionCounts, FunctionRoots};

/// Where the generated code finds its runtime support.
#[derive(Clone, Debug)]
pub struct Runtime {
    /// Path of the runtime crate, e.g. `::vehicle`.
    pub path: TokenStream,
}

/// What the generated items are called and documented with.
#[derive(Clone, Debug)]
pub struct Surface {
    /// The model struct's name.
    pub ident: Ident,
    /// Its visibility (`pub`).
    pub vis: TokenStream,
    /// Its attributes (doc comments of the model).
    pub attrs: TokenStream,
    /// The declaration as text, kept as `Model::SOURCE`.
    pub source: String,
}

/// The items of a derived model.
pub fn model_items(d: &Derivation, surface: &Surface, runtime: &Runtime) -> TokenStream {
    Generator::new(d, surface, runtime).items()
}

fn state_docs(d: &Derivation) -> Vec<String> {
    d.system
        .coords
        .iter()
        .map(|c| c.scalar.doc.trim().to_owned())
        .chain(
            d.system
                .speeds
                .iter()
                .map(|s| s.scalar.doc.trim().to_owned()),
        )
        .collect()
}

fn state_units(d: &Derivation) -> Vec<String> {
    d.system
        .coords
        .iter()
        .map(|c| c.scalar.unit.clone())
        .chain(d.system.speeds.iter().map(|s| s.scalar.unit.clone()))
        .collect()
}

/// `IDX_ZS_DOT`-style constant names, made unique when two names differ only in case.
pub(crate) fn constant_names(prefix: &str, names: &[String]) -> Vec<Ident> {
    let mut seen = BTreeSet::new();
    names
        .iter()
        .enumerate()
        .map(|(i, n)| {
            let mut name = format!("{prefix}_{}", n.to_uppercase());
            if !seen.insert(name.clone()) {
                name = format!("{name}_{i}");
                seen.insert(name.clone());
            }
            Ident::new(&name, Span::call_site())
        })
        .collect()
}

fn string_array(items: &[String]) -> TokenStream {
    let literals = items.iter().map(|s| Literal::string(s));
    quote! { [#(#literals),*] }
}

struct Generator<'a> {
    d: &'a Derivation,
    surface: &'a Surface,
    runtime: &'a Runtime,
    schedules: Schedules,
    /// Local variable name of each symbol read by generated code.
    locals: BTreeMap<SymId, Ident>,
    n_states: usize,
    n_inputs: usize,
    n_outputs: usize,
}

impl<'a> Generator<'a> {
    fn new(d: &'a Derivation, surface: &'a Surface, runtime: &'a Runtime) -> Generator<'a> {
        let schedules = Schedules::new(d);
        let temporaries: BTreeSet<&str> = [
            &schedules.invariants,
            &schedules.rhs,
            &schedules.jacobian_x,
            &schedules.jacobian_u,
            &schedules.outputs,
            &schedules.output_jacobian_x,
            &schedules.output_jacobian_u,
            &schedules.jacobian_p,
            &schedules.output_jacobian_p,
        ]
        .iter()
        .flat_map(|s| s.temporaries().iter().map(|t| t.name.as_str()))
        .collect();
        let reserved = ["p", "x", "u", "t", "res", "values", "jac", "self"];
        let locals = schedules
            .graph
            .symbols()
            .map(|(sym, info)| {
                let clash = temporaries.contains(info.name.as_str())
                    || reserved.contains(&info.name.as_str());
                let name = if info.kind == SymKind::Time {
                    "t".to_owned()
                } else if clash {
                    format!("{}_", info.name)
                } else {
                    info.name.clone()
                };
                (sym, Ident::new(&identifier(&name), Span::call_site()))
            })
            .collect();
        Generator {
            d,
            surface,
            runtime,
            n_states: d.state_space.states.len(),
            n_inputs: d.state_space.inputs.len(),
            n_outputs: d.system.outputs.len(),
            schedules,
            locals,
        }
    }

    fn items(&self) -> TokenStream {
        let params = self.params_struct();
        let model = self.model_struct();
        let invariants = self.invariants_struct();
        let inherent = self.inherent_impl();
        let model_impl = self.model_impl();
        quote! { #params #model #invariants #inherent #model_impl }
    }

    fn params_ident(&self) -> Ident {
        format_ident!("{}Params", self.surface.ident)
    }

    fn params_struct(&self) -> TokenStream {
        let rt = &self.runtime.path;
        let vis = &self.surface.vis;
        let name = self.params_ident();
        let model = &self.surface.ident;
        let doc = format!(" Parameters of [`{model}`], one field per `param` of the model; `Default` gives the declared values.");
        let fields = self.d.system.params.iter().map(|p| {
            let field = Ident::new(&p.scalar.name, Span::call_site());
            let doc = field_doc(&p.scalar.doc, &p.scalar.unit, p.default);
            quote! { #[doc = #doc] pub #field: f64 }
        });
        let defaults = self.d.system.params.iter().map(|p| {
            let field = Ident::new(&p.scalar.name, Span::call_site());
            let value = float_literal(p.default);
            quote! { #field: #value }
        });
        let names: Vec<String> = self
            .d
            .system
            .params
            .iter()
            .map(|p| p.scalar.name.clone())
            .collect();
        let n_params = Literal::usize_unsuffixed(names.len());
        let getters = names.iter().map(|n| {
            let field = Ident::new(n, Span::call_site());
            quote! { #n => Some(self.#field) }
        });
        let setters = names.iter().enumerate().map(|(i, n)| {
            let field = Ident::new(n, Span::call_site());
            let i = Literal::usize_unsuffixed(i);
            quote! { #n => { Self::TABLE[#i].check(value)?; self.#field = value; Ok(()) } }
        });
        let table = self.d.system.params.iter().map(|p| self.param_info(p));
        let values = names.iter().map(|n| Ident::new(n, Span::call_site()));
        let name_array = string_array(&names);
        let units = string_array(
            &self
                .d
                .system
                .params
                .iter()
                .map(|p| p.scalar.unit.clone())
                .collect::<Vec<_>>(),
        );
        let docs = string_array(
            &self
                .d
                .system
                .params
                .iter()
                .map(|p| p.scalar.doc.trim().to_owned())
                .collect::<Vec<_>>(),
        );
        quote! {
            #rt::model_params! {
                #[doc = #doc]
                #[allow(non_snake_case)]
                #vis struct #name { #(#fields,)* }
            }

            impl ::core::default::Default for #name {
                fn default() -> Self {
                    Self { #(#defaults,)* }
                }
            }

            #[allow(non_snake_case)]
            impl #name {
                /// Names of the parameters, in declaration order.
                pub const NAMES: [&'static str; #n_params] = #name_array;
                /// Units of the parameters, in declaration order.
                pub const UNITS: [&'static str; #n_params] = #units;
                /// Doc comments of the parameters (meaning and source), in declaration order.
                pub const DOCS: [&'static str; #n_params] = #docs;
                /// The parameter table: names, units, docs, defaults, allowed ranges and
                /// choices, in declaration order; [`Self::set`] checks values against it.
                pub const TABLE: &'static [#rt::meta::ParamInfo] = &[#(#table),*];

                /// The value of parameter `name`, if the model has it.
                pub fn get(&self, name: &str) -> ::core::option::Option<f64> {
                    match name {
                        #(#getters,)*
                        _ => None,
                    }
                }

                /// Sets parameter `name` if [`Self::TABLE`] allows `value`; otherwise
                /// nothing changes and the error says why.
                pub fn set(&mut self, name: &str, value: f64) -> ::core::result::Result<(), #rt::meta::ParamError> {
                    match name {
                        #(#setters,)*
                        _ => Err(#rt::meta::ParamError::Unknown),
                    }
                }

                /// `Ok` if every value is allowed by [`Self::TABLE`]; otherwise the first
                /// refusal, in declaration order.
                pub fn check(&self) -> ::core::result::Result<(), #rt::meta::ParamError> {
                    let values = self.values();
                    for (info, &value) in Self::TABLE.iter().zip(values.iter()) {
                        info.check(value)?;
                    }
                    Ok(())
                }

                /// All values, in the order of [`Self::NAMES`].
                pub fn values(&self) -> [f64; #n_params] {
                    [#(self.#values),*]
                }
            }
        }
    }

    /// The parameter table's row of `p` (`vehicle::meta::ParamInfo`).
    fn param_info(&self, p: &Parameter) -> TokenStream {
        let rt = &self.runtime.path;
        let name = &p.scalar.name;
        let unit = &p.scalar.unit;
        let doc = p.scalar.doc.trim();
        let default = float_literal(p.default);
        let range = if p.min == f64::NEG_INFINITY && p.max == f64::INFINITY {
            quote! { #rt::meta::Range::FINITE }
        } else {
            let (min, max) = (float_literal(p.min), float_literal(p.max));
            quote! { #rt::meta::Range { min: #min, max: #max } }
        };
        let choices = p.choices.iter().map(|c| Literal::string(c));
        quote! {
            #rt::meta::ParamInfo {
                name: #name,
                unit: #unit,
                doc: #doc,
                default: #default,
                range: #range,
                choices: &[#(#choices),*],
            }
        }
    }

    fn invariants_ident(&self) -> Ident {
        format_ident!("{}Invariants", self.surface.ident)
    }

    fn model_struct(&self) -> TokenStream {
        let attrs = &self.surface.attrs;
        let vis = &self.surface.vis;
        let name = &self.surface.ident;
        let params = self.params_ident();
        let invariants = self.invariants_ident();
        quote! {
            #attrs
            #[derive(Clone, Debug, PartialEq)]
            #vis struct #name {
                /// The parameters the model is evaluated with.
                params: #params,
                /// The parameter-only subexpressions of `params`, kept current by `new`,
                /// `set_params`, `update_params` and `set_param`.
                invariants: #invariants,
            }

            impl ::core::default::Default for #name {
                /// The model with the declared parameter values.
                fn default() -> Self {
                    Self::new(::core::default::Default::default())
                }
            }
        }
    }

    /// The cache of parameter-only subexpressions: a struct with one field per
    /// invariant symbol and the function computing them from the parameters.
    fn invariants_struct(&self) -> TokenStream {
        let name = self.invariants_ident();
        let model = &self.surface.ident;
        let params = self.params_ident();
        let schedule = &self.schedules.invariants;
        let fields: Vec<Ident> = schedule
            .outputs()
            .iter()
            .map(|o| {
                let sym = self.schedules.graph.find_symbol(&o.name);
                self.locals[&sym.expect("an invariant's output is named as its symbol")].clone()
            })
            .collect();
        let doc = format!(
            " The parameter-only subexpressions of [`{model}`]'s functions, computed once per parameter set: {}.",
            schedule.op_count()
        );
        let definitions = schedule
            .outputs()
            .iter()
            .map(|o| format!(" `{}`", to_text(&self.schedules.graph, o.root)));
        let body = self.body_reading(schedule, &quote! { params }, |i, value| {
            let field = &fields[i];
            quote! { let #field: f64 = #value; }
        });
        quote! {
            #[doc = #doc]
            #[derive(Clone, Debug, PartialEq)]
            #[allow(non_snake_case)]
            struct #name {
                #(#[doc = #definitions] #fields: f64,)*
            }

            #[allow(non_snake_case, unused_parens, unused_variables, clippy::all)]
            impl #name {
                /// The invariants of `params`.
                fn of(params: &#params) -> Self {
                    #body
                    Self { #(#fields),* }
                }
            }
        }
    }

    fn inherent_impl(&self) -> TokenStream {
        let rt = &self.runtime.path;
        let name = &self.surface.ident;
        let params = self.params_ident();
        let invariants = self.invariants_ident();
        let states = state_names(self.d);
        let state_consts = constant_names("IDX", &states);
        let state_docs = states
            .iter()
            .map(|s| format!(" Index of state `{s}` in the state vector."));
        let state_index = (0..states.len()).map(Literal::usize_unsuffixed);
        let inputs: Vec<String> = self
            .d
            .system
            .inputs
            .iter()
            .map(|i| i.name.clone())
            .collect();
        let input_consts = constant_names("IN", &inputs);
        let input_docs = inputs
            .iter()
            .map(|s| format!(" Index of input `{s}` in the input vector."));
        let input_index = (0..inputs.len()).map(Literal::usize_unsuffixed);
        let outputs: Vec<String> = self
            .d
            .system
            .outputs
            .iter()
            .map(|o| o.name.clone())
            .collect();
        let output_consts = constant_names("OUT", &outputs);
        let output_docs = outputs
            .iter()
            .map(|s| format!(" Index of output `{s}` in the output vector."));
        let output_index = (0..outputs.len()).map(Literal::usize_unsuffixed);
        let groups: TokenStream = [
            ("IDX", "state", &states),
            ("IN", "input", &inputs),
            ("OUT", "output", &outputs),
        ]
        .into_iter()
        .flat_map(|(prefix, what, names)| {
            index_groups(&self.d.system.index_sets, names)
                .into_iter()
                .map(move |(base, set, indices)| {
                    let ident = format_ident!("{prefix}_{}", identifier(&base).to_uppercase());
                    let doc = format!(
                        " Indices of the {what}s `{base}[{set}]`, in the order of `{set}`."
                    );
                    let n = Literal::usize_unsuffixed(indices.len());
                    let indices = indices.into_iter().map(Literal::usize_unsuffixed);
                    quote! { #[doc = #doc] pub const #ident: [usize; #n] = [#(#indices),*]; }
                })
        })
        .collect();
        let (nx, nu, ny) = self.sizes();
        let (markdown, latex) = self.equation_texts();
        let model_doc = self.d.system.doc.trim();
        let figures = format!(
            "parameter invariants (once per parameter set): {}\nrhs: {}\njacobian_x: {}\njacobian_u: {}\noutputs: {}",
            self.schedules.invariants.op_count(),
            self.schedules.rhs.costs(),
            self.schedules.jacobian_x.costs(),
            self.schedules.jacobian_u.costs(),
            self.schedules.outputs.costs()
        );
        quote! {
            impl #name {
                /// Number of states.
                pub const NX: usize = #nx;
                /// Number of inputs.
                pub const NU: usize = #nu;
                /// Number of outputs.
                pub const NY: usize = #ny;
                #(#[doc = #state_docs] pub const #state_consts: usize = #state_index;)*
                #(#[doc = #input_docs] pub const #input_consts: usize = #input_index;)*
                #(#[doc = #output_docs] pub const #output_consts: usize = #output_index;)*
                #groups
                /// The model's documentation as declared (its doc comment).
                pub const DOC: &'static str = #model_doc;
                /// The derived equations of motion `M(q) u̇ = F`, one per speed, as Markdown
                /// with LaTeX blocks.
                pub const EQUATIONS_MARKDOWN: &'static str = #markdown;
                /// The derived equations of motion as LaTeX, one `align` row per speed.
                pub const EQUATIONS_LATEX: &'static str = #latex;
                /// Operation counts of the generated functions after common-subexpression
                /// elimination: the operations written, and where the code branches, how
                /// many every call performs and how many the most expensive call does.
                pub const OPERATION_COUNTS: &'static str = #figures;

                /// The model with the given parameters.
                pub fn new(params: #params) -> Self {
                    let invariants = #invariants::of(&params);
                    Self { params, invariants }
                }

                /// The parameters in use.
                pub fn params(&self) -> &#params {
                    &self.params
                }

                /// Replaces the parameters.
                pub fn set_params(&mut self, params: #params) {
                    *self = Self::new(params);
                }

                /// Changes the parameters in place, e.g. `model.update_params(|p| p.m = 2.0)`.
                pub fn update_params(&mut self, change: impl ::core::ops::FnOnce(&mut #params)) {
                    change(&mut self.params);
                    self.invariants = #invariants::of(&self.params);
                }

                /// Sets parameter `name` if its row of the parameter table allows `value`
                /// (finite, inside its range, one of its choices); otherwise nothing
                /// changes and the error names the parameter and what it allows.
                pub fn set_param(&mut self, name: &str, value: f64) -> ::core::result::Result<(), #rt::meta::ParamError> {
                    self.params.set(name, value)?;
                    self.invariants = #invariants::of(&self.params);
                    Ok(())
                }
            }
        }
    }

    /// The derived equations `Σ_s M_rs u̇_s = F_r`, one per speed `u_r`, as Markdown
    /// (bold label, display block) and as LaTeX `align` rows, each after the
    /// definitions of the model's `let`s and `fn` results they read
    /// ([`named_subexpressions`]).
    fn equation_texts(&self) -> (String, String) {
        let sys = &self.d.system;
        let eq = &self.d.equations;
        let mut graph = sys.graph.clone();
        let mut sides = Vec::new();
        for (r, _) in sys.speeds.iter().enumerate() {
            let terms: Vec<ExprId> = sys
                .speeds
                .iter()
                .enumerate()
                .map(|(s, other)| {
                    let rate = graph.sym(other.rate_sym);
                    graph.mul2(eq.mass_matrix[r][s], rate)
                })
                .collect();
            let lhs = graph.add(&terms);
            sides.extend([lhs, eq.forcing[r]]);
        }
        let (sides, definitions) = named_subexpressions(&mut graph, &sides, &sys.names);
        let mut labels: Vec<String> = definitions
            .iter()
            .map(|(name, _)| format!("`{name}`"))
            .collect();
        let mut rows: Vec<(ExprId, ExprId)> = definitions
            .iter()
            .map(|(name, value)| {
                let sym = graph.find_symbol(name).expect("a definition's symbol");
                (graph.sym(sym), *value)
            })
            .collect();
        for (speed, pair) in sys.speeds.iter().zip(sides.chunks(2)) {
            labels.push(format!("equation of `{}`", speed.scalar.name));
            rows.push((pair[0], pair[1]));
        }
        let equations: Vec<Equation<'_>> = labels
            .iter()
            .zip(&rows)
            .map(|(label, &(lhs, rhs))| Equation { label, lhs, rhs })
            .collect();
        let markdown = to_markdown(&graph, &equations);
        let latex_rows: Vec<String> = rows
            .iter()
            .map(|&(lhs, rhs)| format!("{} &= {}", to_latex(&graph, lhs), to_latex(&graph, rhs)))
            .collect();
        let latex = format!(
            "\\begin{{align}}\n{}\n\\end{{align}}",
            latex_rows.join(" \\\\\n")
        );
        (markdown, latex)
    }

    fn model_impl(&self) -> TokenStream {
        let rt = &self.runtime.path;
        let name = &self.surface.ident;
        let model_name = name.to_string();
        let doc_of = |what: &str, s: &Schedule| {
            format!(
                " {what} of [`{model_name}`]: {} temporaries, {}.",
                s.temporaries().len(),
                s.costs()
            )
        };
        let params = self.params_ident();
        let (nx, nu, ny) = self.sizes();
        let source = &self.surface.source;
        let state_names = string_array(&state_names(self.d));
        let state_units = string_array(&state_units(self.d));
        let input_names = string_array(
            &self
                .d
                .system
                .inputs
                .iter()
                .map(|i| i.name.clone())
                .collect::<Vec<_>>(),
        );
        let input_units = string_array(
            &self
                .d
                .system
                .inputs
                .iter()
                .map(|i| i.unit.clone())
                .collect::<Vec<_>>(),
        );
        let output_names = string_array(
            &self
                .d
                .system
                .outputs
                .iter()
                .map(|o| o.name.clone())
                .collect::<Vec<_>>(),
        );
        let state_docs = string_array(&state_docs(self.d));
        let input_docs = string_array(
            &self
                .d
                .system
                .inputs
                .iter()
                .map(|i| i.doc.trim().to_owned())
                .collect::<Vec<_>>(),
        );
        let output_units = string_array(&output_units(&self.d.system));
        let output_docs = string_array(
            &self
                .d
                .system
                .outputs
                .iter()
                .map(|o| o.doc.trim().to_owned())
                .collect::<Vec<_>>(),
        );
        let generator_version = env!("CARGO_PKG_VERSION");
        let sparsity_of = |entries: &[(usize, usize)]| -> Vec<TokenStream> {
            entries.iter().map(|&(i, j)| matrix_index(i, j)).collect()
        };
        let sparsity = sparsity_of(&self.schedules.jacobian_x_entries);
        let sparsity_u = sparsity_of(&self.schedules.jacobian_u_entries);
        let sparsity_yx = sparsity_of(&self.schedules.output_jacobian_x_entries);
        let sparsity_yu = sparsity_of(&self.schedules.output_jacobian_u_entries);
        let sparsity_p = sparsity_of(&self.schedules.jacobian_p_entries);
        let sparsity_yp = sparsity_of(&self.schedules.output_jacobian_p_entries);
        let n_params = self.d.system.params.len();
        // a row-major slice of `columns` columns
        fn slice_entry(
            entries: &[(usize, usize)],
            columns: usize,
        ) -> impl Fn(usize, TokenStream) -> TokenStream + '_ {
            move |k, value| {
                let (i, j) = entries[k];
                let index = Literal::usize_unsuffixed(i * columns + j);
                quote! { res[#index] = #value; }
            }
        }
        let jacobian_p = self.function_body(
            &self.schedules.jacobian_p,
            slice_entry(&self.schedules.jacobian_p_entries, n_params),
        );
        let output_jacobian_p = self.function_body(
            &self.schedules.output_jacobian_p,
            slice_entry(&self.schedules.output_jacobian_p_entries, n_params),
        );
        let (t_jp, x_jp, u_jp) = self.argument_names(&self.schedules.jacobian_p);
        let (t_yp, x_yp, u_yp) = self.argument_names(&self.schedules.output_jacobian_p);
        let jp_doc = doc_of(
            "Exact parameter sensitivities `∂f/∂p`",
            &self.schedules.jacobian_p,
        );
        let yp_doc = doc_of(
            "Exact output sensitivities `∂g/∂p`",
            &self.schedules.output_jacobian_p,
        );
        let jp_len = Literal::usize_unsuffixed(self.n_states * n_params);
        let yp_len = Literal::usize_unsuffixed(self.n_outputs * n_params);
        let vector = quote! { #rt::nalgebra::SVector };
        let matrix = quote! { #rt::nalgebra::SMatrix };
        // Every function's body is written into its `_into` form, which the by-value
        // function wraps; `jacobian_x`'s schedule is written into `jacobian_x_values`,
        // with the entries stored in the pattern's order, and the dense forms scatter it.
        let vector_entry = |i: usize, value: TokenStream| {
            let i = Literal::usize_unsuffixed(i);
            quote! { res[#i] = #value; }
        };
        fn matrix_entry(
            entries: &[(usize, usize)],
        ) -> impl Fn(usize, TokenStream) -> TokenStream + '_ {
            move |k, value| {
                let (i, j) = entries[k];
                let index = matrix_index(i, j);
                quote! { res[#index] = #value; }
            }
        }
        let rhs = self.function_body(&self.schedules.rhs, vector_entry);
        // the dense `jacobian_x` scatters the values form's entries (one body for both)
        let jacobian_x = self
            .schedules
            .jacobian_x_entries
            .iter()
            .enumerate()
            .map(|(k, &(i, j))| {
                let (k, index) = (Literal::usize_unsuffixed(k), matrix_index(i, j));
                quote! { res[#index] = values[#k]; }
            })
            .collect::<TokenStream>();
        let jacobian_x_values = self.function_body(&self.schedules.jacobian_x, |k, value| {
            let k = Literal::usize_unsuffixed(k);
            quote! { values[#k] = #value; }
        });
        let jacobian_u = self.function_body(
            &self.schedules.jacobian_u,
            matrix_entry(&self.schedules.jacobian_u_entries),
        );
        let outputs = self.function_body(&self.schedules.outputs, vector_entry);
        let output_jacobian_x = self.function_body(
            &self.schedules.output_jacobian_x,
            matrix_entry(&self.schedules.output_jacobian_x_entries),
        );
        let output_jacobian_u = self.function_body(
            &self.schedules.output_jacobian_u,
            matrix_entry(&self.schedules.output_jacobian_u_entries),
        );
        // a vector is cleared first only where the schedule leaves an entry out
        let clear_unless_full = |schedule: &Schedule, len: usize| {
            if schedule.outputs().len() == len {
                quote! {}
            } else {
                quote! { res.as_mut_slice().fill(0.0); }
            }
        };
        let rhs_clear = clear_unless_full(&self.schedules.rhs, self.n_states);
        let outputs_clear = clear_unless_full(&self.schedules.outputs, self.n_outputs);
        let nnz = Literal::usize_unsuffixed(self.schedules.jacobian_x_entries.len());
        let values_doc = format!(
            " The non-zero entries of `∂f/∂x` in the order of `JACOBIAN_X_SPARSITY` \
             (row-major), without writing the {} structural zeros of the dense matrix.",
            self.n_states * self.n_states - self.schedules.jacobian_x_entries.len()
        );
        let doc = doc_of;
        let rhs_doc = doc("Right-hand side `ẋ = f(t, x, u)`", &self.schedules.rhs);
        let jx_doc = doc("Exact Jacobian `∂f/∂x`", &self.schedules.jacobian_x);
        let ju_doc = doc("Exact Jacobian `∂f/∂u`", &self.schedules.jacobian_u);
        let out_doc = doc("Outputs `y = g(t, x, u)`", &self.schedules.outputs);
        let yx_doc = doc(
            "Exact output Jacobian `∂g/∂x`",
            &self.schedules.output_jacobian_x,
        );
        let yu_doc = doc(
            "Exact output Jacobian `∂g/∂u`",
            &self.schedules.output_jacobian_u,
        );
        let (t_yx, x_yx, u_yx) = self.argument_names(&self.schedules.output_jacobian_x);
        let (t_yu, x_yu, u_yu) = self.argument_names(&self.schedules.output_jacobian_u);
        let (t_rhs, x_rhs, u_rhs) = self.argument_names(&self.schedules.rhs);
        let (t_jx, x_jx, u_jx) = self.argument_names(&self.schedules.jacobian_x);
        let (t_ju, x_ju, u_ju) = self.argument_names(&self.schedules.jacobian_u);
        let (t_out, x_out, u_out) = self.argument_names(&self.schedules.outputs);
        let c = crate::emit_c::c_source(self.d, &self.schedules, &model_name);
        let (c_stem, c_header, c_source) = (&c.stem, &c.header, &c.source);
        quote! {
            #[automatically_derived]
            #[allow(non_snake_case, unused_parens, clippy::all)]
            impl #rt::Model<#nx, #nu, #ny> for #name {
                type Params = #params;
                const NAME: &'static str = #model_name;
                const SOURCE: &'static str = #source;
                const STATE_NAMES: [&'static str; #nx] = #state_names;
                const STATE_UNITS: [&'static str; #nx] = #state_units;
                const INPUT_NAMES: [&'static str; #nu] = #input_names;
                const INPUT_UNITS: [&'static str; #nu] = #input_units;
                const GENERATOR_VERSION: &'static str = #generator_version;
                const STATE_DOCS: [&'static str; #nx] = #state_docs;
                const INPUT_DOCS: [&'static str; #nu] = #input_docs;
                const OUTPUT_NAMES: [&'static str; #ny] = #output_names;
                const OUTPUT_UNITS: [&'static str; #ny] = #output_units;
                const OUTPUT_DOCS: [&'static str; #ny] = #output_docs;
                const PARAMS: &'static [#rt::meta::ParamInfo] = #params::TABLE;
                const JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[#(#sparsity),*];
                const JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[#(#sparsity_u),*];
                const OUTPUT_JACOBIAN_X_SPARSITY: &'static [(usize, usize)] = &[#(#sparsity_yx),*];
                const OUTPUT_JACOBIAN_U_SPARSITY: &'static [(usize, usize)] = &[#(#sparsity_yu),*];
                const JACOBIAN_P_SPARSITY: &'static [(usize, usize)] = &[#(#sparsity_p),*];
                const OUTPUT_JACOBIAN_P_SPARSITY: &'static [(usize, usize)] = &[#(#sparsity_yp),*];
                const C_SOURCE: ::core::option::Option<#rt::CSource> = ::core::option::Option::Some(#rt::CSource {
                    stem: #c_stem,
                    header: #c_header,
                    source: #c_source,
                });

                #[inline]
                fn params(&self) -> &#params {
                    &self.params
                }

                fn param(&self, name: &str) -> ::core::option::Option<f64> {
                    self.params.get(name)
                }

                fn set_param(&mut self, name: &str, value: f64) -> ::core::result::Result<(), #rt::meta::ParamError> {
                    #name::set_param(self, name, value)
                }

                #[doc = #rhs_doc]
                #[inline]
                fn rhs(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>) -> #vector<f64, #nx> {
                    let mut res = #vector::<f64, #nx>::zeros();
                    <Self as #rt::Model<#nx, #nu, #ny>>::rhs_into(self, t, x, u, &mut res);
                    res
                }

                #[doc = #rhs_doc]
                #[inline]
                fn rhs_into(&self, #t_rhs: f64, #x_rhs: &#vector<f64, #nx>, #u_rhs: &#vector<f64, #nu>, res: &mut #vector<f64, #nx>) {
                    #rhs_clear
                    #rhs
                }

                #[doc = #jx_doc]
                #[inline]
                fn jacobian_x(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>) -> #matrix<f64, #nx, #nx> {
                    let mut res = #matrix::<f64, #nx, #nx>::zeros();
                    self.jacobian_x_pattern(t, x, u, &mut res);
                    res
                }

                #[doc = #jx_doc]
                #[inline]
                fn jacobian_x_into(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>, res: &mut #matrix<f64, #nx, #nx>) {
                    res.as_mut_slice().fill(0.0);
                    self.jacobian_x_pattern(t, x, u, res);
                }

                #[doc = #ju_doc]
                #[inline]
                fn jacobian_u(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>) -> #matrix<f64, #nx, #nu> {
                    let mut res = #matrix::<f64, #nx, #nu>::zeros();
                    self.jacobian_u_pattern(t, x, u, &mut res);
                    res
                }

                #[doc = #ju_doc]
                #[inline]
                fn jacobian_u_into(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>, res: &mut #matrix<f64, #nx, #nu>) {
                    res.as_mut_slice().fill(0.0);
                    self.jacobian_u_pattern(t, x, u, res);
                }

                #[doc = #out_doc]
                #[inline]
                fn outputs(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>) -> #vector<f64, #ny> {
                    let mut res = #vector::<f64, #ny>::zeros();
                    <Self as #rt::Model<#nx, #nu, #ny>>::outputs_into(self, t, x, u, &mut res);
                    res
                }

                #[doc = #out_doc]
                #[inline]
                fn outputs_into(&self, #t_out: f64, #x_out: &#vector<f64, #nx>, #u_out: &#vector<f64, #nu>, res: &mut #vector<f64, #ny>) {
                    #outputs_clear
                    #outputs
                }

                #[doc = #yx_doc]
                fn output_jacobian_x(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>) -> #matrix<f64, #ny, #nx> {
                    let mut res = #matrix::<f64, #ny, #nx>::zeros();
                    self.output_jacobian_x_pattern(t, x, u, &mut res);
                    res
                }

                #[doc = #yx_doc]
                fn output_jacobian_x_into(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>, res: &mut #matrix<f64, #ny, #nx>) {
                    res.as_mut_slice().fill(0.0);
                    self.output_jacobian_x_pattern(t, x, u, res);
                }

                #[doc = #yu_doc]
                fn output_jacobian_u(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>) -> #matrix<f64, #ny, #nu> {
                    let mut res = #matrix::<f64, #ny, #nu>::zeros();
                    self.output_jacobian_u_pattern(t, x, u, &mut res);
                    res
                }

                #[doc = #yu_doc]
                fn output_jacobian_u_into(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>, res: &mut #matrix<f64, #ny, #nu>) {
                    res.as_mut_slice().fill(0.0);
                    self.output_jacobian_u_pattern(t, x, u, res);
                }

                #[doc = #jp_doc]
                ///
                /// Row-major, one column per entry of `PARAMS`; refused with nothing written
                /// unless `res` has `NX × PARAMS.len()` values.
                fn jacobian_p(&self, #t_jp: f64, #x_jp: &#vector<f64, #nx>, #u_jp: &#vector<f64, #nu>, res: &mut [f64]) -> ::core::result::Result<(), #rt::SizeError> {
                    #rt::dyn_model::check_len("res", res, #jp_len)?;
                    res.fill(0.0);
                    #jacobian_p
                    Ok(())
                }

                #[doc = #yp_doc]
                ///
                /// Row-major, one column per entry of `PARAMS`; refused with nothing written
                /// unless `res` has `NY × PARAMS.len()` values.
                fn output_jacobian_p(&self, #t_yp: f64, #x_yp: &#vector<f64, #nx>, #u_yp: &#vector<f64, #nu>, res: &mut [f64]) -> ::core::result::Result<(), #rt::SizeError> {
                    #rt::dyn_model::check_len("res", res, #yp_len)?;
                    res.fill(0.0);
                    #output_jacobian_p
                    Ok(())
                }

            }

            #[automatically_derived]
            #[allow(non_snake_case, unused_parens, clippy::all)]
            impl #name {
                /// The number of non-zero entries of `∂f/∂x`: the length of
                /// `JACOBIAN_X_SPARSITY` and of [`Self::jacobian_x_values`]' result.
                pub const JACOBIAN_X_NNZ: usize = #nnz;

                #[doc = #values_doc]
                #[inline]
                pub fn jacobian_x_values(&self, #t_jx: f64, #x_jx: &#vector<f64, #nx>, #u_jx: &#vector<f64, #nu>, values: &mut [f64; #nnz]) {
                    #jacobian_x_values
                }

                /// The entries of [`Model::jacobian_x`]'s sparsity pattern written into `res`,
                /// the others left as they are.
                #[inline]
                fn jacobian_x_pattern(&self, t: f64, x: &#vector<f64, #nx>, u: &#vector<f64, #nu>, res: &mut #matrix<f64, #nx, #nx>) {
                    let mut values = [0.0; #nnz];
                    self.jacobian_x_values(t, x, u, &mut values);
                    #jacobian_x
                }

                /// The entries of [`Model::jacobian_u`]'s sparsity pattern written into `res`,
                /// the others left as they are.
                #[inline]
                fn jacobian_u_pattern(&self, #t_ju: f64, #x_ju: &#vector<f64, #nx>, #u_ju: &#vector<f64, #nu>, res: &mut #matrix<f64, #nx, #nu>) {
                    #jacobian_u
                }

                /// The entries of [`Model::output_jacobian_x`]'s sparsity pattern written into `res`,
                /// the others left as they are.
                #[inline]
                fn output_jacobian_x_pattern(&self, #t_yx: f64, #x_yx: &#vector<f64, #nx>, #u_yx: &#vector<f64, #nu>, res: &mut #matrix<f64, #ny, #nx>) {
                    #output_jacobian_x
                }

                /// The entries of [`Model::output_jacobian_u`]'s sparsity pattern written into `res`,
                /// the others left as they are.
                #[inline]
                fn output_jacobian_u_pattern(&self, #t_yu: f64, #x_yu: &#vector<f64, #nx>, #u_yu: &#vector<f64, #nu>, res: &mut #matrix<f64, #ny, #nu>) {
                    #output_jacobian_u
                }

            }

            #rt::__dyn_model!(#name, #nx, #nu, #ny);
        }
    }

    /// The state, input and output counts as unsuffixed literals.
    fn sizes(&self) -> (Literal, Literal, Literal) {
        (
            Literal::usize_unsuffixed(self.n_states),
            Literal::usize_unsuffixed(self.n_inputs),
            Literal::usize_unsuffixed(self.n_outputs),
        )
    }

    /// `t`, `x`, `u` or `_t`, `_x`, `_u` depending on what a schedule reads.
    fn argument_names(&self, schedule: &Schedule) -> (Ident, Ident, Ident) {
        let used = self.used_symbols(schedule);
        let graph = &self.schedules.graph;
        let kinds: BTreeSet<SymKind> = used.iter().map(|&s| graph.symbol_info(s).kind).collect();
        let pick = |name: &str, used: bool| {
            Ident::new(
                &if used {
                    name.to_owned()
                } else {
                    format!("_{name}")
                },
                Span::call_site(),
            )
        };
        (
            pick("t", kinds.contains(&SymKind::Time)),
            pick(
                "x",
                kinds.contains(&SymKind::Coord) || kinds.contains(&SymKind::Speed),
            ),
            pick("u", kinds.contains(&SymKind::Input)),
        )
    }

    fn used_symbols(&self, schedule: &Schedule) -> BTreeSet<SymId> {
        let roots: Vec<ExprId> = schedule.outputs().iter().map(|o| o.root).collect();
        self.schedules
            .graph
            .free_symbols(&roots)
            .into_iter()
            .collect()
    }

    /// Named locals for the symbols a schedule reads, then the schedule, each output written by
    /// the statement `store` makes of its index and value.
    /// Parameters are read from `self.params`, invariants from `self.invariants`.
    fn function_body(
        &self,
        schedule: &Schedule,
        store: impl Fn(usize, TokenStream) -> TokenStream,
    ) -> TokenStream {
        self.body_reading(schedule, &quote! { self.params }, store)
    }

    /// [`Self::function_body`] with the parameters read from `params`.
    fn body_reading(
        &self,
        schedule: &Schedule,
        params: &TokenStream,
        store: impl Fn(usize, TokenStream) -> TokenStream,
    ) -> TokenStream {
        let rt = &self.runtime.path;
        let math = quote! { #rt::math };
        let ss = &self.d.state_space;
        // parameters in declaration order, then states and inputs in vector order
        let mut reads: Vec<((u8, usize), TokenStream)> = Vec::new();
        for sym in self.used_symbols(schedule) {
            let local = &self.locals[&sym];
            let (key, read) = if let Some(i) = ss.states.iter().position(|&s| s == sym) {
                let index = Literal::usize_unsuffixed(i);
                ((1, i), quote! { x[#index] })
            } else if let Some(i) = ss.inputs.iter().position(|&s| s == sym) {
                let index = Literal::usize_unsuffixed(i);
                ((2, i), quote! { u[#index] })
            } else if let Some(i) = self
                .d
                .system
                .params
                .iter()
                .position(|p| p.scalar.sym == sym)
            {
                let field = Ident::new(
                    &self.schedules.graph.symbol_info(sym).name,
                    Span::call_site(),
                );
                ((0, i), quote! { #params.#field })
            } else if self.schedules.graph.symbol_info(sym).kind == SymKind::Invariant {
                let field = &self.locals[&sym];
                (
                    (0, self.d.system.params.len() + sym.index()),
                    quote! { self.invariants.#field },
                )
            } else {
                continue;
            };
            reads.push((key, quote! { let #local: f64 = #read; }));
        }
        reads.sort_by_key(|(key, _)| *key);
        let reads: TokenStream = reads.into_iter().map(|(_, read)| read).collect();
        let body = emit(
            schedule,
            &math,
            |s| {
                let local = &self.locals[&s];
                quote! { #local }
            },
            |i, _, value| store(i, value),
        );
        quote! { #reads #body }
    }
}

/// The indexed declarations among `names` (expanded names such as `zu_fl`, or
/// `zu_fl_dot` for the speed of an indexed coordinate): each base name whose members
/// are all present, with its set and the index of each member in `names`, in order of
/// first appearance. A base that is itself one of `names` is left out, so that the
/// group's constant never collides with a scalar's.
fn index_groups(
    sets: &[(String, Vec<String>)],
    names: &[String],
) -> Vec<(String, String, Vec<usize>)> {
    let position = |name: &str| names.iter().position(|n| n == name);
    let mut res: Vec<(String, String, Vec<usize>)> = Vec::new();
    for name in names {
        for (set, members) in sets {
            let Some(first) = members.first() else {
                continue;
            };
            let candidates = [
                name.strip_suffix(&format!("_{first}"))
                    .map(|stem| (stem.to_owned(), None)),
                name.strip_suffix(&format!("_{first}_dot"))
                    .map(|stem| (format!("{stem}_dot"), Some(stem.to_owned()))),
            ];
            for (base, speed_of) in candidates.into_iter().flatten() {
                let member_name = |m: &str| match &speed_of {
                    Some(stem) => format!("{stem}_{m}_dot"),
                    None => format!("{base}_{m}"),
                };
                let indices: Option<Vec<usize>> =
                    members.iter().map(|m| position(&member_name(m))).collect();
                let taken = res.iter().any(|(b, _, _)| *b == base);
                if let (Some(indices), false, None) = (indices, taken, position(&base)) {
                    res.push((base, set.clone(), indices));
                }
            }
        }
    }
    res
}

/// `name` as a Rust identifier: `vx'` → `vx_rate`, `f::arg` → `f__arg`.
pub(crate) fn identifier(name: &str) -> String {
    let replaced = name.replace('\'', "_rate");
    let mut res: String = replaced
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if res.chars().next().is_none_or(|c| c.is_ascii_digit()) {
        res.insert(0, '_');
    }
    res
}

/// `(i, j)` with unsuffixed literals.
fn matrix_index(i: usize, j: usize) -> TokenStream {
    let (i, j) = (Literal::usize_unsuffixed(i), Literal::usize_unsuffixed(j));
    quote! { (#i, #j) }
}

fn field_doc(doc: &str, unit: &str, default: f64) -> String {
    let doc = doc.trim();
    let sep = if doc.is_empty() { "" } else { " " };
    format!(" {doc}{sep}[{unit}, default {default}]")
}
