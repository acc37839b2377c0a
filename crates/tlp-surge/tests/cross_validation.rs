//! Cross-validation of independently written modules: every integrator, HPM and the linear
//! solution against the exact elliptic solution, spectra against the exact frequency and
//! Fourier series, the forced HPM against DOP853, the linear closed forms against DOP853, and a
//! platform model against the normalised Duffing equation.
//!
//! Measured numbers are printed: `cargo test --release -p tlp-surge --test cross_validation --
//! --nocapture`.

use tlp_surge::case::Case;
use tlp_surge::eom::{Duffing, DuffingParams, EquationOfMotion, State};
use tlp_surge::model::TendonModel;
use tlp_surge::samples::{paper_forced, paper_free, paper_free_state, PAPER_FREE_AMPLITUDE};
use tlp_surge::solve::exact::ExactFree;
use tlp_surge::solve::hpm::forced::{HpmForced, RootSearch};
use tlp_surge::solve::hpm::free::HpmFree;
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::linear::Linear;
use tlp_surge::solve::{OutputGrid, Response, Trajectory};
use tlp_surge::spectral::{Procedure, SpectrumAnalyzer};

/// Least-squares slope of log(y) against log(x).
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let n = lx.len() as f64;
    let mx = lx.iter().sum::<f64>() / n;
    let my = ly.iter().sum::<f64>() / n;
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = lx.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

/// Max |x - x_ref| and |v - v_ref| over the samples with t <= `until` [s].
fn max_errors(traj: &Trajectory, reference: &Trajectory, until: f64) -> (f64, f64) {
    assert_eq!(traj.len(), reference.len());
    let (mut ex, mut ev) = (0.0_f64, 0.0_f64);
    for k in 0..traj.len() {
        if traj.t[k] > until + 1e-9 {
            break;
        }
        assert!((traj.t[k] - reference.t[k]).abs() < 1e-9);
        ex = ex.max((traj.x[k] - reference.x[k]).abs());
        ev = ev.max((traj.v[k] - reference.v[k]).abs());
    }
    (ex, ev)
}

fn run(
    eom: &dyn EquationOfMotion,
    initial: State,
    grid: &OutputGrid,
    config: IntegratorConfig,
) -> Trajectory {
    integrate(eom, initial, grid, &config)
        .expect("integration succeeds")
        .trajectory
}

/// Numbers in scientific notation, for the printed tables.
fn sci(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(|v| format!("{v:.3e}")).collect();
    format!("[{}]", parts.join(", "))
}

fn exact_free() -> ExactFree {
    ExactFree::new(&paper_free(), PAPER_FREE_AMPLITUDE).unwrap()
}

// ---------------------------------------------------------------------------------------------
// 1. Every method against the exact elliptic solution, paper's free case, [0, 1000] s.
// ---------------------------------------------------------------------------------------------

/// sqrt(wn² + 3 eps A²) [rad/s]: the largest tangent frequency of the paper's free case
/// (stiffness wn² + 3 eps x² at |x| = A = 1), 1.581 rad/s.
fn stiffest_frequency() -> f64 {
    (1.0_f64 + 3.0 * 0.5).sqrt()
}

/// A priori size of a fixed-step method's displacement error after `t` [s] on the free case:
/// the phase error per step of the method on x'' = -ω² x is c (ω h)^(p+1), so after t/h steps
/// the phase is off by c t ω^(p+1) h^p rad and x by about A times that. ω is taken as the
/// stiffest tangent frequency, c from the method's stability function:
/// Heun arg(1 + iθ - θ²/2) = θ + θ³/6 (c = 1/6); RK4 c = 1/120; Verlet arccos(1 - θ²/2) =
/// θ + θ³/24 (c = 1/24); Yoshida4 c = -0.066143 (phase of the composition of three Verlet
/// steps w1 θ, w0 θ, w1 θ, computed with mpmath at 40 digits and θ -> 0).
fn phase_estimate(method: Method, t: f64, h: f64) -> f64 {
    let w = stiffest_frequency();
    let (c, p) = match method {
        Method::Heun => (1.0 / 6.0, 2),
        Method::Rk4 => (1.0 / 120.0, 4),
        Method::Symplectic => (1.0 / 24.0, 2),
        Method::Yoshida4 => (0.066_143, 4),
        _ => unreachable!("fixed-step methods only"),
    };
    PAPER_FREE_AMPLITUDE * c * t * w.powi(p + 1) * h.powi(p)
}

#[test]
fn every_method_against_exact_free_over_1000_s() {
    let case = paper_free();
    let eom = case.equation();
    let exact = exact_free();
    let grid = OutputGrid::new(1000.0, 0.01).unwrap();
    let reference = exact.trajectory(&grid);
    let defaults = IntegratorConfig::default();
    println!(
        "exact frequency {:.15} rad/s, period {:.12} s, {:.2} periods in 1000 s",
        exact.frequency(),
        exact.period(),
        1000.0 / exact.period()
    );
    for method in Method::ALL {
        let traj = run(
            &eom,
            paper_free_state(),
            &grid,
            IntegratorConfig { method, ..defaults },
        );
        let (ex10, ev10) = max_errors(&traj, &reference, 10.0);
        let (ex, ev) = max_errors(&traj, &reference, 1000.0);
        println!(
            "{:<10}: [0, 10] s max|dx| {ex10:.3e} m, max|dv| {ev10:.3e} m/s; \
             [0, 1000] s max|dx| {ex:.3e} m, max|dv| {ev:.3e} m/s",
            method.name()
        );
        if method == Method::Dop853 {
            // Judged by the energy-drift law of `dop853_error_is_energy_drift_times_..` below:
            // 2.4e-7 m measured at rtol = 1e-10; 1e-6 leaves a factor 4.
            assert!(ex < 1e-6 && ev < 1.5e-6, "dop853: {ex:e} {ev:e}");
            assert!(ex10 < 1e-9, "dop853 [0, 10]: {ex10:e}");
        } else {
            // Within a factor 2 of the linearised phase estimate (measured ratios: Heun 1.07,
            // RK4 0.76, Verlet 0.38, Yoshida4 0.40), and not 10 times below it (the error is
            // the phase drift, not something else). v errors: the same phase error times the
            // velocity scale, below ω_max times the x bound.
            let est = phase_estimate(method, 1000.0, defaults.dt);
            assert!(
                ex <= 2.0 * est && ex >= 0.1 * est,
                "{method}: {ex:e} vs {est:e}"
            );
            assert!(ev <= 2.0 * stiffest_frequency() * est, "{method}: {ev:e}");
            let est10 = phase_estimate(method, 10.0, defaults.dt);
            assert!(
                ex10 <= 2.0 * est10,
                "{method} [0, 10]: {ex10:e} vs {est10:e}"
            );
        }
    }

    // HPM and linear: wrong frequency, so the phase drifts by |Δω| t until they are in
    // antiphase and the error reaches 2A. HPM: alpha = 1.1744 vs 1.1708 rad/s (Δω = 3.6e-3
    // rad/s: 0.036 rad after 10 s); linear: wn = 1 rad/s (Δω = 0.17 rad/s: 1.7 rad after 10 s).
    let hpm_free = HpmFree::new(&case, PAPER_FREE_AMPLITUDE).unwrap();
    let hpm = hpm_free.trajectory(&grid);
    let lin = Linear::new(&case, paper_free_state())
        .unwrap()
        .trajectory(&grid);
    let mut measured = Vec::new();
    for (name, traj) in [("hpm", &hpm), ("linear", &lin)] {
        let (ex10, ev10) = max_errors(traj, &reference, 10.0);
        let (ex, ev) = max_errors(traj, &reference, 1000.0);
        println!(
            "{name:<10}: [0, 10] s max|dx| {ex10:.3e} m, max|dv| {ev10:.3e} m/s; \
             [0, 1000] s max|dx| {ex:.3e} m, max|dv| {ev:.3e} m/s"
        );
        measured.push((ex10, ex));
    }
    let dw_hpm = (hpm_free.alpha() - exact.frequency()).abs();
    // 0.0326 m measured: the phase term A |Δω| t = 0.036 m plus the waveform difference.
    assert!(measured[0].0 < 1.5 * dw_hpm * 10.0 && measured[0].0 > 0.5 * dw_hpm * 10.0);
    assert!(measured[1].0 > 1.0, "linear [0, 10]: {}", measured[1].0);
    // Over 1000 s both have dephased completely: the error is close to 2A.
    for (name, (_, ex)) in ["hpm", "linear"].iter().zip(&measured) {
        assert!(*ex > 1.9 && *ex < 2.02, "{name} [0, 1000]: {ex}");
    }

    // The phase each should have at T = 1000 s, from its known frequency: HPM's alpha of eq
    // (17) in closed form, written here, alpha = (1/6) sqrt(20 w + 14 e + 2 sqrt(64 w² + 104 w e
    // + 49 e²)) with w = wn², e = eps A²; linear's wn; the exact solution's Ω. Each record's
    // fundamental, fitted over the last 20 s at its frequency, has the phase ω T (mod 2π), and
    // HPM leads the exact solution by (alpha − Ω) T = 3.59 rad (−2.69 wrapped), not just "out
    // of phase".
    let (w, e) = (
        case.wn() * case.wn(),
        case.eps() * PAPER_FREE_AMPLITUDE.powi(2),
    );
    let alpha = (20.0 * w + 14.0 * e + 2.0 * (64.0 * w * w + 104.0 * w * e + 49.0 * e * e).sqrt())
        .sqrt()
        / 6.0;
    let t_end = 1000.0;
    let phase_hpm = fundamental_phase(&hpm, alpha, t_end, 20.0);
    let phase_lin = fundamental_phase(&lin, case.wn(), t_end, 20.0);
    let phase_exact = fundamental_phase(&reference, exact.frequency(), t_end, 20.0);
    let lead = wrap(phase_hpm - phase_exact);
    println!(
        "phases at {t_end} s: hpm {phase_hpm:.12} (alpha T mod 2pi = {:.12}), linear \
         {phase_lin:.12} (wn T = {:.12}), exact {phase_exact:.12}; hpm - exact {lead:.9} rad",
        wrap(alpha * t_end),
        wrap(case.wn() * t_end)
    );
    // Measured: HPM 1.1e-13 rad, linear 2e-14 rad (their records are their closed forms), the
    // exact solution 2.1e-12 rad (its harmonics above the 9th leak into the 20-s fit). A
    // frequency off by 1e-12 relative would move the phase by 1.2e-9 rad.
    assert!(
        (wrap(phase_hpm - alpha * t_end)).abs() < 1e-12,
        "hpm phase {phase_hpm}"
    );
    assert!(
        (wrap(phase_lin - case.wn() * t_end)).abs() < 1e-12,
        "linear phase {phase_lin}"
    );
    assert!((wrap(phase_exact - exact.frequency() * t_end)).abs() < 1e-10);
    let expected_lead = wrap((alpha - exact.frequency()) * t_end);
    println!(
        "phase errors: hpm {:.3e}, linear {:.3e}, exact {:.3e}, lead {:.3e} rad",
        wrap(phase_hpm - alpha * t_end),
        wrap(phase_lin - case.wn() * t_end),
        wrap(phase_exact - exact.frequency() * t_end),
        wrap(lead - expected_lead)
    );
    assert!(
        (wrap(lead - expected_lead)).abs() < 1e-10,
        "hpm leads the exact solution by {lead} rad, expected {expected_lead}"
    );
}

/// Angle wrapped to (−π, π].
fn wrap(a: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let r = a.rem_euclid(two_pi);
    if r > std::f64::consts::PI {
        r - two_pi
    } else {
        r
    }
}

/// The phase Φ at `t_end` of the fundamental of `traj` at frequency `omega` [rad/s]: least
/// squares over the last `window` seconds of x ≈ Σ_{k odd ≤ 9} c_k cos(k ω τ) + s_k sin(k ω τ),
/// τ = t − t_end, so that the fundamental is R cos(ω τ + Φ), Φ = atan2(−s_1, c_1).
fn fundamental_phase(traj: &Trajectory, omega: f64, t_end: f64, window: f64) -> f64 {
    const P: usize = 10;
    let mut ata = [[0.0_f64; P]; P];
    let mut atb = [0.0_f64; P];
    for k in 0..traj.len() {
        let tau = traj.t[k] - t_end;
        if tau < -window - 1e-9 {
            continue;
        }
        let mut row = [0.0; P];
        for (h, pair) in row.chunks_mut(2).enumerate() {
            let (sn, cs) = ((2 * h + 1) as f64 * omega * tau).sin_cos();
            pair[0] = cs;
            pair[1] = sn;
        }
        for i in 0..P {
            atb[i] += row[i] * traj.x[k];
            for j in 0..P {
                ata[i][j] += row[i] * row[j];
            }
        }
    }
    // Gaussian elimination with partial pivoting.
    for c in 0..P {
        let p = (c..P)
            .max_by(|&a, &b| ata[a][c].abs().total_cmp(&ata[b][c].abs()))
            .unwrap();
        ata.swap(c, p);
        atb.swap(c, p);
        for r in c + 1..P {
            let f = ata[r][c] / ata[c][c];
            let pivot = ata[c];
            for (x, p) in ata[r][c..].iter_mut().zip(&pivot[c..]) {
                *x -= f * p;
            }
            atb[r] -= f * atb[c];
        }
    }
    let mut sol = [0.0; P];
    for r in (0..P).rev() {
        let s: f64 = (r + 1..P).map(|j| ata[r][j] * sol[j]).sum();
        sol[r] = (atb[r] - s) / ata[r][r];
    }
    (-sol[1]).atan2(sol[0])
}

// ---------------------------------------------------------------------------------------------
// 2. DOP853: how its error grows in time, and tolerance proportionality.
// ---------------------------------------------------------------------------------------------

/// dΩ/dE of the free case at A = 1 [rad/s per (m²/s²)], by central differences of the exact
/// frequency in A (E = A²/2 + eps A⁴/4, dE/dA = A + eps A³ = 1.5).
fn frequency_energy_slope() -> f64 {
    let d = 1e-4;
    let f = |a: f64| ExactFree::new(&paper_free(), a).unwrap().frequency();
    (f(1.0 + d) - f(1.0 - d)) / (2.0 * d) / 1.5
}

#[test]
fn dop853_error_is_energy_drift_times_frequency_slope() {
    // DOP853 is not symplectic: its local errors have a systematic component along the energy
    // gradient, so the energy drifts linearly, E(t) - E0 = r t. This is an anisochronous
    // oscillator (the exact frequency depends on the energy, dΩ/dE = 0.209), so the frequency
    // drifts linearly too and the phase error is the integral: (dΩ/dE) r t²/2. The displacement
    // error grows QUADRATICALLY in t, not linearly: max |dx| ≈ max|X'| (dΩ/dE) |r| t²/2 with
    // X(θ) the waveform of x(t) = X(Ω t), max|X'| = v_max / Ω.
    let eom = paper_free().equation();
    let exact = exact_free();
    let grid = OutputGrid::new(1000.0, 0.01).unwrap();
    let reference = exact.trajectory(&grid);
    let config = IntegratorConfig {
        method: Method::Dop853,
        ..Default::default()
    };
    let traj = run(&eom, paper_free_state(), &grid, config);
    let e0 = eom.energy(1.0, 0.0).unwrap(); // 0.625 m²/s²
    let de: Vec<f64> = (0..traj.len())
        .step_by(100)
        .map(|k| eom.energy(traj.x[k], traj.v[k]).unwrap() - e0)
        .collect();
    let ts: Vec<f64> = (0..traj.len()).step_by(100).map(|k| traj.t[k]).collect();
    // Least-squares drift rate through the origin.
    let r =
        ts.iter().zip(&de).map(|(t, e)| t * e).sum::<f64>() / ts.iter().map(|t| t * t).sum::<f64>();
    let periods = 1000.0 / exact.period();
    let per_period = (r * exact.period()).abs() / e0;
    println!(
        "dop853 rtol 1e-10: energy drift r = {r:.3e} m²/s³, relative {per_period:.3e} per period \
         ({:.2} rtol), |dE(1000 s)|/E = {:.3e}",
        per_period / config.rtol,
        de.last().unwrap().abs() / e0
    );
    // The energy error is within rtol per period (0.2 rtol measured) and drifts linearly
    // (residual of the linear fit well below the drift itself).
    assert!(per_period < config.rtol, "{per_period:e}");
    assert!(de.last().unwrap().abs() / e0 < config.rtol * periods);
    let resid = ts
        .iter()
        .zip(&de)
        .fold(0.0_f64, |m, (t, e)| m.max((e - r * t).abs()));
    assert!(resid < 0.1 * (r * 1000.0).abs(), "residual {resid:e}");

    // Growth exponent of max |dx| over [0, t]: 2 (measured 1.98), not 1.
    let tk = [62.5, 125.0, 250.0, 500.0, 1000.0];
    let ek: Vec<f64> = tk
        .iter()
        .map(|&t| max_errors(&traj, &reference, t).0)
        .collect();
    let growth = slope(&tk, &ek);
    println!(
        "dop853 max|dx| over [0, t] for t = {tk:?}: {}, growth exponent {growth:.3}",
        sci(&ek)
    );
    assert!((1.8..2.2).contains(&growth), "growth exponent {growth}");

    // And the coefficient predicted from the measured drift (agreement measured: 1 %).
    let v_max = (2.0 * e0).sqrt();
    let predicted = v_max / exact.frequency() * frequency_energy_slope() * r.abs() * 1e6 / 2.0;
    println!(
        "dop853 predicted max|dx|(1000 s) {predicted:.3e} m, measured {:.3e} m",
        ek[4]
    );
    assert!((ek[4] / predicted - 1.0).abs() < 0.2);

    // Symplectic methods have no energy drift: their error grows linearly (measured 1.009).
    for method in [Method::Symplectic, Method::Yoshida4] {
        let t = run(
            &eom,
            paper_free_state(),
            &grid,
            IntegratorConfig {
                method,
                ..Default::default()
            },
        );
        let e: Vec<f64> = tk
            .iter()
            .map(|&u| max_errors(&t, &reference, u).0)
            .collect();
        let g = slope(&tk, &e);
        println!("{method} growth exponent {g:.3}");
        assert!((0.9..1.1).contains(&g), "{method}: {g}");
    }
}

#[test]
fn dop853_error_is_proportional_to_the_tolerance() {
    // Global error ∝ tol: the controller treats its error estimate as O(h⁸) (exponent 1/8), so
    // h ∝ tol^(1/8); the true local error of the 8th-order step is O(h⁹) ∝ tol^(9/8), times
    // ∝ tol^(-1/8) steps: ∝ tol. atol scales with rtol (rtol / 100) so that it never dominates.
    let eom = paper_free().equation();
    let grid = OutputGrid::new(200.0, 0.01).unwrap();
    let reference = exact_free().trajectory(&grid);
    let rtols = [1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11];
    let mut errs = Vec::new();
    for &rtol in &rtols {
        let traj = run(
            &eom,
            paper_free_state(),
            &grid,
            IntegratorConfig {
                method: Method::Dop853,
                rtol,
                atol: rtol * 1e-2,
                ..Default::default()
            },
        );
        let (ex, _) = max_errors(&traj, &reference, 200.0);
        // Energy drift ~ rtol per period (0.2 measured at 1e-10) gives a phase error of
        // (dΩ/dE) r t²/2: at 200 s (37 periods) a few hundred rtol; 2000 rtol is the bound.
        assert!(ex < 2000.0 * rtol, "rtol {rtol:e}: {ex:e}");
        errs.push(ex);
    }
    let p = slope(&rtols, &errs);
    println!(
        "dop853 max|dx| over [0, 200] s for rtol {rtols:?}: {}; slope {p:.3}",
        sci(&errs)
    );
    assert!((0.9..1.25).contains(&p), "tolerance slope {p}");
}

// ---------------------------------------------------------------------------------------------
// 3. Orders of the fixed-step methods on the nonlinear case.
// ---------------------------------------------------------------------------------------------

#[test]
fn rk4_order_4_and_heun_order_2_against_exact() {
    let eom = paper_free().equation();
    // output_dt = 0.1 s is a multiple of every step: grid values are raw step values.
    let grid = OutputGrid::new(20.0, 0.1).unwrap();
    let reference = exact_free().trajectory(&grid);
    let hs = [0.1, 0.05, 0.025, 0.0125, 0.00625];
    for (method, order) in [(Method::Rk4, 4.0), (Method::Heun, 2.0)] {
        let errs: Vec<f64> = hs
            .iter()
            .map(|&dt| {
                let traj = run(
                    &eom,
                    paper_free_state(),
                    &grid,
                    IntegratorConfig {
                        method,
                        dt,
                        ..Default::default()
                    },
                );
                max_errors(&traj, &reference, 20.0).0
            })
            .collect();
        let p = slope(&hs, &errs);
        println!(
            "{method}: max|dx| over [0, 20] s for dt = {hs:?}: {}; order {p:.3}",
            sci(&errs)
        );
        assert!((order - 0.15..order + 0.15).contains(&p), "{method}: {p}");
    }
}

// ---------------------------------------------------------------------------------------------
// 4. Spectra against the exact frequency and Fourier series.
// ---------------------------------------------------------------------------------------------

#[test]
fn accurate_peaks_of_dop853_match_exact_frequency_and_harmonics() {
    let eom = paper_free().equation();
    let exact = exact_free();
    let dt = 0.05;
    let grid = OutputGrid::new(400.0, dt).unwrap();
    let traj = run(
        &eom,
        paper_free_state(),
        &grid,
        IntegratorConfig {
            method: Method::Dop853,
            rtol: 1e-12,
            atol: 1e-14,
            ..Default::default()
        },
    );
    let mut analyzer = SpectrumAnalyzer::new();
    let peaks = analyzer
        .series_peaks(&traj.x, dt, Procedure::Accurate, 6)
        .unwrap();
    let harmonics = exact.harmonics(6);
    let rel_f = (peaks[0].frequency - exact.frequency()).abs() / exact.frequency();
    println!(
        "fundamental: peak {:.15} rad/s, exact {:.15} rad/s, rel {rel_f:.2e}",
        peaks[0].frequency,
        exact.frequency()
    );
    assert!(rel_f < 1e-8);
    // Harmonics 1, 3, 5 (amplitudes 0.988, 0.0114, 1.3e-4 m); the 7th, 1.5e-6 m, is below the
    // procedure's relative threshold 1e-4 and is not reported.
    assert_eq!(peaks.len(), 3, "{peaks:?}");
    for (p, h) in peaks.iter().zip(&harmonics) {
        let df = (p.frequency - h.frequency).abs() / h.frequency;
        let da = (p.amplitude - h.amplitude).abs();
        println!(
            "harmonic {:.9} rad/s: amplitude peak {:.12e} exact {:.12e} m; |dA| {da:.2e} m, \
             rel df {df:.2e}",
            h.frequency, p.amplitude, h.amplitude
        );
        assert!(da < 1e-7 && df < 1e-7, "{p:?} vs {h:?}");
    }
}

// ---------------------------------------------------------------------------------------------
// 5. Forced HPM against DOP853, paper's forced case from rest.
// ---------------------------------------------------------------------------------------------

#[test]
fn forced_hpm_against_dop853() {
    let d = paper_forced();
    let hpm = HpmForced::new(&d, &RootSearch::for_duffing(&d)).unwrap();
    let grid = OutputGrid::new(10.0, 0.01).unwrap();
    let dop = run(
        &d.equation(),
        State::rest(),
        &grid,
        IntegratorConfig {
            method: Method::Dop853,
            rtol: 1e-12,
            atol: 1e-14,
            ..Default::default()
        },
    );
    let h = hpm.trajectory(&grid);
    let x_max = dop.x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let mut errs = Vec::new();
    for until in [1.0, 2.0, 5.0, 10.0] {
        let (ex, ev) = max_errors(&h, &dop, until);
        println!(
            "forced HPM vs DOP853 over [0, {until}] s: max|dx| {ex:.3e} m, max|dv| {ev:.3e} m/s"
        );
        errs.push(ex);
    }
    println!("forced DOP853 max|x| over [0, 10] s: {x_max:.4} m");
    // First order in eps = 0.5: the neglected second-order terms are of the size of the
    // first-order correction times its relative size (terms r_i ~ 1e-2..1e-1 of R ~ 1/3), a
    // few percent of the response, plus the phase drift from the error of alpha. Measured
    // 0.023 m against max|x| = 0.68 m (3.4 %); asserted: below 10 % of max|x|, and much smaller
    // early on (starts exactly: both x(0) = v(0) = 0).
    assert!(errs[3] < 0.1 * x_max, "{}", errs[3]);
    assert!(errs[0] < 1e-4, "{}", errs[0]);

    // The perturbed-frequency peak of the DOP853 response over 400 s.
    let dt = 0.05;
    let grid = OutputGrid::new(400.0, dt).unwrap();
    let dop = run(
        &d.equation(),
        State::rest(),
        &grid,
        IntegratorConfig {
            method: Method::Dop853,
            ..Default::default()
        },
    );
    let mut analyzer = SpectrumAnalyzer::new();
    let peaks = analyzer
        .series_peaks(&dop.x, dt, Procedure::Accurate, 8)
        .unwrap();
    // The two dominant peaks: the excitation W = 2 rad/s and the free (perturbed) frequency.
    assert!((peaks[0].frequency - 2.0).abs() < 1e-6, "{peaks:?}");
    let free = peaks[1];
    let rel = (free.frequency - hpm.alpha()) / hpm.alpha();
    println!(
        "forced: alpha {:.6} rad/s, DOP853 peak {:.6} rad/s ({:+.3} %), amplitude {:.4} m",
        hpm.alpha(),
        free.frequency,
        100.0 * rel,
        free.amplitude
    );
    assert!(rel.abs() < 0.03, "{rel}");
}

// ---------------------------------------------------------------------------------------------
// 6. Linear closed forms against DOP853 (eps = 0).
// ---------------------------------------------------------------------------------------------

#[test]
fn linear_closed_forms_against_dop853() {
    let cases = [
        (
            "forced undamped W = 2",
            DuffingParams::forced(1.0, 0.0, 1.0, 2.0),
            State::new(0.3, -0.2).unwrap(),
        ),
        (
            "forced damped zeta = 0.05",
            DuffingParams::forced(1.0, 0.0, 1.0, 2.0).with_zeta(0.05),
            State::new(0.3, -0.2).unwrap(),
        ),
        (
            "free damped zeta = 0.1",
            DuffingParams::free(1.0, 0.0).with_zeta(0.1),
            State::new(1.0, 0.0).unwrap(),
        ),
        (
            "undamped resonance W = wn",
            DuffingParams::forced(1.0, 0.0, 1.0, 1.0),
            State::rest(),
        ),
        (
            "near resonance damped",
            DuffingParams::forced(1.0, 0.0, 0.5, 1.05).with_zeta(0.02),
            State::new(0.1, 0.1).unwrap(),
        ),
    ];
    let grid = OutputGrid::new(50.0, 0.01).unwrap();
    for (name, p, initial) in cases {
        let d = Duffing::new(p).unwrap();
        let lin = Linear::new(&d, initial).unwrap().trajectory(&grid);
        let dop = run(
            &d.equation(),
            initial,
            &grid,
            IntegratorConfig {
                method: Method::Dop853,
                rtol: 1e-12,
                atol: 1e-14,
                ..Default::default()
            },
        );
        let (ex, ev) = max_errors(&dop, &lin, 50.0);
        let x_max = lin.x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        println!("linear {name}: max|dx| {ex:.3e} m, max|dv| {ev:.3e} m/s (max|x| {x_max:.3} m)");
        assert!(ex < 1e-9 && ev < 1e-9, "{name}: {ex:e} {ev:e}");
    }
}

// ---------------------------------------------------------------------------------------------
// 7. The platform model of cases/paper.toml against the normalised Duffing equation.
// ---------------------------------------------------------------------------------------------

#[test]
fn paper_platform_equation_matches_paper_forced_duffing() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/paper.toml");
    let case = Case::from_path(&path).unwrap();
    let platform = case.platform();
    let eq = platform.equation(TendonModel::Paper).unwrap();
    let reference = paper_forced();
    let d = platform.duffing(TendonModel::Paper).unwrap();
    for (name, a, b) in [
        ("wn", d.wn(), reference.wn()),
        ("eps", d.eps(), reference.eps()),
        ("zeta", d.zeta(), reference.zeta()),
        ("force", d.force(), reference.force()),
        ("omega", d.omega(), reference.omega()),
    ] {
        assert!(
            (a - b).abs() <= 1e-15 * b.abs().max(1.0),
            "{name}: {a} vs {b}"
        );
    }
    let grid = OutputGrid::new(100.0, 0.01).unwrap();
    for method in [Method::Dop853, Method::Rk4] {
        let cfg = IntegratorConfig {
            method,
            ..Default::default()
        };
        let a = integrate(&eq, State::rest(), &grid, &cfg).unwrap();
        let b = integrate(&reference.equation(), State::rest(), &grid, &cfg).unwrap();
        let (ex, ev) = max_errors(&a.trajectory, &b.trajectory, 100.0);
        let x_max = b.trajectory.x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        println!("platform vs duffing, {method}: max|dx| {ex:.3e} m, max|dv| {ev:.3e} m/s");
        // To rounding (measured: identical, 0.0).
        assert!(
            ex <= 1e-13 * x_max && ev <= 1e-13 * x_max,
            "{method}: {ex:e} {ev:e}"
        );
        assert_eq!(a.stats.accepted_steps, b.stats.accepted_steps);
    }
}
