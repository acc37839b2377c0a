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
//! matrix of the real Fourier basis, (lambda + D)² p + c (lambda + D) p + G' p = 0, i.e. the
//! quadratic eigenproblem lambda² p + lambda (2 D + c I) p + J p = 0 with J = D² + c D + G' the
//! harmonic-balance Jacobian in the full basis. Its 2 (2H + 1) eigenvalues approximate the Floquet
//! exponents lambda + i k W of every family; the two with the smallest |Im lambda| are kept and
//! mu = exp(lambda T) (Peletan et al. 2013, Nonlinear Dynamics 75; Detroux et al. 2015, CMAME
//! 296; NLvib's `HB_residual` stability option).
//!
//! **Floquet** integrates the variational equation along the harmonic-balance orbit with the
//! library's DOP853 (relative tolerance 1e-12) from (1, 0) and (0, 1) over one period, giving M.
//! Both linearise about the same orbit, so they agree to the accuracy of the truncated Hill
//! matrix and of the integration: to 1e-9 in every multiplier at H = 13 on the NLvib and paper
//! cases (tested in `tests/response.rs`).

use super::harmonic_balance::{series_at, HarmonicBalance};
use super::linalg::{eigenvalues, Mat};
use super::{Basis, Oscillator, ResponseError};
use crate::eom::{EquationOfMotion, RestoringForce, State};
use crate::solve::integrate::{integrate, IntegratorConfig, Method};
use crate::solve::OutputGrid;
use serde::Serialize;
use std::f64::consts::TAU;

/// A complex number (re, im).
pub type Complex = (f64, f64);

/// Floquet multipliers and exponents of one periodic response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Multipliers {
    /// The two multipliers mu = exp(lambda T), sorted by decreasing modulus.
    pub multipliers: [Complex; 2],
    /// The two exponents lambda [1/s] (Hill's method; for the Floquet integration
    /// lambda = ln(mu) / T with the principal logarithm).
    pub exponents: [Complex; 2],
}

/// Largest |mu| of a stable response: 1 + 1e-9, so the elliptic orbits of an undamped system
/// (|mu| = 1 to rounding) count as stable and a fold's multiplier 1 as the edge.
pub const STABLE_MODULUS: f64 = 1.0 + 1e-9;

impl Multipliers {
    /// Largest modulus |mu|.
    pub fn max_modulus(&self) -> f64 {
        self.multipliers[0].0.hypot(self.multipliers[0].1)
    }
    /// True when both |mu| <= [`STABLE_MODULUS`].
    pub fn is_stable(&self) -> bool {
        self.max_modulus() <= STABLE_MODULUS
    }

    fn from_exponents(mut exps: [Complex; 2], period: f64) -> Self {
        let mu = |l: Complex| {
            let m = (l.0 * period).exp();
            let a = l.1 * period;
            (m * a.cos(), m * a.sin())
        };
        let mut m = [mu(exps[0]), mu(exps[1])];
        if m[1].0.hypot(m[1].1) > m[0].0.hypot(m[0].1) {
            m.swap(0, 1);
            exps.swap(0, 1);
        }
        Self {
            multipliers: m,
            exponents: exps,
        }
    }
}

/// Hill's method in the full basis 0..=H of the same H as the solution's basis.
pub struct Hill<'a, R> {
    hb: HarmonicBalance<'a, R>,
    r: Vec<f64>,
    jx: Mat,
    companion: Mat,
}

impl<'a, R: RestoringForce> Hill<'a, R> {
    /// Prepares Hill's method for solutions with up to `h` harmonics (N and oversampling as
    /// in [`HarmonicBalance::new`]).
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
        Ok(Self {
            hb: HarmonicBalance::new(osc, basis, oversampling),
            r: vec![0.0; m],
            jx: Mat::zeros(m, m),
            companion: Mat::zeros(2 * m, 2 * m),
        })
    }

    /// The multipliers of the response `coeffs` (in `basis`) at W = `omega` [rad/s].
    ///
    /// # Errors
    /// [`ResponseError::NoConvergence`] when the QR iteration fails.
    pub fn multipliers(
        &mut self,
        basis: &Basis,
        coeffs: &[f64],
        omega: f64,
    ) -> Result<Multipliers, ResponseError> {
        let full = self.hb.basis().embed(basis, coeffs);
        self.hb
            .evaluate(&full, omega, &mut self.r, Some(&mut self.jx), None);
        let c = self.hb.oscillator().damping;
        let fb = self.hb.basis().clone();
        // For an odd-only response g'(x(t)) has only even harmonics, so the Hill matrix couples
        // odd perturbation harmonics only with odd ones and even (with the mean) only with even
        // ones: its eigenvalues are those of the two blocks (every harmonic is still included).
        let groups: Vec<Vec<usize>> = if basis.parity() == super::Parity::Odd {
            (0..2)
                .map(|parity| {
                    let mut idx = Vec::new();
                    for (slot, &k) in fb.harmonics().iter().enumerate() {
                        if k % 2 == parity {
                            let o = fb.offset(slot);
                            idx.push(o);
                            if k != 0 {
                                idx.push(o + 1);
                            }
                        }
                    }
                    idx
                })
                .collect()
        } else {
            vec![(0..full.len()).collect()]
        };
        let mut ev = Vec::with_capacity(2 * full.len());
        for idx in &groups {
            let m = idx.len();
            let a = &mut self.companion;
            if a.rows() != 2 * m {
                *a = Mat::zeros(2 * m, 2 * m);
            } else {
                a.fill_zero();
            }
            for (i, &gi) in idx.iter().enumerate() {
                a.set(i, m + i, 1.0);
                for (j, &gj) in idx.iter().enumerate() {
                    a.set(m + i, j, -self.jx.get(gi, gj));
                }
                a.set(m + i, m + i, -c);
            }
            // -2 D in the lower right block: D maps (a_k, b_k) to (k W b_k, -k W a_k); the pair
            // (a_k, b_k) sits at consecutive positions of `idx`.
            for (slot, &k) in fb.harmonics().iter().enumerate() {
                if k == 0 {
                    continue;
                }
                let o = fb.offset(slot);
                if let Some(i) = idx.iter().position(|&g| g == o) {
                    let kw = k as f64 * omega;
                    a.add(m + i, m + i + 1, -2.0 * kw);
                    a.add(m + i + 1, m + i, 2.0 * kw);
                }
            }
            ev.extend(eigenvalues(a).ok_or(ResponseError::NoConvergence {
                omega,
                what: "Hill eigenvalues",
            })?);
        }
        ev.sort_by(|x, y| x.1.abs().total_cmp(&y.1.abs()).then(y.0.total_cmp(&x.0)));
        Ok(Multipliers::from_exponents([ev[0], ev[1]], TAU / omega))
    }
}

/// The variational equation y'' = -c y' - g'(x(t)) y along a Fourier-series orbit x(t).
struct Variational<'b, R> {
    restoring: &'b R,
    damping: f64,
    basis: &'b Basis,
    coeffs: &'b [f64],
    omega: f64,
}

impl<R: RestoringForce> EquationOfMotion for Variational<'_, R> {
    fn acceleration(&self, t: f64, y: f64, v: f64) -> f64 {
        let (x, _, _) = series_at(self.basis, self.coeffs, self.omega * t);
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
        basis,
        coeffs,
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
    let half = 0.5 * tr;
    let disc = half * half - det;
    if disc >= 0.0 {
        let r = disc.sqrt();
        // the larger-magnitude root first, the other from the product (no cancellation)
        let l1 = if half >= 0.0 { half + r } else { half - r };
        let l2 = if l1 != 0.0 { det / l1 } else { half - r };
        [(l1, 0.0), (l2, 0.0)]
    } else {
        let r = (-disc).sqrt();
        [(half, r), (half, -r)]
    }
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
    let mu = eigen2(m);
    let period = TAU / omega;
    let ln = |z: Complex| ((z.0.hypot(z.1)).ln() / period, z.1.atan2(z.0) / period);
    let mut out = Multipliers {
        multipliers: mu,
        exponents: [ln(mu[0]), ln(mu[1])],
    };
    if mu[1].0.hypot(mu[1].1) > mu[0].0.hypot(mu[0].1) {
        out.multipliers.swap(0, 1);
        out.exponents.swap(0, 1);
    }
    Ok(out)
}
