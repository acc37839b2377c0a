//! Helpers shared by the integration tests of the frequency-response analysis.

use std::f64::consts::TAU;
use tlp_surge::eom::{RestoringForce, State, SurgeEquation};
use tlp_surge::response::harmonic_balance::max_abs;
use tlp_surge::response::{amplitude_scale, Basis, Oscillator};
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

/// First-harmonic amplitude and max|x| of the orbit through `s` at W [rad/s]: DOP853 (rtol
/// 1e-13) over one period sampled 1024 times, and a DFT of the periodic record (spectrally
/// accurate), independent of harmonic balance.
pub fn amps_by_time<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    omega: f64,
    s: State,
) -> (f64, f64) {
    let eq =
        SurgeEquation::new(osc.restoring().clone(), osc.damping(), osc.force(), omega).unwrap();
    let period = TAU / omega;
    let m = 1024;
    let grid = OutputGrid::new(period, period / m as f64).unwrap();
    let cfg = IntegratorConfig {
        method: Method::Dop853,
        rtol: 1e-13,
        atol: 1e-15 * amplitude_scale(osc),
        ..Default::default()
    };
    let sol = integrate(&eq, s, &grid, &cfg).unwrap();
    let basis = Basis::all(63).unwrap();
    let mut coeffs = vec![0.0; basis.len()];
    for (slot, &k) in basis.harmonics().iter().enumerate() {
        let o = basis.offset(slot);
        let (mut a, mut b) = (0.0, 0.0);
        for j in 0..m {
            let th = TAU * ((k * j) % m) as f64 / m as f64;
            a += sol.trajectory.x[j] * th.cos();
            b += sol.trajectory.x[j] * th.sin();
        }
        if k == 0 {
            coeffs[o] = a / m as f64;
        } else {
            coeffs[o] = 2.0 * a / m as f64;
            coeffs[o + 1] = 2.0 * b / m as f64;
        }
    }
    (basis.amp1(&coeffs), max_abs(&basis, &coeffs).0)
}
