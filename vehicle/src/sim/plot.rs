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
/// order, so line `i` of every panel has the same colour, over shaded bands of y.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Panel {
    /// The y axis description.
    pub label: String,
    /// The lines.
    pub lines: Vec<Line>,
    /// Ranges of y shaded behind the lines (expected bands), low and high.
    pub bands: Vec<(f64, f64)>,
}

/// A vertical line across every panel at `x` with a note beside it in the first panel
/// (where a run stopped early, say).
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Where, on the abscissa.
    pub x: f64,
    /// The note.
    pub note: String,
}

/// Points kept per line: a line with more is reduced to the smallest and largest
/// value in each of this many columns, so long traces draw their whole envelope.
const DRAWN_COLUMNS: usize = 1_000;

/// `points` reduced to each column's first, smallest, largest and last point, in
/// order, when there are more than four per column (a min/max envelope per pixel
/// column, so no peak is lost and the line has no gaps); unchanged otherwise.
fn decimated(points: &[(f64, f64)], x_start: f64, x_end: f64) -> Vec<(f64, f64)> {
    if points.len() <= 4 * DRAWN_COLUMNS || x_end <= x_start {
        return points.to_vec();
    }
    let width = (x_end - x_start) / DRAWN_COLUMNS as f64;
    let column = |x: f64| ((x - x_start) / width).floor() as i64;
    let mut kept = Vec::with_capacity(4 * DRAWN_COLUMNS);
    let mut start = 0;
    while start < points.len() {
        let here = column(points[start].0);
        let end = start + points[start..].partition_point(|p| column(p.0) == here);
        let chunk = &points[start..end.max(start + 1)];
        let by_value = |a: &&(f64, f64), b: &&(f64, f64)| a.1.total_cmp(&b.1);
        let low = chunk.iter().min_by(by_value).copied();
        let high = chunk.iter().max_by(by_value).copied();
        let mut extremes: Vec<(f64, f64)> =
            [chunk.first().copied(), low, high, chunk.last().copied()]
                .into_iter()
                .flatten()
                .collect();
        extremes.sort_by(|a, b| a.0.total_cmp(&b.0));
        extremes.dedup();
        kept.extend(extremes);
        start = end.max(start + 1);
    }
    kept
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
    described_at(mesh, x_desc, y_desc, 1)
}

/// [`described`] for a picture drawn `scale` times its final size.
fn described_at<'m, 'a, 'b, X, Y, DB>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
    x_desc: &str,
    y_desc: &str,
    scale: u32,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB>
where
    X: Ranged + ValueFormatter<X::ValueType>,
    Y: Ranged + ValueFormatter<Y::ValueType>,
    DB: DrawingBackend,
{
    mesh.x_desc(x_desc)
        .y_desc(y_desc)
        .label_style((FONT_NAME, 14 * scale))
        .axis_desc_style((FONT_NAME, 16 * scale))
}

/// How many times larger [`plot_overlay`] draws its picture before averaging each
/// block of pixels into one: plotters' bitmap backend draws lines without
/// anti-aliasing, and the average of a 2 × 2 block smooths their edges.
const SUPERSAMPLE: u32 = 2;

/// `pixels` (RGB, `width × height` at `scale` times the final size) averaged over each
/// `scale × scale` block.
fn downsampled(pixels: &[u8], (width, height): (u32, u32), scale: u32) -> Vec<u8> {
    let (w, h, k) = (width as usize, height as usize, scale as usize);
    let big_w = w * k;
    let mut small = vec![0_u8; w * h * 3];
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let mut sum = 0_u32;
                for dy in 0..k {
                    let row = (y * k + dy) * big_w;
                    for dx in 0..k {
                        sum += u32::from(pixels[(row + x * k + dx) * 3 + c]);
                    }
                }
                small[(y * w + x) * 3 + c] = ((sum + (k * k / 2) as u32) / (k * k) as u32) as u8;
            }
        }
    }
    small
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
            bands: Vec::new(),
        })
        .collect();
    plot_overlay(&panels, &[], x_label, title, path)
}

/// The panels one above the other, each with its lines overlaid and a legend of the
/// named ones and the `markers` across them, against an abscissa described by
/// `x_label` (from 0, or from the smallest x when it is negative), under `title` into
/// the PNG at `path` (taller for more than four panels).
pub fn plot_overlay(
    panels: &[Panel],
    markers: &[Marker],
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
    let size = (SIZE.0, SIZE.1.max(220 * panels.len() as u32));
    let k = SUPERSAMPLE;
    let mut pixels = vec![0_u8; (size.0 * k * size.1 * k * 3) as usize];
    draw_overlay(
        &mut pixels,
        (size.0 * k, size.1 * k),
        panels,
        markers,
        x_label,
        title,
        (x_start, x_end),
    )?;
    image::save_buffer(
        path,
        &downsampled(&pixels, size, k),
        size.0,
        size.1,
        image::ColorType::Rgb8,
    )
    .map_err(plot_error)
}

/// Draws [`plot_overlay`]'s picture at [`SUPERSAMPLE`] times its size into `pixels`.
fn draw_overlay(
    pixels: &mut [u8],
    size: (u32, u32),
    panels: &[Panel],
    markers: &[Marker],
    x_label: &str,
    title: &str,
    (x_start, x_end): (f64, f64),
) -> Result<(), PlotError> {
    let k = SUPERSAMPLE;
    let root = BitMapBackend::with_buffer(pixels, size).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    // A long title is set smaller so that it fits the width (glyphs average about
    // 0.55 of the font size).
    let fitting = (0.95 * f64::from(size.0) / (0.55 * title.chars().count().max(1) as f64)) as u32;
    let root = root
        .margin(6 * k, 0, 0, 0)
        .titled(title, (FONT_NAME, (24 * k).min(fitting)))
        .map_err(plot_error)?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (index, (panel, area)) in panels.iter().zip(&areas).enumerate() {
        let (low, high) = panel
            .lines
            .iter()
            .flat_map(|line| line.points.iter().map(|p| p.1))
            .chain(panel.bands.iter().flat_map(|&(lo, hi)| [lo, hi]))
            .filter(|v| v.is_finite())
            .fold((0.0_f64, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let margin = 0.05 * (high - low).max(1e-3);
        let mut chart = ChartBuilder::on(area)
            .margin(10 * k)
            .margin_right(30 * k)
            .x_label_area_size(35 * k)
            .y_label_area_size(70 * k)
            .build_cartesian_2d(x_start..x_end, (low - margin)..(high + margin))
            .map_err(plot_error)?;
        let ticks = tick_text(high - low);
        let mut mesh = chart.configure_mesh();
        mesh.y_label_formatter(&ticks);
        described_at(&mut mesh, x_label, &panel.label, k)
            .draw()
            .map_err(plot_error)?;
        chart
            .draw_series(panel.bands.iter().map(|&(lo, hi)| {
                Rectangle::new(
                    [(x_start, lo), (x_end, hi)],
                    RGBColor(255, 170, 60).mix(0.3).filled(),
                )
            }))
            .map_err(plot_error)?;
        let y_span = (low - margin, high + margin);
        for marker in markers {
            chart
                .draw_series(LineSeries::new(
                    [(marker.x, y_span.0), (marker.x, y_span.1)],
                    BLACK.stroke_width(k),
                ))
                .map_err(plot_error)?;
            if index > 0 {
                continue;
            }
            chart
                .draw_series([Text::new(
                    marker.note.clone(),
                    (marker.x, y_span.1),
                    (FONT_NAME, 13 * k).into_font().color(&BLACK).pos(
                        plotters::style::text_anchor::Pos::new(
                            plotters::style::text_anchor::HPos::Right,
                            plotters::style::text_anchor::VPos::Top,
                        ),
                    ),
                )])
                .map_err(plot_error)?;
        }
        for (index, line) in panel.lines.iter().enumerate() {
            let colour = COLOURS[index % COLOURS.len()];
            let finite: Vec<(f64, f64)> = line
                .points
                .iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect();
            let series = chart
                .draw_series(LineSeries::new(
                    decimated(&finite, x_start, x_end),
                    colour.stroke_width(2 * k),
                ))
                .map_err(plot_error)?;
            if !line.name.is_empty() {
                series.label(line.name.clone()).legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20 * k as i32, y)], colour.stroke_width(2 * k))
                });
            }
        }
        if panel.lines.iter().any(|line| !line.name.is_empty()) {
            chart
                .configure_series_labels()
                .label_font((FONT_NAME, 13 * k))
                .legend_area_size(30 * k)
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
    use super::{decimated, downsampled, tick_text, DRAWN_COLUMNS};

    #[test]
    fn supersampled_pixels_average_into_one() {
        // 4 × 2 pixels at twice the size: two blocks, one half black (so mid grey),
        // one white.
        let mut big = vec![255_u8; 4 * 2 * 3];
        for pixel in [0, 4] {
            big[pixel * 3..pixel * 3 + 3].copy_from_slice(&[0, 0, 0]);
        }
        assert_eq!(downsampled(&big, (2, 1), 2), [128, 128, 128, 255, 255, 255]);
    }

    #[test]
    fn long_lines_keep_every_column_s_extremes_in_order() {
        let points: Vec<(f64, f64)> = (0..100_000)
            .map(|k| {
                let t = k as f64 * 1e-4;
                (t, (50.0 * t).sin() + if k == 54_321 { 3.0 } else { 0.0 })
            })
            .collect();
        let kept = decimated(&points, 0.0, 10.0);
        assert!(kept.len() <= 4 * DRAWN_COLUMNS + 4, "{}", kept.len());
        assert!(kept.windows(2).all(|w| w[0].0 < w[1].0));
        let peak = kept.iter().fold(f64::MIN, |m, p| m.max(p.1));
        assert_eq!(peak, points[54_321].1, "the spike survives");
        let low = kept.iter().fold(f64::MAX, |m, p| m.min(p.1));
        assert!(low < -0.9999, "{low}");
        let short = &points[..1000];
        assert_eq!(decimated(short, 0.0, 10.0), short);
    }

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
