//! `tlp-surge free` and `tlp-surge forced`: every method on one case, spectra, comparisons.

use super::{fmt, print_json};
use crate::args::{ForcedArgs, FreeArgs, RunArgs};
use crate::numeric::show;
use crate::output::{CsvWriter, OutputDir, TextTable};
use crate::UsageError;
use anyhow::{Context, Result};
use serde_json::{json, Map, Value};
use tlp_surge::eom::{Duffing, DuffingParams, State, SurgeEquation};
use tlp_surge::error::InvalidParameter;
use tlp_surge::model::PerUnitMass;
use tlp_surge::report::memory::{human_bytes, AnalysisMemory};
use tlp_surge::report::{compare_peaks, run_analysis, Analysis, AnalysisConfig, Solver};
use tlp_surge::solve::hpm::forced::RootSearch;
use tlp_surge::solve::integrate::IntegratorConfig;
use tlp_surge::solve::OutputGrid;
use tlp_surge::spectral::{Procedure, SpectrumAnalyzer, Window};

use super::checks::{self, Named};
use super::platform::PhysicalCase;

/// `println!` into a String (the text report is rendered before the output folder is written,
/// which may free the trajectories).
macro_rules! outln {
    ($o:expr, $($t:tt)*) => {{
        $o.push_str(&format!($($t)*));
        $o.push('\n');
    }};
}

/// `print!` into a String.
macro_rules! out {
    ($o:expr, $($t:tt)*) => {
        $o.push_str(&format!($($t)*))
    };
}

/// Which kind of run.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Free,
    Forced,
}

pub fn free(a: FreeArgs) -> Result<()> {
    if let Some(path) = &a.case {
        let case = PhysicalCase::load(path, a.tendon.as_deref(), a.zeta, Some(a.amplitude), false)?;
        let initial = State::new(case.amplitude.unwrap_or(0.0), 0.0)?;
        return execute(
            case.duffing,
            initial,
            Some(&case.eom),
            a.run,
            Kind::Free,
            None,
            Some(&case),
        );
    }
    let duffing = Duffing::new(DuffingParams {
        wn: a.wn.unwrap_or(1.0),
        eps: a.eps.unwrap_or(0.5),
        zeta: a.zeta.unwrap_or(0.0),
        force: 0.0,
        omega: 0.0,
    })?;
    let initial = State::new(a.amplitude.unwrap_or(1.0), 0.0)?;
    execute(duffing, initial, None, a.run, Kind::Free, None, None)
}

pub fn forced(a: ForcedArgs) -> Result<()> {
    let initial = State::new(a.x0, a.v0)?;
    if let Some(path) = &a.case {
        let case = PhysicalCase::load(path, a.tendon.as_deref(), a.zeta, None, true)?;
        let search = root_search(a.alpha_min, a.alpha_max, &case.duffing)?;
        return execute(
            case.duffing,
            initial,
            Some(&case.eom),
            a.run,
            Kind::Forced,
            search,
            Some(&case),
        );
    }
    let duffing = Duffing::new(DuffingParams {
        wn: a.wn.unwrap_or(1.0),
        eps: a.eps.unwrap_or(0.5),
        zeta: a.zeta.unwrap_or(0.0),
        force: a.force.unwrap_or(1.0),
        omega: a.omega.unwrap_or(2.0),
    })?;
    if duffing.force() == 0.0 {
        return Err(InvalidParameter::new(
            "force",
            0.0,
            "non-zero for a forced run (use `tlp-surge free` for free vibration)",
        )
        .into());
    }
    let search = root_search(a.alpha_min, a.alpha_max, &duffing)?;
    execute(duffing, initial, None, a.run, Kind::Forced, search, None)
}

fn root_search(lo: Option<f64>, hi: Option<f64>, duffing: &Duffing) -> Result<Option<RootSearch>> {
    if lo.is_none() && hi.is_none() {
        return Ok(None);
    }
    let d = RootSearch::for_duffing(duffing);
    let s = RootSearch {
        lo: lo.unwrap_or(d.lo),
        hi: hi.unwrap_or(d.hi),
        ..d
    };
    if !(s.lo.is_finite() && s.lo > 0.0) {
        return Err(InvalidParameter::new("alpha-min", s.lo, "a finite number > 0 rad/s").into());
    }
    if !(s.hi.is_finite() && s.hi > s.lo) {
        return Err(
            InvalidParameter::new("alpha-max", s.hi, "finite and > alpha-min rad/s").into(),
        );
    }
    Ok(Some(s))
}

fn execute(
    duffing: Duffing,
    initial: State,
    eom: Option<&SurgeEquation<PerUnitMass>>,
    run: RunArgs,
    kind: Kind,
    search: Option<RootSearch>,
    case: Option<&PhysicalCase>,
) -> Result<()> {
    // Validate everything before computing anything.
    let command = if kind == Kind::Free { "free" } else { "forced" };
    let inputs = inputs(&duffing, initial, kind, case.is_some());
    let duration = match (run.duration, case.and_then(|c| c.duration)) {
        (Some(v), _) => Named {
            name: "--duration",
            value: v,
        },
        (None, Some(v)) => Named {
            name: "duration_s (case file)",
            value: v,
        },
        (None, None) => Named {
            name: "--duration",
            value: 1000.0,
        },
    };
    let output_dt = match (run.output_dt, case.and_then(|c| c.output_dt)) {
        (Some(v), _) => Named {
            name: "--output-dt",
            value: v,
        },
        (None, Some(v)) => Named {
            name: "output_dt_s (case file)",
            value: v,
        },
        (None, None) => Named {
            name: "--output-dt",
            value: 0.01,
        },
    };
    let grid = checks::grid(duration, output_dt)?;
    let integrator = IntegratorConfig {
        dt: run.dt,
        rtol: run.rtol,
        atol: run.atol,
        max_steps: run.max_steps,
        ..IntegratorConfig::default()
    };
    integrator.validate()?;
    let procedure: Procedure = run
        .spectrum
        .parse()
        .map_err(|e| UsageError(format!("invalid --spectrum = {:?}: {e}", run.spectrum)))?;
    let solvers = run
        .method
        .iter()
        .map(|m| {
            m.parse::<Solver>()
                .map_err(|e| UsageError(format!("invalid --method: {e}")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let reference = match &run.reference {
        Some(r) => Some(
            r.parse::<Solver>()
                .map_err(|e| UsageError(format!("invalid --reference: {e}")))?,
        ),
        None => None,
    };
    // Exact and HPM cannot carry damping: refuse them on a damped case unless asked to drop it.
    if duffing.is_damped() && !run.ignore_damping {
        if let Some(s) = solvers.iter().find(|s| s.ignores_damping()) {
            return Err(UsageError(format!(
                "{s} cannot carry damping (zeta = {}): drop it from --method, or pass \
                 --ignore-damping to run it on the undamped equation",
                duffing.zeta()
            ))
            .into());
        }
    }
    let last = grid.time(grid.len() - 1);
    let mut at: Vec<f64> = Vec::new();
    for &t in &run.at {
        if !(t.is_finite() && t >= 0.0 && t <= last) {
            return Err(UsageError(format!(
                "invalid --at = {}: must be within [0, {}] s (the duration on the output grid)",
                crate::numeric::show(t),
                crate::numeric::show(last)
            ))
            .into());
        }
        // A time listed twice is reported once.
        if !at.iter().any(|&u| u.to_bits() == t.to_bits()) {
            at.push(t);
        }
    }
    if grid.len() < tlp_surge::spectral::MIN_SAMPLES {
        return Err(UsageError(format!(
            "invalid {} = {} s: the record has {} samples of {} = {} s; the spectra need at least {}",
            duration.name,
            crate::numeric::show(grid.duration()),
            grid.len(),
            output_dt.name,
            crate::numeric::show(grid.output_dt()),
            tlp_surge::spectral::MIN_SAMPLES
        ))
        .into());
    }
    if run.peaks == 0 {
        return Err(UsageError("invalid peaks = 0: must be at least 1".into()).into());
    }
    check_memory(&grid, &duffing, &solvers, case.is_some(), run.max_samples)?;
    let frequencies = checks::scales(&duffing, initial, kind == Kind::Free, &inputs)?;
    checks::aliasing(&grid, &frequencies, output_dt.name)?;
    let fixed = checks::fixed_step_methods(&solvers, &duffing);
    let steps = checks::fixed_step(
        &fixed,
        &grid,
        output_dt.name,
        run.dt,
        run.max_steps,
        &frequencies,
    )?;
    let out = match &run.out {
        Some(dir) => Some(OutputDir::create(
            dir,
            command,
            crate::output::Replace::WithFlag {
                flag: "--overwrite",
                given: run.overwrite,
            },
        )?),
        None => None,
    };
    let methods_run = if solvers.is_empty() {
        Solver::applicable(&duffing).len()
    } else {
        solvers.len()
    };
    if out.is_some() {
        // series.csv: t and x, v, a (and the tension with a case) per method and sample;
        // spectra.csv: omega and three amplitudes per method and bin (about half the samples).
        // A full-precision number takes about 21 bytes with its separator.
        let per_method = if case.is_some() { 4 } else { 3 };
        let values = grid.len() as f64 * (1 + per_method * methods_run) as f64
            + grid.len() as f64 / 2.0 * (1 + 3 * methods_run) as f64;
        let bytes = values * BYTES_PER_CSV_VALUE;
        if bytes > LARGE_OUTPUT_BYTES {
            eprintln!(
                "note: series.csv and spectra.csv will take about {} ({} samples x {} methods); raise {} for less",
                crate::output::show_bytes(bytes),
                grid.len(),
                methods_run,
                output_dt.name
            );
        }
    }
    // Runs expected to take more than about a second show a spinner on stderr (only when stderr
    // is a terminal: indicatif draws nothing otherwise).
    let methods = methods_run as u64;
    let work = steps.saturating_add(grid.len() as u64 * methods);
    let spinner = (work > SPINNER_STEPS).then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        if let Ok(style) = indicatif::ProgressStyle::with_template("{spinner} {msg} ({elapsed})") {
            bar.set_style(style);
        }
        bar.set_message(format!(
            "integrating {} fixed steps and {} output samples per method",
            crate::numeric::show(steps as f64),
            grid.len()
        ));
        bar.enable_steady_tick(std::time::Duration::from_millis(120));
        bar
    });

    let mut config = AnalysisConfig::new(grid);
    config.solvers = solvers;
    config.integrator = integrator;
    config.procedure = procedure;
    config.max_peaks = run.peaks as usize;
    config.ignore_damping = run.ignore_damping;
    config.root_search = search;
    let analysis = run_analysis(&duffing, initial, eom, &config);
    if let Some(bar) = spinner {
        bar.finish_and_clear();
    }
    let mut analysis = analysis.map_err(|e| {
        let limit = matches!(
            e.innermost(),
            tlp_surge::Error::Integrate(
                tlp_surge::solve::integrate::IntegrateError::MaxSteps { .. }
            )
        );
        let e = anyhow::Error::from(e);
        if limit {
            e.context(format!(
                "the step limit --max-steps = {} was reached (raise it for a longer run)",
                show(run.max_steps as f64)
            ))
        } else {
            e
        }
    })?;
    if let Some(case) = case {
        let (k1, k3) = case.tendons.cubic();
        for m in &mut analysis.methods {
            if m.solver.integrator().is_none() {
                m.notes.push(format!(
                    "{} uses the cubic expansion of the `{}` tendon model (k1 = {k1:.6e} N/m, \
                     k3 = {k3:.6e} N/m^3), not its exact force",
                    m.solver,
                    case.model.name()
                ));
            }
        }
    }

    let reference = reference.unwrap_or_else(|| {
        [Solver::Exact, Solver::Dop853, Solver::Rk4]
            .into_iter()
            .find(|s| analysis.method(*s).is_some())
            .unwrap_or(analysis.methods[0].solver)
    });
    if analysis.method(reference).is_none() {
        return Err(UsageError(format!(
            "invalid reference = {reference}: it is not among the methods run"
        ))
        .into());
    }
    if at.is_empty() {
        at = vec![0.0, last];
    }
    let summary = summary_json(&analysis, &config, kind, reference, &at, case);
    // The last guard: no number that floating point could not hold is printed or written.
    crate::numeric::no_null(&summary, &inputs)?;

    // The text report first: writing the folder frees the trajectories as it goes.
    let text = (!run.json).then(|| render_text(&analysis, &config, kind, reference, &at, case));
    if let Some(out) = out {
        write_outputs(&out, analysis, &summary, procedure, case)?;
        let path = out.commit()?;
        if !run.json {
            eprintln!(
                "wrote {} ({})",
                path.display(),
                crate::output::show_bytes(crate::output::folder_bytes(&path) as f64)
            );
        }
    }
    match text {
        Some(text) => {
            print!("{text}");
            Ok(())
        }
        None => print_json(&summary),
    }
}

/// Refuses, before anything runs, a record whose memory would exceed the limit: `--max-samples`
/// when given, else half the physical memory (when it can be read).
fn check_memory(
    grid: &OutputGrid,
    duffing: &Duffing,
    solvers: &[Solver],
    with_case: bool,
    max_samples: Option<u64>,
) -> Result<()> {
    let mut kept: Vec<Solver> = if solvers.is_empty() {
        Solver::applicable(duffing)
    } else {
        solvers.to_vec()
    };
    kept.sort_by_key(|s| s.name());
    kept.dedup();
    // With --case, the tendon-model comparison keeps one more DOP853 record at a time.
    let estimate = AnalysisMemory::new(grid, kept.len() + usize::from(with_case));
    let reduce = "reduce --duration, raise --output-dt or run fewer --method";
    if let Some(max) = max_samples {
        if estimate.samples > max {
            return Err(UsageError(format!(
                "the record has {} samples per method, more than --max-samples = {max} ({estimate}); \
                 {reduce}, or raise --max-samples",
                estimate.samples
            ))
            .into());
        }
        return Ok(());
    }
    if let Some(total) = physical_memory_bytes() {
        let limit = total / 2;
        if estimate.bytes() > limit {
            return Err(UsageError(format!(
                "the run would need {estimate}, more than half the physical memory ({}); \
                 {reduce}, or pass --max-samples {} to run it anyway",
                human_bytes(limit),
                estimate.samples
            ))
            .into());
        }
    }
    Ok(())
}

/// MemTotal of /proc/meminfo in bytes (Linux); None elsewhere.
fn physical_memory_bytes() -> Option<u64> {
    let info = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = info.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    kb.checked_mul(1024)
}

/// Bytes a full-precision CSV number takes with its separator, for the size announced before
/// `--out` files are written.
const BYTES_PER_CSV_VALUE: f64 = 21.0;

/// Output larger than this [bytes] is announced on stderr before it is written.
const LARGE_OUTPUT_BYTES: f64 = 10.0e6;

/// About a second of work (fixed steps plus output samples of all methods; heun and rk4 run at
/// roughly 5e7 steps/s on the paper's case): beyond it, a spinner on stderr shows that the run
/// is alive.
const SPINNER_STEPS: u64 = 20_000_000;

/// The user's inputs, named as typed, for messages about results that overflow.
fn inputs(duffing: &Duffing, initial: State, kind: Kind, case: bool) -> Vec<(&'static str, f64)> {
    let mut v = if case {
        vec![
            ("wn (from the case)", duffing.wn()),
            ("eps (from the case)", duffing.eps()),
        ]
    } else {
        vec![("--wn", duffing.wn()), ("--eps", duffing.eps())]
    };
    match kind {
        Kind::Free => v.push(("--initial-amplitude", initial.x)),
        Kind::Forced => {
            if !case {
                v.push(("--force", duffing.force()));
                v.push(("--omega", duffing.omega()));
            }
            v.push(("--x0", initial.x));
            v.push(("--v0", initial.v));
        }
    }
    v
}

fn summary_json(
    analysis: &Analysis,
    config: &AnalysisConfig,
    kind: Kind,
    reference: Solver,
    at: &[f64],
    case: Option<&PhysicalCase>,
) -> Value {
    let d = &analysis.duffing;
    let mut methods = Map::new();
    for m in &analysis.methods {
        let samples: Vec<Value> = at
            .iter()
            .filter_map(|&t| m.trajectory.at(t))
            .map(|s| json!({"t": s.t, "x": s.x, "v": s.v, "a": s.a}))
            .collect();
        let mut entry = json!({
            "samples": samples,
            "peaks": m.peaks,
            "notes": m.notes,
        });
        if let Some(stats) = &m.stats {
            entry["stats"] = json!(stats);
        }
        if let Some(case) = case {
            entry["tension"] = case.tension_summary(&m.trajectory);
        }
        methods.insert(m.solver.name().to_string(), entry);
    }
    let rows = compare_peaks(analysis, reference, 2, 0.1 * d.wn());
    let mut doc = json!({
        "kind": if kind == Kind::Free { "free" } else { "forced" },
        "case": {
            "wn": d.wn(), "eps": d.eps(), "zeta": d.zeta(), "force": d.force(), "omega": d.omega(),
            "x0": analysis.initial.x, "v0": analysis.initial.v,
        },
        "units": {"t": "s", "x": "m", "v": "m/s", "a": "m/s^2", "frequency": "rad/s"},
        "settings": {
            "duration": config.grid.duration(), "output_dt": config.grid.output_dt(),
            "dt": config.integrator.dt, "rtol": config.integrator.rtol, "atol": config.integrator.atol,
            "spectrum": config.procedure, "peaks": config.max_peaks,
        },
        "methods": methods,
        "comparison": {"reference": reference, "rows": rows},
    });
    if let Some(h) = &analysis.hpm {
        doc["hpm"] = if kind == Kind::Forced {
            json!({"alpha": h.alpha, "roots": h.roots, "coefficients": h.coefficients})
        } else {
            json!({"alpha": h.alpha, "coefficients": h.coefficients})
        };
    }
    if let Some(case) = case {
        doc["platform"] = case.summary_json();
        doc["tendon_models"] = Value::Array(model_comparison(case, analysis, config));
    }
    doc
}

/// Runs DOP853 with every tendon model's exact force from the same initial state: how much the
/// choice of model changes frequency, amplitude and tension.
fn model_comparison(
    case: &PhysicalCase,
    analysis: &Analysis,
    config: &AnalysisConfig,
) -> Vec<Value> {
    let mut out = Vec::new();
    let mut analyzer = SpectrumAnalyzer::new();
    for model in tlp_surge::model::TendonModel::ALL {
        let Ok(tendons) = case.platform.tendons(model) else {
            continue;
        };
        let Ok(g) = tendons.per_unit_mass(case.platform.mass_kg()) else {
            continue;
        };
        let d = &analysis.duffing;
        let Ok(eom) = tlp_surge::eom::SurgeEquation::new(g, d.damping(), d.force(), d.omega())
        else {
            continue;
        };
        let cfg = IntegratorConfig {
            method: tlp_surge::solve::integrate::Method::Dop853,
            ..config.integrator
        };
        let Ok(sol) =
            tlp_surge::solve::integrate::integrate(&eom, analysis.initial, &config.grid, &cfg)
        else {
            continue;
        };
        let peak = analyzer
            .series_peaks(
                &sol.trajectory.x,
                sol.trajectory.output_dt,
                config.procedure,
                1,
            )
            .ok()
            .and_then(|p| p.first().copied());
        let max_t = sol
            .trajectory
            .x
            .iter()
            .map(|&x| tendons.tension_per_tendon(x))
            .fold(f64::NEG_INFINITY, f64::max);
        let mut row = json!({
            "model": model.name(), "k3": tendons.cubic().1,
            "max_tension": max_t, "max_rise": max_t - case.platform.pretension_n(),
        });
        if let Some(p) = peak {
            row["frequency"] = json!(p.frequency);
            row["amplitude"] = json!(p.amplitude);
        }
        out.push(row);
    }
    out
}

fn render_text(
    analysis: &Analysis,
    config: &AnalysisConfig,
    kind: Kind,
    reference: Solver,
    at: &[f64],
    case: Option<&PhysicalCase>,
) -> String {
    let mut o = String::new();
    let d = &analysis.duffing;
    let short = |v: f64| crate::output::format_short(v, 7);
    match kind {
        Kind::Free => outln!(
            o,
            "Free vibration: wn = {} rad/s, eps = {}, zeta = {}, x(0) = {} m, x'(0) = {} m/s",
            short(d.wn()), short(d.eps()), short(d.zeta()), short(analysis.initial.x), short(analysis.initial.v)
        ),
        Kind::Forced => outln!(
            o,
            "Forced vibration: wn = {} rad/s, eps = {}, zeta = {}, f = {} m/s^2, W = {} rad/s, x(0) = {} m, x'(0) = {} m/s",
            short(d.wn()), short(d.eps()), short(d.zeta()), short(d.force()), short(d.omega()),
            short(analysis.initial.x), short(analysis.initial.v)
        ),
    }
    if let Some(case) = case {
        outln!(o, "{}", case.describe());
        let rows = model_comparison(case, analysis, config);
        if !rows.is_empty() {
            outln!(o, "\nTendon model comparison (DOP853 on each model's exact force, same initial state):");
            let mut t = TextTable::new(&[
                "model",
                "k3 [N/m^3]",
                "x peak [rad/s]",
                "x amplitude [m]",
                "max tension [N]",
                "max rise [N]",
            ]);
            for r in rows {
                let g = |k: &str| r[k].as_f64().unwrap_or(f64::NAN);
                t.row(vec![
                    r["model"].as_str().unwrap_or("?").to_string(),
                    crate::output::format_sig(g("k3"), 7),
                    fmt(g("frequency"), 6),
                    fmt(g("amplitude"), 6),
                    crate::output::format_sig(g("max_tension"), 7),
                    crate::output::format_sig(g("max_rise"), 7),
                ]);
            }
            out!(o, "{}", t.render());
        }
    }
    if let Some(h) = &analysis.hpm {
        outln!(
            o,
            "HPM perturbed frequency alpha = {} rad/s",
            fmt(h.alpha, 10)
        );
        if kind == Kind::Forced && h.roots.len() > 1 {
            let roots: Vec<String> = h.roots.iter().map(|r| fmt(*r, 6)).collect();
            outln!(
                o,
                "  all roots of the frequency condition: {}",
                roots.join(", ")
            );
        }
    }
    o.push('\n');
    let mut header = vec![
        "method",
        "x peak [rad/s]",
        "x amp [m]",
        "v amp [m/s]",
        "a amp [m/s^2]",
        "steps",
        "rhs evals",
    ];
    if case.is_some() {
        header.extend(["min T per tendon [N]", "max T per tendon [N]"]);
    }
    let mut t = TextTable::new(&header);
    for m in &analysis.methods {
        let p = |v: &[tlp_surge::spectral::Peak]| v.first().copied();
        let x = p(&m.peaks.displacement);
        let v = p(&m.peaks.velocity);
        let a = p(&m.peaks.acceleration);
        let mut row = vec![
            m.solver.name().to_string(),
            x.map_or("-".into(), |p| fmt(p.frequency, 6)),
            x.map_or("-".into(), |p| fmt(p.amplitude, 6)),
            v.map_or("-".into(), |p| fmt(p.amplitude, 6)),
            a.map_or("-".into(), |p| fmt(p.amplitude, 6)),
            m.stats.as_ref().map_or("-".into(), |s| s.steps.to_string()),
            m.stats
                .as_ref()
                .map_or("-".into(), |s| s.rhs_evaluations.to_string()),
        ];
        if let Some(c) = case {
            let tension = c.tension_summary(&m.trajectory);
            let g = |k: &str| tension[k].as_f64().unwrap_or(f64::NAN);
            row.push(crate::output::format_sig(g("min_n"), 7));
            row.push(crate::output::format_sig(g("max_n"), 7));
        }
        t.row(row);
    }
    out!(o, "{}", t.render());
    for m in &analysis.methods {
        for n in &m.notes {
            outln!(o, "note: {n}");
        }
    }
    outln!(o, "\nSamples:");
    let mut s = TextTable::new(&["method", "t [s]", "x [m]", "v [m/s]", "a [m/s^2]"]);
    for m in &analysis.methods {
        for &time in at {
            if let Some(p) = m.trajectory.at(time) {
                s.row(vec![
                    m.solver.name().to_string(),
                    fmt(p.t, 4),
                    fmt(p.x, 10),
                    fmt(p.v, 10),
                    fmt(p.a, 10),
                ]);
            }
        }
    }
    out!(o, "{}", s.render());
    let rows = compare_peaks(analysis, reference, 2, 0.1 * d.wn());
    if !rows.is_empty() {
        outln!(o, "\nPeaks against {reference} (percent difference = 100 (method - reference) / reference):");
        let mut c = TextTable::new(&[
            "quantity",
            "ref peak [rad/s]",
            "method",
            "frequency",
            "freq diff",
            "amplitude",
            "amp diff",
        ]);
        for r in rows {
            c.row(vec![
                r.quantity.name().to_string(),
                fmt(r.reference_peak.frequency, 5),
                r.method.name().to_string(),
                r.peak.map_or("-".into(), |p| fmt(p.frequency, 5)),
                r.frequency_diff_percent
                    .map_or("-".into(), |v| format!("{v:+.3}%")),
                r.peak.map_or("-".into(), |p| fmt(p.amplitude, 5)),
                r.amplitude_diff_percent
                    .map_or("-".into(), |v| format!("{v:+.3}%")),
            ]);
        }
        out!(o, "{}", c.render());
    }
    o
}

/// Writes series.csv, spectra.csv and summary.json into the staging folder. Both tables are
/// streamed to their files (no text of the whole table in memory), and each trajectory column
/// is freed as soon as it has been written and its spectrum taken, so that the peak memory of
/// this step stays below that of the analysis (see `report::memory`): the spectra keep only
/// their amplitude columns (4 bytes per sample each) until spectra.csv is written.
fn write_outputs(
    out: &OutputDir,
    mut analysis: Analysis,
    summary: &Value,
    procedure: Procedure,
    case: Option<&PhysicalCase>,
) -> Result<()> {
    // Column names in the CSV style of every command: snake case, the unit last.
    let mut header = vec!["t_s".to_string()];
    for m in &analysis.methods {
        let n = m.solver.name();
        header.push(format!("{n}_x_m"));
        header.push(format!("{n}_v_m_s"));
        header.push(format!("{n}_a_m_s2"));
        if case.is_some() {
            header.push(format!("{n}_tension_per_tendon_n"));
        }
    }
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut row = Vec::with_capacity(header.len());
    out.write_with("series.csv", |w| {
        let mut series = CsvWriter::new(w, &refs)?;
        let first = &analysis.methods[0].trajectory;
        for k in 0..first.len() {
            row.clear();
            row.push(first.t[k]);
            for m in &analysis.methods {
                row.extend([m.trajectory.x[k], m.trajectory.v[k], m.trajectory.a[k]]);
                if let Some(c) = case {
                    row.push(c.tension(m.trajectory.x[k]));
                }
            }
            series.row(&row)?;
        }
        Ok(())
    })?;

    let window = match procedure {
        Procedure::Paper => Window::Rectangular,
        _ => Window::Hann,
    };
    let mut analyzer = SpectrumAnalyzer::new();
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let mut resolution = 0.0;
    let mut header = vec!["omega_rad_s".to_string()];
    for m in &mut analysis.methods {
        let n = m.solver.name();
        let tr = &mut m.trajectory;
        tr.t = Vec::new();
        let dt = tr.output_dt;
        for (q, unit, data) in [
            ("x", "m", &mut tr.x),
            ("v", "m_s", &mut tr.v),
            ("a", "m_s2", &mut tr.a),
        ] {
            let data = std::mem::take(data);
            let spectrum = analyzer
                .amplitude_spectrum(&data, dt, window)
                .context("spectrum for spectra.csv")?;
            drop(data);
            resolution = spectrum.resolution;
            columns.push(spectrum.amplitude);
            header.push(format!("{n}_{q}_amplitude_{unit}"));
        }
    }
    drop(analyzer);
    drop(analysis);
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    out.write_with("spectra.csv", |w| {
        let mut csv = CsvWriter::new(w, &refs)?;
        for k in 0..columns[0].len() {
            row.clear();
            // The bin frequencies as Spectrum::omega holds them.
            row.push(k as f64 * resolution);
            row.extend(columns.iter().map(|c| c[k]));
            csv.row(&row)?;
        }
        Ok(())
    })?;
    out.write("summary.json", super::json_text(summary)? + "\n")?;
    Ok(())
}
