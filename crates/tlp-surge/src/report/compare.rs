//! Paper-style comparison tables: each method's dominant peaks of x, v and a, and the percent
//! difference of each against a reference method.
//!
//! The dominant (largest) peaks are compared with each other whatever their frequencies; for every
//! lesser peak of the reference, the method's peak nearest in frequency, within
//! `match_tolerance` rad/s, is compared with it. The paper's
//! forced case is compared this way at the perturbed frequency and at the excitation frequency.
//! Percent difference = 100 (method − reference) / reference, so "2.6 % less than numerical" is
//! −2.6.

use super::analysis::{Analysis, Solver};
use crate::spectral::Peak;
use serde::Serialize;

/// The quantity a spectrum was taken of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    /// Displacement x [m].
    Displacement,
    /// Velocity v [m/s].
    Velocity,
    /// Acceleration a [m/s²].
    Acceleration,
}

impl Quantity {
    /// All three.
    pub const ALL: [Quantity; 3] = [
        Quantity::Displacement,
        Quantity::Velocity,
        Quantity::Acceleration,
    ];
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Displacement => "displacement",
            Quantity::Velocity => "velocity",
            Quantity::Acceleration => "acceleration",
        }
    }
    /// Unit of the amplitude.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Displacement => "m",
            Quantity::Velocity => "m/s",
            Quantity::Acceleration => "m/s^2",
        }
    }
}

/// One line of a comparison table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparisonRow {
    /// The method compared.
    pub method: Solver,
    /// The reference method.
    pub reference: Solver,
    /// Which spectrum.
    pub quantity: Quantity,
    /// Rank of the reference peak (0: the largest).
    pub rank: usize,
    /// The reference peak.
    pub reference_peak: Peak,
    /// The method's matching peak (None when it has none within the tolerance; the key is then
    /// left out of JSON, never `null`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak: Option<Peak>,
    /// 100 (f − f_ref) / f_ref.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_diff_percent: Option<f64>,
    /// 100 (A − A_ref) / A_ref.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub amplitude_diff_percent: Option<f64>,
}

fn peaks_of(analysis: &Analysis, solver: Solver, q: Quantity) -> Option<&[Peak]> {
    let m = analysis.method(solver)?;
    Some(match q {
        Quantity::Displacement => &m.peaks.displacement,
        Quantity::Velocity => &m.peaks.velocity,
        Quantity::Acceleration => &m.peaks.acceleration,
    })
}

/// Compares every method of `analysis` against `reference` for the reference's `ranks` largest
/// peaks of each quantity; peaks match when within `match_tolerance` [rad/s].
///
/// Returns an empty table when the reference did not run.
pub fn compare_peaks(
    analysis: &Analysis,
    reference: Solver,
    ranks: usize,
    match_tolerance: f64,
) -> Vec<ComparisonRow> {
    let mut rows = Vec::new();
    for q in Quantity::ALL {
        let Some(refs) = peaks_of(analysis, reference, q) else {
            return rows;
        };
        for (rank, rp) in refs.iter().take(ranks).enumerate() {
            for m in &analysis.methods {
                if m.solver == reference {
                    continue;
                }
                let candidates = peaks_of(analysis, m.solver, q).unwrap_or(&[]);
                // The dominant peaks are compared whatever their frequencies (as the paper compares
                // the linear solution's wn with the perturbed frequency); lesser ones by matching.
                let peak = candidates
                    .iter()
                    .filter(|p| rank == 0 || (p.frequency - rp.frequency).abs() <= match_tolerance)
                    .min_by(|a, b| {
                        if rank == 0 {
                            return b.amplitude.total_cmp(&a.amplitude);
                        }
                        (a.frequency - rp.frequency)
                            .abs()
                            .total_cmp(&(b.frequency - rp.frequency).abs())
                    })
                    .copied();
                let pct = |v: f64, r: f64| 100.0 * (v - r) / r;
                rows.push(ComparisonRow {
                    method: m.solver,
                    reference,
                    quantity: q,
                    rank,
                    reference_peak: *rp,
                    peak,
                    frequency_diff_percent: peak.map(|p| pct(p.frequency, rp.frequency)),
                    amplitude_diff_percent: peak.map(|p| pct(p.amplitude, rp.amplitude)),
                });
            }
        }
    }
    rows
}
