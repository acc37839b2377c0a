//! Heun's method: the paper's modified Euler method (eqs 32-37 of Tabeshpour & Shoghi 2014).
//!
//! y_{m+1} = y_m + h/2 (f(t_m, y_m) + f(t_m + h, y_m + h f(t_m, y_m))) for y = (x, v),
//! f = (v, a). Second order (Hairer, Norsett & Wanner, Solving ODEs I, II.1, eq (1.6)).

use super::driver::{Stepper, Trial};
use crate::eom::EquationOfMotion;
use crate::solve::Sample;

/// Heun's method (fixed step, 2 evaluations per step with the end acceleration reused).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Heun;

impl Stepper for Heun {
    const ADAPTIVE: bool = false;
    const ORDER: i32 = 2;

    #[inline]
    fn attempt<E: EquationOfMotion + ?Sized>(
        &mut self,
        eom: &E,
        y0: Sample,
        h: f64,
        t1: f64,
        _rtol: f64,
        _atol: f64,
    ) -> Trial {
        // Euler predictor.
        let xp = y0.x + h * y0.v;
        let vp = y0.v + h * y0.a;
        let ap = eom.acceleration(t1, xp, vp);
        // Trapezoidal corrector with the predicted slope.
        let x = y0.x + 0.5 * h * (y0.v + vp);
        let v = y0.v + 0.5 * h * (y0.a + ap);
        let a = eom.acceleration(t1, x, v);
        Trial {
            end: Sample { t: t1, x, v, a },
            err: 0.0,
            evals: 2,
        }
    }
}
