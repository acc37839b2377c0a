//! The frequency-response section of the paper report (`tlp-surge paper`): the paper's forced
//! case placed on its steady-state frequency-response curve (FRC), and the MIT/NREL 5-MW TLP's
//! FRC for the paper's cubic and the set-down tendon models side by side.
//!
//! The paper integrates its forced case (wn = 1 rad/s, eps = 0.5, f = 1 m/s², W = 2 rad/s) from
//! rest without damping, so its response mixes a free oscillation with the forced one and has no
//! steady state. With a small damping ratio ([`PAPER_ZETA`] = 0.02, a choice: the undamped
//! curve has no finite peak) the forced response has a curve, and [`paper_response`] says where
//! the paper's point lies on it: at W = 2 rad/s the curve has three periodic responses (a
//! stable non-resonant one, an unstable one and a stable resonant one), and the paper's
//! response, whose component at W has amplitude 0.348 m, is the non-resonant one.
//!
//! ```no_run
//! use tlp_surge::report::paper::paper_results;
//! use tlp_surge::report::paper_response::{paper_response, Branch};
//! let results = paper_results(|_| {}).unwrap();
//! let section = paper_response(&results.forced).unwrap();
//! assert_eq!(section.paper.point.branch, Branch::Lower);
//! assert!(section.paper.point.stable);
//! ```
//!
//! Every curve uses [`frequency_response`] with `--harmonics auto` (odd harmonics raised until
//! the amplitudes along the curve, at the folds and at the peaks change by less than
//! [`HARMONICS_TOL`] times max(1 m, peak) from H - 2), Hill stability with every point checked
//! against the Floquet multipliers of a DOP853 integration, Moore-Spence folds and the
//! backbone.

use super::paper::ForcedResults;
use crate::eom::{Duffing, DuffingParams, RestoringForce};
use crate::model::{ModelError, TendonModel};
use crate::response::continuation::{crossings, Corrector};
use crate::response::harmonic_balance::{max_abs, HarmonicBalance};
use crate::response::stability::Hill;
use crate::response::{
    amplitude_scale, frequency_response, Basis, ConvergenceRow, Fold, FrcConfig, FrequencyResponse,
    Harmonics, Oscillator, Peak, ResponseError,
};
use crate::samples;
use serde::Serialize;
use thiserror::Error;

/// Damping ratio added to the paper's forced case for its curve [-] (a choice; the paper has
/// none). Damping per unit mass c = 2 zeta wn = 0.04 1/s.
pub const PAPER_ZETA: f64 = 0.02;
/// Frequency range of the paper case's curve [rad/s]: from 0.5 wn to past the upper fold
/// (near 3.99 rad/s at zeta = 0.02).
pub const PAPER_RANGE: (f64, f64) = (0.5, 4.5);
/// Damping ratio of the MIT/NREL TLP's curves [-] (a choice: the case gives none, its
/// HydroDyn model has quadratic drag only).
pub const TLP_ZETA: f64 = 0.05;
/// Frequency range of the TLP's curves, in multiples of its linear surge frequency wn: from
/// 0.5 wn to past the cubic model's upper fold (near 2.12 wn).
pub const TLP_RANGE_WN: (f64, f64) = (0.5, 2.75);
/// Tolerance of the automatic choice of H (as `tlp-surge response --harmonics auto`), [m]
/// up to a peak of 1 m and relative to the peak above.
pub const HARMONICS_TOL: f64 = 1e-10;
/// Largest H tried.
pub const MAX_HARMONICS: usize = 41;
/// AFT oversampling of the non-polynomial (set-down) force, as in `tlp-surge response`.
pub const SETDOWN_OVERSAMPLING: usize = 4;

/// Errors of the section.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SectionError {
    /// A frequency-response computation failed.
    #[error("frequency response: {0}")]
    Response(#[from] ResponseError),
    /// The shipped platform case could not give a tendon model.
    #[error("platform model: {0}")]
    Model(#[from] ModelError),
    /// The curve does not reach the paper's forcing frequency.
    #[error("the curve has no response at W = {omega} rad/s")]
    NoResponseAt {
        /// Forcing frequency [rad/s].
        omega: f64,
    },
}

/// One step of the automatic choice of H.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HarmonicsStep {
    /// H.
    pub harmonics: usize,
    /// Largest change of the amplitudes from H - 2 [m]; `None` (left out of the JSON) when the
    /// two curves cannot be compared (their fold counts differ, or a point of one does not
    /// correct onto the other).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub change: Option<f64>,
}

fn steps(rows: &[ConvergenceRow]) -> Vec<HarmonicsStep> {
    rows.iter()
        .map(|r| HarmonicsStep {
            harmonics: r.harmonics,
            change: r.change.is_finite().then_some(r.change),
        })
        .collect()
}

/// Which of the responses at one frequency a solution is, by its first-harmonic amplitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum Branch {
    /// The only response at that frequency.
    Single,
    /// The smallest of three (non-resonant).
    Lower,
    /// The middle one of three.
    Middle,
    /// The largest of three (resonant).
    Upper,
    /// One of two, or of more than three (0-based rank by amplitude).
    Rank(usize),
}

impl Branch {
    /// The name in the report's text.
    pub fn describe(self) -> String {
        match self {
            Branch::Single => "the only branch".into(),
            Branch::Lower => "the lower (non-resonant) branch".into(),
            Branch::Middle => "the middle branch".into(),
            Branch::Upper => "the upper (resonant) branch".into(),
            Branch::Rank(k) => format!("branch {} by amplitude", k + 1),
        }
    }
}

/// A periodic response at a given frequency, solved on the curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    /// Which response.
    pub branch: Branch,
    /// Forcing frequency W [rad/s].
    pub omega: f64,
    /// First-harmonic amplitude [m].
    pub amp1: f64,
    /// Phase of the first harmonic against the forcing cos(W t) [rad], in (-pi, pi]: x ≈
    /// amp1 cos(W t - phase).
    pub phase: f64,
    /// max over t of |x(t)| [m].
    pub max_abs_x: f64,
    /// Both Hill multipliers have |mu| <= 1 + 1e-9.
    pub stable: bool,
    /// Hill multipliers [[re, im], [re, im]].
    pub multipliers: [[f64; 2]; 2],
    /// Fourier coefficients [m] (odd basis of the curve's H).
    #[serde(skip)]
    pub coeffs: Vec<f64>,
}

/// The paper's forced response placed on the damped curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PaperPoint {
    /// Forcing frequency [rad/s] (the paper's W = 2).
    pub omega: f64,
    /// The branch whose first-harmonic amplitude is nearest to the paper response's component
    /// at W ([`PaperPoint::dop853_amplitude`]).
    pub branch: Branch,
    /// Stability of that response (Hill).
    pub stable: bool,
    /// Its first-harmonic amplitude at zeta = [`PAPER_ZETA`] [m].
    pub hb_amplitude: f64,
    /// The same response without damping (Newton at fixed W from the damped one), the
    /// paper's system [m].
    pub hb_amplitude_undamped: f64,
    /// |R| = f / |alpha² - W²|, the amplitude of cos(W t) in the paper's HPM response
    /// x0 = R (cos W t - cos alpha t) (eqs 20, 25e), alpha the report's HPM root [m].
    pub hpm_r: f64,
    /// Amplitude at W of the HPM response's spectrum (accurate procedure, 1000 s) [m].
    pub hpm_spectral: f64,
    /// Amplitude at W of the converged (DOP853) response from rest, undamped, accurate
    /// procedure over 1000 s: the time-domain answer to the paper's case [m].
    pub dop853_amplitude: f64,
    /// The linear (eps = 0) steady state f / |wn² - W²| [m].
    pub linear: f64,
}

/// Half-width of the paper's-point zoom [rad/s].
pub const ZOOM_HALF_WIDTH: f64 = 0.04;
/// Frequencies of the zoom on each side of W.
const ZOOM_STEPS: usize = 40;

/// A point of the branch through the paper's point, damped and undamped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ZoomPoint {
    /// Forcing frequency [rad/s].
    pub omega: f64,
    /// First-harmonic amplitude at zeta = [`PAPER_ZETA`] [m].
    pub amp1: f64,
    /// First-harmonic amplitude without damping [m].
    pub amp1_undamped: f64,
}

/// The paper's forced case on its curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PaperFrc {
    /// Linear natural frequency wn [rad/s].
    pub wn: f64,
    /// Cubic coefficient eps [1/(m² s²)].
    pub eps: f64,
    /// Forcing amplitude f [m/s²].
    pub force: f64,
    /// Damping ratio zeta [-] (added: [`PAPER_ZETA`]).
    pub zeta: f64,
    /// Frequency range of the curve [rad/s].
    pub omega_range: (f64, f64),
    /// H chosen by the automatic convergence.
    pub harmonics: usize,
    /// The change table of the automatic H: [{harmonics, change [m]}].
    pub convergence: Vec<HarmonicsStep>,
    /// Folds in continuation order (the up-sweep's jump first).
    pub folds: Vec<Fold>,
    /// Peak of max|x|.
    pub peak: Peak,
    /// Peak of the first-harmonic amplitude.
    pub peak_amp1: Peak,
    /// Continuation points on the curve.
    pub points: usize,
    /// Unstable points on the curve.
    pub unstable_points: usize,
    /// Largest |mu_Hill - mu_Floquet| over the curve [-].
    pub max_floquet_difference: Option<f64>,
    /// Largest |W_HB - W_exact| / W_exact over the backbone [-].
    pub backbone_error: f64,
    /// Every periodic response at W = 2 rad/s, by increasing amplitude.
    pub at_paper_omega: Vec<BranchPoint>,
    /// The paper's response on the curve.
    pub point: PaperPoint,
    /// The report's numbers it was compared with.
    pub reference: PaperReference,
    /// The branch through the paper's point over W ± [`ZOOM_HALF_WIDTH`], damped and
    /// undamped, by Newton at fixed W stepping out from W (increasing W).
    pub zoom: Vec<ZoomPoint>,
    /// The whole analysis (curve, backbone), for the figures and tables.
    #[serde(skip)]
    pub frc: FrequencyResponse,
}

/// One tendon model's curve of the TLP.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TlpFrc {
    /// Tendon model name ("paper" or "setdown").
    pub model: &'static str,
    /// H chosen by the automatic convergence.
    pub harmonics: usize,
    /// The change table of the automatic H.
    pub convergence: Vec<HarmonicsStep>,
    /// AFT samples per period.
    pub samples_per_period: usize,
    /// Folds (in continuation order).
    pub folds: Vec<Fold>,
    /// Peak of max|x| [m] at [rad/s].
    pub peak: Peak,
    /// Peak of the first-harmonic amplitude.
    pub peak_amp1: Peak,
    /// Peak frequency relative to wn, W_peak / wn - 1 [-]: how far the curve bends.
    pub peak_shift: f64,
    /// Continuation points.
    pub points: usize,
    /// Unstable points.
    pub unstable_points: usize,
    /// Largest |mu_Hill - mu_Floquet| over the curve [-].
    pub max_floquet_difference: Option<f64>,
    /// Largest |W_HB - W_exact| / W_exact over the backbone [-].
    pub backbone_error: f64,
    /// The whole analysis, for the figures and tables.
    #[serde(skip)]
    pub frc: FrequencyResponse,
}

/// The MIT/NREL TLP's curves for two tendon models.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TlpFrcs {
    /// The case's name.
    pub name: String,
    /// Mass (hull + added) [kg].
    pub mass_kg: f64,
    /// Linear surge frequency wn [rad/s] (the same for both models).
    pub wn: f64,
    /// Damping ratio [-] (a choice: [`TLP_ZETA`]).
    pub zeta: f64,
    /// Wave force amplitude F [N] (the case's `[wave] force_n`).
    pub force_n: f64,
    /// Frequency range [rad/s].
    pub omega_range: (f64, f64),
    /// The cubic (paper) model and the set-down model, in that order.
    pub models: Vec<TlpFrc>,
    /// Ratio of the set-down peak shift to the cubic's, (W_peak / wn - 1) set-down over cubic [-].
    pub shift_ratio: f64,
    /// Ratio of the peak max|x|, set-down over cubic [-].
    pub amplitude_ratio: f64,
}

/// The whole section.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponseSection {
    /// The paper's forced case with damping.
    pub paper: PaperFrc,
    /// The MIT/NREL 5-MW TLP.
    pub tlp: TlpFrcs,
}

fn auto_config(w0: f64, w1: f64, oversampling: usize) -> FrcConfig {
    let mut c = FrcConfig::new(w0, w1);
    c.harmonics = Harmonics::Auto {
        tol: HARMONICS_TOL,
        max: MAX_HARMONICS,
    };
    c.oversampling = oversampling;
    c
}

fn backbone_error(frc: &FrequencyResponse) -> f64 {
    frc.backbone
        .iter()
        .map(|b| ((b.omega - b.omega_exact) / b.omega_exact).abs())
        .fold(0.0, f64::max)
}

/// Every periodic response of `frc`'s curve at W = `omega` [rad/s], solved by Newton at fixed
/// W from the curve's points around each crossing, by increasing first-harmonic amplitude,
/// with its Hill stability.
///
/// # Errors
/// [`ResponseError::NoConvergence`] when a crossing does not converge or the QR iteration of
/// Hill's method fails.
pub fn responses_at<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    frc: &FrequencyResponse,
    oversampling: usize,
    omega: f64,
) -> Result<Vec<BranchPoint>, ResponseError> {
    let basis = Basis::new(frc.parity, frc.harmonics)?;
    let mut hb = HarmonicBalance::new(osc, basis.clone(), oversampling);
    let mut hill = Hill::new(osc, frc.harmonics, oversampling)?;
    let xs = amplitude_scale(osc);
    let mut found: Vec<Vec<f64>> = Vec::new();
    {
        let mut corr = Corrector::new(&mut hb, xs, osc.wn());
        for (_, mut x) in crossings(&frc.curve, omega, |p| (p.omega, &p.coeffs)) {
            corr.solve_fixed(&mut x, omega, 1e-13, 40)?;
            let amp = basis.amp1(&x);
            // a crossing at a curve point is found from both of its segments
            if found
                .iter()
                .all(|y| (basis.amp1(y) - amp).abs() > 1e-8 * amp.max(xs))
            {
                found.push(x);
            }
        }
    }
    found.sort_by(|p, q| basis.amp1(p).total_cmp(&basis.amp1(q)));
    let n = found.len();
    let o1 = basis.offset_of(1).unwrap_or(0);
    found
        .into_iter()
        .enumerate()
        .map(|(k, c)| {
            let m = hill.multipliers(&basis, &c, omega)?;
            let branch = match (n, k) {
                (1, _) => Branch::Single,
                (3, 0) => Branch::Lower,
                (3, 1) => Branch::Middle,
                (3, 2) => Branch::Upper,
                (_, k) => Branch::Rank(k),
            };
            Ok(BranchPoint {
                branch,
                omega,
                amp1: basis.amp1(&c),
                phase: c[o1 + 1].atan2(c[o1]),
                max_abs_x: max_abs(&basis, &c).0,
                stable: m.is_stable(),
                multipliers: [
                    [m.multipliers[0].0, m.multipliers[0].1],
                    [m.multipliers[1].0, m.multipliers[1].1],
                ],
                coeffs: c,
            })
        })
        .collect()
}

/// The branch through the solutions `damped` (of `osc`) and `undamped` (of `osc` without
/// damping) at W = `omega`, over omega ± [`ZOOM_HALF_WIDTH`].
fn zoom(
    osc: &Oscillator<crate::eom::Cubic>,
    basis: &Basis,
    damped: &[f64],
    undamped: &[f64],
    omega: f64,
) -> Result<Vec<ZoomPoint>, ResponseError> {
    let und = osc.undamped();
    let xs = amplitude_scale(osc);
    let mut hb = HarmonicBalance::new(osc, basis.clone(), 1);
    let mut hb0 = HarmonicBalance::new(&und, basis.clone(), 1);
    let mut out = Vec::with_capacity(2 * ZOOM_STEPS + 1);
    for dir in [-1.0, 1.0] {
        let (mut c, mut c0) = (damped.to_vec(), undamped.to_vec());
        let start = if dir < 0.0 { 1 } else { 0 };
        for k in start..=ZOOM_STEPS {
            let w = omega + dir * ZOOM_HALF_WIDTH * k as f64 / ZOOM_STEPS as f64;
            Corrector::new(&mut hb, xs, osc.wn()).solve_fixed(&mut c, w, 1e-13, 40)?;
            Corrector::new(&mut hb0, xs, osc.wn()).solve_fixed(&mut c0, w, 1e-13, 40)?;
            out.push(ZoomPoint {
                omega: w,
                amp1: basis.amp1(&c),
                amp1_undamped: basis.amp1(&c0),
            });
        }
    }
    out.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    Ok(out)
}

/// The paper's forced case with damping [`PAPER_ZETA`], as a [`Duffing`].
pub fn paper_damped() -> Duffing {
    let p = samples::paper_forced();
    Duffing::new(DuffingParams::forced(p.wn(), p.eps(), p.force(), p.omega()).with_zeta(PAPER_ZETA))
        .expect("valid canonical parameters")
}

/// What the rest of the report computed for the paper's (undamped, from rest) forced case, to
/// compare with the curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperReference {
    /// The HPM frequency alpha (root of eq 29a continued from wn) [rad/s].
    pub hpm_alpha: f64,
    /// Amplitude at W of the HPM response's spectrum [m].
    pub hpm_spectral: f64,
    /// Amplitude at W of the converged (DOP853) response's spectrum [m].
    pub dop853_amplitude: f64,
}

impl PaperReference {
    /// From the report's forced results: alpha, and the displacement peaks nearest W of the
    /// HPM and DOP853 responses by the accurate procedure (1000 s, Hann, refined).
    pub fn from_forced(forced: &ForcedResults) -> Self {
        let w = forced.excitation;
        let amplitude_at = |method: super::Solver| {
            forced
                .peaks
                .iter()
                .find(|p| p.method == method)
                .and_then(|p| {
                    p.accurate[0]
                        .iter()
                        .min_by(|a, b| (a.frequency - w).abs().total_cmp(&(b.frequency - w).abs()))
                })
                .map_or(f64::NAN, |p| p.amplitude)
        };
        Self {
            hpm_alpha: forced.hpm_alpha,
            hpm_spectral: amplitude_at(super::Solver::Hpm),
            dop853_amplitude: amplitude_at(super::Solver::Dop853),
        }
    }
}

/// The paper case's curve and the paper's point on it: the response at W whose first-harmonic
/// amplitude is nearest `reference.dop853_amplitude`.
///
/// # Errors
/// [`SectionError::Response`] as [`frequency_response`] and [`responses_at`];
/// [`SectionError::NoResponseAt`] when the curve does not cross W.
pub fn paper_frc(reference: &PaperReference) -> Result<PaperFrc, SectionError> {
    let d = paper_damped();
    let osc = Oscillator::from_duffing(&d);
    let frc = frequency_response(&osc, &auto_config(PAPER_RANGE.0, PAPER_RANGE.1, 1))?;
    let w = d.omega();
    let at = responses_at(&osc, &frc, 1, w)?;
    let PaperReference {
        hpm_alpha: alpha,
        hpm_spectral,
        dop853_amplitude,
    } = *reference;
    let on = at
        .iter()
        .min_by(|a, b| {
            (a.amp1 - dop853_amplitude)
                .abs()
                .total_cmp(&(b.amp1 - dop853_amplitude).abs())
        })
        .ok_or(SectionError::NoResponseAt { omega: w })?;
    // the same orbit without damping: the paper's system
    let undamped = osc.undamped();
    let basis = Basis::new(frc.parity, frc.harmonics)?;
    let mut hb = HarmonicBalance::new(&undamped, basis.clone(), 1);
    let mut c0 = on.coeffs.clone();
    Corrector::new(&mut hb, amplitude_scale(&osc), d.wn()).solve_fixed(&mut c0, w, 1e-13, 40)?;
    let zoom = zoom(&osc, &basis, &on.coeffs, &c0, w)?;
    let point = PaperPoint {
        omega: w,
        branch: on.branch,
        stable: on.stable,
        hb_amplitude: on.amp1,
        hb_amplitude_undamped: basis.amp1(&c0),
        hpm_r: d.force().abs() / (alpha * alpha - w * w).abs(),
        hpm_spectral,
        dop853_amplitude,
        linear: d.force().abs() / (d.wn() * d.wn() - w * w).abs(),
    };
    Ok(PaperFrc {
        wn: d.wn(),
        eps: d.eps(),
        force: d.force(),
        zeta: PAPER_ZETA,
        omega_range: PAPER_RANGE,
        harmonics: frc.harmonics,
        convergence: steps(&frc.convergence),
        folds: frc.folds.clone(),
        peak: frc.peak,
        peak_amp1: frc.peak_amp1,
        points: frc.curve.len(),
        unstable_points: frc.curve.iter().filter(|p| !p.stable).count(),
        max_floquet_difference: frc.max_floquet_difference,
        backbone_error: backbone_error(&frc),
        at_paper_omega: at,
        point,
        reference: *reference,
        zoom,
        frc,
    })
}

/// The MIT/NREL TLP's curves ([`samples::mit_nrel_case`]) for the cubic (paper) and set-down
/// tendon models, with the case's wave force and the damping ratio [`TLP_ZETA`].
///
/// # Errors
/// As [`frequency_response`]; [`SectionError::Model`] if the case lacks a model's data.
pub fn tlp_frcs() -> Result<TlpFrcs, SectionError> {
    let case = samples::mit_nrel_case();
    let p = case.platform();
    let m = p.mass_kg();
    let force_n = p.wave().map_or(0.0, |w| w.force_n());
    let wn = p.natural_frequency_rad_s();
    let range = (TLP_RANGE_WN.0 * wn, TLP_RANGE_WN.1 * wn);
    let mut models = Vec::new();
    for model in [TendonModel::Paper, TendonModel::SetDown] {
        let g = p.restoring(model)?;
        let wn_model = g.tangent(0.0).sqrt();
        let osc = Oscillator::new(g, 2.0 * TLP_ZETA * wn_model, force_n / m)?;
        let os = if model == TendonModel::Paper {
            1
        } else {
            SETDOWN_OVERSAMPLING
        };
        let frc = frequency_response(&osc, &auto_config(range.0, range.1, os))?;
        models.push(TlpFrc {
            model: model.name(),
            harmonics: frc.harmonics,
            convergence: steps(&frc.convergence),
            samples_per_period: frc.samples_per_period,
            folds: frc.folds.clone(),
            peak: frc.peak,
            peak_amp1: frc.peak_amp1,
            peak_shift: frc.peak.omega / wn_model - 1.0,
            points: frc.curve.len(),
            unstable_points: frc.curve.iter().filter(|q| !q.stable).count(),
            max_floquet_difference: frc.max_floquet_difference,
            backbone_error: backbone_error(&frc),
            frc,
        });
    }
    let (cubic, setdown) = (&models[0], &models[1]);
    Ok(TlpFrcs {
        name: case.name().unwrap_or("MIT/NREL 5-MW TLP").to_string(),
        mass_kg: m,
        wn,
        zeta: TLP_ZETA,
        force_n,
        omega_range: range,
        shift_ratio: setdown.peak_shift / cubic.peak_shift,
        amplitude_ratio: setdown.peak.max_abs_x / cubic.peak.max_abs_x,
        models,
    })
}

/// The whole section: [`paper_frc`] and [`tlp_frcs`].
///
/// # Errors
/// As those two.
pub fn paper_response(forced: &ForcedResults) -> Result<ResponseSection, SectionError> {
    Ok(ResponseSection {
        paper: paper_frc(&PaperReference::from_forced(forced))?,
        tlp: tlp_frcs()?,
    })
}
