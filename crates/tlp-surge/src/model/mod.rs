//! Physical TLP platforms in SI units and their tendon models.

use thiserror::Error;

/// Errors of the platform model and case files.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::error::InvalidParameter),
}
