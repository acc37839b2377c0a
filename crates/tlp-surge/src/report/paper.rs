//! Every number of the paper reproduction (`tlp-surge paper`), computed from the canonical cases.
//!
//! The figures and the report text are rendered by the CLI from [`PaperResults`]; nothing here
//! draws or formats HTML. Settings of each spectral column are recorded beside its numbers.

use super::analysis::{run_analysis, Analysis, AnalysisConfig, Solver};
use super::frequency::{table1, FrequencyComparison, Table1Entry};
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
        let n = (record / output_dt).round() + 1.0;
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

/// One of the paper's "X % less than numerical" sentences, re-measured.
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
    /// "hpm" or "linear" (the paper's ODM).
    pub method: Solver,
    /// Printed percent difference against the numerical method (negative: less).
    pub printed: f64,
    /// Ours, paper procedure, against Heun.
    pub paper_procedure: Option<f64>,
    /// Ours, accurate procedure, against Heun.
    pub accurate_procedure: Option<f64>,
    /// Ours against the exact solution's harmonic (free case only).
    pub exact: Option<f64>,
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
    /// Largest |x − x_exact| over [0, 1000] s of each method [m].
    pub max_error: Vec<(Solver, f64)>,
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
    /// FFT bin study.
    pub bins: Vec<BinReading>,
}

/// The forced-vibration part (wn = 1, eps = 0.5, f = 1, W = 2, from rest).
#[derive(Debug, Clone, Serialize)]
pub struct ForcedResults {
    /// HPM alpha (the root continued from wn) [rad/s].
    pub hpm_alpha: f64,
    /// Every real root of the frequency condition in the search interval [rad/s].
    pub hpm_roots: Vec<f64>,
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
}

/// Seconds of time history kept for the figures.
pub const HISTORY: f64 = 40.0;
/// Upper end of the plotted spectra [rad/s].
pub const SPECTRUM_BAND: f64 = 7.0;

const PAPER_RECORD: f64 = 100.0;
const ACCURATE_RECORD: f64 = 1000.0;
const OUTPUT_DT: f64 = 0.01;
const HEUN_DT: f64 = 0.01;

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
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
        linspace(0.0, 32.0, 161),
        |a| (1.0, 0.1, a),
    )?;
    let figure3 = curve(
        "eps",
        vec![("wn", 1.0), ("amplitude", 1.0)],
        linspace(0.0, 100.0, 201),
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
    let max_error = accurate_free
        .methods
        .iter()
        .filter(|m| m.solver != Solver::Exact)
        .map(|m| {
            let e = m
                .trajectory
                .x
                .iter()
                .zip(&exact_tr.x)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            (m.solver, e)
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
    for record in [50.0, 100.0, 102.0, 200.0, 314.0, 500.0, 1000.0] {
        let first = head(exact_tr, record);
        let pap = analyzer.series_peaks(&first.x, first.output_dt, Procedure::Paper, 1)?;
        let hpm_head = head(hpm_tr, record);
        let hpm_pap =
            analyzer.series_peaks(&hpm_head.x, hpm_head.output_dt, Procedure::Paper, 1)?;
        let n = first.len() as f64;
        bins.push(BinReading {
            record,
            resolution: 2.0 * std::f64::consts::PI / (n * first.output_dt),
            frequency: pap.first().map_or(f64::NAN, |p| p.frequency),
            amplitude: pap.first().map_or(f64::NAN, |p| p.amplitude),
            hpm_frequency: hpm_pap.first().map_or(f64::NAN, |p| p.frequency),
        });
    }

    let free = FreeResults {
        exact_frequency: exact.frequency(),
        exact_harmonics,
        hpm_alpha: accurate_free.hpm.as_ref().map_or(f64::NAN, |h| h.alpha),
        he_frequency: FrequencyComparison::new(duffing.wn(), duffing.eps(), amplitude)?.he,
        peaks: peak_tables(&paper_free, &accurate_free),
        max_error,
        histories,
        spectra,
        heun_steps,
        bins,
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
    let forced = ForcedResults {
        hpm_alpha: hpm.alpha,
        hpm_roots: hpm.roots.clone(),
        measured_perturbed,
        excitation: w,
        peaks: peak_tables(&paper_forced, &accurate_forced),
        histories,
        spectra,
    };

    progress("percentages");
    let percentages = percentages(
        &paper_free,
        &accurate_free,
        &free,
        &paper_forced,
        &accurate_forced,
        wn,
        w,
        measured_perturbed,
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
    })
}

/// The paper's printed percentages: (case, quantity, measure, peak, HPM %, ODM %).
pub const PRINTED: [(&str, &str, &str, &str, f64, f64); 11] = [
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
        "acceleration",
        "amplitude",
        "perturbed",
        2.63,
        -13.15,
    ),
];

#[allow(clippy::too_many_arguments)]
fn percentages(
    paper_free: &Analysis,
    accurate_free: &Analysis,
    free: &FreeResults,
    paper_forced: &Analysis,
    accurate_forced: &Analysis,
    wn: f64,
    w: f64,
    perturbed: f64,
) -> Vec<Percentage> {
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
    let mut out = Vec::new();
    for (case, quantity, measure, peak, hpm_printed, odm_printed) in PRINTED {
        let q = quantity_index(quantity);
        let (pa, aa) = if case == "free" {
            (paper_free, accurate_free)
        } else {
            (paper_forced, accurate_forced)
        };
        let value = |p: Peak| {
            if measure == "amplitude" {
                p.amplitude
            } else {
                p.frequency
            }
        };
        for (method, printed) in [(Solver::Hpm, hpm_printed), (Solver::Linear, odm_printed)] {
            let diff = |a: &Analysis| -> Option<f64> {
                let reference = pick(a, Solver::Heun, q, peak, perturbed)?;
                let target = if peak == "perturbed" {
                    reference.frequency
                } else {
                    perturbed
                };
                let mine = pick(a, method, q, peak, target)?;
                Some(pct(value(mine), value(reference)))
            };
            let exact = if case == "free" {
                let (f1, a1) = free.exact_harmonics[0];
                let reference = match measure {
                    "frequency" => f1,
                    _ => a1 * f1.powi(q as i32),
                };
                pick(aa, method, q, peak, f1).map(|p| pct(value(p), reference))
            } else {
                None
            };
            out.push(Percentage {
                case,
                quantity,
                measure,
                peak,
                method,
                printed,
                paper_procedure: diff(pa),
                accurate_procedure: diff(aa),
                exact,
            });
        }
    }
    out
}
