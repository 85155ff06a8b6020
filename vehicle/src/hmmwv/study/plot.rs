//! One PNG per study run: roll angle, lateral acceleration and yaw rate against time,
//! in three panels, in the study's display units (other runs choose their own panels),
//! on the drawing helpers of [`crate::sim::plot`].

use std::path::Path;

use plotters::prelude::*;

use super::{Sample, Trajectory};
pub(super) use crate::sim::plot::{described, plot_error, register_embedded_font, FONT_NAME, SIZE};
use crate::sim::PlotError;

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
