//! The platform: raw specification (case-file keys) and validated model.

use super::tendon::{PerUnitMass, TendonModel, Tendons};
use super::ModelError;
use crate::eom::{Duffing, DuffingParams, SurgeEquation};
use crate::validate::{finite, positive, InvalidParameter};
use serde::{Deserialize, Serialize};

/// Default sea-water density ρ [kg/m³].
pub const DEFAULT_WATER_DENSITY_KG_M3: f64 = 1025.0;
/// Default gravitational acceleration g [m/s²].
pub const DEFAULT_GRAVITY_M_S2: f64 = 9.81;
/// Largest accepted tendon axial stiffness EA [N] (see [`Platform::new`]): results are those of
/// inextensible tendons to 1e-9 from about 1e16 N, and the set-down geometry and the sea
/// simulator's integration overflow above about 1e25 N.
pub const MAX_EA_N: f64 = 1e20;

/// Raw regular-wave forcing, as in a case file's `[wave]` table: F cos(W t) on the hull.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaveSpec {
    /// Wave force amplitude F [N] (eq 3b's Fwave = F cos(W t)).
    pub force_n: f64,
    /// Wave (forcing) frequency W [rad/s, angular]; required when `force_n` != 0 for an equation
    /// of motion, may be supplied later (e.g. by a frequency sweep).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub omega_rad_s: Option<f64>,
}

/// Validated regular-wave forcing F cos(W t).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Wave {
    force_n: f64,
    omega_rad_s: Option<f64>,
}

impl Wave {
    /// Validates a wave.
    ///
    /// ```
    /// use tlp_surge::model::{Wave, WaveSpec};
    /// let w = Wave::new(WaveSpec { force_n: 1e6, omega_rad_s: Some(0.6) }).unwrap();
    /// assert_eq!(w.omega_rad_s(), Some(0.6));
    /// assert!(Wave::new(WaveSpec { force_n: 1e6, omega_rad_s: Some(0.0) }).is_err());
    /// ```
    ///
    /// # Errors
    /// [`ModelError::Invalid`] naming `force_n` when not finite, or `omega_rad_s` when given and
    /// not finite and > 0.
    pub fn new(spec: WaveSpec) -> Result<Self, ModelError> {
        finite("force_n", spec.force_n)?;
        if let Some(w) = spec.omega_rad_s {
            positive("omega_rad_s", w, "a finite number > 0 rad/s")?;
        }
        Ok(Self {
            force_n: spec.force_n,
            omega_rad_s: spec.omega_rad_s,
        })
    }
    /// Force amplitude F [N].
    pub fn force_n(&self) -> f64 {
        self.force_n
    }
    /// Frequency W [rad/s], when given.
    pub fn omega_rad_s(&self) -> Option<f64> {
        self.omega_rad_s
    }
}

/// Raw platform description in SI units, as in a case file (units in the key names).
///
/// Validate with [`Platform::new`]. `Default` gives zeros and `None`s, convenient for struct-update
/// syntax; the zeros are rejected by validation, so every required key must be set.
///
/// Required: `tendons`, `pretension_n`, `tendon_length_m`, `hull_mass_kg`, and the axial stiffness
/// as exactly one of `ea_n` or (`tendon_area_m2` and `youngs_modulus_pa`). Optional (default):
/// `added_mass_kg` (0, as in the paper), `waterplane_area_m2` (none; needed by
/// [`TendonModel::SetDown`]), `water_density_kg_m3` (1025), `gravity_m_s2` (9.81), at most one of
/// `damping_ratio` / `damping_n_s_m` (0), `wave` (none: free vibration).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlatformSpec {
    /// Number of tendons n [-], an integer >= 1.
    pub tendons: i64,
    /// Pretension per tendon T0 [N] at rest (the force on the hull, i.e. the fairlead tension).
    pub pretension_n: f64,
    /// Stretched tendon length l0 [m] at rest (fairlead to anchor, vertical).
    pub tendon_length_m: f64,
    /// Axial stiffness per tendon EA [N]; exclusive with `tendon_area_m2` / `youngs_modulus_pa`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ea_n: Option<f64>,
    /// Tendon cross-section area At [m²]; with `youngs_modulus_pa`, EA = At E.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tendon_area_m2: Option<f64>,
    /// Tendon Young's modulus E [Pa]; with `tendon_area_m2`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus_pa: Option<f64>,
    /// Structural mass of everything that floats (hull, tower, turbine) [kg].
    pub hull_mass_kg: f64,
    /// Surge added mass [kg]; default 0, as in the paper.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub added_mass_kg: Option<f64>,
    /// Waterplane area Awp [m²]; required for the set-down model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub waterplane_area_m2: Option<f64>,
    /// Water density ρ [kg/m³]; default 1025.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub water_density_kg_m3: Option<f64>,
    /// Gravitational acceleration g [m/s²]; default 9.81.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity_m_s2: Option<f64>,
    /// Surge damping ratio ζ [-], in [0, 1); exclusive with `damping_n_s_m`; default 0.
    /// Convention: the fraction of the critical damping 2 √(k1 M) with k1 = n T0 / l0 and
    /// M = `hull_mass_kg` + `added_mass_kg` of this table, so c = 2 ζ √(k1 M). `sea` takes its
    /// added mass from the `[hydro]` columns instead, so the damping ratio of the surge mode it
    /// integrates is lower; it prints that as `effective_damping_ratio_surge`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    /// Linear surge damping coefficient c [N s/m], below critical; exclusive with
    /// `damping_ratio`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping_n_s_m: Option<f64>,
    /// Regular-wave forcing; none for free vibration.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wave: Option<WaveSpec>,
}

/// A validated TLP in SI units.
///
/// The mass used for the dynamics is [`Platform::mass_kg`] = hull + added mass (Mst of eq 3b).
///
/// ```
/// use tlp_surge::model::{Platform, PlatformSpec};
/// let p = Platform::new(PlatformSpec {
///     tendons: 8,
///     pretension_n: 3.833338e6,
///     tendon_length_m: 152.11,
///     ea_n: Some(1.5e9),
///     hull_mass_kg: 9.358e6,
///     ..Default::default()
/// })
/// .unwrap();
/// assert!((p.linear_stiffness_n_m() - 8.0 * 3.833338e6 / 152.11).abs() < 1e-6);
/// assert!((p.natural_period_s() - 42.8).abs() < 0.1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Platform {
    spec: PlatformSpec,
    n: u32,
    t0: f64,
    l0: f64,
    ea: f64,
    hull_mass: f64,
    added_mass: f64,
    awp: Option<f64>,
    rho: f64,
    g: f64,
    zeta: f64,
    wave: Option<Wave>,
}

fn optional_positive(
    name: &'static str,
    value: Option<f64>,
    expected: &'static str,
) -> Result<Option<f64>, InvalidParameter> {
    value.map(|v| positive(name, v, expected)).transpose()
}

fn non_negative(
    name: &'static str,
    value: f64,
    expected: &'static str,
) -> Result<f64, InvalidParameter> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(InvalidParameter::new(name, value, expected))
    }
}

impl Platform {
    /// Validates a specification.
    ///
    /// # Errors
    /// - [`ModelError::Invalid`] naming the key, its value and the valid range, when `tendons` is
    ///   not an integer >= 1 (at most 10⁶), a length, force, mass, area, modulus, density or
    ///   gravity is not finite and > 0, `added_mass_kg` or `damping_n_s_m` is negative or not
    ///   finite, `damping_ratio` is outside [0, 1), `damping_n_s_m` is not below critical, or a
    ///   wave value is invalid (see [`Wave::new`]), or EA is above [`MAX_EA_N`].
    /// - [`ModelError::Conflict`] when `ea_n` is given together with `tendon_area_m2` or
    ///   `youngs_modulus_pa`, or both damping keys are given.
    /// - [`ModelError::Missing`] when no axial stiffness is given, or only one of
    ///   `tendon_area_m2` / `youngs_modulus_pa`.
    pub fn new(spec: PlatformSpec) -> Result<Platform, ModelError> {
        if !(1..=1_000_000).contains(&spec.tendons) {
            return Err(InvalidParameter::new(
                "tendons",
                spec.tendons as f64,
                "an integer from 1 to 1000000 (number of tendons)",
            )
            .into());
        }
        let n = spec.tendons as u32;
        let t0 = positive("pretension_n", spec.pretension_n, "a finite number > 0 N")?;
        let l0 = positive(
            "tendon_length_m",
            spec.tendon_length_m,
            "a finite number > 0 m",
        )?;
        let ea = match (spec.ea_n, spec.tendon_area_m2, spec.youngs_modulus_pa) {
            (Some(_), Some(_), _) => {
                return Err(ModelError::Conflict {
                    first: "ea_n",
                    second: "tendon_area_m2",
                    hint: "give either `ea_n` or both `tendon_area_m2` and `youngs_modulus_pa`",
                })
            }
            (Some(_), None, Some(_)) => {
                return Err(ModelError::Conflict {
                    first: "ea_n",
                    second: "youngs_modulus_pa",
                    hint: "give either `ea_n` or both `tendon_area_m2` and `youngs_modulus_pa`",
                })
            }
            (Some(ea), None, None) => positive("ea_n", ea, "a finite number > 0 N")?,
            (None, Some(a), Some(e)) => {
                let a = positive("tendon_area_m2", a, "a finite number > 0 m²")?;
                let e = positive("youngs_modulus_pa", e, "a finite number > 0 Pa")?;
                positive(
                    "ea_n",
                    a * e,
                    "a finite number > 0 N (tendon_area_m2 × youngs_modulus_pa)",
                )?
            }
            (None, Some(_), None) => {
                return Err(ModelError::Missing {
                    key: "youngs_modulus_pa",
                    hint: "`tendon_area_m2` needs `youngs_modulus_pa` (EA = At E); or give `ea_n`",
                })
            }
            (None, None, Some(_)) => {
                return Err(ModelError::Missing {
                    key: "tendon_area_m2",
                    hint: "`youngs_modulus_pa` needs `tendon_area_m2` (EA = At E); or give `ea_n`",
                })
            }
            (None, None, None) => {
                return Err(ModelError::Missing {
                    key: "ea_n",
                    hint: "give the tendon axial stiffness as `ea_n` [N], or both \
                           `tendon_area_m2` [m²] and `youngs_modulus_pa` [Pa]",
                })
            }
        };
        if ea > MAX_EA_N {
            return Err(InvalidParameter::new(
                "ea_n",
                ea,
                "a finite number in (0, 1e20] N (EA = tendon_area_m2 × youngs_modulus_pa when \
                 those are given): steel tendons have 1e9-1e11 N, tendons stiffer than 1e16 N \
                 are inextensible to 1e-9 in every result, and above 1e20 N the set-down \
                 geometry and the time integration overflow",
            )
            .into());
        }
        let hull_mass = positive("hull_mass_kg", spec.hull_mass_kg, "a finite number > 0 kg")?;
        let added_mass = non_negative(
            "added_mass_kg",
            spec.added_mass_kg.unwrap_or(0.0),
            "a finite number >= 0 kg",
        )?;
        let awp = optional_positive(
            "waterplane_area_m2",
            spec.waterplane_area_m2,
            "a finite number > 0 m²",
        )?;
        let rho = optional_positive(
            "water_density_kg_m3",
            spec.water_density_kg_m3,
            "a finite number > 0 kg/m³",
        )?
        .unwrap_or(DEFAULT_WATER_DENSITY_KG_M3);
        let g = optional_positive(
            "gravity_m_s2",
            spec.gravity_m_s2,
            "a finite number > 0 m/s²",
        )?
        .unwrap_or(DEFAULT_GRAVITY_M_S2);
        let mass = hull_mass + added_mass;
        let critical = 2.0 * (f64::from(n) * t0 / l0 * mass).sqrt();
        let zeta = match (spec.damping_ratio, spec.damping_n_s_m) {
            (Some(_), Some(_)) => {
                return Err(ModelError::Conflict {
                    first: "damping_ratio",
                    second: "damping_n_s_m",
                    hint: "give at most one of `damping_ratio` and `damping_n_s_m`",
                })
            }
            (Some(z), None) => {
                if !(z.is_finite() && (0.0..1.0).contains(&z)) {
                    return Err(InvalidParameter::new(
                        "damping_ratio",
                        z,
                        "in [0, 1) (fraction of critical damping)",
                    )
                    .into());
                }
                z
            }
            (None, Some(c)) => {
                let c = non_negative("damping_n_s_m", c, "a finite number >= 0 N s/m")?;
                let z = c / critical;
                if z >= 1.0 || z.is_nan() {
                    return Err(InvalidParameter::new(
                        "damping_n_s_m",
                        c,
                        "below critical damping 2 √(k1 M) N s/m (k1 = n T0 / l0, M = hull + added mass)",
                    )
                    .into());
                }
                z
            }
            (None, None) => 0.0,
        };
        let wave = spec.wave.map(Wave::new).transpose()?;
        let platform = Platform {
            spec,
            n,
            t0,
            l0,
            ea,
            hull_mass,
            added_mass,
            awp,
            rho,
            g,
            zeta,
            wave,
        };
        platform.check_computable()?;
        Ok(platform)
    }

    /// Refuses a platform whose derived quantities (k1, k3, wn, eps, the natural period, the
    /// waterplane stiffness, the set-down coefficient, the forcing per unit mass) are not finite,
    /// non-zero f64 numbers in some tendon model, although every key is finite on its own
    /// (`tendon_length_m = 1e-308`, `water_density_kg_m3 = 1e308`). The error names the key
    /// farthest from 1 in orders of magnitude, the likely cause.
    fn check_computable(&self) -> Result<(), ModelError> {
        let mut ok = true;
        for model in TendonModel::ALL {
            let Ok(t) = self.tendons(model) else {
                continue;
            };
            let (k1, k3) = t.cubic();
            let m = self.mass_kg();
            let wn = (k1 / m).sqrt();
            let eps = k3 / m;
            let rate_ok = crate::validate::rate("wn", wn).is_ok();
            let kw_ok = model != TendonModel::SetDown
                || self.waterplane_stiffness_n_m().is_some_and(f64::is_finite);
            ok &= k1.is_finite()
                && k1 > 0.0
                && k3.is_finite()
                && eps.is_finite()
                && rate_ok
                && self.natural_period_s().is_finite()
                && t.setdown_coefficient().is_finite()
                && t.at(0.0).tension_n.is_finite()
                && kw_ok;
        }
        if let Some(w) = self.wave {
            ok &= (w.force_n / self.mass_kg()).is_finite();
        }
        ok &= self.displaced_volume_m3().is_finite() && self.damping_n_s_m().is_finite();
        if ok {
            return Ok(());
        }
        let s = &self.spec;
        let mut keys: Vec<(&'static str, f64)> = vec![
            ("pretension_n", s.pretension_n),
            ("tendon_length_m", s.tendon_length_m),
            ("hull_mass_kg", s.hull_mass_kg),
            ("tendons", s.tendons as f64),
        ];
        let optional = [
            ("ea_n", s.ea_n),
            ("tendon_area_m2", s.tendon_area_m2),
            ("youngs_modulus_pa", s.youngs_modulus_pa),
            ("added_mass_kg", s.added_mass_kg),
            ("waterplane_area_m2", s.waterplane_area_m2),
            ("water_density_kg_m3", s.water_density_kg_m3),
            ("gravity_m_s2", s.gravity_m_s2),
            ("damping_n_s_m", s.damping_n_s_m),
            ("force_n", s.wave.as_ref().map(|w| w.force_n)),
        ];
        keys.extend(optional.iter().filter_map(|(k, v)| v.map(|v| (*k, v))));
        let (key, value) = crate::validate::most_extreme(&keys);
        Err(InvalidParameter::new(
            key,
            value,
            "a value with which the platform's stiffnesses, natural frequency and eps are finite, \
             non-zero f64 numbers (with the case's other values they overflow or underflow)",
        )
        .into())
    }

    /// The specification this platform was built from.
    pub fn spec(&self) -> &PlatformSpec {
        &self.spec
    }
    /// Number of tendons n [-].
    pub fn tendon_count(&self) -> u32 {
        self.n
    }
    /// Pretension per tendon T0 [N].
    pub fn pretension_n(&self) -> f64 {
        self.t0
    }
    /// Stretched tendon length at rest l0 [m].
    pub fn tendon_length_m(&self) -> f64 {
        self.l0
    }
    /// Axial stiffness per tendon EA [N] (given, or At E).
    pub fn ea_n(&self) -> f64 {
        self.ea
    }
    /// Axial stiffness of all tendons kt = n EA / l0 [N/m] (heave stiffness of the tendons).
    pub fn axial_stiffness_n_m(&self) -> f64 {
        f64::from(self.n) * self.ea / self.l0
    }
    /// Structural mass [kg].
    pub fn hull_mass_kg(&self) -> f64 {
        self.hull_mass
    }
    /// Surge added mass [kg].
    pub fn added_mass_kg(&self) -> f64 {
        self.added_mass
    }
    /// Mass used for the dynamics Mst = hull + added mass [kg].
    pub fn mass_kg(&self) -> f64 {
        self.hull_mass + self.added_mass
    }
    /// Waterplane area Awp [m²], when given.
    pub fn waterplane_area_m2(&self) -> Option<f64> {
        self.awp
    }
    /// Water density ρ [kg/m³].
    pub fn water_density_kg_m3(&self) -> f64 {
        self.rho
    }
    /// Gravitational acceleration g [m/s²].
    pub fn gravity_m_s2(&self) -> f64 {
        self.g
    }
    /// Waterplane (hydrostatic heave) stiffness Kw = ρ g Awp [N/m], when Awp is given.
    pub fn waterplane_stiffness_n_m(&self) -> Option<f64> {
        self.awp.map(|a| self.rho * self.g * a)
    }
    /// Displaced volume at rest V [m³] implied by the vertical balance ρ g V = M g + n T0, with
    /// M the hull (structural) mass.
    pub fn displaced_volume_m3(&self) -> f64 {
        (self.hull_mass * self.g + f64::from(self.n) * self.t0) / (self.rho * self.g)
    }
    /// Linear surge stiffness k1 = n T0 / l0 [N/m], the same in every tendon model (eq 3e).
    pub fn linear_stiffness_n_m(&self) -> f64 {
        f64::from(self.n) * self.t0 / self.l0
    }
    /// Linear surge natural frequency wn = √(k1 / Mst) [rad/s] (eq 4).
    pub fn natural_frequency_rad_s(&self) -> f64 {
        (self.linear_stiffness_n_m() / self.mass_kg()).sqrt()
    }
    /// Linear surge natural period 2π / wn [s].
    pub fn natural_period_s(&self) -> f64 {
        std::f64::consts::TAU / self.natural_frequency_rad_s()
    }
    /// Damping ratio ζ [-] (given, or c / (2 √(k1 Mst))).
    pub fn damping_ratio(&self) -> f64 {
        self.zeta
    }
    /// Damping coefficient c = 2 ζ √(k1 Mst) [N s/m].
    pub fn damping_n_s_m(&self) -> f64 {
        2.0 * self.zeta * (self.linear_stiffness_n_m() * self.mass_kg()).sqrt()
    }
    /// The wave forcing, when given.
    pub fn wave(&self) -> Option<&Wave> {
        self.wave.as_ref()
    }
    /// The same platform with another wave forcing (`None`: free vibration).
    pub fn with_wave(mut self, wave: Option<Wave>) -> Self {
        self.wave = wave;
        self.spec.wave = wave.map(|w| WaveSpec {
            force_n: w.force_n,
            omega_rad_s: w.omega_rad_s,
        });
        self
    }

    /// The tendons' restoring force under `model`.
    ///
    /// # Errors
    /// [`ModelError::MissingWaterplane`] for [`TendonModel::SetDown`] without
    /// `waterplane_area_m2`.
    pub fn tendons(&self, model: TendonModel) -> Result<Tendons, ModelError> {
        let kw = match model {
            TendonModel::SetDown => self
                .waterplane_stiffness_n_m()
                .ok_or(ModelError::MissingWaterplane)?,
            _ => f64::INFINITY,
        };
        Ok(Tendons::from_validated(
            model,
            f64::from(self.n),
            self.t0,
            self.l0,
            self.ea,
            kw,
        ))
    }

    /// The restoring force of `model` per unit mass Mst, for the integrators.
    ///
    /// # Errors
    /// As [`Platform::tendons`].
    pub fn restoring(&self, model: TendonModel) -> Result<PerUnitMass, ModelError> {
        self.tendons(model)?.per_unit_mass(self.mass_kg())
    }

    fn forcing(&self) -> Result<(f64, f64), ModelError> {
        match self.wave {
            None => Ok((0.0, 0.0)),
            Some(w) => match w.omega_rad_s {
                Some(om) => Ok((w.force_n / self.mass_kg(), om)),
                None if w.force_n == 0.0 => Ok((0.0, 0.0)),
                None => Err(ModelError::MissingWaveFrequency { force_n: w.force_n }),
            },
        }
    }

    /// The paper's normalised Duffing equation (eq 4) of `model`'s cubic expansion:
    /// wn = √(k1/Mst), eps = k3/Mst, ζ, f = F/Mst, W.
    ///
    /// ```
    /// use tlp_surge::model::TendonModel;
    /// use tlp_surge::case::Case;
    /// let case = Case::from_toml_str(
    ///     "tendons = 1\npretension_n = 1\ntendon_length_m = 1\nea_n = 1\nhull_mass_kg = 1\n\
    ///      [wave]\nforce_n = 1\nomega_rad_s = 2\n",
    /// )
    /// .unwrap();
    /// let d = case.platform().duffing(TendonModel::Paper).unwrap();
    /// assert_eq!((d.wn(), d.eps(), d.force(), d.omega()), (1.0, 0.5, 1.0, 2.0));
    /// ```
    ///
    /// # Errors
    /// As [`Platform::tendons`]; [`ModelError::MissingWaveFrequency`] when the wave has a
    /// non-zero force but no frequency.
    pub fn duffing(&self, model: TendonModel) -> Result<Duffing, ModelError> {
        let (k1, k3) = self.tendons(model)?.cubic();
        let m = self.mass_kg();
        let (f, w) = self.forcing()?;
        Ok(Duffing::new(DuffingParams {
            wn: (k1 / m).sqrt(),
            eps: k3 / m,
            zeta: self.zeta,
            force: f,
            omega: w,
        })?)
    }

    /// The equation of motion with `model`'s exact restoring force:
    /// x'' + (c/Mst) x' + F(x)/Mst = (F/Mst) cos(W t).
    ///
    /// # Errors
    /// As [`Platform::duffing`].
    pub fn equation(&self, model: TendonModel) -> Result<SurgeEquation<PerUnitMass>, ModelError> {
        let g = self.restoring(model)?;
        let (f, w) = self.forcing()?;
        let c = 2.0 * self.zeta * self.natural_frequency_rad_s();
        Ok(SurgeEquation::new(g, c, f, w)?)
    }
}
