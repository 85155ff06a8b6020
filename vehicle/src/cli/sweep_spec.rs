//! What a sweep varies: `--sweep NAME=FROM:TO:COUNT` axes make a full-factorial grid
//! (COUNT evenly spaced values, both ends included; [`crate::batch::grid`]), and
//! `NAME=FROM:TO` axes with a number of runs and a seed make random parameter sets,
//! each value uniform in its interval from a ChaCha20 stream (the same sets on every
//! platform). Every end is checked against the model's parameter table before
//! anything runs, and the number of runs is bounded.

use chacha20::ChaCha20Rng;
use rand_core::{Rng, SeedableRng};

use super::Failure;
use crate::batch::{grid, ParamOverrides};
use crate::Model;

/// Most runs one sweep may make.
pub const MAX_SWEEP_RUNS: usize = 10_000;
/// Most values of one grid axis.
pub const MAX_AXIS_COUNT: usize = 1_000;

/// One swept parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepAxis {
    /// The parameter's name.
    pub name: String,
    /// First end of its interval.
    pub from: f64,
    /// Other end.
    pub to: f64,
    /// Values of a grid axis; `None` for a random one.
    pub count: Option<usize>,
}

impl SweepAxis {
    /// Parses `NAME=FROM:TO[:COUNT]` and checks both ends on `model`'s parameter table.
    pub fn parse<M, const NX: usize, const NU: usize, const NY: usize>(
        text: &str,
        model: &M,
    ) -> Result<Self, Failure>
    where
        M: Model<NX, NU, NY> + Clone,
    {
        let bad = |why: String| Failure::BadInput(format!("--sweep `{text}`: {why}"));
        let (name, interval) = text
            .split_once('=')
            .ok_or_else(|| bad("expected NAME=FROM:TO:COUNT or NAME=FROM:TO".into()))?;
        let parts: Vec<&str> = interval.split(':').collect();
        let number = |part: &str| {
            part.trim()
                .parse::<f64>()
                .map_err(|_| bad(format!("`{part}` is not a number")))
        };
        let (from, to, count) = match parts.as_slice() {
            [from, to] => (number(from)?, number(to)?, None),
            [from, to, count] => {
                let count: usize = count.trim().parse().map_err(|_| {
                    bad(format!(
                        "the count `{count}` is not a whole number from 1 to {MAX_AXIS_COUNT}"
                    ))
                })?;
                if !(1..=MAX_AXIS_COUNT).contains(&count) {
                    return Err(bad(format!(
                        "the count {count} is outside the allowed range [1, {MAX_AXIS_COUNT}]"
                    )));
                }
                (number(from)?, number(to)?, Some(count))
            }
            _ => return Err(bad("expected NAME=FROM:TO:COUNT or NAME=FROM:TO".into())),
        };
        let name = name.trim();
        for end in [from, to] {
            model
                .clone()
                .set_param(name, end)
                .map_err(|error| match error {
                    crate::meta::ParamError::Unknown => bad(format!(
                        "the model has no parameter `{name}` (`params` lists them)"
                    )),
                    error => bad(error.to_string()),
                })?;
        }
        Ok(Self {
            name: name.to_owned(),
            from,
            to,
            count,
        })
    }

    /// The grid axis's values, ends included.
    fn values(&self, count: usize) -> Vec<f64> {
        if count == 1 {
            return vec![self.from];
        }
        (0..count)
            .map(|k| {
                let share = k as f64 / (count - 1) as f64;
                if k + 1 == count {
                    self.to
                } else {
                    self.from + share * (self.to - self.from)
                }
            })
            .collect()
    }
}

/// The parameter sets of `axes`: the grid of their counts, or `random` sets from
/// `seed` when every axis is random. Mixing the two, or more than
/// [`MAX_SWEEP_RUNS`] sets, is refused.
pub fn sweep_sets(
    axes: &[SweepAxis],
    random: Option<usize>,
    seed: u64,
) -> Result<Vec<ParamOverrides>, Failure> {
    let bad = Failure::BadInput;
    let gridded = axes.iter().filter(|axis| axis.count.is_some()).count();
    match random {
        None => {
            if gridded < axes.len() {
                return Err(bad(
                    "a --sweep NAME=FROM:TO without a count needs --random N; give \
                     NAME=FROM:TO:COUNT for a grid"
                        .into(),
                ));
            }
            let runs = axes
                .iter()
                .try_fold(1_usize, |runs, axis| {
                    runs.checked_mul(axis.count.unwrap_or(1))
                })
                .filter(|&runs| runs <= MAX_SWEEP_RUNS)
                .ok_or_else(|| {
                    bad(format!(
                        "the grid has more than {MAX_SWEEP_RUNS} runs; use fewer values or --random"
                    ))
                })?;
            let values: Vec<Vec<f64>> = axes
                .iter()
                .map(|axis| axis.values(axis.count.unwrap_or(1)))
                .collect();
            let named: Vec<(&str, &[f64])> = axes
                .iter()
                .zip(&values)
                .map(|(axis, values)| (axis.name.as_str(), values.as_slice()))
                .collect();
            let sets = grid(&named);
            debug_assert_eq!(sets.len(), runs);
            Ok(sets)
        }
        Some(runs) => {
            if gridded > 0 {
                return Err(bad(
                    "--random draws every value: give each --sweep as NAME=FROM:TO, without a count"
                        .into(),
                ));
            }
            if !(1..=MAX_SWEEP_RUNS).contains(&runs) {
                return Err(bad(format!(
                    "--random {runs} is outside the allowed range [1, {MAX_SWEEP_RUNS}]"
                )));
            }
            let mut seed_bytes = [0_u8; 32];
            seed_bytes[..8].copy_from_slice(&seed.to_le_bytes());
            let mut rng = ChaCha20Rng::from_seed(seed_bytes);
            let mut uniform = || (rng.next_u64() >> 11) as f64 * f64::EPSILON / 2.0;
            Ok((0..runs)
                .map(|_| {
                    axes.iter()
                        .map(|axis| {
                            let value = axis.from + uniform() * (axis.to - axis.from);
                            (axis.name.clone(), value)
                        })
                        .collect()
                })
                .collect())
        }
    }
}
