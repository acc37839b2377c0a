//! Timing of the frequency-response analysis for `bench/compare-response-numpy.sh`: NLvib's
//! Duffing curve at H = 13 with folds, peaks and Hill stability at every point, and a
//! quasi-static up-sweep on a fixed grid. Prints `key value` lines: the whole analysis
//! (`frc_seconds`, the mean wall time of 10 runs, and `frc_cpu_seconds`, their mean CPU time,
//! which a busy machine does not inflate by descheduling), the numbers both sides must agree on, a
//! per-phase breakdown (`phase_*`: the continuation, the folds, the peaks, Hill at every point
//! by each [`HillMethod`], max|x| at every point; best of 10) and the sweep kernel.

use std::time::Instant;
use tlp_surge::eom::{State, SurgeEquation};
use tlp_surge::response::continuation::{continue_curve, Corrector};
use tlp_surge::response::folds::{fold_brackets, moore_spence, peak, PeakOf};
use tlp_surge::response::harmonic_balance::{max_abs, HarmonicBalance};
use tlp_surge::response::stability::{Hill, HillMethod};
use tlp_surge::response::{
    amplitude_scale, frequency_response, Basis, FrcConfig, Harmonics, Oscillator,
};
use tlp_surge::samples;
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

/// CPU time of this thread so far [s], from /proc/self/schedstat (nanoseconds on the CPU;
/// the example is single-threaded); None where the file is missing.
fn cpu_seconds() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Best over `rounds` of the mean time of `reps` calls [s].
fn best_of(rounds: usize, reps: usize, mut f: impl FnMut()) -> f64 {
    (0..rounds)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() / reps as f64
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
    let (w0, w1) = samples::NLVIB_OMEGA_RANGE;
    let mut config = FrcConfig::new(w0, w1);
    config.harmonics = Harmonics::Fixed(13);
    config.backbone_points = 0;
    config.floquet_check = false;
    let cpu0 = cpu_seconds();
    let per = best_of(1, 10, || {
        frequency_response(&osc, &config).expect("curve");
    });
    let cpu = cpu_seconds().zip(cpu0).map(|(b, a)| (b - a) / 10.0);
    let frc = frequency_response(&osc, &config).expect("curve");
    println!("frc_seconds {per:e}");
    if let Some(cpu) = cpu {
        println!("frc_cpu_seconds {cpu:e}");
    }
    println!("frc_points {}", frc.curve.len());
    for (k, f) in frc.folds.iter().enumerate() {
        println!("fold{k}_omega {:.15}", f.omega);
    }
    println!("peak_omega {:.15}", frc.peak.omega);
    println!("peak_max_abs_x {:.15}", frc.peak.max_abs_x);
    println!(
        "unstable_points {}",
        frc.curve.iter().filter(|p| !p.stable).count()
    );
    let mu_sum: f64 = frc
        .curve
        .iter()
        .map(|p| p.multipliers[0][0].hypot(p.multipliers[0][1]))
        .sum();
    println!("multiplier_sum {mu_sum:.12}");

    // Per-phase breakdown with the library's pieces, as frequency_response runs them.
    let basis = Basis::odd(13).expect("valid");
    let xs = amplitude_scale(&osc);
    let mut hb = HarmonicBalance::new(&osc, basis.clone(), 1);
    let curve = continue_curve(&mut hb, w0, w1, xs, &config.continuation).expect("curve");
    let t = best_of(10, 1, || {
        continue_curve(&mut hb, w0, w1, xs, &config.continuation).expect("curve");
    });
    println!("phase_continuation_seconds {t:e}");
    let t = best_of(10, 1, || {
        for i in fold_brackets(&curve) {
            moore_spence(&mut hb, &curve.points[i], xs).expect("fold");
        }
    });
    println!("phase_folds_seconds {t:e}");
    let t = best_of(10, 1, || {
        let mut corr = Corrector::new(&mut hb, curve.x_scale, curve.w_scale);
        peak(&mut corr, &curve, PeakOf::MaxAbsX).expect("peak");
        peak(&mut corr, &curve, PeakOf::Amp1).expect("peak");
    });
    println!("phase_peaks_seconds {t:e}");
    for (name, method) in [
        ("newton", HillMethod::Newton),
        ("determinant", HillMethod::Determinant),
        ("eigenvalues", HillMethod::Eigenvalues),
    ] {
        let mut hill = Hill::new(&osc, 13, 1).expect("valid").with_method(method);
        let t = best_of(10, 1, || {
            for p in &curve.points {
                hill.multipliers(&basis, &p.coeffs, p.omega).expect("hill");
            }
        });
        println!("phase_hill_{name}_seconds {t:e}");
    }
    let t = best_of(10, 1, || {
        for p in &curve.points {
            max_abs(&basis, &p.coeffs);
        }
    });
    println!("phase_max_abs_seconds {t:e}");

    // The sweep kernel: up-sweep over 12 frequencies in [1.0, 1.25] rad/s from rest, one
    // DOP853 call (rtol 1e-10, atol 1e-13) per period until the period-to-period change of
    // (x, v/W) is below 1e-9 m, as in response::sweep and bench/frc_numpy.py.
    let t = Instant::now();
    let mut s = State::rest();
    let mut periods = 0usize;
    let mut last = 0.0;
    for i in 0..12 {
        let w = 1.0 + 0.25 * i as f64 / 11.0;
        let d = samples::nlvib_duffing();
        let eq = SurgeEquation::new(d.restoring(), d.damping(), d.force(), w).expect("valid");
        let period = std::f64::consts::TAU / w;
        let grid = OutputGrid::new(period, period).expect("valid");
        let cfg = IntegratorConfig {
            method: Method::Dop853,
            rtol: 1e-10,
            atol: 1e-13,
            ..Default::default()
        };
        for _ in 0..20_000 {
            let sol = integrate(&eq, s, &grid, &cfg).expect("integrates");
            let e = sol.trajectory.get(sol.trajectory.len() - 1);
            periods += 1;
            let change = (e.x - s.x).abs() + (e.v - s.v).abs() / w;
            s = State { x: e.x, v: e.v };
            if change <= 1e-9 {
                break;
            }
        }
        last = s.x;
    }
    println!("sweep_seconds {:e}", t.elapsed().as_secs_f64());
    println!("sweep_periods {periods}");
    println!("sweep_last_x0 {last:.12}");
}
