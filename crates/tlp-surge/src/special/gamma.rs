//! The gamma function and the regularised incomplete gamma functions P(a, x) and Q(a, x), the
//! error function and the standard normal distribution function.
//!
//! Used by the spectral fatigue methods ([`crate::fatigue::spectral`]): moments of Rayleigh and
//! exponential stress-range distributions cut at the knee of a bilinear S-N curve are incomplete
//! gamma functions.
//!
//! # Definitions (DLMF §5.2, §8.2)
//!
//! ```text
//! Γ(a) = ∫0^∞ t^(a-1) e^-t dt,     γ(a, x) = ∫0^x t^(a-1) e^-t dt,    Γ(a, x) = Γ(a) - γ(a, x),
//! P(a, x) = γ(a, x) / Γ(a),        Q(a, x) = 1 - P(a, x),             erf(x) = sign(x) P(1/2, x²).
//! ```
//!
//! # Methods
//!
//! - ln Γ(a) by the Lanczos approximation (g = 7, 9 coefficients, as in Numerical Recipes 3rd
//!   ed. §6.1 and Boost), good to about 1e-15 relative for a > 0.
//! - P(a, x) by its power series for x < a + 1 and Q(a, x) by Legendre's continued fraction
//!   (modified Lentz) otherwise (Numerical Recipes §6.2), each to machine precision.
//!
//! Tested in `tests/fatigue.rs` against Γ(n) = (n-1)!, Γ(1/2) = √π, the finite sum
//! Q(n, x) = e^-x Σ_{k<n} x^k / k!, the recurrence Γ(a+1, x) = a Γ(a, x) + x^a e^-x, and
//! quadrature.

use std::f64::consts::PI;

const LANCZOS_G: f64 = 7.0;
const LANCZOS: [f64; 9] = [
    0.999_999_999_999_809_9,
    676.520_368_121_885_1,
    -1_259.139_216_722_402_8,
    771.323_428_777_653_1,
    -176.615_029_162_140_6,
    12.507_343_278_686_905,
    -0.138_571_095_265_720_12,
    9.984_369_578_019_572e-6,
    1.505_632_735_149_311_6e-7,
];

/// ln Γ(a) for a > 0 (NaN otherwise).
///
/// ```
/// use tlp_surge::special::gamma::ln_gamma;
/// assert!((ln_gamma(5.0) - 24f64.ln()).abs() < 1e-13);
/// ```
pub fn ln_gamma(a: f64) -> f64 {
    if a.is_nan() || a <= 0.0 {
        return f64::NAN;
    }
    if a < 0.5 {
        // Reflection: Γ(a) Γ(1-a) = π / sin(π a).
        return (PI / (PI * a).sin()).ln() - ln_gamma(1.0 - a);
    }
    let x = a - 1.0;
    let mut sum = LANCZOS[0];
    for (i, c) in LANCZOS.iter().enumerate().skip(1) {
        sum += c / (x + i as f64);
    }
    let t = x + LANCZOS_G + 0.5;
    0.5 * (2.0 * PI).ln() + (x + 0.5) * t.ln() - t + sum.ln()
}

/// Γ(a) for a > 0.
///
/// ```
/// use tlp_surge::special::gamma::gamma;
/// assert!((gamma(0.5) - std::f64::consts::PI.sqrt()).abs() < 1e-14);
/// ```
pub fn gamma(a: f64) -> f64 {
    ln_gamma(a).exp()
}

/// The regularised lower incomplete gamma function P(a, x) = γ(a, x) / Γ(a), a > 0, x >= 0.
/// P(a, ∞) = 1; NaN for invalid arguments.
///
/// ```
/// use tlp_surge::special::gamma::gamma_p;
/// assert!((gamma_p(1.0, 2.0) - (1.0 - (-2f64).exp())).abs() < 1e-15);
/// ```
pub fn gamma_p(a: f64, x: f64) -> f64 {
    if a.is_nan() || x.is_nan() || a <= 0.0 || x < 0.0 {
        return f64::NAN;
    }
    if x == 0.0 {
        return 0.0;
    }
    if x.is_infinite() {
        return 1.0;
    }
    if x < a + 1.0 {
        series_p(a, x)
    } else {
        1.0 - continued_fraction_q(a, x)
    }
}

/// The regularised upper incomplete gamma function Q(a, x) = Γ(a, x) / Γ(a) = 1 - P(a, x),
/// computed directly (no cancellation) for large x.
///
/// ```
/// use tlp_surge::special::gamma::gamma_q;
/// assert!((gamma_q(1.0, 30.0) - (-30f64).exp()).abs() < 1e-25);
/// ```
pub fn gamma_q(a: f64, x: f64) -> f64 {
    if a.is_nan() || x.is_nan() || a <= 0.0 || x < 0.0 {
        return f64::NAN;
    }
    if x == 0.0 {
        return 1.0;
    }
    if x.is_infinite() {
        return 0.0;
    }
    if x < a + 1.0 {
        1.0 - series_p(a, x)
    } else {
        continued_fraction_q(a, x)
    }
}

/// The error function erf(x) = sign(x) P(1/2, x²).
///
/// ```
/// use tlp_surge::special::gamma::erf;
/// assert!((erf(1.0) - 0.842_700_792_949_714_9).abs() < 1e-15);
/// ```
pub fn erf(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    let p = gamma_p(0.5, x * x);
    if x < 0.0 {
        -p
    } else {
        p
    }
}

/// The standard normal distribution function Φ(x) = (1 + erf(x / √2)) / 2, computed from
/// Q(1/2, x²/2) in the lower tail so that it keeps its relative accuracy there.
///
/// ```
/// use tlp_surge::special::gamma::normal_cdf;
/// assert!((normal_cdf(1.96) - 0.975_002_104_851_780).abs() < 1e-14);
/// ```
pub fn normal_cdf(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    let half = 0.5 * gamma_q(0.5, 0.5 * x * x);
    if x < 0.0 {
        half
    } else {
        1.0 - half
    }
}

fn series_p(a: f64, x: f64) -> f64 {
    let mut ap = a;
    let mut del = 1.0 / a;
    let mut sum = del;
    for _ in 0..10_000 {
        ap += 1.0;
        del *= x / ap;
        sum += del;
        if del.abs() < sum.abs() * 1e-17 {
            break;
        }
    }
    (sum.ln() - x + a * x.ln() - ln_gamma(a)).exp()
}

fn continued_fraction_q(a: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let mut b = x + 1.0 - a;
    let mut c = 1.0 / TINY;
    let mut d = 1.0 / b;
    let mut h = d;
    for i in 1..10_000 {
        let an = -(i as f64) * (i as f64 - a);
        b += 2.0;
        d = an * d + b;
        if d.abs() < TINY {
            d = TINY;
        }
        c = b + an / c;
        if c.abs() < TINY {
            c = TINY;
        }
        d = 1.0 / d;
        let del = d * c;
        h *= del;
        if (del - 1.0).abs() < 1e-16 {
            break;
        }
    }
    (-x + a * x.ln() - ln_gamma(a)).exp() * h
}
