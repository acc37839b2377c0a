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

/// The CLI's flags the library's messages may name, and the Python keywords that set the same
/// value.
pub const FLAGS: [(&str, &str); 9] = [
    ("--omega-from", "omega_from"),
    ("--omega-to", "omega_to"),
    ("--phase-seed", "seed"),
    ("--seed", "seed"),
    ("--phases", "phases"),
    ("--hs", "hs"),
    ("--tp", "tp"),
    ("--method", "methods"),
    ("--sn", "sn"),
];

/// `message` with the CLI's flags spelled as the Python keywords (`--omega-from` is `omega_from`).
pub fn python_spelling(message: &str) -> String {
    spelling(message, &FLAGS)
}

/// `message` with each flag of `flags` spelled as its keyword.
pub fn spelling(message: &str, flags: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    'scan: while let Some(i) = rest.find("--") {
        out.push_str(&rest[..i]);
        let tail = &rest[i..];
        for &(flag, keyword) in flags {
            if let Some(after) = tail.strip_prefix(flag) {
                let ends = after
                    .chars()
                    .next()
                    .is_none_or(|c| !(c.is_ascii_alphanumeric() || c == '-' || c == '_'));
                if ends {
                    out.push_str(keyword);
                    rest = after;
                    continue 'scan;
                }
            }
        }
        out.push_str("--");
        rest = &tail[2..];
    }
    out.push_str(rest);
    out
}

/// Maps a library error (its message with the Python keywords for the CLI's flags).
pub fn to_py(e: impl Into<Error>) -> PyErr {
    let e = e.into();
    let message = python_spelling(&e.to_string());
    if is_usage(&e) {
        invalid(message)
    } else {
        failure(message)
    }
}

/// `tlp_surge._check.<func>(name, value)`: the package's argument checks (a wrong type raises
/// `TypeError`, a value no computation takes `InvalidParameterError`, both naming `name`), for
/// the methods of the classes defined here, which no Python wrapper precedes.
pub fn check<'py>(
    func: &str,
    name: &str,
    value: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    value
        .py()
        .import("tlp_surge._check")?
        .getattr(func)?
        .call1((name, value))
}

/// An I/O error reading `path`: `FileNotFoundError`, `PermissionError`, ... (the `OSError`
/// subclass of its kind, with errno and the file name), the message naming the file.
pub fn io_error(e: &std::io::Error, path: &str) -> PyErr {
    use pyo3::exceptions::{
        PyFileNotFoundError, PyIsADirectoryError, PyOSError, PyPermissionError,
    };
    let msg = format!("cannot read {path}: {e}");
    let args = (e.raw_os_error().unwrap_or(0), msg, path.to_string());
    match e.kind() {
        std::io::ErrorKind::NotFound => PyFileNotFoundError::new_err(args),
        std::io::ErrorKind::PermissionDenied => PyPermissionError::new_err(args),
        std::io::ErrorKind::IsADirectory => PyIsADirectoryError::new_err(args),
        _ => PyOSError::new_err(args),
    }
}
