//! Reproducible synthesis of an irregular sea record from a spectrum.
//!
//! # Convention
//!
//! - The record is periodic with period T = `duration_s`; dω = 2π / T; components k = 1..K with
//!   ω_k = k dω and K = floor(ω_max / dω).
//! - η(t) = Σ_k A_k cos(ω_k t + φ_k) with A_k = √(2 S(ω_k) dω) ([`Amplitudes::Deterministic`],
//!   the default) or A_k = √(2 S(ω_k) dω) √(−ln U_k) ([`Amplitudes::Rayleigh`]: Rayleigh
//!   distributed with E[A_k²] = 2 S(ω_k) dω).
//! - Phases φ_k = 2π U_k from the ChaCha20 generator of `rand_chacha` 0.9 (`ChaCha20Rng`, a portable,
//!   documented stream) seeded by `seed_from_u64(seed)`: first K draws for the phases
//!   (k = 1..K), then, for Rayleigh amplitudes, K more draws for the amplitudes. A draw is one
//!   `next_u64`; its top 53 bits b give U = b 2⁻⁵³ ∈ [0, 1) for phases and
//!   U = (b + 1) 2⁻⁵³ ∈ (0, 1] for amplitudes. Or phases given ([`Phases::Given`]: K radians for
//!   k = 1..K, e.g. from another tool).
//! - The output grid is t_j = j Δt, j = 0..N−1, N = T / Δt (an integer), so that
//!   ω_k t_j = 2π k j / N and the record is evaluated exactly by one inverse real FFT of length N
//!   ([`Synthesizer`], plans and buffers reused). Over one period the record's mean is 0 and its
//!   mean square Σ A_k² / 2 exactly (to rounding).
//! - The density S is a sea spectrum ([`Components::new`]) or a table, interpolated linearly
//!   and zero outside it ([`Components::from_table`]: the stress PSDs of the fatigue tests, a
//!   response spectrum from another tool). A table's components stop below the Nyquist
//!   frequency (k < N/2), so that the mean square is Σ A_k² / 2 for every phase.
//!
//! # Seeding
//!
//! One scheme for every record the crate synthesises (a `sea` run, the records of a fatigue
//! or extremes study, the tests' Gaussian records): the phases of a record come from
//! `ChaCha20Rng::seed_from_u64(seed)` as above. A study derives the seed of each of its
//! records from the study seed with [`task_seed`] (three rounds of the SplitMix64 finaliser
//! [`mix64`]), so a record depends only on (study seed, sea state, seed index), never on
//! threads, task order or shards. Both steps are portable: the same numbers on every platform,
//! thread count and Rust version (pinned by `seeds_are_portable` against an independent Python
//! implementation).

use super::spectrum::Spectrum;
use super::SeaError;
use crate::validate::{positive, InvalidParameter};
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use realfft::num_complex::Complex64;
use realfft::{ComplexToReal, RealFftPlanner};
use serde::Serialize;
use std::f64::consts::PI;
use std::sync::Arc;

/// The name of the phase generator, as reported in results.
pub const RNG_NAME: &str = "ChaCha20Rng (rand_chacha 0.9), seed_from_u64";

const GOLDEN: u64 = 0x9e37_79b9_7f4a_7c15;

/// The SplitMix64 finaliser (Stafford's "mix13"; Steele, Lea & Flood 2014).
#[inline]
pub fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The seed of task (sea state `sea_state`, seed `seed_index`) of a study with seed
/// `study_seed`: `mix64(mix64(mix64(study_seed) ^ (sea_state + 1) · G) ^ (seed_index + 1) · G)`
/// with G = 0x9e3779b97f4a7c15 and wrapping u64 arithmetic. It depends only on these three
/// numbers, never on threads, task order or shards.
///
/// ```
/// use tlp_surge::sea::task_seed;
/// assert_ne!(task_seed(1, 0, 0), task_seed(1, 0, 1));
/// assert_ne!(task_seed(1, 0, 1), task_seed(1, 1, 0));
/// assert_eq!(task_seed(7, 3, 5), task_seed(7, 3, 5));
/// ```
pub fn task_seed(study_seed: u64, sea_state: usize, seed_index: usize) -> u64 {
    let a = mix64(study_seed) ^ (sea_state as u64).wrapping_add(1).wrapping_mul(GOLDEN);
    mix64(mix64(a) ^ (seed_index as u64).wrapping_add(1).wrapping_mul(GOLDEN))
}

/// How the component amplitudes are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Amplitudes {
    /// A_k = √(2 S(ω_k) dω) (default).
    #[default]
    Deterministic,
    /// A_k Rayleigh distributed with E[A_k²] = 2 S(ω_k) dω.
    Rayleigh,
}

impl std::str::FromStr for Amplitudes {
    type Err = SeaError;
    fn from_str(s: &str) -> Result<Self, SeaError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "deterministic" => Ok(Amplitudes::Deterministic),
            "rayleigh" => Ok(Amplitudes::Rayleigh),
            _ => Err(SeaError::UnknownName {
                what: "amplitudes",
                given: s.to_string(),
                expected: "deterministic, rayleigh",
            }),
        }
    }
}

/// Where the phases come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Phases {
    /// Drawn from ChaCha20 seeded with this value.
    Seed(u64),
    /// Given: K phases [rad] for k = 1..K.
    Given(Vec<f64>),
}

/// Most samples a record may have (memory: the response keeps about 2 × 8 × (Q + 4) bytes per
/// sample, Q the drag points).
pub const MAX_SAMPLES: usize = 4_000_000;

/// The record's grid; see [`Grid::new`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Grid {
    duration: f64,
    dt: f64,
    n: usize,
}

impl Grid {
    /// Record length T = `duration_s` [s] and output step `dt_s` [s]; T / Δt must be an integer
    /// (to 1e-9 relative) from 2 to [`MAX_SAMPLES`].
    ///
    /// # Errors
    /// [`SeaError::Invalid`] naming `duration` or `dt`.
    pub fn new(duration_s: f64, dt_s: f64) -> Result<Self, SeaError> {
        positive("duration", duration_s, "a finite number > 0 s")?;
        positive("dt", dt_s, "a finite number > 0 s")?;
        let ratio = duration_s / dt_s;
        let n = ratio.round();
        if n < 2.0 || (ratio - n).abs() > 1e-9 * ratio || n > MAX_SAMPLES as f64 {
            return Err(InvalidParameter::new(
                "dt",
                dt_s,
                "a divisor of duration giving 2 to 4000000 samples (duration / dt an integer)",
            )
            .into());
        }
        Ok(Self {
            duration: duration_s,
            dt: duration_s / n,
            n: n as usize,
        })
    }
    /// Record length T [s].
    pub fn duration(&self) -> f64 {
        self.duration
    }
    /// Output step Δt = T / N [s].
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Number of samples N.
    pub fn len(&self) -> usize {
        self.n
    }
    /// Always false (N >= 2).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
    /// Frequency spacing dω = 2π / T [rad/s].
    pub fn d_omega(&self) -> f64 {
        2.0 * PI / self.duration
    }
    /// Nyquist frequency π / Δt [rad/s].
    pub fn nyquist(&self) -> f64 {
        PI / self.dt
    }
    /// The same record on a grid `factor` times finer.
    pub fn refined(&self, factor: usize) -> Grid {
        Grid {
            duration: self.duration,
            dt: self.duration / (self.n * factor) as f64,
            n: self.n * factor,
        }
    }
}

/// The wave components of one record: ω_k = k dω, amplitudes A_k [m], phases φ_k [rad].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Components {
    d_omega: f64,
    omega_max: f64,
    seed: Option<u64>,
    amplitudes: Vec<f64>,
    phases: Vec<f64>,
    density: Vec<f64>,
}

/// Fraction of m0 that ω_max must keep.
pub const MIN_ENERGY_FRACTION: f64 = 0.99;

impl Components {
    /// Draws the components of `spectrum` for a record on `grid` up to `omega_max` [rad/s].
    ///
    /// # Errors
    /// [`SeaError::OmegaMax`] when `omega_max` is above the Nyquist frequency π/Δt, below dω,
    /// or below the frequency holding 99 % of m0; [`SeaError::PhasesLength`] when given phases
    /// are not K; [`SeaError::Invalid`] naming `phases` for a non-finite phase;
    /// [`SeaError::RayleighNeedsSeed`] for Rayleigh amplitudes with given phases.
    pub fn new(
        spectrum: &Spectrum,
        grid: &Grid,
        omega_max: f64,
        amplitudes: Amplitudes,
        phases: &Phases,
    ) -> Result<Self, SeaError> {
        positive("omega_max", omega_max, "a finite number > 0 rad/s")?;
        if matches!(phases, Phases::Given(_)) && amplitudes == Amplitudes::Rayleigh {
            // Rayleigh amplitudes come from the seed's generator, not from a phases file.
            return Err(SeaError::RayleighNeedsSeed);
        }
        let fraction = spectrum.energy_fraction_below(omega_max);
        if omega_max > grid.nyquist() * (1.0 + 1e-12)
            || fraction < MIN_ENERGY_FRACTION
            || omega_max < grid.d_omega()
        {
            let lowest = lowest_omega_max(spectrum);
            return Err(SeaError::OmegaMax {
                omega_max,
                lowest: lowest.max(grid.d_omega()),
                nyquist: grid.nyquist(),
            });
        }
        let dw = grid.d_omega();
        let k_max = ((omega_max / dw) * (1.0 + 1e-12)).floor() as usize;
        let k_max = k_max.min(grid.len() / 2);
        Self::drawn(
            |w| spectrum.density(w),
            dw,
            k_max,
            omega_max,
            amplitudes,
            phases,
        )
    }

    /// Draws the components of the one-sided density tabulated at `omega` [rad/s] (`density`
    /// [unit² s/rad], linear between the points, 0 outside them) for a record on `grid`: every
    /// k dω up to the table's last frequency, below the Nyquist frequency (k < N/2).
    ///
    /// ```
    /// use tlp_surge::sea::{Amplitudes, Components, Grid, Phases, Synthesizer};
    /// let (w, s) = ([0.5, 1.0, 1.5], [0.0, 2.0, 0.0]); // a triangle, m0 = 1
    /// let grid = Grid::new(4000.0, 0.5)?;
    /// let c = Components::from_table(&w, &s, &grid, Amplitudes::Deterministic, &Phases::Seed(3))?;
    /// assert!((c.discrete_m0() - 1.0).abs() < 1e-6);
    /// let mut x = vec![0.0; grid.len()];
    /// Synthesizer::new(grid).elevation(&c, &mut x);
    /// let var = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
    /// assert!((var - c.variance()).abs() < 1e-12 * var);
    /// # Ok::<(), tlp_surge::sea::SeaError>(())
    /// ```
    ///
    /// # Errors
    /// [`SeaError::DensityTable`] for lengths that differ or are below 2; [`SeaError::Invalid`]
    /// naming `omega` (finite, >= 0, strictly increasing) or `density` (finite, >= 0); as
    /// [`Components::new`] for the phases.
    pub fn from_table(
        omega: &[f64],
        density: &[f64],
        grid: &Grid,
        amplitudes: Amplitudes,
        phases: &Phases,
    ) -> Result<Self, SeaError> {
        if omega.len() != density.len() || omega.len() < 2 {
            return Err(SeaError::DensityTable {
                omegas: omega.len(),
                values: density.len(),
            });
        }
        check_frequencies("omega", omega)?;
        if let Some(v) = density.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
            return Err(InvalidParameter::new("density", *v, "finite numbers >= 0").into());
        }
        if matches!(phases, Phases::Given(_)) && amplitudes == Amplitudes::Rayleigh {
            return Err(SeaError::RayleighNeedsSeed);
        }
        let dw = grid.d_omega();
        let top = omega[omega.len() - 1];
        let k_max = (((top / dw) * (1.0 + 1e-12)).floor() as usize).min((grid.len() - 1) / 2);
        Self::drawn(
            |w| crate::numeric::interpolate::linear(omega, density, w),
            dw,
            k_max,
            top.min(k_max as f64 * dw),
            amplitudes,
            phases,
        )
    }

    /// The components k = 1..`k_max` of density `s` with their amplitudes and phases.
    fn drawn(
        s: impl Fn(f64) -> f64,
        dw: f64,
        k_max: usize,
        omega_max: f64,
        amplitudes: Amplitudes,
        phases: &Phases,
    ) -> Result<Self, SeaError> {
        let density: Vec<f64> = (1..=k_max).map(|k| s(k as f64 * dw)).collect();
        let mut amps: Vec<f64> = density.iter().map(|s| (2.0 * s * dw).sqrt()).collect();
        let (phs, seed) = match phases {
            Phases::Given(p) => {
                if p.len() != k_max {
                    return Err(SeaError::PhasesLength {
                        given: p.len(),
                        expected: k_max,
                    });
                }
                if let Some(bad) = p.iter().find(|x| !x.is_finite()) {
                    return Err(
                        InvalidParameter::new("phases", *bad, "finite numbers (radians)").into(),
                    );
                }
                (p.clone(), None)
            }
            Phases::Seed(seed) => {
                let mut rng = ChaCha20Rng::seed_from_u64(*seed);
                let phs: Vec<f64> = (0..k_max)
                    .map(|_| 2.0 * PI * unit_open_above(rng.next_u64()))
                    .collect();
                if amplitudes == Amplitudes::Rayleigh {
                    for a in &mut amps {
                        *a *= (-unit_open_below(rng.next_u64()).ln()).sqrt();
                    }
                }
                (phs, Some(*seed))
            }
        };
        Ok(Self {
            d_omega: dw,
            omega_max,
            seed,
            amplitudes: amps,
            phases: phs,
            density,
        })
    }

    /// Number of components K.
    pub fn len(&self) -> usize {
        self.amplitudes.len()
    }
    /// True when K = 0 (never for a validated record).
    pub fn is_empty(&self) -> bool {
        self.amplitudes.is_empty()
    }
    /// dω [rad/s].
    pub fn d_omega(&self) -> f64 {
        self.d_omega
    }
    /// ω_max asked for [rad/s].
    pub fn omega_max(&self) -> f64 {
        self.omega_max
    }
    /// The seed, when the phases were drawn.
    pub fn seed(&self) -> Option<u64> {
        self.seed
    }
    /// ω_k = k dω [rad/s] of component index i (k = i + 1).
    pub fn omega(&self, i: usize) -> f64 {
        (i + 1) as f64 * self.d_omega
    }
    /// Amplitudes A_k [m], k = 1..K.
    pub fn amplitudes(&self) -> &[f64] {
        &self.amplitudes
    }
    /// Phases φ_k [rad], k = 1..K.
    pub fn phases(&self) -> &[f64] {
        &self.phases
    }
    /// S(ω_k) [m² s/rad], k = 1..K.
    pub fn density(&self) -> &[f64] {
        &self.density
    }
    /// Σ S(ω_k) dω [m²]: the variance of a deterministic-amplitude record.
    pub fn discrete_m0(&self) -> f64 {
        self.density.iter().sum::<f64>() * self.d_omega
    }
    /// Σ ω_k² S(ω_k) dω [m² (rad/s)²].
    pub fn discrete_m2(&self) -> f64 {
        self.density
            .iter()
            .enumerate()
            .map(|(i, s)| self.omega(i).powi(2) * s)
            .sum::<f64>()
            * self.d_omega
    }
    /// Σ A_k² / 2 [m²]: the record's variance over one period.
    pub fn variance(&self) -> f64 {
        0.5 * self.amplitudes.iter().map(|a| a * a).sum::<f64>()
    }

    /// Direct summation Re Σ_k A_k H_k e^{i(ω_k t + φ_k)} at time `t` [s] for a transfer
    /// function `h(i, ω_k)` (1 for the elevation). O(K); the oracle of the FFT path.
    pub fn evaluate(&self, t: f64, h: &dyn Fn(usize, f64) -> Complex64) -> f64 {
        (0..self.len())
            .map(|i| {
                let w = self.omega(i);
                let c = h(i, w) * Complex64::from_polar(self.amplitudes[i], w * t + self.phases[i]);
                c.re
            })
            .sum()
    }
}

/// The lowest ω_max keeping 99 % of m0 (bisection).
fn lowest_omega_max(spectrum: &Spectrum) -> f64 {
    let (mut lo, mut hi) = (0.0, 50.0 * spectrum.omega_peak());
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if spectrum.energy_fraction_below(mid) < MIN_ENERGY_FRACTION {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

fn unit_open_above(x: u64) -> f64 {
    (x >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

fn unit_open_below(x: u64) -> f64 {
    ((x >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Inverse real FFT evaluation of component sums on a grid, with the plan and buffer reused.
///
/// ```
/// use tlp_surge::sea::{Amplitudes, Components, Gamma, Grid, Phases, Renormalise, Spectrum,
///     SpectrumKind, SpectrumSpec, Synthesizer};
/// let s = Spectrum::new(SpectrumSpec { kind: SpectrumKind::Jonswap, hs_m: 6.0, tp_s: 10.0,
///     gamma: Gamma::Value(3.3), renormalise: Renormalise::No })?;
/// let grid = Grid::new(600.0, 0.5)?;
/// let c = Components::new(&s, &grid, 3.0, Amplitudes::Deterministic, &Phases::Seed(1))?;
/// let mut syn = Synthesizer::new(grid);
/// let mut eta = vec![0.0; grid.len()];
/// syn.elevation(&c, &mut eta);
/// let var = eta.iter().map(|e| e * e).sum::<f64>() / eta.len() as f64;
/// assert!((var - c.discrete_m0()).abs() < 1e-12 * var);
/// # Ok::<(), tlp_surge::sea::SeaError>(())
/// ```
pub struct Synthesizer {
    grid: Grid,
    plan: Arc<dyn ComplexToReal<f64>>,
    spectrum: Vec<Complex64>,
    scratch: Vec<Complex64>,
    /// The phasors of [`Synthesizer::transfer`]'s components (reused).
    phasors: Vec<Complex64>,
}

impl std::fmt::Debug for Synthesizer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Synthesizer")
            .field("grid", &self.grid)
            .finish()
    }
}

impl Synthesizer {
    /// Plans the inverse FFT for `grid`.
    pub fn new(grid: Grid) -> Self {
        let plan = RealFftPlanner::<f64>::new().plan_fft_inverse(grid.len());
        let spectrum = plan.make_input_vec();
        let scratch = plan.make_scratch_vec();
        Self {
            grid,
            plan,
            spectrum,
            scratch,
            phasors: Vec::new(),
        }
    }
    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// η(t_j) into `out` (length N).
    ///
    /// # Panics
    /// If `out.len()` is not N or the record has more components than N/2 (programmer errors:
    /// [`Components::new`] caps K at N/2 of its grid).
    pub fn elevation(&mut self, c: &Components, out: &mut [f64]) {
        self.transfer(c, &|_, _| Complex64::new(1.0, 0.0), out);
    }

    /// The phasors A_k e^{iφ_k} of the components, as [`Synthesizer::transfer`] forms them.
    pub fn phasors(c: &Components) -> Vec<Complex64> {
        phasor_iter(c).collect()
    }

    /// [`Synthesizer::transfer`] for transfer values `h[i]` and phasors `z` of
    /// [`Synthesizer::phasors`] computed once (the same result, bit for bit).
    ///
    /// # Panics
    /// As [`Synthesizer::elevation`], or if `h` and `z` have different lengths.
    pub fn transfer_values(&mut self, z: &[Complex64], h: &[Complex64], out: &mut [f64]) {
        let n = self.grid.len();
        assert_eq!(out.len(), n, "output length must be the grid's N");
        assert_eq!(z.len(), h.len(), "one transfer value per component");
        assert!(z.len() <= n / 2, "more components than N/2");
        synthesise(
            self.plan.as_ref(),
            z,
            |i| h[i],
            &mut self.spectrum,
            &mut self.scratch,
            out,
        );
    }

    /// Re Σ_k A_k H_k e^{i(ω_k t_j + φ_k)} into `out` for a transfer function `h(i, ω_k)`.
    ///
    /// # Panics
    /// As [`Synthesizer::elevation`].
    pub fn transfer(
        &mut self,
        c: &Components,
        h: &dyn Fn(usize, f64) -> Complex64,
        out: &mut [f64],
    ) {
        let n = self.grid.len();
        assert_eq!(out.len(), n, "output length must be the grid's N");
        assert!(c.len() <= n / 2, "more components than N/2");
        self.phasors.clear();
        self.phasors.extend(phasor_iter(c));
        synthesise(
            self.plan.as_ref(),
            &self.phasors,
            |i| h(i, c.omega(i)),
            &mut self.spectrum,
            &mut self.scratch,
            out,
        );
    }
}

/// A_k e^{iφ_k} of every component, in order.
fn phasor_iter(c: &Components) -> impl Iterator<Item = Complex64> + '_ {
    c.amplitudes
        .iter()
        .zip(&c.phases)
        .map(|(&a, &p)| Complex64::from_polar(a, p))
}

/// The one inverse-FFT evaluation of a component sum, shared by [`Synthesizer`] and the planar
/// simulator ([`crate::planar`]): Re Σ_k h(i) z_i e^{iω_k t_j} (k = i + 1, ω_k t_j = 2π k j / n)
/// into `out` (n = the plan's length, `out` resized to n) for phasors z_i = A_k e^{iφ_k}.
/// Components with a zero phasor are skipped (h is not evaluated for them), components past
/// n/2 ignored; the Nyquist component (2k = n) contributes its real part. `spectrum` and
/// `scratch` are the FFT's buffers, sized here.
pub fn synthesise(
    plan: &dyn ComplexToReal<f64>,
    z: &[Complex64],
    h: impl Fn(usize) -> Complex64,
    spectrum: &mut Vec<Complex64>,
    scratch: &mut Vec<Complex64>,
    out: &mut [f64],
) {
    let n = plan.len();
    spectrum.clear();
    spectrum.resize(n / 2 + 1, Complex64::new(0.0, 0.0));
    scratch.resize(plan.get_scratch_len(), Complex64::new(0.0, 0.0));
    let zero = Complex64::new(0.0, 0.0);
    for (i, &zi) in z.iter().enumerate().take(n / 2) {
        if zi == zero {
            continue;
        }
        let v = h(i) * zi;
        let k = i + 1;
        spectrum[k] = if 2 * k == n {
            Complex64::new(v.re, 0.0)
        } else {
            0.5 * v
        };
    }
    plan.process_with_scratch(spectrum, out, scratch)
        .expect("buffer lengths come from the plan");
}

/// The frequency column of a table ([`Components::from_table`], the `[drift]` table): finite,
/// >= 0 rad/s and strictly increasing.
///
/// # Errors
/// [`SeaError::Invalid`] naming `name` and the first entry that is not.
pub(super) fn check_frequencies(name: &'static str, omega: &[f64]) -> Result<(), SeaError> {
    for (i, &w) in omega.iter().enumerate() {
        if !(w.is_finite() && w >= 0.0) {
            return Err(InvalidParameter::new(name, w, "finite numbers >= 0 rad/s").into());
        }
        if i > 0 && w <= omega[i - 1] {
            return Err(InvalidParameter::new(
                name,
                w,
                "strictly increasing (each entry above the one before it)",
            )
            .into());
        }
    }
    Ok(())
}
