//! Mean wave drift in surge on vertical surface-piercing columns from the MacCamy-Fuchs
//! diffraction solution, by the far-field momentum balance (Maruo 1960; Newman 1967), used
//! when a planar case has no `[drift]` table.
//!
//! # Derivation
//!
//! A fixed vertical cylinder of radius a standing on the sea bed in water of depth h scatters
//! the incident wave η = A e^{i(kx − ωt)} into (MacCamy & Fuchs 1954)
//!
//! φ_s = −(i g A / ω) Z(z) Σ_n ε_n iⁿ (−J_n'(ka) / H_n'(ka)) H_n(kr) cos nθ,
//!
//! Z = cosh k(z + h) / cosh kh, ε_0 = 1, ε_n = 2, H_n = H_n^(1) = J_n + i Y_n. Far away,
//! H_n(kr) → √(2/(π k r)) e^{i(kr − nπ/2 − π/4)}, so the scattered elevation is
//! A √(2/(π k r)) S(θ) e^{i(kr − π/4)} with S(θ) = −Σ ε_n B_n cos nθ, B_n = J_n'(ka)/H_n'(ka).
//! It carries the power P(θ) dθ = ½ ρ g A² C_g (2 / (π k)) |S(θ)|² dθ into direction θ and
//! with it the momentum P/C. The same power is taken out of the incident wave (optical
//! theorem) with its momentum along +x, so the mean force on the cylinder is
//!
//! F̄ = (1/C) ∫ P(θ) (1 − cos θ) dθ = ρ g A² (C_g / C) (1 / (π k)) ∫₀^{2π} |S(θ)|² (1 − cos θ) dθ,
//!
//! C_g / C = ½ (1 + 2kh / sinh 2kh). The θ integral follows from the orthogonality of cos nθ
//! (see `scattered_momentum_integral`; the tests check it against the trapezoid rule). The
//! coefficient reported is T(ω) = F̄ / A² [N/m²].
//!
//! Checks (tests below): the near-field pressure integration on the same potential (the
//! waterline term −¼ ρ g ∮ |η|² n dl and the velocity-squared term ¼ ρ ∬ |∇φ|² n dS) gives the
//! same force to 1e-12 in finite and deep water (measured: 1e-14); in short waves in deep water
//! F̄ → ⅔ ρ g A² a, the geometric-optics reflection from the lit half of the circle (0.06 %
//! below it at ka = 160).
//!
//! # Simplifications (also in the commands' `warnings`)
//!
//! - the body is held fixed (diffraction only; the waves radiated by its motion are left out);
//! - a column of draft d < h is given the bottom-mounted cylinder's force times the fraction of
//!   the incident energy flux that passes above z = −d,
//!   f = ∫_{−d}^0 cosh² k(z+h) dz / ∫_{−h}^0 cosh² k(z+h) dz (→ 1 − e^{−2kd} in deep water);
//! - columns do not interact (the forces of several columns are summed); members that are not
//!   vertical and surface-piercing (pontoons, braces) get no drift;
//! - only the mean: the record's constant surge force 2 ∫ S(ω) T(ω) dω (no slow drift; a
//!   `[drift]` table from a potential-flow code gives Newman's slow drift as well).

use super::members::Member;
use super::PlanarError;
use crate::sea::{Airy, DriftSpec, DriftTable};
use std::f64::consts::PI;

/// The frequency grid of the far-field drift table: 0.02 to 6 rad/s [rad/s] in 300 steps.
pub const TABLE_OMEGA_RAD_S: (f64, f64, usize) = (0.02, 6.0, 300);

/// B_n = J_n'(x) / H_n'(x) for n = 0, 1, … while the terms matter (|B_n|² > 1e-30 once
/// n > x), as (re, im) pairs.
fn scattering_coefficients(x: f64) -> Vec<(f64, f64)> {
    let jp = |n: i32| {
        if n == 0 {
            -libm::j1(x)
        } else {
            0.5 * (libm::jn(n - 1, x) - libm::jn(n + 1, x))
        }
    };
    let yp = |n: i32| {
        if n == 0 {
            -libm::y1(x)
        } else {
            0.5 * (libm::yn(n - 1, x) - libm::yn(n + 1, x))
        }
    };
    let mut out = Vec::new();
    let n_max = (x + 4.0 * x.cbrt() + 30.0) as i32;
    for n in 0..=n_max {
        let (j, y) = (jp(n), yp(n));
        if !y.is_finite() || y.abs() > 1e150 {
            break;
        }
        // J' / (J' + i Y') = J' (J' − i Y') / (J'² + Y'²)
        let d = j * j + y * y;
        let b = (j * j / d, -j * y / d);
        let small = b.0 * b.0 + b.1 * b.1 < 1e-30;
        out.push(b);
        if small && f64::from(n) > x {
            break;
        }
    }
    out
}

/// ∫₀^{2π} |S(θ)|² (1 − cos θ) dθ for the scattering coefficients `b` (module doc), by the
/// orthogonality of cos nθ: with c_n = ε_n B_n,
/// ∫ |S|² dθ = 2π |c_0|² + π Σ_{n≥1} |c_n|² and
/// ∫ |S|² cos θ dθ = 2π Re(c_0 c̄_1) + π Σ_{n≥1} Re(c_n c̄_{n+1}).
fn scattered_momentum_integral(b: &[(f64, f64)]) -> f64 {
    let c = |n: usize| -> (f64, f64) {
        match b.get(n) {
            Some(&(re, im)) => {
                let e = if n == 0 { 1.0 } else { 2.0 };
                (e * re, e * im)
            }
            None => (0.0, 0.0),
        }
    };
    let mut total = 0.0;
    let mut forward = 0.0;
    for n in 0..b.len() {
        let (cr, ci) = c(n);
        let (dr, di) = c(n + 1);
        let w = if n == 0 { 2.0 * PI } else { PI };
        total += w * (cr * cr + ci * ci);
        forward += w * (cr * dr + ci * di);
    }
    total - forward
}

/// C_g / C = ½ (1 + 2kh / sinh 2kh), written with e^{−2kh} so that it holds for any kh > 0.
pub fn group_to_phase_velocity(k: f64, h: f64) -> f64 {
    let e = (-2.0 * k * h).exp();
    0.5 * (1.0 + 4.0 * k * h * e / (1.0 - e * e))
}

/// The fraction of the incident energy flux above z = −d in water of depth h (module doc),
/// written with exponentials of negative arguments so that it holds for any kh > 0.
pub fn energy_flux_fraction(k: f64, h: f64, d: f64) -> f64 {
    if d >= h {
        return 1.0;
    }
    let e = |x: f64| (-x).exp();
    let below = 4.0 * k * (h - d) * e(2.0 * k * h) + e(2.0 * k * d) - e(2.0 * k * (2.0 * h - d));
    let all = 4.0 * k * h * e(2.0 * k * h) + 1.0 - e(4.0 * k * h);
    1.0 - below / all
}

/// Mean surge drift coefficient T = F̄ / A² [N/m²] of a fixed vertical cylinder of radius
/// `radius_m` [m] standing on the bed in water of depth `depth_m` [m], for waves of wavenumber
/// `k` [rad/m], with water density `rho` [kg/m³] and gravity `g` [m/s²] (module doc).
pub fn bottom_mounted_coefficient(k: f64, radius_m: f64, depth_m: f64, rho: f64, g: f64) -> f64 {
    let b = scattering_coefficients(k * radius_m);
    rho * g * group_to_phase_velocity(k, depth_m) / (PI * k) * scattered_momentum_integral(&b)
}

/// Mean surge drift coefficient [N/m²] of a column of draft `draft_m` [m]: the bottom-mounted
/// cylinder's times [`energy_flux_fraction`].
pub fn column_coefficient(
    k: f64,
    radius_m: f64,
    draft_m: f64,
    depth_m: f64,
    rho: f64,
    g: f64,
) -> f64 {
    bottom_mounted_coefficient(k, radius_m, depth_m, rho, g)
        * energy_flux_fraction(k, depth_m, draft_m)
}

/// The members that get a far-field drift: vertical (same x and y at both ends) and piercing
/// the still-water level.
#[allow(clippy::float_cmp)] // exact equality of the given coordinates defines "vertical"
pub fn drift_columns(members: &[Member]) -> Vec<&Member> {
    members
        .iter()
        .filter(|m| {
            let vertical = m.from_m[0] == m.to_m[0] && m.from_m[1] == m.to_m[1];
            let (lo, hi) = (m.from_m[2].min(m.to_m[2]), m.from_m[2].max(m.to_m[2]));
            vertical && lo < 0.0 && hi >= 0.0
        })
        .collect()
}

/// The far-field drift table of `members`' columns on [`TABLE_OMEGA_RAD_S`] (the columns'
/// coefficients summed), or `None` when no member is a column.
///
/// # Errors
/// [`PlanarError::Table`] when the dispersion relation has no root (not for valid depths).
pub fn far_field_table(
    members: &[Member],
    airy: &Airy,
    rho: f64,
    g: f64,
) -> Result<Option<DriftTable>, PlanarError> {
    let columns = drift_columns(members);
    if columns.is_empty() {
        return Ok(None);
    }
    let (lo, hi, n) = TABLE_OMEGA_RAD_S;
    let mut spec = DriftSpec::default();
    for i in 0..=n {
        let w = lo + (hi - lo) * i as f64 / n as f64;
        let k = airy
            .wavenumber(w)
            .map_err(|e| PlanarError::Table(e.to_string()))?;
        let c: f64 = columns
            .iter()
            .map(|m| {
                let draft = -m.from_m[2].min(m.to_m[2]);
                column_coefficient(k, m.radius_m(), draft, airy.depth(), rho, g)
            })
            .sum();
        spec.omega_rad_s.push(w);
        spec.coefficient_n_m2.push(c);
    }
    DriftTable::new(&spec)
        .map(Some)
        .map_err(|e| PlanarError::Table(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rustfft::num_complex::Complex64;

    const RHO: f64 = 1025.0;
    const G: f64 = 9.80665;

    fn hankel_prime(n: i32, x: f64) -> Complex64 {
        let (j, y) = if n == 0 {
            (-libm::j1(x), -libm::y1(x))
        } else {
            (
                0.5 * (libm::jn(n - 1, x) - libm::jn(n + 1, x)),
                0.5 * (libm::yn(n - 1, x) - libm::yn(n + 1, x)),
            )
        };
        Complex64::new(j, y)
    }

    /// Near-field mean force / A² on a bottom-mounted cylinder from the total potential on its
    /// surface, φ(a, θ, z) = −(i g/ω) Z(z) Σ ε_n iⁿ 2i / (π k a H_n'(ka)) cos nθ (per unit A):
    /// −¼ ρ g a ∮ |η|² cos θ dθ + ¼ ρ a ∬ (|φ_θ|²/a² + |φ_z|²) cos θ dθ dz, with η = (iω/g) φ
    /// at z = 0. Independent of the far-field formula: other terms, other integrals.
    fn near_field(k: f64, a: f64, h: f64) -> f64 {
        let omega = (G * k * (k * h).tanh()).sqrt();
        let x = k * a;
        let nmax = (x + 40.0) as i32;
        // P(θ) = φ at z = 0 over Z(0) = 1: coefficients p_n of cos nθ
        let coef: Vec<Complex64> = (0..=nmax)
            .map(|n| {
                let e = if n == 0 { 1.0 } else { 2.0 };
                let hp = hankel_prime(n, x);
                if !hp.re.is_finite() || !hp.im.is_finite() {
                    return Complex64::new(0.0, 0.0);
                }
                Complex64::new(0.0, -G / omega)
                    * Complex64::new(0.0, 1.0).powi(n)
                    * e
                    * Complex64::new(0.0, 2.0)
                    / (PI * x * hp)
            })
            .collect();
        // ∫ Z² dz and ∫ Z'² dz over (−h, 0), Z = cosh k(z+h)/cosh kh
        // (with e = e^{−2kh}: sinh 2kh = (1 − e²)/(2e), cosh² kh = (1 + e)²/(4e))
        let e = (-2.0 * k * h).exp();
        let iz2 = (2.0 * h * e + (1.0 - e * e) / (2.0 * k)) / (1.0 + e).powi(2);
        let izp2 = k * k * (-2.0 * h * e + (1.0 - e * e) / (2.0 * k)) / (1.0 + e).powi(2);
        let m = 4000;
        let dth = 2.0 * PI / m as f64;
        let mut f = 0.0;
        for i in 0..m {
            let th = i as f64 * dth;
            let mut p = Complex64::new(0.0, 0.0);
            let mut pt = Complex64::new(0.0, 0.0);
            for (n, c) in coef.iter().enumerate() {
                let nf = n as f64;
                p += c * (nf * th).cos();
                pt -= c * nf * (nf * th).sin();
            }
            let eta = Complex64::new(0.0, omega / G) * p;
            let waterline = -0.25 * RHO * G * eta.norm_sqr() * a;
            let pressure = 0.25 * RHO * a * (pt.norm_sqr() / (a * a) * iz2 + p.norm_sqr() * izp2);
            f += (waterline + pressure) * th.cos() * dth;
        }
        f
    }

    #[test]
    fn far_field_equals_near_field_pressure_integration() {
        for &(k, a, h) in &[
            (0.02, 9.0, 200.0),
            (0.1, 9.0, 30.0),
            (0.3, 9.0, 200.0),
            (0.5, 5.0, 12.0),
            (1.0, 9.0, 40.0),
            (2.0, 3.0, 200.0),
        ] {
            let far = bottom_mounted_coefficient(k, a, h, RHO, G);
            let near = near_field(k, a, h);
            assert!(
                (far - near).abs() <= 1e-12 * near.abs(),
                "k = {k}, a = {a}, h = {h}: far {far}, near {near}"
            );
        }
    }

    #[test]
    fn closed_form_theta_integral_equals_the_trapezoid_rule() {
        // the trapezoid rule on 4 N + 8 points is exact for the trigonometric polynomial of
        // degree 2 N + 1 that |S|² (1 − cos θ) is
        for x in [0.05, 0.9, 3.0, 17.0] {
            let b = scattering_coefficients(x);
            let m = 4 * b.len() + 8;
            let dth = 2.0 * PI / m as f64;
            let trap: f64 = (0..m)
                .map(|i| {
                    let th = i as f64 * dth;
                    let (mut re, mut im) = (0.0, 0.0);
                    for (n, &(br, bi)) in b.iter().enumerate() {
                        let e = if n == 0 { 1.0 } else { 2.0 };
                        re += e * br * (n as f64 * th).cos();
                        im += e * bi * (n as f64 * th).cos();
                    }
                    (re * re + im * im) * (1.0 - th.cos()) * dth
                })
                .sum();
            let closed = scattered_momentum_integral(&b);
            assert!(
                (closed - trap).abs() < 1e-12 * trap,
                "x = {x}: {closed} vs {trap}"
            );
        }
    }

    #[test]
    fn short_waves_in_deep_water_reflect_two_thirds() {
        // geometric optics: ∫ ½ ρ g A² cos² α · cos α · a dα over the lit half = ⅔ ρ g A² a;
        // the ratio rises towards it: 0.6613 at ka = 20, 0.6662 at ka = 160
        let a = 9.0;
        let mut last = 0.0;
        for &x in &[20.0, 40.0, 80.0, 160.0] {
            let r = bottom_mounted_coefficient(x / a, a, 1e4, RHO, G) / (RHO * G * a);
            assert!(r < 2.0 / 3.0 && r > last, "ka = {x}: {r}");
            last = r;
        }
        assert!(
            (last - 2.0 / 3.0).abs() < 1e-3 * 2.0 / 3.0,
            "ka = 160: {last}"
        );
    }

    #[test]
    fn long_waves_give_the_cube_of_ka() {
        // Rayleigh scattering: |B_0|, |B_1| ~ π (ka)²/4, so |S|² ~ (ka)⁴ and
        // T = ρ g (C_g/C) |S|²-integral / (π k) ∝ ρ g a (ka)³: the log-log slope over a decade
        let a = 9.0;
        let xs = [0.01, 0.02, 0.04, 0.08];
        let ys: Vec<f64> = xs
            .iter()
            .map(|&x| (bottom_mounted_coefficient(x / a, a, 1e5, RHO, G) / (RHO * G * a)).ln())
            .collect();
        let n = xs.len() as f64;
        let lx: Vec<f64> = xs.iter().map(|x: &f64| x.ln()).collect();
        let (mx, my) = (lx.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
        let slope = lx
            .iter()
            .zip(&ys)
            .map(|(x, y)| (x - mx) * (y - my))
            .sum::<f64>()
            / lx.iter().map(|x| (x - mx) * (x - mx)).sum::<f64>();
        assert!((slope - 3.0).abs() < 0.02, "slope {slope}");
    }

    #[test]
    fn energy_flux_fraction_limits() {
        // full depth, shallow water (uniform profile: d/h), deep water (1 − e^{−2kd})
        assert!((energy_flux_fraction(0.3, 100.0, 100.0) - 1.0).abs() < f64::EPSILON);
        let shallow = energy_flux_fraction(1e-6, 100.0, 25.0);
        assert!((shallow - 0.25).abs() < 1e-6, "{shallow}");
        let deep = energy_flux_fraction(0.5, 1e4, 3.0);
        assert!((deep - (1.0 - (-3.0f64).exp())).abs() < 1e-12, "{deep}");
        // against the integral of cosh² by the trapezoid rule at a moderate kh
        let (k, h, d) = (0.04, 200.0, 47.89);
        let m = 200_000;
        let prof = |z: f64| (k * (z + h)).cosh().powi(2);
        let trap = |lo: f64, hi: f64| {
            let dz = (hi - lo) / m as f64;
            (0..=m)
                .map(|i| {
                    let w = if i == 0 || i == m { 0.5 } else { 1.0 };
                    w * prof(lo + i as f64 * dz) * dz
                })
                .sum::<f64>()
        };
        let want = trap(-d, 0.0) / trap(-h, 0.0);
        let got = energy_flux_fraction(k, h, d);
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }

    #[test]
    fn group_velocity_ratio_limits() {
        assert!((group_to_phase_velocity(1.0, 1e4) - 0.5).abs() < 1e-15);
        assert!((group_to_phase_velocity(1e-7, 1.0) - 1.0).abs() < 1e-10);
        let (k, h) = (0.05f64, 30.0f64);
        let want = 0.5 * (1.0 + 2.0 * k * h / (2.0 * k * h).sinh());
        assert!((group_to_phase_velocity(k, h) - want).abs() < 1e-15);
    }
}
