//! Fatigue studies: one sea state with N seeds, or a scatter diagram, each (sea state, seed)
//! simulated, rainflow-counted and damaged; long-term damage, life and the DFF check; shards
//! for a cluster and their exact merge.
//!
//! # The computation
//!
//! 1. Tasks are the pairs (sea state i, seed j), numbered `t = i · seeds + j`.
//! 2. Task t simulates one record of length T with the phase seed
//!    [`task_seed`]`(study_seed, i, j)` (a portable hash: the result never depends on the thread
//!    count, the task order or the shard layout), streams the tension per tendon [N] through a
//!    [`RainflowCounter`] (ASTM half-cycle residue) into a [`MinerSum`] whose stress range is
//!    `ΔT / A` (A the steel area, [`TendonStress`]; SCF and thickness act through the S-N curve),
//!    and keeps the record's damage and largest tension. Records are never stored.
//! 3. Per sea state: the mean damage `D̄_i = (Σ_j D_ij) / N` summed over j in increasing order,
//!    and the sample standard deviation (N - 1 in the denominator; 0 for one seed).
//! 4. Annual damage `D_year = (Σ_i p_i D̄_i) · Y / T` summed over i in increasing order, with
//!    Y = [`SECONDS_PER_YEAR`]; life = 1 / D_year; the DFF check of [`design_check`].
//!
//! The summation order is fixed and independent of how tasks were scheduled, so a parallel run,
//! a serial run and a merge of shards give the same bits.
//!
//! # Shards
//!
//! Shard K of N (0 <= K < N <= [`MAX_SHARDS`]) runs the tasks with `t mod N = K` and writes a
//! [`ShardFile`]: the study's configuration, its fingerprint, a checksum of its results, and per
//! task the damage and largest tension as IEEE-754 bit patterns (so nothing is lost in a
//! decimal round trip).
//!
//! - **Fingerprint** ([`StudyConfig::fingerprint`]): FNV-1a 64 of the canonical JSON of the
//!   resolved study: the case's parsed content ([`StudyCase`]: platform keys, `[hydro]`,
//!   `[current]`, `[wind]`, `[drift]`, `[sea]`, `[fatigue]`; not the file's path, name or
//!   `[analysis]`), every resolved setting (tendon model, sea states, seeds, study seed,
//!   duration, S-N curve, SCF, thickness factor, steel area, DFF, design life) and the program
//!   version. The same case read as `./case.toml` or `case.toml` is the same study; a case
//!   edited between shards is another. `source` (the path) is kept for people, outside the hash.
//! - **Checksum** ([`ShardFile::results_checksum`]): FNV-1a 64 over the fingerprint, the shard
//!   and every task's number, seed and result bits; [`ShardFile::verify`] also checks that each
//!   seed is the study's, that the results are finite (damage >= 0) and that the decimals equal
//!   the bits. It catches edits and damaged copies, not forgery.
//!
//! [`merge_shards`] verifies every file, refuses shards of different studies (printing both
//! fingerprints and what differs), of different N, a shard given twice, and missing shards
//! (counted, the first few named, without allocating per shard), then aggregates exactly as
//! step 3-4.
//!
//! # Limits
//!
//! Checked before any record is simulated, with the setting and the limit in the message:
//! seeds in [1, [`MAX_SEEDS`]], sea states × seeds <= [`MAX_RECORDS`] (each record's result is
//! kept), N <= [`MAX_SHARDS`]; the samples of a record are limited by the sea model
//! ([`crate::sea::synthesis::MAX_SAMPLES`], [`crate::sea::response::MAX_KINEMATICS`]).
//!
//! A Slurm job array running a study as 16 shards (`$SLURM_ARRAY_TASK_ID` is K):
//!
//! ```text
//! #!/bin/bash
//! #SBATCH --job-name=tlp-fatigue
//! #SBATCH --array=0-15
//! #SBATCH --cpus-per-task=8
//! #SBATCH --time=02:00:00
//! tlp-surge fatigue --case cases/mit-nrel-5mw-tlp.toml --scatter scatter.csv --seeds 20 \
//!     --threads "$SLURM_CPUS_PER_TASK" --shard "$SLURM_ARRAY_TASK_ID/16" --out shards/
//! ```
//!
//! then, after the array (e.g. `sbatch --dependency=afterok:<jobid>`):
//! `tlp-surge fatigue merge shards/shard-*-of-16.json --json > result.json`.
//!
//! # Scatter diagrams
//!
//! CSV with columns `hs,tp,probability` (header optional; Hs [m], Tp [s]) or TOML with
//! `[[sea_state]]` tables `hs_m`, `tp_s`, `probability`. Probabilities must be >= 0 and sum to 1
//! within [`PROBABILITY_TOLERANCE`].

use super::miner::{design_check, DesignCheck, MinerSum, SECONDS_PER_YEAR};
use super::rainflow::{RainflowCounter, Residue};
use super::sn::SnCurve;
use super::FatigueError;
use crate::sea::task_seed;
use crate::validate::{positive, InvalidParameter};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::Mutex;

/// Allowed |Σ p - 1| of a scatter diagram.
pub const PROBABILITY_TOLERANCE: f64 = 1e-6;

/// Largest number of seeds per sea state.
pub const MAX_SEEDS: usize = 1_000_000;
/// Largest number of records (sea states × seeds) of one study: every record's result is kept
/// (about 50 bytes each, and a line of the result), so the study's memory and output grow with
/// it.
pub const MAX_RECORDS: usize = 1_000_000;
/// Largest shard count N of `K/N` (a shard holds at least one record only when N <= records,
/// so [`MAX_RECORDS`] is the most that is ever useful).
pub const MAX_SHARDS: usize = 1_000_000;

/// Default S-N curve of tendons (a choice: DNV D in seawater with cathodic protection).
pub const DEFAULT_CURVE: &str = "DNV-RP-C203:2016:D:seawater-cp";
/// Default design fatigue factor (DNV-OS-C105 for tendons that cannot be inspected: 10).
pub const DEFAULT_DFF: f64 = 10.0;
/// Default design life [years].
pub const DEFAULT_DESIGN_LIFE_YEARS: f64 = 20.0;
/// Default Young's modulus of tendon steel [Pa], used to derive the steel area from EA.
pub const DEFAULT_STEEL_MODULUS_PA: f64 = 2.1e11;

/// Raw `[fatigue]` case section; every key optional.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FatigueSpec {
    /// Steel area of one tendon [m²] [default: the case's `tendon_area_m2`, else
    /// `ea_n / steel_modulus_pa`].
    pub steel_area_m2: Option<f64>,
    /// Young's modulus used with `ea_n` [Pa] [default 2.1e11].
    pub steel_modulus_pa: Option<f64>,
    /// Stress concentration factor, >= 1 [default 1].
    pub scf: Option<f64>,
    /// Wall thickness for the thickness correction [mm] [default: none].
    pub thickness_mm: Option<f64>,
    /// S-N curve name [default DNV-RP-C203:2016:D:seawater-cp].
    pub sn_curve: Option<String>,
    /// Design fatigue factor, >= 1 [default 10].
    pub dff: Option<f64>,
    /// Design life [years] [default 20].
    pub design_life_years: Option<f64>,
}

/// Tendon stress and endurance: the steel area, the S-N curve (with SCF and thickness), DFF
/// and design life.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TendonStress {
    /// Steel area of one tendon [m²].
    pub area_m2: f64,
    /// S-N curve with SCF and thickness correction.
    pub curve: SnCurve,
    /// Design fatigue factor.
    pub dff: f64,
    /// Design life [years].
    pub design_life_years: f64,
}

impl TendonStress {
    /// Builds it from a `[fatigue]` section, the platform's tendon area or EA, and overrides of
    /// the curve and DFF (CLI flags).
    ///
    /// # Errors
    /// [`FatigueError::Invalid`] naming `steel_area_m2`, `steel_modulus_pa`, `scf`,
    /// `thickness_mm`, `dff` or `design_life_years`; [`FatigueError::UnknownCurve`].
    pub fn new(
        spec: &FatigueSpec,
        platform: &crate::model::Platform,
        curve_override: Option<&str>,
        dff_override: Option<f64>,
    ) -> Result<TendonStress, FatigueError> {
        let area = match (spec.steel_area_m2, platform.spec().tendon_area_m2) {
            (Some(a), _) => positive("steel_area_m2", a, "a steel area > 0 m²")?,
            (None, Some(a)) => a,
            (None, None) => {
                let e = spec.steel_modulus_pa.unwrap_or(DEFAULT_STEEL_MODULUS_PA);
                positive("steel_modulus_pa", e, "a Young's modulus > 0 Pa")?;
                platform.ea_n() / e
            }
        };
        let name = curve_override
            .or(spec.sn_curve.as_deref())
            .unwrap_or(DEFAULT_CURVE);
        let mut curve = SnCurve::parse(name)?.with_scf(spec.scf.unwrap_or(1.0))?;
        if let Some(t) = spec.thickness_mm {
            curve = curve.with_thickness(t)?;
        }
        let dff = dff_override.or(spec.dff).unwrap_or(DEFAULT_DFF);
        if !(dff.is_finite() && dff >= 1.0) {
            return Err(InvalidParameter::new("dff", dff, "a design fatigue factor >= 1").into());
        }
        let life = spec.design_life_years.unwrap_or(DEFAULT_DESIGN_LIFE_YEARS);
        positive("design_life_years", life, "a design life > 0 years")?;
        Ok(TendonStress {
            area_m2: area,
            curve,
            dff,
            design_life_years: life,
        })
    }

    /// Factor from a tension range [N] to a nominal stress range [MPa]: 1e-6 / A.
    pub fn mpa_per_newton(&self) -> f64 {
        1e-6 / self.area_m2
    }
}

/// One sea state of a study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SeaStateEntry {
    /// Significant wave height Hs [m].
    pub hs: f64,
    /// Peak period Tp [s].
    pub tp: f64,
    /// Probability of occurrence (fraction of time).
    pub probability: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScatterToml {
    sea_state: Vec<ScatterTomlRow>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScatterTomlRow {
    hs_m: f64,
    tp_s: f64,
    probability: f64,
}

/// A validated list of sea states.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scatter {
    states: Vec<SeaStateEntry>,
}

impl Scatter {
    /// Validates sea states.
    ///
    /// # Errors
    /// [`FatigueError::Scatter`] for an empty list, Hs or Tp not finite and > 0, a probability
    /// not finite or negative, or probabilities that do not sum to 1 within
    /// [`PROBABILITY_TOLERANCE`].
    pub fn new(states: Vec<SeaStateEntry>) -> Result<Scatter, FatigueError> {
        let bad = |reason: String| Err(FatigueError::Scatter { reason });
        if states.is_empty() {
            return bad("no sea states".to_string());
        }
        for (i, s) in states.iter().enumerate() {
            if !(s.hs.is_finite() && s.hs > 0.0) {
                return bad(format!("sea state {}: hs = {} must be > 0 m", i + 1, s.hs));
            }
            if !(s.tp.is_finite() && s.tp > 0.0) {
                return bad(format!("sea state {}: tp = {} must be > 0 s", i + 1, s.tp));
            }
            if !(s.probability.is_finite() && s.probability >= 0.0) {
                return bad(format!(
                    "sea state {}: probability = {} must be >= 0",
                    i + 1,
                    s.probability
                ));
            }
        }
        let sum: f64 = states.iter().map(|s| s.probability).sum();
        if (sum - 1.0).abs() > PROBABILITY_TOLERANCE {
            return bad(format!(
                "probabilities sum to {sum}, not 1 (allowed difference {PROBABILITY_TOLERANCE})"
            ));
        }
        Ok(Scatter { states })
    }

    /// One sea state with probability 1.
    ///
    /// # Errors
    /// As [`Scatter::new`].
    pub fn single(hs: f64, tp: f64) -> Result<Scatter, FatigueError> {
        Scatter::new(vec![SeaStateEntry {
            hs,
            tp,
            probability: 1.0,
        }])
    }

    /// Parses a CSV (`hs,tp,probability`, header optional, `#` comments; the rules of
    /// [`crate::files`]) or, when `toml` is true, a TOML list of `[[sea_state]]` tables.
    ///
    /// # Errors
    /// [`FatigueError::Scatter`] naming the line, plus [`Scatter::new`]'s checks.
    pub fn parse(text: &str, toml: bool) -> Result<Scatter, FatigueError> {
        let bad = |reason: String| FatigueError::Scatter { reason };
        if toml {
            let raw: ScatterToml = toml::from_str(text).map_err(|e| bad(e.to_string()))?;
            return Scatter::new(
                raw.sea_state
                    .into_iter()
                    .map(|r| SeaStateEntry {
                        hs: r.hs_m,
                        tp: r.tp_s,
                        probability: r.probability,
                    })
                    .collect(),
            );
        }
        // The one CSV reader (crate::files): a header is a line of names, never a line that
        // failed to parse.
        let table = crate::files::parse_csv(text).map_err(|e| bad(e.to_string()))?;
        if !table.columns.is_empty() && table.columns.len() != 3 {
            return Err(bad(format!(
                "line {}: {} fields; expected hs,tp,probability",
                table.lines.first().copied().unwrap_or(1),
                table.columns.len()
            )));
        }
        let states = match table.columns.as_slice() {
            [hs, tp, p] => hs
                .iter()
                .zip(tp)
                .zip(p)
                .map(|((&hs, &tp), &probability)| SeaStateEntry {
                    hs,
                    tp,
                    probability,
                })
                .collect(),
            _ => Vec::new(),
        };
        Scatter::new(states)
    }

    /// The sea states.
    pub fn states(&self) -> &[SeaStateEntry] {
        &self.states
    }
}

/// A shard specification K/N.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// This shard, 0 <= index < count.
    pub index: usize,
    /// Number of shards, >= 1.
    pub count: usize,
}

impl Shard {
    /// The whole study as one shard.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Parses `K/N`.
    ///
    /// # Errors
    /// [`FatigueError::Shard`] unless K and N are integers with 0 <= K < N <= [`MAX_SHARDS`].
    pub fn parse(text: &str) -> Result<Shard, FatigueError> {
        let bad = || FatigueError::Shard {
            reason: format!(
                "invalid --shard = {text}: expected K/N with integers 0 <= K < N <= {MAX_SHARDS}"
            ),
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (index, count): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        let shard = Shard { index, count };
        shard.check().map_err(|_| bad())?;
        Ok(shard)
    }

    /// Checks 0 <= index < count <= [`MAX_SHARDS`] (a shard read from a file).
    ///
    /// # Errors
    /// [`FatigueError::Shard`] naming the shard.
    pub fn check(&self) -> Result<(), FatigueError> {
        if self.count == 0 || self.count > MAX_SHARDS || self.index >= self.count {
            return Err(FatigueError::Shard {
                reason: format!(
                    "shard {}/{}: expected K/N with 0 <= K < N <= {MAX_SHARDS}",
                    self.index, self.count
                ),
            });
        }
        Ok(())
    }

    /// Whether task `t` belongs to this shard.
    pub fn owns(&self, t: usize) -> bool {
        t % self.count == self.index
    }

    /// How many of the tasks 0..n this shard owns.
    pub fn owned(&self, n: usize) -> usize {
        if self.index >= n {
            0
        } else {
            (n - self.index - 1) / self.count + 1
        }
    }

    /// The `k`-th task this shard owns (k < [`Shard::owned`]).
    pub fn task(&self, k: usize) -> usize {
        self.index + k * self.count
    }
}

/// The parts of a case file a study's records depend on, as parsed: the platform keys, the
/// sea-related sections (`[hydro]`, `[current]`, `[wind]`, `[drift]`, `[sea]`) and `[fatigue]`.
/// Serialised canonically (JSON, keys in a fixed order, floats in shortest round-trip form) it
/// is what the fingerprint covers: the same content read from any path gives the same
/// fingerprint; the case's `name` and `[analysis]` (which no record depends on) are left out.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyCase {
    /// The platform keys.
    pub platform: crate::model::PlatformSpec,
    /// The sea-related sections.
    pub sea: crate::sea::SeaSections,
    /// The `[fatigue]` section.
    pub fatigue: Option<FatigueSpec>,
}

impl StudyCase {
    /// The parts of a case a study depends on.
    pub fn of(case: &StudyInput<'_>) -> StudyCase {
        StudyCase {
            platform: case.platform.spec().clone(),
            sea: case.sea.clone(),
            fatigue: case.fatigue.cloned(),
        }
    }
}

/// What a study reads of a case file: its name, platform and the sections a record depends
/// on (a case file's reader, [`crate::case::Case::study_input`], hands it over).
#[derive(Debug, Clone, Copy)]
pub struct StudyInput<'a> {
    /// The case's `name`, if given (shown in the study's `source`).
    pub name: Option<&'a str>,
    /// The platform.
    pub platform: &'a crate::model::Platform,
    /// The sea-related sections as read.
    pub sea: &'a crate::sea::SeaSections,
    /// The `[fatigue]` section, if given.
    pub fatigue: Option<&'a FatigueSpec>,
}

/// Everything that determines a study's result (the fingerprint covers all of it but `source`).
/// Built by [`Study::new`]; front ends do not build it by hand.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyConfig {
    /// Where the case came from, for people (the case file's path and name, the tendon model);
    /// not in the fingerprint.
    pub source: String,
    /// The version of tlp-surge that ran the study (`CARGO_PKG_VERSION`).
    pub program_version: String,
    /// The parsed case content.
    pub case: StudyCase,
    /// Tendon model name (`paper`, `geometric`, `setdown`).
    pub tendon_model: String,
    /// The sea states.
    pub sea_states: Vec<SeaStateEntry>,
    /// Seeds per sea state.
    pub seeds: usize,
    /// The study seed.
    pub study_seed: u64,
    /// Record length [s].
    pub duration_s: f64,
    /// S-N curve name.
    pub sn_curve: String,
    /// SCF.
    pub scf: f64,
    /// Thickness factor of the curve.
    pub thickness_factor: f64,
    /// Steel area [m²].
    pub area_m2: f64,
    /// Design fatigue factor.
    pub dff: f64,
    /// Design life [years].
    pub design_life_years: f64,
    /// The planar model of a planar study ([`super::planar_study`]); absent (and not in the
    /// canonical JSON, so surge fingerprints do not change) for a surge study.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planar: Option<PlanarStudySpec>,
    /// The surge records' stepping ([`crate::sea::stepping::Stepping::name`]: `double-step`
    /// by default, `output-step`); absent for a planar study and in files written before
    /// it existed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stepping: Option<String>,
}

/// The planar model a planar study runs on: its tendon groups (what a merge of planar shards
/// aggregates, group by group) and the whole validated model as JSON (body, tendons, members,
/// water, wind, drift, damping: in the fingerprint, so that shards of different platforms are
/// never merged).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanarStudySpec {
    /// The tendon groups in the case's order.
    pub groups: Vec<PlanarGroupSpec>,
    /// The validated model.
    pub model: serde_json::Value,
}

/// One tendon group of a planar study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanarGroupSpec {
    /// The group's name.
    pub name: String,
    /// Lines in the group.
    pub count: u32,
    /// Steel area of one line [m²].
    pub steel_area_m2: f64,
}

/// FNV-1a 64 of a byte string, as 16 hex digits.
pub(crate) fn fnv1a(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

impl StudyConfig {
    /// The canonical JSON value the fingerprint hashes: every field but `source`, keys sorted.
    fn canonical(&self) -> serde_json::Value {
        let mut v = serde_json::to_value(self).expect("plain data serialises");
        if let serde_json::Value::Object(m) = &mut v {
            m.remove("source");
        }
        v
    }

    /// FNV-1a 64 of the canonical JSON of the configuration without `source` (the case's
    /// parsed content, every resolved setting and the program version), as 16 hex digits.
    pub fn fingerprint(&self) -> String {
        fnv1a(self.canonical().to_string().as_bytes())
    }

    /// Where two configurations differ (up to `limit` entries `key: a vs b`, dotted paths into
    /// the canonical JSON), e.g. `case.sea.sea.gamma: 3.3 vs 2`.
    pub fn differences(&self, other: &StudyConfig, limit: usize) -> Vec<String> {
        fn walk(
            path: &str,
            a: &serde_json::Value,
            b: &serde_json::Value,
            out: &mut Vec<String>,
            limit: usize,
        ) {
            use serde_json::Value::{Array, Object};
            if out.len() >= limit || a == b {
                return;
            }
            let key = |k: &str| {
                if path.is_empty() {
                    k.to_string()
                } else {
                    format!("{path}.{k}")
                }
            };
            match (a, b) {
                (Object(x), Object(y)) => {
                    let mut keys: Vec<&String> = x.keys().chain(y.keys()).collect();
                    keys.sort();
                    keys.dedup();
                    let null = serde_json::Value::Null;
                    for k in keys {
                        let (va, vb) = (x.get(k).unwrap_or(&null), y.get(k).unwrap_or(&null));
                        walk(&key(k), va, vb, out, limit);
                    }
                }
                (Array(x), Array(y)) if x.len() == y.len() => {
                    for (i, (va, vb)) in x.iter().zip(y).enumerate() {
                        walk(&key(&i.to_string()), va, vb, out, limit);
                    }
                }
                _ => {
                    let short = |v: &serde_json::Value| {
                        let t = v.to_string();
                        if t.chars().count() > 60 {
                            format!("{}...", t.chars().take(57).collect::<String>())
                        } else {
                            t
                        }
                    };
                    out.push(format!("{path}: {} vs {}", short(a), short(b)));
                }
            }
        }
        let mut out = Vec::new();
        walk("", &self.canonical(), &other.canonical(), &mut out, limit);
        out
    }

    /// Number of tasks (sea states × seeds); at most [`MAX_RECORDS`] once
    /// [`StudyConfig::check`] passed (saturates instead of overflowing before).
    pub fn tasks(&self) -> usize {
        self.sea_states.len().saturating_mul(self.seeds)
    }

    /// Checks the counts against their limits and the record length (a configuration read from
    /// a shard file).
    ///
    /// # Errors
    /// [`FatigueError::Setting`] naming `seeds` or `duration`.
    pub fn check(&self) -> Result<(), FatigueError> {
        check_counts(self.seeds, self.sea_states.len())?;
        if !(self.duration_s.is_finite() && self.duration_s > 0.0) {
            return Err(SettingError::invalid(
                "duration",
                self.duration_s,
                "a finite number > 0 s",
            )
            .into());
        }
        Ok(())
    }
}

/// `seeds` in [1, [`MAX_SEEDS`]] and `seeds × states` <= [`MAX_RECORDS`].
fn check_counts(seeds: usize, states: usize) -> Result<(), SettingError> {
    if !(1..=MAX_SEEDS).contains(&seeds) {
        return Err(SettingError::Invalid {
            name: "seeds",
            value: seeds.to_string(),
            expected: format!("an integer in [1, {MAX_SEEDS}]"),
        });
    }
    if seeds.saturating_mul(states) > MAX_RECORDS {
        return Err(SettingError::Invalid {
            name: "seeds",
            value: seeds.to_string(),
            expected: format!(
                "at most {} with {states} sea states (at most {MAX_RECORDS} records per study)",
                MAX_RECORDS / states.max(1)
            ),
        });
    }
    Ok(())
}

/// A study setting refused by [`Study::new`]. Its message names the setting as the Python
/// keyword (`seeds`); [`SettingError::message`] with `"--"` spells it as the CLI flag.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SettingError {
    /// A setting outside its valid range.
    Invalid {
        /// The setting (CLI flag without dashes, Python keyword).
        name: &'static str,
        /// The value given.
        value: String,
        /// What is allowed.
        expected: String,
    },
    /// Neither Hs and Tp nor a scatter diagram.
    NoSeaState,
    /// Hs or Tp given together with a scatter diagram.
    HsTpWithScatter,
    /// The single sea state of Hs and Tp refused.
    SeaState {
        /// Why.
        reason: String,
    },
}

impl SettingError {
    fn invalid(name: &'static str, value: f64, expected: &str) -> SettingError {
        SettingError::Invalid {
            name,
            value: crate::validate::display_value(value),
            expected: expected.to_string(),
        }
    }

    /// The message, the settings' names prefixed by `prefix` (`""` for Python keywords, `"--"`
    /// for CLI flags).
    pub fn message(&self, prefix: &str) -> String {
        match self {
            SettingError::Invalid {
                name,
                value,
                expected,
            } => format!("invalid {prefix}{name} = {value}: must be {expected}"),
            SettingError::NoSeaState => format!(
                "give {prefix}hs and {prefix}tp, or {prefix}scatter (or hs_m, tp_s in [sea])"
            ),
            SettingError::HsTpWithScatter => {
                format!("`{prefix}hs`/`{prefix}tp` cannot be given together with `{prefix}scatter`")
            }
            SettingError::SeaState { reason } => format!("invalid {prefix}hs/{prefix}tp: {reason}"),
        }
    }
}

impl std::fmt::Display for SettingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message(""))
    }
}

impl std::error::Error for SettingError {}

/// The settings of a study besides its case: what the CLI's flags and the Python keywords give.
#[derive(Debug, Clone, PartialEq)]
pub struct StudySettings {
    /// Where the case came from (its path), for `source` and messages; not in the fingerprint.
    pub origin: String,
    /// Tendon model.
    pub tendon: crate::model::TendonModel,
    /// Hs [m] of a single sea state [default: the case's `[sea] hs_m`].
    pub hs: Option<f64>,
    /// Tp [s] of a single sea state [default: the case's `[sea] tp_s`].
    pub tp: Option<f64>,
    /// A scatter diagram instead of Hs, Tp.
    pub scatter: Option<Scatter>,
    /// Seeds per sea state, in [1, [`MAX_SEEDS`]], seeds × sea states <= [`MAX_RECORDS`].
    pub seeds: usize,
    /// Record length [s] [default: the case's `[sea] duration_s`, else 10800].
    pub duration_s: Option<f64>,
    /// S-N curve name [default: the case's `[fatigue] sn_curve`, else [`DEFAULT_CURVE`]].
    pub sn_curve: Option<String>,
    /// Design fatigue factor [default: the case's `[fatigue] dff`, else [`DEFAULT_DFF`]].
    pub dff: Option<f64>,
    /// The study seed.
    pub study_seed: u64,
}

/// A validated study, ready to run: its configuration (with the fingerprint), the tendon stress
/// model and the record source. The one builder of studies: the CLI and the Python bindings
/// both call [`Study::new`].
pub struct Study {
    /// The configuration.
    pub config: StudyConfig,
    /// Stress model and endurance.
    pub stress: TendonStress,
    /// Records of the irregular-sea model.
    pub source: SeaTensionSource,
}

impl Study {
    /// Builds the study of `case` with `settings`: resolves every default, checks every count
    /// against its limit and the sea settings once (before any record is simulated).
    ///
    /// # Errors
    /// [`FatigueError::Setting`] for a setting out of range (a count over its limit, no sea
    /// state, Hs/Tp with a scatter); [`FatigueError::Case`] naming the case's origin when its
    /// `[fatigue]` or sea sections are refused.
    pub fn new(case: StudyInput<'_>, settings: StudySettings) -> Result<Study, FatigueError> {
        let origin = &settings.origin;
        let in_case = |message: String| FatigueError::Case {
            origin: origin.clone(),
            message,
        };
        let sea = crate::sea::SeaCase::new(case.platform, case.sea)
            .map_err(|e| in_case(e.to_string()))?;
        let spec = case.fatigue.cloned().unwrap_or_default();
        let stress = TendonStress::new(
            &spec,
            case.platform,
            settings.sn_curve.as_deref(),
            settings.dff,
        )
        .map_err(|e| in_case(format!("[fatigue]: {e}")))?;
        let raw_sea = case.sea.sea.clone().unwrap_or_default();
        let scatter = match settings.scatter {
            Some(s) => {
                if settings.hs.is_some() || settings.tp.is_some() {
                    return Err(SettingError::HsTpWithScatter.into());
                }
                s
            }
            None => {
                let hs = settings.hs.or(raw_sea.hs_m);
                let tp = settings.tp.or(raw_sea.tp_s);
                let (Some(hs), Some(tp)) = (hs, tp) else {
                    return Err(SettingError::NoSeaState.into());
                };
                Scatter::single(hs, tp).map_err(|e| SettingError::SeaState {
                    reason: e.to_string(),
                })?
            }
        };
        check_counts(settings.seeds, scatter.states().len())?;
        let duration = settings
            .duration_s
            .or(raw_sea.duration_s)
            .unwrap_or(10800.0);
        if !(duration.is_finite() && duration > 0.0) {
            return Err(
                SettingError::invalid("duration", duration, "a finite number > 0 s").into(),
            );
        }
        let model = settings.tendon;
        let config = StudyConfig {
            source: format!(
                "{} ({}), tendon model {}",
                origin,
                case.name.unwrap_or("unnamed"),
                model.name()
            ),
            program_version: env!("CARGO_PKG_VERSION").to_string(),
            case: StudyCase::of(&case),
            tendon_model: model.name().to_string(),
            sea_states: scatter.states().to_vec(),
            seeds: settings.seeds,
            study_seed: settings.study_seed,
            duration_s: duration,
            sn_curve: stress.curve.name().to_string(),
            scf: stress.curve.scf(),
            thickness_factor: stress.curve.thickness_factor(),
            area_m2: stress.area_m2,
            dff: stress.dff,
            design_life_years: stress.design_life_years,
            planar: None,
            stepping: Some(SeaTensionSource::DEFAULT_STEPPING.name().to_string()),
        };
        // Every sea state's settings once, before the workers start (a refusal, not a failure
        // of a record).
        // The components too: their checks (omega_max against the spectrum) do not depend on
        // the seed, and a sea state they refuse is the input's fault (exit 2), not a record's.
        for (i, state) in config.sea_states.iter().enumerate() {
            let checked = sea
                .check_simulator(model, |s| {
                    s.hs_m = Some(state.hs);
                    s.tp_s = Some(state.tp);
                    s.duration_s = duration;
                })
                .map_err(|e| in_case(e.to_string()))?;
            crate::sea::Components::new(
                &checked.spectrum,
                &checked.grid,
                checked.omega_max,
                checked.amplitudes,
                &crate::sea::Phases::Seed(0),
            )
            .map_err(|e| FatigueError::SeaState {
                sea_state: i,
                hs: state.hs,
                tp: state.tp,
                message: e.to_string(),
            })?;
        }
        Ok(Study {
            config,
            stress,
            source: SeaTensionSource::new(sea, model),
        })
    }

    /// The study with its surge records stepped as `stepping` says (default
    /// [`crate::sea::stepping::Stepping::DoubleStep`]; part of the configuration and its
    /// fingerprint).
    pub fn with_stepping(mut self, stepping: crate::sea::stepping::Stepping) -> Study {
        self.source = self.source.with_stepping(stepping);
        self.config.stepping = Some(stepping.name().to_string());
        self
    }

    /// Runs the tasks of `shard` on the current rayon pool; `progress` after each task.
    ///
    /// # Errors
    /// As [`run_tasks`].
    pub fn run(
        &self,
        shard: Shard,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Vec<TaskResult>, FatigueError> {
        run_tasks(&self.config, &self.stress, &self.source, shard, progress)
    }
}

/// Simulates tension records of one sea state; one per worker thread and sea state, reused for
/// the seeds that thread runs.
pub trait TensionSimulator: Send {
    /// Streams the tension per tendon [N] of the record with phase seed `seed` into `sink`.
    ///
    /// # Errors
    /// A message when the simulation fails.
    fn stream(&mut self, seed: u64, sink: &mut dyn FnMut(f64)) -> Result<(), String>;
}

/// Makes [`TensionSimulator`]s: implement it to run a study on any record model (the CLI uses
/// the irregular-sea model, [`SeaTensionSource`]; the tests a Gaussian source).
pub trait RecordSource: Sync {
    /// A simulator of records of `duration_s` seconds in sea state `state`.
    ///
    /// # Errors
    /// A message when the sea state is not valid for the model.
    fn simulator(
        &self,
        state: &SeaStateEntry,
        duration_s: f64,
    ) -> Result<Box<dyn TensionSimulator>, String>;
}

/// The result of one task.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TaskResult {
    /// Task number t = sea_state · seeds + seed_index.
    pub task: usize,
    /// Sea state index, from 0.
    pub sea_state: usize,
    /// Seed index, from 0.
    pub seed_index: usize,
    /// The record's phase seed.
    pub seed: u64,
    /// Miner damage of the record.
    pub damage: f64,
    /// Largest tension per tendon in the record [N].
    pub tension_max: f64,
}

/// Statistics of one sea state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaStateResult {
    /// The sea state.
    pub state: SeaStateEntry,
    /// Mean damage per record.
    pub damage_mean: f64,
    /// Sample standard deviation of the damage per record.
    pub damage_std: f64,
    /// Per-seed results, in seed order.
    pub seeds: Vec<TaskResult>,
}

/// The result of a study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyResult {
    /// The configuration.
    pub config: StudyConfig,
    /// Per sea state.
    pub sea_states: Vec<SeaStateResult>,
    /// Annual damage and the design check.
    pub check: DesignCheck,
    /// Records simulated.
    pub records: usize,
}

impl StudyResult {
    /// A line for a life far beyond experience (over 1e6 years, or unbounded): the surge
    /// model's tension hardly moves, so it says by how much (the largest tension of the records
    /// over the pretension `pretension_n` [N]) and where tendon fatigue comes from (issue
    /// 19.13). None for a life below 1e6 years. The CLI prints it and puts it in `warnings`, as
    /// the Python bindings do.
    pub fn life_comment(&self, pretension_n: f64, planar_case: bool) -> Option<String> {
        let life = self.check.life_years;
        if life.is_finite() && life < 1e6 {
            return None;
        }
        let tmax = self
            .sea_states
            .iter()
            .flat_map(|s| s.seeds.iter().map(|t| t.tension_max))
            .fold(f64::NEG_INFINITY, f64::max);
        let rise = 100.0 * (tmax - pretension_n) / pretension_n;
        Some(format!(
            "a life of {} years is far beyond any design life: with the surge model every \
             tendon carries the quasi-static tension of surge alone, whose largest value is only \
             {}% above the pretension; tendon fatigue comes from heave and pitch (wave moment, \
             rotor thrust): {}",
            if life.is_finite() {
                crate::validate::display_rounded(life, 3)
            } else {
                "unbounded".to_string()
            },
            crate::validate::display_rounded(rise, 3),
            if planar_case {
                "run `fatigue --model planar` on this case"
            } else {
                "run `fatigue --model planar` on a planar case (e.g. \
                 cases/mit-nrel-5mw-tlp-planar.toml)"
            }
        ))
    }
}

/// Runs the tasks of `shard` on the current rayon pool; `progress` is called after each task.
///
/// # Errors
/// [`FatigueError::Record`] for the first task (in task order) whose simulation failed.
pub fn run_tasks(
    config: &StudyConfig,
    stress: &TendonStress,
    source: &dyn RecordSource,
    shard: Shard,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<TaskResult>, FatigueError> {
    config.check()?;
    let tasks: Vec<usize> = (0..shard.owned(config.tasks()))
        .map(|k| shard.task(k))
        .collect();
    run_task_list(config, stress, source, &tasks, progress)
}

/// Runs the tasks numbered `tasks` (each < [`StudyConfig::tasks`]) on the current rayon pool,
/// one simulator per worker thread and sea state, shared by the tasks that thread runs;
/// `progress` is called after each task. A task's result depends only on its number, not on
/// the list it runs in: the seeds of one sea state run together (a task of a distributed
/// study, as the Python `fatigue_sea_state` runs it) give the results the whole study gives
/// them, bit for bit.
///
/// # Errors
/// [`FatigueError::Shard`] for a task number outside the study; [`FatigueError::Record`] for
/// the first task (in the list's order) whose simulation failed.
pub fn run_task_list(
    config: &StudyConfig,
    stress: &TendonStress,
    source: &dyn RecordSource,
    tasks: &[usize],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<TaskResult>, FatigueError> {
    config.check()?;
    if let Some(&t) = tasks.iter().find(|&&t| t >= config.tasks()) {
        return Err(FatigueError::Shard {
            reason: format!("task {t} is outside the study's {} tasks", config.tasks()),
        });
    }
    let owned = tasks.len();
    let scale = stress.mpa_per_newton();
    // One simulator per (worker thread, sea state), built on first use and reused: building
    // plans and tables is not repeated per record. Results do not depend on which simulator runs
    // a task (a record is a function of its seed only).
    type Cache = HashMap<usize, Box<dyn TensionSimulator>>;
    let workers: Vec<Mutex<Cache>> = (0..rayon::current_num_threads() + 1)
        .map(|_| Mutex::new(HashMap::new()))
        .collect();
    let results: Vec<Result<TaskResult, FatigueError>> = (0..owned)
        .into_par_iter()
        .map(|k| {
            let t = tasks[k];
            let slot = rayon::current_thread_index().map_or(workers.len() - 1, |i| i);
            let mut cache = workers[slot.min(workers.len() - 1)]
                .lock()
                .unwrap_or_else(|poisoned| poisoned.into_inner());
            {
                let (i, j) = (t / config.seeds, t % config.seeds);
                let state = config.sea_states[i];
                let err = |message: String| FatigueError::Record {
                    sea_state: i,
                    hs: state.hs,
                    tp: state.tp,
                    seed: j,
                    message,
                };
                if let std::collections::hash_map::Entry::Vacant(e) = cache.entry(i) {
                    // A sea state the simulator refuses is an input error (exit 2 in the CLI,
                    // as in `sea`), not a failed record.
                    let refused = |message: String| FatigueError::SeaState {
                        sea_state: i,
                        hs: state.hs,
                        tp: state.tp,
                        message,
                    };
                    e.insert(
                        source
                            .simulator(&state, config.duration_s)
                            .map_err(refused)?,
                    );
                }
                let sim = cache.get_mut(&i).expect("inserted above");
                let seed = task_seed(config.study_seed, i, j);
                let mut counter = RainflowCounter::new(Residue::Half);
                let mut miner = MinerSum::with_scale(&stress.curve, scale);
                let mut tmax = f64::NEG_INFINITY;
                let mut bad: Option<f64> = None;
                sim.stream(seed, &mut |x| {
                    if x > tmax {
                        tmax = x;
                    }
                    if counter.push(x, &mut miner).is_err() && bad.is_none() {
                        bad = Some(x);
                    }
                })
                .map_err(err)?;
                if let Some(x) = bad {
                    return Err(err(format!("the tension record holds {x}")));
                }
                counter.finish(&mut miner);
                progress();
                Ok(TaskResult {
                    task: t,
                    sea_state: i,
                    seed_index: j,
                    seed,
                    damage: miner.damage(),
                    tension_max: tmax,
                })
            }
        })
        .collect();
    results.into_iter().collect()
}

/// Aggregates the results of every task (any order) into the study result, in the fixed
/// summation order of the module doc.
///
/// # Errors
/// [`FatigueError::Shard`] when a task is missing or given twice.
pub fn aggregate(config: &StudyConfig, tasks: &[TaskResult]) -> Result<StudyResult, FatigueError> {
    config.check()?;
    let n = config.tasks();
    let mut slot: Vec<Option<TaskResult>> = vec![None; n];
    for r in tasks {
        if r.task >= n {
            return Err(FatigueError::Shard {
                reason: format!("task {} is outside the study's {n} tasks", r.task),
            });
        }
        if slot[r.task].is_some() {
            return Err(FatigueError::Shard {
                reason: format!("task {} given twice", r.task),
            });
        }
        slot[r.task] = Some(*r);
    }
    if let Some(missing) = slot.iter().position(Option::is_none) {
        return Err(FatigueError::Shard {
            reason: format!(
                "task {missing} (sea state {}, seed {}) is missing",
                missing / config.seeds,
                missing % config.seeds
            ),
        });
    }
    let all: Vec<TaskResult> = slot.into_iter().map(|s| s.expect("checked")).collect();
    let mut sea_states = Vec::with_capacity(config.sea_states.len());
    let mut long_term = 0.0;
    for (i, state) in config.sea_states.iter().enumerate() {
        let seeds = all[i * config.seeds..(i + 1) * config.seeds].to_vec();
        let k = seeds.len() as f64;
        let mut sum = 0.0;
        for s in &seeds {
            sum += s.damage;
        }
        let mean = sum / k;
        let std = if seeds.len() > 1 {
            let mut ss = 0.0;
            for s in &seeds {
                ss += (s.damage - mean) * (s.damage - mean);
            }
            (ss / (k - 1.0)).sqrt()
        } else {
            0.0
        };
        long_term += state.probability * mean;
        sea_states.push(SeaStateResult {
            state: *state,
            damage_mean: mean,
            damage_std: std,
            seeds,
        });
    }
    let annual = long_term * SECONDS_PER_YEAR / config.duration_s;
    let check = design_check(annual, config.dff, config.design_life_years)?;
    Ok(StudyResult {
        config: config.clone(),
        sea_states,
        check,
        records: n,
    })
}

/// A shard's output file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardFile {
    /// Format tag, [`SHARD_FORMAT`].
    pub format: String,
    /// Fingerprint of the configuration ([`StudyConfig::fingerprint`]).
    pub fingerprint: String,
    /// Checksum of the shard's results ([`ShardFile::results_checksum`]).
    pub checksum: String,
    /// The configuration.
    pub config: StudyConfig,
    /// Which shard.
    pub shard: Shard,
    /// Per task: (task, seed, damage bits, tension_max bits).
    pub tasks: Vec<ShardTask>,
    /// Wall-clock seconds of the shard's run × threads used (for records per core-minute).
    pub core_seconds: f64,
}

/// One task in a shard file; floats as IEEE-754 bit patterns, decimals for reading.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardTask {
    /// Task number.
    pub task: usize,
    /// Phase seed.
    pub seed: u64,
    /// Damage bits (`f64::to_bits`).
    pub damage_bits: u64,
    /// Largest tension bits [N].
    pub tension_max_bits: u64,
    /// Damage (for reading; the bits are authoritative and must give this value).
    pub damage: f64,
    /// Largest tension [N] (for reading; must equal the bits' value).
    pub tension_max: f64,
    /// A planar study's per-group results, in the groups' order (absent for a surge study;
    /// then `damage` and `tension_max` are the record's, else the largest over the groups).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub groups: Option<Vec<ShardGroup>>,
}

/// One tendon group's result of one record in a planar shard file; floats as IEEE-754 bit
/// patterns (authoritative) and decimals (for reading, must equal the bits).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardGroup {
    /// Damage bits.
    pub damage_bits: u64,
    /// Largest tension per line, bits [N].
    pub tension_max_bits: u64,
    /// Smallest tension per line, bits [N].
    pub tension_min_bits: u64,
    /// Slack time, bits [s].
    pub slack_s_bits: u64,
    /// Damage.
    pub damage: f64,
    /// Largest tension per line [N].
    pub tension_max: f64,
    /// Smallest tension per line [N].
    pub tension_min: f64,
    /// Slack time [s].
    pub slack_s: f64,
}

impl ShardGroup {
    /// The four values from their bits.
    pub fn values(&self) -> [f64; 4] {
        [
            self.damage_bits,
            self.tension_max_bits,
            self.tension_min_bits,
            self.slack_s_bits,
        ]
        .map(f64::from_bits)
    }
    fn decimals(&self) -> [f64; 4] {
        [
            self.damage,
            self.tension_max,
            self.tension_min,
            self.slack_s,
        ]
    }
}

/// The format tag of shard files (version 2: content fingerprint and results checksum).
pub const SHARD_FORMAT: &str = "tlp-surge-fatigue-shard/2";

/// How many missing shards a refusal lists by index.
const MISSING_LISTED: usize = 5;

impl ShardFile {
    /// A shard file from a run.
    pub fn new(
        config: &StudyConfig,
        shard: Shard,
        tasks: &[TaskResult],
        core_seconds: f64,
    ) -> Self {
        let mut file = ShardFile {
            format: SHARD_FORMAT.to_string(),
            fingerprint: config.fingerprint(),
            checksum: String::new(),
            config: config.clone(),
            shard,
            tasks: tasks
                .iter()
                .map(|r| ShardTask {
                    task: r.task,
                    seed: r.seed,
                    damage_bits: r.damage.to_bits(),
                    tension_max_bits: r.tension_max.to_bits(),
                    damage: r.damage,
                    tension_max: r.tension_max,
                    groups: None,
                })
                .collect(),
            core_seconds,
        };
        file.checksum = file.results_checksum();
        file
    }

    /// FNV-1a 64 (16 hex digits) of the fingerprint, the shard, every task's number, seed and
    /// result bits and the core-seconds: any change to a result in the file (a bit edited by
    /// hand, a truncated copy) is seen by [`merge_shards`]. A guard against accidents, not
    /// against forgery (anyone can recompute it).
    pub fn results_checksum(&self) -> String {
        let mut bytes = Vec::with_capacity(32 + 32 * self.tasks.len());
        bytes.extend_from_slice(self.fingerprint.as_bytes());
        for x in [self.shard.index as u64, self.shard.count as u64] {
            bytes.extend_from_slice(&x.to_le_bytes());
        }
        bytes.extend_from_slice(&self.core_seconds.to_bits().to_le_bytes());
        for t in &self.tasks {
            for x in [t.task as u64, t.seed, t.damage_bits, t.tension_max_bits] {
                bytes.extend_from_slice(&x.to_le_bytes());
            }
            for g in t.groups.iter().flatten() {
                for x in [
                    g.damage_bits,
                    g.tension_max_bits,
                    g.tension_min_bits,
                    g.slack_s_bits,
                ] {
                    bytes.extend_from_slice(&x.to_le_bytes());
                }
            }
        }
        fnv1a(&bytes)
    }

    /// Checks the file on its own: format, shard, configuration limits, fingerprint, checksum,
    /// and every task (owned by the shard, inside the study, its seed the study's, finite
    /// results whose decimals equal their bits).
    ///
    /// # Errors
    /// [`FatigueError::Shard`] saying what is wrong.
    pub fn verify(&self) -> Result<(), FatigueError> {
        let bad = |reason: String| Err(FatigueError::Shard { reason });
        if self.format != SHARD_FORMAT {
            return bad(format!(
                "format `{}`, expected `{SHARD_FORMAT}` (rerun the shard with this version)",
                self.format
            ));
        }
        self.shard.check()?;
        let (k, n) = (self.shard.index, self.shard.count);
        self.config
            .check()
            .or_else(|e| bad(format!("shard {k}/{n}: {e}")))?;
        if self.fingerprint != self.config.fingerprint() {
            return bad(format!(
                "shard {k}/{n}: the fingerprint {} does not match its configuration ({}): the \
                 file was edited",
                self.fingerprint,
                self.config.fingerprint()
            ));
        }
        if self.checksum != self.results_checksum() {
            return bad(format!(
                "shard {k}/{n}: the checksum {} does not match its results ({}): the file was \
                 edited or damaged; rerun the shard",
                self.checksum,
                self.results_checksum()
            ));
        }
        if !(self.core_seconds.is_finite() && self.core_seconds >= 0.0) {
            return bad(format!(
                "shard {k}/{n}: core_seconds = {}",
                self.core_seconds
            ));
        }
        let total = self.config.tasks();
        let seeds = self.config.seeds;
        if self.tasks.len() != self.shard.owned(total) {
            return bad(format!(
                "shard {k}/{n} holds {} tasks where it owns {} of the study's {total}",
                self.tasks.len(),
                self.shard.owned(total)
            ));
        }
        for t in &self.tasks {
            if t.task >= total || !self.shard.owns(t.task) {
                return bad(format!(
                    "task {} does not belong to shard {k}/{n} of a study of {total} tasks",
                    t.task
                ));
            }
            let (i, j) = (t.task / seeds, t.task % seeds);
            if t.seed != task_seed(self.config.study_seed, i, j) {
                return bad(format!(
                    "shard {k}/{n}, task {}: seed {} is not the study's seed of sea state {i}, \
                     seed {j}",
                    t.task, t.seed
                ));
            }
            let damage = f64::from_bits(t.damage_bits);
            let tmax = f64::from_bits(t.tension_max_bits);
            if !(damage.is_finite() && damage >= 0.0 && tmax.is_finite()) {
                return bad(format!(
                    "shard {k}/{n}, task {}: damage = {damage}, tension_max = {tmax} N: results \
                     must be finite (damage >= 0)",
                    t.task
                ));
            }
            if damage.to_bits() != t.damage.to_bits() || tmax.to_bits() != t.tension_max.to_bits() {
                return bad(format!(
                    "shard {k}/{n}, task {}: the decimals (damage {}, tension_max {}) differ \
                     from the bits ({damage}, {tmax})",
                    t.task, t.damage, t.tension_max
                ));
            }
            let groups = self.config.planar.as_ref().map(|p| p.groups.len());
            match (groups, &t.groups) {
                (None, None) => {}
                (Some(ng), Some(g)) if g.len() == ng => {
                    for (gi, g) in g.iter().enumerate() {
                        let v = g.values();
                        if !(v.iter().all(|x| x.is_finite()) && v[0] >= 0.0 && v[3] >= 0.0) {
                            return bad(format!(
                                "shard {k}/{n}, task {}, tendon group {gi}: results {v:?} must \
                                 be finite (damage and slack time >= 0)",
                                t.task
                            ));
                        }
                        if v.map(f64::to_bits) != g.decimals().map(f64::to_bits) {
                            return bad(format!(
                                "shard {k}/{n}, task {}, tendon group {gi}: the decimals {:?} \
                                 differ from the bits {v:?}",
                                t.task,
                                g.decimals()
                            ));
                        }
                    }
                }
                (Some(ng), g) => {
                    return bad(format!(
                        "shard {k}/{n}, task {}: a planar study of {ng} tendon groups, the task \
                         holds {}",
                        t.task,
                        g.as_ref().map_or(0, Vec::len)
                    ))
                }
                (None, Some(_)) => {
                    return bad(format!(
                        "shard {k}/{n}, task {}: tendon groups in a surge study's shard",
                        t.task
                    ))
                }
            }
        }
        Ok(())
    }
}

/// Merges shard files into the study result (the same bits as one unsharded run), plus the
/// total core-seconds.
///
/// # Errors
/// [`FatigueError::Shard`] for no shards, a file that fails [`ShardFile::verify`], different
/// studies (both fingerprints and what differs) or shard counts, a shard given twice, missing
/// shards (the count and the first few).
pub fn merge_shards(shards: &[ShardFile]) -> Result<(StudyResult, f64), FatigueError> {
    let (config, tasks, core_seconds) = merged_tasks(shards)?;
    if config.planar.is_some() {
        return Err(FatigueError::Shard {
            reason: "these are shards of a planar study: merge them with \
                     planar_study::merge_planar_shards (the CLI's `fatigue merge` does)"
                .to_string(),
        });
    }
    let seeds = config.seeds;
    let tasks: Vec<TaskResult> = tasks
        .iter()
        .map(|t| TaskResult {
            task: t.task,
            sea_state: t.task / seeds,
            seed_index: t.task % seeds,
            seed: t.seed,
            damage: f64::from_bits(t.damage_bits),
            tension_max: f64::from_bits(t.tension_max_bits),
        })
        .collect();
    Ok((aggregate(config, &tasks)?, core_seconds))
}

/// The verified tasks of a complete set of shards of one study (any order), with the study's
/// configuration and the total core-seconds: what [`merge_shards`] and the planar merge
/// aggregate.
///
/// # Errors
/// As [`merge_shards`].
pub fn merged_tasks(
    shards: &[ShardFile],
) -> Result<(&StudyConfig, Vec<&ShardTask>, f64), FatigueError> {
    let bad = |reason: String| Err(FatigueError::Shard { reason });
    let Some(first) = shards.first() else {
        return bad("no shard files given".to_string());
    };
    let n = first.shard.count;
    let mut seen = std::collections::BTreeSet::new();
    let mut tasks = Vec::new();
    let mut core_seconds = 0.0;
    for s in shards {
        s.verify()?;
        if s.fingerprint != first.fingerprint {
            let what = s.config.differences(&first.config, 4);
            return bad(format!(
                "shard {}/{} belongs to a different study (fingerprint {} vs {} of shard {}/{}){}",
                s.shard.index,
                s.shard.count,
                s.fingerprint,
                first.fingerprint,
                first.shard.index,
                first.shard.count,
                if what.is_empty() {
                    String::new()
                } else {
                    format!(": {}", what.join("; "))
                }
            ));
        }
        if s.shard.count != n {
            return bad(format!(
                "shard {}/{} mixed with shards of {n}",
                s.shard.index, s.shard.count
            ));
        }
        if !seen.insert(s.shard.index) {
            return bad(format!("shard {}/{n} given twice", s.shard.index));
        }
        core_seconds += s.core_seconds;
        tasks.extend(s.tasks.iter());
    }
    if seen.len() < n {
        // Counted, not listed: N may be large; the first few are named.
        let first_missing: Vec<String> = (0..n)
            .filter(|k| !seen.contains(k))
            .take(MISSING_LISTED)
            .map(|k| format!("{k}/{n}"))
            .collect();
        let missing = n - seen.len();
        return bad(format!(
            "missing shard(s) {}{} ({missing} of {n} missing)",
            first_missing.join(", "),
            if missing > first_missing.len() {
                ", ..."
            } else {
                ""
            }
        ));
    }
    Ok((&first.config, tasks, core_seconds))
}

/// Records of the irregular-sea model ([`crate::sea`]): the tension per tendon of the case's
/// platform in a JONSWAP/PM sea of the given Hs, Tp (other settings from the case's `[sea]`).
pub struct SeaTensionSource {
    case: crate::sea::SeaCase,
    model: crate::model::TendonModel,
    stepping: crate::sea::stepping::Stepping,
}

impl SeaTensionSource {
    /// The records' stepping unless [`SeaTensionSource::with_stepping`] says otherwise.
    pub const DEFAULT_STEPPING: crate::sea::stepping::Stepping =
        crate::sea::stepping::Stepping::DoubleStep;

    /// A source for a validated sea case and tendon model, stepping its records by
    /// [`SeaTensionSource::DEFAULT_STEPPING`] (see [`SeaTensionSource::with_stepping`]).
    pub fn new(case: crate::sea::SeaCase, model: crate::model::TendonModel) -> Self {
        Self {
            case,
            model,
            stepping: Self::DEFAULT_STEPPING,
        }
    }

    /// The source stepping its records as `stepping` says.
    pub fn with_stepping(mut self, stepping: crate::sea::stepping::Stepping) -> Self {
        self.stepping = stepping;
        self
    }

    /// The records' stepping.
    pub fn stepping(&self) -> crate::sea::stepping::Stepping {
        self.stepping
    }

    /// The validated sea case the records are simulated from.
    pub fn sea_case(&self) -> &crate::sea::SeaCase {
        &self.case
    }

    /// The surge model's tendon model.
    pub fn tendon_model(&self) -> crate::model::TendonModel {
        self.model
    }
}

struct SeaSim(crate::sea::SeaSimulator);

impl TensionSimulator for SeaSim {
    fn stream(&mut self, seed: u64, sink: &mut dyn FnMut(f64)) -> Result<(), String> {
        self.0
            .stream_tension(&crate::sea::Phases::Seed(seed), sink)
            .map_err(|e| e.to_string())
    }
}

impl RecordSource for SeaTensionSource {
    fn simulator(
        &self,
        state: &SeaStateEntry,
        duration_s: f64,
    ) -> Result<Box<dyn TensionSimulator>, String> {
        let sim = self
            .case
            .simulator(self.model, |s| {
                s.hs_m = Some(state.hs);
                s.tp_s = Some(state.tp);
                s.duration_s = duration_s;
            })
            .map_err(|e| e.to_string())?
            .with_stepping(self.stepping);
        Ok(Box::new(SeaSim(sim)))
    }
}
