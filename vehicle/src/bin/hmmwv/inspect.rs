//! The commands that look at a model without running a manoeuvre: `params` (the
//! parameter file), `eom` (the derived equations) and `linearize` (the modes at
//! straight running and the ride transmissibility from the road inputs).

use vehicle::sim::{
    linearize as modes_of, params_to_toml, plot_transmissibility_png, transmissibility,
    VehicleModel,
};

use crate::cli::{EomArgs, EquationFormat, LinearizeArgs, ModelArgs};
use crate::failure::Failure;
use crate::models::{load_model, with_model};
use crate::output::{outln, write_stdout};

/// Runs `hmmwv params`.
pub fn params(args: &ModelArgs) -> Result<(), Failure> {
    with_model!(args.model, M => print_params::<M>())
}

fn print_params<M: VehicleModel>() -> Result<(), Failure> {
    emit(&params_to_toml(&M::Set::default(), M::NAME))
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

/// Runs `hmmwv linearize`.
pub fn linearize(args: &LinearizeArgs) -> Result<(), Failure> {
    with_model!(args.model.model, M => print_modes::<M>(args))
}

fn print_modes<M: VehicleModel>(args: &LinearizeArgs) -> Result<(), Failure> {
    if let Some(path) = &args.plot {
        check_png_path(path)?;
    }
    let model: M = load_model(args.params.params.as_deref(), args.params.tire)?;
    let modes = modes_of(&model, args.speed / 3.6);
    outln!(
        "{} linearised at straight running, {} km/h: {} eigenvalues (one per conjugate pair)",
        M::NAME,
        args.speed,
        modes.len()
    )?;
    outln!(
        "{:>12} {:>12} {:>10} {:>8}  {:<14} dominant state",
        "Re [1/s]",
        "Im [1/s]",
        "f [Hz]",
        "zeta",
        "mode"
    )?;
    for mode in &modes {
        outln!(
            "{:>12.4} {:>12.4} {:>10.4} {:>8.4}  {:<14} {}",
            mode.eigenvalue.re,
            mode.eigenvalue.im,
            mode.frequency_hz,
            mode.damping_ratio,
            mode.label(),
            mode.dominant_state.unwrap_or("-")
        )?;
    }
    print_transmissibility(&model, args)
}

/// Refuses a `--plot` path that does not name a PNG file, before any work is done.
fn check_png_path(path: &std::path::Path) -> Result<(), Failure> {
    let is_png = path
        .extension()
        .is_some_and(|extension| extension.eq_ignore_ascii_case("png"));
    if is_png {
        Ok(())
    } else {
        Err(Failure::BadInput(format!(
            "--plot `{}`: the plot is drawn as PNG; give a path ending in .png",
            path.display()
        )))
    }
}

/// Frequencies of the transmissibility table: one-third-octave centres 0.5 to 31.5 Hz.
fn table_frequencies_hz() -> Vec<f64> {
    (-3..=15)
        .map(|k| 10_f64.powf(f64::from(k) / 10.0))
        .collect()
}

/// Points of the transmissibility plot, log-spaced from 0.3 to 50 Hz.
const PLOT_POINTS: i32 = 400;

fn print_transmissibility<M: VehicleModel>(model: &M, args: &LinearizeArgs) -> Result<(), Failure> {
    let speed_mps = args.speed / 3.6;
    let table = transmissibility(model, speed_mps, &table_frequencies_hz());
    outln!(
        "\nRide transmissibility from the road height under each corner: body vertical \
         acceleration [(m/s^2)/m] and that corner's tire load [kN/m]"
    )?;
    outln!(
        "{:>8} {:>9} {:>9} {:>9} {:>9}   {:>9} {:>9} {:>9} {:>9}",
        "f [Hz]",
        "az/fl",
        "az/fr",
        "az/rl",
        "az/rr",
        "Fz_fl",
        "Fz_fr",
        "Fz_rl",
        "Fz_rr"
    )?;
    for (row, f) in table.frequency_hz.iter().enumerate() {
        let accel = table.body_accel.each_ref().map(|gains| gains[row]);
        let load = table.tire_load.each_ref().map(|gains| 1e-3 * gains[row]);
        outln!(
            "{f:>8.2} {:>9.2} {:>9.2} {:>9.2} {:>9.2}   {:>9.1} {:>9.1} {:>9.1} {:>9.1}",
            accel[0],
            accel[1],
            accel[2],
            accel[3],
            load[0],
            load[1],
            load[2],
            load[3]
        )?;
    }
    if let Some(path) = &args.plot {
        let frequencies: Vec<f64> = (0..PLOT_POINTS)
            .map(|k| 0.3 * (50.0_f64 / 0.3).powf(f64::from(k) / f64::from(PLOT_POINTS - 1)))
            .collect();
        let curves = transmissibility(model, speed_mps, &frequencies);
        let title = format!("{} ride transmissibility, {} km/h", M::NAME, args.speed);
        plot_transmissibility_png(&curves, &title, path)
            .map_err(|error| Failure::Output(format!("`{}`: {error}", path.display())))?;
        outln!("transmissibility plot: {}", path.display())?;
    }
    Ok(())
}
