//! Case files: a platform plus optional analysis settings, in TOML.
//!
//! The case file is read by this layer, above the topics whose specs it holds: the platform keys
//! and `[wave]` belong to [`crate::model`], `[hydro]`, `[current]`, `[wind]`, `[drift]` and
//! `[sea]` to [`crate::sea`], `[fatigue]` to [`crate::fatigue`], `[body]`/`[[tendon]]` (a planar
//! case) to [`crate::planar`]; `[checks]` is read by [`crate::report::assess`]. A [`Case`]
//! assembles them and hands each topic its own spec ([`Case::sea_case`],
//! [`Case::study_input`], [`Case::planar`]); no topic module reads a case.
//!
//! Layout (every key documented in `cases/README.md`):
//!
//! ```toml
//! name = "..."              # optional
//! tendons = 8               # the PlatformSpec keys, at top level
//! pretension_n = 3833338
//! # ...
//! [wave]                    # optional
//! force_n = 1.0e6
//! omega_rad_s = 0.6
//! [analysis]                # optional
//! amplitude_m = 10.0
//! ```

use crate::fatigue::study::{FatigueSpec, StudyInput};
use crate::model::{ModelError, Platform, PlatformSpec, WaveSpec};
use crate::planar::{PlanarCase, PlanarError};
use crate::sea::{
    CurrentSpec, DriftSpec, HydroSpec, SeaCase, SeaError, SeaSections, SeaSpec, WindSpec,
};
use crate::validate::{finite, positive, InvalidParameter};
use serde::{Deserialize, Serialize};
use std::path::Path;
use thiserror::Error;

/// Errors of case files: the file, its TOML, or a value a topic's validation refused.
///
/// Every message names the key as it is spelled in a case file.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum CaseError {
    /// A value of `[analysis]` outside its valid range.
    #[error(transparent)]
    Invalid(#[from] InvalidParameter),
    /// The platform keys or `[wave]` refused by [`Platform::new`].
    #[error(transparent)]
    Model(#[from] ModelError),
    /// An error of a planar case's keys ([`crate::planar`]).
    #[error(transparent)]
    Planar(#[from] PlanarError),
    /// Malformed TOML or a key of the wrong type or name, with its place in the file.
    #[error("{}", located(origin, location, message))]
    Toml {
        /// File name or `<input>`.
        origin: String,
        /// Line and column of the error, when the parser gave one.
        location: Option<Location>,
        /// The parser's message, e.g. "unknown field `foo`, expected one of ...".
        message: String,
    },
    /// A case file's value rejected by validation, with the place of its key when found.
    #[error("{}", located(origin, location, source))]
    Case {
        /// File name or `<input>`.
        origin: String,
        /// Line and column of the offending key, when it could be found.
        location: Option<Location>,
        /// The validation error.
        source: Box<CaseError>,
    },
    /// A case file could not be read.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The path given.
        path: String,
        /// The operating system's message.
        message: String,
    },
}

impl CaseError {
    /// The underlying error, with [`CaseError::Case`] location wrappers removed.
    ///
    /// ```
    /// use tlp_surge::case::{Case, CaseError};
    /// use tlp_surge::model::ModelError;
    /// let e = Case::from_toml_str(
    ///     "tendons = 1\npretension_n = 1\ntendon_length_m = 1\nhull_mass_kg = 1\n",
    /// )
    /// .unwrap_err();
    /// assert!(matches!(e.kind(), CaseError::Model(ModelError::Missing { key: "ea_n", .. })));
    /// ```
    pub fn kind(&self) -> &CaseError {
        match self {
            CaseError::Case { source, .. } => source.kind(),
            other => other,
        }
    }

    /// The platform model's error underneath, if that is what refused the case.
    pub fn model(&self) -> Option<&ModelError> {
        match self.kind() {
            CaseError::Model(m) => Some(m),
            _ => None,
        }
    }

    /// Whether the error is the input's fault (every case error is, but a set-down solve that
    /// did not converge): see [`crate::Error::is_usage`].
    pub fn is_usage(&self) -> bool {
        !matches!(self.model(), Some(ModelError::SetDownNoConvergence { .. }))
    }

    /// The case-file key the error is about, when it names one.
    fn key(&self) -> Option<&'static str> {
        match self {
            CaseError::Invalid(p) | CaseError::Model(ModelError::Invalid(p)) => Some(p.name),
            CaseError::Model(ModelError::Conflict { second, .. }) => Some(*second),
            _ => None,
        }
    }
}

fn located(origin: &str, location: &Option<Location>, message: &dyn std::fmt::Display) -> String {
    match location {
        Some(l) => format!("{origin}:{}:{}: {message}", l.line, l.column),
        None => format!("{origin}: {message}"),
    }
}

/// A place in a text file: 1-based line and column (the column counts characters).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Location {
    /// Line, from 1.
    pub line: usize,
    /// Column in characters, from 1.
    pub column: usize,
}

impl Location {
    /// The location of byte `offset` in `text` (clamped to the text; a non-boundary offset is
    /// moved back to the previous character boundary).
    ///
    /// ```
    /// use tlp_surge::case::Location;
    /// assert_eq!(Location::of_offset("ab\ncd", 4), Location { line: 2, column: 2 });
    /// ```
    pub fn of_offset(text: &str, offset: usize) -> Location {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        Location { line, column }
    }
}

/// Raw `[analysis]` table: optional settings of a run.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisSpec {
    /// Initial surge offset A [m] of a free-vibration run (x(0) = A, x'(0) = 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude_m: Option<f64>,
    /// Length of the simulated record [s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration_s: Option<f64>,
    /// Output sampling interval [s].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub output_dt_s: Option<f64>,
}

/// Validated analysis settings; each is `None` when not given (the caller's default applies).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Analysis {
    amplitude_m: Option<f64>,
    duration_s: Option<f64>,
    output_dt_s: Option<f64>,
}

impl Analysis {
    /// Validates the settings.
    ///
    /// # Errors
    /// [`InvalidParameter`] naming `amplitude_m` when not finite, `duration_s` or
    /// `output_dt_s` when not finite and > 0, or `output_dt_s` when larger than `duration_s`.
    pub fn new(spec: AnalysisSpec) -> Result<Self, InvalidParameter> {
        if let Some(a) = spec.amplitude_m {
            finite("amplitude_m", a)?;
        }
        if let Some(d) = spec.duration_s {
            positive("duration_s", d, "a finite number > 0 s")?;
        }
        if let Some(dt) = spec.output_dt_s {
            positive("output_dt_s", dt, "a finite number > 0 s")?;
            if let Some(d) = spec.duration_s {
                if dt > d {
                    return Err(InvalidParameter::new(
                        "output_dt_s",
                        dt,
                        "a finite number > 0 s, at most duration_s",
                    ));
                }
            }
        }
        Ok(Self {
            amplitude_m: spec.amplitude_m,
            duration_s: spec.duration_s,
            output_dt_s: spec.output_dt_s,
        })
    }
    /// Initial surge offset A [m] of a free run, if given.
    pub fn amplitude_m(&self) -> Option<f64> {
        self.amplitude_m
    }
    /// Record length [s], if given.
    pub fn duration_s(&self) -> Option<f64> {
        self.duration_s
    }
    /// Output sampling interval [s], if given.
    pub fn output_dt_s(&self) -> Option<f64> {
        self.output_dt_s
    }
}

/// The file layout: platform keys at top level, `[wave]`, `[analysis]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseFile {
    name: Option<String>,
    tendons: i64,
    pretension_n: f64,
    tendon_length_m: f64,
    ea_n: Option<f64>,
    tendon_area_m2: Option<f64>,
    youngs_modulus_pa: Option<f64>,
    hull_mass_kg: f64,
    added_mass_kg: Option<f64>,
    waterplane_area_m2: Option<f64>,
    water_density_kg_m3: Option<f64>,
    gravity_m_s2: Option<f64>,
    damping_ratio: Option<f64>,
    damping_n_s_m: Option<f64>,
    wave: Option<WaveSpec>,
    analysis: Option<AnalysisSpec>,
    hydro: Option<HydroSpec>,
    current: Option<CurrentSpec>,
    wind: Option<WindSpec>,
    drift: Option<DriftSpec>,
    sea: Option<SeaSpec>,
    fatigue: Option<FatigueSpec>,
    checks: Option<toml::Table>,
}

/// A case: a validated platform with its name and analysis settings, read from TOML.
///
/// ```
/// use tlp_surge::case::Case;
/// let e = Case::from_toml_str("tendons = 1\nfoo = 2\n").unwrap_err();
/// assert!(e.to_string().starts_with("<input>:2:1: unknown field `foo`"), "{e}");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    name: Option<String>,
    platform: Platform,
    analysis: Analysis,
    sea: SeaSections,
    fatigue: Option<FatigueSpec>,
    planar: Option<PlanarCase>,
    checks: Option<toml::Table>,
}

impl Case {
    /// The planar model of a case with `[body]` and `[[tendon]]` (see [`crate::planar`]).
    pub fn planar(&self) -> Option<&PlanarCase> {
        self.planar.as_ref()
    }

    /// Builds a case from its parts.
    pub fn new(name: Option<String>, platform: Platform, analysis: Analysis) -> Self {
        Self {
            name,
            platform,
            analysis,
            sea: SeaSections::default(),
            fatigue: None,
            planar: None,
            checks: None,
        }
    }

    /// The `[checks]` section as written (its keys are read and validated by
    /// [`crate::report::assess::ChecksSpec::from_case`]).
    pub fn checks_section(&self) -> Option<&toml::Table> {
        self.checks.as_ref()
    }

    /// The `[fatigue]` section as read (validated by [`crate::fatigue::study::TendonStress::new`]).
    pub fn fatigue_section(&self) -> Option<&FatigueSpec> {
        self.fatigue.as_ref()
    }

    /// The case with this `[fatigue]` section.
    pub fn with_fatigue_section(mut self, spec: Option<FatigueSpec>) -> Self {
        self.fatigue = spec;
        self
    }

    /// The case with these sea-related sections (`[hydro]`, `[current]`, `[wind]`, `[drift]`,
    /// `[sea]`; validated by [`Case::sea_case`]).
    pub fn with_sea_sections(mut self, sea: SeaSections) -> Self {
        self.sea = sea;
        self
    }

    /// The sea-related sections as read (see [`crate::sea::SeaCase`]).
    pub fn sea_sections(&self) -> &SeaSections {
        &self.sea
    }

    /// The platform with its validated sea-related sections (see [`SeaCase::new`]).
    ///
    /// # Errors
    /// As [`SeaCase::new`].
    pub fn sea_case(&self) -> Result<SeaCase, SeaError> {
        SeaCase::new(&self.platform, &self.sea)
    }

    /// What a fatigue study reads of the case (see [`crate::fatigue::study::Study::new`]).
    pub fn study_input(&self) -> StudyInput<'_> {
        StudyInput {
            name: self.name.as_deref(),
            platform: &self.platform,
            sea: &self.sea,
            fatigue: self.fatigue.as_ref(),
        }
    }

    /// Parses and validates a case from TOML text; errors are reported at `<input>`.
    ///
    /// # Errors
    /// As [`Case::from_toml_with_origin`].
    pub fn from_toml_str(text: &str) -> Result<Case, CaseError> {
        Self::from_toml_with_origin(text, "<input>")
    }

    /// Parses and validates a case from TOML text, naming `origin` (e.g. the file name) in errors.
    ///
    /// # Errors
    /// - [`CaseError::Toml`] with line and column for malformed TOML, unknown keys (named, with
    ///   the list of valid keys), missing required keys and values of the wrong type;
    /// - [`CaseError::Case`] wrapping the validation error of [`Platform::new`] or
    ///   [`Analysis::new`], located at the offending key when it can be found in the text.
    pub fn from_toml_with_origin(text: &str, origin: &str) -> Result<Case, CaseError> {
        Self::from_toml_in(text, origin, None)
    }

    /// As [`Case::from_toml_with_origin`], with relative file names in the case (the
    /// `[hydro] potential_flow` root) taken relative to `base` (the case file's folder).
    ///
    /// # Errors
    /// As [`Case::from_toml_with_origin`].
    pub fn from_toml_in(text: &str, origin: &str, base: Option<&Path>) -> Result<Case, CaseError> {
        // TOML allows no control character but tab, anywhere (comments included); the parser
        // reports those with an empty message, so they are found and named here.
        if let Some((at, c)) = text
            .char_indices()
            .find(|&(_, c)| c.is_control() && !matches!(c, '\t' | '\n' | '\r'))
        {
            return Err(CaseError::Toml {
                origin: origin.to_string(),
                location: Some(Location::of_offset(text, at)),
                message: format!(
                    "control character U+{:04X} is not allowed in TOML (not even in a comment \
                     or a string; write it as an escape such as \\u{:04X} inside a string)",
                    c as u32, c as u32
                ),
            });
        }
        let toml_error = |e: toml::de::Error| {
            let message = e.message().trim_end();
            CaseError::Toml {
                origin: origin.to_string(),
                location: e.span().map(|s| Location::of_offset(text, s.start)),
                message: if message.is_empty() {
                    "malformed TOML here (the parser gave no detail)".to_string()
                } else {
                    message.to_string()
                },
            }
        };
        // A planar case ([body], [[tendon]], [[hydro.members]]) is read by the planar module,
        // which writes the surge model's equivalent keys back into the table.
        let mut planar = None;
        let raw: CaseFile = match toml::from_str::<toml::Table>(text) {
            Ok(mut table) if crate::planar::case::is_planar(&table) => {
                planar = Some(crate::planar::case::split(&mut table, base).map_err(|e| {
                    CaseError::Case {
                        origin: origin.to_string(),
                        location: None,
                        source: Box::new(e.into()),
                    }
                })?);
                toml::Value::Table(table).try_into().map_err(toml_error)?
            }
            _ => toml::from_str(text).map_err(toml_error)?,
        };
        let spec = PlatformSpec {
            tendons: raw.tendons,
            pretension_n: raw.pretension_n,
            tendon_length_m: raw.tendon_length_m,
            ea_n: raw.ea_n,
            tendon_area_m2: raw.tendon_area_m2,
            youngs_modulus_pa: raw.youngs_modulus_pa,
            hull_mass_kg: raw.hull_mass_kg,
            added_mass_kg: raw.added_mass_kg,
            waterplane_area_m2: raw.waterplane_area_m2,
            water_density_kg_m3: raw.water_density_kg_m3,
            gravity_m_s2: raw.gravity_m_s2,
            damping_ratio: raw.damping_ratio,
            damping_n_s_m: raw.damping_n_s_m,
            wave: raw.wave,
        };
        let wrap = |e: CaseError| CaseError::Case {
            origin: origin.to_string(),
            location: e.key().and_then(|k| find_key(text, k)),
            source: Box::new(e),
        };
        let platform = Platform::new(spec).map_err(|e| wrap(e.into()))?;
        let analysis =
            Analysis::new(raw.analysis.unwrap_or_default()).map_err(|e| wrap(e.into()))?;
        Ok(Case {
            name: raw.name,
            platform,
            analysis,
            sea: SeaSections {
                hydro: raw.hydro,
                current: raw.current,
                wind: raw.wind,
                drift: raw.drift,
                sea: raw.sea,
            },
            fatigue: raw.fatigue,
            planar,
            checks: raw.checks,
        })
    }

    /// Reads, parses and validates a case file.
    ///
    /// # Errors
    /// [`CaseError::Io`] when the file cannot be read; otherwise as
    /// [`Case::from_toml_with_origin`], with the path as origin.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Case, CaseError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| CaseError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml_in(&text, &path.display().to_string(), path.parent())
    }

    /// The case's name, if given.
    pub fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    /// The platform.
    pub fn platform(&self) -> &Platform {
        &self.platform
    }
    /// The analysis settings.
    pub fn analysis(&self) -> &Analysis {
        &self.analysis
    }
    /// Splits the case into its platform and analysis settings.
    pub fn into_parts(self) -> (Option<String>, Platform, Analysis) {
        (self.name, self.platform, self.analysis)
    }
}

/// Best-effort location of `key = ...` (first line whose first token is the key).
///
/// Key names are unique across the tables of a case file, so the table need not be tracked.
fn find_key(text: &str, key: &str) -> Option<Location> {
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        if let Some(rest) = trimmed.strip_prefix(key) {
            let rest = rest.trim_start();
            if rest.starts_with('=') {
                return Some(Location::of_offset(text, offset + indent));
            }
        }
        offset += line.len();
    }
    None
}
