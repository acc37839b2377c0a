//! Tests of `special::elliptic` against independent references: Abramowitz & Stegun tables and
//! closed forms, Legendre's relation, numerical quadrature written here, the nome series and
//! reference values from mpmath 1.3.0 (30 digits).

// Reference values are quoted with the digits of their source, beyond f64's 17.
#![allow(clippy::excessive_precision)]

use approx::assert_relative_eq;
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};
use tlp_surge::special::elliptic::{ellipe, ellipk, jacobi, nome, Jacobi};

/// Tolerances, in one place.
mod tol {
    /// Relative accuracy promised for K(m) and E(m).
    pub const COMPLETE: f64 = 1e-15;
    /// Absolute accuracy of sn, cn, dn for moderate |u|.
    pub const JACOBI: f64 = 2e-15;
    /// Absolute accuracy of sn, cn, dn at |u| ~ 1e4 (phase n ulp(4K)).
    pub const JACOBI_LARGE_U: f64 = 2e-12;
    /// Agreement with quadrature (quadrature itself good to ~1e-15).
    pub const QUADRATURE: f64 = 1e-14;
}

/// Neumaier (compensated) sum, so that quadrature with thousands of nodes keeps 1e-16.
fn neumaier(values: impl Iterator<Item = f64>) -> f64 {
    let (mut sum, mut comp) = (0.0_f64, 0.0_f64);
    for v in values {
        let t = sum + v;
        comp += if sum.abs() >= v.abs() {
            (sum - t) + v
        } else {
            (v - t) + sum
        };
        sum = t;
    }
    sum + comp
}

/// Trapezoid rule for ∫0^(π/2) f(sin²θ) dθ. The integrand is π-periodic and even, so the rule is
/// spectrally accurate: (1/2) (π/n) Σ_k f(sin²(kπ/n)).
fn quarter_integral(f: impl Fn(f64) -> f64, n: usize) -> f64 {
    let h = PI / n as f64;
    0.5 * h * neumaier((0..n).map(|k| f((k as f64 * h).sin().powi(2))))
}

/// Gauss-Legendre nodes and weights on [-1, 1] by Newton iteration on P_n.
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            // P_n(x) and P_(n-1)(x) by the three-term recurrence.
            let (mut p0, mut p1) = (1.0_f64, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

/// F(φ|m) = ∫0^φ dθ / sqrt(1 - m sin²θ) by composite 20-point Gauss-Legendre.
fn incomplete_f(phi: f64, m: f64) -> f64 {
    let gl = gauss_legendre(20);
    let panels = 64;
    let h = phi / panels as f64;
    neumaier((0..panels).flat_map(|p| {
        let mid = (p as f64 + 0.5) * h;
        gl.iter().map(move |&(x, w)| {
            let th = mid + 0.5 * h * x;
            w * 0.5 * h / (1.0 - m * th.sin().powi(2)).sqrt()
        })
    }))
}

#[test]
fn k_matches_abramowitz_stegun_table_17_1() {
    // A&S Table 17.1 (K as a function of m).
    let table = [
        (0.0, FRAC_PI_2),
        (0.1, 1.612_441_348_720_219_4),
        (0.5, 1.854_074_677_301_371_9),
        (0.9, 2.578_092_113_348_173_3),
    ];
    for (m, k) in table {
        assert_relative_eq!(ellipk(m).unwrap(), k, max_relative = tol::COMPLETE);
    }
}

#[test]
fn k_of_one_half_is_the_lemniscatic_closed_form() {
    // K(1/2) = Γ(1/4)² / (4 sqrt(π)), Γ(1/4) = 3.6256099082219083119 (A&S Table 6.1).
    let gamma_quarter = 3.625_609_908_221_908_3_f64;
    let closed = gamma_quarter * gamma_quarter / (4.0 * PI.sqrt());
    assert_relative_eq!(ellipk(0.5).unwrap(), closed, max_relative = tol::COMPLETE);
}

#[test]
fn k_and_e_match_quadrature_including_negative_m() {
    for m in [-50.0, -5.0, -1.0, -0.2, 0.05, 0.3, 0.7, 0.95, 0.99] {
        let n = 8000;
        let k = quarter_integral(|s| 1.0 / (1.0 - m * s).sqrt(), n);
        let e = quarter_integral(|s| (1.0 - m * s).sqrt(), n);
        assert_relative_eq!(ellipk(m).unwrap(), k, max_relative = 2.0 * tol::COMPLETE);
        assert_relative_eq!(ellipe(m).unwrap(), e, max_relative = 2.0 * tol::COMPLETE);
    }
}

#[test]
fn e_matches_tabulated_values() {
    // A&S Table 17.1 (E as a function of m) and mpmath for m = -3.
    let table = [
        (0.0, FRAC_PI_2),
        (0.5, 1.350_643_881_047_675_5),
        (0.9, 1.104_774_732_704_073_3),
        (-3.0, 2.422_112_055_136_919),
        (1.0, 1.0),
    ];
    for (m, e) in table {
        assert_relative_eq!(ellipe(m).unwrap(), e, max_relative = tol::COMPLETE);
    }
}

#[test]
fn legendre_relation_holds() {
    // E K' + E' K - K K' = π/2 (A&S 17.3.13).
    for m in [1e-6, 0.01, 0.2, 0.5, 0.8, 0.999] {
        let (k, e) = (ellipk(m).unwrap(), ellipe(m).unwrap());
        let (kp, ep) = (ellipk(1.0 - m).unwrap(), ellipe(1.0 - m).unwrap());
        assert_relative_eq!(e * kp + ep * k - k * kp, FRAC_PI_2, max_relative = 4e-15);
    }
}

#[test]
fn k_small_m_series() {
    // K = π/2 (1 + m/4 + 9 m²/64 + 25 m³/256 + ...), A&S 17.3.11.
    for m in [1e-12, 1e-8, -1e-8, 1e-4] {
        let series = FRAC_PI_2 * (1.0 + m / 4.0 + 9.0 * m * m / 64.0 + 25.0 * m * m * m / 256.0);
        assert_relative_eq!(ellipk(m).unwrap(), series, max_relative = 1e-15);
    }
}

#[test]
fn k_extreme_parameters_follow_the_logarithmic_limit() {
    // K(m) = ln(4 / k') + O(k'^2 ln k') as m -> 1 (A&S 17.3.26); for m -> -inf,
    // K(m) = K(mu) / sqrt(1 - m) with mu = -m/(1 - m) -> 1, so K ~ ln(4 sqrt(1 - m)) / sqrt(1 - m).
    let m1 = f64::EPSILON;
    let kp = m1.sqrt();
    assert_relative_eq!(
        ellipk(1.0 - m1).unwrap(),
        (4.0 / kp).ln(),
        max_relative = 1e-14
    );
    let s = (1.0 + 1e300_f64).sqrt();
    assert_relative_eq!(
        ellipk(-1e300).unwrap(),
        (4.0 * s).ln() / s,
        max_relative = 1e-14
    );
}

#[test]
fn invalid_parameters_are_rejected_with_the_value() {
    for m in [1.0, 1.5, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = ellipk(m).unwrap_err();
        assert_eq!(e.name, "m");
        assert!(e.to_string().contains("< 1"), "{e}");
    }
    for m in [1.0 + 1e-15, f64::NAN] {
        assert_eq!(ellipe(m).unwrap_err().name, "m");
    }
    assert_eq!(jacobi(f64::NAN, 0.5).unwrap_err().name, "u");
    assert_eq!(jacobi(f64::INFINITY, 0.5).unwrap_err().name, "u");
    assert_eq!(jacobi(1.0, 1.5).unwrap_err().name, "m");
    assert_eq!(jacobi(1.0, f64::NAN).unwrap_err().name, "m");
    let e = jacobi(1.0, 2.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid m = 2: must be a finite number <= 1 (elliptic parameter m = k^2)"
    );
    assert!(nome(-0.1).is_nan() && nome(1.1).is_nan() && nome(f64::NAN).is_nan());
}

fn assert_jacobi(j: Jacobi, sn: f64, cn: f64, dn: f64, tol: f64) {
    assert!(
        (j.sn - sn).abs() <= tol && (j.cn - cn).abs() <= tol && (j.dn - dn).abs() <= tol,
        "got {j:?}, expected sn {sn} cn {cn} dn {dn} (tol {tol})"
    );
}

#[test]
fn jacobi_inverts_the_incomplete_integral_by_quadrature() {
    // u = F(φ|m) by Gauss-Legendre here, then sn = sin φ, cn = cos φ, dn = sqrt(1 - m sin²φ).
    for m in [-4.0, -0.5, 0.0, 0.1, 0.5, 0.9, 0.99] {
        for phi in [0.05, 0.4, 1.0, 1.5, 2.2, 3.0, 4.5, -1.3] {
            let u = incomplete_f(phi, m);
            let j = jacobi(u, m).unwrap();
            let (s, c) = f64::sin_cos(phi);
            assert_jacobi(
                j,
                s,
                c,
                (1.0 - m * s * s).sqrt(),
                tol::QUADRATURE * (1.0 + m.abs()),
            );
        }
    }
}

#[test]
fn jacobi_matches_reference_values() {
    // (u, m, sn, cn, dn) from mpmath 1.3.0 ellipfun at 30 digits.
    let cases = [
        (
            0.5,
            0.3,
            0.474_215_622_711_820_63,
            0.880_408_736_426_462_43,
            0.965_678_964_745_951_2,
        ),
        (
            2.0,
            0.9,
            0.981_615_869_518_493_8,
            0.190_867_191_286_117_47,
            0.364_399_857_626_901_7,
        ),
        (
            3.0,
            -2.0,
            -0.678_922_877_156_475_3,
            -0.734_209_593_286_258_8,
            1.386_316_178_313_177,
        ),
        (
            1.5,
            0.999,
            0.905_306_713_635_151_2,
            0.424_758_465_774_518,
            0.425_722_132_961_014,
        ),
    ];
    for (u, m, sn, cn, dn) in cases {
        assert_jacobi(jacobi(u, m).unwrap(), sn, cn, dn, tol::JACOBI);
    }
    // Large argument: 1e4 / 4K(0.5) = 1348 periods.
    assert_jacobi(
        jacobi(1e4, 0.5).unwrap(),
        0.738_450_001_069_371_8,
        -0.674_308_235_097_751_7,
        0.852_845_705_834_485_9,
        tol::JACOBI_LARGE_U,
    );
}

#[test]
fn jacobi_quarter_and_half_quarter_periods_closed_forms() {
    // A&S 16.5: sn(K) = 1, cn(K) = 0, dn(K) = k'; sn(K/2) = 1/sqrt(1+k'),
    // cn(K/2) = sqrt(k'/(1+k')), dn(K/2) = sqrt(k').
    for m in [0.01, 0.2, 0.5, 0.8, 0.99, 0.999_999] {
        let k = ellipk(m).unwrap();
        let kp = (1.0 - m).sqrt();
        assert_jacobi(jacobi(k, m).unwrap(), 1.0, 0.0, kp, tol::JACOBI);
        assert_jacobi(
            jacobi(0.5 * k, m).unwrap(),
            1.0 / (1.0 + kp).sqrt(),
            (kp / (1.0 + kp)).sqrt(),
            kp.sqrt(),
            tol::JACOBI,
        );
    }
}

#[test]
fn jacobi_limits_m0_and_m1() {
    for u in [0.0, 0.3, -1.7, 5.0, 123.4, -1e4] {
        let j = jacobi(u, 0.0).unwrap();
        assert_jacobi(j, u.sin(), u.cos(), 1.0, tol::JACOBI);
        let j = jacobi(u, 1.0).unwrap();
        let sech = 1.0 / u.cosh();
        assert_jacobi(j, u.tanh(), sech, sech, tol::JACOBI);
    }
}

#[test]
fn jacobi_near_the_limits_follows_the_a_s_expansions() {
    // A&S 16.13.1-3, small m: sn ≈ sin u - (m/4)(u - sin u cos u) cos u, etc.
    let m = 1e-7;
    for u in [0.3, 1.0, 2.5, 6.0] {
        let (s, c) = f64::sin_cos(u);
        let d = u - s * c;
        let j = jacobi(u, m).unwrap();
        assert_jacobi(
            j,
            s - 0.25 * m * d * c,
            c + 0.25 * m * d * s,
            1.0 - 0.5 * m * s * s,
            1e-13,
        );
    }
    // A&S 16.15.1-3, m near 1 with m1 = 1 - m:
    // sn ≈ tanh u + (m1/4)(sinh u cosh u - u) sech²u,
    // cn ≈ sech u - (m1/4)(sinh u cosh u - u) tanh u sech u,
    // dn ≈ sech u + (m1/4)(sinh u cosh u + u) tanh u sech u.
    let m1 = 1e-7;
    for u in [0.3, 1.0, 2.5, 4.0] {
        let (sh, ch, th) = (f64::sinh(u), f64::cosh(u), f64::tanh(u));
        let se = 1.0 / ch;
        let j = jacobi(u, 1.0 - m1).unwrap();
        assert_jacobi(
            j,
            th + 0.25 * m1 * (sh * ch - u) * se * se,
            se - 0.25 * m1 * (sh * ch - u) * th * se,
            se + 0.25 * m1 * (sh * ch + u) * th * se,
            1e-12,
        );
    }
}

#[test]
fn jacobi_derivatives_by_finite_differences() {
    // d sn/du = cn dn, d cn/du = -sn dn, d dn/du = -m sn cn (A&S 16.16).
    let h = 1e-5;
    for m in [-3.0, 0.0, 0.3, 0.8, 0.99, 1.0] {
        for i in 0..40 {
            let u = -7.0 + 0.37 * i as f64;
            let (p, q) = (jacobi(u + h, m).unwrap(), jacobi(u - h, m).unwrap());
            let j = jacobi(u, m).unwrap();
            let d = |a: f64, b: f64| (a - b) / (2.0 * h);
            let scale = 1.0 + m.abs();
            assert!(
                (d(p.sn, q.sn) - j.cn * j.dn).abs() < 1e-9 * scale,
                "m {m} u {u}"
            );
            assert!(
                (d(p.cn, q.cn) + j.sn * j.dn).abs() < 1e-9 * scale,
                "m {m} u {u}"
            );
            assert!(
                (d(p.dn, q.dn) + m * j.sn * j.cn).abs() < 1e-9 * scale,
                "m {m} u {u}"
            );
        }
    }
}

#[test]
fn jacobi_periodicity() {
    // sn, cn have period 4K, dn 2K; sn(u + 2K) = -sn, cn(u + 2K) = -cn (A&S 16.8).
    for m in [0.1, 0.5, 0.9, 0.999] {
        let k = ellipk(m).unwrap();
        for i in 0..25 {
            let u = -3.0 + 0.41 * i as f64;
            let j = jacobi(u, m).unwrap();
            let j4 = jacobi(u + 4.0 * k, m).unwrap();
            let j2 = jacobi(u + 2.0 * k, m).unwrap();
            assert_jacobi(j4, j.sn, j.cn, j.dn, 1e-14);
            assert_jacobi(j2, -j.sn, -j.cn, j.dn, 1e-14);
        }
        // After 1000 periods the phase error stays at n ulp(4K).
        let u0 = 0.77;
        let j = jacobi(u0, m).unwrap();
        let far = jacobi(u0 + 4000.0 * k, m).unwrap();
        assert_jacobi(far, j.sn, j.cn, j.dn, 1e-11);
    }
}

#[test]
fn jacobi_at_large_u_matches_quadrature() {
    // u = F(φ|m) + 4K N for N = 1000: sn = sin φ still.
    for m in [0.2, 0.7] {
        let k = ellipk(m).unwrap();
        let phi = 0.9;
        let u = incomplete_f(phi, m) + 4000.0 * k;
        let j = jacobi(u, m).unwrap();
        assert!((j.sn - phi.sin()).abs() < 1e-11 && (j.cn - phi.cos()).abs() < 1e-11);
    }
}

#[test]
fn nome_matches_series_and_duality() {
    assert!(nome(0.0).abs() < f64::MIN_POSITIVE);
    assert!((nome(1.0) - 1.0).abs() < f64::EPSILON);
    assert_relative_eq!(nome(0.5), (-PI).exp(), max_relative = 1e-15);
    // A&S 17.3.21: q = ε + 2ε⁵ + 15ε⁹ + 150ε¹³ + 1707ε¹⁷ + ..., ε = (1 - sqrt k')/(2(1 + sqrt k')).
    for m in [1e-10_f64, 1e-3, 0.1, 0.3, 0.5, 0.7] {
        let skp = (1.0 - m).sqrt().sqrt();
        // 1 - sqrt(k') without cancellation: (1 - k')/(1 + sqrt k'), 1 - k' = m/(1 + k').
        let kp = skp * skp;
        let e = (m / (1.0 + kp)) / (1.0 + skp) / (2.0 * (1.0 + skp));
        let series = e
            * (1.0
                + e.powi(4)
                    * (2.0 + e.powi(4) * (15.0 + e.powi(4) * (150.0 + 1707.0 * e.powi(4)))));
        assert_relative_eq!(nome(m), series, max_relative = 2e-15);
    }
    // ln q(m) ln q(1 - m) = π² (K'/K times K/K').
    for m in [0.05, 0.25, 0.6, 0.9] {
        assert_relative_eq!(
            nome(m).ln() * nome(1.0 - m).ln(),
            PI * PI,
            max_relative = 1e-14
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn identities_for_0_le_m_le_1(u in -1e4..1e4_f64, m in 0.0..=1.0_f64) {
        let j = jacobi(u, m).unwrap();
        prop_assert!((j.sn * j.sn + j.cn * j.cn - 1.0).abs() < 4e-15);
        prop_assert!((j.dn * j.dn + m * j.sn * j.sn - 1.0).abs() < 4e-15);
        prop_assert!(j.sn.abs() <= 1.0 + 1e-15 && j.cn.abs() <= 1.0 + 1e-15);
        prop_assert!(j.dn <= 1.0 + 1e-15 && j.dn >= (1.0 - m).sqrt() - 1e-15);
    }

    #[test]
    fn identities_for_negative_m(u in -1e3..1e3_f64, m in -20.0..0.0_f64) {
        let j = jacobi(u, m).unwrap();
        prop_assert!((j.sn * j.sn + j.cn * j.cn - 1.0).abs() < 1e-14);
        prop_assert!((j.dn * j.dn + m * j.sn * j.sn - 1.0).abs() < 1e-14 * (1.0 - m));
        prop_assert!(j.dn >= 1.0 - 1e-15 && j.dn <= (1.0 - m).sqrt() * (1.0 + 1e-15));
    }

    #[test]
    fn k_is_increasing_and_above_pi_over_2_for_positive_m(m in -100.0..0.999_999_f64) {
        let k = ellipk(m).unwrap();
        let k2 = ellipk(m + 1e-7 * (1.0 - m)).unwrap();
        prop_assert!(k2 > k);
        prop_assert!((m > 0.0) == (k > FRAC_PI_2) || m.abs() < 1e-15);
    }
}
