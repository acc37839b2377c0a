//! Extremes of a stationary Gaussian response from its spectral moments.
//!
//! # Definitions
//!
//! A one-sided response spectrum S(ω) over ω in rad/s has moments m_n = ∫ ω^n S dω
//! ([unit]² (rad/s)^n). The standard deviation is σ = √m0, the mean zero-up-crossing rate
//! (Rice) ν0 = √(m2/m0) / 2π [Hz] (Tz = 1/ν0 [s]), the mean rate of maxima
//! νp = √(m4/m2) / 2π [Hz], and the bandwidth ε = √(1 − m2²/(m0 m4)) (0 narrow, 1 white).
//!
//! # Narrow band (Rayleigh)
//!
//! With N = ν0 T maxima in T seconds, each Rayleigh with P(A > a) = exp(−a²/2σ²) and
//! independent, the largest has the distribution F(a) = (1 − e^{−a²/2σ²})^N, so
//!
//! - quantile Q: a_Q = σ √(−2 ln(1 − Q^{1/N})) (exact for this F);
//! - most probable maximum: σ √(2 ln N) (the level exceeded on average once; the mode of F's
//!   asymptotic Gumbel form);
//! - expected maximum: σ (√(2 ln N) + γ_E / √(2 ln N)), γ_E = 0.5772… Euler's constant
//!   (Longuet-Higgins 1952; the Gumbel mean).
//!
//! # Broad band (Cartwright & Longuet-Higgins 1956)
//!
//! The maxima of a Gaussian process of bandwidth ε, η = a/σ, have the distribution
//! P(η' < η) = Φ(η/ε) − √(1 − ε²) e^{−η²/2} Φ(η √(1 − ε²)/ε) (density
//! ε/√(2π) e^{−η²/2ε²} + √(1 − ε²) η e^{−η²/2} Φ(η √(1 − ε²)/ε)); the largest of Np = νp T of
//! them has F(a) = P(η' < a/σ)^Np. Its quantile is solved by bisection, its mode (the most
//! probable maximum) by golden-section search on the log density, its mean by Simpson's rule
//! (4000 panels). For ε → 0 it is the Rayleigh result; for large Np its mode tends to
//! σ √(2 ln(√(1 − ε²) Np)) = σ √(2 ln N).
//!
//! Both assume a Gaussian response and independent maxima (Poisson crossings): a non-Gaussian
//! response (drag, slack, set-down) is where [`super::gumbel`] and [`super::pot`] on simulated
//! records differ from these.

use super::{check_quantile, ExtremeSettings, ExtremesError, Side, SpectralEstimate};
use crate::special::gamma::normal_cdf;
use crate::validate::{positive, InvalidParameter};
use serde::Serialize;
use std::f64::consts::PI;

/// Euler's constant γ_E.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Spectral moments of a response over ω in rad/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Moments {
    /// m0 = ∫ S dω [unit²] (the variance).
    pub m0: f64,
    /// m2 = ∫ ω² S dω [unit² (rad/s)²].
    pub m2: f64,
    /// m4 = ∫ ω⁴ S dω [unit² (rad/s)⁴], if known.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub m4: Option<f64>,
}

impl Moments {
    /// Validated moments.
    ///
    /// # Errors
    /// [`ExtremesError::Invalid`] naming `m0`, `m2` (finite > 0) or `m4` (finite, with
    /// m0 m4 ≥ m2², the Cauchy-Schwarz bound).
    pub fn new(m0: f64, m2: f64, m4: Option<f64>) -> Result<Moments, ExtremesError> {
        positive("m0", m0, "a finite number > 0 (the response's variance)")?;
        positive("m2", m2, "a finite number > 0")?;
        if let Some(m4) = m4 {
            if !(m4.is_finite() && m0 * m4 >= m2 * m2 * (1.0 - 1e-12)) {
                return Err(InvalidParameter::new(
                    "m4",
                    m4,
                    "a finite number with m0 m4 >= m2^2 (Cauchy-Schwarz)",
                )
                .into());
            }
        }
        Ok(Moments { m0, m2, m4 })
    }
    /// Standard deviation σ = √m0.
    pub fn std(&self) -> f64 {
        self.m0.sqrt()
    }
    /// Mean zero-up-crossing rate ν0 = √(m2/m0) / 2π [Hz].
    pub fn nu0_hz(&self) -> f64 {
        (self.m2 / self.m0).sqrt() / (2.0 * PI)
    }
    /// Mean zero-up-crossing period Tz = 2π √(m0/m2) [s].
    pub fn tz_s(&self) -> f64 {
        1.0 / self.nu0_hz()
    }
    /// Mean rate of maxima νp = √(m4/m2) / 2π [Hz].
    pub fn peak_rate_hz(&self) -> Option<f64> {
        self.m4.map(|m4| (m4 / self.m2).sqrt() / (2.0 * PI))
    }
    /// Bandwidth ε = √(1 − m2²/(m0 m4)), in [0, 1].
    pub fn bandwidth(&self) -> Option<f64> {
        self.m4
            .map(|m4| (1.0 - self.m2 * self.m2 / (self.m0 * m4)).max(0.0).sqrt())
    }
}

/// The narrow-band (Rayleigh) distribution of the largest of N maxima.
///
/// ```
/// use tlp_surge::extremes::spectral::NarrowBand;
/// let nb = NarrowBand::new(2.0, 1000.0)?;
/// assert!((nb.most_probable() - 2.0 * (2.0 * 1000f64.ln()).sqrt()).abs() < 1e-12);
/// assert!((nb.cdf(nb.quantile(0.9)) - 0.9).abs() < 1e-12);
/// # Ok::<(), tlp_surge::extremes::ExtremesError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NarrowBand {
    sigma: f64,
    n: f64,
}

impl NarrowBand {
    /// σ [unit] (>= 0) and N maxima (> 1).
    ///
    /// # Errors
    /// [`ExtremesError::Invalid`] naming `std` or `cycles` (N = ν0 T must exceed 1: the
    /// duration is shorter than a mean period otherwise).
    pub fn new(sigma: f64, n: f64) -> Result<NarrowBand, ExtremesError> {
        if !(sigma.is_finite() && sigma >= 0.0) {
            return Err(InvalidParameter::new("std", sigma, "a finite number >= 0").into());
        }
        if !(n.is_finite() && n > 1.0) {
            return Err(InvalidParameter::new(
                "cycles",
                n,
                "a finite number > 1 (N = duration / Tz: the duration must exceed one mean \
                 zero-up-crossing period)",
            )
            .into());
        }
        Ok(NarrowBand { sigma, n })
    }
    /// Number of maxima N.
    pub fn cycles(&self) -> f64 {
        self.n
    }
    /// σ √(2 ln N).
    pub fn most_probable(&self) -> f64 {
        self.sigma * (2.0 * self.n.ln()).sqrt()
    }
    /// σ (√(2 ln N) + γ_E / √(2 ln N)).
    pub fn expected(&self) -> f64 {
        let s = (2.0 * self.n.ln()).sqrt();
        self.sigma * (s + EULER_GAMMA / s)
    }
    /// σ √(−2 ln(1 − Q^{1/N})), Q in (0, 1).
    pub fn quantile(&self, q: f64) -> f64 {
        let one_minus = -(q.ln() / self.n).exp_m1();
        self.sigma * (-2.0 * one_minus.ln()).sqrt()
    }
    /// F(a) = (1 − e^{−a²/2σ²})^N for a >= 0.
    pub fn cdf(&self, a: f64) -> f64 {
        if a <= 0.0 {
            return 0.0;
        }
        (self.n * (-(-0.5 * (a / self.sigma).powi(2)).exp()).ln_1p()).exp()
    }
}

/// The broad-band (Cartwright-Longuet-Higgins) distribution of the largest of Np maxima.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BroadBand {
    sigma: f64,
    eps: f64,
    np: f64,
}

/// Broad-band values reported beside the narrow-band ones.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BroadBandSummary {
    /// Bandwidth ε.
    pub bandwidth: f64,
    /// Number of maxima Np = νp T.
    pub maxima: f64,
    /// Most probable largest maximum (level) [unit].
    pub most_probable: f64,
    /// Expected largest maximum (level) [unit].
    pub expected: f64,
    /// Quantile Q of the largest maximum (level) [unit].
    pub quantile: f64,
}

impl BroadBand {
    /// σ [unit] (> 0), ε in [0, 1], Np maxima (> 1).
    ///
    /// # Errors
    /// [`ExtremesError::Invalid`] naming `std`, `bandwidth` or `maxima`.
    pub fn new(sigma: f64, eps: f64, np: f64) -> Result<BroadBand, ExtremesError> {
        positive("std", sigma, "a finite number > 0")?;
        if !(eps.is_finite() && (0.0..=1.0).contains(&eps)) {
            return Err(InvalidParameter::new("bandwidth", eps, "a number in [0, 1]").into());
        }
        if !(np.is_finite() && np > 1.0) {
            return Err(InvalidParameter::new(
                "maxima",
                np,
                "a finite number > 1 (Np = duration x peak rate)",
            )
            .into());
        }
        Ok(BroadBand { sigma, eps, np })
    }

    /// P(η' > η) of one maximum, η = a/σ (computed without cancellation).
    pub fn peak_exceedance(&self, eta: f64) -> f64 {
        let e = self.eps;
        let s = (1.0 - e * e).max(0.0).sqrt();
        if e == 0.0 {
            return if eta <= 0.0 {
                1.0
            } else {
                (-0.5 * eta * eta).exp()
            };
        }
        normal_cdf(-eta / e) + s * (-0.5 * eta * eta).exp() * normal_cdf(eta * s / e)
    }

    /// Density of one maximum at η = a/σ.
    pub fn peak_density(&self, eta: f64) -> f64 {
        let e = self.eps;
        let s = (1.0 - e * e).max(0.0).sqrt();
        if e == 0.0 {
            return if eta <= 0.0 {
                0.0
            } else {
                eta * (-0.5 * eta * eta).exp()
            };
        }
        e / (2.0 * PI).sqrt() * (-0.5 * (eta / e).powi(2)).exp()
            + s * eta * (-0.5 * eta * eta).exp() * normal_cdf(eta * s / e)
    }

    /// ln F(a) of the largest maximum, F = P(η' < a/σ)^Np.
    fn ln_cdf(&self, a: f64) -> f64 {
        let q = self.peak_exceedance(a / self.sigma);
        if q >= 1.0 {
            return f64::NEG_INFINITY;
        }
        self.np * (-q).ln_1p()
    }

    /// F(a) of the largest maximum.
    pub fn cdf(&self, a: f64) -> f64 {
        self.ln_cdf(a).exp()
    }

    fn upper(&self) -> f64 {
        self.sigma * ((2.0 * self.np.ln()).max(0.0).sqrt() + 10.0)
    }

    /// Quantile Q of the largest maximum (bisection to 1e-13 relative).
    pub fn quantile(&self, q: f64) -> f64 {
        let target = q.ln();
        let (mut lo, mut hi) = (-10.0 * self.sigma, self.upper());
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.ln_cdf(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-13 * self.sigma * (1.0 + hi.abs() / self.sigma) {
                break;
            }
        }
        0.5 * (lo + hi)
    }

    /// The mode of the largest maximum's density (coarse scan, then golden section).
    pub fn most_probable(&self) -> f64 {
        // ln of the density Np P^(Np−1) f up to a constant: (Np − 1) ln P + ln f, where
        // ln P = ln_cdf / Np
        let g = |a: f64| {
            let v =
                (self.np - 1.0) * self.ln_cdf(a) / self.np + self.peak_density(a / self.sigma).ln();
            if v.is_nan() {
                f64::NEG_INFINITY
            } else {
                v
            }
        };
        let hi = self.upper();
        let steps = 4000;
        let h = hi / steps as f64;
        let mut best = (0.0, f64::NEG_INFINITY);
        for i in 0..=steps {
            let a = i as f64 * h;
            let v = g(a);
            if v > best.1 {
                best = (a, v);
            }
        }
        let (mut a, mut b) = ((best.0 - h).max(0.0), best.0 + h);
        let r = 0.5 * (5f64.sqrt() - 1.0);
        let mut c = b - r * (b - a);
        let mut d = a + r * (b - a);
        for _ in 0..200 {
            if g(c) > g(d) {
                b = d;
            } else {
                a = c;
            }
            c = b - r * (b - a);
            d = a + r * (b - a);
            if b - a < 1e-12 * self.sigma {
                break;
            }
        }
        0.5 * (a + b)
    }

    /// The mean of the largest maximum: ∫₀^∞ (1 − F) da − ∫_{−10σ}^0 F da (Simpson's rule,
    /// 1000 panels below 0 and 4000 above, split at 0 where the integrand jumps).
    pub fn expected(&self) -> f64 {
        let simpson = |f: &dyn Fn(f64) -> f64, a: f64, b: f64, n: usize| {
            let h = (b - a) / n as f64;
            let mut s = f(a) + f(b);
            for i in 1..n {
                s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + i as f64 * h);
            }
            s * h / 3.0
        };
        let below = simpson(&|a| self.cdf(a), -10.0 * self.sigma, 0.0, 1000);
        let above = simpson(&|a| 1.0 - self.cdf(a), 0.0, self.upper(), 4000);
        above - below
    }

    /// The summary at quantile `q`.
    pub fn summary(&self, mean: f64, sign: f64, q: f64) -> BroadBandSummary {
        BroadBandSummary {
            bandwidth: self.eps,
            maxima: self.np,
            most_probable: mean + sign * self.most_probable(),
            expected: mean + sign * self.expected(),
            quantile: mean + sign * self.quantile(q),
        }
    }
}

/// The spectral estimate of a response's extreme over `s.duration_s`: narrow band (with
/// N = ν0 T) as the main values, broad band beside them when m4 is known. Levels are
/// `mean ± value` (− for a minimum).
///
/// # Errors
/// [`ExtremesError::Invalid`] for a quantile outside (0, 1) or a duration with N ≤ 1.
pub fn estimate(
    m: &Moments,
    mean: f64,
    side: Side,
    s: &ExtremeSettings,
) -> Result<SpectralEstimate, ExtremesError> {
    check_quantile("quantile", s.quantile)?;
    let sign = side.sign();
    let sigma = m.std();
    let nb = NarrowBand::new(sigma, m.nu0_hz() * s.duration_s)?;
    let broad_band = match (m.bandwidth(), m.peak_rate_hz()) {
        (Some(e), Some(rate)) => {
            Some(BroadBand::new(sigma, e, rate * s.duration_s)?.summary(mean, sign, s.quantile))
        }
        _ => None,
    };
    Ok(SpectralEstimate {
        mean,
        std: sigma,
        tz: m.tz_s(),
        bandwidth: m.bandwidth(),
        most_probable: mean + sign * nb.most_probable(),
        expected: mean + sign * nb.expected(),
        quantile: mean + sign * nb.quantile(s.quantile),
        method: format!(
            "Gaussian, narrow-band Rayleigh maxima, N = T/Tz = {:.1} (broad band: \
             Cartwright-Longuet-Higgins with Np = T x peak rate)",
            nb.cycles()
        ),
        broad_band,
    })
}
