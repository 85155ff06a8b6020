//! The `.tir` reader (`vehicle::tire::tir`): the sample file, [UNITS], FITTYP and
//! PROPERTY_FILE_FORMAT, USE_MODE, TYRESIDE, comments and strings, refusals naming the
//! line, the parameters it gives the Magic Formula models, and hostile input.

use proptest::prelude::*;
use vehicle::hmmwv::{Hmmwv14Mf, Hmmwv14Published};
use vehicle::tire::tir::{self, Formula, TyreSide, UseMode};
use vehicle::Model;

const SAMPLE: &str = include_str!("../assets/HMMWV_Pac02Tire.tir");

/// A minimal file around `model` (the [MODEL] lines) and `extra` lines.
fn file(model: &str, extra: &str) -> String {
    format!("[MODEL]\n{model}\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[VERTICAL]\nFNOMIN = 4000\n{extra}\n")
}

fn value(params: &[(String, f64)], name: &str) -> f64 {
    params
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("{name} is among the parameters"))
        .1
}

#[test]
fn the_sample_is_pac2002_combined_left() {
    let tire = tir::read(SAMPLE).expect("the sample reads");
    assert_eq!(tire.formula, Formula::Pac2002);
    assert_eq!(tire.use_mode, UseMode::Combined);
    assert_eq!(tire.side, TyreSide::Left);
    assert_eq!(tire.get("FNOMIN"), Some(35000.0));
    assert_eq!(tire.get("LFZO"), Some(0.580904846));
    assert_eq!(tire.get("PEX4"), Some(2.6509e-6));
    assert_eq!(tire.get("VXLOW"), Some(1.0));
    let params = tire.parameters();
    assert_eq!(value(&params, "inflpres"), 800000.0);
    assert_eq!(value(&params, "nompres"), 800000.0);
    assert_eq!(
        value(&params, "pky4"),
        2.0,
        "PAC2002's fixed PKY4 where the file omits it"
    );
    assert_eq!(value(&params, "lkyc"), 1.0, "scale factors default to 1");
    assert_eq!(value(&params, "qbz6"), 0.0, "coefficients default to 0");
}

/// The MF variant's defaults are the sample file, and the reader fills every parameter
/// the variant adds to the published form (so a file leaves nothing of the sample).
#[test]
fn the_reader_fills_every_tire_parameter_of_the_mf_variant() {
    let params = tir::read(SAMPLE).unwrap().parameters();
    let model = Hmmwv14Mf::default();
    for (name, value) in &params {
        assert_eq!(
            model.param(name),
            Some(*value),
            "{name}: the default is the sample's"
        );
    }
    let added: Vec<&str> = Hmmwv14Mf::PARAMS
        .iter()
        .map(|info| info.name)
        .filter(|name| {
            !Hmmwv14Published::PARAMS
                .iter()
                .any(|info| info.name == *name)
        })
        .collect();
    assert!(
        added.len() > 100,
        "the coefficients are parameters: {}",
        added.len()
    );
    for name in added {
        assert!(
            params.iter().any(|(n, _)| n == name),
            "the reader sets {name}"
        );
    }
}

#[test]
fn units_convert_to_si() {
    let text = "[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\nANGLE = 'degree'\nTIME = 'second'\nPRESSURE = 'kPa'\n\
                [MODEL]\nFITTYP = 61\nVXLOW = 500\n[DIMENSION]\nUNLOADED_RADIUS = 300\n[VERTICAL]\nFNOMIN = 4\n\
                [OPERATING_CONDITIONS]\nINFLPRES = 220\nNOMPRES = 200\n[INCLINATION_ANGLE_RANGE]\nCAMMAX = 15\n\
                [LATERAL_COEFFICIENTS]\nPKY1 = -15.3\n";
    let tire = tir::read(text).expect("reads");
    assert!((tire.get("UNLOADED_RADIUS").unwrap() - 0.3).abs() < 1e-15);
    assert!((tire.get("FNOMIN").unwrap() - 4000.0).abs() < 1e-9);
    assert!(
        (tire.get("VXLOW").unwrap() - 0.5).abs() < 1e-15,
        "mm/s to m/s"
    );
    assert!((tire.get("CAMMAX").unwrap() - 15f64.to_radians()).abs() < 1e-15);
    assert!((tire.get("INFLPRES").unwrap() - 220e3).abs() < 1e-9);
    assert_eq!(
        tire.get("PKY1"),
        Some(-15.3),
        "coefficients are dimensionless"
    );
    assert_eq!(tire.formula, Formula::Mf61);
    let params = tire.parameters();
    assert_eq!(value(&params, "nompres"), 200e3);
    assert_eq!(value(&params, "mf_version"), 1.0);
}

#[test]
fn fittyp_and_the_format_choose_the_formula() {
    for (model, formula) in [
        ("FITTYP = 6", Formula::Pac2002),
        ("FITTYP = 21", Formula::Pac2002),
        ("FITTYP = 61", Formula::Mf61),
        ("PROPERTY_FILE_FORMAT = 'PAC2002'", Formula::Pac2002),
        (
            "PROPERTY_FILE_FORMAT = 'MF_TYRE'\nFITTYP = 61",
            Formula::Mf61,
        ),
    ] {
        assert_eq!(
            tir::read(&file(model, "")).unwrap().formula,
            formula,
            "{model}"
        );
    }
}

#[test]
fn other_formats_are_refused_naming_the_line() {
    for (model, line, says) in [
        ("FITTYP = 62", 2, "FITTYP 62"),
        ("FITTYP = 5", 2, "FITTYP 5"),
        ("PROPERTY_FILE_FORMAT = 'FIALA'", 2, "'FIALA'"),
        ("PROPERTY_FILE_FORMAT = 'PAC89'", 2, "'PAC89'"),
        (
            "$ a comment\nPROPERTY_FILE_FORMAT = 'MF_TYRE'\nFITTYP = 'x'",
            4,
            "FITTYP 'x'",
        ),
    ] {
        let error = tir::read(&file(model, "")).expect_err(model);
        assert_eq!(error.line, line, "{model}: {error}");
        assert!(error.to_string().contains(says), "{model}: {error}");
        assert!(
            error.to_string().starts_with(&format!("line {line}: ")),
            "{error}"
        );
    }
    let error = tir::read("[MODEL]\nUSE_MODE = 4\n").unwrap_err();
    assert!(
        error
            .to_string()
            .contains("not a Magic Formula property file"),
        "{error}"
    );
}

#[test]
fn use_mode_follows_the_formulas_table() {
    for (model, mode) in [
        ("FITTYP = 6\nUSE_MODE = 2", UseMode::Longitudinal),
        ("FITTYP = 6\nUSE_MODE = 3", UseMode::Lateral),
        ("FITTYP = 6\nUSE_MODE = 14", UseMode::Combined),
        ("FITTYP = 61\nUSE_MODE = 1", UseMode::Longitudinal),
        ("FITTYP = 61\nUSE_MODE = 2", UseMode::Lateral),
        ("FITTYP = 61\nUSE_MODE = 3", UseMode::Uncombined),
        ("FITTYP = 61\nUSE_MODE = 4", UseMode::Combined),
        ("FITTYP = 61", UseMode::Combined),
    ] {
        assert_eq!(
            tir::read(&file(model, "")).unwrap().use_mode,
            mode,
            "{model}"
        );
    }
    for model in [
        "FITTYP = 6\nUSE_MODE = 1",
        "FITTYP = 61\nUSE_MODE = 0",
        "FITTYP = 61\nUSE_MODE = 5",
        "FITTYP = 6\nUSE_MODE = 2.5",
    ] {
        let error = tir::read(&file(model, "")).expect_err(model);
        assert_eq!(error.line, 3, "{model}: {error}");
        assert!(error.message.contains("USE_MODE"), "{error}");
    }
}

#[test]
fn tyreside_and_its_refusal() {
    let right = tir::read(&file("FITTYP = 61\nTYRESIDE = 'Right'", "")).unwrap();
    assert_eq!(right.side, TyreSide::Right);
    assert_eq!(value(&right.parameters(), "tyreside"), 1.0);
    let error = tir::read(&file("FITTYP = 61\nTYRESIDE = 'SYMMETRIC'", "")).unwrap_err();
    assert_eq!(error.line, 3);
}

#[test]
fn comments_strings_and_case() {
    let text = "! a comment line\n$ another\n[model]   $ trailing\nfittyp = 61 ! also a comment\n\
                FUNCTION_NAME = 'TYR$902!x'  $ quoted $ and ! stay\n[DIMENSION]\nunloaded_radius=0.3\n\
                [VERTICAL]\nFNOMIN = 4.0E+03\n[SHAPE]\n{radial width}\n 1.0 0.0\n";
    let entries = tir::entries(text).expect("reads");
    let name = entries.iter().find(|e| e.key == "FUNCTION_NAME").unwrap();
    assert_eq!(name.value, tir::Value::Text("TYR$902!x".to_owned()));
    assert_eq!(name.line, 5);
    assert_eq!(name.section, "MODEL");
    let tire = tir::read(text).unwrap();
    assert_eq!(tire.get("FNOMIN"), Some(4000.0));
}

#[test]
fn malformed_lines_are_refused_naming_the_line() {
    for (extra, says) in [
        ("PCX1 1.6", "expected `KEY = value`"),
        ("PCX1 = ", "missing"),
        ("PCX1 = 1.6.2", "not a number"),
        ("PCX1 = 1e999", "not a finite number"),
        ("PCX1 = 'open", "not closed"),
        ("[OPEN", "lacks its `]`"),
        ("FNOMIN = 5000", "given twice"),
        ("[UNITS]\nFORCE = 'furlong'", "unknown FORCE unit"),
    ] {
        let text = file("FITTYP = 61", extra);
        let error = tir::read(&text).expect_err(extra);
        assert_eq!(error.line, 6 + extra.lines().count(), "{extra}: {error}");
        assert!(error.message.contains(says), "{extra}: {error}");
    }
    let error =
        tir::read(&file("FITTYP = 61", "").replace("FNOMIN = 4000", "FNOMIN = -1")).unwrap_err();
    assert!(error.message.contains("FNOMIN must be above 0"), "{error}");
    let error = tir::read(&file("FITTYP = 61", "").replace("FNOMIN = 4000", "")).unwrap_err();
    assert!(error.message.contains("FNOMIN is missing"), "{error}");
}

#[test]
fn an_oversized_file_is_refused() {
    let text = "$".repeat(tir::MAX_FILE_BYTES + 1);
    assert!(tir::read(&text).unwrap_err().message.contains("bytes"));
}

proptest! {
    /// Any text gives a tire or a refusal, never a panic.
    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,400}") {
        let _ = tir::read(&text);
    }

    /// Lines of the sample, mutated (dropped, replaced by noise, cut short), give a tire
    /// or a refusal naming a line of the file, never a panic.
    #[test]
    fn mutated_samples_never_panic(
        edits in proptest::collection::vec((0usize..400, 0u8..3, "[ -~]{0,30}"), 1..8)
    ) {
        let mut lines: Vec<String> = SAMPLE.lines().map(str::to_owned).collect();
        for (at, kind, noise) in edits {
            let at = at % lines.len();
            match kind {
                0 => { lines.remove(at); }
                1 => lines[at] = noise,
                _ => { let keep = lines[at].len() / 2; let cut: String = lines[at].chars().take(keep).collect(); lines[at] = cut; }
            }
        }
        let text = lines.join("\n");
        if let Err(error) = tir::read(&text) {
            prop_assert!(error.line <= lines.len(), "{}", error);
            prop_assert!(!error.message.is_empty());
        }
    }
}
