//! Stability of periodic responses: Hill's method from the harmonic-balance Jacobian, and
//! Floquet multipliers from the variational equation integrated over one period.
//!
//! A perturbation y of a periodic response x(t) of period T = 2 pi / W obeys the variational
//! equation y'' + c y' + g'(x(t)) y = 0. Its monodromy matrix M maps (y, y') at t = 0 to t = T;
//! the eigenvalues of M are the Floquet multipliers mu, and the response is asymptotically stable
//! when |mu| < 1 for both. Liouville's formula gives mu1 mu2 = det M = exp(-c T) exactly, an
//! invariant both methods are tested against.
//!
//! **Hill's method** writes y = exp(lambda t) p(t) with p periodic, expanded in *all* harmonics
//! 0, 1, .., H (the Hill matrix includes the even harmonics and the mean even when the response is
//! odd-only, otherwise a symmetry-breaking instability would be missed). With D the derivative
//! matrix of the real Fourier basis, (lambda + D)² p + c (lambda + D) p + G' p = 0, i.e.
//! L(lambda) p = 0 with L(lambda) = lambda² I + lambda (2 D + c I) + J and J = D² + c D + G' the
//! harmonic-balance Jacobian in the full basis. For an odd-only response g'(x(t)) has only even
//! harmonics, so J splits into an odd and an even block (perturbations of the odd harmonics, and
//! of the mean with the even harmonics), and every determinant and eigenvalue below is that of
//! the two blocks. Three ways to the multipliers ([`HillMethod`]):
//!
//! - **Hill's determinant** ([`HillMethod::Determinant`]; Hill's own method, 1886; Whittaker &
//!   Watson, A Course of Modern Analysis, 19.42). Normalise L(lambda) by L0(lambda), the same
//!   matrix for the averaged equation y'' + c y' + q0 y = 0 (q0 the mean of g'(x(t)), so L0 is
//!   block-diagonal in 2 x 2 blocks). f(lambda) = det L(lambda) / det L0(lambda) converges as
//!   H grows (the off-diagonal entries fall like 1 / k²), is periodic in lambda with period i W,
//!   vanishes where exp(lambda T) is a multiplier mu, has poles where exp(lambda T) is a
//!   multiplier mu° of the averaged equation, and tends to 1 as Re lambda -> ±inf. As a function
//!   of z = exp(lambda T) it is therefore (z - mu1)(z - mu2) / ((z - mu1°)(z - mu2°)), and at
//!   lambda = 0, where L(0) = J:
//!
//!   ```text
//!   (1 - mu1)(1 - mu2) = det J / det J0 * (1 - mu1°)(1 - mu2°),
//!   det J0 = q0 prod_k ((q0 - (k W)²)² + (c k W)²),   mu1 mu2 = exp(-c T) (Liouville),
//!   ```
//!
//!   so mu1 + mu2 = 1 + exp(-c T) - (1 - mu1)(1 - mu2), and the multipliers are the roots of
//!   mu² - (mu1 + mu2) mu + exp(-c T) = 0: two LU factorisations of the blocks (sizes about H
//!   each) instead of the eigenvalues of 2 (2H + 1) matrices. The determinants are accumulated
//!   as logarithms (no overflow at large H W); (1 - mu1°)(1 - mu2°) has a closed form written
//!   without cancellation. But the truncated determinant converges only algebraically in H
//!   (the dropped rows couple to the kept ones through entries that fall like 1 / H², not
//!   exponentially): about H^-3, 1e-5 in the multipliers at H = 13 on NLvib's example, 1e-3 on
//!   the paper's case at W = 0.5 rad/s. It is the predictor of the default.
//! - **The eigenvalues** ([`HillMethod::Eigenvalues`]): the 2 (2H + 1) eigenvalues of the
//!   companion form of the quadratic eigenproblem approximate the Floquet exponents
//!   lambda + i k W of every family; the two with the smallest |Im lambda| are kept and
//!   mu = exp(lambda T) (Peletan et al. 2013, Nonlinear Dynamics 75; Detroux et al. 2015, CMAME
//!   296; NLvib's `HB_residual` stability option). The exponents near the centre converge
//!   exponentially in H, but the Hessenberg QR of two 28 x 28 matrices costs about 130 us per
//!   point at H = 13, most of the whole curve's time.
//! - **Predict and correct** ([`HillMethod::Newton`], the default): from the determinant's
//!   dominant multiplier mu1 (the one with Im >= 0 of a complex pair), lambda0 = ln(mu1) / T is
//!   within the determinant's truncation error of an eigenvalue of the Hill matrix. Newton's
//!   method on T(lambda) p = 0, w · p = 1 (nonlinear inverse iteration, Ruhe 1973; complex LU
//!   of one block, typically four factorisations of about H x H) converges quadratically to that eigenvalue,
//!   in the block whose first step is the smaller; the other multiplier is exp(-c T) / mu1
//!   (Liouville, which the truncated Hill matrix satisfies to about 1e-12), which is the
//!   conjugate of a complex pair and the other root of a real pair alike. The correction may
//!   move lambda by at most [`PREDICTION_TOLERANCE`] W (the family spacing is W); otherwise,
//!   or when Newton does not converge in 10 steps, or the averaged matrix J0 is singular
//!   (undamped, k W = sqrt(q0) exactly), the eigenvalues decide. About 10 us per point at
//!   H = 13.
//!
//! The default equals the eigenvalue solve to 1e-11 in every multiplier (measured: 1e-13 on
//! NLvib's curve, 4e-12 on the paper's) at every point and fold of the NLvib, paper and MIT/NREL
//! tendon-model curves at H = 13 and 15, with no fallback; at small H (1, 5) some points fall
//! back, and where the truncated Hill matrix holds two eigenvalues for one exponent the default
//! is as close to Floquet as the eigenvalue solve (tested in `tests/hill.rs`).
//!
//! **Floquet** integrates the variational equation along the harmonic-balance orbit with the
//! library's DOP853 (relative tolerance 1e-12) from (1, 0) and (0, 1) over one period, giving M.
//! Both linearise about the same orbit, so they agree to the accuracy of the truncated Hill
//! matrix and of the integration, at H = 13: measured 5e-12 in every multiplier on NLvib's
//! example and 1.1e-9 on the paper's forced case (at W = 0.5 rad/s, where the superharmonics
//! are strongest); `tests/response.rs` asserts 1e-10 and 5e-9 (a margin of about 5x).

use super::harmonic_balance::{HarmonicBalance, SeriesValue};
use super::linalg::{eigenvalues, log_det, ComplexLu, Mat};
use super::{Basis, Oscillator, ResponseError};
use crate::eom::{EquationOfMotion, RestoringForce, State};
use crate::solve::integrate::{integrate, IntegratorConfig, Method};
use crate::solve::OutputGrid;
use realfft::num_complex::Complex64 as C64;
use serde::Serialize;
use std::f64::consts::TAU;

/// A complex number (re, im).
pub type Complex = (f64, f64);

/// Floquet multipliers and exponents of one periodic response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Multipliers {
    /// The two multipliers mu = exp(lambda T), sorted by decreasing modulus; a complex-conjugate
    /// pair (equal moduli) with Im >= 0 first.
    pub multipliers: [Complex; 2],
    /// The two exponents lambda [1/s]: lambda = ln(mu) / T with the principal logarithm
    /// (Hill's determinant and the Floquet integration), or the Hill eigenvalues with the
    /// smallest |Im lambda| ([`HillMethod::Eigenvalues`]).
    pub exponents: [Complex; 2],
}

/// Whether the second of two multipliers goes first: the larger modulus first, but a
/// complex-conjugate pair (to rounding) with Im >= 0 first, whichever method found it.
fn second_first(m: &[Complex; 2]) -> bool {
    let (r0, r1) = (m[0].0.hypot(m[0].1), m[1].0.hypot(m[1].1));
    let tol = 1e-12 * r0.max(r1);
    let conjugate = (m[0].0 - m[1].0).abs() <= tol && (m[0].1 + m[1].1).abs() <= tol;
    if conjugate && m[0].1 != 0.0 {
        m[1].1 > m[0].1
    } else {
        r1 > r0
    }
}

/// Largest |mu| of a stable response: 1 + 1e-9, so the elliptic orbits of an undamped system
/// (|mu| = 1 to rounding) count as stable and a fold's multiplier 1 as the edge.
pub const STABLE_MODULUS: f64 = 1.0 + 1e-9;

impl Multipliers {
    /// Largest modulus |mu|.
    pub fn max_modulus(&self) -> f64 {
        let [a, b] = self.multipliers;
        a.0.hypot(a.1).max(b.0.hypot(b.1))
    }
    /// True when both |mu| <= [`STABLE_MODULUS`].
    pub fn is_stable(&self) -> bool {
        self.max_modulus() <= STABLE_MODULUS
    }

    /// From the two multipliers: lambda = ln(mu) / T with the principal logarithm.
    fn from_multipliers(mut m: [Complex; 2], period: f64) -> Self {
        if second_first(&m) {
            m.swap(0, 1);
        }
        let ln = |z: Complex| ((z.0.hypot(z.1)).ln() / period, z.1.atan2(z.0) / period);
        Self {
            multipliers: m,
            exponents: [ln(m[0]), ln(m[1])],
        }
    }

    fn from_exponents(mut exps: [Complex; 2], period: f64) -> Self {
        let mu = |l: Complex| {
            let m = (l.0 * period).exp();
            let a = l.1 * period;
            (m * a.cos(), m * a.sin())
        };
        let mut m = [mu(exps[0]), mu(exps[1])];
        if second_first(&m) {
            m.swap(0, 1);
            exps.swap(0, 1);
        }
        Self {
            multipliers: m,
            exponents: exps,
        }
    }
}

/// How [`Hill`] turns the Hill matrix into the two multipliers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum HillMethod {
    /// The default: Hill's determinant predicts the multipliers, then Newton's method on the
    /// quadratic eigenproblem corrects the dominant exponent to the Hill eigenvalue (the same
    /// eigenvalue [`HillMethod::Eigenvalues`] finds), the other multiplier following from
    /// Liouville's formula mu1 mu2 = exp(-c T). Falls back on
    /// [`HillMethod::Eigenvalues`] when the correction fails or strays from the prediction by
    /// more than [`PREDICTION_TOLERANCE`].
    #[default]
    Newton,
    /// Hill's infinite determinant alone: (1 - mu1)(1 - mu2) from det J / det J0 and the
    /// closed-form multipliers of the averaged equation, mu1 mu2 = exp(-c T). Two LU
    /// factorisations, but the truncated determinant converges only algebraically in H (about
    /// 1e-5 in the multipliers at H = 13 on NLvib's example): a predictor, not a result.
    Determinant,
    /// The 2 (2H + 1) eigenvalues of the quadratic eigenproblem by Hessenberg QR, the two with
    /// the smallest |Im lambda| kept.
    Eigenvalues,
}

/// Index layout of one block of the Hill matrix.
struct Block {
    /// Positions in the full basis.
    idx: Vec<usize>,
    /// (position in the block of a_k, harmonic k) of every cosine-sine pair.
    pairs: Vec<(usize, usize)>,
}

impl Block {
    fn new(basis: &Basis, keep: impl Fn(usize) -> bool) -> Self {
        let (mut idx, mut pairs) = (Vec::new(), Vec::new());
        for (slot, &k) in basis.harmonics().iter().enumerate() {
            if keep(k) {
                let o = basis.offset(slot);
                if k != 0 {
                    pairs.push((idx.len(), k));
                }
                idx.push(o);
                if k != 0 {
                    idx.push(o + 1);
                }
            }
        }
        Self { idx, pairs }
    }
}

/// How far Newton's correction may move the exponent predicted by Hill's determinant before
/// [`HillMethod::Newton`] falls back on the eigenvalues, as a fraction of W (the spacing of the
/// exponents lambda + i k W of one family): |lambda - lambda_predicted| <= 0.05 W. Within it
/// lie only the predicted exponent and, near a collision of the pair, its partner (which gives
/// the same pair by Liouville's formula). The prediction's error is below 1e-5 W on NLvib's
/// curve at H = 13 and up to about 1e-2 W on the paper's (at W = 0.5 rad/s, where the pair is
/// about to collide on the negative real axis); at H = 1 it can exceed the bound, and the
/// eigenvalues decide.
pub const PREDICTION_TOLERANCE: f64 = 0.05;

/// Hill's method in the full basis 0..=H of the same H as the solution's basis.
///
/// Both methods use the harmonic-balance Jacobian J of the full basis (every harmonic, also for
/// an odd-only response) and split it into its odd and even blocks when the response is
/// odd-only. [`HillMethod::Determinant`] falls back on
/// [`HillMethod::Eigenvalues`] when the averaged equation's Hill matrix is singular (undamped,
/// with k W equal to its natural frequency exactly).
///
/// ```
/// use tlp_surge::response::stability::{Hill, HillMethod};
/// use tlp_surge::response::{frequency_response, Basis, FrcConfig, Harmonics, Oscillator};
/// use tlp_surge::samples;
/// let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
/// let mut config = FrcConfig::new(0.5, 1.6);
/// config.backbone_points = 0;
/// config.floquet_check = false;
/// let frc = frequency_response(&osc, &config)?;
/// let p = &frc.curve[frc.curve.len() / 2];
/// let basis = Basis::odd(13)?;
/// let det = Hill::new(&osc, 13, 1)?.multipliers(&basis, &p.coeffs, p.omega)?;
/// let mut eig = Hill::new(&osc, 13, 1)?.with_method(HillMethod::Eigenvalues);
/// let eig = eig.multipliers(&basis, &p.coeffs, p.omega)?;
/// assert!((det.max_modulus() - eig.max_modulus()).abs() < 1e-10);
/// # Ok::<(), tlp_surge::response::ResponseError>(())
/// ```
pub struct Hill<'a, R> {
    hb: HarmonicBalance<'a, R>,
    method: HillMethod,
    r: Vec<f64>,
    jx: Mat,
    /// The odd and the even block of the full basis.
    split: Vec<Block>,
    /// The single block of every index.
    whole: Vec<Block>,
    block: Mat,
    companion: Mat,
    ev: Vec<Complex>,
    lu: ComplexLu,
    t: Vec<C64>,
    p: Vec<C64>,
    u: Vec<C64>,
    /// (p, w) of each block after the first Newton step.
    saved: [(Vec<C64>, Vec<C64>); 2],
    fallbacks: usize,
}

impl<'a, R: RestoringForce> Hill<'a, R> {
    /// Prepares Hill's method for solutions with up to `h` harmonics (N and oversampling as
    /// in [`HarmonicBalance::new`]), with [`HillMethod::Newton`].
    ///
    /// # Errors
    /// As [`Basis::all`].
    pub fn new(
        osc: &'a Oscillator<R>,
        h: usize,
        oversampling: usize,
    ) -> Result<Self, ResponseError> {
        let basis = Basis::all(h)?;
        let m = basis.len();
        let split = vec![
            Block::new(&basis, |k| k % 2 == 1),
            Block::new(&basis, |k| k % 2 == 0),
        ];
        let whole = vec![Block::new(&basis, |_| true)];
        Ok(Self {
            hb: HarmonicBalance::new(osc, basis, oversampling),
            method: HillMethod::default(),
            r: vec![0.0; m],
            jx: Mat::zeros(m, m),
            split,
            whole,
            block: Mat::zeros(m, m),
            companion: Mat::zeros(2 * m, 2 * m),
            ev: Vec::with_capacity(2 * m),
            lu: ComplexLu::new(m),
            t: Vec::with_capacity(m * m),
            p: vec![C64::new(0.0, 0.0); m],
            u: vec![C64::new(0.0, 0.0); m],
            saved: [
                (Vec::with_capacity(m), Vec::with_capacity(m)),
                (Vec::with_capacity(m), Vec::with_capacity(m)),
            ],
            fallbacks: 0,
        })
    }

    /// The same with `method`.
    pub fn with_method(mut self, method: HillMethod) -> Self {
        self.method = method;
        self
    }

    /// The method.
    pub fn method(&self) -> HillMethod {
        self.method
    }

    /// How many calls of [`HillMethod::Newton`] fell back on the eigenvalues so far.
    pub fn fallbacks(&self) -> usize {
        self.fallbacks
    }

    /// The multipliers of the response `coeffs` (in `basis`) at W = `omega` [rad/s].
    ///
    /// # Errors
    /// [`ResponseError::NoConvergence`] when the QR iteration fails (eigenvalue method, or a
    /// fallback on it).
    pub fn multipliers(
        &mut self,
        basis: &Basis,
        coeffs: &[f64],
        omega: f64,
    ) -> Result<Multipliers, ResponseError> {
        let full = self.hb.basis().embed(basis, coeffs);
        self.hb
            .evaluate(&full, omega, &mut self.r, Some(&mut self.jx), None);
        // For an odd-only response g'(x(t)) has only even harmonics, so the Hill matrix couples
        // odd perturbation harmonics only with odd ones and even (with the mean) only with even
        // ones: its determinant and eigenvalues are those of the two blocks (every harmonic is
        // still included).
        let split = basis.parity() == super::Parity::Odd;
        match self.method {
            HillMethod::Eigenvalues => {}
            HillMethod::Determinant => {
                if let Some(m) = self.by_determinant(split, omega) {
                    return Ok(Multipliers::from_multipliers(m, TAU / omega));
                }
            }
            HillMethod::Newton => {
                if let Some(m) = self
                    .by_determinant(split, omega)
                    .and_then(|m| self.by_newton(split, omega, m))
                {
                    return Ok(m);
                }
                self.fallbacks += 1;
            }
        }
        self.by_eigenvalues(split, omega)
    }

    /// Hill's determinant (Hill 1886; Whittaker & Watson, A Course of Modern Analysis, 19.42):
    /// see the module documentation. The two multipliers, the larger modulus first; None when
    /// the averaged equation's matrix is singular or an entry is not finite.
    fn by_determinant(&mut self, split: bool, omega: f64) -> Option<[Complex; 2]> {
        let c = self.hb.oscillator().damping;
        let q0 = self.hb.tangent_mean();
        let period = TAU / omega;
        // -ln det J0 (J0: the Jacobian with g' replaced by its mean q0; 2 x 2 blocks)
        let (mut sign, mut ln) = (1.0, 0.0);
        for &k in self.hb.basis().harmonics() {
            let d = if k == 0 {
                q0
            } else {
                let kw = k as f64 * omega;
                (q0 - kw * kw).powi(2) + (c * kw).powi(2)
            };
            if d == 0.0 || !d.is_finite() {
                return None;
            }
            sign *= d.signum();
            ln -= d.abs().ln();
        }
        let phi0 = averaged_factor(q0, c, period);
        if phi0 == 0.0 || !phi0.is_finite() {
            return None;
        }
        sign *= phi0.signum();
        ln += phi0.abs().ln();
        let blocks = if split { &self.split } else { &self.whole };
        for b in blocks {
            let m = b.idx.len();
            if self.block.rows() != m {
                self.block = Mat::zeros(m, m);
            }
            for (i, &gi) in b.idx.iter().enumerate() {
                for (j, &gj) in b.idx.iter().enumerate() {
                    self.block.set(i, j, self.jx.get(gi, gj));
                }
            }
            let (s, l) = log_det(&mut self.block);
            if s.is_nan() {
                return None;
            }
            sign *= s;
            ln += l;
        }
        // (1 - mu1)(1 - mu2) = det J / det J0 * (1 - mu1°)(1 - mu2°), mu1 mu2 = exp(-c T)
        let p = if sign == 0.0 { 0.0 } else { sign * ln.exp() };
        let det = (-c * period).exp();
        let tr = 1.0 + det - p;
        tr.is_finite().then(|| quadratic_roots(tr, det))
    }

    /// T(lambda) = lambda² I + lambda (c I + 2 D) + J on block `b` into `self.t` (row-major).
    fn assemble(&mut self, b: usize, split: bool, lambda: C64, omega: f64) {
        let blk = if split {
            &self.split[b]
        } else {
            &self.whole[b]
        };
        let m = blk.idx.len();
        let c = self.hb.oscillator().damping;
        self.t.clear();
        for &gi in &blk.idx {
            for &gj in &blk.idx {
                self.t.push(C64::new(self.jx.get(gi, gj), 0.0));
            }
        }
        let diag = lambda * lambda + lambda * c;
        for i in 0..m {
            self.t[i * m + i] += diag;
        }
        // 2 lambda D: D maps (a_k, b_k) to (k W b_k, -k W a_k)
        for &(i, k) in &blk.pairs {
            let d = lambda * (2.0 * k as f64 * omega);
            self.t[i * m + i + 1] += d;
            self.t[(i + 1) * m + i] -= d;
        }
    }

    /// u = T'(lambda) p = (2 lambda + c) p + 2 D p on block `b`.
    fn derivative_times(&mut self, b: usize, split: bool, lambda: C64, omega: f64) {
        let blk = if split {
            &self.split[b]
        } else {
            &self.whole[b]
        };
        let m = blk.idx.len();
        let c = self.hb.oscillator().damping;
        let s = lambda * 2.0 + c;
        for i in 0..m {
            self.u[i] = self.p[i] * s;
        }
        for &(i, k) in &blk.pairs {
            let kw2 = 2.0 * k as f64 * omega;
            self.u[i] += self.p[i + 1] * kw2;
            self.u[i + 1] -= self.p[i] * kw2;
        }
    }

    /// One step of Newton's method on T(lambda) p = 0, w · p = 1 (w = the conjugate of the
    /// first p over |p|²; Ruhe 1973, SIAM J. Numer. Anal. 10, nonlinear inverse iteration):
    /// u = T⁻¹ T' p, lambda -= 1 / (w · u), p = u / (w · u). With `start`, p is first
    /// T(lambda)⁻¹ (1, .., 1) and w is set from it. Returns the update of lambda, or None when
    /// T(lambda) is singular or the numbers are not finite.
    fn newton_step(
        &mut self,
        b: usize,
        split: bool,
        lambda: C64,
        omega: f64,
        w: &mut Vec<C64>,
        start: bool,
    ) -> Option<C64> {
        self.assemble(b, split, lambda, omega);
        if !self.lu.factor(&self.t) {
            return None;
        }
        let m = self.lu.order();
        if start {
            self.p.truncate(m);
            self.p.resize(m, C64::new(1.0, 0.0));
            self.p.iter_mut().for_each(|v| *v = C64::new(1.0, 0.0));
            self.lu.solve(&mut self.p);
            let n2: f64 = self.p.iter().map(|v| v.norm_sqr()).sum();
            if !(n2 > 0.0 && n2.is_finite()) {
                return None;
            }
            w.clear();
            w.extend(self.p.iter().map(|v| v.conj() / n2));
        }
        self.u.resize(m, C64::new(0.0, 0.0));
        self.derivative_times(b, split, lambda, omega);
        self.lu.solve(&mut self.u);
        let s: C64 = w.iter().zip(&self.u).map(|(a, b)| a * b).sum();
        let step = -s.inv();
        if !(step.re.is_finite() && step.im.is_finite()) {
            return None;
        }
        for (p, u) in self.p.iter_mut().zip(&self.u) {
            *p = u / s;
        }
        Some(step)
    }

    /// Newton's correction of the dominant exponent predicted by `pred` (see
    /// [`HillMethod::Newton`]); None when it fails or strays from the prediction.
    fn by_newton(&mut self, split: bool, omega: f64, pred: [Complex; 2]) -> Option<Multipliers> {
        let period = TAU / omega;
        let complex_pair = pred[0].1 != 0.0;
        // the target: the larger multiplier, or the one with Im >= 0 of a complex pair
        let target = if complex_pair {
            (pred[0].0, pred[0].1.abs())
        } else {
            pred[0]
        };
        let mu_t = C64::new(target.0, target.1);
        let lambda0 = mu_t.ln() / period;
        // the block with an eigenvalue next to the prediction: the smaller first step (each
        // block's p and w kept for the iteration)
        let nblocks = if split { 2 } else { 1 };
        let mut w = Vec::new();
        let mut best: Option<(usize, C64)> = None;
        for b in 0..nblocks {
            if let Some(step) = self.newton_step(b, split, lambda0, omega, &mut w, true) {
                self.saved[b].0.clone_from(&self.p);
                self.saved[b].1.clone_from(&w);
                if best.map_or(true, |(_, s)| step.norm() < s.norm()) {
                    best = Some((b, step));
                }
            }
        }
        let (b, step) = best?;
        self.p.clone_from(&self.saved[b].0);
        w.clone_from(&self.saved[b].1);
        let mut lambda = lambda0 + step;
        let reach = PREDICTION_TOLERANCE * omega;
        let mut converged = false;
        for _ in 0..10 {
            if (lambda - lambda0).norm() > reach {
                return None;
            }
            let d = self.newton_step(b, split, lambda, omega, &mut w, false)?;
            lambda += d;
            if d.norm() <= 1e-13 * (lambda.norm() + omega) {
                converged = true;
                break;
            }
        }
        if !converged || (lambda - lambda0).norm() > reach {
            return None;
        }
        let mu1 = (lambda * period).exp();
        // Liouville's formula, exact for the true system and satisfied to about 1e-12 by the
        // truncated Hill matrix: the conjugate of mu1 for a complex pair, the other real one
        // for a real pair, whichever structure the prediction had.
        let mu2 = C64::new((-self.hb.oscillator().damping * period).exp(), 0.0) / mu1;
        Some(Multipliers::from_multipliers(
            [(mu1.re, mu1.im), (mu2.re, mu2.im)],
            period,
        ))
    }

    /// The quadratic eigenproblem by its companion form (see the module documentation).
    fn by_eigenvalues(&mut self, split: bool, omega: f64) -> Result<Multipliers, ResponseError> {
        let c = self.hb.oscillator().damping;
        let blocks = if split { &self.split } else { &self.whole };
        self.ev.clear();
        for blk in blocks {
            let m = blk.idx.len();
            let a = &mut self.companion;
            if a.rows() != 2 * m {
                *a = Mat::zeros(2 * m, 2 * m);
            } else {
                a.fill_zero();
            }
            for (i, &gi) in blk.idx.iter().enumerate() {
                a.set(i, m + i, 1.0);
                for (j, &gj) in blk.idx.iter().enumerate() {
                    a.set(m + i, j, -self.jx.get(gi, gj));
                }
                a.set(m + i, m + i, -c);
            }
            // -2 D in the lower right block: D maps (a_k, b_k) to (k W b_k, -k W a_k)
            for &(i, k) in &blk.pairs {
                let kw = k as f64 * omega;
                a.add(m + i, m + i + 1, -2.0 * kw);
                a.add(m + i + 1, m + i, 2.0 * kw);
            }
            self.ev
                .extend(eigenvalues(a).ok_or(ResponseError::NoConvergence {
                    omega,
                    what: "Hill eigenvalues",
                })?);
        }
        Ok(Multipliers::from_exponents(
            central_exponents(&mut self.ev, omega),
            TAU / omega,
        ))
    }
}

/// The two Floquet exponents of a family of Hill eigenvalues `ev` (lambda + i k W for every
/// exponent lambda and integer k): the two with the smallest |Im| (the larger real part
/// first on ties), except that the second must not be the first shifted by i k W (the same
/// multiplier). That happens for a negative real pair of multipliers, mu = -r1, -r2: the
/// exponents a1 ± i W/2 and a2 ± i W/2 all have |Im| = W/2, and a1 - i W/2 is a1 + i W/2 one
/// family step down, so the plain rule would return mu = -r1 twice and lose -r2. Sorts `ev`.
fn central_exponents(ev: &mut [Complex], omega: f64) -> [Complex; 2] {
    ev.sort_by(|x, y| x.1.abs().total_cmp(&y.1.abs()).then(y.0.total_cmp(&x.0)));
    let first = ev[0];
    // the same multiplier: equal real parts and imaginary parts a multiple of W apart (k = 0
    // included), to a tolerance far above the eigenvalues' rounding and far below the family
    // spacing W
    let tol = 1e-7 * omega.max(first.0.abs());
    let same = |l: &Complex| {
        let k = ((l.1 - first.1) / omega).round();
        (l.0 - first.0).abs() <= tol && (l.1 - first.1 - k * omega).abs() <= tol
    };
    // only the members of the central strip |Im| <= W/2 (with the tolerance) are candidates;
    // a degenerate double multiplier, whose copies are all "the same", keeps ev[1]
    let second = ev[1..]
        .iter()
        .take_while(|l| l.1.abs() <= 0.5 * omega + tol)
        .find(|l| !same(l))
        .copied()
        .unwrap_or(ev[1]);
    [first, second]
}

/// (1 - mu1°)(1 - mu2°) for the averaged equation y'' + c y' + q0 y = 0 over a period T
/// [s], whose multipliers are mu° = exp(s T), s² + c s + q0 = 0; written without cancellation:
/// (1 - e^-a)² + 4 e^-a sin²(wd T / 2) with a = c T / 2, wd = sqrt(q0 - c²/4) for an
/// oscillatory s, and expm1((k - c/2) T) expm1((-k - c/2) T), k = sqrt(c²/4 - q0), otherwise.
fn averaged_factor(q0: f64, c: f64, period: f64) -> f64 {
    let disc = q0 - 0.25 * c * c;
    let a = 0.5 * c * period;
    if disc > 0.0 {
        let s = (0.5 * disc.sqrt() * period).sin();
        (-a).exp_m1().powi(2) + 4.0 * (-a).exp() * s * s
    } else {
        let k = (-disc).sqrt() * period;
        (k - a).exp_m1() * (-k - a).exp_m1()
    }
}

/// The roots of mu² - `tr` mu + `det` = 0, the larger-magnitude real root first (the other
/// from the product, without cancellation) or the complex pair (re, ±im).
pub fn quadratic_roots(tr: f64, det: f64) -> [Complex; 2] {
    let half = 0.5 * tr;
    let disc = half * half - det;
    if disc >= 0.0 {
        let r = disc.sqrt();
        let l1 = if half >= 0.0 { half + r } else { half - r };
        let l2 = if l1 != 0.0 { det / l1 } else { half - r };
        [(l1, 0.0), (l2, 0.0)]
    } else {
        let r = (-disc).sqrt();
        [(half, r), (half, -r)]
    }
}

/// The variational equation y'' = -c y' - g'(x(t)) y along a Fourier-series orbit x(t).
struct Variational<'b, R> {
    restoring: &'b R,
    damping: f64,
    orbit: SeriesValue,
    omega: f64,
}

impl<R: RestoringForce> EquationOfMotion for Variational<'_, R> {
    fn acceleration(&self, t: f64, y: f64, v: f64) -> f64 {
        let x = self.orbit.at(self.omega * t);
        -self.damping * v - self.restoring.tangent(x) * y
    }
    fn is_velocity_independent(&self) -> bool {
        self.damping == 0.0
    }
}

/// The monodromy matrix [[y1, y2], [y1', y2']](T) of the variational equation along the orbit
/// `coeffs` (in `basis`) at W = `omega` [rad/s], by DOP853 with relative tolerance `rtol`.
///
/// # Errors
/// [`ResponseError::Integrate`] when the integration fails.
pub fn monodromy<R: RestoringForce>(
    osc: &Oscillator<R>,
    basis: &Basis,
    coeffs: &[f64],
    omega: f64,
    rtol: f64,
) -> Result<[[f64; 2]; 2], ResponseError> {
    let eq = Variational {
        restoring: &osc.restoring,
        damping: osc.damping,
        orbit: SeriesValue::new(basis, coeffs),
        omega,
    };
    let period = TAU / omega;
    let grid = OutputGrid::new(period, period)?;
    let config = IntegratorConfig {
        method: Method::Dop853,
        rtol,
        atol: rtol * 1e-3,
        ..Default::default()
    };
    let mut m = [[0.0; 2]; 2];
    for (col, s) in [State { x: 1.0, v: 0.0 }, State { x: 0.0, v: 1.0 }]
        .into_iter()
        .enumerate()
    {
        let sol = integrate(&eq, s, &grid, &config)?;
        let end = sol.trajectory.get(sol.trajectory.len() - 1);
        m[0][col] = end.x;
        m[1][col] = end.v;
    }
    Ok(m)
}

/// The eigenvalues of a real 2 x 2 matrix.
pub fn eigen2(m: [[f64; 2]; 2]) -> [Complex; 2] {
    let tr = m[0][0] + m[1][1];
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    quadratic_roots(tr, det)
}

/// Floquet multipliers of the orbit `coeffs` at W [rad/s] from the variational equation
/// ([`monodromy`] with relative tolerance 1e-12).
///
/// # Errors
/// As [`monodromy`].
pub fn floquet<R: RestoringForce>(
    osc: &Oscillator<R>,
    basis: &Basis,
    coeffs: &[f64],
    omega: f64,
) -> Result<Multipliers, ResponseError> {
    let m = monodromy(osc, basis, coeffs, omega, 1e-12)?;
    Ok(Multipliers::from_multipliers(eigen2(m), TAU / omega))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Families lambda + i k W of two exponents, k = -3..=3, shuffled.
    fn families(exps: &[Complex], omega: f64) -> Vec<Complex> {
        let mut ev = Vec::new();
        for k in -3i32..=3 {
            for l in exps {
                ev.push((l.0, l.1 + f64::from(k) * omega));
            }
        }
        ev.reverse();
        ev.rotate_left(5);
        ev
    }

    fn multiplier(l: Complex, omega: f64) -> Complex {
        let t = TAU / omega;
        let m = (l.0 * t).exp();
        (m * (l.1 * t).cos(), m * (l.1 * t).sin())
    }

    fn sorted_multipliers(exps: [Complex; 2], omega: f64) -> Vec<Complex> {
        let mut m: Vec<Complex> = exps.iter().map(|&l| multiplier(l, omega)).collect();
        m.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        m
    }

    #[test]
    fn a_negative_real_pair_of_multipliers_keeps_both() {
        let omega = 1.3;
        // mu = -exp(a T) for a = -0.01 and -0.05: the families a + i (k + 1/2) W, each its own
        // conjugate (a - i W/2 is the member k = -1)
        let (a1, a2) = (-0.01, -0.05);
        let exps = [(a1, 0.5 * omega), (a2, 0.5 * omega)];
        let mut ev = families(&exps, omega);
        let got = central_exponents(&mut ev, omega);
        let t = TAU / omega;
        let m = sorted_multipliers(got, omega);
        let want = [(-(a1 * t).exp(), 0.0), (-(a2 * t).exp(), 0.0)];
        let mut want = want.to_vec();
        want.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (g, w) in m.iter().zip(&want) {
            assert!(
                (g.0 - w.0).abs() < 1e-14 && g.1.abs() < 1e-14,
                "{m:?} {want:?}"
            );
        }
    }

    #[test]
    fn complex_and_positive_real_pairs_are_unchanged() {
        let omega = 2.0;
        // a complex pair of multipliers: exponents a ± i nu, nu < W/2
        let pair = [(-0.02, 0.3), (-0.02, -0.3)];
        let got = central_exponents(&mut families(&pair, omega), omega);
        assert_eq!(
            sorted_multipliers(got, omega),
            sorted_multipliers(pair, omega)
        );
        // a positive real pair: real exponents
        let real = [(0.1, 0.0), (-0.3, 0.0)];
        let got = central_exponents(&mut families(&real, omega), omega);
        assert_eq!(got, [(0.1, 0.0), (-0.3, 0.0)]);
        // a double negative multiplier: the copies are all the same, both kept as mu
        let double = [(-0.04, 1.0), (-0.04, 1.0)];
        let got = central_exponents(&mut families(&double, omega), omega);
        let m = sorted_multipliers(got, omega);
        let want = -(-0.04 * TAU / omega).exp();
        assert!(m.iter().all(|g| (g.0 - want).abs() < 1e-14), "{m:?}");
    }
}
