//! Numerical integration: Heun (the paper's modified Euler), RK4, DOP853 and a symplectic method.

use thiserror::Error;

/// Errors of the integrators.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum IntegrateError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::error::InvalidParameter),
}
