//! Writing a ride run as CSV: per sample the time, the CG's travelled distance, the
//! body's vertical, pitch and roll accelerations, the longitudinal and lateral
//! accelerations, and per corner (fl, fr, rl, rr) the road height, the suspension
//! travel (extension positive, 0 at static) and the tire load; streamed as the run goes
//! ([`RideCsvRecorder`]).

use core::marker::PhantomData;
use std::io;

use super::{VehicleModel, NU, NX, NY};
use crate::sim::{write_value, Recorder, SampleRef, SampleTimes};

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

/// Streams the samples of a ride run of model `M` as CSV rows to a writer; times are
/// `k·Δt` in decimal and no value is written as `-0`.
pub struct RideCsvRecorder<W: io::Write, M> {
    writer: W,
    times: SampleTimes,
    interval_s: f64,
    header_written: bool,
    row: String,
    model: PhantomData<fn() -> M>,
}

impl<W: io::Write, M: VehicleModel> RideCsvRecorder<W, M> {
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
            self.writer
                .write_all(RIDE_CSV_HEADER.join(",").as_bytes())?;
            self.writer.write_all(b"\n")?;
        }
        Ok(())
    }
}

impl<W: io::Write, M: VehicleModel> Recorder<NX, NU, NY> for RideCsvRecorder<W, M> {
    fn start(&mut self) -> io::Result<()> {
        self.write_header()
    }

    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        self.write_header()?;
        self.row.clear();
        if sample.time_s == sample.index as f64 * self.interval_s {
            self.row.push_str(&self.times.text(sample.index));
        } else {
            write_value(&mut self.row, sample.time_s);
        }
        let (x, u, y) = (sample.state, sample.inputs, sample.outputs);
        let values = [x[M::IDX_XG]]
            .into_iter()
            .chain(M::OUT_BODY_ACCEL.map(|index| y[index]))
            .chain([y[M::OUT_LONGITUDINAL_ACCEL], y[M::OUT_LATERAL_ACCEL]])
            .chain(M::IN_ROAD.map(|index| u[index]))
            .chain(M::OUT_SUSPENSION_TRAVEL.map(|index| y[index]))
            .chain(M::OUT_TIRE_LOAD.map(|index| y[index]));
        for value in values {
            self.row.push(',');
            write_value(&mut self.row, value);
        }
        self.row.push('\n');
        self.writer.write_all(self.row.as_bytes())
    }

    fn finish(&mut self) -> io::Result<()> {
        self.writer.flush()
    }
}
