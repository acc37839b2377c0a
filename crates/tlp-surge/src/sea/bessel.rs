//! Bessel functions J0, J1, Y0, Y1 for the MacCamy-Fuchs coefficient, by quadrature of their
//! integral representations (Abramowitz & Stegun 9.1.21 and 9.1.22, Watson §6.21):
//!
//! J_n(x) = (1/π) ∫₀^π cos(n τ − x sin τ) dτ,
//! Y_n(x) = (1/π) ∫₀^π sin(x sin τ − n τ) dτ − (1/π) ∫₀^∞ (e^{nt} + (−1)ⁿ e^{−nt}) e^{−x sinh t} dt,
//!
//! each by composite 20-point Gauss-Legendre (tested to 1e-13 against tabulated values at x = 1
//! and x = 10, and against the small-x series of the MacCamy-Fuchs coefficient).

use super::gauss::GaussLegendre;
use std::f64::consts::PI;

fn composite(f: &dyn Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    let gl = GaussLegendre::cached20();
    let h = (b - a) / panels as f64;
    (0..panels)
        .map(|i| gl.integrate(f, a + i as f64 * h, a + (i + 1) as f64 * h))
        .sum()
}

/// J_n(x) for n = 0 or 1, x > 0.
pub fn bessel_j(n: u32, x: f64) -> f64 {
    let nf = f64::from(n);
    let panels = 8 + (x.abs() / 2.0).ceil() as usize;
    composite(&|t: f64| (nf * t - x * t.sin()).cos(), 0.0, PI, panels) / PI
}

/// Y_n(x) for n = 0 or 1, x > 0.
pub fn bessel_y(n: u32, x: f64) -> f64 {
    let nf = f64::from(n);
    let panels = 8 + (x / 2.0).ceil() as usize;
    let first = composite(&|t: f64| (x * t.sin() - nf * t).sin(), 0.0, PI, panels);
    let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
    // e^{-x sinh t} < 1e-40 beyond x sinh t = 92 + n t
    let mut upper: f64 = 1.0;
    while x * upper.sinh() < 92.0 + nf * upper {
        upper *= 1.5;
    }
    let second = composite(
        &|t: f64| ((nf * t).exp() + sign * (-nf * t).exp()) * (-x * t.sinh()).exp(),
        0.0,
        upper,
        64,
    );
    (first - second) / PI
}

/// MacCamy-Fuchs effective inertia coefficient of a vertical circular cylinder of radius a in a
/// wave of wavenumber k: Cm = 4 / (π (ka)² |H1'(ka)|), with H1' = J1' + i Y1',
/// J1'(x) = J0(x) − J1(x)/x, Y1'(x) = Y0(x) − Y1(x)/x. Tends to 2 as ka → 0.
pub fn maccamy_fuchs_cm(ka: f64) -> f64 {
    let j1p = bessel_j(0, ka) - bessel_j(1, ka) / ka;
    let y1p = bessel_y(0, ka) - bessel_y(1, ka) / ka;
    4.0 / (PI * ka * ka * j1p.hypot(y1p))
}
