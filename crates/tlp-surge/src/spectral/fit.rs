//! Hann-weighted nonlinear least-squares fit of a sum of sinusoids to a uniformly sampled
//! series.
//!
//! Model: `y(t) = c + sum_i a_i cos(w_i tau) + b_i sin(w_i tau)`, with tau = t - t_mid measured
//! from the middle of the record, so the sample times are exactly symmetric about 0 (which
//! keeps the frequency columns of the Jacobian small and centred, and makes half of the moments
//! below vanish). The fit minimises the **weighted** sum of squares
//!
//! ```text
//! S = sum_n w_n r_n^2,   r_n = y_n - model(tau_n),   w_n = cos^2(pi tau_n / (N dt))
//!                                                        = sin^2(pi (n + 1/2) / N),
//! ```
//!
//! a Hann window centred on the record (the FFT's periodic Hann window shifted by half a sample
//! so that it is symmetric about tau = 0). The amplitudes are first solved for linearly at the
//! starting frequencies, then all parameters (c, a_i, b_i, w_i) are moved together by
//! Gauss-Newton steps, halved only when S increases; it stops when the phase change over the
//! half record, or the decrease of S the step promises, becomes negligible.
//!
//! # Why the weight
//!
//! The normal equations couple every modelled tone with whatever the model leaves out through
//! sums `sum_n w_n tau_n^k cos(delta tau_n)` over the record, delta the frequency difference.
//! Unweighted (w = 1) these are Dirichlet kernels that decay only as 1/delta: a tone of
//! amplitude B left out at d bins from a fitted tone of amplitude A moves its frequency by an
//! amount of order (B / A) / d bins (on the paper's forced case, 2.3e-8 rad/s at W = 2 rad/s
//! with the 10 strongest of its ~30 lines fitted, where the Hann interpolation that starts the
//! fit was within 1e-9). With the Hann weight, which falls to zero with zero slope at both
//! ends of the record, the kernels decay as 1/d^3 and the bias as (B / A) / d^3. The price is
//! statistical: in white noise of variance sigma^2 the weighted estimates have variances
//!
//! ```text
//! var(w_i) = (2 sigma^2 / A_i^2) sum w^2 tau^2 / (sum w tau^2)^2
//!          = 2.34 x the unweighted (Cramer-Rao) 24 sigma^2 / (A^2 N^3 dt^2),
//! var(A_i) = 2 sigma^2 sum w^2 / (sum w)^2
//!          = 1.5 x the unweighted 2 sigma^2 / N,
//! ```
//!
//! (first order in sigma, separated tones, N >> 1), i.e. standard deviations 1.53 and 1.22
//! times the Cramer-Rao bounds.
//!
//! # Cost: O(N K) per iteration
//!
//! * The gradient `J^T W r` is accumulated from the residual `r = y - model` in one pass over
//!   the samples, in blocks of [`BLOCK`] samples: each component's sines and cosines in a block
//!   are its values at the block start (one `sin_cos`) combined with a table of `sin_cos(w m
//!   dt)`, m < BLOCK, built once per pass, so the inner loops are plain vector operations and
//!   the rounding error stays at a few ulps along the whole record. Because the gradient is
//!   formed from the residual, its rounding error scales with the residual, not with the data,
//!   and the fixed point (`J^T W r = 0`) is as accurate as the data allow.
//! * The Gram matrix `J^T W J` needs no pass over the data: with `w = 1/2 + cos(Omega tau) / 2`,
//!   `Omega = 2 pi / (N dt)`, every entry is a sum over the symmetric grid `tau_m = m dt`
//!   (m = -(N-1)/2 ..= (N-1)/2) of `tau^k cos(alpha tau)` or `tau^k sin(alpha tau)` at
//!   `alpha = w_i ± w_j` and `alpha ± Omega` ([`weighted_moments`]), which product-to-sum
//!   formulas reduce to the Dirichlet kernel `D(u) = sum_m cos(2 m u) = sin(N u) / sin(u)`,
//!   `u = alpha dt / 2`, and its first two derivatives ([`moments`]). Odd moments of cosines and
//!   even moments of sines vanish by symmetry. Where `sin(u)` is small (alpha near 0 or near
//!   the sampling frequency 2 pi / dt) the closed form cancels, and the sums are taken directly.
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
/// A step that promised to lower the sum of squares by less than this fraction of it, and did
/// not lower it, is below the rounding of the computed sum (the model is evaluated to ~1e-16 of
/// the data, the sum of squares to about 1e-9 of itself when the residual is 1e-7 of the data):
/// the fit has converged.
const UNRESOLVED_DECREASE: f64 = 1e-8;
/// A scaled Cholesky pivot below this makes the problem singular (condition number ~1e10).
const PIVOT_TOLERANCE: f64 = 1e-10;
/// Samples per block of [`Problem::pass`] (per-component tables of this length).
const BLOCK: usize = 64;
/// Below this value of `N |sin(alpha dt / 2)|` the moments are summed directly (O(N)). Above it
/// the closed forms lose at most a factor `1 / (N sin(u))^2` of accuracy to cancellation,
/// relative to the scale `N^(k+1) dt^k` of the k-th moment: a few ulps. The Hann weights need
/// the moments at alpha = ±(one bin), where `N sin(u) = pi`, for every diagonal entry, so this
/// must stay below pi for the Gram matrix to cost O(K^2) and not O(N K).
const DIRECT_SUM_BELOW: f64 = 1.0;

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

/// The weights `w_n = sin^2(pi (n + 1/2) / N) = cos^2(pi tau_n / (N dt))`, n = 0..N, of the
/// Hann-weighted fit (symmetric about the middle of the record, zero to O(1/N^2) with zero
/// slope at both ends, summing to N/2 exactly), computed a block at a time and never stored
/// for the whole record: `out[m] = w_{start + m}` from `sin(phi_0 + m delta) = sin(phi_0)
/// T_c[m] + cos(phi_0) T_s[m]`, `phi_0 = pi (start + 1/2) / N`, `delta = pi / N`, with the
/// tables `T_c[m] = cos(m delta)`, `T_s[m] = sin(m delta)` of [`weight_tables`] (a few ulps, as
/// the model's sines in [`Problem::pass`]).
fn hann_weight_block(n: usize, start: usize, tables: &(Vec<f64>, Vec<f64>), out: &mut [f64]) {
    let (s0, c0) = (std::f64::consts::PI * (start as f64 + 0.5) / n as f64).sin_cos();
    for ((w, &tc), &ts) in out.iter_mut().zip(&tables.0).zip(&tables.1) {
        let s = s0 * tc + c0 * ts;
        *w = s * s;
    }
}

/// `(cos(m pi / N), sin(m pi / N))` for m < `block`: the tables of [`hann_weight_block`].
fn weight_tables(n: usize, block: usize) -> (Vec<f64>, Vec<f64>) {
    (0..block)
        .map(|m| (std::f64::consts::PI * m as f64 / n as f64).sin_cos())
        .map(|(s, c)| (c, s))
        .unzip()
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

/// The weighted moments `[sum w cos(alpha tau), sum w tau sin(alpha tau),
/// sum w tau^2 cos(alpha tau)]` with the Hann weights `w = 1/2 + cos(Omega tau) / 2`,
/// `Omega = 2 pi / (N dt)`: since `cos(Omega tau) cs(alpha tau) = (cs((alpha + Omega) tau) +
/// cs((alpha - Omega) tau)) / 2` for cs = cos or sin, each is `M(alpha) / 2 + (M(alpha + Omega)
/// + M(alpha - Omega)) / 4` in terms of the unweighted [`moments`].
fn weighted_moments(n: usize, dt: f64, alpha: f64) -> [f64; 3] {
    let omega = std::f64::consts::TAU / (n as f64 * dt);
    let (m0, mp, mm) = (
        moments(n, dt, alpha),
        moments(n, dt, alpha + omega),
        moments(n, dt, alpha - omega),
    );
    [0, 1, 2].map(|j| 0.5 * m0[j] + 0.25 * (mp[j] + mm[j]))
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

/// Lanes of the unrolled dot products in [`dot4`] (independent partial sums, which the
/// compiler maps onto SIMD registers).
const LANES: usize = 4;

/// `[sum r c, sum r s, sum rt c, sum rt s]` over equal-length slices, in [`LANES`] partial sums.
fn dot4(r: &[f64], rt: &[f64], c: &[f64], s: &[f64]) -> [f64; 4] {
    let mut acc = [[0.0_f64; LANES]; 4];
    let chunks = r
        .chunks_exact(LANES)
        .zip(rt.chunks_exact(LANES))
        .zip(c.chunks_exact(LANES).zip(s.chunks_exact(LANES)));
    for ((r, rt), (c, s)) in chunks {
        for l in 0..LANES {
            acc[0][l] += r[l] * c[l];
            acc[1][l] += r[l] * s[l];
            acc[2][l] += rt[l] * c[l];
            acc[3][l] += rt[l] * s[l];
        }
    }
    let mut out = acc.map(|a| a.iter().sum::<f64>());
    let tail = r.len() - r.len() % LANES;
    for m in tail..r.len() {
        out[0] += r[m] * c[m];
        out[1] += r[m] * s[m];
        out[2] += rt[m] * c[m];
        out[3] += rt[m] * s[m];
    }
    out
}

impl Problem<'_> {
    fn tau(&self, n: usize) -> f64 {
        (n as f64 - self.mid) * self.dt
    }

    /// One pass over the samples at frequencies `w` (the first `free` of them fitted, the others
    /// held) and linear coefficients `coef` (c, a_1, b_1, ...): returns the weighted residual
    /// sum of squares `sum w r^2` and fills `grad` (length 1 + 2K + free) with `J^T W r`, the
    /// frequency entries last.
    ///
    /// The samples are taken in blocks of [`BLOCK`]: with `tau = tau_0 + m dt` in a block,
    /// `cos(w tau) = cos(w tau_0) T_c[m] - sin(w tau_0) T_s[m]` and `sin(w tau) = sin(w tau_0)
    /// T_c[m] + cos(w tau_0) T_s[m]` from per-component tables `T_c[m] = cos(w m dt)`, `T_s[m] =
    /// sin(w m dt)` built once per pass, so the model and the sums over a block are plain
    /// vector operations (a few ulps of rounding, no error growth along the record).
    fn pass(&self, w: &[f64], free: usize, coef: &[f64], grad: &mut [f64]) -> f64 {
        let (n, k) = (self.y.len(), w.len());
        let block = BLOCK.min(n);
        let mut table_c = vec![0.0; k * block];
        let mut table_s = vec![0.0; k * block];
        for (i, wi) in w.iter().enumerate() {
            for m in 0..block {
                let (s, c) = (wi * m as f64 * self.dt).sin_cos();
                table_c[i * block + m] = c;
                table_s[i * block + m] = s;
            }
        }
        // Per component: sum r c, sum r s, sum r tau c, sum r tau s.
        let mut acc = vec![[0.0_f64; 4]; k];
        let mut seeds = vec![(0.0, 0.0); k];
        let (mut model, mut r, mut rt) = (vec![0.0; block], vec![0.0; block], vec![0.0; block]);
        let tables = weight_tables(n, block);
        let mut weight = vec![0.0; block];
        let (mut sum_r, mut ssr) = (0.0, 0.0);
        for start in (0..n).step_by(block) {
            let len = block.min(n - start);
            let tau0 = self.tau(start);
            hann_weight_block(n, start, &tables, &mut weight[..len]);
            model[..len].fill(coef[0]);
            for (i, wi) in w.iter().enumerate() {
                let (s0, c0) = (wi * tau0).sin_cos();
                seeds[i] = (s0, c0);
                let (a, b) = (coef[1 + 2 * i], coef[2 + 2 * i]);
                let (alpha, beta) = (a * c0 + b * s0, b * c0 - a * s0);
                let range = i * block..i * block + len;
                for ((m, &c), &s) in model[..len]
                    .iter_mut()
                    .zip(&table_c[range.clone()])
                    .zip(&table_s[range])
                {
                    *m += alpha * c + beta * s;
                }
            }
            for j in 0..len {
                let residual = self.y[start + j] - model[j];
                let weighted = weight[j] * residual;
                r[j] = weighted;
                rt[j] = weighted * self.tau(start + j);
                sum_r += weighted;
                ssr += weighted * residual;
            }
            for (i, (&(s0, c0), sums)) in seeds.iter().zip(acc.iter_mut()).enumerate() {
                let range = i * block..i * block + len;
                let d = dot4(
                    &r[..len],
                    &rt[..len],
                    &table_c[range.clone()],
                    &table_s[range],
                );
                sums[0] += c0 * d[0] - s0 * d[1];
                sums[1] += s0 * d[0] + c0 * d[1];
                sums[2] += c0 * d[2] - s0 * d[3];
                sums[3] += s0 * d[2] + c0 * d[3];
            }
        }
        grad[0] = sum_r;
        for (i, sums) in acc.iter().enumerate() {
            grad[1 + 2 * i] = sums[0];
            grad[2 + 2 * i] = sums[1];
            if i < free {
                // d model / d w_i = tau (b cos - a sin).
                grad[1 + 2 * k + i] = coef[2 + 2 * i] * sums[2] - coef[1 + 2 * i] * sums[3];
            }
        }
        ssr
    }

    /// The weighted Gram matrix `J^T W J` (row-major, p = 1 + 2K + free) at (w, coef), in
    /// closed form.
    fn gram(&self, w: &[f64], free: usize, coef: &[f64]) -> Vec<f64> {
        let n = self.y.len();
        let k = w.len();
        let p = 1 + 2 * k + free;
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
        set(0, 0, weighted_moments(n, self.dt, 0.0)[0]);
        for i in 0..k {
            let m = weighted_moments(n, self.dt, w[i]);
            set(0, ai(i), m[0]);
            if i < free {
                set(0, wi(i), -coef[ai(i)] * m[1]);
            }
        }
        for i in 0..k {
            for j in i..k {
                let md = weighted_moments(n, self.dt, w[i] - w[j]);
                let ms = weighted_moments(n, self.dt, w[i] + w[j]);
                set(ai(i), ai(j), 0.5 * (md[0] + ms[0]));
                set(bi(i), bi(j), 0.5 * (md[0] - ms[0]));
                // d_j = tau (b_j c_j - a_j s_j); sum tau c_i c_j = sum tau s_i s_j = 0;
                // sum tau c_i s_j = (M1(S) - M1(D)) / 2, sum tau s_i c_j = (M1(S) + M1(D)) / 2
                // (M1 odd: swapping i and j flips the sign of M1(D)).
                for (x, y, sign) in [(i, j, 1.0), (j, i, -1.0)] {
                    if y < free && (x != y || sign > 0.0) {
                        let tcs = 0.5 * (ms[1] - sign * md[1]);
                        let tsc = 0.5 * (ms[1] + sign * md[1]);
                        set(ai(x), wi(y), -coef[ai(y)] * tcs);
                        set(bi(x), wi(y), coef[bi(y)] * tsc);
                    }
                }
                if j < free {
                    let (a, b) = (coef[ai(i)], coef[bi(i)]);
                    let (aj, bj) = (coef[ai(j)], coef[bi(j)]);
                    set(
                        wi(i),
                        wi(j),
                        0.5 * (b * bj * (md[2] + ms[2]) + a * aj * (md[2] - ms[2])),
                    );
                }
            }
        }
        h
    }
}

/// Where the fitted components may go: the fit stops early, returning its current (best)
/// iterate, as soon as a component leaves `max_drift` rad/s around its `centre` or its
/// amplitude falls below `min_relative` times the largest, so that the caller can drop it and
/// refit the rest (a spurious component, with a frequency the data do not determine, would
/// otherwise hold back the whole Gauss-Newton iteration).
pub(crate) struct Bounds<'a> {
    /// Centre of each component's allowed interval [rad/s] (its first starting value).
    pub centre: &'a [f64],
    /// Half-width of the allowed intervals [rad/s].
    pub max_drift: f64,
    /// Smallest amplitude, as a fraction of the largest.
    pub min_relative: f64,
}

impl Bounds<'_> {
    /// True when one of the first `free` components of (w, coef) is out of bounds.
    fn violated(&self, w: &[f64], free: usize, coef: &[f64]) -> bool {
        let amplitude = |i: usize| coef[1 + 2 * i].hypot(coef[2 + 2 * i]);
        let largest = (0..w.len()).fold(0.0_f64, |m, i| m.max(amplitude(i)));
        (0..free).any(|i| {
            (w[i] - self.centre[i]).abs() > self.max_drift
                || amplitude(i) < self.min_relative * largest
        })
    }
}

/// Fits sinusoids starting from frequencies `start` [rad/s] to `y` sampled every `dt` seconds,
/// weighting the squared residuals by the Hann weights of [`hann_weight_block`]. The
/// frequencies of the first `free` components are fitted; the others are held at their
/// starting values (only their amplitudes and phases are fitted, so that weak tones, whose
/// frequencies the data determine poorly, still take their own content out of the residual
/// without making the problem ill-conditioned).
/// Returns the fitted components (in the order of `start`) or `None` when a least-squares
/// problem is singular (e.g. two frequencies that coincide, or one at DC). Stops early when a
/// free component leaves its `bounds`.
///
/// # Panics
/// When `bounds.centre` and `start` differ in length, or `free` exceeds the number of
/// components (programmer errors).
pub(crate) fn fit_sinusoids(
    y: &[f64],
    dt: f64,
    start: &[f64],
    free: usize,
    bounds: &Bounds<'_>,
) -> Option<Vec<Component>> {
    let n = y.len();
    assert_eq!(bounds.centre.len(), start.len(), "one centre per component");
    assert!(free <= start.len(), "free components among the fitted ones");
    let problem = Problem {
        y,
        dt,
        mid: (n as f64 - 1.0) / 2.0,
    };
    let k = start.len();
    let (q, p) = (1 + 2 * k, 1 + 2 * k + free);
    let bin = std::f64::consts::TAU / (n as f64 * dt);
    let nyquist = std::f64::consts::PI / dt;
    let half_span = problem.mid * dt;
    let mut w = start.to_vec();
    let mut grad = vec![0.0; p];

    // Linear amplitudes at the starting frequencies (the frequency columns vanish at coef = 0).
    let mut coef = vec![0.0; q];
    problem.pass(&w, free, &coef, &mut grad);
    let h = problem.gram(&w, free, &coef);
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
    let mut promised = f64::INFINITY;
    let mut halvings = 0;
    for _ in 0..MAX_ITERATIONS {
        let ssr = if w.iter().all(|&f| f > 0.0 && f < nyquist) {
            problem.pass(&w, free, &coef, &mut grad)
        } else {
            f64::INFINITY
        };
        if !ssr.is_finite() || ssr > best_ssr * (1.0 + 1e-12) {
            // Worse (or not finite): go back and take half the step, unless the step was
            // already below what the computed sum of squares resolves.
            halvings += 1;
            if halvings > MAX_HALVINGS
                || step.is_empty()
                || (ssr.is_finite() && promised <= UNRESOLVED_DECREASE * best_ssr)
            {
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
        if bounds.violated(&w, free, &coef) {
            break;
        }
        let h = problem.gram(&w, free, &coef);
        let mut delta = solve_spd(&h, &grad, p)?;
        let largest = delta[q..].iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        if largest > MAX_STEP_BINS * bin {
            let shrink = MAX_STEP_BINS * bin / largest;
            delta.iter_mut().for_each(|d| *d *= shrink);
        }
        apply(&best_w, &best_coef, &delta, &mut w, &mut coef);
        // The decrease of the sum of squares the linearised model predicts for this step.
        let predicted: f64 = grad.iter().zip(&delta).map(|(g, d)| g * d).sum();
        promised = predicted;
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
            for alpha in [
                0.0,
                0.2 * bin,
                0.4 * bin,
                bin,
                -bin,
                2.0 * bin,
                2.5 * bin,
                3.7 * bin,
                1.3,
                -2.1,
                5.0,
                9.0,
                12.5,
            ] {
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

    /// All the weights of a record, block by block as [`Problem::pass`] computes them.
    fn weights_by_blocks(n: usize) -> Vec<f64> {
        let block = BLOCK.min(n);
        let tables = weight_tables(n, block);
        let mut all = vec![0.0; n];
        for start in (0..n).step_by(block) {
            let len = block.min(n - start);
            hann_weight_block(n, start, &tables, &mut all[start..start + len]);
        }
        all
    }

    #[test]
    fn hann_weights_match_the_direct_formula_are_symmetric_and_sum_to_half_the_length() {
        for n in [4_usize, 5, 63, 64, 65, 1000, 1001, 100_001] {
            let w = weights_by_blocks(n);
            let sum: f64 = w.iter().sum();
            assert!(
                (sum - n as f64 / 2.0).abs() < 1e-12 * n as f64,
                "n = {n}: {sum}"
            );
            for k in 0..n {
                // The direct formula, written as the cosine form cos^2(pi tau / (N dt)).
                let tau = k as f64 - (n as f64 - 1.0) / 2.0;
                let direct = (std::f64::consts::PI * tau / n as f64).cos().powi(2);
                assert!(
                    (w[k] - direct).abs() < 1e-15,
                    "n = {n}, k = {k}: {}",
                    w[k] - direct
                );
                assert!((w[k] - w[n - 1 - k]).abs() < 1e-15, "n = {n}, k = {k}");
            }
        }
    }

    #[test]
    fn gram_and_gradient_match_the_weighted_jacobian() {
        let (n, dt) = (500, 0.07);
        let y: Vec<f64> = (0..n)
            .map(|m| (0.37 * m as f64).sin() + 0.1 * (m as f64 * 0.011).cos())
            .collect();
        let problem = Problem {
            y: &y,
            dt,
            mid: (n as f64 - 1.0) / 2.0,
        };
        let w = [0.9, 1.7, 3.1];
        let k = w.len();
        let coef = [0.2, 1.0, -0.4, 0.3, 0.25, -0.1, 0.05];
        for free in 0..=k {
            let p = 1 + 2 * k + free;
            let (mut want_h, mut want_g, mut want_ssr) = (vec![0.0; p * p], vec![0.0; p], 0.0);
            for (m, &ym) in y.iter().enumerate() {
                let tau = problem.tau(m);
                let mut row = vec![0.0; p];
                row[0] = 1.0;
                let mut model = coef[0];
                for (i, &wi) in w.iter().enumerate() {
                    let (s, c) = (wi * tau).sin_cos();
                    row[1 + 2 * i] = c;
                    row[2 + 2 * i] = s;
                    model += coef[1 + 2 * i] * c + coef[2 + 2 * i] * s;
                    if i < free {
                        row[1 + 2 * k + i] = tau * (coef[2 + 2 * i] * c - coef[1 + 2 * i] * s);
                    }
                }
                // The weight written independently: cos^2 of pi tau over the DFT period N dt.
                let weight = (std::f64::consts::PI * tau / (n as f64 * dt)).cos().powi(2);
                let r = ym - model;
                want_ssr += weight * r * r;
                for i in 0..p {
                    want_g[i] += weight * row[i] * r;
                    for j in 0..p {
                        want_h[i * p + j] += weight * row[i] * row[j];
                    }
                }
            }
            let got_h = problem.gram(&w, free, &coef);
            let mut got_g = vec![0.0; p];
            let got_ssr = problem.pass(&w, free, &coef, &mut got_g);
            assert!((got_ssr - want_ssr).abs() < 1e-12 * want_ssr);
            for i in 0..p {
                let scale = want_h[i * p + i].sqrt() * want_ssr.sqrt();
                assert!(
                    (got_g[i] - want_g[i]).abs() < 1e-12 * scale,
                    "free = {free}, gradient {i}: {} vs {}",
                    got_g[i],
                    want_g[i]
                );
                for j in 0..p {
                    let scale = (want_h[i * p + i] * want_h[j * p + j]).sqrt();
                    assert!(
                        (got_h[i * p + j] - want_h[i * p + j]).abs() < 1e-12 * scale,
                        "free = {free}, ({i}, {j}): {} vs {}",
                        got_h[i * p + j],
                        want_h[i * p + j]
                    );
                }
            }
        }
    }
}
