//! Where the samples of a run go while it runs: a [`Recorder`] receives each output
//! sample (its index `k`, time, state, inputs and outputs) as soon as the integrator
//! has passed it. [`CsvRecorder`] streams them to a writer (memory flat in duration),
//! [`MemoryRecorder`] keeps them for tests and plots up to a bound, thinning evenly
//! once full, and a pair of recorders records into both.

use std::io;

use nalgebra::SVector;

use super::number_text::{write_value, SampleTimes};
use crate::Model;

/// One output sample of a run, borrowed for the time of the call.
#[derive(Clone, Copy, Debug)]
pub struct SampleRef<'a, const NX: usize, const NU: usize, const NY: usize> {
    /// The sample's index: sample `k` is at `k·Δt` (the last one at the end time).
    pub index: u64,
    /// Time, s.
    pub time_s: f64,
    /// The state.
    pub state: &'a SVector<f64, NX>,
    /// The inputs.
    pub inputs: &'a SVector<f64, NU>,
    /// The outputs.
    pub outputs: &'a SVector<f64, NY>,
}

/// Receives the samples of a run in time order.
pub trait Recorder<const NX: usize, const NU: usize, const NY: usize> {
    /// Called once before the first sample (a CSV writes its header); an error stops
    /// the run before it starts.
    fn start(&mut self) -> io::Result<()> {
        Ok(())
    }

    /// Records one sample; an error stops the run.
    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()>;

    /// Called once when the run has ended (completed or not): write out what is buffered.
    fn finish(&mut self) -> io::Result<()> {
        Ok(())
    }
}

impl<A, B, const NX: usize, const NU: usize, const NY: usize> Recorder<NX, NU, NY> for (A, B)
where
    A: Recorder<NX, NU, NY>,
    B: Recorder<NX, NU, NY>,
{
    fn start(&mut self) -> io::Result<()> {
        self.0.start()?;
        self.1.start()
    }

    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        self.0.record(sample)?;
        self.1.record(sample)
    }

    fn finish(&mut self) -> io::Result<()> {
        let first = self.0.finish();
        self.1.finish()?;
        first
    }
}

impl<R, const NX: usize, const NU: usize, const NY: usize> Recorder<NX, NU, NY> for &mut R
where
    R: Recorder<NX, NU, NY>,
{
    fn start(&mut self) -> io::Result<()> {
        (**self).start()
    }

    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        (**self).record(sample)
    }

    fn finish(&mut self) -> io::Result<()> {
        (**self).finish()
    }
}

/// The CSV header of model `M`: `time[s]`, then every state, input and output as
/// `name[unit]` in the model's SI units (`r[rad/s]`, `zs[m]`, `[1]` for a
/// dimensionless one; a bare name where the model declares no unit).
pub fn csv_header<M, const NX: usize, const NU: usize, const NY: usize>() -> Vec<String>
where
    M: Model<NX, NU, NY>,
{
    let column = |name: &str, unit: &str| {
        if unit.is_empty() {
            name.to_owned()
        } else {
            format!("{name}[{unit}]")
        }
    };
    core::iter::once(column("time", "s"))
        .chain(
            M::STATE_NAMES
                .iter()
                .zip(M::STATE_UNITS)
                .map(|(name, unit)| column(name, unit)),
        )
        .chain(
            M::INPUT_NAMES
                .iter()
                .zip(M::INPUT_UNITS)
                .map(|(name, unit)| column(name, unit)),
        )
        .chain(
            M::OUTPUT_NAMES
                .iter()
                .zip(M::OUTPUT_UNITS)
                .map(|(name, unit)| column(name, unit)),
        )
        .collect()
}

/// Streams samples as CSV rows to a writer: the header of [`csv_header`] first, then
/// one row per sample, time as `k·Δt` in decimal ([`SampleTimes`]), values in shortest
/// round-trip form without `-0`. Comment-free, so every CSV reader takes it.
pub struct CsvRecorder<W: io::Write> {
    writer: W,
    times: SampleTimes,
    header: Vec<String>,
    header_written: bool,
    interval_s: f64,
    row: String,
}

impl<W: io::Write> CsvRecorder<W> {
    /// A recorder of model `M`'s samples every `sample_s` into `writer`.
    pub fn new<M, const NX: usize, const NU: usize, const NY: usize>(
        writer: W,
        sample_s: f64,
    ) -> Self
    where
        M: Model<NX, NU, NY>,
    {
        Self {
            writer,
            times: SampleTimes::new(sample_s),
            header: csv_header::<M, NX, NU, NY>(),
            header_written: false,
            interval_s: sample_s,
            row: String::new(),
        }
    }

    /// Writes the header unless it is written already.
    fn write_header(&mut self) -> io::Result<()> {
        if !self.header_written {
            self.header_written = true;
            self.writer.write_all(self.header.join(",").as_bytes())?;
            self.writer.write_all(b"\n")?;
        }
        Ok(())
    }

    /// The writer, flushed.
    pub fn into_inner(mut self) -> io::Result<W> {
        self.writer.flush()?;
        Ok(self.writer)
    }
}

impl<W: io::Write, const NX: usize, const NU: usize, const NY: usize> Recorder<NX, NU, NY>
    for CsvRecorder<W>
{
    fn start(&mut self) -> io::Result<()> {
        self.write_header()
    }

    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        self.write_header()?;
        self.row.clear();
        // The last sample of a run whose duration is not a multiple of Δt lies at the
        // end time, not at k·Δt: it is written as that time.
        if sample.time_s == sample.index as f64 * self.interval_s {
            self.row.push_str(&self.times.text(sample.index));
        } else {
            write_value(&mut self.row, sample.time_s);
        }
        for value in sample
            .state
            .iter()
            .chain(sample.inputs.iter())
            .chain(sample.outputs.iter())
        {
            self.row.push(',');
            write_value(&mut self.row, *value);
        }
        self.row.push('\n');
        self.writer.write_all(self.row.as_bytes())
    }

    fn finish(&mut self) -> io::Result<()> {
        self.write_header()?;
        self.writer.flush()
    }
}

/// One recorded sample, owned.
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded<const NX: usize, const NU: usize, const NY: usize> {
    /// Time, s.
    pub time_s: f64,
    /// The state.
    pub state: SVector<f64, NX>,
    /// The inputs.
    pub inputs: SVector<f64, NU>,
    /// The outputs.
    pub outputs: SVector<f64, NY>,
}

/// Values kept in bounded memory: at most `capacity` of them and the last one offered.
/// When full it drops every other value kept and from then on keeps every second one
/// offered (then every fourth, ...), so a sequence of any length is kept evenly thinned.
/// The first value is always kept.
#[derive(Clone, Debug)]
pub struct Thinned<T> {
    kept: Vec<T>,
    capacity: usize,
    stride: u64,
    offered: u64,
    last: Option<T>,
}

impl<T: Clone> Thinned<T> {
    /// Room for `capacity` values (at least 2) and the last.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            kept: Vec::new(),
            capacity: capacity.max(2),
            stride: 1,
            offered: 0,
            last: None,
        }
    }

    /// Offers the next value.
    pub fn push(&mut self, value: T) {
        if self.offered.is_multiple_of(self.stride) {
            if self.kept.len() == self.capacity {
                let kept = std::mem::take(&mut self.kept);
                self.kept = kept.into_iter().step_by(2).collect();
                self.stride *= 2;
            }
            if self.offered.is_multiple_of(self.stride) {
                self.kept.push(value.clone());
            }
        }
        self.offered += 1;
        self.last = Some(value);
    }

    /// The values kept, in order, ending with the last one offered.
    pub fn into_vec(self) -> Vec<T> {
        let offered = self.offered;
        let stride = self.stride;
        let mut kept = self.kept;
        if let Some(last) = self.last {
            // the last one offered is already kept when its index is on the stride
            if !(offered - 1).is_multiple_of(stride) {
                kept.push(last);
            }
        }
        kept
    }

    /// The values kept, in order, ending with the last one offered.
    pub fn to_vec(&self) -> Vec<T> {
        self.clone().into_vec()
    }

    /// Every how many offered values one is kept now.
    pub fn stride(&self) -> u64 {
        self.stride
    }

    /// How many values were offered.
    pub fn offered(&self) -> u64 {
        self.offered
    }
}

/// Keeps a run's samples in memory, thinned evenly into a bound ([`Thinned`]): for
/// tests and plots of runs of any length.
#[derive(Clone, Debug)]
pub struct MemoryRecorder<const NX: usize, const NU: usize, const NY: usize> {
    samples: Thinned<Recorded<NX, NU, NY>>,
}

impl<const NX: usize, const NU: usize, const NY: usize> MemoryRecorder<NX, NU, NY> {
    /// A recorder that keeps at most `capacity` samples and the last.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            samples: Thinned::with_capacity(capacity),
        }
    }

    /// The samples kept, in time order, ending with the last one recorded.
    pub fn samples(&self) -> Vec<Recorded<NX, NU, NY>> {
        self.samples.to_vec()
    }

    /// Every how many samples one is kept now.
    pub fn stride(&self) -> u64 {
        self.samples.stride()
    }
}

impl<const NX: usize, const NU: usize, const NY: usize> Recorder<NX, NU, NY>
    for MemoryRecorder<NX, NU, NY>
{
    fn record(&mut self, sample: &SampleRef<'_, NX, NU, NY>) -> io::Result<()> {
        self.samples.push(Recorded {
            time_s: sample.time_s,
            state: *sample.state,
            inputs: *sample.inputs,
            outputs: *sample.outputs,
        });
        Ok(())
    }
}
