//! Linear solution ("ordinary differential method"): eps = 0, free and forced, damped or not.

use thiserror::Error;

/// Errors of the linear solution.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum LinearError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::error::InvalidParameter),
}
