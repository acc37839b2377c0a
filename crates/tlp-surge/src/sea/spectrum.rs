//! Wave spectra: Pierson-Moskowitz and JONSWAP (DNV-RP-C205 form), one-sided, in rad/s.
//!
//! S(ω) [m² s/rad] is the one-sided wave-elevation power spectral density: the variance of the
//! elevation is m0 = ∫₀^∞ S(ω) dω [m²].
//!
//! - Pierson-Moskowitz (DNV-RP-C205 eq 3.5.5.1):
//!   S_PM(ω) = (5/16) Hs² ωp⁴ ω⁻⁵ exp(−(5/4)(ωp/ω)⁴), ωp = 2π/Tp.
//! - JONSWAP (DNV-RP-C205 eq 3.5.5.3): S_J(ω) = A_γ S_PM(ω) γ^exp(−(ω−ωp)²/(2σ²ωp²)) with
//!   A_γ = 1 − 0.287 ln γ and σ = 0.07 for ω ≤ ωp, 0.09 above.
//!
//! A_γ is an approximation: for γ ≠ 1 the spectrum's own Hs_m0 = 4 √m0 differs from the input
//! Hs by its error (−0.11 % at γ = 2, +0.12 % at γ = 3.3, −0.88 % at γ = 7). [`Renormalise::ToHs`] rescales S so that
//! Hs_m0 = Hs exactly; the default [`Renormalise::No`] keeps the DNV form as written.
//!
//! Moments m_n = ∫₀^∞ ωⁿ S(ω) dω are computed to better than 1e-10 relative for n = 0..3
//! (tested against the PM closed form and two independent quadratures): composite
//! 20-point Gauss-Legendre over [ωp/4, 8 ωp] (split at ωp, where σ jumps), plus the tail above
//! 8 ωp in closed form (the peak factor there is 1 to 1e-300, so the tail is A_γ times a PM tail,
//! a lower incomplete gamma function evaluated by its series), and nothing below ωp/4
//! (S < 1e-130 m² s there). m_n does not exist for n ≥ 4 (the ω⁻⁵ tail);
//! [`Spectrum::moment_below`] gives any moment up to a stated cutoff.

use super::SeaError;
use crate::numeric::GaussLegendre;
use crate::validate::{positive, InvalidParameter};
use serde::Serialize;
use std::f64::consts::PI;

/// Which spectral shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum SpectrumKind {
    /// Pierson-Moskowitz (fully developed sea; JONSWAP with γ = 1).
    Pm,
    /// JONSWAP, DNV-RP-C205 form.
    Jonswap,
}

impl SpectrumKind {
    /// The name used in case files and on the command line (`pm`, `jonswap`).
    pub fn name(self) -> &'static str {
        match self {
            SpectrumKind::Pm => "pm",
            SpectrumKind::Jonswap => "jonswap",
        }
    }
}

impl std::str::FromStr for SpectrumKind {
    type Err = SeaError;
    /// Parses `pm` or `jonswap` (ASCII case-insensitive).
    fn from_str(s: &str) -> Result<Self, SeaError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "pm" | "pierson-moskowitz" => Ok(SpectrumKind::Pm),
            "jonswap" => Ok(SpectrumKind::Jonswap),
            _ => Err(SeaError::UnknownName {
                what: "spectrum",
                given: s.to_string(),
                expected: "pm, jonswap",
            }),
        }
    }
}

/// The peak enhancement factor γ: a number, or the DNV-RP-C205 (3.5.5.5) / IEC 61400-3 rule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Gamma {
    /// A given value γ >= 1.
    Value(f64),
    /// γ from φ = Tp / √Hs (Tp in s, Hs in m): 5 for φ ≤ 3.6, exp(5.75 − 1.15 φ) for
    /// 3.6 < φ < 5, 1 for φ ≥ 5.
    Dnv,
}

impl Gamma {
    /// The DNV rule's γ for `hs` [m] and `tp` [s].
    ///
    /// ```
    /// use tlp_surge::sea::Gamma;
    /// assert!((Gamma::dnv_rule(6.0, 10.0) - (5.75f64 - 1.15 * 10.0 / 6f64.sqrt()).exp()).abs() < 1e-12);
    /// assert!((Gamma::dnv_rule(6.0, 8.0) - 5.0).abs() < 1e-15);
    /// assert!((Gamma::dnv_rule(1.0, 12.0) - 1.0).abs() < 1e-15);
    /// ```
    pub fn dnv_rule(hs: f64, tp: f64) -> f64 {
        let phi = tp / hs.sqrt();
        if phi <= 3.6 {
            5.0
        } else if phi < 5.0 {
            (5.75 - 1.15 * phi).exp()
        } else {
            1.0
        }
    }
}

/// Whether to rescale the spectrum so that 4 √m0 equals the input Hs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Renormalise {
    /// Keep the DNV form with A_γ as written (default).
    #[default]
    No,
    /// Multiply S by Hs² / (16 m0), so Hs_m0 = Hs exactly.
    ToHs,
}

/// Parameters of a spectrum; see [`Spectrum::new`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumSpec {
    /// Shape.
    pub kind: SpectrumKind,
    /// Significant wave height Hs [m], > 0.
    pub hs_m: f64,
    /// Peak period Tp [s], > 0 (ωp = 2π/Tp rad/s).
    pub tp_s: f64,
    /// Peak enhancement factor (ignored, and reported as 1, for [`SpectrumKind::Pm`]).
    pub gamma: Gamma,
    /// Rescaling (default none).
    pub renormalise: Renormalise,
}

/// A validated one-sided wave spectrum S(ω) [m² s/rad], ω in rad/s.
///
/// ```
/// use tlp_surge::sea::{Gamma, Renormalise, Spectrum, SpectrumKind, SpectrumSpec};
/// let s = Spectrum::new(SpectrumSpec {
///     kind: SpectrumKind::Pm, hs_m: 6.0, tp_s: 10.0,
///     gamma: Gamma::Value(1.0), renormalise: Renormalise::No,
/// })?;
/// assert!((s.m0() - 36.0 / 16.0).abs() < 1e-12); // Hs²/16
/// assert!((s.hs_m0() - 6.0).abs() < 1e-12);
/// # Ok::<(), tlp_surge::sea::SeaError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spectrum {
    kind: SpectrumKind,
    hs: f64,
    tp: f64,
    wp: f64,
    gamma: f64,
    a_gamma: f64,
    scale: f64,
    moments: [f64; 4],
}

/// Upper end of the quadrature range, in units of ωp (the closed-form tail starts here).
const TAIL_START: f64 = 8.0;
/// Lower end of the quadrature range, in units of ωp (S below is < 1e-130 of its peak).
const LOW_END: f64 = 0.25;

/// Largest significant wave height a spectrum accepts [m]: five times the largest measured
/// (about 20 m); above it the loads and responses overflow rather than mean anything.
pub const MAX_HS_M: f64 = 100.0;

/// Smallest significant wave height a spectrum accepts [m]: a micrometre, far below any sea
/// (the calm-sea tests use 1 mm); from about 1e-150 m the spectrum's moments (m0 = Hs²/16)
/// underflow and the record's statistics, the extremes' m0 and the frequency cutoff come out
/// 0 or NaN and were refused naming them instead of `hs`.
pub const MIN_HS_M: f64 = 1e-6;

/// Range of peak periods a spectrum accepts [s]: ocean waves have 1-30 s. Outside it the
/// spectral peak 2 pi / Tp leaves every frequency grid: a Tp of 5e-324 or 9e-288 s failed as
/// "the stiffness matrix is singular" or "invalid omega = 2.3e287" (exit 1), 1e300 s as
/// "invalid m0 = 0", and `rao` printed a response to no sea.
pub const TP_RANGE_S: (f64, f64) = (0.5, 100.0);

impl Spectrum {
    /// Validates the parameters and computes the moments m0..m3.
    ///
    /// # Errors
    /// [`SeaError::Invalid`] naming `hs` (finite, in [[`MIN_HS_M`], [`MAX_HS_M`]] m), `tp` (in [`TP_RANGE_S`]) or `gamma`
    /// (finite, 1 ≤ γ ≤ 20).
    pub fn new(spec: SpectrumSpec) -> Result<Spectrum, SeaError> {
        let hs = positive("hs", spec.hs_m, "a finite number > 0 m")?;
        if !(MIN_HS_M..=MAX_HS_M).contains(&hs) {
            return Err(crate::validate::InvalidParameter::new(
                "hs",
                hs,
                "a significant wave height in [1e-6, 100] m (the largest measured are about 20 \
                 m; below a micrometre no sea is meant and the spectrum underflows)",
            )
            .into());
        }
        let tp = positive("tp", spec.tp_s, "a finite number > 0 s")?;
        if !(TP_RANGE_S.0..=TP_RANGE_S.1).contains(&tp) {
            return Err(InvalidParameter::new(
                "tp",
                tp,
                "a peak period in [0.5, 100] s (ocean waves have 1-30 s)",
            )
            .into());
        }
        let gamma = match spec.kind {
            SpectrumKind::Pm => 1.0,
            SpectrumKind::Jonswap => match spec.gamma {
                Gamma::Dnv => Gamma::dnv_rule(hs, tp),
                Gamma::Value(g) => {
                    if !(g.is_finite() && (1.0..=20.0).contains(&g)) {
                        return Err(InvalidParameter::new(
                            "gamma",
                            g,
                            "a number from 1 to 20 (JONSWAP peak enhancement factor), or dnv",
                        )
                        .into());
                    }
                    g
                }
            },
        };
        let a_gamma = 1.0 - 0.287 * gamma.ln();
        let mut s = Spectrum {
            kind: spec.kind,
            hs,
            tp,
            wp: 2.0 * PI / tp,
            gamma,
            a_gamma,
            scale: 1.0,
            moments: [0.0; 4],
        };
        for n in 0..4 {
            s.moments[n] = s.integrate_moment(n as f64);
        }
        if spec.renormalise == Renormalise::ToHs {
            let f = hs * hs / (16.0 * s.moments[0]);
            s.scale = f;
            for m in &mut s.moments {
                *m *= f;
            }
        }
        Ok(s)
    }

    /// The shape.
    pub fn kind(&self) -> SpectrumKind {
        self.kind
    }
    /// Input significant wave height Hs [m].
    pub fn hs(&self) -> f64 {
        self.hs
    }
    /// Peak period Tp [s].
    pub fn tp(&self) -> f64 {
        self.tp
    }
    /// Peak frequency ωp = 2π/Tp [rad/s].
    pub fn omega_peak(&self) -> f64 {
        self.wp
    }
    /// Peak enhancement factor γ used (1 for PM).
    pub fn gamma(&self) -> f64 {
        self.gamma
    }
    /// Normalising factor A_γ = 1 − 0.287 ln γ.
    pub fn a_gamma(&self) -> f64 {
        self.a_gamma
    }
    /// Renormalisation factor applied to S (1 unless [`Renormalise::ToHs`]).
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// S(ω) [m² s/rad] at `omega` [rad/s]; 0 for ω ≤ 0.
    pub fn density(&self, omega: f64) -> f64 {
        self.scale * self.a_gamma * self.pm(omega) * self.peak_factor(omega)
    }

    /// Pierson-Moskowitz density (without A_γ and scale).
    fn pm(&self, w: f64) -> f64 {
        if w <= 0.0 {
            return 0.0;
        }
        let r = self.wp / w;
        let r4 = r * r * r * r;
        let e = -1.25 * r4;
        if e < -745.0 {
            return 0.0;
        }
        0.3125 * self.hs * self.hs * r4 / w * e.exp()
    }

    fn peak_factor(&self, w: f64) -> f64 {
        if self.kind == SpectrumKind::Pm {
            return 1.0;
        }
        let sigma = if w <= self.wp { 0.07 } else { 0.09 };
        let d = (w - self.wp) / (sigma * self.wp);
        self.gamma.powf((-0.5 * d * d).exp())
    }

    /// Moment m_n [m² (rad/s)ⁿ] over (0, ∞) for n = 0, 1, 2, 3.
    ///
    /// # Errors
    /// [`SeaError::MomentDiverges`] for n ≥ 4 (the ω⁻⁵ tail): use [`Spectrum::moment_below`].
    pub fn moment(&self, n: usize) -> Result<f64, SeaError> {
        self.moments
            .get(n)
            .copied()
            .ok_or(SeaError::MomentDiverges { order: n })
    }
    /// m0 [m²].
    pub fn m0(&self) -> f64 {
        self.moments[0]
    }
    /// m1 [m² rad/s].
    pub fn m1(&self) -> f64 {
        self.moments[1]
    }
    /// m2 [m² (rad/s)²].
    pub fn m2(&self) -> f64 {
        self.moments[2]
    }
    /// Hs_m0 = 4 √m0 [m].
    pub fn hs_m0(&self) -> f64 {
        4.0 * self.m0().sqrt()
    }
    /// Mean zero-crossing period Tz = 2π √(m0/m2) [s].
    pub fn tz(&self) -> f64 {
        2.0 * PI * (self.m0() / self.m2()).sqrt()
    }
    /// Mean period Tm01 = 2π m0/m1 [s].
    pub fn tm01(&self) -> f64 {
        2.0 * PI * self.m0() / self.m1()
    }

    /// Moment ∫₀^cutoff ωⁿ S(ω) dω for any order `n` >= 0 and cutoff [rad/s] (composite
    /// Gauss-Legendre, about 1e-12 relative).
    pub fn moment_below(&self, n: f64, cutoff: f64) -> f64 {
        let lo = LOW_END * self.wp;
        if cutoff <= lo {
            return 0.0;
        }
        let f = |w: f64| w.powf(n) * self.density(w);
        if cutoff <= self.wp {
            return composite(&f, lo, cutoff);
        }
        composite(&f, lo, self.wp) + composite(&f, self.wp, cutoff)
    }

    /// The energy fraction ∫₀^Ω S / m0 below `omega` [rad/s].
    pub fn energy_fraction_below(&self, omega: f64) -> f64 {
        self.moment_below(0.0, omega) / self.m0()
    }

    fn integrate_moment(&self, n: f64) -> f64 {
        let f = |w: f64| w.powf(n) * self.a_gamma * self.pm(w) * self.peak_factor(w);
        let lo = LOW_END * self.wp;
        let hi = TAIL_START * self.wp;
        let body = composite(&f, lo, self.wp) + composite(&f, self.wp, hi);
        body + self.a_gamma * self.pm_tail(n, hi)
    }

    /// ∫_W^∞ ωⁿ S_PM dω = (5/64) Hs² ωpⁿ (5/4)^((n−4)/4) γ_lower(1 − n/4, (5/4)(ωp/W)⁴), n < 4.
    fn pm_tail(&self, n: f64, w_lo: f64) -> f64 {
        let a = 1.0 - n / 4.0;
        let x = 1.25 * (self.wp / w_lo).powi(4);
        // lower incomplete gamma by its series x^a Σ (−x)^k / (k! (a + k))
        let mut term: f64 = 1.0;
        let mut sum: f64 = 1.0 / a;
        let mut k = 0.0;
        while term.abs() > 1e-18 * sum.abs() {
            k += 1.0;
            term *= -x / k;
            sum += term / (a + k);
        }
        let lower = x.powf(a) * sum;
        5.0 / 64.0 * self.hs * self.hs * self.wp.powf(n) * 1.25f64.powf((n - 4.0) / 4.0) * lower
    }
}

/// Composite 20-point Gauss-Legendre with panels of at most 0.05 ωp-ish width (64 panels).
fn composite(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    GaussLegendre::cached20().composite(f, a, b, 64)
}
