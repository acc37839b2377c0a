//! Tendon fatigue: rainflow counting, S-N curves, Miner damage, spectral fatigue, and
//! long-term studies over a scatter diagram that shard across a cluster.
//!
//! # A user's guide
//!
//! | step | module | what |
//! |---|---|---|
//! | count | [`rainflow`] | ASTM E1049-85 5.4.4 on exact values, half-cycle or repeated residue, streaming |
//! | endure | [`sn`] | DNV-RP-C203 (2016) curves by name (air, seawater with CP, free corrosion), thickness, SCF, custom |
//! | damage | [`miner`] | Σ n/N, annual damage, life, the DFF check |
//! | spectral | [`spectral`] | narrow band (also bilinear), Dirlik, Jiao-Moan from a stress PSD |
//! | study | [`study`] | sea states × seeds in parallel, portable seeds ([`crate::sea::task_seed`]), shards and their exact merge |
//!
//! Stress ranges are in MPa throughout; a tension record [N] becomes a stress record through the
//! tendon's steel area ([`study::TendonStress`], from the case's `[fatigue]` section).
//!
//! Gaussian stress records from a PSD (to check a count against the spectral methods) come from
//! the crate's one synthesiser: [`crate::sea::Components::from_table`] with
//! [`StressPsd`](spectral::StressPsd)'s table, evaluated by [`crate::sea::Synthesizer`], seeded as
//! every record is (see [`crate::sea::synthesis`]).
//!
//! ```
//! use tlp_surge::fatigue::{miner, rainflow, sn::SnCurve};
//! let curve = SnCurve::parse("DNV-RP-C203:2016:D:seawater-cp")?;
//! let stress = [0.0, 80.0, 10.0, 60.0, 0.0];
//! let cycles = rainflow::rainflow(&stress, rainflow::Residue::Half)?;
//! let d = miner::damage(&cycles, &curve);
//! assert!(d > 0.0 && d < 1e-5);
//! # Ok::<(), tlp_surge::fatigue::FatigueError>(())
//! ```

pub mod miner;
pub mod planar_study;
pub mod rainflow;
pub mod sn;
pub mod spectral;
pub mod study;

use crate::validate::InvalidParameter;
use thiserror::Error;

/// Errors of the fatigue module.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum FatigueError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] InvalidParameter),
    /// Rainflow counting refused the series.
    #[error(transparent)]
    Rainflow(#[from] rainflow::RainflowError),
    /// An S-N curve name that is not known or not well formed.
    #[error("unknown S-N curve `{name}`: {reason}")]
    UnknownCurve {
        /// The name given.
        name: String,
        /// What is wrong, with what is available.
        reason: String,
    },
    /// A custom bilinear curve whose two lines do not meet at the switch.
    #[error(
        "custom S-N curve: log_a2 = {log_a2} but the line through the knee has log_a2 = \
         {continuous:.4} (allowed difference {tolerance}); check m1, log_a1, m2, n_switch"
    )]
    KneeMismatch {
        /// log a2 given.
        log_a2: f64,
        /// log a2 of the continuous curve.
        continuous: f64,
        /// Allowed difference.
        tolerance: f64,
    },
    /// A result that floating point cannot hold for these inputs: the inputs are outside the
    /// range where the answer is a finite number (a refusal, not a failure).
    #[error("{quantity} is not a finite number for {inputs}: {reason}")]
    NotFinite {
        /// The quantity, e.g. "cycles to failure N".
        quantity: String,
        /// The inputs it was computed from, with their values.
        inputs: String,
        /// Why, and the range where it is finite.
        reason: String,
    },
    /// A stress PSD table rejected.
    #[error("invalid stress PSD: {reason}")]
    Psd {
        /// What is wrong (row numbers from 1).
        reason: String,
    },
    /// A scatter diagram rejected.
    #[error("invalid scatter diagram: {reason}")]
    Scatter {
        /// What is wrong.
        reason: String,
    },
    /// A study setting refused (see [`study::SettingError`]).
    #[error(transparent)]
    Setting(#[from] study::SettingError),
    /// A case section refused by a study, with the case's origin (its path).
    #[error("{origin}: {message}")]
    Case {
        /// Where the case came from.
        origin: String,
        /// What is wrong.
        message: String,
    },
    /// A shard specification or a set of shard files rejected.
    #[error("shards: {reason}")]
    Shard {
        /// What is wrong.
        reason: String,
    },
    /// A sea state of the scatter diagram refused by the simulator (an input error).
    #[error("sea state {sea_state} (hs = {hs} m, tp = {tp} s) refused: {message}")]
    SeaState {
        /// Index of the sea state, from 0.
        sea_state: usize,
        /// Its Hs [m].
        hs: f64,
        /// Its Tp [s].
        tp: f64,
        /// Why.
        message: String,
    },
    /// Simulating a record failed.
    #[error("sea state {sea_state} (hs = {hs} m, tp = {tp} s), seed {seed}: {message}")]
    Record {
        /// Index of the sea state, from 0.
        sea_state: usize,
        /// Significant wave height [m].
        hs: f64,
        /// Peak period [s].
        tp: f64,
        /// Seed index, from 0.
        seed: usize,
        /// The simulator's message.
        message: String,
    },
}

impl FatigueError {
    /// Whether the error is caused by what the user asked for (a usage error) rather than a
    /// failure of the computation.
    pub fn is_usage(&self) -> bool {
        !matches!(self, FatigueError::Record { .. })
    }
}
