//! Irregular seas and wave loads: spectra, reproducible synthesis, Morison loads with
//! relative-velocity drag, current, wind, slow drift, and the platform's surge, set-down and
//! tendon tension in a sea state.
//!
//! # A sea state in five lines (the API the fatigue study builds on)
//!
//! ```
//! use tlp_surge::model::TendonModel;
//! use tlp_surge::sea::Phases;
//!
//! // The MIT/NREL 5-MW TLP in its regression-test sea (JONSWAP Hs 6 m, Tp 10 s, [sea] table).
//! let sc = tlp_surge::samples::mit_nrel_case().sea_case()?;
//! // Settings default to the case's [sea] table; change any of them here.
//! let mut sim = sc.simulator(TendonModel::SetDown, |s| s.duration_s = 1200.0)?;
//! for seed in 0..2 {
//!     let rec = sim.simulate(&Phases::Seed(seed))?; // plans and buffers are reused
//!     let t = &rec.tension_n; // tension per tendon [N] on the output grid, one value per dt
//!     assert_eq!(t.len(), 4800); // 1200 s at the case's dt = 0.25 s
//!     assert!(rec.summary.tension_per_tendon.min > 3.0e6);
//! }
//! // or stream the samples without storing them:
//! let mut peak = 0.0f64;
//! sim.stream(&Phases::Seed(3), &mut |s| peak = peak.max(s.tension))?;
//! assert!(peak > 3.833e6);
//! # Ok::<(), tlp_surge::Error>(())
//! ```
//!
//! # Pieces
//!
//! | file | what |
//! |---|---|
//! | [`spectrum`] | PM and JONSWAP (DNV-RP-C205), moments over (0, ∞) with a closed-form tail |
//! | [`synthesis`] | the record convention, ChaCha20 phases, Rayleigh amplitudes, inverse real FFT |
//! | [`kinematics`] | Airy kinematics in finite depth, dispersion to rounding, overflow-free forms |
//! | [`morison`] | columns, inertia in closed form, relative drag by Gauss-Legendre, MacCamy-Fuchs Cm |
//! | [`drift`] | Newman's slow drift in Standing's form (two complex inverse FFTs) |
//! | [`restoring`] | the surge equation's restoring force: tendon models, the set-down force table, the static offset |
//! | [`response`] | the time-domain surge simulator: start-up window, wave forcing on the fine grid, RK4 |
//! | [`record`] | a record's samples, its statistics and summary, the one-sided PSD |
//! | [`stepping`] | the RK4 step on the Δt/2 forcing grid and the start-up index, shared by the surge and planar simulators |
//! | [`phases`] | reading `--phases` files (.npy float64 or one-column CSV) |
//! | [`gauss`] | Gauss-Legendre rules: moved to [`crate::numeric::quadrature`], this path kept for one release |
//! | [`bessel`] | J0, J1, Y0, Y1 and the MacCamy-Fuchs coefficient |
//!
//! # Conventions
//!
//! Frequencies in rad/s; S(ω) is a one-sided PSD [m² s/rad] (m0 = ∫ S dω is the elevation
//! variance). Waves travel towards +x, the surge direction. The record convention (period,
//! components, generator, grid) is in [`synthesis`]. Case-file sections `[hydro]`,
//! `[[hydro.columns]]`, `[current]`, `[wind]`, `[drift]` and `[sea]` are documented in
//! `cases/README.md`.

pub mod bessel;
pub mod drift;
pub mod kinematics;
pub mod morison;
pub mod phases;
pub mod record;
pub mod response;
pub mod restoring;
pub mod spectrum;
pub mod stepping;
pub mod synthesis;

/// The Gauss-Legendre rules under their 0.1 path (`sea::gauss`); kept for one release, then
/// removed. Use [`crate::numeric::quadrature`] instead.
pub use crate::numeric::quadrature as gauss;
pub use crate::numeric::GaussLegendre;
pub use drift::{DriftSpec, DriftSynthesizer, DriftTable};
pub use kinematics::Airy;
pub use morison::{
    regular_loads, Column, ColumnLoads, ColumnSpec, CurrentSpec, Hydro, HydroSpec, RegularLoads,
    WindSpec,
};
pub use phases::read_phases;
/// Complex numbers of the transfer functions (re-exported from `realfft`).
pub use realfft::num_complex::Complex64;
pub use record::{psd, Sample, SeaRecord, Stats, Summary};
pub use response::{Environment, SeaSimulator, SeaState, Transient};
pub use restoring::{static_offset, tabulated_state, ForceEvaluation, SurgeRestoring};
pub use spectrum::{Gamma, Renormalise, Spectrum, SpectrumKind, SpectrumSpec};
pub use synthesis::{
    mix64, task_seed, Amplitudes, Components, Grid, Phases, Synthesizer, RNG_NAME,
};

use crate::model::{ModelError, Platform, TendonModel};
use crate::validate::InvalidParameter;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Errors of the sea-state module; every message names the key or flag, the value and the range.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SeaError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] InvalidParameter),
    /// The record's kinematics (samples × drag points of every column) exceed
    /// [`response::MAX_KINEMATICS`].
    #[error(
        "the record needs {samples} samples (duration / (dt / 2)) × {points} drag points of \
         {columns} [hydro] columns = {values} velocity values, more than the limit {limit} \
         ({limit_mb} MB): give fewer columns, a shorter duration or a larger dt"
    )]
    TooLarge {
        /// Samples of the refined grid.
        samples: usize,
        /// Drag points in all.
        points: usize,
        /// Columns.
        columns: usize,
        /// samples × points.
        values: u128,
        /// The limit.
        limit: usize,
        /// The limit in MB (8 bytes a value).
        limit_mb: usize,
    },
    /// An unknown name (spectrum, amplitudes, gamma rule).
    #[error("unknown {what} `{given}`: expected one of {expected}")]
    UnknownName {
        /// Which setting.
        what: &'static str,
        /// The name given.
        given: String,
        /// The valid names.
        expected: &'static str,
    },
    /// A spectral moment that does not exist over (0, ∞).
    #[error("spectral moment m{order} diverges for an ω⁻⁵ tail: give a cutoff (moment_below)")]
    MomentDiverges {
        /// The order n.
        order: usize,
    },
    /// ω_max above the Nyquist frequency or below the spectrum's energy.
    #[error(
        "invalid omega_max = {omega_max} rad/s: must be from {lowest} rad/s (99 % of the \
         spectrum's m0 below it) to the Nyquist frequency pi/dt = {nyquist} rad/s"
    )]
    OmegaMax {
        /// The value given [rad/s].
        omega_max: f64,
        /// The lowest valid value [rad/s].
        lowest: f64,
        /// π / Δt [rad/s].
        nyquist: f64,
    },
    /// A phases list of the wrong length.
    #[error("phases: {given} values given, the record has K = {expected} components (k = 1..K)")]
    PhasesLength {
        /// Values given.
        given: usize,
        /// K.
        expected: usize,
    },
    /// Rayleigh amplitudes with given phases.
    #[error(
        "Rayleigh amplitudes are drawn from the seed's generator: use --phase-seed, not --phases"
    )]
    RayleighNeedsSeed,
    /// `[hydro]` without columns.
    #[error("[hydro] needs at least one [[hydro.columns]] entry")]
    NoColumns,
    /// A column deeper than the water.
    #[error(
        "invalid draft_m = {draft_m}: must be a finite number > 0 m, at most the water depth \
         water_depth_m = {depth_m} m (a column deeper than the water)"
    )]
    ColumnTooDeep {
        /// Draft [m].
        draft_m: f64,
        /// Water depth [m].
        depth_m: f64,
    },
    /// A drift table with mismatched columns.
    #[error(
        "[drift]: omega_rad_s has {omegas} entries and coefficient_n_m2 {coefficients}: they \
         must have the same length, at least 2"
    )]
    DriftTable {
        /// Entries of `omega_rad_s`.
        omegas: usize,
        /// Entries of `coefficient_n_m2`.
        coefficients: usize,
    },
    /// A density table with mismatched columns ([`Components::from_table`]).
    #[error(
        "density table: omega has {omegas} entries and density {values}: they must have the \
         same length, at least 2"
    )]
    DensityTable {
        /// Entries of `omega`.
        omegas: usize,
        /// Entries of `density`.
        values: usize,
    },
    /// A required key or flag is missing.
    #[error("missing {key}: {hint}")]
    Missing {
        /// The key or flag.
        key: &'static str,
        /// What to give.
        hint: &'static str,
    },
    /// No static offset for the mean load.
    #[error("no static offset balances the mean load {force_n} N within |x| < 1e6 m")]
    StaticOffset {
        /// The mean load [N].
        force_n: f64,
    },
    /// The response became non-finite.
    #[error("the surge response became non-finite at t = {t_s} s")]
    Diverged {
        /// Record time [s].
        t_s: f64,
    },
    /// A phases file that cannot be read.
    #[error("invalid --phases = {path}: {message}")]
    PhasesFile {
        /// The path given.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// The tendon model was rejected.
    #[error(transparent)]
    Model(#[from] ModelError),
}

impl SeaError {
    /// Whether the error is caused by the input (a usage error) rather than by a failure of the
    /// computation.
    pub fn is_usage(&self) -> bool {
        match self {
            SeaError::Diverged { .. } | SeaError::StaticOffset { .. } => false,
            SeaError::Model(m) => !matches!(m, ModelError::SetDownNoConvergence { .. }),
            _ => true,
        }
    }
}

/// `gamma` in a `[sea]` table: a number or `"dnv"`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum GammaSpec {
    /// γ.
    Value(f64),
    /// A rule name: `dnv`.
    Rule(String),
}

/// Raw `[sea]` table of a case file; every value optional (defaults in [`SeaSettings`]).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaSpec {
    /// Significant wave height Hs [m].
    pub hs_m: Option<f64>,
    /// Peak period Tp [s].
    pub tp_s: Option<f64>,
    /// `jonswap` or `pm`.
    pub spectrum: Option<String>,
    /// JONSWAP γ: a number or `"dnv"`.
    pub gamma: Option<GammaSpec>,
    /// Record length T [s].
    pub duration_s: Option<f64>,
    /// Output step Δt [s].
    pub dt_s: Option<f64>,
    /// Highest component frequency [rad/s].
    pub omega_max_rad_s: Option<f64>,
    /// Phase seed.
    pub seed: Option<u64>,
    /// `deterministic` or `rayleigh`.
    pub amplitudes: Option<String>,
    /// Start-up window [s].
    pub transient_s: Option<f64>,
}

/// The sea-related sections of a case file, as read (validated by [`crate::case::Case::sea_case`]).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct SeaSections {
    /// `[hydro]`.
    pub hydro: Option<HydroSpec>,
    /// `[current]`.
    pub current: Option<CurrentSpec>,
    /// `[wind]`.
    pub wind: Option<WindSpec>,
    /// `[drift]`.
    pub drift: Option<DriftSpec>,
    /// `[sea]`.
    pub sea: Option<SeaSpec>,
}

/// Resolved sea-state settings: the case's `[sea]` values with defaults filled in; a caller (the
/// CLI) overrides fields, then [`SeaSettings::sea_state`] validates them.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaSettings {
    /// Spectrum shape (default JONSWAP).
    pub kind: SpectrumKind,
    /// Hs [m] (no default).
    pub hs_m: Option<f64>,
    /// Tp [s] (no default).
    pub tp_s: Option<f64>,
    /// γ (default the DNV rule).
    pub gamma: Gamma,
    /// Rescaling to Hs (default off).
    pub renormalise: Renormalise,
    /// Record length [s] (default 10800 s = 3 h).
    pub duration_s: f64,
    /// Output step [s] (default 0.1 s).
    pub dt_s: f64,
    /// ω_max [rad/s] (default the Nyquist frequency π/Δt, as OpenFAST).
    pub omega_max_rad_s: Option<f64>,
    /// Amplitude rule (default deterministic).
    pub amplitudes: Amplitudes,
    /// Phases (default seed 1).
    pub phases: Phases,
    /// Start-up window (default: [`Transient::Default`]).
    pub transient: Transient,
}

impl SeaSettings {
    /// Validates the settings into a sea state.
    ///
    /// # Errors
    /// [`SeaError::Missing`] for `hs`/`tp`; as [`Spectrum::new`], [`Grid::new`].
    pub fn sea_state(&self) -> Result<SeaState, SeaError> {
        let hs = self.hs_m.ok_or(SeaError::Missing {
            key: "hs",
            hint: "give --hs or hs_m in [sea] (significant wave height, m)",
        })?;
        let tp = self.tp_s.ok_or(SeaError::Missing {
            key: "tp",
            hint: "give --tp or tp_s in [sea] (peak period, s)",
        })?;
        let spectrum = Spectrum::new(SpectrumSpec {
            kind: self.kind,
            hs_m: hs,
            tp_s: tp,
            gamma: self.gamma,
            renormalise: self.renormalise,
        })?;
        let grid = Grid::new(self.duration_s, self.dt_s)?;
        let omega_max = self.omega_max_rad_s.unwrap_or(grid.nyquist());
        Ok(SeaState {
            spectrum,
            grid,
            omega_max,
            amplitudes: self.amplitudes,
        })
    }
}

/// A platform case with its validated sea-related sections.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaCase {
    platform: Platform,
    env: Environment,
    settings: SeaSettings,
}

impl SeaCase {
    /// Validates the sea sections of a case (read by [`crate::case::Case::sea_case`]) for its
    /// platform.
    ///
    /// # Errors
    /// [`SeaError::Missing`] without `[hydro]`; as [`Hydro::new`], [`DriftTable::new`];
    /// [`SeaError::UnknownName`] for `spectrum`, `gamma` or `amplitudes`; [`SeaError::Invalid`]
    /// naming `speed_m_s`, `thrust_n` or `transient_s`.
    pub fn new(platform: &Platform, sections: &SeaSections) -> Result<SeaCase, SeaError> {
        let platform = platform.clone();
        let hydro = sections.hydro.as_ref().ok_or(SeaError::Missing {
            key: "[hydro]",
            hint: "the case needs a [hydro] table (water_depth_m) with [[hydro.columns]] \
                   (diameter_m, draft_m, ca, cd, x_m); see cases/README.md",
        })?;
        let hydro = Hydro::new(
            hydro,
            platform.water_density_kg_m3(),
            platform.gravity_m_s2(),
        )?;
        let current = sections.current.map_or(0.0, |c| c.speed_m_s);
        if !(current.is_finite() && current.abs() <= morison::MAX_CURRENT_M_S) {
            return Err(InvalidParameter::new(
                "speed_m_s",
                current,
                "a current speed in [-20, 20] m/s (ocean currents are below 3 m/s)",
            )
            .into());
        }
        let wind = sections.wind.map_or(0.0, |w| w.thrust_n);
        crate::validate::finite("thrust_n", wind)?;
        let drift = sections.drift.as_ref().map(DriftTable::new).transpose()?;
        let raw = sections.sea.clone().unwrap_or_default();
        let kind = match &raw.spectrum {
            Some(s) => s.parse()?,
            None => SpectrumKind::Jonswap,
        };
        let gamma = match &raw.gamma {
            None => Gamma::Dnv,
            Some(GammaSpec::Value(g)) => Gamma::Value(*g),
            Some(GammaSpec::Rule(r)) => parse_gamma(r)?,
        };
        let amplitudes = match &raw.amplitudes {
            Some(a) => a.parse()?,
            None => Amplitudes::Deterministic,
        };
        let transient = match raw.transient_s {
            Some(t) => {
                if !(t.is_finite() && t >= 0.0) {
                    return Err(
                        InvalidParameter::new("transient_s", t, "a finite number >= 0 s").into(),
                    );
                }
                Transient::Seconds(t)
            }
            None => Transient::Default,
        };
        let settings = SeaSettings {
            kind,
            hs_m: raw.hs_m,
            tp_s: raw.tp_s,
            gamma,
            renormalise: Renormalise::No,
            duration_s: raw.duration_s.unwrap_or(10800.0),
            dt_s: raw.dt_s.unwrap_or(0.1),
            omega_max_rad_s: raw.omega_max_rad_s,
            amplitudes,
            phases: Phases::Seed(raw.seed.unwrap_or(1)),
            transient,
        };
        Ok(SeaCase {
            platform,
            env: Environment {
                hydro,
                current_m_s: current,
                wind_thrust_n: wind,
                drift,
            },
            settings,
        })
    }
    /// The platform.
    pub fn platform(&self) -> &Platform {
        &self.platform
    }
    /// The environment (hydro, current, wind, drift).
    pub fn environment(&self) -> &Environment {
        &self.env
    }
    /// The settings from the case's `[sea]` with defaults.
    pub fn settings(&self) -> &SeaSettings {
        &self.settings
    }

    /// The checks of [`SeaCase::simulator`] without building the simulator: the validated sea
    /// state of these settings, when a simulator of it would be built.
    ///
    /// # Errors
    /// As [`SeaCase::simulator`].
    pub fn check_simulator(
        &self,
        model: TendonModel,
        edit: impl FnOnce(&mut SeaSettings),
    ) -> Result<SeaState, SeaError> {
        let (sea, _, transient) = self.resolve(model, edit)?;
        SeaSimulator::check(&self.platform, &self.env, &sea, transient)?;
        Ok(sea)
    }

    /// The sea state, tendons and start-up window of the case's settings changed by `edit`.
    fn resolve(
        &self,
        model: TendonModel,
        edit: impl FnOnce(&mut SeaSettings),
    ) -> Result<(SeaState, crate::model::Tendons, Transient), SeaError> {
        let mut s = self.settings.clone();
        edit(&mut s);
        let sea = s.sea_state()?;
        let tendons = self.platform.tendons(model)?;
        Ok((sea, tendons, s.transient))
    }

    /// A simulator for tendon model `model`, with the case's settings changed by `edit`.
    ///
    /// # Errors
    /// As [`SeaSettings::sea_state`], [`crate::model::Platform::tendons`], [`SeaSimulator::new`].
    pub fn simulator(
        &self,
        model: TendonModel,
        edit: impl FnOnce(&mut SeaSettings),
    ) -> Result<SeaSimulator, SeaError> {
        let (sea, tendons, transient) = self.resolve(model, edit)?;
        SeaSimulator::new(
            &self.platform,
            SurgeRestoring::Tendons(tendons),
            self.env.clone(),
            sea,
            transient,
        )
    }
}

/// Parses a γ rule or number given as text (`dnv` or e.g. `3.3`).
///
/// # Errors
/// [`SeaError::UnknownName`] otherwise.
pub fn parse_gamma(s: &str) -> Result<Gamma, SeaError> {
    if s.trim().eq_ignore_ascii_case("dnv") {
        return Ok(Gamma::Dnv);
    }
    s.trim()
        .parse::<f64>()
        .map(Gamma::Value)
        .map_err(|_| SeaError::UnknownName {
            what: "gamma",
            given: s.to_string(),
            expected: "a number from 1 to 20, or dnv",
        })
}
