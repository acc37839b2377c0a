//! Canonical cases shared by tests, benchmarks, examples and the CLI.
//!
//! A number in the README and a number in a test come from the same definition here.

use crate::eom::{Duffing, DuffingParams, State};

/// The paper's free-vibration case (Section 5): wn = 1 rad/s, eps = 0.5 1/(m² s²).
pub fn paper_free() -> Duffing {
    Duffing::new(DuffingParams::free(1.0, 0.5)).expect("valid canonical parameters")
}

/// Initial amplitude of the paper's free case: A = 1 m (x(0) = A, x'(0) = 0).
pub const PAPER_FREE_AMPLITUDE: f64 = 1.0;

/// Initial state of the paper's free case.
pub fn paper_free_state() -> State {
    State {
        x: PAPER_FREE_AMPLITUDE,
        v: 0.0,
    }
}

/// The paper's forced case (Section 5): wn = 1 rad/s, eps = 0.5, f = 1 m/s², W = 2 rad/s, from rest.
pub fn paper_forced() -> Duffing {
    Duffing::new(DuffingParams::forced(1.0, 0.5, 1.0, 2.0)).expect("valid canonical parameters")
}

/// One row of the paper's Table 1 (wn = 1 rad/s): eps, A and the printed alpha [rad/s].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Table1Row {
    /// Cubic coefficient eps [1/(m² s²)].
    pub eps: f64,
    /// Initial amplitude A [m].
    pub amplitude: f64,
    /// alpha as printed in the paper [rad/s], 4 decimals.
    pub printed: f64,
}

/// The paper's Table 1 as printed (wn = 1 rad/s).
pub const TABLE1: [Table1Row; 9] = [
    Table1Row {
        eps: 0.01,
        amplitude: 1.0,
        printed: 1.0037,
    },
    Table1Row {
        eps: 0.01,
        amplitude: 2.0,
        printed: 1.0149,
    },
    Table1Row {
        eps: 0.01,
        amplitude: 3.0,
        printed: 1.0333,
    },
    Table1Row {
        eps: 0.05,
        amplitude: 1.0,
        printed: 1.0186,
    },
    Table1Row {
        eps: 0.05,
        amplitude: 2.0,
        printed: 1.0728,
    },
    Table1Row {
        eps: 0.05,
        amplitude: 3.0,
        printed: 1.1580,
    },
    Table1Row {
        eps: 0.1,
        amplitude: 1.0,
        printed: 1.0369,
    },
    Table1Row {
        eps: 0.1,
        amplitude: 2.0,
        printed: 1.1414,
    },
    Table1Row {
        eps: 0.1,
        amplitude: 3.0,
        printed: 1.2984,
    },
];

/// Linear natural frequency of Table 1 [rad/s].
pub const TABLE1_WN: f64 = 1.0;

/// NLvib's Duffing example (Krack & Gross, Harmonic Balance for Nonlinear Vibration Problems,
/// 2019; NLvib `EXAMPLES/01_Duffing`): mu q'' + zeta q' + kappa q + gamma q³ = P cos(Om t) with
/// mu = 1, **zeta = 0.05 a damping coefficient** (NLvib's `zeta` multiplies q' directly),
/// kappa = 1, gamma = 0.1, P = 0.18, Om from 0.5 to 1.6 rad/s ([`NLVIB_OMEGA_RANGE`]).
/// In this library's form x'' + 2 zeta wn x' + wn² x + eps x³ = f cos(W t): wn = 1 rad/s,
/// eps = 0.1, f = 0.18 m/s² and damping ratio zeta = 0.05 / (2 wn) = 0.025. The forcing
/// frequency field is set to 1 rad/s (the curve runs over a range).
pub fn nlvib_duffing() -> Duffing {
    Duffing::new(DuffingParams::forced(1.0, 0.1, 0.18, 1.0).with_zeta(0.025))
        .expect("valid canonical parameters")
}

/// NLvib's frequency range of the Duffing example, [0.5, 1.6] rad/s.
pub const NLVIB_OMEGA_RANGE: (f64, f64) = (0.5, 1.6);

/// Damping ratio added to the paper's (undamped) forced case for its frequency-response curve:
/// zeta = 0.05 (a choice; the paper has none).
pub const PAPER_FRC_ZETA: f64 = 0.05;

/// The paper's forced case with the damping ratio [`PAPER_FRC_ZETA`]: wn = 1 rad/s, eps = 0.5,
/// f = 1 m/s², W = 2 rad/s.
pub fn paper_forced_damped() -> Duffing {
    Duffing::new(DuffingParams::forced(1.0, 0.5, 1.0, 2.0).with_zeta(PAPER_FRC_ZETA))
        .expect("valid canonical parameters")
}

/// Frequency range of the paper's damped forced case's curve, [0.5, 3.5] rad/s (past the peak
/// near 2.7 rad/s).
pub const PAPER_FRC_OMEGA_RANGE: (f64, f64) = (0.5, 3.5);
/// The shipped MIT/NREL 5-MW TLP case (`cases/mit-nrel-5mw-tlp.toml`, compiled in), with its
/// `[hydro]` column and `[sea]` state.
pub fn mit_nrel_case() -> crate::case::Case {
    crate::case::Case::from_toml_with_origin(
        include_str!("../../../cases/mit-nrel-5mw-tlp.toml"),
        "cases/mit-nrel-5mw-tlp.toml",
    )
    .expect("the shipped case is valid")
}
