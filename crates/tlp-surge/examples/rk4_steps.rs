//! Throughput of fixed-step RK4 through `integrate` on the paper's Duffing case
//! (wn = 1 rad/s, eps = 0.5 1/(m² s²), x0 = 1 m, v0 = 0, dt = 1e-3 s), for comparison with the
//! plain C loop `bench/rk4.c` (see `bench/compare-rk4-c.sh`).
//!
//! ```text
//! cargo run --release --example rk4_steps -- [N]     # N steps, default 1e8
//! ```
//!
//! The output grid has 11 samples (spacing N dt / 10, a multiple of dt), so the run is N plain
//! steps with no interpolation. Prints `steps_per_second <value>` and `final_x <value>`.

use std::time::Instant;
use tlp_surge::samples::{paper_free, paper_free_state};
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: u64 = match std::env::args().nth(1) {
        Some(s) => s.parse::<f64>()? as u64,
        None => 100_000_000,
    };
    if n < 10 || n % 10 != 0 {
        return Err(format!("N = {n}: must be a multiple of 10, at least 10").into());
    }
    let dt = 1e-3;
    let duration = n as f64 * dt;
    let grid = OutputGrid::new(duration, (n / 10) as f64 * dt)?;
    let config = IntegratorConfig {
        method: Method::Rk4,
        dt,
        ..Default::default()
    };
    // Hidden from the optimiser, as a user's parameters are: otherwise the case's constants
    // (wn = 1, eps = 0.5, no damping, no forcing) would be folded into the loop.
    let eom = std::hint::black_box(paper_free().equation());
    let start = Instant::now();
    let sol = integrate(&eom, paper_free_state(), &grid, &config)?;
    let seconds = start.elapsed().as_secs_f64();
    let last = sol.trajectory.len() - 1;
    println!("steps {}", sol.stats.steps);
    println!("seconds {seconds:.3}");
    println!("steps_per_second {:.6e}", sol.stats.steps as f64 / seconds);
    println!("final_t {:.6}", sol.trajectory.t[last]);
    println!("final_x {:.15e}", sol.trajectory.x[last]);
    Ok(())
}
