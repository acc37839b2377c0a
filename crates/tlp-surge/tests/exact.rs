//! Tests of the exact free solution against independent oracles: the equation of motion itself
//! (residual, energy), finite differences, a fine RK4 integration written here, the period by
//! quadrature, a naive DFT of the solution and the Lindstedt small-amplitude limit.

use approx::assert_relative_eq;
use std::f64::consts::PI;
use tlp_surge::eom::{Duffing, DuffingParams};
use tlp_surge::samples::{paper_forced, paper_free, PAPER_FREE_AMPLITUDE, TABLE1, TABLE1_WN};
use tlp_surge::solve::exact::{exact_frequency, Branch, ExactError, ExactFree};
use tlp_surge::solve::{CosineSeries, Response};
use tlp_surge::special::elliptic::jacobi;

/// Tolerances, in one place.
mod tol {
    /// Initial conditions (rounding only).
    pub const INITIAL: f64 = 1e-15;
    /// Relative residual of the equation of motion, and relative energy drift (measured: below
    /// 1.5e-15 over t in [0, 1000] s for every case).
    pub const RESIDUAL: f64 = 1e-14;
    /// Period against quadrature (measured: below 3e-16).
    pub const PERIOD: f64 = 4e-15;
    /// Fourier amplitudes against the DFT, relative to A (measured: below 1.2e-15).
    pub const FOURIER: f64 = 1e-14;
}

fn duffing(wn: f64, eps: f64) -> Duffing {
    Duffing::new(DuffingParams::free(wn, eps)).unwrap()
}

/// (wn, eps, A): the paper's free case, softening, strong hardening, near escape, negative A.
const CASES: [(f64, f64, f64); 7] = [
    (1.0, 0.5, 1.0),
    (1.0, -0.3, 1.0),
    (1.0, 0.1, 3.0),
    (2.0, 10.0, 2.0),
    (1.0, -0.95, 1.0),
    (0.7, -0.2, -1.2),
    (1.0, 0.0, 0.8),
];

fn scale(wn: f64, eps: f64, a: f64) -> f64 {
    wn * wn * a.abs() + eps.abs() * a.abs().powi(3)
}

#[test]
fn initial_conditions() {
    for (wn, eps, a) in CASES {
        let e = ExactFree::new(&duffing(wn, eps), a).unwrap();
        let s = e.sample(0.0);
        assert!((s.x - a).abs() <= tol::INITIAL * a.abs());
        assert!(s.v.abs() <= tol::INITIAL);
        let a0 = -(wn * wn * a + eps * a * a * a);
        assert!((s.a - a0).abs() <= 4.0 * tol::INITIAL * scale(wn, eps, a));
    }
}

#[test]
fn branches_and_moduli() {
    let e = ExactFree::new(&paper_free(), PAPER_FREE_AMPLITUDE).unwrap();
    assert_eq!(e.branch(), Branch::Hardening);
    // m = eps A^2 / (2 (wn^2 + eps A^2)) = 0.5 / 3; omega^2 = 1.5.
    assert_relative_eq!(e.modulus(), 1.0 / 6.0, max_relative = 1e-15);
    assert_relative_eq!(e.rate(), 1.5_f64.sqrt(), max_relative = 1e-15);
    let s = ExactFree::new(&duffing(1.0, -0.3), 1.0).unwrap();
    assert_eq!(s.branch(), Branch::Softening);
    // m = -eps A^2 / (2 wn^2 + eps A^2) = 0.3 / 1.7; omega^2 = 1 - 0.15.
    assert_relative_eq!(s.modulus(), 0.3 / 1.7, max_relative = 1e-15);
    assert_relative_eq!(s.rate(), 0.85_f64.sqrt(), max_relative = 1e-15);
    assert_relative_eq!(s.amplitude(), 1.0);
}

#[test]
fn equation_of_motion_residual_over_1000_s() {
    for (wn, eps, a) in CASES {
        let e = ExactFree::new(&duffing(wn, eps), a).unwrap();
        let sc = scale(wn, eps, a);
        let mut worst: f64 = 0.0;
        for k in 0..=100_000 {
            let s = e.sample(k as f64 * 0.01);
            let r = s.a + wn * wn * s.x + eps * s.x.powi(3);
            worst = worst.max(r.abs() / sc);
        }
        assert!(worst < tol::RESIDUAL, "wn {wn} eps {eps} A {a}: {worst:e}");
    }
}

#[test]
fn energy_is_constant() {
    for (wn, eps, a) in CASES {
        let e = ExactFree::new(&duffing(wn, eps), a).unwrap();
        let e0 = 0.5 * wn * wn * a * a + 0.25 * eps * a.powi(4);
        assert_relative_eq!(e.energy(), e0, max_relative = 1e-15);
        for k in 0..=20_000 {
            let s = e.sample(k as f64 * 0.05);
            let en = 0.5 * s.v * s.v + 0.5 * wn * wn * s.x * s.x + 0.25 * eps * s.x.powi(4);
            assert!(
                (en - e0).abs() < tol::RESIDUAL * e0,
                "wn {wn} eps {eps} A {a} t {}: {en} vs {e0}",
                s.t
            );
        }
    }
}

#[test]
fn velocity_and_acceleration_are_the_derivatives() {
    for (wn, eps, a) in CASES {
        let e = ExactFree::new(&duffing(wn, eps), a).unwrap();
        let w = e.rate();
        // Central differences with omega h = 1e-3: truncation ~ (omega h)^2 / 6 relative.
        let h = 1e-3 / w;
        for k in 0..200 {
            let t = 0.173 * k as f64;
            let (p, s, q) = (e.sample(t + h), e.sample(t), e.sample(t - h));
            let dv = ((p.x - q.x) / (2.0 * h) - s.v).abs() / (w * a.abs());
            let da = ((p.v - q.v) / (2.0 * h) - s.a).abs() / (w * w * a.abs());
            assert!(
                dv < 1e-6 && da < 1e-6,
                "{wn} {eps} {a} t {t}: {dv:e} {da:e}"
            );
        }
    }
}

/// Classical RK4 for x'' = -wn^2 x - eps x^3, written here as an independent oracle.
fn rk4(wn: f64, eps: f64, a: f64, h: f64, steps: usize) -> Vec<(f64, f64)> {
    let f = |x: f64| -wn * wn * x - eps * x * x * x;
    let (mut x, mut v) = (a, 0.0);
    let mut out = vec![(x, v)];
    for _ in 0..steps {
        let (k1x, k1v) = (v, f(x));
        let (k2x, k2v) = (v + 0.5 * h * k1v, f(x + 0.5 * h * k1x));
        let (k3x, k3v) = (v + 0.5 * h * k2v, f(x + 0.5 * h * k2x));
        let (k4x, k4v) = (v + h * k3v, f(x + h * k3x));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        out.push((x, v));
    }
    out
}

#[test]
fn agrees_with_a_fine_rk4_integration() {
    for (wn, eps, a) in CASES {
        let e = ExactFree::new(&duffing(wn, eps), a).unwrap();
        // omega h = 1e-3 over 30 rad of elliptic argument: RK4 error ~ 1e-11 A.
        let h = 1e-3 / e.rate();
        let path = rk4(wn, eps, a, h, 30_000);
        for (k, &(x, v)) in path.iter().enumerate().step_by(97) {
            let s = e.sample(k as f64 * h);
            let sc = a.abs().max(1e-300);
            assert!(
                (s.x - x).abs() < 1e-9 * sc,
                "x at t {}: {} vs {x}",
                s.t,
                s.x
            );
            assert!(
                (s.v - v).abs() < 1e-9 * sc * e.rate(),
                "{wn} {eps} {a} v at t {}: {:e}",
                s.t,
                (s.v - v).abs() / sc / e.rate()
            );
        }
    }
}

#[test]
fn softening_cd_form_equals_cn_with_negative_parameter() {
    // Independent form of the softening solution: x = A cn(w t | mu) with
    // w^2 = wn^2 + eps A^2, mu = eps A^2 / (2 (wn^2 + eps A^2)) < 0 (the hardening formulas
    // continued to eps < 0; jacobi() handles mu < 0 by the imaginary-modulus transformation).
    for (wn, eps, a) in [(1.0, -0.3, 1.0), (1.0, -0.95, 1.0), (0.7, -0.2, -1.2)] {
        let e = ExactFree::new(&duffing(wn, eps), a).unwrap();
        let lam = eps * a * a;
        let w = (wn * wn + lam).sqrt();
        let mu = lam / (2.0 * (wn * wn + lam));
        for k in 0..500 {
            let t = 0.31 * k as f64;
            let x = a * jacobi(w * t, mu).unwrap().cn;
            assert!((e.sample(t).x - x).abs() < 1e-12 * a.abs(), "t {t}");
        }
    }
}

#[test]
fn zero_amplitude_linear_and_mirror() {
    let z = ExactFree::new(&paper_free(), 0.0).unwrap();
    assert_relative_eq!(z.frequency(), 1.0, max_relative = 1e-15);
    for k in 0..100 {
        let s = z.sample(0.7 * k as f64);
        assert!(s.x.abs() + s.v.abs() + s.a.abs() < 1e-300);
    }
    assert!(z.harmonics(3).iter().all(|t| t.amplitude.abs() < 1e-300));

    let lin = ExactFree::new(&duffing(1.3, 0.0), 0.8).unwrap();
    for k in 0..100 {
        let t = 0.77 * k as f64;
        let s = lin.sample(t);
        assert!((s.x - 0.8 * (1.3 * t).cos()).abs() < 1e-14 * (1.0 + t));
    }

    for (wn, eps) in [(1.0, 0.5), (1.0, -0.3)] {
        let p = ExactFree::new(&duffing(wn, eps), 1.1).unwrap();
        let n = ExactFree::new(&duffing(wn, eps), -1.1).unwrap();
        assert_relative_eq!(p.frequency(), n.frequency());
        for k in 0..100 {
            let t = 0.37 * k as f64;
            assert!((p.sample(t).x + n.sample(t).x).abs() < 1e-15);
        }
    }
}

/// T = 4 ∫0^A dx / sqrt(2 (V(A) - V(x))) with x = A sin θ:
/// T = 4 ∫0^(π/2) dθ / sqrt(wn^2 + eps A^2 (1 + sin²θ) / 2). The integrand is smooth, even and
/// π-periodic, so the trapezoid rule (1/2)(π/n) Σ f(kπ/n) converges exponentially.
fn period_by_quadrature(wn: f64, eps: f64, a: f64) -> f64 {
    let n = 400;
    let h = PI / n as f64;
    let (mut sum, mut comp) = (0.0_f64, 0.0_f64);
    for k in 0..n {
        let s = (k as f64 * h).sin();
        let f = 1.0 / (wn * wn + 0.5 * eps * a * a * (1.0 + s * s)).sqrt();
        let t = sum + f;
        comp += (sum - t) + f; // f <= sum after the first term (Fast2Sum)
        sum = t;
    }
    4.0 * 0.5 * h * (sum + comp)
}

#[test]
fn period_against_quadrature_and_return_to_a() {
    for (wn, eps, a) in CASES {
        let e = ExactFree::new(&duffing(wn, eps), a).unwrap();
        let tq = period_by_quadrature(wn, eps, a);
        assert_relative_eq!(e.period(), tq, max_relative = tol::PERIOD);
        assert_relative_eq!(e.frequency(), 2.0 * PI / tq, max_relative = tol::PERIOD);
        let t = e.period();
        let s = e.sample(t);
        assert!((s.x - a).abs() < 1e-14 * a.abs() && s.v.abs() < 1e-14 * a.abs() * e.rate());
        assert!((e.sample(0.5 * t).x + a).abs() < 1e-14 * a.abs());
        assert!(e.sample(0.25 * t).x.abs() < 1e-14 * a.abs());
        // After 100 periods.
        assert!((e.sample(100.0 * t).x - a).abs() < 1e-12 * a.abs());
    }
    // Table 1 rows too.
    for row in TABLE1 {
        let w = exact_frequency(TABLE1_WN, row.eps, row.amplitude).unwrap();
        let tq = period_by_quadrature(TABLE1_WN, row.eps, row.amplitude);
        assert_relative_eq!(w, 2.0 * PI / tq, max_relative = tol::PERIOD);
    }
}

#[test]
fn paper_case_frequency() {
    // Reference: closed form evaluated with mpmath 1.3.0 (30 digits) and, independently, the
    // quadrature above.
    let w = exact_frequency(1.0, 0.5, 1.0).unwrap();
    assert_relative_eq!(w, 1.170_781_465_960_041_2, max_relative = 1e-15);
    let e = ExactFree::new(&paper_free(), PAPER_FREE_AMPLITUDE).unwrap();
    assert_relative_eq!(e.frequency(), w);
    assert!(w > 1.0 && w < 1.0 + 3.0 * 0.5 / 8.0); // above wn, below first-order Lindstedt
}

#[test]
fn fourier_amplitudes_match_a_naive_dft() {
    let n = 512;
    for (wn, eps, a) in CASES {
        let e = ExactFree::new(&duffing(wn, eps), a).unwrap();
        let t = e.period();
        let x: Vec<f64> = (0..n)
            .map(|k| e.sample(k as f64 * t / n as f64).x)
            .collect();
        let harmonics = e.harmonics(10);
        for (j, term) in harmonics.iter().enumerate() {
            assert_relative_eq!(
                term.frequency,
                (2 * j + 1) as f64 * e.frequency(),
                max_relative = 1e-15
            );
        }
        // a_j = (2/n) Σ x_k cos(2π j k / n); odd j = 2i + 1 is harmonic i, even j vanish.
        for j in 0..20 {
            let c: f64 = x
                .iter()
                .enumerate()
                .map(|(k, xk)| xk * (2.0 * PI * (j * k) as f64 / n as f64).cos())
                .sum::<f64>()
                * 2.0
                / n as f64;
            let expected = if j % 2 == 1 {
                harmonics[j / 2].amplitude
            } else {
                0.0
            };
            let c = if j == 0 { 0.5 * c } else { c };
            assert!(
                (c - expected).abs() < tol::FOURIER * a.abs(),
                "wn {wn} eps {eps} A {a} harmonic {j}: DFT {c:e} series {expected:e}"
            );
        }
        // The series sums to A at t = 0 and reproduces x(t).
        let series = CosineSeries::new(e.harmonics(40));
        let s0: f64 = series.terms.iter().map(|t| t.amplitude).sum();
        assert!((s0 - a).abs() < 1e-14 * a.abs());
        for k in 0..50 {
            let t = 0.61 * k as f64;
            let (p, q) = (series.sample(t), e.sample(t));
            assert!((p.x - q.x).abs() < 1e-13 * a.abs());
        }
    }
}

#[test]
fn harmonic_signs_by_branch() {
    let h = ExactFree::new(&paper_free(), 1.0).unwrap().harmonics(5);
    assert!(h.iter().all(|t| t.amplitude > 0.0));
    let s = ExactFree::new(&duffing(1.0, -0.5), 1.0)
        .unwrap()
        .harmonics(5);
    for (i, t) in s.iter().enumerate() {
        assert_eq!(t.amplitude > 0.0, i % 2 == 0, "{s:?}");
    }
}

#[test]
fn small_amplitude_limit_is_lindstedt_with_error_like_a4() {
    // w = wn + 3 eps A^2 / (8 wn) + O(A^4); the A^4 coefficient from the K(m) series is
    // -21 eps^2 / (256 wn^3) (own expansion of pi sqrt(wn^2 + eps A^2) / (2 K(m))).
    for (wn, eps) in [(1.0, 0.5), (1.0, -0.5), (2.0, 3.0)] {
        let amps: Vec<f64> = (0..8).map(|i| 0.004 * 1.5_f64.powi(i)).collect();
        let (mut lx, mut ly) = (Vec::new(), Vec::new());
        for &a in &amps {
            let w = exact_frequency(wn, eps, a).unwrap();
            let err = w - (wn + 3.0 * eps * a * a / (8.0 * wn));
            let coef = -21.0 * eps * eps / (256.0 * wn * wn * wn);
            assert_relative_eq!(err / a.powi(4), coef, max_relative = 0.02);
            lx.push(a.ln());
            ly.push(err.abs().ln());
        }
        let n = lx.len() as f64;
        let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
        let sxy: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
        let sxx: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
        let slope = sxy / sxx;
        assert!(
            (3.95..4.05).contains(&slope),
            "wn {wn} eps {eps}: slope {slope}"
        );
    }
}

#[test]
fn escape_amplitude_is_refused_with_its_value() {
    let e = ExactFree::new(&duffing(1.0, -0.5), 2.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "softening motion unbounded: amplitude 2 m reaches the escape amplitude 1.4142 m \
         (eps A^2 <= -wn^2)"
    );
    match e {
        ExactError::Unbounded {
            amplitude,
            escape_amplitude,
        } => {
            assert_relative_eq!(amplitude, 2.0);
            assert_relative_eq!(escape_amplitude, 2.0_f64.sqrt(), max_relative = 1e-15);
        }
        other => panic!("wrong error {other:?}"),
    }
    // Exactly at the escape amplitude (eps A^2 = -wn^2) and beyond, negative A too.
    for a in [2.0, -2.0, 2.5, 1e10] {
        assert!(matches!(
            ExactFree::new(&duffing(1.0, -0.25), a),
            Err(ExactError::Unbounded { .. })
        ));
    }
    // Just inside is fine and slow (m -> 1, long period).
    let near = ExactFree::new(&duffing(1.0, -0.25), 1.999).unwrap();
    assert!(near.modulus() > 0.99 && near.frequency() < 0.5);
    assert!(matches!(
        exact_frequency(1.0, -1.0, 1.0),
        Err(ExactError::Unbounded { .. })
    ));
}

#[test]
fn forced_damped_and_invalid_inputs_are_refused() {
    match ExactFree::new(&paper_forced(), 1.0) {
        Err(ExactError::Forced { force }) => assert_relative_eq!(force, 1.0),
        other => panic!("{other:?}"),
    }
    let damped = Duffing::new(DuffingParams::free(1.0, 0.5).with_zeta(0.05)).unwrap();
    let e = ExactFree::new(&damped, 1.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "exact solution is for undamped motion only: zeta = 0.05 must be 0"
    );
    assert_eq!(
        ExactFree::new(&paper_forced(), 1.0)
            .unwrap_err()
            .to_string(),
        "exact solution is for free vibration only: force = 1 m/s^2 must be 0"
    );
    for a in [f64::NAN, f64::INFINITY, 1e200] {
        match ExactFree::new(&paper_free(), a) {
            Err(ExactError::Invalid(p)) => assert_eq!(p.name, "amplitude"),
            other => panic!("{a}: {other:?}"),
        }
    }
    match exact_frequency(0.0, 0.5, 1.0) {
        Err(ExactError::Invalid(p)) => assert_eq!(p.name, "wn"),
        other => panic!("{other:?}"),
    }
    match exact_frequency(1.0, f64::NAN, 1.0) {
        Err(ExactError::Invalid(p)) => assert_eq!(p.name, "eps"),
        other => panic!("{other:?}"),
    }
    // Non-finite time: NaN, no panic.
    let e = ExactFree::new(&paper_free(), 1.0).unwrap();
    assert!(e.sample(f64::NAN).x.is_nan());
    assert!(e.sample(f64::INFINITY).x.is_nan());
}
