//! Linear (Airy) wave kinematics in finite depth.
//!
//! For a component η = a cos θ, θ = ω t − k x + φ, in water of depth h (z up from the mean
//! surface, −h ≤ z ≤ 0):
//!
//! - dispersion ω² = g k tanh(k h), solved for k by Newton's method to rounding
//!   ([`Airy::wavenumber`]);
//! - horizontal velocity u = a ω C(z) cos θ and acceleration ∂u/∂t = −a ω² C(z) sin θ with
//!   C(z) = cosh k(z+h) / sinh kh ([`Airy::velocity_factor`]);
//! - the depth integral ∫_{−d}^0 C dz = [1 − sinh k(h−d) / sinh kh] / k
//!   ([`Airy::depth_integral`]).
//!
//! Both are evaluated in forms that cannot overflow: C(z) = e^{kz} (1 + e^{−2k(z+h)}) /
//! (1 − e^{−2kh}) and ∫ C dz = (1 − e^{−kd})(1 + e^{−k(2h−d)}) / (k (1 − e^{−2kh})), with
//! `expm1` for the differences, whereas cosh and sinh of kh overflow a double above kh ≈ 710
//! (sinh 2kh above kh ≈ 355).

use super::SeaError;
use crate::validate::{positive, InvalidParameter};
use serde::Serialize;

/// Linear wave theory in water of constant depth.
///
/// ```
/// use tlp_surge::sea::Airy;
/// let airy = Airy::new(200.0, 9.81)?;
/// let k = airy.wavenumber(0.6283)?;
/// assert!((0.6283f64.powi(2) - 9.81 * k * (k * 200.0).tanh()).abs() < 1e-14);
/// # Ok::<(), tlp_surge::sea::SeaError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Airy {
    depth: f64,
    g: f64,
}

impl Airy {
    /// Water depth h [m] and gravity g [m/s²].
    ///
    /// # Errors
    /// [`SeaError::Invalid`] naming `water_depth_m` (in (0, 1e5] m: the deepest ocean is
    /// 11 km) or `gravity_m_s2` (in [0.01, 100] m/s²). Beyond them ω² h / g overflows in
    /// [`Airy::wavenumber`]: `water_depth_m = 1e308` made `rao` fail with the false
    /// "invalid omega = 1.66: must be a finite number > 0 rad/s".
    pub fn new(depth_m: f64, gravity_m_s2: f64) -> Result<Self, SeaError> {
        positive("water_depth_m", depth_m, "a finite number > 0 m")?;
        positive("gravity_m_s2", gravity_m_s2, "a finite number > 0 m/s²")?;
        if depth_m > 1e5 {
            return Err(InvalidParameter::new(
                "water_depth_m",
                depth_m,
                "a water depth in (0, 1e5] m (the deepest ocean is 11 km)",
            )
            .into());
        }
        if !(0.01..=100.0).contains(&gravity_m_s2) {
            return Err(InvalidParameter::new(
                "gravity_m_s2",
                gravity_m_s2,
                "a gravity in [0.01, 100] m/s² (9.81 on Earth)",
            )
            .into());
        }
        Ok(Self {
            depth: depth_m,
            g: gravity_m_s2,
        })
    }
    /// Water depth h [m].
    pub fn depth(&self) -> f64 {
        self.depth
    }
    /// Gravity g [m/s²].
    pub fn gravity(&self) -> f64 {
        self.g
    }

    /// Wavenumber k [rad/m] of frequency `omega` [rad/s]: the root of ω² = g k tanh kh.
    ///
    /// Newton's method on y tanh y = ω² h / g (y = kh) from Eckart's approximation; the
    /// iteration stops when the step is below 2 ulp.
    ///
    /// # Errors
    /// [`SeaError::Invalid`] naming `omega` when not finite and > 0.
    pub fn wavenumber(&self, omega: f64) -> Result<f64, SeaError> {
        positive("omega", omega, "a finite number > 0 rad/s")?;
        let a = omega * omega * self.depth / self.g;
        if !a.is_finite() {
            return Err(InvalidParameter::new(
                "omega",
                omega,
                "a frequency whose deep-water wavenumber is finite",
            )
            .into());
        }
        let mut y = if a > 20.0 { a } else { a / a.tanh().sqrt() };
        for _ in 0..60 {
            let t = y.tanh();
            let f = y * t - a;
            let d = t + y * (1.0 - t * t);
            let dy = f / d;
            y -= dy;
            if dy.abs() <= 2.0 * f64::EPSILON * y {
                break;
            }
        }
        Ok(y / self.depth)
    }

    /// C(z) = cosh k(z+h) / sinh kh for wavenumber `k` [rad/m] at `z` [m] (−h ≤ z ≤ 0).
    pub fn velocity_factor(&self, k: f64, z: f64) -> f64 {
        let h = self.depth;
        (k * z).exp() * (1.0 + (-2.0 * k * (z + h)).exp()) / -(-2.0 * k * h).exp_m1()
    }

    /// ∫_{−d}^0 C(z) dz [m] for wavenumber `k` [rad/m] and draft `d` [m] (0 < d ≤ h).
    pub fn depth_integral(&self, k: f64, d: f64) -> f64 {
        let h = self.depth;
        -(-k * d).exp_m1() * (1.0 + (-k * (2.0 * h - d)).exp()) / (k * -(-2.0 * k * h).exp_m1())
    }
}
