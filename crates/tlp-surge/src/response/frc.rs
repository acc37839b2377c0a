//! The driver: one frequency-response analysis with its curve, stability, folds, peak, backbone
//! and the convergence in H.

use super::backbone::{free_frequency, hb_backbone_prefix, BackbonePoint};
use super::continuation::{continue_curve, crossings, ContinuationConfig, Corrector, Curve};
use super::folds::{fold_brackets, moore_spence, peak_with, PeakOf};
use super::harmonic_balance::{max_abs, series_at, HarmonicBalance};
use super::stability::{floquet, Hill, HillMethod, Multipliers};
use super::{Basis, Oscillator, Parity, ResponseError};
use crate::eom::RestoringForce;
use crate::validate::{finite, positive, InvalidParameter};
use serde::Serialize;

/// How many harmonics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum Harmonics {
    /// A fixed H.
    Fixed(usize),
    /// Raise H (by 2 in the odd basis, by 1 in the full one) from 1 until the amplitudes at the
    /// folds, the peak and along the curve change by at most `tol` max(1, peak max|x|) [m] from
    /// the previous H; at most `max` harmonics.
    Auto {
        /// Tolerance [m] (absolute up to a peak of 1 m, relative to the peak above).
        tol: f64,
        /// Largest H tried.
        max: usize,
    },
}

/// Configuration of [`frequency_response`]. [`FrcConfig::new`] sets the defaults: odd
/// harmonics, H = 13, oversampling 1 (exact AFT for the cubic), the default continuation, 60
/// backbone points, Floquet check on, Hill's method [`HillMethod::Newton`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrcConfig {
    /// Start frequency W0 [rad/s].
    pub omega0: f64,
    /// End frequency W1 [rad/s].
    pub omega1: f64,
    /// Number of harmonics H, fixed or automatic.
    pub harmonics: Harmonics,
    /// Odd harmonics only, or all.
    pub parity: Parity,
    /// AFT oversampling factor (N = oversampling * next_pow2(max(4H + 1, 16))).
    pub oversampling: usize,
    /// The continuation parameters.
    pub continuation: ContinuationConfig,
    /// Backbone points (0: no backbone).
    pub backbone_points: usize,
    /// Check every point's Hill multipliers against the Floquet integration.
    pub floquet_check: bool,
    /// How Hill's method computes the multipliers (see [`HillMethod`]).
    pub hill: HillMethod,
}

impl FrcConfig {
    /// The defaults over [W0, W1] [rad/s].
    pub fn new(omega0: f64, omega1: f64) -> Self {
        Self {
            omega0,
            omega1,
            harmonics: Harmonics::Fixed(13),
            parity: Parity::Odd,
            oversampling: 1,
            continuation: ContinuationConfig::default(),
            backbone_points: 60,
            floquet_check: true,
            hill: HillMethod::Newton,
        }
    }

    /// Checks the frequencies, H and the tolerance.
    ///
    /// # Errors
    /// [`ResponseError::Invalid`] naming `from` (W0 finite > 0), `to` (W1 finite > W0),
    /// `harmonics`, `tol`, `oversampling` (1 to 64), `backbone_points` (at most 10^5) or a
    /// continuation parameter (`min_step` > 0, `min_step` <= `initial_step` <= `max_step`,
    /// `max_angle` in (0, pi], `max_steps` >= 1, `newton_tol` > 0, `max_newton` >= 1).
    pub fn validate(&self) -> Result<(), ResponseError> {
        positive("from", self.omega0, "a finite number > 0 rad/s")?;
        finite("to", self.omega1)?;
        if self.omega1 <= self.omega0 {
            return Err(InvalidParameter::new(
                "to",
                self.omega1,
                "a finite number > --omega-from (W1 > W0), rad/s",
            )
            .into());
        }
        match self.harmonics {
            Harmonics::Fixed(h) => {
                Basis::new(self.parity, h)?;
            }
            Harmonics::Auto { tol, max } => {
                positive("tol", tol, "a finite number > 0 (m)")?;
                Basis::new(self.parity, max)?;
            }
        }
        if !(1..=64).contains(&self.oversampling) {
            return Err(InvalidParameter::new(
                "oversampling",
                self.oversampling as f64,
                "an integer in [1, 64]",
            )
            .into());
        }
        if self.backbone_points > 100_000 {
            return Err(InvalidParameter::new(
                "backbone_points",
                self.backbone_points as f64,
                "an integer in [0, 100000]",
            )
            .into());
        }
        let c = &self.continuation;
        positive(
            "min_step",
            c.min_step,
            "a finite number > 0 (scaled arclength)",
        )?;
        if !(c.max_step.is_finite() && c.max_step >= c.min_step) {
            return Err(InvalidParameter::new(
                "max_step",
                c.max_step,
                "a finite number >= min_step (scaled arclength)",
            )
            .into());
        }
        if !(c.initial_step >= c.min_step && c.initial_step <= c.max_step) {
            return Err(InvalidParameter::new(
                "initial_step",
                c.initial_step,
                "in [min_step, max_step] (scaled arclength)",
            )
            .into());
        }
        if !(c.max_angle > 0.0 && c.max_angle <= std::f64::consts::PI) {
            return Err(InvalidParameter::new("max_angle", c.max_angle, "in (0, pi] rad").into());
        }
        if c.max_steps == 0 {
            return Err(InvalidParameter::new("max_steps", 0.0, "an integer >= 1").into());
        }
        positive("newton_tol", c.newton_tol, "a finite number > 0 (scaled)")?;
        if c.max_newton == 0 {
            return Err(InvalidParameter::new("max_newton", 0.0, "an integer >= 1").into());
        }
        Ok(())
    }
}

/// A point of the curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvePoint {
    /// Forcing frequency W [rad/s].
    pub omega: f64,
    /// First-harmonic amplitude sqrt(a1² + b1²) [m].
    pub amp1: f64,
    /// max over t of |x(t)| [m].
    pub max_abs_x: f64,
    /// Both |mu| <= 1 + 1e-9.
    pub stable: bool,
    /// Floquet multipliers by Hill's method, [[re, im], [re, im]], largest modulus first.
    pub multipliers: [[f64; 2]; 2],
    /// The orbit's displacement at t = 0 (phase of the forcing cos(W t)) [m].
    pub x0: f64,
    /// The orbit's velocity at t = 0 [m/s].
    pub v0: f64,
    /// Largest |mu_Hill - mu_Floquet| over the two multipliers, when checked.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub floquet_difference: Option<f64>,
    /// Fourier coefficients [m] (layout of the basis).
    #[serde(skip)]
    pub coeffs: Vec<f64>,
}

/// Where the response lands after a jump at a fold.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JumpTarget {
    /// First-harmonic amplitude on the landing branch [m].
    pub amp1: f64,
    /// max|x| on the landing branch [m].
    pub max_abs_x: f64,
}

/// A fold (turning point in W).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fold {
    /// Fold frequency [rad/s].
    pub omega: f64,
    /// First-harmonic amplitude [m].
    pub amp1: f64,
    /// max|x| [m].
    pub max_abs_x: f64,
    /// The sweep direction that jumps here: "up" at a local maximum of W along the curve,
    /// "down" at a local minimum.
    pub sweep: &'static str,
    /// Hill multipliers at the fold (one is 1).
    pub multipliers: [[f64; 2]; 2],
    /// The stable response at the same W the motion jumps to, when the curve has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jump_to: Option<JumpTarget>,
    /// Fourier coefficients [m].
    #[serde(skip)]
    pub coeffs: Vec<f64>,
}

/// The peak of the curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Frequency of the maximum [rad/s].
    pub omega: f64,
    /// max|x| there [m].
    pub max_abs_x: f64,
    /// First-harmonic amplitude there [m].
    pub amp1: f64,
}

/// One row of the convergence table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ConvergenceRow {
    /// H.
    pub harmonics: usize,
    /// Largest change from the previous H [m]: at the folds, the peaks and along the curve
    /// when the two curves are comparable, else at the peaks only.
    pub change: f64,
    /// False when the curves at H and the previous H cannot be compared point by point (they
    /// have different numbers of folds, or a point of one does not correct onto the other): H
    /// is then not converged, whatever `change` is.
    pub comparable: bool,
}

/// The result of [`frequency_response`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyResponse {
    /// H used.
    pub harmonics: usize,
    /// Odd or all harmonics.
    pub parity: Parity,
    /// AFT samples per period.
    pub samples_per_period: usize,
    /// Convergence table (automatic H only).
    pub convergence: Vec<ConvergenceRow>,
    /// Continuation points in order from W0.
    pub curve: Vec<CurvePoint>,
    /// Folds in continuation order.
    pub folds: Vec<Fold>,
    /// Peak of max|x|.
    pub peak: Peak,
    /// Peak of the first-harmonic amplitude.
    pub peak_amp1: Peak,
    /// Backbone from small amplitude to 1.2 times the peak max|x|.
    pub backbone: Vec<BackbonePoint>,
    /// Largest Hill-Floquet multiplier difference over the curve (when checked).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_floquet_difference: Option<f64>,
    /// Continuation statistics.
    pub stats: super::continuation::ContStats,
    /// Amplitude scale of the continuation [m].
    pub x_scale: f64,
}

/// x(0) and x'(0) of a series at W.
fn initial_state(basis: &Basis, coeffs: &[f64], omega: f64) -> (f64, f64) {
    let (x, d1, _) = series_at(basis, coeffs, 0.0);
    (x, omega * d1)
}

fn mult_array(m: &Multipliers) -> [[f64; 2]; 2] {
    [
        [m.multipliers[0].0, m.multipliers[0].1],
        [m.multipliers[1].0, m.multipliers[1].1],
    ]
}

/// The amplitude scale of the continuation [m]: the linear resonance amplitude f / (c wn),
/// kept within [f / wn², 100 f / wn²].
pub fn amplitude_scale<R: RestoringForce>(osc: &Oscillator<R>) -> f64 {
    let st = osc.force.abs() / (osc.wn * osc.wn);
    let res = if osc.damping > 0.0 {
        osc.force.abs() / (osc.damping * osc.wn)
    } else {
        f64::INFINITY
    };
    res.clamp(st, 100.0 * st).max(f64::MIN_POSITIVE)
}

/// The curve, folds and peaks at one H (no stability, no backbone).
struct Core {
    basis: Basis,
    curve: Curve,
    folds: Vec<(usize, super::folds::FoldSolution)>,
    peak: (f64, Vec<f64>),
    peak_amp1: (f64, Vec<f64>),
    /// [`max_abs`] of every curve point.
    max_abs: Vec<(f64, f64)>,
}

fn core<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    basis: &Basis,
    config: &FrcConfig,
) -> Result<Core, ResponseError> {
    let xs = amplitude_scale(osc);
    let mut hb = HarmonicBalance::new(osc, basis.clone(), config.oversampling);
    let curve = continue_curve(
        &mut hb,
        config.omega0,
        config.omega1,
        xs,
        &config.continuation,
    )?;
    let mut folds = Vec::new();
    for i in fold_brackets(&curve) {
        let n = basis.len();
        let (a, b) = (&curve.points[i], &curve.points[i + 1]);
        let start = if a.tangent[n].abs() <= b.tangent[n].abs() {
            a
        } else {
            b
        };
        folds.push((i, moore_spence(&mut hb, start, xs)?));
    }
    let mut corr = Corrector::new(&mut hb, curve.x_scale, curve.w_scale);
    let maxima: Vec<(f64, f64)> = curve
        .points
        .iter()
        .map(|p| max_abs(basis, &p.coeffs))
        .collect();
    let pk = peak_with(&mut corr, &curve, PeakOf::MaxAbsX, Some(&maxima))?;
    let pk1 = peak_with(&mut corr, &curve, PeakOf::Amp1, Some(&maxima))?;
    Ok(Core {
        basis: basis.clone(),
        curve,
        folds,
        peak: pk,
        peak_amp1: pk1,
        max_abs: maxima,
    })
}

/// Largest change in amp1 and max|x| from `coarse` to `fine`: at the folds, the peaks, and at
/// every point of the fine curve corrected onto the coarse one (on the plane normal to the fine
/// tangent). Infinite when the fold counts differ or a correction fails.
fn change<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    coarse: &Core,
    fine: &Core,
    config: &FrcConfig,
) -> f64 {
    let (bc, bf) = (&coarse.basis, &fine.basis);
    if coarse.folds.len() != fine.folds.len() {
        return f64::INFINITY;
    }
    let amps = |b: &Basis, c: &[f64]| (b.amp1(c), max_abs(b, c).0);
    let mut worst = 0.0f64;
    let mut cmp = |a: (f64, f64), b: (f64, f64)| {
        worst = worst.max((a.0 - b.0).abs()).max((a.1 - b.1).abs());
    };
    for ((_, a), (_, b)) in coarse.folds.iter().zip(&fine.folds) {
        cmp(amps(bc, &a.coeffs), amps(bf, &b.coeffs));
    }
    cmp(amps(bc, &coarse.peak.1), amps(bf, &fine.peak.1));
    cmp(amps(bc, &coarse.peak_amp1.1), amps(bf, &fine.peak_amp1.1));
    let mut hb = HarmonicBalance::new(osc, bc.clone(), config.oversampling);
    let (xs, ws) = (fine.curve.x_scale, fine.curve.w_scale);
    let mut corr = Corrector::new(&mut hb, xs, ws);
    let nc = bc.len();
    for p in &fine.curve.points {
        let xc = bc.embed(bf, &p.coeffs);
        // tangent restricted to the coarse harmonics (plus W), renormalised
        let mut tf = p.tangent[..p.coeffs.len()].to_vec();
        tf.push(p.tangent[p.coeffs.len()]);
        let mut t = bc.embed(bf, &tf[..p.coeffs.len()]);
        t.push(tf[p.coeffs.len()]);
        let nrm = t.iter().map(|v| v * v).sum::<f64>().sqrt();
        t.iter_mut().for_each(|v| *v /= nrm);
        let mut y: Vec<f64> = xc.iter().map(|v| v / xs).collect();
        y.push(p.omega / ws);
        if corr.correct(&mut y, &t, 1e-13, 20).is_none() {
            return f64::INFINITY;
        }
        let c: Vec<f64> = y[..nc].iter().map(|v| v * xs).collect();
        cmp(amps(bc, &c), amps(bf, &p.coeffs));
    }
    worst
}

/// Largest change in amp1 and max|x| at the two peaks from `coarse` to `fine` [m] (what is
/// left to compare when the curves are not comparable point by point).
fn peak_change(coarse: &Core, fine: &Core) -> f64 {
    let amps = |b: &Basis, c: &[f64]| (b.amp1(c), max_abs(b, c).0);
    let (bc, bf) = (&coarse.basis, &fine.basis);
    let mut worst = 0.0f64;
    for (a, b) in [
        (amps(bc, &coarse.peak.1), amps(bf, &fine.peak.1)),
        (amps(bc, &coarse.peak_amp1.1), amps(bf, &fine.peak_amp1.1)),
    ] {
        worst = worst.max((a.0 - b.0).abs()).max((a.1 - b.1).abs());
    }
    worst
}

/// The frequency-response curve of `osc` over [W0, W1] with stability, folds, peaks and the
/// backbone.
///
/// ```
/// use tlp_surge::eom::{Duffing, DuffingParams};
/// use tlp_surge::response::{frequency_response, FrcConfig, Oscillator};
/// use tlp_surge::response::classical::SingleHarmonic;
/// let d = Duffing::new(DuffingParams::forced(1.0, 0.5, 1.0, 2.0).with_zeta(0.05)).unwrap();
/// let osc = Oscillator::from_duffing(&d);
/// let mut config = FrcConfig::new(0.5, 3.0);
/// config.harmonics = tlp_surge::response::Harmonics::Fixed(1);
/// config.backbone_points = 0;
/// let frc = frequency_response(&osc, &config).unwrap();
/// let exact = SingleHarmonic { wn: 1.0, eps: 0.5, damping: 0.1, force: 1.0 }.folds();
/// assert_eq!(frc.folds.len(), 2);
/// assert!((frc.folds[0].omega - exact[1].omega).abs() < 1e-10); // the upper fold comes first
/// # Ok::<(), tlp_surge::response::ResponseError>(())
/// ```
///
/// # Errors
/// [`ResponseError::Invalid`] for an invalid configuration; the continuation's errors;
/// [`ResponseError::HarmonicsNotConverged`] when automatic H does not converge.
pub fn frequency_response<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    config: &FrcConfig,
) -> Result<FrequencyResponse, ResponseError> {
    config.validate()?;
    super::check_frequency_range(osc.wn, config.omega0, config.omega1)?;
    if osc.force == 0.0 {
        return Err(
            InvalidParameter::new("force", 0.0, "non-zero for a frequency-response curve").into(),
        );
    }
    let mut convergence = Vec::new();
    let c = match config.harmonics {
        Harmonics::Fixed(h) => core(osc, &Basis::new(config.parity, h)?, config)?,
        Harmonics::Auto { tol, max } => {
            let step = if config.parity == Parity::Odd { 2 } else { 1 };
            let mut prev = core(osc, &Basis::new(config.parity, 1)?, config)?;
            let mut h = 1;
            loop {
                h += step;
                if h > max {
                    let last = convergence
                        .last()
                        .map_or(f64::INFINITY, |r: &ConvergenceRow| r.change);
                    return Err(ResponseError::HarmonicsNotConverged {
                        harmonics: h - step,
                        change: last,
                        tol,
                    });
                }
                let next = core(osc, &Basis::new(config.parity, h)?, config)?;
                let ch = change(osc, &prev, &next, config);
                let comparable = ch.is_finite();
                convergence.push(ConvergenceRow {
                    harmonics: h,
                    change: if comparable {
                        ch
                    } else {
                        peak_change(&prev, &next)
                    },
                    comparable,
                });
                let peak = max_abs(&next.basis, &next.peak.1).0;
                prev = next;
                if comparable && ch <= tol * peak.max(1.0) {
                    break;
                }
            }
            prev
        }
    };
    let basis = c.basis.clone();
    let h = basis.max_harmonic();
    let mut hill = Hill::new(osc, h, config.oversampling)?.with_method(config.hill);
    let mut curve = Vec::with_capacity(c.curve.points.len());
    let mut max_diff: Option<f64> = None;
    let mut stabilities = Vec::with_capacity(c.curve.points.len());
    for (p, &(max_abs_x, _)) in c.curve.points.iter().zip(&c.max_abs) {
        let m = hill.multipliers(&basis, &p.coeffs, p.omega)?;
        let floquet_difference = if config.floquet_check {
            let f = floquet(osc, &basis, &p.coeffs, p.omega)?;
            let d = multiplier_distance(&m, &f);
            max_diff = Some(max_diff.map_or(d, |v: f64| v.max(d)));
            Some(d)
        } else {
            None
        };
        let (x0, v0) = initial_state(&basis, &p.coeffs, p.omega);
        stabilities.push(m.is_stable());
        curve.push(CurvePoint {
            omega: p.omega,
            amp1: basis.amp1(&p.coeffs),
            max_abs_x,
            stable: m.is_stable(),
            multipliers: mult_array(&m),
            x0,
            v0,
            floquet_difference,
            coeffs: p.coeffs.clone(),
        });
    }
    let n = basis.len();
    let mut folds = Vec::new();
    let mut hb = HarmonicBalance::new(osc, basis.clone(), config.oversampling);
    for (i, f) in &c.folds {
        let m = hill.multipliers(&basis, &f.coeffs, f.omega)?;
        let sweep = if c.curve.points[*i].tangent[n] > 0.0 {
            "up"
        } else {
            "down"
        };
        let jump_to = jump_target(&mut hb, &mut hill, &c.curve, *i, f.omega, c.curve.x_scale)?;
        folds.push(Fold {
            omega: f.omega,
            amp1: basis.amp1(&f.coeffs),
            max_abs_x: max_abs(&basis, &f.coeffs).0,
            sweep,
            multipliers: mult_array(&m),
            jump_to,
            coeffs: f.coeffs.clone(),
        });
    }
    let mk_peak = |(w, coeffs): &(f64, Vec<f64>)| Peak {
        omega: *w,
        max_abs_x: max_abs(&basis, coeffs).0,
        amp1: basis.amp1(coeffs),
    };
    let peak = mk_peak(&c.peak);
    let peak_amp1 = mk_peak(&c.peak_amp1);
    let backbone = if config.backbone_points > 0 {
        backbone(osc, h.max(1) | 1, config, 1.2 * peak.max_abs_x)?
    } else {
        Vec::new()
    };
    Ok(FrequencyResponse {
        harmonics: h,
        parity: config.parity,
        samples_per_period: hb.samples_per_period(),
        convergence,
        curve,
        folds,
        peak,
        peak_amp1,
        backbone,
        max_floquet_difference: max_diff,
        stats: c.curve.stats,
        x_scale: c.curve.x_scale,
    })
}

/// The backbone at `config.backbone_points` amplitudes from amax / points to `amax` [m], up
/// to the largest amplitude with a free oscillation (a softening force's backbone stops below
/// its escape amplitude, where the secant stiffness g(A) / A falls to 1 % of g'(0)).
///
/// # Errors
/// As [`hb_backbone_prefix`].
pub fn backbone<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    h: usize,
    config: &FrcConfig,
    amax: f64,
) -> Result<Vec<BackbonePoint>, ResponseError> {
    let np = config.backbone_points;
    // A softening force has free oscillations only below its escape amplitude (where the
    // potential stops rising): the backbone stops at the first amplitude A whose secant
    // stiffness g(x) / x falls below 1 % of g'(0) somewhere on (0, A] (0.995 times the escape
    // amplitude of a softening cubic: the period grows without bound at the separatrix), or
    // without an exact free period, or where HB fails.
    let g = &osc.restoring;
    let k0 = g.tangent(0.0);
    let oscillates = |a: f64| {
        (1..=64).all(|j| {
            let x = a * j as f64 / 64.0;
            g.restoring(x) / x > 0.01 * k0
        })
    };
    let exact: Vec<(f64, f64)> = (1..=np)
        .map(|k| amax * k as f64 / np as f64)
        .take_while(|&a| oscillates(a))
        .map(|a| (a, free_frequency(g, a, 200)))
        .take_while(|(_, w)| w.is_finite() && *w > 0.0)
        .collect();
    let amps: Vec<f64> = exact.iter().map(|p| p.0).collect();
    let (hbb, _) = hb_backbone_prefix(osc, h, config.oversampling, &amps)?;
    Ok(exact
        .iter()
        .zip(hbb)
        .map(|(&(a, omega_exact), (w, _))| BackbonePoint {
            omega: w,
            amplitude: a,
            omega_exact,
        })
        .collect())
}

/// max_k |mu_k(a) - mu_k(b)| after matching the two multipliers of b to those of a.
pub fn multiplier_distance(a: &Multipliers, b: &Multipliers) -> f64 {
    let d = |x: (f64, f64), y: (f64, f64)| (x.0 - y.0).hypot(x.1 - y.1);
    let (a0, a1) = (a.multipliers[0], a.multipliers[1]);
    let (b0, b1) = (b.multipliers[0], b.multipliers[1]);
    d(a0, b0).max(d(a1, b1)).min(d(a0, b1).max(d(a1, b0)))
}

/// The stable response at W = `omega` on a segment of the curve away from the fold between
/// points `i` and `i + 1`.
fn jump_target<R: RestoringForce>(
    hb: &mut HarmonicBalance<'_, R>,
    hill: &mut Hill<'_, R>,
    curve: &Curve,
    i: usize,
    omega: f64,
    xs: f64,
) -> Result<Option<JumpTarget>, ResponseError> {
    let basis = hb.basis().clone();
    let fold_amp = {
        let p = &curve.points[i];
        basis.amp1(&p.coeffs)
    };
    let mut best: Option<(f64, JumpTarget)> = None;
    let mut corr = Corrector::new(hb, xs, curve.w_scale);
    let starts = crossings(&curve.points, omega, |p| (p.omega, &p.coeffs));
    for (j, mut x) in starts {
        if j + 1 >= i && j <= i + 1 {
            continue;
        }
        if corr.solve_fixed(&mut x, omega, 1e-12, 40).is_err() {
            continue;
        }
        let m = hill.multipliers(&basis, &x, omega)?;
        if !m.is_stable() {
            continue;
        }
        let t = JumpTarget {
            amp1: basis.amp1(&x),
            max_abs_x: max_abs(&basis, &x).0,
        };
        let dist = (t.amp1 - fold_amp).abs();
        if best.as_ref().map_or(true, |(d, _)| dist < *d) {
            best = Some((dist, t));
        }
    }
    Ok(best.map(|(_, t)| t))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::response::continuation::{ContPoint, ContStats};
    use crate::samples;

    /// A response jumps only to a *stable* orbit. On the curves of a single fold pair the only
    /// other orbit at a fold's W is stable, so this builds a curve with three orbits at one W
    /// (NLvib's upper, middle and lower branches at the midpoint between its folds) and a
    /// "fold" whose amplitude is the middle (unstable) orbit's: the nearest orbit in amplitude
    /// is then the unstable one, and the landing must be the nearer of the two stable ones.
    #[test]
    fn a_jump_lands_on_the_nearest_stable_orbit_not_the_nearest_orbit() {
        let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
        let (w0, w1) = samples::NLVIB_OMEGA_RANGE;
        let mut config = FrcConfig::new(w0, w1);
        config.harmonics = Harmonics::Fixed(5);
        let r = frequency_response(&osc, &config).expect("NLvib curve");
        assert_eq!(r.folds.len(), 2);
        let w = 0.5 * (r.folds[0].omega + r.folds[1].omega);
        // the three crossings of W = w in continuation order: upper, middle, lower branch
        let crossings: Vec<(&CurvePoint, &CurvePoint)> = r
            .curve
            .windows(2)
            .filter(|p| (p[0].omega - w) * (p[1].omega - w) <= 0.0)
            .map(|p| (&p[0], &p[1]))
            .collect();
        assert_eq!(crossings.len(), 3);
        let stable: Vec<bool> = crossings
            .iter()
            .map(|(a, b)| a.stable && b.stable)
            .collect();
        assert_eq!(stable, [true, false, true]);
        let (u, m, l) = (crossings[0], crossings[1], crossings[2]);
        // upper and lower run up in W, the middle branch down: no other segment crosses w
        let point = |p: &CurvePoint, omega: f64| ContPoint {
            omega,
            coeffs: p.coeffs.clone(),
            tangent: Vec::new(),
            newton_iterations: 0,
        };
        let far = w + 1.0;
        let curve = Curve {
            points: vec![
                point(u.0, u.0.omega),
                point(u.1, u.1.omega),
                point(m.0, far),
                point(m.0, far),
                point(m.0, far),
                point(m.0, m.0.omega),
                point(m.1, m.1.omega),
                point(l.0, l.0.omega),
                point(l.1, l.1.omega),
            ],
            x_scale: amplitude_scale(&osc),
            w_scale: osc.wn(),
            stats: ContStats::default(),
        };
        let basis = Basis::new(Parity::Odd, 5).unwrap();
        let mut hb = HarmonicBalance::new(&osc, basis.clone(), config.oversampling);
        let mut hill = Hill::new(&osc, 5, config.oversampling).unwrap();
        let t = jump_target(&mut hb, &mut hill, &curve, 3, w, curve.x_scale)
            .unwrap()
            .expect("a stable orbit at w");
        // the three orbits at w, independently: each crossing corrected by Newton at w
        let orbit = |(a, b): (&CurvePoint, &CurvePoint)| {
            let s = (w - a.omega) / (b.omega - a.omega);
            let mut x: Vec<f64> = a
                .coeffs
                .iter()
                .zip(&b.coeffs)
                .map(|(p, q)| p + s * (q - p))
                .collect();
            let mut hb = HarmonicBalance::new(&osc, basis.clone(), config.oversampling);
            Corrector::new(&mut hb, curve.x_scale, curve.w_scale)
                .solve_fixed(&mut x, w, 1e-12, 40)
                .unwrap();
            basis.amp1(&x)
        };
        let (au, am, al) = (orbit(u), orbit(m), orbit(l));
        let nearest_stable = if (au - am).abs() < (al - am).abs() {
            au
        } else {
            al
        };
        assert!(
            (t.amp1 - am).abs() > 1e-3 * am,
            "landed on the unstable orbit"
        );
        assert!(
            (t.amp1 - nearest_stable).abs() < 1e-12 * nearest_stable,
            "{} {}",
            t.amp1,
            nearest_stable
        );
    }
}
