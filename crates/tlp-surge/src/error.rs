//! The top-level error of the library.
//!
//! Each module has its own `thiserror` enum; [`Error`] gathers them with `#[from]` so that
//! application code can use one type. Every message carries the offending numbers.
//!
//! The validation helpers every module uses ([`InvalidParameter`], [`finite`], [`positive`],
//! [`rate`], [`most_extreme`], [`MAX_RATE`], [`MIN_RATE`]) live in [`crate::validate`], which
//! depends on nothing else of the crate. They are re-exported here under their old paths
//! (`tlp_surge::error::InvalidParameter`, ...) for one release, so that code written against
//! 0.1 keeps compiling; new code should name `tlp_surge::validate`.

use thiserror::Error as ThisError;

/// The validation helpers under their 0.1 paths; kept for one release, then removed. Use
/// [`crate::validate`] instead.
pub use crate::validate::{
    finite, most_extreme, positive, rate, InvalidParameter, MAX_RATE, MIN_RATE,
};

/// The top-level error of the library.
#[derive(Debug, ThisError)]
#[non_exhaustive]
pub enum Error {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::validate::InvalidParameter),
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
    /// Platform model rejected.
    #[error(transparent)]
    Model(#[from] crate::model::ModelError),
    /// Case file unreadable or rejected.
    #[error(transparent)]
    Case(#[from] crate::case::CaseError),
    /// Fatigue analysis failed or was given invalid input.
    #[error(transparent)]
    Fatigue(#[from] crate::fatigue::FatigueError),
    /// Sea-state synthesis, loads or response failed.
    #[error(transparent)]
    Sea(#[from] crate::sea::SeaError),
    /// Frequency-response analysis (harmonic balance, continuation, sweeps) failed or was given
    /// invalid input.
    #[error(transparent)]
    Response(#[from] crate::response::ResponseError),
    /// Extreme statistics or environmental contours failed or were given invalid input.
    #[error(transparent)]
    Extremes(#[from] crate::extremes::ExtremesError),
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

    /// Whether the error is caused by the input (an invalid value, a case the method cannot
    /// carry) rather than by a computation that failed on valid input (no HPM continuation,
    /// a set-down solve that did not converge, an integration that blew up). The CLI maps the
    /// first to exit status 2 and the second to 1; the Python bindings to `InvalidParameterError`
    /// and `TlpSurgeError`.
    pub fn is_usage(&self) -> bool {
        use crate::model::ModelError;
        use crate::solve::hpm::HpmError;
        use crate::solve::integrate::IntegrateError;
        use crate::spectral::SpectralError;
        match self.innermost() {
            Error::Invalid(_) | Error::Exact(_) | Error::Linear(_) => true,
            Error::Hpm(h) => !matches!(
                h,
                HpmError::NoContinuation { .. }
                    | HpmError::ResonantTerm { .. }
                    | HpmError::OutsideSearch { .. }
            ),
            Error::Integrate(i) => matches!(
                i,
                IntegrateError::Invalid(_) | IntegrateError::SymplecticNeedsUndamped
            ),
            Error::Spectral(s) => matches!(
                s,
                SpectralError::Invalid(_) | SpectralError::UnknownName { .. }
            ),
            Error::Model(m) => !matches!(m, ModelError::SetDownNoConvergence { .. }),
            Error::Case(c) => c.is_usage(),
            Error::Fatigue(f) => f.is_usage(),
            Error::Sea(s) => s.is_usage(),
            Error::Response(r) => r.is_usage(),
            Error::Extremes(x) => x.is_usage(),
            _ => false,
        }
    }
}
