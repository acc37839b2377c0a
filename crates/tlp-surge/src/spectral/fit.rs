//! Nonlinear least-squares fit of a sum of sinusoids to a uniformly sampled series.
//!
//! Model: `y(t) = c + sum_i a_i cos(w_i tau) + b_i sin(w_i tau)`, with tau = t - t_mid measured
//! from the middle of the record, so the sample times are exactly symmetric about 0 (which
//! keeps the frequency columns of the Jacobian small and centred, and makes half of the moments
//! below vanish). The amplitudes are first solved for linearly at the starting frequencies, then
//! all parameters (c, a_i, b_i, w_i) are moved together by Gauss-Newton steps, halved only when
//! the sum of squares increases; it stops when the phase change over the half record, or the
//! decrease of the sum of squares the step promises, becomes negligible.
//!
//! # Cost: O(N K) per iteration
//!
//! * The gradient `J^T r` is accumulated from the residual `r = y - model` in one pass over the
//!   samples, with the sines and cosines advanced by rotation (angle-addition recurrence)
//!   instead of one `sin_cos` per sample and component; the recurrence is re-seeded exactly
//!   every [`BLOCK`] samples so its rounding error stays ~1e-14. Because the gradient is formed
//!   from the residual, its rounding error scales with the residual, not with the data, and the
//!   fixed point (`J^T r = 0`) is as accurate as the data allow.
//! * The Gram matrix `J^T J` needs no pass over the data: every entry is a sum over the
//!   symmetric grid `tau_m = m dt` (m = -(N-1)/2 ..= (N-1)/2) of `tau^k cos(alpha tau)` or
//!   `tau^k sin(alpha tau)` with `alpha = w_i ± w_j`, which product-to-sum formulas reduce to
//!   the Dirichlet kernel `D(u) = sum_m cos(2 m u) = sin(N u) / sin(u)`, `u = alpha dt / 2`,
//!   and its first two derivatives ([`moments`]). Odd moments of cosines and even moments of
//!   sines vanish by symmetry. Where `sin(u)` is small (alpha near 0 or near the sampling
//!   frequency 2 pi / dt) the closed form cancels, and the sums are taken directly.
//! * The Gauss-Newton system is solved by Cholesky after symmetric diagonal scaling (unit
//!   diagonal), which keeps the normal equations well conditioned for separated tones; an
//!   ill-conditioned system (coinciding frequencies, a frequency at DC) is reported as singular.
//!
//! An approximate Gram matrix would only slow the convergence; the fit's result is set by the
//! gradient, which is computed from the data.

/// Largest number of Gauss-Newton iterations (from a Hann-interpolated start a handful are
/// needed; the cap only bounds the work on pathological inputs).
const MAX_ITERATIONS: usize = 40;
/// Largest number of successive step halvings.
const MAX_HALVINGS: usize = 30;
/// Largest frequency step per iteration, in bins.
const MAX_STEP_BINS: f64 = 0.5;
/// Converged when the largest phase change over the half record, |dw| * T/2, is below this [rad].
const PHASE_TOLERANCE: f64 = 1e-10;
/// Converged when the step is predicted to lower the sum of squares by less than this
/// fraction (the residual is then noise or unmodelled content, and the frequencies are settled
/// far below their statistical uncertainty).
const SSR_TOLERANCE: f64 = 1e-12;
/// A scaled Cholesky pivot below this makes the problem singular (condition number ~1e10).
const PIVOT_TOLERANCE: f64 = 1e-10;
/// Samples between exact re-seedings of the sine/cosine recurrence.
const BLOCK: usize = 128;
/// Below this value of `N |sin(alpha dt / 2)|` the moments are summed directly.
const DIRECT_SUM_BELOW: f64 = 16.0;

/// A fitted sinusoid.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Component {
    /// Angular frequency [rad/s].
    pub frequency: f64,
    /// sqrt(a^2 + b^2).
    pub amplitude: f64,
}

/// The problem: samples and their centred times.
struct Problem<'a> {
    y: &'a [f64],
    dt: f64,
    mid: f64,
}

/// Sums over the centred grid: `[sum cos(alpha tau), sum tau sin(alpha tau),
/// sum tau^2 cos(alpha tau)]` for `tau = (n - (N-1)/2) dt`, n = 0..N.
///
/// With `u = alpha dt / 2` and `D(u) = sin(N u) / sin(u)` (the sum of cos(2 m u) over the
/// half-integer or integer m of the grid), `sum tau sin = -(dt/2) D'(u)` and
/// `sum tau^2 cos = -(dt^2/4) D''(u)`, where
/// `D' = N cos(N u) / sin(u) - D cot(u)` and
/// `D'' = -N^2 D - N cos(N u) cos(u) / sin^2(u) - D' cot(u) + D / sin^2(u)`.
fn moments(n: usize, dt: f64, alpha: f64) -> [f64; 3] {
    let nf = n as f64;
    if alpha == 0.0 {
        return [nf, 0.0, dt * dt * nf * (nf * nf - 1.0) / 12.0];
    }
    let u = 0.5 * alpha * dt;
    let (su, cu) = u.sin_cos();
    if (nf * su).abs() < DIRECT_SUM_BELOW {
        let mid = (nf - 1.0) / 2.0;
        let mut m = [0.0; 3];
        for k in 0..n {
            let tau = (k as f64 - mid) * dt;
            let (s, c) = (alpha * tau).sin_cos();
            m[0] += c;
            m[1] += tau * s;
            m[2] += tau * tau * c;
        }
        return m;
    }
    let (snu, cnu) = (nf * u).sin_cos();
    let d = snu / su;
    let cot = cu / su;
    let inv_s2 = 1.0 / (su * su);
    let d1 = nf * cnu / su - d * cot;
    let d2 = -nf * nf * d - nf * cnu * cu * inv_s2 - d1 * cot + d * inv_s2;
    [d, -0.5 * dt * d1, -0.25 * dt * dt * d2]
}

/// Solves the symmetric positive definite system `h x = g` (h row-major p x p) by Cholesky
/// after scaling to unit diagonal; `None` when a scaled pivot is below [`PIVOT_TOLERANCE`].
fn solve_spd(h: &[f64], g: &[f64], p: usize) -> Option<Vec<f64>> {
    let mut scale = vec![0.0; p];
    for i in 0..p {
        let d = h[i * p + i];
        if !(d > 0.0 && d.is_finite()) {
            return None;
        }
        scale[i] = 1.0 / d.sqrt();
    }
    // Lower triangle of the scaled matrix, overwritten by its Cholesky factor.
    let mut l = vec![0.0; p * p];
    for i in 0..p {
        for j in 0..=i {
            l[i * p + j] = h[i * p + j] * scale[i] * scale[j];
        }
    }
    for j in 0..p {
        let mut d = l[j * p + j];
        for k in 0..j {
            d -= l[j * p + k] * l[j * p + k];
        }
        if d.is_nan() || d <= PIVOT_TOLERANCE {
            return None;
        }
        let d = d.sqrt();
        l[j * p + j] = d;
        for i in j + 1..p {
            let mut s = l[i * p + j];
            for k in 0..j {
                s -= l[i * p + k] * l[j * p + k];
            }
            l[i * p + j] = s / d;
        }
    }
    let mut x: Vec<f64> = g.iter().zip(&scale).map(|(g, s)| g * s).collect();
    for i in 0..p {
        let mut s = x[i];
        for k in 0..i {
            s -= l[i * p + k] * x[k];
        }
        x[i] = s / l[i * p + i];
    }
    for i in (0..p).rev() {
        let mut s = x[i];
        for k in i + 1..p {
            s -= l[k * p + i] * x[k];
        }
        x[i] = s / l[i * p + i];
    }
    for (x, s) in x.iter_mut().zip(&scale) {
        *x *= s;
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

impl Problem<'_> {
    fn tau(&self, n: usize) -> f64 {
        (n as f64 - self.mid) * self.dt
    }

    /// One pass over the samples at frequencies `w` and linear coefficients `coef`
    /// (c, a_1, b_1, ...): returns the residual sum of squares and fills `grad` (length
    /// 1 + 3K) with `J^T r`, the frequency entries last.
    fn pass(&self, w: &[f64], coef: &[f64], grad: &mut [f64]) -> f64 {
        let k = w.len();
        let rot: Vec<(f64, f64)> = w.iter().map(|wi| (wi * self.dt).sin_cos()).collect();
        let mut sn = vec![0.0; k];
        let mut cs = vec![0.0; k];
        // Per component: sum r c, sum r s, sum r tau c, sum r tau s.
        let mut acc = vec![[0.0_f64; 4]; k];
        let (mut sum_r, mut ssr) = (0.0, 0.0);
        for start in (0..self.y.len()).step_by(BLOCK) {
            let tau0 = self.tau(start);
            for (i, wi) in w.iter().enumerate() {
                (sn[i], cs[i]) = (wi * tau0).sin_cos();
            }
            let end = (start + BLOCK).min(self.y.len());
            for (offset, &y) in self.y[start..end].iter().enumerate() {
                let tau = self.tau(start + offset);
                let mut model = coef[0];
                for i in 0..k {
                    model += coef[1 + 2 * i] * cs[i] + coef[2 + 2 * i] * sn[i];
                }
                let r = y - model;
                sum_r += r;
                ssr += r * r;
                let rt = r * tau;
                for i in 0..k {
                    let (c, s) = (cs[i], sn[i]);
                    let a = &mut acc[i];
                    a[0] += r * c;
                    a[1] += r * s;
                    a[2] += rt * c;
                    a[3] += rt * s;
                    let (sr, cr) = rot[i];
                    cs[i] = c * cr - s * sr;
                    sn[i] = s * cr + c * sr;
                }
            }
        }
        grad[0] = sum_r;
        for i in 0..k {
            let (a, b) = (coef[1 + 2 * i], coef[2 + 2 * i]);
            grad[1 + 2 * i] = acc[i][0];
            grad[2 + 2 * i] = acc[i][1];
            // d model / d w_i = tau (b cos - a sin).
            grad[1 + 2 * k + i] = b * acc[i][2] - a * acc[i][3];
        }
        ssr
    }

    /// The Gram matrix `J^T J` (row-major, p = 1 + 3K) at (w, coef), in closed form.
    fn gram(&self, w: &[f64], coef: &[f64]) -> Vec<f64> {
        let n = self.y.len();
        let k = w.len();
        let p = 1 + 3 * k;
        let mut h = vec![0.0; p * p];
        let mut set = |i: usize, j: usize, v: f64| {
            h[i * p + j] = v;
            h[j * p + i] = v;
        };
        let (ai, bi, wi) = (
            |i: usize| 1 + 2 * i,
            |i: usize| 2 + 2 * i,
            |i: usize| 1 + 2 * k + i,
        );
        set(0, 0, n as f64);
        for i in 0..k {
            let m = moments(n, self.dt, w[i]);
            let a = coef[ai(i)];
            set(0, ai(i), m[0]);
            set(0, bi(i), 0.0);
            set(0, wi(i), -a * m[1]);
        }
        for i in 0..k {
            for j in 0..k {
                let md = moments(n, self.dt, w[i] - w[j]);
                let ms = moments(n, self.dt, w[i] + w[j]);
                let (aj, bj) = (coef[ai(j)], coef[bi(j)]);
                // sum tau c_i s_j = (M1(S) - M1(D)) / 2, sum tau s_i c_j = (M1(S) + M1(D)) / 2.
                let tcs = 0.5 * (ms[1] - md[1]);
                let tsc = 0.5 * (ms[1] + md[1]);
                if j >= i {
                    set(ai(i), ai(j), 0.5 * (md[0] + ms[0]));
                    set(bi(i), bi(j), 0.5 * (md[0] - ms[0]));
                    let (a, b) = (coef[ai(i)], coef[bi(i)]);
                    set(
                        wi(i),
                        wi(j),
                        0.5 * (b * bj * (md[2] + ms[2]) + a * aj * (md[2] - ms[2])),
                    );
                }
                set(ai(i), bi(j), 0.0);
                // d_j = tau (b_j c_j - a_j s_j); sum tau c_i c_j = sum tau s_i s_j = 0.
                set(ai(i), wi(j), -aj * tcs);
                set(bi(i), wi(j), bj * tsc);
            }
        }
        h
    }
}

/// Fits sinusoids starting from frequencies `start` [rad/s] to `y` sampled every `dt` seconds.
/// Returns the fitted components (in the order of `start`) or `None` when a least-squares
/// problem is singular (e.g. two frequencies that coincide, or one at DC).
pub(crate) fn fit_sinusoids(y: &[f64], dt: f64, start: &[f64]) -> Option<Vec<Component>> {
    let n = y.len();
    let problem = Problem {
        y,
        dt,
        mid: (n as f64 - 1.0) / 2.0,
    };
    let k = start.len();
    let (q, p) = (1 + 2 * k, 1 + 3 * k);
    let bin = std::f64::consts::TAU / (n as f64 * dt);
    let nyquist = std::f64::consts::PI / dt;
    let half_span = problem.mid * dt;
    let mut w = start.to_vec();
    let mut grad = vec![0.0; p];

    // Linear amplitudes at the starting frequencies (the frequency columns vanish at coef = 0).
    let mut coef = vec![0.0; q];
    problem.pass(&w, &coef, &mut grad);
    let h = problem.gram(&w, &coef);
    let h_lin: Vec<f64> = (0..q)
        .flat_map(|i| h[i * p..i * p + q].iter().copied())
        .collect();
    coef = solve_spd(&h_lin, &grad[..q], q)?;
    if k == 0 {
        return Some(Vec::new());
    }

    // Gauss-Newton on all parameters, halving a step only when the sum of squares grows.
    let (mut best_w, mut best_coef) = (w.clone(), coef.clone());
    let mut best_ssr = f64::INFINITY;
    let mut step: Vec<f64> = Vec::new();
    let mut halvings = 0;
    for _ in 0..MAX_ITERATIONS {
        let ssr = if w.iter().all(|&f| f > 0.0 && f < nyquist) {
            problem.pass(&w, &coef, &mut grad)
        } else {
            f64::INFINITY
        };
        if !ssr.is_finite() || ssr > best_ssr * (1.0 + 1e-12) {
            // Worse (or not finite): go back and take half the step.
            halvings += 1;
            if halvings > MAX_HALVINGS || step.is_empty() {
                break;
            }
            step.iter_mut().for_each(|s| *s *= 0.5);
            apply(&best_w, &best_coef, &step, &mut w, &mut coef);
            continue;
        }
        halvings = 0;
        best_ssr = ssr;
        best_w.clone_from(&w);
        best_coef.clone_from(&coef);
        let h = problem.gram(&w, &coef);
        let mut delta = solve_spd(&h, &grad, p)?;
        let largest = delta[q..].iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        if largest > MAX_STEP_BINS * bin {
            let shrink = MAX_STEP_BINS * bin / largest;
            delta.iter_mut().for_each(|d| *d *= shrink);
        }
        apply(&best_w, &best_coef, &delta, &mut w, &mut coef);
        // The decrease of the sum of squares the linearised model predicts for this step.
        let predicted: f64 = grad.iter().zip(&delta).map(|(g, d)| g * d).sum();
        step = delta;
        if largest * half_span < PHASE_TOLERANCE || predicted <= SSR_TOLERANCE * ssr {
            // Converged: the last (tiny) step is a second-order correction, kept.
            best_w.clone_from(&w);
            best_coef.clone_from(&coef);
            break;
        }
    }
    Some(
        best_w
            .iter()
            .enumerate()
            .map(|(i, &frequency)| Component {
                frequency,
                amplitude: best_coef[1 + 2 * i].hypot(best_coef[2 + 2 * i]),
            })
            .collect(),
    )
}

/// `(w, coef) = (w0, coef0) + step`, the step holding the coefficient part first.
fn apply(w0: &[f64], coef0: &[f64], step: &[f64], w: &mut [f64], coef: &mut [f64]) {
    let q = coef0.len();
    for ((c, c0), s) in coef.iter_mut().zip(coef0).zip(&step[..q]) {
        *c = c0 + s;
    }
    for ((f, f0), s) in w.iter_mut().zip(w0).zip(&step[q..]) {
        *f = f0 + s;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn direct(n: usize, dt: f64, alpha: f64) -> [f64; 3] {
        let mid = (n as f64 - 1.0) / 2.0;
        let mut m = [0.0; 3];
        for k in 0..n {
            let tau = (k as f64 - mid) * dt;
            m[0] += (alpha * tau).cos();
            m[1] += tau * (alpha * tau).sin();
            m[2] += tau * tau * (alpha * tau).cos();
        }
        m
    }

    #[test]
    fn closed_form_moments_match_direct_sums() {
        for &(n, dt) in &[(1000_usize, 0.05), (1001, 0.05), (4000, 0.01), (37, 0.3)] {
            let nf = n as f64;
            let scale = [nf, nf * nf * dt, nf * nf * nf * dt * dt];
            let bin = std::f64::consts::TAU / (nf * dt);
            for alpha in [0.0, 2.5 * bin, 3.7 * bin, 1.3, -2.1, 5.0, 9.0, 12.5] {
                let (got, want) = (moments(n, dt, alpha), direct(n, dt, alpha));
                for j in 0..3 {
                    assert!(
                        (got[j] - want[j]).abs() < 1e-12 * scale[j],
                        "n = {n}, alpha = {alpha}, moment {j}: {} vs {}",
                        got[j],
                        want[j]
                    );
                }
            }
        }
    }

    #[test]
    fn gram_matches_the_jacobian() {
        let (n, dt) = (500, 0.07);
        let y = vec![0.0; n];
        let problem = Problem {
            y: &y,
            dt,
            mid: (n as f64 - 1.0) / 2.0,
        };
        let w = [0.9, 1.7, 3.1];
        let coef = [0.2, 1.0, -0.4, 0.3, 0.25, -0.1, 0.05];
        let p = 1 + 3 * w.len();
        let mut want = vec![0.0; p * p];
        for m in 0..n {
            let tau = problem.tau(m);
            let mut row = vec![0.0; p];
            row[0] = 1.0;
            for (i, &wi) in w.iter().enumerate() {
                let (s, c) = (wi * tau).sin_cos();
                row[1 + 2 * i] = c;
                row[2 + 2 * i] = s;
                row[1 + 2 * w.len() + i] = tau * (coef[2 + 2 * i] * c - coef[1 + 2 * i] * s);
            }
            for i in 0..p {
                for j in 0..p {
                    want[i * p + j] += row[i] * row[j];
                }
            }
        }
        let got = problem.gram(&w, &coef);
        for i in 0..p {
            for j in 0..p {
                let scale = (want[i * p + i] * want[j * p + j]).sqrt();
                assert!(
                    (got[i * p + j] - want[i * p + j]).abs() < 1e-12 * scale,
                    "({i}, {j}): {} vs {}",
                    got[i * p + j],
                    want[i * p + j]
                );
            }
        }
    }
}
