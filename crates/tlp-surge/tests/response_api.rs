//! Audit tests of the frequency-response analysis against issue 9, beside `tests/response.rs`:
//! the error rule (usage against failure) through the top-level [`tlp_surge::Error`], every
//! invalid input naming its field, the jump targets of the folds, the steadiness report of the
//! sweeps, the sweeps and the folds of a system with wn != 1, the exactness of the AFT with
//! 4H + 1 samples, and shooting from the HB states of every canonical case.
//!
//! Oracles: the closed-form amplitude equation (its three roots sum to a known value, so the
//! jump target at a fold is explicit); shooting with RK4 on the full equation and a DFT of a
//! DOP853 period; the time scaling t -> wn t, which maps the wn = 1 curve onto any wn; AFT
//! with 8x the samples.
#![allow(missing_docs)]

mod common;
use common::amps_by_time;
use std::f64::consts::TAU;
use std::path::PathBuf;
use tlp_surge::case::Case;
use tlp_surge::eom::{Cubic, Duffing, DuffingParams, RestoringForce, State, SurgeEquation};
use tlp_surge::model::TendonModel;
use tlp_surge::response::continuation::ContinuationConfig;
use tlp_surge::response::harmonic_balance::HarmonicBalance;
use tlp_surge::response::sweep::{shoot, sweeps, SweepConfig};
use tlp_surge::response::{
    amplitude_scale, frequency_response, Basis, FrcConfig, FrequencyResponse, Harmonics,
    Oscillator, Parity, ResponseError,
};
use tlp_surge::samples;
use tlp_surge::solve::integrate::{integrate, IntegrateError, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

fn frc<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    range: (f64, f64),
    h: usize,
) -> FrequencyResponse {
    let mut c = FrcConfig::new(range.0, range.1);
    c.harmonics = Harmonics::Fixed(h);
    c.backbone_points = 0;
    c.floquet_check = false;
    frequency_response(osc, &c).expect("curve")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Every invalid configuration is a usage error (the CLI's exit status 2, Python's
/// `InvalidParameterError`), through `ResponseError::is_usage` and the top-level
/// `Error::is_usage` alike, and its message names the field, the value and the valid range.
#[test]
fn invalid_input_is_a_usage_error_naming_the_field_value_and_range() {
    let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let with = |f: &dyn Fn(&mut FrcConfig)| {
        let mut c = FrcConfig::new(0.5, 1.6);
        f(&mut c);
        c
    };
    let cases: Vec<(FrcConfig, &str)> = vec![
        (
            FrcConfig::new(2.0, 1.0),
            "invalid to = 1: must be a finite number > --omega-from (W1 > W0), rad/s",
        ),
        (FrcConfig::new(1.0, 1.0), "invalid to = 1: must be"),
        (
            FrcConfig::new(0.0, 1.0),
            "invalid from = 0: must be a finite number > 0 rad/s",
        ),
        (FrcConfig::new(-1.0, 1.0), "invalid from = -1: must be"),
        (FrcConfig::new(nan, 1.0), "invalid from = NaN: must be"),
        (FrcConfig::new(inf, 1.0), "invalid from = inf: must be"),
        (
            FrcConfig::new(0.5, nan),
            "invalid to = NaN: must be a finite number",
        ),
        (FrcConfig::new(0.5, inf), "invalid to = inf: must be"),
        (
            with(&|c| c.harmonics = Harmonics::Fixed(0)),
            "invalid harmonics = 0: must be an odd integer in [1, 99]",
        ),
        (
            with(&|c| c.harmonics = Harmonics::Fixed(4)),
            "invalid harmonics = 4: must be an odd integer in [1, 99] (odd harmonics only)",
        ),
        (
            with(&|c| c.harmonics = Harmonics::Fixed(101)),
            "invalid harmonics = 101: must be",
        ),
        (
            with(&|c| {
                c.parity = Parity::All;
                c.harmonics = Harmonics::Fixed(0);
            }),
            "invalid harmonics = 0: must be an integer in [1, 99]",
        ),
        (
            with(&|c| c.harmonics = Harmonics::Auto { tol: 0.0, max: 9 }),
            "invalid tol = 0: must be a finite number > 0 (m)",
        ),
        (
            with(&|c| c.harmonics = Harmonics::Auto { tol: nan, max: 9 }),
            "invalid tol = NaN",
        ),
        (
            with(&|c| c.harmonics = Harmonics::Auto { tol: -1.0, max: 9 }),
            "invalid tol = -1",
        ),
        (
            with(&|c| c.harmonics = Harmonics::Auto { tol: inf, max: 9 }),
            "invalid tol = inf",
        ),
        (
            with(&|c| c.harmonics = Harmonics::Auto { tol: 1e-9, max: 8 }),
            "invalid harmonics = 8",
        ),
        (
            with(&|c| c.oversampling = 0),
            "invalid oversampling = 0: must be an integer in [1, 64]",
        ),
        (
            with(&|c| c.backbone_points = 1_000_000),
            "invalid backbone_points = 1000000",
        ),
        (
            with(&|c| c.continuation.min_step = 0.0),
            "invalid min_step = 0",
        ),
        (
            with(&|c| c.continuation.initial_step = nan),
            "invalid initial_step = NaN",
        ),
        (
            with(&|c| c.continuation.max_step = 1e-9),
            "invalid max_step = 1e-9",
        ),
        (
            with(&|c| c.continuation.max_angle = 0.0),
            "invalid max_angle = 0",
        ),
        (
            with(&|c| c.continuation.max_steps = 0),
            "invalid max_steps = 0",
        ),
        (
            with(&|c| c.continuation.newton_tol = -1.0),
            "invalid newton_tol = -1",
        ),
        (
            with(&|c| c.continuation.max_newton = 0),
            "invalid max_newton = 0",
        ),
    ];
    for (c, needle) in cases {
        let e = frequency_response(&osc, &c).expect_err(needle);
        assert!(e.is_usage(), "{e}");
        assert!(matches!(e, ResponseError::Invalid(_)), "{e}");
        let top = tlp_surge::Error::from(e);
        assert!(top.is_usage(), "{top}");
        assert!(top.to_string().starts_with(needle), "{top} vs {needle}");
    }
    // f = 0: a backbone question, not a frequency-response curve
    let e = frequency_response(&osc.with_force(0.0), &FrcConfig::new(0.5, 1.6)).unwrap_err();
    assert!(tlp_surge::Error::from(e.clone()).is_usage());
    assert!(e
        .to_string()
        .starts_with("invalid force = 0: must be non-zero"));
    // the oscillator
    let oscs = [
        (
            Oscillator::new(Cubic::new(1.0, 0.1), -0.1, 1.0),
            "invalid damping = -0.1: must be a finite number >= 0 1/s",
        ),
        (
            Oscillator::new(Cubic::new(1.0, 0.1), nan, 1.0),
            "invalid damping = NaN",
        ),
        (
            Oscillator::new(Cubic::new(1.0, 0.1), inf, 1.0),
            "invalid damping = inf",
        ),
        (
            Oscillator::new(Cubic::new(1.0, 0.1), 0.1, nan),
            "invalid force = NaN: must be a finite number",
        ),
        (
            Oscillator::new(Cubic::new(1.0, 0.1), 0.1, -inf),
            "invalid force = -inf",
        ),
        (
            Oscillator::new(Cubic::new(-4.0, 0.1), 0.1, 1.0),
            "invalid wn^2 = -4: must be a finite number > 0 rad²/s²",
        ),
        (
            Oscillator::new(Cubic::new(0.0, 0.1), 0.1, 1.0),
            "invalid wn^2 = 0",
        ),
    ];
    for (r, needle) in oscs {
        let e = r.expect_err(needle);
        assert!(tlp_surge::Error::from(e.clone()).is_usage());
        assert!(e.to_string().starts_with(needle), "{e} vs {needle}");
    }
    // the sweeps
    let folds = [1.2, 1.1];
    let bad_folds = [f64::NAN];
    let sweep_cases: Vec<(SweepConfig, f64, f64, &[f64], &str)> = vec![
        (
            SweepConfig {
                points: 0,
                ..Default::default()
            },
            0.5,
            1.6,
            &folds,
            "invalid points = 0: must be an integer in [1, 1000000]",
        ),
        (
            SweepConfig {
                refine_step: 0.0,
                ..Default::default()
            },
            0.5,
            1.6,
            &folds,
            "invalid refine_step = 0",
        ),
        (
            SweepConfig {
                refine_width: nan,
                ..Default::default()
            },
            0.5,
            1.6,
            &folds,
            "invalid refine_width = NaN",
        ),
        (
            SweepConfig {
                steady_tol: -1e-9,
                ..Default::default()
            },
            0.5,
            1.6,
            &folds,
            "invalid steady_tol = -1e-9",
        ),
        (
            SweepConfig {
                max_periods: 0,
                ..Default::default()
            },
            0.5,
            1.6,
            &folds,
            "invalid max_periods = 0",
        ),
        (
            SweepConfig {
                rtol: 1.0,
                ..Default::default()
            },
            0.5,
            1.6,
            &folds,
            "invalid rtol = 1: must be in [1e-14, 1)",
        ),
        (SweepConfig::default(), 0.0, 1.6, &folds, "invalid from = 0"),
        (SweepConfig::default(), 1.6, 0.5, &folds, "invalid to = 0.5"),
        (SweepConfig::default(), 0.5, nan, &folds, "invalid to = NaN"),
        (
            SweepConfig::default(),
            0.5,
            1.6,
            &bad_folds,
            "invalid folds = NaN",
        ),
    ];
    for (c, w0, w1, f, needle) in sweep_cases {
        let e = sweeps(&osc, w0, w1, f, &c).expect_err(needle);
        assert!(tlp_surge::Error::from(e.clone()).is_usage());
        assert!(e.to_string().starts_with(needle), "{e} vs {needle}");
    }
}

/// A computation that fails on valid input is not a usage error: exit status 1 in the CLI,
/// `TlpSurgeError` in Python.
#[test]
fn failures_on_valid_input_are_not_usage_errors() {
    let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
    // --harmonics auto with an unreachable tolerance
    let mut c = FrcConfig::new(0.5, 1.6);
    c.harmonics = Harmonics::Auto {
        tol: 1e-300,
        max: 5,
    };
    c.backbone_points = 0;
    let e = frequency_response(&osc, &c).unwrap_err();
    assert!(
        matches!(e, ResponseError::HarmonicsNotConverged { harmonics: 5, .. }),
        "{e}"
    );
    assert!(!e.is_usage());
    let top = tlp_surge::Error::from(e);
    assert!(!top.is_usage());
    assert!(top
        .to_string()
        .starts_with("harmonics did not converge: change"));
    // a continuation that runs out of steps
    let mut c = FrcConfig::new(0.5, 1.6);
    c.continuation = ContinuationConfig {
        max_steps: 3,
        ..Default::default()
    };
    let e = frequency_response(&osc, &c).unwrap_err();
    assert!(
        matches!(e, ResponseError::TooManySteps { max_steps: 3, .. }),
        "{e}"
    );
    assert!(!tlp_surge::Error::from(e).is_usage());
    // the other failures
    for e in [
        ResponseError::NoConvergence {
            omega: 1.2,
            what: "fold",
        },
        ResponseError::Stalled {
            omega: 1.2,
            step: 1e-9,
            min_step: 1e-8,
            hint: String::new(),
        },
        ResponseError::Integrate(IntegrateError::NonFinite { t: 3.0 }),
        ResponseError::Integrate(IntegrateError::StepSizeUnderflow { t: 3.0, h: 1e-15 }),
    ] {
        assert!(!e.is_usage(), "{e}");
        assert!(!tlp_surge::Error::from(e).is_usage());
    }
    let e = ResponseError::Integrate(IntegrateError::SymplecticNeedsUndamped);
    assert!(e.is_usage() && tlp_surge::Error::from(e).is_usage());
}

/// At H = 1 the amplitude equation A² [(wn² + kappa A² - W²)² + (c W)²] = f² (kappa = 3 eps / 4)
/// is a cubic in u = A² whose roots sum to -2 (wn² - W²) / kappa. At a fold two roots coincide
/// at u_f = A_f², so the third, where the response lands, is u_j = -2 (wn² - W²) / kappa - 2 u_f:
/// the jump target of every fold equals sqrt(u_j), and an up-sweep lands lower, a down-sweep
/// higher.
#[test]
fn jump_targets_at_h1_are_the_third_root_of_the_amplitude_equation() {
    for (d, range) in [
        (samples::nlvib_duffing(), samples::NLVIB_OMEGA_RANGE),
        (
            samples::paper_forced_damped(),
            samples::PAPER_FRC_OMEGA_RANGE,
        ),
    ] {
        let osc = Oscillator::from_duffing(&d);
        let r = frc(&osc, range, 1);
        assert_eq!(r.folds.len(), 2);
        let kappa = 0.75 * d.eps();
        for f in &r.folds {
            let w2 = f.omega * f.omega;
            let uj = -2.0 * (d.wn() * d.wn() - w2) / kappa - 2.0 * f.amp1 * f.amp1;
            let j = f.jump_to.expect("a landing branch");
            assert!(rel(j.amp1, uj.sqrt()) < 1e-11, "{} {}", j.amp1, uj.sqrt());
            assert!(rel(j.max_abs_x, j.amp1) < 1e-14);
            match f.sweep {
                "up" => assert!(j.amp1 < 0.5 * f.amp1),
                _ => assert!(j.amp1 > 1.5 * f.amp1),
            }
        }
    }
}

/// At H = 13 the jump targets equal the periodic orbits at the fold frequency found by shooting
/// from the stable curve point of the landing branch nearest in W.
#[test]
fn jump_targets_at_h13_match_shooting() {
    for (d, range) in [
        (samples::nlvib_duffing(), samples::NLVIB_OMEGA_RANGE),
        (
            samples::paper_forced_damped(),
            samples::PAPER_FRC_OMEGA_RANGE,
        ),
    ] {
        let osc = Oscillator::from_duffing(&d);
        let r = frc(&osc, range, 13);
        for f in &r.folds {
            let j = f.jump_to.unwrap();
            // the landing branch: stable points with amp1 on the jump target's side of the fold
            let start = r
                .curve
                .iter()
                .filter(|p| p.stable && (p.amp1 - f.amp1).abs() > 0.5 * (j.amp1 - f.amp1).abs())
                .min_by(|a, b| {
                    (a.omega - f.omega)
                        .abs()
                        .total_cmp(&(b.omega - f.omega).abs())
                })
                .unwrap();
            let o = shoot(
                &osc,
                f.omega,
                State {
                    x: start.x0,
                    v: start.v0,
                },
                4096,
            )
            .unwrap();
            let (a1, mx) = amps_by_time(&osc, f.omega, State { x: o.x0, v: o.v0 });
            assert!(rel(j.amp1, a1) < 1e-9, "{}: {} {a1}", f.sweep, j.amp1);
            assert!(
                rel(j.max_abs_x, mx) < 1e-9,
                "{}: {} {mx}",
                f.sweep,
                j.max_abs_x
            );
        }
    }
}

/// The sweeps report how steady every point was: the periods integrated, the change over the
/// last one and the tolerance; a point that did not settle is flagged and counted.
#[test]
fn sweeps_report_their_steadiness_and_flag_unsettled_points() {
    let d = samples::nlvib_duffing();
    let osc = Oscillator::from_duffing(&d);
    let folds = [1.2696019555, 1.1157002518];
    let cfg = SweepConfig {
        points: 20,
        ..Default::default()
    };
    let s = sweeps(&osc, 0.5, 1.6, &folds, &cfg).unwrap();
    assert_eq!(
        s.steady_tolerance.to_bits(),
        (cfg.steady_tol * amplitude_scale(&osc)).to_bits()
    );
    assert_eq!(s.max_periods, cfg.max_periods);
    assert_eq!(s.unsteady, 0);
    for p in s.up.iter().chain(&s.down) {
        assert!(p.steady, "W = {}", p.omega);
        assert!(p.periods >= 1 && p.periods < cfg.max_periods);
        assert!(p.steady_change <= s.steady_tolerance && p.steady_change.is_finite());
    }
    // The first frequency starts from rest: settling takes many periods (the transient decays
    // as exp(-c t / 2), c = 0.05 1/s, from an amplitude of ~0.24 m to 3.6e-9 m: ~ 7e2 s).
    assert!(s.up[0].periods > 30, "{}", s.up[0].periods);
    // At most 3 periods per frequency: the points right after the jumps cannot settle.
    let short = SweepConfig {
        max_periods: 3,
        ..cfg
    };
    let s = sweeps(&osc, 0.5, 1.6, &folds, &short).unwrap();
    let flagged: Vec<_> = s.up.iter().chain(&s.down).filter(|p| !p.steady).collect();
    assert!(!flagged.is_empty());
    assert_eq!(flagged.len(), s.unsteady);
    for p in &flagged {
        assert_eq!(p.periods, 3);
        assert!(p.steady_change > s.steady_tolerance);
    }
    for p in s.up.iter().chain(&s.down).filter(|p| p.steady) {
        assert!(p.steady_change <= s.steady_tolerance);
    }
}

/// The time scaling t -> wn t maps the wn = 1 system (eps, f) onto wn (eps wn², f wn²): its
/// folds and peak are wn times those of the unit system (to 1e-12), and the sweeps, whose steps
/// near the folds scale with wn, catch both jumps within 1e-3 wn of the fold.
#[test]
fn a_system_with_wn_not_1_scales_and_its_sweeps_jump_within_1e_3_wn() {
    let wn = 0.25;
    let unit = samples::nlvib_duffing();
    let scaled = Duffing::new(DuffingParams {
        wn,
        eps: unit.eps() * wn * wn,
        zeta: unit.zeta(),
        force: unit.force() * wn * wn,
        omega: 1.0,
    })
    .unwrap();
    let (a, b) = samples::NLVIB_OMEGA_RANGE;
    let ru = frc(&Oscillator::from_duffing(&unit), (a, b), 9);
    let osc = Oscillator::from_duffing(&scaled);
    let rs = frc(&osc, (a * wn, b * wn), 9);
    assert_eq!(rs.folds.len(), 2);
    for (u, s) in ru.folds.iter().zip(&rs.folds) {
        assert!(
            rel(s.omega, wn * u.omega) < 1e-12,
            "{} {}",
            s.omega,
            u.omega
        );
        assert!(rel(s.amp1, u.amp1) < 1e-10);
    }
    assert!(rel(rs.peak.omega, wn * ru.peak.omega) < 1e-12);
    assert!(rel(rs.peak.max_abs_x, ru.peak.max_abs_x) < 1e-12);
    let folds: Vec<f64> = rs.folds.iter().map(|f| f.omega).collect();
    // a coarse and a fine uniform grid: the steep upper branch on a coarse grid is no jump (a
    // grid much coarser, 12 points, drops off the upper branch before the fold: the sweep is
    // quasi-static only when its steps are small)
    for points in [30, 150] {
        let cfg = SweepConfig {
            points,
            ..Default::default()
        };
        let sw = sweeps(&osc, a * wn, b * wn, &folds, &cfg).unwrap();
        assert_eq!(sw.unsteady, 0);
        assert_eq!(sw.jumps.len(), 2, "{points} points: {:?}", sw.jumps);
        check_jumps(&rs, &sw, wn);
    }
}

fn check_jumps(rs: &FrequencyResponse, sw: &tlp_surge::response::sweep::Sweeps, wn: f64) {
    for f in &rs.folds {
        let j = sw.jumps.iter().find(|j| j.direction == f.sweep).unwrap();
        assert!(
            (j.from_omega - f.omega).abs() <= 1e-3 * wn
                && (j.to_omega - f.omega).abs() <= 1e-3 * wn,
            "{}: {j:?} fold {}",
            f.sweep,
            f.omega
        );
        // the jump brackets the fold: an up-sweep jumps just after it, a down-sweep just before
        assert!(
            (j.from_omega - f.omega) * (j.to_omega - f.omega) <= 0.0,
            "{j:?}"
        );
    }
}

/// AFT without aliasing: for the cubic, N >= 4H + 1 samples make the Galerkin projection exact,
/// so the residual and the Jacobian equal those with 8 times the samples to rounding.
#[test]
fn aft_of_the_cubic_is_exact_with_4h_plus_1_samples() {
    let d = samples::paper_forced_damped();
    let osc = Oscillator::from_duffing(&d);
    for basis in [
        Basis::odd(1).unwrap(),
        Basis::odd(13).unwrap(),
        Basis::odd(31).unwrap(),
        Basis::all(6).unwrap(),
        Basis::all(16).unwrap(),
    ] {
        let n = basis.len();
        let coeffs: Vec<f64> = (0..n)
            .map(|i| 0.8 / (1.0 + i as f64) * if i % 3 == 1 { -1.0 } else { 1.0 })
            .collect();
        let mut exact = HarmonicBalance::new(&osc, basis.clone(), 1);
        assert!(exact.samples_per_period() > 4 * basis.max_harmonic());
        let mut fine = HarmonicBalance::new(&osc, basis.clone(), 8);
        let (mut r1, mut r8) = (vec![0.0; n], vec![0.0; n]);
        let mut j1 = tlp_surge::response::linalg::Mat::zeros(n, n);
        let mut j8 = tlp_surge::response::linalg::Mat::zeros(n, n);
        exact.evaluate(&coeffs, 1.3, &mut r1, Some(&mut j1), None);
        fine.evaluate(&coeffs, 1.3, &mut r8, Some(&mut j8), None);
        let scale = r8.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 0..n {
            assert!(
                (r1[i] - r8[i]).abs() < 1e-14 * scale,
                "H = {}: {i}: {} {}",
                basis.max_harmonic(),
                r1[i],
                r8[i]
            );
            for k in 0..n {
                assert!((j1.get(i, k) - j8.get(i, k)).abs() < 1e-13 * j8.get(0, 0).abs());
            }
        }
    }
}

fn mit_platform() -> tlp_surge::model::Platform {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml");
    Case::from_path(path).unwrap().platform().clone()
}

/// Shooting from the HB states converges to the same orbits (stable and unstable), on the
/// paper's damped case and on the MIT/NREL TLP with the exact set-down tendon force.
#[test]
fn shooting_from_hb_states_converges_on_the_paper_case_and_the_setdown_platform() {
    fn check<R: RestoringForce + Clone>(osc: &Oscillator<R>, r: &FrequencyResponse, tol: f64) {
        let scale = r.peak.max_abs_x;
        let mut unstable = 0;
        for p in r.curve.iter().step_by(4) {
            let o = shoot(osc, p.omega, State { x: p.x0, v: p.v0 }, 4096).unwrap();
            let e = (o.x0 - p.x0).abs().max((o.v0 - p.v0).abs() / p.omega) / scale;
            assert!(e < tol, "W = {}: {e:e}", p.omega);
            unstable += usize::from(!p.stable);
        }
        assert!(unstable >= 2, "{unstable}");
    }
    let d = samples::paper_forced_damped();
    let osc = Oscillator::from_duffing(&d);
    // H = 21: at W = 0.5 rad/s the third harmonic is near resonance and H = 13 leaves 8e-8
    check(&osc, &frc(&osc, samples::PAPER_FRC_OMEGA_RANGE, 21), 1e-10);
    let p = mit_platform();
    let g = p.restoring(TendonModel::SetDown).unwrap();
    let wn = g.tangent(0.0).sqrt();
    let osc = Oscillator::new(g, 2.0 * 0.05 * wn, 1.0e6 / p.mass_kg()).unwrap();
    let mut c = FrcConfig::new(0.5 * wn, 3.0 * wn);
    c.harmonics = Harmonics::Fixed(15);
    c.oversampling = 4;
    c.backbone_points = 0;
    c.floquet_check = false;
    let r = frequency_response(&osc, &c).unwrap();
    check(&osc, &r, 1e-10);
}

/// A softening force has free oscillations only below its escape amplitude wn / sqrt(-eps):
/// the backbone drawn with the curve stops there (every point has a finite exact frequency and
/// the HB frequency equals it), instead of failing or printing a frequency that does not exist.
#[test]
fn a_softening_backbone_stops_below_the_escape_amplitude() {
    let d = Duffing::new(DuffingParams {
        wn: 1.0,
        eps: -0.3,
        zeta: 0.05,
        force: 0.1,
        omega: 1.0,
    })
    .unwrap();
    let osc = Oscillator::from_duffing(&d);
    let escape = 1.0 / 0.3f64.sqrt();
    let mut c = FrcConfig::new(0.5, 1.5);
    c.harmonics = Harmonics::Fixed(9);
    c.backbone_points = 60;
    let bb = tlp_surge::response::backbone_points(&osc, 25, &c, 1.5 * escape).unwrap();
    // amplitudes k / 40 of the escape amplitude: the last is 39 / 40 (40 / 40 is the separatrix)
    assert_eq!(bb.len(), 39);
    let last = bb.last().unwrap();
    assert!(
        last.amplitude < 0.995 * escape && last.amplitude > 0.95 * escape,
        "{last:?} escape {escape} ({} points)",
        bb.len()
    );
    for b in &bb {
        assert!(b.omega_exact.is_finite() && b.omega_exact > 0.0);
        // HB (H = 25) against the period quadrature: to rounding, 7e-11 at 0.975 escape
        let tol = if b.amplitude <= 0.95 * escape {
            1e-12
        } else {
            1e-9
        };
        assert!(rel(b.omega, b.omega_exact) < tol, "{b:?}");
    }
    // the frequency falls towards 0 at the escape amplitude
    assert!(last.omega_exact < 0.45, "{last:?}");
    assert!(last.omega_exact < 0.5);
}

/// `--harmonics auto` compares curves point by point only when they have the same folds: the
/// rows where the fold count changes are flagged (`comparable` false) with the change of the
/// peaks (finite, never inf), and never stop the iteration.
#[test]
fn automatic_harmonics_flag_rows_whose_curves_are_not_comparable() {
    let d = Duffing::new(DuffingParams::forced(1.0, 0.5, 1.0, 2.0).with_zeta(0.01)).unwrap();
    let osc = Oscillator::from_duffing(&d);
    let mut c = FrcConfig::new(0.1, 1.0);
    c.harmonics = Harmonics::Auto { tol: 1e-2, max: 21 };
    c.backbone_points = 0;
    c.floquet_check = false;
    let r = frequency_response(&osc, &c).unwrap();
    let rows = &r.convergence;
    assert!(rows.iter().all(|r| r.change.is_finite()), "{rows:?}");
    // superharmonic resonances add folds as H grows: H = 3, 5, 7 differ from the H below
    assert!(rows[..3].iter().all(|r| !r.comparable), "{rows:?}");
    assert!(rows[3..].iter().all(|r| r.comparable), "{rows:?}");
    let last = rows.last().unwrap();
    assert!(last.change <= 1e-2 * r.peak.max_abs_x.max(1.0));
    assert_eq!(r.harmonics, last.harmonics);
}

/// Why the Hill matrix carries every harmonic even for an odd-only solution: the strongly
/// forced hardening Duffing oscillator (wn = 1 rad/s, eps = 1, zeta = 0.05, f = 3 m/s²) has a
/// band near W = 1 rad/s where its half-wave-symmetric orbit loses stability to an asymmetric
/// one (a symmetry-breaking pitchfork: one real multiplier through +1 with no fold of the
/// odd-only curve, so the odd-only Jacobian cannot see it). Hill's method flags the band, the
/// Floquet integration agrees to 1e-10, and in the time domain a motion started 1e-6 m off the
/// unstable orbit leaves the half-wave symmetry x(t + T/2) = -x(t).
#[test]
fn hill_with_all_harmonics_catches_the_symmetry_breaking_of_an_odd_orbit() {
    let d = Duffing::new(DuffingParams::forced(1.0, 1.0, 3.0, 1.0).with_zeta(0.05)).unwrap();
    let osc = Oscillator::from_duffing(&d);
    let mut c = FrcConfig::new(0.7, 1.4);
    c.harmonics = Harmonics::Fixed(25);
    c.backbone_points = 0;
    let r = frequency_response(&osc, &c).unwrap();
    assert!(r.folds.is_empty(), "{:?}", r.folds);
    let unstable: Vec<_> = r.curve.iter().filter(|p| !p.stable).collect();
    assert!(unstable.len() >= 3, "{}", unstable.len());
    for p in &unstable {
        assert!(p.omega > 0.85 && p.omega < 1.06, "W = {}", p.omega);
        let m = p.multipliers[0];
        assert!(m[0] > 1.2 && m[1].abs() < 1e-12, "{m:?}");
        assert!(p.floquet_difference.unwrap() < 1e-10);
    }
    let p = unstable
        .iter()
        .max_by(|a, b| a.multipliers[0][0].total_cmp(&b.multipliers[0][0]))
        .unwrap();
    let eq = SurgeEquation::new(*osc.restoring(), osc.damping(), osc.force(), p.omega).unwrap();
    let period = TAU / p.omega;
    let cfg = IntegratorConfig {
        method: Method::Dop853,
        rtol: 1e-11,
        atol: 1e-13,
        ..Default::default()
    };
    let symmetry_error = |s: State| {
        let m = 128;
        let grid = OutputGrid::new(period, period / m as f64).unwrap();
        let sol = integrate(&eq, s, &grid, &cfg).unwrap();
        let x = &sol.trajectory.x;
        let amp = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        (0..m / 2)
            .map(|j| (x[j] + x[j + m / 2]).abs())
            .fold(0.0f64, f64::max)
            / amp
    };
    // the HB orbit itself is half-wave symmetric
    let on = State { x: p.x0, v: p.v0 };
    assert!(symmetry_error(on) < 1e-8, "{}", symmetry_error(on));
    // 200 periods later, the perturbed motion is not
    let grid = OutputGrid::new(200.0 * period, period).unwrap();
    let sol = integrate(
        &eq,
        State {
            x: p.x0 + 1e-6,
            v: p.v0,
        },
        &grid,
        &cfg,
    )
    .unwrap();
    let end = sol.trajectory.get(sol.trajectory.len() - 1);
    let e = symmetry_error(State { x: end.x, v: end.v });
    assert!(e > 0.05, "{e}");
}

/// Issue 17 item 8: the method's range, [wn / 100, 100 wn], is checked by the library before
/// any work, not by the CLI alone. `response(wn=2**64)` in Python (over the default 0.5-3.5
/// rad/s, far below wn / 100) ran for minutes with nothing shown; a range far above 100 wn
/// stepped through the inertia-dominated tail.
#[test]
fn frequency_range_outside_the_method_is_refused_before_any_work() {
    let start = std::time::Instant::now();
    for (wn, range, needle) in [
        (
            2f64.powi(64),
            (0.5, 3.5),
            "invalid --omega-from = 0.5: must be >= wn / 100 = 1.8446744073709552e17 rad/s",
        ),
        (
            1e6,
            (1.6, 2.5),
            "invalid --omega-from = 1.6: must be >= wn / 100 = 10000 rad/s",
        ),
        (
            1.0,
            (0.5, 1e3),
            "invalid --omega-to = 1000: must be <= 100 wn = 100 rad/s",
        ),
    ] {
        let d = Duffing::new(DuffingParams::forced(wn, 0.5, 1.0, 1.0).with_zeta(0.05)).unwrap();
        let osc = Oscillator::from_duffing(&d);
        let e = frequency_response(&osc, &FrcConfig::new(range.0, range.1)).unwrap_err();
        assert!(e.is_usage(), "{e}");
        assert!(matches!(e, ResponseError::OutsideRange { .. }), "{e}");
        assert!(e.to_string().starts_with(needle), "{e} vs {needle}");
    }
    assert!(start.elapsed().as_secs_f64() < 1.0, "{:?}", start.elapsed());
}
