//! The FFT wrapper: one-sided amplitude spectra with cached plans and buffers.

use super::{SpectralError, Window};
use crate::error::positive;
use realfft::num_complex::Complex;
use realfft::{RealFftPlanner, RealToComplex};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::fmt;
use std::sync::Arc;

/// Fewest samples accepted by [`SpectrumAnalyzer::amplitude_spectrum`].
pub const MIN_SAMPLES: usize = 4;

/// A one-sided amplitude spectrum (not a PSD), frequency in rad/s.
///
/// For a record of N samples spaced dt, bin k (k = 0..=N/2, integer division) is at
/// `omega[k] = k * resolution`, `resolution = 2 pi / (N dt)` rad/s, and
/// `amplitude[k] = c_k |X_k| / (N G)`, where `X_k = sum_n w_n x_n exp(-i 2 pi k n / N)`, w the
/// window, G its coherent gain ([`Window::coherent_gain`]) and `c_k = 2` except `c_0 = 1` and, for
/// even N, `c_{N/2} = 1`. So `A cos(omega_k t + phi)` on an interior bin reads A, and a constant c
/// reads |c| at bin 0. Units: those of the series (m, m/s or m/s²).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spectrum {
    /// Bin frequencies [rad/s], `omega[k] = k * resolution`.
    pub omega: Vec<f64>,
    /// One-sided amplitude per bin [unit of the series], window-corrected by the coherent gain.
    pub amplitude: Vec<f64>,
    /// Bin spacing [rad/s]: `2 pi / (N dt)`, with N dt the DFT period (one dt more than the span
    /// from the first to the last sample).
    pub resolution: f64,
    /// The window that was applied.
    pub window: Window,
}

impl Spectrum {
    /// Number of bins (N/2 + 1 for N samples).
    pub fn len(&self) -> usize {
        self.amplitude.len()
    }

    /// True when the spectrum has no bins (never the case for a spectrum built here).
    pub fn is_empty(&self) -> bool {
        self.amplitude.is_empty()
    }
}

/// Plan and buffers for one record length.
struct Plan {
    fft: Arc<dyn RealToComplex<f64>>,
    input: Vec<f64>,
    output: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
    hann: Option<Vec<f64>>,
    /// The weights of the accurate procedure's least-squares fit (`fit::hann_weights`).
    fit_weights: Option<Vec<f64>>,
}

/// Computes amplitude spectra, caching one realfft plan, one Hann window and the FFT buffers per
/// record length ("plan once, reuse", as RustFFT's `FftPlanner`). The cache grows with each new
/// length and is kept for the analyser's life.
///
/// ```
/// use tlp_surge::spectral::{SpectrumAnalyzer, Window};
/// // 2 cos(w t) with w on bin 5 of a 64-sample record, dt = 0.1 s.
/// let (n, dt) = (64, 0.1);
/// let w = 5.0 * std::f64::consts::TAU / (n as f64 * dt);
/// let x: Vec<f64> = (0..n).map(|k| 2.0 * (w * k as f64 * dt).cos()).collect();
/// let mut analyzer = SpectrumAnalyzer::new();
/// let s = analyzer.amplitude_spectrum(&x, dt, Window::Hann).unwrap();
/// assert!((s.omega[5] - w).abs() < 1e-12);
/// assert!((s.amplitude[5] - 2.0).abs() < 1e-12);
/// ```
pub struct SpectrumAnalyzer {
    planner: RealFftPlanner<f64>,
    plans: HashMap<usize, Plan>,
}

impl Default for SpectrumAnalyzer {
    fn default() -> Self {
        Self::new()
    }
}

impl fmt::Debug for SpectrumAnalyzer {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut lengths: Vec<_> = self.plans.keys().copied().collect();
        lengths.sort_unstable();
        f.debug_struct("SpectrumAnalyzer")
            .field("cached_lengths", &lengths)
            .finish()
    }
}

/// Checks a series: at least [`MIN_SAMPLES`] samples, all finite.
pub(crate) fn check_series(name: &'static str, series: &[f64]) -> Result<(), SpectralError> {
    if series.len() < MIN_SAMPLES {
        return Err(SpectralError::TooShort {
            name,
            len: series.len(),
            min: MIN_SAMPLES,
        });
    }
    if let Some((index, &value)) = series.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(SpectralError::NonFinite { name, index, value });
    }
    Ok(())
}

impl SpectrumAnalyzer {
    /// An analyser with an empty plan cache.
    pub fn new() -> Self {
        Self {
            planner: RealFftPlanner::new(),
            plans: HashMap::new(),
        }
    }

    /// Record lengths for which a plan is cached, ascending.
    pub fn cached_lengths(&self) -> Vec<usize> {
        let mut lengths: Vec<_> = self.plans.keys().copied().collect();
        lengths.sort_unstable();
        lengths
    }

    /// One-sided amplitude spectrum of `series` sampled every `dt` seconds, with `window`
    /// (normalisation in [`Spectrum`] and the module doc).
    ///
    /// The mean is NOT removed: a constant offset c reads |c| at bin 0 and, with the Hann window,
    /// also |c| at bin 1 (the window's own spectrum). Subtract the mean first if that matters;
    /// [`Procedure::Accurate`](super::Procedure::Accurate) does so for its peak search.
    ///
    /// # Errors
    /// [`SpectralError::TooShort`] for fewer than [`MIN_SAMPLES`] samples,
    /// [`SpectralError::NonFinite`] naming the first NaN or infinite sample, and
    /// [`SpectralError::Invalid`] when `dt` is not a finite number > 0.
    pub fn amplitude_spectrum(
        &mut self,
        series: &[f64],
        dt: f64,
        window: Window,
    ) -> Result<Spectrum, SpectralError> {
        check_series("series", series)?;
        positive("dt", dt, "a finite number > 0 s")?;
        let n = series.len();
        let mut amplitude = vec![0.0; n / 2 + 1];
        self.transform(series, window, |k, z| amplitude[k] = z.norm())?;
        let gain = window.coherent_gain();
        let last = amplitude.len() - 1;
        for (k, a) in amplitude.iter_mut().enumerate() {
            let doubled = k != 0 && !(n % 2 == 0 && k == last);
            *a *= if doubled { 2.0 } else { 1.0 } / (n as f64 * gain);
        }
        let resolution = std::f64::consts::TAU / (n as f64 * dt);
        let omega = (0..amplitude.len())
            .map(|k| k as f64 * resolution)
            .collect();
        Ok(Spectrum {
            omega,
            amplitude,
            resolution,
            window,
        })
    }

    /// The least-squares weights for records of `n` samples, built on first use and cached
    /// with the plan for that length (the plan exists: a spectrum of that length was computed).
    /// Hand them back with [`SpectrumAnalyzer::return_fit_weights`].
    pub(crate) fn take_fit_weights(&mut self, n: usize) -> Vec<f64> {
        self.plans
            .get_mut(&n)
            .and_then(|plan| plan.fit_weights.take())
            .unwrap_or_else(|| super::fit::hann_weights(n))
    }

    /// Puts back weights taken by [`SpectrumAnalyzer::take_fit_weights`].
    pub(crate) fn return_fit_weights(&mut self, weights: Vec<f64>) {
        if let Some(plan) = self.plans.get_mut(&weights.len()) {
            plan.fit_weights = Some(weights);
        }
    }

    /// Windowed forward real DFT of `series` (already validated); calls `sink(k, X_k)` for
    /// k = 0..=N/2.
    fn transform(
        &mut self,
        series: &[f64],
        window: Window,
        mut sink: impl FnMut(usize, Complex<f64>),
    ) -> Result<(), SpectralError> {
        let n = series.len();
        let planner = &mut self.planner;
        let plan = self.plans.entry(n).or_insert_with(|| {
            let fft = planner.plan_fft_forward(n);
            Plan {
                input: fft.make_input_vec(),
                output: fft.make_output_vec(),
                scratch: fft.make_scratch_vec(),
                fft,
                hann: None,
                fit_weights: None,
            }
        });
        match window {
            Window::Rectangular => plan.input.copy_from_slice(series),
            Window::Hann => {
                let w = plan
                    .hann
                    .get_or_insert_with(|| Window::Hann.coefficients(n));
                for ((dst, &x), &wk) in plan.input.iter_mut().zip(series).zip(w.iter()) {
                    *dst = x * wk;
                }
            }
        }
        plan.fft
            .process_with_scratch(&mut plan.input, &mut plan.output, &mut plan.scratch)
            .map_err(|e| SpectralError::Fft {
                message: e.to_string(),
            })?;
        for (k, &z) in plan.output.iter().enumerate() {
            sink(k, z);
        }
        Ok(())
    }
}
