//! Library errors to Python exceptions.
//!
//! The exception classes live in Python (`tlp_surge/_errors.py`) because the invalid-parameter
//! class derives from two bases (`TlpSurgeError` and `ValueError`). Which library errors are the
//! user's input follows the CLI's exit-status rule (status 2 there, `InvalidParameterError`
//! here); the message is the library's `Display`, the text the CLI prints after `error: `.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::PyType;
use tlp_surge::Error;

/// The Python module that defines the exception classes.
const ERRORS_MODULE: &str = "tlp_surge._errors";

/// Whether a library error is caused by the input: the library's rule, [`Error::is_usage`],
/// which the CLI's exit status follows too.
pub fn is_usage(e: &Error) -> bool {
    e.is_usage()
}

/// An exception of class `name` from `tlp_surge._errors` carrying `message`.
fn raise(name: &str, message: String) -> PyErr {
    Python::attach(|py| {
        let class = py
            .import(ERRORS_MODULE)
            .and_then(|m| m.getattr(name))
            .and_then(|c| c.cast_into::<PyType>().map_err(PyErr::from));
        match class {
            Ok(class) => PyErr::from_type(class, message),
            // Only when the package is broken (the extension imported without its Python part).
            Err(_) => PyRuntimeError::new_err(format!(
                "{message} (tlp_surge._errors is missing: broken installation)"
            )),
        }
    })
}

/// An input error: `tlp_surge.InvalidParameterError` (subclass of `ValueError`).
pub fn invalid(message: String) -> PyErr {
    raise("InvalidParameterError", message)
}

/// A failure of a computation: `tlp_surge.TlpSurgeError`.
pub fn failure(message: String) -> PyErr {
    raise("TlpSurgeError", message)
}

/// Maps a library error.
pub fn to_py(e: impl Into<Error>) -> PyErr {
    let e = e.into();
    if is_usage(&e) {
        invalid(e.to_string())
    } else {
        failure(e.to_string())
    }
}
