//! Case files: a platform plus optional analysis settings, in TOML.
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

use super::platform::{Platform, PlatformSpec, WaveSpec};
use super::ModelError;
use crate::validate::{finite, positive, InvalidParameter};
use serde::{Deserialize, Serialize};
use std::path::Path;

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
    /// use tlp_surge::model::Location;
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
    /// [`ModelError::Invalid`] naming `amplitude_m` when not finite, `duration_s` or
    /// `output_dt_s` when not finite and > 0, or `output_dt_s` when larger than `duration_s`.
    pub fn new(spec: AnalysisSpec) -> Result<Self, ModelError> {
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
                    )
                    .into());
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
    hydro: Option<crate::sea::HydroSpec>,
    current: Option<crate::sea::CurrentSpec>,
    wind: Option<crate::sea::WindSpec>,
    drift: Option<crate::sea::DriftSpec>,
    sea: Option<crate::sea::SeaSpec>,
    fatigue: Option<crate::fatigue::study::FatigueSpec>,
    checks: Option<toml::Table>,
}

/// A case: a validated platform with its name and analysis settings, read from TOML.
///
/// ```
/// use tlp_surge::model::Case;
/// let e = Case::from_toml_str("tendons = 1\nfoo = 2\n").unwrap_err();
/// assert!(e.to_string().starts_with("<input>:2:1: unknown field `foo`"), "{e}");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    name: Option<String>,
    platform: Platform,
    analysis: Analysis,
    sea: crate::sea::SeaSections,
    fatigue: Option<crate::fatigue::study::FatigueSpec>,
    planar: Option<crate::planar::PlanarCase>,
    checks: Option<toml::Table>,
}

impl Case {
    /// The planar model of a case with `[body]` and `[[tendon]]` (see [`crate::planar`]).
    pub fn planar(&self) -> Option<&crate::planar::PlanarCase> {
        self.planar.as_ref()
    }

    /// Builds a case from its parts.
    pub fn new(name: Option<String>, platform: Platform, analysis: Analysis) -> Self {
        Self {
            name,
            platform,
            analysis,
            sea: crate::sea::SeaSections::default(),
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
    pub fn fatigue_section(&self) -> Option<&crate::fatigue::study::FatigueSpec> {
        self.fatigue.as_ref()
    }

    /// The case with this `[fatigue]` section.
    pub fn with_fatigue_section(
        mut self,
        spec: Option<crate::fatigue::study::FatigueSpec>,
    ) -> Self {
        self.fatigue = spec;
        self
    }

    /// The case with these sea-related sections (`[hydro]`, `[current]`, `[wind]`, `[drift]`,
    /// `[sea]`; validated by [`crate::sea::SeaCase::from_case`]).
    pub fn with_sea_sections(mut self, sea: crate::sea::SeaSections) -> Self {
        self.sea = sea;
        self
    }

    /// The sea-related sections as read (see [`crate::sea::SeaCase`]).
    pub fn sea_sections(&self) -> &crate::sea::SeaSections {
        &self.sea
    }

    /// Parses and validates a case from TOML text; errors are reported at `<input>`.
    ///
    /// # Errors
    /// As [`Case::from_toml_with_origin`].
    pub fn from_toml_str(text: &str) -> Result<Case, ModelError> {
        Self::from_toml_with_origin(text, "<input>")
    }

    /// Parses and validates a case from TOML text, naming `origin` (e.g. the file name) in errors.
    ///
    /// # Errors
    /// - [`ModelError::Toml`] with line and column for malformed TOML, unknown keys (named, with
    ///   the list of valid keys), missing required keys and values of the wrong type;
    /// - [`ModelError::Case`] wrapping the validation error of [`Platform::new`] or
    ///   [`Analysis::new`], located at the offending key when it can be found in the text.
    pub fn from_toml_with_origin(text: &str, origin: &str) -> Result<Case, ModelError> {
        Self::from_toml_in(text, origin, None)
    }

    /// As [`Case::from_toml_with_origin`], with relative file names in the case (the
    /// `[hydro] potential_flow` root) taken relative to `base` (the case file's folder).
    ///
    /// # Errors
    /// As [`Case::from_toml_with_origin`].
    pub fn from_toml_in(text: &str, origin: &str, base: Option<&Path>) -> Result<Case, ModelError> {
        // TOML allows no control character but tab, anywhere (comments included); the parser
        // reports those with an empty message, so they are found and named here.
        if let Some((at, c)) = text
            .char_indices()
            .find(|&(_, c)| c.is_control() && !matches!(c, '\t' | '\n' | '\r'))
        {
            return Err(ModelError::Toml {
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
            ModelError::Toml {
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
                    ModelError::Case {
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
        let wrap = |e: ModelError| {
            let key = match &e {
                ModelError::Invalid(p) => Some(p.name),
                ModelError::Conflict { second, .. } => Some(*second),
                _ => None,
            };
            ModelError::Case {
                origin: origin.to_string(),
                location: key.and_then(|k| find_key(text, k)),
                source: Box::new(e),
            }
        };
        let platform = Platform::new(spec).map_err(wrap)?;
        let analysis = Analysis::new(raw.analysis.unwrap_or_default()).map_err(wrap)?;
        Ok(Case {
            name: raw.name,
            platform,
            analysis,
            sea: crate::sea::SeaSections {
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
    /// [`ModelError::Io`] when the file cannot be read; otherwise as
    /// [`Case::from_toml_with_origin`], with the path as origin.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Case, ModelError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::Io {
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
