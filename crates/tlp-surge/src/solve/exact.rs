//! Exact free solution of the undamped Duffing oscillator (Jacobi elliptic functions).

use thiserror::Error;

/// Errors of the exact solution.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ExactError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::error::InvalidParameter),
}
