//! Peaks over threshold with a Weibull tail: a second estimate of the largest value in a
//! duration from simulated records.
//!
//! # Method
//!
//! 1. **Declustering**: in each record, one peak per cycle, the largest value between two
//!    consecutive up-crossings of the reference level r (the pooled records' mean); the
//!    incomplete cycles at the ends of a record are dropped.
//! 2. **Threshold**: u = r + c σ (σ the pooled standard deviation, c =
//!    [`super::ExtremeSettings::pot_threshold_std`], default 1.5); the peaks above it,
//!    measured from r, y = peak − r > u − r.
//! 3. **Weibull tail** (from the reference level, truncated at the threshold):
//!    P(Y > y | Y > u) = exp(−(y/λ)^k + (u/λ)^k), fitted by **maximum likelihood**: for a
//!    given k the scale is closed-form, λ^k = Σ (y^k − u^k) / n, and the profile
//!    log-likelihood ℓ(k) = n ln k − n ln(Σ (y^k − u^k)/n) + (k − 1) Σ ln y − n is maximised
//!    by golden-section search on ln k over [0.1, 50] (the y^k − u^k are computed as
//!    u^k expm1(k ln(y/u)), without cancellation). A Gaussian narrow-band process has
//!    Rayleigh peaks: k = 2, λ = σ√2 exactly.
//! 4. **Largest value in T**: exceedances arrive as a Poisson process of rate ρ = n / (total
//!    simulated time), so P(max ≤ y) = exp(−ρ T P(Y > y | Y > u)): the most probable
//!    maximum (exceeded on average once in T) is y = λ ((u/λ)^k + ln(ρ T))^{1/k}, the
//!    quantile Q is y = λ ((u/λ)^k + ln(ρ T / (−ln Q)))^{1/k} (levels r + y).

use super::{ExtremeSettings, ExtremesError};
use crate::validate::InvalidParameter;
use serde::Serialize;

/// Fewest exceedances for a tail fit.
pub const MIN_EXCEEDANCES: usize = 10;

/// The largest value between consecutive up-crossings of `level` (incomplete end cycles
/// dropped).
///
/// ```
/// use tlp_surge::extremes::pot::declustered_peaks;
/// let x = [-1.0, 1.0, 2.0, -1.0, 3.0, 1.0, -2.0, 0.5, -1.0];
/// assert_eq!(declustered_peaks(&x, 0.0), vec![2.0, 3.0]);
/// ```
pub fn declustered_peaks(x: &[f64], level: f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut current: Option<f64> = None;
    for j in 1..x.len() {
        if x[j - 1] < level && x[j] >= level {
            if let Some(p) = current {
                out.push(p);
            }
            current = Some(x[j]);
        } else if let Some(p) = current.as_mut() {
            *p = p.max(x[j]);
        }
    }
    out
}

/// A Weibull tail from the reference level, truncated at a threshold.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WeibullTail {
    /// Threshold u above the reference [unit] (> 0).
    pub threshold: f64,
    /// Shape k.
    pub shape: f64,
    /// Scale λ [unit].
    pub scale: f64,
    /// Number of exceedances.
    pub n: usize,
    /// Log-likelihood at the estimates.
    pub log_likelihood: f64,
}

impl WeibullTail {
    /// P(Y > y | Y > u).
    pub fn exceedance(&self, y: f64) -> f64 {
        let (k, l, u) = (self.shape, self.scale, self.threshold);
        (-(y / l).powf(k) + (u / l).powf(k)).exp()
    }
    /// The level y [unit above the reference] exceeded with probability e^{−z}, given an
    /// exceedance: λ ((u/λ)^k + z)^{1/k}; None when that is not positive.
    pub fn level(&self, z: f64) -> Option<f64> {
        let (k, l, u) = (self.shape, self.scale, self.threshold);
        let inner = (u / l).powf(k) + z;
        (inner > 0.0).then(|| l * inner.powf(1.0 / k))
    }
}

/// Fits the tail to exceedances `y` (> `threshold` > 0, from the reference level) by
/// maximum likelihood.
///
/// # Errors
/// [`ExtremesError::TooFew`] below [`MIN_EXCEEDANCES`]; [`ExtremesError::Invalid`] for a
/// threshold that is not > 0 or a value not above it.
pub fn fit_tail(y: &[f64], threshold: f64) -> Result<WeibullTail, ExtremesError> {
    let n = y.len();
    if n < MIN_EXCEEDANCES {
        return Err(ExtremesError::TooFew {
            what: "Weibull tail fit of the peaks over the threshold",
            given: n,
            needed: MIN_EXCEEDANCES,
        });
    }
    crate::validate::positive("threshold", threshold, "a finite number > 0 above the mean")?;
    if let Some(&v) = y.iter().find(|&&v| !(v.is_finite() && v > threshold)) {
        return Err(
            InvalidParameter::new("exceedance", v, "finite values above the threshold").into(),
        );
    }
    let nf = n as f64;
    let u = threshold;
    let lr: Vec<f64> = y.iter().map(|v| (v / u).ln()).collect();
    let sum_ln: f64 = y.iter().map(|v| v.ln()).sum();
    // ln Σ (y^k − u^k) = k ln u + ln Σ expm1(k ln(y/u))
    let ln_sum = |k: f64| k * u.ln() + lr.iter().map(|r| (k * r).exp_m1()).sum::<f64>().ln();
    let profile = |k: f64| nf * k.ln() - nf * (ln_sum(k) - nf.ln()) + (k - 1.0) * sum_ln - nf;
    let (mut a, mut b) = (0.1f64.ln(), 50f64.ln());
    // coarse scan for the bracket, then golden section
    let steps = 200;
    let h = (b - a) / steps as f64;
    let mut best = (a, f64::NEG_INFINITY);
    for i in 0..=steps {
        let t = a + i as f64 * h;
        let v = profile(t.exp());
        if v > best.1 {
            best = (t, v);
        }
    }
    (a, b) = ((best.0 - h).max(a), (best.0 + h).min(b));
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let f = |t: f64| profile(t.exp());
    let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
    for _ in 0..200 {
        if f(c) > f(d) {
            b = d;
        } else {
            a = c;
        }
        c = b - r * (b - a);
        d = a + r * (b - a);
        if b - a < 1e-12 {
            break;
        }
    }
    let k = (0.5 * (a + b)).exp();
    let scale = ((ln_sum(k) - nf.ln()) / k).exp();
    Ok(WeibullTail {
        threshold: u,
        shape: k,
        scale,
        n,
        log_likelihood: profile(k),
    })
}

/// The POT estimate of the largest value in a duration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PotEstimate {
    /// Reference level r (pooled mean) [unit].
    pub reference: f64,
    /// Threshold level r + u [unit].
    pub threshold: f64,
    /// Declustered peaks in all records.
    pub peaks: usize,
    /// Peaks above the threshold.
    pub exceedances: usize,
    /// Exceedance rate ρ [Hz].
    pub rate_hz: f64,
    /// Weibull shape k.
    pub shape: f64,
    /// Weibull scale λ [unit].
    pub scale: f64,
    /// Most probable largest value in the duration (level) [unit].
    pub most_probable: f64,
    /// Quantile Q of the largest value (level) [unit].
    pub quantile: f64,
    /// The method in words.
    pub method: &'static str,
}

impl PotEstimate {
    /// The levels multiplied by `sign` (−1 maps an estimate on negated records back).
    pub fn mapped(self, sign: f64) -> PotEstimate {
        PotEstimate {
            reference: sign * self.reference,
            threshold: sign * self.threshold,
            most_probable: sign * self.most_probable,
            quantile: sign * self.quantile,
            ..self
        }
    }
}

/// Peaks over threshold on `records` (sampled at `dt` [s]) for the duration and quantile of
/// `s`; None when fewer than [`MIN_EXCEEDANCES`] peaks exceed the threshold or the levels
/// fall below it.
///
/// # Errors
/// [`ExtremesError::Invalid`] for `dt` or `pot_threshold_std` not finite and > 0.
pub fn estimate(
    records: &[Vec<f64>],
    dt: f64,
    s: &ExtremeSettings,
) -> Result<Option<PotEstimate>, ExtremesError> {
    crate::validate::positive("dt", dt, "a finite number > 0 s")?;
    crate::validate::positive(
        "pot_threshold_std",
        s.pot_threshold_std,
        "a finite number > 0 (standard deviations above the mean)",
    )?;
    let count: usize = records.iter().map(Vec::len).sum();
    if count < 2 {
        return Ok(None);
    }
    let mean = records.iter().flatten().sum::<f64>() / count as f64;
    let var = records
        .iter()
        .flatten()
        .map(|v| (v - mean).powi(2))
        .sum::<f64>()
        / count as f64;
    let u = s.pot_threshold_std * var.sqrt();
    if !(u > 0.0) {
        return Ok(None);
    }
    let mut peaks = 0;
    let mut y = Vec::new();
    for r in records {
        let p = declustered_peaks(r, mean);
        peaks += p.len();
        y.extend(p.into_iter().map(|v| v - mean).filter(|&v| v > u));
    }
    if y.len() < MIN_EXCEEDANCES {
        return Ok(None);
    }
    let tail = fit_tail(&y, u)?;
    let total_s = count as f64 * dt;
    let rate = y.len() as f64 / total_s;
    let rt = rate * s.duration_s;
    let (Some(mp), Some(q)) = (
        tail.level(rt.ln()),
        tail.level((rt / -s.quantile.ln()).ln()),
    ) else {
        return Ok(None);
    };
    Ok(Some(PotEstimate {
        reference: mean,
        threshold: mean + u,
        peaks,
        exceedances: y.len(),
        rate_hz: rate,
        shape: tail.shape,
        scale: tail.scale,
        most_probable: mean + mp,
        quantile: mean + q,
        method: "declustered peaks (one per mean up-crossing) above mean + c std, Weibull tail \
                 from the mean truncated at the threshold, maximum likelihood; Poisson exceedances",
    }))
}
