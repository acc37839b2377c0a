//! Numerical building blocks shared by the topics: quadrature rules ([`quadrature`]) and table
//! interpolation ([`interpolate`]).
//!
//! A ground floor, like [`crate::validate`] and [`crate::special`]: it uses nothing above it, so
//! the sea-state spectra, the Bessel functions of the MacCamy-Fuchs coefficient, the Morison drag
//! integral and the spectral fatigue methods all integrate with the same rules.

pub mod interpolate;
pub mod quadrature;

pub use quadrature::{simpson, GaussLegendre};
