//! How much memory an analysis keeps, estimated before it runs, so that a run too large for the
//! machine can be refused up front instead of failing an allocation after minutes.
//!
//! An [`Analysis`](super::Analysis) keeps one [`Trajectory`](crate::solve::Trajectory) per
//! method: t, x, v and a, 32 bytes per output sample. The spectra of a record work on
//! full-length buffers (window, FFT input and output, amplitudes), reused from one spectrum to
//! the next; their size depends on the FFT length: measured peak 39 bytes per sample for
//! 1,000,000 samples (a smooth length, mixed radix) and 214 bytes per sample for 1,000,001
//! (a large prime factor: Bluestein's algorithm, with an inner FFT of the next power of two
//! of twice the length). The estimate takes the larger.
//!
//! ```
//! use tlp_surge::report::memory::AnalysisMemory;
//! use tlp_surge::solve::OutputGrid;
//! let grid = OutputGrid::new(1e4, 0.01).unwrap(); // 1,000,001 samples
//! let m = AnalysisMemory::new(&grid, 8);
//! assert_eq!(m.samples, 1_000_001);
//! assert_eq!(m.bytes(), 1_000_001 * (8 * 32 + 224));
//! assert!(m.to_string().starts_with("8 methods x 1000001 samples: about 480 MB"));
//! ```

use crate::solve::OutputGrid;
use serde::Serialize;
use std::fmt;

/// Bytes kept per output sample and method: t, x, v, a as f64.
pub const TRAJECTORY_BYTES_PER_SAMPLE: u64 = 32;

/// Working memory of the spectra per output sample, an upper bound over FFT lengths (measured
/// 214 bytes for a Bluestein length, 39 for a smooth one; see the module doc).
pub const SPECTRUM_BYTES_PER_SAMPLE: u64 = 224;

/// The memory an analysis of `methods` methods on a grid will need.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct AnalysisMemory {
    /// Output samples per method.
    pub samples: u64,
    /// Methods whose trajectories are kept at the same time.
    pub methods: u64,
}

impl AnalysisMemory {
    /// The estimate for `methods` methods kept on `grid`.
    pub fn new(grid: &OutputGrid, methods: usize) -> Self {
        Self {
            samples: grid.len() as u64,
            methods: methods as u64,
        }
    }

    /// Estimated peak bytes: `samples * (32 * methods + 224)`.
    pub fn bytes(&self) -> u64 {
        self.samples
            .saturating_mul(TRAJECTORY_BYTES_PER_SAMPLE * self.methods + SPECTRUM_BYTES_PER_SAMPLE)
    }
}

impl fmt::Display for AnalysisMemory {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} method{} x {} samples: about {} ({} B per sample per method kept + {} B per \
             sample for the spectra)",
            self.methods,
            if self.methods == 1 { "" } else { "s" },
            self.samples,
            human_bytes(self.bytes()),
            TRAJECTORY_BYTES_PER_SAMPLE,
            SPECTRUM_BYTES_PER_SAMPLE
        )
    }
}

/// A byte count in kB, MB, GB or TB (powers of 1000), three significant digits.
///
/// ```
/// use tlp_surge::report::memory::human_bytes;
/// assert_eq!(human_bytes(480_000_480), "480 MB");
/// assert_eq!(human_bytes(12_300_000_000), "12.3 GB");
/// assert_eq!(human_bytes(512), "512 B");
/// ```
pub fn human_bytes(bytes: u64) -> String {
    let b = bytes as f64;
    let (value, unit) = [(1e12, "TB"), (1e9, "GB"), (1e6, "MB"), (1e3, "kB")]
        .into_iter()
        .find(|(scale, _)| b >= *scale)
        .map_or((b, "B"), |(scale, unit)| (b / scale, unit));
    let digits = if value >= 100.0 {
        0
    } else if value >= 10.0 {
        1
    } else {
        2
    };
    if unit == "B" {
        format!("{bytes} B")
    } else {
        format!("{value:.digits$} {unit}")
    }
}
