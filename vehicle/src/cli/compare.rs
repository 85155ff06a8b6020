//! `plot`: overlays signals of any runs' CSVs (this program's, another model's, or
//! measured data), read by column name with the units of their headers, one panel per
//! signal, and prints how far each run is from the first (NRMSE, peak and phase error,
//! [`crate::sim::difference`]), optionally also as a CSV table.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;

use super::{println, Failure};
use crate::sim::{
    difference, plot_overlay, value_text, Difference, Line, Panel, RunColumns, Series,
};

/// `plot FILE.csv... --signals NAME,...`.
#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The runs' CSV files; the first is the reference the others are compared with.
    #[arg(required = true, value_name = "FILE.csv")]
    pub files: Vec<PathBuf>,
    /// The signals, by column name (`yaw_rate` finds `yaw_rate[rad/s]` and
    /// `yaw_rate_deg_s`), comma-separated.
    #[arg(long, required = true, value_delimiter = ',', value_name = "NAME,...")]
    pub signals: Vec<String>,
    /// The PNG to draw [default: the first file's name with `-compare.png`].
    #[arg(long, value_name = "FILE.png")]
    pub out: Option<PathBuf>,
    /// Also write the table of differences to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    pub table: Option<PathBuf>,
    /// The plot's title [default: the signals].
    #[arg(long)]
    pub title: Option<String>,
}

/// One row of the table: a signal of a run against the reference.
struct Row<'a> {
    signal: &'a str,
    unit: &'a str,
    run: String,
    difference: Difference,
}

fn run_label(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |name| name.to_string_lossy().into_owned(),
    )
}

/// Signal `index` of `run` against its time.
fn series_of(run: &RunColumns, index: usize) -> Series<'_> {
    Series {
        time_s: &run.time_s,
        values: &run.columns[index].values,
    }
}

fn optional(value: Option<f64>) -> String {
    value.map_or_else(|| "n/a".to_owned(), value_text)
}

/// Runs `plot`.
pub fn compare(args: &CompareArgs) -> Result<(), Failure> {
    let signals: Vec<&str> = args.signals.iter().map(|s| s.trim()).collect();
    if let Some(empty) = signals.iter().position(|s| s.is_empty()) {
        return Err(Failure::BadInput(format!(
            "--signals: name {} of `{}` is empty",
            empty + 1,
            args.signals.join(",")
        )));
    }
    let out = args.out.clone().unwrap_or_else(|| {
        let first = &args.files[0];
        let stem = first
            .file_stem()
            .map_or("run".into(), |s| s.to_string_lossy());
        first.with_file_name(format!("{stem}-compare.png"))
    });
    if out.extension().is_none_or(|e| e != "png") {
        return Err(Failure::BadInput(format!(
            "--out `{}`: the plot is a PNG; give a name ending in `.png`",
            out.display()
        )));
    }
    let runs = args
        .files
        .iter()
        .map(|path| {
            RunColumns::read(path, &signals).map_err(|error| match error {
                crate::sim::ColumnsError::Read(..) => Failure::Io(error.to_string()),
                _ => Failure::BadInput(error.to_string()),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let reference = &runs[0];
    let mut rows = Vec::new();
    for (index, signal) in signals.iter().enumerate() {
        let unit = reference.columns[index].unit.as_str();
        for run in &runs[1..] {
            let column = &run.columns[index];
            if column.unit != unit {
                return Err(Failure::BadInput(format!(
                    "`{signal}` is in `{unit}` in {} but in `{}` in {}: compare signals in one unit",
                    reference.path.display(),
                    column.unit,
                    run.path.display()
                )));
            }
            let difference = difference(series_of(reference, index), series_of(run, index))
                .map_err(|error| {
                    Failure::BadInput(format!(
                        "`{signal}` of {} against {}: {error}",
                        run.path.display(),
                        reference.path.display()
                    ))
                })?;
            rows.push(Row {
                signal,
                unit,
                run: run_label(&run.path),
                difference,
            });
        }
    }
    let panels: Vec<Panel> = signals
        .iter()
        .enumerate()
        .map(|(index, signal)| Panel {
            label: match reference.columns[index].unit.as_str() {
                "" => (*signal).to_owned(),
                unit => format!("{signal} [{unit}]"),
            },
            lines: runs
                .iter()
                .map(|run| Line {
                    name: run_label(&run.path),
                    points: run
                        .time_s
                        .iter()
                        .copied()
                        .zip(run.columns[index].values.iter().copied())
                        .collect(),
                })
                .collect(),
            bands: Vec::new(),
        })
        .collect();
    let title = args.title.clone().unwrap_or_else(|| signals.join(", "));
    plot_overlay(&panels, &[], "time [s]", &title, &out)
        .map_err(|error| Failure::Io(format!("`{}`: {error}", out.display())))?;
    let table = table_text(&rows);
    if let Some(path) = &args.table {
        std::fs::write(path, &table)
            .map_err(|error| Failure::Io(format!("cannot write `{}`: {error}", path.display())))?;
    }
    println(format_args!(
        "plot of {} run(s): {}",
        runs.len(),
        out.display()
    ))?;
    if rows.is_empty() {
        return println("one run: nothing to compare it with");
    }
    println(format_args!(
        "differences from {} (NRMSE over its range; lag > 0: the run is later):",
        reference.path.display()
    ))?;
    for row in &rows {
        let d = &row.difference;
        let fixed = |value: Option<f64>, digits: usize| {
            value.map_or_else(|| "n/a".to_owned(), |v| format!("{v:.digits$}"))
        };
        println(format_args!(
            "  {} [{}] {}: NRMSE {}, peak {:.4} against {:.4} ({:+.4}), lag {} s",
            row.signal,
            row.unit,
            row.run,
            fixed(d.nrmse, 4),
            d.peak_run,
            d.peak_reference,
            d.peak_error,
            fixed(d.lag_s, 3),
        ))?;
    }
    Ok(())
}

/// The table of differences as CSV.
fn table_text(rows: &[Row<'_>]) -> String {
    let mut text = String::from("signal,unit,run,nrmse,peak_reference,peak_run,peak_error,lag_s\n");
    for row in rows {
        let d = &row.difference;
        let _ = writeln!(
            text,
            "{},{},{},{},{},{},{},{}",
            row.signal,
            row.unit,
            row.run,
            optional(d.nrmse),
            value_text(d.peak_reference),
            value_text(d.peak_run),
            value_text(d.peak_error),
            optional(d.lag_s),
        );
    }
    text
}
