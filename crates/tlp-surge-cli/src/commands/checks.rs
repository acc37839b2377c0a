//! Checks of a time-domain run before anything is computed: the output grid, the scales of the
//! motion (refusing inputs whose results overflow f64), aliasing of the output step, and the
//! fixed integration step (larger than the output step, unstable for the case's frequency, or
//! too many steps). Commands that integrate (free, forced, and later ones) call these.
//!
//! The rules, with their numbers:
//! - **Aliasing.** The frequencies that carry the energy are known before integrating: wn and,
//!   for free vibration, the exact (elliptic) frequency; for forced vibration also the forcing
//!   frequency W. The output step must resolve the highest of them with at least four samples
//!   per period: pi / output_dt >= 2 omega_max, i.e. `output_dt <= pi / (2 omega_max)`.
//! - **Stability.** The fixed-step methods are run for one step on the linear oscillator
//!   x'' = -omega_s^2 x, with omega_s = sqrt(wn^2 + 3 max(eps, 0) A^2) the highest local
//!   frequency (A the largest known displacement), to get their one-step amplification matrix;
//!   its spectral radius rho, raised to the number of steps of the record, is the factor by
//!   which the method itself would grow an oscillation. A step for which rho^N > 10 is refused
//!   ("would multiply the amplitude tenfold"), with the largest step (halving) that passes.
//! - **Step count.** duration / dt steps per fixed-step method, refused beyond `--max-steps`
//!   (default [`crate::args::DEFAULT_MAX_STEPS`]).

use crate::numeric::{finite_result, show};
use crate::UsageError;
use anyhow::Result;
use tlp_surge::eom::{Duffing, DuffingParams, State};
use tlp_surge::report::Solver;
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

/// A value and where it came from (`--duration`, or the case file's `duration_s`).
#[derive(Debug, Clone, Copy)]
pub struct Named {
    /// The flag or key as the user writes it.
    pub name: &'static str,
    /// The value.
    pub value: f64,
}

/// The output grid over [0, duration] with spacing output_dt, each named in refusals.
///
/// # Errors
/// [`UsageError`] naming both when output_dt exceeds the duration, or the sample count is too
/// large.
pub fn grid(duration: Named, output_dt: Named) -> Result<OutputGrid> {
    if output_dt.value > duration.value {
        return Err(UsageError(format!(
            "invalid {} = {} s: must be at most {} = {} s (the record needs at least two samples)",
            output_dt.name,
            show(output_dt.value),
            duration.name,
            show(duration.value)
        ))
        .into());
    }
    OutputGrid::new(duration.value, output_dt.value).map_err(|e| {
        UsageError(format!(
            "{e} ({} = {} s, {} = {} s)",
            duration.name,
            show(duration.value),
            output_dt.name,
            show(output_dt.value)
        ))
        .into()
    })
}

/// The frequencies of a case that the checks need [rad/s].
#[derive(Debug, Clone, Copy)]
pub struct Frequencies {
    /// The highest frequency that carries the motion's energy (wn, the exact free frequency, W).
    pub highest: f64,
    /// What `highest` is, for messages.
    pub highest_is: &'static str,
    /// The highest local (linearised) frequency sqrt(wn^2 + 3 max(eps, 0) A^2), for stability.
    pub stiffest: f64,
}

/// Checks that the scales of the motion are finite f64 numbers and returns its frequencies.
/// The largest displacement A is estimated from the initial energy (A itself for free
/// vibration); `inputs` are the user's values for messages.
///
/// # Errors
/// [`UsageError`] naming the inputs when wn^2 A, eps A^3, the exact frequency or the forcing
/// overflow; library errors (e.g. softening beyond the escape amplitude) as they are.
pub fn scales(
    duffing: &Duffing,
    initial: State,
    free: bool,
    inputs: &[(&str, f64)],
) -> Result<Frequencies> {
    let (wn, eps) = (duffing.wn(), duffing.eps());
    let x0 = initial.x.abs();
    let v = initial.v.abs();
    finite_result("wn^2 x0 (the linear restoring force)", wn * wn * x0, inputs)?;
    finite_result(
        "eps x0^3 (the cubic restoring force)",
        eps * x0 * x0 * x0,
        inputs,
    )?;
    finite_result(
        "eps x0^2 / wn^2 (the nonlinearity)",
        eps * x0 * x0 / (wn * wn),
        inputs,
    )?;
    // The largest displacement A that the initial energy E = v0^2/2 + wn^2 x0^2/2 + eps x0^4/4
    // reaches without forcing: the root of wn^2 A^2/2 + eps A^4/4 = E,
    // A^2 = 4E / (wn^2 (1 + sqrt(1 + 4 (eps/wn^2)(E/wn^2)))) (exact for undamped free motion;
    // beyond the softening barrier, the linear 2E/wn^2).
    let energy = finite_result(
        "v0^2/2 + wn^2 x0^2/2 + eps x0^4/4 (the energy)",
        0.5 * v * v + 0.5 * wn * wn * x0 * x0 + 0.25 * eps * x0.powi(4),
        inputs,
    )?
    .max(0.0);
    let e = energy / (wn * wn);
    let disc = 1.0 + 4.0 * (eps / (wn * wn)) * e;
    let a = if disc >= 0.0 {
        (4.0 * e / (1.0 + disc.sqrt())).sqrt()
    } else {
        (2.0 * e).sqrt()
    };
    let a = a.max(x0);
    finite_result(
        "eps A^3 (the cubic force at the largest displacement)",
        eps * a * a * a,
        inputs,
    )?;
    let stiffest = finite_result(
        "sqrt(wn^2 + 3 eps A^2) (the local frequency)",
        (wn * wn + 3.0 * eps.max(0.0) * a * a).sqrt(),
        inputs,
    )?;
    let mut f = Frequencies {
        highest: wn,
        highest_is: "wn, the linear natural frequency",
        stiffest,
    };
    if free && a > 0.0 && !duffing.is_damped() {
        let exact = tlp_surge::solve::exact::exact_frequency(wn, eps, a)?;
        let exact = finite_result("the exact frequency", exact, inputs)?;
        if exact > f.highest {
            f.highest = exact;
            f.highest_is = "the exact (elliptic) frequency of the free vibration";
        }
    }
    if !free {
        finite_result("f (the forcing)", duffing.force() * duffing.omega(), inputs)?;
        if duffing.omega() > f.highest {
            f.highest = duffing.omega();
            f.highest_is = "W, the forcing frequency";
        }
        f.stiffest = f.stiffest.max(duffing.omega());
    }
    Ok(f)
}

/// Refuses an output step whose Nyquist frequency cannot resolve the motion (see the module
/// documentation).
///
/// # Errors
/// [`UsageError`] naming `output_dt` and the largest step that resolves the motion.
pub fn aliasing(grid: &OutputGrid, f: &Frequencies, output_dt: &str) -> Result<()> {
    let nyquist = std::f64::consts::PI / grid.output_dt();
    if nyquist >= 2.0 * f.highest {
        return Ok(());
    }
    let largest = std::f64::consts::PI / (2.0 * f.highest);
    Err(UsageError(format!(
        "invalid {output_dt} = {} s: the record cannot resolve the motion (its spectra would \
         show an aliased frequency): the Nyquist frequency pi/output_dt = {} rad/s must be at \
         least twice the motion's highest frequency {} rad/s ({}); use {output_dt} <= {} s",
        show(grid.output_dt()),
        show(nyquist),
        show(f.highest),
        f.highest_is,
        crate::commands::fmt_down(largest)
    ))
    .into())
}

/// The fixed-step methods among `solvers` (the case's applicable ones when empty).
pub fn fixed_step_methods(solvers: &[Solver], duffing: &Duffing) -> Vec<Method> {
    let list = if solvers.is_empty() {
        Solver::applicable(duffing)
    } else {
        solvers.to_vec()
    };
    let mut out: Vec<Method> = list
        .iter()
        .filter_map(|s| s.integrator())
        .filter(|m| *m != Method::Dop853)
        .collect();
    out.dedup();
    out
}

/// Spectral radius of the one-step map of `method` with step `dt` on x'' = -omega^2 x, from one
/// step of the library's own integrator on the two unit initial states. Infinite when the step
/// overflows.
pub fn amplification(method: Method, omega: f64, dt: f64) -> f64 {
    let Ok(osc) = Duffing::new(DuffingParams::free(omega, 0.0)) else {
        return f64::INFINITY;
    };
    let eom = osc.equation();
    let Ok(grid) = OutputGrid::new(dt, dt) else {
        return f64::INFINITY;
    };
    let cfg = IntegratorConfig {
        method,
        dt,
        ..IntegratorConfig::default()
    };
    let step = |x: f64, v: f64| -> Option<(f64, f64)> {
        let s = integrate(&eom, State { x, v }, &grid, &cfg).ok()?;
        let tr = &s.trajectory;
        let k = tr.len() - 1;
        // Scale v by 1/omega so that both columns are of the same size (the radius does not
        // depend on the scaling).
        Some((tr.x[k], tr.v[k] / omega))
    };
    let (Some((a, c)), Some((b, d))) = (step(1.0, 0.0), step(0.0, omega)) else {
        return f64::INFINITY;
    };
    let tr = a + d;
    let det = a * d - b * c;
    let disc = tr * tr - 4.0 * det;
    let rho = if disc >= 0.0 {
        let s = disc.sqrt();
        ((tr + s) / 2.0).abs().max(((tr - s) / 2.0).abs())
    } else {
        det.abs().sqrt()
    };
    if rho.is_finite() {
        rho
    } else {
        f64::INFINITY
    }
}

/// log10 of the factor by which `method` with step `dt` grows an oscillation at `omega` over
/// `steps` steps.
fn growth_log10(method: Method, omega: f64, dt: f64, steps: f64) -> f64 {
    steps * amplification(method, omega, dt).log10()
}

/// Checks the fixed integration step of `methods` against the output step, the stability of
/// each method at the case's frequency, and the step count. Returns the total number of fixed
/// steps (for the progress display).
///
/// # Errors
/// [`UsageError`] naming `--dt` (and the flag that raises a limit).
pub fn fixed_step(
    methods: &[Method],
    grid: &OutputGrid,
    output_dt: &str,
    dt: f64,
    max_steps: u64,
    f: &Frequencies,
) -> Result<u64> {
    if methods.is_empty() {
        return Ok(0);
    }
    let names = methods
        .iter()
        .map(|m| m.name())
        .collect::<Vec<_>>()
        .join(", ");
    if dt > grid.output_dt() * (1.0 + 1e-12) {
        return Err(UsageError(format!(
            "invalid --dt = {} s: the fixed step of {names} must be at most {output_dt} = {} s \
             (and the duration)",
            show(dt),
            show(grid.output_dt())
        ))
        .into());
    }
    let steps = (grid.duration() / dt).ceil();
    if steps > max_steps as f64 {
        return Err(UsageError(format!(
            "invalid --dt = {} s: {names} would take {} steps each over the {} s record, more \
             than --max-steps = {}; use a larger --dt or raise --max-steps",
            show(dt),
            show(steps),
            show(grid.duration()),
            show(max_steps as f64)
        ))
        .into());
    }
    for &m in methods {
        let g = growth_log10(m, f.stiffest, dt, steps);
        if g > 1.0 {
            let mut ok = dt;
            for _ in 0..80 {
                ok /= 2.0;
                if growth_log10(m, f.stiffest, ok, (grid.duration() / ok).ceil()) <= 1.0 {
                    break;
                }
            }
            let factor = if g.is_finite() && g < 300.0 {
                format!("by about {:.1e}", 10f64.powf(g))
            } else {
                "beyond any f64".to_string()
            };
            return Err(UsageError(format!(
                "invalid --dt = {} s: beyond the stability limit of {} for this case: it would \
                 multiply an oscillation at omega = {} rad/s (the highest local frequency, \
                 sqrt(wn^2 + 3 eps A^2)) {factor} over the {} s record; use --dt <= {} s",
                show(dt),
                m.name(),
                show(f.stiffest),
                show(grid.duration()),
                crate::commands::fmt_down(ok)
            ))
            .into());
        }
    }
    Ok(steps as u64 * methods.len() as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed forms of the one-step amplification on x'' = -x (omega = 1): RK4 and Heun are
    /// polynomials R(z) at z = i h; Stormer-Verlet has trace 2 - h^2 and det 1, so |lambda| = 1
    /// for h < 2 and the larger real root beyond.
    #[test]
    fn amplification_matches_the_closed_forms() {
        for h in [0.1f64, 0.5, 1.0, 2.0, 2.5, 3.0] {
            let rk4 = {
                let (re, im) = (1.0 - h * h / 2.0 + h.powi(4) / 24.0, h - h.powi(3) / 6.0);
                (re * re + im * im).sqrt()
            };
            let heun = (1.0 + h.powi(4) / 4.0).sqrt();
            let verlet = {
                let tr: f64 = 2.0 - h * h;
                if tr.abs() <= 2.0 {
                    1.0
                } else {
                    (tr.abs() + (tr * tr - 4.0).sqrt()) / 2.0
                }
            };
            for (m, want) in [
                (Method::Rk4, rk4),
                (Method::Heun, heun),
                (Method::Symplectic, verlet),
            ] {
                let got = amplification(m, 1.0, h);
                assert!(
                    (got - want).abs() < 1e-12 * want.max(1.0),
                    "{m:?} h = {h}: {got} vs {want}"
                );
            }
        }
        // RK4's stability limit on the imaginary axis is h omega = 2 sqrt(2).
        assert!(amplification(Method::Rk4, 1.0, 2.8) < 1.0);
        assert!(amplification(Method::Rk4, 1.0, 2.9) > 1.0);
    }
}
