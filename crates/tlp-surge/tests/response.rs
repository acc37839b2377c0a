//! Tests of the frequency-response analysis (harmonic balance, continuation, stability, folds,
//! peak, backbone, shooting, sweeps).
//!
//! Oracles: the closed-form single-harmonic amplitude equation, folds and peak
//! (`response::classical`, derived independently of the harmonic balance code); shooting with
//! RK4 on the full equation and its variational equation (folds with det(M - I) = 0, peaks by a
//! root of d amp / dW); the exact elliptic frequency; Liouville's formula det M = exp(-c T);
//! Floquet multipliers by the library's DOP853; finite differences of the residual.

mod common;
use common::amps_by_time;
use std::f64::consts::TAU;
use std::path::PathBuf;
use tlp_surge::case::Case;
use tlp_surge::eom::{Cubic, Duffing, RestoringForce, State};
use tlp_surge::model::TendonModel;
use tlp_surge::response::backbone::{free_frequency, hb_backbone};
use tlp_surge::response::classical::SingleHarmonic;
use tlp_surge::response::harmonic_balance::{series_at, HarmonicBalance};
use tlp_surge::response::linalg::Mat;
use tlp_surge::response::stability::floquet;
use tlp_surge::response::sweep::{shoot, shooting_fold, sweeps, SweepConfig};
use tlp_surge::response::{
    frequency_response, Basis, FrcConfig, FrequencyResponse, Harmonics, Oscillator, ResponseError,
};
use tlp_surge::samples;
use tlp_surge::solve::exact::exact_frequency;

/// Tolerances in one place.
mod tol {
    /// H = 1 curve points in the amplitude equation (relative residual).
    pub const AMPLITUDE_EQUATION: f64 = 1e-13;
    /// H = 1 folds and peak against the closed form, in W [rad/s] and A [m] (relative).
    pub const CLOSED_FORM: f64 = 1e-12;
    /// Folds and peaks against shooting, in W [rad/s] (the requirement is 1e-8).
    pub const SHOOTING_W: f64 = 1e-9;
    /// A fold's multiplier against 1.
    pub const FOLD_MULTIPLIER: f64 = 1e-9;
    /// Hill against Floquet multipliers at H = 13.
    /// Hill vs Floquet on NLvib's example: measured 5e-12.
    pub const HILL_FLOQUET_NLVIB: f64 = 1e-10;
    /// Hill vs Floquet on the paper's case: measured 1.1e-9 (W = 0.5 rad/s).
    pub const HILL_FLOQUET_PAPER: f64 = 5e-9;
    /// Liouville's product of the multipliers (relative).
    pub const LIOUVILLE: f64 = 1e-11;
    /// HB backbone at H = 25 against the exact elliptic frequency (relative).
    pub const BACKBONE: f64 = 1e-14;
    /// Period quadrature against the exact elliptic frequency (relative; 200 terms summed).
    pub const QUADRATURE: f64 = 1e-13;
    /// Shooting from HB states: the orbit's (x0, v0 / W) against HB (relative to max|x|).
    pub const SHOOTING_ORBIT: f64 = 1e-10;
}

fn frc(d: &Duffing, range: (f64, f64), h: usize) -> FrequencyResponse {
    let osc = Oscillator::from_duffing(d);
    let mut c = FrcConfig::new(range.0, range.1);
    c.harmonics = Harmonics::Fixed(h);
    frequency_response(&osc, &c).expect("curve")
}

fn single(d: &Duffing) -> SingleHarmonic {
    SingleHarmonic {
        wn: d.wn(),
        eps: d.eps(),
        damping: d.damping(),
        force: d.force(),
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn h1_curve_satisfies_the_amplitude_equation_and_its_folds_and_peak_are_the_closed_form() {
    for (d, range) in [
        (samples::nlvib_duffing(), samples::NLVIB_OMEGA_RANGE),
        (
            samples::paper_forced_damped(),
            samples::PAPER_FRC_OMEGA_RANGE,
        ),
    ] {
        let r = frc(&d, range, 1);
        let s = single(&d);
        for p in &r.curve {
            let e = s.relative_residual(p.omega, p.amp1);
            assert!(e.abs() < tol::AMPLITUDE_EQUATION, "W = {}: {e:e}", p.omega);
            assert!(rel(p.max_abs_x, p.amp1) < 1e-14);
        }
        let exact = s.folds();
        assert_eq!(exact.len(), 2);
        assert_eq!(r.folds.len(), 2);
        // continuation order: the upper (up-sweep) fold first, then the lower one
        let (up, down) = (&r.folds[0], &r.folds[1]);
        assert_eq!((up.sweep, down.sweep), ("up", "down"));
        for (f, e) in [(up, exact[1]), (down, exact[0])] {
            assert!(
                rel(f.omega, e.omega) < tol::CLOSED_FORM,
                "{} {}",
                f.omega,
                e.omega
            );
            assert!(rel(f.amp1, e.amplitude) < tol::CLOSED_FORM);
        }
        let pk = s.peak().unwrap();
        for p in [r.peak, r.peak_amp1] {
            assert!(
                rel(p.omega, pk.omega) < tol::CLOSED_FORM,
                "{} {}",
                p.omega,
                pk.omega
            );
            assert!(rel(p.amp1, pk.amplitude) < tol::CLOSED_FORM);
        }
        // the curve starts and ends exactly on the range
        assert_eq!(r.curve.first().unwrap().omega.to_bits(), range.0.to_bits());
        assert_eq!(r.curve.last().unwrap().omega.to_bits(), range.1.to_bits());
    }
}

/// NLvib's H = 1 analytical curve (its Duffing.m: Om² = 1 - zeta²/2 + 3 gamma a²/4 ± sqrt(..),
/// with its zeta the damping coefficient) holds at our H = 1 points: the damping convention is
/// c = NLvib's zeta = 2 zeta_ours wn.
#[test]
fn nlvib_damping_convention() {
    let d = samples::nlvib_duffing();
    assert!((d.damping() - 0.05).abs() < 1e-16);
    let r = frc(&d, samples::NLVIB_OMEGA_RANGE, 1);
    let (z, g, p) = (0.05f64, 0.1f64, 0.18f64);
    for pt in &r.curve {
        let a = pt.amp1;
        let root =
            (p * p / (a * a) + z.powi(4) / 4.0 - z * z - 3.0 * z * z * g * a * a / 4.0).sqrt();
        let base = 1.0 - z * z / 2.0 + 3.0 * g * a * a / 4.0;
        let (hi, lo) = ((base + root).sqrt(), (base - root).sqrt());
        let e = (pt.omega - hi).abs().min((pt.omega - lo).abs());
        assert!(e < 1e-11, "W = {}: {e:e}", pt.omega);
    }
}

/// The peak frequency of amp1 (which = 0) or max|x| (1) on the orbits found by shooting: a root
/// of the central-difference derivative in W, by bisection.
fn peak_by_shooting(osc: &Oscillator<Cubic>, w0: f64, s0: State, which: usize) -> f64 {
    let h = 4e-6;
    let mut guess = s0;
    // Richardson-extrapolated central difference of the amplitude (error O(h⁴))
    let mut amp = |w: f64| {
        let o = shoot(osc, w, guess, 4096).unwrap();
        guess = State { x: o.x0, v: o.v0 };
        let a = amps_by_time(osc, w, guess);
        if which == 0 {
            a.0
        } else {
            a.1
        }
    };
    let mut slope = |w: f64| {
        let d1 = (amp(w + h) - amp(w - h)) / (2.0 * h);
        let d2 = (amp(w + 2.0 * h) - amp(w - 2.0 * h)) / (4.0 * h);
        (4.0 * d1 - d2) / 3.0
    };
    let (mut lo, mut hi) = (w0 - 2e-5, w0 + 2e-5);
    let (sl, sh) = (slope(lo), slope(hi));
    assert!(sl > 0.0 && sh < 0.0, "peak not bracketed: {sl} {sh}");
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if slope(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// At H = 13 the folds and both peaks of the NLvib and the paper's damped case equal those of the
/// exact periodic orbits found by shooting (RK4, 4096 steps per period) to 1e-9 in W.
#[test]
fn folds_and_peaks_at_h13_match_shooting() {
    for (d, range) in [
        (samples::nlvib_duffing(), samples::NLVIB_OMEGA_RANGE),
        (
            samples::paper_forced_damped(),
            samples::PAPER_FRC_OMEGA_RANGE,
        ),
    ] {
        let osc = Oscillator::from_duffing(&d);
        let r = frc(&d, range, 13);
        let basis = Basis::odd(13).unwrap();
        assert_eq!(r.folds.len(), 2);
        for f in &r.folds {
            let (x0, d1, _) = series_at(&basis, &f.coeffs, 0.0);
            let o = shooting_fold(
                &osc,
                f.omega,
                State {
                    x: x0,
                    v: d1 * f.omega,
                },
                4096,
            )
            .unwrap();
            assert!(
                (o.omega - f.omega).abs() < tol::SHOOTING_W,
                "{} {}",
                o.omega,
                f.omega
            );
            // one multiplier is 1 at a fold, by Hill and by shooting
            let m = f.multipliers[0];
            assert!(
                (m[0] - 1.0).abs() < tol::FOLD_MULTIPLIER && m[1].abs() < 1e-12,
                "{m:?}"
            );
            assert!((o.multipliers[0].0 - 1.0).abs() < tol::FOLD_MULTIPLIER);
        }
        for (peak, which) in [(r.peak, 1), (r.peak_amp1, 0)] {
            // the HB state of the stable curve point nearest to the peak as the shooting guess
            let p = r
                .curve
                .iter()
                .filter(|p| p.stable)
                .min_by(|a, b| {
                    (a.omega - peak.omega)
                        .abs()
                        .total_cmp(&(b.omega - peak.omega).abs())
                })
                .unwrap();
            let w = peak_by_shooting(&osc, peak.omega, State { x: p.x0, v: p.v0 }, which);
            assert!(
                (w - peak.omega).abs() < tol::SHOOTING_W,
                "{w} {}",
                peak.omega
            );
        }
    }
}

/// Stability along the curve: stable, unstable between the folds (the middle branch), stable;
/// Hill agrees with Floquet at H = 13 to 1e-10 on NLvib's example (measured 5e-12) and 5e-9 on
/// the paper's case (measured 1.1e-9), and both satisfy Liouville's formula.
#[test]
fn middle_branch_is_unstable_and_hill_agrees_with_floquet() {
    for (d, range, hill_floquet) in [
        (
            samples::nlvib_duffing(),
            samples::NLVIB_OMEGA_RANGE,
            tol::HILL_FLOQUET_NLVIB,
        ),
        (
            samples::paper_forced_damped(),
            samples::PAPER_FRC_OMEGA_RANGE,
            tol::HILL_FLOQUET_PAPER,
        ),
    ] {
        let r = frc(&d, range, 13);
        // the curve points nearest to the folds (in W and amp1) delimit the middle branch
        let nearest = |w: f64, a: f64| {
            (0..r.curve.len())
                .min_by(|&i, &j| {
                    let d = |k: usize| {
                        (r.curve[k].omega - w).abs() + (r.curve[k].amp1 - a).abs() / r.peak.amp1
                    };
                    d(i).total_cmp(&d(j))
                })
                .unwrap()
        };
        let iu = nearest(r.folds[0].omega, r.folds[0].amp1);
        let id = nearest(r.folds[1].omega, r.folds[1].amp1);
        assert!(iu + 3 < id);
        let c = d.damping();
        for (i, p) in r.curve.iter().enumerate() {
            if i.abs_diff(iu) > 1 && i.abs_diff(id) > 1 {
                let middle = i > iu && i < id;
                assert_eq!(p.stable, !middle, "W = {} (point {i})", p.omega);
            }
            let diff = p.floquet_difference.unwrap();
            assert!(diff < hill_floquet, "W = {}: {diff:e}", p.omega);
            let m = p.multipliers;
            let prod = (
                m[0][0] * m[1][0] - m[0][1] * m[1][1],
                m[0][0] * m[1][1] + m[0][1] * m[1][0],
            );
            let liouville = (-c * TAU / p.omega).exp();
            assert!(rel(prod.0, liouville) < tol::LIOUVILLE && prod.1.abs() < 1e-12);
        }
    }
}

/// The HB backbone at H = 25 equals the exact elliptic frequency to rounding, and the period
/// quadrature equals it too.
#[test]
fn backbone_equals_the_exact_elliptic_frequency() {
    let d = samples::paper_forced_damped();
    let osc = Oscillator::from_duffing(&d);
    let amps: Vec<f64> = (1..=30).map(|k| 0.15 * k as f64).collect();
    let bb = hb_backbone(&osc, 25, 1, &amps).unwrap();
    for (a, (w, coeffs)) in amps.iter().zip(&bb) {
        let exact = exact_frequency(1.0, 0.5, *a).unwrap();
        assert!(rel(*w, exact) < tol::BACKBONE, "A = {a}: {w} {exact}");
        assert!(rel(free_frequency(osc.restoring(), *a, 200), exact) < tol::QUADRATURE);
        // x(0) = A
        let (x0, _, _) = series_at(&Basis::odd(25).unwrap(), coeffs, 0.0);
        assert!(rel(x0, *a) < 1e-15);
    }
}

/// Shooting from the HB states converges to the same orbits (stable and unstable ones).
#[test]
fn shooting_from_hb_states_converges_to_the_same_orbits() {
    let d = samples::nlvib_duffing();
    let osc = Oscillator::from_duffing(&d);
    let r = frc(&d, samples::NLVIB_OMEGA_RANGE, 13);
    let scale = r.peak.max_abs_x;
    let mut unstable = 0;
    for p in r.curve.iter().step_by(3) {
        let o = shoot(&osc, p.omega, State { x: p.x0, v: p.v0 }, 4096).unwrap();
        let e = (o.x0 - p.x0).abs().max((o.v0 - p.v0).abs() / p.omega) / scale;
        assert!(e < tol::SHOOTING_ORBIT, "W = {}: {e:e}", p.omega);
        unstable += usize::from(!p.stable);
    }
    assert!(unstable >= 3);
}

/// The harmonic-balance error against shooting falls geometrically with H (fold frequency of
/// the paper's damped case: each step H -> H + 2 gains at least a factor 10).
#[test]
fn fold_error_falls_geometrically_with_h() {
    let d = samples::paper_forced_damped();
    let osc = Oscillator::from_duffing(&d);
    let r = frc(&d, samples::PAPER_FRC_OMEGA_RANGE, 13);
    let f = &r.folds[0];
    let (x0, d1, _) = series_at(&Basis::odd(13).unwrap(), &f.coeffs, 0.0);
    let exact = shooting_fold(
        &osc,
        f.omega,
        State {
            x: x0,
            v: d1 * f.omega,
        },
        4096,
    )
    .unwrap()
    .omega;
    let errs: Vec<f64> = [1, 3, 5, 7]
        .iter()
        .map(|&h| (frc(&d, samples::PAPER_FRC_OMEGA_RANGE, h).folds[0].omega - exact).abs())
        .collect();
    // least-squares slope of log10(error) against H
    let hs = [1.0, 3.0, 5.0, 7.0];
    let ly: Vec<f64> = errs.iter().map(|e| e.log10()).collect();
    let (mh, my) = (hs.iter().sum::<f64>() / 4.0, ly.iter().sum::<f64>() / 4.0);
    let slope = hs
        .iter()
        .zip(&ly)
        .map(|(h, y)| (h - mh) * (y - my))
        .sum::<f64>()
        / hs.iter().map(|h| (h - mh) * (h - mh)).sum::<f64>();
    assert!(slope < -0.5, "errors {errs:?}, slope {slope}");
    for w in errs.windows(2) {
        assert!(w[1] < 0.1 * w[0], "{errs:?}");
    }
}

/// The analytic Jacobian equals central differences of the residual, for the cubic and for the
/// exact geometric and set-down tendon forces of the MIT/NREL TLP.
#[test]
fn analytic_jacobian_matches_finite_differences() {
    fn check<R: RestoringForce + Clone>(osc: &Oscillator<R>, basis: Basis, amp: f64, omega: f64) {
        let mut hb = HarmonicBalance::new(osc, basis.clone(), 4);
        let n = basis.len();
        let coeffs: Vec<f64> = (0..n)
            .map(|i| amp * (0.7 / (1.0 + i as f64)) * if i % 3 == 0 { -1.0 } else { 1.0 })
            .collect();
        let mut r = vec![0.0; n];
        let mut jx = Mat::zeros(n, n);
        let mut jw = vec![0.0; n];
        hb.evaluate(&coeffs, omega, &mut r, Some(&mut jx), Some(&mut jw));
        let scale = jx.get(0, 0).abs().max(omega * omega);
        for j in 0..=n {
            let h = if j < n { 1e-5 * amp } else { 1e-6 * omega };
            let (mut cp, mut cm) = (coeffs.clone(), coeffs.clone());
            let (mut wp, mut wm) = (omega, omega);
            if j < n {
                cp[j] += h;
                cm[j] -= h;
            } else {
                wp += h;
                wm -= h;
            }
            let (mut rp, mut rm) = (vec![0.0; n], vec![0.0; n]);
            hb.evaluate(&cp, wp, &mut rp, None, None);
            hb.evaluate(&cm, wm, &mut rm, None, None);
            for i in 0..n {
                let fd = (rp[i] - rm[i]) / (2.0 * h);
                let an = if j < n { jx.get(i, j) } else { jw[i] };
                let s = if j < n { scale } else { scale * amp };
                assert!((fd - an).abs() < 1e-7 * s, "({i}, {j}): {fd} {an}");
            }
        }
    }
    let d = samples::paper_forced_damped();
    check(
        &Oscillator::from_duffing(&d),
        Basis::odd(7).unwrap(),
        1.0,
        1.3,
    );
    check(
        &Oscillator::from_duffing(&d),
        Basis::all(6).unwrap(),
        1.0,
        1.3,
    );
    let p = mit_platform();
    for model in [TendonModel::Geometric, TendonModel::SetDown] {
        let g = p.restoring(model).unwrap();
        let osc = Oscillator::new(g, 0.01, 0.1).unwrap();
        check(&osc, Basis::odd(7).unwrap(), 10.0, 0.2);
        check(&osc, Basis::all(4).unwrap(), 10.0, 0.2);
    }
}

fn mit_platform() -> tlp_surge::model::Platform {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml");
    Case::from_path(path).unwrap().platform().clone()
}

/// The exact tendon forces go through AFT: the MIT/NREL TLP's curve (setdown and geometric, 5 %
/// damping, F = 1 MN) has folds equal to the shooting folds, and HB orbits equal shooting orbits.
#[test]
fn tendon_models_through_aft_match_shooting() {
    let p = mit_platform();
    for model in [TendonModel::Geometric, TendonModel::SetDown] {
        let g = p.restoring(model).unwrap();
        let wn = g.tangent(0.0).sqrt();
        let osc = Oscillator::new(g, 2.0 * 0.05 * wn, 1.0e6 / p.mass_kg()).unwrap();
        let mut c = FrcConfig::new(0.5 * wn, 3.0 * wn);
        c.harmonics = Harmonics::Fixed(15);
        c.oversampling = 4;
        c.backbone_points = 10;
        let r = frequency_response(&osc, &c).unwrap();
        assert_eq!(r.folds.len(), 2, "{model}");
        let basis = Basis::odd(15).unwrap();
        for f in &r.folds {
            let (x0, d1, _) = series_at(&basis, &f.coeffs, 0.0);
            let o = shooting_fold(
                &osc,
                f.omega,
                State {
                    x: x0,
                    v: d1 * f.omega,
                },
                4096,
            )
            .unwrap();
            assert!(
                rel(o.omega, f.omega) < 1e-9,
                "{model}: {} {}",
                o.omega,
                f.omega
            );
        }
        assert!(r.max_floquet_difference.unwrap() < 1e-8, "{model}");
        for b in &r.backbone {
            assert!(rel(b.omega, b.omega_exact) < 1e-9, "{model}: {b:?}");
        }
    }
}

/// `Harmonics::Auto` stops at the first H whose change from H - 2 is within the tolerance; the
/// changes fall.
#[test]
fn automatic_harmonics_converge() {
    let d = samples::nlvib_duffing();
    let osc = Oscillator::from_duffing(&d);
    let mut c = FrcConfig::new(0.5, 1.6);
    c.harmonics = Harmonics::Auto {
        tol: 1e-10,
        max: 31,
    };
    c.backbone_points = 0;
    c.floquet_check = false;
    let r = frequency_response(&osc, &c).unwrap();
    let ch: Vec<f64> = r.convergence.iter().map(|r| r.change).collect();
    assert!(
        *ch.last().unwrap() <= 1e-10 * r.peak.max_abs_x.max(1.0),
        "{ch:?}"
    );
    assert!(ch[..ch.len() - 1]
        .iter()
        .all(|&v| v > 1e-10 * r.peak.max_abs_x.max(1.0)));
    assert_eq!(r.harmonics, 1 + 2 * ch.len());
    assert!(ch.windows(2).all(|w| w[1] < w[0]), "{ch:?}");
    c.harmonics = Harmonics::Auto { tol: 1e-10, max: 3 };
    assert!(matches!(
        frequency_response(&osc, &c),
        Err(ResponseError::HarmonicsNotConverged { harmonics: 3, .. })
    ));
}

/// Up-sweeps jump at the upper fold, down-sweeps at the lower one, within 1e-3 wn; the steady
/// states lie on the stable branches of the curve.
#[test]
fn sweeps_jump_at_the_folds() {
    let d = samples::nlvib_duffing();
    let osc = Oscillator::from_duffing(&d);
    let r = frc(&d, samples::NLVIB_OMEGA_RANGE, 13);
    let folds: Vec<f64> = r.folds.iter().map(|f| f.omega).collect();
    let cfg = SweepConfig {
        points: 40,
        ..Default::default()
    };
    let s = sweeps(&osc, 0.5, 1.6, &folds, &cfg).unwrap();
    assert_eq!(s.unsteady, 0);
    assert_eq!(s.jumps.len(), 2, "{:?}", s.jumps);
    let up = s.jumps.iter().find(|j| j.direction == "up").unwrap();
    let down = s.jumps.iter().find(|j| j.direction == "down").unwrap();
    let (fu, fd) = (r.folds[0].omega, r.folds[1].omega);
    assert!(up.from_omega <= fu && up.to_omega >= fu && up.to_omega - up.from_omega < 1e-3);
    assert!(down.from_omega >= fd && down.to_omega <= fd && down.from_omega - down.to_omega < 1e-3);
    // the up-sweep just below the upper fold is on the upper branch
    let last = s.up.iter().rfind(|p| p.omega <= fu).unwrap();
    assert!((last.amp1 - r.folds[0].amp1).abs() < 0.05 * r.folds[0].amp1);
}

#[test]
fn invalid_configurations_name_the_field() {
    let d = samples::nlvib_duffing();
    let osc = Oscillator::from_duffing(&d);
    let msg = |c: FrcConfig| frequency_response(&osc, &c).unwrap_err().to_string();
    assert!(msg(FrcConfig::new(1.0, 1.0)).contains("to = 1"));
    assert!(msg(FrcConfig::new(-1.0, 1.0)).contains("from = -1"));
    assert!(msg(FrcConfig::new(f64::NAN, 1.0)).contains("from = NaN"));
    let mut c = FrcConfig::new(0.5, 1.0);
    c.harmonics = Harmonics::Fixed(4);
    assert!(msg(c).contains("harmonics = 4"));
    c.harmonics = Harmonics::Auto { tol: 0.0, max: 9 };
    assert!(msg(c).contains("tol = 0"));
    let free = osc.with_force(0.0);
    assert!(frequency_response(&free, &FrcConfig::new(0.5, 1.0))
        .unwrap_err()
        .to_string()
        .contains("force = 0"));
    assert!(Oscillator::new(Cubic::new(-1.0, 0.1), 0.1, 1.0).is_err());
    assert!(Oscillator::new(Cubic::new(1.0, 0.1), f64::INFINITY, 1.0).is_err());
}

/// Floquet by DOP853 at a point agrees with shooting's RK4 monodromy (two integrators).
#[test]
fn floquet_and_shooting_multipliers_agree() {
    let d = samples::paper_forced_damped();
    let osc = Oscillator::from_duffing(&d);
    let r = frc(&d, samples::PAPER_FRC_OMEGA_RANGE, 15);
    let basis = Basis::odd(15).unwrap();
    for p in r.curve.iter().step_by(7) {
        let f = floquet(&osc, &basis, &p.coeffs, p.omega).unwrap();
        let o = shoot(&osc, p.omega, State { x: p.x0, v: p.v0 }, 4096).unwrap();
        let mut a = [f.multipliers[0], f.multipliers[1]];
        let mut b = o.multipliers;
        a.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)));
        b.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)));
        for (x, y) in a.iter().zip(&b) {
            assert!(
                (x.0 - y.0).hypot(x.1 - y.1) < 1e-9,
                "W = {}: {a:?} {b:?}",
                p.omega
            );
        }
    }
}
