//! The steady-state frequency-response curve (FRC) of the forced, damped surge equation by
//! harmonic balance: continuation, stability, folds, peak, backbone, and time-domain checks.
//!
//! An engineer sizing a TLP near surge resonance needs the whole steady-state curve: where the
//! response is multivalued, which branch is stable, where a slowly rising or falling wave
//! frequency makes the platform jump, and how far hardening tendons bend the peak.
//! [`frequency_response`] computes all of it for x'' + c x' + g(x) = f cos(W t) with any odd
//! restoring force g: the paper's cubic, or the exact geometric and set-down tendon forces of
//! [`crate::model`].
//!
//! ```
//! use tlp_surge::response::{frequency_response, FrcConfig, Oscillator};
//! use tlp_surge::samples;
//! // NLvib's Duffing example (wn = 1 rad/s, eps = 0.1, zeta = 0.025, f = 0.18 m/s²), H = 13.
//! let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
//! let frc = frequency_response(&osc, &FrcConfig::new(0.5, 1.6))?;
//! assert_eq!(frc.folds.len(), 2);
//! assert!((frc.folds[0].omega - 1.269601955546).abs() < 1e-11); // the up-sweep's jump
//! assert!((frc.folds[1].omega - 1.115700251771).abs() < 1e-11); // the down-sweep's jump
//! assert!(frc.curve.iter().any(|p| !p.stable)); // the middle branch
//! # Ok::<(), tlp_surge::response::ResponseError>(())
//! ```
//!
//! # Methods, one file each
//!
//! | file | what |
//! |---|---|
//! | [`harmonic_balance`] | Galerkin residual and analytic Jacobian, AFT with reused FFT plans |
//! | [`continuation`] | pseudo-arclength continuation in W, scaled variables, step control, exact end on W1 |
//! | [`stability`] | Hill's method (all harmonics) and Floquet multipliers by DOP853 |
//! | [`folds`] | Moore-Spence folds; the peak of max\|x\| and of amp1 as roots along the arclength |
//! | [`backbone`] | free-vibration frequency against amplitude: HB and exact (elliptic or quadrature) |
//! | [`classical`] | the closed-form H = 1 amplitude equation, folds and peak (the H = 1 oracle) |
//! | [`sweep`] | shooting, folds by shooting, quasi-static up/down sweeps in the time domain |
//! | [`linalg`] | LU and the eigenvalues of a real matrix (Hessenberg QR) |
//!
//! # Conventions
//!
//! - W is the forcing frequency [rad/s]; the curve runs over [W0, W1] and ends exactly on both
//!   (or on W0 when the branch through the solution at W0 turns back below W0).
//! - amp1 = sqrt(a1² + b1²) is the first-harmonic amplitude [m]; max|x| = max over t of |x(t)|
//!   [m], found on the Fourier series to rounding.
//! - Damping: c = 2 zeta wn [1/s]. NLvib writes mu q'' + zeta q' + .., so its `zeta` is our c:
//!   NLvib's Duffing example (its zeta = 0.05) is our zeta = 0.025 ([`crate::samples::nlvib_duffing`]).
//! - Multipliers mu = exp(lambda T), T = 2 pi / W; stable means |mu| <= 1 + 1e-9 for both
//!   (so a fold, where one mu = 1, sits on the edge, and the orbits of an undamped system count
//!   as stable).
//! - Odd harmonics only by default ([`Parity::Odd`]); the Hill matrix always has all harmonics.
//!
//! # Accuracy (tested in `tests/response.rs`)
//!
//! - H = 1: every curve point satisfies the classical amplitude equation to 1e-13 (relative), and
//!   the folds and the peak equal [`classical`]'s closed form to 1e-12.
//! - H = 13, NLvib's example and the paper's forced case with zeta = 0.05: folds and both peaks
//!   equal those of the exact periodic orbits (shooting) to 1e-9 rad/s (measured: 1e-13 for the
//!   folds); the fold error falls by more than 10x per added odd harmonic.
//! - At a fold one multiplier is 1 to 1e-9 (measured 1e-14); Hill and Floquet agree to 1e-10
//!   on NLvib's example (measured 5e-12) and 5e-9 on the paper's case (measured 1.1e-9 at
//!   W = 0.5 rad/s, where the superharmonics are strongest); both satisfy mu1 mu2 = exp(-c T) to 1e-11.
//! - The backbone at H = 25 equals the exact elliptic frequency to 1e-14 (relative).
//! - AFT: for the cubic N >= 4H + 1 samples make the projection exact (no aliasing); the
//!   geometric and set-down forces are not polynomial, so use oversampling (the CLI takes 4).
//!
//! Further checks in `tests/response_api.rs`: the jump target of every fold equals, at H = 1,
//! the third root of the amplitude equation (1e-11) and, at H = 13, the orbit found by shooting
//! at the fold frequency (1e-9); the AFT of the cubic with 4H + 1 samples equals 8x
//! oversampling to rounding; a system with wn = 0.25 rad/s has wn times the folds of the
//! wn = 1 system (1e-12) and its sweeps jump within 1e-3 wn of them; a strongly forced Duffing
//! oscillator (eps = 1, f = 3 m/s², zeta = 0.05) has a symmetry-breaking instability near W = 1
//! rad/s with no fold, which the all-harmonic Hill matrix catches (Floquet agrees to 1e-10);
//! the backbone of a softening force stops below its escape amplitude.
//!
//! # Errors
//!
//! [`ResponseError`] converts into [`crate::Error`]; [`ResponseError::is_usage`] tells invalid
//! input (exit status 2 in the CLI, `InvalidParameterError` in Python; the message names the
//! field, its value and the valid range) from a computation that failed on valid input (exit
//! status 1, `TlpSurgeError`): Newton or the continuation did not converge, `--harmonics auto`
//! did not reach its tolerance, an integration failed.
//!
//! # Limits
//!
//! - The sweeps are quasi-static only on a fine grid: with 12 uniform points over
//!   [0.5, 1.6] wn the up-sweep of NLvib's example drops off the upper branch before the fold
//!   (the CLI uses 150 points plus the refined bands).
//! - A softening force's curve may pass its escape amplitude, where harmonic balance still
//!   finds solutions that the time domain does not have; the Hill-Floquet difference in the
//!   result (`max_floquet_difference`) then becomes large and says so.

// Dense numerical kernels index several arrays with one loop variable.
#![allow(clippy::needless_range_loop)]

pub mod backbone;
pub mod classical;
pub mod continuation;
pub mod folds;
mod frc;
pub mod harmonic_balance;
pub mod linalg;
pub mod stability;
pub mod sweep;

pub use frc::{
    amplitude_scale, backbone as backbone_points, frequency_response, multiplier_distance,
    ConvergenceRow, CurvePoint, Fold, FrcConfig, FrequencyResponse, Harmonics, JumpTarget, Peak,
};

use crate::eom::{Duffing, RestoringForce};
use crate::validate::{finite, InvalidParameter};
use serde::Serialize;
use thiserror::Error;

/// Errors of the frequency-response analysis.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ResponseError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] InvalidParameter),
    /// A frequency range outside the one harmonic balance can mean ([`check_frequency_range`]):
    /// `flag` is `--omega-from` or `--omega-to` (Python's `omega_from`, `omega_to`).
    #[error(
        "invalid {flag} = {}: must be {relation} = {} rad/s (wn = {} rad/s, the linear \
         natural frequency): harmonic balance with H <= 99 harmonics is valid from wn / 100 to \
         100 wn",
        crate::validate::display_value(*value),
        crate::validate::display_value(*bound),
        crate::validate::display_value(*wn)
    )]
    OutsideRange {
        /// `--omega-from` or `--omega-to`.
        flag: &'static str,
        /// The frequency given [rad/s].
        value: f64,
        /// `>= wn / 100` or `<= 100 wn`.
        relation: &'static str,
        /// The bound [rad/s].
        bound: f64,
        /// The linear natural frequency [rad/s].
        wn: f64,
    },
    /// Newton's method did not converge at a point the analysis cannot do without.
    #[error("harmonic balance did not converge at W = {omega} rad/s ({what})")]
    NoConvergence {
        /// Forcing frequency [rad/s].
        omega: f64,
        /// Which solve failed.
        what: &'static str,
    },
    /// The continuation step fell below its minimum before reaching the end frequency.
    #[error(
        "continuation stalled at W = {omega} rad/s (step {step:e} below the minimum \
         {min_step:e}){hint}"
    )]
    Stalled {
        /// Frequency reached [rad/s].
        omega: f64,
        /// The step that failed (scaled arclength).
        step: f64,
        /// The minimum step (scaled arclength).
        min_step: f64,
        /// What to do about it (empty when there is nothing to suggest): an undamped curve
        /// grows without bound along the backbone.
        hint: String,
    },
    /// The continuation used its whole step budget before reaching the end frequency.
    #[error("continuation reached {max_steps} steps at W = {omega} rad/s before W1")]
    TooManySteps {
        /// The budget.
        max_steps: usize,
        /// Frequency reached [rad/s].
        omega: f64,
    },
    /// `--harmonics auto` reached the largest H without meeting the tolerance.
    #[error(
        "harmonics did not converge: change {change:e} at H = {harmonics} is above the \
         tolerance {tol:e}"
    )]
    HarmonicsNotConverged {
        /// Largest H tried.
        harmonics: usize,
        /// Change from H - 2.
        change: f64,
        /// Requested tolerance.
        tol: f64,
    },
    /// The time integration of a check (shooting, Floquet, sweep) failed (the integrator's
    /// error is in the message, so it is not also exposed as `source()`: an error chain shows
    /// it once).
    #[error("time integration failed: {0}")]
    Integrate(crate::solve::integrate::IntegrateError),
}

/// The method's range: harmonic balance with at most 99 harmonics resolves the superharmonic
/// resonances W = wn / k for k <= H only, so below wn / 100 a curve cannot be meant; far above
/// the linear frequency (100 wn) the response is the inertia-dominated tail, where the
/// continuation takes steps without end (`response(wn=2**64)` over the default 0.5-3.5 rad/s
/// ran for minutes). Checked by [`frequency_response`] before any work, and by the CLI.
///
/// ```
/// use tlp_surge::response::check_frequency_range;
/// assert!(check_frequency_range(1.0, 0.01, 100.0).is_ok());
/// let e = check_frequency_range(1e6, 1.6, 2.5).unwrap_err();
/// assert!(e.is_usage());
/// assert!(e.to_string().starts_with("invalid --omega-from = 1.6: must be >= wn / 100 = 10000 rad/s"));
/// ```
///
/// # Errors
/// [`ResponseError::OutsideRange`] naming the end outside [wn / 100, 100 wn].
pub fn check_frequency_range(wn: f64, omega0: f64, omega1: f64) -> Result<(), ResponseError> {
    let (lo, hi) = (wn / 100.0, 100.0 * wn);
    if omega0 < lo {
        return Err(ResponseError::OutsideRange {
            flag: "--omega-from",
            value: omega0,
            relation: ">= wn / 100",
            bound: lo,
            wn,
        });
    }
    if omega1 > hi {
        return Err(ResponseError::OutsideRange {
            flag: "--omega-to",
            value: omega1,
            relation: "<= 100 wn",
            bound: hi,
            wn,
        });
    }
    Ok(())
}

impl From<crate::solve::integrate::IntegrateError> for ResponseError {
    fn from(e: crate::solve::integrate::IntegrateError) -> Self {
        ResponseError::Integrate(e)
    }
}

impl ResponseError {
    /// Whether the error is caused by the input (an invalid value: exit status 2 in the CLI,
    /// `InvalidParameterError` in Python) rather than by a computation that failed on valid
    /// input (Newton or the continuation did not converge, `--harmonics auto` did not meet its
    /// tolerance, an integration failed: exit status 1). The rule of [`crate::Error::is_usage`].
    ///
    /// ```
    /// use tlp_surge::response::{frequency_response, FrcConfig, Oscillator};
    /// let osc = Oscillator::from_duffing(&tlp_surge::samples::nlvib_duffing());
    /// let e = frequency_response(&osc, &FrcConfig::new(2.0, 1.0)).unwrap_err();
    /// assert!(e.is_usage());
    /// assert!(tlp_surge::Error::from(e).is_usage());
    /// ```
    pub fn is_usage(&self) -> bool {
        use crate::solve::integrate::IntegrateError;
        match self {
            ResponseError::Invalid(_) | ResponseError::OutsideRange { .. } => true,
            ResponseError::Integrate(i) => matches!(
                i,
                IntegrateError::Invalid(_) | IntegrateError::SymplecticNeedsUndamped
            ),
            _ => false,
        }
    }
}

/// x'' + c x' + g(x) = f cos(W t): the oscillator whose periodic responses are sought, with any
/// odd [`RestoringForce`] g (per unit mass).
#[derive(Debug, Clone, PartialEq)]
pub struct Oscillator<R> {
    pub(crate) restoring: R,
    pub(crate) damping: f64,
    pub(crate) force: f64,
    pub(crate) wn: f64,
}

impl<R: RestoringForce> Oscillator<R> {
    /// Builds the oscillator from its restoring force per unit mass g [m/s²], the damping per
    /// unit mass `damping` = c / M = 2 zeta wn [1/s] and the forcing amplitude per unit mass
    /// `force` = F / M [m/s²]. The linear natural frequency wn = sqrt(g'(0)) [rad/s] is the
    /// frequency scale of the continuation.
    ///
    /// ```
    /// use tlp_surge::eom::Cubic;
    /// use tlp_surge::response::Oscillator;
    /// let o = Oscillator::new(Cubic::new(4.0, 0.5), 0.1, 1.0).unwrap();
    /// assert_eq!(o.wn(), 2.0);
    /// assert!(Oscillator::new(Cubic::new(4.0, 0.5), -0.1, 1.0).is_err());
    /// ```
    ///
    /// # Errors
    /// [`ResponseError::Invalid`] naming `damping` (finite, >= 0 1/s), `force` (finite) or
    /// `wn^2` (g'(0) = wn² must be finite and > 0).
    pub fn new(restoring: R, damping: f64, force: f64) -> Result<Self, ResponseError> {
        if !(damping.is_finite() && damping >= 0.0) {
            return Err(
                InvalidParameter::new("damping", damping, "a finite number >= 0 1/s").into(),
            );
        }
        finite("force", force)?;
        let k0 = restoring.tangent(0.0);
        if !(k0.is_finite() && k0 > 0.0) {
            return Err(InvalidParameter::new(
                "wn^2",
                k0,
                "a finite number > 0 rad²/s² (the tangent stiffness per unit mass g'(0))",
            )
            .into());
        }
        Ok(Self {
            restoring,
            damping,
            force,
            wn: k0.sqrt(),
        })
    }

    /// The restoring force per unit mass.
    pub fn restoring(&self) -> &R {
        &self.restoring
    }
    /// Damping per unit mass c / M [1/s].
    pub fn damping(&self) -> f64 {
        self.damping
    }
    /// Forcing amplitude per unit mass f [m/s²].
    pub fn force(&self) -> f64 {
        self.force
    }
    /// Linear natural frequency sqrt(g'(0)) [rad/s].
    pub fn wn(&self) -> f64 {
        self.wn
    }
    /// Damping ratio c / (2 wn) [-].
    pub fn zeta(&self) -> f64 {
        self.damping / (2.0 * self.wn)
    }
    /// The same oscillator with another forcing amplitude f [m/s²] (0: the free system of the
    /// backbone).
    pub fn with_force(&self, force: f64) -> Self
    where
        R: Clone,
    {
        Self {
            force,
            ..self.clone()
        }
    }
    /// The same oscillator without damping.
    pub fn undamped(&self) -> Self
    where
        R: Clone,
    {
        Self {
            damping: 0.0,
            ..self.clone()
        }
    }
}

impl Oscillator<crate::eom::Cubic> {
    /// The paper's Duffing oscillator x'' + 2 zeta wn x' + wn² x + eps x³ = f cos(W t) (W is
    /// not used: the curve runs over a range of W).
    pub fn from_duffing(d: &Duffing) -> Self {
        Self {
            restoring: d.restoring(),
            damping: d.damping(),
            force: d.force(),
            wn: d.wn(),
        }
    }
}

/// Which harmonics a harmonic-balance solution carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum Parity {
    /// Odd harmonics 1, 3, .., H only (H odd), no mean: exact for odd restoring forces whose
    /// response keeps the half-wave symmetry x(t + T/2) = -x(t).
    Odd,
    /// Every harmonic 0, 1, 2, .., H, with the mean a0.
    All,
}

/// The harmonics 0..=H or 1, 3, .., H of a truncated Fourier series and the layout of its
/// coefficient vector `[a0,] a_k, b_k, ..`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Basis {
    parity: Parity,
    max: usize,
    harmonics: Vec<usize>,
}

impl Basis {
    /// Odd harmonics 1, 3, .., `h`.
    ///
    /// ```
    /// use tlp_surge::response::Basis;
    /// let b = Basis::odd(5).unwrap();
    /// assert_eq!(b.harmonics(), &[1, 3, 5]);
    /// assert_eq!(b.len(), 6);
    /// assert!(Basis::odd(4).is_err());
    /// ```
    ///
    /// # Errors
    /// [`ResponseError::Invalid`] naming `harmonics` when `h` is even or 0.
    pub fn odd(h: usize) -> Result<Self, ResponseError> {
        if h == 0 || h % 2 == 0 || h > MAX_HARMONICS {
            return Err(InvalidParameter::new(
                "harmonics",
                h as f64,
                "an odd integer in [1, 99] (odd harmonics only)",
            )
            .into());
        }
        Ok(Self {
            parity: Parity::Odd,
            max: h,
            harmonics: (1..=h).step_by(2).collect(),
        })
    }
    /// Harmonics 0, 1, .., `h`.
    ///
    /// # Errors
    /// [`ResponseError::Invalid`] naming `harmonics` when `h` is 0.
    pub fn all(h: usize) -> Result<Self, ResponseError> {
        if h == 0 || h > MAX_HARMONICS {
            return Err(
                InvalidParameter::new("harmonics", h as f64, "an integer in [1, 99]").into(),
            );
        }
        Ok(Self {
            parity: Parity::All,
            max: h,
            harmonics: (0..=h).collect(),
        })
    }
    /// The basis of the same H and `parity`.
    ///
    /// # Errors
    /// As [`Basis::odd`] and [`Basis::all`].
    pub fn new(parity: Parity, h: usize) -> Result<Self, ResponseError> {
        match parity {
            Parity::Odd => Self::odd(h),
            Parity::All => Self::all(h),
        }
    }
    /// The parity.
    pub fn parity(&self) -> Parity {
        self.parity
    }
    /// The highest harmonic H.
    pub fn max_harmonic(&self) -> usize {
        self.max
    }
    /// The harmonics in coefficient order.
    pub fn harmonics(&self) -> &[usize] {
        &self.harmonics
    }
    /// Length of the coefficient vector.
    pub fn len(&self) -> usize {
        self.harmonics
            .iter()
            .map(|&k| if k == 0 { 1 } else { 2 })
            .sum()
    }
    /// Always false.
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Offset of the coefficients of the harmonic in `slot` (index into [`Basis::harmonics`]).
    pub fn offset(&self, slot: usize) -> usize {
        match self.parity {
            Parity::Odd => 2 * slot,
            Parity::All => {
                if slot == 0 {
                    0
                } else {
                    2 * slot - 1
                }
            }
        }
    }
    /// Offset of (a_k, b_k) of harmonic `k`, if the basis has it.
    pub fn offset_of(&self, k: usize) -> Option<usize> {
        self.harmonics
            .iter()
            .position(|&h| h == k)
            .map(|slot| self.offset(slot))
    }
    /// Copies `coeffs` of basis `from` into the layout of `self` (missing harmonics are zero,
    /// extra ones dropped).
    pub fn embed(&self, from: &Basis, coeffs: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.len()];
        for (slot, &k) in from.harmonics.iter().enumerate() {
            if let Some(o) = self.offset_of(k) {
                let i = from.offset(slot);
                out[o] = coeffs[i];
                if k != 0 {
                    out[o + 1] = coeffs[i + 1];
                }
            }
        }
        out
    }
    /// First-harmonic amplitude sqrt(a1² + b1²) [m].
    pub fn amp1(&self, coeffs: &[f64]) -> f64 {
        match self.offset_of(1) {
            Some(o) => coeffs[o].hypot(coeffs[o + 1]),
            None => 0.0,
        }
    }
}

/// Largest H accepted.
pub const MAX_HARMONICS: usize = 99;
