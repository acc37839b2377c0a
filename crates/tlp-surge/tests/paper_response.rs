//! The paper report's frequency-response section (`report::paper_response`) against
//! independent computations: shooting (RK4 periodic orbits and their folds), the H = 1
//! closed-form amplitude equation, the exact elliptic frequency, and Floquet multipliers of the
//! shot orbits.
#![allow(missing_docs)]

use std::sync::OnceLock;
use tlp_surge::eom::{DuffingParams, RestoringForce, State};
use tlp_surge::model::TendonModel;
use tlp_surge::report::paper_response::{
    paper_damped, paper_frc, tlp_frcs, Branch, PaperFrc, PaperReference, TlpFrcs, PAPER_ZETA,
    TLP_ZETA,
};
use tlp_surge::response::classical::SingleHarmonic;
use tlp_surge::response::harmonic_balance::series_at;
use tlp_surge::response::sweep::{shoot, shooting_fold};
use tlp_surge::response::{Basis, FrequencyResponse, Oscillator};
use tlp_surge::samples;
use tlp_surge::solve::exact::ExactFree;

/// Tolerances in one place.
mod tol {
    /// Fold frequencies against shooting, relative to wn (measured: 2e-13 or less).
    pub const FOLD_OMEGA: f64 = 1e-11;
    /// Fold orbits (x0, v0 / W) against shooting, relative to the peak max|x| (measured: 2.3e-11
    /// at most; a fold's position along the branch is conditioned like a square root).
    pub const FOLD_AMPLITUDE: f64 = 1e-9;
    /// Periodic orbits at W = 2 rad/s against shooting, relative to the peak max|x| (measured:
    /// 1.3e-13 or less).
    pub const ORBIT: f64 = 1e-11;
    /// Backbone against the exact elliptic frequency, relative (measured: 9e-16 for the paper
    /// case, 2.4e-12 for the TLP's cubic at up to 29 m, eps A² / wn² = 100).
    pub const BACKBONE: f64 = 1e-11;
    /// RK4 steps per period of the shooting oracle (error ~ (W h)^4 far below the tolerances).
    pub const SHOOTING_STEPS: usize = 4096;
}

/// The report's forced-case numbers the curve is compared with. The HPM alpha is computed
/// here (eq 29a, `solve::hpm`); the two spectral amplitudes are those `tlp-surge paper`
/// computes (1000 s records); they only pick which response the paper's point is.
fn reference() -> PaperReference {
    use tlp_surge::solve::hpm::forced::{HpmForced, RootSearch};
    let d = samples::paper_forced();
    let alpha = HpmForced::new(&d, &RootSearch::for_duffing(&d))
        .expect("hpm")
        .alpha();
    PaperReference {
        hpm_alpha: alpha,
        hpm_spectral: 0.349_471,
        dop853_amplitude: 0.348_083,
    }
}

fn paper() -> &'static PaperFrc {
    static P: OnceLock<PaperFrc> = OnceLock::new();
    P.get_or_init(|| paper_frc(&reference()).expect("paper curve"))
}

fn tlp() -> &'static TlpFrcs {
    static T: OnceLock<TlpFrcs> = OnceLock::new();
    T.get_or_init(|| tlp_frcs().expect("tlp curves"))
}

/// Every fold of `frc` against the fold of the exact periodic orbits found by shooting from it.
fn folds_against_shooting<R: RestoringForce>(osc: &Oscillator<R>, frc: &FrequencyResponse) {
    let basis = Basis::new(frc.parity, frc.harmonics).unwrap();
    let scale = frc.peak.max_abs_x;
    for f in &frc.folds {
        let (x0, d1, _) = series_at(&basis, &f.coeffs, 0.0);
        let o = shooting_fold(
            osc,
            f.omega,
            State {
                x: x0,
                v: d1 * f.omega,
            },
            tol::SHOOTING_STEPS,
        )
        .unwrap();
        let dw = (o.omega - f.omega).abs() / osc.wn();
        let dx = (o.x0 - x0).abs().max((o.v0 - d1 * f.omega).abs() / f.omega) / scale;
        eprintln!("fold at {} rad/s: dW/wn {dw:e}, dx/peak {dx:e}", f.omega);
        assert!(dw < tol::FOLD_OMEGA, "fold {}: {dw:e}", f.omega);
        assert!(dx < tol::FOLD_AMPLITUDE, "fold {}: {dx:e}", f.omega);
    }
}

#[test]
fn paper_case_folds_equal_the_folds_of_the_exact_orbits() {
    let p = paper();
    let osc = Oscillator::from_duffing(&paper_damped());
    assert!((p.zeta - PAPER_ZETA).abs() < 1e-15);
    assert_eq!(p.folds.len(), 2);
    assert_eq!((p.folds[0].sweep, p.folds[1].sweep), ("up", "down"));
    folds_against_shooting(&osc, &p.frc);
}

/// The closed-form H = 1 folds (classical amplitude equation) are within the first-harmonic
/// truncation error of the converged folds: measured 0.32 % (upper) and 0.08 % (lower) in W.
#[test]
fn paper_case_folds_are_near_the_single_harmonic_closed_form() {
    let p = paper();
    let h1 = SingleHarmonic {
        wn: p.wn,
        eps: p.eps,
        damping: 2.0 * p.zeta * p.wn,
        force: p.force,
    }
    .folds();
    assert_eq!(h1.len(), 2);
    let mut h1w: Vec<f64> = h1.iter().map(|f| f.omega).collect();
    h1w.sort_by(|a, b| b.total_cmp(a)); // upper first, as the curve's
    for (f, w1) in p.folds.iter().zip(&h1w) {
        let rel = (f.omega / w1 - 1.0).abs();
        eprintln!("fold {} vs H = 1 {w1}: {rel:e}", f.omega);
        assert!(rel < 0.005, "{} vs {w1}", f.omega);
    }
}

#[test]
fn paper_point_is_the_stable_lower_branch_and_every_orbit_at_w2_is_exact() {
    let p = paper();
    let osc = Oscillator::from_duffing(&paper_damped());
    let basis = Basis::new(p.frc.parity, p.frc.harmonics).unwrap();
    let branches: Vec<Branch> = p.at_paper_omega.iter().map(|b| b.branch).collect();
    assert_eq!(branches, [Branch::Lower, Branch::Middle, Branch::Upper]);
    let stable: Vec<bool> = p.at_paper_omega.iter().map(|b| b.stable).collect();
    assert_eq!(stable, [true, false, true]);
    assert_eq!(p.point.branch, Branch::Lower);
    assert!(p.point.stable);
    let scale = p.peak.max_abs_x;
    for b in &p.at_paper_omega {
        assert!((b.omega - 2.0).abs() < 1e-15);
        let (x0, d1, _) = series_at(&basis, &b.coeffs, 0.0);
        let v0 = 2.0 * d1;
        let o = shoot(&osc, 2.0, State { x: x0, v: v0 }, tol::SHOOTING_STEPS).unwrap();
        let e = (o.x0 - x0).abs().max((o.v0 - v0).abs() / 2.0) / scale;
        // stability of the shot orbit from its own monodromy matrix (RK4), not Hill's
        let mu = o
            .multipliers
            .iter()
            .map(|m| m.0.hypot(m.1))
            .fold(0.0, f64::max);
        eprintln!(
            "{:?}: amp1 {} orbit error {e:e}, |mu| {mu}",
            b.branch, b.amp1
        );
        assert!(e < tol::ORBIT, "{:?}: {e:e}", b.branch);
        assert_eq!(mu <= 1.0, b.stable, "{:?}: |mu| = {mu}", b.branch);
    }
    // The H = 1 amplitude equation at W = 2, k (z) = kappa² z³ + 2 kappa d z² + (d² + c² W²) z
    // - f² = 0 with z = A², kappa = 3 eps / 4, d = wn² - W², has three roots: each within the
    // first-harmonic truncation error (measured: 6e-6, 1.6 % and 1.9 %) of the converged
    // amplitudes.
    let (kappa, c, w) = (0.75 * p.eps, 2.0 * p.zeta * p.wn, 2.0);
    let dd = p.wn * p.wn - w * w;
    let k = |z: f64| {
        kappa * kappa * z * z * z + 2.0 * kappa * dd * z * z + (dd * dd + c * c * w * w) * z
            - p.force * p.force
    };
    let mut roots = Vec::new();
    let n = 200_000;
    let zmax = 4.0 * p.peak_amp1.amp1 * p.peak_amp1.amp1;
    for i in 0..n {
        let (mut a, mut b) = (zmax * i as f64 / n as f64, zmax * (i + 1) as f64 / n as f64);
        if k(a) * k(b) > 0.0 {
            continue;
        }
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if k(a) * k(m) <= 0.0 {
                b = m;
            } else {
                a = m;
            }
        }
        roots.push((0.5 * (a + b)).sqrt());
    }
    assert_eq!(roots.len(), 3, "{roots:?}");
    for (b, r) in p.at_paper_omega.iter().zip(&roots) {
        let rel = (b.amp1 / r - 1.0).abs();
        eprintln!(
            "{:?}: H = 1 root {r}, converged {}: {rel:e}",
            b.branch, b.amp1
        );
        assert!(rel < 0.025, "{:?}: {} vs {r}", b.branch, b.amp1);
    }
    // The undamped lower-branch orbit (the paper's system) by shooting.
    let und = osc.undamped();
    let lower = &p.at_paper_omega[0];
    let (x0, d1, _) = series_at(&basis, &lower.coeffs, 0.0);
    let o = shoot(&und, 2.0, State { x: x0, v: 2.0 * d1 }, tol::SHOOTING_STEPS).unwrap();
    // an odd-symmetric undamped orbit in phase with cos: x(0) = +-max|x|, v(0) = 0
    assert!(o.v0.abs() < 1e-9, "{}", o.v0);
    // its first harmonic over one period (RK4, periodic trapezoid projection)
    let amp1_und = p.point.hb_amplitude_undamped;
    let shot = first_harmonic(p.eps, p.force, 2.0, o.x0, o.v0);
    eprintln!(
        "undamped lower orbit amp1 {shot} (HB {amp1_und}), damped amp1 {}",
        lower.amp1
    );
    assert!(
        (shot - amp1_und).abs() < tol::ORBIT * scale,
        "{shot} vs {amp1_und}"
    );
    // the zoom passes through both points
    let z = p
        .zoom
        .iter()
        .find(|q| (q.omega - 2.0).abs() < 1e-15)
        .unwrap();
    assert!((z.amp1 - lower.amp1).abs() < 1e-12 && (z.amp1_undamped - amp1_und).abs() < 1e-12);
    // the linear steady state and |R| of the HPM, by hand
    assert!((p.point.linear - 1.0 / 3.0).abs() < 1e-15);
    let a = p.reference.hpm_alpha;
    assert!((p.point.hpm_r - 1.0 / (4.0 - a * a)).abs() < 1e-15);
}

/// First-harmonic amplitude of the undamped orbit of x'' + x + eps x³ = f cos(W t) from
/// (x0, v0): one period by RK4 (4096 steps), projected on cos and sin by the trapezoid rule
/// (spectrally accurate for a periodic integrand).
fn first_harmonic(eps: f64, f: f64, w: f64, x0: f64, v0: f64) -> f64 {
    let n = 4096;
    let h = std::f64::consts::TAU / w / n as f64;
    let rhs = |t: f64, y: [f64; 2]| [y[1], f * (w * t).cos() - y[0] - eps * y[0].powi(3)];
    let (mut y, mut a, mut b) = ([x0, v0], 0.0, 0.0);
    for k in 0..n {
        let t = k as f64 * h;
        a += y[0] * (w * t).cos();
        b += y[0] * (w * t).sin();
        let k1 = rhs(t, y);
        let k2 = rhs(
            t + h / 2.0,
            [y[0] + h / 2.0 * k1[0], y[1] + h / 2.0 * k1[1]],
        );
        let k3 = rhs(
            t + h / 2.0,
            [y[0] + h / 2.0 * k2[0], y[1] + h / 2.0 * k2[1]],
        );
        let k4 = rhs(t + h, [y[0] + h * k3[0], y[1] + h * k3[1]]);
        for i in 0..2 {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    (2.0 / n as f64) * a.hypot(b)
}

#[test]
fn paper_backbone_is_the_exact_elliptic_frequency() {
    let p = paper();
    assert!(p.frc.backbone.len() >= 20);
    let mut worst = 0.0f64;
    for b in &p.frc.backbone {
        let d = tlp_surge::eom::Duffing::new(DuffingParams::free(p.wn, p.eps)).unwrap();
        let exact = ExactFree::new(&d, b.amplitude).unwrap().frequency();
        worst = worst.max((b.omega / exact - 1.0).abs());
    }
    eprintln!("backbone: worst relative error {worst:e}");
    assert!(worst < tol::BACKBONE, "{worst:e}");
    assert!(p.backbone_error < tol::BACKBONE);
    // the backbone reaches past the peak
    let top = p.frc.backbone.last().unwrap();
    assert!(top.amplitude > p.peak.max_abs_x);
}

#[test]
fn tlp_curves_fold_where_the_exact_orbits_do() {
    let t = tlp();
    let case = samples::mit_nrel_case();
    let pf = case.platform();
    assert!((t.zeta - TLP_ZETA).abs() < 1e-15);
    assert_eq!(
        t.models.iter().map(|m| m.model).collect::<Vec<_>>(),
        ["paper", "setdown"]
    );
    for (m, model) in t
        .models
        .iter()
        .zip([TendonModel::Paper, TendonModel::SetDown])
    {
        let g = pf.restoring(model).unwrap();
        let wn = g.tangent(0.0).sqrt();
        assert!((wn / t.wn - 1.0).abs() < 1e-12);
        let osc = Oscillator::new(g, 2.0 * TLP_ZETA * wn, t.force_n / t.mass_kg).unwrap();
        assert_eq!(m.folds.len(), 2, "{}", m.model);
        folds_against_shooting(&osc, &m.frc);
        assert!((m.peak_shift - (m.peak.omega / wn - 1.0)).abs() < 1e-15);
    }
    let (c, s) = (&t.models[0], &t.models[1]);
    assert!((t.shift_ratio - s.peak_shift / c.peak_shift).abs() < 1e-15);
    // the set-down model bends the curve less: its peak is nearer wn and higher
    assert!(s.peak.omega < c.peak.omega && s.peak.max_abs_x > c.peak.max_abs_x);
}

/// The cubic model's backbone in metres is the exact elliptic frequency of the case's
/// wn and eps (from the tendon data: k3 = n EA / (2 l0³) / M).
#[test]
fn tlp_cubic_backbone_is_the_exact_elliptic_frequency() {
    let t = tlp();
    let d = samples::mit_nrel_case()
        .platform()
        .duffing(TendonModel::Paper)
        .unwrap();
    let free = tlp_surge::eom::Duffing::new(DuffingParams::free(d.wn(), d.eps())).unwrap();
    let mut worst = 0.0f64;
    for b in &t.models[0].frc.backbone {
        let exact = ExactFree::new(&free, b.amplitude).unwrap().frequency();
        worst = worst.max((b.omega / exact - 1.0).abs());
    }
    eprintln!("tlp cubic backbone: worst relative error {worst:e}");
    assert!(worst < tol::BACKBONE, "{worst:e}");
}
