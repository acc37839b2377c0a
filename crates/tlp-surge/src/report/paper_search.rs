//! The search for the spectral reading that reproduces the paper's printed numbers.
//!
//! Tabeshpour & Shoghi (2014, Section 5) read dominant frequencies and amplitudes off FFT
//! plots (Figs 6-12) without stating the record, the sampling, the window or the step of
//! their modified Euler (Heun) method. This module tries every combination of
//!
//! - record length T (20 s to 300 s in 0.5 s steps, then 350 s to 1000 s in 50 s steps),
//! - record start (0, 50, 100 and 200 s into the response),
//! - sampling step ds (0.01, 0.02, 0.05, 0.1 s; only whole multiples of the Heun step, since
//!   a fixed-step integrator is sampled at its own steps),
//! - Heun step h (0.005, 0.01, 0.02, 0.05, 0.1 s),
//! - window (rectangular or periodic Hann),
//! - how velocity and acceleration peaks are read ([`Derivatives`]: as ω and ω² times the
//!   displacement peak, as the paper's eqs for 1.13 and 1.32 do, or off their own spectra),
//!
//! reads each method's largest bin near the free frequency (free case) and near the perturbed
//! and the excitation frequency (forced case), and scores the setting by how many of the 31
//! printed values ([`targets`]) it reproduces. A record of T seconds sampled every ds holds
//! N = round(T / ds) + 1 samples and its bins are k 2π / (N ds) rad/s apart.
//!
//! # How a printed value counts as reproduced
//! The five printed readings (1.17, 1.19, 0.97, 1.13, 1.32) are reproduced when ours rounds to
//! them (|ours − printed| ≤ 0.005). The 26 percentages are computed as the paper evidently
//! computed them ([`paper_percent`]): from readings rounded to two decimals, the result cut
//! (not rounded) to two decimals; a percentage is reproduced when it then equals the printed
//! one. [`decode`] shows that every printed percentage is of that form.
//!
//! # Speed
//! Only the bins near the peaks are needed. HPM and the linear solution are finite cosine
//! series, so their bins are sums of closed-form geometric series (O(terms) per bin, exact);
//! the Heun responses are integrated once per step and their bins are direct DFT sums over the
//! record (x, v and a share the phasors). The Hann bins follow exactly from three rectangular
//! bins (X_hann(k) = X(k)/2 − X(k−1)/4 − X(k+1)/4 for the periodic window).

use crate::eom::{Duffing, State};
use crate::samples;
use crate::solve::hpm::forced::{HpmForced, RootSearch};
use crate::solve::hpm::free::HpmFree;
use crate::solve::integrate::{integrate, IntegratorConfig, Method};
use crate::solve::{CosineSeries, OutputGrid, Term};
use crate::spectral::{Procedure, SpectrumAnalyzer, Window};
use crate::Error;
use serde::Serialize;
use std::f64::consts::TAU;

/// How the velocity and acceleration peaks are read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum Derivatives {
    /// ω A and ω² A of the displacement peak (the paper's 1.17 × 0.97 = 1.13 m/s).
    FromDisplacement,
    /// The largest bin of the velocity's and the acceleration's own spectrum.
    OwnSpectrum,
}

/// One reading setting of the search.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Setting {
    /// Record length T [s].
    pub record: f64,
    /// Time of the record's first sample [s].
    pub start: f64,
    /// Sampling step ds [s].
    pub sampling: f64,
    /// Number of samples N = round(T / ds) + 1.
    pub samples: usize,
    /// Bin spacing 2π / (N ds) [rad/s].
    pub resolution: f64,
    /// Step of the modified Euler (Heun) method [s].
    pub heun_dt: f64,
    /// Window.
    pub window: Window,
    /// How velocity and acceleration peaks are read.
    pub derivatives: Derivatives,
}

/// One printed value the search tries to reproduce.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Target {
    /// Short name, e.g. "free HPM frequency" or "forced velocity amplitude, excitation, ODM".
    pub name: &'static str,
    /// The printed value (rad/s, m, m/s or m/s² for readings; percent for percentages).
    pub printed: f64,
    /// True for a percentage, false for a reading.
    pub percent: bool,
}

/// A setting with its score.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScoredSetting {
    /// The setting.
    pub setting: Setting,
    /// How many of the [`targets`] it reproduces.
    pub score: usize,
    /// Sum over the targets of |ours − printed| / tolerance (0.005 for readings, 0.5 percentage
    /// point for percentages), each capped at 10: the tie-break, smaller is closer.
    pub misfit: f64,
    /// Our value for each target, in the order of [`targets`].
    pub values: Vec<f64>,
}

/// How well the whole search did on one printed value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TargetOutcome {
    /// The target.
    pub target: Target,
    /// Number of settings that reproduce it.
    pub reproduced_by: usize,
    /// The value of the setting that comes closest.
    pub closest: f64,
    /// That setting.
    pub closest_setting: Setting,
}

/// The search's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SearchResults {
    /// Settings tried.
    pub settings: usize,
    /// Record lengths tried [s].
    pub records: Vec<f64>,
    /// Record starts tried [s].
    pub starts: Vec<f64>,
    /// Sampling steps tried [s].
    pub sampling: Vec<f64>,
    /// Heun steps tried [s].
    pub heun_steps: Vec<f64>,
    /// Heun steps dropped because the integration blew up, with the case ("free"/"forced").
    pub diverged: Vec<(f64, &'static str)>,
    /// The best settings, best first.
    pub best: Vec<ScoredSetting>,
    /// Per target: how many settings reproduce it and the closest value.
    pub outcomes: Vec<TargetOutcome>,
}

/// Record lengths of the search [s]: 20 to 300 s in 0.5 s steps, then 350 to 1000 s in 50 s.
pub fn search_records() -> Vec<f64> {
    let mut r: Vec<f64> = (0..=560).map(|i| 20.0 + 0.5 * i as f64).collect();
    r.extend((7..=20).map(|i| 50.0 * i as f64));
    r
}

/// Record starts of the search [s].
pub const STARTS: [f64; 4] = [0.0, 50.0, 100.0, 200.0];
/// Sampling steps of the search [s].
pub const SAMPLING: [f64; 3] = [0.01, 0.05, 0.1];
/// Heun steps of the search [s].
pub const HEUN_STEPS: [f64; 4] = [0.01, 0.02, 0.05, 0.1];
/// How many best settings are kept.
pub const BEST: usize = 5;
/// A reading counts as reproduced within this [rad/s, m, m/s, m/s²]: it rounds to the printed
/// two decimals.
pub const READING_TOLERANCE: f64 = 0.005;
/// Scale of a percentage miss in [`ScoredSetting::misfit`] [percentage points].
pub const PERCENT_SCALE: f64 = 0.5;

/// The paper's printed percentages, one row per sentence: (case, quantity, measure, peak,
/// HPM %, ODM %), in the order of Section 5. "ODM" (ordinary differential method) is the
/// paper's name for the linear solution (eps = 0). Thirteen sentences, 26 numbers.
pub const PRINTED: [(&str, &str, &str, &str, f64, f64); 13] = [
    (
        "free",
        "displacement",
        "frequency",
        "dominant",
        -1.68,
        -15.96,
    ),
    ("free", "velocity", "amplitude", "dominant", -2.6, -13.04),
    ("free", "velocity", "frequency", "dominant", -1.68, -15.96),
    (
        "free",
        "acceleration",
        "amplitude",
        "dominant",
        -2.96,
        -25.92,
    ),
    (
        "free",
        "acceleration",
        "frequency",
        "dominant",
        -1.68,
        -15.96,
    ),
    (
        "forced",
        "displacement",
        "amplitude",
        "perturbed",
        3.03,
        -3.03,
    ),
    (
        "forced",
        "displacement",
        "frequency",
        "perturbed",
        1.9,
        -4.76,
    ),
    (
        "forced",
        "displacement",
        "amplitude",
        "excitation",
        -2.94,
        -8.82,
    ),
    ("forced", "velocity", "amplitude", "perturbed", 2.85, -5.71),
    ("forced", "velocity", "frequency", "perturbed", 1.9, -7.4),
    (
        "forced",
        "velocity",
        "amplitude",
        "excitation",
        -4.34,
        -8.69,
    ),
    (
        "forced",
        "acceleration",
        "amplitude",
        "perturbed",
        2.63,
        -13.15,
    ),
    (
        "forced",
        "acceleration",
        "frequency",
        "perturbed",
        -0.92,
        -7.4,
    ),
];

/// Number of printed readings at the head of [`targets`] (the percentages follow).
pub const READINGS: usize = 5;

const READING_NAMES: [(&str, f64); READINGS] = [
    ("free HPM frequency [rad/s]", 1.17),
    ("free MEM (Heun) frequency [rad/s]", 1.19),
    ("free HPM displacement amplitude [m]", 0.97),
    ("free HPM velocity amplitude [m/s]", 1.13),
    ("free HPM acceleration amplitude [m/s²]", 1.32),
];

const PERCENT_NAMES: [&str; 26] = [
    "free displacement frequency, HPM [%]",
    "free displacement frequency, ODM [%]",
    "free velocity amplitude, HPM [%]",
    "free velocity amplitude, ODM [%]",
    "free velocity frequency, HPM [%]",
    "free velocity frequency, ODM [%]",
    "free acceleration amplitude, HPM [%]",
    "free acceleration amplitude, ODM [%]",
    "free acceleration frequency, HPM [%]",
    "free acceleration frequency, ODM [%]",
    "forced displacement amplitude, perturbed, HPM [%]",
    "forced displacement amplitude, perturbed, ODM [%]",
    "forced displacement frequency, perturbed, HPM [%]",
    "forced displacement frequency, perturbed, ODM [%]",
    "forced displacement amplitude, excitation, HPM [%]",
    "forced displacement amplitude, excitation, ODM [%]",
    "forced velocity amplitude, perturbed, HPM [%]",
    "forced velocity amplitude, perturbed, ODM [%]",
    "forced velocity frequency, perturbed, HPM [%]",
    "forced velocity frequency, perturbed, ODM [%]",
    "forced velocity amplitude, excitation, HPM [%]",
    "forced velocity amplitude, excitation, ODM [%]",
    "forced acceleration amplitude, perturbed, HPM [%]",
    "forced acceleration amplitude, perturbed, ODM [%]",
    "forced acceleration frequency, perturbed, HPM [%]",
    "forced acceleration frequency, perturbed, ODM [%]",
];

/// The 31 printed values: five readings of the free case, then the 26 percentages in the
/// order of [`PRINTED`] (HPM then ODM of each sentence).
pub fn targets() -> Vec<Target> {
    let mut t: Vec<Target> = READING_NAMES
        .iter()
        .map(|&(name, printed)| Target {
            name,
            printed,
            percent: false,
        })
        .collect();
    for (i, row) in PRINTED.iter().enumerate() {
        for (j, printed) in [row.4, row.5].into_iter().enumerate() {
            t.push(Target {
                name: PERCENT_NAMES[2 * i + j],
                printed,
                percent: true,
            });
        }
    }
    t
}

/// A value rounded to two decimals, as the paper prints its readings.
pub fn round2(x: f64) -> f64 {
    (x * 100.0).round() / 100.0
}

/// The paper's percent difference: 100 (m − n) / n of the readings rounded to two decimals,
/// cut towards zero to two decimals (every printed percentage is of this form, see [`decode`]).
///
/// ```
/// use tlp_surge::report::paper_search::paper_percent;
/// assert_eq!(paper_percent(1.1744, 1.1937), -1.68); // 1.17 / 1.19
/// assert_eq!(paper_percent(1.0, 1.19), -15.96); // cut, not rounded (-15.966)
/// ```
pub fn paper_percent(method: f64, numerical: f64) -> f64 {
    let p = 100.0 * (round2(method) / round2(numerical) - 1.0);
    // Cut to two decimals; the 1e-9 absorbs the rounding of exact ratios such as 1.07/1.05.
    (p * 100.0 + p.signum() * 1e-9).trunc() / 100.0
}

/// One sentence's printed pair decoded into two-decimal readings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Decoded {
    /// Index into [`PRINTED`].
    pub sentence: usize,
    /// The numerical (Heun) reading n and the HPM and ODM readings m with
    /// [`paper_percent`]`(m, n)` equal to the printed pair, n nearest `expected`; `None` when no
    /// two-decimal triple gives both printed numbers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub readings: Option<(f64, f64, f64)>,
    /// The numerical value the decoding was centred on (our accurate-procedure Heun value).
    pub expected: f64,
    /// Numerical readings that fit the HPM number alone (near `expected`).
    pub hpm_alone: Vec<f64>,
    /// Numerical readings that fit the ODM number alone (near `expected`).
    pub odm_alone: Vec<f64>,
}

/// Decodes each printed sentence: which two-decimal readings (numerical n, HPM, ODM), with n
/// within 15 % of `expected[i]`, give both printed percentages through [`paper_percent`].
/// When none does, the sentence is internally contradictory; `hpm_alone` and `odm_alone` then
/// show the numerical readings each number implies on its own.
pub fn decode(expected: &[f64; 13]) -> Vec<Decoded> {
    let cents = |x: f64| (x * 100.0).round() as i64;
    PRINTED
        .iter()
        .enumerate()
        .map(|(i, row)| {
            let e = expected[i];
            let lo = cents(e * 0.85).max(1);
            let hi = cents(e * 1.15);
            let fits = |printed: f64, n: f64| -> Option<f64> {
                // The m nearest the printed ratio, and its neighbours.
                let m0 = cents(n * (1.0 + printed / 100.0));
                (m0 - 2..=m0 + 2)
                    .map(|m| m as f64 / 100.0)
                    .find(|&m| (paper_percent(m, n) - printed).abs() < 1e-9)
            };
            let mut best: Option<(f64, f64, f64)> = None;
            let mut hpm_alone = Vec::new();
            let mut odm_alone = Vec::new();
            for c in lo..=hi {
                let n = c as f64 / 100.0;
                let h = fits(row.4, n);
                let o = fits(row.5, n);
                if h.is_some() {
                    hpm_alone.push(n);
                }
                if o.is_some() {
                    odm_alone.push(n);
                }
                if let (Some(h), Some(o)) = (h, o) {
                    if best.map_or(true, |b| (n - e).abs() < (b.0 - e).abs()) {
                        best = Some((n, h, o));
                    }
                }
            }
            let keep_near = |v: &mut Vec<f64>| {
                v.sort_by(|a, b| (a - e).abs().total_cmp(&(b - e).abs()));
                v.truncate(3);
                v.sort_by(f64::total_cmp);
            };
            keep_near(&mut hpm_alone);
            keep_near(&mut odm_alone);
            Decoded {
                sentence: i,
                readings: best,
                expected: e,
                hpm_alone,
                odm_alone,
            }
        })
        .collect()
}

/// A complex number as (re, im).
type C = (f64, f64);

fn cmul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn cabs(a: C) -> f64 {
    a.0.hypot(a.1)
}

/// Σ_{n=0}^{N-1} e^{i β n ds}, closed form.
fn geometric(beta: f64, n: usize, ds: f64) -> C {
    let h = 0.5 * beta * ds;
    let ratio = if h.sin().abs() < 1e-14 {
        // β ds a multiple of 2π: every term is ±1.
        let k = (h / std::f64::consts::PI).round() as i64;
        if k % 2 == 0 || n % 2 == 1 {
            n as f64
        } else {
            -(n as f64)
        }
    } else {
        (n as f64 * h).sin() / h.sin()
    };
    let phase = h * (n as f64 - 1.0);
    (ratio * phase.cos(), ratio * phase.sin())
}

/// The x, v and a of a cosine series as complex tone amplitudes C with x = Re(C e^{iωt}).
fn tones(series: &CosineSeries) -> Vec<(f64, [C; 3])> {
    series
        .terms
        .iter()
        .map(|t: &Term| {
            let (w, a) = (t.frequency, t.amplitude);
            (w, [(a, 0.0), (0.0, a * w), (-a * w * w, 0.0)])
        })
        .collect()
}

/// Rectangular-window DFT bins k = k0..=k1 (X_k = Σ_n y(start + n ds) e^{-i ω_k n ds}) of x, v
/// and a of a cosine series, in closed form.
fn series_bins(
    tones: &[(f64, [C; 3])],
    start: f64,
    ds: f64,
    n: usize,
    k0: usize,
    k1: usize,
) -> [Vec<C>; 3] {
    let d = TAU / (n as f64 * ds);
    let mut out: [Vec<C>; 3] = Default::default();
    // e^{i ω start} of each tone, the same for every bin.
    let starts: Vec<C> = tones
        .iter()
        .map(|(w, _)| ((w * start).cos(), (w * start).sin()))
        .collect();
    for k in k0..=k1 {
        let wk = k as f64 * d;
        let mut acc = [(0.0, 0.0); 3];
        for ((w, c), &e) in tones.iter().zip(&starts) {
            let gp = cmul(e, geometric(w - wk, n, ds));
            let gm = cmul((e.0, -e.1), geometric(-w - wk, n, ds));
            for q in 0..3 {
                let cq = c[q];
                let p = cmul(cq, gp);
                let m = cmul((cq.0, -cq.1), gm);
                acc[q].0 += 0.5 * (p.0 + m.0);
                acc[q].1 += 0.5 * (p.1 + m.1);
            }
        }
        for q in 0..3 {
            out[q].push(acc[q]);
        }
    }
    out
}

/// Samples per block of the sampled DFT sums: the phasors are re-derived exactly (sin_cos) at
/// each block start so that the recursion's rounding cannot accumulate.
const BLOCK: usize = 4096;

/// One reading of a Heun run: x, v and a at samples `first`, `first + stride`, ..., their
/// rectangular-window DFT bins k0..k0+3.
struct Job<'a> {
    xva: [&'a [f64]; 3],
    first: usize,
    stride: usize,
    k0: usize,
}

/// Rectangular-window DFT bins k0..k0+3 of each job's n samples (`[x, v, a][bin]`), direct
/// sums with phasors from a recursion.
///
/// The phasors of bin k at sample j depend on (n, k, j) only, so jobs with the same k0 share
/// one recursion: per block its phasors are written to a buffer once, then every job of that
/// k0 adds its samples times the buffered phasors. Each accumulator sees the same IEEE
/// operations in the same order as a loop doing one job alone (a unit test compares bit for
/// bit); the accumulation runs two bins at a time so that its state stays in registers.
fn sampled_bins(jobs: &[Job<'_>], n: usize) -> Vec<[Vec<C>; 3]> {
    let mut acc = vec![[[0.0f64; 4]; 6]; jobs.len()];
    let mut k0s: Vec<usize> = jobs.iter().map(|j| j.k0).collect();
    k0s.sort_unstable();
    k0s.dedup();
    let mut phasors = vec![[0.0f64; 8]; BLOCK.min(n)];
    for k0 in k0s {
        let members: Vec<usize> = (0..jobs.len()).filter(|&i| jobs[i].k0 == k0).collect();
        let angle = |b: usize, j: usize| -TAU * ((k0 + b) as f64) * (j as f64) / n as f64;
        let mut zr = [1.0f64; 4];
        let mut zi = [0.0f64; 4];
        let mut rr = [0.0f64; 4];
        let mut ri = [0.0f64; 4];
        for b in 0..4 {
            (ri[b], rr[b]) = angle(b, 1).sin_cos();
        }
        let mut j = 0;
        while j < n {
            let end = (j + BLOCK).min(n);
            for b in 0..4 {
                (zi[b], zr[b]) = angle(b, j).sin_cos();
            }
            // [re of bins 0..4, im of bins 0..4] at each sample of the block.
            let block = &mut phasors[..end - j];
            for z in block.iter_mut() {
                for b in 0..4 {
                    z[b] = zr[b];
                    z[4 + b] = zi[b];
                    let r = zr[b] * rr[b] - zi[b] * ri[b];
                    zi[b] = zr[b] * ri[b] + zi[b] * rr[b];
                    zr[b] = r;
                }
            }
            for &i in &members {
                let job = &jobs[i];
                accumulate(
                    &mut acc[i],
                    job.xva,
                    job.first + j * job.stride,
                    job.stride,
                    block,
                );
            }
            j = end;
        }
    }
    acc.iter()
        .map(|a| {
            let col = |q: usize| (0..4).map(|b| (a[2 * q][b], a[2 * q + 1][b])).collect();
            [col(0), col(1), col(2)]
        })
        .collect()
}

/// Adds samples `at`, `at + stride`, ... (one per phasor) of x, v and a times the phasors to
/// `acc` (`[x re, x im, v re, v im, a re, a im][bin]`), two bins at a time.
fn accumulate(
    acc: &mut [[f64; 4]; 6],
    xva: [&[f64]; 3],
    at: usize,
    stride: usize,
    phasors: &[[f64; 8]],
) {
    // The block's samples as three slices of one length, indexed below that length, so that
    // the loop carries no bounds checks on them.
    let span = (phasors.len() - 1) * stride + 1;
    let (xs, vs, as_) = (
        &xva[0][at..at + span],
        &xva[1][at..at + span],
        &xva[2][at..at + span],
    );
    for pair in [0, 2] {
        let mut s = [[0.0f64; 2]; 6];
        for (q, sq) in s.iter_mut().enumerate() {
            *sq = [acc[q][pair], acc[q][pair + 1]];
        }
        let mut i = 0;
        for z in phasors {
            let (x, v, a) = (xs[i], vs[i], as_[i]);
            i += stride;
            for b in 0..2 {
                let (zr, zi) = (z[pair + b], z[4 + pair + b]);
                s[0][b] += x * zr;
                s[1][b] += x * zi;
                s[2][b] += v * zr;
                s[3][b] += v * zi;
                s[4][b] += a * zr;
                s[5][b] += a * zi;
            }
        }
        for (q, sq) in s.iter().enumerate() {
            acc[q][pair] = sq[0];
            acc[q][pair + 1] = sq[1];
        }
    }
}

/// A peak reading: frequency [rad/s] and amplitude [m, m/s or m/s²].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Reading {
    /// Bin frequency [rad/s].
    pub frequency: f64,
    /// Bin amplitude (one-sided, window-corrected) [m, m/s or m/s²].
    pub amplitude: f64,
}

/// The largest bin among k0+1..=k1-1 of rectangular bins k0..=k1, for each window: index 0
/// rectangular, 1 Hann; for x, v and a.
fn largest(bins: &[Vec<C>; 3], k0: usize, n: usize, ds: f64) -> [[Reading; 3]; 2] {
    let d = TAU / (n as f64 * ds);
    let mut out = [[Reading::default(); 3]; 2];
    for q in 0..3 {
        let b = &bins[q];
        for i in 1..b.len() - 1 {
            let w = (k0 + i) as f64 * d;
            let rect = 2.0 * cabs(b[i]) / n as f64;
            let h = (
                0.5 * b[i].0 - 0.25 * (b[i - 1].0 + b[i + 1].0),
                0.5 * b[i].1 - 0.25 * (b[i - 1].1 + b[i + 1].1),
            );
            let hann = 2.0 * cabs(h) / (0.5 * n as f64);
            for (wi, amp) in [rect, hann].into_iter().enumerate() {
                if amp > out[wi][q].amplitude {
                    out[wi][q] = Reading {
                        frequency: w,
                        amplitude: amp,
                    };
                }
            }
        }
    }
    out
}

/// First of the four bins read for a tone at `f` rad/s with bin spacing `d`: floor(f/d) - 1, so
/// that the candidates floor and floor + 1 (the two bins around the tone, one of which is the
/// largest for either window) have a neighbour on each side for the Hann combination.
fn first_bin(f: f64, d: f64) -> usize {
    ((f / d).floor() as usize).max(1) - 1
}

/// One method's readings of one case under one (start, ds, T), both windows:
/// [window][peak][quantity], peak 0 the dominant/perturbed, 1 the excitation (forced only).
type Readings = [[[Reading; 3]; 2]; 2];

fn read_series(tones: &[(f64, [C; 3])], peaks: &[f64], start: f64, ds: f64, n: usize) -> Readings {
    let d = TAU / (n as f64 * ds);
    let mut out: Readings = Default::default();
    for (p, &f) in peaks.iter().enumerate() {
        let k0 = first_bin(f, d);
        let bins = series_bins(tones, start, ds, n, k0, k0 + 3);
        let r = largest(&bins, k0, n, ds);
        for w in 0..2 {
            out[w][p] = r[w];
        }
    }
    out
}

/// The Heun readings of one setting's (start, sampling, record): the free and the forced run
/// of one step.
struct HeunReading {
    dt: f64,
    free: Readings,
    forced: Readings,
}

/// The free and forced runs of equal step, in the order of `free_runs`, whose step divides
/// `ds`.
fn run_pairs<'a>(
    free_runs: &'a [HeunRun],
    forced_runs: &'a [HeunRun],
    ds: f64,
) -> impl Iterator<Item = (&'a HeunRun, &'a HeunRun)> {
    free_runs.iter().filter_map(move |fr| {
        let pr = forced_runs.iter().find(|r| (r.dt - fr.dt).abs() < 1e-12)?;
        is_multiple(ds, fr.dt).then_some((fr, pr))
    })
}

/// The Heun readings of every start (index of [`STARTS`]) under one sampling `ds` and record
/// of `n` samples, in the order of [`run_pairs`]: the free run at its zero-crossing frequency,
/// the forced run at its perturbed tone and at the excitation `omega`. All of them read in one
/// [`sampled_bins`] call, so that readings of equal bins share their phasors.
fn heun_readings(
    free_runs: &[HeunRun],
    forced_runs: &[HeunRun],
    omega: f64,
    ds: f64,
    n: usize,
) -> Vec<Vec<HeunReading>> {
    let d = TAU / (n as f64 * ds);
    let mut jobs = Vec::new();
    // (start index, step, first job: free, forced perturbed, forced excitation).
    let mut slots = Vec::new();
    for (si, &start) in STARTS.iter().enumerate() {
        for (fr, pr) in run_pairs(free_runs, forced_runs, ds) {
            let first = (start / fr.dt).round() as usize;
            let stride = (ds / fr.dt).round() as usize;
            let f = crossing_frequency(&fr.x, first, stride, n, ds);
            slots.push((si, fr.dt, jobs.len()));
            jobs.push(Job {
                xva: [&fr.x, &fr.v, &fr.a],
                first,
                stride,
                k0: first_bin(f, d),
            });
            let first = (start / pr.dt).round() as usize;
            let stride = (ds / pr.dt).round() as usize;
            for f in [pr.frequency, omega] {
                jobs.push(Job {
                    xva: [&pr.x, &pr.v, &pr.a],
                    first,
                    stride,
                    k0: first_bin(f, d),
                });
            }
        }
    }
    let bins = sampled_bins(&jobs, n);
    let reading = |peaks: std::ops::Range<usize>| -> Readings {
        let mut out: Readings = Default::default();
        for (p, i) in peaks.enumerate() {
            let r = largest(&bins[i], jobs[i].k0, n, ds);
            for w in 0..2 {
                out[w][p] = r[w];
            }
        }
        out
    };
    let mut out: Vec<Vec<HeunReading>> = STARTS.iter().map(|_| Vec::new()).collect();
    for (si, dt, i) in slots {
        out[si].push(HeunReading {
            dt,
            free: reading(i..i + 1),
            forced: reading(i + 1..i + 3),
        });
    }
    out
}

/// A Heun run of one case: x, v, a sampled at every step.
struct HeunRun {
    dt: f64,
    x: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    /// Estimated frequency of the free oscillation (free) or of the perturbed tone (forced).
    frequency: f64,
}

fn heun_run(duffing: &Duffing, initial: State, dt: f64, duration: f64) -> Option<HeunRun> {
    let eom = duffing.equation();
    let grid = OutputGrid::new(duration, dt).ok()?;
    let cfg = IntegratorConfig {
        method: Method::Heun,
        dt,
        ..IntegratorConfig::default()
    };
    let sol = integrate(&eom, initial, &grid, &cfg).ok()?;
    let tr = sol.trajectory;
    if tr.x.iter().any(|x| !x.is_finite() || x.abs() > 1e3) {
        return None;
    }
    Some(HeunRun {
        dt,
        x: tr.x,
        v: tr.v,
        a: tr.a,
        frequency: f64::NAN,
    })
}

/// Mean frequency [rad/s] from the upward zero crossings of samples `first..first + n*stride`.
fn crossing_frequency(x: &[f64], first: usize, stride: usize, n: usize, ds: f64) -> f64 {
    let mut times = Vec::new();
    let mut prev = x[first];
    for j in 1..n {
        let cur = x[first + j * stride];
        if prev < 0.0 && cur >= 0.0 {
            times.push((j as f64 - 1.0 + prev / (prev - cur)) * ds);
        }
        prev = cur;
    }
    if times.len() < 2 {
        return f64::NAN;
    }
    TAU * (times.len() - 1) as f64 / (times[times.len() - 1] - times[0])
}

fn is_multiple(ds: f64, h: f64) -> bool {
    let r = ds / h;
    r >= 1.0 - 1e-9 && (r - r.round()).abs() < 1e-9
}

/// Our value of each target from the readings of one setting (order of [`targets`]).
/// `free[m]`, `forced[m]`: m = 0 HPM, 1 linear, 2 Heun; `[peak][quantity]`.
fn target_values(
    free: [&[[Reading; 3]; 2]; 3],
    forced: [&[[Reading; 3]; 2]; 3],
    derivatives: Derivatives,
) -> Vec<f64> {
    let quantity = |r: &[[Reading; 3]; 2], peak: usize, q: usize| -> Reading {
        match derivatives {
            Derivatives::OwnSpectrum => r[peak][q],
            Derivatives::FromDisplacement => {
                let x = r[peak][0];
                Reading {
                    frequency: x.frequency,
                    amplitude: x.amplitude * x.frequency.powi(q as i32),
                }
            }
        }
    };
    let mut v = vec![
        free[0][0][0].frequency,
        free[2][0][0].frequency,
        free[0][0][0].amplitude,
        quantity(free[0], 0, 1).amplitude,
        quantity(free[0], 0, 2).amplitude,
    ];
    for row in PRINTED {
        let (case, peak) = if row.0 == "free" {
            (&free, 0)
        } else if row.3 == "excitation" {
            (&forced, 1)
        } else {
            (&forced, 0)
        };
        let q = match row.1 {
            "displacement" => 0,
            "velocity" => 1,
            _ => 2,
        };
        let pick = |m: usize| {
            let r = quantity(case[m], peak, q);
            if row.2 == "frequency" {
                r.frequency
            } else {
                r.amplitude
            }
        };
        let numerical = pick(2);
        v.push(paper_percent(pick(0), numerical));
        v.push(paper_percent(pick(1), numerical));
    }
    v
}

/// True when `value` reproduces the printed `target` (see the module doc).
pub fn reproduces(value: f64, target: &Target) -> bool {
    let tol = if target.percent {
        0.005
    } else {
        READING_TOLERANCE + 1e-12
    };
    (value - target.printed).abs() <= tol
}

fn score(values: &[f64], targets: &[Target]) -> (usize, f64) {
    let mut hits = 0;
    let mut misfit = 0.0;
    for (v, t) in values.iter().zip(targets) {
        let scale = if t.percent {
            PERCENT_SCALE
        } else {
            READING_TOLERANCE
        };
        if reproduces(*v, t) {
            hits += 1;
        }
        misfit += ((v - t.printed).abs() / scale).min(10.0);
    }
    (hits, misfit)
}

/// The closed-form linear (eps = 0) solutions of the two canonical undamped cases as cosine
/// series: A cos(wn t) from (A, 0), and f (cos Ω t − cos wn t) / (wn² − Ω²) from rest.
fn linear_series(free: &Duffing, amplitude: f64, forced: &Duffing) -> (CosineSeries, CosineSeries) {
    let r = forced.force() / (forced.wn().powi(2) - forced.omega().powi(2));
    (
        CosineSeries::new(vec![Term {
            frequency: free.wn(),
            amplitude,
        }]),
        CosineSeries::new(vec![
            Term {
                frequency: forced.omega(),
                amplitude: r,
            },
            Term {
                frequency: forced.wn(),
                amplitude: -r,
            },
        ]),
    )
}

/// Runs the search on the paper's two canonical cases.
///
/// # Errors
/// Failures of the closed-form solutions or the analysis of the canonical cases (none are
/// expected).
pub fn search() -> Result<SearchResults, Error> {
    let records = search_records();
    let free_case = samples::paper_free();
    let forced_case = samples::paper_forced();
    let amplitude = samples::PAPER_FREE_AMPLITUDE;
    let hpm_free = HpmFree::new(&free_case, amplitude)?;
    let hpm_forced = HpmForced::new(&forced_case, &RootSearch::for_duffing(&forced_case))?;
    let (lin_free, lin_forced) = linear_series(&free_case, amplitude, &forced_case);
    let t_free = [tones(hpm_free.series()), tones(&lin_free)];
    let t_forced = [tones(hpm_forced.series()), tones(&lin_forced)];
    let duration = STARTS[STARTS.len() - 1] + records[records.len() - 1] + 1.0;
    let w = forced_case.omega();
    let mut diverged = Vec::new();
    let mut analyzer = SpectrumAnalyzer::new();
    let mut free_runs = Vec::new();
    let mut forced_runs = Vec::new();
    for h in HEUN_STEPS {
        match heun_run(&free_case, samples::paper_free_state(), h, duration) {
            Some(r) => free_runs.push(r),
            None => diverged.push((h, "free")),
        }
        match heun_run(&forced_case, State::rest(), h, duration) {
            Some(mut r) => {
                // The perturbed tone of this run over its first 1000 s, accurate procedure.
                let n = ((1000.0 / h).round() as usize + 1).min(r.x.len());
                let peaks = analyzer.series_peaks(&r.x[..n], h, Procedure::Accurate, 6)?;
                r.frequency = peaks
                    .iter()
                    .filter(|p| p.frequency > 0.5 * forced_case.wn() && p.frequency < 0.9 * w)
                    .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
                    .map_or(hpm_forced.alpha(), |p| p.frequency);
                forced_runs.push(r);
            }
            None => diverged.push((h, "forced")),
        }
    }
    // The Heun readings of every setting, by (sampling, record); items dealt to the workers
    // in turn and stored by index, so the outcome does not depend on the number of threads.
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .max(1);
    let items: Vec<(f64, usize)> = SAMPLING
        .iter()
        .flat_map(|&ds| {
            records
                .iter()
                .map(move |&r| (ds, (r / ds).round() as usize + 1))
        })
        .collect();
    let mut heun: Vec<Vec<Vec<HeunReading>>> = items.iter().map(|_| Vec::new()).collect();
    let done: Vec<Vec<(usize, Vec<Vec<HeunReading>>)>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let (items, free_runs, forced_runs) = (&items, &free_runs, &forced_runs);
                scope.spawn(move || {
                    (t..items.len())
                        .step_by(threads)
                        .map(|i| {
                            let (ds, n) = items[i];
                            (i, heun_readings(free_runs, forced_runs, w, ds, n))
                        })
                        .collect()
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("search worker panicked"))
            .collect()
    });
    for (i, r) in done.into_iter().flatten() {
        heun[i] = r;
    }
    let ctx = Context {
        heun: &heun,
        records: &records,
        targets: targets(),
        t_free: &t_free,
        t_forced: &t_forced,
        alpha_free: hpm_free.alpha(),
        alpha_forced: hpm_forced.alpha(),
        wn: free_case.wn(),
        wn_forced: forced_case.wn(),
        omega: w,
    };
    // One worker per record start (at most the available cores); merged in start order, so the
    // outcome does not depend on the number of threads.
    let mut parts: Vec<Partial> = Vec::with_capacity(STARTS.len());
    let indices: Vec<usize> = (0..STARTS.len()).collect();
    for chunk in indices.chunks(threads) {
        let done: Vec<Partial> = std::thread::scope(|scope| {
            let handles: Vec<_> = chunk
                .iter()
                .map(|&si| {
                    let ctx = &ctx;
                    scope.spawn(move || ctx.run(si))
                })
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("search worker panicked"))
                .collect()
        });
        parts.extend(done);
    }
    let mut settings = 0;
    let mut best: Vec<ScoredSetting> = Vec::new();
    let mut outcomes: Vec<Option<TargetOutcome>> = vec![None; ctx.targets.len()];
    for part in parts {
        settings += part.settings;
        best.extend(part.best);
        for (o, p) in outcomes.iter_mut().zip(part.outcomes) {
            let Some(p) = p else { continue };
            match o {
                None => *o = Some(p),
                Some(o) => {
                    o.reproduced_by += p.reproduced_by;
                    let t = o.target.printed;
                    if (p.closest - t).abs() < (o.closest - t).abs() {
                        o.closest = p.closest;
                        o.closest_setting = p.closest_setting;
                    }
                }
            }
        }
    }
    // Stable: equal scores keep the start order.
    best.sort_by(|a, b| b.score.cmp(&a.score).then(a.misfit.total_cmp(&b.misfit)));
    best.truncate(BEST);
    Ok(SearchResults {
        settings,
        records,
        starts: STARTS.to_vec(),
        sampling: SAMPLING.to_vec(),
        heun_steps: HEUN_STEPS.to_vec(),
        diverged,
        best,
        outcomes: outcomes.into_iter().flatten().collect(),
    })
}

/// Everything a search worker reads.
struct Context<'a> {
    records: &'a [f64],
    targets: Vec<Target>,
    t_free: &'a [Vec<(f64, [C; 3])>; 2],
    t_forced: &'a [Vec<(f64, [C; 3])>; 2],
    /// Heun readings by (sampling, record) index, then start index (see [`heun_readings`]).
    heun: &'a [Vec<Vec<HeunReading>>],
    alpha_free: f64,
    alpha_forced: f64,
    wn: f64,
    wn_forced: f64,
    omega: f64,
}

/// What one worker found.
struct Partial {
    settings: usize,
    best: Vec<ScoredSetting>,
    outcomes: Vec<Option<TargetOutcome>>,
}

impl Context<'_> {
    /// Every setting with this record start.
    fn run(&self, si: usize) -> Partial {
        let start = STARTS[si];
        let targets = &self.targets;
        let w = self.omega;
        let mut best: Vec<ScoredSetting> = Vec::new();
        let mut outcomes: Vec<Option<TargetOutcome>> = vec![None; targets.len()];
        let mut settings = 0usize;
        let free_band = |f: f64| [f];
        let forced_bands = |f: f64| [f, w];
        for (di, &ds) in SAMPLING.iter().enumerate() {
            for (ri, &record) in self.records.iter().enumerate() {
                let n = (record / ds).round() as usize + 1;
                let resolution = TAU / (n as f64 * ds);
                let hpm_f = read_series(&self.t_free[0], &free_band(self.alpha_free), start, ds, n);
                let lin_f = read_series(&self.t_free[1], &free_band(self.wn), start, ds, n);
                let hpm_p = read_series(
                    &self.t_forced[0],
                    &forced_bands(self.alpha_forced),
                    start,
                    ds,
                    n,
                );
                let lin_p = read_series(
                    &self.t_forced[1],
                    &forced_bands(self.wn_forced),
                    start,
                    ds,
                    n,
                );
                let heun = &self.heun[di * self.records.len() + ri][si];
                for h in heun {
                    let (heun_f, heun_p) = (&h.free, &h.forced);
                    for (wi, window) in [Window::Rectangular, Window::Hann].into_iter().enumerate()
                    {
                        for derivatives in [Derivatives::FromDisplacement, Derivatives::OwnSpectrum]
                        {
                            settings += 1;
                            let values = target_values(
                                [&hpm_f[wi], &lin_f[wi], &heun_f[wi]],
                                [&hpm_p[wi], &lin_p[wi], &heun_p[wi]],
                                derivatives,
                            );
                            let setting = Setting {
                                record,
                                start,
                                sampling: ds,
                                samples: n,
                                resolution,
                                heun_dt: h.dt,
                                window,
                                derivatives,
                            };
                            let (hits, misfit) = score(&values, targets);
                            for (i, t) in targets.iter().enumerate() {
                                let v = values[i];
                                let o = outcomes[i].get_or_insert(TargetOutcome {
                                    target: *t,
                                    reproduced_by: 0,
                                    closest: v,
                                    closest_setting: setting,
                                });
                                if reproduces(v, t) {
                                    o.reproduced_by += 1;
                                }
                                if (v - t.printed).abs() < (o.closest - t.printed).abs() {
                                    o.closest = v;
                                    o.closest_setting = setting;
                                }
                            }
                            let better = |b: &ScoredSetting| {
                                hits > b.score || (hits == b.score && misfit < b.misfit)
                            };
                            if best.len() < BEST || best.last().is_some_and(better) {
                                let pos = best.iter().position(better).unwrap_or(best.len());
                                best.insert(
                                    pos,
                                    ScoredSetting {
                                        setting,
                                        score: hits,
                                        misfit,
                                        values,
                                    },
                                );
                                best.truncate(BEST);
                            }
                        }
                    }
                }
            }
        }
        Partial {
            settings,
            best,
            outcomes,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The four-bin loop of one reading alone (the search's readings before issue 23).
    fn reference_bins(
        xva: [&[f64]; 3],
        first: usize,
        stride: usize,
        n: usize,
        k0: usize,
    ) -> [Vec<C>; 3] {
        let angle = |b: usize, j: usize| -TAU * ((k0 + b) as f64) * (j as f64) / n as f64;
        let mut zr = [1.0f64; 4];
        let mut zi = [0.0f64; 4];
        let mut rr = [0.0f64; 4];
        let mut ri = [0.0f64; 4];
        for b in 0..4 {
            (ri[b], rr[b]) = angle(b, 1).sin_cos();
        }
        let mut acc = [[0.0f64; 4]; 6];
        let (xs, vs, as_) = (xva[0], xva[1], xva[2]);
        let mut j = 0;
        while j < n {
            let end = (j + 4096).min(n);
            for b in 0..4 {
                (zi[b], zr[b]) = angle(b, j).sin_cos();
            }
            for idx in (first + j * stride..).step_by(stride).take(end - j) {
                let (x, v, a) = (xs[idx], vs[idx], as_[idx]);
                for b in 0..4 {
                    acc[0][b] += x * zr[b];
                    acc[1][b] += x * zi[b];
                    acc[2][b] += v * zr[b];
                    acc[3][b] += v * zi[b];
                    acc[4][b] += a * zr[b];
                    acc[5][b] += a * zi[b];
                    let r = zr[b] * rr[b] - zi[b] * ri[b];
                    zi[b] = zr[b] * ri[b] + zi[b] * rr[b];
                    zr[b] = r;
                }
            }
            j = end;
        }
        let col = |q: usize| (0..4).map(|b| (acc[2 * q][b], acc[2 * q + 1][b])).collect();
        [col(0), col(1), col(2)]
    }

    #[test]
    fn shared_phasor_bins_are_bit_identical_to_one_reading_alone() {
        let len = 30_000;
        let series = |w: f64, p: f64| -> Vec<f64> {
            (0..len)
                .map(|i| (w * i as f64 * 0.01 + p).sin() + 0.3 * (3.1 * w * i as f64 * 0.01).cos())
                .collect()
        };
        let (x, v, a) = (series(1.07, 0.1), series(1.3, 0.7), series(2.0, -0.4));
        let (x2, v2, a2) = (series(0.9, 0.2), series(1.1, 0.3), series(2.2, 0.4));
        // (n, [(first, stride, k0)]): blocks of exactly BLOCK, one more, shorter; k0 shared
        // between jobs on the same and on other series, and not.
        for (n, specs) in [
            (
                20_001,
                vec![(0, 1, 30), (5_000, 1, 30), (100, 1, 31), (7, 1, 0)],
            ),
            (4_096, vec![(2_000, 2, 8), (0, 5, 8), (3, 3, 9)]),
            (4_097, vec![(7, 3, 40), (0, 7, 40)]),
            (2_991, vec![(0, 10, 0), (50, 9, 17), (1, 1, 17)]),
        ] {
            let jobs: Vec<Job<'_>> = specs
                .iter()
                .enumerate()
                .map(|(i, &(first, stride, k0))| Job {
                    xva: if i % 2 == 0 {
                        [&x, &v, &a]
                    } else {
                        [&x2, &v2, &a2]
                    },
                    first,
                    stride,
                    k0,
                })
                .collect();
            let got = sampled_bins(&jobs, n);
            for (job, got) in jobs.iter().zip(&got) {
                let want = reference_bins(job.xva, job.first, job.stride, n, job.k0);
                for q in 0..3 {
                    for (g, w) in got[q].iter().zip(&want[q]) {
                        assert_eq!(g.0.to_bits(), w.0.to_bits(), "{n} {} {q}", job.first);
                        assert_eq!(g.1.to_bits(), w.1.to_bits(), "{n} {} {q}", job.first);
                    }
                }
            }
        }
    }
}
