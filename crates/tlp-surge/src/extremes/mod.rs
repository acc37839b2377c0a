//! Extremes: short-term extreme statistics of a response in one sea state, and environmental
//! contours for a return period.
//!
//! # Pieces (one file per method)
//!
//! | file | what |
//! |---|---|
//! | [`normal`] | the standard normal quantile Φ⁻¹ (Acklam's rational approximation + one Halley step) |
//! | [`spectral`] | from the spectral moments m0, m2, m4: up-crossing rate, narrow-band Rayleigh and broad-band Cartwright-Longuet-Higgins distributions of the largest maximum in a duration |
//! | [`gumbel`] | Gumbel fit of seed maxima by maximum likelihood (expected-information standard errors) and by moments |
//! | [`pot`] | peaks over a threshold, declustered, with a Weibull tail fitted by maximum likelihood |
//! | [`contour`] | the DNV-RP-C205 Hs-Tz joint model, its fit to a scatter diagram, IFORM and ISORM contours |
//! | [`surge`] | the surge model's responses (surge, tendon tension) in one sea state: linearised frequency domain and simulated seeds, and the extremes along a contour |
//!
//! # Plugging in a response
//!
//! Any response enters through [`ResponseInput`]: its mean, its spectral moments
//! ([`spectral::Moments`], if a frequency-domain model exists) and/or one record per seed
//! ([`ResponseInput::records`]); [`ResponseInput::extremes`] gives the spectral and the
//! simulated estimates side by side ([`ResponseExtremes`]). A response that is a known
//! function of a Gaussian one (the surge model's tendon tension T(x)) gives its own spectral
//! estimate ([`surge`]), since the Gaussian formulas do not apply to it.
//!
//! # Conventions
//!
//! Frequencies in rad/s, rates in Hz (stated), durations in s; a response's values in its own
//! units (surge m, tension N). Extremes of a maximum are levels (mean included); for a minimum
//! every formula is applied to the negated record, so "quantile Q" of a minimum is the level
//! that the minimum falls below with probability 1 − Q.

// `!(x > 0.0)` is how every check here rejects NaN along with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod contour;
pub mod gumbel;
pub mod normal;
pub mod planar;
pub mod pot;
pub mod spectral;
pub mod surge;

pub use surge::SlackProbability;

use crate::validate::InvalidParameter;
use serde::Serialize;
use thiserror::Error;

/// Errors of the extremes module; every message names the input, its value and the range.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ExtremesError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] InvalidParameter),
    /// Too few values for a fit.
    #[error("{what}: {given} values, at least {needed} are needed")]
    TooFew {
        /// What was being fitted.
        what: &'static str,
        /// How many were given.
        given: usize,
        /// The minimum.
        needed: usize,
    },
    /// The return period is not longer than the sea-state duration.
    #[error(
        "invalid return period = {return_period_years} years: must be longer than the sea-state \
         duration ({state_hours} h = {} years)", state_hours / HOURS_PER_YEAR
    )]
    ReturnPeriod {
        /// Return period [years].
        return_period_years: f64,
        /// Sea-state duration [h].
        state_hours: f64,
    },
    /// A joint-model parameter outside its domain.
    #[error("invalid {name} = {value}: {reason}")]
    Model {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why.
        reason: String,
    },
    /// A name that is not one of the known ones.
    #[error("invalid {what} = {given:?}: expected {expected}")]
    UnknownName {
        /// What was named ("method").
        what: &'static str,
        /// The name given.
        given: String,
        /// The names accepted.
        expected: &'static str,
    },
    /// A scatter diagram that cannot be fitted.
    #[error("scatter diagram: {reason}")]
    Scatter {
        /// Why.
        reason: String,
    },
    /// An iteration that did not converge on valid input.
    #[error("{what} did not converge: {detail}")]
    NoConvergence {
        /// Which iteration.
        what: &'static str,
        /// Details with numbers.
        detail: String,
    },
    /// The sea state or the simulation failed.
    #[error(transparent)]
    Sea(#[from] crate::sea::SeaError),
    /// The planar model has no equilibrium or its record diverged.
    #[error("planar model: {message}")]
    Simulation {
        /// The planar model's message.
        message: String,
    },
}

impl ExtremesError {
    /// Whether the error is caused by the input (CLI exit 2) rather than a failed computation.
    pub fn is_usage(&self) -> bool {
        match self {
            ExtremesError::NoConvergence { .. } | ExtremesError::Simulation { .. } => false,
            ExtremesError::Sea(s) => s.is_usage(),
            _ => true,
        }
    }
}

/// Hours in a year of 365.25 days.
pub const HOURS_PER_YEAR: f64 = 365.25 * 24.0;

/// Checks a probability level Q in (0, 1).
///
/// # Errors
/// [`ExtremesError::Invalid`] naming `name`.
pub fn check_quantile(name: &'static str, q: f64) -> Result<f64, ExtremesError> {
    if q.is_finite() && q > 0.0 && q < 1.0 {
        Ok(q)
    } else {
        Err(InvalidParameter::new(name, q, "a probability strictly between 0 and 1").into())
    }
}

/// Whether a response's extreme is its largest or its smallest value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum Side {
    /// The largest value (surge offset, maximum tension).
    Max,
    /// The smallest value (minimum tension, slack).
    Min,
}

impl Side {
    /// +1 for a maximum, −1 for a minimum: records are multiplied by it before the
    /// maximum-based formulas.
    pub fn sign(self) -> f64 {
        match self {
            Side::Max => 1.0,
            Side::Min => -1.0,
        }
    }
}

/// The spectral (frequency-domain, Gaussian) estimate of a response's extreme in a duration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpectralEstimate {
    /// Mean of the response [its unit].
    pub mean: f64,
    /// Standard deviation σ = √m0 [its unit].
    pub std: f64,
    /// Mean zero-up-crossing period Tz = 2π √(m0/m2) [s].
    pub tz: f64,
    /// Spectral bandwidth ε = √(1 − m2²/(m0 m4)) (None without m4).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bandwidth: Option<f64>,
    /// Most probable extreme (level) [its unit].
    pub most_probable: f64,
    /// Expected extreme (level) [its unit].
    pub expected: f64,
    /// The extreme's quantile Q (level) [its unit].
    pub quantile: f64,
    /// The method in words.
    pub method: String,
    /// Broad-band (Cartwright-Longuet-Higgins) values, when m4 is known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub broad_band: Option<spectral::BroadBandSummary>,
}

/// The estimate of a response's extreme from simulated records.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulatedEstimate {
    /// Each seed's extreme (largest value, or smallest for a minimum) [its unit].
    pub seed_extremes: Vec<f64>,
    /// Gumbel fit of the seed extremes (levels; for a minimum, of the negated values mapped
    /// back: location is the most probable minimum). None with fewer than 3 seeds, or when
    /// every seed's extreme is the same value (a minimum tension clamped at 0 by slack).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gumbel: Option<gumbel::GumbelFit>,
    /// Most probable extreme: the Gumbel location (the seed mean with fewer than 3 seeds).
    pub most_probable: f64,
    /// The extreme's quantile Q from the Gumbel fit (the seed extreme itself with one seed:
    /// None with fewer than 3 seeds).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quantile: Option<f64>,
    /// Peaks over threshold with a Weibull tail: the second estimate (None when too few
    /// peaks exceed the threshold).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pot: Option<pot::PotEstimate>,
}

/// Spectral and simulated extremes of one response, side by side.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponseExtremes {
    /// The response's name ("surge", "tendon:all:max", ...).
    pub name: String,
    /// Largest or smallest value.
    pub side: Side,
    /// Unit of the values.
    pub unit: &'static str,
    /// The spectral estimate.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spectral: Option<SpectralEstimate>,
    /// The estimate from records.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub simulated: Option<SimulatedEstimate>,
}

/// A response to analyse: a mean, optional spectral moments, optional records (one per seed).
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseInput {
    /// Name.
    pub name: String,
    /// Unit of its values.
    pub unit: &'static str,
    /// Largest or smallest value.
    pub side: Side,
    /// Mean [unit] (used with the moments).
    pub mean: f64,
    /// Spectral moments of the fluctuation (rad/s), if a frequency-domain model exists.
    pub moments: Option<spectral::Moments>,
    /// One record per seed, each sampled at `dt` [s].
    pub records: Vec<Vec<f64>>,
    /// Sample step of the records [s].
    pub dt: f64,
}

/// What to compute for a response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtremeSettings {
    /// Duration of the sea state over which the extreme is taken [s].
    pub duration_s: f64,
    /// Probability level Q of the reported quantile, in (0, 1) (default 0.9).
    pub quantile: f64,
    /// POT threshold: mean + this many standard deviations of the pooled records (default 1.5).
    pub pot_threshold_std: f64,
}

impl Default for ExtremeSettings {
    fn default() -> Self {
        Self {
            duration_s: 10800.0,
            quantile: 0.9,
            pot_threshold_std: 1.5,
        }
    }
}

impl ResponseInput {
    /// The spectral and simulated extremes of this response.
    ///
    /// # Errors
    /// [`ExtremesError::Invalid`] for a duration or quantile out of range; as
    /// [`spectral::NarrowBand::new`].
    pub fn extremes(&self, s: &ExtremeSettings) -> Result<ResponseExtremes, ExtremesError> {
        check_quantile("quantile", s.quantile)?;
        crate::validate::positive("duration", s.duration_s, "a finite number > 0 s")?;
        let sg = self.side.sign();
        let spectral = match &self.moments {
            Some(m) => Some(spectral::estimate(m, self.mean, self.side, s)?),
            None => None,
        };
        let simulated = if self.records.is_empty() {
            None
        } else {
            Some(simulated_estimate(&self.records, self.dt, sg, s)?)
        };
        Ok(ResponseExtremes {
            name: self.name.clone(),
            side: self.side,
            unit: self.unit,
            spectral,
            simulated,
        })
    }
}

impl SimulatedEstimate {
    /// For the minimum of a tension: the fraction of seeds whose record reaches T <= 0, and
    /// P(min <= 0) from the Gumbel fit of the seed minima (None without a fit).
    pub fn slack(&self) -> (f64, Option<f64>) {
        let k = self.seed_extremes.iter().filter(|&&v| v <= 0.0).count();
        let fraction = k as f64 / self.seed_extremes.len() as f64;
        // The fit is of −min: P(min <= 0) = P(−min >= 0) = 1 − F(0).
        let gumbel = self.gumbel.map(|g| {
            let fit = gumbel::GumbelFit {
                location: -g.location,
                sign: 1.0,
                ..g
            };
            1.0 - fit.cdf(0.0)
        });
        (fraction, gumbel)
    }
}

/// The simulated estimate from records: seed extremes, Gumbel, POT. `sign` is +1 for maxima,
/// −1 for minima (the formulas run on sign × record and the results are mapped back).
///
/// # Errors
/// As [`gumbel::fit`] and [`pot::fit`] on valid input: none in practice (they are skipped
/// when there are too few values).
pub fn simulated_estimate(
    records: &[Vec<f64>],
    dt: f64,
    sign: f64,
    s: &ExtremeSettings,
) -> Result<SimulatedEstimate, ExtremesError> {
    let maxima: Vec<f64> = records
        .iter()
        .map(|r| r.iter().fold(f64::NEG_INFINITY, |a, &v| a.max(sign * v)))
        .collect();
    let seed_extremes: Vec<f64> = maxima.iter().map(|m| sign * m).collect();
    // Seed extremes that are all equal, or equal to 1e-14 of their size (every record's
    // minimum tension clamped at 0 by slack; a tension that hardly moves), have no Gumbel
    // scale: the fit is left out and their mean is reported (the fit's own criterion).
    let nf = maxima.len() as f64;
    let mean = maxima.iter().sum::<f64>() / nf;
    let sd = (maxima.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (nf - 1.0).max(1.0)).sqrt();
    let all_equal = sd <= 1e-14 * mean.abs();
    let (gumbel, most_probable, quantile) = if maxima.len() >= 3 && !all_equal {
        let g = gumbel::fit(&maxima)?;
        let q = g.quantile(s.quantile);
        let mp = g.location;
        (Some(g.mapped(sign)), sign * mp, Some(sign * q))
    } else {
        (None, sign * mean, None)
    };
    // POT on the pooled records (each record declustered on its own).
    let flipped: Vec<Vec<f64>> = records
        .iter()
        .map(|r| r.iter().map(|v| sign * v).collect())
        .collect();
    let pot = pot::estimate(&flipped, dt, s)?.map(|p| p.mapped(sign));
    Ok(SimulatedEstimate {
        seed_extremes,
        gumbel,
        most_probable,
        quantile,
        pot,
    })
}
