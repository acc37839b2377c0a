//! Exact passivity of a diagonal radiation fit ([`super::retardation`]): the kernel least
//! squares subject to B̂(ω) ≥ 0, and the proof that the minimum of B̂ over every ω ≥ 0 is
//! non-negative.
//!
//! For fixed poles −σ + iω_r the fitted damping is linear in the coefficients x = (b, c):
//! B̂(ω) = ½ Σ_r [(b_r σ − c_r m)/(σ² + m²) + (b_r σ + c_r p)/(σ² + p²)], m = ω − ω_r,
//! p = ω + ω_r. On ω ≥ 2 ω_max the proof works with h(u) = ω² B̂(ω) of u = 1/ω instead,
//! h(u) = ½ Σ_r [(b_r σ + c_r ω_r)(1/D₋ + 1/D₊) − 4 c_r ω_r/(D₋ D₊)] with
//! D∓ = σ²u² + (1 ∓ ω_r u)², smooth on the closed u ∈ [0, 1/(2 ω_max)]: its value at u = 0
//! is L = Σ_r (σ b_r − ω_r c_r), the limit of ω² B̂ (B̂ ≥ 0 at high frequency needs L ≥ 0).
//!
//! **Constrained least squares** ([`solve`]): minimise ½ xᵀGx − hᵀx (G, h the kernel's normal
//! equations) subject to aⱼ·x ≥ fⱼ on a finite set of rows (B̂(ωⱼ) or h(uⱼ), with a floor
//! fⱼ > 0 of [`FLOOR`] times max B). The set grows by exchange: the grid points where the
//! solution is below half the floor, then the points where the proof finds B̂ < 0, each at its
//! refined local minimum, are added and the problem solved again, until the proof succeeds.
//! Each finite problem is solved exactly (to the active set's tolerance, 1e-3 of the floor) by
//! its dual, min ½ λᵀWλ − qᵀλ over λ ≥ 0 with W = A G⁻¹ Aᵀ and q = f − A G⁻¹h, by an
//! active-set (Lawson–Hanson) method; x = G⁻¹(h + Aᵀλ). Written by hand: the problems are
//! small and dense (2R ≤ 2048 unknowns, tens of constraints), the dual needs only the
//! Cholesky factor of G, and an interior-point crate (clarabel, osqp) would solve to a
//! tolerance, not to the exact active set, for a new dependency.
//!
//! **Proof** ([`certify`]): branch and bound on intervals [a, b] of ω ∈ [0, 2 ω_max] and of
//! u ∈ [0, 1/(2 ω_max)]. On an interval where |f''| ≤ M, f ≥ min(f(a), f(b)) − M (b − a)²/8
//! (the linear interpolant minus the interpolation error bound). M is bounded term by term:
//! |d²/dm² 1/(σ²+m²)| ≤ 6/(σ²+d²)², |d²/dm² m/(σ²+m²)| ≤ 6/(σ²+d²)^{3/2} with d the
//! smallest |m| on the interval; in u, |(1/D)''| ≤ (2 D'² + 2αD)/D³ with D's bounds on the
//! interval (D = αu² ∓ 2ω_r u + 1, α = σ² + ω_r²). Each value is lowered by a bound of its
//! own rounding error (2 (n + 10) ε Σ|terms|). An interval whose bound is negative is halved
//! until the bound is ≥ 0 (proven), an end point is negative (a violation, handed to the
//! exchange) or it is narrower than 1e-13 of the range (not proven). u = 0 is a grid point,
//! so the proof covers the whole frequency axis.

/// The constraint floor relative to max_ω B(ω): B̂(ωⱼ) ≥ 1e-8 max B at the constraint rows
/// (and h(uⱼ) ≥ 1e-8 max B ω_max²), so that the proof has room between the rows.
pub(super) const FLOOR: f64 = 1e-8;

/// Exchange rounds at most.
const ROUNDS: usize = 60;

/// Initial intervals of the ω and u grids.
const GRID_W: usize = 4000;
const GRID_U: usize = 2000;

/// Function evaluations of one proof at most (then: not proven).
const MAX_EVALS: usize = 400_000;

/// The poles of one fit: ω_r [rad/s] and σ [1/s].
#[derive(Clone, Copy)]
pub(super) struct Poles<'a> {
    pub omega: &'a [f64],
    pub sigma: f64,
}

/// Which variable a row or interval is in.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Var {
    /// ω [rad/s]: B̂(ω).
    W,
    /// u = 1/ω [s/rad]: h(u) = ω² B̂.
    U,
}

impl Poles<'_> {
    fn n(&self) -> usize {
        2 * self.omega.len()
    }

    /// The row a with f = a·x (B̂(ω) or h(u)).
    fn row(&self, var: Var, s: f64) -> Vec<f64> {
        let r = self.omega.len();
        let mut a = vec![0.0; 2 * r];
        for (k, &wr) in self.omega.iter().enumerate() {
            (a[k], a[r + k]) = self.basis(var, s, wr);
        }
        a
    }

    /// The row's entries (cosine, sine) of the pole at ω_r.
    fn basis(&self, var: Var, s: f64, wr: f64) -> (f64, f64) {
        let sg = self.sigma;
        let s2 = sg * sg;
        match var {
            Var::W => {
                let (m, p) = (s - wr, s + wr);
                let (lm, lp) = (1.0 / (s2 + m * m), 1.0 / (s2 + p * p));
                (0.5 * sg * (lm + lp), 0.5 * (p * lp - m * lm))
            }
            Var::U => {
                let (dm, dp) = d_pair(s2, wr, s);
                let (fm, fp) = (1.0 / dm, 1.0 / dp);
                (
                    0.5 * sg * (fm + fp),
                    0.5 * (wr * (fm + fp) - 4.0 * wr * fm * fp),
                )
            }
        }
    }

    /// (f, bound of its rounding error).
    fn eval(&self, x: &[f64], var: Var, s: f64) -> (f64, f64) {
        let r = self.omega.len();
        let (mut v, mut abs) = (0.0, 0.0);
        for (k, &wr) in self.omega.iter().enumerate() {
            let (p, q) = self.basis(var, s, wr);
            let (tp, tq) = (p * x[k], q * x[r + k]);
            v += tp + tq;
            abs += tp.abs() + tq.abs();
        }
        (v, 2.0 * (self.n() as f64 + 10.0) * f64::EPSILON * abs)
    }

    /// A bound of |f''| on [a, b].
    fn curvature(&self, x: &[f64], var: Var, a: f64, b: f64) -> f64 {
        let r = self.omega.len();
        let sg = self.sigma;
        let s2 = sg * sg;
        let mut m = 0.0;
        for (k, &wr) in self.omega.iter().enumerate() {
            let (bk, ck) = (x[k].abs(), x[r + k].abs());
            match var {
                Var::W => {
                    let dm = if wr < a {
                        a - wr
                    } else if wr > b {
                        wr - b
                    } else {
                        0.0
                    };
                    let dp = a + wr;
                    let e1 = |d: f64| 6.0 / ((s2 + d * d) * (s2 + d * d));
                    let e2 = |d: f64| {
                        let t = s2 + d * d;
                        6.0 / (t * t.sqrt())
                    };
                    m += 0.5 * (bk * sg * (e1(dm) + e1(dp)) + ck * (e2(dm) + e2(dp)));
                }
                Var::U => {
                    let alpha = s2 + wr * wr;
                    let (fm, fm1, fm2) = inverse_bounds(alpha, wr, a, b);
                    let (fp, fp1, fp2) = inverse_bounds(alpha, -wr, a, b);
                    let g2 = fm2 * fp + 2.0 * fm1 * fp1 + fm * fp2;
                    m += 0.5 * ((bk * sg + ck * wr) * (fm2 + fp2) + 4.0 * ck * wr * g2);
                }
            }
        }
        m * (1.0 + 1e-9)
    }
}

/// D∓(u) = σ²u² + (1 ∓ ω_r u)².
fn d_pair(s2: f64, wr: f64, u: f64) -> (f64, f64) {
    let (a, b) = (1.0 - wr * u, 1.0 + wr * u);
    (s2 * u * u + a * a, s2 * u * u + b * b)
}

/// Bounds of |1/D|, |(1/D)'|, |(1/D)''| on [a, b] for D = αu² − 2βu + 1.
fn inverse_bounds(alpha: f64, beta: f64, a: f64, b: f64) -> (f64, f64, f64) {
    let d = |u: f64| alpha * u * u - 2.0 * beta * u + 1.0;
    let dd = |u: f64| (2.0 * alpha * u - 2.0 * beta).abs();
    let vertex = (beta / alpha).clamp(a, b);
    let dmin = d(vertex).min(d(a)).min(d(b)) * (1.0 - 1e-12);
    let dmax = d(a).max(d(b));
    let d1 = dd(a).max(dd(b));
    (
        1.0 / dmin,
        d1 / (dmin * dmin),
        (2.0 * d1 * d1 + 2.0 * alpha * dmax) / (dmin * dmin * dmin),
    )
}

/// A value and the bound of its rounding error.
type Value = (f64, f64);

/// The outcome of [`certify`].
#[derive(Debug, Clone)]
pub(super) struct Proof {
    /// Every interval's lower bound ≥ 0.
    pub proven: bool,
    /// Smallest B̂(ω) found on [0, 2 ω_max] [same unit as B].
    pub min_found: f64,
    /// Smallest lower bound of an interval that was not proven (0 when proven).
    pub worst_bound: f64,
    /// Violations: (variable, point) at refined local minima with f < 0.
    violations: Vec<(Var, f64)>,
}

/// The branch and bound of the module doc for the coefficients `x`; `wmax` is the largest
/// pole frequency's bound ω_max used for the split (≥ every ω_r, > 0).
fn certify(p: Poles, x: &[f64], wmax: f64) -> Proof {
    let mut proof = Proof {
        proven: true,
        min_found: f64::INFINITY,
        worst_bound: 0.0,
        violations: Vec::new(),
    };
    let mut evals = 0usize;
    for (var, hi, n) in [(Var::W, 2.0 * wmax, GRID_W), (Var::U, 0.5 / wmax, GRID_U)] {
        let tiny = 1e-13 * hi;
        let grid: Vec<f64> = (0..=n).map(|k| hi * k as f64 / n as f64).collect();
        let vals: Vec<(f64, f64)> = grid.iter().map(|&s| p.eval(x, var, s)).collect();
        evals += grid.len();
        let mut stack: Vec<(f64, Value, f64, Value)> = (0..n)
            .rev()
            .map(|k| (grid[k], vals[k], grid[k + 1], vals[k + 1]))
            .collect();
        while let Some((a, fa, b, fb)) = stack.pop() {
            if var == Var::W {
                proof.min_found = proof.min_found.min(fa.0).min(fb.0);
            }
            if fa.0 < 0.0 || fb.0 < 0.0 {
                let s = if fa.0 < fb.0 { a } else { b };
                proof.proven = false;
                proof.worst_bound = proof.worst_bound.min(fa.0.min(fb.0));
                proof.violations.push((var, s));
                continue;
            }
            let h = b - a;
            let lb = (fa.0 - fa.1).min(fb.0 - fb.1) - p.curvature(x, var, a, b) * h * h / 8.0;
            if lb >= 0.0 {
                continue;
            }
            if h < tiny || evals >= MAX_EVALS {
                proof.proven = false;
                proof.worst_bound = proof.worst_bound.min(lb);
                proof.violations.push((var, 0.5 * (a + b)));
                continue;
            }
            let c = 0.5 * (a + b);
            let fc = p.eval(x, var, c);
            evals += 1;
            stack.push((c, fc, b, fb));
            stack.push((a, fa, c, fc));
        }
    }
    // one point per violated stretch, moved to its local minimum
    let mut refined: Vec<(Var, f64)> = Vec::new();
    proof.violations.sort_by(|a, b| {
        (a.0 as u8, a.1)
            .partial_cmp(&(b.0 as u8, b.1))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    for &(var, s) in &proof.violations {
        let hi = if var == Var::W {
            2.0 * wmax
        } else {
            0.5 / wmax
        };
        let step = hi / if var == Var::W { GRID_W } else { GRID_U } as f64;
        if let Some(last) = refined.last() {
            if last.0 == var && (s - last.1).abs() < 2.0 * step {
                continue;
            }
        }
        refined.push((
            var,
            local_min(p, x, var, (s - step).max(0.0), (s + step).min(hi)),
        ));
    }
    proof.violations = refined;
    proof
}

/// Golden-section search for a local minimum of f on [a, b].
fn local_min(p: Poles, x: &[f64], var: Var, mut a: f64, mut b: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let f = |s: f64| p.eval(x, var, s).0;
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..80 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    let best = [(fc, c), (fd, d), (f(a), a), (f(b), b)];
    best.iter()
        .min_by(|x, y| x.0.total_cmp(&y.0))
        .map(|v| v.1)
        .unwrap_or(c)
}

/// Cholesky factor L (G = L Lᵀ) of a symmetric positive definite G.
fn cholesky(g: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let n = g.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let mut s = g[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if s <= 0.0 || !s.is_finite() {
                    return None;
                }
                l[i][i] = s.sqrt();
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    Some(l)
}

/// L⁻¹ b.
fn forward(l: &[Vec<f64>], b: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut y = b.to_vec();
    for i in 0..n {
        for k in 0..i {
            y[i] -= l[i][k] * y[k];
        }
        y[i] /= l[i][i];
    }
    y
}

/// L⁻ᵀ b.
fn backward(l: &[Vec<f64>], b: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut y = b.to_vec();
    for i in (0..n).rev() {
        for k in i + 1..n {
            y[i] -= l[k][i] * y[k];
        }
        y[i] /= l[i][i];
    }
    y
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// min ½ λᵀWλ − qᵀλ over λ ≥ 0 (Lawson–Hanson active set on the normal form); stops when
/// every free gradient component q − Wλ is at most `tol` (per row), or when the only ones
/// above it are rows that rounding keeps from entering (a row that leaves at once is set
/// aside until another row has entered).
fn bounded_qp(w: &[Vec<f64>], q: &[f64], tol: &[f64], start: &[f64]) -> Option<Vec<f64>> {
    let k = q.len();
    let mut lam: Vec<f64> = (0..k)
        .map(|j| start.get(j).copied().unwrap_or(0.0))
        .collect();
    let mut set: Vec<bool> = lam.iter().map(|v| *v > 0.0).collect();
    let mut aside = vec![false; k];
    let mut warm = set.iter().any(|v| *v);
    for _ in 0..(4 * k + 10) {
        let mut j = usize::MAX;
        if !warm {
            let grad: Vec<f64> = (0..k).map(|j| q[j] - dot(&w[j], &lam)).collect();
            let pick = (0..k)
                .filter(|&j| !set[j] && !aside[j] && grad[j] > tol[j])
                .max_by(|&a, &b| (grad[a] / tol[a]).total_cmp(&(grad[b] / tol[b])));
            let Some(p) = pick else {
                return Some(lam);
            };
            j = p;
            set[j] = true;
        }
        warm = false;
        let mut first = true;
        loop {
            let idx: Vec<usize> = (0..k).filter(|&j| set[j]).collect();
            let sub: Vec<Vec<f64>> = idx
                .iter()
                .map(|&a| idx.iter().map(|&b| w[a][b]).collect())
                .collect();
            let rhs: Vec<f64> = idx.iter().map(|&a| q[a]).collect();
            let s = super::retardation::solve_dense(sub, rhs)?;
            if s.iter().all(|v| *v > 0.0) {
                for (a, v) in idx.iter().zip(&s) {
                    lam[*a] = *v;
                }
                aside.iter_mut().for_each(|v| *v = false);
                break;
            }
            let (mut alpha, mut out) = (f64::INFINITY, idx[0]);
            for (a, v) in idx.iter().zip(&s) {
                if *v <= 0.0 {
                    let t = lam[*a] / (lam[*a] - v);
                    if t < alpha {
                        (alpha, out) = (t, *a);
                    }
                }
            }
            if first && out == j {
                set[j] = false;
                aside[j] = true;
                break;
            }
            first = false;
            for (a, v) in idx.iter().zip(&s) {
                lam[*a] += alpha * (v - lam[*a]);
                if *a == out || lam[*a] <= 0.0 {
                    lam[*a] = 0.0;
                    set[*a] = false;
                }
            }
            if idx.iter().all(|a| !set[*a]) {
                break;
            }
        }
    }
    Some(lam)
}

/// The outcome of [`solve`].
pub(super) struct Passive {
    /// The coefficients (b, c).
    pub coef: Vec<f64>,
    /// Proven: the smallest B̂ / max B found on [0, 2 ω_max] (≥ 0); not proven: the most
    /// negative value or bound, over max B (< 0).
    pub passivity: f64,
}

/// The constrained least squares with its proof (module doc) for the normal equations
/// (`g`, `h`) of poles `p`; `bmax` = max B > 0, `wmax` ≥ every ω_r, > 0. A solution clean
/// on the grids that `accept` refuses (its kernel error) is returned unproven, without the
/// proof's cost. `None` when G is not positive definite.
pub(super) fn solve(
    g: &[Vec<f64>],
    h: &[f64],
    p: Poles,
    bmax: f64,
    wmax: f64,
    accept: &dyn Fn(&[f64]) -> bool,
) -> Option<Passive> {
    let l = cholesky(g)?;
    // z = Lᵀx: the objective is ½|z − z0|², a row a·x ≥ f is (L⁻¹a)·z ≥ f
    let z0 = forward(&l, h);
    let floor_w = FLOOR * bmax;
    let floor_u = FLOOR * bmax * wmax * wmax;
    let floor = |var: Var| if var == Var::W { floor_w } else { floor_u };
    // constraint rows: (var, point, L⁻¹a normalised to unit length, 1/|L⁻¹a|)
    let mut rows: Vec<(Var, f64, Vec<f64>, f64)> = Vec::new();
    let mut coef = backward(&l, &z0);
    let mut lam: Vec<f64> = Vec::new();
    for _ in 0..ROUNDS {
        // the grid pass: local minima below half the floor
        let mut new: Vec<(Var, f64)> = Vec::new();
        for (var, hi, n) in [(Var::W, 2.0 * wmax, GRID_W), (Var::U, 0.5 / wmax, GRID_U)] {
            let v: Vec<f64> = (0..=n)
                .map(|k| p.eval(&coef, var, hi * k as f64 / n as f64).0)
                .collect();
            for k in 0..=n {
                let left = k == 0 || v[k] <= v[k - 1];
                let right = k == n || v[k] <= v[k + 1];
                if left && right && v[k] < 0.5 * floor(var) {
                    let (a, b) = (k.saturating_sub(1), (k + 1).min(n));
                    let (a, b) = (hi * a as f64 / n as f64, hi * b as f64 / n as f64);
                    new.push((var, local_min(p, &coef, var, a, b)));
                }
            }
        }
        if new.is_empty() {
            if !accept(&coef) {
                // the fit is rejected anyway (its kernel error): not worth a proof
                return Some(Passive {
                    coef,
                    passivity: -f64::MIN_POSITIVE,
                });
            }
            let proof = certify(p, &coef, wmax);
            if proof.proven {
                return Some(Passive {
                    coef,
                    passivity: proof.min_found / bmax,
                });
            }
            new = proof.violations;
        }
        let before = rows.len();
        for (var, s) in new {
            if rows
                .iter()
                .any(|r| r.0 == var && r.1.to_bits() == s.to_bits())
            {
                continue;
            }
            let mut t = forward(&l, &p.row(var, s));
            let norm = dot(&t, &t).sqrt();
            if !(norm > 0.0 && norm.is_finite()) {
                continue;
            }
            t.iter_mut().for_each(|v| *v /= norm);
            rows.push((var, s, t, 1.0 / norm));
        }
        if rows.len() == before {
            break;
        }
        let w: Vec<Vec<f64>> = rows
            .iter()
            .map(|ra| rows.iter().map(|rb| dot(&ra.2, &rb.2)).collect())
            .collect();
        let q: Vec<f64> = rows
            .iter()
            .map(|r| floor(r.0) * r.3 - dot(&r.2, &z0))
            .collect();
        let tol: Vec<f64> = rows.iter().map(|r| 1e-3 * floor(r.0) * r.3).collect();
        lam = bounded_qp(&w, &q, &tol, &lam)?;
        let mut z = z0.clone();
        for (r, lj) in rows.iter().zip(&lam) {
            if *lj > 0.0 {
                for (c, t) in z.iter_mut().zip(&r.2) {
                    *c += lj * t;
                }
            }
        }
        coef = backward(&l, &z);
    }
    let proof = certify(p, &coef, wmax);
    Some(Passive {
        coef,
        passivity: if proof.proven {
            proof.min_found / bmax
        } else {
            proof.worst_bound.min(-f64::MIN_POSITIVE) / bmax
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A comb of positive Lorentzians (poles 1e-4 apart, σ = 1e-4) with one pole made
    /// negative at a point between two grid points (the ω grid's step is 5e-4): B̂ < 0 only
    /// within about 0.5 σ of it, invisible on the grid; the proof must refuse it and point at
    /// it, and prove the comb without the dip.
    #[test]
    fn proof_finds_a_dip_between_grid_points() {
        let sigma = 1e-4;
        let omega: Vec<f64> = (0..200).map(|k| 0.49025 + k as f64 * 1e-4).collect();
        let centre = 100;
        let dip = omega[centre];
        let step = 2.0 / GRID_W as f64;
        let off = (dip / step).fract();
        assert!((off - 0.5).abs() < 0.1, "{off}");
        let p = Poles {
            omega: &omega,
            sigma,
        };
        let mut x = vec![1.0; 400];
        x[200..].iter_mut().for_each(|c| *c = 0.0);
        let plain = certify(p, &x, 1.0);
        assert!(plain.proven && plain.min_found > 0.0, "{plain:?}");
        x[centre] = 1.0 - 4.0;
        let grid_min = (0..=GRID_W)
            .map(|k| p.eval(&x, Var::W, step * k as f64).0)
            .fold(f64::INFINITY, f64::min);
        assert!(grid_min > 0.0, "{grid_min}");
        assert!(p.eval(&x, Var::W, dip).0 < 0.0);
        let proof = certify(p, &x, 1.0);
        assert!(!proof.proven && proof.worst_bound < 0.0, "{proof:?}");
        assert!(
            proof
                .violations
                .iter()
                .any(|v| v.0 == Var::W && (v.1 - dip).abs() < 1e-6),
            "{:?}",
            proof.violations
        );
    }

    /// The curvature bound holds: |f''| from central differences at 201 points of each
    /// interval is below the bound, for B̂(ω) and h(u) of coefficients of mixed sign.
    #[test]
    fn curvature_bound_holds() {
        let omega: Vec<f64> = (0..16).map(|k| 0.3 * k as f64).collect();
        let p = Poles {
            omega: &omega,
            sigma: 0.6,
        };
        let x: Vec<f64> = (0..32).map(|k| ((k * 7919) % 13) as f64 - 6.0).collect();
        let wmax = 4.5;
        for (var, hi) in [(Var::W, 2.0 * wmax), (Var::U, 0.5 / wmax)] {
            for k in 0..40 {
                let (a, b) = (hi * k as f64 / 40.0, hi * (k + 1) as f64 / 40.0);
                let m = p.curvature(&x, var, a, b);
                let e = 1e-4 * (b - a);
                for j in 0..=200 {
                    let s = (a + (b - a) * j as f64 / 200.0).clamp(a + e, b - e);
                    let f = |s: f64| p.eval(&x, var, s).0;
                    let d2 = (f(s + e) - 2.0 * f(s) + f(s - e)) / (e * e);
                    assert!(
                        d2.abs() <= m * 1.0001 + 1e-6 * m.max(1.0),
                        "{var:?} [{a}, {b}] at {s}: {d2} > {m}"
                    );
                }
            }
        }
    }
}
