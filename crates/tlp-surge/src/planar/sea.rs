//! Time domain: the nonlinear planar equations in an irregular (or regular) sea.
//!
//! The waves are the surge simulator's: the same [`Components`] (ChaCha20 phases, amplitudes,
//! grid) for the same seed, so a planar and a surge run of one seed see the same sea. Every wave
//! quantity is synthesised once per record by inverse real FFT on the grid of Δt/2 (so every RK4
//! stage falls on a grid point): the elevation at x = 0, the inertia and end-pressure
//! generalised excitation (the frequency-domain X(ω) of [`super::rao`], MacCamy-Fuchs included),
//! and (u, w) at every drag strip; the slow drift of a `[drift]` table as in the surge model.
//! The equations of the [module](super) are stepped by the classical fixed-step RK4 with step
//! Δt (the output step), solving (M(θ) + A) q̈ = Q at every stage:
//!
//! Q = restoring(q) + wind(q) + X(t) + F_drift(t) e_x + Σ_s drag_s(u_s + U_c − J_s q̇)
//!     − B q̇ + m θ̇² (r_x, r_z, 0).
//!
//! Wave loads act at the strips' rest positions (moment arms at rest; the strip velocity J_s q̇
//! linear), as the frequency domain; the restoring (tendons, buoyancy, gravity, wind arm) is
//! exact. The platform starts at rest at the static equilibrium under the wind, the time-mean
//! current-plus-wave drag on the resting hull over the record's output samples and the mean
//! drift, after a start-up window like the surge simulator's ([`Transient`]): by default the
//! surge mode's 1 % decay time ln(100) / (ζ ω), ζ from the linear damping plus the drag
//! linearised on the record's mean |u + U_c|, clamped to 5..40 surge periods. Statistics are
//! over the record only.
//!
//! Accuracy of the step (`tests/planar_pins.rs`, `record_step_error_against_a_fine_reference`):
//! the heave mode (2.1 s on the MIT/NREL case) is all but undamped (Haskind heave damping
//! 7e-6 % of critical, no drag across a vertical column), so the heave ringing the tendons'
//! snaps excite builds up over hours and its size rests on RK4's phase and amplitude errors at
//! the heave period. Against a 0.025 s reference on the same seas (Hs 6 m, Tp 10 s, two
//! 3-hour records), the fatigue damage at the 0.1 s step is +9 % (up- and down-wave
//! tendons) and +22 % (port, starboard); at 0.05 s within 6e-4; at 0.2 s −47 % and −87 %
//! (the sign at 0.1 s follows the seas: four records of study seed 1 give −9 % and −23 %).
//! So the surge model's speed-up, one RK4 step of 2Δt per two output samples, would move this
//! model's damage by tens of per cent, far beyond the 1e-4 of issue 23, and is not offered; a
//! finer `dt_s` is the more accurate record.
//!
//! Speed (`bench/planar/records-per-minute.sh`, `bench/planar/compare.sh` against an older
//! binary): a 3-hour record at 0.1 s on the MIT/NREL case takes about 60 ms of CPU on a quiet
//! machine (~1,000 records per CPU-minute); issue 23's changes made it 1.08x faster
//! (`bench/planar/compare.sh`, median of 9 interleaved rounds on a loaded 2-core machine: 83 ms
//! against 90 ms, 721 against 670 records per CPU-minute). The wave
//! transfer functions depend on the component set only and are computed once per simulator; a
//! velocity channel outside a strip's normal plane (w of a vertical strip, u of a strip along
//! x) is not synthesised; the record's buffers are reused by the next record; one sin/cos of
//! the pitch per RK4 stage serves the body, the fairleads and the member ends; tendon groups
//! of one geometry (port and starboard) are evaluated once, and an output sample's tendon
//! states serve the next step's first stage. These keep the results' bits. Three change the
//! last bits only: the vertical strips' drag summed in four partial sums, the record means
//! divided once, sin/cos of the pitch by its Taylor series below 0.1 rad (within 1 ulp of
//! libm); together they move the damage per tendon by at most 3e-12 relative (3-hour records)
//! and 1.3e-11 (the 30-minute records `tests/planar_pins.rs` pins to 1e-10 of the values
//! before them). Where the time goes (`perf`, the same case): the stages' restoring, drag and
//! solve about 70 %, the member's hydrostatics alone 12-17 %, the inverse FFTs of the 24
//! synthesised series about 17 %.

use super::body::Rotation;
use super::linalg::{add, solve_adjugate, Mat3};
use super::members::{inertia_excitation_from, strip_drag_with, strip_kinematics};
use super::potential::retardation::{Fit, State};
use super::rao::{Damping, Linear};
use super::{Planar, PlanarError};
use crate::sea::stepping::{rk4_step, startup_index};
use crate::sea::{Components, DriftSynthesizer, Grid, SeaState, Stats, Transient};
use realfft::num_complex::Complex64;
use realfft::{ComplexToReal, RealFftPlanner};
use serde::Serialize;
use std::sync::{Arc, Mutex, OnceLock};

/// The part of the (x, z) plane a strip's drag sees: its normal plane N = I − e eᵀ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum NormalPlane {
    /// A vertical strip (e = (0, 0, ±1)): only x velocities.
    Horizontal,
    /// A strip along x (e = (±1, 0, 0)): only z velocities.
    Vertical,
    /// Any other axis: both.
    Both,
}

impl NormalPlane {
    #[allow(clippy::float_cmp)] // exact axes: the members' given end points
    fn of(s: &super::members::Strip) -> NormalPlane {
        let [ex, ey, ez] = s.axis;
        if ex == 0.0 && ey == 0.0 {
            NormalPlane::Horizontal
        } else if ey == 0.0 && ez == 0.0 {
            NormalPlane::Vertical
        } else {
            NormalPlane::Both
        }
    }
    /// Whether velocity component `comp` (0 = x, 1 = z) reaches the strip's drag.
    fn uses(self, comp: usize) -> bool {
        match self {
            NormalPlane::Horizontal => comp == 0,
            NormalPlane::Vertical => comp == 1,
            NormalPlane::Both => true,
        }
    }
    /// [`strip_drag`] for the relative velocity `v` (x, z) with the strip's `coefficient`
    /// ½ ρ Cd D dl, the projection written out for the two axis-aligned planes (the same
    /// formula: N v and |N v| of one component).
    #[inline]
    fn drag(self, s: &super::members::Strip, coefficient: f64, v: [f64; 2]) -> [f64; 3] {
        match self {
            NormalPlane::Horizontal => {
                let fx = coefficient * v[0].abs() * v[0];
                [fx, 0.0, fx * s.z_m]
            }
            NormalPlane::Vertical => {
                let fz = coefficient * v[1].abs() * v[1];
                [0.0, fz, -fz * s.x_m]
            }
            NormalPlane::Both => strip_drag_with(s, coefficient, v),
        }
    }
}

/// Partial sums of the vertical strips' drag (the width of an AVX register of f64).
const LANES: usize = 4;

/// The most distinct tendon groups [`TendonTable`] evaluates on the stack (more: the model's
/// own [`Planar::restoring_rotated`]).
const MAX_DISTINCT_TENDONS: usize = 8;

/// One distinct tendon group's geometry and stiffness, for [`Tendon::at_rotated`]'s arithmetic
/// (its operations in its order, so the same bits) with the constants computed once.
///
/// [`Tendon::at_rotated`]: super::tendon::Tendon::at_rotated
#[derive(Debug, Clone, Copy)]
struct TendonGeometry {
    /// Fairlead (x, z) in the body frame [m].
    fairlead: [f64; 2],
    /// Anchor (x, z) [m].
    anchor: [f64; 2],
    /// Anchor y − fairlead y [m].
    dy: f64,
    /// Unstretched length L0 [m].
    l0: f64,
    /// EA / L0 [N/m].
    k: f64,
    /// Lines in the group.
    lines: f64,
}

/// A tendon group's state at a body position: tension per line [N], slack, generalised force
/// of the group [N, N, N m].
#[derive(Debug, Clone, Copy, Default)]
struct TendonState {
    tension: f64,
    slack: bool,
    q: [f64; 3],
}

impl TendonGeometry {
    fn of(t: &super::tendon::Tendon) -> TendonGeometry {
        TendonGeometry {
            fairlead: [t.fairlead_m[0], t.fairlead_m[2]],
            anchor: [t.anchor_m[0], t.anchor_m[2]],
            dy: t.anchor_m[1] - t.fairlead_m[1],
            l0: t.unstretched_length_m,
            k: t.axial_stiffness_n_per_m(),
            lines: f64::from(t.count),
        }
    }
    #[allow(clippy::float_cmp)] // the same bits give the same arithmetic
    fn same(&self, o: &TendonGeometry) -> bool {
        self.fairlead == o.fairlead
            && self.anchor == o.anchor
            && self.dy == o.dy
            && self.l0 == o.l0
            && self.k == o.k
            && self.lines == o.lines
    }
    #[inline]
    fn at(&self, q: [f64; 3], rot: Rotation) -> TendonState {
        let (rx, rz) = rot.apply(self.fairlead[0], self.fairlead[1]);
        let d = [
            self.anchor[0] - (q[0] + rx),
            self.dy,
            self.anchor[1] - (q[1] + rz),
        ];
        let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let slack = l <= self.l0;
        let t = if slack { 0.0 } else { self.k * (l - self.l0) };
        let (fx, fz) = (self.lines * t * d[0] / l, self.lines * t * d[2] / l);
        TendonState {
            tension: t,
            slack,
            q: [fx, fz, fx * rz - fz * rx],
        }
    }
}

/// The tendon groups of a model, each distinct geometry evaluated once: in the planar model
/// the groups at x = 0 (port and starboard, y = ±27 m) have the same tension bit for bit.
#[derive(Debug, Clone)]
struct TendonTable {
    distinct: Vec<TendonGeometry>,
    /// Per group, its index in `distinct`.
    group: Vec<usize>,
}

impl TendonTable {
    /// The table of `p`'s groups (None with more than [`MAX_DISTINCT_TENDONS`] distinct).
    fn new(p: &Planar) -> Option<TendonTable> {
        let mut distinct: Vec<TendonGeometry> = Vec::new();
        let group = p
            .tendons()
            .iter()
            .map(|t| {
                let g = TendonGeometry::of(t);
                distinct.iter().position(|d| d.same(&g)).unwrap_or_else(|| {
                    distinct.push(g);
                    distinct.len() - 1
                })
            })
            .collect();
        (distinct.len() <= MAX_DISTINCT_TENDONS).then_some(TendonTable { distinct, group })
    }
    /// Every distinct group's state at (q, rot).
    #[inline]
    fn states(&self, q: [f64; 3], rot: Rotation) -> [TendonState; MAX_DISTINCT_TENDONS] {
        let mut out = [TendonState::default(); MAX_DISTINCT_TENDONS];
        for (o, d) in out.iter_mut().zip(&self.distinct) {
            *o = d.at(q, rot);
        }
        out
    }
    /// [`Planar::restoring_rotated`] from the groups' `states` at (q, rot): gravity and
    /// buoyancy plus every group's force, added in the groups' order (the same bits).
    #[inline]
    fn restoring(
        &self,
        p: &Planar,
        q: [f64; 3],
        rot: Rotation,
        states: &[TendonState; MAX_DISTINCT_TENDONS],
    ) -> [f64; 3] {
        let mut r = p.gravity_and_buoyancy_rotated(q, rot);
        for &g in &self.group {
            for i in 0..3 {
                r[i] += states[g].q[i];
            }
        }
        r
    }
}

/// The relative kernel tolerance of the radiation-memory fit (of each kernel's peak).
pub const MEMORY_TOLERANCE: f64 = 1e-3;

/// Wave components on a record's grid: ω_k = k dω (k = 1..K), amplitudes [m], phases [rad].
#[derive(Debug, Clone, PartialEq)]
pub struct WaveSet {
    /// dω = 2π / T [rad/s].
    pub d_omega: f64,
    /// A_k [m].
    pub amplitudes: Vec<f64>,
    /// φ_k [rad].
    pub phases: Vec<f64>,
}

impl WaveSet {
    /// The components of a synthesised record.
    pub fn of(c: &Components) -> WaveSet {
        WaveSet {
            d_omega: c.d_omega(),
            amplitudes: c.amplitudes().to_vec(),
            phases: c.phases().to_vec(),
        }
    }
    /// One regular wave η = a cos(ω_k t + φ) with ω_k = `k` 2π / `grid` duration.
    pub fn regular(grid: &Grid, k: usize, amplitude: f64, phase: f64) -> WaveSet {
        let mut amplitudes = vec![0.0; k];
        let mut phases = vec![0.0; k];
        amplitudes[k - 1] = amplitude;
        phases[k - 1] = phase;
        WaveSet {
            d_omega: grid.d_omega(),
            amplitudes,
            phases,
        }
    }
    /// ω_k of index i (0-based).
    pub fn omega(&self, i: usize) -> f64 {
        (i + 1) as f64 * self.d_omega
    }
}

/// Statistics of one tendon group's tension per line.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TendonRecordStats {
    /// Name.
    pub name: String,
    /// Tension per line [N].
    pub tension: Stats,
    /// Time slack in the record [s].
    pub slack_s: f64,
    /// Standard deviation of the stress T / A_steel [MPa].
    pub stress_std_mpa: f64,
}

/// The linear prediction of the record's standard deviations (the record's own components).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyDomain {
    /// Surge std [m].
    pub surge_std: f64,
    /// Heave std [m].
    pub heave_std: f64,
    /// Pitch std [rad].
    pub pitch_std: f64,
    /// Tension std per line [N], per group (name, std).
    pub tendons: Vec<(String, f64)>,
}

/// Summary of a planar record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanarSummary {
    /// Start of the window: the static equilibrium (surge [m], heave [m], pitch [rad]).
    pub static_position: [f64; 3],
    /// Time-mean drag of current and waves on the resting hull [N, N, N m].
    pub mean_drag: [f64; 3],
    /// Mean drift [N].
    pub mean_drift_n: f64,
    /// Start-up window [s].
    pub transient_s: f64,
    /// Effective surge damping ratio of the default window [-].
    pub zeta_effective: f64,
    /// RK4 steps (window + record).
    pub steps: usize,
    /// Surge [m].
    pub surge: Stats,
    /// Heave [m].
    pub heave: Stats,
    /// Pitch [rad].
    pub pitch: Stats,
    /// Tensions per group.
    pub tendons: Vec<TendonRecordStats>,
}

/// One output sample.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarSample {
    /// Time in the record [s].
    pub t: f64,
    /// η at x = 0 [m].
    pub eta: f64,
    /// (surge [m], heave [m], pitch [rad]).
    pub q: [f64; 3],
    /// Velocities.
    pub v: [f64; 3],
    /// Tension per line of each group [N].
    pub tension: Vec<f64>,
}

#[derive(Default, Clone, Copy)]
struct Acc {
    n: f64,
    mean: f64,
    m2: f64,
    min: f64,
    max: f64,
}

impl Acc {
    fn push(&mut self, v: f64) {
        if self.n == 0.0 {
            self.min = v;
            self.max = v;
        }
        self.n += 1.0;
        let d = v - self.mean;
        self.mean += d / self.n;
        self.m2 += d * (v - self.mean);
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }
    fn stats(&self) -> Stats {
        Stats {
            mean: self.mean,
            std: (self.m2 / self.n).sqrt(),
            min: self.min,
            max: self.max,
        }
    }
}

/// Simulates planar records of one sea state.
pub struct PlanarSimulator {
    model: Planar,
    sea: SeaState,
    transient: Transient,
    fine: Grid,
    plan: Arc<dyn ComplexToReal<f64>>,
    /// The transfer functions of the first record's component set, reused by every record
    /// with the same set (the seeds of a sea state).
    transfer: OnceLock<Transfer>,
    memory: Option<Arc<Fit>>,
    /// Record buffers returned by finished records, taken by the next (one set per thread
    /// running at once): the synthesised series are tens of MB per record, and fresh pages
    /// cost more than the work written into them.
    buffers: Mutex<Vec<Buffers>>,
}

/// The per-record buffers of [`PlanarSimulator::stream`] (sized on first use).
#[derive(Default)]
struct Buffers {
    /// A_k e^{iφ_k} per component.
    phasors: Vec<Complex64>,
    /// The inverse FFT's input (half spectrum) and scratch.
    spec: Vec<Complex64>,
    scratch: Vec<Complex64>,
    /// η at x = 0 on the Δt/2 grid.
    eta: Vec<f64>,
    /// Inertia and end-pressure excitation (surge, heave, pitch) on the grid.
    excitation: [Vec<f64>; 3],
    /// Wave velocity channels of the drag strips, one series per channel.
    channels: Vec<Vec<f64>>,
    /// Slow drift force on the grid.
    drift: Vec<f64>,
}

/// The seed-independent transfer functions of a record's components (ω_k = k dω, k = 1..K):
/// the inertia and end-pressure excitation per unit amplitude, and (u, w) per unit amplitude
/// at every drag strip.
#[derive(Debug)]
struct Transfer {
    d_omega: f64,
    len: usize,
    excitation: Vec<[Complex64; 3]>,
    /// Strip indices with Cd > 0.
    drag_strips: Vec<usize>,
    planes: Vec<NormalPlane>,
    /// Per drag strip, (u, w) at each component.
    kinematics: Vec<Vec<(Complex64, Complex64)>>,
    /// Per drag strip, the column of u and of w in the interleaved velocity array (None for a
    /// component outside the strip's normal plane).
    channels: Vec<[Option<usize>; 2]>,
    channel_count: usize,
}

impl Transfer {
    fn new(p: &Planar, wave: &WaveSet) -> Transfer {
        let airy = *p.airy();
        let len = wave.amplitudes.len();
        let ks: Vec<f64> = (0..len)
            .map(|i| airy.wavenumber(wave.omega(i)).unwrap_or(f64::NAN))
            .collect();
        let drag_strips: Vec<usize> = (0..p.strips().len())
            .filter(|&s| p.strips()[s].cd > 0.0)
            .collect();
        let planes: Vec<NormalPlane> = drag_strips
            .iter()
            .map(|&si| NormalPlane::of(&p.strips()[si]))
            .collect();
        // each strip's kinematics once per component (strip_kinematics: the same bits as
        // kinematics at each strip), shared by the inertia excitation and the drag strips
        let mut kinematics: Vec<Vec<(Complex64, Complex64)>> =
            vec![Vec::with_capacity(len); drag_strips.len()];
        let mut kin = Vec::with_capacity(p.strips().len());
        let excitation = (0..len)
            .map(|i| {
                kin.clear();
                strip_kinematics(p.strips(), &airy, wave.omega(i), ks[i], &mut kin);
                let mut x = inertia_excitation_from(
                    p.strips(),
                    p.caps(),
                    &airy,
                    p.rho(),
                    wave.omega(i),
                    ks[i],
                    &kin,
                );
                if let Some(pf) = p.potential() {
                    let xp = pf.wave_excitation(wave.omega(i));
                    for d in 0..3 {
                        x[d] += xp[d];
                    }
                }
                for (series, &si) in kinematics.iter_mut().zip(&drag_strips) {
                    series.push((kin[si][0], kin[si][1]));
                }
                x
            })
            .collect();
        let mut channel_count = 0;
        let channels = planes
            .iter()
            .map(|pl| {
                let mut c = [None; 2];
                for (comp, slot) in c.iter_mut().enumerate() {
                    if pl.uses(comp) {
                        *slot = Some(channel_count);
                        channel_count += 1;
                    }
                }
                c
            })
            .collect();
        Transfer {
            d_omega: wave.d_omega,
            len,
            excitation,
            drag_strips,
            planes,
            kinematics,
            channels,
            channel_count,
        }
    }

    #[allow(clippy::float_cmp)] // the same grid gives the same dω bit for bit
    fn fits(&self, wave: &WaveSet) -> bool {
        self.d_omega == wave.d_omega && self.len == wave.amplitudes.len()
    }
}

impl std::fmt::Debug for PlanarSimulator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PlanarSimulator")
            .field("grid", &self.sea.grid)
            .finish()
    }
}

impl PlanarSimulator {
    /// A simulator of `model` in `sea` with start-up window `transient`.
    pub fn new(model: Planar, sea: SeaState, transient: Transient) -> Self {
        let fine = sea.grid.refined(2);
        let plan = RealFftPlanner::<f64>::new().plan_fft_inverse(fine.len());
        let memory = model
            .potential()
            .map(|pf| Arc::new(Fit::new(pf, MEMORY_TOLERANCE)));
        Self {
            model,
            sea,
            transient,
            fine,
            plan,
            transfer: OnceLock::new(),
            memory,
            buffers: Mutex::new(Vec::new()),
        }
    }

    /// The state-space fit of the radiation memory (with potential flow).
    pub fn memory(&self) -> Option<&Fit> {
        self.memory.as_deref()
    }
    /// The model.
    pub fn model(&self) -> &Planar {
        &self.model
    }
    /// The sea state.
    pub fn sea(&self) -> &SeaState {
        &self.sea
    }

    /// The series Σ_k Re(h(k) A_k e^{i(ω_k t + φ_k)}) on the Δt/2 grid into `out`, with
    /// `phasors[k]` = A_k e^{iφ_k} (0 where A_k = 0) and the FFT's `spec` and `scratch` buffers:
    /// the crate's one synthesiser ([`crate::sea::synthesis::synthesise`]).
    fn synth(
        &self,
        phasors: &[Complex64],
        h: impl Fn(usize) -> Complex64,
        spec: &mut Vec<Complex64>,
        scratch: &mut Vec<Complex64>,
        out: &mut Vec<f64>,
    ) {
        out.resize(self.fine.len(), 0.0);
        crate::sea::synthesis::synthesise(self.plan.as_ref(), phasors, h, spec, scratch, out);
    }

    /// The linear prediction of the standard deviations for these components, with the drag
    /// linearised stochastically for the sea state's spectrum.
    ///
    /// # Errors
    /// As [`Planar::response`].
    pub fn frequency_domain(
        &self,
        lin: &Linear,
        wave: &WaveSet,
    ) -> Result<FrequencyDomain, PlanarError> {
        let drag = self
            .model
            .linearise_drag(lin, &Damping::Stochastic(self.sea.spectrum))?;
        let mut var = [0.0; 3];
        let mut tv = vec![0.0; self.model.tendons().len()];
        for (i, &a) in wave.amplitudes.iter().enumerate() {
            if a == 0.0 {
                continue;
            }
            let r = self
                .model
                .response(lin, &drag.strip_damping, wave.omega(i))?;
            let half = 0.5 * a * a;
            for d in 0..3 {
                var[d] += half * r.motion[d].norm_sqr();
            }
            for (g, t) in tv.iter_mut().enumerate() {
                *t += half * Planar::tension_response(lin, g, &r.motion).norm_sqr();
            }
        }
        Ok(FrequencyDomain {
            surge_std: var[0].sqrt(),
            heave_std: var[1].sqrt(),
            pitch_std: var[2].sqrt(),
            tendons: self
                .model
                .tendons()
                .iter()
                .zip(tv)
                .map(|(t, v)| (t.name.clone(), v.sqrt()))
                .collect(),
        })
    }

    /// Free motion without waves, drag or drift from (q0, v0) over the record's length at its
    /// step: the restoring, the wind, the stated and aerodynamic damping and the centripetal term
    /// only (for energy checks). Calls `sink(q, v)` after every step.
    ///
    /// # Errors
    /// [`PlanarError::NoEquilibrium`] when the motion becomes non-finite.
    pub fn free(
        &self,
        q0: [f64; 3],
        v0: [f64; 3],
        sink: &mut dyn FnMut([f64; 3], [f64; 3]),
    ) -> Result<(), PlanarError> {
        let p = &self.model;
        if p.potential().is_some() {
            return Err(PlanarError::Conflict(
                "free motion (energy checks) with potential flow is not built (no radiation \
                 memory in it)"
                    .into(),
            ));
        }
        let body = *p.body();
        let a_mat = p.added_mass();
        let damping: Mat3 = add(p.linear_damping(), &p.wind().damping());
        let dt = self.sea.grid.dt();
        let accel = |q: [f64; 3], v: [f64; 3]| -> Option<[f64; 3]> {
            let r = p.restoring(q);
            let w = p.wind().load(q);
            let (rx, rz) = body.cg_offset(q[2]);
            let cent = body.mass_kg * v[2] * v[2];
            let mut f = [0.0; 3];
            for d in 0..3 {
                f[d] = r[d] + w[d] - (0..3).map(|k| damping[d][k] * v[k]).sum::<f64>();
            }
            f[0] += cent * rx;
            f[1] += cent * rz;
            solve_adjugate(&add(&body.mass_matrix(q[2]), &a_mat), f)
        };
        let (mut q, mut v) = (q0, v0);
        let lin =
            |x: [f64; 3], d: [f64; 3], h: f64| [x[0] + h * d[0], x[1] + h * d[1], x[2] + h * d[2]];
        for i in 0..self.sea.grid.len() {
            let bad = || {
                PlanarError::NoEquilibrium(format!(
                    "the free motion became non-finite at t = {} s",
                    i as f64 * dt
                ))
            };
            let a1 = accel(q, v).ok_or_else(bad)?;
            let (q2, v2) = (lin(q, v, 0.5 * dt), lin(v, a1, 0.5 * dt));
            let a2 = accel(q2, v2).ok_or_else(bad)?;
            let (q3, v3) = (lin(q, v2, 0.5 * dt), lin(v, a2, 0.5 * dt));
            let a3 = accel(q3, v3).ok_or_else(bad)?;
            let (q4, v4) = (lin(q, v3, dt), lin(v, a3, dt));
            let a4 = accel(q4, v4).ok_or_else(bad)?;
            for d in 0..3 {
                q[d] += dt / 6.0 * (v[d] + 2.0 * v2[d] + 2.0 * v3[d] + v4[d]);
                v[d] += dt / 6.0 * (a1[d] + 2.0 * a2[d] + 2.0 * a3[d] + a4[d]);
            }
            sink(q, v);
        }
        Ok(())
    }

    /// Simulates the record of `wave` (with the slow drift of `components`, when given and the
    /// case has a drift table), calling `sink` with every output sample.
    ///
    /// # Errors
    /// [`PlanarError::NoEquilibrium`] without a static equilibrium or when the response becomes
    /// non-finite.
    pub fn stream(
        &self,
        wave: &WaveSet,
        components: Option<&Components>,
        sink: &mut dyn FnMut(&PlanarSample),
    ) -> Result<PlanarSummary, PlanarError> {
        let p = &self.model;
        let n2 = self.fine.len();
        let n = n2 / 2;
        let dt = self.sea.grid.dt();
        let mut bufs = self
            .buffers
            .lock()
            .map(|mut b| b.pop())
            .unwrap_or(None)
            .unwrap_or_default();
        let Buffers {
            phasors,
            spec,
            scratch,
            eta,
            excitation: x_records,
            channels: uw,
            drift,
        } = &mut bufs;
        phasors.clear();
        phasors.extend(wave.amplitudes.iter().zip(&wave.phases).map(|(&a, &ph)| {
            if a == 0.0 {
                Complex64::new(0.0, 0.0)
            } else {
                Complex64::from_polar(a, ph)
            }
        }));
        self.synth(phasors, |_| Complex64::new(1.0, 0.0), spec, scratch, eta);
        // seed-independent transfer functions: computed once for the simulator's component set
        let fresh;
        let tf: &Transfer = match self.transfer.get() {
            Some(t) if t.fits(wave) => t,
            Some(_) => {
                fresh = Transfer::new(p, wave);
                &fresh
            }
            None => {
                let t = self.transfer.get_or_init(|| Transfer::new(p, wave));
                if t.fits(wave) {
                    t
                } else {
                    fresh = Transfer::new(p, wave);
                    &fresh
                }
            }
        };
        for (d, rec) in x_records.iter_mut().enumerate() {
            self.synth(phasors, |i| tf.excitation[i][d], spec, scratch, rec);
        }
        // drag strips: the wave velocity channels of each, one series per channel (a channel
        // outside the strip's normal plane, w of a vertical strip or u of a strip along x, is
        // never read and not synthesised)
        let drag_strips = &tf.drag_strips;
        let planes = &tf.planes;
        let channels = &tf.channels;
        uw.resize_with(tf.channel_count, Vec::new);
        for (qi, kin) in tf.kinematics.iter().enumerate() {
            for comp in 0..2 {
                let Some(ch) = channels[qi][comp] else {
                    continue;
                };
                let h = |i: usize| if comp == 0 { kin[i].0 } else { kin[i].1 };
                self.synth(phasors, h, spec, scratch, &mut uw[ch]);
            }
        }
        drift.clear();
        drift.resize(n2, 0.0);
        let mut mean_drift = 0.0;
        if let (Some(table), Some(c)) = (p.drift(), components) {
            mean_drift = table.mean_force(c);
            if p.slow_drift().is_some() {
                DriftSynthesizer::new(self.fine).force(table, c, drift);
            } else {
                // the far-field estimate: the mean only
                drift.fill(mean_drift);
            }
        }
        let all_vertical = planes.iter().all(|pl| *pl == NormalPlane::Horizontal);
        let (eta, x_records, uw, drift) = (&*eta, &*x_records, &*uw, &*drift);
        let wave_velocity = |j: usize, qi: usize| -> [f64; 2] {
            let c = channels[qi];
            [
                c[0].map_or(0.0, |ch| uw[ch][j]),
                c[1].map_or(0.0, |ch| uw[ch][j]),
            ]
        };
        let uc = p.current_m_s();
        let rho = p.rho();
        let coefficients: Vec<f64> = drag_strips
            .iter()
            .map(|&si| p.strips()[si].drag_coefficient(rho))
            .collect();
        // every drag strip vertical (a column's): (½ ρ Cd D dl, z, its u series) per strip,
        // the strips' drag summed in LANES partial sums (strip k into sum k mod LANES, then
        // added pairwise): the general loop's operations per strip in another order of the sum
        // (whose contributions to heave are +0.0, so its heave sum is +0.0)
        let vertical: Option<Vec<(f64, f64, &[f64])>> = all_vertical.then(|| {
            drag_strips
                .iter()
                .enumerate()
                .map(|(qi, &si)| {
                    let ch = channels[qi][0].expect("a vertical strip's u is synthesised");
                    (coefficients[qi], p.strips()[si].z_m, uw[ch].as_slice())
                })
                .collect()
        });
        let drag = |j: usize, v: [f64; 3]| -> [f64; 3] {
            if let Some(vertical) = &vertical {
                let mut fx_sum = [0.0; LANES];
                let mut my_sum = [0.0; LANES];
                let chunks = vertical.chunks_exact(LANES);
                let tail = chunks.remainder();
                let mut strip = |l: usize, &(c, z, u): &(f64, f64, &[f64])| {
                    let rel = u[j] + uc - (v[0] + v[2] * z);
                    let fx = c * rel.abs() * rel;
                    fx_sum[l] += fx;
                    my_sum[l] += fx * z;
                };
                for chunk in chunks {
                    for (l, s) in chunk.iter().enumerate() {
                        strip(l, s);
                    }
                }
                for (l, s) in tail.iter().enumerate() {
                    strip(l, s);
                }
                let total = |x: [f64; LANES]| (x[0] + x[1]) + (x[2] + x[3]);
                return [total(fx_sum), 0.0, total(my_sum)];
            }
            let mut out = [0.0; 3];
            for (qi, &si) in drag_strips.iter().enumerate() {
                let s = &p.strips()[si];
                let wv = wave_velocity(j, qi);
                let rel = [
                    wv[0] + uc - (v[0] + v[2] * s.z_m),
                    wv[1] - (v[1] - v[2] * s.x_m),
                ];
                let f = planes[qi].drag(s, coefficients[qi], rel);
                for d in 0..3 {
                    out[d] += f[d];
                }
            }
            out
        };
        // mean drag on the resting hull and the drag's linear surge damping, averaged over the
        // record's output samples (every other point of the Δt/2 grid: the record is periodic,
        // so both sets sample the same mean; half the work of the whole grid)
        let mut mean_drag = [0.0; 3];
        let mut lin_c = 0.0;
        let lin_factor: Vec<f64> = drag_strips
            .iter()
            .map(|&si| {
                let s = &p.strips()[si];
                2.0 * s.drag_coefficient(rho) * s.normal()[0][0]
            })
            .collect();
        // (the sums divided by n once, at the end)
        for j in (0..n2).step_by(2) {
            let f = drag(j, [0.0; 3]);
            for d in 0..3 {
                mean_drag[d] += f[d];
            }
            for (qi, c) in lin_factor.iter().enumerate() {
                let u = wave_velocity(j, qi)[0] + uc;
                lin_c += c * u.abs();
            }
        }
        for m in &mut mean_drag {
            *m /= n as f64;
        }
        lin_c /= n as f64;
        let q_drift = [mean_drag[0] + mean_drift, mean_drag[1], mean_drag[2]];
        // with no drag strips the current load is zero too (Cd = 0 everywhere)
        let eq = p.equilibrium_under(q_drift, true)?;
        let lin = p.linearise(eq);
        let total_mass = add(&lin.mass, &lin.added_mass);
        let damping: Mat3 = add(p.linear_damping(), &p.wind().damping());
        let surge_mode = super::modes::modes(&total_mass, &lin.stiffness, p.lever_m())?
            .into_iter()
            .next()
            .ok_or_else(|| PlanarError::NoEquilibrium("no modes".into()))?;
        let wn = surge_mode.omega_rad_s;
        let zeta = (damping[0][0] + lin_c) / (2.0 * total_mass[0][0] * wn);
        let transient = self.transient.seconds(zeta, wn);
        let n_tr = (transient / dt - 1e-9).ceil().max(0.0) as usize;
        let a_mat = lin.added_mass;
        let body = *p.body();
        let table = TendonTable::new(p);
        // `tendons`: the groups' states at (q, rot) when the caller has them (an output
        // sample's, for the next step's stage 1)
        let accel_with =
            |j: usize,
             q: [f64; 3],
             v: [f64; 3],
             rad: Option<&[f64; 3]>,
             rot: Rotation,
             tendons: Option<&[TendonState; MAX_DISTINCT_TENDONS]>| {
                // one sin/cos of the pitch (`rot`, of q[2]) for the body, the fairleads and the
                // member ends
                let r = match (&table, tendons) {
                    (Some(tb), Some(st)) => tb.restoring(p, q, rot, st),
                    (Some(tb), None) => tb.restoring(p, q, rot, &tb.states(q, rot)),
                    (None, _) => p.restoring_rotated(q, rot),
                };
                let w = p.wind().load_rotated(rot);
                let dr = drag(j, v);
                let (rx, rz) = body.cg_offset_rotated(rot);
                let cent = body.mass_kg * v[2] * v[2];
                let mut f = [0.0; 3];
                for d in 0..3 {
                    f[d] = r[d] + w[d] + x_records[d][j] + dr[d]
                        - (0..3).map(|k| damping[d][k] * v[k]).sum::<f64>();
                }
                if let Some(rad) = rad {
                    for d in 0..3 {
                        f[d] += rad[d];
                    }
                }
                f[0] += drift[j] + cent * rx;
                f[1] += cent * rz;
                let m = add(&body.mass_matrix_rotated(rot), &a_mat);
                solve_adjugate(&m, f)
            };
        let accel = |j: usize, q: [f64; 3], v: [f64; 3]| {
            accel_with(j, q, v, None, Rotation::of_series(q[2]), None)
        };
        // radiation memory (potential flow): complex states z, ż = p z + q̇_col (module doc of
        // super::potential::retardation), stepped by the same RK4 stages
        let states: Vec<State> = self
            .memory
            .as_ref()
            .map(|m| m.state_list())
            .unwrap_or_default();
        let ns = states.len();
        let mut z = vec![Complex64::new(0.0, 0.0); ns];
        let mut zs = vec![Complex64::new(0.0, 0.0); ns];
        let mut kacc = vec![Complex64::new(0.0, 0.0); ns];
        let rad_force = |z: &[Complex64]| -> [f64; 3] {
            let mut f = [0.0; 3];
            for (s, zr) in states.iter().zip(z) {
                f[s.row] -= s.b * zr.re + s.c * zr.im;
            }
            f
        };
        let mut step_memory = |j: usize,
                               q: &mut [f64; 3],
                               v: &mut [f64; 3],
                               z: &mut [Complex64],
                               rot1: Rotation,
                               tendons1: Option<&[TendonState; MAX_DISTINCT_TENDONS]>|
         -> Option<()> {
            // the shared RK4 step (crate::sea::stepping), the memory states stepped by the same
            // stages: stage 1 reads z (its part is done before the step: it needs only the
            // starting z and v), the later stages their zs; each leaves the next stage's zs
            // (the last, z itself)
            let rad1 = rad_force(z);
            let v1 = *v;
            for r in 0..ns {
                let k = states[r].pole * z[r] + v1[states[r].col];
                kacc[r] = k;
                zs[r] = z[r] + k * (0.5 * dt);
            }
            rk4_step(
                j,
                n2,
                dt,
                q,
                v,
                |i, qs, vs| accel_with(i, *qs, *vs, Some(&rad1), rot1, tendons1),
                |stage, i, qs, vs| {
                    let rot = Rotation::of_series(qs[2]);
                    let a = accel_with(i, *qs, *vs, Some(&rad_force(&zs)), rot, None)?;
                    for r in 0..ns {
                        let k = states[r].pole * zs[r] + vs[states[r].col];
                        match stage {
                            1 => {
                                kacc[r] += k * 2.0;
                                zs[r] = z[r] + k * (0.5 * dt);
                            }
                            2 => {
                                kacc[r] += k * 2.0;
                                zs[r] = z[r] + k * dt;
                            }
                            _ => z[r] += (kacc[r] + k) * (dt / 6.0),
                        }
                    }
                    Some(a)
                },
            )
        };
        // `rot1`: the rotation of the step's starting pitch q[2] and `tendons1` the groups'
        // states there (an output sample's tensions have them already)
        let step = |j: usize,
                    q: &mut [f64; 3],
                    v: &mut [f64; 3],
                    rot1: Rotation,
                    tendons1: Option<&[TendonState; MAX_DISTINCT_TENDONS]>|
         -> Option<()> {
            rk4_step(
                j,
                n2,
                dt,
                q,
                v,
                |i, qs, vs| accel_with(i, *qs, *vs, None, rot1, tendons1),
                |_, i, qs, vs| accel(i, *qs, *vs),
            )
        };
        let diverged = |t: f64| {
            PlanarError::NoEquilibrium(format!(
                "the planar response became non-finite at t = {t} s"
            ))
        };
        let mut q = eq.q();
        let mut v = [0.0; 3];
        let mut j = startup_index(n_tr, n2);
        let mut advance =
            |j: usize,
             q: &mut [f64; 3],
             v: &mut [f64; 3],
             rot1: Rotation,
             tendons1: Option<&[TendonState; MAX_DISTINCT_TENDONS]>| {
                if ns == 0 {
                    step(j, q, v, rot1, tendons1)
                } else {
                    step_memory(j, q, v, &mut z, rot1, tendons1)
                }
            };
        for i in 0..n_tr {
            let rot = Rotation::of_series(q[2]);
            advance(j, &mut q, &mut v, rot, None)
                .ok_or_else(|| diverged(-((n_tr - i) as f64) * dt))?;
            j = (j + 2) % n2;
        }
        let ng = p.tendons().len();
        let mut acc = [Acc::default(); 3];
        let mut tacc = vec![Acc::default(); ng];
        let mut slack = vec![0usize; ng];
        let mut sample = PlanarSample {
            t: 0.0,
            eta: 0.0,
            q,
            v,
            tension: vec![0.0; ng],
        };
        for i in 0..n {
            let jj = 2 * i;
            if !(q.iter().chain(v.iter()).all(|x| x.is_finite())) {
                return Err(diverged(i as f64 * dt));
            }
            let rot = Rotation::of_series(q[2]);
            sample.t = i as f64 * dt;
            sample.eta = eta[jj];
            sample.q = q;
            sample.v = v;
            // the groups' states here serve the sample and the next step's stage 1
            let states = table.as_ref().map(|tb| tb.states(q, rot));
            for (g, t) in p.tendons().iter().enumerate() {
                let (tension, is_slack) = match (&table, &states) {
                    (Some(tb), Some(st)) => (st[tb.group[g]].tension, st[tb.group[g]].slack),
                    _ => {
                        let f = t.at_rotated(q, rot);
                        (f.tension_n, f.slack)
                    }
                };
                sample.tension[g] = tension;
                tacc[g].push(tension);
                if is_slack {
                    slack[g] += 1;
                }
            }
            for d in 0..3 {
                acc[d].push(q[d]);
            }
            sink(&sample);
            advance(jj, &mut q, &mut v, rot, states.as_ref())
                .ok_or_else(|| diverged(i as f64 * dt))?;
        }
        let summary = PlanarSummary {
            static_position: eq.q(),
            mean_drag,
            mean_drift_n: mean_drift,
            transient_s: n_tr as f64 * dt,
            zeta_effective: zeta,
            steps: n_tr + n,
            surge: acc[0].stats(),
            heave: acc[1].stats(),
            pitch: acc[2].stats(),
            tendons: p
                .tendons()
                .iter()
                .enumerate()
                .map(|(g, t)| {
                    let s = tacc[g].stats();
                    TendonRecordStats {
                        name: t.name.clone(),
                        tension: s,
                        slack_s: slack[g] as f64 * dt,
                        stress_std_mpa: s.std / t.steel_area_m2 / 1e6,
                    }
                })
                .collect(),
        };
        if let Ok(mut pool) = self.buffers.lock() {
            pool.push(bufs);
        }
        Ok(summary)
    }
}
