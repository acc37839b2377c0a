//! Peak heap bytes per output sample of the library's analysis path (issue 7, section 4),
//! counted by a global allocator of this test binary alone (heap counting, not timing).
//!
//! The bound asserted is the one `report::memory` documents and the CLI's up-front refusal
//! uses: `32 * methods + 24` bytes per output sample (the trajectories, two FFT buffers and one
//! spectrum), for a smooth FFT length and for one whose half is prime (where a plan of the
//! whole length, Bluestein's algorithm, took about 210 bytes per sample).
#![allow(missing_docs)]

use peak_alloc::PeakAlloc;
use tlp_surge::report::memory::{SPECTRUM_BYTES_PER_SAMPLE, TRAJECTORY_BYTES_PER_SAMPLE};
use tlp_surge::report::{run_analysis, AnalysisConfig, Solver};
use tlp_surge::solve::OutputGrid;
use tlp_surge::spectral::{fft_length, Procedure, SpectrumAnalyzer};

#[global_allocator]
static HEAP: PeakAlloc = PeakAlloc;

/// Peak heap bytes above the level at the call, per output sample, of an analysis of the
/// paper's free case by `solvers` on `samples` samples 0.01 s apart (the result is kept to the
/// end, as the CLI keeps it).
fn peak_per_sample(samples: usize, solvers: &[Solver], procedure: Procedure) -> f64 {
    let grid = OutputGrid::new((samples - 1) as f64 * 0.01, 0.01).unwrap();
    assert_eq!(grid.len(), samples);
    let mut config = AnalysisConfig::new(grid);
    config.solvers = solvers.to_vec();
    config.procedure = procedure;
    let base = HEAP.current_usage();
    HEAP.reset_peak_usage();
    let analysis = run_analysis(
        &tlp_surge::samples::paper_free(),
        tlp_surge::samples::paper_free_state(),
        None,
        &config,
    )
    .unwrap();
    let peak = HEAP.peak_usage() - base;
    assert_eq!(analysis.methods.len(), solvers.len());
    // The fundamental is found: the analysis did its work.
    let p = analysis.methods[0].peaks.displacement[0];
    assert!((p.frequency - 1.1708).abs() < 0.01, "{p:?}");
    peak as f64 / samples as f64
}

/// All measurements in one test: the allocator's counters are global to the binary, so
/// nothing else may run at the same time.
#[test]
fn analysis_peak_heap_per_sample_is_within_the_documented_bound() {
    let bound =
        |methods: u64| (TRAJECTORY_BYTES_PER_SAMPLE * methods + SPECTRUM_BYTES_PER_SAMPLE) as f64;
    // 200,001 samples: FFT over 200,000 = 2 x 400 x 250. 200,007: its half rounded down,
    // 100,003, is prime (a Bluestein length for a plan of the whole); 100,002 = 42 x 2381 and
    // 100,001 = 11 x 9091 are too unbalanced, so the FFT takes the first 200,000 too.
    for samples in [200_001_usize, 200_007] {
        let used = fft_length(samples);
        assert_eq!(used, 200_000);
        for procedure in [Procedure::Accurate, Procedure::Paper] {
            let one = peak_per_sample(samples, &[Solver::Rk4], procedure);
            eprintln!("{samples} samples, {procedure}, rk4: {one:.1} B/sample");
            // At least the trajectory itself (a sanity check of the counting).
            assert!(one >= 32.0, "{one}");
            assert!(
                one <= bound(1),
                "{samples}, {procedure}: {one} > {}",
                bound(1)
            );
            if procedure == Procedure::Accurate {
                // The accurate procedure keeps no frequency column: the FFT buffers and one
                // amplitude column, 20 bytes per sample (the plans and small vectors: < 1 B).
                assert!(one <= 32.0 + 16.0 + 4.0 + 1.0, "{samples}: {one}");
            }
        }
    }
    let all = Solver::ALL.to_vec();
    let eight = peak_per_sample(200_001, &all, Procedure::Accurate);
    eprintln!(
        "200001 samples, 8 methods: {:.1} B/sample per method",
        eight / 8.0
    );
    assert!(eight <= bound(8), "{eight} > {}", bound(8));

    // The spectra alone, beyond the record: two FFT buffers (16 B/sample) and the spectrum
    // returned (amplitudes and frequencies, 8 B/sample), for a length whose half, 100,007 =
    // 97 x 1031, is the product of two primes (DFTs of prime lengths 97 and 1031).
    let x: Vec<f64> = (0..200_014).map(|k| (0.0117 * k as f64).cos()).collect();
    assert_eq!(fft_length(x.len()), 200_014);
    let base = HEAP.current_usage();
    HEAP.reset_peak_usage();
    let mut analyzer = SpectrumAnalyzer::new();
    let s = analyzer
        .amplitude_spectrum(&x, 0.01, tlp_surge::spectral::Window::Hann)
        .unwrap();
    let per = (HEAP.peak_usage() - base) as f64 / x.len() as f64;
    eprintln!("amplitude_spectrum of 200014 samples: {per:.2} B/sample");
    assert_eq!(s.len(), 100_008);
    // Plus the plans of lengths 97 and 1031 (Bluestein: a few thousand numbers, O(sqrt N)).
    assert!(per <= 25.0, "{per}");
}
