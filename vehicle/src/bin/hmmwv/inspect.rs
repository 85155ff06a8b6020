//! The commands that look at a model without running a manoeuvre: `params` (the
//! parameter file), `eom` (the derived equations) and `linearize` (the modes at
//! straight running).

use vehicle::sim::{linearize as modes_of, params_to_toml, VehicleModel};

use crate::cli::{EomArgs, EquationFormat, LinearizeArgs, ModelArgs};
use crate::failure::Failure;
use crate::models::{load_model, with_model};

/// Runs `hmmwv params`.
pub fn params(args: &ModelArgs) -> Result<(), Failure> {
    with_model!(args.model, M => print_params::<M>())
}

fn print_params<M: VehicleModel>() -> Result<(), Failure> {
    print!("{}", params_to_toml(&M::Set::default(), M::NAME));
    Ok(())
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
    println!("{}\n", M::DOC);
    println!("{equations}");
    println!(
        "\nOperation counts after common-subexpression elimination:\n{}",
        M::OPERATION_COUNTS
    );
    Ok(())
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
