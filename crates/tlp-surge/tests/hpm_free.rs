//! Tests of the free-vibration HPM solution (eqs 5-18) and its comparison formulas.

use approx::assert_abs_diff_eq;
use tlp_surge::eom::{Duffing, DuffingParams};
use tlp_surge::samples::{paper_free, TABLE1, TABLE1_WN};
use tlp_surge::solve::hpm::free::{
    he_frequency, hpm_alpha, lindstedt_frequency, HpmFree, LindstedtFree,
};
use tlp_surge::solve::hpm::HpmError;
use tlp_surge::solve::Response;

fn free(wn: f64, eps: f64) -> Duffing {
    Duffing::new(DuffingParams::free(wn, eps)).unwrap()
}

/// Least-squares slope of log(y) against log(x).
fn log_slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let mx = lx.iter().sum::<f64>() / n;
    let my = ly.iter().sum::<f64>() / n;
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = lx.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

/// max over one period of |x'' + wn² x + eps x³| for a response.
fn max_residual(r: &impl Response, wn: f64, eps: f64, period: f64) -> f64 {
    (0..=2000)
        .map(|k| {
            let s = r.sample(period * k as f64 / 2000.0);
            (s.a + wn * wn * s.x + eps * s.x.powi(3)).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn table1_reproduced_to_four_decimals() {
    for row in TABLE1 {
        let a = hpm_alpha(TABLE1_WN, row.eps, row.amplitude).unwrap();
        let rounded = (a * 1e4).round() / 1e4;
        assert_abs_diff_eq!(rounded, row.printed, epsilon = 1e-9);
    }
}

#[test]
fn alpha_hand_values() {
    // eps = 0.5, A = 1, wn = 1: s = (10 + 3.5 + sqrt(64 + 52 + 12.25)) / 18.
    let s: f64 = (13.5 + 128.25f64.sqrt()) / 18.0;
    assert_abs_diff_eq!(hpm_alpha(1.0, 0.5, 1.0).unwrap(), s.sqrt(), epsilon = 1e-15);
    // eps = 0: alpha = wn exactly; A = 0: alpha = wn.
    assert_abs_diff_eq!(hpm_alpha(2.5, 0.0, 3.0).unwrap(), 2.5, epsilon = 1e-15);
    assert_abs_diff_eq!(hpm_alpha(2.5, 7.0, 0.0).unwrap(), 2.5, epsilon = 1e-15);
    // Scaling: alpha(wn, eps, A) = wn alpha(1, eps/wn², A) (s/w depends on eps A²/wn² only).
    let a = hpm_alpha(3.0, 0.9, 2.0).unwrap();
    assert_abs_diff_eq!(a, 3.0 * hpm_alpha(1.0, 0.1, 2.0).unwrap(), epsilon = 1e-14);
    // alpha² solves 9 s² - (10 w + 7 e) s + w (w + e) = 0.
    for (wn, eps, amp) in [(1.0, 0.5, 1.0), (2.0, -0.3, 1.5), (0.7, 3.0, 2.0)] {
        let (w, e) = (wn * wn, eps * amp * amp);
        let s = hpm_alpha(wn, eps, amp).unwrap().powi(2);
        let q = 9.0 * s * s - (10.0 * w + 7.0 * e) * s + w * (w + e);
        assert!(q.abs() < 1e-13 * (9.0 * s * s + (10.0 * w + 7.0 * e.abs()) * s + w * w));
    }
}

#[test]
fn alpha_tends_to_wn_with_lindstedt_slope() {
    // Derived: alpha² = w + (3/4) eps A² + O(eps²)  =>  d alpha / d eps (0) = 3 A² / (8 wn).
    for (wn, amp) in [(1.0, 1.0), (2.0, 3.0), (0.5, 0.7)] {
        let h = 1e-6;
        let fd = (hpm_alpha(wn, h, amp).unwrap() - hpm_alpha(wn, -h, amp).unwrap()) / (2.0 * h);
        let expected = 3.0 * amp * amp / (8.0 * wn);
        assert_abs_diff_eq!(fd, expected, epsilon = 1e-7 * expected.max(1.0));
        // the same as the Lindstedt slope
        let l = (lindstedt_frequency(wn, h, amp) - wn) / h;
        assert_abs_diff_eq!(fd, l, epsilon = 1e-7 * expected.max(1.0));
        assert_abs_diff_eq!(hpm_alpha(wn, 1e-12, amp).unwrap(), wn, epsilon = 1e-11);
    }
}

#[test]
fn he_and_lindstedt_hand_values() {
    assert_abs_diff_eq!(
        he_frequency(1.0, 0.5, 1.0).unwrap(),
        1.375f64.sqrt(),
        epsilon = 1e-15
    );
    // wn = 2, eps = 0.1, A = 3: alpha² = 4 + 0.675
    assert_abs_diff_eq!(
        he_frequency(2.0, 0.1, 3.0).unwrap(),
        4.675f64.sqrt(),
        epsilon = 1e-15
    );
    assert_abs_diff_eq!(lindstedt_frequency(1.0, 0.5, 1.0), 1.1875, epsilon = 1e-15);
    // wn = 2, eps = 0.1, A = 3: 2 + 0.3 * 9 / 16
    assert_abs_diff_eq!(lindstedt_frequency(2.0, 0.1, 3.0), 2.16875, epsilon = 1e-15);
}

#[test]
fn initial_conditions_to_rounding() {
    for (wn, eps, amp) in [
        (1.0, 0.5, 1.0),
        (1.0, 0.1, 3.0),
        (2.0, -0.5, 1.0),
        (0.3, 5.0, 0.2),
    ] {
        for s in [
            HpmFree::new(&free(wn, eps), amp).unwrap().sample(0.0),
            LindstedtFree::new(&free(wn, eps), amp).unwrap().sample(0.0),
        ] {
            assert_abs_diff_eq!(s.x, amp, epsilon = 4.0 * f64::EPSILON * amp.abs());
            assert_abs_diff_eq!(s.v, 0.0, epsilon = 1e-300);
        }
    }
}

#[test]
fn coefficients_match_corrected_eq18() {
    // Eq (18) with 4 wn⁴ in the denominator, evaluated literally.
    for (wn, eps, amp) in [(1.0, 0.5, 1.0), (2.0, 0.3, 1.5), (0.8, -0.2, 1.0)] {
        let h = HpmFree::new(&free(wn, eps), amp).unwrap();
        let (al, w, e) = (h.alpha(), wn * wn, eps * amp * amp);
        let den = 4.0 * w * w - 40.0 * al * al * w + 36.0 * al.powi(4);
        let c1 = amp - amp * 36.0 * (al * al - 0.75 * e - w) * (al * al - w / 9.0) / den;
        let c3 = amp * e * (al * al - w) / den;
        let terms = h.coefficients();
        assert_eq!(terms.len(), 2);
        assert_abs_diff_eq!(terms[0].frequency, al, epsilon = 1e-15);
        assert_abs_diff_eq!(terms[1].frequency, 3.0 * al, epsilon = 1e-14);
        assert_abs_diff_eq!(terms[0].amplitude, c1, epsilon = 1e-12);
        assert_abs_diff_eq!(terms[1].amplitude, c3, epsilon = 1e-13);
        assert_eq!(h.series().terms, terms);
    }
}

/// The ODE residual of the first-order solution is O(eps²).
///
/// Why: x = v0 + v1 with L(v1) = -L(x0) - eps v0³ (v0 = x0) and, at the root, no cos(wn t) term.
/// Then L(x) = L(x0) + L(v1) = -eps v0³ exactly, so the residual is
/// L(x) + eps x³ = eps ((v0 + v1)³ - v0³) = 3 eps v0² v1 + O(eps v1²). Since v1 = O(eps) (its
/// amplitudes are a3 = O(eps) and a1 - A = -a3), the residual is O(eps²). The same argument holds
/// for Lindstedt-Poincaré (its residual is O(eps²) too, with frequency error O(eps²)).
#[test]
fn residual_scales_like_eps_squared() {
    let (wn, amp) = (1.0, 1.0);
    let eps: Vec<f64> = (0..6).map(|k| 0.1 * 0.5f64.powi(k)).collect();
    let res: Vec<f64> = eps
        .iter()
        .map(|&e| {
            let h = HpmFree::new(&free(wn, e), amp).unwrap();
            max_residual(&h, wn, e, 2.0 * std::f64::consts::PI / h.alpha())
        })
        .collect();
    let slope = log_slope(&eps, &res);
    eprintln!("HPM free residual slope = {slope:.4}, residuals = {res:?}");
    assert!((slope - 2.0).abs() < 0.2, "slope {slope}");
    let res_l: Vec<f64> = eps
        .iter()
        .map(|&e| {
            let l = LindstedtFree::new(&free(wn, e), amp).unwrap();
            max_residual(&l, wn, e, 2.0 * std::f64::consts::PI / l.frequency())
        })
        .collect();
    let slope_l = log_slope(&eps, &res_l);
    eprintln!("Lindstedt free residual slope = {slope_l:.4}");
    assert!((slope_l - 2.0).abs() < 0.2, "slope {slope_l}");
}

#[test]
fn paper_free_case_values() {
    let h = HpmFree::new(&paper_free(), 1.0).unwrap();
    eprintln!(
        "paper free case: alpha = {:.6}, He = {:.6}, Lindstedt = {:.6}, terms = {:?}",
        h.alpha(),
        he_frequency(1.0, 0.5, 1.0).unwrap(),
        lindstedt_frequency(1.0, 0.5, 1.0),
        h.coefficients()
    );
    let s: f64 = (13.5 + 128.25f64.sqrt()) / 18.0;
    assert_abs_diff_eq!(h.alpha(), s.sqrt(), epsilon = 1e-15);
    assert_abs_diff_eq!(h.amplitude(), 1.0, epsilon = 0.0);
}

#[test]
fn error_cases() {
    let forced = Duffing::new(DuffingParams::forced(1.0, 0.5, 1.0, 2.0)).unwrap();
    assert_eq!(
        HpmFree::new(&forced, 1.0),
        Err(HpmError::Forced { force: 1.0 })
    );
    assert!(matches!(
        LindstedtFree::new(&forced, 1.0),
        Err(HpmError::Forced { .. })
    ));
    let damped = Duffing::new(DuffingParams::free(1.0, 0.5).with_zeta(0.05)).unwrap();
    assert_eq!(
        HpmFree::new(&damped, 1.0),
        Err(HpmError::Damped { zeta: 0.05 })
    );
    // softening past the barrier: eps A² = -1 = -wn²
    let e = hpm_alpha(1.0, -1.0, 1.0).unwrap_err();
    assert!(matches!(e, HpmError::NoPeriodicMotion { .. }));
    assert!(e.to_string().contains("eps = -1"), "{e}");
    assert!(hpm_alpha(1.0, -0.999, 1.0).is_ok());
    assert!(HpmFree::new(&free(1.0, -0.5), 2.0).is_err());
    // He: alpha² = 1 - 0.75 * 2 < 0
    let e = he_frequency(1.0, -2.0, 1.0).unwrap_err();
    assert!(
        matches!(e, HpmError::NegativeFrequencySquared { .. }),
        "{e}"
    );
    assert!(e.to_string().contains("-0.5"), "{e}");
    for (wn, eps, a) in [
        (0.0, 0.1, 1.0),
        (-1.0, 0.1, 1.0),
        (f64::NAN, 0.1, 1.0),
        (1.0, f64::INFINITY, 1.0),
        (1.0, 0.1, f64::NAN),
    ] {
        assert!(matches!(hpm_alpha(wn, eps, a), Err(HpmError::Invalid(_))));
        assert!(matches!(
            he_frequency(wn, eps, a),
            Err(HpmError::Invalid(_))
        ));
    }
    assert!(matches!(
        HpmFree::new(&free(1.0, 0.1), f64::NAN),
        Err(HpmError::Invalid(_))
    ));
}
