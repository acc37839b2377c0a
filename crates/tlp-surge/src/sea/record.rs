//! A record's samples and statistics: what [`super::SeaSimulator`] streams and summarises, and
//! the one-sided PSD of a record.

use realfft::RealFftPlanner;
use serde::Serialize;
use std::f64::consts::PI;
/// Statistics of a signal over the record.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stats {
    /// Mean.
    pub mean: f64,
    /// Standard deviation (population, over the record's N samples).
    pub std: f64,
    /// Minimum.
    pub min: f64,
    /// Maximum.
    pub max: f64,
}

impl Stats {
    /// Statistics of `x` (NaNs for an empty slice).
    pub fn of(x: &[f64]) -> Stats {
        let mut acc = StatsAcc::default();
        for &v in x {
            acc.push(v);
        }
        acc.finish()
    }
}

#[derive(Debug, Clone, Copy)]
pub(super) struct StatsAcc {
    n: f64,
    mean: f64,
    m2: f64,
    min: f64,
    max: f64,
}

impl Default for StatsAcc {
    fn default() -> Self {
        Self {
            n: 0.0,
            mean: 0.0,
            m2: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }
}

impl StatsAcc {
    #[inline]
    pub(super) fn push(&mut self, v: f64) {
        self.n += 1.0;
        let d = v - self.mean;
        self.mean += d / self.n;
        self.m2 += d * (v - self.mean);
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }
    pub(super) fn finish(&self) -> Stats {
        if self.n == 0.0 {
            return Stats {
                mean: f64::NAN,
                std: f64::NAN,
                min: f64::NAN,
                max: f64::NAN,
            };
        }
        Stats {
            mean: self.mean,
            std: (self.m2 / self.n).sqrt(),
            min: self.min,
            max: self.max,
        }
    }
}

/// One output sample of the response.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time t [s] in the record (0 ≤ t < T).
    pub t: f64,
    /// Wave elevation η at the reference point x = 0 [m].
    pub eta: f64,
    /// Surge x [m].
    pub surge: f64,
    /// Surge velocity x' [m/s].
    pub velocity: f64,
    /// Set-down [m] (positive down).
    pub setdown: f64,
    /// Tension per tendon [N].
    pub tension: f64,
    /// Morison wave force on the moving hull (inertia + relative drag with current) [N].
    pub force: f64,
}

/// Summary of a simulated record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Static offset under the mean loads [m] (the start of the start-up window).
    pub static_offset_m: f64,
    /// Total mean load at rest [N] (wind + mean drift + mean drag).
    pub mean_load_n: f64,
    /// Mean drift force [N].
    pub mean_drift_n: f64,
    /// Time-mean current-plus-wave drag on the resting hull [N].
    pub mean_drag_n: f64,
    /// Start-up window simulated before the record [s].
    pub transient_s: f64,
    /// Effective damping ratio used for the default window [-].
    pub zeta_effective: f64,
    /// RK4 steps taken (window + record).
    pub steps: usize,
    /// Surge statistics [m].
    pub surge: Stats,
    /// Velocity statistics [m/s].
    pub velocity: Stats,
    /// Set-down statistics [m].
    pub setdown: Stats,
    /// Tension per tendon statistics [N].
    pub tension_per_tendon: Stats,
    /// Wave force statistics [N].
    pub force: Stats,
}

/// A stored record: the samples as columns, plus the summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeaRecord {
    /// Times [s].
    pub t: Vec<f64>,
    /// Wave elevation [m].
    pub eta: Vec<f64>,
    /// Surge [m].
    pub surge: Vec<f64>,
    /// Velocity [m/s].
    pub velocity: Vec<f64>,
    /// Set-down [m].
    pub setdown: Vec<f64>,
    /// Tension per tendon [N].
    pub tension_n: Vec<f64>,
    /// Wave force [N].
    pub force: Vec<f64>,
    /// Summary and statistics.
    pub summary: Summary,
}

pub(super) fn empty_summary() -> Summary {
    let s = StatsAcc::default().finish();
    Summary {
        static_offset_m: 0.0,
        mean_load_n: 0.0,
        mean_drift_n: 0.0,
        mean_drag_n: 0.0,
        transient_s: 0.0,
        zeta_effective: 0.0,
        steps: 0,
        surge: s,
        velocity: s,
        setdown: s,
        tension_per_tendon: s,
        force: s,
    }
}

/// One-sided power spectral density of a periodic record sampled at `dt` [s]:
/// (ω_k = k 2π/(N dt) [rad/s], S_k = |c_k|² / (2 dω) [unit² s/rad]) for k = 1..N/2, where c_k
/// is the complex amplitude of the harmonic k (no window: the record is periodic). Σ S_k dω is
/// the record's variance (Parseval) when N is odd, and up to the Nyquist term when even.
pub fn psd(x: &[f64], dt: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    if n < 2 {
        return (Vec::new(), Vec::new());
    }
    let plan = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut input = x.to_vec();
    let mut out = plan.make_output_vec();
    plan.process(&mut input, &mut out)
        .expect("buffer lengths come from the plan");
    let dw = 2.0 * PI / (n as f64 * dt);
    let mut w = Vec::new();
    let mut s = Vec::new();
    for (k, z) in out.iter().enumerate().skip(1) {
        let amp = 2.0 * z.norm() / n as f64;
        let amp = if 2 * k == n { 0.5 * amp } else { amp };
        w.push(k as f64 * dw);
        let var = if 2 * k == n {
            amp * amp
        } else {
            0.5 * amp * amp
        };
        s.push(var / dw);
    }
    (w, s)
}
