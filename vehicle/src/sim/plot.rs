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

/// Line colours of successive panels.
const COLOURS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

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

/// Draws each signal (a label and its `(time, value)` points) in a panel of its own,
/// one above the other, under `title` into the PNG at `path`.
pub fn plot_signals(
    signals: &[(String, Vec<(f64, f64)>)],
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    plot_panels(signals, "time [s]", title, path)
}

/// [`plot_signals`] against any non-negative abscissa described by `x_label` (e.g. a
/// lateral acceleration in a steady-state circle).
pub fn plot_panels(
    signals: &[(String, Vec<(f64, f64)>)],
    x_label: &str,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    register_embedded_font();
    let t_end = signals
        .iter()
        .flat_map(|(_, points)| points.iter().map(|p| p.0))
        .fold(1e-3, f64::max);
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let root = root.titled(title, (FONT_NAME, 24)).map_err(plot_error)?;
    let areas = root.split_evenly((signals.len().max(1), 1));
    for (panel, ((label, points), area)) in signals.iter().zip(&areas).enumerate() {
        let (low, high) = points
            .iter()
            .map(|p| p.1)
            .filter(|v| v.is_finite())
            .fold((0.0_f64, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let margin = 0.05 * (high - low).max(1e-3);
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(30)
            .x_label_area_size(35)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_end, (low - margin)..(high + margin))
            .map_err(plot_error)?;
        described(&mut chart.configure_mesh(), x_label, label)
            .draw()
            .map_err(plot_error)?;
        chart
            .draw_series(LineSeries::new(
                points.iter().copied().filter(|p| p.1.is_finite()),
                COLOURS[panel % COLOURS.len()].stroke_width(2),
            ))
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)
}
