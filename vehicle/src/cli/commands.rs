//! The generic commands for any `M: Model<NX, NU, NY>`: `run` (inputs from constants
//! or a table, initial state from the equilibrium, streamed CSV, manifest, optional
//! plot), `linearize` (the modal table at the equilibrium), `equilibrium` and `eom`.

use std::fmt::Write as _;

use nalgebra::{Const, DimMin, SVector};

use super::args::{
    GenericCli, GenericCommand, InitialState, InputArgs, IntegratorChoice, PointArgs, RunArgs,
    MAX_ROWS,
};
use super::{load_params, println, run_to_files, Failure, Loaded, OutputPaths, ParamArgs};
use crate::sim::{
    describe_stop, equilibrium, modal_table, modes, params_to_toml, plot_signals, value_text,
    CsvRecorder, EquilibriumTolerance, InputTable, MemoryRecorder, Method, RunEnd, RunSpec,
    StateSpace, Stops,
};
use crate::Model;

/// Samples kept in memory for a plot.
const PLOT_SAMPLES: usize = 20_000;

/// `seconds` to a nanosecond, for the summary (the manifest has the exact steps).
fn rounded_ns(seconds: f64) -> f64 {
    (seconds * 1e9).round() / 1e9
}

/// Runs the command `cli` names on `model`.
pub fn execute<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    program: &str,
    cli: &GenericCli,
) -> Result<(), Failure>
where
    M: Model<NX, NU, NY> + Clone,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let load = |args: &ParamArgs| load_params(model.clone(), args, "", &[]);
    match &cli.command {
        GenericCommand::Run(args) => run_command(&load(&args.params)?, program, args),
        GenericCommand::Linearize(args) => linearize_command(&load(&args.params)?.model, args),
        GenericCommand::Equilibrium(args) => equilibrium_command(&load(&args.params)?.model, args),
        GenericCommand::Eom => eom_command(model),
        GenericCommand::Params(args) => println(params_to_toml(&load(args)?.model).trim_end()),
        GenericCommand::ExportC { dir } => super::export_c::export_c::<M, NX, NU, NY>(dir),
        GenericCommand::Plot(args) => super::compare(args),
    }
}

/// The vector of `option NAME=VALUE` arguments over `names` (the others 0): `kind`
/// says what the names are, for the message.
fn named_values<const N: usize>(
    option: &str,
    kind: &str,
    names: &[&str; N],
    units: &[&str; N],
    texts: &[String],
) -> Result<SVector<f64, N>, Failure> {
    let mut values = SVector::zeros();
    for text in texts {
        let (name, value) = text
            .split_once('=')
            .ok_or_else(|| Failure::BadInput(format!("{option} `{text}`: expected NAME=VALUE")))?;
        let name = name.trim();
        let index = names.iter().position(|n| *n == name).ok_or_else(|| {
            Failure::BadInput(format!(
                "{option}: `{name}` is not {kind} of the model; they are {}",
                names.join(", ")
            ))
        })?;
        values[index] = value
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| {
                Failure::BadInput(format!(
                    "{option} {name}: `{}` is not a finite number [{}]",
                    value.trim(),
                    units[index]
                ))
            })?;
    }
    Ok(values)
}

/// The constant inputs of `--input name=value`, each name checked against the model.
fn constant_inputs<M, const NX: usize, const NU: usize, const NY: usize>(
    args: &InputArgs,
) -> Result<SVector<f64, NU>, Failure>
where
    M: Model<NX, NU, NY>,
{
    named_values(
        "--input",
        "an input",
        &M::INPUT_NAMES,
        &M::INPUT_UNITS,
        &args.inputs,
    )
}

/// The third-octave centres 0.5 to 31.5 Hz of the response tables.
fn response_frequencies_hz() -> Vec<f64> {
    (-3..=15)
        .map(|k| 10_f64.powf(f64::from(k) / 10.0))
        .collect()
}

/// The gain table of `--response INPUT:OUTPUT`.
fn response_table<M, const NX: usize, const NU: usize, const NY: usize>(
    linear: &StateSpace<NX, NU, NY>,
    text: &str,
) -> Result<String, Failure>
where
    M: Model<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let (input, output) = text
        .split_once(':')
        .ok_or_else(|| Failure::BadInput(format!("--response `{text}`: expected INPUT:OUTPUT")))?;
    let (input, output) = (input.trim(), output.trim());
    let i = M::INPUT_NAMES
        .iter()
        .position(|n| *n == input)
        .ok_or_else(|| {
            Failure::BadInput(format!(
                "--response: `{input}` is not an input of {}",
                M::NAME
            ))
        })?;
    let o = M::OUTPUT_NAMES
        .iter()
        .position(|n| *n == output)
        .ok_or_else(|| {
            Failure::BadInput(format!(
                "--response: `{output}` is not an output of {}",
                M::NAME
            ))
        })?;
    let unit = |u: &str| {
        if u.is_empty() {
            "1".to_owned()
        } else {
            u.to_owned()
        }
    };
    let mut table = format!(
        "|{output}/{input}| [({})/({})]\n{:>8} {:>14}\n",
        unit(M::OUTPUT_UNITS[o]),
        unit(M::INPUT_UNITS[i]),
        "f [Hz]",
        "gain"
    );
    for f in response_frequencies_hz() {
        let gain = linear
            .response(o, i, f)
            .map_or_else(|| "resonant".to_owned(), |h| format!("{:.6e}", h.norm()));
        let _ = writeln!(table, "{f:>8.2} {gain:>14}");
    }
    Ok(table)
}

/// The state of `--state name=value` (the others 0).
fn given_state<M, const NX: usize, const NU: usize, const NY: usize>(
    states: &[String],
) -> Result<SVector<f64, NX>, Failure>
where
    M: Model<NX, NU, NY>,
{
    named_values(
        "--state",
        "a state",
        &M::STATE_NAMES,
        &M::STATE_UNITS,
        states,
    )
}

/// The static equilibrium at `u`, from `guess`.
fn equilibrium_at<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    u: &SVector<f64, NU>,
    guess: SVector<f64, NX>,
) -> Result<SVector<f64, NX>, Failure>
where
    M: Model<NX, NU, NY>,
{
    equilibrium(model, u, guess, EquilibriumTolerance::default())
        .map_err(|error| Failure::BadInput(error.to_string()))
}

fn method(args: &RunArgs) -> Result<Method, Failure> {
    if args.integrator == IntegratorChoice::Rk4 {
        if args.rtol.is_some() || args.atol.is_some() {
            return Err(Failure::BadInput(
                "--rtol/--atol apply to --integrator dp54 and implicit; rk4 takes --dt".into(),
            ));
        }
        let dt = args.dt.unwrap_or(1e-3_f64.min(args.sample));
        if dt > args.sample {
            return Err(Failure::BadInput(format!(
                "--dt {dt} s is longer than --sample {} s: a step ends on every CSV row; use --dt <= --sample",
                args.sample
            )));
        }
        return Ok(Method::Rk4 { dt });
    }
    if args.dt.is_some() {
        return Err(Failure::BadInput(
            "--dt applies to --integrator rk4 only; dp54 and implicit choose their steps from --rtol/--atol".into(),
        ));
    }
    let (rtol, atol) = (args.rtol.unwrap_or(1e-6), args.atol.unwrap_or(1e-8));
    Ok(match args.integrator {
        IntegratorChoice::Dp54 => Method::DormandPrince54 { rtol, atol },
        _ => Method::Ros34pw2 { rtol, atol },
    })
}

/// A plotted signal: its column label and where to read it in a sample.
fn signal_index<M, const NX: usize, const NU: usize, const NY: usize>(
    name: &str,
) -> Result<(usize, usize), Failure>
where
    M: Model<NX, NU, NY>,
{
    let find = |names: &[&str]| names.iter().position(|n| *n == name);
    if let Some(i) = find(&M::STATE_NAMES) {
        Ok((0, i))
    } else if let Some(i) = find(&M::INPUT_NAMES) {
        Ok((1, i))
    } else if let Some(i) = find(&M::OUTPUT_NAMES) {
        Ok((2, i))
    } else {
        Err(Failure::BadInput(format!(
            "--plot: `{name}` is not a state, input or output of {}",
            M::NAME
        )))
    }
}

fn run_command<M, const NX: usize, const NU: usize, const NY: usize>(
    loaded: &Loaded<M>,
    program: &str,
    args: &RunArgs,
) -> Result<(), Failure>
where
    M: Model<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let model = &loaded.model;
    let base = constant_inputs::<M, NX, NU, NY>(&args.inputs)?;
    let table = match &args.table {
        None => None,
        Some(path) => Some(InputTable::from_csv_file::<M, NX, NY>(path, base).map_err(
            |error| Failure::BadInput(format!("--inputs `{}`: {error}", path.display())),
        )?),
    };
    let duration = match (args.duration, &table) {
        (Some(duration), _) => duration,
        (None, Some(table)) => {
            super::args::DURATION_S
                .check(table.last_time_s())
                .map_err(|problem| {
                    Failure::BadInput(format!(
                        "the input table's last time: {problem}; give --duration"
                    ))
                })?
        }
        (None, None) => 10.0,
    };
    if duration / args.sample > MAX_ROWS {
        return Err(Failure::BadInput(format!(
            "--duration {duration} s at --sample {} s would write more than {MAX_ROWS:e} rows; raise --sample",
            args.sample
        )));
    }
    let method = method(args)?;
    let plotted = args
        .plot
        .iter()
        .map(|name| signal_index::<M, NX, NU, NY>(name).map(|index| (name.clone(), index)))
        .collect::<Result<Vec<_>, _>>()?;
    let paths = OutputPaths::for_csv("--out", &args.out)?;
    let u0 = table.as_ref().map_or(base, |table| table.at_time(0.0));
    let given = given_state::<M, NX, NU, NY>(&args.states)?;
    let x0 = match args.initial {
        InitialState::Equilibrium => equilibrium_at(model, &u0, given)?,
        InitialState::Given => given,
        InitialState::Zero if !args.states.is_empty() => {
            return Err(Failure::BadInput(
                "--state does not apply to --initial zero; use --initial given".into(),
            ))
        }
        InitialState::Zero => SVector::zeros(),
    };
    let spec = RunSpec {
        method,
        duration_s: duration,
        sample_s: args.sample,
    };
    let mut manifest = loaded.manifest::<NX, NU, NY>(program, &paths.csv, duration, args.sample);
    manifest.settings.insert(
        "initial_state".to_owned(),
        format!("{:?}", args.initial).to_lowercase(),
    );
    let mut kept = MemoryRecorder::<NX, NU, NY>::with_capacity(PLOT_SAMPLES);
    let csv = |file| CsvRecorder::new::<M, NX, NU, NY>(file, args.sample);
    let describe = |error: &_| describe_stop::<M, NX, NU, NY>(error);
    let finished = match table {
        Some(mut table) => run_to_files(
            model,
            &mut table,
            x0,
            &spec,
            Stops::default(),
            &paths,
            &mut manifest,
            csv,
            &mut kept,
            describe,
        ),
        None => run_to_files(
            model,
            &mut base.clone(),
            x0,
            &spec,
            Stops::default(),
            &paths,
            &mut manifest,
            csv,
            &mut kept,
            describe,
        ),
    }?;
    let report = &finished.report;
    if !plotted.is_empty() && !matches!(report.end, RunEnd::RecorderFailed(_)) {
        let samples = kept.samples();
        let signals: Vec<(String, Vec<(f64, f64)>)> = plotted
            .iter()
            .map(|(name, (kind, index))| {
                let points = samples
                    .iter()
                    .map(|s| {
                        let value = match kind {
                            0 => s.state[*index],
                            1 => s.inputs[*index],
                            _ => s.outputs[*index],
                        };
                        (s.time_s, value)
                    })
                    .collect();
                (name.clone(), points)
            })
            .collect();
        plot_signals(&signals, &format!("{} run", M::NAME), &paths.plot).map_err(|error| {
            Failure::Io(format!("cannot write `{}`: {error}", paths.plot.display()))
        })?;
    }
    println(format_args!(
        "{}: {} samples to {} (manifest {}); {method}; steps {} to {} s",
        M::NAME,
        report.samples,
        paths.csv.display(),
        paths.manifest.display(),
        value_text(rounded_ns(report.steps.smallest_s)),
        value_text(rounded_ns(report.steps.largest_s)),
    ))?;
    finished.failure(&paths.csv).map_or(Ok(()), Err)
}

fn linearize_command<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    args: &PointArgs,
) -> Result<(), Failure>
where
    M: Model<NX, NU, NY>,
    Const<NX>: DimMin<Const<NX>, Output = Const<NX>>,
{
    let u = constant_inputs::<M, NX, NU, NY>(&args.inputs)?;
    let (x, point) = if args.states.is_empty() {
        (
            equilibrium_at(model, &u, SVector::zeros())?,
            "its static equilibrium",
        )
    } else {
        (
            given_state::<M, NX, NU, NY>(&args.states)?,
            "the given state",
        )
    };
    let linear = StateSpace::of(model, &x, &u);
    let found =
        modes::<M, NX, NU, NY>(&linear.a).map_err(|error| Failure::BadInput(error.to_string()))?;
    println(format_args!(
        "{} linearised at {point}: {}",
        M::NAME,
        modal_table(&found, |_| "-")
    ))?;
    for text in &args.response {
        println(response_table::<M, NX, NU, NY>(&linear, text)?)?;
    }
    Ok(())
}

fn equilibrium_command<M, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    args: &PointArgs,
) -> Result<(), Failure>
where
    M: Model<NX, NU, NY>,
{
    if !args.response.is_empty() {
        return Err(Failure::BadInput(
            "--response applies to `linearize` only".into(),
        ));
    }
    let u = constant_inputs::<M, NX, NU, NY>(&args.inputs)?;
    let x = equilibrium_at(model, &u, given_state::<M, NX, NU, NY>(&args.states)?)?;
    let mut text = format!("# static equilibrium of {}\n", M::NAME);
    for ((name, unit), value) in M::STATE_NAMES.iter().zip(M::STATE_UNITS).zip(x.iter()) {
        let _ = writeln!(text, "{name} = {}  # {unit}", value_text(*value));
    }
    println(text.trim_end())
}

fn eom_command<M, const NX: usize, const NU: usize, const NY: usize>(
    _model: &M,
) -> Result<(), Failure>
where
    M: Model<NX, NU, NY>,
{
    let mut text = format!("# {}\n\n", M::NAME);
    let mut table = |title: &str, names: &[&str], units: &[&str]| {
        let _ = writeln!(text, "{title}:");
        for (name, unit) in names.iter().zip(units) {
            let _ = writeln!(text, "  {name} [{unit}]");
        }
    };
    table("states", &M::STATE_NAMES, &M::STATE_UNITS);
    table("inputs", &M::INPUT_NAMES, &M::INPUT_UNITS);
    table("outputs", &M::OUTPUT_NAMES, &M::OUTPUT_UNITS);
    if !M::SOURCE.is_empty() {
        let _ = write!(text, "\ndeclaration:\n{}\n", M::SOURCE);
    }
    println(text.trim_end())
}
