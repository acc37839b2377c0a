//! The planar TLP: a rigid body in the x-z plane with surge x, heave z and pitch θ, elastic
//! tendons with exact geometry, strip-theory hydrodynamics on the hull members, hydrostatics,
//! gravity and a wind thrust at hub height.
//!
//! # Coordinates and sign conventions
//!
//! x forward (down-wave: waves travel towards +x), z up, origin on the hull axis at the
//! still-water level. θ is positive about +y (right-handed): a point at +x moves down, a point
//! above the origin moves towards +x. A body-frame point p = (p_x, p_y, p_z) is at
//! (x + p_x cos θ + p_z sin θ, p_y, z − p_x sin θ + p_z cos θ). Generalised forces are
//! (F_x [N], F_z [N], M_y [N m]) with M_y = r_z F_x − r_x F_z about the reference point.
//!
//! # Equations
//!
//! (M(θ) + A) q̈ = Q_g(q) + Q_b(q) + Σ Q_tendon(q) + Q_wind(q) + Q_waves(t, q̇) − B q̇ + Q_c(θ̇)
//!
//! - M(θ) the rigid-body mass matrix about the origin ([`body::Body::mass_matrix`]), Q_c the
//!   centripetal term m θ̇² (r_x, r_z, 0) of an off-origin CG (exact rigid-body kinematics);
//! - A the strip-theory added-mass matrix at rest ([`members::added_mass`]);
//! - Q_g = (0, −m g, m g r_x) gravity at the displaced CG; Q_b the buoyancy of the members cut by
//!   the still-water plane at the displaced position ([`hydrostatics`]); at rest their
//!   linearisation is K33 = ρ g A_wp, K35 = −ρ g Σ A x, K55 = ρ g (I_wp + V z_B) − m g z_G;
//! - tendons ([`tendon`]): massless straight springs T = EA/L0 (l − L0), zero when l ≤ L0
//!   (slack); set-down is geometry;
//! - waves ([`members`]): linear Airy kinematics at the strips' rest positions up to the
//!   still-water level (no Wheeler stretching, no second-order terms), Froude-Krylov + Ca
//!   inertia on the normal components, the dynamic pressure on submerged member ends,
//!   relative-velocity drag with current, optional MacCamy-Fuchs inertia on vertical columns;
//! - wind: a constant thrust at the displaced hub (horizontal), optional linear aerodynamic
//!   damping on the hub's horizontal velocity;
//! - B: the aerodynamic damping plus any stated linear damping.
//!
//! With potential flow ([`potential`]: `[hydro] potential_flow`, WAMIT-format files) the
//! members with `potential_flow = true` take their inertia from the files: A is then the strips'
//! of the other members plus A(∞), the wave force adds X(ω), the frequency domain adds
//! A(ω) − A(∞) and B(ω), and the time domain is the Cummins equation with the radiation memory
//! as a state-space fit of the retardation kernel ([`potential::retardation`]).
//!
//! Statics ([`statics`]): Newton's method on the exact nonlinear restoring; K is its Jacobian
//! (tendons analytic, the rest by central differences). Modes ([`modes`]) of (M + A, K) at the
//! equilibrium. Frequency domain ([`rao`]): [−ω² (M + A) + iω B + K] ξ = X a, drag linearised
//! stochastically (Borgman) for a sea state or a stated linear damping.
//!
//! # Simplifications (also in every command's `warnings`)
//!
//! - unidirectional long-crested waves along +x (the regression deck's spreading is dropped);
//! - linear Airy kinematics at the undisplaced strip positions, to the still-water level;
//! - rigid body; massless, straight, weightless tendons (no tendon dynamics, no wet weight);
//! - added mass constant (frequency independent, from Ca) and at the rest geometry; no
//!   radiation damping (strip theory has none); no end-cap added mass;
//! - every submerged member end is a free end cap (joined members are not detected);
//! - mean current: drag on the resting members (uniform current along x, not included in the
//!   stochastic drag linearisation);
//! - wind: constant thrust (no turbulence; `thrust per m/s` would need a wind record);
//! - drift: a `[drift]` table gives the mean and Newman's slow drift in surge; without one,
//!   the mean drift of the vertical surface-piercing columns from the MacCamy-Fuchs far-field
//!   formula ([`drift`]: fixed body, columns not interacting, finite draft by the energy-flux
//!   share), unless `[hydro] mean_drift = "none"`.
//! - potential flow: see [`potential`] (linear interpolation in ω, the extrapolation rules, the
//!   `.hst` reported but not used, heading 0 only) and [`potential::retardation`] (the fit).
//!
//! Case-file keys: `[body]` (or `[[body.parts]]`), `[[hydro.members]]`, `[[tendon]]`,
//! `[wind] hub_height_m` (see [`case`] and `cases/README.md`).

// 3×3 matrices are indexed as in the formulas they implement; `!(x > 0.0)` rejects NaN on purpose.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

pub mod body;
pub mod case;
pub mod drift;
pub mod hydrostatics;
pub mod linalg;
pub mod members;
pub mod modes;
pub mod potential;
pub mod radiation;
pub mod rao;
pub mod sea;
pub mod statics;
pub mod tendon;

use crate::sea::{Airy, DriftTable};
use body::Body;
use linalg::Mat3;
use members::{EndCap, Member, Strip, Wind};
use potential::{PotentialError, PotentialFlow};
use std::sync::Arc;
use tendon::Tendon;
use thiserror::Error;

pub use case::PlanarCase;
pub use statics::Equilibrium;

/// The modelling simplifications, as reported in the commands' `warnings`.
pub const WARNINGS: [&str; 7] = [
    "planar model: unidirectional long-crested waves along +x (no spreading, no sway/roll/yaw)",
    "linear Airy kinematics at the undisplaced strip positions, to the still-water level (no \
     Wheeler stretching, no second-order wave forces but the mean drift)",
    "rigid body; tendons are massless straight springs T = EA/L0 (l - L0), slack in compression \
     (no tendon dynamics or wet weight)",
    "added mass from Ca on the strips, constant and at the rest geometry; no end-cap added \
     mass; radiation damping only as [hydro] radiation_damping = \"haskind\" (a modal estimate \
     from the excitation) or additional_linear_damping give it",
    "every submerged member end carries the dynamic pressure as a free end cap",
    "current: mean drag on the resting members only (not in the stochastic drag linearisation)",
    "wind: constant thrust at hub height (no turbulence), optional linear aerodynamic damping",
];

/// Where a planar model's surge drift force comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriftSource {
    /// No drift force.
    None,
    /// The case's `[drift]` table: the mean and Newman's slow drift.
    Table,
    /// The mean only, from the MacCamy-Fuchs far-field formula ([`drift`]).
    FarField,
}

impl DriftSource {
    /// The name written in the JSON documents (`"none"`, `"table"`, `"maccamy-fuchs-far-field"`).
    pub fn name(self) -> &'static str {
        match self {
            DriftSource::None => "none",
            DriftSource::Table => "table",
            DriftSource::FarField => "maccamy-fuchs-far-field",
        }
    }
}

/// The strip-theory added-mass warning ([`WARNINGS`] item 3) as it reads for a model with
/// potential flow.
const POTENTIAL_ADDED_MASS: &str = "added mass: A(omega) and radiation damping B(omega) of the \
    potential_flow members from the files; the other members' from Ca on the strips, constant \
    and at the rest geometry";

/// Errors of the planar model; every message names the case-file key.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum PlanarError {
    /// A value outside its range.
    #[error("invalid {key} = {value}: must be {expected}")]
    Invalid {
        /// The key, with its table and entry.
        key: String,
        /// The value.
        value: f64,
        /// The valid range.
        expected: String,
    },
    /// Keys that exclude each other.
    #[error("{0}")]
    Conflict(String),
    /// A missing key.
    #[error("missing {0}")]
    Missing(String),
    /// A table of the wrong shape (unknown key, wrong type).
    #[error("{0}")]
    Table(String),
    /// No equilibrium or no valid linearisation.
    #[error("{0}")]
    NoEquilibrium(String),
    /// The potential-flow files.
    #[error("{0}")]
    Potential(#[from] PotentialError),
}

impl PlanarError {
    /// An [`PlanarError::Invalid`].
    pub fn invalid(key: &str, value: f64, expected: &str) -> Self {
        PlanarError::Invalid {
            key: key.to_string(),
            value,
            expected: expected.to_string(),
        }
    }
}

/// A validated planar TLP model with its environment.
#[derive(Debug, Clone, PartialEq)]
pub struct Planar {
    body: Body,
    tendons: Vec<Tendon>,
    members: Vec<Member>,
    strips: Vec<Strip>,
    caps: Vec<EndCap>,
    rho: f64,
    g: f64,
    airy: Airy,
    current_m_s: f64,
    wind: Wind,
    drift: Option<DriftTable>,
    drift_source: DriftSource,
    damping: Mat3,
    radiation: Vec<radiation::ModalRadiation>,
    radiation_matrix: Mat3,
    potential: Option<Arc<PotentialFlow>>,
}

impl Planar {
    /// Builds the model from validated parts.
    ///
    /// # Errors
    /// [`PlanarError::Missing`] without tendons or members; [`PlanarError::Invalid`] naming
    /// `[body] mass_kg` when the weight is not below the buoyancy at rest (no pretension).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        body: Body,
        tendons: Vec<Tendon>,
        members: Vec<Member>,
        rho: f64,
        g: f64,
        airy: Airy,
        current_m_s: f64,
        wind: Wind,
        drift: Option<DriftTable>,
    ) -> Result<Planar, PlanarError> {
        if tendons.is_empty() {
            return Err(PlanarError::Missing(
                "`[[tendon]]`: at least one tendon".into(),
            ));
        }
        if members.is_empty() {
            return Err(PlanarError::Missing(
                "`[[hydro.members]]`: at least one hull member".into(),
            ));
        }
        let (strips, caps) = members::discretise(&members);
        let w = hydrostatics::waterplane(&members);
        let buoyancy = rho * g * w.volume_m3;
        let weight = body.mass_kg * g;
        if !(weight < buoyancy) {
            return Err(PlanarError::invalid(
                "[body] mass_kg",
                body.mass_kg,
                &format!(
                    "below the displaced mass rho V = {} kg (the weight exceeds the buoyancy: \
                     no pretension)",
                    rho * w.volume_m3
                ),
            ));
        }
        let p = Planar {
            body,
            tendons,
            members,
            strips,
            caps,
            rho,
            g,
            airy,
            current_m_s,
            wind,
            drift_source: if drift.is_some() {
                DriftSource::Table
            } else {
                DriftSource::None
            },
            drift,
            damping: [[0.0; 3]; 3],
            radiation: Vec::new(),
            radiation_matrix: [[0.0; 3]; 3],
            potential: None,
        };
        Ok(p)
    }

    /// The model with an added linear damping matrix B [N s/m, N s, N m s] (symmetric).
    pub fn with_linear_damping(mut self, b: Mat3) -> Self {
        self.damping = b;
        self
    }
    /// The stated linear damping matrix (without the aerodynamic damping): the case's
    /// `additional_linear_damping` plus, with `radiation_damping = "haskind"`, the modal
    /// radiation damping of [`radiation`].
    pub fn linear_damping(&self) -> &Mat3 {
        &self.damping
    }

    /// The model with the modal Haskind radiation damping ([`radiation::modal_damping`]) added
    /// to its linear damping.
    ///
    /// # Errors
    /// As [`radiation::modal_damping`].
    pub fn with_radiation_damping(mut self) -> Result<Self, PlanarError> {
        let (b, info) = radiation::modal_damping(&self)?;
        self.damping = linalg::add(&self.damping, &b);
        self.radiation = info;
        self.radiation_matrix = b;
        Ok(self)
    }

    /// The model with potential-flow hydrodynamics for its members with `potential_flow =
    /// true` ([`potential`]).
    ///
    /// # Errors
    /// [`PlanarError::Conflict`] when no member has `potential_flow = true`.
    pub fn with_potential_flow(mut self, pf: PotentialFlow) -> Result<Self, PlanarError> {
        if !self.members.iter().any(|m| m.potential_flow) {
            return Err(PlanarError::Conflict(
                "[hydro] potential_flow names files but no [[hydro.members]] entry has \
                 potential_flow = true (say which members the files describe)"
                    .into(),
            ));
        }
        self.potential = Some(Arc::new(pf));
        Ok(self)
    }

    /// The potential-flow data, when the case names it.
    pub fn potential(&self) -> Option<&PotentialFlow> {
        self.potential.as_deref()
    }

    /// Each mode's radiation damping ratio (empty without `radiation_damping = "haskind"`).
    pub fn radiation(&self) -> &[radiation::ModalRadiation] {
        &self.radiation
    }
    /// The body.
    pub fn body(&self) -> &Body {
        &self.body
    }
    /// The tendon groups.
    pub fn tendons(&self) -> &[Tendon] {
        &self.tendons
    }
    /// The members.
    pub fn members(&self) -> &[Member] {
        &self.members
    }
    /// The strips at rest.
    pub fn strips(&self) -> &[Strip] {
        &self.strips
    }
    /// The submerged end caps at rest.
    pub fn caps(&self) -> &[EndCap] {
        &self.caps
    }
    /// Water density [kg/m³].
    pub fn rho(&self) -> f64 {
        self.rho
    }
    /// Gravity [m/s²].
    pub fn gravity(&self) -> f64 {
        self.g
    }
    /// Airy kinematics for the water depth.
    pub fn airy(&self) -> &Airy {
        &self.airy
    }
    /// Current [m/s].
    pub fn current_m_s(&self) -> f64 {
        self.current_m_s
    }
    /// The wind.
    pub fn wind(&self) -> &Wind {
        &self.wind
    }
    /// The drift coefficients T(ω) [N/m²] the mean drift is computed from, if any: the case's
    /// `[drift]` table or the far-field estimate of [`Planar::with_far_field_drift`].
    pub fn drift(&self) -> Option<&DriftTable> {
        self.drift.as_ref()
    }
    /// The `[drift]` table that also gives the slow drift (Newman), if the case has one.
    pub fn slow_drift(&self) -> Option<&DriftTable> {
        match self.drift_source {
            DriftSource::Table => self.drift.as_ref(),
            _ => None,
        }
    }
    /// Where the drift coefficients come from.
    pub fn drift_source(&self) -> DriftSource {
        self.drift_source
    }
    /// The model with the mean drift of its columns from the MacCamy-Fuchs far-field formula
    /// ([`drift::far_field_table`]) when it has no drift table and at least one column.
    ///
    /// # Errors
    /// As [`drift::far_field_table`].
    pub fn with_far_field_drift(mut self) -> Result<Self, PlanarError> {
        if self.drift.is_none() {
            if let Some(t) = drift::far_field_table(&self.members, &self.airy, self.rho, self.g)? {
                self.drift = Some(t);
                self.drift_source = DriftSource::FarField;
            }
        }
        Ok(self)
    }
    /// The modelling simplifications ([`WARNINGS`], the added-mass item as it reads with
    /// potential flow, then the potential-flow data's own) and the drift's source.
    pub fn warnings(&self) -> Vec<String> {
        let mut w: Vec<String> = WARNINGS.iter().map(|s| s.to_string()).collect();
        if let Some(pf) = self.potential() {
            w[3] = POTENTIAL_ADDED_MASS.to_string();
            w.extend(pf.warnings());
        }
        w.push(match self.drift_source {
            DriftSource::Table => "drift: the case's [drift] table, mean and slow drift \
                                   (Newman's approximation)"
                .to_string(),
            DriftSource::FarField => format!(
                "mean drift only, estimated for the column(s) {} from the MacCamy-Fuchs \
                 far-field formula (fixed body, no column interaction, a column of finite draft \
                 given the share of the wave energy flux above its keel; no slow drift: give a \
                 [drift] table from a potential-flow code for that)",
                drift::drift_columns(&self.members)
                    .iter()
                    .map(|m| m.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            DriftSource::None => "mean drift: none (no [drift] table, and [hydro] mean_drift = \
                                  \"none\" or no vertical surface-piercing column)"
                .to_string(),
        });
        w
    }
    /// Waterplane and displacement at rest.
    pub fn waterplane(&self) -> hydrostatics::Waterplane {
        hydrostatics::waterplane(&self.members)
    }
    /// The added-mass matrix of the time domain and of the linearisation: the strips' (of the
    /// members without potential flow) plus, with potential flow, A(∞) (the Cummins mass; the
    /// frequency domain adds A(ω) − A(∞)).
    pub fn added_mass(&self) -> Mat3 {
        let a = members::added_mass(&self.strips, self.rho);
        match &self.potential {
            Some(pf) => linalg::add(&a, pf.added_mass_infinite()),
            None => a,
        }
    }

    /// The full added mass at ω [rad/s]: the strips' plus, with potential flow, A(ω).
    pub fn added_mass_at(&self, omega: f64) -> Mat3 {
        let a = members::added_mass(&self.strips, self.rho);
        match &self.potential {
            Some(pf) => linalg::add(&a, &pf.added_mass(omega)),
            None => a,
        }
    }

    /// The radiation damping at ω [rad/s]: B(ω) from the potential-flow files, the modal
    /// Haskind matrix (constant) with `radiation_damping = "haskind"`, zero otherwise.
    pub fn radiation_damping_at(&self, omega: f64) -> Mat3 {
        match &self.potential {
            Some(pf) => pf.damping(omega),
            None => self.radiation_matrix,
        }
    }

    /// Whether the hydrodynamics is "strip" or "potential-flow".
    pub fn hydro_kind(&self) -> &'static str {
        if self.potential.is_some() {
            "potential-flow"
        } else {
            "strip"
        }
    }
    /// Total number of tendon lines.
    pub fn line_count(&self) -> u32 {
        self.tendons.iter().map(|t| t.count).sum()
    }
    /// A length scale for pitch (the largest fairlead radius, at least 1 m) to weigh pitch
    /// against surge and heave in norms and mode shapes.
    pub fn lever_m(&self) -> f64 {
        self.tendons
            .iter()
            .map(|t| t.fairlead_m[0].abs())
            .fold(1.0, f64::max)
    }

    /// Gravity plus buoyancy at q (generalised force).
    pub fn gravity_and_buoyancy(&self, q: [f64; 3]) -> [f64; 3] {
        self.gravity_and_buoyancy_rotated(q, body::Rotation::cached(q[2]))
    }

    /// [`Planar::gravity_and_buoyancy`] with the pitch's rotation `rot` (of q[2]) given.
    #[inline]
    pub fn gravity_and_buoyancy_rotated(&self, q: [f64; 3], rot: body::Rotation) -> [f64; 3] {
        let (b, _) = hydrostatics::buoyancy_rotated(&self.members, self.rho, self.g, q, rot);
        let (rx, _) = self.body.cg_offset_rotated(rot);
        let w = self.body.mass_kg * self.g;
        [b[0], b[1] - w, b[2] + w * rx]
    }

    /// The exact restoring generalised force at q: gravity + buoyancy + tendons.
    pub fn restoring(&self, q: [f64; 3]) -> [f64; 3] {
        self.restoring_rotated(q, body::Rotation::cached(q[2]))
    }

    /// [`Planar::restoring`] with the pitch's rotation `rot` (of q[2]) given: one sin/cos for
    /// the body, every fairlead and every member end.
    #[inline]
    pub fn restoring_rotated(&self, q: [f64; 3], rot: body::Rotation) -> [f64; 3] {
        let mut r = self.gravity_and_buoyancy_rotated(q, rot);
        for t in &self.tendons {
            let f = t.at_rotated(q, rot);
            for i in 0..3 {
                r[i] += f.q[i];
            }
        }
        r
    }

    /// The constant mean loads without the wind: current drag on the resting members plus the
    /// mean drift `mean_drift_n` [N] in surge.
    pub fn mean_load(&self, mean_drift_n: f64) -> [f64; 3] {
        let mut c = members::current_load(&self.strips, self.rho, self.current_m_s);
        c[0] += mean_drift_n;
        c
    }

    /// The equilibrium under the wind, the current and a mean drift [N].
    ///
    /// # Errors
    /// As [`Planar::equilibrium_under`].
    pub fn equilibrium(&self, mean_drift_n: f64) -> Result<Equilibrium, PlanarError> {
        self.equilibrium_under(self.mean_load(mean_drift_n), true)
    }
}
