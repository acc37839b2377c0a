//! `response(...)`: the steady-state frequency-response curve by harmonic balance (the
//! library's `response` module): curve, Hill stability, folds, peaks, backbone, with a fixed H
//! or `harmonics="auto"` (the convergence table), and optionally the time-domain sweeps, with
//! the keys of the CLI's `--json` document.

use crate::errors::invalid;
use crate::platform::Platform;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use tlp_surge::eom::RestoringForce;
use tlp_surge::model::TendonModel;
use tlp_surge::response::sweep::{sweeps, SweepConfig, SweepPoint, Sweeps};
use tlp_surge::response::{
    frequency_response, FrcConfig, FrequencyResponse, Harmonics, Oscillator, Parity, ResponseError,
};

/// Largest H tried by `harmonics="auto"` (the library's default, as the CLI's).
const AUTO_MAX_HARMONICS: usize = tlp_surge::defaults::RESPONSE_AUTO_MAX_HARMONICS;

/// `harmonics`: an integer H or "auto".
fn parse_harmonics(harmonics: &Bound<'_, PyAny>, tol: f64, parity: Parity) -> PyResult<Harmonics> {
    if let Ok(s) = harmonics.extract::<String>() {
        if s == "auto" {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(invalid(format!(
                    "invalid tol = {tol}: must be a finite number > 0 (m)"
                )));
            }
            return Ok(Harmonics::Auto {
                tol,
                max: if parity == Parity::Odd {
                    AUTO_MAX_HARMONICS
                } else {
                    AUTO_MAX_HARMONICS - 1
                },
            });
        }
        return Err(invalid(format!(
            "invalid harmonics = {s:?}: must be \"auto\" or an integer H >= 1"
        )));
    }
    if harmonics.is_instance_of::<pyo3::types::PyBool>() {
        return Err(invalid(
            "invalid harmonics: must be \"auto\" or an integer H >= 1, not a bool".to_string(),
        ));
    }
    match harmonics.extract::<i64>() {
        Ok(h) if h >= 0 => Ok(Harmonics::Fixed(h as usize)),
        Ok(h) => Err(invalid(format!(
            "invalid harmonics = {h}: must be \"auto\" or an integer H >= 1"
        ))),
        Err(_) => Err(invalid(format!(
            "invalid harmonics = {}: must be \"auto\" or an integer H >= 1",
            harmonics
                .repr()
                .map(|r| r.to_string())
                .unwrap_or_else(|_| "?".to_string())
        ))),
    }
}

/// The curve and, with `sweep`, the up and down sweeps (the GIL released by the caller).
fn analyse<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    config: &FrcConfig,
    sweep: bool,
) -> Result<(FrequencyResponse, Option<Sweeps>), ResponseError> {
    let frc = frequency_response(osc, config)?;
    let sw = if sweep {
        let folds: Vec<f64> = frc.folds.iter().map(|f| f.omega).collect();
        Some(sweeps(
            osc,
            config.omega0,
            config.omega1,
            &folds,
            &SweepConfig::default(),
        )?)
    } else {
        None
    };
    Ok((frc, sw))
}

/// [`analyse`] on a worker thread (the GIL released, Ctrl-C answered within 50 ms).
fn analyse_interruptibly<R: RestoringForce + Clone + Send + Sync + 'static>(
    py: Python<'_>,
    osc: Oscillator<R>,
    config: FrcConfig,
    sweep: bool,
) -> PyResult<(FrequencyResponse, Option<Sweeps>, FrcConfig)> {
    let cancel = crate::interrupt::Cancel::new();
    let (out, config) =
        crate::interrupt::run(py, &cancel, move || (analyse(&osc, &config, sweep), config))?;
    let (frc, sw) = out.map_err(response_error)?;
    Ok((frc, sw, config))
}

/// The library's rule ([`tlp_surge::Error::is_usage`]): `InvalidParameterError` for invalid
/// input, `TlpSurgeError` for a computation that failed.
fn response_error(e: ResponseError) -> PyErr {
    crate::errors::to_py(e)
}

/// The steady-state frequency-response curve of x'' + 2 zeta wn x' + g(x) = f cos(W t) over
/// W in [omega_from, omega_to] rad/s, as a dict of arrays and lists.
#[pyfunction]
#[pyo3(signature = (
    *, wn=None, eps=None, zeta=None, force=None, omega_from=0.5, omega_to=3.5, harmonics=None,
    tol=None, parity="odd", oversampling=None, backbone_points=60, floquet_check=true,
    sweep=false, platform=None, tendon=None
))]
#[allow(clippy::too_many_arguments)]
pub fn response<'py>(
    py: Python<'py>,
    wn: Option<f64>,
    eps: Option<f64>,
    zeta: Option<f64>,
    force: Option<f64>,
    omega_from: f64,
    omega_to: f64,
    harmonics: Option<Bound<'py, PyAny>>,
    tol: Option<f64>,
    parity: &str,
    oversampling: Option<usize>,
    backbone_points: usize,
    floquet_check: bool,
    sweep: bool,
    platform: Option<PyRef<'py, Platform>>,
    tendon: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let parity = match parity {
        "odd" => Parity::Odd,
        "all" => Parity::All,
        other => {
            return Err(invalid(format!(
                "invalid parity = {other:?}: must be \"odd\" or \"all\""
            )))
        }
    };
    let mut config = FrcConfig::new(omega_from, omega_to);
    let tol = tol.unwrap_or(tlp_surge::defaults::RESPONSE_TOL);
    let default_harmonics;
    let harmonics = match harmonics {
        Some(h) => h,
        None => {
            default_harmonics =
                pyo3::types::PyString::new(py, tlp_surge::defaults::RESPONSE_HARMONICS).into_any();
            default_harmonics
        }
    };
    config.harmonics = parse_harmonics(&harmonics, tol, parity)?;
    config.parity = parity;
    config.backbone_points = backbone_points;
    config.floquet_check = floquet_check;
    if let Some(p) = platform {
        for (key, given) in [
            ("wn", wn.is_some()),
            ("eps", eps.is_some()),
            ("force", force.is_some()),
        ] {
            if given {
                return Err(invalid(format!(
                    "`{key}` cannot be given together with `case` (the case file defines it)"
                )));
            }
        }
        let platform = p.case().platform();
        let model = TendonModel::resolve(tendon, platform).map_err(|e| {
            invalid(format!(
                "invalid tendon = {:?}: {e}",
                tendon.unwrap_or_default()
            ))
        })?;
        let origin = p.origin().to_string();
        let in_case = |e: tlp_surge::model::ModelError| {
            invalid(format!("{origin}: {}", tlp_surge::Error::from(e)))
        };
        let restoring = platform.restoring(model).map_err(in_case)?;
        let wave = platform.wave().ok_or_else(|| {
            invalid(format!(
                "{origin}: a frequency-response curve needs a [wave] table with force_n"
            ))
        })?;
        let z = zeta.unwrap_or(platform.damping_ratio());
        if !(z.is_finite() && (0.0..1.0).contains(&z)) {
            return Err(crate::errors::to_py(tlp_surge::InvalidParameter::new(
                "zeta",
                z,
                "a finite number in [0, 1)",
            )));
        }
        let c = 2.0 * z * restoring.tangent(0.0).sqrt();
        let f = wave.force_n() / platform.mass_kg();
        // Non-polynomial restoring forces alias in the AFT: oversample (as the CLI will).
        config.oversampling = oversampling.unwrap_or(4);
        let osc = Oscillator::new(restoring, c, f).map_err(response_error)?;
        let (frc, sw, config) = analyse_interruptibly(py, osc, config, sweep)?;
        return to_dict(py, frc, &config, sw);
    }
    let d = tlp_surge::eom::Duffing::new(tlp_surge::eom::DuffingParams {
        wn: wn.unwrap_or(tlp_surge::defaults::WN),
        eps: eps.unwrap_or(tlp_surge::defaults::EPS),
        zeta: zeta.unwrap_or(tlp_surge::defaults::RESPONSE_ZETA),
        force: force.unwrap_or(tlp_surge::defaults::RESPONSE_FORCE),
        omega: 1.0,
    })
    .map_err(crate::errors::to_py)?;
    config.oversampling = oversampling.unwrap_or(1);
    let osc = Oscillator::from_duffing(&d);
    let (frc, sw, config) = analyse_interruptibly(py, osc, config, sweep)?;
    to_dict(py, frc, &config, sw)
}

/// One sweep direction as arrays (the keys of the CLI's `sweeps.up` / `sweeps.down` entries).
fn sweep_dict<'py>(py: Python<'py>, pts: &[SweepPoint]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let col = |f: &dyn Fn(&SweepPoint) -> f64| -> Vec<f64> { pts.iter().map(f).collect() };
    d.set_item("omega", crate::array(py, col(&|p| p.omega)))?;
    d.set_item("amp1", crate::array(py, col(&|p| p.amp1)))?;
    d.set_item("max_abs_x", crate::array(py, col(&|p| p.max_abs_x)))?;
    d.set_item("steady_change", crate::array(py, col(&|p| p.steady_change)))?;
    let periods: Vec<i64> = pts.iter().map(|p| p.periods as i64).collect();
    d.set_item("periods", PyArray1::from_vec(py, periods))?;
    let steady: Vec<bool> = pts.iter().map(|p| p.steady).collect();
    d.set_item("steady", PyArray1::from_vec(py, steady))?;
    Ok(d)
}

fn to_dict<'py>(
    py: Python<'py>,
    r: FrequencyResponse,
    config: &FrcConfig,
    sw: Option<Sweeps>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    match config.harmonics {
        Harmonics::Auto { tol, .. } => {
            let rows = PyList::empty(py);
            for row in &r.convergence {
                rows.append((row.harmonics, row.change, row.comparable))?;
            }
            d.set_item("convergence", rows)?;
            d.set_item("tol", tol)?;
        }
        _ => {
            d.set_item("convergence", PyList::empty(py))?;
            d.set_item("tol", py.None())?;
        }
    }
    match sw {
        Some(s) => {
            let sd = PyDict::new(py);
            sd.set_item("up", sweep_dict(py, &s.up)?)?;
            sd.set_item("down", sweep_dict(py, &s.down)?)?;
            let jumps = PyList::empty(py);
            for j in &s.jumps {
                jumps.append((j.direction, j.from_omega, j.to_omega))?;
            }
            sd.set_item("jumps", jumps)?;
            sd.set_item("steady_tolerance", s.steady_tolerance)?;
            sd.set_item("steady_tol", SweepConfig::default().steady_tol)?;
            sd.set_item("max_periods", s.max_periods)?;
            sd.set_item("unsteady", s.unsteady)?;
            d.set_item("sweeps", sd)?;
        }
        None => d.set_item("sweeps", py.None())?,
    }
    d.set_item("harmonics", r.harmonics)?;
    d.set_item(
        "parity",
        match r.parity {
            Parity::Odd => "odd",
            _ => "all",
        },
    )?;
    d.set_item("samples_per_period", r.samples_per_period)?;
    let col = |f: &dyn Fn(&tlp_surge::response::CurvePoint) -> f64| -> Vec<f64> {
        r.curve.iter().map(f).collect()
    };
    d.set_item("omega", crate::array(py, col(&|p| p.omega)))?;
    d.set_item("amp1", crate::array(py, col(&|p| p.amp1)))?;
    d.set_item("max_abs_x", crate::array(py, col(&|p| p.max_abs_x)))?;
    d.set_item("x0", crate::array(py, col(&|p| p.x0)))?;
    d.set_item("v0", crate::array(py, col(&|p| p.v0)))?;
    let stable: Vec<bool> = r.curve.iter().map(|p| p.stable).collect();
    d.set_item("stable", PyArray1::from_vec(py, stable))?;
    let mult: Vec<f64> = r
        .curve
        .iter()
        .flat_map(|p| {
            [
                p.multipliers[0][0],
                p.multipliers[0][1],
                p.multipliers[1][0],
                p.multipliers[1][1],
            ]
        })
        .collect();
    let n = r.curve.len();
    d.set_item(
        "multipliers",
        PyArray1::from_vec(py, mult).reshape([n, 2, 2])?,
    )?;
    let folds = PyList::empty(py);
    for f in &r.folds {
        let fd = PyDict::new(py);
        fd.set_item("omega", f.omega)?;
        fd.set_item("amp1", f.amp1)?;
        fd.set_item("max_abs_x", f.max_abs_x)?;
        fd.set_item("sweep", f.sweep)?;
        match &f.jump_to {
            Some(j) => fd.set_item("jump_to", (j.amp1, j.max_abs_x))?,
            None => fd.set_item("jump_to", py.None())?,
        }
        folds.append(fd)?;
    }
    d.set_item("folds", folds)?;
    d.set_item("peak", (r.peak.omega, r.peak.max_abs_x, r.peak.amp1))?;
    d.set_item(
        "peak_amp1",
        (r.peak_amp1.omega, r.peak_amp1.max_abs_x, r.peak_amp1.amp1),
    )?;
    d.set_item(
        "backbone_omega",
        crate::array(py, r.backbone.iter().map(|b| b.omega).collect()),
    )?;
    d.set_item(
        "backbone_amplitude",
        crate::array(py, r.backbone.iter().map(|b| b.amplitude).collect()),
    )?;
    d.set_item(
        "backbone_omega_exact",
        crate::array(py, r.backbone.iter().map(|b| b.omega_exact).collect()),
    )?;
    d.set_item("max_floquet_difference", r.max_floquet_difference)?;
    d.set_item(
        "stats",
        (
            r.stats.accepted,
            r.stats.rejected,
            r.stats.newton_iterations,
        ),
    )?;
    Ok(d)
}
