//! `instruction-probe FUNCTION CALLS STATE INPUT`: calls one function of the generated
//! published-form HMMWV `CALLS` times at the given state and input (each a comma-separated
//! list of the `f64` bit patterns in hexadecimal, so the point is passed exactly) and
//! prints a checksum of the results; each whole result passes through `black_box`, so no
//! part of a call is optimised away. Run under
//! `valgrind --tool=callgrind` with `CALLS` = N and 2N, the difference of the two
//! instruction totals over N is the cost of one call, start-up and argument parsing
//! cancelled (`tests/generated/instructions.rs`). Exit 2 on bad arguments.

use std::hint::black_box;
use std::process::ExitCode;

use vehicle::hmmwv::study::{NU, NX, NY};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::nalgebra::SVector;
use vehicle::Model;

type Hmmwv = Hmmwv14Published;

/// The functions the probe can call.
const FUNCTIONS: &str = "rhs, jacobian_x, jacobian_x_values";

/// A vector from comma-separated hexadecimal `f64` bit patterns.
fn parse_vector<const N: usize>(text: &str, what: &str) -> Result<SVector<f64, N>, String> {
    let values: Vec<f64> = text
        .split(',')
        .map(|bits| u64::from_str_radix(bits, 16).map(f64::from_bits))
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{what}: {e} (expected hexadecimal f64 bit patterns)"))?;
    if values.len() != N {
        return Err(format!("{what}: {} values, expected {N}", values.len()));
    }
    Ok(SVector::from_column_slice(&values))
}

/// Calls `function` `calls` times and returns the sum of its results' first entries.
#[inline(never)]
fn call(
    model: &Hmmwv,
    function: &str,
    calls: u64,
    x: &SVector<f64, NX>,
    u: &SVector<f64, NU>,
) -> Result<f64, String> {
    let mut sum = 0.0;
    match function {
        "rhs" => {
            for _ in 0..calls {
                let rhs =
                    Model::<NX, NU, NY>::rhs(black_box(model), 0.0, black_box(x), black_box(u));
                sum += black_box(&rhs)[0];
            }
        }
        "jacobian_x" => {
            for _ in 0..calls {
                let jacobian = Model::<NX, NU, NY>::jacobian_x(
                    black_box(model),
                    0.0,
                    black_box(x),
                    black_box(u),
                );
                sum += black_box(&jacobian)[(0, 0)];
            }
        }
        "jacobian_x_values" => {
            let mut values = [0.0; Hmmwv::JACOBIAN_X_NNZ];
            for _ in 0..calls {
                black_box(model).jacobian_x_values(0.0, black_box(x), black_box(u), &mut values);
                sum += black_box(&values)[0];
            }
        }
        other => return Err(format!("function `{other}`: expected one of {FUNCTIONS}")),
    }
    Ok(sum)
}

fn run(args: &[String]) -> Result<f64, String> {
    let [function, calls, x, u] = args else {
        return Err(format!(
            "usage: instruction-probe FUNCTION CALLS STATE INPUT (FUNCTION one of {FUNCTIONS})"
        ));
    };
    let calls: u64 = calls
        .parse()
        .map_err(|e| format!("CALLS `{calls}`: {e} (expected a whole number)"))?;
    let x = parse_vector::<NX>(x, "STATE")?;
    let u = parse_vector::<NU>(u, "INPUT")?;
    call(&Hmmwv::default(), function, calls, &x, &u)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(checksum) => {
            println!("{checksum:e}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("instruction-probe: {message}");
            ExitCode::from(2)
        }
    }
}
