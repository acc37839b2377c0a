//! The classical single-harmonic (H = 1) solution of the damped, forced Duffing oscillator in
//! closed form: the amplitude equation, its folds and its peak. The oracle of the H = 1 harmonic
//! balance.
//!
//! With x = A cos(W t - phi), harmonic balance at H = 1 of
//! x'' + c x' + wn² x + eps x³ = f cos(W t) gives the amplitude equation (Nayfeh & Mook,
//! Nonlinear Oscillations, eq 4.1.20 in its exact-H1 form)
//!
//! ```text
//! A² [ (wn² + kappa A² - W²)² + (c W)² ] = f²,      kappa = 3 eps / 4.
//! ```
//!
//! With z = A², u = W² and P = wn² + kappa z it is F(z, u) = z [(P - u)² + c² u] - f² = 0.
//!
//! - **Folds** (dW/dA = 0) solve F = 0 and dF/dz = 0. The second gives
//!   P - u = -f² / (2 kappa z²); substituting into the first leaves the quintic
//!   `4 kappa³ c² z⁵ + 4 kappa² c² wn² z⁴ - 4 kappa² f² z³ + 2 kappa c² f² z² + f⁴ = 0`,
//!   whose positive roots with u = wn² + kappa z + f² / (2 kappa z²) > 0 are the folds.
//!   The roots come from the eigenvalues of its companion matrix, polished by Newton's method.
//! - **Peak** (dA/dW = 0) solves F = 0 and dF/du = 0: u = P - c²/2 and
//!   `kappa c² z² + c² (wn² - c²/4) z - f² = 0`.

use super::linalg::{eigenvalues, Mat};
use serde::Serialize;

/// The single-harmonic Duffing problem: wn [rad/s], eps [1/(m² s²)], damping c [1/s], force
/// f [m/s²].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SingleHarmonic {
    /// Linear natural frequency wn [rad/s].
    pub wn: f64,
    /// Cubic coefficient eps [1/(m² s²)].
    pub eps: f64,
    /// Damping per unit mass c = 2 zeta wn [1/s].
    pub damping: f64,
    /// Forcing amplitude per unit mass f [m/s²].
    pub force: f64,
}

/// A point (W [rad/s], A [m]) of the single-harmonic curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AmplitudePoint {
    /// Forcing frequency W [rad/s].
    pub omega: f64,
    /// Amplitude A [m].
    pub amplitude: f64,
}

impl SingleHarmonic {
    /// The amplitude-equation residual A² [(wn² + kappa A² - W²)² + (c W)²] - f² [m²/s⁴], and
    /// the same divided by f² (0 on the curve).
    ///
    /// ```
    /// use tlp_surge::response::classical::SingleHarmonic;
    /// // linear oscillator: A = f / sqrt((wn² - W²)² + (c W)²)
    /// let s = SingleHarmonic { wn: 1.0, eps: 0.0, damping: 0.1, force: 1.0 };
    /// let a = 1.0 / ((1.0f64 - 0.25).powi(2) + 0.0025).sqrt();
    /// assert!(s.relative_residual(0.5, a).abs() < 1e-15);
    /// ```
    pub fn relative_residual(&self, omega: f64, amplitude: f64) -> f64 {
        let k = 0.75 * self.eps;
        let z = amplitude * amplitude;
        let p = self.wn * self.wn + k * z - omega * omega;
        let cw = self.damping * omega;
        z * (p * p + cw * cw) / (self.force * self.force) - 1.0
    }

    /// The folds, sorted by W. Empty when the curve has none (no positive root, eps = 0 or
    /// c = 0).
    pub fn folds(&self) -> Vec<AmplitudePoint> {
        let k = 0.75 * self.eps;
        let (c, f, wn2) = (self.damping, self.force, self.wn * self.wn);
        if k == 0.0 || c == 0.0 || f == 0.0 {
            return Vec::new();
        }
        let (c2, f2) = (c * c, f * f);
        // monic quintic: z⁵ + p4 z⁴ + p3 z³ + p2 z² + p1 z + p0
        let lead = 4.0 * k * k * k * c2;
        let coef = [
            4.0 * k * k * c2 * wn2 / lead,
            -4.0 * k * k * f2 / lead,
            2.0 * k * c2 * f2 / lead,
            0.0,
            f2 * f2 / lead,
        ];
        let poly = |z: f64| {
            let mut v = 1.0;
            let mut d = 0.0;
            for &a in &coef {
                d = d * z + v;
                v = v * z + a;
            }
            (v, d)
        };
        let mut m = Mat::zeros(5, 5);
        for (j, a) in coef.iter().enumerate() {
            m.set(0, j, -a);
        }
        for i in 1..5 {
            m.set(i, i - 1, 1.0);
        }
        let roots = eigenvalues(&m).unwrap_or_default();
        let mut out: Vec<AmplitudePoint> = Vec::new();
        for (re, im) in roots {
            if re <= 0.0 || im.abs() > 1e-6 * re {
                continue;
            }
            let mut z = re;
            for _ in 0..50 {
                let (v, d) = poly(z);
                if d == 0.0 {
                    break;
                }
                let step = v / d;
                z -= step;
                if step.abs() <= 1e-16 * z {
                    break;
                }
            }
            let u = wn2 + k * z + f2 / (2.0 * k * z * z);
            if z > 0.0 && u > 0.0 {
                out.push(AmplitudePoint {
                    omega: u.sqrt(),
                    amplitude: z.sqrt(),
                });
            }
        }
        out.sort_by(|a, b| a.omega.total_cmp(&b.omega));
        out.dedup_by(|a, b| (a.omega - b.omega).abs() <= 1e-12 * b.omega);
        out
    }

    /// The peak of the amplitude (dA/dW = 0), when the curve has one (c > 0, f != 0,
    /// and W² > 0 there).
    pub fn peak(&self) -> Option<AmplitudePoint> {
        let k = 0.75 * self.eps;
        let (c, f, wn2) = (self.damping, self.force, self.wn * self.wn);
        if c == 0.0 || f == 0.0 {
            return None;
        }
        let (c2, f2) = (c * c, f * f);
        let b = c2 * (wn2 - 0.25 * c2);
        let z = if k == 0.0 {
            f2 / b
        } else {
            let disc = b * b + 4.0 * k * c2 * f2;
            if disc < 0.0 {
                return None;
            }
            // root of k c² z² + b z - f² = 0 with z > 0, written without cancellation
            2.0 * f2 / (b + disc.sqrt())
        };
        let u = wn2 + k * z - 0.5 * c2;
        (z > 0.0 && u > 0.0).then(|| AmplitudePoint {
            omega: u.sqrt(),
            amplitude: z.sqrt(),
        })
    }
}
