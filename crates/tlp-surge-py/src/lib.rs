//! # tlp-surge-py: the `tlp_surge` Python package
//!
//! PyO3 bindings of the `tlp-surge` library, built by maturin into the extension module
//! `tlp_surge._native` of the mixed Python package under `python/tlp_surge`. The Python layer
//! (`tlp_surge/__init__.py`) wraps the dictionaries returned here into frozen dataclasses, and
//! `tlp_surge/_native.pyi` types this module (checked by mypy's stubtest in the test suite).
//!
//! ```text
//! pip install ./crates/tlp-surge-py
//! python -c "import tlp_surge; print(tlp_surge.frequency(wn=1, eps=0.5, amplitude=1))"
//! ```
//!
//! The Rust core (`tlp-surge`) knows nothing of Python: this crate only converts arguments,
//! calls the library with the GIL released, and converts results and errors.
//!
//! ## Conventions
//!
//! - Units as in the library and the CLI: SI, frequencies angular (rad/s).
//! - Series are returned as new `float64` numpy arrays (owned by Python; nothing is shared with
//!   Rust after the call returns).
//! - Array inputs are copied into owned buffers before the GIL is released (zero-copy views
//!   across a GIL release are an open soundness question in rust-numpy).
//! - Errors: library errors caused by the input raise `tlp_surge.InvalidParameterError`
//!   (a `ValueError` and a `TlpSurgeError`); failures of a computation raise `TlpSurgeError`.
//!   The message is the one the CLI prints after `error: `.

mod documents;
mod errors;
mod fatigue;
mod hydro;
mod interrupt;
mod platform;
mod response;
mod run;
mod sea;
mod study;

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use tlp_surge::report::FrequencyComparison;

/// Free-vibration frequencies [rad/s] of x'' + wn² x + eps x³ = 0, x(0) = A, x'(0) = 0: the
/// exact (elliptic) one, the paper's eq (17), He's and Lindstedt-Poincaré's, as a dict.
#[pyfunction]
#[pyo3(signature = (wn=None, eps=None, amplitude=None))]
fn frequency<'py>(
    py: Python<'py>,
    wn: Option<f64>,
    eps: Option<f64>,
    amplitude: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    use tlp_surge::defaults;
    let c = FrequencyComparison::new(
        wn.unwrap_or(defaults::WN),
        eps.unwrap_or(defaults::EPS),
        amplitude.unwrap_or(defaults::AMPLITUDE),
    )
    .map_err(errors::to_py)?;
    let e = c.relative_errors();
    let d = PyDict::new(py);
    d.set_item("wn", c.wn)?;
    d.set_item("eps", c.eps)?;
    d.set_item("amplitude", c.amplitude)?;
    d.set_item("nonlinearity", c.nonlinearity())?;
    d.set_item("exact", c.exact)?;
    d.set_item("hpm", c.hpm)?;
    d.set_item("he", c.he)?;
    d.set_item("lindstedt", c.lindstedt)?;
    d.set_item("hpm_error", e.hpm)?;
    d.set_item("he_error", e.he)?;
    d.set_item("lindstedt_error", e.lindstedt)?;
    Ok(d)
}

/// The paper's Table 1 (wn = 1 rad/s) recomputed: a list of dicts with eps, amplitude, printed,
/// alpha (eq 17), exact, he, alpha_error, he_error.
#[pyfunction]
fn table1<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
    let rows = tlp_surge::report::table1().map_err(errors::to_py)?;
    let list = PyList::empty(py);
    for r in rows {
        let d = PyDict::new(py);
        d.set_item("eps", r.eps)?;
        d.set_item("amplitude", r.amplitude)?;
        d.set_item("printed", r.printed)?;
        d.set_item("alpha", r.alpha)?;
        d.set_item("exact", r.exact)?;
        d.set_item("he", r.he)?;
        d.set_item("alpha_error", r.alpha_error)?;
        d.set_item("he_error", r.he_error)?;
        list.append(d)?;
    }
    Ok(list)
}

/// A float64 array owning a copy of `v`.
pub(crate) fn array<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// The extension module `tlp_surge._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // Load NumPy's C API capsule now, at import: loaded lazily on the first array a call
    // returns, the import it runs could meet a pending KeyboardInterrupt, which rust-numpy turns
    // into a panic ("Failed to access NumPy array API capsule").
    let _ = numpy::PyArray1::<f64>::zeros(m.py(), 0, false);
    m.add_function(wrap_pyfunction!(frequency, m)?)?;
    m.add_function(wrap_pyfunction!(table1, m)?)?;
    m.add_function(wrap_pyfunction!(run::free, m)?)?;
    m.add_function(wrap_pyfunction!(run::forced, m)?)?;
    m.add_class::<platform::Platform>()?;
    m.add_class::<platform::Tendons>()?;
    m.add_function(wrap_pyfunction!(fatigue::rainflow, m)?)?;
    m.add_function(wrap_pyfunction!(fatigue::damage, m)?)?;
    m.add_function(wrap_pyfunction!(fatigue::spectral_damage, m)?)?;
    m.add_class::<fatigue::SnCurve>()?;
    m.add_class::<hydro::Hydro>()?;
    m.add_function(wrap_pyfunction!(response::response, m)?)?;
    m.add_function(wrap_pyfunction!(sea::loads, m)?)?;
    m.add_function(wrap_pyfunction!(sea::sea, m)?)?;
    m.add_function(wrap_pyfunction!(documents::modes, m)?)?;
    m.add_function(wrap_pyfunction!(documents::rao, m)?)?;
    m.add_function(wrap_pyfunction!(documents::contour, m)?)?;
    m.add_function(wrap_pyfunction!(documents::extremes, m)?)?;
    m.add_function(wrap_pyfunction!(documents::assess, m)?)?;
    m.add_function(wrap_pyfunction!(study::fatigue, m)?)?;
    m.add_function(wrap_pyfunction!(study::fatigue_sea_state, m)?)?;
    m.add_function(wrap_pyfunction!(study::fatigue_combine, m)?)?;
    Ok(())
}
