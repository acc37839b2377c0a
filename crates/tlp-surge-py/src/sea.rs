//! `loads(...)` and `sea(...)`: regular-wave Morison loads on the fixed hull and an irregular
//! sea state on a platform case (the library's `sea` module), mirroring the CLI's
//! `loads --json` and `sea --json` documents, plus the series as float64 arrays.

use crate::errors::{invalid, to_py};
use crate::platform::Platform;
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use tlp_surge::model::TendonModel;
use tlp_surge::sea::{
    parse_gamma, regular_loads, Phases, Renormalise, SeaCase, SeaSimulator, Stats, SurgeRestoring,
    Synthesizer, Transient, RNG_NAME,
};

/// The sea sections of a platform's case; every failure is the user's input (as the CLI).
fn sea_case(p: &Platform) -> PyResult<SeaCase> {
    p.case()
        .sea_case()
        .map_err(|e| invalid(format!("{}: {e}", p.origin())))
}

fn stats<'py>(py: Python<'py>, s: &Stats) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("mean", s.mean)?;
    d.set_item("std", s.std)?;
    d.set_item("min", s.min)?;
    d.set_item("max", s.max)?;
    Ok(d)
}

/// Regular-wave (Airy, amplitude `amplitude` m, frequency `omega` rad/s) Morison loads on the
/// fixed hull of a case with `[hydro]` columns: the keys of the CLI's `loads --json`.
#[pyfunction]
#[pyo3(signature = (platform, *, omega, amplitude))]
pub fn loads<'py>(
    py: Python<'py>,
    platform: PyRef<'py, Platform>,
    omega: f64,
    amplitude: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let sc = sea_case(&platform)?;
    let env = sc.environment();
    let l = regular_loads(&env.hydro, omega, amplitude, env.current_m_s).map_err(to_py)?;
    let d = PyDict::new(py);
    d.set_item("case", platform.origin())?;
    d.set_item("omega_rad_s", l.omega)?;
    d.set_item("amplitude_m", l.amplitude)?;
    d.set_item("water_depth_m", env.hydro.airy().depth())?;
    d.set_item("current_m_s", env.current_m_s)?;
    let wave = PyDict::new(py);
    wave.set_item("k", l.k)?;
    wave.set_item("wavelength", l.wavelength)?;
    wave.set_item("kh", l.kh)?;
    d.set_item("wave", wave)?;
    let total = PyDict::new(py);
    total.set_item("inertia_n", l.inertia_n)?;
    total.set_item("drag_n", l.drag_n)?;
    total.set_item("max_force_n", l.max_force_n)?;
    d.set_item("total", total)?;
    let columns = PyList::empty(py);
    for (c, r) in env.hydro.columns().iter().zip(&l.columns) {
        let cd = PyDict::new(py);
        cd.set_item("diameter_m", c.diameter_m)?;
        cd.set_item("draft_m", c.draft_m)?;
        cd.set_item("x_m", c.x_m)?;
        cd.set_item("ca", c.ca)?;
        cd.set_item("cd", c.cd)?;
        cd.set_item("inertia_n", r.inertia_n)?;
        cd.set_item("drag_n", r.drag_n)?;
        cd.set_item("cm_morison", r.cm_morison)?;
        cd.set_item("cm_maccamy_fuchs", r.cm_maccamy_fuchs)?;
        cd.set_item("diameter_over_wavelength", r.diameter_over_wavelength)?;
        columns.append(cd)?;
    }
    d.set_item("columns", columns)?;
    d.set_item("warnings", l.warnings.clone())?;
    Ok(d)
}

/// An irregular sea state on a platform case: the keys of the CLI's `sea --json` (spectrum,
/// record, loads, hydro, response, warnings) and the arrays t, eta, fixed_hull_force and (with
/// `response`) surge, velocity, setdown, tension, force.
#[pyfunction]
#[pyo3(signature = (
    platform, *, tendon=None, hs=None, tp=None, spectrum=None, gamma=None, renormalise=false,
    duration=None, dt=None, omega_max=None, seed=None, phases=None, amplitudes=None,
    transient=None, response=true, model=None
))]
#[allow(clippy::too_many_arguments)]
pub fn sea<'py>(
    py: Python<'py>,
    platform: PyRef<'py, Platform>,
    tendon: Option<&str>,
    hs: Option<f64>,
    tp: Option<f64>,
    spectrum: Option<&str>,
    gamma: Option<&str>,
    renormalise: bool,
    duration: Option<f64>,
    dt: Option<f64>,
    omega_max: Option<f64>,
    seed: Option<u64>,
    phases: Option<PyReadonlyArray1<'py, f64>>,
    amplitudes: Option<&str>,
    transient: Option<f64>,
    response: bool,
    model: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let planar = match model {
        None | Some("surge") => None,
        Some("planar") => Some(platform.case().clone()),
        Some(m) => {
            return Err(invalid(format!(
                "invalid model = {m:?}: expected surge or planar"
            )))
        }
    };
    let sc = sea_case(&platform)?;
    let pf = sc.platform().clone();
    let tendon_model = TendonModel::resolve(tendon, &pf).map_err(|e| {
        invalid(format!(
            "invalid tendon = {:?}: {e}",
            tendon.unwrap_or_default()
        ))
    })?;
    let mut s = sc.settings().clone();
    if let Some(v) = hs {
        s.hs_m = Some(v);
    }
    if let Some(v) = tp {
        s.tp_s = Some(v);
    }
    if let Some(k) = spectrum {
        s.kind = k
            .parse()
            .map_err(|e| invalid(format!("invalid spectrum = {k:?}: {e}")))?;
    }
    if let Some(g) = gamma {
        s.gamma = parse_gamma(g).map_err(|e| invalid(format!("invalid gamma = {g:?}: {e}")))?;
    }
    if renormalise {
        s.renormalise = Renormalise::ToHs;
    }
    if let Some(v) = duration {
        s.duration_s = v;
    }
    if let Some(v) = dt {
        s.dt_s = v;
    }
    if let Some(v) = omega_max {
        s.omega_max_rad_s = Some(v);
    }
    if let Some(am) = amplitudes {
        s.amplitudes = am
            .parse()
            .map_err(|e| invalid(format!("invalid amplitudes = {am:?}: {e}")))?;
    }
    if let Some(t) = transient {
        if !(t.is_finite() && t >= 0.0) {
            return Err(invalid(format!(
                "invalid transient = {t}: must be a finite number >= 0 s"
            )));
        }
        s.transient = Transient::Seconds(t);
    }
    if let Some(seed) = seed {
        s.phases = Phases::Seed(seed);
    }
    if let Some(p) = phases {
        // Copied into an owned buffer before the GIL is released.
        s.phases = Phases::Given(p.as_slice()?.to_vec());
    }
    let origin = platform.origin().to_string();
    let cancel = crate::interrupt::Cancel::new();
    let out = crate::interrupt::run(py, &cancel, move || {
        compute(
            &sc,
            &pf,
            tendon_model,
            s,
            response,
            &origin,
            planar.as_ref(),
        )
    })?;
    let c = out.map_err(|e| match e {
        Failure::Lib(e) => to_py(e),
        Failure::Input(m) => invalid(crate::documents::keywords(&m)),
        Failure::Message(m) => crate::errors::failure(crate::documents::keywords(&m)),
    })?;
    to_dict(py, c)
}

enum Failure {
    Lib(tlp_surge::Error),
    Input(String),
    /// A computation that failed, with its message.
    Message(String),
}

impl<E: Into<tlp_surge::Error>> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure::Lib(e.into())
    }
}

struct Computed {
    model: TendonModel,
    renormalised: bool,
    spectrum: tlp_surge::sea::Spectrum,
    omega_max: f64,
    amplitudes: String,
    components: usize,
    d_omega: f64,
    seed: Option<u64>,
    discrete_m0: f64,
    discrete_m2: f64,
    duration: f64,
    dt: f64,
    eta: Vec<f64>,
    tz_record: f64,
    fixed: Vec<f64>,
    mean_drift: f64,
    current_n: f64,
    wind_n: f64,
    depth: f64,
    added_mass_kg: f64,
    omega_peak: f64,
    kp: f64,
    columns: Vec<[f64; 4]>,
    warnings: Vec<String>,
    response: Option<tlp_surge::sea::SeaRecord>,
    mass_kg: f64,
    /// `model="planar"`: the planar model's keys of `response`.
    planar: Option<serde_json::Map<String, serde_json::Value>>,
}

fn compute(
    sc: &SeaCase,
    platform: &tlp_surge::model::Platform,
    model: TendonModel,
    s: tlp_surge::sea::SeaSettings,
    response: bool,
    origin: &str,
    planar: Option<&tlp_surge::case::Case>,
) -> Result<Computed, Failure> {
    let phases = s.phases.clone();
    let sea = s.sea_state()?;
    let tendons = platform
        .tendons(model)
        .map_err(|e| Failure::Input(format!("{origin}: {}", tlp_surge::Error::from(e))))?;
    let env = sc.environment().clone();
    let mut sim = SeaSimulator::new(
        platform,
        SurgeRestoring::Tendons(tendons),
        env.clone(),
        sea.clone(),
        s.transient,
    )?;
    let comps = sim.components(&phases)?;
    let grid = sea.grid;
    let mut eta = vec![0.0; grid.len()];
    Synthesizer::new(grid).elevation(&comps, &mut eta);
    let upcrossings = (0..eta.len())
        .filter(|&j| eta[j] < 0.0 && eta[(j + 1) % eta.len()] >= 0.0)
        .count();
    let tz_record = grid.duration() / upcrossings.max(1) as f64;
    let fixed = sim.fixed_hull_force(&phases)?;
    let mean_drift = env.drift.as_ref().map_or(0.0, |d| d.mean_force(&comps));
    let current_n = env.hydro.current_force_n(env.current_m_s);
    let spec = sea.spectrum;
    let wp = spec.omega_peak();
    let kp = env.hydro.airy().wavenumber(wp)?;
    let mut warnings = Vec::new();
    let mut columns = Vec::new();
    for c in env.hydro.columns() {
        let ratio = c.diameter_m * kp / (2.0 * std::f64::consts::PI);
        let mf = tlp_surge::sea::bessel::maccamy_fuchs_cm(0.5 * kp * c.diameter_m);
        columns.push([c.diameter_m, ratio, 1.0 + c.ca, mf]);
        if ratio > tlp_surge::sea::morison::DIFFRACTION_LIMIT {
            warnings.push(format!(
                "column D = {} m: D / wavelength = {ratio:.3} > 0.2 at the peak frequency {wp:.4} \
                 rad/s: Morison inertia (Cm = {}) is outside its range; MacCamy-Fuchs Cm = {mf:.4}",
                c.diameter_m,
                1.0 + c.ca,
            ));
        }
    }
    if platform.added_mass_kg() > 0.0 {
        warnings.push(format!(
            "added_mass_kg = {} kg is not used by `sea`: the [hydro] columns' Ca give the added \
             mass ({} kg)",
            platform.added_mass_kg(),
            env.hydro.added_mass_kg()
        ));
    }
    let rec = if response {
        Some(sim.simulate(&phases)?)
    } else {
        None
    };
    // The CLI's `sea --model planar`: the planar record of the same components (with the
    // response only).
    let planar = match (planar, &rec) {
        (Some(case), Some(_)) => {
            use tlp_surge::report::document::{planar, DocError};
            let keys = planar::PlanarRun::new(case, origin)
                .and_then(|run| planar::sea_planar_keys(&run, &sea, &comps, s.transient))
                .map_err(|e| match e {
                    DocError::Usage(m) => Failure::Input(m),
                    DocError::Failure(m) => Failure::Message(m),
                })?;
            warnings.extend(keys.1);
            Some(keys.0)
        }
        _ => None,
    };
    Ok(Computed {
        model,
        renormalised: s.renormalise == Renormalise::ToHs,
        omega_max: sea.omega_max,
        amplitudes: match sea.amplitudes {
            tlp_surge::sea::Amplitudes::Deterministic => "deterministic",
            tlp_surge::sea::Amplitudes::Rayleigh => "rayleigh",
        }
        .to_string(),
        components: comps.len(),
        d_omega: comps.d_omega(),
        seed: comps.seed(),
        discrete_m0: comps.discrete_m0(),
        discrete_m2: comps.discrete_m2(),
        duration: grid.duration(),
        dt: grid.dt(),
        eta,
        tz_record,
        fixed,
        mean_drift,
        current_n,
        wind_n: env.wind_thrust_n,
        depth: env.hydro.airy().depth(),
        added_mass_kg: env.hydro.added_mass_kg(),
        omega_peak: wp,
        kp,
        columns,
        warnings,
        response: rec,
        mass_kg: sim.mass_kg(),
        spectrum: spec,
        planar,
    })
}

fn to_dict(py: Python<'_>, c: Computed) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("tendon", c.model.name())?;
    d.set_item("tendon_model", c.model.name())?;
    let sp = &c.spectrum;
    let spec = PyDict::new(py);
    spec.set_item("kind", sp.kind().name())?;
    spec.set_item("hs", sp.hs())?;
    spec.set_item("tp", sp.tp())?;
    spec.set_item("gamma", sp.gamma())?;
    spec.set_item("a_gamma", sp.a_gamma())?;
    spec.set_item("renormalised", c.renormalised)?;
    spec.set_item("m0", sp.m0())?;
    spec.set_item("m1", sp.m1())?;
    spec.set_item("m2", sp.m2())?;
    spec.set_item("hs_m0", sp.hs_m0())?;
    spec.set_item("tz", sp.tz())?;
    spec.set_item("tm01", sp.tm01())?;
    d.set_item("spectrum", spec)?;
    let eta = Stats::of(&c.eta);
    let fs = Stats::of(&c.fixed);
    let record = PyDict::new(py);
    record.set_item("components", c.components)?;
    record.set_item("d_omega", c.d_omega)?;
    record.set_item("omega_max", c.omega_max)?;
    record.set_item("seed", c.seed)?;
    record.set_item("rng", RNG_NAME)?;
    record.set_item("amplitudes", c.amplitudes)?;
    record.set_item("duration", c.duration)?;
    record.set_item("dt", c.dt)?;
    record.set_item("discrete_m0", c.discrete_m0)?;
    record.set_item("eta_mean", eta.mean)?;
    record.set_item("eta_var", eta.std * eta.std)?;
    record.set_item(
        "tz_discrete",
        2.0 * std::f64::consts::PI * (c.discrete_m0 / c.discrete_m2).sqrt(),
    )?;
    record.set_item("tz_record", c.tz_record)?;
    d.set_item("record", record)?;
    let loads = PyDict::new(py);
    loads.set_item("mean_drift_n", c.mean_drift)?;
    loads.set_item("current_n", c.current_n)?;
    loads.set_item("wind_n", c.wind_n)?;
    loads.set_item("force_std", fs.std)?;
    d.set_item("loads", loads)?;
    let hydro = PyDict::new(py);
    hydro.set_item("water_depth_m", c.depth)?;
    hydro.set_item("added_mass_kg", c.added_mass_kg)?;
    hydro.set_item("omega_peak", c.omega_peak)?;
    hydro.set_item("wavelength_at_peak", 2.0 * std::f64::consts::PI / c.kp)?;
    let cols = PyList::empty(py);
    for [dm, ratio, cm, mf] in &c.columns {
        let cd = PyDict::new(py);
        cd.set_item("diameter_m", dm)?;
        cd.set_item("diameter_over_wavelength_at_peak", ratio)?;
        cd.set_item("cm_morison", cm)?;
        cd.set_item("cm_maccamy_fuchs_at_peak", mf)?;
        cols.append(cd)?;
    }
    hydro.set_item("columns", cols)?;
    d.set_item("hydro", hydro)?;
    d.set_item("warnings", c.warnings)?;
    let n = c.eta.len();
    let t: Vec<f64> = (0..n).map(|j| j as f64 * c.dt).collect();
    d.set_item("t", crate::array(py, t))?;
    d.set_item("eta", crate::array(py, c.eta))?;
    d.set_item("fixed_hull_force", crate::array(py, c.fixed))?;
    match c.response {
        Some(r) => {
            let sm = &r.summary;
            let rd = PyDict::new(py);
            rd.set_item("surge", stats(py, &sm.surge)?)?;
            rd.set_item("velocity", stats(py, &sm.velocity)?)?;
            rd.set_item("setdown", stats(py, &sm.setdown)?)?;
            rd.set_item("tension_per_tendon", stats(py, &sm.tension_per_tendon)?)?;
            rd.set_item("force", stats(py, &sm.force)?)?;
            rd.set_item("static_offset_m", sm.static_offset_m)?;
            rd.set_item("mean_load_n", sm.mean_load_n)?;
            rd.set_item("mean_drag_n", sm.mean_drag_n)?;
            rd.set_item("transient_s", sm.transient_s)?;
            rd.set_item("zeta_effective", sm.zeta_effective)?;
            rd.set_item("mass_kg", c.mass_kg)?;
            rd.set_item("steps", sm.steps)?;
            // the bindings' records step as `sea`'s default does
            rd.set_item(
                "stepping",
                tlp_surge::sea::stepping::Stepping::OutputStep.name(),
            )?;
            for (k, v) in c.planar.iter().flatten() {
                rd.set_item(k, crate::documents::to_py(py, v)?)?;
            }
            d.set_item("response", rd)?;
            d.set_item("surge", PyArray1::from_vec(py, r.surge))?;
            d.set_item("velocity", PyArray1::from_vec(py, r.velocity))?;
            d.set_item("setdown", PyArray1::from_vec(py, r.setdown))?;
            d.set_item("tension", PyArray1::from_vec(py, r.tension_n))?;
            d.set_item("force", PyArray1::from_vec(py, r.force))?;
        }
        None => d.set_item("response", py.None())?,
    }
    Ok(d)
}
