//! How much memory an analysis keeps, estimated before it runs, so that a run too large for the
//! machine can be refused up front instead of failing an allocation after minutes.
//!
//! An [`Analysis`](super::Analysis) keeps one [`Trajectory`](crate::solve::Trajectory) per
//! method: t, x, v and a, 32 bytes per output sample. The spectra of a record reuse two FFT
//! buffers of 8 bytes per sample each (whatever the prime factors of the length: see
//! [`crate::spectral`], "Which samples the FFT uses") and one spectrum at a time (4 bytes per
//! sample for the accurate procedure's amplitudes, 8 for a [`Spectrum`](crate::spectral::Spectrum)
//! with its frequencies): [`SPECTRUM_BYTES_PER_SAMPLE`] = 24 in all (20 for the accurate
//! procedure), once, not per method.
//! The CLI streams its CSV files and frees each trajectory column once written and
//! transformed, so writing an output folder needs no more than the analysis. On top comes the
//! process itself, [`PROCESS_BYTES`].
//!
//! Measured peak resident memory of whole `tlp-surge free` processes
//! (`bench/memory-per-sample.sh`, with and without `--out`): 58 MB for one method and 283 MB
//! for eight at 1,000,000 samples, the same at 1,000,001 (58 and 35 bytes per sample per
//! method kept); the estimate says 64 and 288 MB. `tests/memory.rs` asserts the heap peak of
//! the library path with a counting allocator.
//!
//! ```
//! use tlp_surge::report::memory::AnalysisMemory;
//! use tlp_surge::solve::OutputGrid;
//! let grid = OutputGrid::new(1e4, 0.01).unwrap(); // 1,000,001 samples
//! let m = AnalysisMemory::new(&grid, 8);
//! assert_eq!(m.samples, 1_000_001);
//! assert_eq!(m.bytes(), 1_000_001 * (8 * 32 + 24) + 8_000_000);
//! assert!(m.to_string().starts_with("8 methods x 1000001 samples: about 288 MB"));
//! ```

use crate::solve::OutputGrid;
use serde::Serialize;
use std::fmt;

/// Bytes kept per output sample and method: t, x, v, a as f64.
pub const TRAJECTORY_BYTES_PER_SAMPLE: u64 = 32;

/// Working memory of the spectra per output sample, once per analysis: two FFT buffers (16
/// bytes) and one spectrum (8 bytes; see the module doc).
pub const SPECTRUM_BYTES_PER_SAMPLE: u64 = 24;

/// The process without its records (code, stack, allocator, plans): measured 6.1 to 6.5 MB of
/// resident memory for short `tlp-surge free` runs, rounded up.
pub const PROCESS_BYTES: u64 = 8_000_000;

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

    /// Estimated peak bytes: `samples * (32 * methods + 24) + 8 MB`.
    pub fn bytes(&self) -> u64 {
        self.samples
            .saturating_mul(TRAJECTORY_BYTES_PER_SAMPLE * self.methods + SPECTRUM_BYTES_PER_SAMPLE)
            .saturating_add(PROCESS_BYTES)
    }
}

impl fmt::Display for AnalysisMemory {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} method{} x {} samples: about {} ({} B per sample per method kept + {} B per \
             sample for the spectra + {} for the process)",
            self.methods,
            if self.methods == 1 { "" } else { "s" },
            self.samples,
            human_bytes(self.bytes()),
            TRAJECTORY_BYTES_PER_SAMPLE,
            SPECTRUM_BYTES_PER_SAMPLE,
            human_bytes(PROCESS_BYTES)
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
