//! Every number of the paper reproduction (`tlp-surge paper`), computed from the canonical cases.
//!
//! The figures and the report text are rendered by the CLI from [`PaperResults`]; nothing here
//! draws or formats HTML. Settings of each spectral column are recorded beside its numbers.

use super::analysis::{run_analysis, Analysis, AnalysisConfig, Solver};
use super::frequency::{table1, FrequencyComparison, Table1Entry};
use super::paper_search::{self, Decoded, SearchResults};
use crate::eom::{Duffing, EquationOfMotion, State};
use crate::samples;
use crate::solve::exact::ExactFree;
use crate::solve::integrate::{integrate, IntegratorConfig, Method};
use crate::solve::{OutputGrid, Trajectory};
use crate::spectral::{Peak, Procedure, SpectrumAnalyzer, Window};
use crate::Error;
use serde::Serialize;

/// Record, sampling and window of one spectral column.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpectralSettings {
    /// Procedure.
    pub procedure: Procedure,
    /// Record length [s].
    pub record: f64,
    /// Sampling interval [s].
    pub output_dt: f64,
    /// Window.
    pub window: Window,
    /// Bin spacing 2 pi / (N dt) [rad/s].
    pub resolution: f64,
    /// Step of the modified Euler (Heun) "numerical" method [s].
    pub heun_dt: f64,
}

impl SpectralSettings {
    fn new(procedure: Procedure, record: f64, output_dt: f64, heun_dt: f64) -> Self {
        let samples = (record / output_dt).round() as usize + 1;
        let n = crate::spectral::fft_length(samples) as f64;
        Self {
            procedure,
            record,
            output_dt,
            window: match procedure {
                Procedure::Paper => Window::Rectangular,
                _ => Window::Hann,
            },
            resolution: 2.0 * std::f64::consts::PI / (n * output_dt),
            heun_dt,
        }
    }
}

/// A frequency curve for Figures 2 and 3: each formula against one parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyCurve {
    /// What varies ("amplitude" [m] or "eps" [1/(m² s²)]).
    pub parameter: &'static str,
    /// Fixed values: wn [rad/s], and eps or A.
    pub fixed: Vec<(&'static str, f64)>,
    /// Parameter values.
    pub values: Vec<f64>,
    /// Exact frequency [rad/s].
    pub exact: Vec<f64>,
    /// Eq (17) [rad/s].
    pub hpm: Vec<f64>,
    /// He's classic HPM [rad/s].
    pub he: Vec<f64>,
    /// Lindstedt-Poincaré [rad/s].
    pub lindstedt: Vec<f64>,
}

/// Relative errors of the frequency formulas against exact, over eps A² / wn².
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyAccuracy {
    /// eps A² / wn² values.
    pub nonlinearity: Vec<f64>,
    /// (eq 17 − exact) / exact.
    pub hpm: Vec<f64>,
    /// (He − exact) / exact.
    pub he: Vec<f64>,
    /// (Lindstedt − exact) / exact.
    pub lindstedt: Vec<f64>,
    /// Largest |error| of eq (17) over the range, and where.
    pub hpm_max: (f64, f64),
    /// Largest |error| of He's formula over the range, and where.
    pub he_max: (f64, f64),
    /// Limits as eps A² / wn² → ∞ of (formula − exact) / exact: eq (17), He.
    pub large_limit: (f64, f64),
    /// Error ratio (eq 17 − exact) / (He − exact) at each eps A² / wn² [-].
    pub ratio: Vec<f64>,
    /// Smallest and largest of `ratio` over the range [-].
    pub ratio_range: (f64, f64),
}

/// One method's spectra (for the figures), truncated to the plotted band.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MethodSpectra {
    /// Method.
    pub method: Solver,
    /// Frequencies [rad/s].
    pub omega: Vec<f64>,
    /// Displacement amplitude [m].
    pub displacement: Vec<f64>,
    /// Velocity amplitude [m/s].
    pub velocity: Vec<f64>,
    /// Acceleration amplitude [m/s²].
    pub acceleration: Vec<f64>,
    /// Velocity spectrum as the paper draws Fig 7: omega times the displacement spectrum [m/s].
    pub velocity_from_displacement: Vec<f64>,
}

/// The dominant peak of one method and quantity under each procedure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PeakTable {
    /// Method.
    pub method: Solver,
    /// Paper procedure: x, v, a peaks (largest first).
    pub paper: [Vec<Peak>; 3],
    /// Accurate procedure: x, v, a peaks (largest first).
    pub accurate: [Vec<Peak>; 3],
}

/// One of the paper's "X % less than numerical" numbers, re-measured.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Percentage {
    /// "free" or "forced".
    pub case: &'static str,
    /// "displacement", "velocity" or "acceleration".
    pub quantity: &'static str,
    /// "amplitude" or "frequency".
    pub measure: &'static str,
    /// "dominant", "perturbed" or "excitation" peak.
    pub peak: &'static str,
    /// "hpm" or "linear" (the paper's ODM, "ordinary differential method": the linear solution).
    pub method: Solver,
    /// Printed percent difference against the numerical method (negative: less) [%].
    pub printed: f64,
    /// Ours under the search's best reading setting, computed as the paper did
    /// ([`paper_search::paper_percent`]) [%].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub best_setting: Option<f64>,
    /// Ours, accurate procedure (1000 s records), against Heun [%].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub accurate_procedure: Option<f64>,
    /// Ours against the exact solution's harmonic (free case only) [%].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub exact: Option<f64>,
    /// The two-decimal readings (numerical, this method) the printed number decodes to, when
    /// the sentence decodes (see [`paper_search::decode`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub decoded: Option<(f64, f64)>,
    /// Why the printed number contradicts another of the paper's numbers, if it does.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contradiction: Option<String>,
}

/// Position error of a method against the exact free solution, split into its parts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ErrorSplit {
    /// Method.
    pub method: Solver,
    /// Largest |x − x_exact| over the first five exact periods [m].
    pub first_periods: f64,
    /// Those five periods [s].
    pub periods_span: f64,
    /// Fundamental amplitude minus the exact one (accurate procedure, 1000 s) [m].
    pub amplitude: f64,
    /// Fundamental frequency minus the exact one (accurate procedure, 1000 s) [rad/s].
    pub frequency: f64,
    /// Phase drift after 1000 s, frequency error × 1000 s [rad].
    pub phase_drift_1000: f64,
}

/// Heun's step size against energy and reported frequency (free case).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HeunStep {
    /// Step [s].
    pub dt: f64,
    /// Relative energy change at t = 100 s.
    pub energy_change_100: f64,
    /// Relative energy change at t = 1000 s.
    pub energy_change_1000: f64,
    /// Frequency from the accurate procedure over [0, 100] s [rad/s].
    pub frequency_accurate: f64,
    /// Frequency from the paper procedure over [0, 100] s [rad/s] (largest bin).
    pub frequency_paper: f64,
    /// Frequency from the paper procedure over [0, 200] s [rad/s] (largest bin).
    pub frequency_paper_200: f64,
    /// Largest displacement bin amplitude, paper procedure [m].
    pub amplitude_paper: f64,
}

/// FFT bin spacing against what the paper procedure reads off the exact solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BinReading {
    /// Record length [s].
    pub record: f64,
    /// Bin spacing [rad/s].
    pub resolution: f64,
    /// Frequency of the largest bin of the exact response [rad/s].
    pub frequency: f64,
    /// Amplitude of the largest bin of the exact response [m].
    pub amplitude: f64,
    /// Frequency of the largest bin of the HPM response over the same record [rad/s].
    pub hpm_frequency: f64,
}

/// The free-vibration part of the report (wn = 1, eps = 0.5, A = 1).
#[derive(Debug, Clone, Serialize)]
pub struct FreeResults {
    /// Exact frequency [rad/s].
    pub exact_frequency: f64,
    /// Exact Fourier amplitudes of x: (frequency [rad/s], amplitude [m]) of harmonics 1, 3, 5.
    pub exact_harmonics: Vec<(f64, f64)>,
    /// HPM alpha, eq (17) [rad/s].
    pub hpm_alpha: f64,
    /// He's frequency [rad/s].
    pub he_frequency: f64,
    /// Peaks of each method by both procedures.
    pub peaks: Vec<PeakTable>,
    /// Errors against the exact solution, amplitude and phase apart.
    pub errors: Vec<ErrorSplit>,
    /// Time histories for the figures, first `history` seconds.
    /// (Left out of the JSON: the report writes them as CSV tables.)
    #[serde(skip)]
    pub histories: Vec<(Solver, Trajectory)>,
    /// Spectra for Figs 6-9.
    /// (Left out of the JSON: the report writes them as CSV tables.)
    #[serde(skip)]
    pub spectra: Vec<MethodSpectra>,
    /// Heun step-size study.
    pub heun_steps: Vec<HeunStep>,
    /// FFT bin study (records from 20 s to 1000 s, sampled every 0.01 s, from t = 0).
    pub bins: Vec<BinReading>,
    /// Rectangular-window spectra of the 100 s record (N = 10001 samples) for the bin figure,
    /// 0.6 to 1.8 rad/s. (Left out of the JSON: the report writes them as CSV tables.)
    #[serde(skip)]
    pub bin_spectra: Vec<MethodSpectra>,
    /// Largest relative difference between Fig 7 (ω × displacement spectrum) and Fig 8 (the
    /// velocity's own spectrum) at the fundamental peak over HPM, Heun and linear [-].
    pub fig7_fig8_peak_difference: f64,
}

/// The forced-vibration part (wn = 1, eps = 0.5, f = 1, W = 2, from rest).
#[derive(Debug, Clone, Serialize)]
pub struct ForcedResults {
    /// HPM alpha (the root continued from wn) [rad/s].
    pub hpm_alpha: f64,
    /// Every real root of the frequency condition in the search interval [rad/s].
    pub hpm_roots: Vec<f64>,
    /// Roots in (0.5 wn, 1.9 wn) of eq (29b) summed term by term as printed (its second term's
    /// 9R³/4 without eps) [rad/s].
    pub misprint_roots: Vec<f64>,
    /// The same, with the eps restored (a check of [`ForcedResults::hpm_alpha`]) [rad/s].
    pub corrected_roots: Vec<f64>,
    /// Perturbed frequency measured on the converged (DOP853) response, accurate procedure
    /// [rad/s].
    pub measured_perturbed: f64,
    /// Excitation frequency W [rad/s].
    pub excitation: f64,
    /// Peaks of each method by both procedures.
    pub peaks: Vec<PeakTable>,
    /// Time histories for the figures.
    /// (Left out of the JSON: the report writes them as CSV tables.)
    #[serde(skip)]
    pub histories: Vec<(Solver, Trajectory)>,
    /// Spectra for Figs 10-12.
    /// (Left out of the JSON: the report writes them as CSV tables.)
    #[serde(skip)]
    pub spectra: Vec<MethodSpectra>,
}

/// Everything the report shows.
#[derive(Debug, Clone, Serialize)]
pub struct PaperResults {
    /// Table 1.
    pub table1: Vec<Table1Entry>,
    /// Figure 2: alpha against A (wn = 1, eps = 0.1).
    pub figure2: FrequencyCurve,
    /// Figure 3: alpha against eps (wn = 1, A = 1).
    pub figure3: FrequencyCurve,
    /// Accuracy of the formulas over eps A² / wn².
    pub accuracy: FrequencyAccuracy,
    /// Settings of the paper-procedure column.
    pub paper_settings: SpectralSettings,
    /// Settings of the accurate-procedure column.
    pub accurate_settings: SpectralSettings,
    /// Free vibration.
    pub free: FreeResults,
    /// Forced vibration.
    pub forced: ForcedResults,
    /// The paper's percentages re-measured.
    pub percentages: Vec<Percentage>,
    /// The printed sentences decoded into two-decimal readings.
    pub decoded: Vec<Decoded>,
    /// The search for the reading that reproduces the printed numbers.
    pub search: SearchResults,
}

/// Seconds of time history kept for the figures.
pub const HISTORY: f64 = 40.0;
/// Upper end of the plotted spectra [rad/s].
pub const SPECTRUM_BAND: f64 = 7.0;

const PAPER_RECORD: f64 = 100.0;
/// Record lengths of the bin table [s].
pub const BIN_RECORDS: [f64; 16] = [
    20.0, 25.0, 30.0, 40.0, 50.0, 60.0, 80.0, 100.0, 102.0, 150.0, 200.0, 250.0, 263.0, 314.0,
    500.0, 1000.0,
];
/// Band of the rectangular bin-spectrum figure [rad/s].
pub const BIN_BAND: (f64, f64) = (0.6, 1.8);
const ACCURATE_RECORD: f64 = 1000.0;
const OUTPUT_DT: f64 = 0.01;
const HEUN_DT: f64 = 0.01;

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

fn joined(mut a: Vec<f64>, b: Vec<f64>) -> Vec<f64> {
    a.extend(b);
    a
}

fn curve(
    parameter: &'static str,
    fixed: Vec<(&'static str, f64)>,
    values: Vec<f64>,
    case: impl Fn(f64) -> (f64, f64, f64),
) -> Result<FrequencyCurve, Error> {
    let n = values.len();
    let mut c = FrequencyCurve {
        parameter,
        fixed,
        values: Vec::with_capacity(n),
        exact: Vec::with_capacity(n),
        hpm: Vec::with_capacity(n),
        he: Vec::with_capacity(n),
        lindstedt: Vec::with_capacity(n),
    };
    for p in values {
        let (wn, eps, a) = case(p);
        let fc = FrequencyComparison::new(wn, eps, a)?;
        c.values.push(p);
        c.exact.push(fc.exact);
        c.hpm.push(fc.hpm);
        c.he.push(fc.he);
        c.lindstedt.push(fc.lindstedt);
    }
    Ok(c)
}

fn accuracy() -> Result<FrequencyAccuracy, Error> {
    // Frequency / wn depends on eps A^2 / wn^2 only: take wn = A = 1 and eps = lambda.
    let lambdas: Vec<f64> = (0..=250)
        .map(|i| 10f64.powf(-3.0 + 5.0 * i as f64 / 250.0))
        .collect();
    let mut acc = FrequencyAccuracy {
        nonlinearity: Vec::new(),
        hpm: Vec::new(),
        he: Vec::new(),
        lindstedt: Vec::new(),
        hpm_max: (0.0, 0.0),
        he_max: (0.0, 0.0),
        large_limit: (0.0, 0.0),
        ratio: Vec::new(),
        ratio_range: (f64::INFINITY, f64::NEG_INFINITY),
    };
    for l in lambdas {
        let e = FrequencyComparison::new(1.0, l, 1.0)?.relative_errors();
        if e.hpm.abs() > acc.hpm_max.0.abs() {
            acc.hpm_max = (e.hpm, l);
        }
        if e.he.abs() > acc.he_max.0.abs() {
            acc.he_max = (e.he, l);
        }
        acc.nonlinearity.push(l);
        acc.hpm.push(e.hpm);
        acc.he.push(e.he);
        acc.lindstedt.push(e.lindstedt);
        let ratio = e.hpm / e.he;
        acc.ratio_range = (acc.ratio_range.0.min(ratio), acc.ratio_range.1.max(ratio));
        acc.ratio.push(ratio);
    }
    let far = FrequencyComparison::new(1.0, 1e12, 1.0)?.relative_errors();
    acc.large_limit = (far.hpm, far.he);
    Ok(acc)
}

fn band_spectra(
    analyzer: &mut SpectrumAnalyzer,
    method: Solver,
    tr: &Trajectory,
) -> Result<MethodSpectra, Error> {
    let x = analyzer.amplitude_spectrum(&tr.x, tr.output_dt, Window::Hann)?;
    let v = analyzer.amplitude_spectrum(&tr.v, tr.output_dt, Window::Hann)?;
    let a = analyzer.amplitude_spectrum(&tr.a, tr.output_dt, Window::Hann)?;
    let keep = x.omega.iter().take_while(|w| **w <= SPECTRUM_BAND).count();
    Ok(MethodSpectra {
        method,
        omega: x.omega[..keep].to_vec(),
        displacement: x.amplitude[..keep].to_vec(),
        velocity: v.amplitude[..keep].to_vec(),
        acceleration: a.amplitude[..keep].to_vec(),
        velocity_from_displacement: x.omega[..keep]
            .iter()
            .zip(&x.amplitude[..keep])
            .map(|(w, amp)| w * amp)
            .collect(),
    })
}

fn head(tr: &Trajectory, seconds: f64) -> Trajectory {
    let n = ((seconds / tr.output_dt).round() as usize + 1).min(tr.len());
    Trajectory {
        output_dt: tr.output_dt,
        t: tr.t[..n].to_vec(),
        x: tr.x[..n].to_vec(),
        v: tr.v[..n].to_vec(),
        a: tr.a[..n].to_vec(),
    }
}

fn peak_tables(paper: &Analysis, accurate: &Analysis) -> Vec<PeakTable> {
    paper
        .methods
        .iter()
        .filter_map(|p| {
            let a = accurate.method(p.solver)?;
            Some(PeakTable {
                method: p.solver,
                paper: [
                    p.peaks.displacement.clone(),
                    p.peaks.velocity.clone(),
                    p.peaks.acceleration.clone(),
                ],
                accurate: [
                    a.peaks.displacement.clone(),
                    a.peaks.velocity.clone(),
                    a.peaks.acceleration.clone(),
                ],
            })
        })
        .collect()
}

fn analyses(
    duffing: &Duffing,
    initial: State,
    solvers: &[Solver],
    max_peaks: usize,
) -> Result<(Analysis, Analysis), Error> {
    let mut paper = AnalysisConfig::new(OutputGrid::new(PAPER_RECORD, OUTPUT_DT)?);
    paper.solvers = solvers.to_vec();
    paper.procedure = Procedure::Paper;
    paper.max_peaks = max_peaks;
    paper.integrator.dt = HEUN_DT;
    let mut accurate = paper.clone();
    accurate.grid = OutputGrid::new(ACCURATE_RECORD, OUTPUT_DT)?;
    accurate.procedure = Procedure::Accurate;
    Ok((
        run_analysis(duffing, initial, None, &paper)?,
        run_analysis(duffing, initial, None, &accurate)?,
    ))
}

/// The peak of `peaks` nearest `target` within `tol` [rad/s].
fn near(peaks: &[Peak], target: f64, tol: f64) -> Option<Peak> {
    peaks
        .iter()
        .filter(|p| (p.frequency - target).abs() <= tol)
        .min_by(|a, b| {
            (a.frequency - target)
                .abs()
                .total_cmp(&(b.frequency - target).abs())
        })
        .copied()
}

fn pct(value: f64, reference: f64) -> f64 {
    100.0 * (value - reference) / reference
}

/// Computes everything the paper report shows.
///
/// # Errors
/// Solver failures on the canonical cases (none are expected).
pub fn paper_results(mut progress: impl FnMut(&str)) -> Result<PaperResults, Error> {
    progress("Table 1 and Figures 2-3");
    let table1 = table1()?;
    let figure2 = curve(
        "amplitude",
        vec![("wn", 1.0), ("eps", 0.1)],
        // Fine over the paper's range (Table 1: A <= 3 m), coarse beyond.
        joined(linspace(0.0, 3.2, 65), linspace(3.4, 32.0, 144)),
        |a| (1.0, 0.1, a),
    )?;
    let figure3 = curve(
        "eps",
        vec![("wn", 1.0), ("amplitude", 1.0)],
        // Fine over the paper's range (Table 1: eps <= 0.1), coarse beyond.
        joined(linspace(0.0, 0.105, 43), linspace(0.5, 100.0, 200)),
        |e| (1.0, e, 1.0),
    )?;
    let accuracy = accuracy()?;

    progress("free vibration");
    let duffing = samples::paper_free();
    let initial = samples::paper_free_state();
    let amplitude = samples::PAPER_FREE_AMPLITUDE;
    let exact = ExactFree::new(&duffing, amplitude)?;
    let exact_harmonics: Vec<(f64, f64)> = exact
        .harmonics(3)
        .into_iter()
        .map(|t| (t.frequency, t.amplitude))
        .collect();
    let free_solvers = [
        Solver::Exact,
        Solver::Hpm,
        Solver::Linear,
        Solver::Heun,
        Solver::Dop853,
    ];
    let (paper_free, accurate_free) = analyses(&duffing, initial, &free_solvers, 3)?;
    let exact_tr = &accurate_free
        .method(Solver::Exact)
        .expect("exact ran")
        .trajectory;
    let span = 5.0 * exact.period();
    let f1_exact = exact_harmonics[0];
    let errors = accurate_free
        .methods
        .iter()
        .filter(|m| m.solver != Solver::Exact)
        .map(|m| {
            let first_periods = m
                .trajectory
                .x
                .iter()
                .zip(&exact_tr.x)
                .zip(&exact_tr.t)
                .take_while(|(_, t)| **t <= span)
                .map(|((a, b), _)| (a - b).abs())
                .fold(0.0, f64::max);
            let fundamental = m
                .peaks
                .displacement
                .iter()
                .min_by(|a, b| {
                    (a.frequency - f1_exact.0)
                        .abs()
                        .total_cmp(&(b.frequency - f1_exact.0).abs())
                })
                .copied()
                .unwrap_or(Peak {
                    frequency: f64::NAN,
                    amplitude: f64::NAN,
                });
            ErrorSplit {
                method: m.solver,
                first_periods,
                periods_span: span,
                amplitude: fundamental.amplitude - f1_exact.1,
                frequency: fundamental.frequency - f1_exact.0,
                phase_drift_1000: (fundamental.frequency - f1_exact.0) * ACCURATE_RECORD,
            }
        })
        .collect();
    let mut analyzer = SpectrumAnalyzer::new();
    let mut spectra = Vec::new();
    let mut histories = Vec::new();
    for m in &accurate_free.methods {
        spectra.push(band_spectra(&mut analyzer, m.solver, &m.trajectory)?);
        histories.push((m.solver, head(&m.trajectory, HISTORY)));
    }

    progress("modified Euler step study");
    let eom = duffing.equation();
    let e0 = eom.energy(initial.x, initial.v).unwrap_or(0.0);
    let mut heun_steps = Vec::new();
    for dt in [0.005, 0.01, 0.02, 0.05, 0.1] {
        let cfg = IntegratorConfig {
            method: Method::Heun,
            dt,
            ..IntegratorConfig::default()
        };
        let grid = OutputGrid::new(ACCURATE_RECORD, OUTPUT_DT)?;
        let sol = integrate(&eom, initial, &grid, &cfg)?;
        let tr = &sol.trajectory;
        let energy_at = |t: f64| {
            let s = tr.at(t).expect("within the record");
            (eom.energy(s.x, s.v).unwrap_or(0.0) - e0) / e0
        };
        let first = head(tr, PAPER_RECORD);
        let acc = analyzer.series_peaks(&first.x, first.output_dt, Procedure::Accurate, 1)?;
        let pap = analyzer.series_peaks(&first.x, first.output_dt, Procedure::Paper, 1)?;
        let longer = head(tr, 200.0);
        let pap200 = analyzer.series_peaks(&longer.x, longer.output_dt, Procedure::Paper, 1)?;
        heun_steps.push(HeunStep {
            dt,
            energy_change_100: energy_at(100.0),
            energy_change_1000: energy_at(1000.0),
            frequency_accurate: acc.first().map_or(f64::NAN, |p| p.frequency),
            frequency_paper: pap.first().map_or(f64::NAN, |p| p.frequency),
            frequency_paper_200: pap200.first().map_or(f64::NAN, |p| p.frequency),
            amplitude_paper: pap.first().map_or(f64::NAN, |p| p.amplitude),
        });
    }

    progress("FFT bin study");
    let mut bins = Vec::new();
    let hpm_tr = &accurate_free
        .method(Solver::Hpm)
        .expect("hpm ran")
        .trajectory;
    for record in BIN_RECORDS {
        let first = head(exact_tr, record);
        let pap = analyzer.series_peaks(&first.x, first.output_dt, Procedure::Paper, 1)?;
        let hpm_head = head(hpm_tr, record);
        let hpm_pap =
            analyzer.series_peaks(&hpm_head.x, hpm_head.output_dt, Procedure::Paper, 1)?;
        let n = crate::spectral::fft_length(first.len()) as f64;
        bins.push(BinReading {
            record,
            resolution: 2.0 * std::f64::consts::PI / (n * first.output_dt),
            frequency: pap.first().map_or(f64::NAN, |p| p.frequency),
            amplitude: pap.first().map_or(f64::NAN, |p| p.amplitude),
            hpm_frequency: hpm_pap.first().map_or(f64::NAN, |p| p.frequency),
        });
    }

    let mut bin_spectra = Vec::new();
    for m in &paper_free.methods {
        if matches!(m.solver, Solver::Dop853) {
            continue;
        }
        let tr = &m.trajectory;
        let x = analyzer.amplitude_spectrum(&tr.x, tr.output_dt, Window::Rectangular)?;
        let v = analyzer.amplitude_spectrum(&tr.v, tr.output_dt, Window::Rectangular)?;
        let a = analyzer.amplitude_spectrum(&tr.a, tr.output_dt, Window::Rectangular)?;
        let keep: Vec<usize> = (0..x.omega.len())
            .filter(|&k| x.omega[k] >= BIN_BAND.0 && x.omega[k] <= BIN_BAND.1)
            .collect();
        let pick = |s: &[f64]| keep.iter().map(|&k| s[k]).collect::<Vec<f64>>();
        bin_spectra.push(MethodSpectra {
            method: m.solver,
            omega: pick(&x.omega),
            displacement: pick(&x.amplitude),
            velocity: pick(&v.amplitude),
            acceleration: pick(&a.amplitude),
            velocity_from_displacement: keep.iter().map(|&k| x.omega[k] * x.amplitude[k]).collect(),
        });
    }
    let fig7_fig8_peak_difference = spectra
        .iter()
        .filter(|s| matches!(s.method, Solver::Hpm | Solver::Heun | Solver::Linear))
        .map(|s| {
            let k = (0..s.omega.len())
                .max_by(|&i, &j| s.velocity[i].total_cmp(&s.velocity[j]))
                .unwrap_or(0);
            (s.velocity_from_displacement[k] / s.velocity[k] - 1.0).abs()
        })
        .fold(0.0, f64::max);
    let free = FreeResults {
        exact_frequency: exact.frequency(),
        exact_harmonics,
        hpm_alpha: accurate_free.hpm.as_ref().map_or(f64::NAN, |h| h.alpha),
        he_frequency: FrequencyComparison::new(duffing.wn(), duffing.eps(), amplitude)?.he,
        peaks: peak_tables(&paper_free, &accurate_free),
        errors,
        histories,
        spectra,
        heun_steps,
        bins,
        bin_spectra,
        fig7_fig8_peak_difference,
    };

    progress("forced vibration");
    let forced_case = samples::paper_forced();
    let forced_solvers = [Solver::Hpm, Solver::Linear, Solver::Heun, Solver::Dop853];
    let (paper_forced, accurate_forced) =
        analyses(&forced_case, State::rest(), &forced_solvers, 6)?;
    let hpm = accurate_forced.hpm.clone().expect("HPM ran");
    let w = forced_case.omega();
    let wn = forced_case.wn();
    let dop = accurate_forced.method(Solver::Dop853).expect("dop853 ran");
    let measured_perturbed = dop
        .peaks
        .displacement
        .iter()
        .filter(|p| p.frequency > 0.5 * wn && p.frequency < w - 0.1 * wn)
        .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
        .map_or(f64::NAN, |p| p.frequency);
    let mut spectra = Vec::new();
    let mut histories = Vec::new();
    for m in &accurate_forced.methods {
        spectra.push(band_spectra(&mut analyzer, m.solver, &m.trajectory)?);
        histories.push((m.solver, head(&m.trajectory, HISTORY)));
    }
    let misprint_roots = eq29_roots(&forced_case, Eq29::AsPrinted);
    let corrected_roots = eq29_roots(&forced_case, Eq29::Corrected);
    let forced = ForcedResults {
        hpm_alpha: hpm.alpha,
        hpm_roots: hpm.roots.clone(),
        misprint_roots,
        corrected_roots,
        measured_perturbed,
        excitation: w,
        peaks: peak_tables(&paper_forced, &accurate_forced),
        histories,
        spectra,
    };

    progress("search over reading settings");
    let search = paper_search::search()?;
    progress("percentages");
    let (percentages, decoded) = percentages(
        &accurate_free,
        &free,
        &accurate_forced,
        wn,
        w,
        measured_perturbed,
        &search,
    );
    Ok(PaperResults {
        table1,
        figure2,
        figure3,
        accuracy,
        paper_settings: SpectralSettings::new(Procedure::Paper, PAPER_RECORD, OUTPUT_DT, HEUN_DT),
        accurate_settings: SpectralSettings::new(
            Procedure::Accurate,
            ACCURATE_RECORD,
            OUTPUT_DT,
            HEUN_DT,
        ),
        free,
        forced,
        percentages,
        decoded,
        search,
    })
}

/// Which eq (29b) to sum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Eq29 {
    /// As printed: the second term's 9R³/4 without eps.
    AsPrinted,
    /// With eps restored (eq 25b).
    Corrected,
}

/// Σ r_i of eq (29b) summed term by term (see `solve::hpm::forced` for r1..r8).
fn eq29_sum(duffing: &Duffing, which: Eq29, a: f64) -> f64 {
    let (wn, eps, f, big_w) = (
        duffing.wn(),
        duffing.eps(),
        duffing.force(),
        duffing.omega(),
    );
    let w = wn * wn;
    let q = |nu: f64| w - nu * nu;
    let r = f / (a * a - big_w * big_w);
    let r3 = r * r * r;
    let h1 = r * (a * a - w) - 9.0 * eps * r3 / 4.0;
    let h2 = r * q(a)
        + match which {
            Eq29::AsPrinted => 9.0 * r3 / 4.0,
            Eq29::Corrected => 9.0 * eps * r3 / 4.0,
        };
    let h3 = eps * r3 / 4.0;
    let h4 = 3.0 * h3;
    let (t1, t2, t3, t4) = (
        2.0 * a - big_w,
        2.0 * a + big_w,
        2.0 * big_w - a,
        2.0 * big_w + a,
    );
    h1 / q(big_w) + h2 / q(a) - h3 / q(3.0 * big_w) + h3 / q(3.0 * a) - h4 / q(t1) - h4 / q(t2)
        + h4 / q(t3)
        + h4 / q(t4)
}

/// Sign changes of eq (29b) in (0.5 wn, 1.9 wn) refined by bisection; a change across a pole
/// (where |Σ| grows instead of vanishing) is not a root and is dropped.
fn eq29_roots(duffing: &Duffing, which: Eq29) -> Vec<f64> {
    let wn = duffing.wn();
    let g = |a: f64| eq29_sum(duffing, which, a);
    let n = 20_000;
    let (lo, hi) = (0.5 * wn, 1.9 * wn);
    let mut roots = Vec::new();
    let mut prev = (lo, g(lo));
    for i in 1..=n {
        let a = lo + (hi - lo) * i as f64 / n as f64;
        let ga = g(a);
        if prev.1.is_finite() && ga.is_finite() && prev.1.signum() != ga.signum() {
            let (mut l, mut r) = (prev.0, a);
            let gl = prev.1;
            for _ in 0..100 {
                let m = 0.5 * (l + r);
                if g(m).signum() == gl.signum() {
                    l = m;
                } else {
                    r = m;
                }
            }
            let root = 0.5 * (l + r);
            let value = g(root).abs();
            if value < 1e-6 * (gl.abs() + ga.abs()).max(1e-300) || value < 1e-9 {
                roots.push(root);
            }
        }
        prev = (a, ga);
    }
    roots
}

/// The paper's printed percentages (13 sentences, 26 numbers); see
/// [`paper_search::PRINTED`].
pub use super::paper_search::PRINTED;

fn percentages(
    accurate_free: &Analysis,
    free: &FreeResults,
    accurate_forced: &Analysis,
    wn: f64,
    w: f64,
    perturbed: f64,
    search: &SearchResults,
) -> (Vec<Percentage>, Vec<Decoded>) {
    let quantity_index = |q: &str| match q {
        "displacement" => 0,
        "velocity" => 1,
        _ => 2,
    };
    let pick =
        |a: &Analysis, s: Solver, q: usize, peak: &str, reference_freq: f64| -> Option<Peak> {
            let m = a.method(s)?;
            let peaks = match q {
                0 => &m.peaks.displacement,
                1 => &m.peaks.velocity,
                _ => &m.peaks.acceleration,
            };
            match peak {
                "dominant" => peaks.first().copied(),
                "excitation" => near(peaks, w, 0.1 * wn),
                // The perturbed peak: the method's own peak nearest the reference's perturbed one.
                _ => near(peaks, reference_freq, 0.3 * wn),
            }
        };
    let value = |measure: &str, p: Peak| {
        if measure == "amplitude" {
            p.amplitude
        } else {
            p.frequency
        }
    };
    // Our accurate Heun value of each sentence: the centre of the decoding.
    let mut expected = [0.0; 13];
    for (i, row) in PRINTED.iter().enumerate() {
        let aa = if row.0 == "free" {
            accurate_free
        } else {
            accurate_forced
        };
        expected[i] = pick(aa, Solver::Heun, quantity_index(row.1), row.3, perturbed)
            .map_or(1.0, |p| value(row.2, p));
    }
    let decoded = paper_search::decode(&expected);
    let notes = contradictions(&decoded);
    let best = search.best.first();
    let mut out = Vec::new();
    for (i, &(case, quantity, measure, peak, hpm_printed, odm_printed)) in
        PRINTED.iter().enumerate()
    {
        let q = quantity_index(quantity);
        let aa = if case == "free" {
            accurate_free
        } else {
            accurate_forced
        };
        for (j, (method, printed)) in [(Solver::Hpm, hpm_printed), (Solver::Linear, odm_printed)]
            .into_iter()
            .enumerate()
        {
            let reference = pick(aa, Solver::Heun, q, peak, perturbed);
            let accurate = reference.and_then(|reference| {
                let target = if peak == "perturbed" {
                    reference.frequency
                } else {
                    perturbed
                };
                let mine = pick(aa, method, q, peak, target)?;
                Some(pct(value(measure, mine), value(measure, reference)))
            });
            let exact = if case == "free" {
                let (f1, a1) = free.exact_harmonics[0];
                let reference = match measure {
                    "frequency" => f1,
                    _ => a1 * f1.powi(q as i32),
                };
                pick(aa, method, q, peak, f1).map(|p| pct(value(measure, p), reference))
            } else {
                None
            };
            let d = &decoded[i];
            out.push(Percentage {
                case,
                quantity,
                measure,
                peak,
                method,
                printed,
                best_setting: best.map(|b| b.values[paper_search::READINGS + 2 * i + j]),
                accurate_procedure: accurate,
                exact,
                decoded: d.readings.map(|(n, h, o)| (n, if j == 0 { h } else { o })),
                contradiction: notes[2 * i + j].clone(),
            });
        }
    }
    (out, decoded)
}

/// For each of the 26 printed numbers (order of [`PRINTED`], HPM then ODM), why it contradicts
/// another printed number, if it does: (1) its sentence does not decode (no one numerical
/// reading gives both numbers); (2) the same frequency (same case and peak) is printed with
/// different percentages in different sentences; (3) the free-vibration velocity and
/// acceleration amplitudes it decodes to differ from the paper's own 1.13 m/s and 1.32 m/s².
pub fn contradictions(decoded: &[Decoded]) -> Vec<Option<String>> {
    let mut notes: Vec<Vec<String>> = vec![Vec::new(); 2 * PRINTED.len()];
    for (i, d) in decoded.iter().enumerate() {
        let row = PRINTED[i];
        if d.readings.is_none() {
            let list = |v: &[f64]| {
                v.iter()
                    .map(|x| format!("{x:.2}"))
                    .collect::<Vec<_>>()
                    .join(" or ")
            };
            let text = format!(
                "no single numerical reading gives both numbers of this sentence: HPM {:+}% needs {}, ODM {:+}% needs {}",
                row.4,
                list(&d.hpm_alone),
                row.5,
                list(&d.odm_alone)
            );
            notes[2 * i].push(text.clone());
            notes[2 * i + 1].push(text);
        }
    }
    for (i, a) in PRINTED.iter().enumerate() {
        if a.2 != "frequency" {
            continue;
        }
        for (j, b) in PRINTED.iter().enumerate() {
            if i == j || b.2 != "frequency" || a.0 != b.0 || a.3 != b.3 {
                continue;
            }
            for (m, (x, y)) in [(a.4, b.4), (a.5, b.5)].into_iter().enumerate() {
                if (x - y).abs() > 1e-9 {
                    notes[2 * i + m].push(format!(
                        "the same {} frequency is printed as {:+}% for the {}",
                        a.3, y, b.1
                    ));
                }
            }
        }
    }
    for (i, row) in PRINTED.iter().enumerate() {
        let stated = match (row.0, row.1, row.2) {
            ("free", "velocity", "amplitude") => 1.13,
            ("free", "acceleration", "amplitude") => 1.32,
            _ => continue,
        };
        if let Some((_, h, _)) = decoded[i].readings {
            if (h - stated).abs() > 1e-9 {
                notes[2 * i].push(format!(
                    "decodes to an HPM {} of {h:.2}, but the paper computes {stated:.2}",
                    row.1
                ));
            }
        }
    }
    notes
        .into_iter()
        .map(|v| {
            if v.is_empty() {
                None
            } else {
                Some(v.join("; "))
            }
        })
        .collect()
}
