//! Tendon models: the horizontal restoring force of n vertical tendons at a surge offset.

use super::ModelError;
use crate::eom::RestoringForce;
use crate::error::positive;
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

/// The restoring force of a platform's tendons under one [`TendonModel`].
///
/// Built by [`crate::model::Platform::tendons`]. Offsets x are in metres, forces in newtons.
///
/// ```
/// use tlp_surge::model::{Case, TendonModel};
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
        Self {
            model,
            n,
            t0,
            l0,
            ea,
            kw,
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
        match self.model {
            TendonModel::SetDown => {
                self.n * (self.ea - self.t0)
                    / (2.0 * self.l0 * self.l0 * (self.kw + self.n * self.ea / self.l0))
            }
            _ => 0.0,
        }
    }

    /// Horizontal restoring force F(x) [N] at surge offset `x` [m], exact for the model.
    pub fn force(&self, x: f64) -> f64 {
        self.at(x).force_n
    }

    /// Tangent stiffness dF/dx [N/m] at `x` [m] (along the set-down equilibrium for SetDown).
    pub fn stiffness(&self, x: f64) -> f64 {
        self.at(x).stiffness_n_m
    }

    /// Tension per tendon T(x) [N] at `x` [m]; T(0) = T0.
    pub fn tension_per_tendon(&self, x: f64) -> f64 {
        self.at(x).tension_n
    }

    /// Set-down s(x) [m] at `x` [m] (positive down; 0 for the constant-heave models).
    pub fn setdown(&self, x: f64) -> f64 {
        self.at(x).setdown_m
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
                let s = self.solve_setdown(x);
                let kw = self.kw;
                let x2 = x * x;
                let h = l0 - s;
                let l = (x2 + h * h).sqrt();
                let e = (x2 - s * (l0 + h)) / (l + l0);
                let t = t0 + ea * e / l0;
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

    /// The vertical-balance residual G(s) and its derivative dG/ds at offset x (see module doc).
    fn residual(&self, x2: f64, s: f64) -> (f64, f64) {
        let (n, t0, l0, ea, kw) = (self.n, self.t0, self.l0, self.ea, self.kw);
        let h = l0 - s;
        let l = (x2 + h * h).sqrt();
        let e = (x2 - s * (l0 + h)) / (l + l0);
        let t = t0 + ea * e / l0;
        let g = kw * s + n * t0 * x2 / (l * (l + h)) - n * ea * e * h / (l0 * l);
        let dg = kw + n * (ea / l0 * h * h / (l * l) + t * x2 / (l * l * l));
        (g, dg)
    }

    /// Solves G(s) = 0 by Newton's method safeguarded by bisection.
    ///
    /// The root is unique (module doc). Returns NaN for non-finite `x`; never panics.
    fn solve_setdown(&self, x: f64) -> f64 {
        if !x.is_finite() {
            return f64::NAN;
        }
        if x == 0.0 {
            return 0.0;
        }
        let l0 = self.l0;
        let x2 = x * x;
        // Bracket: G(l0) = Kw l0 + n T0 > 0 (h -> 0); below, step down until G < 0.
        let mut hi = l0;
        let mut lo = 0.0;
        let mut glo = self.residual(x2, lo).0;
        let mut widen = 0;
        while glo > 0.0 && widen < 200 {
            hi = lo;
            lo = if lo == 0.0 { -l0 } else { 2.0 * lo };
            glo = self.residual(x2, lo).0;
            widen += 1;
        }
        if glo == 0.0 {
            return lo;
        }
        let mut s = (self.setdown_coefficient() * x2).clamp(lo, hi);
        if !(s > lo && s < hi) {
            s = 0.5 * (lo + hi);
        }
        for _ in 0..200 {
            let (g, dg) = self.residual(x2, s);
            if g == 0.0 {
                return s;
            }
            if g < 0.0 {
                lo = s;
            } else {
                hi = s;
            }
            let newton = s - g / dg;
            let next = if dg > 0.0 && newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            let step = (next - s).abs();
            s = next;
            // s is naturally of order x^2 / l0; the absolute floor covers a root at s = 0
            // (EA = T0).
            let tol = 2.0 * f64::EPSILON * s.abs() + 1e-3 * f64::EPSILON * x2 / l0;
            if step <= tol || hi - lo <= tol {
                return s;
            }
        }
        s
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
/// use tlp_surge::model::{Case, TendonModel};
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
