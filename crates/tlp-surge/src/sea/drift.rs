//! Slow drift: Newman's approximation of the difference-frequency force, in Standing's form.
//!
//! The second-order difference-frequency surge force of a record η = Σ A_k cos θ_k is
//! F(t) = Σ_j Σ_k A_j A_k T_jk cos(θ_j − θ_k) with the quadratic transfer function T_jk [N/m²].
//! Newman (1974) replaces T_jk by the mean drift coefficients on its diagonal, T(ω) = T_kk, from
//! a potential-flow code; Standing et al. (1987) write T_jk = s √|T_j| √|T_k| when T_j and T_k
//! have the same sign s (0 otherwise), so that
//!
//! F(t) = |Z⁺(t)|² − |Z⁻(t)|²,   Z^±(t) = Σ_k A_k √(T_k^±) e^{i θ_k},
//!
//! with T^+ = max(T, 0), T^- = max(−T, 0): two complex inverse FFTs, O(N log N), no sum-frequency
//! terms. Its time mean is Σ A_k² T_k, which is 2 Σ S(ω_k) T(ω_k) dω for deterministic
//! amplitudes. T(ω) is interpolated linearly in the table and taken as 0 outside it.

use super::synthesis::{Components, Grid};
use super::SeaError;
use crate::validate::InvalidParameter;
use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftPlanner};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Raw `[drift]` table: mean drift coefficients from a potential-flow code.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriftSpec {
    /// Frequencies ω [rad/s], strictly increasing, >= 0.
    pub omega_rad_s: Vec<f64>,
    /// Mean drift force per squared wave amplitude T(ω) [N/m²] at each frequency.
    pub coefficient_n_m2: Vec<f64>,
}

/// A validated mean drift coefficient table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DriftTable {
    omega: Vec<f64>,
    coef: Vec<f64>,
}

impl DriftTable {
    /// Validates the table.
    ///
    /// # Errors
    /// [`SeaError::DriftTable`] for lengths that differ or are below 2;
    /// [`SeaError::Invalid`] naming `omega_rad_s` (finite, >= 0, strictly increasing) or
    /// `coefficient_n_m2` (finite).
    pub fn new(spec: &DriftSpec) -> Result<Self, SeaError> {
        if spec.omega_rad_s.len() != spec.coefficient_n_m2.len() || spec.omega_rad_s.len() < 2 {
            return Err(SeaError::DriftTable {
                omegas: spec.omega_rad_s.len(),
                coefficients: spec.coefficient_n_m2.len(),
            });
        }
        super::synthesis::check_frequencies("omega_rad_s", &spec.omega_rad_s)?;
        if let Some(c) = spec.coefficient_n_m2.iter().find(|c| !c.is_finite()) {
            return Err(
                InvalidParameter::new("coefficient_n_m2", *c, "finite numbers N/m²").into(),
            );
        }
        Ok(Self {
            omega: spec.omega_rad_s.clone(),
            coef: spec.coefficient_n_m2.clone(),
        })
    }

    /// T(ω) [N/m²]: linear interpolation, 0 outside the table.
    pub fn at(&self, omega: f64) -> f64 {
        crate::numeric::interpolate::linear(&self.omega, &self.coef, omega)
    }

    /// Time-mean drift force Σ A_k² T(ω_k) [N] of a record.
    pub fn mean_force(&self, c: &Components) -> f64 {
        c.amplitudes()
            .iter()
            .enumerate()
            .map(|(i, a)| a * a * self.at(c.omega(i)))
            .sum()
    }
}

/// Evaluates the slow-drift force on a grid, plan and buffers reused.
pub struct DriftSynthesizer {
    grid: Grid,
    plan: Arc<dyn Fft<f64>>,
    plus: Vec<Complex64>,
    minus: Vec<Complex64>,
    scratch: Vec<Complex64>,
}

impl std::fmt::Debug for DriftSynthesizer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DriftSynthesizer")
            .field("grid", &self.grid)
            .finish()
    }
}

impl DriftSynthesizer {
    /// Plans the inverse FFT for `grid`.
    pub fn new(grid: Grid) -> Self {
        let plan = FftPlanner::<f64>::new().plan_fft_inverse(grid.len());
        let n = grid.len();
        let scratch = vec![Complex64::new(0.0, 0.0); plan.get_inplace_scratch_len()];
        Self {
            grid,
            plan,
            plus: vec![Complex64::new(0.0, 0.0); n],
            minus: vec![Complex64::new(0.0, 0.0); n],
            scratch,
        }
    }

    /// F(t_j) = |Z⁺|² − |Z⁻|² [N] into `out` (length N).
    ///
    /// # Panics
    /// If `out.len()` is not N or K ≥ N (programmer errors).
    pub fn force(&mut self, table: &DriftTable, c: &Components, out: &mut [f64]) {
        let n = self.grid.len();
        assert_eq!(out.len(), n, "output length must be the grid's N");
        assert!(c.len() < n, "more components than the grid holds");
        self.plus.fill(Complex64::new(0.0, 0.0));
        self.minus.fill(Complex64::new(0.0, 0.0));
        for i in 0..c.len() {
            let t = table.at(c.omega(i));
            let z = Complex64::from_polar(c.amplitudes()[i] * t.abs().sqrt(), c.phases()[i]);
            if t >= 0.0 {
                self.plus[i + 1] = z;
            } else {
                self.minus[i + 1] = z;
            }
        }
        self.plan
            .process_with_scratch(&mut self.plus, &mut self.scratch);
        self.plan
            .process_with_scratch(&mut self.minus, &mut self.scratch);
        for ((o, p), m) in out.iter_mut().zip(&self.plus).zip(&self.minus) {
            *o = p.norm_sqr() - m.norm_sqr();
        }
    }
}
