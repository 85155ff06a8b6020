//! The PNGs of a ride run: time histories (body vertical and pitch acceleration, and
//! per corner the suspension travel, tire load and road height) and the PSD of the body
//! vertical acceleration on log–log axes; and the transmissibility plot of `hmmwv
//! linearize`.

use std::path::Path;

use plotters::prelude::*;

use super::plot::{
    described, plot_channels, plot_error, register_embedded_font, Channel, Channels, FONT_NAME,
    SIZE,
};
use super::{PlotError, Sample, Trajectory, Transmissibility, VehicleModel};
use crate::signal::Psd;

/// Frequency band shown in the PSD plot, Hz (the ISO 2631-1 band is 0.5–80 Hz).
const PSD_BAND_HZ: (f64, f64) = (0.2, 100.0);

/// Log-axis labels as powers of ten.
fn exponent(value: &f64) -> String {
    format!("{value:.0e}")
}

/// The panels of a ride run of model `M`: body accelerations, and per corner the
/// suspension travel (extension positive), the tire load and the road under the tire.
fn ride_channels<M: VehicleModel>() -> [Channels; 5] {
    let per_corner = |value: fn(&Sample, usize) -> f64| {
        CORNERS
            .iter()
            .enumerate()
            .map(|(index, name)| -> (&'static str, Channel) {
                (*name, Box::new(move |s: &Sample| value(s, index)))
            })
            .collect()
    };
    [
        Channels {
            label: "body vertical accel. [m/s^2]",
            lines: vec![("", Box::new(|s: &Sample| s.outputs[M::OUT_BODY_ACCEL[0]]))],
        },
        Channels {
            label: "pitch accel. [rad/s^2]",
            lines: vec![("", Box::new(|s: &Sample| s.outputs[M::OUT_BODY_ACCEL[1]]))],
        },
        Channels {
            label: "travel, extension + [mm]",
            lines: per_corner(|s, i| 1e3 * s.outputs[M::OUT_SUSPENSION_TRAVEL[i]]),
        },
        Channels {
            label: "tire load [kN]",
            lines: per_corner(|s, i| 1e-3 * s.tire_load_n[i]),
        },
        Channels {
            label: "road height [mm]",
            lines: per_corner(|s, i| 1e3 * s.inputs[M::IN_ROAD[i]]),
        },
    ]
}

/// The corners, in the order of the per-corner arrays.
const CORNERS: [&str; 4] = ["fl", "fr", "rl", "rr"];

/// Draws the time histories of the ride run `trajectory` of model `M` into `path`.
pub fn plot_ride_png<M: VehicleModel>(
    trajectory: &Trajectory,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    plot_channels(trajectory, title, &[], path, &ride_channels::<M>())
}

/// Draws `psd` (m²/s⁴ per Hz against Hz) on log–log axes under `title` into `path`.
pub fn plot_psd_png(psd: &Psd, title: &str, path: &Path) -> Result<(), PlotError> {
    register_embedded_font();
    let points: Vec<(f64, f64)> = psd
        .frequency
        .iter()
        .zip(&psd.density)
        .filter(|(f, d)| (PSD_BAND_HZ.0..=PSD_BAND_HZ.1).contains(*f) && **d > 0.0)
        .map(|(&f, &d)| (f, d))
        .collect();
    let (low, high) = points
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), &(_, d)| {
            (lo.min(d), hi.max(d))
        });
    let (low, high) = if points.is_empty() {
        (1e-6, 1.0)
    } else {
        (low * 0.5, high * 2.0)
    };
    let root = BitMapBackend::new(path, (SIZE.0, SIZE.1 / 2)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT_NAME, 22))
        .margin(10)
        .margin_right(30)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(
            (PSD_BAND_HZ.0..PSD_BAND_HZ.1).log_scale(),
            (low..high).log_scale(),
        )
        .map_err(plot_error)?;
    described(
        chart.configure_mesh().y_label_formatter(&exponent),
        "frequency [Hz]",
        "PSD of body vertical accel. [(m/s^2)^2/Hz]",
    )
    .draw()
    .map_err(plot_error)?;
    chart
        .draw_series(LineSeries::new(
            points,
            RGBColor(31, 119, 180).stroke_width(2),
        ))
        .map_err(plot_error)?;
    root.present().map_err(plot_error)
}

/// Colours of the corners fl, fr, rl, rr.
const CORNER_COLOURS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
];

/// Draws the body-acceleration and tire-load gains of `gains` per corner on log–log
/// axes, one panel each, under `title` into `path`.
pub fn plot_transmissibility_png(
    gains: &Transmissibility,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    register_embedded_font();
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let root = root.titled(title, (FONT_NAME, 24)).map_err(plot_error)?;
    let panels = [
        ("body vertical accel. / road [(m/s^2)/m]", &gains.body_accel),
        ("tire load / road [N/m]", &gains.tire_load),
    ];
    let f_low = gains.frequency_hz.first().copied().unwrap_or(0.1);
    let f_high = gains
        .frequency_hz
        .last()
        .copied()
        .unwrap_or(100.0)
        .max(f_low * 2.0);
    for (area, (label, series)) in root.split_evenly((2, 1)).iter().zip(panels) {
        let values = series
            .iter()
            .flatten()
            .filter(|v| v.is_finite() && **v > 0.0);
        let (low, high) = values.fold((f64::INFINITY, 0.0_f64), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
        let (low, high) = if high > 0.0 {
            (low * 0.5, high * 2.0)
        } else {
            (1e-3, 1.0)
        };
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(30)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d((f_low..f_high).log_scale(), (low..high).log_scale())
            .map_err(plot_error)?;
        described(
            chart.configure_mesh().y_label_formatter(&exponent),
            "frequency [Hz]",
            label,
        )
        .draw()
        .map_err(plot_error)?;
        for ((corner, gain), colour) in ["fl", "fr", "rl", "rr"]
            .iter()
            .zip(series)
            .zip(CORNER_COLOURS)
        {
            chart
                .draw_series(LineSeries::new(
                    gains.frequency_hz.iter().copied().zip(gain.iter().copied()),
                    colour.stroke_width(2),
                ))
                .map_err(plot_error)?
                .label(*corner)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font((FONT_NAME, 14))
            .background_style(WHITE)
            .border_style(BLACK)
            .draw()
            .map_err(plot_error)?;
    }
    root.present().map_err(plot_error)
}
