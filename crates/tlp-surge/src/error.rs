//! Error types shared by every module.
//!
//! Each module has its own `thiserror` enum; [`Error`] gathers them with `#[from]` so that
//! application code can use one type. Every message carries the offending numbers.

use thiserror::Error as ThisError;

/// A parameter outside its valid range: names the field, its value and what is allowed.
///
/// ```
/// use tlp_surge::error::InvalidParameter;
/// let e = InvalidParameter::new("wn", -1.0, "a finite number > 0 rad/s");
/// assert_eq!(e.to_string(), "invalid wn = -1: must be a finite number > 0 rad/s");
/// ```
#[derive(Debug, Clone, PartialEq, ThisError)]
#[error("invalid {name} = {}: must be {expected}", display_value(*.value))]
pub struct InvalidParameter {
    /// Name of the field, as the user spells it (CLI flag or case-file key without dashes).
    pub name: &'static str,
    /// The offending value.
    pub value: f64,
    /// What is allowed, in words, with units.
    pub expected: &'static str,
}

impl InvalidParameter {
    /// Builds the error.
    pub fn new(name: &'static str, value: f64, expected: &'static str) -> Self {
        Self {
            name,
            value,
            expected,
        }
    }
}

/// Formats a value for messages: shortest round-trip decimal, in scientific notation when very
/// large or very small (1e300, not three hundred digits).
fn display_value(value: f64) -> String {
    let a = value.abs();
    if value.is_finite() && a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// Checks that `value` is finite.
///
/// # Errors
/// [`InvalidParameter`] naming `name` when `value` is NaN or infinite.
pub fn finite(name: &'static str, value: f64) -> Result<f64, InvalidParameter> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(InvalidParameter::new(name, value, "a finite number"))
    }
}

/// Checks that `value` is finite and strictly positive; `unit` is used in the message.
///
/// # Errors
/// [`InvalidParameter`] naming `name` otherwise.
pub fn positive(
    name: &'static str,
    value: f64,
    expected: &'static str,
) -> Result<f64, InvalidParameter> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(InvalidParameter::new(name, value, expected))
    }
}

/// The top-level error of the library.
#[derive(Debug, ThisError)]
#[non_exhaustive]
pub enum Error {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] InvalidParameter),
    /// Exact elliptic solution failed (e.g. unbounded softening motion).
    #[error(transparent)]
    Exact(#[from] crate::solve::exact::ExactError),
    /// Homotopy perturbation method failed (e.g. no root continuing from wn).
    #[error(transparent)]
    Hpm(#[from] crate::solve::hpm::HpmError),
    /// Linear solution failed.
    #[error(transparent)]
    Linear(#[from] crate::solve::linear::LinearError),
    /// Numerical integration failed (e.g. step-size underflow).
    #[error(transparent)]
    Integrate(#[from] crate::solve::integrate::IntegrateError),
    /// Spectral analysis failed.
    #[error(transparent)]
    Spectral(#[from] crate::spectral::SpectralError),
    /// Platform model or case file rejected.
    #[error(transparent)]
    Model(#[from] crate::model::ModelError),
    /// Fatigue analysis failed or was given invalid input.
    #[error(transparent)]
    Fatigue(#[from] crate::fatigue::FatigueError),
    /// Sea-state synthesis, loads or response failed.
    #[error(transparent)]
    Sea(#[from] crate::sea::SeaError),
    /// One method of a multi-method analysis failed; names the method.
    #[error("{method}: {inner}")]
    InMethod {
        /// The method's name (as in the CLI).
        method: &'static str,
        /// What went wrong (shown in the message, so not also exposed as `source()`).
        inner: Box<Error>,
    },
}

impl Error {
    /// The error without [`Error::InMethod`] wrappers.
    pub fn innermost(&self) -> &Error {
        match self {
            Error::InMethod { inner, .. } => inner.innermost(),
            other => other,
        }
    }
}
