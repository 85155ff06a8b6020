//! The PNGs of a ride run: time histories (body vertical and pitch acceleration, and
//! per corner the suspension travel, tire load and road height) and the PSD of the body
//! vertical acceleration on log–log axes, weighted and not; and the transmissibility plot of `hmmwv
//! linearize`.

use std::path::Path;

use plotters::prelude::*;

use super::plot::{
    described, plot_channels, plot_error, register_embedded_font, Channel, Channels, FONT_NAME,
    SIZE,
};
use super::{PlotError, Sample, Trajectory, Transmissibility, VehicleModel};
use crate::signal::{Psd, Weighting};

/// Frequency band shown in the PSD plot, Hz: the ISO 2631-1 band.
const PSD_BAND_HZ: (f64, f64) = (0.5, 80.0);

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

/// Draws `psd` (m²/s⁴ per Hz against Hz) on log–log axes over the ISO 2631-1 band
/// (0.5–80 Hz, cut at the Nyquist frequency), with the same PSD weighted by `W_k`²
/// (what the comfort figure integrates) and, for a random road, a line at the road
/// generator's cut-off `road_cutoff_hz`, under `title` into `path`.
pub fn plot_psd_png(
    psd: &Psd,
    road_cutoff_hz: Option<f64>,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    register_embedded_font();
    let nyquist = psd.frequency.last().copied().unwrap_or(PSD_BAND_HZ.1);
    let band = (
        PSD_BAND_HZ.0,
        PSD_BAND_HZ.1.min(nyquist).max(PSD_BAND_HZ.0 * 2.0),
    );
    let points: Vec<(f64, f64)> = psd
        .frequency
        .iter()
        .zip(&psd.density)
        .filter(|(f, d)| (band.0..=band.1).contains(*f) && **d > 0.0)
        .map(|(&f, &d)| (f, d))
        .collect();
    let weighted: Vec<(f64, f64)> = points
        .iter()
        .map(|&(f, d)| (f, d * Weighting::WK.gain(f).powi(2)))
        .filter(|&(_, d)| d > 0.0)
        .collect();
    let (low, high) = points
        .iter()
        .chain(&weighted)
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), &(_, d)| {
            (lo.min(d), hi.max(d))
        });
    // Four decades below the peak are shown: a PSD falls far faster than that beyond
    // the road's cut-off, into numbers that say nothing.
    let (low, high) = if points.is_empty() {
        (1e-6, 1.0)
    } else {
        ((low * 0.5).max(high * 1e-4), high * 2.0)
    };
    let root = BitMapBackend::new(path, (SIZE.0, SIZE.1 / 2)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT_NAME, 22))
        .margin(10)
        .margin_right(30)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d((band.0..band.1).log_scale(), (low..high).log_scale())
        .map_err(plot_error)?;
    described(
        chart.configure_mesh().y_label_formatter(&exponent),
        "frequency [Hz]",
        "PSD of body vertical accel. [(m/s^2)^2/Hz]",
    )
    .draw()
    .map_err(plot_error)?;
    let clipped = |points: Vec<(f64, f64)>| {
        points
            .into_iter()
            .map(move |(f, d)| (f, d.max(low)))
            .collect::<Vec<_>>()
    };
    for (name, line, colour) in [
        ("a_z", clipped(points), CORNER_COLOURS[0]),
        (
            "a_z weighted by W_k (ISO 2631-1)",
            clipped(weighted),
            CORNER_COLOURS[3],
        ),
    ] {
        chart
            .draw_series(LineSeries::new(line, colour.stroke_width(2)))
            .map_err(plot_error)?
            .label(name)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
    }
    if let Some(cutoff) = road_cutoff_hz.filter(|f| (band.0..=band.1).contains(f)) {
        chart
            .draw_series(LineSeries::new(
                [(cutoff, low), (cutoff, high)],
                BLACK.stroke_width(1),
            ))
            .map_err(plot_error)?
            .label(format!("road generator's cut-off, {cutoff:.1} Hz"))
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .label_font((FONT_NAME, 14))
        .background_style(WHITE)
        .border_style(BLACK)
        .draw()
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

/// The distinct curves among the corners' `series`, each with the corners that share
/// it (`fl = fr` when the left and right corners respond alike, as they do on a
/// symmetric vehicle), in corner order.
fn distinct_curves(series: &[Vec<f64>]) -> Vec<(String, &Vec<f64>)> {
    let same = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 1e-9 * x.abs().max(y.abs()))
    };
    let mut curves: Vec<(String, &Vec<f64>)> = Vec::new();
    for (corner, gain) in CORNERS.iter().zip(series) {
        match curves.iter_mut().find(|(_, kept)| same(kept, gain)) {
            Some((names, _)) => {
                names.push_str(" = ");
                names.push_str(corner);
            }
            None => curves.push(((*corner).to_owned(), gain)),
        }
    }
    curves
}

/// Draws the body-acceleration and tire-load gains of `gains` per corner on log–log
/// axes, one panel each (the units of `hmmwv linearize`'s table), one line per distinct
/// response, under `title` into `path`.
pub fn plot_transmissibility_png(
    gains: &Transmissibility,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    register_embedded_font();
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let root = root.titled(title, (FONT_NAME, 24)).map_err(plot_error)?;
    let in_kilo =
        |series: &[Vec<f64>; 4]| series.clone().map(|g| g.iter().map(|v| 1e-3 * v).collect());
    let panels = [
        (
            "body vertical accel. / road [(m/s^2)/m]",
            gains.body_accel.clone(),
        ),
        ("tire load / road [kN/m]", in_kilo(&gains.tire_load)),
    ];
    let f_low = gains.frequency_hz.first().copied().unwrap_or(0.1);
    let f_high = gains
        .frequency_hz
        .last()
        .copied()
        .unwrap_or(100.0)
        .max(f_low * 2.0);
    for (area, (label, series)) in root.split_evenly((2, 1)).iter().zip(&panels) {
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
        for ((corners, gain), colour) in distinct_curves(series).into_iter().zip(CORNER_COLOURS) {
            chart
                .draw_series(LineSeries::new(
                    gains.frequency_hz.iter().copied().zip(gain.iter().copied()),
                    colour.stroke_width(2),
                ))
                .map_err(plot_error)?
                .label(corners)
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

#[cfg(test)]
mod tests {
    use super::distinct_curves;

    #[test]
    fn corners_that_respond_alike_share_one_line() {
        let front = vec![1.0, 2.0, 3.0];
        let rear = vec![1.0, 2.5, 3.0];
        let series = [front.clone(), front.clone(), rear.clone(), rear.clone()];
        let names: Vec<String> = distinct_curves(&series).into_iter().map(|c| c.0).collect();
        assert_eq!(names, ["fl = fr", "rl = rr"]);
        let apart = [front.clone(), rear.clone(), front, rear];
        let names: Vec<String> = distinct_curves(&apart).into_iter().map(|c| c.0).collect();
        assert_eq!(names, ["fl = rl", "fr = rr"]);
    }
}
