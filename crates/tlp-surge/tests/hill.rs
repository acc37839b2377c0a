//! Tests of Hill's method in its three forms (`response::stability::HillMethod`): the default
//! (Hill's determinant predicts, Newton's method on the quadratic eigenproblem corrects), the
//! determinant alone, and the full eigenvalue solve.
//!
//! Oracles: the full eigenvalue solve of the Hill matrix (Hessenberg QR, an independent
//! algorithm on the same matrix) at every point of several curves and at their folds; Floquet
//! multipliers from the variational equation integrated by DOP853 (independent of the Hill
//! matrix); the closed-form multipliers of the linear oscillator; Liouville's formula.

use std::f64::consts::TAU;
use std::path::PathBuf;
use tlp_surge::case::Case;
use tlp_surge::eom::{Cubic, RestoringForce};
use tlp_surge::model::TendonModel;
use tlp_surge::response::stability::{floquet, Hill, HillMethod, Multipliers};
use tlp_surge::response::{
    frequency_response, multiplier_distance, Basis, FrcConfig, Harmonics, Oscillator, Parity,
};
use tlp_surge::samples;

/// Tolerances in one place.
mod tol {
    /// Newton-corrected against the full eigenvalue solve, in every multiplier, at H >= 13
    /// (measured: 4e-12 on the paper's curve, from Liouville's formula for the second
    /// multiplier; 1e-13 on NLvib's).
    pub const NEWTON_EIGEN: f64 = 1e-11;
    /// Newton-corrected against Floquet (DOP853, rtol 1e-12) at H = 13 on the paper's curve:
    /// the truncation of the Hill matrix, largest at W = 0.5 rad/s where the superharmonics are
    /// strongest (measured: 1.1e-9 there, as the eigenvalue solve; 5e-12 on NLvib's curve).
    pub const NEWTON_FLOQUET: f64 = 2e-9;
    /// Newton and the eigenvalues against the linear oscillator's closed form.
    pub const LINEAR: f64 = 1e-13;
    /// The determinant alone against the closed form: the multipliers come from their sum,
    /// ill-conditioned where the pair nears the real axis (measured: 3e-13).
    pub const LINEAR_DETERMINANT: f64 = 1e-11;
}

fn curve_points<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    range: (f64, f64),
    parity: Parity,
    h: usize,
    oversampling: usize,
) -> (Basis, Vec<(f64, Vec<f64>)>) {
    let mut c = FrcConfig::new(range.0, range.1);
    c.harmonics = Harmonics::Fixed(h);
    c.parity = parity;
    c.oversampling = oversampling;
    c.backbone_points = 0;
    c.floquet_check = false;
    let r = frequency_response(osc, &c).expect("curve");
    assert_eq!(r.folds.len(), 2);
    let mut pts: Vec<(f64, Vec<f64>)> = r
        .curve
        .iter()
        .map(|p| (p.omega, p.coeffs.clone()))
        .collect();
    // the folds themselves, where one multiplier is 1 and the real pair is closest
    pts.extend(r.folds.iter().map(|f| (f.omega, f.coeffs.clone())));
    (Basis::new(parity, h).unwrap(), pts)
}

fn mit_platform() -> tlp_surge::model::Platform {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml");
    Case::from_path(path).unwrap().platform().clone()
}

/// Newton against the eigenvalues at every point (and fold) of one curve; returns the
/// fallbacks. With `exact` they must agree to [`tol::NEWTON_EIGEN`]; otherwise (small H, where
/// the truncated Hill matrix may hold two eigenvalues for one exponent, a truncation error
/// apart) wherever they differ by more, Newton must be as close to Floquet as the eigenvalues
/// are: |N - F| <= 2 |E - F| + 1e-11.
fn newton_vs_eigen<R: RestoringForce + Clone>(
    osc: &Oscillator<R>,
    basis: &Basis,
    pts: &[(f64, Vec<f64>)],
    oversampling: usize,
    exact: bool,
    what: &str,
) -> usize {
    let h = basis.max_harmonic();
    let mut newton = Hill::new(osc, h, oversampling).unwrap();
    assert_eq!(newton.method(), HillMethod::Newton);
    let mut eig = Hill::new(osc, h, oversampling)
        .unwrap()
        .with_method(HillMethod::Eigenvalues);
    let (mut worst, mut differ) = (0.0f64, 0);
    let mut unstable = 0;
    for (w, x) in pts {
        let a = newton.multipliers(basis, x, *w).unwrap();
        let b = eig.multipliers(basis, x, *w).unwrap();
        let d = multiplier_distance(&a, &b);
        if exact || d < tol::NEWTON_EIGEN {
            assert!(d < tol::NEWTON_EIGEN, "{what}: W = {w}: {a:?} {b:?}");
        } else {
            differ += 1;
            let f = floquet(osc, basis, x, *w).unwrap();
            let (df_n, df_e) = (multiplier_distance(&a, &f), multiplier_distance(&b, &f));
            assert!(
                df_n <= 2.0 * df_e + 1e-11,
                "{what}: W = {w}: {df_n:e} {df_e:e}"
            );
        }
        assert_eq!(a.is_stable(), b.is_stable(), "{what}: W = {w}");
        unstable += usize::from(!a.is_stable());
        worst = worst.max(d);
    }
    assert!(unstable > 0, "{what}: the middle branch is on the curve");
    eprintln!(
        "{what}: worst {worst:e}, {differ} points beyond {:e}, fallbacks {}",
        tol::NEWTON_EIGEN,
        newton.fallbacks()
    );
    newton.fallbacks()
}

/// The default method equals the full eigenvalue solve at every point and fold of the NLvib
/// and paper curves at H = 13 and of the MIT/NREL TLP's curves at H = 15 with the geometric and
/// set-down tendon forces through AFT: through both folds, along the unstable middle branch,
/// with no fallback. At small H (odd H = 1, 5; all harmonics H = 6) it is as close to Floquet as
/// the eigenvalue solve, and gives the same stability everywhere.
#[test]
fn newton_equals_the_eigenvalue_solve_at_every_point() {
    for (d, range) in [
        (samples::nlvib_duffing(), samples::NLVIB_OMEGA_RANGE),
        (
            samples::paper_forced_damped(),
            samples::PAPER_FRC_OMEGA_RANGE,
        ),
    ] {
        let osc = Oscillator::from_duffing(&d);
        for (parity, h) in [
            (Parity::Odd, 1),
            (Parity::Odd, 5),
            (Parity::Odd, 13),
            (Parity::All, 6),
        ] {
            let (basis, pts) = curve_points(&osc, range, parity, h, 1);
            let what = format!("{parity:?} H = {h}");
            let fallbacks = newton_vs_eigen(&osc, &basis, &pts, 1, h >= 13, &what);
            // at small H the determinant's prediction may be too poor (H = 1; the paper's case
            // at H = 5 near W = 0.5 rad/s), and the eigenvalues decide
            if h >= 13 {
                assert_eq!(fallbacks, 0, "{parity:?} H = {h}");
            }
        }
    }
    let p = mit_platform();
    for model in [TendonModel::Geometric, TendonModel::SetDown] {
        let g = p.restoring(model).unwrap();
        let wn = g.tangent(0.0).sqrt();
        let osc = Oscillator::new(g, 2.0 * 0.05 * wn, 1.0e6 / p.mass_kg()).unwrap();
        let (basis, pts) = curve_points(&osc, (0.5 * wn, 3.0 * wn), Parity::Odd, 15, 4);
        assert_eq!(
            newton_vs_eigen(&osc, &basis, &pts, 4, true, &format!("{model}")),
            0
        );
    }
}

/// Against the independent oracle, the variational equation integrated by DOP853: the default
/// method agrees at every point of the paper's curve at H = 13 (the case with the strongest
/// superharmonics), and satisfies Liouville's formula mu1 mu2 = exp(-c T) to rounding.
#[test]
fn newton_agrees_with_floquet_along_the_paper_curve() {
    let d = samples::paper_forced_damped();
    let osc = Oscillator::from_duffing(&d);
    let (basis, pts) = curve_points(&osc, samples::PAPER_FRC_OMEGA_RANGE, Parity::Odd, 13, 1);
    let mut hill = Hill::new(&osc, 13, 1).unwrap();
    for (w, x) in &pts {
        let a = hill.multipliers(&basis, x, *w).unwrap();
        let f = floquet(&osc, &basis, x, *w).unwrap();
        let diff = multiplier_distance(&a, &f);
        assert!(diff < tol::NEWTON_FLOQUET, "W = {w}: {diff:e}");
        let m = a.multipliers;
        let prod = (
            m[0].0 * m[1].0 - m[0].1 * m[1].1,
            m[0].0 * m[1].1 + m[0].1 * m[1].0,
        );
        let liouville = (-d.damping() * TAU / w).exp();
        assert!((prod.0 - liouville).abs() < 1e-13 * liouville && prod.1.abs() < 1e-13);
    }
}

/// Hill's determinant alone converges only algebraically in H: its error against the
/// eigenvalue solve at NLvib's upper-branch point next to the peak falls like H^-p with p
/// between 2 and 5 over H = 5..21 (fitted slope), while the Newton correction stays at
/// rounding. (Why the default corrects the prediction.)
#[test]
fn determinant_alone_converges_algebraically() {
    let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
    let hs = [5usize, 9, 13, 17, 21];
    let mut log_h = Vec::new();
    let mut log_e = Vec::new();
    for &h in &hs {
        let (basis, pts) = curve_points(&osc, samples::NLVIB_OMEGA_RANGE, Parity::Odd, h, 1);
        // the point of largest first-harmonic amplitude before the upper fold
        let (w, x) = pts
            .iter()
            .take(pts.len() - 2)
            .max_by(|a, b| basis.amp1(&a.1).total_cmp(&basis.amp1(&b.1)))
            .unwrap();
        let m = |method| -> Multipliers {
            let mut hill = Hill::new(&osc, h, 1).unwrap().with_method(method);
            hill.multipliers(&basis, x, *w).unwrap()
        };
        let e = m(HillMethod::Eigenvalues);
        let err = multiplier_distance(&m(HillMethod::Determinant), &e);
        assert!(multiplier_distance(&m(HillMethod::Newton), &e) < tol::NEWTON_EIGEN);
        log_h.push((h as f64).ln());
        log_e.push(err.ln());
    }
    let n = hs.len() as f64;
    let (mx, my) = (log_h.iter().sum::<f64>() / n, log_e.iter().sum::<f64>() / n);
    let slope = log_h
        .iter()
        .zip(&log_e)
        .map(|(x, y)| (x - mx) * (y - my))
        .sum::<f64>()
        / log_h.iter().map(|x| (x - mx).powi(2)).sum::<f64>();
    eprintln!("determinant error slope {slope}: {log_e:?}");
    assert!((-5.0..=-2.0).contains(&slope), "slope {slope}: {log_e:?}");
}

/// The linear oscillator (eps = 0): g' is constant, so the Hill matrix is that of the averaged
/// equation and every method gives the closed form mu = exp((-c/2 ± i wd) T) (Liouville's
/// product and the argument wd T).
#[test]
fn linear_oscillator_has_the_closed_form_multipliers() {
    let (wn, c) = (1.3, 0.2);
    let osc = Oscillator::new(Cubic::new(wn * wn, 0.0), c, 0.5).unwrap();
    let basis = Basis::odd(7).unwrap();
    let wd = (wn * wn - 0.25 * c * c).sqrt();
    for w in [0.4, 0.9, 1.7, 2.6] {
        let x = tlp_surge::response::continuation::linear_guess(&osc, &basis, w);
        let t = TAU / w;
        let theta = (wd * t).rem_euclid(TAU);
        let theta = if theta > std::f64::consts::PI {
            theta - TAU
        } else {
            theta
        };
        let r = (-0.5 * c * t).exp();
        for method in [
            HillMethod::Newton,
            HillMethod::Determinant,
            HillMethod::Eigenvalues,
        ] {
            let tol = if method == HillMethod::Determinant {
                tol::LINEAR_DETERMINANT
            } else {
                tol::LINEAR
            };
            let mut hill = Hill::new(&osc, 7, 1).unwrap().with_method(method);
            let m = hill.multipliers(&basis, &x, w).unwrap();
            let mut got = m.multipliers;
            got.sort_by(|a, b| a.1.total_cmp(&b.1));
            let (s, co) = theta.abs().sin_cos();
            let want = [(r * co, -r * s), (r * co, r * s)];
            for (g, e) in got.iter().zip(&want) {
                assert!(
                    (g.0 - e.0).hypot(g.1 - e.1) < tol,
                    "{method:?} W = {w}: {got:?} {want:?}"
                );
            }
        }
    }
}

/// Undamped, with k W equal to the natural frequency (W = wn / 2): the averaged equation's Hill
/// matrix is singular, so the determinant cannot predict and the default falls back on the
/// eigenvalues, which give the double multiplier 1 of the undamped linear oscillator.
#[test]
fn singular_averaged_matrix_falls_back_on_the_eigenvalues() {
    let osc = Oscillator::new(Cubic::new(1.0, 0.0), 0.0, 0.5).unwrap();
    let basis = Basis::odd(5).unwrap();
    let w = 0.5;
    let x = tlp_surge::response::continuation::linear_guess(&osc, &basis, w);
    let mut hill = Hill::new(&osc, 5, 1).unwrap();
    let m = hill.multipliers(&basis, &x, w).unwrap();
    assert_eq!(hill.fallbacks(), 1);
    for mu in m.multipliers {
        assert!((mu.0 - 1.0).abs() < 1e-7 && mu.1.abs() < 1e-7, "{m:?}");
    }
}

/// The whole analysis (`FrcConfig::hill`) with the default and with the eigenvalues on NLvib's
/// curve: the same stability at every point, the multipliers of every point and fold within
/// [`tol::NEWTON_EIGEN`], the same jump targets.
#[test]
fn frequency_response_is_the_same_with_either_method() {
    let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
    let (w0, w1) = samples::NLVIB_OMEGA_RANGE;
    let mut c = FrcConfig::new(w0, w1);
    c.backbone_points = 0;
    c.floquet_check = false;
    assert_eq!(c.hill, HillMethod::Newton);
    let a = frequency_response(&osc, &c).unwrap();
    c.hill = HillMethod::Eigenvalues;
    let b = frequency_response(&osc, &c).unwrap();
    let dist = |x: &[[f64; 2]; 2], y: &[[f64; 2]; 2]| {
        let d = |u: [f64; 2], v: [f64; 2]| (u[0] - v[0]).hypot(u[1] - v[1]);
        d(x[0], y[0])
            .max(d(x[1], y[1]))
            .min(d(x[0], y[1]).max(d(x[1], y[0])))
    };
    assert_eq!(a.curve.len(), b.curve.len());
    for (p, q) in a.curve.iter().zip(&b.curve) {
        assert_eq!(p.stable, q.stable, "W = {}", p.omega);
        assert!(dist(&p.multipliers, &q.multipliers) < tol::NEWTON_EIGEN);
    }
    assert_eq!(a.folds.len(), 2);
    for (f, g) in a.folds.iter().zip(&b.folds) {
        assert!(dist(&f.multipliers, &g.multipliers) < tol::NEWTON_EIGEN);
        let (j, k) = (f.jump_to.unwrap(), g.jump_to.unwrap());
        assert!((j.amp1 - k.amp1).abs() < 1e-12 && (j.max_abs_x - k.max_abs_x).abs() < 1e-12);
    }
}
