//! `modes`, `rao`, `contour` and `extremes`: the documents of the CLI's `--json` output, built
//! by the library (`tlp_surge::report::document`, the code the CLI runs) and converted to
//! Python objects (dict, list, float, int, str, bool). The Python layer turns the vectors
//! into numpy arrays.

use crate::errors::{failure, invalid, spelling, FLAGS};
use crate::platform::Platform;
use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::Value;
use tlp_surge::case::Case;
use tlp_surge::report::document::extremes::{
    contour_document, extremes_document, ContourRequest, DesignRequest, ExtremesRequest, FitSource,
    ModelSource,
};
use tlp_surge::report::document::planar::{modes_document, rao_document, PlanarRun, RaoRequest};
use tlp_surge::report::document::{find_null, DocError};

/// The flags of these commands, beyond [`FLAGS`], and their keywords (looked up first:
/// `--method` is `method` here, not `free`'s `methods`).
const DOC_FLAGS: [(&str, &str); 23] = [
    ("--method", "method"),
    ("--fatigue-seeds", "fatigue_seeds"),
    ("--fatigue-duration", "fatigue_duration"),
    ("--contour", "contour"),
    ("--scatter", "scatter"),
    ("--seed", "seed"),
    ("--omega", "omega"),
    ("--points", "points"),
    ("--linear-damping", "linear_damping"),
    ("--return-period", "return_period"),
    ("--state-hours", "state_hours"),
    ("--quantile", "quantile"),
    ("--seeds", "seeds"),
    ("--worst", "worst"),
    ("--tendon", "tendon"),
    ("--model", "model"),
    ("--gamma", "gamma"),
    ("--fit-period", "fit_period"),
    ("--fit", "fit"),
    ("--hs-weibull", "hs_weibull"),
    ("--tz-lognormal", "tz_lognormal"),
    ("--duration", "duration"),
    ("--dt", "dt"),
];

/// A message with the CLI's flags spelled as the keywords.
pub fn keywords(message: &str) -> String {
    let all: Vec<(&str, &str)> = DOC_FLAGS.iter().chain(FLAGS.iter()).copied().collect();
    spelling(message, &all)
}

fn to_err(e: DocError) -> PyErr {
    match e {
        DocError::Usage(m) => invalid(keywords(&m)),
        DocError::Failure(m) => failure(keywords(&m)),
    }
}

/// A JSON value as Python objects (numbers: int when serde holds an integer, else float).
pub fn to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => {
            if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any()
            }
        }
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(to_py(py, x)?)?;
            }
            l.into_any()
        }
        Value::Object(m) => {
            let d = PyDict::new(py);
            for (k, x) in m {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// The document as Python objects, after the CLI's last check (no NaN or infinity, which
/// serde writes as `null`).
fn finish<'py>(py: Python<'py>, doc: Result<Value, DocError>) -> PyResult<Bound<'py, PyAny>> {
    let doc = doc.map_err(to_err)?;
    if let Some(path) = find_null(&doc) {
        return Err(invalid(format!(
            "result `{path}` cannot be computed in floating point (NaN or infinite) for these \
             inputs: use smaller or less extreme values"
        )));
    }
    to_py(py, &doc)
}

fn owned(p: &Platform) -> (Case, String) {
    (p.case().clone(), p.origin().to_string())
}

/// The CLI's `modes --json` document of a planar case.
#[pyfunction]
#[pyo3(signature = (platform))]
pub fn modes<'py>(py: Python<'py>, platform: PyRef<'py, Platform>) -> PyResult<Bound<'py, PyAny>> {
    let (case, origin) = owned(&platform);
    let cancel = crate::interrupt::Cancel::new();
    let doc = crate::interrupt::run(py, &cancel, move || {
        let run = PlanarRun::new(&case, &origin)?;
        modes_document(&run)
    })?;
    finish(py, doc)
}

/// The CLI's `rao --json` document of a planar case.
#[pyfunction]
#[pyo3(signature = (
    platform, *, omega=None, omega_from=None, omega_to=None, points=None, hs=None, tp=None,
    linear_damping=None
))]
#[allow(clippy::too_many_arguments)]
pub fn rao<'py>(
    py: Python<'py>,
    platform: PyRef<'py, Platform>,
    omega: Option<PyReadonlyArray1<'py, f64>>,
    omega_from: Option<f64>,
    omega_to: Option<f64>,
    points: Option<u64>,
    hs: Option<f64>,
    tp: Option<f64>,
    linear_damping: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let (case, origin) = owned(&platform);
    let req = RaoRequest {
        // Copied into an owned buffer before the GIL is released.
        omega: match omega {
            Some(w) => Some(w.as_slice()?.to_vec()),
            None => None,
        },
        from: omega_from,
        to: omega_to,
        points,
        hs,
        tp,
        linear_damping,
    };
    let cancel = crate::interrupt::Cancel::new();
    let doc = crate::interrupt::run(py, &cancel, move || {
        let run = PlanarRun::new(&case, &origin)?;
        rao_document(&run, &req)
    })?;
    finish(py, doc)
}

/// The CLI's `contour --json` document.
#[pyfunction]
#[pyo3(signature = (
    *, return_period, state_hours=3.0, method="iform", points=72, gamma="dnv", model=None,
    hs_weibull=None, tz_lognormal=None, fit=None, fit_text=None, fit_period=None, platform=None,
    worst=3, seeds=10, quantile=0.9, tendon=None
))]
#[allow(clippy::too_many_arguments)]
pub fn contour<'py>(
    py: Python<'py>,
    return_period: f64,
    state_hours: f64,
    method: &str,
    points: usize,
    gamma: &str,
    model: Option<String>,
    hs_weibull: Option<[f64; 3]>,
    tz_lognormal: Option<[f64; 6]>,
    fit: Option<String>,
    fit_text: Option<String>,
    fit_period: Option<String>,
    platform: Option<PyRef<'py, Platform>>,
    worst: usize,
    seeds: usize,
    quantile: f64,
    tendon: Option<String>,
) -> PyResult<Bound<'py, PyAny>> {
    let source = match (fit, hs_weibull, tz_lognormal) {
        (Some(file), _, _) => ModelSource::Fit(FitSource {
            file,
            text: fit_text.unwrap_or_default(),
            period: fit_period,
        }),
        (None, Some(h), Some(t)) => ModelSource::Given {
            hs_weibull: h,
            tz_lognormal: t,
        },
        _ => ModelSource::Named(model.unwrap_or_else(|| "dnv-rp-c205:north-atlantic".into())),
    };
    let case = platform.as_deref().map(owned);
    let (method, gamma) = (method.to_string(), gamma.to_string());
    let cancel = crate::interrupt::Cancel::new();
    let doc = crate::interrupt::run(py, &cancel, move || {
        let req = ContourRequest {
            model: source,
            return_period_years: return_period,
            state_hours,
            method,
            points,
            gamma,
            design: case.as_ref().map(|(c, origin)| DesignRequest {
                case: c,
                origin,
                worst,
                seeds,
                quantile,
                tendon,
            }),
        };
        contour_document(&req)
    })?;
    finish(py, doc)
}

/// The CLI's `extremes --json` document of a case with [hydro].
#[pyfunction]
#[pyo3(signature = (
    platform, *, hs=None, tp=None, duration=10800.0, seeds=10, seed=1, model="surge",
    quantile=0.9, tendon=None, dt=None
))]
#[allow(clippy::too_many_arguments)]
pub fn extremes<'py>(
    py: Python<'py>,
    platform: PyRef<'py, Platform>,
    hs: Option<f64>,
    tp: Option<f64>,
    duration: f64,
    seeds: usize,
    seed: u64,
    model: &str,
    quantile: f64,
    tendon: Option<String>,
    dt: Option<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let (case, origin) = owned(&platform);
    let req = ExtremesRequest {
        hs,
        tp,
        duration,
        seeds,
        seed,
        model: model.to_string(),
        quantile,
        tendon,
        dt,
    };
    let cancel = crate::interrupt::Cancel::new();
    let doc = crate::interrupt::run(py, &cancel, move || extremes_document(&case, &origin, &req))?;
    finish(py, doc)
}

/// The CLI's `assess --json` document: the design assessment of a case.
#[pyfunction]
#[pyo3(signature = (
    platform, *, contour="dnv-rp-c205:north-atlantic", return_period=50.0, state_hours=3.0,
    method="iform", points=24, seeds=3, seed=1, fatigue_seeds=2, fatigue_duration=3600.0,
    scatter=None
))]
#[allow(clippy::too_many_arguments)]
pub fn assess<'py>(
    py: Python<'py>,
    platform: PyRef<'py, Platform>,
    contour: &str,
    return_period: f64,
    state_hours: f64,
    method: &str,
    points: usize,
    seeds: usize,
    seed: u64,
    fatigue_seeds: usize,
    fatigue_duration: f64,
    scatter: Option<Vec<(f64, f64, f64)>>,
) -> PyResult<Bound<'py, PyAny>> {
    use tlp_surge::fatigue::study::{Scatter, SeaStateEntry};
    use tlp_surge::report::assess::{assess_report, AssessError, AssessRequest};
    let (case, origin) = owned(&platform);
    let fatigue_scatter = match scatter {
        Some(rows) => Some(
            Scatter::new(
                rows.into_iter()
                    .map(|(hs, tp, probability)| SeaStateEntry {
                        hs,
                        tp,
                        probability,
                    })
                    .collect(),
            )
            .map_err(|e| invalid(format!("scatter: {}", tlp_surge::Error::from(e))))?,
        ),
        None => None,
    };
    let req = AssessRequest {
        contour: contour.to_string(),
        return_period_years: return_period,
        state_hours,
        method: method.to_string(),
        points,
        seeds,
        first_seed: seed,
        fatigue_seeds,
        fatigue_duration_s: fatigue_duration,
        fatigue_scatter,
    };
    let cancel = crate::interrupt::Cancel::new();
    let doc = crate::interrupt::run(py, &cancel, move || {
        assess_report(&case, &origin, &req, &|_| {})
            .map(|(doc, _, _)| doc)
            .map_err(|e| match e {
                AssessError::Usage(m) => DocError::Usage(m),
                AssessError::Failure(m) => DocError::Failure(m),
            })
    })?;
    finish(py, doc)
}
