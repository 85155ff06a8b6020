//! `my-vehicle`: the command line of the template's model (`vehicle::cli`): `run`,
//! `linearize`, `equilibrium`, `params`, `eom`, `export-c` (the model's C99 source).

use std::process::ExitCode;

fn main() -> ExitCode {
    vehicle::cli::main(my_vehicle::MyQuarterCar::default())
}
