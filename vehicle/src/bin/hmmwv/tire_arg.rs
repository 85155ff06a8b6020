//! `--tire`: one of the study's tire laws and coefficient sets (`calspan-hmmwv`,
//! `calspan-thesis`, `dugoff`), or `mf:FILE.tir`, the Magic Formula coefficients of a
//! tire property file for the `mf` model (`vehicle::tire::tir` reads it).

use std::path::PathBuf;

use clap::ValueEnum;
use vehicle::hmmwv::study::TireChoice;
use vehicle::tire::tir;
use vehicle::Model;

use crate::failure::Failure;

/// A `--tire` value.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TireArg {
    /// A tire law of the study with its coefficients.
    Law(TireChoice),
    /// A Magic Formula property file.
    MagicFormula(PathBuf),
}

/// The names of the study's tire sets, for messages.
fn law_names() -> Vec<String> {
    TireChoice::value_variants()
        .iter()
        .filter_map(|choice| choice.to_possible_value())
        .map(|value| value.get_name().to_owned())
        .collect()
}

/// Parses `--tire`: a tire set's name or `mf:FILE.tir`.
pub fn parse_tire(text: &str) -> Result<TireArg, String> {
    if let Some(path) = text.strip_prefix("mf:") {
        return if path.is_empty() {
            Err("mf: needs a tire property file: mf:FILE.tir".to_owned())
        } else {
            Ok(TireArg::MagicFormula(PathBuf::from(path)))
        };
    }
    TireChoice::from_str(text, true)
        .map(TireArg::Law)
        .map_err(|_| format!("expected one of {} or mf:FILE.tir", law_names().join(", ")))
}

/// The name a run's title gives the tire of `--tire` (the default set without it).
pub fn title_of(tire: Option<&TireArg>) -> String {
    tire.map_or_else(
        || TireArg::Law(TireChoice::CalspanHmmwv).title(),
        TireArg::title,
    )
}

impl TireArg {
    /// The name a run's title gives the tire.
    pub fn title(&self) -> String {
        match self {
            TireArg::Law(choice) => choice
                .to_possible_value()
                .map_or_else(String::new, |value| value.get_name().to_owned()),
            TireArg::MagicFormula(path) => format!(
                "mf:{}",
                path.file_name()
                    .map_or_else(String::new, |name| name.to_string_lossy().into_owned())
            ),
        }
    }

    /// The parameter values of the tire for model `M`: a law's set, or every Magic
    /// Formula parameter of the file (refused when `M` has none, naming `--model mf`).
    pub fn values<M, const NX: usize, const NU: usize, const NY: usize>(
        &self,
    ) -> Result<Vec<(&'static str, f64)>, Failure>
    where
        M: Model<NX, NU, NY>,
    {
        let path = match self {
            TireArg::Law(choice) => return Ok(choice.values().to_vec()),
            TireArg::MagicFormula(path) => path,
        };
        let option = format!("--tire mf:{}", path.display());
        let tire = tir::read_file(path).map_err(|error| match error {
            tir::ReadFileError::Unreadable(_) => Failure::Io(format!("{option}: {error}")),
            error => Failure::BadInput(format!("{option}: {error}")),
        })?;
        tire.parameters()
            .into_iter()
            .map(|(name, value)| {
                M::PARAMS
                    .iter()
                    .find(|info| info.name == name)
                    .map(|info| (info.name, value))
                    .ok_or_else(|| {
                        Failure::BadInput(format!(
                            "{option}: the `{}` model has no Magic Formula parameters (no `{name}`); use --model mf",
                            M::NAME
                        ))
                    })
            })
            .collect()
    }
}
