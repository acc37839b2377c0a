//! Tests of the platform model, the tendon models and case files.
//!
//! Oracles: polynomial least-squares fits of the exact force (for the closed-form k1, k3),
//! Richardson-extrapolated finite differences (tangent stiffness), Gauss-Legendre quadrature
//! (potential), the constant-heave and rigid-pendulum closed forms (limits of set-down), an RK4
//! free run written here (energy), and the source data of the MIT/NREL case.

use approx::assert_relative_eq;
use std::path::PathBuf;
use tlp_surge::case::{Case, CaseError, Location};
use tlp_surge::eom::RestoringForce;
use tlp_surge::model::{ModelError, Platform, PlatformSpec, TendonModel, Tendons, WaveSpec};

/// Tolerances in one place.
mod tol {
    /// Closed-form k3 against a polynomial fit of the exact force.
    pub const CUBIC_FIT: f64 = 1e-6;
    /// Closed-form k1 against the fit's constant term.
    pub const LINEAR_FIT: f64 = 1e-10;
    /// Tangent stiffness against an extrapolated central difference.
    pub const TANGENT: f64 = 1e-8;
    /// Potential against quadrature of the force.
    pub const POTENTIAL: f64 = 1e-11;
}

fn cases_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../cases")
}

fn mit() -> Platform {
    Case::from_path(cases_dir().join("mit-nrel-5mw-tlp.toml"))
        .expect("shipped case parses")
        .platform()
        .clone()
}

/// A deep-water TLP-like platform (made-up but plausible numbers).
fn deep() -> Platform {
    Platform::new(PlatformSpec {
        tendons: 12,
        pretension_n: 5.0e6,
        tendon_length_m: 400.0,
        tendon_area_m2: Some(0.04),
        youngs_modulus_pa: Some(2.0e11),
        hull_mass_kg: 4.0e7,
        waterplane_area_m2: Some(800.0),
        ..Default::default()
    })
    .unwrap()
}

/// A soft toy platform where EA is only 5 T0 and the waterplane stiffness equals the tendons'
/// axial stiffness, so every term of the set-down model matters.
fn soft() -> Platform {
    let kt = 2.0 * 500.0 / 10.0;
    Platform::new(PlatformSpec {
        tendons: 2,
        pretension_n: 100.0,
        tendon_length_m: 10.0,
        ea_n: Some(500.0),
        hull_mass_kg: 50.0,
        waterplane_area_m2: Some(kt / (1025.0 * 9.81)),
        ..Default::default()
    })
    .unwrap()
}

fn platforms() -> Vec<(&'static str, Platform)> {
    vec![("mit", mit()), ("deep", deep()), ("soft", soft())]
}

fn all_tendons() -> Vec<(String, Tendons, f64)> {
    let mut v = Vec::new();
    for (name, p) in platforms() {
        for m in TendonModel::ALL {
            v.push((
                format!("{name}/{m}"),
                p.tendons(m).unwrap(),
                p.tendon_length_m(),
            ));
        }
    }
    v
}

/// Least squares fit of y against polynomial in u of degree `deg` (normal equations on a scaled
/// variable, solved by Gaussian elimination with partial pivoting). Returns coefficients in u.
fn polyfit(u: &[f64], y: &[f64], deg: usize) -> Vec<f64> {
    let scale = u.iter().fold(0.0_f64, |a, &b| a.max(b.abs()));
    let m = deg + 1;
    let mut a = vec![vec![0.0; m + 1]; m];
    for (&ui, &yi) in u.iter().zip(y) {
        let t = ui / scale;
        let pw: Vec<f64> = (0..m).map(|k| t.powi(k as i32)).collect();
        for r in 0..m {
            for c in 0..m {
                a[r][c] += pw[r] * pw[c];
            }
            a[r][m] += pw[r] * yi;
        }
    }
    for col in 0..m {
        let piv = (col..m)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap();
        a.swap(col, piv);
        let pivot_row = a[col].clone();
        for (r, row) in a.iter_mut().enumerate() {
            if r != col {
                let f = row[col] / pivot_row[col];
                for (v, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                    *v -= f * p;
                }
            }
        }
    }
    (0..m)
        .map(|k| a[k][m] / a[k][k] / scale.powi(k as i32))
        .collect()
}

#[test]
fn closed_form_cubic_matches_polynomial_fit_of_exact_force() {
    for (name, t, l0) in all_tendons() {
        let (k1, k3) = t.cubic();
        let xs: Vec<f64> = (1..=24).map(|i| l0 * 0.02 * f64::from(i) / 24.0).collect();
        let u: Vec<f64> = xs.iter().map(|x| x * x).collect();
        let y: Vec<f64> = xs.iter().map(|&x| t.force(x) / x).collect();
        let c = polyfit(&u, &y, 3);
        assert_relative_eq!(c[0], k1, max_relative = tol::LINEAR_FIT);
        assert_relative_eq!(c[1], k3, max_relative = tol::CUBIC_FIT);
        println!(
            "{name}: k1 = {k1:.9e} fit {:.9e}; k3 = {k3:.9e} fit {:.9e}",
            c[0], c[1]
        );
    }
}

#[test]
fn setdown_coefficient_matches_fit_of_solved_setdown() {
    for (name, p) in platforms() {
        let t = p.tendons(TendonModel::SetDown).unwrap();
        let l0 = p.tendon_length_m();
        let a = t.setdown_coefficient();
        let xs: Vec<f64> = (1..=24).map(|i| l0 * 0.02 * f64::from(i) / 24.0).collect();
        let u: Vec<f64> = xs.iter().map(|x| x * x).collect();
        let y: Vec<f64> = xs.iter().map(|&x| t.setdown(x) / (x * x)).collect();
        let c = polyfit(&u, &y, 3);
        assert_relative_eq!(c[0], a, max_relative = tol::CUBIC_FIT);
        println!("{name}: a = {a:.9e} 1/m, fit {:.9e}", c[0]);
    }
}

#[test]
#[allow(clippy::float_cmp)] // exact zeros at x = 0 are intended
fn force_is_odd_stiffness_and_potential_even() {
    for (name, t, l0) in all_tendons() {
        for f in [0.01, 0.1, 0.3, 0.7] {
            let x = f * l0;
            assert_relative_eq!(t.force(-x), -t.force(x), max_relative = 1e-14);
            assert_relative_eq!(t.stiffness(-x), t.stiffness(x), max_relative = 1e-14);
            assert_relative_eq!(t.potential(-x), t.potential(x), max_relative = 1e-14);
            assert_relative_eq!(t.setdown(-x), t.setdown(x), max_relative = 1e-14);
            assert!(t.force(x) > 0.0, "{name}");
        }
        assert_eq!(t.force(0.0), 0.0, "{name}");
        assert_eq!(t.setdown(0.0), 0.0, "{name}");
    }
}

/// Central difference with one Richardson step: error O(h⁴).
fn derivative(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    let d = |h: f64| (f(x + h) - f(x - h)) / (2.0 * h);
    (4.0 * d(h / 2.0) - d(h)) / 3.0
}

#[test]
fn tangent_stiffness_matches_finite_difference() {
    for (name, t, l0) in all_tendons() {
        for f in [0.0, 0.03, 0.1, 0.3, 0.6] {
            let x = f * l0;
            let fd = derivative(|x| t.force(x), x, 1e-3 * l0);
            let k = t.stiffness(x);
            assert!(
                (k - fd).abs() <= tol::TANGENT * k.abs(),
                "{name} at x = {x}: {k} vs {fd}"
            );
        }
    }
}

/// Composite 5-point Gauss-Legendre quadrature of f on [0, x].
fn gauss_legendre(f: impl Fn(f64) -> f64, x: f64, panels: usize) -> f64 {
    const NODES: [f64; 5] = [
        0.0,
        0.538_469_310_105_683_1,
        -0.538_469_310_105_683_1,
        0.906_179_845_938_664,
        -0.906_179_845_938_664,
    ];
    const WEIGHTS: [f64; 5] = [
        0.568_888_888_888_888_9,
        0.478_628_670_499_366_5,
        0.478_628_670_499_366_5,
        0.236_926_885_056_189_1,
        0.236_926_885_056_189_1,
    ];
    let h = x / panels as f64;
    (0..panels)
        .map(|i| {
            let mid = (i as f64 + 0.5) * h;
            NODES
                .iter()
                .zip(WEIGHTS)
                .map(|(n, w)| w * f(mid + 0.5 * h * n))
                .sum::<f64>()
                * 0.5
                * h
        })
        .sum()
}

#[test]
fn potential_is_the_integral_of_the_force() {
    for (name, t, l0) in all_tendons() {
        for f in [0.05, 0.2, 0.5] {
            let x = f * l0;
            let q = gauss_legendre(|s| t.force(s), x, 64);
            assert!(
                (t.potential(x) - q).abs() <= tol::POTENTIAL * q,
                "{name} at x = {x}: {} vs {q}",
                t.potential(x)
            );
        }
    }
}

/// Slope of log(err) against log(param), least squares.
fn log_slope(param: &[f64], err: &[f64]) -> f64 {
    let lx: Vec<f64> = param.iter().map(|p| p.ln()).collect();
    let ly: Vec<f64> = err.iter().map(|e| e.ln()).collect();
    let n = lx.len() as f64;
    let mx = lx.iter().sum::<f64>() / n;
    let my = ly.iter().sum::<f64>() / n;
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = lx.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}

fn soft_spec() -> PlatformSpec {
    soft().spec().clone()
}

#[test]
fn setdown_tends_to_geometric_as_waterplane_stiffness_grows() {
    let base = soft_spec();
    let awp0 = base.waterplane_area_m2.unwrap();
    let l0 = base.tendon_length_m;
    let geo = Platform::new(base.clone())
        .unwrap()
        .tendons(TendonModel::Geometric)
        .unwrap();
    let factors = [1e2, 1e3, 1e4, 1e5, 1e6];
    for f in [0.1, 0.4] {
        let x = f * l0;
        let errs: Vec<f64> = factors
            .iter()
            .map(|&k| {
                let p = Platform::new(PlatformSpec {
                    waterplane_area_m2: Some(awp0 * k),
                    ..base.clone()
                })
                .unwrap();
                let t = p.tendons(TendonModel::SetDown).unwrap();
                ((t.force(x) - geo.force(x)) / geo.force(x)).abs()
            })
            .collect();
        let slope = log_slope(&factors, &errs);
        assert!((-1.05..=-0.95).contains(&slope), "slope {slope}, {errs:?}");
        assert!(errs[4] < 1e-5, "{errs:?}");
    }
}

/// The rigid pendulum (inextensible tendons, hull free to heave): closed form derived from the
/// vertical balance Kw s = n (T h / l0 - T0) with h = √(l0² - x²), s = l0 - h:
/// T = l0 (T0 + Kw s / n) / h and F = n T x / l0 = (n T0 + Kw s) x / h.
/// Returns (setdown, tension per tendon, force).
fn pendulum(n: f64, t0: f64, l0: f64, kw: f64, x: f64) -> (f64, f64, f64) {
    let h = (l0 * l0 - x * x).sqrt();
    let s = l0 - h;
    let t = l0 * (t0 + kw * s / n) / h;
    (s, t, n * t * x / l0)
}

#[test]
fn setdown_tends_to_rigid_pendulum_as_ea_grows() {
    let base = soft_spec();
    let p0 = Platform::new(base.clone()).unwrap();
    let (n, t0, l0) = (
        f64::from(p0.tendon_count()),
        p0.pretension_n(),
        p0.tendon_length_m(),
    );
    let kw = p0.waterplane_stiffness_n_m().unwrap();
    let factors = [1e2, 1e3, 1e4, 1e5];
    for f in [0.1, 0.4] {
        let x = f * l0;
        let (sp, tp, fp) = pendulum(n, t0, l0, kw, x);
        let mut errs = [Vec::new(), Vec::new(), Vec::new()];
        for &k in &factors {
            let p = Platform::new(PlatformSpec {
                ea_n: Some(base.ea_n.unwrap() * k),
                ..base.clone()
            })
            .unwrap();
            let st = p.tendons(TendonModel::SetDown).unwrap().at(x);
            errs[0].push(((st.setdown_m - sp) / sp).abs());
            errs[1].push(((st.tension_n - tp) / tp).abs());
            errs[2].push(((st.force_n - fp) / fp).abs());
        }
        for e in &errs {
            let slope = log_slope(&factors, e);
            assert!((-1.05..=-0.95).contains(&slope), "slope {slope}, {e:?}");
            assert!(e[3] < 1e-4, "{e:?}");
        }
    }
    // The cubic coefficients' limits, against the pendulum's own expansion
    // F = (n T0 + Kw x²/(2 l0)) x (1 + x²/(2 l0²)) / l0 + O(x⁵): k3 = (Kw + k1) / (2 l0²).
    let k1 = n * t0 / l0;
    let big = Platform::new(PlatformSpec {
        ea_n: Some(1e12),
        ..base.clone()
    })
    .unwrap();
    let (_, k3) = big.tendons(TendonModel::SetDown).unwrap().cubic();
    assert_relative_eq!(k3, (kw + k1) / (2.0 * l0 * l0), max_relative = 1e-8);
    let stiff_water = Platform::new(PlatformSpec {
        waterplane_area_m2: Some(1e12),
        ..base
    })
    .unwrap();
    let (_, k3s) = stiff_water.tendons(TendonModel::SetDown).unwrap().cubic();
    let (_, k3g) = stiff_water.tendons(TendonModel::Geometric).unwrap().cubic();
    assert_relative_eq!(k3s, k3g, max_relative = 1e-8);
}

/// Maximum relative drift of v²/2 + V(x) over an undamped free run by classical RK4 with step h.
fn rk4_energy_drift(g: &impl RestoringForce, amplitude: f64, h: f64, duration: f64) -> f64 {
    let e0 = g.potential(amplitude);
    let (mut x, mut v) = (amplitude, 0.0);
    let steps = (duration / h).round() as usize;
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        let a = |x: f64| -g.restoring(x);
        let (k1x, k1v) = (v, a(x));
        let (k2x, k2v) = (v + 0.5 * h * k1v, a(x + 0.5 * h * k1x));
        let (k3x, k3v) = (v + 0.5 * h * k2v, a(x + 0.5 * h * k2x));
        let (k4x, k4v) = (v + h * k3v, a(x + h * k3x));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        let e = 0.5 * v * v + g.potential(x);
        worst = worst.max(((e - e0) / e0).abs());
    }
    worst
}

#[test]
fn energy_is_conserved_by_a_free_run_with_the_exact_force() {
    let p = soft();
    let period = p.natural_period_s();
    for m in TendonModel::ALL {
        let g = p.restoring(m).unwrap();
        let steps = [period / 100.0, period / 200.0, period / 400.0];
        let drift: Vec<f64> = steps
            .iter()
            .map(|&h| rk4_energy_drift(&g, 0.5 * p.tendon_length_m(), h, 10.0 * period))
            .collect();
        let order = log_slope(&steps, &drift);
        println!("{m}: energy drift {drift:?}, order {order:.2}");
        // RK4: the energy error of a near-harmonic oscillator falls as h^4 to h^5.
        assert!(
            (3.5..=5.5).contains(&order),
            "{m}: order {order}, drift {drift:?}"
        );
        assert!(drift[2] < 1e-8, "{m}: {drift:?}");
    }
    // The MIT/NREL platform at a 10 m offset, all models.
    let p = mit();
    for m in TendonModel::ALL {
        let g = p.restoring(m).unwrap();
        let d = rk4_energy_drift(
            &g,
            10.0,
            p.natural_period_s() / 400.0,
            10.0 * p.natural_period_s(),
        );
        assert!(d < 2e-8, "{m}: {d}");
    }
}

#[test]
fn per_unit_mass_divides_by_hull_plus_added_mass() {
    let p = Platform::new(PlatformSpec {
        added_mass_kg: Some(30.0),
        ..soft_spec()
    })
    .unwrap();
    assert_relative_eq!(p.mass_kg(), 80.0);
    let t = p.tendons(TendonModel::SetDown).unwrap();
    let g = p.restoring(TendonModel::SetDown).unwrap();
    assert_relative_eq!(g.restoring(3.0), t.force(3.0) / 80.0, max_relative = 1e-15);
    assert_relative_eq!(
        g.tangent(3.0),
        t.stiffness(3.0) / 80.0,
        max_relative = 1e-15
    );
    assert_relative_eq!(
        g.potential(3.0),
        t.potential(3.0) / 80.0,
        max_relative = 1e-15
    );
    assert!(t.per_unit_mass(0.0).is_err());
}

#[test]
#[allow(clippy::float_cmp)] // exact zeros at x = 0 are intended
fn mit_nrel_case_reproduces_its_sources() {
    let case = Case::from_path(cases_dir().join("mit-nrel-5mw-tlp.toml")).unwrap();
    let p = case.platform();
    // OpenFAST r-test MoorDyn / MAP++ / HydroDyn numbers (docs: /work/shared/PLATFORMS.md).
    assert_eq!(p.tendon_count(), 8);
    assert_relative_eq!(p.pretension_n(), 3_833_338.0);
    assert_relative_eq!(p.tendon_length_m(), 200.0 - 47.89, max_relative = 1e-15);
    assert_relative_eq!(p.ea_n(), 1.5e9);
    assert_relative_eq!(
        p.waterplane_area_m2().unwrap(),
        std::f64::consts::PI * 81.0,
        max_relative = 1e-6
    );
    assert_relative_eq!(p.water_density_kg_m3(), 1025.0);
    assert_relative_eq!(p.gravity_m_s2(), 9.81);
    // Vertical balance at rest: rho g V = M g + n T0, V = PtfmVol0 = 12,179.6 m³; the mass in the
    // file is rounded to 1 kg (relative 1e-7).
    let rho_g_v = 1025.0 * 9.81 * 12_179.6;
    let m_g_nt0 = p.hull_mass_kg() * 9.81 + 8.0 * 3_833_338.0;
    assert_relative_eq!(m_g_nt0, rho_g_v, max_relative = 1e-7);
    assert_relative_eq!(p.displaced_volume_m3(), 12_179.6, max_relative = 1e-7);
    // Static tension equals the given pretension and nothing moves at rest.
    for m in TendonModel::ALL {
        let t = p.tendons(m).unwrap();
        let st = t.at(0.0);
        assert_relative_eq!(st.tension_n, 3_833_338.0, max_relative = 1e-15);
        assert_eq!(st.force_n, 0.0);
        assert_eq!(st.setdown_m, 0.0);
        // At a tiny offset the set-down solve still returns T0 to rounding.
        assert_relative_eq!(
            t.tension_per_tendon(1e-6),
            3_833_338.0,
            max_relative = 1e-12
        );
    }
    assert_relative_eq!(case.analysis().amplitude_m().unwrap(), 10.0);
}

#[test]
fn mit_nrel_numbers_for_the_report() {
    let p = mit();
    let m = p.mass_kg();
    let wn = p.natural_frequency_rad_s();
    println!(
        "mass {m} kg, wn {wn:.6} rad/s, T {:.4} s",
        p.natural_period_s()
    );
    assert_relative_eq!(
        wn,
        (8.0 * 3_833_338.0 / 152.11 / m).sqrt(),
        max_relative = 1e-15
    );
    assert_relative_eq!(
        p.natural_period_s() * wn,
        std::f64::consts::TAU,
        max_relative = 1e-15
    );
    let kw = p.waterplane_stiffness_n_m().unwrap();
    let kt = p.axial_stiffness_n_m();
    println!("Kw = {kw:.6e} N/m, kt = {kt:.6e} N/m");
    for model in TendonModel::ALL {
        let t = p.tendons(model).unwrap();
        let (k1, k3) = t.cubic();
        let st = t.at(10.0);
        let d = p.duffing(model).unwrap();
        println!(
            "{model}: k1 = {k1:.6e} N/m, k3 = {k3:.6e} N/m^3, eps = {:.6e}, tension rise at 10 m = \
             {:.6e} N, setdown = {:.6} m, F = {:.6e} N, F/(k1 x + k3 x^3) - 1 = {:.3e}",
            d.eps(),
            st.tension_n - p.pretension_n(),
            st.setdown_m,
            st.force_n,
            st.force_n / (k1 * 10.0 + k3 * 1000.0) - 1.0
        );
        assert_relative_eq!(d.wn(), wn, max_relative = 1e-15);
        assert_relative_eq!(d.eps(), k3 / m, max_relative = 1e-15);
    }
    // Independent checks of the 10 m tension rise. Geometric: EA (√(l0² + x²) − l0) / l0 (eq 1).
    let l0: f64 = 152.11;
    let geo = p.tendons(TendonModel::Geometric).unwrap();
    assert_relative_eq!(
        geo.tension_per_tendon(10.0) - 3_833_338.0,
        1.5e9 * ((l0 * l0 + 100.0).sqrt() - l0) / l0,
        max_relative = 1e-9
    );
    // Paper: EA x² / (2 l0²).
    let paper = p.tendons(TendonModel::Paper).unwrap();
    assert_relative_eq!(
        paper.tension_per_tendon(10.0) - 3_833_338.0,
        1.5e9 * 100.0 / (2.0 * l0 * l0),
        max_relative = 1e-12
    );
    // Set-down: the tension rise balances the buoyancy of the set-down, n ΔT cos θ − n T0 (1 − cos θ)
    // = Kw s, and it lies far below the constant-heave rise.
    let sd = p.tendons(TendonModel::SetDown).unwrap().at(10.0);
    let h = l0 - sd.setdown_m;
    let cos = h / (100.0 + h * h).sqrt();
    assert_relative_eq!(
        8.0 * sd.tension_n * cos - 8.0 * 3_833_338.0,
        kw * sd.setdown_m,
        max_relative = 1e-9
    );
    // The set-down lies between the small-offset estimate a x² and the pendulum's l0 − √(l0² − x²).
    let a = p
        .tendons(TendonModel::SetDown)
        .unwrap()
        .setdown_coefficient();
    println!(
        "a x^2 = {:.6} m, pendulum {:.6} m",
        a * 100.0,
        l0 - (l0 * l0 - 100.0).sqrt()
    );
    assert!(sd.setdown_m < l0 - (l0 * l0 - 100.0).sqrt());
}

#[test]
fn paper_case_is_the_paper_normalised_duffing() {
    let case = Case::from_path(cases_dir().join("paper.toml")).unwrap();
    let d = case.platform().duffing(TendonModel::Paper).unwrap();
    let r = tlp_surge::samples::paper_forced();
    assert_relative_eq!(d.wn(), r.wn(), max_relative = 1e-15);
    assert_relative_eq!(d.eps(), r.eps(), max_relative = 1e-15);
    assert_relative_eq!(d.force(), r.force(), max_relative = 1e-15);
    assert_relative_eq!(d.omega(), r.omega(), max_relative = 1e-15);
    assert_relative_eq!(d.zeta(), 0.0);
    assert_relative_eq!(
        case.analysis().amplitude_m().unwrap(),
        tlp_surge::samples::PAPER_FREE_AMPLITUDE
    );
    // The geometric model's k3 vanishes when EA = T0.
    let (_, k3) = case
        .platform()
        .tendons(TendonModel::Geometric)
        .unwrap()
        .cubic();
    assert!(k3.abs() < 1e-15);
    assert_eq!(
        case.platform().tendons(TendonModel::SetDown).unwrap_err(),
        ModelError::MissingWaterplane
    );
}

// ---------------------------------------------------------------- case-file errors

const GOOD: &str = "\
tendons = 2
pretension_n = 100.0
tendon_length_m = 10.0
ea_n = 500.0
hull_mass_kg = 50.0
waterplane_area_m2 = 0.01
";

fn parse(text: &str) -> Result<Case, CaseError> {
    Case::from_toml_with_origin(text, "cases/x.toml")
}

/// The platform model's error under a case error's location wrappers.
fn model_kind(e: &CaseError) -> &ModelError {
    e.model()
        .unwrap_or_else(|| panic!("not a platform error: {e:?}"))
}

fn with_line(key: &str, value: &str) -> String {
    // Replace the key's line if present, else append it.
    let mut out = String::new();
    let mut found = false;
    for line in GOOD.lines() {
        if line.starts_with(&format!("{key} =")) {
            out.push_str(&format!("{key} = {value}\n"));
            found = true;
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    if !found {
        out.push_str(&format!("{key} = {value}\n"));
    }
    out
}

fn without(key: &str) -> String {
    GOOD.lines()
        .filter(|l| !l.starts_with(&format!("{key} =")))
        .map(|l| format!("{l}\n"))
        .collect()
}

#[test]
fn good_case_parses_with_defaults() {
    let c = parse(GOOD).unwrap();
    let p = c.platform();
    assert_relative_eq!(p.water_density_kg_m3(), 1025.0);
    assert_relative_eq!(p.gravity_m_s2(), 9.81);
    assert_relative_eq!(p.added_mass_kg(), 0.0);
    assert_relative_eq!(p.damping_ratio(), 0.0);
    assert!(p.wave().is_none());
    assert!(c.name().is_none());
    assert_eq!(c.analysis().duration_s(), None);
    // At E instead of EA.
    let text = without("ea_n") + "tendon_area_m2 = 0.5\nyoungs_modulus_pa = 1000.0\n";
    assert_relative_eq!(parse(&text).unwrap().platform().ea_n(), 500.0);
}

#[test]
fn missing_keys_are_named() {
    for key in ["tendons", "pretension_n", "tendon_length_m", "hull_mass_kg"] {
        let e = parse(&without(key)).unwrap_err();
        assert!(
            e.to_string().contains(&format!("missing field `{key}`")),
            "{key}: {e}"
        );
    }
    let e = parse(&without("ea_n")).unwrap_err();
    assert!(
        matches!(model_kind(&e), ModelError::Missing { key: "ea_n", .. }),
        "{e}"
    );
    assert!(
        e.to_string().starts_with("cases/x.toml: missing `ea_n`"),
        "{e}"
    );
    let e = parse(&(without("ea_n") + "tendon_area_m2 = 0.5\n")).unwrap_err();
    assert!(
        matches!(
            model_kind(&e),
            ModelError::Missing {
                key: "youngs_modulus_pa",
                ..
            }
        ),
        "{e}"
    );
    let e = parse(&(without("ea_n") + "youngs_modulus_pa = 2e11\n")).unwrap_err();
    assert!(
        matches!(
            model_kind(&e),
            ModelError::Missing {
                key: "tendon_area_m2",
                ..
            }
        ),
        "{e}"
    );
    let e = parse(&(GOOD.to_string() + "[wave]\nomega_rad_s = 1.0\n")).unwrap_err();
    assert!(e.to_string().contains("missing field `force_n`"), "{e}");
}

#[test]
fn both_ea_and_area_modulus_is_rejected_naming_both() {
    let e = parse(&(GOOD.to_string() + "tendon_area_m2 = 0.5\nyoungs_modulus_pa = 1000.0\n"))
        .unwrap_err();
    assert!(
        matches!(
            model_kind(&e),
            ModelError::Conflict {
                first: "ea_n",
                second: "tendon_area_m2",
                ..
            }
        ),
        "{e}"
    );
    let msg = e.to_string();
    assert!(
        msg.starts_with("cases/x.toml:7:1: both `ea_n` and `tendon_area_m2`"),
        "{msg}"
    );
    assert!(msg.contains("youngs_modulus_pa"), "{msg}");
    let e = parse(&(GOOD.to_string() + "youngs_modulus_pa = 1000.0\n")).unwrap_err();
    assert!(
        matches!(
            model_kind(&e),
            ModelError::Conflict {
                first: "ea_n",
                second: "youngs_modulus_pa",
                ..
            }
        ),
        "{e}"
    );
    let e = parse(&(GOOD.to_string() + "damping_ratio = 0.1\ndamping_n_s_m = 5.0\n")).unwrap_err();
    assert!(
        matches!(
            model_kind(&e),
            ModelError::Conflict {
                first: "damping_ratio",
                second: "damping_n_s_m",
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn invalid_values_are_rejected_with_key_value_range_and_place() {
    // (key, bad value, expected message tail)
    let table: &[(&str, &str, &str)] = &[
        (
            "tendons",
            "0",
            "invalid tendons = 0: must be an integer from 1",
        ),
        (
            "tendons",
            "-3",
            "invalid tendons = -3: must be an integer from 1",
        ),
        (
            "pretension_n",
            "-1.0",
            "invalid pretension_n = -1: must be a finite number > 0 N",
        ),
        (
            "pretension_n",
            "0.0",
            "invalid pretension_n = 0: must be a finite number > 0 N",
        ),
        (
            "pretension_n",
            "nan",
            "invalid pretension_n = NaN: must be a finite number > 0 N",
        ),
        (
            "tendon_length_m",
            "0",
            "invalid tendon_length_m = 0: must be a finite number > 0 m",
        ),
        (
            "ea_n",
            "-5e8",
            "invalid ea_n = -500000000: must be a finite number > 0 N",
        ),
        (
            "ea_n",
            "inf",
            "invalid ea_n = inf: must be a finite number > 0 N",
        ),
        (
            "hull_mass_kg",
            "0.0",
            "invalid hull_mass_kg = 0: must be a finite number > 0 kg",
        ),
        (
            "added_mass_kg",
            "-1.0",
            "invalid added_mass_kg = -1: must be a finite number >= 0 kg",
        ),
        (
            "waterplane_area_m2",
            "0.0",
            "invalid waterplane_area_m2 = 0: must be a finite number > 0 m²",
        ),
        (
            "water_density_kg_m3",
            "-1025",
            "invalid water_density_kg_m3 = -1025: must be a finite number > 0 kg/m³",
        ),
        (
            "gravity_m_s2",
            "0",
            "invalid gravity_m_s2 = 0: must be a finite number > 0 m/s²",
        ),
        (
            "damping_ratio",
            "1.0",
            "invalid damping_ratio = 1: must be in [0, 1)",
        ),
        (
            "damping_ratio",
            "-0.1",
            "invalid damping_ratio = -0.1: must be in [0, 1)",
        ),
        (
            "damping_n_s_m",
            "-2",
            "invalid damping_n_s_m = -2: must be a finite number >= 0 N s/m",
        ),
        // critical damping 2 √(k1 M) = 2 √(20 · 50) = 63.2 N s/m
        (
            "damping_n_s_m",
            "64",
            "invalid damping_n_s_m = 64: must be below critical damping",
        ),
    ];
    for &(key, value, expected) in table {
        let text = with_line(key, value);
        let e = parse(&text).unwrap_err();
        match e.kind() {
            CaseError::Invalid(p) | CaseError::Model(ModelError::Invalid(p)) => {
                assert_eq!(p.name, key)
            }
            other => panic!("{key} = {value}: {other:?}"),
        }
        let line = text.lines().position(|l| l.starts_with(key)).unwrap() + 1;
        let msg = e.to_string();
        let prefix = format!("cases/x.toml:{line}:1: {expected}");
        assert!(msg.starts_with(&prefix), "{msg}\n  expected {prefix}");
    }
    // Sub-tables.
    let e = parse(&(GOOD.to_string() + "[wave]\nforce_n = 1.0\nomega_rad_s = -2.0\n")).unwrap_err();
    assert!(
        e.to_string().starts_with(
            "cases/x.toml:9:1: invalid omega_rad_s = -2: must be a finite number > 0 rad/s"
        ),
        "{e}"
    );
    let e = parse(&(GOOD.to_string() + "[analysis]\nduration_s = 0\n")).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("cases/x.toml:8:1: invalid duration_s = 0: must be a finite number > 0 s"),
        "{e}"
    );
    let e =
        parse(&(GOOD.to_string() + "[analysis]\nduration_s = 10\noutput_dt_s = 20\n")).unwrap_err();
    assert!(e.to_string().contains("invalid output_dt_s = 20"), "{e}");
    // Non-integer tendon count: a type error, located.
    let e = parse(&with_line("tendons", "2.5")).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("cases/x.toml:1:11: invalid type: floating point `2.5`"),
        "{e}"
    );
}

#[test]
fn setdown_without_waterplane_is_refused() {
    let c = parse(&without("waterplane_area_m2")).unwrap();
    let e = c.platform().tendons(TendonModel::SetDown).unwrap_err();
    assert_eq!(e, ModelError::MissingWaterplane);
    assert!(e.to_string().contains("waterplane_area_m2"));
    assert!(c.platform().duffing(TendonModel::SetDown).is_err());
    assert!(c.platform().equation(TendonModel::SetDown).is_err());
    assert!(c.platform().tendons(TendonModel::Geometric).is_ok());
}

#[test]
fn unknown_keys_are_named_with_their_place() {
    let e = parse(&(GOOD.to_string() + "  foo = 1\n")).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.starts_with("cases/x.toml:7:3: unknown field `foo`, expected one of"),
        "{msg}"
    );
    assert!(msg.contains("`pretension_n`"), "{msg}");
    let e = parse(&(GOOD.to_string() + "[wave]\nforce_n = 1.0\nbar = 2\n")).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("cases/x.toml:9:1: unknown field `bar`, expected"),
        "{e}"
    );
    let e = parse(&(GOOD.to_string() + "[analysis]\n\nbaz = 2\n")).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("cases/x.toml:9:1: unknown field `baz`, expected"),
        "{e}"
    );
    let e = parse(&(GOOD.to_string() + "[platform]\n")).unwrap_err();
    assert!(e.to_string().contains("unknown field `platform`"), "{e}");
}

#[test]
fn malformed_toml_reports_line_and_column() {
    let text = "tendons = 2\npretension_n = = 100.0\n";
    let e = parse(text).unwrap_err();
    match &e {
        CaseError::Toml { location, .. } => {
            // the second '=' of line 2 is at column 16
            assert_eq!(
                *location,
                Some(Location {
                    line: 2,
                    column: 16
                }),
                "{e}"
            );
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().starts_with("cases/x.toml:2:16: "), "{e}");
    let e = parse("tendons = 2\n[wave\n").unwrap_err();
    assert!(e.to_string().starts_with("cases/x.toml:2:"), "{e}");
    let e = parse("tendons = \"eight\"\n").unwrap_err();
    assert!(
        e.to_string()
            .starts_with("cases/x.toml:1:11: invalid type: string"),
        "{e}"
    );
    // Columns count characters, not bytes.
    assert_eq!(
        Location::of_offset("é = 1\nab", 8),
        Location { line: 2, column: 2 }
    );
    assert_eq!(
        Location::of_offset("éa", 2),
        Location { line: 1, column: 2 }
    );
}

#[test]
fn missing_file_is_an_io_error() {
    let e = Case::from_path("/nonexistent/case.toml").unwrap_err();
    assert!(matches!(e, CaseError::Io { .. }), "{e}");
    assert!(
        e.to_string()
            .starts_with("cannot read /nonexistent/case.toml"),
        "{e}"
    );
}

#[test]
fn tendon_model_names_round_trip() {
    for m in TendonModel::ALL {
        assert_eq!(m.name().parse::<TendonModel>().unwrap(), m);
        assert_eq!(m.to_string(), m.name());
    }
    assert_eq!(
        "SetDown".parse::<TendonModel>().unwrap(),
        TendonModel::SetDown
    );
    let e = "set-down".parse::<TendonModel>().unwrap_err();
    assert_eq!(
        e.to_string(),
        "unknown tendon model `set-down`: expected one of paper, geometric, setdown"
    );
    let json = serde_json::to_string(&TendonModel::SetDown).unwrap();
    assert_eq!(json, "\"setdown\"");
}

#[test]
fn wave_and_damping_reach_the_equations() {
    let text =
        GOOD.to_string() + "damping_ratio = 0.05\n[wave]\nforce_n = 10.0\nomega_rad_s = 0.5\n";
    let p = parse(&text).unwrap().platform().clone();
    let d = p.duffing(TendonModel::Geometric).unwrap();
    assert_relative_eq!(d.zeta(), 0.05);
    assert_relative_eq!(d.force(), 10.0 / 50.0);
    assert_relative_eq!(d.omega(), 0.5);
    assert_relative_eq!(d.wn(), (20.0_f64 / 50.0).sqrt(), max_relative = 1e-15);
    let eq = p.equation(TendonModel::SetDown).unwrap();
    assert_relative_eq!(eq.damping(), 2.0 * 0.05 * d.wn(), max_relative = 1e-15);
    assert_relative_eq!(
        p.damping_n_s_m(),
        0.05 * 2.0 * (20.0_f64 * 50.0).sqrt(),
        max_relative = 1e-15
    );
    // c given instead of zeta.
    let p2 = parse(&(GOOD.to_string() + "damping_n_s_m = 3.1622776601683795\n")).unwrap();
    assert_relative_eq!(p2.platform().damping_ratio(), 0.05, max_relative = 1e-12);
    // A force without a frequency cannot make an equation.
    let p3 = parse(&(GOOD.to_string() + "[wave]\nforce_n = 10.0\n")).unwrap();
    assert_eq!(
        p3.platform().duffing(TendonModel::Paper).unwrap_err(),
        ModelError::MissingWaveFrequency { force_n: 10.0 }
    );
    // ...until one is supplied.
    let w = tlp_surge::model::Wave::new(WaveSpec {
        force_n: 10.0,
        omega_rad_s: Some(0.7),
    })
    .unwrap();
    let p4 = p3.platform().clone().with_wave(Some(w));
    assert_relative_eq!(p4.duffing(TendonModel::Paper).unwrap().omega(), 0.7);
}

// ---------------------------------------------------------------- set-down solver, any platform

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig {
        cases: 256,
        failure_persistence: None,
        ..proptest::prelude::ProptestConfig::default()
    })]

    /// For any platform (EA from 0.2 T0 to 1e5 T0, waterplane stiffness from 1e-3 to 1e3 times
    /// the tendons' axial stiffness) and offset up to 2 l0, the set-down solve satisfies the
    /// vertical balance to rounding, the force is finite and has the sign of x, and the
    /// potential is non-negative.
    #[test]
    fn setdown_solve_satisfies_the_vertical_balance(
        n in 1i64..16,
        t0 in 1.0e2f64..1.0e7,
        l0 in 1.0f64..1000.0,
        ea_ratio_log in -0.7f64..5.0,
        kw_ratio_log in -3.0f64..3.0,
        x_frac in -2.0f64..2.0,
    ) {
        let ea = t0 * 10f64.powf(ea_ratio_log);
        let kt = n as f64 * ea / l0;
        let kw = kt * 10f64.powf(kw_ratio_log);
        let p = Platform::new(PlatformSpec {
            tendons: n,
            pretension_n: t0,
            tendon_length_m: l0,
            ea_n: Some(ea),
            hull_mass_kg: 1.0e6,
            waterplane_area_m2: Some(kw / (1025.0 * 9.81)),
            ..Default::default()
        })
        .unwrap();
        let x = x_frac * l0;
        let st = p.tendons(TendonModel::SetDown).unwrap().at(x);
        proptest::prop_assert!(st.force_n.is_finite() && st.tension_n.is_finite());
        proptest::prop_assert!(st.force_n * x >= 0.0);
        proptest::prop_assert!(st.potential_j >= 0.0);
        proptest::prop_assert!(st.tension_n > 0.0);
        let nf = n as f64;
        let h = l0 - st.setdown_m;
        let l = (x * x + h * h).sqrt();
        // n T cos θ = n T0 + Kw s
        let lhs = nf * st.tension_n * h / l;
        let rhs = nf * t0 + kw * st.setdown_m;
        proptest::prop_assert!(
            (lhs - rhs).abs() <= 1e-9 * (nf * st.tension_n + kw * st.setdown_m.abs()),
            "{lhs} vs {rhs}"
        );
        // The tension law T = T0 + EA (L - l0) / l0 holds.
        let t_law = t0 + ea * (l - l0) / l0;
        proptest::prop_assert!((st.tension_n - t_law).abs() <= 1e-9 * st.tension_n.max(ea * (x * x / l0 / l0)));
    }
}
