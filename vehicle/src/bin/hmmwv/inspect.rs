//! The commands that look at a model without running a manoeuvre: `params` (the
//! parameter file), `eom` (the derived equations) and `linearize` (the modes at
//! straight running).

use std::io::{ErrorKind, Write};

use vehicle::sim::{linearize as modes_of, params_to_toml, VehicleModel};

use crate::cli::{EomArgs, EquationFormat, LinearizeArgs, ModelArgs};
use crate::failure::Failure;
use crate::models::{load_model, with_model};

/// Runs `hmmwv params`.
pub fn params(args: &ModelArgs) -> Result<(), Failure> {
    with_model!(args.model, M => print_params::<M>())
}

fn print_params<M: VehicleModel>() -> Result<(), Failure> {
    emit(&params_to_toml(&M::Set::default(), M::NAME))
}

/// Writes `text` to standard output; a reader that stops early (`| head`) is not an
/// error, so the long outputs of `params` and `eom` end quietly there.
fn emit(text: &str) -> Result<(), Failure> {
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(error) if error.kind() != ErrorKind::BrokenPipe => Err(Failure::Output(format!(
            "cannot write to standard output: {error}"
        ))),
        _ => Ok(()),
    }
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

/// Runs `hmmwv linearize`.
pub fn linearize(args: &LinearizeArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => print_modes::<M>(args))
}

fn print_modes<M: VehicleModel>(args: &LinearizeArgs) -> Result<(), Failure> {
    let model: M = load_model(args.params.params.as_deref(), args.params.tire)?;
    let modes = modes_of(&model, args.speed / 3.6);
    println!(
        "{} linearised at straight running, {} km/h: {} eigenvalues (one per conjugate pair)",
        M::NAME,
        args.speed,
        modes.len()
    );
    println!(
        "{:>12} {:>12} {:>10} {:>8}  {:<14} dominant state",
        "Re [1/s]", "Im [1/s]", "f [Hz]", "zeta", "mode"
    );
    for mode in &modes {
        println!(
            "{:>12.4} {:>12.4} {:>10.4} {:>8.4}  {:<14} {}",
            mode.eigenvalue.re,
            mode.eigenvalue.im,
            mode.frequency_hz,
            mode.damping_ratio,
            mode.label(),
            mode.dominant_state.unwrap_or("-")
        );
    }
    Ok(())
}
