//! One PNG per run: roll angle, lateral acceleration and yaw rate against time, in
//! three panels (other runs choose their own panels). Text is drawn with an embedded
//! subset of DejaVu Sans (ASCII and °), so no system fonts are needed.

use std::fmt;
use std::path::Path;
use std::sync::Once;

use plotters::chart::MeshStyle;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use super::{Sample, Trajectory};

/// DejaVu Sans reduced to ASCII, `°`, `·` and `−` (Bitstream Vera licence, see
/// `assets/DejaVuSans-LICENSE.txt`).
const FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans-subset.ttf");
pub(super) const FONT_NAME: &str = "sans-serif";

/// Picture size, pixels.
pub(super) const SIZE: (u32, u32) = (1000, 900);

/// Why a plot could not be drawn.
#[derive(Debug)]
pub struct PlotError(String);

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot draw the plot: {}", self.0)
    }
}

impl std::error::Error for PlotError {}

pub(super) fn plot_error(error: impl fmt::Display) -> PlotError {
    PlotError(error.to_string())
}

pub(super) fn register_embedded_font() {
    static REGISTER: Once = Once::new();
    REGISTER.call_once(|| {
        // The font is a constant known to parse, so registering it cannot fail.
        let _ = register_font(FONT_NAME, FontStyle::Normal, FONT);
    });
}

/// The axis descriptions of a chart's mesh in the embedded font at the sizes every plot
/// uses.
pub(super) fn described<'m, 'a, 'b, X, Y, DB>(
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

/// One panel: a channel of the samples with its axis label.
pub(super) struct Panel {
    pub label: &'static str,
    pub value: fn(&Sample) -> f64,
    pub colour: RGBColor,
}

const PANELS: [Panel; 3] = [
    Panel {
        label: "roll [deg]",
        value: |sample| sample.roll_deg,
        colour: RGBColor(31, 119, 180),
    },
    Panel {
        label: "lateral acceleration [g]",
        value: |sample| sample.lateral_accel_g,
        colour: RGBColor(214, 39, 40),
    },
    Panel {
        label: "yaw rate [deg/s]",
        value: |sample| sample.yaw_rate_deg_s,
        colour: RGBColor(44, 160, 44),
    },
];

/// Draws the three panels of `trajectory` under `title` into the PNG at `path`.
pub fn plot_png(trajectory: &Trajectory, title: &str, path: &Path) -> Result<(), PlotError> {
    plot_panels(trajectory, title, path, &PANELS)
}

/// Draws `panels` of `trajectory`, one above the other, under `title` into the PNG at
/// `path`.
pub(super) fn plot_panels(
    trajectory: &Trajectory,
    title: &str,
    path: &Path,
    panels: &[Panel],
) -> Result<(), PlotError> {
    register_embedded_font();
    let samples = trajectory.samples();
    let t_end = samples.last().map_or(1.0, |s| s.time_s).max(1e-3);
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let root = root.titled(title, (FONT_NAME, 24)).map_err(plot_error)?;
    for (area, panel) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
        let (low, high) = samples
            .iter()
            .map(panel.value)
            .fold((0.0_f64, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let margin = 0.05 * (high - low).max(1e-3);
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(30)
            .x_label_area_size(35)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_end, (low - margin)..(high + margin))
            .map_err(plot_error)?;
        described(&mut chart.configure_mesh(), "time [s]", panel.label)
            .draw()
            .map_err(plot_error)?;
        chart
            .draw_series(LineSeries::new(
                samples.iter().map(|s| (s.time_s, (panel.value)(s))),
                panel.colour.stroke_width(2),
            ))
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)
}
