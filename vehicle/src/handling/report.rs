//! What a handling test hands back: named metrics with units, the table of the curve
//! or time history behind them, and the panels of its plot; written as `NAME.csv`
//! (the table), `NAME.toml` (the metrics) and `NAME.png` (the plot) side by side.

use std::fmt;
use std::path::{Path, PathBuf};

use crate::sim::{plot_panels, value_text};

/// One metric of a test.
#[derive(Clone, Debug, PartialEq)]
pub struct Metric {
    /// Key (snake case).
    pub name: &'static str,
    /// Unit (SI, or as stated).
    pub unit: &'static str,
    /// The value (`NaN` if the test could not measure it; [`Metric::note`] says why).
    pub value: f64,
    /// What it is, and how it was measured.
    pub note: String,
}

/// A test's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The test and its conditions, one line.
    pub title: String,
    /// The metrics, in the order they are printed.
    pub metrics: Vec<Metric>,
    /// Column names of the table, `name[unit]`.
    pub columns: Vec<String>,
    /// The table's rows.
    pub rows: Vec<Vec<f64>>,
    /// The plot's abscissa: a column of the table and its axis label.
    pub plot_x: (usize, String),
    /// The plot's panels: a column of the table each, with the panel's label.
    pub plot_y: Vec<(usize, String)>,
}

impl Report {
    /// The metric called `name`.
    pub fn metric(&self, name: &str) -> Option<f64> {
        self.metrics
            .iter()
            .find(|m| m.name == name)
            .map(|m| m.value)
    }

    /// The metrics as TOML: `title`, and per metric a table of value, unit and note.
    pub fn metrics_toml(&self) -> String {
        let mut text = format!("title = {}\n", toml_string(&self.title));
        for metric in &self.metrics {
            let value = if metric.value.is_finite() {
                value_text(metric.value)
            } else {
                "nan".to_owned()
            };
            text.push_str(&format!(
                "\n[{}]\nvalue = {value}\nunit = {}\nnote = {}\n",
                metric.name,
                toml_string(metric.unit),
                toml_string(&metric.note)
            ));
        }
        text
    }

    /// The table as CSV.
    pub fn table_csv(&self) -> String {
        let mut text = self.columns.join(",");
        text.push('\n');
        for row in &self.rows {
            let cells: Vec<String> = row.iter().map(|&v| value_text(v)).collect();
            text.push_str(&cells.join(","));
            text.push('\n');
        }
        text
    }

    /// Writes `csv` (ending in `.csv`), the metrics beside it (`.toml`) and the plot
    /// (`.png`); returns the three paths.
    pub fn write(&self, csv: &Path) -> Result<[PathBuf; 3], WriteError> {
        let toml = csv.with_extension("toml");
        let png = csv.with_extension("png");
        if let Some(dir) = csv.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| WriteError::io(dir, e))?;
        }
        std::fs::write(csv, self.table_csv()).map_err(|e| WriteError::io(csv, e))?;
        std::fs::write(&toml, self.metrics_toml()).map_err(|e| WriteError::io(&toml, e))?;
        let panels: Vec<(String, Vec<(f64, f64)>)> = self
            .plot_y
            .iter()
            .map(|(column, label)| {
                let (label, factor) = in_degrees(label);
                let points = self
                    .rows
                    .iter()
                    .map(|row| (row[self.plot_x.0], factor * row[*column]))
                    .collect();
                (label, points)
            })
            .collect();
        plot_panels(&panels, &self.plot_x.1, &self.title, &png)
            .map_err(|e| WriteError::io(&png, e))?;
        Ok([csv.to_path_buf(), toml, png])
    }
}

/// A plot label in SI radians relabelled in degrees, with the factor that converts its
/// values (the table and metrics stay in SI; angles read better in degrees).
fn in_degrees(label: &str) -> (String, f64) {
    for (si, shown) in [("[rad]", "[deg]"), ("[rad/s]", "[deg/s]")] {
        if let Some(stem) = label.strip_suffix(si) {
            return (format!("{stem}{shown}"), 180.0 / core::f64::consts::PI);
        }
    }
    (label.to_owned(), 1.0)
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}", self.title)?;
        let width = self.metrics.iter().map(|m| m.name.len()).max().unwrap_or(0);
        for metric in &self.metrics {
            let value = if metric.value.is_finite() {
                format!("{:.6}", metric.value)
            } else {
                "-".to_owned()
            };
            writeln!(
                f,
                "  {:<width$}  {value:>12} {:<14} {}",
                metric.name, metric.unit, metric.note
            )?;
        }
        Ok(())
    }
}

/// A file of the report could not be written.
#[derive(Debug)]
pub struct WriteError {
    /// The file.
    pub path: PathBuf,
    /// Why.
    pub reason: String,
}

impl WriteError {
    fn io(path: &Path, error: impl fmt::Display) -> Self {
        Self {
            path: path.to_path_buf(),
            reason: error.to_string(),
        }
    }
}

impl fmt::Display for WriteError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}`: {}", self.path.display(), self.reason)
    }
}

impl std::error::Error for WriteError {}

fn toml_string(text: &str) -> String {
    toml::Value::String(text.to_owned()).to_string()
}

#[cfg(test)]
mod tests {
    use super::in_degrees;

    #[test]
    fn radian_labels_are_shown_in_degrees() {
        assert_eq!(in_degrees("roll [rad]").0, "roll [deg]");
        assert_eq!(in_degrees("yaw rate [rad/s]").0, "yaw rate [deg/s]");
        assert!((in_degrees("steer [rad]").1 - 57.295_779_513_082_32).abs() < 1e-12);
        assert_eq!(
            in_degrees("load transfer, axle 1"),
            ("load transfer, axle 1".to_owned(), 1.0)
        );
    }
}
