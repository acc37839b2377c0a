//! The radiation memory of the Cummins equation: the retardation kernel
//! K(t) = (2/π) ∫₀^∞ B(ω) cos(ωt) dω of the potential-flow damping and its state-space fit.
//!
//! **Kernel.** B(ω) is the potential-flow data's own piecewise-linear B (see the
//! [module](super) doc: linear from 0 at ω = 0 to the first frequency, linear between the
//! tabulated ones, linear to 0 from ω_N to 1.5 ω_N), so the cosine transform is exact,
//! segment by segment: ∫_a^b B cos ωt dω = [B sin(ωt)/t]_a^b + s [cos(ωt)/t²]_a^b with s the
//! segment's slope ([`kernel`]).
//!
//! **State-space fit.** Each DOF pair's kernel is approximated by R damped oscillations on a
//! fixed grid of frequencies, K̂(t) = Σ_r e^{−σ t} (b_r cos ω_r t + c_r sin ω_r t),
//! ω_r = r Δ (r = 0..R−1) on [0, 1.5 ω_N] and σ = 2Δ. The coefficients are the linear
//! least-squares fit of K̂ to K on 2401 times on [0, [`FIT_WINDOW_S`]] (the poles are fixed, so
//! the problem is linear; the sine terms let K̂ have K's zero slope at t = 0). R doubles from 8
//! until the kernel's largest error on that window is at most the tolerance times its peak (R
//! at most 1024; the best fit and its error are kept otherwise). Each pole is one complex
//! state, ż_r = (−σ + iω_r) z_r + q̇_j, with the force −(b_r Re z_r + c_r Im z_r) on DOF i:
//! **stable** by construction (every pole has real part −σ < 0) and, on the diagonal,
//! **exactly passive**: B̂_ii(ω) ≥ 0 for every ω ≥ 0, proven, not sampled. For fixed poles B̂
//! is linear in the coefficients, so the diagonal fits are the kernel least squares subject
//! to the linear constraints B̂(ωⱼ) ≥ 1e-8 max B on a set of frequencies that grows by
//! exchange (the grid's local minima, then every point where the proof finds B̂ < 0), plus
//! ω² B̂ → Σ (σ b_r − ω_r c_r) ≥ 0 at ω → ∞; each finite problem is solved exactly by an
//! active-set method on its dual, and the proof is a branch and bound with a rigorous bound
//! of B̂'' between points, on ω ∈ [0, 2 ω_max] and on u = 1/ω ∈ [0, 1/(2 ω_max)] (u = 0
//! included), so that the whole axis is covered (the `passivity` module; why it is done so:
//! there). The order is the smallest R of the doubling with the kernel error within the
//! tolerance and the diagonal proven passive. The constrained least squares instead of
//! perturbing the residues after an unconstrained fit (Gustavsen & Semlyen's enforcement):
//! the kernel misfit stays the objective, so the order is still chosen by the kernel's
//! error, and no iteration between passivity and accuracy is needed. On the shipped MIT/NREL
//! data the smallest B̂_ii / max B_ii on [0, 3 ω_N] is 5.3e-9 ([`Fit::passivity`]); the
//! unconstrained fits' are −4.0e-4 (surge), −6.4e-4 (heave), −1.6e-5 (pitch), and all three
//! have ω² B̂ → Σ (σ b_r − ω_r c_r) < 0 (negative at every high frequency). The floor 1e-8
//! max B leaves the proof room between constraint points (a floor of 0 would leave the
//! minimum at 0 ± rounding). The price is in heave: the data's own heave damping is slightly
//! negative (down to −5.1e-4 of its peak near 2.1 rad/s, the boundary-element solution's
//! noise), which a passive fit cannot follow, so its kernel error at R = 64 is 9.7e-4 of the
//! peak instead of 4.2e-7 unconstrained (within the 1e-3); surge (R = 16: 4.8e-4 instead of
//! 4.3e-4) and pitch (R = 32: 4.7e-5 either way) hardly change. Only the diagonal is
//! constrained: B̂ as a matrix is not made positive semi-definite (the off-diagonal fits are
//! the plain least squares).
//! The off-diagonal pairs use the symmetric part
//! (B_ij + B_ji)/2.
//! The fitted model's own added mass follows from the Kramers-Kronig relation,
//! Â(ω) − A(∞) = −(1/ω) ∫ K̂ sin ωt dt ([`Fit::transfer`]), which the time domain reproduces
//! exactly; the convolution with the exact kernel ([`convolution`]) is the reference.

use super::{passivity, PotentialFlow};
use crate::planar::linalg::Mat3;
use std::f64::consts::PI;

/// The time window of the kernel-fit error [s].
pub const FIT_WINDOW_S: f64 = 60.0;

/// The DOF pairs (surge 0, heave 1, pitch 2) with i ≤ j.
pub const PAIRS: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

/// The nodes (ω [rad/s], B(ω)) of the piecewise-linear damping of pair (i, j), symmetric part.
pub fn damping_nodes(pf: &PotentialFlow, i: usize, j: usize) -> Vec<(f64, f64)> {
    let r = pf.radiation();
    let mut nodes = vec![(0.0, 0.0)];
    for (w, b) in r.omega.iter().zip(&r.damping) {
        nodes.push((*w, 0.5 * (b[i][j] + b[j][i])));
    }
    let last = r.omega[r.omega.len() - 1];
    nodes.push((1.5 * last, 0.0));
    nodes
}

/// (2/π) ∫ B cos ωt dω over piecewise-linear nodes, exactly.
fn cosine_transform(nodes: &[(f64, f64)], t: f64) -> f64 {
    let mut s = 0.0;
    for w in nodes.windows(2) {
        let ((a, ba), (b, bb)) = (w[0], w[1]);
        if b <= a {
            continue;
        }
        if t.abs() < 1e-9 {
            s += 0.5 * (ba + bb) * (b - a);
            continue;
        }
        let slope = (bb - ba) / (b - a);
        s += (bb * (b * t).sin() - ba * (a * t).sin()) / t;
        s += slope * (-2.0 * (0.5 * (a + b) * t).sin() * (0.5 * (b - a) * t).sin()) / (t * t);
    }
    2.0 / PI * s
}

/// The retardation kernel K(t) [N/m, N, N m per (m/s, rad/s) per s] at t [s] ≥ 0 of the
/// potential-flow damping (pairs symmetrised).
pub fn kernel(pf: &PotentialFlow, t: f64) -> Mat3 {
    let mut k = [[0.0; 3]; 3];
    for (i, j) in PAIRS {
        let v = cosine_transform(&damping_nodes(pf, i, j), t);
        k[i][j] = v;
        k[j][i] = v;
    }
    k
}

/// The radiation force −∫₀^t K(t − τ) v(τ) dτ at the last sample of a velocity history
/// `v` sampled at step `dt` [s] (trapezoidal rule): the reference for the state-space form.
pub fn convolution(pf: &PotentialFlow, v: &[[f64; 3]], dt: f64) -> [f64; 3] {
    let n = v.len();
    let mut f = [0.0; 3];
    if n < 2 {
        return f;
    }
    for (m, vm) in v.iter().enumerate() {
        let w = if m == 0 || m == n - 1 { 0.5 * dt } else { dt };
        let k = kernel(pf, (n - 1 - m) as f64 * dt);
        for i in 0..3 {
            for j in 0..3 {
                f[i] -= w * k[i][j] * vm[j];
            }
        }
    }
    f
}

/// One DOF pair's fit.
#[derive(Debug, Clone, PartialEq)]
pub struct PairFit {
    /// Row (force) DOF.
    pub i: usize,
    /// Column (velocity) DOF.
    pub j: usize,
    /// Decay rate σ [1/s].
    pub sigma: f64,
    /// Frequencies ω_r [rad/s].
    pub omega: Vec<f64>,
    /// Cosine coefficients b_r.
    pub coef: Vec<f64>,
    /// Sine coefficients c_r.
    pub coef_sin: Vec<f64>,
    /// Largest |K̂ − K| on the fit window over the kernel's peak |K|.
    pub error: f64,
    /// Peak |K| on the window.
    pub peak: f64,
    /// Whether the error met the tolerance (R ≤ 1024) and, on the diagonal, B̂ ≥ 0 is proven.
    pub converged: bool,
    /// Diagonal pairs: when B̂(ω) ≥ 0 for every ω ≥ 0 is proven, the smallest B̂ / max B found
    /// on [0, 2 ω_max] (≥ 0); otherwise < 0: the most negative value or bound found over
    /// max B, or −`f64::MIN_POSITIVE` for an order whose kernel error rejected it before the
    /// proof. `None` for the off-diagonal pairs and a zero damping.
    pub passivity: Option<f64>,
}

impl PairFit {
    /// K̂(t).
    pub fn kernel(&self, t: f64) -> f64 {
        let e = (-self.sigma * t).exp();
        self.omega
            .iter()
            .zip(self.coef.iter().zip(&self.coef_sin))
            .map(|(w, (b, c))| e * (b * (w * t).cos() + c * (w * t).sin()))
            .sum()
    }
    /// (B̂(ω), ∫ K̂ sin ωt dt) at ω.
    pub fn transforms(&self, w: f64) -> (f64, f64) {
        let s2 = self.sigma * self.sigma;
        let (mut b, mut k) = (0.0, 0.0);
        let sg = self.sigma;
        for (wr, (c, d)) in self.omega.iter().zip(self.coef.iter().zip(&self.coef_sin)) {
            let (m, p) = (w - wr, w + wr);
            let (lm, lp) = (1.0 / (s2 + m * m), 1.0 / (s2 + p * p));
            b += c * 0.5 * sg * (lm + lp) + d * 0.5 * (p * lp - m * lm);
            k += c * 0.5 * (p * lp + m * lm) + d * 0.5 * sg * (lm - lp);
        }
        (b, k)
    }
}

/// The state-space fit of every DOF pair.
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// The pairs (i ≤ j).
    pub pairs: Vec<PairFit>,
    /// The tolerance asked for (relative to each kernel's peak).
    pub tolerance: f64,
    /// The smallest [`PairFit::passivity`] of the diagonal pairs: ≥ 0 when B̂_ii(ω) ≥ 0 is
    /// proven for every ω ≥ 0 and every i (the smallest B̂_ii / max B_ii found on
    /// [0, 3 ω_N]), < 0 otherwise.
    pub passivity: f64,
}

pub(super) fn solve_dense(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs()))?;
        if a[p][c] == 0.0 {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            if f != 0.0 {
                for k in c..n {
                    a[r][k] -= f * a[c][k];
                }
                b[r] -= f * b[c];
            }
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= a[i][k] * x[k];
        }
        x[i] = s / a[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

fn fit_pair(pf: &PotentialFlow, i: usize, j: usize, tol: f64) -> PairFit {
    let nodes = damping_nodes(pf, i, j);
    let top = nodes[nodes.len() - 1].0;
    let nt = 2400;
    let ts: Vec<f64> = (0..=nt)
        .map(|k| FIT_WINDOW_S * k as f64 / nt as f64)
        .collect();
    let exact: Vec<f64> = ts.iter().map(|&t| cosine_transform(&nodes, t)).collect();
    let peak = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut best: Option<PairFit> = None;
    let mut r = 8usize;
    while r <= 1024 {
        let d = top / (r - 1) as f64;
        let sigma = 2.0 * d;
        let omega: Vec<f64> = (0..r).map(|k| k as f64 * d).collect();
        let n2 = 2 * r;
        let mut g = vec![vec![0.0; n2]; n2];
        let mut h = vec![0.0; n2];
        let mut col = vec![0.0; n2];
        for (t, y) in ts.iter().zip(&exact) {
            let e = (-sigma * t).exp();
            for (k, wr) in omega.iter().enumerate() {
                col[k] = e * (wr * t).cos();
                col[r + k] = e * (wr * t).sin();
            }
            for a in 0..n2 {
                if col[a] == 0.0 {
                    continue;
                }
                h[a] += col[a] * y;
                for b in a..n2 {
                    g[a][b] += col[a] * col[b];
                }
            }
        }
        let trace: f64 = (0..n2).map(|a| g[a][a]).sum();
        for a in 0..n2 {
            for b in 0..a {
                g[a][b] = g[b][a];
            }
            g[a][a] += 1e-13 * trace / n2 as f64;
        }
        let bmax = nodes.iter().fold(0.0f64, |m, n| m.max(n.1));
        let solved = if i == j && bmax > 0.0 {
            let poles = passivity::Poles {
                omega: &omega,
                sigma,
            };
            let accept = |x: &[f64]| {
                let trial = PairFit {
                    i,
                    j,
                    sigma,
                    omega: omega.clone(),
                    coef: x[..r].to_vec(),
                    coef_sin: x[r..].to_vec(),
                    error: 0.0,
                    peak,
                    converged: false,
                    passivity: None,
                };
                let err = ts
                    .iter()
                    .zip(&exact)
                    .map(|(&t, &k)| (trial.kernel(t) - k).abs())
                    .fold(0.0f64, f64::max);
                peak <= 0.0 || err / peak <= tol
            };
            passivity::solve(&g, &h, poles, bmax, top, &accept).map(|p| (p.coef, Some(p.passivity)))
        } else {
            solve_dense(g, h).map(|c| (c, None))
        };
        if let Some((mut coef, passivity)) = solved {
            let coef_sin = coef.split_off(r);
            let fit = PairFit {
                i,
                j,
                sigma,
                omega,
                coef,
                coef_sin,
                error: 0.0,
                peak,
                converged: false,
                passivity,
            };
            let err = ts
                .iter()
                .zip(&exact)
                .map(|(&t, &k)| (fit.kernel(t) - k).abs())
                .fold(0.0f64, f64::max);
            let rel = if peak > 0.0 { err / peak } else { 0.0 };
            let fit = PairFit {
                error: rel,
                converged: rel <= tol && passivity.map_or(true, |p| p >= 0.0),
                ..fit
            };
            let better = match &best {
                None => true,
                Some(b) => fit.error < b.error,
            };
            let done = fit.converged;
            if better {
                best = Some(fit);
            }
            if done {
                break;
            }
        }
        r *= 2;
    }
    best.unwrap_or(PairFit {
        i,
        j,
        sigma: 1.0,
        omega: vec![0.0],
        coef: vec![0.0],
        coef_sin: vec![0.0],
        error: 1.0,
        peak,
        converged: false,
        passivity: (i == j).then_some(-1.0),
    })
}

impl Fit {
    /// Fits every pair of `pf` to the relative kernel tolerance `tol` (module doc).
    pub fn new(pf: &PotentialFlow, tol: f64) -> Fit {
        let pairs: Vec<PairFit> = PAIRS
            .iter()
            .map(|&(i, j)| fit_pair(pf, i, j, tol))
            .collect();
        let passivity = pairs
            .iter()
            .filter_map(|p| p.passivity)
            .fold(f64::INFINITY, f64::min);
        Fit {
            pairs,
            tolerance: tol,
            passivity: if passivity.is_finite() {
                passivity
            } else {
                0.0
            },
        }
    }

    /// The fitted model's (Â(ω) − A(∞), B̂(ω)) at ω > 0 [rad/s].
    pub fn transfer(&self, w: f64) -> (Mat3, Mat3) {
        let mut a = [[0.0; 3]; 3];
        let mut b = [[0.0; 3]; 3];
        for p in &self.pairs {
            let (bb, ks) = p.transforms(w);
            for (x, y) in [(p.i, p.j), (p.j, p.i)] {
                b[x][y] = bb;
                a[x][y] = -ks / w;
            }
        }
        (a, b)
    }

    /// Total number of complex states of the time domain (each off-diagonal pair twice).
    pub fn states(&self) -> usize {
        self.pairs
            .iter()
            .map(|p| {
                if p.i == p.j {
                    p.coef.len()
                } else {
                    2 * p.coef.len()
                }
            })
            .sum()
    }

    /// The largest relative kernel error over the pairs.
    pub fn error(&self) -> f64 {
        self.pairs.iter().map(|p| p.error).fold(0.0, f64::max)
    }
}

/// One complex radiation state of the time domain: ż = p z + q̇_col, force on `row`
/// −(b Re z + c Im z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// The DOF the force acts on.
    pub row: usize,
    /// The DOF whose velocity drives the state.
    pub col: usize,
    /// The pole −σ + iω_r [1/s].
    pub pole: crate::sea::Complex64,
    /// b_r.
    pub b: f64,
    /// c_r.
    pub c: f64,
}

impl Fit {
    /// The time domain's states (each off-diagonal pair once per orientation).
    pub fn state_list(&self) -> Vec<State> {
        let mut out = Vec::new();
        for p in &self.pairs {
            let dirs: &[(usize, usize)] = if p.i == p.j {
                &[(p.i, p.j)][..]
            } else {
                &[(p.i, p.j), (p.j, p.i)][..]
            };
            for &(row, col) in dirs {
                for ((w, b), c) in p.omega.iter().zip(&p.coef).zip(&p.coef_sin) {
                    if *b == 0.0 && *c == 0.0 {
                        continue;
                    }
                    out.push(State {
                        row,
                        col,
                        pole: crate::sea::Complex64::new(-p.sigma, *w),
                        b: *b,
                        c: *c,
                    });
                }
            }
        }
        out
    }
}
