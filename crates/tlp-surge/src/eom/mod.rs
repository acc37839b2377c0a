//! The equation of motion of TLP surge.
//!
//! ```text
//! x'' + 2 zeta wn x' + g(x) = f cos(W t),        g(x) = wn^2 x + eps x^3 (the paper's cubic)
//! ```
//!
//! The problem (this module) knows nothing of the methods that solve it. An integrator sees only
//! [`EquationOfMotion`]; the restoring force sits behind [`RestoringForce`], so the exact
//! geometric or set-down tendon force of [`crate::model`] plugs into every integrator unchanged.
//!
//! # Symbols
//!
//! | paper | code | unit | meaning |
//! |---|---|---|---|
//! | x | `x` | m | surge displacement |
//! | ẋ, ẍ | `v`, `a` | m/s, m/s² | surge velocity, acceleration |
//! | ωn | [`Duffing::wn`] | rad/s | linear natural frequency, ωn² = k1 / Mst |
//! | ε | [`Duffing::eps`] | 1/(m² s²) | cubic coefficient per unit mass, ε = k3 / Mst |
//! | ζ | [`Duffing::zeta`] | – | damping ratio, c = 2 ζ ωn Mst (not in the paper: c = 0 there) |
//! | f | [`Duffing::force`] | m/s² | forcing amplitude per unit mass, f = F / Mst |
//! | Ω | [`Duffing::omega`] | rad/s | forcing (wave) frequency |
//! | A | `amplitude` | m | initial displacement of free vibration, x(0) = A, ẋ(0) = 0 |
//! | k1, k3 | [`crate::model`] | N/m, N/m³ | linear and cubic stiffness, eq (3e) |
//! | Mst | [`crate::model`] | kg | structural (plus added) mass |
//!
//! Frequencies are angular (rad/s) throughout; Hz appears only where a name says so.

mod restoring;
mod surge;

pub use restoring::{Cubic, RestoringForce};
pub use surge::{Duffing, DuffingParams, State, SurgeEquation};

/// A second-order scalar equation of motion x'' = a(t, x, v), as seen by the integrators.
pub trait EquationOfMotion: Send + Sync {
    /// Acceleration x'' [m/s²] at time `t` [s], displacement `x` [m] and velocity `v` [m/s].
    fn acceleration(&self, t: f64, x: f64, v: f64) -> f64;

    /// True when the acceleration does not depend on the velocity (no damping), which the
    /// symplectic integrator requires.
    fn is_velocity_independent(&self) -> bool;

    /// Mechanical energy per unit mass, v²/2 + V(x) [m²/s²], when the system defines one.
    fn energy(&self, x: f64, v: f64) -> Option<f64> {
        let _ = (x, v);
        None
    }
}
