//! Spectral fatigue: expected Miner damage of a stationary Gaussian stress process from its PSD.
//!
//! # Input and moments
//!
//! A one-sided stress PSD S(ω) [MPa² s/rad] tabulated at increasing ω [rad/s], so that the
//! variance is m0 = ∫ S dω [MPa²]. Spectral moments `m_n = ∫ ω^n S(ω) dω` are computed by the
//! **trapezoidal rule over the table as given** (no interpolation, no extrapolation): the table's
//! last ω is the cutoff, which matters for m4 (a PM spectrum's m4 grows like ln ω_max). Rates:
//! mean zero up-crossing rate ν0 = √(m2/m0) / 2π [Hz], peak rate νp = √(m4/m2) / 2π [Hz].
//!
//! # Methods
//!
//! Each method gives a density p(S) of stress ranges and a cycle rate ν; the damage over T
//! seconds is `D = ν T ∫ p(S) / N(S) dS`, integrated line by line of the S-N curve in closed
//! form (incomplete gamma functions, [`crate::special::gamma`]), so bilinear curves are exact:
//!
//! - **Narrow band** (Rayleigh; Miles 1954, Bendat 1964): ranges S = 2A with A Rayleigh of
//!   variance m0, ν = ν0. For one line N = a S^-m this is the classical
//!   `D = ν0 T (2√(2 m0))^m Γ(1 + m/2) / a`; a line restricted to [S_lo, S_hi) contributes
//!   `(8 m0)^(m/2) Γ(1 + m/2) [P(1 + m/2, S_hi²/8m0) - P(1 + m/2, S_lo²/8m0)] / a`.
//! - **Dirlik** (1985, "Application of computers in fatigue analysis", PhD thesis, Warwick;
//!   formulas as in Halfpenny 1999): with Z = S / (2√m0), x_m = (m1/m0)√(m2/m4),
//!   γ = m2/√(m0 m4), D1 = 2(x_m - γ²)/(1 + γ²), R = (γ - x_m - D1²)/(1 - γ - D1 + D1²),
//!   D2 = (1 - γ - D1 + D1²)/(1 - R), D3 = 1 - D1 - D2, Q = 1.25(γ - D3 - D2 R)/D1:
//!   `p(Z) = D1/Q e^(-Z/Q) + D2 Z/R² e^(-Z²/2R²) + D3 Z e^(-Z²/2)`, ν = νp. The exponential
//!   term integrates to Q^m Γ(1+m) P(1+m, ·), the Rayleigh terms as above.
//! - **Jiao-Moan** (1990, "Probabilistic analysis of fatigue due to Gaussian load processes",
//!   Prob. Eng. Mech. 5(2) 76-83), for bimodal spectra with a slow (surge) and a wave-frequency
//!   peak. The PSD is split at ω_split (by default the lowest S between the two largest peaks)
//!   into a low-frequency part (moments m_nL) and a high-frequency part (m_nH); λ1 = m0L/m0,
//!   λ2 = m0H/m0, ν0L, ν0H their up-crossing rates, δH = √(1 - m1H²/(m0H m2H)).
//!   *Large cycles*: rate `νP = √(λ1² ν0L² + λ1 λ2 ν0H² δH²)`, amplitude √m0 · P where P is the
//!   sum of two independent Rayleigh variables of variances λ1 and λ2, whose density is
//!   `f(q) = λ1 q e^(-q²/2λ1) + λ2 q e^(-q²/2λ2) + √(2π λ1 λ2) (q² - 1) e^(-q²/2)
//!   [Φ(√(λ1/λ2) q) + Φ(√(λ2/λ1) q) - 1]` (tested against the convolution integral);
//!   *small cycles*: the HF part alone, narrow band, rate ν0H. JM's paper then approximates
//!   E[P^m] in closed form for one slope; here the large-cycle integral is done numerically
//!   (composite Simpson, 4000 panels per S-N line on q in [0, 14]), so bilinear curves work and
//!   the result does not carry that approximation (for λ1 = λ2 = 1/2, m = 3 JM's closed form is
//!   6 % below the exact E[P³]). Without a second peak (λ2 = 0 or λ1 = 0) the method is the
//!   narrow-band result.
//!
//! ```
//! use tlp_surge::fatigue::sn::SnCurve;
//! use tlp_surge::fatigue::spectral::StressPsd;
//! // A narrow spectrum: 1 MPa² s/rad on [0.99, 1.01] rad/s, m0 = 0.02 MPa².
//! let psd = StressPsd::new(vec![0.99, 1.01], vec![1.0, 1.0])?;
//! let curve = SnCurve::parse("m=3,log_a=12")?;
//! let d = psd.narrow_band(&curve, 3600.0);
//! let m0: f64 = 0.02;
//! let nu0 = (psd.moments().m2 / m0).sqrt() / (2.0 * std::f64::consts::PI);
//! let expected = nu0 * 3600.0 * (2.0 * (2.0 * m0).sqrt()).powi(3) * 1.329_340_388_179_137 / 1e12;
//! assert!((d / expected - 1.0).abs() < 1e-12);
//! # Ok::<(), tlp_surge::fatigue::FatigueError>(())
//! ```

use super::sn::{Line, SnCurve};
use super::FatigueError;
use crate::numeric::simpson;
use crate::special::gamma::{gamma_p, gamma_q, ln_gamma, normal_cdf};
use serde::Serialize;
use std::f64::consts::PI;

/// Spectral moments of a stress PSD over ω in rad/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Moments {
    /// m0 = ∫ S dω [MPa²] (the variance).
    pub m0: f64,
    /// m1 = ∫ ω S dω [MPa² rad/s].
    pub m1: f64,
    /// m2 = ∫ ω² S dω [MPa² (rad/s)²].
    pub m2: f64,
    /// m4 = ∫ ω⁴ S dω [MPa² (rad/s)⁴].
    pub m4: f64,
}

impl Moments {
    /// Mean zero up-crossing rate ν0 = √(m2/m0) / 2π [Hz].
    pub fn nu0(&self) -> f64 {
        (self.m2 / self.m0).sqrt() / (2.0 * PI)
    }
    /// Peak rate νp = √(m4/m2) / 2π [Hz].
    pub fn nu_p(&self) -> f64 {
        (self.m4 / self.m2).sqrt() / (2.0 * PI)
    }
    /// Irregularity factor γ = α2 = m2 / √(m0 m4).
    pub fn irregularity(&self) -> f64 {
        self.m2 / (self.m0 * self.m4).sqrt()
    }
}

/// Gaussian stress records of a [`StressPsd`], n samples at spacing dt: the crate's one
/// synthesiser ([`crate::sea::Components::from_table`] on the PSD's table, evaluated by
/// [`crate::sea::Synthesizer`]), seeded as every record is ([`crate::sea::synthesis`]).
///
/// x(t) = Σ_k A_k cos(ω_k t + φ_k) over ω_k = 2π k / (n dt), 1 <= k < n/2, with
/// A_k = √(2 S(ω_k) Δω) (S linear in the table, 0 outside it). The variance is the rectangle
/// rule's m0 on that grid, which tends to the table's m0 as n dt grows; a record is exactly
/// periodic with period n dt, so it is rainflow-counted with
/// [`super::rainflow::Residue::Repeat`] without an end effect.
///
/// ```
/// use tlp_surge::fatigue::spectral::{GaussianRecords, StressPsd};
/// let psd = StressPsd::new(vec![0.5, 1.0, 1.5], vec![0.0, 2.0, 0.0])?; // m0 = 1 MPa²
/// let mut records = GaussianRecords::new(&psd, 8000, 0.5)?;
/// assert!((records.variance() - 1.0).abs() < 1e-6);
/// let x = records.record(7);
/// let var = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
/// assert!((var - records.variance()).abs() < 1e-12);
/// # Ok::<(), tlp_surge::fatigue::FatigueError>(())
/// ```
pub struct GaussianRecords {
    psd: StressPsd,
    grid: crate::sea::Grid,
    synthesizer: crate::sea::Synthesizer,
    variance: f64,
}

impl std::fmt::Debug for GaussianRecords {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GaussianRecords")
            .field("grid", &self.grid)
            .finish()
    }
}

impl GaussianRecords {
    /// Records of `samples` samples at spacing `dt` [s].
    ///
    /// # Errors
    /// [`FatigueError::Invalid`] naming `samples` (below 2 or above
    /// [`crate::sea::synthesis::MAX_SAMPLES`]) or `dt` (not finite and > 0).
    pub fn new(psd: &StressPsd, samples: usize, dt: f64) -> Result<Self, FatigueError> {
        crate::validate::positive("dt", dt, "a sample spacing > 0 s")?;
        if !(2..=crate::sea::synthesis::MAX_SAMPLES).contains(&samples) {
            return Err(crate::validate::InvalidParameter::new(
                "samples",
                samples as f64,
                "a number of samples from 2 to 4000000",
            )
            .into());
        }
        let grid = crate::sea::Grid::new(samples as f64 * dt, dt).map_err(|_| {
            crate::validate::InvalidParameter::new("dt", dt, "a finite sample spacing > 0 s")
        })?;
        let variance = Self::components(psd, &grid, 0).variance();
        Ok(Self {
            psd: psd.clone(),
            grid,
            synthesizer: crate::sea::Synthesizer::new(grid),
            variance,
        })
    }

    fn components(psd: &StressPsd, grid: &crate::sea::Grid, seed: u64) -> crate::sea::Components {
        crate::sea::Components::from_table(
            psd.omega(),
            psd.values(),
            grid,
            crate::sea::Amplitudes::Deterministic,
            &crate::sea::Phases::Seed(seed),
        )
        .expect("a validated PSD is a valid density table")
    }

    /// Number of samples of a record.
    pub fn samples(&self) -> usize {
        self.grid.len()
    }
    /// Sample spacing [s].
    pub fn dt(&self) -> f64 {
        self.grid.dt()
    }
    /// Variance of every record [MPa²] (Σ A_k² / 2).
    pub fn variance(&self) -> f64 {
        self.variance
    }
    /// The record of phase seed `seed` [MPa].
    pub fn record(&mut self, seed: u64) -> Vec<f64> {
        let c = Self::components(&self.psd, &self.grid, seed);
        let mut out = vec![0.0; self.grid.len()];
        self.synthesizer.elevation(&c, &mut out);
        out
    }
}

/// A one-sided stress PSD table: ω [rad/s] strictly increasing, S [MPa² s/rad] >= 0.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StressPsd {
    omega: Vec<f64>,
    s: Vec<f64>,
}

impl StressPsd {
    /// Validates a table.
    ///
    /// # Errors
    /// [`FatigueError::Psd`] for fewer than two rows, a length mismatch, a non-finite or negative
    /// ω or S, ω not strictly increasing (naming the row), or a zero variance.
    pub fn new(omega: Vec<f64>, s: Vec<f64>) -> Result<Self, FatigueError> {
        let bad = |reason: String| Err(FatigueError::Psd { reason });
        if omega.len() != s.len() {
            return bad(format!(
                "{} omega values but {} S values",
                omega.len(),
                s.len()
            ));
        }
        if omega.len() < 2 {
            return bad(format!("{} row(s); at least 2 are needed", omega.len()));
        }
        for (i, (&w, &v)) in omega.iter().zip(&s).enumerate() {
            if !(w.is_finite() && w >= 0.0) {
                return bad(format!(
                    "row {}: omega = {w} must be finite and >= 0 rad/s",
                    i + 1
                ));
            }
            if !(v.is_finite() && v >= 0.0) {
                return bad(format!(
                    "row {}: S = {v} must be finite and >= 0 MPa^2 s/rad",
                    i + 1
                ));
            }
            if i > 0 && w <= omega[i - 1] {
                return bad(format!(
                    "omega must increase strictly, but row {} has {} after {}",
                    i + 1,
                    w,
                    omega[i - 1]
                ));
            }
        }
        let psd = StressPsd { omega, s };
        let m = psd.moments();
        if !(m.m0 > 0.0 && m.m2 > 0.0) {
            return bad("the spectrum has zero variance".to_string());
        }
        Ok(psd)
    }

    /// The frequencies [rad/s].
    pub fn omega(&self) -> &[f64] {
        &self.omega
    }
    /// The PSD values [MPa² s/rad].
    pub fn values(&self) -> &[f64] {
        &self.s
    }

    /// ∫ ω^n S dω over rows [lo, hi] by the trapezoidal rule.
    fn moment_range(&self, n: i32, lo: usize, hi: usize) -> f64 {
        let mut sum = 0.0;
        for i in lo..hi {
            let (w0, w1) = (self.omega[i], self.omega[i + 1]);
            sum += 0.5 * (w1 - w0) * (w0.powi(n) * self.s[i] + w1.powi(n) * self.s[i + 1]);
        }
        sum
    }

    fn moments_range(&self, lo: usize, hi: usize) -> Moments {
        Moments {
            m0: self.moment_range(0, lo, hi),
            m1: self.moment_range(1, lo, hi),
            m2: self.moment_range(2, lo, hi),
            m4: self.moment_range(4, lo, hi),
        }
    }

    /// The moments m0, m1, m2, m4 (trapezoidal rule over the table).
    pub fn moments(&self) -> Moments {
        self.moments_range(0, self.omega.len() - 1)
    }

    /// Expected narrow-band (Rayleigh) damage over `duration_s` seconds.
    pub fn narrow_band(&self, curve: &SnCurve, duration_s: f64) -> f64 {
        let m = self.moments();
        narrow_band_damage(m.m0, m.nu0(), curve, duration_s)
    }

    /// Dirlik's parameters of this spectrum (module doc), with the signs as published.
    pub fn dirlik_parameters(&self) -> DirlikParameters {
        let mo = self.moments();
        let xm = mo.m1 / mo.m0 * (mo.m2 / mo.m4).sqrt();
        let g = mo.irregularity();
        let d1 = 2.0 * (xm - g * g) / (1.0 + g * g);
        let r = (g - xm - d1 * d1) / (1.0 - g - d1 + d1 * d1);
        let d2 = (1.0 - g - d1 + d1 * d1) / (1.0 - r);
        let d3 = 1.0 - d1 - d2;
        let q = 1.25 * (g - d3 - d2 * r) / d1;
        DirlikParameters {
            x_m: xm,
            gamma: g,
            d1,
            d2,
            d3,
            q,
            r,
        }
    }

    /// Expected Dirlik damage over `duration_s` seconds. The density is Dirlik's as published:
    /// R enters the Rayleigh term only as R² (no absolute value is taken), and the exponential
    /// term only for Q > 0; [`DirlikParameters::warnings`] says when the spectrum is outside
    /// the formula's validity (R <= 0, a negative weight, Q <= 0).
    pub fn dirlik(&self, curve: &SnCurve, duration_s: f64) -> f64 {
        let mo = self.moments();
        let DirlikParameters {
            d1, d2, d3, q, r, ..
        } = self.dirlik_parameters();
        let scale = 2.0 * mo.m0.sqrt(); // S = scale * Z
        let mut per_second = 0.0;
        for line in curve.lines() {
            let (zlo, zhi) = (line.s_lo / scale, line.s_hi / scale);
            let m = line.m;
            let e = d1 * exponential_partial(q, m, zlo, zhi)
                + d2 * rayleigh_partial(r * r, m, zlo, zhi)
                + d3 * rayleigh_partial(1.0, m, zlo, zhi);
            per_second += scale.powf(m) * e / line.a;
        }
        mo.nu_p() * duration_s * per_second
    }

    /// The default split frequency of [`StressPsd::jiao_moan`]: the ω of the lowest S between
    /// the two largest local maxima of the table; None without two separate peaks.
    pub fn bimodal_split(&self) -> Option<f64> {
        self.split_index().map(|i| self.omega[i])
    }

    #[allow(clippy::float_cmp)] // exact: a plateau of equal table values is one peak
    fn split_index(&self) -> Option<usize> {
        let n = self.s.len();
        // Local maxima (plateaus count once, at their first row).
        let mut peaks: Vec<usize> = Vec::new();
        for i in 0..n {
            let left = if i == 0 {
                f64::NEG_INFINITY
            } else {
                self.s[i - 1]
            };
            let mut j = i;
            while j + 1 < n && self.s[j + 1] == self.s[i] {
                j += 1;
            }
            let right = if j + 1 == n {
                f64::NEG_INFINITY
            } else {
                self.s[j + 1]
            };
            if self.s[i] > left && self.s[i] > right && self.s[i] > 0.0 {
                peaks.push(i);
            }
        }
        if peaks.len() < 2 {
            return None;
        }
        peaks.sort_by(|&a, &b| self.s[b].total_cmp(&self.s[a]).then(a.cmp(&b)));
        let (a, b) = (peaks[0].min(peaks[1]), peaks[0].max(peaks[1]));
        let mut best = a + 1;
        for i in a + 1..b {
            if self.s[i] < self.s[best] {
                best = i;
            }
        }
        Some(best)
    }

    /// Expected Jiao-Moan damage over `duration_s` seconds, split at `split` [rad/s] (the
    /// nearest table row) or at [`StressPsd::bimodal_split`] when None.
    pub fn jiao_moan(&self, curve: &SnCurve, duration_s: f64, split: Option<f64>) -> f64 {
        let n = self.omega.len();
        let k = match split {
            Some(w) => {
                let i = self.omega.partition_point(|&x| x < w).min(n - 1);
                if i > 0 && (w - self.omega[i - 1]) < (self.omega[i] - w) {
                    i - 1
                } else {
                    i
                }
            }
            None => match self.split_index() {
                Some(k) => k,
                None => return self.narrow_band(curve, duration_s),
            },
        };
        let total = self.moments();
        let low = self.moments_range(0, k);
        let high = self.moments_range(k, n - 1);
        if !(low.m0 > 0.0 && high.m0 > 0.0 && low.m2 > 0.0 && high.m2 > 0.0) {
            return self.narrow_band(curve, duration_s);
        }
        let l1 = low.m0 / total.m0;
        let l2 = high.m0 / total.m0;
        let (nu_l, nu_h) = (low.nu0(), high.nu0());
        let delta_h2 = (1.0 - high.m1 * high.m1 / (high.m0 * high.m2)).max(0.0);
        let nu_p = (l1 * l1 * nu_l * nu_l + l1 * l2 * nu_h * nu_h * delta_h2).sqrt();
        // Large cycles: S = 2 √m0 q, q ~ sum of Rayleigh(λ1) and Rayleigh(λ2).
        let scale = 2.0 * total.m0.sqrt();
        let mut large = 0.0;
        for line in curve.lines() {
            let (qlo, qhi) = (line.s_lo / scale, (line.s_hi / scale).min(Q_MAX));
            if qhi > qlo {
                let integral = simpson(
                    |q| q.powf(line.m) * rayleigh_sum_pdf(l1, l2, q),
                    qlo,
                    qhi,
                    SIMPSON_PANELS,
                );
                large += scale.powf(line.m) * integral / line.a;
            }
        }
        let small = narrow_band_damage(high.m0, nu_h, curve, duration_s);
        nu_p * duration_s * large + small
    }
}

/// Upper end of the large-cycle integral of Jiao-Moan (in units of √m0 of the amplitude).
const Q_MAX: f64 = 14.0;
/// Intervals of the composite Simpson rule of the large-cycle integral of Jiao-Moan.
const SIMPSON_PANELS: usize = 4000;

/// Density of the sum of two independent Rayleigh variables of variances (scale²) λ1 and λ2
/// with λ1 + λ2 = 1, at q >= 0.
///
/// ```
/// use tlp_surge::fatigue::spectral::rayleigh_sum_pdf;
/// // λ2 = 0: the unit Rayleigh density q e^(-q²/2).
/// assert!((rayleigh_sum_pdf(1.0, 0.0, 1.5) - 1.5 * (-1.125f64).exp()).abs() < 1e-15);
/// ```
pub fn rayleigh_sum_pdf(l1: f64, l2: f64, q: f64) -> f64 {
    if q <= 0.0 {
        return 0.0;
    }
    if l2 <= 0.0 {
        return q * (-0.5 * q * q / l1).exp() / l1;
    }
    if l1 <= 0.0 {
        return q * (-0.5 * q * q / l2).exp() / l2;
    }
    l1 * q * (-0.5 * q * q / l1).exp()
        + l2 * q * (-0.5 * q * q / l2).exp()
        + (2.0 * PI * l1 * l2).sqrt()
            * (q * q - 1.0)
            * (-0.5 * q * q).exp()
            * (normal_cdf((l1 / l2).sqrt() * q) + normal_cdf((l2 / l1).sqrt() * q) - 1.0)
}

/// Dirlik's parameters of a spectrum (Dirlik 1985; module doc): p(Z) = D1/Q e^(-Z/Q) +
/// D2 Z/R² e^(-Z²/2R²) + D3 Z e^(-Z²/2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DirlikParameters {
    /// x_m = (m1/m0) √(m2/m4).
    pub x_m: f64,
    /// γ = m2/√(m0 m4), the irregularity factor.
    pub gamma: f64,
    /// Weight of the exponential term.
    pub d1: f64,
    /// Weight of the Rayleigh term of scale R.
    pub d2: f64,
    /// Weight of the unit Rayleigh term.
    pub d3: f64,
    /// Scale of the exponential term.
    pub q: f64,
    /// R as published (its sign kept; only R² enters the density).
    pub r: f64,
}

impl DirlikParameters {
    /// Whether every parameter (D1, D2, D3, Q, R) is a finite number: not so for a (nearly)
    /// single-frequency spectrum, where D1 or the denominator of R vanishes.
    pub fn is_finite(&self) -> bool {
        [self.d1, self.d2, self.d3, self.q, self.r]
            .iter()
            .all(|x| x.is_finite())
    }

    /// Where the spectrum is outside the validity of Dirlik's formula, in words: his fit was
    /// made on spectra for which 0 < R < 1, D1, D2, D3 >= 0 and Q > 0 (then p(Z) is a
    /// probability density). Empty when inside.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        let v = |x: f64| crate::validate::display_rounded(x, 4);
        if !self.is_finite() {
            w.push(format!(
                "Dirlik's parameters are not finite numbers for this spectrum (gamma = {}, \
                 x_m = {}): a (nearly) single-frequency spectrum; use the narrow-band result",
                v(self.gamma),
                v(self.x_m)
            ));
            return w;
        }
        if !(self.r > 0.0 && self.r < 1.0) {
            w.push(format!(
                "Dirlik's R = {} is outside (0, 1), the range of his fit (gamma = {}, x_m = \
                 {}): the spectrum is outside the formula's validity (R enters as R²)",
                v(self.r),
                v(self.gamma),
                v(self.x_m)
            ));
        }
        for (name, x) in [("D1", self.d1), ("D2", self.d2), ("D3", self.d3)] {
            if x < 0.0 {
                w.push(format!(
                    "Dirlik's weight {name} = {} is negative: p(Z) is not a probability density \
                     for this spectrum (outside the formula's validity)",
                    v(x)
                ));
            }
        }
        if self.q <= 0.0 {
            w.push(format!(
                "Dirlik's Q = {} <= 0: the exponential term is left out (outside the formula's \
                 validity)",
                v(self.q)
            ));
        }
        w
    }
}

/// Narrow-band damage of a process of variance m0 [MPa²] and up-crossing rate ν0 [Hz].
fn narrow_band_damage(m0: f64, nu0: f64, curve: &SnCurve, duration_s: f64) -> f64 {
    let scale = 2.0 * m0.sqrt(); // S = scale * Z, Z Rayleigh with unit scale
    let per_cycle: f64 = curve
        .lines()
        .iter()
        .map(|l: &Line| {
            scale.powf(l.m) * rayleigh_partial(1.0, l.m, l.s_lo / scale, l.s_hi / scale) / l.a
        })
        .sum();
    nu0 * duration_s * per_cycle
}

/// ∫_lo^hi z^m (z/σ²) e^(-z²/2σ²) dz = (2σ²)^(m/2) Γ(1+m/2) [P(1+m/2, hi²/2σ²) - P(.., lo²/2σ²)],
/// with the variance σ² given (Dirlik's R² for his Rayleigh term).
fn rayleigh_partial(variance: f64, m: f64, lo: f64, hi: f64) -> f64 {
    if variance <= 0.0 {
        return 0.0;
    }
    let a = 1.0 + 0.5 * m;
    let c = 2.0 * variance;
    let frac = incomplete_between(a, lo * lo / c, hi * hi / c);
    (c.powf(0.5 * m).ln() + ln_gamma(a)).exp() * frac
}

/// ∫_lo^hi z^m (1/Q) e^(-z/Q) dz = Q^m Γ(1+m) [P(1+m, hi/Q) - P(1+m, lo/Q)].
fn exponential_partial(q: f64, m: f64, lo: f64, hi: f64) -> f64 {
    if q <= 0.0 {
        return 0.0;
    }
    let a = 1.0 + m;
    let frac = incomplete_between(a, lo / q, hi / q);
    (m * q.ln() + ln_gamma(a)).exp() * frac
}

/// P(a, hi) - P(a, lo) computed without cancellation in either tail.
fn incomplete_between(a: f64, lo: f64, hi: f64) -> f64 {
    if hi.is_infinite() {
        return gamma_q(a, lo);
    }
    if lo > a {
        gamma_q(a, lo) - gamma_q(a, hi)
    } else {
        gamma_p(a, hi) - gamma_p(a, lo)
    }
}
