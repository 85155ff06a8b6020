//! Reading Magic Formula tire property files (`.tir`, the TNO/ADAMS format): sections
//! `[NAME]` of `KEY = value` lines, `$` and `!` comments, quoted strings, numbers in the
//! units of `[UNITS]` (converted here to SI). [`read`] checks that the file is a Magic
//! Formula model this crate evaluates and gives its coefficients as [`TireProperties`].
//!
//! Formats: `FITTYP = 6` or `21` (MF 5.2, the PAC2002 equations), `61` (MF 6.1, the
//! equations of Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., 2012, ch. 4); a file
//! without `FITTYP` whose `PROPERTY_FILE_FORMAT` is `'PAC2002'` is PAC2002. Any other
//! format (`FITTYP = 62`, `'FIALA'`, `'PAC89'`, ...) is refused, naming its line.
//!
//! The Magic Formula coefficients are dimensionless (angles in radians) and are not
//! converted; the dimensioned entries (loads, lengths, speeds, pressures, stiffnesses
//! and the angle limits) are.

use std::collections::BTreeMap;
use std::fmt;

/// Largest property file read, bytes (real files are some 20 kB).
pub const MAX_FILE_BYTES: usize = 1 << 20;

/// Which Magic Formula equations a file's coefficients are for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formula {
    /// MF 5.2 / PAC2002 (`FITTYP` 6 or 21, or `PROPERTY_FILE_FORMAT = 'PAC2002'`).
    Pac2002,
    /// MF 6.1 (`FITTYP` 61): the book's equations, with the inflation pressure terms.
    Mf61,
}

/// The side of the vehicle the tire's coefficients were measured for (`TYRESIDE`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TyreSide {
    /// Left (the default when the file names none).
    Left,
    /// Right.
    Right,
}

/// The forces `USE_MODE` switches on. Relaxation (`USE_MODE` ≥ 10) is not modelled:
/// the steady-state forces are used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UseMode {
    /// F_x only (pure longitudinal slip).
    Longitudinal,
    /// F_y and M_z only (pure lateral slip).
    Lateral,
    /// F_x, F_y, M_z each of its own slip (MF 6.1 mode 3).
    Uncombined,
    /// F_x, F_y, M_z of combined slip.
    Combined,
}

/// A refused property file: the line (1-based, 0 when the whole file is concerned) and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TirError {
    /// The line the problem is on, 0 for a missing entry.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for TirError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.message)
        } else {
            write!(f, "line {}: {}", self.line, self.message)
        }
    }
}

impl std::error::Error for TirError {}

fn error(line: usize, message: impl Into<String>) -> TirError {
    TirError {
        line,
        message: message.into(),
    }
}

/// A value as written: a number or a quoted string.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number, as written (before unit conversion).
    Number(f64),
    /// A quoted (or bare, non-numeric) string.
    Text(String),
}

/// One `KEY = value` entry.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The section it is in, upper case, without brackets.
    pub section: String,
    /// The key, upper case.
    pub key: String,
    /// The value.
    pub value: Value,
    /// Its line, 1-based.
    pub line: usize,
}

/// Sections whose lines are not `KEY = value` (tables and free text); skipped.
const TABLE_SECTIONS: [&str; 4] = [
    "SHAPE",
    "DEFLECTION_LOAD_CURVE",
    "FZ_LOAD_CURVE",
    "MDI_HEADER_TEXT",
];

/// The entries of a property file, in order. Refuses a line that is neither a section
/// header, a comment nor `KEY = value` outside the table sections, a key given twice
/// in one section, and non-finite numbers.
pub fn entries(text: &str) -> Result<Vec<Entry>, TirError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(error(
            0,
            format!("the file has {} bytes, more than the {MAX_FILE_BYTES} a tire property file may have", text.len()),
        ));
    }
    let mut section = String::new();
    let mut out: Vec<Entry> = Vec::new();
    let mut seen: BTreeMap<(String, String), usize> = BTreeMap::new();
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let content = strip_comment(raw).trim();
        if content.is_empty() {
            continue;
        }
        if let Some(rest) = content.strip_prefix('[') {
            let name = rest
                .strip_suffix(']')
                .ok_or_else(|| error(line, format!("section header `{content}` lacks its `]`")))?
                .trim();
            if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                return Err(error(line, format!("`[{name}]` is not a section name")));
            }
            section = name.to_ascii_uppercase();
            continue;
        }
        let Some((key, value)) = content.split_once('=') else {
            if TABLE_SECTIONS.contains(&section.as_str()) {
                continue;
            }
            return Err(error(
                line,
                format!("expected `KEY = value`, found `{}`", shorten(content)),
            ));
        };
        let key = key.trim();
        if key.is_empty() || !key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(error(line, format!("`{}` is not a key", shorten(key))));
        }
        let key = key.to_ascii_uppercase();
        let value = parse_value(value.trim(), line)?;
        if let Some(first) = seen.insert((section.clone(), key.clone()), line) {
            return Err(error(
                line,
                format!("{key} is given twice in [{section}] (first on line {first})"),
            ));
        }
        out.push(Entry {
            section: section.clone(),
            key,
            value,
            line,
        });
    }
    Ok(out)
}

/// The line up to its first `$` or `!` outside quotes.
fn strip_comment(line: &str) -> &str {
    let mut quote = None;
    for (at, c) in line.char_indices() {
        match (quote, c) {
            (None, '\'' | '"') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '$' | '!') => return &line[..at],
            _ => {}
        }
    }
    line
}

/// At most 40 characters of `text`, for messages.
fn shorten(text: &str) -> String {
    let mut short: String = text.chars().take(40).collect();
    if short.len() < text.len() {
        short.push('…');
    }
    short
}

fn parse_value(text: &str, line: usize) -> Result<Value, TirError> {
    for quote in ['\'', '"'] {
        if let Some(rest) = text.strip_prefix(quote) {
            let inner = rest.strip_suffix(quote).ok_or_else(|| {
                error(
                    line,
                    format!("the string `{}` is not closed", shorten(text)),
                )
            })?;
            return Ok(Value::Text(inner.trim().to_owned()));
        }
    }
    if text.is_empty() {
        return Err(error(line, "the value is missing"));
    }
    let starts_numeric =
        text.starts_with(|c: char| c.is_ascii_digit() || matches!(c, '-' | '+' | '.'));
    if !starts_numeric {
        return Ok(Value::Text(text.to_owned()));
    }
    match text.parse::<f64>() {
        Ok(number) if number.is_finite() => Ok(Value::Number(number)),
        Ok(_) => Err(error(
            line,
            format!("`{}` is not a finite number", shorten(text)),
        )),
        Err(_) => Err(error(line, format!("`{}` is not a number", shorten(text)))),
    }
}

/// The physical dimension of an entry: SI factor by exponents of the [UNITS] quantities.
#[derive(Clone, Copy)]
struct Dimension {
    length: i32,
    force: i32,
    angle: i32,
    time: i32,
    pressure: i32,
}

const fn dim(length: i32, force: i32, angle: i32, time: i32, pressure: i32) -> Dimension {
    Dimension {
        length,
        force,
        angle,
        time,
        pressure,
    }
}

/// The dimensioned entries this reader converts; every other number is dimensionless.
const DIMENSIONED: [(&str, Dimension); 22] = [
    ("FNOMIN", dim(0, 1, 0, 0, 0)),
    ("FZMIN", dim(0, 1, 0, 0, 0)),
    ("FZMAX", dim(0, 1, 0, 0, 0)),
    ("UNLOADED_RADIUS", dim(1, 0, 0, 0, 0)),
    ("WIDTH", dim(1, 0, 0, 0, 0)),
    ("RIM_RADIUS", dim(1, 0, 0, 0, 0)),
    ("RIM_WIDTH", dim(1, 0, 0, 0, 0)),
    ("BOTTOMING_RADIUS", dim(1, 0, 0, 0, 0)),
    ("LONGVL", dim(1, 0, 0, -1, 0)),
    ("VXLOW", dim(1, 0, 0, -1, 0)),
    ("VERTICAL_STIFFNESS", dim(-1, 1, 0, 0, 0)),
    ("VERTICAL_DAMPING", dim(-1, 1, 0, 1, 0)),
    ("IP", dim(0, 0, 0, 0, 1)),
    ("IP_NOM", dim(0, 0, 0, 0, 1)),
    ("INFLPRES", dim(0, 0, 0, 0, 1)),
    ("NOMPRES", dim(0, 0, 0, 0, 1)),
    ("ALPMIN", dim(0, 0, 1, 0, 0)),
    ("ALPMAX", dim(0, 0, 1, 0, 0)),
    ("CAMMIN", dim(0, 0, 1, 0, 0)),
    ("CAMMAX", dim(0, 0, 1, 0, 0)),
    ("PRESMIN", dim(0, 0, 0, 0, 1)),
    ("PRESMAX", dim(0, 0, 0, 0, 1)),
];

/// SI factors of the unit names [UNITS] may give, by quantity.
const LENGTH_UNITS: [(&str, f64); 8] = [
    ("METER", 1.0),
    ("METRE", 1.0),
    ("M", 1.0),
    ("MM", 1e-3),
    ("MILLIMETER", 1e-3),
    ("CM", 1e-2),
    ("KM", 1e3),
    ("INCH", 0.0254),
];
const FORCE_UNITS: [(&str, f64); 6] = [
    ("NEWTON", 1.0),
    ("N", 1.0),
    ("KN", 1e3),
    ("KILONEWTON", 1e3),
    ("POUND_FORCE", 4.448_221_615_260_5),
    ("LBF", 4.448_221_615_260_5),
];
const ANGLE_UNITS: [(&str, f64); 6] = [
    ("RADIAN", 1.0),
    ("RADIANS", 1.0),
    ("RAD", 1.0),
    ("DEGREE", core::f64::consts::PI / 180.0),
    ("DEGREES", core::f64::consts::PI / 180.0),
    ("DEG", core::f64::consts::PI / 180.0),
];
const MASS_UNITS: [(&str, f64); 5] = [
    ("KG", 1.0),
    ("KILOGRAM", 1.0),
    ("GRAM", 1e-3),
    ("TONNE", 1e3),
    ("POUND_MASS", 0.453_592_37),
];
const TIME_UNITS: [(&str, f64); 5] = [
    ("SECOND", 1.0),
    ("SEC", 1.0),
    ("S", 1.0),
    ("MILLISECOND", 1e-3),
    ("MINUTE", 60.0),
];
const PRESSURE_UNITS: [(&str, f64); 7] = [
    ("PASCAL", 1.0),
    ("PA", 1.0),
    ("KPA", 1e3),
    ("KILOPASCAL", 1e3),
    ("BAR", 1e5),
    ("MPA", 1e6),
    ("PSI", 6_894.757_293_168),
];

/// The SI factors of the file's [UNITS] (SI where the section or an entry is missing).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Units {
    length: f64,
    force: f64,
    angle: f64,
    time: f64,
    pressure: f64,
}

fn units(entries: &[Entry]) -> Result<Units, TirError> {
    let mut units = Units {
        length: 1.0,
        force: 1.0,
        angle: 1.0,
        time: 1.0,
        pressure: 1.0,
    };
    for entry in entries.iter().filter(|e| e.section == "UNITS") {
        let table: &[(&str, f64)] = match entry.key.as_str() {
            "LENGTH" => &LENGTH_UNITS,
            "FORCE" => &FORCE_UNITS,
            "ANGLE" => &ANGLE_UNITS,
            "MASS" => &MASS_UNITS,
            "TIME" => &TIME_UNITS,
            "PRESSURE" => &PRESSURE_UNITS,
            _ => continue,
        };
        let Value::Text(name) = &entry.value else {
            return Err(error(entry.line, format!("{} must name a unit", entry.key)));
        };
        let upper = name.to_ascii_uppercase();
        let factor = table
            .iter()
            .find(|(unit, _)| *unit == upper)
            .map(|(_, factor)| *factor)
            .ok_or_else(|| {
                let known: Vec<String> =
                    table.iter().map(|(u, _)| u.to_ascii_lowercase()).collect();
                error(
                    entry.line,
                    format!(
                        "unknown {} unit '{name}' (known: {})",
                        entry.key,
                        known.join(", ")
                    ),
                )
            })?;
        match entry.key.as_str() {
            "LENGTH" => units.length = factor,
            "FORCE" => units.force = factor,
            "ANGLE" => units.angle = factor,
            "TIME" => units.time = factor,
            "PRESSURE" => units.pressure = factor,
            _ => {}
        }
    }
    Ok(units)
}

impl Units {
    fn factor(&self, d: Dimension) -> f64 {
        self.length.powi(d.length)
            * self.force.powi(d.force)
            * self.angle.powi(d.angle)
            * self.time.powi(d.time)
            * self.pressure.powi(d.pressure)
    }
}

/// A Magic Formula tire read from a property file: its formula, use mode, side and
/// every numeric entry in SI, by key.
#[derive(Clone, Debug, PartialEq)]
pub struct TireProperties {
    /// The equations the coefficients are for.
    pub formula: Formula,
    /// The forces `USE_MODE` switches on (combined when the file gives none).
    pub use_mode: UseMode,
    /// `TYRESIDE`.
    pub side: TyreSide,
    /// Every numeric entry, SI, by upper-case key (the last section wins for a key
    /// given in two sections).
    pub values: BTreeMap<String, f64>,
}

impl TireProperties {
    /// The value of `key` (upper case), SI.
    pub fn get(&self, key: &str) -> Option<f64> {
        self.values.get(key).copied()
    }
}

/// The Magic Formula entries the models use (their parameters are the keys in lower
/// case), with the value the format gives an entry a file omits (`None`: required).
pub const COEFFICIENTS: [(&str, Option<f64>); 130] = [
    ("FNOMIN", None),
    ("UNLOADED_RADIUS", None),
    ("VXLOW", Some(1.0)),
    ("LFZO", Some(1.0)),
    ("LCX", Some(1.0)),
    ("LMUX", Some(1.0)),
    ("LEX", Some(1.0)),
    ("LKX", Some(1.0)),
    ("LHX", Some(1.0)),
    ("LVX", Some(1.0)),
    ("LGAX", Some(1.0)),
    ("LCY", Some(1.0)),
    ("LMUY", Some(1.0)),
    ("LEY", Some(1.0)),
    ("LKY", Some(1.0)),
    ("LKYC", Some(1.0)),
    ("LKZC", Some(1.0)),
    ("LHY", Some(1.0)),
    ("LVY", Some(1.0)),
    ("LGAY", Some(1.0)),
    ("LTR", Some(1.0)),
    ("LRES", Some(1.0)),
    ("LGAZ", Some(1.0)),
    ("LXAL", Some(1.0)),
    ("LYKA", Some(1.0)),
    ("LVYKA", Some(1.0)),
    ("LS", Some(1.0)),
    ("PCX1", Some(0.0)),
    ("PDX1", Some(0.0)),
    ("PDX2", Some(0.0)),
    ("PDX3", Some(0.0)),
    ("PEX1", Some(0.0)),
    ("PEX2", Some(0.0)),
    ("PEX3", Some(0.0)),
    ("PEX4", Some(0.0)),
    ("PKX1", Some(0.0)),
    ("PKX2", Some(0.0)),
    ("PKX3", Some(0.0)),
    ("PHX1", Some(0.0)),
    ("PHX2", Some(0.0)),
    ("PVX1", Some(0.0)),
    ("PVX2", Some(0.0)),
    ("PPX1", Some(0.0)),
    ("PPX2", Some(0.0)),
    ("PPX3", Some(0.0)),
    ("PPX4", Some(0.0)),
    ("RBX1", Some(0.0)),
    ("RBX2", Some(0.0)),
    ("RBX3", Some(0.0)),
    ("RCX1", Some(0.0)),
    ("REX1", Some(0.0)),
    ("REX2", Some(0.0)),
    ("RHX1", Some(0.0)),
    ("PCY1", Some(0.0)),
    ("PDY1", Some(0.0)),
    ("PDY2", Some(0.0)),
    ("PDY3", Some(0.0)),
    ("PEY1", Some(0.0)),
    ("PEY2", Some(0.0)),
    ("PEY3", Some(0.0)),
    ("PEY4", Some(0.0)),
    ("PEY5", Some(0.0)),
    ("PKY1", Some(0.0)),
    ("PKY2", Some(0.0)),
    ("PKY3", Some(0.0)),
    ("PKY4", Some(2.0)),
    ("PKY5", Some(0.0)),
    ("PKY6", Some(0.0)),
    ("PKY7", Some(0.0)),
    ("PHY1", Some(0.0)),
    ("PHY2", Some(0.0)),
    ("PHY3", Some(0.0)),
    ("PVY1", Some(0.0)),
    ("PVY2", Some(0.0)),
    ("PVY3", Some(0.0)),
    ("PVY4", Some(0.0)),
    ("PPY1", Some(0.0)),
    ("PPY2", Some(0.0)),
    ("PPY3", Some(0.0)),
    ("PPY4", Some(0.0)),
    ("PPY5", Some(0.0)),
    ("RBY1", Some(0.0)),
    ("RBY2", Some(0.0)),
    ("RBY3", Some(0.0)),
    ("RBY4", Some(0.0)),
    ("RCY1", Some(0.0)),
    ("REY1", Some(0.0)),
    ("REY2", Some(0.0)),
    ("RHY1", Some(0.0)),
    ("RHY2", Some(0.0)),
    ("RVY1", Some(0.0)),
    ("RVY2", Some(0.0)),
    ("RVY3", Some(0.0)),
    ("RVY4", Some(0.0)),
    ("RVY5", Some(0.0)),
    ("RVY6", Some(0.0)),
    ("QBZ1", Some(0.0)),
    ("QBZ2", Some(0.0)),
    ("QBZ3", Some(0.0)),
    ("QBZ4", Some(0.0)),
    ("QBZ5", Some(0.0)),
    ("QBZ6", Some(0.0)),
    ("QBZ9", Some(0.0)),
    ("QBZ10", Some(0.0)),
    ("QCZ1", Some(0.0)),
    ("QDZ1", Some(0.0)),
    ("QDZ2", Some(0.0)),
    ("QDZ3", Some(0.0)),
    ("QDZ4", Some(0.0)),
    ("QDZ6", Some(0.0)),
    ("QDZ7", Some(0.0)),
    ("QDZ8", Some(0.0)),
    ("QDZ9", Some(0.0)),
    ("QDZ10", Some(0.0)),
    ("QDZ11", Some(0.0)),
    ("QEZ1", Some(0.0)),
    ("QEZ2", Some(0.0)),
    ("QEZ3", Some(0.0)),
    ("QEZ4", Some(0.0)),
    ("QEZ5", Some(0.0)),
    ("QHZ1", Some(0.0)),
    ("QHZ2", Some(0.0)),
    ("QHZ3", Some(0.0)),
    ("QHZ4", Some(0.0)),
    ("PPZ1", Some(0.0)),
    ("PPZ2", Some(0.0)),
    ("SSZ1", Some(0.0)),
    ("SSZ2", Some(0.0)),
    ("SSZ3", Some(0.0)),
    ("SSZ4", Some(0.0)),
];

/// The inflation pressure entries: (parameter, MF 6.1 key, PAC2002 key).
const PRESSURES: [(&str, &str, &str); 2] = [
    ("inflpres", "INFLPRES", "IP"),
    ("nompres", "NOMPRES", "IP_NOM"),
];

impl TireProperties {
    /// The model parameter values of this tire: every entry of [`COEFFICIENTS`] under
    /// its lower-case key (the format's value where the file omits it), the inflation
    /// pressures (`inflpres`, `nompres`: the nominal one where the file gives only one,
    /// 1 bar where it gives none, so that dp_i = 0), and the choices `mf_version`,
    /// `use_mode` and `tyreside` as their indices. A model's parameter table checks them.
    pub fn parameters(&self) -> Vec<(String, f64)> {
        let mut out: Vec<(String, f64)> = COEFFICIENTS
            .iter()
            .filter_map(|(key, absent)| {
                self.get(key)
                    .or(*absent)
                    .map(|value| (key.to_ascii_lowercase(), value))
            })
            .collect();
        let pressure = |(_, key, old): &(&str, &str, &str)| self.get(key).or_else(|| self.get(old));
        let [inflation, nominal] = PRESSURES.map(|entry| pressure(&entry));
        let nominal = nominal.or(inflation).unwrap_or(1e5);
        out.push((PRESSURES[0].0.to_owned(), inflation.unwrap_or(nominal)));
        out.push((PRESSURES[1].0.to_owned(), nominal));
        let version = match self.formula {
            Formula::Pac2002 => 0.0,
            Formula::Mf61 => 1.0,
        };
        let mode = match self.use_mode {
            UseMode::Longitudinal => 0.0,
            UseMode::Lateral => 1.0,
            UseMode::Uncombined => 2.0,
            UseMode::Combined => 3.0,
        };
        let side = match self.side {
            TyreSide::Left => 0.0,
            TyreSide::Right => 1.0,
        };
        out.push(("mf_version".to_owned(), version));
        out.push(("use_mode".to_owned(), mode));
        out.push(("tyreside".to_owned(), side));
        out
    }
}

/// Why a property file on disk could not be read.
#[derive(Clone, Debug, PartialEq)]
pub enum ReadFileError {
    /// The file could not be opened or read.
    Unreadable(String),
    /// It has this many bytes, more than [`MAX_FILE_BYTES`] (checked before it is read,
    /// so that no size of file is read into memory).
    TooLarge(u64),
    /// Its text is not a property file this reader takes.
    Format(TirError),
}

impl fmt::Display for ReadFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadFileError::Unreadable(why) => write!(f, "cannot read it: {why}"),
            ReadFileError::TooLarge(size) => write!(
                f,
                "{size} bytes, more than the {MAX_FILE_BYTES} a tire property file may have"
            ),
            ReadFileError::Format(error) => write!(f, "{error}"),
        }
    }
}

/// Reads the property file at `path` ([`read`]), refusing one over [`MAX_FILE_BYTES`]
/// before reading it.
pub fn read_file(path: &std::path::Path) -> Result<TireProperties, ReadFileError> {
    let unreadable = |error: std::io::Error| ReadFileError::Unreadable(error.to_string());
    let size = std::fs::metadata(path).map_err(unreadable)?.len();
    if size > MAX_FILE_BYTES as u64 {
        return Err(ReadFileError::TooLarge(size));
    }
    let text = std::fs::read_to_string(path).map_err(unreadable)?;
    read(&text).map_err(ReadFileError::Format)
}

/// Reads a Magic Formula property file; see the module documentation.
pub fn read(text: &str) -> Result<TireProperties, TirError> {
    let entries = entries(text)?;
    let units = units(&entries)?;
    let formula = formula(&entries)?;
    let use_mode = use_mode(&entries, formula)?;
    let side = match find(&entries, "TYRESIDE") {
        None => TyreSide::Left,
        Some(entry) => match &entry.value {
            Value::Text(side) if side.eq_ignore_ascii_case("LEFT") => TyreSide::Left,
            Value::Text(side) if side.eq_ignore_ascii_case("RIGHT") => TyreSide::Right,
            _ => return Err(error(entry.line, "TYRESIDE must be 'LEFT' or 'RIGHT'")),
        },
    };
    let mut values = BTreeMap::new();
    for entry in &entries {
        if let Value::Number(number) = entry.value {
            let factor = DIMENSIONED
                .iter()
                .find(|(key, _)| *key == entry.key)
                .map_or(1.0, |(_, d)| units.factor(*d));
            values.insert(entry.key.clone(), number * factor);
        }
    }
    for key in ["FNOMIN", "UNLOADED_RADIUS"] {
        match values.get(key) {
            None => {
                return Err(error(
                    0,
                    format!("{key} is missing (the Magic Formula needs it)"),
                ))
            }
            Some(value) if *value <= 0.0 => {
                let line = find(&entries, key).map_or(0, |e| e.line);
                return Err(error(line, format!("{key} must be above 0, got {value}")));
            }
            Some(_) => {}
        }
    }
    Ok(TireProperties {
        formula,
        use_mode,
        side,
        values,
    })
}

fn find<'a>(entries: &'a [Entry], key: &str) -> Option<&'a Entry> {
    entries.iter().find(|e| e.key == key)
}

/// The formula of `FITTYP`, or of `PROPERTY_FILE_FORMAT` without it.
fn formula(entries: &[Entry]) -> Result<Formula, TirError> {
    if let Some(entry) = find(entries, "FITTYP") {
        return match entry.value {
            Value::Number(n) if n == 6.0 || n == 21.0 => Ok(Formula::Pac2002),
            Value::Number(61.0) => Ok(Formula::Mf61),
            _ => Err(error(
                entry.line,
                format!(
                    "FITTYP {} is not a Magic Formula this reader evaluates (6 or 21: MF 5.2/PAC2002, 61: MF 6.1)",
                    show(&entry.value)
                ),
            )),
        };
    }
    match find(entries, "PROPERTY_FILE_FORMAT") {
        Some(entry) => match &entry.value {
            Value::Text(format) if format.eq_ignore_ascii_case("PAC2002") => Ok(Formula::Pac2002),
            value => Err(error(
                entry.line,
                format!(
                    "PROPERTY_FILE_FORMAT {} is not a Magic Formula this reader evaluates ('PAC2002', or FITTYP 6, 21 or 61)",
                    show(value)
                ),
            )),
        },
        None => Err(error(
            0,
            "neither FITTYP nor PROPERTY_FILE_FORMAT is given: not a Magic Formula property file",
        )),
    }
}

fn show(value: &Value) -> String {
    match value {
        Value::Number(n) => format!("{n}"),
        Value::Text(t) => format!("'{}'", shorten(t)),
    }
}

/// `USE_MODE` by the table of the formula: PAC2002 1 F_z only, 2 F_x, 3 F_y and M_z,
/// 4 combined; MF 6.1 0 F_z only, 1 F_x, 2 F_y and M_z, 3 uncombined, 4 combined;
/// plus 10 or more for relaxation, which is not modelled.
fn use_mode(entries: &[Entry], formula: Formula) -> Result<UseMode, TirError> {
    let Some(entry) = find(entries, "USE_MODE") else {
        return Ok(UseMode::Combined);
    };
    let Value::Number(number) = entry.value else {
        return Err(error(entry.line, "USE_MODE must be a number"));
    };
    let whole = number.abs() < 100.0 && number.fract() == 0.0 && number >= 0.0;
    let mode = if whole { (number as i64) % 10 } else { -1 };
    let chosen = match (formula, mode) {
        (Formula::Pac2002, 2) | (Formula::Mf61, 1) => Some(UseMode::Longitudinal),
        (Formula::Pac2002, 3) | (Formula::Mf61, 2) => Some(UseMode::Lateral),
        (Formula::Mf61, 3) => Some(UseMode::Uncombined),
        (_, 4) => Some(UseMode::Combined),
        _ => None,
    };
    chosen.ok_or_else(|| {
        let table = match formula {
            Formula::Pac2002 => "PAC2002: 2 F_x, 3 F_y and M_z, 4 combined",
            Formula::Mf61 => "MF 6.1: 1 F_x, 2 F_y and M_z, 3 uncombined, 4 combined",
        };
        error(
            entry.line,
            format!("USE_MODE {number} gives no tire forces this model evaluates ({table}; +10 relaxation, read as steady state)"),
        )
    })
}
