//! Harmonic balance with alternating frequency/time (AFT) evaluation of the restoring force.
//!
//! The periodic response is the truncated Fourier series
//!
//! ```text
//! x(t) = a0 + sum_{k in K} (a_k cos(k W t) + b_k sin(k W t)),   theta = W t,
//! ```
//!
//! with K = {1, 3, 5, .., H} ([`Basis::odd`], the default: the restoring forces are odd, so the
//! odd harmonics close on themselves) or K = {1, 2, .., H} with a0 ([`Basis::all`]). The
//! coefficient vector is ordered `[a0,] a_k1, b_k1, a_k2, b_k2, ..`.
//!
//! The Galerkin residual of x'' + c x' + g(x) - f cos(W t) is, for each harmonic k,
//!
//! ```text
//! R_ck = -(kW)^2 a_k + c k W b_k + G_ck - f [k = 1]
//! R_sk = -(kW)^2 b_k - c k W a_k + G_sk,        R_0 = G_0,
//! ```
//!
//! where G are the Fourier coefficients of g(x(t)). AFT samples x at N equally spaced phases
//! (one inverse real FFT), evaluates g there, and projects back (one forward real FFT). For a
//! polynomial force of degree 3 with N >= 4H + 1 the projection is exact: g(x) has harmonics up
//! to 3H, and a DFT of N samples aliases harmonic p onto N - p, which stays above H. The
//! analytic Jacobian uses the Fourier coefficients C_p, S_p of the tangent stiffness g'(x(t))
//! up to p = 2H (exact for the cubic by the same argument, as g' has degree 2):
//!
//! ```text
//! dG_ck/da_m = C_{k-m} + C_{k+m},   dG_ck/db_m = S_{k+m} - S_{k-m},
//! dG_sk/da_m = S_{k+m} + S_{k-m},   dG_sk/db_m = C_{k-m} - C_{k+m},
//! C_p = (1/N) sum_j g'(x_j) cos(p theta_j),  S_p = (1/N) sum_j g'(x_j) sin(p theta_j).
//! ```
//!
//! For the non-polynomial tendon forces (geometric, set-down) the projection carries an aliasing
//! error that falls fast with N; [`HarmonicBalance::new`] takes N = the next power of two >=
//! max(4H + 1, 16) times `oversampling` (1 for the cubic, 4 by default for other forces in the
//! drivers). The FFT plans and buffers are made once and reused for every evaluation.

use super::linalg::Mat;
use super::{Basis, Oscillator};
use crate::eom::RestoringForce;
use realfft::num_complex::Complex;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::sync::Arc;

/// The harmonic-balance residual and Jacobian of one oscillator in one basis, with its FFT plans
/// and buffers.
pub struct HarmonicBalance<'a, R> {
    osc: &'a Oscillator<R>,
    basis: Basis,
    n: usize,
    oversampling: usize,
    forward: Arc<dyn RealToComplex<f64>>,
    inverse: Arc<dyn ComplexToReal<f64>>,
    time: Vec<f64>,
    spec: Vec<Complex<f64>>,
    scratch_f: Vec<Complex<f64>>,
    scratch_i: Vec<Complex<f64>>,
    /// x at the samples of the last evaluation.
    samples: Vec<f64>,
    /// Tangent stiffness coefficients C_p, S_p, p = 0..=2H.
    c: Vec<f64>,
    s: Vec<f64>,
}

impl<'a, R: RestoringForce> HarmonicBalance<'a, R> {
    /// Plans the AFT for `basis` with N = next_power_of_two(max(4H + 1, 16)) * `oversampling`
    /// samples per period.
    ///
    /// # Panics
    /// When `oversampling` is 0 (a programmer error).
    pub fn new(osc: &'a Oscillator<R>, basis: Basis, oversampling: usize) -> Self {
        assert!(oversampling > 0, "oversampling must be at least 1");
        let n = (4 * basis.max_harmonic() + 1).max(16).next_power_of_two() * oversampling;
        let mut planner = RealFftPlanner::<f64>::new();
        let forward = planner.plan_fft_forward(n);
        let inverse = planner.plan_fft_inverse(n);
        let scratch_f = forward.make_scratch_vec();
        let scratch_i = inverse.make_scratch_vec();
        let h2 = 2 * basis.max_harmonic();
        Self {
            osc,
            basis,
            n,
            oversampling,
            forward,
            inverse,
            time: vec![0.0; n],
            spec: vec![Complex::new(0.0, 0.0); n / 2 + 1],
            scratch_f,
            scratch_i,
            samples: vec![0.0; n],
            c: vec![0.0; h2 + 1],
            s: vec![0.0; h2 + 1],
        }
    }

    /// The basis.
    pub fn basis(&self) -> &Basis {
        &self.basis
    }
    /// The oscillator.
    pub fn oscillator(&self) -> &'a Oscillator<R> {
        self.osc
    }
    /// The oversampling factor the evaluator was planned with.
    pub fn oversampling(&self) -> usize {
        self.oversampling
    }
    /// Samples per period N.
    pub fn samples_per_period(&self) -> usize {
        self.n
    }
    /// Number of unknowns (length of the coefficient vector).
    pub fn len(&self) -> usize {
        self.basis.len()
    }
    /// Always false: a basis has at least one harmonic.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The mean C_0 = (1/N) sum_j g'(x_j) [1/s²] of the tangent stiffness along the orbit of the
    /// last evaluation that computed the Jacobian (0 before the first).
    pub fn tangent_mean(&self) -> f64 {
        self.c[0]
    }

    /// x [m] at the N sample phases theta_j = 2 pi j / N of the last evaluation.
    pub fn last_samples(&self) -> &[f64] {
        &self.samples
    }

    /// Fills `self.samples` with x(theta_j) from the coefficients.
    fn synthesize(&mut self, coeffs: &[f64]) {
        for z in self.spec.iter_mut() {
            *z = Complex::new(0.0, 0.0);
        }
        for (slot, &k) in self.basis.harmonics().iter().enumerate() {
            let off = self.basis.offset(slot);
            if k == 0 {
                self.spec[0] = Complex::new(coeffs[off], 0.0);
            } else {
                self.spec[k] = Complex::new(0.5 * coeffs[off], -0.5 * coeffs[off + 1]);
            }
        }
        self.inverse
            .process_with_scratch(&mut self.spec, &mut self.samples, &mut self.scratch_i)
            .expect("buffer lengths are fixed by the plan");
    }

    /// Forward FFT of `self.time`, leaving the spectrum in `self.spec`.
    fn analyse_time(&mut self) {
        self.forward
            .process_with_scratch(&mut self.time, &mut self.spec, &mut self.scratch_f)
            .expect("buffer lengths are fixed by the plan");
    }

    /// The residual R(X, W) into `r` and, when given, the Jacobian dR/dX into `jx` and dR/dW
    /// into `jw`. `coeffs` [m], `omega` W [rad/s], `r` [m/s²].
    pub fn evaluate(
        &mut self,
        coeffs: &[f64],
        omega: f64,
        r: &mut [f64],
        jx: Option<&mut Mat>,
        jw: Option<&mut [f64]>,
    ) {
        self.synthesize(coeffs);
        let g = &self.osc.restoring;
        let inv_n = 1.0 / self.n as f64;
        for (t, &x) in self.time.iter_mut().zip(&self.samples) {
            *t = g.restoring(x);
        }
        self.analyse_time();
        let c = self.osc.damping;
        for (slot, &k) in self.basis.harmonics().iter().enumerate() {
            let off = self.basis.offset(slot);
            if k == 0 {
                r[off] = self.spec[0].re * inv_n;
            } else {
                let kw = k as f64 * omega;
                let (a, b) = (coeffs[off], coeffs[off + 1]);
                let gc = 2.0 * self.spec[k].re * inv_n;
                let gs = -2.0 * self.spec[k].im * inv_n;
                r[off] = -kw * kw * a + c * kw * b + gc;
                r[off + 1] = -kw * kw * b - c * kw * a + gs;
                if k == 1 {
                    r[off] -= self.osc.force;
                }
            }
        }
        if let Some(jw) = jw {
            for (slot, &k) in self.basis.harmonics().iter().enumerate() {
                let off = self.basis.offset(slot);
                if k == 0 {
                    jw[off] = 0.0;
                } else {
                    let kf = k as f64;
                    let (a, b) = (coeffs[off], coeffs[off + 1]);
                    jw[off] = -2.0 * kf * kf * omega * a + c * kf * b;
                    jw[off + 1] = -2.0 * kf * kf * omega * b - c * kf * a;
                }
            }
        }
        if let Some(jx) = jx {
            for j in 0..self.n {
                self.time[j] = g.tangent(self.samples[j]);
            }
            self.weighted_projection(jx);
            self.add_linear_part(omega, jx);
        }
    }

    /// P diag(q) E into `out` for the weights q in `self.time` (overwritten): the Jacobian of
    /// the projection of q(theta) y(theta) with respect to the coefficients of y. Every entry
    /// of `out` is written.
    fn weighted_projection(&mut self, out: &mut Mat) {
        let len = self.basis.len();
        assert!(
            out.rows() == len && out.cols() == len,
            "the Jacobian must be {len} x {len}"
        );
        self.analyse_time();
        let inv_n = 1.0 / self.n as f64;
        let h2 = 2 * self.basis.max_harmonic();
        for p in 0..=h2 {
            self.c[p] = self.spec[p].re * inv_n;
            self.s[p] = -self.spec[p].im * inv_n;
        }
        let (c, s) = (&self.c, &self.s);
        // S_{k-m} with S_{-p} = -S_p
        let s_diff = |k: usize, m: usize| if k >= m { s[k - m] } else { -s[m - k] };
        let hs = self.basis.harmonics();
        let cols = out.cols();
        let data = out.as_mut_slice();
        for (si, &k) in hs.iter().enumerate() {
            let ri = self.basis.offset(si);
            if k == 0 {
                let row = &mut data[ri * cols..(ri + 1) * cols];
                for (sj, &m) in hs.iter().enumerate() {
                    let cj = self.basis.offset(sj);
                    if m == 0 {
                        row[cj] = c[0];
                    } else {
                        row[cj] = c[m];
                        row[cj + 1] = s[m];
                    }
                }
                continue;
            }
            let (row0, row1) = data[ri * cols..(ri + 2) * cols].split_at_mut(cols);
            for (sj, &m) in hs.iter().enumerate() {
                let cj = self.basis.offset(sj);
                if m == 0 {
                    row0[cj] = 2.0 * c[k];
                    row1[cj] = 2.0 * s[k];
                } else {
                    let (cm, cp) = (c[k.abs_diff(m)], c[k + m]);
                    let (sm, sp) = (s_diff(k, m), s[k + m]);
                    row0[cj] = cm + cp;
                    row0[cj + 1] = sp - sm;
                    row1[cj] = sp + sm;
                    row1[cj + 1] = cm - cp;
                }
            }
        }
    }

    /// Adds the linear (inertia and damping) part of dR/dX at W = `omega`.
    fn add_linear_part(&self, omega: f64, jx: &mut Mat) {
        let c = self.osc.damping;
        for (slot, &k) in self.basis.harmonics().iter().enumerate() {
            if k == 0 {
                continue;
            }
            let off = self.basis.offset(slot);
            let kw = k as f64 * omega;
            jx.add(off, off, -kw * kw);
            jx.add(off, off + 1, c * kw);
            jx.add(off + 1, off, -c * kw);
            jx.add(off + 1, off + 1, -kw * kw);
        }
    }

    /// The derivative of J(X, W) phi with respect to X (the second-derivative term of the
    /// Moore-Spence system): P diag(g''(x) y_phi) E, with g'' by central differences of the
    /// tangent stiffness (step 1e-6 max(|x|, `scale`)). Also returns d(J phi)/dW in `jw_phi`.
    pub fn second_derivative(
        &mut self,
        coeffs: &[f64],
        phi: &[f64],
        omega: f64,
        scale: f64,
        out: &mut Mat,
        jw_phi: &mut [f64],
    ) {
        self.synthesize(phi);
        let yphi = self.samples.clone();
        self.synthesize(coeffs);
        let g = &self.osc.restoring;
        for j in 0..self.n {
            let x = self.samples[j];
            let h = 1e-6 * x.abs().max(scale);
            let g2 = (g.tangent(x + h) - g.tangent(x - h)) / (2.0 * h);
            self.time[j] = g2 * yphi[j];
        }
        self.weighted_projection(out);
        let c = self.osc.damping;
        for (slot, &k) in self.basis.harmonics().iter().enumerate() {
            let off = self.basis.offset(slot);
            if k == 0 {
                jw_phi[off] = 0.0;
            } else {
                let kf = k as f64;
                let (a, b) = (phi[off], phi[off + 1]);
                jw_phi[off] = -2.0 * kf * kf * omega * a + c * kf * b;
                jw_phi[off + 1] = -2.0 * kf * kf * omega * b - c * kf * a;
            }
        }
    }
}

/// Evaluates the series at phase theta [rad]: (x, dx/dtheta, d²x/dtheta²). cos(k theta) and
/// sin(k theta) come from the rotation recurrence (one `sin_cos`; rounding grows like k ulp).
pub fn series_at(basis: &Basis, coeffs: &[f64], theta: f64) -> (f64, f64, f64) {
    let (mut x, mut d1, mut d2) = (0.0, 0.0, 0.0);
    let (s1, c1) = theta.sin_cos();
    let (mut ck, mut sk) = (1.0, 0.0);
    let mut k_now = 0;
    for (slot, &k) in basis.harmonics().iter().enumerate() {
        let off = basis.offset(slot);
        if k == 0 {
            x += coeffs[off];
            continue;
        }
        while k_now < k {
            let c = ck * c1 - sk * s1;
            sk = sk * c1 + ck * s1;
            ck = c;
            k_now += 1;
        }
        let kf = k as f64;
        let (a, b) = (coeffs[off], coeffs[off + 1]);
        x += a * ck + b * sk;
        d1 += kf * (-a * sk + b * ck);
        d2 += -kf * kf * (a * ck + b * sk);
    }
    (x, d1, d2)
}

/// A Fourier series x(theta) prepared for many evaluations of its value alone (the variational
/// equation's right-hand side): the same operations, in the same order, as the value of
/// [`series_at`], without the derivatives and without the basis' offsets.
#[derive(Debug, Clone)]
pub struct SeriesValue {
    mean: Option<f64>,
    /// (k, a_k, b_k) in the basis order.
    terms: Vec<(usize, f64, f64)>,
}

impl SeriesValue {
    /// The series `coeffs` [m] in `basis`.
    pub fn new(basis: &Basis, coeffs: &[f64]) -> Self {
        let mut mean = None;
        let mut terms = Vec::with_capacity(basis.harmonics().len());
        for (slot, &k) in basis.harmonics().iter().enumerate() {
            let off = basis.offset(slot);
            if k == 0 {
                mean = Some(coeffs[off]);
            } else {
                terms.push((k, coeffs[off], coeffs[off + 1]));
            }
        }
        Self { mean, terms }
    }

    /// x(theta) [m], bit for bit the first value of [`series_at`].
    pub fn at(&self, theta: f64) -> f64 {
        let mut x = 0.0;
        if let Some(a0) = self.mean {
            x += a0;
        }
        let (s1, c1) = theta.sin_cos();
        let (mut ck, mut sk) = (1.0, 0.0);
        let mut k_now = 0;
        for &(k, a, b) in &self.terms {
            while k_now < k {
                let c = ck * c1 - sk * s1;
                sk = sk * c1 + ck * s1;
                ck = c;
                k_now += 1;
            }
            x += a * ck + b * sk;
        }
        x
    }
}

/// max over t of |x(t)| [m] and the phase theta* [rad] where it is reached: the best of
/// 16 (H + 1) equally spaced phases (the first half of them for odd harmonics only, as
/// x(theta + pi) = -x(theta)), refined by Newton's method on dx/dtheta = 0 to rounding.
///
/// The coarse scan runs the rotation e^{i k theta_j} -> e^{i k theta_(j+1)} of every harmonic
/// along the phases (one complex product per harmonic and phase, no trigonometric call; the
/// rounding grows like j ulp, harmless for choosing the start), and the value at the chosen
/// phase is re-evaluated by [`series_at`].
pub fn max_abs(basis: &Basis, coeffs: &[f64]) -> (f64, f64) {
    let m = 16 * (basis.max_harmonic() + 1);
    let h = std::f64::consts::TAU / m as f64;
    // odd harmonics only: x(theta + pi) = -x(theta), so half a period holds the maximum of |x|
    let scan = if basis.parity() == super::Parity::Odd {
        m / 2
    } else {
        m
    };
    let j = coarse_peak(basis, coeffs, h, scan);
    let th0 = std::f64::consts::TAU * j as f64 / m as f64;
    // the first Newton step uses the derivatives at the start, evaluated with its value
    let (x0, mut d1, mut d2) = series_at(basis, coeffs, th0);
    let best = (x0.abs(), th0);
    let mut th = best.1;
    for it in 0..20 {
        if it > 0 {
            (_, d1, d2) = series_at(basis, coeffs, th);
        }
        if d2 == 0.0 {
            break;
        }
        let step = (d1 / d2).clamp(-h, h);
        th -= step;
        if step.abs() < 1e-15 {
            break;
        }
    }
    let (x, _, _) = series_at(basis, coeffs, th);
    if x.abs() >= best.0 {
        (x.abs(), th)
    } else {
        best
    }
}

/// The index i < `scan` of the largest |x(i h)| (the first of equals), x summed over the
/// harmonics in the basis order.
fn coarse_peak(basis: &Basis, coeffs: &[f64], h: f64, scan: usize) -> usize {
    // One rotation state per harmonic, advanced phase by phase: the harmonics' recurrences are
    // independent chains (their latencies overlap), and x(theta_i) sums the harmonics in the
    // basis order, as a harmonic-by-harmonic pass would.
    let mut mean = None;
    let mut rot: Vec<[f64; 6]> = Vec::with_capacity(basis.harmonics().len());
    for (slot, &k) in basis.harmonics().iter().enumerate() {
        let off = basis.offset(slot);
        if k == 0 {
            mean = Some(coeffs[off]);
            continue;
        }
        let (sk, ck) = (k as f64 * h).sin_cos();
        rot.push([coeffs[off], coeffs[off + 1], ck, sk, 1.0, 0.0]);
    }
    let mut j = 0;
    let mut best_abs = 0.0;
    for i in 0..scan {
        // the mean comes first in the basis order
        let mut x = 0.0;
        if let Some(a0) = mean {
            x += a0;
        }
        for r in rot.iter_mut() {
            let [a, b, ck, sk, c, s] = *r;
            x += a * c + b * s;
            r[4] = c * ck - s * sk;
            r[5] = s * ck + c * sk;
        }
        if i == 0 || x.abs() > best_abs {
            j = i;
            best_abs = x.abs();
        }
    }
    j
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The coarse scan of [`max_abs`] as first written (one harmonic at a time over all
    /// phases): the phase-by-phase scan must pick the same phase from the same sums.
    fn reference_scan(basis: &Basis, coeffs: &[f64]) -> Vec<f64> {
        let m = 16 * (basis.max_harmonic() + 1);
        let h = std::f64::consts::TAU / m as f64;
        let scan = if basis.parity() == super::super::Parity::Odd {
            m / 2
        } else {
            m
        };
        let mut xs = vec![0.0; scan];
        for (slot, &k) in basis.harmonics().iter().enumerate() {
            let off = basis.offset(slot);
            if k == 0 {
                xs.iter_mut().for_each(|x| *x += coeffs[off]);
                continue;
            }
            let (a, b) = (coeffs[off], coeffs[off + 1]);
            let (sk, ck) = (k as f64 * h).sin_cos();
            let (mut c, mut s) = (1.0, 0.0);
            for x in xs.iter_mut() {
                *x += a * c + b * s;
                let cn = c * ck - s * sk;
                s = s * ck + c * sk;
                c = cn;
            }
        }
        xs
    }

    #[test]
    fn max_abs_scan_matches_the_harmonic_by_harmonic_scan() {
        for basis in [
            Basis::odd(13).unwrap(),
            Basis::all(9).unwrap(),
            Basis::odd(1).unwrap(),
        ] {
            for seed in 0..50u32 {
                let coeffs: Vec<f64> = (0..basis.len())
                    .map(|i| (f64::from(seed) * 0.37 + i as f64 * 1.91).sin() / (1 + i) as f64)
                    .collect();
                let xs = reference_scan(&basis, &coeffs);
                let mut j = 0;
                for (i, x) in xs.iter().enumerate() {
                    if x.abs() > xs[j].abs() {
                        j = i;
                    }
                }
                let m = 16 * (basis.max_harmonic() + 1);
                let h = std::f64::consts::TAU / m as f64;
                assert_eq!(coarse_peak(&basis, &coeffs, h, xs.len()), j, "seed {seed}");
            }
        }
    }

    #[test]
    fn series_value_matches_series_at_bit_for_bit() {
        for basis in [Basis::odd(13).unwrap(), Basis::all(9).unwrap()] {
            let coeffs: Vec<f64> = (0..basis.len())
                .map(|i| (i as f64 * 0.77).cos() / (1 + i * i) as f64)
                .collect();
            let series = SeriesValue::new(&basis, &coeffs);
            for j in 0..500 {
                let theta = -3.0 + 0.0371 * f64::from(j);
                let want = series_at(&basis, &coeffs, theta).0;
                assert_eq!(series.at(theta).to_bits(), want.to_bits(), "theta {theta}");
            }
        }
    }
}
