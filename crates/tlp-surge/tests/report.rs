//! The report module against independent references: mpmath frequencies, the printed Table 1,
//! the method list of an analysis, damping refusals, and percent differences by hand.

use tlp_surge::eom::{Duffing, DuffingParams, State};
use tlp_surge::report::{
    compare_peaks, run_analysis, table1, AnalysisConfig, FrequencyComparison, Quantity, Solver,
};
use tlp_surge::samples::{paper_free, paper_free_state, TABLE1};
use tlp_surge::solve::OutputGrid;
use tlp_surge::spectral::Peak;

/// Exact frequencies of Table 1 (wn = 1 rad/s), in the order of `samples::TABLE1`, computed with
/// python3 + mpmath at 30 digits, independently of this crate:
/// `omega = pi*sqrt(wn^2 + eps*A^2) / (2*ellipk(m))`, `m = eps*A^2 / (2*(wn^2 + eps*A^2))`
/// (mpmath's `ellipk` takes the parameter m), eps and A given as decimal strings.
const MPMATH_EXACT: [(f64, f64, f64); 9] = [
    (0.01, 1.0, 1.003_741_836_177_742_3),
    (0.01, 2.0, 1.014_871_219_082_203_5),
    (0.01, 3.0, 1.033_112_839_640_870_8),
    (0.05, 1.0, 1.018_549_714_996_097_4),
    (0.05, 2.0, 1.072_000_173_909_430_3),
    (0.05, 3.0, 1.154_965_291_875_181_6),
    (0.1, 1.0, 1.036_716_907_074_633_6),
    (0.1, 2.0, 1.138_907_738_438_238_3),
    (0.1, 3.0, 1.289_810_530_168_513_7),
];

/// The paper's free case (wn = 1, eps = 0.5, A = 1), same mpmath formula: 1.1707814659600412.
const MPMATH_PAPER_FREE: f64 = 1.170_781_465_960_041_2;

#[test]
fn table1_exact_matches_mpmath() {
    let rows = table1().unwrap();
    assert_eq!(rows.len(), MPMATH_EXACT.len());
    for (row, &(eps, a, exact)) in rows.iter().zip(&MPMATH_EXACT) {
        assert!((row.eps - eps).abs() < 1e-15 && (row.amplitude - a).abs() < 1e-15);
        let rel = (row.exact - exact).abs() / exact;
        assert!(
            rel < 1e-14,
            "eps {eps}, A {a}: {} vs {exact} ({rel:e})",
            row.exact
        );
        // The relative errors are what they say they are.
        assert!((row.alpha_error - (row.alpha - row.exact) / row.exact).abs() < 1e-16);
        assert!((row.he_error - (row.he - row.exact) / row.exact).abs() < 1e-16);
        // He's frequency by hand.
        assert!((row.he - (1.0 + 0.75 * eps * a * a).sqrt()).abs() < 1e-15);
    }
}

#[test]
fn table1_alpha_equals_printed_to_4_decimals() {
    let rows = table1().unwrap();
    for (row, printed) in rows.iter().zip(&TABLE1) {
        assert!((row.printed - printed.printed).abs() < 1e-15);
        // Rounded to 4 decimals, alpha is the printed value: |alpha - printed| <= 0.5e-4.
        assert!(
            (row.alpha - row.printed).abs() <= 0.5e-4 + 1e-12,
            "eps {}, A {}: alpha {} printed {}",
            row.eps,
            row.amplitude,
            row.alpha,
            row.printed
        );
    }
}

#[test]
fn frequency_comparison_of_the_paper_free_case() {
    let c = FrequencyComparison::new(1.0, 0.5, 1.0).unwrap();
    assert!((c.exact - MPMATH_PAPER_FREE).abs() < 1e-14);
    assert!((c.he - 1.375_f64.sqrt()).abs() < 1e-15);
    assert!((c.lindstedt - 1.1875).abs() < 1e-15);
    // Eq (17) with the outer square root, by hand: (20 + 7 + 2 sqrt(64 + 52 + 12.25)) / 36.
    let alpha = ((20.0 + 7.0 + 2.0 * 128.25_f64.sqrt()) / 36.0).sqrt();
    assert!((c.hpm - alpha).abs() < 1e-15, "{} vs {alpha}", c.hpm);
    assert!((c.nonlinearity() - 0.5).abs() < 1e-15);
    let e = c.relative_errors();
    assert!((e.lindstedt - (1.1875 - c.exact) / c.exact).abs() < 1e-16);
}

fn free_analysis() -> tlp_surge::report::Analysis {
    let grid = OutputGrid::new(200.0, 0.05).unwrap();
    run_analysis(
        &paper_free(),
        paper_free_state(),
        None,
        &AnalysisConfig::new(grid),
    )
    .unwrap()
}

#[test]
fn run_analysis_free_case_runs_all_seven_methods_in_order() {
    let analysis = free_analysis();
    let solvers: Vec<Solver> = analysis.methods.iter().map(|m| m.solver).collect();
    assert_eq!(solvers, Solver::ALL.to_vec());
    for m in &analysis.methods {
        assert_eq!(m.trajectory.len(), 4001, "{}", m.solver);
        assert!(!m.peaks.displacement.is_empty(), "{}", m.solver);
        assert!(!m.peaks.velocity.is_empty(), "{}", m.solver);
        assert!(!m.peaks.acceleration.is_empty(), "{}", m.solver);
        assert!(m.peaks.displacement.len() <= 3);
        assert_eq!(
            m.stats.is_some(),
            m.solver.integrator().is_some(),
            "{}",
            m.solver
        );
        assert!(m.notes.is_empty(), "{}: {:?}", m.solver, m.notes);
    }
    // The dominant peak of the exact solution is the exact frequency (mpmath).
    let exact = analysis.method(Solver::Exact).unwrap();
    assert!((exact.peaks.displacement[0].frequency - MPMATH_PAPER_FREE).abs() < 1e-8);
    // HPM summary: alpha of eq (17).
    let hpm = analysis.hpm.as_ref().unwrap();
    assert!((hpm.alpha - 1.174_4).abs() < 1e-4);
}

#[test]
fn damped_case_refuses_closed_forms_unless_damping_is_ignored() {
    let damped = Duffing::new(DuffingParams::free(1.0, 0.5).with_zeta(0.05)).unwrap();
    let grid = OutputGrid::new(100.0, 0.05).unwrap();
    let initial = State::new(1.0, 0.0).unwrap();
    for solver in [Solver::Hpm, Solver::Exact] {
        let mut config = AnalysisConfig::new(grid);
        config.solvers = vec![solver, Solver::Rk4];
        let err = run_analysis(&damped, initial, None, &config).unwrap_err();
        let msg = err.to_string();
        assert!(
            msg.contains("zeta") || msg.contains("damp"),
            "{solver}: {msg}"
        );

        config.ignore_damping = true;
        let analysis = run_analysis(&damped, initial, None, &config).unwrap();
        let m = analysis.method(solver).unwrap();
        assert_eq!(m.notes.len(), 1, "{:?}", m.notes);
        assert!(m.notes[0].contains("zeta = 0.05"), "{:?}", m.notes);
        // The integrator keeps the damping and gets no note.
        assert!(analysis.method(Solver::Rk4).unwrap().notes.is_empty());
        // Undamped closed form: x(0) = A and no decay of the amplitude.
        let x = &m.trajectory.x;
        assert!((x[0] - 1.0).abs() < 1e-15);
        let late = x[x.len() - 200..]
            .iter()
            .fold(0.0_f64, |a, v| a.max(v.abs()));
        assert!(late > 0.95, "{late}");
    }
    // By default the closed forms and the symplectic method are left out.
    let analysis = run_analysis(&damped, initial, None, &AnalysisConfig::new(grid)).unwrap();
    let solvers: Vec<Solver> = analysis.methods.iter().map(|m| m.solver).collect();
    assert_eq!(
        solvers,
        vec![Solver::Linear, Solver::Heun, Solver::Rk4, Solver::Dop853]
    );
}

#[test]
fn compare_peaks_percent_differences_by_hand() {
    let analysis = free_analysis();
    let reference = Solver::Dop853;
    let tolerance = 0.05;
    let rows = compare_peaks(&analysis, reference, 2, tolerance);
    // 3 quantities x 2 ranks x the other methods.
    assert_eq!(rows.len(), 3 * 2 * (Solver::ALL.len() - 1));
    let peaks_of = |s: Solver, q: Quantity| -> Vec<Peak> {
        let m = analysis.method(s).unwrap();
        match q {
            Quantity::Displacement => m.peaks.displacement.clone(),
            Quantity::Velocity => m.peaks.velocity.clone(),
            Quantity::Acceleration => m.peaks.acceleration.clone(),
        }
    };
    for row in &rows {
        assert_eq!(row.reference, reference);
        let refs = peaks_of(reference, row.quantity);
        let r = refs[row.rank];
        assert_eq!(row.reference_peak, r);
        let own = peaks_of(row.method, row.quantity);
        // Rank 0: the method's largest peak (peaks are sorted largest first); lesser ranks:
        // the nearest in frequency within the tolerance.
        let expected = if row.rank == 0 {
            own.first().copied()
        } else {
            own.iter()
                .filter(|p| (p.frequency - r.frequency).abs() <= tolerance)
                .min_by(|a, b| {
                    (a.frequency - r.frequency)
                        .abs()
                        .total_cmp(&(b.frequency - r.frequency).abs())
                })
                .copied()
        };
        assert_eq!(row.peak, expected, "{row:?}");
        match expected {
            Some(p) => {
                let df = 100.0 * (p.frequency - r.frequency) / r.frequency;
                let da = 100.0 * (p.amplitude - r.amplitude) / r.amplitude;
                assert!(
                    (row.frequency_diff_percent.unwrap() - df).abs() < 1e-12,
                    "{row:?}"
                );
                assert!(
                    (row.amplitude_diff_percent.unwrap() - da).abs() < 1e-12,
                    "{row:?}"
                );
            }
            None => {
                assert!(
                    row.frequency_diff_percent.is_none() && row.amplitude_diff_percent.is_none()
                );
            }
        }
    }
    // The linear solution's dominant frequency is wn = 1 rad/s: 100 (1 - 1.1708) / 1.1708
    // = -14.59 % against the (mpmath) exact frequency.
    let lin = rows
        .iter()
        .find(|r| r.method == Solver::Linear && r.rank == 0 && r.quantity == Quantity::Displacement)
        .unwrap();
    let by_hand = 100.0 * (1.0 - MPMATH_PAPER_FREE) / MPMATH_PAPER_FREE;
    assert!(
        (lin.frequency_diff_percent.unwrap() - by_hand).abs() < 1e-6,
        "{lin:?}"
    );
    // No reference: an empty table.
    let mut only = free_analysis();
    only.methods.retain(|m| m.solver != Solver::Exact);
    assert!(compare_peaks(&only, Solver::Exact, 2, tolerance).is_empty());
}
