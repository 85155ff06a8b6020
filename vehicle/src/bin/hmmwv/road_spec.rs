//! The `--road` argument of `hmmwv ride`: `bump:H,L` (a cosine bump of height H m and
//! length L m), `half-sine:H,L`, `pothole:D,L` (depth D m), `step:H`, `iso8608:C`
//! (class A–H) or `file:PATH` (`distance_m,left_m,right_m`), with each number checked
//! against its range. Events lie on both tracks and start [`EVENT_START_M`] ahead of
//! the CG's starting point.

use std::ops::RangeInclusive;
use std::path::PathBuf;

use vehicle::road::{EventShape, Iso8608Class, RoadEvent, Tracks};

/// Where a single event starts, m along the road (the CG starts at 0).
pub const EVENT_START_M: f64 = 10.0;
/// Allowed event heights and depths, m.
const HEIGHT_RANGE_M: RangeInclusive<f64> = 0.001..=0.5;
/// Allowed event lengths, m.
const LENGTH_RANGE_M: RangeInclusive<f64> = 0.05..=50.0;

/// The forms `--road` accepts.
pub const ROAD_FORMS: &str =
    "bump:H,L | half-sine:H,L | pothole:D,L | step:H | iso8608:A..H | file:PATH";

/// A parsed `--road`.
#[derive(Clone, Debug, PartialEq)]
pub enum RoadSpec {
    /// A single event.
    Event(RoadEvent),
    /// A random road of a class.
    Random(Iso8608Class),
    /// A profile file.
    File(PathBuf),
}

fn number(text: &str, what: &str, range: &RangeInclusive<f64>) -> Result<f64, String> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("--road: {what} `{text}` is not a number"))?;
    if range.contains(&value) {
        Ok(value)
    } else {
        Err(format!(
            "--road: {what} {value} m is outside {}..={} m",
            range.start(),
            range.end()
        ))
    }
}

fn event(shape: EventShape, height_m: f64, length_m: f64) -> RoadSpec {
    RoadSpec::Event(RoadEvent {
        shape,
        height_m,
        length_m,
        start_m: EVENT_START_M,
        tracks: Tracks::Both,
    })
}

/// Parses `--road`; the error names the argument, the bad part and what is allowed.
pub fn parse_road(text: &str) -> Result<RoadSpec, String> {
    let (kind, rest) = text
        .split_once(':')
        .ok_or_else(|| format!("--road `{text}`: expected one of {ROAD_FORMS}"))?;
    let pair = |height_name: &str| -> Result<(f64, f64), String> {
        let (height, length) = rest
            .split_once(',')
            .ok_or_else(|| format!("--road `{text}`: expected {kind}:{height_name},LENGTH"))?;
        Ok((
            number(height, height_name, &HEIGHT_RANGE_M)?,
            number(length, "length", &LENGTH_RANGE_M)?,
        ))
    };
    match kind {
        "bump" => pair("height").map(|(h, l)| event(EventShape::Cosine, h, l)),
        "half-sine" => pair("height").map(|(h, l)| event(EventShape::HalfSine, h, l)),
        "pothole" => pair("depth").map(|(d, l)| event(EventShape::Pothole, d, l)),
        "step" => number(rest, "height", &HEIGHT_RANGE_M).map(|h| event(EventShape::Step, h, 0.0)),
        "iso8608" => Iso8608Class::from_letter(rest.trim())
            .map(RoadSpec::Random)
            .ok_or_else(|| format!("--road: ISO 8608 class `{rest}` is not one of A..H")),
        "file" if !rest.is_empty() => Ok(RoadSpec::File(PathBuf::from(rest))),
        _ => Err(format!("--road `{text}`: expected one of {ROAD_FORMS}")),
    }
}
