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

/// Yoshida's fourth-order symplectic composition of velocity Verlet (H. Yoshida, "Construction
/// of higher order symplectic integrators", Phys. Lett. A 150 (1990) 262-268; Hairer, Lubich &
/// Wanner, Geometric Numerical Integration, II.4, the "triple jump"): three Verlet substeps of
/// sizes w1 h, w0 h, w1 h with w1 = 1 / (2 - 2^(1/3)), w0 = 1 - 2 w1. Fixed step,
/// 3 evaluations per step.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Yoshida4;

/// w1 = 1 / (2 - 2^(1/3)).
const W1: f64 = 1.351_207_191_959_657_8;
/// w0 = 1 - 2 w1 = -2^(1/3) / (2 - 2^(1/3)).
const W0: f64 = 1.0 - 2.0 * W1;

impl Stepper for Yoshida4 {
    const ADAPTIVE: bool = false;
    const ORDER: i32 = 4;

    #[inline]
    fn attempt<E: EquationOfMotion + ?Sized>(
        &mut self,
        eom: &E,
        y0: Sample,
        h: f64,
        t1: f64,
        rtol: f64,
        atol: f64,
    ) -> Trial {
        let mut verlet = Verlet;
        let (h1, h0) = (W1 * h, W0 * h);
        let s1 = verlet.attempt(eom, y0, h1, y0.t + h1, rtol, atol).end;
        let s2 = verlet.attempt(eom, s1, h0, y0.t + h1 + h0, rtol, atol).end;
        let end = verlet.attempt(eom, s2, h1, t1, rtol, atol).end;
        Trial {
            end,
            err: 0.0,
            evals: 3,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yoshida_weights() {
        // 2 w1 + w0 = 1 (consistency) and 2 w1^3 + w0^3 = 0 (third-order error cancels).
        assert!((2.0 * W1 + W0 - 1.0).abs() < 1e-15);
        assert!((2.0 * W1.powi(3) + W0.powi(3)).abs() < 1e-14);
        assert!((W1 - 1.0 / (2.0 - 2f64.cbrt())).abs() < 1e-15);
    }
}
