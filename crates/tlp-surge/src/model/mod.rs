//! Physical TLP platforms in SI units and their tendon models.
//!
//! A platform is described by a raw [`PlatformSpec`] (what a case file holds, units in the key
//! names) and validated into a [`Platform`] by [`Platform::new`]. The tendons' horizontal restoring
//! force comes in three models, chosen by [`TendonModel`]:
//!
//! | model | heave | force | cubic k3 |
//! |---|---|---|---|
//! | [`TendonModel::Paper`] | fixed | k1 x + k3 x³, eq (3e) of the paper | n EA / (2 l0³) |
//! | [`TendonModel::Geometric`] | fixed | exact n T(x) x / L, eqs (1)-(3c) without approximation | n (EA − T0) / (2 l0³) |
//! | [`TendonModel::SetDown`] | free (quasi-static set-down) | exact, see [Set-down](#set-down) below | n (EA − T0)(Kw + k1) / (2 l0³ (Kw + kt)) |
//!
//! with k1 = n T0 / l0 in every model, kt = n EA / l0 the tendons' axial stiffness and
//! Kw = ρ g Awp the waterplane (heave) stiffness. [`Platform::tendons`] builds the force model,
//! [`Platform::duffing`] the paper's normalised cubic equation (eq 4) and [`Platform::equation`]
//! the equation of motion with the exact force of a model.
//!
//! Case files (TOML) are read by [`crate::case::Case`], a layer above this one; their keys are
//! documented in `cases/README.md`.
//!
//! ```
//! use tlp_surge::case::Case;
//! use tlp_surge::model::TendonModel;
//! let case = Case::from_toml_str(
//!     "tendons = 1\npretension_n = 1\ntendon_length_m = 1\nea_n = 1\nhull_mass_kg = 1\n",
//! )
//! .unwrap();
//! let d = case.platform().duffing(TendonModel::Paper).unwrap();
//! assert!((d.wn() - 1.0).abs() < 1e-15);
//! assert!((d.eps() - 0.5).abs() < 1e-15);
//! ```
//!
//! # Set-down
//!
#![doc = include_str!("setdown.md")]

mod platform;
mod tendon;

pub use platform::{
    Platform, PlatformSpec, Wave, WaveSpec, DEFAULT_GRAVITY_M_S2, DEFAULT_WATER_DENSITY_KG_M3,
    MAX_EA_N,
};
pub use tendon::{PerUnitMass, SetdownSolution, TendonModel, TendonState, Tendons};

use thiserror::Error;

/// Errors of the platform model.
///
/// Every message names the key as it is spelled in a case file.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::validate::InvalidParameter),
    /// Two keys that exclude each other were both given.
    #[error("both `{first}` and `{second}` given: {hint}")]
    Conflict {
        /// The first key.
        first: &'static str,
        /// The second key.
        second: &'static str,
        /// What to give instead.
        hint: &'static str,
    },
    /// A required key is missing.
    #[error("missing `{key}`: {hint}")]
    Missing {
        /// The missing key.
        key: &'static str,
        /// Why it is needed or what to give instead.
        hint: &'static str,
    },
    /// The set-down model needs the waterplane area.
    #[error(
        "tendon model `setdown` needs `waterplane_area_m2` (the hull's waterplane area, m²); \
         the platform has none"
    )]
    MissingWaterplane,
    /// A wave force without a frequency was asked for an equation of motion.
    #[error("wave force_n = {0} N needs `omega_rad_s` (wave frequency, rad/s)", crate::validate::display_value(*force_n))]
    MissingWaveFrequency {
        /// The wave force amplitude [N].
        force_n: f64,
    },
    /// An unknown tendon model name.
    #[error("unknown tendon model `{given}`: expected one of paper, geometric, setdown")]
    UnknownTendonModel {
        /// The name given.
        given: String,
    },
    /// The quasi-static set-down equation did not converge (should not happen for valid
    /// platforms; reported rather than panicking).
    #[error("set-down equation did not converge at offset x = {0} m", crate::validate::display_value(*offset_m))]
    SetDownNoConvergence {
        /// Surge offset [m].
        offset_m: f64,
    },
}
