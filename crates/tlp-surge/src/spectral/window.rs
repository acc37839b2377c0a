//! Data windows and their coherent gain.

use super::SpectralError;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// A data window applied to the record before the DFT.
///
/// Amplitudes are corrected by the window's coherent gain (the mean of its coefficients), so a
/// sinusoid exactly on a bin reads its true amplitude with either window.
///
/// ```
/// use tlp_surge::spectral::Window;
/// assert_eq!(Window::Hann.coherent_gain(), 0.5);
/// assert_eq!("hann".parse::<Window>().unwrap(), Window::Hann);
/// assert_eq!(serde_json::to_string(&Window::Rectangular).unwrap(), "\"rectangular\"");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum Window {
    /// No window (all coefficients 1): the finest main lobe (bins are independent for on-bin
    /// tones) but the slowest leakage decay, 1/k in bins away from an off-bin tone.
    #[default]
    Rectangular,
    /// Periodic ("DFT-even") Hann window `w_n = 0.5 - 0.5 cos(2 pi n / N)`, n = 0..N-1: main lobe
    /// four bins wide, leakage decaying as 1/k^3, coherent gain exactly 0.5 for N >= 2.
    Hann,
}

impl Window {
    /// Coherent gain: the mean of the window coefficients (1 for rectangular, 1/2 for the
    /// periodic Hann window of any length N >= 2, since the cosine sums to zero over a period).
    pub fn coherent_gain(self) -> f64 {
        match self {
            Window::Rectangular => 1.0,
            Window::Hann => 0.5,
        }
    }

    /// The `n` window coefficients w_0..w_{n-1}.
    ///
    /// ```
    /// use tlp_surge::spectral::Window;
    /// let w = Window::Hann.coefficients(4);
    /// assert!(w[0].abs() < 1e-15 && (w[1] - 0.5).abs() < 1e-15 && (w[2] - 1.0).abs() < 1e-15);
    /// ```
    pub fn coefficients(self, n: usize) -> Vec<f64> {
        match self {
            Window::Rectangular => vec![1.0; n],
            Window::Hann => {
                let step = std::f64::consts::TAU / n as f64;
                (0..n)
                    .map(|k| 0.5 - 0.5 * (step * k as f64).cos())
                    .collect()
            }
        }
    }

    /// The lowercase name used by serde and [`FromStr`].
    pub fn name(self) -> &'static str {
        match self {
            Window::Rectangular => "rectangular",
            Window::Hann => "hann",
        }
    }
}

impl fmt::Display for Window {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.name())
    }
}

impl FromStr for Window {
    type Err = SpectralError;

    /// Parses `rectangular` or `hann` (case-insensitive).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim().to_ascii_lowercase().as_str() {
            "rectangular" => Ok(Window::Rectangular),
            "hann" => Ok(Window::Hann),
            _ => Err(SpectralError::UnknownName {
                what: "window",
                given: s.to_string(),
                expected: "'rectangular' or 'hann'",
            }),
        }
    }
}
