//! `free(...)` and `forced(...)`: every method on one case, as the CLI's `free` and `forced`.
//!
//! Arguments are validated in the CLI's order with the CLI's messages (flag names spelled as the
//! Python keywords), the analysis runs with the GIL released, and the result comes back as a
//! dict of plain values and float64 arrays that `tlp_surge/__init__.py` wraps in dataclasses.

use crate::errors::{invalid, to_py};
use crate::platform::Platform;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use tlp_surge::eom::{Duffing, DuffingParams, State, SurgeEquation};
use tlp_surge::error::InvalidParameter;
use tlp_surge::model::{PerUnitMass, TendonModel, Wave};
use tlp_surge::report::{run_analysis, Analysis, AnalysisConfig, Solver};
use tlp_surge::solve::hpm::forced::RootSearch;
use tlp_surge::solve::integrate::IntegratorConfig;
use tlp_surge::solve::OutputGrid;
use tlp_surge::spectral::{Peak, Procedure};

/// Method, integration, sampling and spectral settings shared by `free` and `forced`.
struct RunSettings {
    methods: Option<Vec<String>>,
    dt: f64,
    rtol: f64,
    atol: f64,
    duration: Option<f64>,
    output_dt: Option<f64>,
    spectrum: String,
    peaks: usize,
    ignore_damping: bool,
}

/// A platform resolved for one tendon model (the CLI's `PhysicalCase`).
struct PlatformCase {
    model: TendonModel,
    k1: f64,
    k3: f64,
    duffing: Duffing,
    eom: SurgeEquation<PerUnitMass>,
    amplitude: Option<f64>,
    duration: Option<f64>,
    output_dt: Option<f64>,
    summary: PlatformSummary,
}

/// What the result reports about the platform.
struct PlatformSummary {
    origin: String,
    name: Option<String>,
    mass: f64,
    natural_period: f64,
}

fn conflict(key: &str) -> PyErr {
    invalid(format!(
        "`{key}` cannot be given together with `case` (the case file defines it)"
    ))
}

impl PlatformCase {
    fn load(p: &Platform, tendon: Option<&str>, zeta: Option<f64>, forced: bool) -> PyResult<Self> {
        let model = TendonModel::resolve(tendon, p.case().platform()).map_err(|e| {
            invalid(format!(
                "invalid tendon = {:?}: {e}",
                tendon.unwrap_or_default()
            ))
        })?;
        let origin = p.origin().to_string();
        let in_case = |e: tlp_surge::model::ModelError| {
            let err = tlp_surge::Error::from(e);
            let usage = crate::errors::is_usage(&err);
            let msg = format!("{origin}: {err}");
            if usage {
                invalid(msg)
            } else {
                crate::errors::failure(msg)
            }
        };
        let case = p.case();
        let platform = case.platform().clone();
        let platform = if forced {
            if platform.wave().is_none() {
                return Err(invalid(format!(
                    "{origin}: a forced run needs a [wave] table with force_n and omega_rad_s"
                )));
            }
            platform
        } else {
            platform.with_wave(None::<Wave>)
        };
        let tendons = platform.tendons(model).map_err(in_case)?;
        let base = platform.duffing(model).map_err(in_case)?;
        let duffing = Duffing::new(DuffingParams {
            wn: base.wn(),
            eps: base.eps(),
            zeta: zeta.unwrap_or(base.zeta()),
            force: base.force(),
            omega: base.omega(),
        })
        .map_err(to_py)?;
        let restoring = platform.restoring(model).map_err(in_case)?;
        let eom = SurgeEquation::new(
            restoring,
            duffing.damping(),
            duffing.force(),
            duffing.omega(),
        )
        .map_err(to_py)?;
        let (k1, k3) = tendons.cubic();
        let analysis = case.analysis();
        Ok(Self {
            model,
            k1,
            k3,
            duffing,
            eom,
            amplitude: analysis.amplitude_m(),
            duration: analysis.duration_s(),
            output_dt: analysis.output_dt_s(),
            summary: PlatformSummary {
                origin,
                name: case.name().map(str::to_string),
                mass: platform.mass_kg(),
                natural_period: platform.natural_period_s(),
            },
        })
    }
}

/// Free vibration x(0) = amplitude, x'(0) = 0 by every method (the CLI's `free`).
#[pyfunction]
#[pyo3(signature = (
    *, wn=None, eps=None, amplitude=None, zeta=None, methods=None, dt=0.01, rtol=1e-10,
    atol=1e-12, duration=None, output_dt=None, spectrum="accurate", peaks=3,
    ignore_damping=false, platform=None, tendon=None
))]
#[allow(clippy::too_many_arguments)]
pub fn free<'py>(
    py: Python<'py>,
    wn: Option<f64>,
    eps: Option<f64>,
    amplitude: Option<f64>,
    zeta: Option<f64>,
    methods: Option<Vec<String>>,
    dt: f64,
    rtol: f64,
    atol: f64,
    duration: Option<f64>,
    output_dt: Option<f64>,
    spectrum: &str,
    peaks: usize,
    ignore_damping: bool,
    platform: Option<PyRef<'py, Platform>>,
    tendon: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let settings = RunSettings {
        methods,
        dt,
        rtol,
        atol,
        duration,
        output_dt,
        spectrum: spectrum.to_string(),
        peaks,
        ignore_damping,
    };
    if let Some(p) = platform {
        for (key, given) in [("wn", wn.is_some()), ("eps", eps.is_some())] {
            if given {
                return Err(conflict(key));
            }
        }
        let case = PlatformCase::load(&p, tendon, zeta, false)?;
        let a = match amplitude.or(case.amplitude) {
            Some(a) => a,
            None => {
                return Err(invalid(format!(
                    "{}: a free run needs amplitude or [analysis] amplitude_m",
                    case.summary.origin
                )))
            }
        };
        let initial = free_state(a)?;
        return execute(py, case.duffing, initial, settings, false, None, Some(case));
    }
    let duffing = Duffing::new(DuffingParams {
        wn: wn.unwrap_or(tlp_surge::defaults::WN),
        eps: eps.unwrap_or(tlp_surge::defaults::EPS),
        zeta: zeta.unwrap_or(0.0),
        force: 0.0,
        omega: 0.0,
    })
    .map_err(to_py)?;
    let initial = free_state(amplitude.unwrap_or(tlp_surge::defaults::AMPLITUDE))?;
    execute(py, duffing, initial, settings, false, None, None)
}

/// Forced vibration x'' + ... = f cos(W t) from (x0, v0) by every method (the CLI's `forced`).
#[pyfunction]
#[pyo3(signature = (
    *, wn=None, eps=None, force=None, omega=None, x0=0.0, v0=0.0, zeta=None, alpha_min=None,
    alpha_max=None, methods=None, dt=0.01, rtol=1e-10, atol=1e-12, duration=None,
    output_dt=None, spectrum="accurate", peaks=3, ignore_damping=false, platform=None,
    tendon=None
))]
#[allow(clippy::too_many_arguments)]
pub fn forced<'py>(
    py: Python<'py>,
    wn: Option<f64>,
    eps: Option<f64>,
    force: Option<f64>,
    omega: Option<f64>,
    x0: f64,
    v0: f64,
    zeta: Option<f64>,
    alpha_min: Option<f64>,
    alpha_max: Option<f64>,
    methods: Option<Vec<String>>,
    dt: f64,
    rtol: f64,
    atol: f64,
    duration: Option<f64>,
    output_dt: Option<f64>,
    spectrum: &str,
    peaks: usize,
    ignore_damping: bool,
    platform: Option<PyRef<'py, Platform>>,
    tendon: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let settings = RunSettings {
        methods,
        dt,
        rtol,
        atol,
        duration,
        output_dt,
        spectrum: spectrum.to_string(),
        peaks,
        ignore_damping,
    };
    let initial = State::new(x0, v0).map_err(to_py)?;
    if let Some(p) = platform {
        for (key, given) in [
            ("wn", wn.is_some()),
            ("eps", eps.is_some()),
            ("force", force.is_some()),
            ("omega", omega.is_some()),
        ] {
            if given {
                return Err(conflict(key));
            }
        }
        let case = PlatformCase::load(&p, tendon, zeta, true)?;
        let search = root_search(alpha_min, alpha_max, &case.duffing)?;
        return execute(
            py,
            case.duffing,
            initial,
            settings,
            true,
            search,
            Some(case),
        );
    }
    let duffing = Duffing::new(DuffingParams {
        wn: wn.unwrap_or(tlp_surge::defaults::WN),
        eps: eps.unwrap_or(tlp_surge::defaults::EPS),
        zeta: zeta.unwrap_or(0.0),
        force: force.unwrap_or(1.0),
        omega: omega.unwrap_or(2.0),
    })
    .map_err(to_py)?;
    if duffing.force() == 0.0 {
        return Err(to_py(InvalidParameter::new(
            "force",
            0.0,
            "non-zero for a forced run (use `tlp_surge.free` for free vibration)",
        )));
    }
    let search = root_search(alpha_min, alpha_max, &duffing)?;
    execute(py, duffing, initial, settings, true, search, None)
}

/// x(0) = `a` [m], x'(0) = 0, refused as `amplitude` (the keyword) when not finite.
fn free_state(a: f64) -> PyResult<State> {
    if !a.is_finite() {
        return Err(to_py(InvalidParameter::new(
            "amplitude",
            a,
            "a finite number [m]",
        )));
    }
    State::new(a, 0.0).map_err(to_py)
}

fn root_search(
    lo: Option<f64>,
    hi: Option<f64>,
    duffing: &Duffing,
) -> PyResult<Option<RootSearch>> {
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
        return Err(to_py(InvalidParameter::new(
            "alpha_min",
            s.lo,
            "a finite number > 0 rad/s",
        )));
    }
    if !(s.hi.is_finite() && s.hi > s.lo) {
        return Err(to_py(InvalidParameter::new(
            "alpha_max",
            s.hi,
            "finite and > alpha_min rad/s",
        )));
    }
    Ok(Some(s))
}

fn execute<'py>(
    py: Python<'py>,
    duffing: Duffing,
    initial: State,
    run: RunSettings,
    forced: bool,
    search: Option<RootSearch>,
    case: Option<PlatformCase>,
) -> PyResult<Bound<'py, PyDict>> {
    // Validate everything before computing anything (the CLI's order).
    let grid = OutputGrid::new(
        run.duration
            .or(case.as_ref().and_then(|c| c.duration))
            .unwrap_or(1000.0),
        run.output_dt
            .or(case.as_ref().and_then(|c| c.output_dt))
            .unwrap_or(0.01),
    )
    .map_err(to_py)?;
    let integrator = IntegratorConfig {
        dt: run.dt,
        rtol: run.rtol,
        atol: run.atol,
        ..IntegratorConfig::default()
    };
    integrator.validate().map_err(to_py)?;
    let procedure: Procedure =
        run.spectrum
            .parse()
            .map_err(|e: tlp_surge::spectral::SpectralError| {
                invalid(format!("invalid spectrum = {:?}: {e}", run.spectrum))
            })?;
    let solvers = run
        .methods
        .unwrap_or_default()
        .iter()
        .map(|m| m.parse::<Solver>())
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| invalid(format!("methods: {e}")))?;
    if duffing.is_damped() && !run.ignore_damping {
        if let Some(s) = solvers.iter().find(|s| s.ignores_damping()) {
            return Err(invalid(format!(
                "{s} cannot carry damping (zeta = {}): drop it from methods, or pass \
                 ignore_damping=True to run it on the undamped equation",
                duffing.zeta()
            )));
        }
    }
    if grid.len() < tlp_surge::spectral::MIN_SAMPLES {
        return Err(invalid(format!(
            "invalid duration = {} s: the record has {} samples of output_dt = {} s; the spectra need at least {}",
            grid.duration(),
            grid.len(),
            grid.output_dt(),
            tlp_surge::spectral::MIN_SAMPLES
        )));
    }
    if run.peaks == 0 {
        return Err(invalid("invalid peaks = 0: must be at least 1".into()));
    }
    let mut config = AnalysisConfig::new(grid);
    config.solvers = solvers;
    config.integrator = integrator;
    config.procedure = procedure;
    config.max_peaks = run.peaks;
    config.ignore_damping = run.ignore_damping;
    config.root_search = search;

    // The long part, without the GIL: every input is owned by this thread.
    let eom = case.as_ref().map(|c| c.eom.clone());
    let cancel = crate::interrupt::Cancel::new();
    let (analysis, config) = crate::interrupt::run(py, &cancel, move || {
        (
            run_analysis(&duffing, initial, eom.as_ref(), &config),
            config,
        )
    })?;
    let analysis = analysis.map_err(to_py)?;
    to_dict(py, analysis, &config, forced, case)
}

fn peaks_list<'py>(py: Python<'py>, peaks: &[Peak]) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for p in peaks {
        list.append((p.frequency, p.amplitude))?;
    }
    Ok(list)
}

fn to_dict<'py>(
    py: Python<'py>,
    analysis: Analysis,
    config: &AnalysisConfig,
    forced: bool,
    case: Option<PlatformCase>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = &analysis.duffing;
    let doc = PyDict::new(py);
    doc.set_item("kind", if forced { "forced" } else { "free" })?;
    let c = PyDict::new(py);
    c.set_item("wn", d.wn())?;
    c.set_item("eps", d.eps())?;
    c.set_item("zeta", d.zeta())?;
    c.set_item("force", d.force())?;
    c.set_item("omega", d.omega())?;
    c.set_item("x0", analysis.initial.x)?;
    c.set_item("v0", analysis.initial.v)?;
    doc.set_item("case", c)?;
    let s = PyDict::new(py);
    s.set_item("duration", config.grid.duration())?;
    s.set_item("output_dt", config.grid.output_dt())?;
    s.set_item("dt", config.integrator.dt)?;
    s.set_item("rtol", config.integrator.rtol)?;
    s.set_item("atol", config.integrator.atol)?;
    s.set_item("spectrum", config.procedure.name())?;
    s.set_item("peaks", config.max_peaks)?;
    doc.set_item("settings", s)?;
    let methods = PyDict::new(py);
    for m in analysis.methods {
        let e = PyDict::new(py);
        let mut notes = m.notes;
        if let Some(case) = &case {
            if m.solver.integrator().is_none() {
                notes.push(format!(
                    "{} uses the cubic expansion of the `{}` tendon model (k1 = {:.6e} N/m, \
                     k3 = {:.6e} N/m^3), not its exact force",
                    m.solver,
                    case.model.name(),
                    case.k1,
                    case.k3
                ));
            }
        }
        let tr = m.trajectory;
        e.set_item("t", crate::array(py, tr.t))?;
        e.set_item("x", crate::array(py, tr.x))?;
        e.set_item("v", crate::array(py, tr.v))?;
        e.set_item("a", crate::array(py, tr.a))?;
        let p = PyDict::new(py);
        p.set_item("displacement", peaks_list(py, &m.peaks.displacement)?)?;
        p.set_item("velocity", peaks_list(py, &m.peaks.velocity)?)?;
        p.set_item("acceleration", peaks_list(py, &m.peaks.acceleration)?)?;
        e.set_item("peaks", p)?;
        match m.stats {
            Some(st) => {
                let sd = PyDict::new(py);
                sd.set_item("steps", st.steps)?;
                sd.set_item("accepted_steps", st.accepted_steps)?;
                sd.set_item("rejected_steps", st.rejected_steps)?;
                sd.set_item("rhs_evaluations", st.rhs_evaluations)?;
                sd.set_item("dense_evaluations", st.dense_evaluations)?;
                sd.set_item("output_evaluations", st.output_evaluations)?;
                e.set_item("stats", sd)?;
            }
            None => e.set_item("stats", py.None())?,
        }
        e.set_item("notes", notes)?;
        methods.set_item(m.solver.name(), e)?;
    }
    doc.set_item("methods", methods)?;
    match &analysis.hpm {
        Some(h) => {
            let hd = PyDict::new(py);
            hd.set_item("alpha", h.alpha)?;
            hd.set_item("roots", h.roots.clone())?;
            let terms: Vec<(f64, f64)> = h
                .coefficients
                .iter()
                .map(|t| (t.frequency, t.amplitude))
                .collect();
            hd.set_item("coefficients", terms)?;
            doc.set_item("hpm", hd)?;
        }
        None => doc.set_item("hpm", py.None())?,
    }
    match case {
        Some(case) => {
            let pd = PyDict::new(py);
            pd.set_item("case", case.summary.origin)?;
            pd.set_item("name", case.summary.name)?;
            pd.set_item("tendon_model", case.model.name())?;
            pd.set_item("mass", case.summary.mass)?;
            pd.set_item("k1", case.k1)?;
            pd.set_item("k3", case.k3)?;
            pd.set_item("natural_period", case.summary.natural_period)?;
            doc.set_item("platform", pd)?;
        }
        None => doc.set_item("platform", py.None())?,
    }
    Ok(doc)
}
