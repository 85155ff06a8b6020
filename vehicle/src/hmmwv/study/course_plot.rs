//! The plan view of a lane-course run: the cone lines of each lane, the course's
//! centreline, the path of the vehicle's centre of gravity and of its footprint's four
//! corners (what the cone check judges), with a legend and each lane's verdict; lateral
//! position against distance (the lateral axis is stretched so a lane is wide enough to
//! read).

use std::path::Path;

use plotters::prelude::*;

use super::plot::{described, plot_error, register_embedded_font, FONT_NAME};
use super::{footprint_corners, LaneExcursion, PlotError, Trajectory, VehicleModel};
use crate::maneuver::{IsoLaneChangeCourse, Path as _};

/// Picture size, pixels.
const SIZE: (u32, u32) = (1200, 500);
/// Distance between the points of the drawn centreline, m.
const CENTRELINE_STEP_M: f64 = 0.25;

/// What the plot says of a lane.
pub fn lane_verdict(lane: &LaneExcursion) -> String {
    match (lane.reached, lane.max_excursion_m > 0.0) {
        (false, _) => "not reached".to_owned(),
        (true, false) => "clean".to_owned(),
        (true, true) => format!("cones struck, {:.2} m outside", lane.max_excursion_m),
    }
}

/// Draws `course`, the CG and footprint paths of `trajectory` of `model` and the
/// `excursions`' verdicts under `title` into the PNG at `path`.
pub fn plot_course_png<M: VehicleModel>(
    model: &M,
    trajectory: &Trajectory,
    course: &IsoLaneChangeCourse,
    excursions: &[LaneExcursion; 3],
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
            GREY.stroke_width(1),
        ))
        .map_err(plot_error)?
        .label("course centreline")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], GREY));
    for (index, (lane, excursion)) in lanes.iter().zip(excursions).enumerate() {
        for side in [-0.5, 0.5] {
            let y = lane.centre_m + side * lane.width_m;
            let cones = chart
                .draw_series(LineSeries::new(
                    [(lane.start_m, y), (lane.end_m, y)],
                    CONES.stroke_width(3),
                ))
                .map_err(plot_error)?;
            if index == 0 && side < 0.0 {
                cones.label("cone lines").legend(|(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], CONES.stroke_width(3))
                });
            }
        }
        chart
            .draw_series([Text::new(
                format!("{}: {}", LANE_NAMES[index], lane_verdict(excursion)),
                (lane.start_m, lane.centre_m + 0.5 * lane.width_m + 0.15),
                (FONT_NAME, 14).into_font(),
            )])
            .map_err(plot_error)?;
    }
    let corners: Vec<[(f64, f64); 4]> = samples
        .iter()
        .map(|s| footprint_corners(model, course.vehicle_width_m, s))
        .collect();
    for corner in 0..4 {
        let drawn = chart
            .draw_series(LineSeries::new(
                corners.iter().map(|c| c[corner]),
                FOOTPRINT.stroke_width(1),
            ))
            .map_err(plot_error)?;
        if corner == 0 {
            drawn
                .label("footprint corners")
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], FOOTPRINT));
        }
    }
    chart
        .draw_series(LineSeries::new(
            samples.iter().map(|s| (s.x_m, s.y_m)),
            CG_PATH.stroke_width(2),
        ))
        .map_err(plot_error)?
        .label("CG path")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], CG_PATH.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .label_font((FONT_NAME, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(plot_error)?;
    root.present().map_err(plot_error)
}

/// The lanes' names, in the course's order.
pub const LANE_NAMES: [&str; 3] = ["entry", "offset", "exit"];
/// Colours of the plan view.
const GREY: RGBColor = RGBColor(150, 150, 150);
const CONES: RGBColor = RGBColor(230, 120, 0);
const FOOTPRINT: RGBColor = RGBColor(120, 170, 220);
const CG_PATH: RGBColor = RGBColor(31, 119, 180);
