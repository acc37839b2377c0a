//! Tendon models: the horizontal restoring force of n vertical tendons at a surge offset.

use super::ModelError;
use crate::eom::RestoringForce;
use crate::validate::positive;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Which tendon model gives the restoring force (see the [module table](super)).
///
/// ```
/// use tlp_surge::model::TendonModel;
/// let m: TendonModel = "setdown".parse().unwrap();
/// assert_eq!(m, TendonModel::SetDown);
/// assert_eq!(m.name(), "setdown");
/// assert_eq!(
///     "x".parse::<TendonModel>().unwrap_err().to_string(),
///     "unknown tendon model `x`: expected one of paper, geometric, setdown"
/// );
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum TendonModel {
    /// The paper's cubic, eq (3e) of Tabeshpour & Shoghi (2014): constant heave, the tension rise
    /// approximated by EA x² / (2 l0²) and sin θ by x / l0; F = k1 x + k3 x³ exactly.
    Paper,
    /// The exact constant-heave force of eqs (1)-(3c) without approximation:
    /// F = n (T0 + EA (L − l0)/l0) x / L, L = √(l0² + x²).
    Geometric,
    /// Tendons pivoting about their anchors with the hull free to heave (quasi-static set-down
    /// against the waterplane stiffness ρ g Awp); needs the waterplane area.
    SetDown,
}

impl TendonModel {
    /// All models, in the order paper, geometric, setdown.
    pub const ALL: [TendonModel; 3] = [
        TendonModel::Paper,
        TendonModel::Geometric,
        TendonModel::SetDown,
    ];

    /// The model's name as spelled in case files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            TendonModel::Paper => "paper",
            TendonModel::Geometric => "geometric",
            TendonModel::SetDown => "setdown",
        }
    }
}

impl TendonModel {
    /// The default rule, in words, as help texts and outputs state it.
    pub const DEFAULT_RULE: &'static str =
        "setdown when the case gives waterplane_area_m2, else geometric";

    /// The default tendon model of a platform, the one rule every command and binding uses when
    /// none is named ([`TendonModel::DEFAULT_RULE`]): the most complete model the case supports,
    /// [`TendonModel::SetDown`] when it gives the waterplane area, else the exact constant-heave
    /// [`TendonModel::Geometric`]. The paper's cubic is never a default: name it.
    ///
    /// ```
    /// use tlp_surge::model::TendonModel;
    /// use tlp_surge::case::Case;
    /// let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    /// let mit = Case::from_path(dir.join("mit-nrel-5mw-tlp.toml")).unwrap();
    /// assert_eq!(TendonModel::default_for(mit.platform()), TendonModel::SetDown);
    /// let paper = Case::from_path(dir.join("paper.toml")).unwrap();
    /// assert_eq!(TendonModel::default_for(paper.platform()), TendonModel::Geometric);
    /// ```
    pub fn default_for(platform: &super::Platform) -> TendonModel {
        if platform.waterplane_area_m2().is_some() {
            TendonModel::SetDown
        } else {
            TendonModel::Geometric
        }
    }

    /// The model named `name`, or [`TendonModel::default_for`] the platform when `None`.
    ///
    /// # Errors
    /// [`ModelError::UnknownTendonModel`] for an unknown name.
    pub fn resolve(name: Option<&str>, platform: &super::Platform) -> Result<Self, ModelError> {
        match name {
            Some(n) => n.parse(),
            None => Ok(TendonModel::default_for(platform)),
        }
    }
}

impl fmt::Display for TendonModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

impl FromStr for TendonModel {
    type Err = ModelError;

    /// Parses `paper`, `geometric` or `setdown` (ASCII case-insensitive).
    ///
    /// # Errors
    /// [`ModelError::UnknownTendonModel`] listing the valid names.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        TendonModel::ALL
            .into_iter()
            .find(|m| m.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| ModelError::UnknownTendonModel {
                given: s.to_string(),
            })
    }
}

/// The tendon state at one surge offset, as computed by [`Tendons::at`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TendonState {
    /// Surge offset x [m].
    pub offset_m: f64,
    /// Set-down s [m] (sinking of the fairleads, positive down); 0 for the constant-heave models.
    pub setdown_m: f64,
    /// Tension per tendon T [N] (T0 at x = 0).
    pub tension_n: f64,
    /// Horizontal restoring force F [N] of all tendons, positive for x > 0 (it acts towards −x).
    pub force_n: f64,
    /// Tangent stiffness dF/dx [N/m].
    pub stiffness_n_m: f64,
    /// Potential of the restoring force Π(x) = ∫₀ˣ F [J].
    pub potential_j: f64,
}

/// Newton steps tried from the quartic guess before the bracketed fallback.
const NEWTON_STEPS: u32 = 8;
/// A Newton step below this fraction of |s| is converged: the update's error is of order its
/// square (quadratic convergence), below one ulp of s.
const CONVERGED_STEP: f64 = 1e-9;

/// The outcome of one set-down solve ([`Tendons::setdown_solution`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SetdownSolution {
    /// Set-down s [m] (positive down).
    pub setdown_m: f64,
    /// Evaluations of the vertical-balance residual G(s) (and dG/ds) the solve used.
    pub residual_evaluations: u32,
}

/// Set-down geometry at one offset (all in m, T in N).
#[derive(Debug, Clone, Copy)]
struct SetdownGeometry {
    s: f64,
    h: f64,
    l: f64,
    e: f64,
    t: f64,
}

/// The restoring force of a platform's tendons under one [`TendonModel`].
///
/// Built by [`crate::model::Platform::tendons`]. Offsets x are in metres, forces in newtons.
///
/// ```
/// use tlp_surge::model::TendonModel;
/// use tlp_surge::case::Case;
/// let case = Case::from_toml_str(
///     "tendons = 2\npretension_n = 1e6\ntendon_length_m = 100\nea_n = 1e8\n\
///      hull_mass_kg = 1e6\nwaterplane_area_m2 = 100\n",
/// )
/// .unwrap();
/// let t = case.platform().tendons(TendonModel::Geometric).unwrap();
/// let (k1, k3) = t.cubic();
/// assert!((k1 - 2e4).abs() < 1e-9);                       // n T0 / l0
/// assert!((k3 - 2.0 * (1e8 - 1e6) / 2e6).abs() < 1e-9);   // n (EA - T0) / (2 l0^3)
/// assert!((t.force(0.01) - (k1 * 0.01 + k3 * 1e-6)).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tendons {
    model: TendonModel,
    n: f64,
    t0: f64,
    l0: f64,
    ea: f64,
    /// Waterplane stiffness ρ g Awp [N/m]; present for SetDown.
    kw: f64,
    /// Set-down coefficients a [1/m] and b [1/m³] of s = a x² + b x⁴ (0 unless SetDown).
    sd_a: f64,
    sd_b: f64,
}

impl Tendons {
    /// Checked by the caller: all values finite and positive (kw ignored unless SetDown).
    pub(crate) fn from_validated(
        model: TendonModel,
        n: f64,
        t0: f64,
        l0: f64,
        ea: f64,
        kw: f64,
    ) -> Self {
        let (sd_a, sd_b) = if model == TendonModel::SetDown {
            let d = n * ea + kw * l0;
            (
                n * (ea - t0) / (2.0 * l0 * l0 * (kw + n * ea / l0)),
                -n * (ea - t0) * (3.0 * kw * l0 + 4.0 * n * t0 - n * ea)
                    / (8.0 * l0.powi(3) * d * d),
            )
        } else {
            (0.0, 0.0)
        };
        Self {
            model,
            n,
            t0,
            l0,
            ea,
            kw,
            sd_a,
            sd_b,
        }
    }

    /// The model.
    pub fn model(&self) -> TendonModel {
        self.model
    }

    /// Waterplane stiffness ρ g Awp [N/m] used by the set-down model (`None` for the others).
    pub fn waterplane_stiffness_n_m(&self) -> Option<f64> {
        (self.model == TendonModel::SetDown).then_some(self.kw)
    }

    /// The Taylor expansion F = k1 x + k3 x³ + O(x⁵): (k1 [N/m], k3 [N/m³]), in closed form.
    ///
    /// k1 = n T0 / l0 for every model; k3 = n EA / (2 l0³) (paper, eq 3e),
    /// n (EA − T0) / (2 l0³) (geometric), n (EA − T0)(Kw + k1) / (2 l0³ (Kw + kt)) (set-down,
    /// kt = n EA / l0, Kw = ρ g Awp; derived in the [module doc](super#set-down)).
    pub fn cubic(&self) -> (f64, f64) {
        let (n, t0, l0, ea) = (self.n, self.t0, self.l0, self.ea);
        let k1 = n * t0 / l0;
        let k3 = match self.model {
            TendonModel::Paper => n * ea / (2.0 * l0.powi(3)),
            TendonModel::Geometric => n * (ea - t0) / (2.0 * l0.powi(3)),
            TendonModel::SetDown => {
                let kt = n * ea / l0;
                n * (ea - t0) * (self.kw + k1) / (2.0 * l0.powi(3) * (self.kw + kt))
            }
        };
        (k1, k3)
    }

    /// The small-offset set-down coefficient a [1/m] in s = a x² + O(x⁴) (0 for constant heave).
    pub fn setdown_coefficient(&self) -> f64 {
        self.sd_a
    }

    /// The quartic set-down coefficient b [1/m³] in s = a x² + b x⁴ + O(x⁶) (0 for constant
    /// heave): b = −n (EA − T0)(3 Kw l0 + 4 n T0 − n EA) / (8 l0³ (n EA + Kw l0)²), from the
    /// vertical balance expanded to O(x⁴) (derived in the [module doc](super#set-down)).
    pub fn setdown_quartic_coefficient(&self) -> f64 {
        self.sd_b
    }

    /// Horizontal restoring force F(x) [N] at surge offset `x` [m], exact for the model.
    ///
    /// Computes the force only (for SetDown: one set-down solve, usually two residual
    /// evaluations, see [`Tendons::setdown_solution`]).
    #[inline]
    pub fn force(&self, x: f64) -> f64 {
        let (n, t0, l0, ea) = (self.n, self.t0, self.l0, self.ea);
        match self.model {
            TendonModel::Paper => {
                let (k1, k3) = self.cubic();
                // Same rounding as `state` (k3 times x², not (k3 x) x): force and state agree
                // bit for bit.
                x * (k1 + k3 * (x * x))
            }
            TendonModel::Geometric => {
                let x2 = x * x;
                let l = (l0 * l0 + x2).sqrt();
                let t = t0 + ea * (x2 / (l + l0)) / l0;
                n * t * x / l
            }
            TendonModel::SetDown => {
                let g = self.setdown_geometry(x);
                n * g.t * x / g.l
            }
        }
    }

    /// Tangent stiffness dF/dx [N/m] at `x` [m] (along the set-down equilibrium for SetDown).
    pub fn stiffness(&self, x: f64) -> f64 {
        self.at(x).stiffness_n_m
    }

    /// Tension per tendon T(x) [N] at `x` [m]; T(0) = T0.
    pub fn tension_per_tendon(&self, x: f64) -> f64 {
        match self.model {
            TendonModel::SetDown => self.setdown_geometry(x).t,
            _ => self.at(x).tension_n,
        }
    }

    /// Set-down s(x) [m] at `x` [m] (positive down; 0 for the constant-heave models).
    pub fn setdown(&self, x: f64) -> f64 {
        match self.model {
            TendonModel::SetDown => self.setdown_geometry(x).s,
            _ => 0.0,
        }
    }

    /// Potential Π(x) = ∫₀ˣ F(s) ds [J], in closed form for every model.
    pub fn potential(&self, x: f64) -> f64 {
        self.at(x).potential_j
    }

    /// The whole tendon state at `x` [m] (one set-down solve).
    ///
    /// A non-finite `x` gives a state of NaNs.
    pub fn at(&self, x: f64) -> TendonState {
        let (n, t0, l0, ea) = (self.n, self.t0, self.l0, self.ea);
        match self.model {
            TendonModel::Paper => {
                let (k1, k3) = self.cubic();
                let x2 = x * x;
                TendonState {
                    offset_m: x,
                    setdown_m: 0.0,
                    tension_n: t0 + 0.5 * ea * x2 / (l0 * l0),
                    force_n: x * (k1 + k3 * x2),
                    stiffness_n_m: k1 + 3.0 * k3 * x2,
                    potential_j: x2 * (0.5 * k1 + 0.25 * k3 * x2),
                }
            }
            TendonModel::Geometric => {
                let x2 = x * x;
                let l = (l0 * l0 + x2).sqrt();
                let e = x2 / (l + l0); // L - l0
                let t = t0 + ea * e / l0;
                TendonState {
                    offset_m: x,
                    setdown_m: 0.0,
                    tension_n: t,
                    force_n: n * t * x / l,
                    stiffness_n_m: n * (ea / l0 * x2 / (l * l) + t * l0 * l0 / (l * l * l)),
                    potential_j: n * (t0 * e + 0.5 * ea * e * e / l0),
                }
            }
            TendonModel::SetDown => {
                let SetdownGeometry { s, h, l, e, t } = self.setdown_geometry(x);
                let kw = self.kw;
                let x2 = x * x;
                let l3 = l * l * l;
                let fx = n * (ea / l0 * x2 / (l * l) + t * h * h / l3);
                let fh = n * x * h * (ea / (l0 * l * l) - t / l3);
                let vh = n * (ea / l0 * h * h / (l * l) + t * x2 / l3);
                TendonState {
                    offset_m: x,
                    setdown_m: s,
                    tension_n: t,
                    force_n: n * t * x / l,
                    stiffness_n_m: fx - fh * fh / (kw + vh),
                    potential_j: n * t0 * x2 / (l + h)
                        + 0.5 * n * ea * e * e / l0
                        + 0.5 * kw * s * s,
                }
            }
        }
    }

    /// The set-down s [m] at `x` [m] and how many residual evaluations its solve took.
    ///
    /// The solve is Newton's method on the vertical balance G(s) = 0 from the quartic expansion
    /// s₀ = a x² + b x⁴ ([`Tendons::setdown_coefficient`],
    /// [`Tendons::setdown_quartic_coefficient`]), so it needs no state and is safe to share
    /// between threads. Newton converges quadratically near the root: once a step is below
    /// 1e-9 of |s| the error of the updated iterate is of order (1e-9)² |s| (below one ulp) and
    /// the update is accepted without another evaluation. For |x| ≤ 0.1 l0 that takes two
    /// evaluations; a bracketed, bisection-safeguarded Newton takes over if the plain iteration
    /// has not converged after 8 steps. Constant-heave models report s = 0 and 0 evaluations.
    ///
    /// ```
    /// use tlp_surge::model::TendonModel;
    /// use tlp_surge::case::Case;
    /// let case = Case::from_toml_str(
    ///     "tendons = 8\npretension_n = 3833338\ntendon_length_m = 152.11\nea_n = 1.5e9\n\
    ///      hull_mass_kg = 9358024\nwaterplane_area_m2 = 254.469\n",
    /// )
    /// .unwrap();
    /// let t = case.platform().tendons(TendonModel::SetDown).unwrap();
    /// let sol = t.setdown_solution(10.0);
    /// assert_eq!(sol.residual_evaluations, 2);
    /// assert!((sol.setdown_m - t.setdown_coefficient() * 100.0).abs() < 1e-3 * sol.setdown_m);
    /// ```
    pub fn setdown_solution(&self, x: f64) -> SetdownSolution {
        match self.model {
            TendonModel::SetDown => {
                let (geo, evals) = self.solve_setdown(x);
                SetdownSolution {
                    setdown_m: geo.s,
                    residual_evaluations: evals,
                }
            }
            _ => SetdownSolution {
                setdown_m: 0.0,
                residual_evaluations: 0,
            },
        }
    }

    /// The set-down geometry at `x`: s, h = l0 − s, L, L − l0 and T.
    #[inline]
    fn setdown_geometry(&self, x: f64) -> SetdownGeometry {
        self.solve_setdown(x).0
    }

    /// The geometry at set-down `s` computed directly (one square root).
    #[inline]
    fn geometry_at(&self, x2: f64, s: f64) -> SetdownGeometry {
        let (t0, l0, ea) = (self.t0, self.l0, self.ea);
        let h = l0 - s;
        let l = (x2 + h * h).sqrt();
        let e = (x2 - s * (l0 + h)) / (l + l0);
        SetdownGeometry {
            s,
            h,
            l,
            e,
            t: t0 + ea * e / l0,
        }
    }

    /// The vertical-balance residual G(s) and its derivative dG/ds at offset x (see module
    /// doc), with the geometry at s they were computed from.
    #[inline]
    fn residual(&self, x2: f64, s: f64) -> (f64, f64, SetdownGeometry) {
        let (n, t0, l0, ea, kw) = (self.n, self.t0, self.l0, self.ea, self.kw);
        let geo = self.geometry_at(x2, s);
        let SetdownGeometry { h, l, e, t, .. } = geo;
        let inv_l = 1.0 / l;
        let g = kw * s + n * inv_l * (t0 * x2 / (l + h) - ea * e * h / l0);
        let dg = kw + n * inv_l * inv_l * (ea / l0 * h * h + t * x2 * inv_l);
        (g, dg, geo)
    }

    /// Solves G(s) = 0: Newton from the quartic expansion, accepting the converged update;
    /// a bracketed Newton-bisection as the fallback. Returns the geometry at the root and the
    /// residual evaluations used.
    ///
    /// The root is unique (module doc). Gives NaNs for non-finite `x`; never panics.
    #[inline]
    fn solve_setdown(&self, x: f64) -> (SetdownGeometry, u32) {
        if !x.is_finite() {
            let nan = f64::NAN;
            let g = SetdownGeometry {
                s: nan,
                h: nan,
                l: nan,
                e: nan,
                t: nan,
            };
            return (g, 0);
        }
        let x2 = x * x;
        let l0 = self.l0;
        if x2 == 0.0 {
            return (self.geometry_at(0.0, 0.0), 0);
        }
        // The absolute floor covers a root at s = 0 (EA = T0); s is naturally of order x²/l0.
        let floor = 1e-3 * f64::EPSILON * x2 / l0;
        let mut s = x2 * (self.sd_a + self.sd_b * x2);
        let mut evals = 0;
        while evals < NEWTON_STEPS {
            let (g, dg, geo) = self.residual(x2, s);
            evals += 1;
            let step = g / dg;
            let next = s - step;
            // Stay where the residual is defined and the root can be (s < l0).
            if !(next.is_finite() && dg > 0.0 && next < l0) {
                break;
            }
            if step.abs() <= CONVERGED_STEP * next.abs() + floor {
                // The geometry at `next` from that at `s` to first order in the step
                // (dL/ds = −h/L): the neglected terms are of order step² / L, below one ulp.
                let dl = step * geo.h / geo.l;
                let e = geo.e + dl;
                return (
                    SetdownGeometry {
                        s: next,
                        h: geo.h + step,
                        l: geo.l + dl,
                        e,
                        t: self.t0 + self.ea * e / l0,
                    },
                    evals,
                );
            }
            s = next;
        }
        let (s, evals) = self.solve_setdown_bracketed(x2, evals);
        (self.geometry_at(x2, s), evals)
    }

    /// The safeguarded fallback: a sign-changing bracket, Newton steps inside it, bisection
    /// otherwise. `evals` residual evaluations were spent before.
    #[cold]
    #[inline(never)]
    fn solve_setdown_bracketed(&self, x2: f64, mut evals: u32) -> (f64, u32) {
        let l0 = self.l0;
        let floor = 1e-3 * f64::EPSILON * x2 / l0;
        let done = |s: f64, evals: u32| (s, evals);
        // Bracket: G(l0) = Kw l0 + n T0 > 0 (h -> 0); below, step down until G < 0.
        let mut hi = l0;
        let mut lo = 0.0;
        let mut glo = self.residual(x2, lo).0;
        evals += 1;
        let mut widen = 0;
        while glo > 0.0 && widen < 200 {
            hi = lo;
            lo = if lo == 0.0 { -l0 } else { 2.0 * lo };
            glo = self.residual(x2, lo).0;
            evals += 1;
            widen += 1;
        }
        if glo == 0.0 {
            return done(lo, evals);
        }
        let mut s = (self.sd_a * x2).clamp(lo, hi);
        if !(s > lo && s < hi) {
            s = 0.5 * (lo + hi);
        }
        for _ in 0..200 {
            let (g, dg, _) = self.residual(x2, s);
            evals += 1;
            if g == 0.0 {
                return done(s, evals);
            }
            if g < 0.0 {
                lo = s;
            } else {
                hi = s;
            }
            let newton = s - g / dg;
            let newton_ok = dg > 0.0 && newton > lo && newton < hi;
            // A converged Newton step is accepted as it is: its error is of order step².
            if newton_ok && (newton - s).abs() <= CONVERGED_STEP * newton.abs() + floor {
                return done(newton, evals);
            }
            let next = if newton_ok { newton } else { 0.5 * (lo + hi) };
            s = next;
            let tol = 2.0 * f64::EPSILON * s.abs() + floor;
            if hi - lo <= tol {
                return done(s, evals);
            }
        }
        done(s, evals)
    }

    /// The force per unit mass, for the integrators: g(x) = F(x) / `mass_kg`.
    ///
    /// # Errors
    /// [`ModelError::Invalid`] naming `mass_kg` when it is not finite and > 0.
    pub fn per_unit_mass(&self, mass_kg: f64) -> Result<PerUnitMass, ModelError> {
        positive("mass_kg", mass_kg, "a finite number > 0 kg")?;
        Ok(PerUnitMass {
            tendons: *self,
            mass_kg,
        })
    }
}

/// A tendon model's restoring force divided by a mass: the [`RestoringForce`] the integrators take.
///
/// ```
/// use tlp_surge::eom::RestoringForce;
/// use tlp_surge::model::TendonModel;
/// use tlp_surge::case::Case;
/// let case = Case::from_toml_str(
///     "tendons = 1\npretension_n = 1\ntendon_length_m = 1\nea_n = 1\nhull_mass_kg = 1\n",
/// )
/// .unwrap();
/// let g = case.platform().restoring(TendonModel::Paper).unwrap();
/// assert!((g.restoring(1.0) - 1.5).abs() < 1e-15);  // wn^2 x + eps x^3
/// assert!((g.potential(1.0) - 0.625).abs() < 1e-15); // x^2/2 + eps x^4/4
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerUnitMass {
    tendons: Tendons,
    mass_kg: f64,
}

impl PerUnitMass {
    /// The tendons.
    pub fn tendons(&self) -> &Tendons {
        &self.tendons
    }
    /// The mass [kg] the force is divided by.
    pub fn mass_kg(&self) -> f64 {
        self.mass_kg
    }
}

impl RestoringForce for PerUnitMass {
    #[inline]
    fn restoring(&self, x: f64) -> f64 {
        self.tendons.force(x) / self.mass_kg
    }
    fn tangent(&self, x: f64) -> f64 {
        self.tendons.stiffness(x) / self.mass_kg
    }
    fn potential(&self, x: f64) -> f64 {
        self.tendons.potential(x) / self.mass_kg
    }
}
