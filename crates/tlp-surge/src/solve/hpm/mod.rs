//! He's homotopy perturbation method (HPM), free (eqs 5-18) and forced (eqs 19-31) vibration.

pub mod forced;
pub mod free;

use thiserror::Error;

/// Errors of the HPM solutions.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum HpmError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::error::InvalidParameter),
}
