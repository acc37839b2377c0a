//! # tlp-surge
//!
//! Nonlinear surge dynamics of tension leg platforms (TLPs), after Tabeshpour & Shoghi (2014),
//! "Nonlinear dynamic analysis of TLP surge motion using homotopy perturbation method", Ships and
//! Offshore Structures 9(6), 569-577.
//!
//! The surge of a TLP reduces to a Duffing oscillator
//! `x'' + 2 zeta wn x' + wn^2 x + eps x^3 = f cos(W t)`; see [`eom`] for the symbol table.
#![deny(clippy::float_cmp)]

pub mod eom;
pub mod error;
pub mod model;
pub mod report;
pub mod samples;
pub mod solve;
pub mod special;
pub mod spectral;

pub use error::{Error, InvalidParameter};
