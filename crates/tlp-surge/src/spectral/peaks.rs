//! Peaks of an amplitude spectrum: local maxima, side-lobe screening, Hann interpolation.

use super::Spectrum;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A spectral peak: a sinusoid of angular `frequency` [rad/s] and `amplitude` [unit of the
/// series: m, m/s or m/s²].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Peak {
    /// Angular frequency [rad/s].
    pub frequency: f64,
    /// Amplitude of the sinusoid (one-sided, i.e. A of `A cos(frequency t + phi)`).
    pub amplitude: f64,
}

/// Bins k >= 1 that are local maxima (`a[k] > a[k-1]` and `a[k] >= a[k+1]`, the last bin needing
/// only the left test), largest amplitude first (ties: lower bin first).
pub(crate) fn local_maxima(amplitude: &[f64]) -> Vec<usize> {
    let n = amplitude.len();
    let mut bins: Vec<usize> = (1..n)
        .filter(|&k| {
            amplitude[k] > amplitude[k - 1] && (k + 1 == n || amplitude[k] >= amplitude[k + 1])
        })
        .collect();
    bins.sort_by(|&i, &j| amplitude[j].total_cmp(&amplitude[i]).then(i.cmp(&j)));
    bins
}

/// The `max_peaks` largest local maxima of `spectrum`, DC (bin 0) excluded, largest first, at
/// bin frequency and bin amplitude (no interpolation, no threshold). This is how a peak is read
/// off a plotted FFT, as in Figs 6-12 of Tabeshpour & Shoghi (2014); its frequency is a multiple
/// of `spectrum.resolution`.
///
/// ```
/// use tlp_surge::spectral::{find_peaks, Spectrum, Window};
/// let s = Spectrum {
///     omega: vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5],
///     amplitude: vec![0.5, 1.0, 0.2, 0.6, 0.1, 0.3],
///     resolution: 0.1,
///     window: Window::Rectangular,
/// };
/// let p = find_peaks(&s, 10);
/// assert_eq!(p.len(), 3);
/// assert_eq!((p[0].frequency, p[0].amplitude), (0.1, 1.0));
/// assert_eq!((p[1].frequency, p[2].frequency), (0.3, 0.5));
/// ```
pub fn find_peaks(spectrum: &Spectrum, max_peaks: usize) -> Vec<Peak> {
    local_maxima(&spectrum.amplitude)
        .into_iter()
        .take(max_peaks)
        .map(|k| Peak {
            frequency: spectrum.omega[k],
            amplitude: spectrum.amplitude[k],
        })
        .collect()
}

/// Local maxima screened for the accurate procedure: at least `min_relative` times the
/// largest and `above_median` times `median` (the median bin, a noise-floor estimate), and at
/// least `min_separation` bins from every larger accepted peak (so the skirts and side lobes of
/// a strong peak are not taken for tones), at most `max_count`, largest first. Only the maxima
/// above the floor are collected (the largest is found in a first pass), so a noisy spectrum
/// costs no list of all its maxima.
pub(crate) fn screened_maxima(
    amplitude: &[f64],
    median: f64,
    min_relative: f64,
    above_median: f64,
    min_separation: usize,
    max_count: usize,
) -> Vec<usize> {
    let n = amplitude.len();
    let is_max = |k: usize| {
        amplitude[k] > amplitude[k - 1] && (k + 1 == n || amplitude[k] >= amplitude[k + 1])
    };
    let Some(largest) = (1..n)
        .filter(|&k| is_max(k))
        .map(|k| amplitude[k])
        .max_by(f64::total_cmp)
    else {
        return Vec::new();
    };
    let floor = (min_relative * largest).max(above_median * median);
    let mut maxima: Vec<usize> = (1..n)
        .filter(|&k| amplitude[k] >= floor && is_max(k))
        .collect();
    maxima.sort_by(|&i, &j| amplitude[j].total_cmp(&amplitude[i]).then(i.cmp(&j)));
    let mut accepted: Vec<usize> = Vec::new();
    for k in maxima {
        if accepted.len() == max_count {
            break;
        }
        if accepted.iter().all(|&j| j.abs_diff(k) >= min_separation) {
            accepted.push(k);
        }
    }
    accepted
}

/// Amplitude response of the Hann window at a tone offset `d` bins from a bin centre, relative
/// to the centre: `sinc(d) / (1 - d^2)` (continuous-time limit, large N).
fn hann_response(d: f64) -> f64 {
    if d.abs() < 1e-12 {
        return 1.0;
    }
    let x = PI * d;
    x.sin() / x / (1.0 - d * d)
}

/// Interpolated peak near bin `k` of a Hann-windowed amplitude spectrum `a` with bins
/// `resolution` rad/s apart.
///
/// With the larger neighbour at k+1 (or k-1) and `r = a[k±1] / a[k]`, the Hann response
/// `sinc(d)/(1-d^2)` gives `r = (1 + d) / (2 - d)`, hence the offset `d = ±(2r - 1)/(r + 1)` bins
/// (clamped to ±1/2) and amplitude `a[k] / (sinc(d)/(1-d^2))`. Exact for one tone in the
/// large-N limit; leakage from other tones and the negative-frequency image makes it a starting
/// value, which the least-squares fit then refines.
pub(crate) fn hann_interpolate(a: &[f64], resolution: f64, k: usize) -> Peak {
    let centre = a[k];
    let left = if k > 0 { a[k - 1] } else { 0.0 };
    let right = a.get(k + 1).copied().unwrap_or(0.0);
    let d = if centre > 0.0 {
        let (r, sign) = if right >= left {
            (right / centre, 1.0)
        } else {
            (left / centre, -1.0)
        };
        (sign * (2.0 * r - 1.0) / (r + 1.0)).clamp(-0.5, 0.5)
    } else {
        0.0
    };
    Peak {
        frequency: (k as f64 + d) * resolution,
        amplitude: centre / hann_response(d),
    }
}
