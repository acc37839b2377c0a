//! Integrators against references that share no code with them: closed forms of the linear
//! oscillator (free, damped, forced), the exact Duffing solution x = A cn(w t, m) computed here
//! with a local AGM routine, a different integrator, and the energy invariant.

use tlp_surge::eom::{Duffing, DuffingParams, EquationOfMotion, State};
use tlp_surge::solve::integrate::{integrate, IntegrateError, IntegratorConfig, Method, Solution};
use tlp_surge::solve::{OutputGrid, Trajectory};

// ---------------------------------------------------------------------------------------------
// Tolerances (one place).

/// Band around the nominal order of a fixed-step method (Heun and Verlet).
const ORDER_BAND_2: f64 = 0.15;
/// Band around the nominal order of RK4.
const ORDER_BAND_4: f64 = 0.2;
/// DOP853 global error over [0, 1000] s of the linear oscillator, as a multiple of rtol times
/// the amplitude. The tolerance is local (per step) and the phase error grows linearly in time:
/// measured 105 rtol at t = 1000 s (1.048e-8 at rtol 1e-10), the same as scipy's
/// `solve_ivp(method="DOP853")` on the same problem (1.048e-8).
const DOP853_TOL_MULTIPLE: f64 = 150.0;
/// DOP853 global error over [0, 200] s of the paper's Duffing case, as a multiple of the
/// tolerance: measured 97-390 for tol = 1e-10..1e-6.
const DOP853_DUFFING_TOL_MULTIPLE: f64 = 500.0;

// ---------------------------------------------------------------------------------------------
// References and helpers.

fn duffing(p: DuffingParams) -> tlp_surge::eom::SurgeEquation<tlp_surge::eom::Cubic> {
    Duffing::new(p).unwrap().equation()
}

/// Free linear oscillator x'' + 2 zeta wn x' + wn^2 x = 0 from x = amp, v = 0:
/// x = e^{-zeta wn t} (A cos(wd t) + (zeta wn A / wd) sin(wd t)),
/// v = -(wn^2 A / wd) e^{-zeta wn t} sin(wd t), wd = wn sqrt(1 - zeta^2).
fn linear_free(wn: f64, zeta: f64, amp: f64, t: f64) -> (f64, f64) {
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let sigma = zeta * wn;
    let e = (-sigma * t).exp();
    let (s, c) = (wd * t).sin_cos();
    (
        e * (amp * c + sigma * amp / wd * s),
        -wn * wn * amp / wd * e * s,
    )
}

/// Undamped linear oscillator x'' + wn^2 x = f cos(W t) from rest (W != wn):
/// x = f / (wn^2 - W^2) (cos W t - cos wn t).
fn linear_forced(wn: f64, f: f64, w: f64, t: f64) -> (f64, f64) {
    let k = f / (wn * wn - w * w);
    (
        k * ((w * t).cos() - (wn * t).cos()),
        k * (-w * (w * t).sin() + wn * (wn * t).sin()),
    )
}

/// Jacobi cn(u | m) by the arithmetic-geometric mean (Abramowitz & Stegun 16.4), 0 <= m < 1.
fn jacobi_cn(u: f64, m: f64) -> f64 {
    let mut a = [0.0_f64; 16];
    let mut c = [0.0_f64; 16];
    a[0] = 1.0;
    let mut b = (1.0 - m).sqrt();
    c[0] = m.sqrt();
    let mut n = 0;
    while c[n].abs() > 1e-16 && n < 15 {
        let an = a[n];
        a[n + 1] = 0.5 * (an + b);
        c[n + 1] = 0.5 * (an - b);
        b = (an * b).sqrt();
        n += 1;
    }
    let mut phi = (1u64 << n) as f64 * a[n] * u;
    for k in (1..=n).rev() {
        phi = 0.5 * (phi + (c[k] / a[k] * phi.sin()).asin());
    }
    phi.cos()
}

/// Exact free Duffing motion x'' + wn^2 x + eps x^3 = 0, x(0) = A, v(0) = 0, eps >= 0:
/// x = A cn(w t | m), w^2 = wn^2 + eps A^2, m = eps A^2 / (2 w^2).
fn duffing_exact(wn: f64, eps: f64, amp: f64, t: f64) -> f64 {
    let w = (wn * wn + eps * amp * amp).sqrt();
    let m = eps * amp * amp / (2.0 * w * w);
    amp * jacobi_cn(w * t, m)
}

/// Least-squares slope of log(err) against log(h).
fn slope(hs: &[f64], errs: &[f64]) -> f64 {
    assert_eq!(hs.len(), errs.len());
    let n = hs.len() as f64;
    let lx: Vec<f64> = hs.iter().map(|h| h.ln()).collect();
    let ly: Vec<f64> = errs.iter().map(|e| e.ln()).collect();
    let mx = lx.iter().sum::<f64>() / n;
    let my = ly.iter().sum::<f64>() / n;
    let num: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let den: f64 = lx.iter().map(|x| (x - mx).powi(2)).sum();
    num / den
}

/// Largest |x - x_ref| + |v - v_ref| over the trajectory.
fn max_error(tr: &Trajectory, reference: impl Fn(f64) -> (f64, f64)) -> f64 {
    (0..tr.len())
        .map(|k| {
            let (x, v) = reference(tr.t[k]);
            (tr.x[k] - x).abs() + (tr.v[k] - v).abs()
        })
        .fold(0.0, f64::max)
}

fn run<E: EquationOfMotion>(
    eom: &E,
    x0: f64,
    duration: f64,
    output_dt: f64,
    config: IntegratorConfig,
) -> Solution {
    let grid = OutputGrid::new(duration, output_dt).unwrap();
    integrate(eom, State::new(x0, 0.0).unwrap(), &grid, &config).unwrap()
}

fn fixed(method: Method, dt: f64) -> IntegratorConfig {
    IntegratorConfig {
        method,
        dt,
        ..Default::default()
    }
}

fn adaptive(rtol: f64, atol: f64) -> IntegratorConfig {
    IntegratorConfig {
        method: Method::Dop853,
        rtol,
        atol,
        ..Default::default()
    }
}

/// Observed order of `method` on `eom` against `reference` over 4 step sizes.
fn observed_order<E: EquationOfMotion>(
    eom: &E,
    method: Method,
    dts: &[f64],
    output_dt: f64,
    duration: f64,
    reference: impl Fn(f64) -> (f64, f64) + Copy,
) -> (f64, Vec<f64>) {
    let errs: Vec<f64> = dts
        .iter()
        .map(|&dt| {
            let sol = run(
                eom,
                reference(0.0).0,
                duration,
                output_dt,
                fixed(method, dt),
            );
            max_error(&sol.trajectory, reference)
        })
        .collect();
    let p = slope(dts, &errs);
    eprintln!("{method}: dts {dts:?} errors {errs:?} observed order {p:.3}");
    (p, errs)
}

// ---------------------------------------------------------------------------------------------
// Observed orders of the fixed-step methods.

const ALIGNED_DTS: [f64; 4] = [0.05, 0.025, 0.0125, 0.00625];
/// Step sizes that are not divisors of the output spacing 0.1 s: every sample is interpolated.
const UNALIGNED_DTS: [f64; 4] = [0.07, 0.035, 0.0175, 0.00875];

#[test]
fn heun_is_second_order() {
    for zeta in [0.0, 0.05] {
        let eom = duffing(DuffingParams::free(1.0, 0.0).with_zeta(zeta));
        let reference = |t| linear_free(1.0, zeta, 1.0, t);
        for dts in [ALIGNED_DTS, UNALIGNED_DTS] {
            let (p, errs) = observed_order(&eom, Method::Heun, &dts, 0.1, 20.0, reference);
            assert!(
                (p - 2.0).abs() < ORDER_BAND_2,
                "Heun order {p} (zeta {zeta}, errors {errs:?})"
            );
        }
    }
}

#[test]
fn rk4_is_fourth_order() {
    for zeta in [0.0, 0.05] {
        let eom = duffing(DuffingParams::free(1.0, 0.0).with_zeta(zeta));
        let reference = |t| linear_free(1.0, zeta, 1.0, t);
        let dts = [0.2, 0.1, 0.05, 0.025];
        let (p, errs) = observed_order(&eom, Method::Rk4, &dts, 0.2, 20.0, reference);
        assert!(
            (p - 4.0).abs() < ORDER_BAND_4,
            "RK4 order {p} (zeta {zeta}, errors {errs:?})"
        );
    }
}

#[test]
fn verlet_is_second_order() {
    let eom = duffing(DuffingParams::free(1.0, 0.0));
    let reference = |t| linear_free(1.0, 0.0, 1.0, t);
    for dts in [ALIGNED_DTS, UNALIGNED_DTS] {
        let (p, errs) = observed_order(&eom, Method::Symplectic, &dts, 0.1, 20.0, reference);
        assert!(
            (p - 2.0).abs() < ORDER_BAND_2,
            "Verlet order {p} (errors {errs:?})"
        );
    }
}

#[test]
fn yoshida4_is_fourth_order() {
    let coarse = [0.2, 0.1, 0.05, 0.025];
    let eom = duffing(DuffingParams::free(1.0, 0.0));
    let reference = |t| linear_free(1.0, 0.0, 1.0, t);
    let (p, errs) = observed_order(&eom, Method::Yoshida4, &coarse, 0.2, 20.0, reference);
    assert!(
        (p - 4.0).abs() < ORDER_BAND_4,
        "Yoshida4 order {p} (errors {errs:?})"
    );
    // Interpolated output (dt does not divide 0.2 s).
    let unaligned = [0.14, 0.07, 0.035, 0.0175];
    let (p, errs) = observed_order(&eom, Method::Yoshida4, &unaligned, 0.2, 20.0, reference);
    assert!(
        (p - 4.0).abs() < ORDER_BAND_4,
        "Yoshida4 interpolated order {p} ({errs:?})"
    );
    // Forced: explicit time dependence through the substeps.
    let eom = duffing(DuffingParams::forced(1.0, 0.0, 1.0, 2.0));
    let reference = |t| linear_forced(1.0, 1.0, 2.0, t);
    let (p, errs) = observed_order(&eom, Method::Yoshida4, &coarse, 0.2, 20.0, reference);
    assert!(
        (p - 4.0).abs() < ORDER_BAND_4,
        "Yoshida4 forced order {p} ({errs:?})"
    );
}

/// The quintic Hermite dense output does not degrade the order of RK4 (the most accurate
/// fixed-step method): with every sample interpolated the slope is still 4, and the error is
/// no larger than a small multiple of the step-end error.
#[test]
fn interpolation_keeps_rk4_order() {
    let eom = duffing(DuffingParams::free(1.0, 0.0).with_zeta(0.05));
    let reference = |t| linear_free(1.0, 0.05, 1.0, t);
    let dts = [0.14, 0.07, 0.035, 0.0175];
    let (p, errs) = observed_order(&eom, Method::Rk4, &dts, 0.1, 20.0, reference);
    assert!(
        (p - 4.0).abs() < ORDER_BAND_4,
        "RK4 interpolated order {p} ({errs:?})"
    );
    // Same steps, output on the step ends only (output_dt = 2 dt... use dt itself).
    for (&dt, &e_interp) in dts.iter().zip(&errs) {
        let sol = run(&eom, 1.0, 20.0, dt, fixed(Method::Rk4, dt));
        let e_nodes = max_error(&sol.trajectory, reference);
        assert!(
            e_interp < 2.0 * e_nodes,
            "dt {dt}: interpolated {e_interp} vs nodes {e_nodes}"
        );
    }
}

/// Forcing makes the acceleration time dependent: checks the stage times.
#[test]
fn forced_linear_case_orders_and_accuracy() {
    let eom = duffing(DuffingParams::forced(1.0, 0.0, 1.0, 2.0));
    let reference = |t| linear_forced(1.0, 1.0, 2.0, t);
    let (p, errs) = observed_order(
        &eom,
        Method::Rk4,
        &[0.2, 0.1, 0.05, 0.025],
        0.2,
        20.0,
        reference,
    );
    assert!(
        (p - 4.0).abs() < ORDER_BAND_4,
        "RK4 forced order {p} ({errs:?})"
    );
    let (p, errs) = observed_order(&eom, Method::Heun, &ALIGNED_DTS, 0.1, 20.0, reference);
    assert!(
        (p - 2.0).abs() < ORDER_BAND_2,
        "Heun forced order {p} ({errs:?})"
    );
    let (p, errs) = observed_order(&eom, Method::Symplectic, &ALIGNED_DTS, 0.1, 20.0, reference);
    assert!(
        (p - 2.0).abs() < ORDER_BAND_2,
        "Verlet forced order {p} ({errs:?})"
    );

    let sol = run(&eom, 0.0, 100.0, 0.01, adaptive(1e-10, 1e-12));
    let e = max_error(&sol.trajectory, reference);
    assert!(e < DOP853_TOL_MULTIPLE * 1e-10, "DOP853 forced error {e}");
}

// ---------------------------------------------------------------------------------------------
// DOP853.

#[test]
fn dop853_linear_and_damped_within_tolerance_over_1000_s() {
    let rtol = 1e-10;
    for zeta in [0.0, 0.02] {
        let eom = duffing(DuffingParams::free(1.0, 0.0).with_zeta(zeta));
        let sol = run(&eom, 1.0, 1000.0, 0.01, adaptive(rtol, 1e-12));
        let e = max_error(&sol.trajectory, |t| linear_free(1.0, zeta, 1.0, t));
        assert!(
            e < DOP853_TOL_MULTIPLE * rtol,
            "zeta {zeta}: max error {e} over [0, 1000] s ({:?})",
            sol.stats
        );
    }
}

/// Error against the exact cn solution of the paper's Duffing case scales like the tolerance.
#[test]
fn dop853_error_scales_with_tolerance() {
    let eom = duffing(DuffingParams::free(1.0, 0.5));
    let tols = [1e-6, 1e-7, 1e-8, 1e-9, 1e-10];
    let errs: Vec<f64> = tols
        .iter()
        .map(|&tol| {
            let sol = run(&eom, 1.0, 200.0, 0.05, adaptive(tol, tol * 1e-2));
            let tr = &sol.trajectory;
            (0..tr.len())
                .map(|k| (tr.x[k] - duffing_exact(1.0, 0.5, 1.0, tr.t[k])).abs())
                .fold(0.0, f64::max)
        })
        .collect();
    let p = slope(&tols, &errs);
    assert!((0.8..1.3).contains(&p), "error ~ tol^{p} ({errs:?})");
    for (&tol, &e) in tols.iter().zip(&errs) {
        assert!(
            e < DOP853_DUFFING_TOL_MULTIPLE * tol,
            "tol {tol}: error {e}"
        );
    }
}

/// The paper's nonlinear case: DOP853 at rtol 1e-12, RK4 at h = 1e-3 and the exact cn solution
/// agree.
#[test]
fn duffing_rk4_dop853_and_exact_agree() {
    let eom = duffing(DuffingParams::free(1.0, 0.5));
    let rk4 = run(&eom, 1.0, 100.0, 0.1, fixed(Method::Rk4, 1e-3));
    let dop = run(&eom, 1.0, 100.0, 0.1, adaptive(1e-12, 1e-14));
    let (a, b) = (&rk4.trajectory, &dop.trajectory);
    let mut diff: f64 = 0.0;
    let mut exact_err: f64 = 0.0;
    for k in 0..a.len() {
        diff = diff.max((a.x[k] - b.x[k]).abs() + (a.v[k] - b.v[k]).abs());
        exact_err = exact_err.max((b.x[k] - duffing_exact(1.0, 0.5, 1.0, b.t[k])).abs());
    }
    assert!(diff < 1e-9, "RK4 vs DOP853: {diff}");
    assert!(exact_err < 1e-10, "DOP853 vs cn: {exact_err}");
}

/// A tiny absolute tolerance asks for a first step of about 1e-14 s at t = 0: it is taken (the
/// underflow test is relative to t, as in Hairer's code), and the run is as accurate as the
/// relative tolerance asks. Before, it failed with "step size underflow at t = 0".
#[test]
fn dop853_tiny_atol_starts_at_t_zero() {
    let eom = duffing(DuffingParams::free(1.0, 0.5));
    for atol in [1e-24, 1e-30] {
        let dop = run(&eom, 1.0, 20.0, 0.1, adaptive(1e-10, atol));
        let b = &dop.trajectory;
        let err = (0..b.len())
            .map(|k| (b.x[k] - duffing_exact(1.0, 0.5, 1.0, b.t[k])).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-9, "atol {atol}: DOP853 vs cn: {err}");
    }
}

// ---------------------------------------------------------------------------------------------
// Energy.

fn energy_errors<E: EquationOfMotion>(eom: &E, tr: &Trajectory) -> Vec<f64> {
    let e0 = eom.energy(tr.x[0], tr.v[0]).unwrap();
    (0..tr.len())
        .map(|k| (eom.energy(tr.x[k], tr.v[k]).unwrap() - e0) / e0)
        .collect()
}

/// Verlet (h = T / 60) and Yoshida4 (h = T / 30) over 1e5 periods of the paper's Duffing
/// oscillator (6e6 and 3e6 steps, about a second in a debug build) and Heun over 100 periods at
/// h = T / 60: the symplectic energy errors stay bounded and do not drift (measured max |dE/E|
/// 2.6e-3 and 6.7e-4, the same in the first and the last 1% of the run), Heun's grows
/// (5.6e-2 after 25 periods, 0.26 after 100).
#[test]
fn verlet_energy_bounded_heun_drifts() {
    symplectic_energy_check(Method::Symplectic, 60.0, 1e5, 5e-3);
    symplectic_energy_check(Method::Yoshida4, 30.0, 1e5, 1e-3);

    let eom = duffing(DuffingParams::free(1.0, 0.5));
    let period = duffing_period();
    let dt = period / 60.0;
    let heun = run(&eom, 1.0, 100.0 * period, period, fixed(Method::Heun, dt));
    let de = energy_errors(&eom, &heun.trajectory);
    let n = de.len();
    assert!(
        de[n - 1] > 4.0 * de[n / 4] && de[n / 4] > 0.0,
        "Heun drift {:?}",
        &de[n - 3..]
    );
    eprintln!(
        "Heun, 100 periods: dE/E at 25 periods {:.3e}, at 100 periods {:.3e}",
        de[n / 4],
        de[n - 1]
    );
    assert!(
        de[n - 1] > 1e-3,
        "Heun energy error after 100 periods {}",
        de[n - 1]
    );
}

/// Period of the paper's Duffing case by the exact cn period 4 K(m) / w (AGM).
fn duffing_period() -> f64 {
    let w = (1.0_f64 + 0.5).sqrt();
    let m = 0.5 / (2.0 * w * w);
    let (mut a, mut b) = (1.0_f64, (1.0 - m).sqrt());
    while (a - b).abs() > 1e-16 {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    4.0 * std::f64::consts::FRAC_PI_2 / a / w
}

/// Energy of `method` at h = T / `steps_per_period` over `periods` periods of the paper's
/// Duffing case: bounded by `bound` (relative) and not drifting.
fn symplectic_energy_check(method: Method, steps_per_period: f64, periods: f64, bound: f64) {
    let eom = duffing(DuffingParams::free(1.0, 0.5));
    let period = duffing_period();
    let dt = period / steps_per_period;
    let sol = run(
        &eom,
        1.0,
        periods * period,
        0.37 * period,
        fixed(method, dt),
    );
    let de = energy_errors(&eom, &sol.trajectory);
    let n = de.len();
    let window = |r: std::ops::Range<usize>| de[r].iter().fold(0.0_f64, |m, e| m.max(e.abs()));
    let first = window(0..n / 100);
    let last = window(n - n / 100..n);
    let all = window(0..n);
    eprintln!(
        "{method}, {periods:e} periods, {} steps: max |dE/E| {all:.3e}, first 1% {first:.3e}, last 1% {last:.3e}",
        sol.stats.steps
    );
    // Bounded, and the late oscillation is no larger than the early one.
    assert!(all < bound, "{method} energy error {all}");
    assert!(
        last < 1.2 * first,
        "{method} energy drift: first {first}, last {last}"
    );
}

// ---------------------------------------------------------------------------------------------
// Statistics, grid, errors.

#[test]
fn stats_are_consistent() {
    let eom = duffing(DuffingParams::free(1.0, 0.5));
    // Output on multiples of dt: no interpolation, rhs = 1 + k steps.
    for (method, k) in [
        (Method::Heun, 2),
        (Method::Rk4, 4),
        (Method::Symplectic, 1),
        (Method::Yoshida4, 3),
    ] {
        let sol = run(&eom, 1.0, 10.0, 0.1, fixed(method, 0.01));
        let s = sol.stats;
        assert_eq!(s.steps, 1000, "{method}");
        assert_eq!(s.accepted_steps, s.steps);
        assert_eq!(s.rejected_steps, 0);
        assert_eq!(s.rhs_evaluations, 1 + k * s.steps, "{method}: {s:?}");
        assert_eq!(s.output_evaluations + s.dense_evaluations, 0, "{method}");
    }
    // Interpolated output: one more evaluation per sample (the acceleration column).
    let sol = run(&eom, 1.0, 10.0, 0.1, fixed(Method::Rk4, 0.03));
    let s = sol.stats;
    assert_eq!(s.steps, 334);
    let interpolated = sol.trajectory.len() as u64 - 1 - 33; // t = 0 and 0.3, 0.6, .., 9.9 s
    assert_eq!(s.output_evaluations, interpolated, "{s:?}");
    assert_eq!(s.dense_evaluations, 0);
    assert_eq!(s.rhs_evaluations, 1 + 4 * s.steps, "{s:?}");
    assert_eq!(s.total_evaluations(), 1 + 4 * s.steps + interpolated);

    // DOP853 with output every 0.5 s: steps of about 0.17 s, so some steps contain a grid time
    // and some do not; every count is checked against an independent tally of the trajectory.
    let sol = run(&eom, 1.0, 100.0, 0.5, adaptive(1e-10, 1e-12));
    let s = sol.stats;
    assert_eq!(s.accepted_steps + s.rejected_steps, s.steps);
    assert!(s.steps > 10 && s.rejected_steps < s.steps / 5, "{s:?}");
    // Hairer's count: 2 at the start, 11 stages per attempt, the end only when accepted.
    assert_eq!(
        s.rhs_evaluations,
        2 + 11 * s.steps + s.accepted_steps,
        "{s:?}"
    );
    // Every grid time after t = 0 is interpolated except the last, which is a step end.
    assert_eq!(
        s.output_evaluations,
        sol.trajectory.len() as u64 - 2,
        "{s:?}"
    );
    // Three dense stages per step that holds an interior grid time: at most one per sample.
    assert_eq!(s.dense_evaluations % 3, 0);
    assert!(s.dense_evaluations <= 3 * s.output_evaluations, "{s:?}");
    assert!(
        s.dense_evaluations >= 3 * (s.output_evaluations / 2),
        "{s:?}"
    );
}

/// The step counts of Hairer's DOP853 (a port of `dop853.f`'s step loop run by the review that
/// filed issue 7) on the paper's free case, rtol 1e-10, atol 1e-12, over 1000 s, and the
/// evaluation counts that follow from them: 2 + 11 steps + accepted = 75,685 for the stepping,
/// which is what `dop853.f` reports as NFCN (scipy evaluates the end of rejected steps too and
/// reports 2 + 12 steps + 12 = 76,070, the 12 for its dense output at the end).
#[test]
fn dop853_step_counts_equal_hairers_on_the_paper_case() {
    let eom = tlp_surge::samples::paper_free().equation();
    let grid = OutputGrid::new(1000.0, 0.01).unwrap();
    let sol = integrate(
        &eom,
        tlp_surge::samples::paper_free_state(),
        &grid,
        &adaptive(1e-10, 1e-12),
    )
    .unwrap();
    let s = sol.stats;
    assert_eq!(
        (s.steps, s.accepted_steps, s.rejected_steps),
        (6338, 5965, 373)
    );
    assert_eq!(s.rhs_evaluations, 75_685);
    assert_eq!(s.rhs_evaluations, 2 + 11 * s.steps + s.accepted_steps);
    // Steps of about 0.17 s contain interior grid times at output_dt = 0.01 s: three dense
    // stages each, for all but the first step (the initial-step estimate, below 0.01 s).
    assert_eq!(s.dense_evaluations, 3 * (s.accepted_steps - 1));
    assert_eq!(s.output_evaluations, grid.len() as u64 - 2);
}

#[test]
fn grid_times_are_exact_and_acceleration_is_consistent() {
    let eom = duffing(DuffingParams::forced(1.0, 0.5, 1.0, 2.0));
    let grid = OutputGrid::new(12.345, 0.01).unwrap();
    for method in Method::ALL {
        let config = IntegratorConfig {
            method,
            dt: 0.0123,
            ..Default::default()
        };
        let tr = integrate(&eom, State::rest(), &grid, &config)
            .unwrap()
            .trajectory;
        assert_eq!(tr.len(), grid.len(), "{method}");
        assert_eq!(tr.output_dt.to_bits(), grid.output_dt().to_bits());
        for k in 0..tr.len() {
            assert_eq!(tr.t[k].to_bits(), grid.time(k).to_bits(), "{method} k {k}");
            let a = eom.acceleration(tr.t[k], tr.x[k], tr.v[k]);
            assert!(
                (tr.a[k] - a).abs() <= 1e-14 * (1.0 + a.abs()),
                "{method} k {k}"
            );
        }
    }
}

#[test]
fn invalid_configs_name_the_field() {
    let ok = IntegratorConfig::default();
    let cases: [(IntegratorConfig, &str); 12] = [
        (IntegratorConfig { dt: 0.0, ..ok }, "dt"),
        (IntegratorConfig { dt: -0.01, ..ok }, "dt"),
        (IntegratorConfig { dt: f64::NAN, ..ok }, "dt"),
        (
            IntegratorConfig {
                dt: f64::INFINITY,
                ..ok
            },
            "dt",
        ),
        (IntegratorConfig { rtol: 0.0, ..ok }, "rtol"),
        (IntegratorConfig { rtol: -1e-6, ..ok }, "rtol"),
        (
            IntegratorConfig {
                rtol: f64::NAN,
                ..ok
            },
            "rtol",
        ),
        (IntegratorConfig { rtol: 1.0, ..ok }, "rtol"),
        (IntegratorConfig { atol: -1e-12, ..ok }, "atol"),
        (
            IntegratorConfig {
                atol: f64::NAN,
                ..ok
            },
            "atol",
        ),
        (
            IntegratorConfig {
                atol: f64::INFINITY,
                ..ok
            },
            "atol",
        ),
        (IntegratorConfig { max_steps: 0, ..ok }, "max_steps"),
    ];
    let eom = duffing(DuffingParams::free(1.0, 0.5));
    let grid = OutputGrid::new(1.0, 0.1).unwrap();
    for (config, field) in cases {
        match config.validate() {
            Err(IntegrateError::Invalid(p)) => assert_eq!(p.name, field, "{config:?}"),
            other => panic!("{config:?}: expected Invalid({field}), got {other:?}"),
        }
        let msg = integrate(&eom, State::rest(), &grid, &config)
            .unwrap_err()
            .to_string();
        assert!(msg.starts_with(&format!("invalid {field} = ")), "{msg}");
    }
    let atol_zero = IntegratorConfig { atol: 0.0, ..ok };
    assert!(atol_zero.validate().is_ok());
    // Non-finite initial state.
    let bad = State {
        x: f64::NAN,
        v: 0.0,
    };
    match integrate(&eom, bad, &grid, &ok) {
        Err(IntegrateError::Invalid(p)) => assert_eq!(p.name, "x0"),
        other => panic!("expected Invalid(x0), got {other:?}"),
    }
}

#[test]
fn symplectic_refuses_damped_equations() {
    let eom = duffing(DuffingParams::free(1.0, 0.5).with_zeta(0.05));
    let grid = OutputGrid::new(1.0, 0.1).unwrap();
    let forced = duffing(DuffingParams::forced(1.0, 0.5, 1.0, 2.0));
    for method in [Method::Symplectic, Method::Yoshida4] {
        assert!(method.is_symplectic());
        let config = fixed(method, 0.01);
        let err = integrate(&eom, State::new(1.0, 0.0).unwrap(), &grid, &config).unwrap_err();
        assert_eq!(err, IntegrateError::SymplecticNeedsUndamped);
        assert!(err.to_string().contains("undamped"));
        // The undamped forced case is accepted.
        assert!(integrate(&forced, State::rest(), &grid, &config).is_ok());
    }
    assert!(!Method::Rk4.is_symplectic());
}

#[test]
fn max_steps_is_enforced() {
    let eom = duffing(DuffingParams::free(1.0, 0.5));
    let grid = OutputGrid::new(10.0, 0.1).unwrap();
    for method in Method::ALL {
        let config = IntegratorConfig {
            method,
            max_steps: 5,
            ..Default::default()
        };
        match integrate(&eom, State::new(1.0, 0.0).unwrap(), &grid, &config) {
            Err(IntegrateError::MaxSteps { max_steps: 5, t }) => assert!(t > 0.0 && t < 10.0),
            other => panic!("{method}: expected MaxSteps, got {other:?}"),
        }
    }
}

/// A softening spring beyond the separatrix escapes to infinity in finite time:
/// x'' = -x + x^3 from x = 2. Energy E = 2 - 4 + ... ; the escape time is below 2 s.
#[test]
fn blow_up_is_reported() {
    let eom = duffing(DuffingParams::free(1.0, -1.0));
    let grid = OutputGrid::new(10.0, 0.1).unwrap();
    let x0 = State::new(2.0, 0.0).unwrap();
    match integrate(&eom, x0, &grid, &fixed(Method::Rk4, 0.01)) {
        Err(IntegrateError::NonFinite { t }) => assert!(t > 0.1 && t < 2.0, "t = {t}"),
        other => panic!("RK4: expected NonFinite, got {other:?}"),
    }
    match integrate(&eom, x0, &grid, &adaptive(1e-10, 1e-12)) {
        Err(e @ IntegrateError::StepSizeUnderflow { t, h }) => {
            assert!(t > 0.1 && t < 2.0 && h < 1e-13, "t = {t}, h = {h}");
            let msg = e.to_string();
            assert!(
                msg.starts_with("DOP853 step size underflow at t = "),
                "{msg}"
            );
        }
        other => panic!("DOP853: expected StepSizeUnderflow, got {other:?}"),
    }
}

/// An equation returning NaN is caught at t = 0.
#[test]
fn nan_acceleration_is_reported() {
    struct Broken;
    impl EquationOfMotion for Broken {
        fn acceleration(&self, _t: f64, _x: f64, _v: f64) -> f64 {
            f64::NAN
        }
        fn is_velocity_independent(&self) -> bool {
            true
        }
    }
    let grid = OutputGrid::new(1.0, 0.1).unwrap();
    for method in Method::ALL {
        let config = IntegratorConfig {
            method,
            ..Default::default()
        };
        let err = integrate(&Broken, State::rest(), &grid, &config).unwrap_err();
        assert_eq!(err, IntegrateError::NonFinite { t: 0.0 }, "{method}");
    }
}

#[test]
fn method_names_parse_and_serialize() {
    for m in Method::ALL {
        assert_eq!(m.name().parse::<Method>().unwrap(), m);
        assert_eq!(m.to_string(), m.name());
        let json = serde_json::to_string(&m).unwrap();
        assert_eq!(json, format!("\"{}\"", m.name()));
        assert_eq!(serde_json::from_str::<Method>(&json).unwrap(), m);
    }
    assert_eq!(" RK4 ".parse::<Method>().unwrap(), Method::Rk4);
    let err = "euler".parse::<Method>().unwrap_err().to_string();
    assert!(
        err.contains("\"euler\"") && err.contains("heun, rk4, dop853, symplectic, yoshida4"),
        "{err}"
    );
}

/// The streaming driver hands over exactly the samples `integrate` keeps, bit for bit, with the
/// same statistics, for every method.
#[test]
fn streaming_gives_the_samples_integrate_keeps() {
    use tlp_surge::solve::integrate::integrate_with;
    let eom = duffing(DuffingParams::forced(1.0, 0.5, 1.0, 2.0));
    let grid = OutputGrid::new(50.0, 0.07).unwrap();
    for method in Method::ALL {
        let config = IntegratorConfig {
            method,
            dt: 0.013,
            ..Default::default()
        };
        let kept = integrate(&eom, State::rest(), &grid, &config).unwrap();
        let mut k = 0;
        let stats = integrate_with(&eom, State::rest(), &grid, &config, |s| {
            let want = kept.trajectory.get(k);
            assert_eq!(
                [s.t, s.x, s.v, s.a].map(f64::to_bits),
                [want.t, want.x, want.v, want.a].map(f64::to_bits),
                "{method} sample {k}"
            );
            k += 1;
        })
        .unwrap();
        assert_eq!(k, grid.len(), "{method}");
        assert_eq!(stats, kept.stats, "{method}");
    }
}
