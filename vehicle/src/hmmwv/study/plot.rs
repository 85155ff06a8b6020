//! One PNG per study run: the handwheel input, lateral acceleration, yaw rate, roll
//! and sideslip against time, one panel each, in the study's display units, with a
//! marker where a run stopped early and the expected bands of `validate` shaded; drawn by [`crate::sim::plot_overlay`] (other runs
//! choose their own [`Channels`]).

use std::path::Path;

use super::{Band, Quantity, Sample, Trajectory};
pub(super) use crate::sim::plot::{described, plot_error, register_embedded_font, FONT_NAME, SIZE};
use crate::sim::{plot_overlay, Line, Marker, Panel, PlotError};

/// A sample's value of one channel.
pub(super) type Channel = Box<dyn Fn(&Sample) -> f64>;

/// One panel of a study plot: its axis label and its lines, each a named channel of the
/// samples (an empty name has no legend entry).
pub(super) struct Channels {
    pub label: &'static str,
    pub lines: Vec<(&'static str, Channel)>,
}

/// The panels of a run of the handling study.
fn handling_channels() -> [Channels; 5] {
    [
        Channels {
            label: "handwheel [deg]",
            lines: vec![("", Box::new(|s| s.handwheel_deg))],
        },
        Channels {
            label: "lateral acceleration [g]",
            lines: vec![("", Box::new(|s| s.lateral_accel_g))],
        },
        Channels {
            label: "yaw rate [deg/s]",
            lines: vec![("", Box::new(|s| s.yaw_rate_deg_s))],
        },
        Channels {
            label: "roll [deg]",
            lines: vec![("", Box::new(|s| s.roll_deg))],
        },
        Channels {
            label: "sideslip [deg]",
            lines: vec![("", Box::new(|s| s.sideslip_deg))],
        },
    ]
}

/// The handling panel a band's quantity is drawn in.
fn band_panel(quantity: Quantity) -> usize {
    match quantity {
        Quantity::LateralAccelG => 1,
        Quantity::YawRateDegS => 2,
        Quantity::RollDeg => 3,
    }
}

/// Draws the handling panels of `trajectory` under `title`, with `markers` and the
/// expected `bands` (magnitudes, shaded on the side of the run's own peak), into the PNG
/// at `path`.
pub fn plot_png(
    trajectory: &Trajectory,
    title: &str,
    markers: &[Marker],
    bands: &[Band],
    path: &Path,
) -> Result<(), PlotError> {
    let channels = handling_channels();
    let mut panels = panels(trajectory, &channels);
    for band in bands {
        let panel = &mut panels[band_panel(band.quantity)];
        let peak = panel.lines[0].points.iter().fold(0.0_f64, |kept, p| {
            if p.1.abs() > kept.abs() {
                p.1
            } else {
                kept
            }
        });
        let sign = if peak < 0.0 { -1.0 } else { 1.0 };
        let (a, b) = (sign * band.low, sign * band.high);
        panel.bands.push((a.min(b), a.max(b)));
    }
    plot_overlay(&panels, markers, "time [s]", title, path)
}

/// Draws `channels` of `trajectory`, one panel above the other, under `title` with
/// `markers` into the PNG at `path`.
pub(super) fn plot_channels(
    trajectory: &Trajectory,
    title: &str,
    markers: &[Marker],
    path: &Path,
    channels: &[Channels],
) -> Result<(), PlotError> {
    plot_overlay(
        &panels(trajectory, channels),
        markers,
        "time [s]",
        title,
        path,
    )
}

/// The panels of `channels` over the samples of `trajectory`.
fn panels(trajectory: &Trajectory, channels: &[Channels]) -> Vec<Panel> {
    let samples = trajectory.samples();
    channels
        .iter()
        .map(|channels| Panel {
            label: channels.label.to_owned(),
            lines: channels
                .lines
                .iter()
                .map(|(name, value)| Line {
                    name: (*name).to_owned(),
                    points: samples.iter().map(|s| (s.time_s, value(s))).collect(),
                })
                .collect(),
            bands: Vec::new(),
        })
        .collect()
}
