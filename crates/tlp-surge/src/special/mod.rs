//! Special functions: complete elliptic integrals and Jacobi elliptic functions; the gamma and
//! incomplete gamma functions.
//!
//! - [`elliptic`]: K(m), E(m), the nome q(m) and the Jacobi functions sn, cn, dn, used by the
//!   exact free solution of the Duffing oscillator ([`crate::solve::exact`]).
//! - [`gamma`]: Γ(a), P(a, x), Q(a, x), erf and Φ, used by spectral fatigue
//!   ([`crate::fatigue::spectral`]).

pub mod elliptic;
pub mod gamma;
