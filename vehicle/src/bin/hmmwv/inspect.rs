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
    let equations = match format {
        EquationFormat::Markdown => M::EQUATIONS_MARKDOWN,
        EquationFormat::Latex => M::EQUATIONS_LATEX,
    };
    emit(&format!(
        "{}\n\n{equations}\n\nOperation counts after common-subexpression elimination:\n{}\n",
        M::DOC,
        M::OPERATION_COUNTS
    ))
}
