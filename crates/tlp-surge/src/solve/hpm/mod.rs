//! He's homotopy perturbation method (HPM), free (eqs 5-18) and forced (eqs 19-31) vibration.
//!
//! Both solutions are first order in the homotopy parameter: x = v0 + v1, with the trial
//! frequency alpha fixed by removing the cos(wn t) term from v1 (the paper's secular-term
//! condition). Damping is not part of the method as the paper states it, so damped cases are
//! refused rather than silently solved undamped.
//!
//! - [`free`]: x'' + wn² x + eps x³ = 0, x(0) = A, x'(0) = 0 ([`free::HpmFree`], eq 17 for
//!   alpha, corrected eq 18 for the response), plus He's classic frequency and the first-order
//!   Lindstedt-Poincaré solution for comparison.
//! - [`forced`]: x'' + wn² x + eps x³ = f cos(W t) from rest ([`forced::HpmForced`], eqs 19-31
//!   with the misprints fixed, alpha found by continuation in eps from alpha(0) = wn).

pub mod forced;
pub mod free;

use thiserror::Error;

/// Errors of the HPM solutions.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum HpmError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::error::InvalidParameter),
    /// The free-vibration solution was asked for a forced equation.
    #[error("free-vibration HPM needs force = 0, got force = {force} m/s²")]
    Forced {
        /// Forcing amplitude per unit mass f [m/s²].
        force: f64,
    },
    /// The forced-vibration solution was asked for a free equation.
    #[error("forced-vibration HPM needs force != 0, got a free equation (force = 0)")]
    NotForced,
    /// HPM as in the paper ignores damping; a damped equation is refused.
    #[error("HPM here is undamped (paper: c = 0), got zeta = {zeta}")]
    Damped {
        /// Damping ratio zeta [-].
        zeta: f64,
    },
    /// Softening beyond the potential barrier: eps A² <= -wn², the motion is not periodic.
    #[error(
        "no periodic free vibration for wn = {wn} rad/s, eps = {eps}, A = {amplitude} m: \
         eps A² = {} <= -wn² (the start is at or beyond the potential barrier)",
        eps * amplitude * amplitude
    )]
    NoPeriodicMotion {
        /// Linear natural frequency [rad/s].
        wn: f64,
        /// Cubic coefficient [1/(m² s²)].
        eps: f64,
        /// Initial amplitude [m].
        amplitude: f64,
    },
    /// He's first-order frequency alpha² = wn² + 3 eps A²/4 is not positive.
    #[error(
        "He's frequency undefined for wn = {wn} rad/s, eps = {eps}, A = {amplitude} m: \
         alpha² = wn² + 3 eps A²/4 = {alpha_squared} <= 0 (rad/s)²"
    )]
    NegativeFrequencySquared {
        /// Linear natural frequency [rad/s].
        wn: f64,
        /// Cubic coefficient [1/(m² s²)].
        eps: f64,
        /// Initial amplitude [m].
        amplitude: f64,
        /// The offending alpha² [(rad/s)²].
        alpha_squared: f64,
    },
    /// The forcing frequency makes a term of the trial solution or of v1 resonant for every
    /// alpha (W = wn: primary resonance; W = wn/3: the cos(3 W t) term of v1 is resonant).
    #[error("forced HPM undefined at W = {omega} rad/s for wn = {wn} rad/s: {reason}")]
    Resonance {
        /// Linear natural frequency [rad/s].
        wn: f64,
        /// Forcing frequency [rad/s].
        omega: f64,
        /// Which resonance.
        reason: &'static str,
    },
    /// A term of v1 at the selected alpha has a frequency equal to wn: its coefficient
    /// (denominator wn² - frequency²) is infinite.
    #[error(
        "resonant term in v1: frequency {frequency} rad/s coincides with wn = {wn} rad/s \
         at alpha = {alpha} rad/s"
    )]
    ResonantTerm {
        /// Frequency of the offending term [rad/s].
        frequency: f64,
        /// Linear natural frequency [rad/s].
        wn: f64,
        /// The selected alpha [rad/s].
        alpha: f64,
    },
    /// The root alpha(eps) that starts at alpha(0) = wn could not be followed up to the target
    /// eps (a fold, where it meets another root and both disappear, or a singular start).
    #[error(
        "no root of the frequency condition continues from alpha(0) = wn to eps = {target_eps}: \
         branch lost at eps = {eps:.6e} (alpha = {alpha:.9} rad/s): {reason}"
    )]
    NoContinuation {
        /// Why the branch was lost.
        reason: &'static str,
        /// Where the branch was lost [1/(m² s²)].
        eps: f64,
        /// The last alpha on the branch [rad/s].
        alpha: f64,
        /// The requested eps [1/(m² s²)].
        target_eps: f64,
    },
    /// The continued root lies outside the root-search interval.
    #[error("the continued root alpha = {alpha} rad/s lies outside the search interval [{lo}, {hi}] rad/s")]
    OutsideSearch {
        /// The continued root [rad/s].
        alpha: f64,
        /// Lower end of the search [rad/s].
        lo: f64,
        /// Upper end of the search [rad/s].
        hi: f64,
    },
}
