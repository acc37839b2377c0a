//! DOP853 accuracy and speed on the paper's free Duffing case, for comparison with scipy's
//! `solve_ivp(method="DOP853")` (see `bench/compare-scipy.sh` and `bench/dop853_scipy.py`).
//!
//! x'' + x + 0.5 x³ = 0, x(0) = 1 m, v(0) = 0, t in [0, 1000] s, rtol 1e-10, atol 1e-12,
//! dense output on a 0.01 s grid. The reference is the library's exact solution
//! x = A cn(w t | m) (`solve::exact::ExactFree`, itself tested against Abramowitz & Stegun
//! tables and mpmath); the scipy side uses scipy.special.ellipj.
//!
//! ```text
//! cargo run --release --example dop853_accuracy
//! ```
//! Prints `seconds_per_solve`, `max_error_x`, `steps` and `rhs_evaluations`.

use std::time::Instant;
use tlp_surge::samples::{paper_free, paper_free_state, PAPER_FREE_AMPLITUDE};
use tlp_surge::solve::exact::ExactFree;
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::{OutputGrid, Response};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let duffing = paper_free();
    let eom = duffing.equation();
    let amp = PAPER_FREE_AMPLITUDE;
    let grid = OutputGrid::new(1000.0, 0.01)?;
    let config = IntegratorConfig {
        method: Method::Dop853,
        rtol: 1e-10,
        atol: 1e-12,
        ..Default::default()
    };

    // Repeat until at least 0.5 s has elapsed so the time per solve is measurable.
    let start = Instant::now();
    let mut solves = 0u32;
    let mut sol = integrate(&eom, paper_free_state(), &grid, &config)?;
    solves += 1;
    while start.elapsed().as_secs_f64() < 0.5 {
        sol = integrate(&eom, paper_free_state(), &grid, &config)?;
        solves += 1;
    }
    let per_solve = start.elapsed().as_secs_f64() / f64::from(solves);

    let exact = ExactFree::new(&duffing, amp)?;
    let tr = &sol.trajectory;
    let max_err = (0..tr.len())
        .map(|k| (tr.x[k] - exact.sample(tr.t[k]).x).abs())
        .fold(0.0, f64::max);
    println!("samples {}", tr.len());
    println!("steps {}", sol.stats.steps);
    println!("rejected_steps {}", sol.stats.rejected_steps);
    println!("rhs_evaluations {}", sol.stats.rhs_evaluations);
    println!("seconds_per_solve {per_solve:.6e}");
    println!("max_error_x {max_err:.6e}");
    Ok(())
}
