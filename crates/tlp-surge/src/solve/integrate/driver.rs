//! The one time loop shared by every method: step-size control, output sampling, statistics.
//!
//! A method implements [`Stepper`]: it attempts one step and, on request, evaluates its
//! continuous extension inside the last accepted step. The driver decides the step sizes
//! (fixed `dt`, or the standard controller of Hairer, Norsett & Wanner, Solving ODEs I, II.4,
//! for adaptive methods), checks the state, writes the output grid and counts everything.

use super::{IntegrateError, IntegratorConfig, Stats};
use crate::eom::{EquationOfMotion, State};
use crate::solve::{OutputGrid, Sample};

/// Safety factor of the step-size controller.
const SAFETY: f64 = 0.9;
/// Smallest ratio new step / old step.
const MIN_FACTOR: f64 = 0.333;
/// Largest ratio new step / old step.
const MAX_FACTOR: f64 = 6.0;
/// An adaptive step below `UNDERFLOW * |t|` (or below the smallest normal double) is an error:
/// relative to t, as Hairer's `0.1 |h| <= |t| uround`, so that a tiny first step at t = 0 (asked
/// for by a tiny `atol`) is not refused.
const UNDERFLOW: f64 = 1e-14;
/// A grid time within `SNAP * max(|t1|, h)` of a step end takes the step-end values.
const SNAP: f64 = 1e-13;

/// The outcome of one attempted step.
#[derive(Debug, Clone, Copy)]
pub(super) struct Trial {
    /// Candidate end of the step. Fixed-step methods fill `a = eom.acceleration(t1, x1, v1)`;
    /// adaptive ones leave it to [`Stepper::accept`], so that a rejected step does not pay for it.
    pub end: Sample,
    /// Weighted error norm (accept when <= 1); 0 for fixed-step methods.
    pub err: f64,
    /// Acceleration evaluations used by the attempt.
    pub evals: u64,
}

/// One integration method, as seen by the driver.
pub(super) trait Stepper {
    /// True when the method estimates its error and the driver must control the step.
    const ADAPTIVE: bool;
    /// Order used by the step-size controller (exponent 1/ORDER) and the initial-step
    /// heuristic; unused by fixed-step methods.
    const ORDER: i32;

    /// Attempts a step of size `h` from `y0` (whose `a` is the acceleration at `y0`), ending at
    /// time `t1` (= y0.t + h up to rounding). Must not allocate.
    fn attempt<E: EquationOfMotion + ?Sized>(
        &mut self,
        eom: &E,
        y0: Sample,
        h: f64,
        t1: f64,
        rtol: f64,
        atol: f64,
    ) -> Trial;

    /// Completes the accepted candidate `end` (the acceleration at its end, when `attempt` left
    /// it out) and returns the evaluations that cost. Default: nothing to do.
    #[inline]
    fn accept<E: EquationOfMotion + ?Sized>(&mut self, eom: &E, end: &mut Sample) -> u64 {
        let _ = (eom, end);
        0
    }

    /// (x, v) at `y0.t + theta h`, 0 < theta < 1, inside the step just accepted from `y0` to
    /// `y1`, and the acceleration evaluations it cost. Default: quintic Hermite.
    fn dense<E: EquationOfMotion + ?Sized>(
        &mut self,
        eom: &E,
        y0: Sample,
        y1: Sample,
        h: f64,
        theta: f64,
    ) -> (f64, f64, u64) {
        let _ = eom;
        let (x, v, _) = crate::solve::hermite::quintic(&y0, &y1, h, theta);
        (x, v, 0)
    }
}

#[inline]
fn is_finite(s: &Sample) -> bool {
    s.x.is_finite() && s.v.is_finite() && s.a.is_finite()
}

/// Runs `stepper` over `grid`, handing every output sample to `sink` in time order. `config`
/// has been validated and `initial` is finite.
///
/// Never inlined: every caller (a bench, an example, the CLI through `report::run_analysis`)
/// then runs this same function, compiled on its own from the same types, rather than a copy
/// specialised into the caller's surroundings.
#[inline(never)]
pub(super) fn run<E: EquationOfMotion + ?Sized, S: Stepper, K: FnMut(Sample)>(
    eom: &E,
    initial: State,
    grid: &OutputGrid,
    config: &IntegratorConfig,
    mut stepper: S,
    mut sink: K,
) -> Result<Stats, IntegrateError> {
    let n_out = grid.len();
    let mut stats = Stats::default();

    let mut cur = Sample {
        t: 0.0,
        x: initial.x,
        v: initial.v,
        a: eom.acceleration(0.0, initial.x, initial.v),
    };
    stats.rhs_evaluations = 1;
    if !is_finite(&cur) {
        return Err(IntegrateError::NonFinite { t: 0.0 });
    }
    sink(cur);

    let t_end = grid.time(n_out - 1);
    let mut k = 1usize;
    let mut next_t = grid.time(k);
    let mut h = if S::ADAPTIVE {
        stats.rhs_evaluations += 1;
        initial_step(eom, &cur, S::ORDER, t_end, config.rtol, config.atol)
    } else {
        config.dt
    };
    let expo = 1.0 / f64::from(S::ORDER);
    let mut last_rejected = false;

    while k < n_out {
        if stats.steps >= config.max_steps {
            return Err(IntegrateError::MaxSteps {
                max_steps: config.max_steps,
                t: cur.t,
            });
        }
        let (h_try, t1) = if S::ADAPTIVE {
            if h < UNDERFLOW * cur.t.abs() || h < f64::MIN_POSITIVE {
                return Err(IntegrateError::StepSizeUnderflow { t: cur.t, h });
            }
            if cur.t + 1.01 * h >= t_end {
                (t_end - cur.t, t_end)
            } else {
                (h, cur.t + h)
            }
        } else {
            // The n-th step ends at exactly n dt: no accumulated rounding in time.
            (config.dt, (stats.accepted_steps + 1) as f64 * config.dt)
        };

        let trial = stepper.attempt(eom, cur, h_try, t1, config.rtol, config.atol);
        stats.steps += 1;
        stats.rhs_evaluations += trial.evals;
        let mut end = trial.end;

        if S::ADAPTIVE {
            let ok = trial.err.is_finite() && end.x.is_finite() && end.v.is_finite();
            if !ok || trial.err > 1.0 {
                // Reject: shrink by err^(1/order)/safety, at most by MIN_FACTOR.
                let shrink = if ok {
                    (trial.err.powf(expo) / SAFETY).min(1.0 / MIN_FACTOR)
                } else {
                    1.0 / MIN_FACTOR
                };
                h = h_try / shrink;
                stats.rejected_steps += 1;
                last_rejected = true;
                continue;
            }
            let fac = (trial.err.powf(expo) / SAFETY).clamp(1.0 / MAX_FACTOR, 1.0 / MIN_FACTOR);
            let mut h_new = h_try / fac;
            if last_rejected {
                h_new = h_new.min(h_try);
            }
            last_rejected = false;
            h = h_new;
            stats.rhs_evaluations += stepper.accept(eom, &mut end);
            if !is_finite(&end) {
                return Err(IntegrateError::NonFinite { t: t1 });
            }
        } else if !is_finite(&end) {
            return Err(IntegrateError::NonFinite { t: t1 });
        }

        // Grid times in (t0, t1]: step-end values when (up to rounding) at the end, else the
        // method's continuous extension. Rare compared with steps, so kept out of line.
        let snap = SNAP * t1.abs().max(h_try);
        if next_t <= t1 + snap {
            let (dense, output) = emit(
                &mut stepper,
                eom,
                grid,
                (cur, end, h_try, snap),
                &mut sink,
                &mut k,
                &mut next_t,
            )?;
            stats.dense_evaluations += dense;
            stats.output_evaluations += output;
        }
        stats.accepted_steps += 1;
        cur = end;
    }
    Ok(stats)
}

/// Writes the grid samples in (y0.t, y1.t + snap] of the accepted step `y0 -> y1` of size `h`,
/// advancing `k` and `next_t`; returns the acceleration evaluations used by the continuous
/// extension and those at the interpolated samples.
#[inline(never)]
fn emit<E: EquationOfMotion + ?Sized, S: Stepper, K: FnMut(Sample)>(
    stepper: &mut S,
    eom: &E,
    grid: &OutputGrid,
    (y0, y1, h, snap): (Sample, Sample, f64, f64),
    sink: &mut K,
    k: &mut usize,
    next_t: &mut f64,
) -> Result<(u64, u64), IntegrateError> {
    let (mut dense, mut output) = (0, 0);
    while *k < grid.len() && *next_t <= y1.t + snap {
        let t = *next_t;
        if (y1.t - t).abs() <= snap {
            sink(Sample { t, ..y1 });
        } else {
            let theta = (t - y0.t) / h;
            let (x, v, e) = stepper.dense(eom, y0, y1, h, theta);
            let a = eom.acceleration(t, x, v);
            dense += e;
            output += 1;
            let s = Sample { t, x, v, a };
            if !is_finite(&s) {
                return Err(IntegrateError::NonFinite { t });
            }
            sink(s);
        }
        *k += 1;
        *next_t = grid.time(*k);
    }
    Ok((dense, output))
}

/// Initial step size by the heuristic of Hairer, Norsett & Wanner (Solving ODEs I, II.4,
/// "Starting step size"; routine HINIT of DOP853), for the system y = (x, v), f = (v, a).
/// Costs one acceleration evaluation. The result is at most `t_end`.
fn initial_step<E: EquationOfMotion + ?Sized>(
    eom: &E,
    y0: &Sample,
    order: i32,
    t_end: f64,
    rtol: f64,
    atol: f64,
) -> f64 {
    let hmax = t_end;
    let sx = atol + rtol * y0.x.abs();
    let sv = atol + rtol * y0.v.abs();
    let sq = |p: f64, q: f64| p * p + q * q;
    let dnf = sq(y0.v / sx, y0.a / sv);
    let dny = sq(y0.x / sx, y0.v / sv);
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(hmax);
    // One explicit Euler step, then estimate the second derivative.
    let x1 = y0.x + h * y0.v;
    let v1 = y0.v + h * y0.a;
    let a1 = eom.acceleration(y0.t + h, x1, v1);
    let der2 = sq((v1 - y0.v) / sx, (a1 - y0.a) / sv).sqrt() / h;
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12.is_finite() && der12 > 1e-15 {
        (0.01 / der12).powf(1.0 / f64::from(order))
    } else {
        (h * 1e-3).max(1e-6)
    };
    let h = (100.0 * h).min(h1).min(hmax);
    if h.is_finite() && h > 0.0 {
        h
    } else {
        1e-6_f64.min(hmax)
    }
}
