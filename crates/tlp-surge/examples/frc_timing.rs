//! Timing of the frequency-response analysis for `bench/compare-response-numpy.sh`: NLvib's
//! Duffing curve at H = 13 with folds, peaks and Hill stability at every point, and a
//! quasi-static up-sweep on a fixed grid. Prints `key value` lines.

use std::time::Instant;
use tlp_surge::eom::{State, SurgeEquation};
use tlp_surge::response::{frequency_response, FrcConfig, Harmonics, Oscillator};
use tlp_surge::samples;
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

fn main() {
    let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
    let (w0, w1) = samples::NLVIB_OMEGA_RANGE;
    let mut config = FrcConfig::new(w0, w1);
    config.harmonics = Harmonics::Fixed(13);
    config.backbone_points = 0;
    config.floquet_check = false;
    let reps = 20;
    let t = Instant::now();
    let mut frc = None;
    for _ in 0..reps {
        frc = Some(frequency_response(&osc, &config).expect("curve"));
    }
    let per = t.elapsed().as_secs_f64() / reps as f64;
    let frc = frc.expect("ran");
    println!("frc_seconds {per:e}");
    println!("frc_points {}", frc.curve.len());
    for (k, f) in frc.folds.iter().enumerate() {
        println!("fold{k}_omega {:.15}", f.omega);
    }
    println!("peak_omega {:.15}", frc.peak.omega);
    println!(
        "unstable_points {}",
        frc.curve.iter().filter(|p| !p.stable).count()
    );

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
