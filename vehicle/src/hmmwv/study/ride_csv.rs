//! Writing a ride run as CSV: per sample the time, the CG's travelled distance, the
//! body's vertical, pitch and roll accelerations, the longitudinal and lateral
//! accelerations, and per corner (fl, fr, rl, rr) the road height, the suspension
//! travel (extension positive, 0 at static) and the tire load.

use std::fs::File;
use std::io;
use std::path::Path;

use super::{Trajectory, VehicleModel};

/// The header row.
pub const RIDE_CSV_HEADER: [&str; 19] = [
    "time_s",
    "distance_m",
    "body_vertical_accel_mps2",
    "pitch_accel_radps2",
    "roll_accel_radps2",
    "longitudinal_accel_mps2",
    "lateral_accel_mps2",
    "road_fl_m",
    "road_fr_m",
    "road_rl_m",
    "road_rr_m",
    "travel_fl_m",
    "travel_fr_m",
    "travel_rl_m",
    "travel_rr_m",
    "fz_fl_n",
    "fz_fr_n",
    "fz_rl_n",
    "fz_rr_n",
];

/// Writes the ride run `trajectory` of model `M` as CSV to `writer`.
pub fn write_ride_csv<M: VehicleModel>(
    trajectory: &Trajectory,
    writer: impl io::Write,
) -> Result<(), csv::Error> {
    let mut csv_writer = csv::Writer::from_writer(writer);
    csv_writer.write_record(RIDE_CSV_HEADER)?;
    for sample in trajectory.samples() {
        let y = &sample.outputs;
        let mut row = vec![sample.time_s, sample.x_m];
        row.extend(M::OUT_BODY_ACCEL.map(|index| y[index]));
        row.extend([y[M::OUT_LONGITUDINAL_ACCEL], y[M::OUT_LATERAL_ACCEL]]);
        row.extend(M::IN_ROAD.map(|index| sample.inputs[index]));
        row.extend(M::OUT_SUSPENSION_TRAVEL.map(|index| y[index]));
        row.extend(sample.tire_load_n);
        csv_writer.write_record(row.iter().map(|value| value.to_string()))?;
    }
    csv_writer.flush()?;
    Ok(())
}

/// Writes the ride run `trajectory` of model `M` as CSV to the file at `path`.
pub fn write_ride_csv_file<M: VehicleModel>(
    trajectory: &Trajectory,
    path: &Path,
) -> Result<(), csv::Error> {
    write_ride_csv::<M>(trajectory, io::BufWriter::new(File::create(path)?))
}
