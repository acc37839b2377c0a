//! Velocity Verlet (Störmer-Verlet), the second-order symplectic method for x'' = a(t, x)
//! (Hairer, Lubich & Wanner, Geometric Numerical Integration, I.1.4 and VI.3):
//!
//! ```text
//! v_{1/2} = v_0 + h/2 a(t_0, x_0)
//! x_1     = x_0 + h v_{1/2}
//! v_1     = v_{1/2} + h/2 a(t_1, x_1)
//! ```
//!
//! For an autonomous conservative system the energy error stays bounded (O(h²)) for
//! exponentially long times instead of drifting. Only valid when the acceleration does not depend
//! on the velocity; [`super::integrate`] refuses damped equations.

use super::driver::{Stepper, Trial};
use crate::eom::EquationOfMotion;
use crate::solve::Sample;

/// Velocity Verlet (fixed step, 1 evaluation per step).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Verlet;

impl Stepper for Verlet {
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
        let hh = 0.5 * h;
        let v_half = y0.v + hh * y0.a;
        let x = y0.x + h * v_half;
        // The acceleration does not depend on v; v_half is passed only to fill the argument.
        let a_half = eom.acceleration(t1, x, v_half);
        let v = v_half + hh * a_half;
        Trial {
            end: Sample {
                t: t1,
                x,
                v,
                a: a_half,
            },
            err: 0.0,
            evals: 1,
        }
    }
}
