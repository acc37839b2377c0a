//! Time-domain surge of a platform in an irregular sea: the record simulation.
//!
//! The equation (x surge [m], positive down-wave):
//!
//! (M + Σ Ca ρ A d) x'' + c x' + F_tendon(x) = F_I(t) + F_D(t, x') + F_drift(t) + F_wind
//!
//! - M = `hull_mass_kg`, the Morison added mass Σ Ca ρ A d of the `[hydro]` columns (the
//!   platform's `added_mass_kg` is not used here: the columns' Ca replaces it);
//! - c = the platform's linear damping [N s/m] (`damping_ratio` is relative to the platform's
//!   own mass, see [`crate::model::Platform::damping_n_s_m`]);
//! - F_tendon: the exact force of a tendon model ([`SurgeRestoring::Tendons`]) or its linear
//!   part ([`SurgeRestoring::Linear`]);
//! - F_I: Morison inertia (1 + Ca) ρ A ∫ ∂u/∂t dz of every column (closed form);
//! - F_D = Σ_q w_q ½ ρ Cd D r_q |r_q|, r_q = u(z_q, t) + U_c − x': relative-velocity drag with
//!   the current, [`Hydro::DRAG_POINTS`]-point Gauss-Legendre per column;
//! - F_drift: Newman/Standing slow drift ([`super::drift`]), when a table is given;
//! - F_wind: the constant thrust of `[wind]`.
//!
//! # Method
//!
//! All wave quantities are synthesised once per record by inverse FFT on the forcing grid, and
//! the equation is stepped by the classical fixed-step RK4 of [`super::stepping`] (shared with
//! the planar model), in one of two ways ([`Stepping`]):
//!
//! - [`Stepping::OutputStep`] (the default of `sea` and `extremes`): forcing on a grid of Δt/2,
//!   so every RK4 stage falls on a grid point (exact forcing, no interpolation), and steps of
//!   Δt (the output step). The RK4 error falls as Δt⁴ (Δt^4.2 measured from 1 to 0.5 s,
//!   Δt^3.5 from 0.5 to 0.1 s, where the drag's r|r|, only once differentiable, limits it); on
//!   the MIT/NREL case (set-down tendons, JONSWAP Hs 6 m, 2.6 m of surge motion) the surge
//!   differs from DOP853 at rtol 1e-12 by at most 7e-7 m at Δt = 0.1 s and 2e-5 m at
//!   Δt = 0.25 s (test `rk4_matches_dop853_and_converges_at_fourth_order`).
//! - [`Stepping::DoubleStep`] (the default of `fatigue`): forcing on the output grid Δt (half
//!   the FFT length) and steps of 2Δt (half the steps); the odd output samples are the cubic
//!   Hermite interpolant of the step's ends (surge from x, x'; velocity from x', x''). Against
//!   output-step at Δt/4 read at the same times, on 3-hour records at Δt = 0.1 s of the same
//!   case (8 seeds, `examples/stepping_accuracy.rs`, tests in `tests/stepping.rs`): surge
//!   within 2.5e-5 m, tension within 0.11 N (of 3.8 MN), Miner damage within 1.1e-5
//!   (output-step: 2.6e-6 m, 0.01 N, 2.7e-7); fourth order at the step ends and the midpoints
//!   alike. Against output-step at Δt, the damage `fatigue` prints moves by at most 1.9e-5 per
//!   record (64 seeds), 8.8e-6 on their sum. The start-up window is the same length
//!   (n_tr Δt) for both: an odd n_tr begins with one Heun step of Δt.
//!
//! `fatigue` streams the tension alone ([`SeaSimulator::stream_tension`]: no η, no
//! statistics); with double-step a 3-hour record at 0.1 s costs 8 to 10 ms of CPU on a quiet
//! machine, against 20 ms with output-step and 25 ms before either change
//! (`bench/fatigue/records-per-minute.sh`).
//!
//! # Start-up
//!
//! The platform starts at rest at the static offset under the mean loads, solved as the root of
//! F_tendon(x) = F_wind + mean drift + the time mean of the current-plus-wave drag on the resting
//! hull over the record (the record's own grid mean). The sudden start of the waves still excites
//! the lightly damped surge mode, so a start-up window of length `transient` precedes the record
//! (the waves are periodic with the record's period, so the window uses the same waves); every
//! statistic is over the record only. Default window: the time for the surge mode to decay to
//! 1 %, ln(100) / (ζ_eff ωn), with ζ_eff from c plus the drag's linearised damping
//! Σ w_q ½ ρ Cd D · 2 mean|u_q + U_c|, clamped to between 5 and 40 natural periods.
//!
//! # Streaming
//!
//! [`SeaSimulator::stream`] calls a consumer with every output sample of the record (in time
//! order) instead of storing it; [`SeaSimulator::simulate`] stores the record.

use super::drift::{DriftSynthesizer, DriftTable};
use super::morison::Hydro;
use super::record::{empty_summary, Sample, SeaRecord, StatsAcc, Summary};
use super::restoring::{static_offset, ForceEvaluation, ForceTable, SurgeRestoring};
use super::spectrum::Spectrum;
use super::stepping::{hermite_midpoint, rk4_step, startup_index, Stepping};
use super::synthesis::{Amplitudes, Components, Grid, Phases, Synthesizer};
use super::SeaError;
use crate::model::Platform;
use crate::validate::{finite, positive};
use realfft::num_complex::Complex64;

/// Largest number of drag-point velocity values (samples of the record at dt/2 × drag points
/// of every column) a simulator holds: 5e7 values, 400 MB. Checked by [`SeaSimulator::new`]
/// before anything is allocated (2000 columns over a 3-hour record would need 13.8 GB).
pub const MAX_KINEMATICS: usize = 50_000_000;
use std::f64::consts::PI;

/// The environment: hydrodynamics, current, wind and drift.
#[derive(Debug, Clone, PartialEq)]
pub struct Environment {
    /// Columns, depth, density.
    pub hydro: Hydro,
    /// Uniform current U_c [m/s] along the wave direction.
    pub current_m_s: f64,
    /// Constant wind thrust [N].
    pub wind_thrust_n: f64,
    /// Mean drift coefficients, if any.
    pub drift: Option<DriftTable>,
}

/// A validated sea state: spectrum, grid, cutoff and amplitude rule.
#[derive(Debug, Clone, PartialEq)]
pub struct SeaState {
    /// The spectrum.
    pub spectrum: Spectrum,
    /// Record length and output step.
    pub grid: Grid,
    /// Highest component frequency ω_max [rad/s].
    pub omega_max: f64,
    /// Amplitude rule.
    pub amplitudes: Amplitudes,
}

/// Start-up window before the record.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Transient {
    /// ln(100) / (ζ_eff ωn), clamped to 5..40 natural periods (module doc).
    #[default]
    Default,
    /// This many seconds (>= 0).
    Seconds(f64),
}

impl Transient {
    /// The window [s] for a mode of natural frequency `wn` [rad/s] and damping ratio `zeta`:
    /// the given seconds, or the 1 % decay time ln(100) / (ζ ωn) clamped to 5..40 periods.
    pub fn seconds(self, zeta: f64, wn: f64) -> f64 {
        match self {
            Transient::Seconds(s) => s,
            Transient::Default => {
                let tn = 2.0 * PI / wn;
                let decay = if zeta > 0.0 {
                    100f64.ln() / (zeta * wn)
                } else {
                    f64::INFINITY
                };
                decay.clamp(5.0 * tn, 40.0 * tn)
            }
        }
    }
}

/// Simulates records of one sea state for one platform; plans and buffers are reused across
/// records (seeds).
///
/// ```
/// use tlp_surge::model::TendonModel;
/// use tlp_surge::sea::Phases;
/// let case = tlp_surge::samples::mit_nrel_case();
/// let sc = case.sea_case()?;
/// let mut sim = sc.simulator(TendonModel::SetDown, |s| { s.duration_s = 600.0; })?;
/// let rec = sim.simulate(&Phases::Seed(7))?;
/// assert_eq!(rec.tension_n.len(), 2400); // 600 s at the case's dt = 0.25 s
/// assert!(rec.summary.tension_per_tendon.min > 0.0);
/// # Ok::<(), tlp_surge::Error>(())
/// ```
pub struct SeaSimulator {
    restoring: SurgeRestoring,
    env: Environment,
    sea: SeaState,
    mass: f64,
    damping: f64,
    transient: Transient,
    table: Option<ForceTable>,
    half_range: f64,
    stepping: Stepping,
    /// The forcing grid's synthesiser: Δt/2 ([`Stepping::OutputStep`]) or Δt
    /// ([`Stepping::DoubleStep`]).
    fine: Synthesizer,
    drift_syn: Option<DriftSynthesizer>,
    // per-record buffers on the forcing grid
    eta: Vec<f64>,
    /// (F_I + F_drift + F_wind) / M [m/s²] on the forcing grid ([`Stepping::DoubleStep`]).
    ext: Vec<f64>,
    inertia: Vec<f64>,
    drift: Vec<f64>,
    /// The wave velocity [m/s] at each drag point, one column per point.
    vel: Vec<Vec<f64>>,
    weights: Vec<f64>,
    points: Vec<(usize, f64)>,
    /// The seed-independent transfer functions of the last component set.
    transfer: Option<SurgeTransfer>,
}

/// Transfer functions of a component set (ω_k = k dω, k = 1..K): the inertia force per unit
/// amplitude [N/m] and the wave velocity per unit amplitude at each drag point [1/s].
#[derive(Debug, Clone)]
struct SurgeTransfer {
    d_omega: f64,
    len: usize,
    ones: Vec<Complex64>,
    inertia: Vec<Complex64>,
    velocity: Vec<Vec<Complex64>>,
}

/// (Σ_j r_j |r_j|, Σ_j |r_j|) over a column, r_j = u_j + U_c, in eight partial sums.
fn drag_moments(col: &[f64], uc: f64) -> (f64, f64) {
    let (mut d, mut a) = ([0.0; 8], [0.0; 8]);
    let mut chunks = col.chunks_exact(8);
    for c in &mut chunks {
        for l in 0..8 {
            let r = c[l] + uc;
            d[l] += r * r.abs();
            a[l] += r.abs();
        }
    }
    for (l, u) in chunks.remainder().iter().enumerate() {
        let r = u + uc;
        d[l] += r * r.abs();
        a[l] += r.abs();
    }
    let sum = |s: [f64; 8]| ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
    (sum(d), sum(a))
}

/// The start of a record (see [`SeaSimulator::stream`]).
struct Startup {
    x0: f64,
    mean_load: f64,
    mean_drift: f64,
    mean_drag: f64,
    zeta: f64,
    /// Start-up window in output steps Δt (the same for both steppings).
    n_tr: usize,
    /// Steps taken (window + record).
    steps: usize,
}

/// The acceleration of [`Stepping::DoubleStep`]'s stages: x'' = (F_I + F_drift + F_wind)/M
/// + Σ (w_q/M) r_q|r_q| − (c/M) x' − F_tendon(x)/M, everything divided by M once.
struct DoubleStepKernel<'a> {
    ext: &'a [f64],
    drag: DragSum<'a>,
    cm: f64,
    inv_m: f64,
    table: Option<&'a ForceTable>,
    restoring: &'a SurgeRestoring,
}

impl DoubleStepKernel<'_> {
    #[inline(always)]
    fn accel(&self, j: usize, x: f64, v: f64) -> f64 {
        let fx = match self.table.and_then(|t| t.eval_unit(x)) {
            Some(f) => f,
            None => self.exact_force(x),
        };
        (self.ext[j] - self.cm * v) + (self.drag.at(j, v) - fx * self.inv_m)
    }
    /// Outside the table (or without one): the exact force.
    #[cold]
    #[inline(never)]
    fn exact_force(&self, x: f64) -> f64 {
        self.restoring.force(x)
    }
}

/// Σ_q (w_q / M) r_q |r_q|, r_q = u_q + U_c − x' (the drag acceleration of
/// [`Stepping::DoubleStep`]), summed in four interleaved partial sums.
struct DragSum<'a> {
    w: Vec<f64>,
    cols: &'a [Vec<f64>],
    uc: f64,
}

impl<'a> DragSum<'a> {
    fn new(weights: &[f64], cols: &'a [Vec<f64>], inv_m: f64, uc: f64) -> Self {
        Self {
            w: weights.iter().map(|w| w * inv_m).collect(),
            cols,
            uc,
        }
    }
    #[inline(always)]
    fn at(&self, j: usize, v: f64) -> f64 {
        let u = self.uc - v;
        let mut s = [0.0; 4];
        let mut wc = self.w.chunks_exact(4).zip(self.cols.chunks_exact(4));
        for (w, c) in &mut wc {
            for l in 0..4 {
                let r = c[l][j] + u;
                s[l] += w[l] * r * r.abs();
            }
        }
        let rest = self.w.len() % 4;
        let base = self.w.len() - rest;
        for ((acc, w), c) in s.iter_mut().zip(&self.w[base..]).zip(&self.cols[base..]) {
            let r = c[j] + u;
            *acc += w * r * r.abs();
        }
        (s[0] + s[1]) + (s[2] + s[3])
    }
}

impl std::fmt::Debug for SeaSimulator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SeaSimulator")
            .field("grid", &self.sea.grid)
            .field("mass", &self.mass)
            .finish()
    }
}

impl SeaSimulator {
    /// The checks of [`SeaSimulator::new`], without building anything (no FFT plan, force
    /// table or buffer): what a study runs on each sea state before its workers start.
    ///
    /// # Errors
    /// As [`SeaSimulator::new`].
    pub fn check(
        platform: &Platform,
        env: &Environment,
        sea: &SeaState,
        transient: Transient,
    ) -> Result<(), SeaError> {
        if let Transient::Seconds(s) = transient {
            if !(s.is_finite() && s >= 0.0 && s <= 10.0 * sea.grid.duration()) {
                return Err(crate::InvalidParameter::new(
                    "transient",
                    s,
                    "a finite number >= 0 s, at most 10 times the record's duration",
                )
                .into());
            }
        }
        finite("current_speed_m_s", env.current_m_s)?;
        finite("wind_thrust_n", env.wind_thrust_n)?;
        let mass = platform.hull_mass_kg() + env.hydro.added_mass_kg();
        positive("mass", mass, "a finite number > 0 kg")?;
        let n2 = sea.grid.refined(2).len();
        let q: usize = env
            .hydro
            .columns()
            .iter()
            .filter(|c| c.cd > 0.0)
            .map(|c| env.hydro.drag_points(c).len())
            .sum();
        let values = n2 as u128 * q as u128;
        if values > MAX_KINEMATICS as u128 {
            return Err(SeaError::TooLarge {
                samples: n2,
                points: q,
                columns: env.hydro.columns().len(),
                values,
                limit: MAX_KINEMATICS,
                limit_mb: MAX_KINEMATICS * 8 / 1_000_000,
            });
        }
        Ok(())
    }

    /// Builds a simulator.
    ///
    /// # Errors
    /// [`SeaError::Invalid`] naming `transient` (finite, >= 0, at most 10 durations),
    /// `current_speed_m_s` or
    /// `wind_thrust_n` (finite).
    pub fn new(
        platform: &Platform,
        restoring: SurgeRestoring,
        env: Environment,
        sea: SeaState,
        transient: Transient,
    ) -> Result<Self, SeaError> {
        Self::check(platform, &env, &sea, transient)?;
        let mass = platform.hull_mass_kg() + env.hydro.added_mass_kg();
        let fine_grid = sea.grid.refined(2);
        let mut weights = Vec::new();
        let mut points = Vec::new();
        for (ci, c) in env.hydro.columns().iter().enumerate() {
            for (z, w) in env.hydro.drag_points(c) {
                if c.cd > 0.0 {
                    weights.push(w);
                    points.push((ci, z));
                }
            }
        }
        let table = match restoring {
            SurgeRestoring::Tendons(t) if t.model() == crate::model::TendonModel::SetDown => {
                Some(ForceTable::new(&t, 0.5 * platform.tendon_length_m()))
            }
            _ => None,
        };
        Ok(Self {
            table,
            half_range: 0.5 * platform.tendon_length_m(),
            restoring,
            mass,
            damping: platform.damping_n_s_m(),
            transient,
            stepping: Stepping::OutputStep,
            fine: Synthesizer::new(fine_grid),
            drift_syn: env.drift.as_ref().map(|_| DriftSynthesizer::new(fine_grid)),
            // The record buffers are allocated by the first record (`prepare`): a simulator
            // built only to check a sea state (as `fatigue` does for each one before its
            // workers start) costs no memory traffic.
            eta: Vec::new(),
            ext: Vec::new(),
            inertia: Vec::new(),
            drift: Vec::new(),
            vel: Vec::new(),
            weights,
            points,
            transfer: None,
            env,
            sea,
        })
    }

    /// The simulator evaluating the tendon force as `how` says.
    pub fn with_force_evaluation(mut self, how: ForceEvaluation) -> Self {
        if how == ForceEvaluation::Exact {
            self.table = None;
        } else if let (None, SurgeRestoring::Tendons(t)) = (&self.table, self.restoring) {
            if t.model() == crate::model::TendonModel::SetDown {
                self.table = Some(ForceTable::new(&t, self.half_range));
            }
        }
        self
    }

    /// The simulator stepping as `stepping` says (default [`Stepping::OutputStep`]).
    pub fn with_stepping(mut self, stepping: Stepping) -> Self {
        if stepping != self.stepping {
            let grid = self.sea.grid.refined(stepping.refinement());
            self.fine = Synthesizer::new(grid);
            self.drift_syn = self.env.drift.as_ref().map(|_| DriftSynthesizer::new(grid));
            self.stepping = stepping;
            self.eta = Vec::new();
            self.ext = Vec::new();
            self.inertia = Vec::new();
            self.drift = Vec::new();
            self.vel = Vec::new();
        }
        self
    }

    /// The stepping.
    pub fn stepping(&self) -> Stepping {
        self.stepping
    }

    /// Total surge mass M + Σ Ca ρ A d [kg].
    pub fn mass_kg(&self) -> f64 {
        self.mass
    }
    /// The sea state.
    pub fn sea(&self) -> &SeaState {
        &self.sea
    }
    /// The environment.
    pub fn environment(&self) -> &Environment {
        &self.env
    }
    /// The restoring force.
    pub fn restoring(&self) -> &SurgeRestoring {
        &self.restoring
    }

    /// The components of a record with these phases.
    ///
    /// # Errors
    /// As [`Components::new`].
    pub fn components(&self, phases: &Phases) -> Result<Components, SeaError> {
        Components::new(
            &self.sea.spectrum,
            &self.sea.grid,
            self.sea.omega_max,
            self.sea.amplitudes,
            phases,
        )
    }

    /// Total inertia force per unit wave amplitude, as a complex transfer function of the
    /// component (phase relative to η at x = 0): Σ_c i ρ Cm A ω² ∫C dz e^{−i k x_c} [N/m].
    ///
    /// # Errors
    /// [`SeaError::Invalid`] if a wavenumber cannot be computed (non-positive ω).
    pub fn inertia_transfer(&self, omega: f64) -> Result<Complex64, SeaError> {
        let hydro = &self.env.hydro;
        let k = hydro.airy().wavenumber(omega)?;
        Ok(hydro
            .columns()
            .iter()
            .map(|c| {
                Complex64::from_polar(
                    hydro.inertia_per_amplitude(c, omega, k),
                    0.5 * PI - k * c.x_m,
                )
            })
            .sum())
    }

    /// The transfer functions of the component set `comps` (seed-independent).
    fn surge_transfer(&self, comps: &Components) -> Result<SurgeTransfer, SeaError> {
        let hydro = &self.env.hydro;
        let ks: Vec<f64> = (0..comps.len())
            .map(|i| hydro.airy().wavenumber(comps.omega(i)))
            .collect::<Result<_, _>>()?;
        let inertia: Vec<Complex64> = (0..comps.len())
            .map(|i| self.inertia_transfer(comps.omega(i)))
            .collect::<Result<_, _>>()?;
        let airy = *hydro.airy();
        let velocity = self
            .points
            .iter()
            .map(|&(ci, z)| {
                let c = hydro.columns()[ci];
                (0..comps.len())
                    .map(|i| {
                        let w = comps.omega(i);
                        Complex64::from_polar(w * airy.velocity_factor(ks[i], z), -ks[i] * c.x_m)
                    })
                    .collect()
            })
            .collect();
        Ok(SurgeTransfer {
            d_omega: comps.d_omega(),
            len: comps.len(),
            ones: vec![Complex64::new(1.0, 0.0); comps.len()],
            inertia,
            velocity,
        })
    }

    /// Synthesises every wave quantity of a record on the forcing grid (η only if `eta`).
    fn prepare(&mut self, comps: &Components, eta: bool) -> Result<(), SeaError> {
        #[allow(clippy::float_cmp)] // the same grid gives the same dω bit for bit
        let fits = |t: &SurgeTransfer| t.d_omega == comps.d_omega() && t.len == comps.len();
        if !self.transfer.as_ref().is_some_and(fits) {
            self.transfer = Some(self.surge_transfer(comps)?);
        }
        let n2 = self.fine.grid().len();
        if eta && self.eta.len() != n2 {
            self.eta = vec![0.0; n2];
        }
        if self.inertia.len() != n2 {
            self.inertia = vec![0.0; n2];
            self.drift = vec![0.0; n2];
            self.vel = (0..self.weights.len()).map(|_| vec![0.0; n2]).collect();
        }
        let tf = self.transfer.as_ref().expect("set above");
        let z = Synthesizer::phasors(comps);
        if eta {
            self.fine.transfer_values(&z, &tf.ones, &mut self.eta);
        }
        self.fine
            .transfer_values(&z, &tf.inertia, &mut self.inertia);
        for (col, h) in self.vel.iter_mut().zip(&tf.velocity) {
            self.fine.transfer_values(&z, h, col);
        }
        match (&self.env.drift, &mut self.drift_syn) {
            (Some(table), Some(syn)) => syn.force(table, comps, &mut self.drift),
            _ => self.drift.fill(0.0),
        }
        if self.stepping == Stepping::DoubleStep {
            let (wind, inv_m) = (self.env.wind_thrust_n, 1.0 / self.mass);
            self.ext.resize(n2, 0.0);
            for ((e, fi), fd) in self.ext.iter_mut().zip(&self.inertia).zip(&self.drift) {
                *e = (fi + fd + wind) * inv_m;
            }
        }
        Ok(())
    }

    #[inline]
    fn drag(&self, j: usize, v: f64) -> f64 {
        let uc = self.env.current_m_s - v;
        let mut s = 0.0;
        for (w, col) in self.weights.iter().zip(&self.vel) {
            let r = col[j] + uc;
            s += w * r * r.abs();
        }
        s
    }

    /// Fixed-hull Morison wave force (inertia + drag with current, x' = 0) on the output grid
    /// [N] of a record: for `--no-response` statistics.
    ///
    /// # Errors
    /// As [`SeaSimulator::components`].
    pub fn fixed_hull_force(&mut self, phases: &Phases) -> Result<Vec<f64>, SeaError> {
        let comps = self.components(phases)?;
        self.prepare(&comps, false)?;
        let n = self.sea.grid.len();
        let r = self.stepping.refinement();
        Ok((0..n)
            .map(|j| self.inertia[r * j] + self.drag(r * j, 0.0))
            .collect())
    }

    /// The fixed-hull wave force [N] (inertia + drag with the current, x' = 0) at any time `t`
    /// [s] by direct summation over the components (O(K) per drag point): for samples off the
    /// grid, and the oracle of the FFT path.
    ///
    /// # Errors
    /// [`SeaError::Invalid`] if a wavenumber cannot be computed.
    pub fn fixed_hull_force_at(&self, comps: &Components, t: f64) -> Result<f64, SeaError> {
        let hydro = &self.env.hydro;
        let transfer: Vec<Complex64> = (0..comps.len())
            .map(|i| self.inertia_transfer(comps.omega(i)))
            .collect::<Result<_, _>>()?;
        let ks: Vec<f64> = (0..comps.len())
            .map(|i| hydro.airy().wavenumber(comps.omega(i)))
            .collect::<Result<_, _>>()?;
        let mut f = comps.evaluate(t, &|i, _| transfer[i]);
        for (&(ci, z), w) in self.points.iter().zip(&self.weights) {
            let c = hydro.columns()[ci];
            let u = comps.evaluate(t, &|i, om| {
                Complex64::from_polar(om * hydro.airy().velocity_factor(ks[i], z), -ks[i] * c.x_m)
            });
            let r = u + self.env.current_m_s;
            f += w * r * r.abs();
        }
        Ok(f)
    }

    /// Simulates one record and stores it.
    ///
    /// # Errors
    /// As [`SeaSimulator::stream`].
    pub fn simulate(&mut self, phases: &Phases) -> Result<SeaRecord, SeaError> {
        let n = self.sea.grid.len();
        let mut rec = SeaRecord {
            t: Vec::with_capacity(n),
            eta: Vec::with_capacity(n),
            surge: Vec::with_capacity(n),
            velocity: Vec::with_capacity(n),
            setdown: Vec::with_capacity(n),
            tension_n: Vec::with_capacity(n),
            force: Vec::with_capacity(n),
            summary: empty_summary(),
        };
        let summary = self.stream(phases, &mut |s: &Sample| {
            rec.t.push(s.t);
            rec.eta.push(s.eta);
            rec.surge.push(s.surge);
            rec.velocity.push(s.velocity);
            rec.setdown.push(s.setdown);
            rec.tension_n.push(s.tension);
            rec.force.push(s.force);
        })?;
        rec.summary = summary;
        Ok(rec)
    }

    /// Simulates one record, calling `sink` with each of its N output samples in time order
    /// (none from the start-up window), and returns the summary.
    ///
    /// # Errors
    /// As [`SeaSimulator::components`]; [`SeaError::StaticOffset`] if no static offset exists;
    /// [`SeaError::Diverged`] if the surge becomes non-finite.
    pub fn stream(
        &mut self,
        phases: &Phases,
        sink: &mut dyn FnMut(&Sample),
    ) -> Result<Summary, SeaError> {
        let comps = self.components(phases)?;
        self.prepare(&comps, true)?;
        let st = self.startup(&comps)?;
        let mut acc = [StatsAcc::default(); 5];
        let dt = self.sea.grid.dt();
        let r = &self.restoring;
        let table = self.table.as_ref();
        let mut emit = |i: usize, jj: usize, x: f64, v: f64| {
            let (_, setdown, tension) = match table.and_then(|t| t.eval_state(x)) {
                Some(v) => v,
                None => {
                    let st = r.state(x);
                    (st.force_n, st.setdown_m, st.tension_n)
                }
            };
            let force = self.inertia[jj] + self.drag(jj, v);
            let s = Sample {
                t: i as f64 * dt,
                eta: self.eta[jj],
                surge: x,
                velocity: v,
                setdown,
                tension,
                force,
            };
            for (a, val) in acc.iter_mut().zip([x, v, setdown, tension, force]) {
                a.push(val);
            }
            sink(&s);
        };
        match self.stepping {
            Stepping::OutputStep => self.output_step(&st, &mut emit)?,
            Stepping::DoubleStep => self.double_step(&st, &mut emit)?,
        }
        Ok(Summary {
            static_offset_m: st.x0,
            mean_load_n: st.mean_load,
            mean_drift_n: st.mean_drift,
            mean_drag_n: st.mean_drag,
            transient_s: st.n_tr as f64 * self.sea.grid.dt(),
            zeta_effective: st.zeta,
            steps: st.steps,
            surge: acc[0].finish(),
            velocity: acc[1].finish(),
            setdown: acc[2].finish(),
            tension_per_tendon: acc[3].finish(),
            force: acc[4].finish(),
        })
    }

    /// Simulates one record and calls `sink` with the tension per tendon [N] of each of its N
    /// output samples in time order: [`SeaSimulator::stream`]'s tensions, without the other
    /// outputs (η is not synthesised, no statistics are kept). What `fatigue` runs.
    ///
    /// # Errors
    /// As [`SeaSimulator::stream`].
    pub fn stream_tension(
        &mut self,
        phases: &Phases,
        sink: &mut dyn FnMut(f64),
    ) -> Result<(), SeaError> {
        let comps = self.components(phases)?;
        self.prepare(&comps, false)?;
        let st = self.startup(&comps)?;
        let r = &self.restoring;
        let table = self.table.as_ref();
        // stream's tensions, bit for bit (ForceTable::eval_tension)
        let mut emit = |_: usize, _: usize, x: f64, _: f64| {
            let tension = match table.and_then(|t| t.eval_tension(x)) {
                Some(t) => t,
                None => r.state(x).tension_n,
            };
            sink(tension);
        };
        match self.stepping {
            Stepping::OutputStep => self.output_step(&st, &mut emit),
            Stepping::DoubleStep => self.double_step(&st, &mut emit),
        }
    }

    /// The start of a record whose forcing [`SeaSimulator::prepare`] synthesised: the mean
    /// loads at rest, the static offset, the effective damping and the start-up steps.
    fn startup(&self, comps: &Components) -> Result<Startup, SeaError> {
        let n2 = self.inertia.len();
        let m = self.mass;
        let c = self.damping;
        let wind = self.env.wind_thrust_n;
        let mean_drift = match &self.env.drift {
            Some(t) => t.mean_force(comps),
            None => 0.0,
        };
        // mean drag and linearised drag damping on the resting hull over the record
        let (mut mean_drag, mut lin) = (0.0, 0.0);
        match self.stepping {
            Stepping::OutputStep => {
                for j in 0..n2 {
                    mean_drag += self.drag(j, 0.0);
                    for (w, col) in self.weights.iter().zip(&self.vel) {
                        lin += 2.0 * w * (col[j] + self.env.current_m_s).abs();
                    }
                }
            }
            Stepping::DoubleStep => {
                // the same sums column by column, in vector-friendly partial sums
                for (w, col) in self.weights.iter().zip(&self.vel) {
                    let (d, a) = drag_moments(col, self.env.current_m_s);
                    mean_drag += w * d;
                    lin += 2.0 * w * a;
                }
            }
        }
        mean_drag /= n2 as f64;
        lin /= n2 as f64;
        let mean_load = wind + mean_drift + mean_drag;
        let x0 = static_offset(&self.restoring, mean_load)?;
        let k0 = self.restoring.state(x0).stiffness_n_m;
        let wn = (k0 / m).sqrt();
        let zeta = (c + lin) / (2.0 * m * wn);
        let transient = self.transient.seconds(zeta, wn);
        let n_tr = (transient / self.sea.grid.dt() - 1e-9).ceil().max(0.0) as usize;
        let n = self.sea.grid.len();
        Ok(Startup {
            x0,
            mean_load,
            mean_drift,
            mean_drag,
            zeta,
            n_tr,
            steps: match self.stepping {
                Stepping::OutputStep => n_tr + n,
                Stepping::DoubleStep => n_tr / 2 + n_tr % 2 + n / 2,
            },
        })
    }

    /// [`Stepping::OutputStep`]: `emit(i, j, x, v)` for every output sample i (forcing index
    /// j = 2i).
    fn output_step(
        &self,
        st: &Startup,
        emit: &mut dyn FnMut(usize, usize, f64, f64),
    ) -> Result<(), SeaError> {
        let n2 = self.inertia.len();
        let n = n2 / 2;
        let dt = self.sea.grid.dt();
        let m = self.mass;
        let c = self.damping;
        let wind = self.env.wind_thrust_n;
        let n_tr = st.n_tr;
        let r = &self.restoring;
        let table = self.table.as_ref();
        let force = |x: f64| table.and_then(|t| t.eval(x)).unwrap_or_else(|| r.force(x));
        let accel = |j: usize, v: f64, fx: f64| -> f64 {
            (self.inertia[j] + self.drift[j] + wind + self.drag(j, v) - c * v - fx) / m
        };
        let (mut x, mut v) = (st.x0, 0.0);
        let mut j = startup_index(n_tr, n2);
        // the shared RK4 step (super::stepping); stage 1's tendon force `fx` is the output
        // sample's, already evaluated
        let step = |j: usize, x: &mut f64, v: &mut f64, fx: f64| {
            let (mut q, mut u) = ([*x], [*v]);
            rk4_step(
                j,
                n2,
                dt,
                &mut q,
                &mut u,
                |i, _, u| Some([accel(i, u[0], fx)]),
                |_, i, q, u| Some([accel(i, u[0], force(q[0]))]),
            );
            (*x, *v) = (q[0], u[0]);
        };
        for _ in 0..n_tr {
            let fx = r.force(x);
            step(j, &mut x, &mut v, fx);
            j = (j + 2) % n2;
        }
        if !x.is_finite() {
            return Err(SeaError::Diverged { t_s: 0.0 });
        }
        for i in 0..n {
            let jj = 2 * i;
            if !(x.is_finite() && v.is_finite()) {
                return Err(SeaError::Diverged { t_s: i as f64 * dt });
            }
            // the output sample's force (as the state's, bit for bit)
            let fx = table
                .and_then(|t| t.eval(x))
                .unwrap_or_else(|| r.state(x).force_n);
            emit(i, jj, x, v);
            step(jj, &mut x, &mut v, fx);
        }
        Ok(())
    }

    /// [`Stepping::DoubleStep`]: RK4 steps of 2Δt on the forcing grid of Δt, `emit(i, i, x, v)`
    /// for every output sample i (odd i by cubic Hermite interpolation).
    fn double_step(
        &self,
        st: &Startup,
        emit: &mut dyn FnMut(usize, usize, f64, f64),
    ) -> Result<(), SeaError> {
        let n = self.inertia.len();
        let dt = self.sea.grid.dt();
        let h = 2.0 * dt;
        let inv_m = 1.0 / self.mass;
        let kernel = DoubleStepKernel {
            ext: &self.ext,
            drag: DragSum::new(&self.weights, &self.vel, inv_m, self.env.current_m_s),
            cm: self.damping * inv_m,
            inv_m,
            table: self.table.as_ref(),
            restoring: &self.restoring,
        };
        let step = |j: usize, x: &mut f64, v: &mut f64, a1: f64| {
            let (mut q, mut u) = ([*x], [*v]);
            rk4_step(
                j,
                n,
                h,
                &mut q,
                &mut u,
                |_, _, _| Some([a1]),
                |_, i, q, u| Some([kernel.accel(i, q[0], u[0])]),
            );
            (*x, *v) = (q[0], u[0]);
        };
        let (mut x, mut v) = (st.x0, 0.0);
        // The window starts n_tr Δt before the record, as with Stepping::OutputStep (the same
        // start, whatever the step: the start-up transient is the same); an odd n_tr begins
        // with one Heun step of Δt (second order, on the forcing at its two ends: a local
        // error of O(Δt³), 1 % of which survives the window).
        let mut j = (n - st.n_tr % n) % n;
        if st.n_tr % 2 == 1 {
            let j1 = (j + 1) % n;
            let a1 = kernel.accel(j, x, v);
            let (xp, vp) = (x + dt * v, v + dt * a1);
            let a2 = kernel.accel(j1, xp, vp);
            (x, v) = (x + 0.5 * dt * (v + vp), v + 0.5 * dt * (a1 + a2));
            j = j1;
        }
        for _ in 0..st.n_tr / 2 {
            let a = kernel.accel(j, x, v);
            step(j, &mut x, &mut v, a);
            j = (j + 2) % n;
        }
        if !x.is_finite() {
            return Err(SeaError::Diverged { t_s: 0.0 });
        }
        // states at the step ends 0, 2, ..., 2m (2m = n or n − 1); sample 2k − 1 is the
        // midpoint of the step ending at 2k
        let last = n / 2;
        let (mut x0, mut v0, mut a0) = (x, v, 0.0);
        for k in 0..=last {
            if !(x.is_finite() && v.is_finite()) {
                return Err(SeaError::Diverged {
                    t_s: (2 * k) as f64 * dt,
                });
            }
            let jj = (2 * k) % n;
            let a = kernel.accel(jj, x, v);
            if k > 0 {
                let xm = hermite_midpoint(x0, x, v0, v, h);
                let vm = hermite_midpoint(v0, v, a0, a, h);
                emit(2 * k - 1, 2 * k - 1, xm, vm);
            }
            if 2 * k < n {
                emit(2 * k, jj, x, v);
            }
            if k < last {
                (x0, v0, a0) = (x, v, a);
                step(jj, &mut x, &mut v, a);
            }
        }
        Ok(())
    }
}
