//! Environmental contours: the DNV-RP-C205 joint model of Hs and Tz, its fit to a scatter
//! diagram, and IFORM / ISORM contours for a return period.
//!
//! # The joint model (DNV-RP-C205 §3.6.3)
//!
//! - Hs [m]: 3-parameter Weibull, F(h) = 1 − exp(−((h − γ)/α)^β) for h > γ (α scale [m],
//!   β shape, γ location [m]);
//! - Tz [s] given Hs = h: log-normal, ln Tz ~ N(μ(h), σ(h)²) with μ(h) = a0 + a1 h^a2 and
//!   σ(h) = b0 + b1 e^{b2 h}.
//!
//! Built in: [`JointModel::north_atlantic`] (`dnv-rp-c205:north-atlantic`), the parameters of
//! DNV-RP-C205 Table 3-4 (α = 3.041 m, β = 1.484, γ = 0.661 m, a0 = 0.70, a1 = 1.27,
//! a2 = 0.131, b0 = 0.1334, b1 = 0.0263, b2 = −0.1906), as the project's brief gives them: no
//! independent public copy of the table was found to check them against (virocon ships the
//! model's structure, not these numbers). [`JointModel::vanem_2012`] is the model of Vanem &
//! Bitner-Gregersen (2012), whose contours are published (Haselsteiner et al. 2017) and test
//! this module.
//!
//! # Contours
//!
//! A sea state of `state_hours` has the exceedance probability α = state duration / return
//! period. IFORM: β = Φ⁻¹(1 − α); ISORM: β = √(χ²₂⁻¹(1 − α)) = √(−2 ln α). Points
//! u = β (cos θ, sin θ), θ = 2π i / N (i = 0..N−1, so θ = 0 is the largest Hs), are mapped
//! by the inverse Rosenblatt transform: h = F_H⁻¹(Φ(u1)) = γ + α (−ln Φ(−u1))^{1/β}
//! (written with the upper tail, no cancellation), Tz = exp(μ(h) + σ(h) u2).
//!
//! # Tp
//!
//! Each point's Tp is the one whose JONSWAP spectrum ([`crate::sea::Spectrum`]) has the
//! point's Tz = 2π √(m0/m2) (moments over (0, ∞)); γ_J is a number or the DNV rule
//! (3.5.5.5) from Tp/√Hs, solved together ([`TpRelation`], [`TpSolver`]).
//!
//! # Fit to a scatter diagram
//!
//! Cells (Hs class mid, period class mid, weight = count or probability). Class edges are
//! midway between consecutive class mids; the first class is open below and the last open
//! above, so the cell probabilities sum to 1. The model is fitted by **maximum likelihood
//! for grouped data**: ℓ = Σ_i W_i ln P(Hs in class i) + Σ_ij w_ij ln P(Tz in class j | Hs =
//! h_i), with the conditional taken at the Hs class mid h_i (a simplification: the Tz
//! distribution does not change much across a 1 m Hs class). The two terms are maximised
//! separately (they share no parameter) by Nelder-Mead simplex searches (restarted until the
//! optimum repeats), the Hs part over (ln α, ln β, γ), the Tz part over the six a, b
//! parameters from a least-squares start. A Tp scatter is converted to Tz through
//! [`TpRelation`] at each Hs class mid (the Tp class edges are mapped the same way). With
//! probabilities as weights the log-likelihood is per sea state; with counts it is the
//! sample's.

use super::normal::quantile as normal_quantile;
use super::{ExtremesError, HOURS_PER_YEAR};
use crate::sea::{Gamma, Renormalise, Spectrum, SpectrumKind, SpectrumSpec};
use crate::special::gamma::normal_cdf;
use serde::Serialize;
use std::f64::consts::PI;

/// The 3-parameter Weibull distribution of Hs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HsWeibull {
    /// Scale α [m].
    pub alpha: f64,
    /// Shape β.
    pub beta: f64,
    /// Location γ [m].
    pub gamma: f64,
}

/// The conditional log-normal distribution of Tz given Hs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TzLognormal {
    /// a0 of μ(h) = a0 + a1 h^a2 [ln s].
    pub a0: f64,
    /// a1 [ln s / m^a2].
    pub a1: f64,
    /// a2.
    pub a2: f64,
    /// b0 of σ(h) = b0 + b1 exp(b2 h).
    pub b0: f64,
    /// b1.
    pub b1: f64,
    /// b2 [1/m].
    pub b2: f64,
}

/// A validated Hs-Tz joint model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointModel {
    /// A name ("dnv-rp-c205:north-atlantic", "given", "fitted").
    pub name: String,
    /// Hs distribution.
    pub hs: HsWeibull,
    /// Tz given Hs.
    pub tz: TzLognormal,
}

fn domain(name: &'static str, value: f64, reason: &str) -> ExtremesError {
    ExtremesError::Model {
        name,
        value,
        reason: reason.to_string(),
    }
}

impl JointModel {
    /// Validates the parameters.
    ///
    /// # Errors
    /// [`ExtremesError::Model`] naming the parameter: α, β finite > 0; γ finite >= 0; the a's
    /// and b's finite; a2 >= 0 when γ = 0 (μ must be finite at Hs = γ); σ(h) > 0 for all
    /// h >= γ (checked at h = γ and as h → ∞, σ being monotone).
    pub fn new(name: &str, hs: HsWeibull, tz: TzLognormal) -> Result<JointModel, ExtremesError> {
        if !(hs.alpha.is_finite() && hs.alpha > 0.0) {
            return Err(domain(
                "alpha",
                hs.alpha,
                "the Hs Weibull scale must be a finite number > 0 m",
            ));
        }
        if !(hs.beta.is_finite() && hs.beta > 0.0) {
            return Err(domain(
                "beta",
                hs.beta,
                "the Hs Weibull shape must be a finite number > 0",
            ));
        }
        if !(hs.gamma.is_finite() && hs.gamma >= 0.0) {
            return Err(domain(
                "gamma",
                hs.gamma,
                "the Hs Weibull location must be a finite number >= 0 m",
            ));
        }
        for (n, v) in [
            ("a0", tz.a0),
            ("a1", tz.a1),
            ("a2", tz.a2),
            ("b0", tz.b0),
            ("b1", tz.b1),
            ("b2", tz.b2),
        ] {
            if !v.is_finite() {
                return Err(domain(n, v, "must be a finite number"));
            }
        }
        if hs.gamma == 0.0 && tz.a2 < 0.0 {
            return Err(domain(
                "a2",
                tz.a2,
                "must be >= 0 when the Hs location gamma is 0 (mu(h) = a0 + a1 h^a2 is infinite at h = 0)",
            ));
        }
        let s0 = tz.b0 + tz.b1 * (tz.b2 * hs.gamma).exp();
        let s_inf = if tz.b2 < 0.0 || tz.b1 == 0.0 {
            tz.b0
        } else if tz.b2 == 0.0 {
            tz.b0 + tz.b1
        } else if tz.b1 > 0.0 {
            f64::INFINITY
        } else {
            f64::NEG_INFINITY
        };
        if !(s0 > 0.0) {
            return Err(domain(
                "b0",
                tz.b0,
                &format!("sigma(h) = b0 + b1 exp(b2 h) = {s0} at h = gamma: must be > 0"),
            ));
        }
        if !(s_inf > 0.0 || (s_inf == 0.0 && tz.b1 > 0.0 && tz.b2 < 0.0)) {
            return Err(domain(
                "b0",
                tz.b0,
                &format!("sigma(h) = b0 + b1 exp(b2 h) tends to {s_inf} as h grows: must stay > 0"),
            ));
        }
        Ok(JointModel {
            name: name.to_string(),
            hs,
            tz,
        })
    }

    /// DNV-RP-C205 Table 3-4, North Atlantic (see the module doc about its source).
    pub fn north_atlantic() -> JointModel {
        JointModel {
            name: "dnv-rp-c205:north-atlantic".to_string(),
            hs: HsWeibull {
                alpha: 3.041,
                beta: 1.484,
                gamma: 0.661,
            },
            tz: TzLognormal {
                a0: 0.70,
                a1: 1.27,
                a2: 0.131,
                b0: 0.1334,
                b1: 0.0263,
                b2: -0.1906,
            },
        }
    }

    /// Vanem & Bitner-Gregersen (2012, Appl. Ocean Res. 37, 186-201), the model of virocon's
    /// tests: α = 2.776, β = 1.471, γ = 0.8888; μ = 0.1 + 1.489 h^0.1901,
    /// σ = 0.04 + 0.1748 e^{−0.2243 h}.
    pub fn vanem_2012() -> JointModel {
        JointModel {
            name: "vanem-2012".to_string(),
            hs: HsWeibull {
                alpha: 2.776,
                beta: 1.471,
                gamma: 0.8888,
            },
            tz: TzLognormal {
                a0: 0.1,
                a1: 1.489,
                a2: 0.1901,
                b0: 0.04,
                b1: 0.1748,
                b2: -0.2243,
            },
        }
    }

    /// A built-in model by name: `dnv-rp-c205:north-atlantic` or `vanem-2012`.
    ///
    /// # Errors
    /// [`ExtremesError::UnknownName`] for an unknown name.
    pub fn by_name(name: &str) -> Result<JointModel, ExtremesError> {
        match name.trim().to_ascii_lowercase().as_str() {
            "dnv-rp-c205:north-atlantic" => Ok(Self::north_atlantic()),
            "vanem-2012" => Ok(Self::vanem_2012()),
            _ => Err(ExtremesError::UnknownName {
                what: "model",
                given: name.to_string(),
                expected: "dnv-rp-c205:north-atlantic or vanem-2012",
            }),
        }
    }

    /// F_H(h).
    pub fn hs_cdf(&self, h: f64) -> f64 {
        let w = &self.hs;
        if h <= w.gamma {
            return 0.0;
        }
        -(-((h - w.gamma) / w.alpha).powf(w.beta)).exp_m1()
    }
    /// 1 − F_H(h).
    pub fn hs_exceedance(&self, h: f64) -> f64 {
        let w = &self.hs;
        if h <= w.gamma {
            return 1.0;
        }
        (-((h - w.gamma) / w.alpha).powf(w.beta)).exp()
    }
    /// The Hs exceeded with probability `q` (0 < q ≤ 1): γ + α (−ln q)^{1/β}.
    pub fn hs_upper_quantile(&self, q: f64) -> f64 {
        let w = &self.hs;
        w.gamma + w.alpha * (-q.ln()).powf(1.0 / w.beta)
    }
    /// μ(h) = a0 + a1 h^a2.
    pub fn mu(&self, h: f64) -> f64 {
        self.tz.a0 + self.tz.a1 * h.powf(self.tz.a2)
    }
    /// σ(h) = b0 + b1 e^{b2 h}.
    pub fn sigma(&self, h: f64) -> f64 {
        self.tz.b0 + self.tz.b1 * (self.tz.b2 * h).exp()
    }
    /// P(Tz ≤ t | Hs = h).
    pub fn tz_cdf(&self, h: f64, t: f64) -> f64 {
        if t <= 0.0 {
            return 0.0;
        }
        normal_cdf((t.ln() - self.mu(h)) / self.sigma(h))
    }
    /// The inverse Rosenblatt transform of standard normal (u1, u2): (Hs [m], Tz [s]).
    pub fn from_standard_normal(&self, u1: f64, u2: f64) -> (f64, f64) {
        let h = self.hs_upper_quantile(normal_cdf(-u1));
        let t = (self.mu(h) + self.sigma(h) * u2).exp();
        (h, t)
    }
}

/// Contour methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum ContourMethod {
    /// Inverse first-order reliability method: β = Φ⁻¹(1 − α).
    Iform,
    /// Inverse second-order reliability method: β = √(χ²₂⁻¹(1 − α)) = √(−2 ln α).
    Isorm,
}

impl ContourMethod {
    /// The CLI name.
    pub fn name(self) -> &'static str {
        match self {
            ContourMethod::Iform => "iform",
            ContourMethod::Isorm => "isorm",
        }
    }
    /// The reliability index for exceedance probability α.
    pub fn beta(self, alpha: f64) -> f64 {
        match self {
            ContourMethod::Iform => -normal_quantile(alpha),
            ContourMethod::Isorm => (-2.0 * alpha.ln()).sqrt(),
        }
    }
}

impl std::str::FromStr for ContourMethod {
    type Err = ExtremesError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "iform" => Ok(ContourMethod::Iform),
            "isorm" => Ok(ContourMethod::Isorm),
            _ => Err(ExtremesError::UnknownName {
                what: "method",
                given: s.to_string(),
                expected: "iform or isorm",
            }),
        }
    }
}

/// The relation between Tz and Tp of the JONSWAP spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TpRelation {
    /// The peak enhancement factor: a number or the DNV rule.
    pub gamma: Gamma,
}

impl Default for TpRelation {
    fn default() -> Self {
        Self { gamma: Gamma::Dnv }
    }
}

impl TpRelation {
    /// Tz [s] of the JONSWAP spectrum with `hs` [m], `tp` [s].
    ///
    /// # Errors
    /// As [`Spectrum::new`].
    pub fn tz(&self, hs: f64, tp: f64) -> Result<f64, ExtremesError> {
        let s = Spectrum::new(SpectrumSpec {
            kind: SpectrumKind::Jonswap,
            hs_m: hs,
            tp_s: tp,
            gamma: self.gamma,
            renormalise: Renormalise::No,
        })?;
        Ok(s.tz())
    }
    /// The Tp [s] whose spectrum has Tz = `tz` [s] at `hs` [m] (bisection on [tz, 2 tz] to
    /// 1e-12 relative).
    ///
    /// # Errors
    /// As [`Spectrum::new`]; [`ExtremesError::NoConvergence`] without a bracket.
    pub fn tp(&self, hs: f64, tz: f64) -> Result<f64, ExtremesError> {
        let f = |tp: f64| -> Result<f64, ExtremesError> { Ok(self.tz(hs, tp)? - tz) };
        let (mut lo, mut hi) = (tz, 2.0 * tz);
        if f(lo)? > 0.0 || f(hi)? < 0.0 {
            return Err(ExtremesError::NoConvergence {
                what: "Tp from Tz",
                detail: format!("no Tp in [{lo}, {hi}] s has Tz = {tz} s at Hs = {hs} m"),
            });
        }
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if f(mid)? < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-12 * hi {
                break;
            }
        }
        Ok(0.5 * (lo + hi))
    }
}

/// A fast Tp-from-Tz solver for many points: Tz/Tp of the JONSWAP spectrum depends on γ_J
/// only, so it is tabulated once (one spectrum for a fixed γ_J; 57 values of φ = Tp/√Hs on
/// the DNV rule's transition 3.6 < φ < 5, interpolated linearly), the root is bracketed on
/// the table and then polished by secant steps on the exact spectrum to 1e-13 relative.
#[derive(Debug, Clone)]
pub struct TpSolver {
    rel: TpRelation,
    // (φ, Tz/Tp) nodes for the DNV rule; one node for a fixed γ
    nodes: Vec<(f64, f64)>,
}

impl TpSolver {
    const NODES: usize = 57;
    /// Builds the table.
    ///
    /// # Errors
    /// As [`Spectrum::new`] (a γ outside 1..20).
    pub fn new(rel: TpRelation) -> Result<TpSolver, ExtremesError> {
        let ratio = |g: f64| -> Result<f64, ExtremesError> {
            TpRelation {
                gamma: Gamma::Value(g),
            }
            .tz(1.0, 1.0)
        };
        let nodes = match rel.gamma {
            Gamma::Value(g) => vec![(0.0, ratio(g)?)],
            Gamma::Dnv => (0..Self::NODES)
                .map(|i| {
                    let phi = 3.6 + 1.4 * i as f64 / (Self::NODES - 1) as f64;
                    Ok((phi, ratio(Gamma::dnv_rule(1.0, phi))?))
                })
                .collect::<Result<_, ExtremesError>>()?,
        };
        Ok(TpSolver { rel, nodes })
    }
    fn ratio_at(&self, phi: f64) -> f64 {
        let n = &self.nodes;
        if n.len() == 1 || phi <= n[0].0 {
            return n[0].1;
        }
        if phi >= n[n.len() - 1].0 {
            return n[n.len() - 1].1;
        }
        let i = n.partition_point(|p| p.0 <= phi).clamp(1, n.len() - 1);
        let f = (phi - n[i - 1].0) / (n[i].0 - n[i - 1].0);
        n[i - 1].1 + f * (n[i].1 - n[i - 1].1)
    }
    /// The Tp [s] with Tz(Hs, Tp) = `tz` [s] at `hs` [m].
    ///
    /// # Errors
    /// As [`Spectrum::new`].
    pub fn tp(&self, hs: f64, tz: f64) -> Result<f64, ExtremesError> {
        let sq = hs.sqrt();
        // g(tp) = tp r(tp/√Hs) − tz on the table: increasing in tp
        let g = |tp: f64| tp * self.ratio_at(tp / sq) - tz;
        let (mut lo, mut hi) = (tz, 2.0 * tz);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if g(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
            if hi - lo <= 1e-15 * hi {
                break;
            }
        }
        // secant polish on the exact spectrum
        let f = |tp: f64| -> Result<f64, ExtremesError> { Ok(self.rel.tz(hs, tp)? - tz) };
        let mut x0 = 0.5 * (lo + hi);
        let mut f0 = f(x0)?;
        let mut x1 = x0 * (1.0 + 1e-6);
        for _ in 0..8 {
            if f0 == 0.0 {
                return Ok(x0);
            }
            let f1 = f(x1)?;
            if f1.to_bits() == f0.to_bits() {
                break;
            }
            let x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
            (x0, f0, x1) = (x1, f1, x2);
            if (x1 - x0).abs() <= 1e-13 * x1 {
                break;
            }
        }
        Ok(x1)
    }
}

/// What contour to compute.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContourSpec {
    /// Return period [years].
    pub return_period_years: f64,
    /// Sea-state duration [h] (default 3).
    pub state_hours: f64,
    /// Method (default IFORM).
    pub method: ContourMethod,
    /// Number of points N (>= 4, default 72: every 5 degrees).
    pub points: usize,
}

impl Default for ContourSpec {
    fn default() -> Self {
        Self {
            return_period_years: 50.0,
            state_hours: 3.0,
            method: ContourMethod::Iform,
            points: 72,
        }
    }
}

/// One contour point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContourPoint {
    /// Hs [m].
    pub hs: f64,
    /// Tz [s].
    pub tz: f64,
    /// Tp [s] ([`TpRelation`]).
    pub tp: f64,
    /// Angle θ on the β circle [rad].
    pub angle: f64,
}

/// A contour.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Contour {
    /// Method.
    pub method: ContourMethod,
    /// Return period [years].
    pub return_period_years: f64,
    /// Sea-state duration [h].
    pub state_hours: f64,
    /// Exceedance probability per sea state α.
    pub alpha: f64,
    /// Radius β of the circle in standard normal space.
    pub beta: f64,
    /// Largest Hs on the contour (θ = 0) [m].
    pub hs_max: f64,
    /// Tz at the largest Hs [s].
    pub tz_at_hs_max: f64,
    /// Tp at the largest Hs [s].
    pub tp_at_hs_max: f64,
    /// The points, θ = 2π i / N.
    pub points: Vec<ContourPoint>,
}

/// The exceedance probability α = state hours / (return period in hours).
///
/// # Errors
/// [`ExtremesError::Invalid`] for values not finite and > 0; [`ExtremesError::ReturnPeriod`]
/// when the return period is not longer than the state.
pub fn exceedance_probability(
    return_period_years: f64,
    state_hours: f64,
) -> Result<f64, ExtremesError> {
    crate::validate::positive(
        "return_period",
        return_period_years,
        "a finite number > 0 years",
    )?;
    crate::validate::positive("state_hours", state_hours, "a finite number > 0 h")?;
    let alpha = state_hours / (return_period_years * HOURS_PER_YEAR);
    if alpha >= 1.0 {
        return Err(ExtremesError::ReturnPeriod {
            return_period_years,
            state_hours,
        });
    }
    Ok(alpha)
}

/// The contour of `model` for `spec`.
///
/// ```
/// use tlp_surge::extremes::contour::{contour, ContourSpec, JointModel, TpRelation};
/// let c = contour(&JointModel::vanem_2012(), &ContourSpec { return_period_years: 25.0,
///     points: 180, ..Default::default() }, &TpRelation::default())?;
/// assert!((c.hs_max - 15.23).abs() < 0.05); // Haselsteiner et al. (2017)
/// # Ok::<(), tlp_surge::extremes::ExtremesError>(())
/// ```
///
/// # Errors
/// As [`exceedance_probability`]; [`ExtremesError::Invalid`] for fewer than 4 points; as
/// [`TpRelation::tp`].
pub fn contour(
    model: &JointModel,
    spec: &ContourSpec,
    tp: &TpRelation,
) -> Result<Contour, ExtremesError> {
    let alpha = exceedance_probability(spec.return_period_years, spec.state_hours)?;
    if spec.points < 4 || spec.points > 100_000 {
        return Err(crate::InvalidParameter::new(
            "points",
            spec.points as f64,
            "an integer from 4 to 100000",
        )
        .into());
    }
    let beta = spec.method.beta(alpha);
    let solver = TpSolver::new(*tp)?;
    let mut points = Vec::with_capacity(spec.points);
    for i in 0..spec.points {
        let th = 2.0 * PI * i as f64 / spec.points as f64;
        let (hs, tz) = model.from_standard_normal(beta * th.cos(), beta * th.sin());
        points.push(ContourPoint {
            hs,
            tz,
            tp: solver.tp(hs, tz)?,
            angle: th,
        });
    }
    let p0 = points[0];
    Ok(Contour {
        method: spec.method,
        return_period_years: spec.return_period_years,
        state_hours: spec.state_hours,
        alpha,
        beta,
        hs_max: p0.hs,
        tz_at_hs_max: p0.tz,
        tp_at_hs_max: p0.tp,
        points,
    })
}

/// Which period a scatter diagram gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PeriodKind {
    /// Mean zero-up-crossing period Tz.
    Tz,
    /// Peak period Tp.
    Tp,
}

/// One cell of a scatter diagram.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScatterCell {
    /// Hs class mid [m].
    pub hs: f64,
    /// Period class mid [s] (Tz or Tp).
    pub period: f64,
    /// Count or probability (>= 0).
    pub weight: f64,
}

/// A fitted joint model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FitResult {
    /// The model (name "fitted").
    pub model: JointModel,
    /// Total log-likelihood ℓ_H + ℓ_T.
    pub log_likelihood: f64,
    /// ℓ_H of the Hs classes.
    pub hs_log_likelihood: f64,
    /// ℓ_T of the Tz classes given Hs.
    pub tz_log_likelihood: f64,
    /// Hs classes.
    pub hs_classes: usize,
    /// Period classes.
    pub period_classes: usize,
    /// Sum of the weights.
    pub total_weight: f64,
    /// Period kind of the scatter.
    pub period: PeriodKind,
}

fn class_edges(mids: &[f64]) -> Vec<f64> {
    let mut e = vec![f64::NEG_INFINITY];
    for w in mids.windows(2) {
        e.push(0.5 * (w[0] + w[1]));
    }
    e.push(f64::INFINITY);
    e
}

fn unique_sorted(v: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut u: Vec<f64> = v.collect();
    u.sort_by(f64::total_cmp);
    u.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs().max(1.0));
    u
}

fn class_of(mids: &[f64], x: f64) -> usize {
    mids.iter()
        .enumerate()
        .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
        .map_or(0, |(i, _)| i)
}

/// Nelder-Mead minimisation of `f` from `x0` with initial steps `step`; restarts from the
/// best point until the value stops improving (relative 1e-13) or 20 restarts.
#[allow(clippy::needless_range_loop)] // simplex vertices by index, as in the textbook
pub(crate) fn nelder_mead(f: &dyn Fn(&[f64]) -> f64, x0: &[f64], step: &[f64]) -> (Vec<f64>, f64) {
    let n = x0.len();
    let mut best = x0.to_vec();
    let mut fbest = f(&best);
    for _restart in 0..20 {
        let mut simplex: Vec<Vec<f64>> = vec![best.clone()];
        for i in 0..n {
            let mut p = best.clone();
            p[i] += step[i];
            simplex.push(p);
        }
        let mut fs: Vec<f64> = simplex.iter().map(|p| f(p)).collect();
        for _ in 0..20_000 {
            let mut idx: Vec<usize> = (0..=n).collect();
            idx.sort_by(|&a, &b| fs[a].total_cmp(&fs[b]));
            simplex = idx.iter().map(|&i| simplex[i].clone()).collect();
            fs = idx.iter().map(|&i| fs[i]).collect();
            let spread = (fs[n] - fs[0]).abs();
            if spread <= 1e-15 * (fs[0].abs() + 1e-300) {
                break;
            }
            let centroid: Vec<f64> = (0..n)
                .map(|j| simplex[..n].iter().map(|p| p[j]).sum::<f64>() / n as f64)
                .collect();
            let at = |t: f64| -> Vec<f64> {
                (0..n)
                    .map(|j| centroid[j] + t * (simplex[n][j] - centroid[j]))
                    .collect()
            };
            let xr = at(-1.0);
            let fr = f(&xr);
            if fr < fs[0] {
                let xe = at(-2.0);
                let fe = f(&xe);
                if fe < fr {
                    simplex[n] = xe;
                    fs[n] = fe;
                } else {
                    simplex[n] = xr;
                    fs[n] = fr;
                }
            } else if fr < fs[n - 1] {
                simplex[n] = xr;
                fs[n] = fr;
            } else {
                let (xc, fc) = if fr < fs[n] {
                    let x = at(-0.5);
                    let v = f(&x);
                    (x, v)
                } else {
                    let x = at(0.5);
                    let v = f(&x);
                    (x, v)
                };
                if fc < fs[n].min(fr) {
                    simplex[n] = xc;
                    fs[n] = fc;
                } else {
                    for i in 1..=n {
                        for j in 0..n {
                            simplex[i][j] = simplex[0][j] + 0.5 * (simplex[i][j] - simplex[0][j]);
                        }
                        fs[i] = f(&simplex[i]);
                    }
                }
            }
        }
        let i0 = (0..=n)
            .min_by(|&a, &b| fs[a].total_cmp(&fs[b]))
            .unwrap_or(0);
        let improved = fs[i0] < fbest - 1e-13 * fbest.abs();
        if fs[i0] <= fbest {
            best = simplex[i0].clone();
            fbest = fs[i0];
        }
        if !improved {
            break;
        }
    }
    (best, fbest)
}

/// Fits the joint model to a scatter diagram by grouped maximum likelihood (module doc).
///
/// # Errors
/// [`ExtremesError::Scatter`] for fewer than three Hs classes with weight, a negative or
/// non-finite weight or class value, or all weights zero; [`ExtremesError::NoConvergence`]
/// when no admissible parameters are found.
pub fn fit(
    cells: &[ScatterCell],
    period: PeriodKind,
    tp: &TpRelation,
) -> Result<FitResult, ExtremesError> {
    let bad = |reason: String| ExtremesError::Scatter { reason };
    for (i, c) in cells.iter().enumerate() {
        if !(c.hs.is_finite() && c.hs > 0.0 && c.period.is_finite() && c.period > 0.0) {
            return Err(bad(format!(
                "cell {}: hs = {}, period = {}: both must be finite numbers > 0",
                i + 1,
                c.hs,
                c.period
            )));
        }
        if !(c.weight.is_finite() && c.weight >= 0.0) {
            return Err(bad(format!(
                "cell {}: weight = {} must be >= 0",
                i + 1,
                c.weight
            )));
        }
    }
    let used: Vec<&ScatterCell> = cells.iter().filter(|c| c.weight > 0.0).collect();
    let hs_mids = unique_sorted(used.iter().map(|c| c.hs));
    if hs_mids.len() < 3 {
        return Err(bad(format!(
            "{} Hs class(es) with a non-zero weight: at least 3 are needed to fit the \
             3-parameter Weibull distribution",
            hs_mids.len()
        )));
    }
    let t_mids = unique_sorted(used.iter().map(|c| c.period));
    let he = class_edges(&hs_mids);
    let te = class_edges(&t_mids);
    let nh = hs_mids.len();
    let nt = t_mids.len();
    let mut w = vec![vec![0.0; nt]; nh];
    for c in &used {
        w[class_of(&hs_mids, c.hs)][class_of(&t_mids, c.period)] += c.weight;
    }
    let row: Vec<f64> = w.iter().map(|r| r.iter().sum()).collect();
    let total: f64 = row.iter().sum();
    // Tz edges per Hs class (converted from Tp when needed)
    let mut tz_edges = vec![te.clone(); nh];
    if period == PeriodKind::Tp {
        for (i, edges) in tz_edges.iter_mut().enumerate() {
            for e in edges.iter_mut() {
                if e.is_finite() {
                    *e = tp.tz(hs_mids[i], *e)?;
                }
            }
        }
    }
    // Hs part
    let hs_ll = |a: f64, b: f64, g: f64| -> f64 {
        let m = JointModel {
            name: String::new(),
            hs: HsWeibull {
                alpha: a,
                beta: b,
                gamma: g,
            },
            tz: JointModel::north_atlantic().tz,
        };
        let mut s = 0.0;
        for i in 0..nh {
            if row[i] == 0.0 {
                continue;
            }
            let p = if he[i + 1].is_finite() {
                if he[i].is_finite() {
                    m.hs_exceedance(he[i]) - m.hs_exceedance(he[i + 1])
                } else {
                    m.hs_cdf(he[i + 1])
                }
            } else {
                m.hs_exceedance(he[i])
            };
            if !(p > 0.0) {
                return f64::NEG_INFINITY;
            }
            s += row[i] * p.ln();
        }
        s
    };
    let cost_h = |x: &[f64]| {
        let (a, b, g) = (x[0].exp(), x[1].exp(), x[2]);
        if g < 0.0 {
            return f64::INFINITY;
        }
        let v = -hs_ll(a, b, g);
        if v.is_nan() {
            f64::INFINITY
        } else {
            v
        }
    };
    let mean_h = (0..nh).map(|i| row[i] * hs_mids[i]).sum::<f64>() / total;
    let g0 = 0.5 * he[1].min(hs_mids[0]).max(0.0);
    let x0 = [((mean_h - g0).max(0.1)).ln(), 1.5f64.ln(), g0];
    let (xh, fh) = nelder_mead(&cost_h, &x0, &[0.2, 0.2, 0.1 * g0.max(0.1)]);
    if !fh.is_finite() {
        return Err(ExtremesError::NoConvergence {
            what: "Hs Weibull fit",
            detail: "no parameters give every used Hs class a non-zero probability".into(),
        });
    }
    let hsw = HsWeibull {
        alpha: xh[0].exp(),
        beta: xh[1].exp(),
        gamma: xh[2],
    };
    // Tz part
    let tz_ll = |p: &[f64]| -> f64 {
        let mut s = 0.0;
        for i in 0..nh {
            if row[i] == 0.0 {
                continue;
            }
            let h = hs_mids[i];
            let mu = p[0] + p[1] * h.powf(p[2]);
            let sg = p[3] + p[4] * (p[5] * h).exp();
            if !(sg > 0.0 && mu.is_finite()) {
                return f64::NEG_INFINITY;
            }
            let z = |t: f64| (t.ln() - mu) / sg;
            for j in 0..nt {
                if w[i][j] == 0.0 {
                    continue;
                }
                let (lo, hi) = (tz_edges[i][j], tz_edges[i][j + 1]);
                let pr = if !lo.is_finite() {
                    normal_cdf(z(hi))
                } else if !hi.is_finite() {
                    normal_cdf(-z(lo))
                } else if z(lo) > 0.0 {
                    normal_cdf(-z(lo)) - normal_cdf(-z(hi))
                } else {
                    normal_cdf(z(hi)) - normal_cdf(z(lo))
                };
                if !(pr > 0.0) {
                    return f64::NEG_INFINITY;
                }
                s += w[i][j] * pr.ln();
            }
        }
        s
    };
    // start: per-row moments of ln Tz at the class mids, then least squares for a and b
    let mut rows = Vec::new();
    for i in 0..nh {
        if row[i] == 0.0 {
            continue;
        }
        let h = hs_mids[i];
        let mids: Vec<f64> = (0..nt)
            .map(|j| {
                let m = t_mids[j];
                if period == PeriodKind::Tp {
                    tp.tz(h, m).unwrap_or(m / 1.3)
                } else {
                    m
                }
            })
            .collect();
        let m = (0..nt).map(|j| w[i][j] * mids[j].ln()).sum::<f64>() / row[i];
        let v = (0..nt)
            .map(|j| w[i][j] * (mids[j].ln() - m).powi(2))
            .sum::<f64>()
            / row[i];
        rows.push((h, m, v.sqrt().max(0.02), row[i]));
    }
    type Row = (f64, f64, f64, f64);
    let ls = |g: &dyn Fn(f64) -> f64, y: &dyn Fn(&Row) -> f64| {
        // weighted least squares y = c0 + c1 g(h)
        let (mut sw, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for r in &rows {
            let (x, yy, ww) = (g(r.0), y(r), r.3);
            sw += ww;
            sx += ww * x;
            sy += ww * yy;
            sxx += ww * x * x;
            sxy += ww * x * yy;
        }
        let d = sw * sxx - sx * sx;
        if d.abs() < 1e-300 {
            return (sy / sw, 0.0, f64::INFINITY);
        }
        let c1 = (sw * sxy - sx * sy) / d;
        let c0 = (sy - c1 * sx) / sw;
        let res: f64 = rows
            .iter()
            .map(|r| r.3 * (y(r) - c0 - c1 * g(r.0)).powi(2))
            .sum();
        (c0, c1, res)
    };
    let mut start = [0.7, 1.27, 0.131, 0.1334, 0.0263, -0.1906];
    let mut best = f64::INFINITY;
    for k in 1..40 {
        let a2 = 0.025 * k as f64;
        let (c0, c1, r) = ls(&|h| h.powf(a2), &|r| r.1);
        if r < best {
            best = r;
            start[0] = c0;
            start[1] = c1;
            start[2] = a2;
        }
    }
    let mut best = f64::INFINITY;
    for k in 1..40 {
        let b2 = -0.025 * k as f64;
        let (c0, c1, r) = ls(&|h| (b2 * h).exp(), &|r| r.2);
        if r < best && (0..rows.len()).all(|i| c0 + c1 * (b2 * rows[i].0).exp() > 0.0) {
            best = r;
            start[3] = c0;
            start[4] = c1;
            start[5] = b2;
        }
    }
    if tz_ll(&start) == f64::NEG_INFINITY {
        start[3] = rows.iter().map(|r| r.2).fold(0.0, f64::max);
        start[4] = 0.0;
    }
    let cost_t = |p: &[f64]| {
        let v = -tz_ll(p);
        if v.is_nan() {
            f64::INFINITY
        } else {
            v
        }
    };
    let (xt, ft) = nelder_mead(&cost_t, &start, &[0.05, 0.05, 0.02, 0.01, 0.01, 0.02]);
    if !ft.is_finite() {
        return Err(ExtremesError::NoConvergence {
            what: "Tz log-normal fit",
            detail: "no parameters give every used cell a non-zero probability".into(),
        });
    }
    let tzl = TzLognormal {
        a0: xt[0],
        a1: xt[1],
        a2: xt[2],
        b0: xt[3],
        b1: xt[4],
        b2: xt[5],
    };
    let model = JointModel::new("fitted", hsw, tzl)?;
    Ok(FitResult {
        model,
        log_likelihood: -fh - ft,
        hs_log_likelihood: -fh,
        tz_log_likelihood: -ft,
        hs_classes: nh,
        period_classes: nt,
        total_weight: total,
        period,
    })
}
