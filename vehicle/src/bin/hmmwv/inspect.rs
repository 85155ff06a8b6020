//! The commands that look at a model without running a manoeuvre: `params` (the
//! parameter file) and `eom` (the derived equations).

use vehicle::hmmwv::study::VehicleModel;
use vehicle::sim::params_to_toml;

use crate::cli::{EomArgs, EquationFormat, ParamsArgs};
use crate::failure::Failure;
use crate::models::{load_model, with_model};
use crate::output::write_stdout;

/// Runs `hmmwv params`.
pub fn params(args: &ParamsArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => print_params::<M>(args))
}

fn print_params<M: VehicleModel>(args: &ParamsArgs) -> Result<(), Failure> {
    let loaded = load_model::<M>(&args.params)?;
    emit(&params_to_toml(&loaded.model))
}

/// Writes `text` to standard output ([`write_stdout`]: quietly nothing once the reader
/// has gone).
fn emit(text: &str) -> Result<(), Failure> {
    write_stdout(format_args!("{text}"))
}

/// Runs `hmmwv eom`.
pub fn eom(args: &EomArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => print_equations::<M>(args.format))
}

fn print_equations<M: VehicleModel>(format: EquationFormat) -> Result<(), Failure> {
    emit(&match format {
        EquationFormat::Markdown => format!(
            "{}\n\n{}\n\nOperation counts after common-subexpression elimination:\n{}\n",
            M::DOC,
            M::EQUATIONS_MARKDOWN,
            M::OPERATION_COUNTS
        ),
        EquationFormat::Latex => {
            latex_document(M::NAME, M::DOC, M::EQUATIONS_LATEX, M::OPERATION_COUNTS)
        }
    })
}

/// A LaTeX document (only `amsmath`, so that a minimal TeX installation compiles it;
/// rows may break across pages) with the model's name as title, its documentation,
/// the equations and the operation counts.
fn latex_document(name: &str, doc: &str, equations: &str, counts: &str) -> String {
    let escape = |text: &str| {
        text.chars().fold(String::new(), |mut out, c| {
            match c {
                '\\' => out.push_str("\\textbackslash{}"),
                '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                    out.push('\\');
                    out.push(c);
                }
                '~' => out.push_str("\\textasciitilde{}"),
                '^' => out.push_str("\\textasciicircum{}"),
                '`' => out.push('\''),
                _ => out.push(c),
            }
            out
        })
    };
    format!(
        "\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\allowdisplaybreaks\n\\title{{{}}}\n\\date{{}}\n\\begin{{document}}\n\\maketitle\n{}\n\n{}\n\nOperation counts after common-subexpression elimination:\n\\begin{{verbatim}}\n{}\n\\end{{verbatim}}\n\\end{{document}}\n",
        escape(name),
        escape(doc),
        equations,
        counts
    )
}
