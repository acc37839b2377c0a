//! Special functions: complete elliptic integrals and Jacobi elliptic functions.
//!
//! - [`elliptic`]: K(m), E(m), the nome q(m) and the Jacobi functions sn, cn, dn, used by the
//!   exact free solution of the Duffing oscillator ([`crate::solve::exact`]).

pub mod elliptic;
