//! PNG plots of chosen signals against time, one panel per signal, and the drawing
//! helpers every plot shares. Text is drawn with an embedded subset of DejaVu Sans
//! (ASCII and °), so no system fonts are needed.

use std::fmt;
use std::path::Path;
use std::sync::Once;

use plotters::chart::MeshStyle;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

/// DejaVu Sans reduced to ASCII, `°`, `·` and `−` (Bitstream Vera licence, see
/// `assets/DejaVuSans-LICENSE.txt`).
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans-subset.ttf");
/// The embedded font's family name.
pub(crate) const FONT_NAME: &str = "sans-serif";

/// Picture size, pixels.
pub(crate) const SIZE: (u32, u32) = (1000, 900);

/// Line colours of successive lines of a panel (matplotlib's "tab10").
const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// One line of a panel: its legend entry (none when empty) and its `(x, y)` points.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Line {
    /// Legend entry; an empty name has none.
    pub name: String,
    /// The points; non-finite values are left out.
    pub points: Vec<(f64, f64)>,
}

/// One panel of a plot: its axis label and its lines, drawn in the colours of their
/// order, so line `i` of every panel has the same colour.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Panel {
    /// The y axis description.
    pub label: String,
    /// The lines.
    pub lines: Vec<Line>,
}

/// Why a plot could not be drawn.
#[derive(Debug)]
pub struct PlotError(String);

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot draw the plot: {}", self.0)
    }
}

impl std::error::Error for PlotError {}

pub(crate) fn plot_error(error: impl fmt::Display) -> PlotError {
    PlotError(error.to_string())
}

pub(crate) fn register_embedded_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // The font is a constant known to parse, so registering it cannot fail.
        let _ = register_font(FONT_NAME, FontStyle::Normal, FONT);
    });
}

/// The axis descriptions of a chart's mesh in the embedded font at the sizes every plot
/// uses.
pub(crate) fn described<'m, 'a, 'b, X, Y, DB>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
    x_desc: &str,
    y_desc: &str,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB>
where
    X: Ranged + ValueFormatter<X::ValueType>,
    Y: Ranged + ValueFormatter<Y::ValueType>,
    DB: DrawingBackend,
{
    mesh.x_desc(x_desc)
        .y_desc(y_desc)
        .label_style((FONT_NAME, 14))
        .axis_desc_style((FONT_NAME, 16))
}

/// Tick labels for an axis spanning `span`: enough decimals for a tenth of the span,
/// trailing zeros dropped, and never `-0`.
pub(crate) fn tick_text(span: f64) -> impl Fn(&f64) -> String {
    let decimals = if span > 0.0 && span.is_finite() {
        (1.0 - (span / 10.0).log10().floor()).clamp(0.0, 12.0) as usize
    } else {
        3
    };
    move |value| {
        let text = format!("{value:.decimals$}");
        let text = if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.')
        } else {
            &text
        };
        match text {
            "-0" => "0".to_owned(),
            other => other.to_owned(),
        }
    }
}

/// Draws each signal (a label and its `(time, value)` points) in a panel of its own,
/// one above the other, under `title` into the PNG at `path`.
pub fn plot_signals(
    signals: &[(String, Vec<(f64, f64)>)],
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    plot_panels(signals, "time [s]", title, path)
}

/// [`plot_signals`] against any abscissa described by `x_label` (e.g. a lateral
/// acceleration in a steady-state circle).
pub fn plot_panels(
    signals: &[(String, Vec<(f64, f64)>)],
    x_label: &str,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    let panels: Vec<Panel> = signals
        .iter()
        .map(|(label, points)| Panel {
            label: label.clone(),
            lines: vec![Line {
                name: String::new(),
                points: points.clone(),
            }],
        })
        .collect();
    plot_overlay(&panels, x_label, title, path)
}

/// The panels one above the other, each with its lines overlaid and a legend of the
/// named ones, against an abscissa described by `x_label` (from 0, or from the smallest
/// x when it is negative), under `title` into the PNG at `path`.
pub fn plot_overlay(
    panels: &[Panel],
    x_label: &str,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    register_embedded_font();
    let xs = || {
        panels
            .iter()
            .flat_map(|panel| &panel.lines)
            .flat_map(|line| line.points.iter().map(|p| p.0))
            .filter(|x| x.is_finite())
    };
    let x_end = xs().fold(1e-3, f64::max);
    let x_start = xs().fold(0.0, f64::min);
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let root = root.titled(title, (FONT_NAME, 24)).map_err(plot_error)?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (panel, area) in panels.iter().zip(&areas) {
        let (low, high) = panel
            .lines
            .iter()
            .flat_map(|line| line.points.iter().map(|p| p.1))
            .filter(|v| v.is_finite())
            .fold((0.0_f64, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let margin = 0.05 * (high - low).max(1e-3);
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(30)
            .x_label_area_size(35)
            .y_label_area_size(70)
            .build_cartesian_2d(x_start..x_end, (low - margin)..(high + margin))
            .map_err(plot_error)?;
        let ticks = tick_text(high - low);
        let mut mesh = chart.configure_mesh();
        mesh.y_label_formatter(&ticks);
        described(&mut mesh, x_label, &panel.label)
            .draw()
            .map_err(plot_error)?;
        for (index, line) in panel.lines.iter().enumerate() {
            let colour = COLOURS[index % COLOURS.len()];
            let series = chart
                .draw_series(LineSeries::new(
                    line.points
                        .iter()
                        .copied()
                        .filter(|p| p.0.is_finite() && p.1.is_finite()),
                    colour.stroke_width(2),
                ))
                .map_err(plot_error)?;
            if !line.name.is_empty() {
                series.label(line.name.clone()).legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            }
        }
        if panel.lines.iter().any(|line| !line.name.is_empty()) {
            chart
                .configure_series_labels()
                .label_font((FONT_NAME, 13))
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(plot_error)?;
        }
    }
    root.present().map_err(plot_error)
}

#[cfg(test)]
mod tests {
    use super::tick_text;

    #[test]
    fn tick_labels_have_the_span_s_decimals_and_no_negative_zero() {
        let ticks = tick_text(25.0);
        assert_eq!(ticks(&-0.0), "0");
        assert_eq!(ticks(&-0.04), "0");
        assert_eq!(ticks(&12.5), "12.5");
        assert_eq!(ticks(&10.0), "10");
        let fine = tick_text(0.002);
        assert_eq!(fine(&0.0015), "0.0015");
        assert_eq!(fine(&-0.000_001), "0");
    }
}
