//! The backbone: the frequency of free, undamped oscillation against its amplitude, by harmonic
//! balance and exactly.
//!
//! **Harmonic balance.** Released from rest at x(0) = A, the free oscillation of an odd
//! restoring force is an even function of t with only odd harmonics, x = sum a_k cos(k W t).
//! The unknowns (a_1, a_3, .., a_H, W) solve the cosine rows of the residual of
//! x'' + g(x) = 0 and the amplitude condition x(0) = sum a_k = A (max|x| = A: x(0) is a turning
//! point). Newton's method runs from small to large A, each point from the previous one.
//!
//! **Exact.** For the cubic, W = pi sqrt(wn² + eps A²) / (2 K(m)), m = eps A² / (2 (wn² +
//! eps A²)) ([`crate::solve::exact`]). For any odd force the period is the quadrature
//! `T = 4 ∫_0^{pi/2} A cos(theta) / sqrt(2 (V(A) - V(A sin theta))) d theta`, whose integrand
//! is smooth and even at both ends (so the midpoint rule converges exponentially), with
//! V(A) - V(x) = ∫_x^A g by 16-point Gauss-Legendre (no cancellation near the turning point).

use super::harmonic_balance::HarmonicBalance;
use super::linalg::{solve_in_place, Mat};
use super::{Basis, Oscillator, ResponseError};
use crate::eom::RestoringForce;
use serde::Serialize;
use std::f64::consts::{FRAC_PI_2, TAU};

/// One backbone point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BackbonePoint {
    /// Free-oscillation frequency W [rad/s] by harmonic balance.
    pub omega: f64,
    /// Amplitude max|x| = A [m].
    pub amplitude: f64,
    /// The exact frequency [rad/s] (period quadrature, or the elliptic solution for the cubic).
    pub omega_exact: f64,
}

/// The harmonic-balance free frequency [rad/s] at amplitudes `amplitudes` [m] (increasing), with
/// odd harmonics 1..=`h`. Returns (W, coefficients) per amplitude.
///
/// # Errors
/// [`ResponseError::NoConvergence`] when Newton fails; as [`Basis::odd`] for `h`.
pub fn hb_backbone<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    h: usize,
    oversampling: usize,
    amplitudes: &[f64],
) -> Result<Vec<(f64, Vec<f64>)>, ResponseError> {
    let (out, failure) = hb_backbone_prefix(osc, h, oversampling, amplitudes)?;
    match failure {
        Some(e) => Err(e),
        None => Ok(out),
    }
}

/// One HB backbone solution: the free frequency W [rad/s] and the Fourier coefficients [m].
pub type BackboneSolution = (f64, Vec<f64>);

/// As [`hb_backbone`], but keeps the amplitudes that converged: the points up to the first
/// amplitude where Newton fails, and that failure. A softening force has free oscillations
/// only below its escape amplitude (the frequency falls to 0 there), so its backbone ends
/// before it.
///
/// # Errors
/// As [`Basis::odd`] for `h`.
pub fn hb_backbone_prefix<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    h: usize,
    oversampling: usize,
    amplitudes: &[f64],
) -> Result<(Vec<BackboneSolution>, Option<ResponseError>), ResponseError> {
    let free = osc.with_force(0.0).undamped();
    let basis = Basis::odd(h)?;
    let mut hb = HarmonicBalance::new(&free, basis.clone(), oversampling);
    let n = basis.len();
    let nc = n / 2;
    let mut r = vec![0.0; n];
    let mut jw = vec![0.0; n];
    let mut jx = Mat::zeros(n, n);
    let mut coeffs = vec![0.0; n];
    let mut w = osc.wn;
    let mut prev_a = 0.0;
    let mut out = Vec::with_capacity(amplitudes.len());
    for &amp in amplitudes {
        // scale the previous shape to the new amplitude
        if prev_a > 0.0 {
            for c in coeffs.iter_mut() {
                *c *= amp / prev_a;
            }
        } else {
            coeffs[0] = amp;
        }
        let mut done = false;
        for _ in 0..50 {
            hb.evaluate(&coeffs, w, &mut r, Some(&mut jx), Some(&mut jw));
            let dim = nc + 1;
            let mut a = Mat::zeros(dim, dim);
            let mut b = vec![0.0; dim];
            for i in 0..nc {
                for j in 0..nc {
                    a.set(i, j, jx.get(2 * i, 2 * j));
                }
                a.set(i, nc, jw[2 * i]);
                b[i] = -r[2 * i];
                a.set(nc, i, 1.0);
            }
            b[nc] = amp - (0..nc).map(|i| coeffs[2 * i]).sum::<f64>();
            if !solve_in_place(&mut a, &mut b) {
                break;
            }
            let mut step = 0.0f64;
            for i in 0..nc {
                coeffs[2 * i] += b[i];
                step = step.max(b[i].abs() / amp.abs().max(f64::MIN_POSITIVE));
            }
            w += b[nc];
            step = step.max(b[nc].abs() / w.abs());
            if step < 1e-14 {
                done = true;
                break;
            }
        }
        if !done || !w.is_finite() || w <= 0.0 {
            let failure = ResponseError::NoConvergence {
                omega: out.last().map_or(osc.wn, |p: &(f64, Vec<f64>)| p.0),
                what: "backbone",
            };
            return Ok((out, Some(failure)));
        }
        out.push((w, coeffs.clone()));
        prev_a = amp;
    }
    Ok((out, None))
}

const GL16: [(f64, f64); 8] = [
    (0.095_012_509_837_637_44, 0.189_450_610_455_068_5),
    (0.281_603_550_779_258_9, 0.182_603_415_044_923_6),
    (0.458_016_777_657_227_4, 0.169_156_519_395_002_5),
    (0.617_876_244_402_643_7, 0.149_595_988_816_576_7),
    (0.755_404_408_355_003, 0.124_628_971_255_533_9),
    (0.865_631_202_387_831_7, 0.095_158_511_682_492_78),
    (0.944_575_023_073_232_6, 0.062_253_523_938_647_89),
    (0.989_400_934_991_649_9, 0.027_152_459_411_754_09),
];

fn integral<R: RestoringForce>(g: &R, a: f64, b: f64) -> f64 {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    GL16.iter()
        .map(|(x, w)| w * (g.restoring(m + h * x) + g.restoring(m - h * x)))
        .sum::<f64>()
        * h
}

/// The exact free frequency [rad/s] at amplitude `amplitude` [m] of any odd restoring force,
/// by the period quadrature with `nodes` midpoint nodes (200 give rounding accuracy on the
/// shipped forces).
///
/// ```
/// use tlp_surge::eom::Cubic;
/// use tlp_surge::response::backbone::free_frequency;
/// use tlp_surge::solve::exact::exact_frequency;
/// let w = free_frequency(&Cubic::new(1.0, 0.5), 1.0, 200);
/// assert!((w - exact_frequency(1.0, 0.5, 1.0).unwrap()).abs() < 1e-13);
/// ```
pub fn free_frequency<R: RestoringForce>(g: &R, amplitude: f64, nodes: usize) -> f64 {
    let a = amplitude.abs();
    if a == 0.0 {
        return g.tangent(0.0).sqrt();
    }
    let h = FRAC_PI_2 / nodes as f64;
    let mut sum = 0.0;
    for j in 0..nodes {
        let th = (j as f64 + 0.5) * h;
        let x = a * th.sin();
        let dv = integral(g, x, a);
        sum += a * th.cos() / (2.0 * dv).sqrt();
    }
    let period = 4.0 * h * sum;
    TAU / period
}
