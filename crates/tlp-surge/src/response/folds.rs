//! Folds (turning points in W) by the Moore-Spence extended system, and the peak of the curve
//! by a root of the derivative of the amplitude along the arclength.
//!
//! **Folds.** At a fold the Jacobian dR/dX is singular with a null vector phi. The Moore-Spence
//! system (Moore & Spence 1980, SIAM J. Numer. Anal. 17; Seydel, Practical Bifurcation and
//! Stability Analysis, 5.4)
//!
//! ```text
//! R(X, W) = 0,     dR/dX(X, W) phi = 0,     l · phi = 1
//! ```
//!
//! has 2n + 1 equations in (X, W, phi) and a regular Jacobian at a simple fold, so Newton's
//! method converges quadratically to the fold itself, not to the nearest continuation point.
//! Its second-derivative block d(J phi)/dX = P diag(g''(x) y_phi) E is built by AFT, with g''
//! by central differences of the tangent stiffness (this only affects the Newton rate, not the
//! converged fold). The start is the continuation point next to the sign change of dW/ds, with
//! phi its tangent.
//!
//! **Peak.** The maximum of q = amp1 or max|x| along the curve is where dq/ds = grad q · dX/ds
//! vanishes (the gradient of max|x| is the basis at the phase of the maximum, by the envelope
//! theorem). It is bracketed between continuation points and found by bisection with secant
//! steps (Illinois) on the arclength, each trial point corrected onto the curve.

use super::continuation::{ContPoint, Corrector, Curve};
use super::harmonic_balance::{max_abs, series_at, HarmonicBalance};
use super::linalg::{solve_in_place, Mat};
use super::{Basis, ResponseError};
use crate::eom::RestoringForce;

/// A fold located by Moore-Spence: W [rad/s], coefficients [m] and the null vector.
#[derive(Debug, Clone, PartialEq)]
pub struct FoldSolution {
    /// Fold frequency W [rad/s].
    pub omega: f64,
    /// Fourier coefficients [m].
    pub coeffs: Vec<f64>,
    /// Null vector of dR/dX (l · phi = 1).
    pub phi: Vec<f64>,
    /// Newton iterations.
    pub iterations: usize,
}

/// Indices i such that the fold lies between curve points i and i + 1 (dW/ds changes sign).
pub fn fold_brackets(curve: &Curve) -> Vec<usize> {
    let n = curve.points.first().map_or(0, |p| p.coeffs.len());
    curve
        .points
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0].tangent[n] * w[1].tangent[n] < 0.0)
        .map(|(i, _)| i)
        .collect()
}

/// Newton's method on the Moore-Spence system from a continuation point.
///
/// # Errors
/// [`ResponseError::NoConvergence`] when Newton does not converge in 40 iterations.
pub fn moore_spence<R: RestoringForce>(
    hb: &mut HarmonicBalance<'_, R>,
    start: &ContPoint,
    x_scale: f64,
) -> Result<FoldSolution, ResponseError> {
    let n = hb.len();
    let mut x = start.coeffs.clone();
    let mut w = start.omega;
    let mut phi: Vec<f64> = start.tangent[..n].to_vec();
    let nrm2: f64 = phi.iter().map(|v| v * v).sum();
    let l: Vec<f64> = phi.iter().map(|v| v / nrm2).collect();
    let dim = 2 * n + 1;
    let mut r = vec![0.0; n];
    let mut jw = vec![0.0; n];
    let mut jx = Mat::zeros(n, n);
    let mut h = Mat::zeros(n, n);
    let mut hw = vec![0.0; n];
    let mut jphi = vec![0.0; n];
    let fail = ResponseError::NoConvergence {
        omega: start.omega,
        what: "Moore-Spence fold",
    };
    for it in 1..=40 {
        hb.evaluate(&x, w, &mut r, Some(&mut jx), Some(&mut jw));
        hb.second_derivative(&x, &phi, w, x_scale, &mut h, &mut hw);
        jx.mul_vec(&phi, &mut jphi);
        let mut a = Mat::zeros(dim, dim);
        let mut b = vec![0.0; dim];
        for i in 0..n {
            for j in 0..n {
                a.set(i, j, jx.get(i, j));
                a.set(n + i, j, h.get(i, j));
                a.set(n + i, n + 1 + j, jx.get(i, j));
            }
            a.set(i, n, jw[i]);
            a.set(n + i, n, hw[i]);
            b[i] = -r[i];
            b[n + i] = -jphi[i];
        }
        for j in 0..n {
            a.set(2 * n, n + 1 + j, l[j]);
        }
        b[2 * n] = 1.0 - l.iter().zip(&phi).map(|(a, b)| a * b).sum::<f64>();
        if !solve_in_place(&mut a, &mut b) {
            return Err(fail);
        }
        let mut step = 0.0f64;
        for i in 0..n {
            x[i] += b[i];
            phi[i] += b[n + 1 + i];
            step = step.max(b[i].abs() / x_scale);
        }
        w += b[n];
        step = step.max(b[n].abs() / w);
        if !step.is_finite() || w <= 0.0 {
            return Err(fail);
        }
        if step < 1e-14 {
            return Ok(FoldSolution {
                omega: w,
                coeffs: x,
                phi,
                iterations: it,
            });
        }
    }
    Err(fail)
}

/// Which amplitude a peak maximises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PeakOf {
    /// The first-harmonic amplitude sqrt(a1² + b1²).
    Amp1,
    /// max over t of |x(t)|.
    MaxAbsX,
}

fn value_and_slope(basis: &Basis, coeffs: &[f64], tangent: &[f64], of: PeakOf) -> (f64, f64) {
    value_and_slope_with(basis, coeffs, tangent, of, None)
}

/// As [`value_and_slope`], with max|x| and its phase given when already known.
fn value_and_slope_with(
    basis: &Basis,
    coeffs: &[f64],
    tangent: &[f64],
    of: PeakOf,
    known_max_abs: Option<(f64, f64)>,
) -> (f64, f64) {
    match of {
        PeakOf::Amp1 => {
            let o = basis.offset_of(1).expect("basis has harmonic 1");
            let a = basis.amp1(coeffs);
            let g = if a > 0.0 {
                (coeffs[o] * tangent[o] + coeffs[o + 1] * tangent[o + 1]) / a
            } else {
                0.0
            };
            (a, g)
        }
        PeakOf::MaxAbsX => {
            let (m, th) = known_max_abs.unwrap_or_else(|| max_abs(basis, coeffs));
            let (x, _, _) = series_at(basis, coeffs, th);
            // d max|x| / d tangent = sign(x) * x_tangent(theta*)
            let (xt, _, _) = series_at(basis, tangent, th);
            (m, x.signum() * xt)
        }
    }
}

/// The maximum of `of` along the curve: (W [rad/s], coefficients [m]). When the maximum is at an
/// end of the curve it is that end point.
///
/// # Errors
/// [`ResponseError::NoConvergence`] when a corrector fails.
pub fn peak<R: RestoringForce>(
    corr: &mut Corrector<'_, '_, R>,
    curve: &Curve,
    of: PeakOf,
) -> Result<(f64, Vec<f64>), ResponseError> {
    peak_with(corr, curve, of, None)
}

/// As [`peak`], with [`max_abs`] of every curve point given (`known_max_abs[i]` for
/// `curve.points[i]`) when the caller has it.
pub(crate) fn peak_with<R: RestoringForce>(
    corr: &mut Corrector<'_, '_, R>,
    curve: &Curve,
    of: PeakOf,
    known_max_abs: Option<&[(f64, f64)]>,
) -> Result<(f64, Vec<f64>), ResponseError> {
    let basis = corr.hb().basis().clone();
    let n = basis.len();
    let (xs, ws) = (curve.x_scale, curve.w_scale);
    let vals: Vec<(f64, f64)> = curve
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let known = known_max_abs.map(|m| m[i]);
            value_and_slope_with(&basis, &p.coeffs, &p.tangent, of, known)
        })
        .collect();
    let imax = (0..vals.len())
        .max_by(|&a, &b| vals[a].0.total_cmp(&vals[b].0))
        .expect("a non-empty curve");
    // bracket: slope > 0 before, < 0 after
    let j = if imax > 0 && vals[imax].1 >= 0.0 && imax + 1 < vals.len() {
        imax
    } else if imax > 0 && vals[imax].1 < 0.0 {
        imax - 1
    } else {
        let p = &curve.points[imax];
        return Ok((p.omega, p.coeffs.clone()));
    };
    if !(vals[j].1 >= 0.0 && vals[j + 1].1 <= 0.0) {
        let p = &curve.points[imax];
        return Ok((p.omega, p.coeffs.clone()));
    }
    let (p0, p1) = (&curve.points[j], &curve.points[j + 1]);
    let to_y = |p: &ContPoint| -> Vec<f64> {
        let mut y: Vec<f64> = p.coeffs.iter().map(|v| v / xs).collect();
        y.push(p.omega / ws);
        y
    };
    let (y0, y1) = (to_y(p0), to_y(p1));
    let t = p0.tangent.clone();
    let len: f64 = t
        .iter()
        .zip(y1.iter().zip(&y0))
        .map(|(a, (b, c))| a * (b - c))
        .sum();
    let mut eval = |s: f64| -> Result<(f64, Vec<f64>, f64), ResponseError> {
        // predictor on the secant (exact at both ends), corrector on the plane t · y = t · y0 + s
        let frac = s / len;
        let mut y: Vec<f64> = y0
            .iter()
            .zip(&y1)
            .map(|(a, b)| a + frac * (b - a))
            .collect();
        corr.correct_on_plane(&mut y, &t, &y0, s, 1e-13, 20).ok_or(
            ResponseError::NoConvergence {
                omega: y[n] * ws,
                what: "peak corrector",
            },
        )?;
        let coeffs: Vec<f64> = y[..n].iter().map(|v| v * xs).collect();
        let omega = y[n] * ws;
        let tn = corr.tangent(&coeffs, omega, Some(&t))?;
        let (_, g) = value_and_slope(&basis, &coeffs, &tn, of);
        Ok((g, coeffs, omega))
    };
    let (mut a, mut ga) = (0.0, vals[j].1);
    let (mut b, mut gb) = (len, vals[j + 1].1);
    let mut best = (p0.omega, p0.coeffs.clone());
    let mut side = 0i8;
    for _ in 0..200 {
        let s = if (gb - ga).abs() > 0.0 {
            (a * gb - b * ga) / (gb - ga)
        } else {
            0.5 * (a + b)
        };
        let s = if s <= a.min(b) || s >= a.max(b) {
            0.5 * (a + b)
        } else {
            s
        };
        let (g, coeffs, omega) = eval(s)?;
        best = (omega, coeffs);
        if g == 0.0 || (b - a).abs() < 1e-15 * len.abs().max(1e-300) {
            break;
        }
        if (g > 0.0) == (ga > 0.0) {
            a = s;
            ga = g;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        } else {
            b = s;
            gb = g;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
        }
        if (b - a).abs() < 1e-14 * len.abs() {
            break;
        }
    }
    Ok(best)
}
