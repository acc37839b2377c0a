//! The classical fourth-order Runge-Kutta method (Hairer, Norsett & Wanner, Solving ODEs I,
//! II.1, Table 1.2, left), for y = (x, v), f = (v, a).

use super::driver::{Stepper, Trial};
use crate::eom::EquationOfMotion;
use crate::solve::Sample;

/// Classical RK4 (fixed step, 4 evaluations per step: k1 is the previous end acceleration).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Rk4;

impl Stepper for Rk4 {
    const ADAPTIVE: bool = false;
    const ORDER: i32 = 4;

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
        let hh = 0.5 * h;
        let h6 = h / 6.0;
        let tm = y0.t + hh;
        // The v updates are written as v - (-h) a with the negated step sizes hidden from the
        // optimiser, so that they are not isomorphic to the x updates x + h v: otherwise
        // LLVM's SLP vectorizer packs (x, v) pairs into SIMD registers and the shuffles between
        // the scalar accelerations and the packed updates cost ~25% of the throughput
        // (measured with bench/compare-rk4-c.sh). The results are bitwise identical.
        let (nh, nhh, nh6) = std::hint::black_box((-h, -hh, -h6));
        // k1 = (v0, a0)
        let x2 = y0.x + hh * y0.v;
        let v2 = y0.v - nhh * y0.a;
        let a2 = eom.acceleration(tm, x2, v2);
        let x3 = y0.x + hh * v2;
        let v3 = y0.v - nhh * a2;
        let a3 = eom.acceleration(tm, x3, v3);
        let x4 = y0.x + h * v3;
        let v4 = y0.v - nh * a3;
        let a4 = eom.acceleration(t1, x4, v4);
        let x = y0.x + h6 * (y0.v + 2.0 * (v2 + v3) + v4);
        let v = y0.v - nh6 * (y0.a + 2.0 * (a2 + a3) + a4);
        let a = eom.acceleration(t1, x, v);
        Trial {
            end: Sample { t: t1, x, v, a },
            err: 0.0,
            evals: 4,
        }
    }
}
