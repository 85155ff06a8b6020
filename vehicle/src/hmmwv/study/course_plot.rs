//! The plan view of a lane-course run: the cone lines of each lane, the course's
//! centreline and the path of the vehicle's centre of gravity, lateral position against
//! distance (the lateral axis is stretched so a lane is wide enough to read).

use std::path::Path;

use plotters::prelude::*;

use super::plot::{described, plot_error, register_embedded_font, FONT_NAME};
use super::{PlotError, Trajectory};
use crate::maneuver::{IsoLaneChangeCourse, Path as _};

/// Picture size, pixels.
const SIZE: (u32, u32) = (1200, 500);
/// Distance between the points of the drawn centreline, m.
const CENTRELINE_STEP_M: f64 = 0.25;

/// Draws `course` and the CG path of `trajectory` under `title` into the PNG at `path`.
pub fn plot_course_png(
    trajectory: &Trajectory,
    course: &IsoLaneChangeCourse,
    title: &str,
    path: &Path,
) -> Result<(), PlotError> {
    register_embedded_font();
    let samples = trajectory.samples();
    let x_end = samples.iter().map(|s| s.x_m).fold(course.end_m(), f64::max);
    let lanes = course.lanes();
    let (y_low, y_high) = samples
        .iter()
        .map(|s| s.y_m)
        .chain(lanes.iter().flat_map(|lane| {
            [
                lane.centre_m - 0.5 * lane.width_m,
                lane.centre_m + 0.5 * lane.width_m,
            ]
        }))
        .fold((0.0_f64, 0.0_f64), |(lo, hi), y| (lo.min(y), hi.max(y)));
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT_NAME, 22))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..x_end, (y_low - 0.5)..(y_high + 0.5))
        .map_err(plot_error)?;
    described(&mut chart.configure_mesh(), "X [m]", "Y [m]")
        .draw()
        .map_err(plot_error)?;
    let steps = (x_end / CENTRELINE_STEP_M).ceil() as usize;
    chart
        .draw_series(DashedLineSeries::new(
            (0..=steps).map(|i| {
                let x = (i as f64 * CENTRELINE_STEP_M).min(x_end);
                (x, course.lateral_m(x))
            }),
            6,
            4,
            RGBColor(150, 150, 150).stroke_width(1),
        ))
        .map_err(plot_error)?;
    for lane in &lanes {
        for side in [-0.5, 0.5] {
            let y = lane.centre_m + side * lane.width_m;
            chart
                .draw_series(LineSeries::new(
                    [(lane.start_m, y), (lane.end_m, y)],
                    RGBColor(230, 120, 0).stroke_width(3),
                ))
                .map_err(plot_error)?;
        }
    }
    chart
        .draw_series(LineSeries::new(
            samples.iter().map(|s| (s.x_m, s.y_m)),
            RGBColor(31, 119, 180).stroke_width(2),
        ))
        .map_err(plot_error)?;
    root.present().map_err(plot_error)
}
