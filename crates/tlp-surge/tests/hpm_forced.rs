//! Tests of the forced-vibration HPM solution (eqs 19-31): the frequency condition against an
//! independent term-by-term sum (in f64 away from alpha = W, in double-double near it), the
//! continued root against tracking by an independent root finder on that sum, the root's
//! series in eps to third order (computer algebra), the residual order in eps, the analytic
//! slope d alpha/d eps at 0, and the error cases.

use approx::assert_abs_diff_eq;
use tlp_surge::eom::{Duffing, DuffingParams};
use tlp_surge::samples::paper_forced;
use tlp_surge::solve::hpm::forced::{
    condition_roots, frequency_condition, frequency_condition_scale, HpmForced, RootSearch,
};
use tlp_surge::solve::hpm::HpmError;
use tlp_surge::solve::linear::Linear;
use tlp_surge::solve::Response;

fn forced(wn: f64, eps: f64, f: f64, omega: f64) -> Duffing {
    Duffing::new(DuffingParams::forced(wn, eps, f, omega)).unwrap()
}

fn solve(d: &Duffing) -> Result<HpmForced, HpmError> {
    HpmForced::new(d, &RootSearch::for_duffing(d))
}

/// The r_i of eqs (25)-(26), written out independently of the library, term by term.
fn naive_r(wn: f64, eps: f64, f: f64, om: f64, a: f64) -> [f64; 8] {
    let w = wn * wn;
    let r = f / (a * a - om * om);
    let h1 = om * om * r - w * r - 9.0 * r.powi(3) * eps / 4.0 + f;
    let h2 = -a * a * r + w * r + 9.0 * r.powi(3) * eps / 4.0;
    let h3 = r.powi(3) * eps / 4.0;
    let h4 = 3.0 * h3;
    let th = [2.0 * a - om, 2.0 * a + om, 2.0 * om - a, 2.0 * om + a];
    [
        h1 / (w - om * om),
        h2 / (w - a * a),
        -h3 / (w - 9.0 * om * om),
        h3 / (w - 9.0 * a * a),
        -h4 / (w - th[0] * th[0]),
        -h4 / (w - th[1] * th[1]),
        h4 / (w - th[2] * th[2]),
        h4 / (w - th[3] * th[3]),
    ]
}

/// The factor g / Σ r_i = (a + W)² q(W) q(a) q(3a) Π q(theta_i) / f (module doc).
fn scaling(wn: f64, f: f64, om: f64, a: f64) -> f64 {
    let q = |nu: f64| wn * wn - nu * nu;
    (a + om).powi(2)
        * q(om)
        * q(a)
        * q(3.0 * a)
        * q(2.0 * a - om)
        * q(2.0 * a + om)
        * q(2.0 * om - a)
        * q(2.0 * om + a)
        / f
}

// ---- a minimal double-double arithmetic (Dekker / Knuth error-free transformations) ----
#[derive(Clone, Copy)]
struct Dd(f64, f64);
fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd(s, (a - (s - bb)) + (b - bb))
}
impl Dd {
    fn n(x: f64) -> Dd {
        Dd(x, 0.0)
    }
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.0, o.0);
        let e = s.1 + self.1 + o.1;
        two_sum(s.0, e)
    }
    fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }
    fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }
    fn mul(self, o: Dd) -> Dd {
        let p = self.0 * o.0;
        let e = self.0.mul_add(o.0, -p) + (self.0 * o.1 + self.1 * o.0);
        two_sum(p, e)
    }
    fn div(self, o: Dd) -> Dd {
        let q1 = self.0 / o.0;
        let r = self.sub(o.mul(Dd::n(q1)));
        let q2 = r.0 / o.0;
        let r = r.sub(o.mul(Dd::n(q2)));
        let q3 = r.0 / o.0;
        two_sum(q1, q2).add(Dd::n(q3))
    }
}

/// Σ r_i term by term in double-double.
fn naive_sum_dd(wn: f64, eps: f64, f: f64, om: f64, a: f64) -> f64 {
    let (wn, eps, f, om, a) = (Dd::n(wn), Dd::n(eps), Dd::n(f), Dd::n(om), Dd::n(a));
    let w = wn.mul(wn);
    let q = |nu: Dd| w.sub(nu.mul(nu));
    let c = |x: f64| Dd::n(x);
    let r = f.div(a.mul(a).sub(om.mul(om)));
    let r3 = r.mul(r).mul(r);
    let h1 = om
        .mul(om)
        .mul(r)
        .sub(w.mul(r))
        .sub(c(2.25).mul(r3).mul(eps))
        .add(f);
    let h2 = a
        .mul(a)
        .mul(r)
        .neg()
        .add(w.mul(r))
        .add(c(2.25).mul(r3).mul(eps));
    let h3 = r3.mul(eps).mul(c(0.25));
    let h4 = c(3.0).mul(h3);
    let th1 = c(2.0).mul(a).sub(om);
    let th2 = c(2.0).mul(a).add(om);
    let th3 = c(2.0).mul(om).sub(a);
    let th4 = c(2.0).mul(om).add(a);
    let terms = [
        h1.div(q(om)),
        h2.div(q(a)),
        h3.neg().div(q(c(3.0).mul(om))),
        h3.div(q(c(3.0).mul(a))),
        h4.neg().div(q(th1)),
        h4.neg().div(q(th2)),
        h4.div(q(th3)),
        h4.div(q(th4)),
    ];
    let mut s = Dd::n(0.0);
    for t in terms {
        s = s.add(t);
    }
    s.0 + s.1
}

fn log_slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = lx.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

#[test]
fn paper_case_alpha_and_roots() {
    let d = paper_forced();
    let h = solve(&d).unwrap();
    assert_eq!(
        condition_roots(&d, &RootSearch::for_duffing(&d)).unwrap(),
        h.roots()
    );
    eprintln!("paper forced case: alpha = {:.15}", h.alpha());
    eprintln!(
        "all roots in {:?}: {:?}",
        RootSearch::for_duffing(&d),
        h.roots()
    );
    assert!(h.roots().iter().any(|r| (r - h.alpha()).abs() < 1e-13));
    // roots are sorted and each is a root of the naive sum (relative to its terms)
    for w in h.roots().windows(2) {
        assert!(w[0] < w[1]);
    }
    for &a in h.roots() {
        let r = naive_r(1.0, 0.5, 1.0, 2.0, a);
        let sum: f64 = r.iter().sum();
        let size: f64 = r.iter().map(|v| v.abs()).sum();
        assert!(sum.abs() < 1e-10 * size, "root {a}: sum {sum}, size {size}");
    }
    // The first-order estimate alpha² = 1 + (9/4) eps R0², R0 = f / (wn² − W²) = −1/3, is
    // O(eps²) off. The series of the root of Σ r_i (eqs 25-26, written out as in `naive_r`),
    // by computer algebra (sympy: the numerator of Σ r_i at a = 1 + c1 e + c2 e² + c3 e³):
    // alpha = 1 + eps/8 + (667/26880) eps² + (99679/9031680) eps³ + O(eps⁴), so
    // alpha − √(1 + eps/4) = 0.0326265 eps² + 0.0100603 eps³ + O(eps⁴) = 0.009414 at eps = 0.5.
    let series = |e: f64| 1.0 + e / 8.0 + 667.0 / 26880.0 * e * e + 99679.0 / 9031680.0 * e.powi(3);
    // Measured: gap 0.010016, the remaining 6.0e-4 is the O(eps⁴) rest (its coefficient, from
    // the small-eps errors below, is about 0.0065-0.0095, i.e. 4e-4 to 6e-4 at eps = 0.5).
    let gap = h.alpha() - 1.125f64.sqrt();
    eprintln!(
        "alpha - first-order = {gap:.6e}; alpha - series = {:.3e}",
        h.alpha() - series(0.5)
    );
    assert!(
        (gap - 0.009414).abs() < 1e-3,
        "alpha - first-order estimate = {gap}"
    );
    // The series error falls as eps⁴ (fitted slope), which pins c2 and c3.
    let eps: Vec<f64> = (0..5).map(|k| 0.2 * 0.5f64.powi(k)).collect();
    let errs: Vec<f64> = eps
        .iter()
        .map(|&e| (solve(&forced(1.0, e, 1.0, 2.0)).unwrap().alpha() - series(e)).abs())
        .collect();
    let p = log_slope(&eps, &errs);
    eprintln!("series error {errs:?}, slope {p}");
    assert!((p - 4.0).abs() < 0.15, "slope {p}: {errs:?}");
}

#[test]
fn initial_conditions_to_rounding() {
    for (wn, eps, f, om) in [
        (1.0, 0.5, 1.0, 2.0),
        (1.0, -0.5, 1.0, 2.0),
        (2.0, 0.3, 0.5, 0.7),
        (1.0, 2.0, 1.0, 0.5),
    ] {
        let h = solve(&forced(wn, eps, f, om)).unwrap();
        let s = h.sample(0.0);
        let size: f64 = h.coefficients().iter().map(|t| t.amplitude.abs()).sum();
        assert!(s.x.abs() <= 4.0 * f64::EPSILON * size, "x(0) = {}", s.x);
        assert_abs_diff_eq!(s.v, 0.0, epsilon = 1e-300);
        assert_eq!(h.series().terms.len(), 11);
        assert_eq!(h.coefficients(), h.series().terms);
    }
}

#[test]
fn condition_vanishes_at_root_and_c2_is_zero() {
    for (wn, eps, f, om) in [
        (1.0, 0.5, 1.0, 2.0),
        (1.0, -0.5, 1.0, 2.0),
        (2.0, 0.3, 0.5, 0.7),
    ] {
        let h = solve(&forced(wn, eps, f, om)).unwrap();
        let a = h.alpha();
        let g = frequency_condition(wn, eps, f, om, a);
        let scale = frequency_condition_scale(wn, eps, f, om, a);
        assert!(g.abs() <= 1e-13 * scale, "g = {g}, scale = {scale}");
        let terms = h.coefficients();
        let c2 = terms[10];
        assert_abs_diff_eq!(c2.frequency, wn, epsilon = 0.0);
        let size: f64 = terms.iter().map(|t| t.amplitude.abs()).sum();
        assert!(c2.amplitude.abs() < 1e-12 * size, "C2 = {}", c2.amplitude);
        // r_i in the series equal the independent eqs (26)
        let r = naive_r(wn, eps, f, om, a);
        for (i, ri) in r.iter().enumerate() {
            assert_abs_diff_eq!(terms[2 + i].amplitude, *ri, epsilon = 1e-12 * size);
        }
        assert_abs_diff_eq!(
            terms[0].amplitude,
            f / (a * a - om * om),
            epsilon = 1e-14 * size
        );
    }
}

/// Away from alpha = W the naive f64 sum is fine: g = Σ r_i × scaling.
#[test]
fn condition_equals_scaled_naive_sum_away_from_w() {
    for (wn, eps, f, om) in [
        (1.0, 0.5, 1.0, 2.0),
        (1.5, -0.2, 2.0, 0.8),
        (1.0, 3.0, 0.3, 1.7),
    ] {
        for k in 1..200 {
            let a = 0.05 + 0.03 * k as f64;
            let near_pole = [
                a,
                3.0 * a,
                2.0 * a - om,
                2.0 * a + om,
                2.0 * om - a,
                2.0 * om + a,
            ]
            .iter()
            .any(|nu| (nu.abs() - wn).abs() < 1e-6);
            if (a - om).abs() < 0.05 || near_pole {
                // at a pole the naive sum is inf or NaN while g is finite
                assert!(frequency_condition(wn, eps, f, om, a).is_finite());
                continue;
            }
            let g = frequency_condition(wn, eps, f, om, a);
            let r = naive_r(wn, eps, f, om, a);
            let sc = scaling(wn, f, om, a);
            let naive = r.iter().sum::<f64>() * sc;
            let size = r.iter().map(|v| v.abs()).sum::<f64>() * sc.abs()
                + frequency_condition_scale(wn, eps, f, om, a);
            assert!((g - naive).abs() <= 1e-12 * size, "a = {a}: {g} vs {naive}");
        }
    }
}

/// Near alpha = W the f64 sum cancels catastrophically (terms ~ D⁻³); double-double keeps
/// ~32 - 3·log10(1/D) digits, enough to check the well-conditioned form to ~1e-12.
#[test]
fn condition_against_double_double_near_w() {
    let (wn, eps, f, om) = (1.0, 0.5, 1.0, 2.0);
    for rel in [1e-3, 1e-4, 1e-5, -1e-5, 1e-6] {
        let a = om * (1.0 + rel);
        let reference = naive_sum_dd(wn, eps, f, om, a);
        let wellcond = frequency_condition(wn, eps, f, om, a) / scaling(wn, f, om, a);
        let naive64: f64 = naive_r(wn, eps, f, om, a).iter().sum();
        eprintln!(
            "a = W(1 + {rel:e}): double-double {reference:.15e}, well-conditioned {wellcond:.15e}, naive f64 {naive64:.6e}"
        );
        assert_abs_diff_eq!(wellcond, reference, epsilon = 1e-12 * reference.abs());
    }
    // exactly at alpha = W the condition is finite; the naive sum is not
    assert!(frequency_condition(wn, eps, f, om, om).is_finite());
    assert!(!naive_r(wn, eps, f, om, om).iter().sum::<f64>().is_finite());
}

/// The frequency condition with its poles cancelled, from this file's own terms: Σ r_i (eqs
/// 25-26, `naive_r`) times `scaling`. Shares no code with the library.
fn local_condition(wn: f64, eps: f64, f: f64, om: f64, a: f64) -> f64 {
    naive_r(wn, eps, f, om, a).iter().sum::<f64>() * scaling(wn, f, om, a)
}

/// The root of `local_condition` nearest to `a0`: scan outwards from `a0` in steps of 1e-4 for a
/// sign change (skipping the isolated points where the unscaled sum is 0/0), then bisect until
/// the bracket ends are adjacent floats.
fn nearest_local_root(wn: f64, eps: f64, f: f64, om: f64, a0: f64) -> f64 {
    let g = |a: f64| local_condition(wn, eps, f, om, a);
    let h = 1e-4;
    let bracket = (0..100_000)
        .find_map(|j| {
            let j = f64::from(j);
            [
                (a0 + j * h, a0 + (j + 1.0) * h),
                (a0 - (j + 1.0) * h, a0 - j * h),
            ]
            .into_iter()
            .find(|&(lo, hi)| {
                let (gl, gh) = (g(lo), g(hi));
                gl.is_finite() && gh.is_finite() && (gl == 0.0 || gl * gh < 0.0)
            })
        })
        .expect("a sign change near the previous root");
    let (mut lo, mut hi) = bracket;
    let glo = g(lo);
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return lo;
        }
        if (g(mid) < 0.0) == (glo < 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
}

/// Continuation from alpha(0) = wn against tracking with an independent root finder: follow the
/// nearest root of this file's own condition in 400 eps steps (never calling the library).
#[test]
fn continuation_matches_independent_tracking() {
    for (wn, eps, f, om) in [
        (1.0, 0.5, 1.0, 2.0),
        (1.0, -0.5, 1.0, 2.0),
        (1.0, 2.0, 1.0, 0.5),
    ] {
        let d = forced(wn, eps, f, om);
        let mut a = wn;
        for k in 1..=400 {
            a = nearest_local_root(wn, eps * f64::from(k) / 400.0, f, om, a);
        }
        let h = HpmForced::new(&d, &RootSearch::for_duffing(&d)).unwrap();
        eprintln!(
            "{wn} {eps} {f} {om}: library {:.16}, tracked {a:.16}",
            h.alpha()
        );
        // Measured: equal or one ulp apart.
        assert_abs_diff_eq!(h.alpha(), a, epsilon = 4.0 * f64::EPSILON);
    }
}

/// Residual of x = x0 + v1 in the ODE is O(eps²).
///
/// Why: L(v1) = f cos W t - L(x0) - eps x0³ and the homogeneous C2 cos(wn t) has L = 0, so
/// L(x) = f cos W t - eps x0³ exactly and the residual is
/// L(x) + eps x³ - f cos W t = eps ((x0 + v1)³ - x0³) ~ 3 eps x0² v1. The amplitudes of v1 are
/// O(eps): H3, H4 = O(eps) and H1 = -H2 = R (alpha² - wn²) - 9 eps R³/4 = O(eps) because
/// alpha² - wn² = O(eps) on the branch from wn. Hence O(eps²).
#[test]
fn residual_scales_like_eps_squared() {
    let (wn, f, om) = (1.0, 1.0, 2.0);
    let eps: Vec<f64> = (0..6).map(|k| 0.1 * 0.5f64.powi(k)).collect();
    let res: Vec<f64> = eps
        .iter()
        .map(|&e| {
            let h = solve(&forced(wn, e, f, om)).unwrap();
            (0..=5000)
                .map(|k| {
                    let t = 60.0 * k as f64 / 5000.0;
                    let s = h.sample(t);
                    (s.a + wn * wn * s.x + e * s.x.powi(3) - f * (om * t).cos()).abs()
                })
                .fold(0.0, f64::max)
        })
        .collect();
    let slope = log_slope(&eps, &res);
    eprintln!("HPM forced residual slope = {slope:.4}, residuals = {res:?}");
    assert!((slope - 2.0).abs() < 0.2, "slope {slope}");
}

/// d alpha/d eps at 0 = 9 f² / (8 wn (wn² - W²)²) (derived in the module doc of
/// `solve::hpm::forced`), against a central difference of computed roots.
#[test]
fn alpha_slope_at_zero_eps() {
    for (wn, f, om) in [
        (1.0f64, 1.0f64, 2.0f64),
        (2.0, 0.5, 1.0),
        (1.0, 1.0, 0.5),
        (1.0, 0.2, 1.3),
    ] {
        let expected = 9.0 * f * f / (8.0 * wn * (wn * wn - om * om).powi(2));
        let h = 1e-6 / expected.max(1.0);
        let ap = solve(&forced(wn, h, f, om)).unwrap().alpha();
        let am = solve(&forced(wn, -h, f, om)).unwrap().alpha();
        let fd = (ap - am) / (2.0 * h);
        eprintln!("wn {wn} f {f} W {om}: d alpha/d eps = {fd:.9} (analytic {expected:.9})");
        assert_abs_diff_eq!(fd, expected, epsilon = 1e-5 * expected);
        let a0 = solve(&forced(wn, 1e-13, f, om)).unwrap().alpha();
        assert_abs_diff_eq!(a0, wn, epsilon = 1e-12 * (1.0 + expected));
    }
}

#[test]
fn condition_has_root_wn_at_zero_eps() {
    for (wn, f, om) in [(1.0, 1.0, 2.0), (2.0, 0.5, 1.0), (0.3, 4.0, 5.0)] {
        let g = frequency_condition(wn, 0.0, f, om, wn);
        let s = frequency_condition_scale(wn, 0.0, f, om, wn * 1.1);
        assert!(g.abs() <= 1e-15 * s, "g(wn) = {g}");
    }
}

/// At eps = 0 the first-order HPM is exact: x = f (cos W t - cos wn t)/(wn² - W²).
#[test]
fn zero_eps_is_the_linear_solution() {
    let d = forced(1.3, 0.0, 0.8, 0.6);
    let h = solve(&d).unwrap();
    let l = Linear::new(&d, tlp_surge::eom::State::rest()).unwrap();
    assert_abs_diff_eq!(h.alpha(), 1.3, epsilon = 0.0);
    for k in 0..200 {
        let t = 0.37 * k as f64;
        assert_abs_diff_eq!(h.sample(t).x, l.sample(t).x, epsilon = 1e-13);
    }
}

/// A fold: the branch from wn meets another root and both disappear. Checked by scanning
/// just below and just above the eps where the continuation reports it lost.
#[test]
fn fold_is_reported_where_the_roots_disappear() {
    for (wn, eps, f, om) in [
        (1.0, 0.5, 1.0, 1.1),
        (1.0, 0.5, 3.0, 2.0),
        (1.0, 0.5, 1.0, 1.001),
    ] {
        let err = solve(&forced(wn, eps, f, om)).unwrap_err();
        eprintln!("{err}");
        let HpmError::NoContinuation {
            eps: lost,
            alpha,
            target_eps,
            ..
        } = err
        else {
            panic!("expected NoContinuation, got {err}");
        };
        assert_abs_diff_eq!(target_eps, eps, epsilon = 0.0);
        let window = |e: f64| {
            let search = RootSearch {
                lo: alpha - 0.05,
                hi: alpha + 0.05,
                samples: 20001,
            };
            // near the fold the solution may still exist or not; only the roots matter
            let g: Vec<f64> = (0..search.samples)
                .map(|k| {
                    let a = search.lo
                        + (search.hi - search.lo) * k as f64 / (search.samples - 1) as f64;
                    frequency_condition(wn, e, f, om, a)
                })
                .collect();
            g.windows(2)
                .filter(|p| (p[0] > 0.0) != (p[1] > 0.0))
                .count()
        };
        let below = window(lost * (1.0 - 1e-3));
        let above = window(lost * (1.0 + 1e-3));
        assert_eq!(
            below,
            above + 2,
            "roots near alpha = {alpha}: {below} below, {above} above the fold"
        );
        // at the eps where it was lost the two roots (nearly) touch: the scan reports them,
        // by a sign change or as a tangency (on a grid fine enough for the 1.001 case, whose
        // fold is 2e-3 rad/s wide: the default 2000-point grid cannot resolve it)
        let d = forced(wn, lost, f, om);
        let fine = RootSearch {
            lo: 0.99 * alpha,
            hi: 1.01 * alpha,
            samples: 20001,
        };
        let roots = condition_roots(&d, &fine).unwrap();
        let nearest = roots
            .iter()
            .map(|r| (r - alpha).abs())
            .fold(f64::INFINITY, f64::min);
        eprintln!("fold at eps = {lost:e}, alpha = {alpha}: nearest scanned root {nearest:e} away");
        assert!(nearest < 1e-5 * alpha, "{roots:?}");
    }
}

#[test]
fn resonance_and_other_errors() {
    // exact primary resonance: the trial function is singular
    let e = solve(&forced(1.0, 0.5, 1.0, 1.0)).unwrap_err();
    assert!(matches!(e, HpmError::Resonance { .. }), "{e}");
    eprintln!("{e}");
    // near resonance: the branch folds at tiny eps before it can reach alpha = W
    let e = solve(&forced(1.0, 0.5, 1.0, 1.001)).unwrap_err();
    eprintln!("{e}");
    assert!(matches!(e, HpmError::NoContinuation { .. }), "{e}");
    assert!(matches!(
        solve(&forced(1.0, 0.5, 1.0, 1.0 / 3.0)),
        Err(HpmError::Resonance { .. })
    ));
    assert!(matches!(
        solve(&forced(1.0, 0.5, 1.0, 3.0)),
        Err(HpmError::Resonance { .. })
    ));
    let free = Duffing::new(DuffingParams::free(1.0, 0.5)).unwrap();
    assert_eq!(solve(&free), Err(HpmError::NotForced));
    let damped = Duffing::new(DuffingParams::forced(1.0, 0.5, 1.0, 2.0).with_zeta(0.1)).unwrap();
    assert_eq!(solve(&damped), Err(HpmError::Damped { zeta: 0.1 }));
    let d = paper_forced();
    for bad in [
        RootSearch {
            lo: 0.0,
            hi: 5.0,
            samples: 100,
        },
        RootSearch {
            lo: 1.0,
            hi: 0.5,
            samples: 100,
        },
        RootSearch {
            lo: 0.1,
            hi: f64::NAN,
            samples: 100,
        },
        RootSearch {
            lo: 0.1,
            hi: 5.0,
            samples: 2,
        },
    ] {
        assert!(
            matches!(HpmForced::new(&d, &bad), Err(HpmError::Invalid(_))),
            "{bad:?}"
        );
    }
    // the continued root (1.0707) outside a narrow search interval
    let e = HpmForced::new(
        &d,
        &RootSearch {
            lo: 2.0,
            hi: 3.0,
            samples: 100,
        },
    )
    .unwrap_err();
    assert!(matches!(e, HpmError::OutsideSearch { .. }), "{e}");
}
