//! The ISO 3888-1 course geometry and the pure-pursuit driver's geometry: lane widths
//! from the vehicle width, a centreline continuous from lane to lane, and a driver that
//! holds a straight path, turns towards an offset one, and respects the steering lock.

use approx::assert_relative_eq;
use vehicle::maneuver::{
    IsoLaneChangeCourse, Path, Pose, PoseSteering, PurePursuit, SteeringGeometry,
};

const GEOMETRY: SteeringGeometry = SteeringGeometry {
    wheelbase_m: 3.378,
    cg_to_rear_axle_m: 1.745,
    steering_ratio: 18.0,
};

fn pose(y_m: f64, heading_rad: f64) -> Pose {
    Pose {
        x_m: 0.0,
        y_m,
        heading_rad,
        speed_mps: 20.0,
        lateral_speed_mps: 0.0,
        yaw_rate_rps: 0.0,
    }
}

/// A straight path at a fixed lateral position.
struct Line(f64);

impl Path for Line {
    fn lateral_m(&self, _x_m: f64) -> f64 {
        self.0
    }
}

#[test]
fn the_lanes_follow_the_vehicle_width_and_the_section_lengths() {
    let course = IsoLaneChangeCourse::default();
    let [entry, offset, exit] = course.lanes();
    assert_relative_eq!(entry.width_m, 1.1 * 2.16 + 0.25, epsilon = 1e-12);
    assert_relative_eq!(offset.width_m, 1.2 * 2.16 + 0.25, epsilon = 1e-12);
    assert_relative_eq!(exit.width_m, 1.3 * 2.16 + 0.25, epsilon = 1e-12);
    assert_eq!((entry.start_m, entry.end_m), (50.0, 65.0));
    assert_eq!((offset.start_m, offset.end_m), (95.0, 120.0));
    assert_eq!((exit.start_m, exit.end_m), (145.0, 160.0));
    assert_eq!(offset.centre_m, 3.5);
    let stretched = IsoLaneChangeCourse {
        length_scale: 2.0,
        ..course
    };
    assert_eq!(stretched.end_m() - stretched.start_m, 2.0 * 110.0);
}

#[test]
fn the_centreline_runs_through_every_lane_and_is_continuous() {
    let course = IsoLaneChangeCourse::default();
    for lane in course.lanes() {
        for x in [lane.start_m, 0.5 * (lane.start_m + lane.end_m), lane.end_m] {
            assert_relative_eq!(course.lateral_m(x), lane.centre_m, epsilon = 1e-12);
            assert_eq!(lane.excursion_m(course.lateral_m(x)), 0.0);
        }
    }
    let largest_jump = (0..20_000)
        .map(|i| {
            let x = 40.0 + 0.01 * f64::from(i);
            (course.lateral_m(x + 0.01) - course.lateral_m(x)).abs()
        })
        .fold(0.0, f64::max);
    // The steepest slope of a cosine blend, over the 25 m return, is π·3.5/(2·25) ≈ 0.22.
    assert!(largest_jump < 0.01 * 0.23, "{largest_jump}");
    let lane = course.lanes()[1];
    assert_relative_eq!(
        lane.excursion_m(lane.centre_m + 0.5 * lane.width_m + 0.3),
        0.3,
        epsilon = 1e-12
    );
}

#[test]
fn pure_pursuit_holds_a_straight_path_and_turns_towards_an_offset_one() {
    let on_path = PurePursuit::new(Line(0.0), GEOMETRY, 0.5, 0.0);
    assert_eq!(on_path.handwheel_rad(&pose(0.0, 0.0)), 0.0);
    let left = PurePursuit::new(Line(1.0), GEOMETRY, 0.5, 0.0);
    let steer = left.road_wheel_rad(&pose(0.0, 0.0));
    // The circle through the rear axle, tangent to the heading, and the point 10 m
    // ahead and 1 m left: curvature 2·1/(10² + 1²).
    assert_relative_eq!(steer, (3.378 * 2.0 / 101.0_f64).atan(), epsilon = 1e-12);
    assert_relative_eq!(
        left.handwheel_rad(&pose(0.0, 0.0)),
        18.0 * steer,
        epsilon = 1e-12
    );
    // Already turned towards the path: less steer.
    assert!(left.road_wheel_rad(&pose(0.0, 0.05)) < steer);
}

#[test]
fn prediction_moves_the_pose_along_the_arc_and_the_lock_limits_the_handwheel() {
    let turning = Pose {
        yaw_rate_rps: 0.5,
        lateral_speed_mps: 1.0,
        ..pose(0.0, 0.0)
    };
    let ahead = turning.predicted(0.2);
    assert_relative_eq!(ahead.heading_rad, 0.1, epsilon = 1e-12);
    assert_relative_eq!(
        ahead.x_m,
        0.2 * (20.0 * 0.05_f64.cos() - 0.05_f64.sin()),
        epsilon = 1e-12
    );
    assert_relative_eq!(
        ahead.y_m,
        0.2 * (20.0 * 0.05_f64.sin() + 0.05_f64.cos()),
        epsilon = 1e-12
    );
    // Standing, heading almost right, the path 3 m left at the shortest preview (5 m):
    // the circle needs about 52° of road-wheel angle, beyond the 35° of the lock.
    let behind = PurePursuit::new(Line(3.0), GEOMETRY, 0.5, 0.0);
    let standing = Pose {
        speed_mps: 0.0,
        ..pose(0.0, -1.5)
    };
    assert!(behind.road_wheel_rad(&standing) * 18.0 > 630.0_f64.to_radians());
    assert_relative_eq!(
        behind.handwheel_rad(&standing),
        630.0_f64.to_radians(),
        epsilon = 1e-12
    );
}
