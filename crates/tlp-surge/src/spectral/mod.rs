//! Amplitude spectra of displacement, velocity and acceleration.

use thiserror::Error;

/// Errors of the spectral analysis.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SpectralError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    Invalid(#[from] crate::error::InvalidParameter),
}
