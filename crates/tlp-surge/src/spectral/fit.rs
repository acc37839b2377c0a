//! Nonlinear least-squares fit of a sum of sinusoids to a uniformly sampled series.
//!
//! Model: `y(t) = c + sum_i a_i cos(w_i tau) + b_i sin(w_i tau)`, with tau = t - t_mid measured
//! from the middle of the record (which only shifts phases and keeps the frequency columns of the
//! Jacobian small and centred). For fixed frequencies the model is linear in (c, a, b), which are
//! solved for exactly; the frequencies are then moved by the frequency part of the full
//! Gauss-Newton step taken at those linear-optimal amplitudes (Kaufman's variable-projection
//! step, Golub & Pereyra 2003, "Separable nonlinear least squares"), with step halving until the
//! sum of squares decreases; it stops when the phase change over the record or the relative
//! decrease of the sum of squares becomes negligible. Least-squares problems are solved by
//! Givens QR row by row, so memory is O(p^2) whatever the record length, and the normal
//! equations (which square the condition number) are never formed.

/// Largest number of Gauss-Newton iterations.
const MAX_ITERATIONS: usize = 100;
/// Largest frequency step per iteration, in bins.
const MAX_STEP_BINS: f64 = 0.5;
/// Converged when the largest phase change over the half record, |dw| * T/2, is below this [rad].
const PHASE_TOLERANCE: f64 = 1e-11;
/// Converged when the sum of squares falls by less than this fraction in one step (the
/// residual is then noise or unmodelled content: the frequency is settled far below its
/// statistical uncertainty).
const SSR_TOLERANCE: f64 = 1e-12;
/// A column whose QR diagonal falls below this fraction of its norm makes the problem singular.
const RANK_TOLERANCE: f64 = 1e-11;

/// Upper-triangular factor of a least-squares problem, accumulated one row at a time by Givens
/// rotations.
struct RowQr {
    p: usize,
    /// Row-major p x p upper triangle.
    r: Vec<f64>,
    /// Q^T b.
    qtb: Vec<f64>,
    /// Sum of squares of each column of the original matrix (for the rank test).
    column_sq: Vec<f64>,
}

impl RowQr {
    fn new(p: usize) -> Self {
        Self {
            p,
            r: vec![0.0; p * p],
            qtb: vec![0.0; p],
            column_sq: vec![0.0; p],
        }
    }

    /// Adds the equation `row . x = rhs`; `row` is used as scratch.
    fn add_row(&mut self, row: &mut [f64], mut rhs: f64) {
        let p = self.p;
        for (sq, &x) in self.column_sq.iter_mut().zip(row.iter()) {
            *sq += x * x;
        }
        for j in 0..p {
            let x = row[j];
            if x == 0.0 {
                continue;
            }
            let r_row = &mut self.r[j * p..(j + 1) * p];
            let h = r_row[j].hypot(x);
            let (c, s) = (r_row[j] / h, x / h);
            r_row[j] = h;
            for (a, b) in r_row[j + 1..].iter_mut().zip(row[j + 1..].iter_mut()) {
                let (ra, rb) = (*a, *b);
                *a = c * ra + s * rb;
                *b = c * rb - s * ra;
            }
            let a = self.qtb[j];
            self.qtb[j] = c * a + s * rhs;
            rhs = c * rhs - s * a;
        }
    }

    /// The least-squares solution, or `None` when the matrix is numerically rank-deficient.
    fn solve(&self) -> Option<Vec<f64>> {
        let p = self.p;
        let mut x = vec![0.0; p];
        for j in (0..p).rev() {
            let r_row = &self.r[j * p..(j + 1) * p];
            let d = r_row[j];
            let singular = d.abs() <= RANK_TOLERANCE * self.column_sq[j].sqrt();
            if singular || !d.is_finite() {
                return None;
            }
            let tail: f64 = r_row[j + 1..]
                .iter()
                .zip(&x[j + 1..])
                .map(|(r, x)| r * x)
                .sum();
            x[j] = (self.qtb[j] - tail) / d;
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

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

impl Problem<'_> {
    fn tau(&self, n: usize) -> f64 {
        (n as f64 - self.mid) * self.dt
    }

    /// Linear least squares for (c, a_1, b_1, ...) at frequencies `w`; returns the coefficients
    /// and the residual sum of squares.
    fn linear(&self, w: &[f64]) -> Option<(Vec<f64>, f64)> {
        let p = 1 + 2 * w.len();
        let mut qr = RowQr::new(p);
        let mut row = vec![0.0; p];
        for (n, &y) in self.y.iter().enumerate() {
            let tau = self.tau(n);
            row[0] = 1.0;
            for (i, &wi) in w.iter().enumerate() {
                let (s, c) = (wi * tau).sin_cos();
                row[1 + 2 * i] = c;
                row[2 + 2 * i] = s;
            }
            qr.add_row(&mut row, y);
        }
        let coef = qr.solve()?;
        let ssr = self.ssr(w, &coef);
        Some((coef, ssr))
    }

    fn ssr(&self, w: &[f64], coef: &[f64]) -> f64 {
        self.y
            .iter()
            .enumerate()
            .map(|(n, &y)| {
                let r = y - self.model(self.tau(n), w, coef);
                r * r
            })
            .sum()
    }

    fn model(&self, tau: f64, w: &[f64], coef: &[f64]) -> f64 {
        let mut m = coef[0];
        for (i, &wi) in w.iter().enumerate() {
            let (s, c) = (wi * tau).sin_cos();
            m += coef[1 + 2 * i] * c + coef[2 + 2 * i] * s;
        }
        m
    }

    /// Frequency part of the Gauss-Newton step on all parameters at (w, coef).
    fn gauss_newton_step(&self, w: &[f64], coef: &[f64]) -> Option<Vec<f64>> {
        let k = w.len();
        let p = 1 + 3 * k;
        let mut qr = RowQr::new(p);
        let mut row = vec![0.0; p];
        for (n, &y) in self.y.iter().enumerate() {
            let tau = self.tau(n);
            let mut model = coef[0];
            row[0] = 1.0;
            for (i, &wi) in w.iter().enumerate() {
                let (s, c) = (wi * tau).sin_cos();
                let (a, b) = (coef[1 + 2 * i], coef[2 + 2 * i]);
                model += a * c + b * s;
                row[1 + 2 * i] = c;
                row[2 + 2 * i] = s;
                row[1 + 2 * k + i] = tau * (b * c - a * s);
            }
            qr.add_row(&mut row, y - model);
        }
        let step = qr.solve()?;
        Some(step[1 + 2 * k..].to_vec())
    }
}

/// Fits sinusoids starting from frequencies `start` [rad/s] to `y` sampled every `dt` seconds.
/// Returns the fitted components (in the order of `start`) or `None` when a least-squares
/// problem is singular (e.g. two frequencies that coincide).
pub(crate) fn fit_sinusoids(y: &[f64], dt: f64, start: &[f64]) -> Option<Vec<Component>> {
    let n = y.len();
    let problem = Problem {
        y,
        dt,
        mid: (n as f64 - 1.0) / 2.0,
    };
    let bin = std::f64::consts::TAU / (n as f64 * dt);
    let nyquist = std::f64::consts::PI / dt;
    let half_span = problem.mid * dt;
    let mut w = start.to_vec();
    let (mut coef, mut ssr) = problem.linear(&w)?;
    for _ in 0..MAX_ITERATIONS {
        if w.is_empty() {
            break;
        }
        let Some(dw) = problem.gauss_newton_step(&w, &coef) else {
            break;
        };
        let largest = dw.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        if !largest.is_finite() {
            break;
        }
        let mut lambda = if largest > MAX_STEP_BINS * bin {
            MAX_STEP_BINS * bin / largest
        } else {
            1.0
        };
        let previous = ssr;
        let mut accepted = false;
        for _ in 0..40 {
            let trial: Vec<f64> = w.iter().zip(&dw).map(|(wi, d)| wi + lambda * d).collect();
            if trial.iter().all(|&t| t > 0.0 && t < nyquist) {
                if let Some((c, s)) = problem.linear(&trial) {
                    if s <= ssr * (1.0 + 1e-12) {
                        w = trial;
                        coef = c;
                        ssr = s;
                        accepted = true;
                        break;
                    }
                }
            }
            lambda *= 0.5;
        }
        if !accepted
            || lambda * largest * half_span < PHASE_TOLERANCE
            || previous - ssr <= SSR_TOLERANCE * previous
        {
            break;
        }
    }
    Some(
        w.iter()
            .enumerate()
            .map(|(i, &frequency)| Component {
                frequency,
                amplitude: coef[1 + 2 * i].hypot(coef[2 + 2 * i]),
            })
            .collect(),
    )
}
