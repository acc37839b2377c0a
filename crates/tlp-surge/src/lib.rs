//! # tlp-surge
//!
//! Nonlinear surge dynamics of tension leg platforms (TLPs), after Tabeshpour & Shoghi (2014),
//! "Nonlinear dynamic analysis of TLP surge motion using homotopy perturbation method", Ships and
//! Offshore Structures 9(6), 569-577.
//!
//! The surge of a TLP reduces to a Duffing oscillator
//! `x'' + 2 zeta wn x' + wn^2 x + eps x^3 = f cos(W t)`; see [`eom`] for the symbol table.
//!
//! ## Quick start
//!
//! ```
//! use tlp_surge::samples;
//! use tlp_surge::solve::exact::ExactFree;
//! use tlp_surge::solve::hpm::free::HpmFree;
//!
//! // The paper's free case: wn = 1 rad/s, eps = 0.5, A = 1 m.
//! let case = samples::paper_free();
//! let exact = ExactFree::new(&case, 1.0)?;
//! let hpm = HpmFree::new(&case, 1.0)?;
//! assert!((exact.frequency() - 1.1708).abs() < 1e-4); // rad/s, from K(m)
//! assert!((hpm.alpha() - 1.1744).abs() < 1e-4); // eq (17)
//! # Ok::<(), tlp_surge::Error>(())
//! ```
//!
//! ## Modules
//!
//! By floor: each module uses only modules on lower floors (tests and doc examples aside). The
//! case file is read by a layer of its own, [`case`], above every topic whose spec it holds:
//! each topic validates its own sections ([`model::Platform::new`], [`sea::SeaCase::new`],
//! [`fatigue::study::Study::new`], [`planar`]'s reader) and no topic reads a case.
//!
//! | floor | module | what |
//! |---|---|---|
//! | 0 | [`validate`] | [`InvalidParameter`] and the checks `finite`, `positive`, `rate` that every module uses; uses nothing else |
//! | 0 | [`numeric`] | quadrature: Gauss-Legendre rules, the composite rule, Simpson |
//! | 0 | [`files`] | the one reader of numeric input files: CSV tables (csv crate) and 1-D float64 .npy (npyz) |
//! | 0 | [`special`] | complete elliptic integral K(m), Jacobi sn, cn, dn; Γ and the incomplete gamma functions |
//! | 1 | [`eom`] | the equation of motion, restoring forces, the validated [`eom::Duffing`] parameters |
//! | 2 | [`model`] | physical platforms in SI units, tendon models `paper`, `geometric`, `setdown` |
//! | 2 | [`solve::exact`] | exact free solution x = A cn(ω t \| m) (and its softening form), period, harmonics |
//! | 2 | [`solve::hpm`] | HPM free (eqs 5-18) and forced (eqs 19-31), He's and Lindstedt's frequencies |
//! | 2 | [`solve::linear`] | the linear ("ordinary differential method") solution, damped and forced |
//! | 2 | [`solve::integrate`] | Heun (the paper's modified Euler), RK4, DOP853, Störmer-Verlet, one driver |
//! | 3 | [`spectral`] | one-sided amplitude spectra, windows, peaks, the `paper` and `accurate` procedures |
//! | 3 | [`response`] | frequency-response curves by harmonic balance: continuation, Hill/Floquet stability, folds, peak, backbone, sweeps |
//! | 3 | [`sea`] | irregular seas: JONSWAP/PM, synthesis, Morison loads, drift, surge and tension records |
//! | 3 | [`planar`] | the surge-heave-pitch platform with elastic tendons: statics, modes, RAOs, time domain, tendon tensions |
//! | 4 | [`fatigue`] | tendon fatigue: rainflow (ASTM E1049), DNV-RP-C203 S-N curves, Miner, spectral damage, the sea-state study, its planar form (every tendon group) |
//! | 4 | [`extremes`] | short-term extremes (Rayleigh, Cartwright-Longuet-Higgins, Gumbel, peaks over threshold), DNV-RP-C205 Hs-Tz model, IFORM/ISORM contours |
//! | 5 | [`case`] | case files (TOML): reads a platform and its sections, hands each topic its spec, with the place of every refused key |
//! | 6 | [`samples`] | the canonical cases: the paper's free and forced cases, Table 1, the shipped MIT/NREL case file |
//! | 6 | [`error`] | the top-level [`Error`], gathering every module's error with `#[from]` (and, for one release, the validation helpers under their old paths) |
//! | 7 | [`defaults`] | the defaults of the user-facing computations, shared by the CLI's flags and the Python keywords |
//! | 7 | [`report`] | analyses of several methods on one case, comparison tables, the paper reproduction, the design assessment (`report::assess`), the JSON documents shared by the CLI and Python (`report::document`) |
//!
//! ## Conventions
//!
//! - **Units**: SI. Frequencies are angular, rad/s, everywhere (Hz only where a name says so).
//!   The normalised equation is per unit mass: eps in 1/(m² s²), f in m/s².
//! - **Spectra** are one-sided *amplitude* spectra, not power spectral densities: a sinusoid
//!   A cos(ω t) on a bin reads A. Windowed spectra are divided by the window's coherent gain
//!   (its mean), so the on-bin amplitude is preserved under the Hann window too. A spectrum
//!   is that of the first [`spectral::fft_length`] samples of the record (an odd record drops
//!   its last sample, so T/dt + 1 samples give bins exactly 2π/T apart), computed in 16 bytes
//!   per sample whatever the length's prime factors.
//! - **Percent differences** are 100 (method − reference) / reference: negative means less.
//! - **Errors** name the field, its value and the valid range.
#![deny(clippy::float_cmp)]

pub mod case;
pub mod defaults;
pub mod eom;
pub mod error;
pub mod extremes;
pub mod fatigue;
pub mod files;
pub mod model;
pub mod numeric;
pub mod planar;
pub mod report;
pub mod response;
pub mod samples;
pub mod sea;
pub mod solve;
pub mod special;
pub mod spectral;
pub mod validate;

pub use error::Error;
pub use validate::InvalidParameter;
