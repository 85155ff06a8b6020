//! The HMMWV study's CSV: a header row, then one row per sample, in ISO 8855 signs,
//! degrees and g (the study's display units; the generic CSV of
//! [`crate::sim::CsvRecorder`] has every state, input and output in SI). Rows are
//! streamed as the run goes ([`HmmwvCsvRecorder`]); times are `k·Δt` in decimal and no
//! value is written as `-0`.

use core::marker::PhantomData;
use std::io;

use super::{Sample, VehicleModel, NU, NX, NY};
use crate::sim::{write_value, Recorder, SampleRef, SampleTimes};

/// The header row.
pub const CSV_HEADER: [&str; 33] = [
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
    "longitudinal_accel_g",
    "slip_angle_fl_deg",
    "slip_angle_fr_deg",
    "slip_angle_rl_deg",
    "slip_angle_rr_deg",
    "slip_ratio_fl",
    "slip_ratio_fr",
    "slip_ratio_rl",
    "slip_ratio_rr",
    "fx_fl_n",
    "fx_fr_n",
    "fx_rl_n",
    "fx_rr_n",
    "fy_fl_n",
    "fy_fr_n",
    "fy_rl_n",
    "fy_rr_n",
];

/// Streams the samples of a run of model `M` as the study's CSV rows to a writer.
pub struct HmmwvCsvRecorder<W: io::Write, M> {
    writer: W,
    times: SampleTimes,
    interval_s: f64,
    header_written: bool,
    row: String,
    model: PhantomData<fn() -> M>,
}

impl<W: io::Write, M: VehicleModel> HmmwvCsvRecorder<W, M> {
    /// A recorder of samples every `sample_s` into `writer`.
    pub fn new(writer: W, sample_s: f64) -> Self {
        Self {
            writer,
            times: SampleTimes::new(sample_s),
            interval_s: sample_s,
            header_written: false,
            row: String::new(),
            model: PhantomData,
        }
    }

    /// Writes the header unless it is written already.
    fn write_header(&mut self) -> io::Result<()> {
        if !self.header_written {
            self.header_written = true;
            self.writer.write_all(CSV_HEADER.join(",").as_bytes())?;
            self.writer.write_all(b"\n")?;
        }
        Ok(())
    }

    /// Writes one row: sample `index` of the run.
    fn write_row(&mut self, index: u64, sample: &Sample) -> io::Result<()> {
        self.write_header()?;
        self.row.clear();
        if sample.time_s == index as f64 * self.interval_s {
            self.row.push_str(&self.times.text(index));
        } else {
            write_value(&mut self.row, sample.time_s);
        }
        let per_tire = sample
            .slip_angle_deg
            .into_iter()
            .chain(sample.slip_ratio)
            .chain(sample.tire_fx_n)
            .chain(sample.tire_fy_n);
        let [fl, fr, rl, rr] = sample.tire_load_n;
        for value in [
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
            sample.longitudinal_accel_g,
        ]
        .into_iter()
        .chain(per_tire)
        {
            self.row.push(',');
            write_value(&mut self.row, value);
        }
        self.row.push('\n');
        self.writer.write_all(self.row.as_bytes())
    }
}

impl<W: io::Write, M: VehicleModel> Recorder<NX, NU, NY> for HmmwvCsvRecorder<W, M> {
    fn start(&mut self) -> io::Result<()> {
        self.write_header()
    }

    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        let row = Sample::new::<M>(
            sample.time_s,
            *sample.state,
            *sample.inputs,
            *sample.outputs,
        );
        self.write_row(sample.index, &row)
    }

    fn finish(&mut self) -> io::Result<()> {
        self.write_header()?;
        self.writer.flush()
    }
}
