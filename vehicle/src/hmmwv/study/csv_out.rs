//! Writing a [`Trajectory`] as CSV: a header row, then one row per sample, in ISO 8855
//! signs, degrees and g.

use std::fs::File;
use std::io;
use std::path::Path;

use super::Trajectory;

/// The header row.
pub const CSV_HEADER: [&str; 16] = [
    "time_s",
    "handwheel_deg",
    "road_wheel_deg",
    "vx_mps",
    "vy_mps",
    "lateral_accel_g",
    "yaw_rate_deg_s",
    "roll_deg",
    "pitch_deg",
    "sideslip_deg",
    "x_m",
    "y_m",
    "fz_fl_n",
    "fz_fr_n",
    "fz_rl_n",
    "fz_rr_n",
];

/// Writes `trajectory` as CSV to `writer`.
pub fn write_csv(trajectory: &Trajectory, writer: impl io::Write) -> Result<(), csv::Error> {
    let mut csv_writer = csv::Writer::from_writer(writer);
    csv_writer.write_record(CSV_HEADER)?;
    for sample in trajectory.samples() {
        let [fl, fr, rl, rr] = sample.tire_load_n;
        let row = [
            sample.time_s,
            sample.handwheel_deg,
            sample.road_wheel_deg,
            sample.vx_mps,
            sample.vy_mps,
            sample.lateral_accel_g,
            sample.yaw_rate_deg_s,
            sample.roll_deg,
            sample.pitch_deg,
            sample.sideslip_deg,
            sample.x_m,
            sample.y_m,
            fl,
            fr,
            rl,
            rr,
        ];
        csv_writer.write_record(row.iter().map(|value| value.to_string()))?;
    }
    csv_writer.flush()?;
    Ok(())
}

/// Writes `trajectory` as CSV to the file at `path`.
pub fn write_csv_file(trajectory: &Trajectory, path: &Path) -> Result<(), csv::Error> {
    write_csv(trajectory, io::BufWriter::new(File::create(path)?))
}
