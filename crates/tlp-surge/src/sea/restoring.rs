//! The surge equation's restoring force: the tendon models' exact force, its set-down table
//! (what the RK4 loop of [`super::response`] evaluates), and the static offset under a mean load.

use super::SeaError;
use crate::model::{TendonState, Tendons};
/// The restoring force of the surge equation.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum SurgeRestoring {
    /// A tendon model's exact force, set-down and tension.
    Tendons(Tendons),
    /// A linear spring F = k x [N/m] with constant tension `pretension_n` [N] and no set-down
    /// (the cubic term off: for comparisons with frequency-domain results).
    Linear {
        /// Stiffness k [N/m].
        stiffness_n_m: f64,
        /// Tension per tendon [N].
        pretension_n: f64,
    },
}

impl SurgeRestoring {
    /// The state at offset `x` [m].
    pub fn state(&self, x: f64) -> TendonState {
        match self {
            SurgeRestoring::Tendons(t) => t.at(x),
            SurgeRestoring::Linear {
                stiffness_n_m,
                pretension_n,
            } => TendonState {
                offset_m: x,
                setdown_m: 0.0,
                tension_n: *pretension_n,
                force_n: stiffness_n_m * x,
                stiffness_n_m: *stiffness_n_m,
                potential_j: 0.5 * stiffness_n_m * x * x,
            },
        }
    }
    #[inline]
    pub(super) fn force(&self, x: f64) -> f64 {
        match self {
            SurgeRestoring::Tendons(t) => t.force(x),
            SurgeRestoring::Linear { stiffness_n_m, .. } => stiffness_n_m * x,
        }
    }
}

/// How the RK4 stages evaluate the tendon force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum ForceEvaluation {
    /// The set-down model's force, set-down and tension from cubic Hermite tables on
    /// |x| ≤ l0/2 (4000 intervals; exact evaluation outside): the force with its exact tangent
    /// stiffness, set-down and tension with fourth-order finite-difference slopes. The other
    /// models are always evaluated exactly. On the MIT/NREL case the force error is below
    /// 1e-13 of max(|F|, k1 · 1 m), the tension error below 1e-6 N (of 3.8e6 N) and the set-down
    /// error below 1e-12 m (test `set_down_tables_match_exact_model`); records agree with exact
    /// evaluation to 1e-12 m. Three of the four RK4 stages and the outputs skip the set-down
    /// solve. Default.
    #[default]
    TabulatedSetDown,
    /// Every evaluation exact (one set-down solve per RK4 stage: about 4x slower).
    Exact,
}

/// Cubic Hermite tables of F(x) (with its exact derivative, the tangent stiffness) and of the
/// set-down s(x) and tension T(x) (derivatives by fourth-order finite differences of the nodes).
#[derive(Debug, Clone)]
pub(super) struct ForceTable {
    x0: f64,
    h: f64,
    /// 1 / h.
    inv_h: f64,
    /// (F_i, h k_i) per node, interleaved (one cache line per interval).
    fk: Vec<[f64; 2]>,
    f: Vec<f64>,
    k: Vec<f64>,
    s: Vec<f64>,
    ds: Vec<f64>,
    t: Vec<f64>,
    dt: Vec<f64>,
}

/// Fourth-order finite-difference derivative of nodes `y` with spacing `h`.
fn derivative(y: &[f64], h: f64) -> Vec<f64> {
    let n = y.len();
    (0..n)
        .map(|i| {
            if i >= 2 && i + 2 < n {
                (y[i - 2] - 8.0 * y[i - 1] + 8.0 * y[i + 1] - y[i + 2]) / (12.0 * h)
            } else if i + 4 < n {
                (-25.0 * y[i] + 48.0 * y[i + 1] - 36.0 * y[i + 2] + 16.0 * y[i + 3]
                    - 3.0 * y[i + 4])
                    / (12.0 * h)
            } else {
                (25.0 * y[i] - 48.0 * y[i - 1] + 36.0 * y[i - 2] - 16.0 * y[i - 3] + 3.0 * y[i - 4])
                    / (12.0 * h)
            }
        })
        .collect()
}

impl ForceTable {
    const INTERVALS: usize = 4000;

    pub(super) fn new(t: &Tendons, half_range: f64) -> Self {
        let n = Self::INTERVALS;
        let h = 2.0 * half_range / n as f64;
        let x0 = -half_range;
        let states: Vec<TendonState> = (0..=n).map(|i| t.at(x0 + i as f64 * h)).collect();
        let f: Vec<f64> = states.iter().map(|s| s.force_n).collect();
        let k: Vec<f64> = states.iter().map(|s| s.stiffness_n_m).collect();
        let s: Vec<f64> = states.iter().map(|s| s.setdown_m).collect();
        let tn: Vec<f64> = states.iter().map(|s| s.tension_n).collect();
        Self {
            x0,
            h,
            inv_h: 1.0 / h,
            fk: f.iter().zip(&k).map(|(f, k)| [*f, h * k]).collect(),
            ds: derivative(&s, h),
            dt: derivative(&tn, h),
            f,
            k,
            s,
            t: tn,
        }
    }

    #[inline]
    fn locate(&self, x: f64) -> Option<(usize, [f64; 4])> {
        let (i, w) = Self::unit_basis((x - self.x0) / self.h)?;
        Some((i, [w[0], w[1] * self.h, w[2], w[3] * self.h]))
    }

    /// The interval i and the cubic Hermite basis [h00, h10, h01, h11] at s = u − i (slopes per
    /// unit of u) for a table coordinate `u` = (x − x0)/h; None off the table.
    #[inline(always)]
    fn unit_basis(u: f64) -> Option<(usize, [f64; 4])> {
        if !(u >= 0.0 && u < Self::INTERVALS as f64) {
            return None;
        }
        let i = u as usize;
        let s = u - i as f64;
        let s2 = s * s;
        let s3 = s2 * s;
        Some((
            i,
            [
                2.0 * s3 - 3.0 * s2 + 1.0,
                s3 - 2.0 * s2 + s,
                -2.0 * s3 + 3.0 * s2,
                s3 - s2,
            ],
        ))
    }

    #[inline]
    pub(super) fn eval(&self, x: f64) -> Option<f64> {
        let (i, w) = self.locate(x)?;
        Some(w[0] * self.f[i] + w[2] * self.f[i + 1] + w[1] * self.k[i] + w[3] * self.k[i + 1])
    }

    /// The interval and the Hermite basis at `x` with the slopes' factor h left out (the
    /// basis of [`ForceTable::fk`]), by a multiplication with 1/h: for the stepping of
    /// [`super::stepping::Stepping::DoubleStep`] (within an ulp of [`ForceTable::locate`]).
    #[inline(always)]
    fn locate_unit(&self, x: f64) -> Option<(usize, [f64; 4])> {
        Self::unit_basis((x - self.x0) * self.inv_h)
    }

    /// The force [N] at `x` from the interleaved table (within rounding of
    /// [`ForceTable::eval`]).
    #[inline(always)]
    pub(super) fn eval_unit(&self, x: f64) -> Option<f64> {
        let (i, w) = self.locate_unit(x)?;
        let (a, b) = (self.fk[i], self.fk[i + 1]);
        Some((w[0] * a[0] + w[2] * b[0]) + (w[1] * a[1] + w[3] * b[1]))
    }

    /// The tension [N] at `x`: [`ForceTable::eval_state`]'s, bit for bit (the same basis and
    /// sum), without the force and set-down.
    #[inline]
    pub(super) fn eval_tension(&self, x: f64) -> Option<f64> {
        let (i, w) = self.locate(x)?;
        Some(w[0] * self.t[i] + w[2] * self.t[i + 1] + w[1] * self.dt[i] + w[3] * self.dt[i + 1])
    }

    /// (force [N], set-down [m], tension [N]) at `x`.
    #[inline]
    pub(super) fn eval_state(&self, x: f64) -> Option<(f64, f64, f64)> {
        let (i, w) = self.locate(x)?;
        let h =
            |y: &[f64], d: &[f64]| w[0] * y[i] + w[2] * y[i + 1] + w[1] * d[i] + w[3] * d[i + 1];
        Some((
            h(&self.f, &self.k),
            h(&self.s, &self.ds),
            h(&self.t, &self.dt),
        ))
    }
}

/// The tabulated set-down state (force [N], set-down [m], tension per tendon [N]) at x [m] as
/// the simulator uses it (see [`ForceEvaluation::TabulatedSetDown`]), built once for `tendons`
/// over |x| ≤ `tendon_length_m` / 2 (exact outside). For tests and comparisons.
pub fn tabulated_state(tendons: &Tendons, tendon_length_m: f64) -> impl Fn(f64) -> (f64, f64, f64) {
    let table = ForceTable::new(tendons, 0.5 * tendon_length_m);
    let t = *tendons;
    move |x| {
        table.eval_state(x).unwrap_or_else(|| {
            let s = t.at(x);
            (s.force_n, s.setdown_m, s.tension_n)
        })
    }
}

/// The static offset x [m] with F_tendon(x) = `force_n` [N]: Newton's method safeguarded by
/// bisection on a bracket found by doubling (the force is increasing in x).
///
/// # Errors
/// [`SeaError::StaticOffset`] when no bracket is found below |x| = 1e6 m or `force_n` is not
/// finite.
pub fn static_offset(restoring: &SurgeRestoring, force_n: f64) -> Result<f64, SeaError> {
    if !force_n.is_finite() {
        return Err(SeaError::StaticOffset { force_n });
    }
    if force_n == 0.0 {
        return Ok(0.0);
    }
    let f = |x: f64| restoring.force(x) - force_n;
    let sign = force_n.signum();
    let (mut lo, mut hi) = (0.0, sign);
    while f(hi) * sign < 0.0 {
        lo = hi;
        hi *= 2.0;
        if hi.abs() > 1e6 {
            return Err(SeaError::StaticOffset { force_n });
        }
    }
    // keep lo on the f*sign < 0 side
    let mut x = 0.5 * (lo + hi);
    for _ in 0..200 {
        let st = restoring.state(x);
        let g = st.force_n - force_n;
        if g == 0.0 {
            return Ok(x);
        }
        if g * sign < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let newton = x - g / st.stiffness_n_m;
        let inside = (newton - lo) * (newton - hi) < 0.0;
        let next = if inside { newton } else { 0.5 * (lo + hi) };
        let stepsize = (next - x).abs();
        x = next;
        if stepsize <= 4.0 * f64::EPSILON * x.abs()
            || (hi - lo).abs() <= 4.0 * f64::EPSILON * x.abs()
        {
            return Ok(x);
        }
    }
    Ok(x)
}
