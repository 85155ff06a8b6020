//! `my-vehicle`: the command line of the template's model (`vehicle::cli`): `run`,
//! `linearize`, `equilibrium`, `params`, `eom`.

use std::process::ExitCode;

fn main() -> ExitCode {
    vehicle::cli::main(my_vehicle::MyQuarterCar::default())
}
