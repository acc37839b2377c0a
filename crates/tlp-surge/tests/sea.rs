//! Irregular seas: every check against an independent oracle (closed forms, other quadratures,
//! direct summation, frequency-domain response, a different integrator).

use std::f64::consts::PI;
use tlp_surge::case::Case;
use tlp_surge::eom::{EquationOfMotion, State};
use tlp_surge::model::TendonModel;
use tlp_surge::sea::*;
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

fn jonswap(hs: f64, tp: f64, gamma: f64) -> Spectrum {
    Spectrum::new(SpectrumSpec {
        kind: SpectrumKind::Jonswap,
        hs_m: hs,
        tp_s: tp,
        gamma: Gamma::Value(gamma),
        renormalise: Renormalise::No,
    })
    .unwrap()
}

fn pm(hs: f64, tp: f64) -> Spectrum {
    Spectrum::new(SpectrumSpec {
        kind: SpectrumKind::Pm,
        hs_m: hs,
        tp_s: tp,
        gamma: Gamma::Dnv,
        renormalise: Renormalise::No,
    })
    .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Composite Simpson with n (even) intervals.
fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn density_matches_dnv_formula() {
    let (hs, tp, g) = (6.0, 10.0, 3.3);
    let s = jonswap(hs, tp, g);
    let wp: f64 = 2.0 * PI / tp;
    for w in [0.3, 0.5, wp, 0.7, 1.2, 3.0] {
        let spm = 5.0 / 16.0 * hs * hs * wp.powi(4) * w.powi(-5) * (-1.25 * (wp / w).powi(4)).exp();
        let sigma: f64 = if w <= wp { 0.07 } else { 0.09 };
        let e = (-(w - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp();
        let expect = (1.0 - 0.287 * g.ln()) * spm * g.powf(e);
        assert!(rel(s.density(w), expect) < 1e-14, "w = {w}");
    }
}

#[test]
fn pm_moments_match_gamma_closed_form() {
    // Gamma(1 - n/4) for n = 0..3: published values (Abramowitz & Stegun table 6.1)
    let gammas = [
        1.0,
        1.225_416_702_465_177_6,
        PI.sqrt(),
        3.625_609_908_221_908,
    ];
    for (hs, tp) in [(6.0, 10.0), (1.0, 4.0), (14.0, 16.0)] {
        let s = pm(hs, tp);
        let wp: f64 = 2.0 * PI / tp;
        for (n, gamma) in gammas.iter().enumerate() {
            let nf = n as f64;
            let closed =
                5.0 / 64.0 * hs * hs * wp.powf(nf) * 1.25f64.powf((nf - 4.0) / 4.0) * gamma;
            let m = s.moment(n).unwrap();
            assert!(
                rel(m, closed) < 1e-10,
                "hs {hs} tp {tp} n {n}: {m} vs {closed}"
            );
        }
        assert!(rel(s.hs_m0(), hs) < 1e-10);
    }
    assert!(matches!(
        pm(6.0, 10.0).moment(4),
        Err(SeaError::MomentDiverges { order: 4 })
    ));
}

#[test]
fn jonswap_moments_by_two_independent_quadratures() {
    for gamma in [1.0, 2.0, 3.3, 7.0] {
        let s = jonswap(6.0, 10.0, gamma);
        let wp = s.omega_peak();
        for n in 0..4 {
            let nf = n as f64;
            // (a) Simpson in u = wp / w over (0, 4], split at the kink u = 1
            let fu = |u: f64| {
                let u = u.max(1e-12); // the integrand's limit at u = 0
                let w = wp / u;
                w.powf(nf) * s.density(w) * wp / (u * u)
            };
            let a = simpson(&fu, 0.0, 1.0, 40_000) + simpson(&fu, 1.0, 4.0, 40_000);
            // (b) 20-point Gauss-Legendre in ln(w / wp) on [-1.4, ln 8], then the tail
            // w = W / t, t in (0, 1], by Simpson
            let gl = GaussLegendre::new(20);
            let fs = |x: f64| {
                let w = wp * x.exp();
                w.powf(nf) * s.density(w) * w
            };
            let mut b = 0.0;
            for (lo, hi, panels) in [(-1.4f64, 0.0f64, 200), (0.0, 8f64.ln(), 400)] {
                let h = (hi - lo) / panels as f64;
                for i in 0..panels {
                    b += gl.integrate(&fs, lo + i as f64 * h, lo + (i + 1) as f64 * h);
                }
            }
            let big = 8.0 * wp;
            let ft = |t: f64| {
                let t = t.max(1e-12);
                let w = big / t;
                w.powf(nf) * s.density(w) * big / (t * t)
            };
            b += simpson(&ft, 0.0, 1.0, 20_000);
            let m = s.moment(n).unwrap();
            assert!(rel(m, a) < 1e-10, "gamma {gamma} n {n}: {m} vs simpson {a}");
            assert!(rel(m, b) < 1e-10, "gamma {gamma} n {n}: {m} vs gauss {b}");
        }
    }
}

#[test]
fn hs_m0_differs_by_a_gamma_error_and_renormalises() {
    // the documented A_gamma errors (spectrum module doc)
    for (g, err) in [(2.0, -0.0011), (3.3, 0.0012), (7.0, -0.0088)] {
        let e = jonswap(6.0, 10.0, g).hs_m0() / 6.0 - 1.0;
        assert!((e - err).abs() < 0.00005, "gamma {g}: {e}");
    }
    let s = jonswap(6.0, 10.0, 3.3);
    let r = Spectrum::new(SpectrumSpec {
        kind: SpectrumKind::Jonswap,
        hs_m: 6.0,
        tp_s: 10.0,
        gamma: Gamma::Value(3.3),
        renormalise: Renormalise::ToHs,
    })
    .unwrap();
    assert!(rel(r.hs_m0(), 6.0) < 1e-14);
    // derived periods from the moments
    assert!(rel(s.tz(), 2.0 * PI * (s.m0() / s.m2()).sqrt()) < 1e-15);
    assert!(rel(s.tm01(), 2.0 * PI * s.m0() / s.m1()) < 1e-15);
}

#[test]
fn bad_spectrum_inputs_name_the_key() {
    for (hs, tp, g, key) in [
        (0.0, 10.0, 3.3, "hs"),
        (-1.0, 10.0, 3.3, "hs"),
        (6.0, 0.0, 3.3, "tp"),
        (6.0, f64::NAN, 3.3, "tp"),
        (6.0, 10.0, 0.5, "gamma"),
    ] {
        let e = Spectrum::new(SpectrumSpec {
            kind: SpectrumKind::Jonswap,
            hs_m: hs,
            tp_s: tp,
            gamma: Gamma::Value(g),
            renormalise: Renormalise::No,
        })
        .unwrap_err();
        match e {
            SeaError::Invalid(p) => assert_eq!(p.name, key),
            other => panic!("{other:?}"),
        }
    }
}

#[test]
fn record_mean_and_variance_exact_over_one_period_and_fft_equals_direct_sum() {
    let s = jonswap(6.0, 10.0, 3.3);
    let grid = Grid::new(1800.0, 0.2).unwrap();
    let c = Components::new(&s, &grid, 4.0, Amplitudes::Deterministic, &Phases::Seed(42)).unwrap();
    assert_eq!(c.len(), (4.0 / (2.0 * PI / 1800.0)) as usize);
    let mut syn = Synthesizer::new(grid);
    let mut eta = vec![0.0; grid.len()];
    syn.elevation(&c, &mut eta);
    let n = eta.len() as f64;
    let mean = eta.iter().sum::<f64>() / n;
    let ms = eta.iter().map(|e| e * e).sum::<f64>() / n;
    let m0d = c.discrete_m0();
    assert!(mean.abs() < 1e-13, "{mean}");
    assert!(rel(ms, m0d) < 1e-13, "{ms} vs {m0d}");
    // discrete m0 approaches the spectrum's (a Riemann sum, minus the tail above 4 rad/s)
    assert!(rel(m0d, s.moment_below(0.0, 4.0)) < 1e-4);
    // direct summation at every 37th sample
    let one = |_: usize, _: f64| realfft::num_complex::Complex64::new(1.0, 0.0);
    let mut worst: f64 = 0.0;
    for j in (0..grid.len()).step_by(37) {
        let d = c.evaluate(j as f64 * grid.dt(), &one);
        worst = worst.max((d - eta[j]).abs());
    }
    assert!(worst < 1e-12, "{worst} m");
}

#[test]
fn rayleigh_amplitudes_have_the_spectrum_mean_square_and_seeds_reproduce() {
    let s = jonswap(6.0, 10.0, 3.3);
    let grid = Grid::new(10800.0, 0.1).unwrap();
    let det = Components::new(&s, &grid, 3.0, Amplitudes::Deterministic, &Phases::Seed(5)).unwrap();
    let ray = Components::new(&s, &grid, 3.0, Amplitudes::Rayleigh, &Phases::Seed(5)).unwrap();
    assert_eq!(
        det.phases(),
        ray.phases(),
        "phases come first in the stream"
    );
    // E[A^2] / (2 S dw) = 1 (Exp(1) ratios: mean 1, std 1); K = 5156
    let k = ray.len() as f64;
    let ratios: Vec<f64> = ray
        .amplitudes()
        .iter()
        .zip(det.amplitudes())
        .filter(|(_, d)| **d > 0.0)
        .map(|(r, d)| (r / d).powi(2))
        .collect();
    let m = ratios.iter().sum::<f64>() / ratios.len() as f64;
    assert!((m - 1.0).abs() < 5.0 / k.sqrt(), "{m}");
    // phases uniform on [0, 2 pi): mean pi within 5 sigma (sigma = 2 pi / sqrt(12 K))
    let pm_ = det.phases().iter().sum::<f64>() / k;
    assert!((pm_ - PI).abs() < 5.0 * 2.0 * PI / (12.0 * k).sqrt());
    assert!(det.phases().iter().all(|p| (0.0..2.0 * PI).contains(p)));
    let again =
        Components::new(&s, &grid, 3.0, Amplitudes::Deterministic, &Phases::Seed(5)).unwrap();
    assert_eq!(again, det);
    let other =
        Components::new(&s, &grid, 3.0, Amplitudes::Deterministic, &Phases::Seed(6)).unwrap();
    assert_ne!(other.phases(), det.phases());
}

#[test]
fn given_phases_reproduce_the_seeded_record_and_bad_lengths_are_refused() {
    let s = jonswap(6.0, 10.0, 3.3);
    let grid = Grid::new(600.0, 0.5).unwrap();
    let c = Components::new(&s, &grid, 3.0, Amplitudes::Deterministic, &Phases::Seed(9)).unwrap();
    let g = Components::new(
        &s,
        &grid,
        3.0,
        Amplitudes::Deterministic,
        &Phases::Given(c.phases().to_vec()),
    )
    .unwrap();
    assert_eq!(g.phases(), c.phases());
    assert_eq!(g.amplitudes(), c.amplitudes());
    let e = Components::new(
        &s,
        &grid,
        3.0,
        Amplitudes::Deterministic,
        &Phases::Given(vec![0.0; 3]),
    )
    .unwrap_err();
    assert_eq!(
        e,
        SeaError::PhasesLength {
            given: 3,
            expected: c.len()
        }
    );
    let e = Components::new(
        &s,
        &grid,
        3.0,
        Amplitudes::Rayleigh,
        &Phases::Given(c.phases().to_vec()),
    )
    .unwrap_err();
    assert_eq!(e, SeaError::RayleighNeedsSeed);
    assert!(e.is_usage());
}

#[test]
fn omega_max_outside_nyquist_or_energy_is_refused() {
    let s = jonswap(6.0, 10.0, 3.3);
    let grid = Grid::new(600.0, 0.5).unwrap();
    let e =
        Components::new(&s, &grid, 7.0, Amplitudes::Deterministic, &Phases::Seed(1)).unwrap_err();
    assert!(matches!(e, SeaError::OmegaMax { .. }), "{e}");
    assert!(
        e.to_string().contains("Nyquist frequency pi/dt = 6.28"),
        "{e}"
    );
    let e =
        Components::new(&s, &grid, 0.7, Amplitudes::Deterministic, &Phases::Seed(1)).unwrap_err();
    match e {
        SeaError::OmegaMax { lowest, .. } => {
            assert!(rel(s.energy_fraction_below(lowest), 0.99) < 1e-9);
        }
        other => panic!("{other}"),
    }
    assert!(matches!(
        Grid::new(100.0, 0.3).unwrap_err(),
        SeaError::Invalid(p) if p.name == "dt"
    ));
}

#[test]
fn dispersion_to_rounding_in_every_depth_regime_and_no_overflow() {
    let g = 9.81;
    for (h, w) in [
        (200.0, 0.6283),
        (10.0, 0.3),
        (1.0, 0.01),
        (200.0, 8.0),
        (4000.0, 5.0),
    ] {
        let a = Airy::new(h, g).unwrap();
        let k = a.wavenumber(w).unwrap();
        let r = w * w - g * k * (k * h).tanh();
        assert!(r.abs() <= 4.0 * f64::EPSILON * w * w, "h {h} w {w}: {r}");
    }
    // deep water: k = w^2 / g; kh = 3262 here, where sinh(kh) overflows
    let a = Airy::new(4000.0, g).unwrap();
    let k = a.wavenumber(8.0).unwrap();
    assert!(rel(k, 64.0 / g) < 1e-15);
    assert!((k * 4000.0).sinh().is_infinite());
    let c = a.velocity_factor(k, -1.0);
    assert!(rel(c, (-k).exp()) < 1e-14);
    assert!(rel(a.depth_integral(k, 10.0), -(-k * 10.0).exp_m1() / k) < 1e-14);
    // shallow water: k -> w / sqrt(g h)
    let a = Airy::new(1.0, g).unwrap();
    assert!(rel(a.wavenumber(0.001).unwrap(), 0.001 / g.sqrt()) < 1e-6);
    // textbook forms where they do not overflow
    let a = Airy::new(50.0, g).unwrap();
    let k = a.wavenumber(0.5).unwrap();
    for z in [-50.0, -20.0, -1.0, 0.0] {
        let t = (k * (z + 50.0)).cosh() / (k * 50.0).sinh();
        assert!(rel(a.velocity_factor(k, z), t) < 1e-14);
    }
    let d = 30.0;
    let t = ((k * 50.0).sinh() - (k * (50.0 - d)).sinh()) / (k * (k * 50.0).sinh());
    assert!(rel(a.depth_integral(k, d), t) < 1e-14);
}

fn one_column(depth: f64, d: f64, diameter: f64, ca: f64, cd: f64) -> Hydro {
    Hydro::new(
        &HydroSpec {
            water_depth_m: depth,
            columns: vec![ColumnSpec {
                diameter_m: diameter,
                draft_m: d,
                ca,
                cd,
                x_m: 0.0,
            }],
        },
        1025.0,
        9.81,
    )
    .unwrap()
}

#[test]
fn inertia_on_a_fixed_column_matches_its_closed_form_and_deep_water_limit() {
    let (rho, h, d, dia) = (1025.0, 200.0, 47.89, 18.0);
    let area = PI * dia * dia / 4.0;
    // Cm = 1 + Ca with Ca != 1 too (Cm = 2 Ca or Cm = 2 would pass with Ca = 1 alone).
    for ((w, a), ca) in [(0.6283, 3.0), (0.3, 1.0), (1.2, 0.5)]
        .into_iter()
        .flat_map(|wa| [(wa, 1.0), (wa, 0.6), (wa, 0.0)])
    {
        let hydro = one_column(h, d, dia, ca, 0.0);
        let l = regular_loads(&hydro, w, a, 0.0).unwrap();
        let k = l.k;
        let closed = rho * (1.0 + ca) * area * w * w * a * ((k * h).sinh() - (k * (h - d)).sinh())
            / (k * (k * h).sinh());
        assert!(
            rel(l.inertia_n, closed) < 1e-13,
            "w {w}: {} vs {closed}",
            l.inertia_n
        );
        assert!(l.drag_n.abs() < 1e-300);
        assert!(rel(l.max_force_n, closed) < 1e-12);
    }
    // deep water, column to great depth: inertia per unit amplitude -> rho Cm A g
    let deep = one_column(5000.0, 4000.0, 10.0, 1.0, 0.0);
    let l = regular_loads(&deep, 3.0, 1.0, 0.0).unwrap();
    assert!(rel(l.inertia_n, 1025.0 * 2.0 * PI * 25.0 * 9.81) < 1e-13);
}

#[test]
fn drag_on_a_fixed_column_matches_closed_form_and_quadrature_with_current() {
    let (rho, h, d, dia, cd) = (1025.0, 200.0, 47.89, 18.0, 0.6);
    let hydro = one_column(h, d, dia, 0.0, cd);
    let (w, a) = (0.6283, 3.0);
    let l = regular_loads(&hydro, w, a, 0.0).unwrap();
    let k = l.k;
    // ∫ cosh² k(z+h) dz / sinh² kh from -d to 0
    let s = |z: f64| (2.0 * k * (z + h)).sinh() / (4.0 * k) + (z + h) / 2.0;
    let int = (s(0.0) - s(-d)) / (k * h).sinh().powi(2);
    let closed = 0.5 * rho * cd * dia * a * a * w * w * int;
    assert!(rel(l.drag_n, closed) < 1e-12, "{} vs {closed}", l.drag_n);
    // with a current the depth integral of (u + Uc)|u + Uc| has a kink: Simpson, fine grid
    let uc = 0.4;
    let l = regular_loads(&hydro, w, a, uc).unwrap();
    let airy = Airy::new(h, 9.81).unwrap();
    let at = |th: f64| {
        0.5 * rho
            * cd
            * dia
            * simpson(
                &|z: f64| {
                    let r = a * w * airy.velocity_factor(k, z) * th.cos() + uc;
                    r * r.abs()
                },
                -d,
                0.0,
                20_000,
            )
    };
    // the extreme of a fixed-body drag with a positive current is at the crest, theta = 0
    assert!(rel(l.drag_n, at(0.0)) < 1e-6, "{} vs {}", l.drag_n, at(0.0));
}

#[test]
fn bessel_functions_and_maccamy_fuchs() {
    use tlp_surge::sea::bessel::*;
    // A&S table 9.1 at x = 1 and x = 10
    assert!((bessel_j(0, 1.0) - 0.765_197_686_557_966_6).abs() < 1e-13);
    assert!((bessel_j(1, 1.0) - 0.440_050_585_744_933_5).abs() < 1e-13);
    assert!((bessel_y(0, 1.0) - 0.088_256_964_215_676_96).abs() < 1e-13);
    assert!((bessel_y(1, 1.0) + 0.781_212_821_300_288_7).abs() < 1e-13);
    assert!((bessel_j(0, 10.0) + 0.245_935_764_451_348_3).abs() < 1e-13);
    assert!((bessel_y(1, 10.0) - 0.249_015_424_206_953_9).abs() < 1e-13);
    assert!((maccamy_fuchs_cm(1e-3) - 2.0).abs() < 1e-5);
    // diffraction lowers the inertia coefficient as kR grows
    // small kR: |H1'(x)| = 2/(pi x^2) (1 + (x^2/2)(ln(x/2) + gamma_E + 1/2) + ...) from the
    // series of Y1 (A&S 9.1.11), so Cm = 2 (1 - (x^2/2)(ln(x/2) + gamma_E + 1/2)) to O(x^4 ln x)
    let x: f64 = 0.02;
    let series = 2.0 * (1.0 - 0.5 * x * x * ((x / 2.0).ln() + 0.577_215_664_901_532_9 + 0.5));
    assert!(
        (maccamy_fuchs_cm(x) - series).abs() < 1e-5,
        "{} vs {series}",
        maccamy_fuchs_cm(x)
    );
    // diffraction lowers the coefficient once kR is of order 1
    let cms: Vec<f64> = [0.5, 0.8, 1.0, 1.5, 2.0, 3.0]
        .iter()
        .map(|&k| maccamy_fuchs_cm(k))
        .collect();
    assert!(cms.windows(2).all(|w| w[1] < w[0]), "{cms:?}");
}

#[test]
fn loads_warn_outside_morison_range() {
    let hydro = one_column(200.0, 47.89, 18.0, 1.0, 0.6);
    let l = regular_loads(&hydro, 0.6283, 1.0, 0.0).unwrap();
    assert!(l.warnings.is_empty());
    let l = regular_loads(&hydro, 2.0, 1.0, 0.0).unwrap();
    assert!(l.columns[0].diameter_over_wavelength > 0.2);
    assert_eq!(l.warnings.len(), 1, "{:?}", l.warnings);
    assert!(l.warnings[0].contains("MacCamy-Fuchs"));
}

#[test]
fn bad_hydro_inputs_are_refused() {
    let spec = |d: f64, dia: f64, cd: f64| HydroSpec {
        water_depth_m: 200.0,
        columns: vec![ColumnSpec {
            diameter_m: dia,
            draft_m: d,
            ca: 1.0,
            cd,
            x_m: 0.0,
        }],
    };
    assert!(matches!(
        Hydro::new(&spec(250.0, 18.0, 0.6), 1025.0, 9.81),
        Err(SeaError::ColumnTooDeep { .. })
    ));
    assert!(matches!(
        Hydro::new(&spec(40.0, -1.0, 0.6), 1025.0, 9.81),
        Err(SeaError::Invalid(p)) if p.name == "diameter_m"
    ));
    assert!(matches!(
        Hydro::new(&spec(40.0, 18.0, -0.6), 1025.0, 9.81),
        Err(SeaError::Invalid(p)) if p.name == "cd"
    ));
    let e = DriftTable::new(&DriftSpec {
        omega_rad_s: vec![0.2, 0.5, 0.4],
        coefficient_n_m2: vec![1.0, 2.0, 3.0],
    })
    .unwrap_err();
    assert!(
        matches!(e, SeaError::Invalid(ref p) if p.name == "omega_rad_s"),
        "{e}"
    );
}

#[test]
fn standing_drift_equals_the_newman_double_sum() {
    let s = jonswap(6.0, 10.0, 3.3);
    let grid = Grid::new(400.0, 0.5).unwrap();
    let c = Components::new(&s, &grid, 3.0, Amplitudes::Deterministic, &Phases::Seed(3)).unwrap();
    // a table that changes sign
    let table = DriftTable::new(&DriftSpec {
        omega_rad_s: vec![0.2, 0.6, 1.0, 1.6, 3.0],
        coefficient_n_m2: vec![-2.0e4, 5.0e4, 1.0e5, -3.0e4, 2.0e4],
    })
    .unwrap();
    let mut syn = DriftSynthesizer::new(grid);
    let mut f = vec![0.0; grid.len()];
    syn.force(&table, &c, &mut f);
    let t: Vec<f64> = (0..c.len()).map(|i| table.at(c.omega(i))).collect();
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for j in (0..grid.len()).step_by(41) {
        let time = j as f64 * grid.dt();
        let mut direct = 0.0;
        for p in 0..c.len() {
            for q in 0..c.len() {
                if t[p] * t[q] > 0.0 {
                    let tpq = t[p].signum() * (t[p] * t[q]).sqrt();
                    let th = c.omega(p) * time + c.phases()[p] - c.omega(q) * time - c.phases()[q];
                    direct += c.amplitudes()[p] * c.amplitudes()[q] * tpq * th.cos();
                }
            }
        }
        worst = worst.max((direct - f[j]).abs());
        scale = scale.max(direct.abs());
    }
    assert!(worst < 1e-10 * scale, "{worst} of {scale}");
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    let expect: f64 = (0..c.len())
        .map(|i| 2.0 * c.density()[i] * t[i] * c.d_omega())
        .sum();
    assert!(rel(mean, expect) < 1e-12);
    assert!(rel(table.mean_force(&c), expect) < 1e-12);
}

fn mit() -> Case {
    tlp_surge::samples::mit_nrel_case()
}

#[test]
fn static_offset_is_the_root_of_the_tendon_force() {
    let p = mit().platform().clone();
    let paper = p.tendons(TendonModel::Paper).unwrap();
    let (k1, k3) = paper.cubic();
    for f in [1.0e5, 8.0e5, 3.0e6, -2.0e6] {
        let x = static_offset(&SurgeRestoring::Tendons(paper), f).unwrap();
        // Cardano: k3 x^3 + k1 x - f = 0 has one real root
        let (pp, qq) = (k1 / k3, -f / k3);
        let disc = (qq * qq / 4.0 + pp.powi(3) / 27.0).sqrt();
        let cardano = (-qq / 2.0 + disc).cbrt() + (-qq / 2.0 - disc).cbrt();
        assert!(rel(x, cardano) < 1e-11, "f {f}: {x} vs {cardano}");
    }
    for model in [TendonModel::Geometric, TendonModel::SetDown] {
        let t = p.tendons(model).unwrap();
        let x = static_offset(&SurgeRestoring::Tendons(t), 8.0e5).unwrap();
        assert!(rel(t.force(x), 8.0e5) < 1e-13, "{model}");
    }
}

#[test]
fn record_starts_at_static_offset_under_wind_and_current() {
    let case = mit();
    let sc = case.sea_case().unwrap();
    let mut env = sc.environment().clone();
    env.wind_thrust_n = 8.0e5;
    env.current_m_s = 0.5;
    let settings = sc.settings().clone();
    let mut sea = settings.sea_state().unwrap();
    sea.spectrum = Spectrum::new(SpectrumSpec {
        kind: SpectrumKind::Jonswap,
        hs_m: 0.001,
        tp_s: 10.0,
        gamma: Gamma::Dnv,
        renormalise: Renormalise::No,
    })
    .unwrap();
    sea.grid = Grid::new(600.0, 0.25).unwrap();
    let tendons = case.platform().tendons(TendonModel::SetDown).unwrap();
    let mut sim = SeaSimulator::new(
        case.platform(),
        SurgeRestoring::Tendons(tendons),
        env,
        sea,
        Transient::Seconds(0.0),
    )
    .unwrap();
    let rec = sim.simulate(&Phases::Seed(1)).unwrap();
    let sum = &rec.summary;
    let drag = 0.5 * 1025.0 * 0.6 * 18.0 * 47.89 * 0.25;
    assert!(rel(sum.mean_drag_n, drag) < 1e-6, "{}", sum.mean_drag_n);
    let x = static_offset(&SurgeRestoring::Tendons(tendons), 8.0e5 + sum.mean_drag_n).unwrap();
    assert!(rel(sum.static_offset_m, x) < 1e-14);
    // a 1 mm sea hardly moves it
    assert!(
        (sum.surge.mean - x).abs() < 1e-3,
        "{} vs {x}",
        sum.surge.mean
    );
    // outputs come from the set-down tables (ForceEvaluation::TabulatedSetDown)
    assert!((rec.tension_n[0] - tendons.tension_per_tendon(x)).abs() < 1e-6);
    assert!((rec.setdown[0] - tendons.setdown(x)).abs() < 1e-12);
}

/// The linear frequency-domain surge std: sqrt(Σ |H(ω_k)|² |F_k|² / 2).
#[test]
fn linear_surge_std_matches_frequency_domain() {
    let text = include_str!("../../../cases/mit-nrel-5mw-tlp.toml")
        .replace(
            "added_mass_kg = 0.0\n",
            "added_mass_kg = 0.0\ndamping_ratio = 0.05\n",
        )
        .replace("cd = 0.6 ", "cd = 0.0 ");
    let case = Case::from_toml_str(&text).unwrap();
    let sc = case.sea_case().unwrap();
    assert!(sc.environment().hydro.columns()[0].cd == 0.0);
    let p = case.platform();
    let k1 = p.linear_stiffness_n_m();
    let mut s = sc.settings().clone();
    s.duration_s = 10800.0;
    s.dt_s = 0.1;
    let sea = s.sea_state().unwrap();
    let mut sim = SeaSimulator::new(
        p,
        SurgeRestoring::Linear {
            stiffness_n_m: k1,
            pretension_n: p.pretension_n(),
        },
        sc.environment().clone(),
        sea,
        Transient::Seconds(3000.0),
    )
    .unwrap();
    let phases = Phases::Seed(11);
    let rec = sim.simulate(&phases).unwrap();
    let comps = sim.components(&phases).unwrap();
    let m = sim.mass_kg();
    // hull mass plus Ca rho (pi D^2 / 4) draft of the 18 m column, Ca = 1
    assert!(rel(m, 9_358_024.0 + 1025.0 * PI * 81.0 * 47.89) < 1e-14);
    let c = p.damping_n_s_m();
    // The force per unit wave amplitude, independently of the code's transfer function: the
    // Morison inertia on the vertical 18 m column (x = 0) of draft d in depth h with linear
    // wave kinematics, |F| = rho (1 + Ca) A w^2 (sinh kh - sinh k(h - d)) / (k sinh kh), k from
    // w^2 = g k tanh kh by bisection.
    let (rho, g, h_w, d_c, dia, ca) = (1025.0, 9.81, 200.0, 47.89, 18.0, 1.0);
    let wavenumber = |w: f64| {
        let (mut lo, mut hi) = (1e-12, 10.0 * w * w / g + 1.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if g * mid * (mid * h_w).tanh() < w * w {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let mut var = 0.0;
    for i in 0..comps.len() {
        let w = comps.omega(i);
        let k = wavenumber(w);
        let force = rho * (1.0 + ca) * PI * dia * dia / 4.0
            * w
            * w
            * ((k * h_w).sinh() - (k * (h_w - d_c)).sinh())
            / (k * (k * h_w).sinh());
        let f = force * comps.amplitudes()[i];
        let h = 1.0 / realfft::num_complex::Complex64::new(k1 - m * w * w, c * w);
        var += 0.5 * h.norm_sqr() * f * f;
    }
    let std = var.sqrt();
    let got = rec.summary.surge.std;
    eprintln!(
        "linear surge std {got} m, frequency domain {std} m, relative {:e}",
        rel(got, std)
    );
    // the issue asks 1e-3; measured 2e-8 (transient decayed, RK4 error (w dt)^4)
    assert!(rel(got, std) < 1e-6, "{got} vs {std}: {}", rel(got, std));
    assert!(rec.summary.surge.mean.abs() < 1e-3 * std);
}

/// The simulator's equation, with every wave force by direct summation at any t (for DOP853).
struct Direct {
    comps: Components,
    inertia: Vec<realfft::num_complex::Complex64>,
    vel: Vec<(f64, Vec<f64>)>,
    m: f64,
    c: f64,
    tendons: tlp_surge::model::Tendons,
}

impl EquationOfMotion for Direct {
    fn acceleration(&self, t: f64, x: f64, v: f64) -> f64 {
        let fi = self.comps.evaluate(t, &|i, _| self.inertia[i]);
        let mut drag = 0.0;
        for (w, h) in &self.vel {
            let u = self
                .comps
                .evaluate(t, &|i, _| realfft::num_complex::Complex64::new(h[i], 0.0));
            let r = u - v;
            drag += w * r * r.abs();
        }
        (fi + drag - self.c * v - self.tendons.force(x)) / self.m
    }
    fn is_velocity_independent(&self) -> bool {
        false
    }
}

fn rk4_surge(dt: f64, duration: f64) -> (Vec<f64>, Direct) {
    let case = mit();
    let sc = case.sea_case().unwrap();
    let mut sim = sc
        .simulator(TendonModel::SetDown, |s| {
            s.duration_s = duration;
            s.dt_s = dt;
            s.omega_max_rad_s = Some(2.5);
            s.transient = Transient::Seconds(0.0);
        })
        .unwrap();
    let phases = Phases::Seed(2);
    let rec = sim.simulate(&phases).unwrap();
    let comps = sim.components(&phases).unwrap();
    let hydro = &sim.environment().hydro;
    let col = hydro.columns()[0];
    let inertia = (0..comps.len())
        .map(|i| sim.inertia_transfer(comps.omega(i)).unwrap())
        .collect();
    let vel = hydro
        .drag_points(&col)
        .into_iter()
        .map(|(z, w)| {
            let h = (0..comps.len())
                .map(|i| {
                    let om = comps.omega(i);
                    om * hydro
                        .airy()
                        .velocity_factor(hydro.airy().wavenumber(om).unwrap(), z)
                })
                .collect();
            (w, h)
        })
        .collect();
    let direct = Direct {
        comps,
        inertia,
        vel,
        m: sim.mass_kg(),
        c: case.platform().damping_n_s_m(),
        tendons: case.platform().tendons(TendonModel::SetDown).unwrap(),
    };
    assert!(rec.summary.static_offset_m > 0.0); // mean drag pushes down-wave
    let mut x = rec.surge.clone();
    x.push(rec.summary.static_offset_m);
    (x, direct)
}

#[test]
fn rk4_matches_dop853_and_converges_at_fourth_order() {
    let duration = 200.0;
    let mut errors = Vec::new();
    for dt in [1.0, 0.5, 0.25, 0.1] {
        let (x, direct) = rk4_surge(dt, duration);
        let x0 = x[x.len() - 1];
        let grid = OutputGrid::new(duration - 1.0, 1.0).unwrap();
        let sol = integrate(
            &direct,
            State { x: x0, v: 0.0 },
            &grid,
            &IntegratorConfig {
                method: Method::Dop853,
                rtol: 1e-12,
                atol: 1e-12,
                ..Default::default()
            },
        )
        .unwrap();
        let r = &sol.trajectory.x;
        let every = (1.0 / dt).round() as usize;
        let e = (0..r.len())
            .map(|i| (x[i * every] - r[i]).abs())
            .fold(0.0, f64::max);
        let motion = r.iter().fold(0.0f64, |a, y| a.max((y - x0).abs()));
        eprintln!("rk4 vs dop853 at dt = {dt} s: max |dx| = {e:e} m of motion {motion} m");
        errors.push(e);
    }
    // fourth order, a little less where r|r| (only once differentiable) limits it
    let slopes: Vec<f64> = (0..3)
        .map(|i| {
            let dts = [1.0f64, 0.5, 0.25, 0.1];
            (errors[i] / errors[i + 1]).ln() / (dts[i] / dts[i + 1]).ln()
        })
        .collect();
    assert!(
        slopes.iter().all(|s| (3.3..4.5).contains(s)),
        "{errors:?} {slopes:?}"
    );
    // the documented accuracy at dt = 0.1 s: about 1e-6 m
    assert!(errors[3] < 1e-6, "{errors:?}");
}

#[test]
fn set_down_tables_match_exact_model() {
    let p = mit().platform().clone();
    let t = p.tendons(TendonModel::SetDown).unwrap();
    let l0 = p.tendon_length_m();
    let (k1, _) = t.cubic();
    let table = tabulated_state(&t, l0);
    let (mut wf, mut ws, mut wt) = (0.0f64, 0.0f64, 0.0f64);
    let mut state: u64 = 12345;
    for _ in 0..20_000 {
        // xorshift: offsets uniform on [-0.55 l0, 0.55 l0] (some outside the table)
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let x = ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 1.1 * l0;
        let exact = t.at(x);
        let (f, s, tn) = table(x);
        wf = wf.max((f - exact.force_n).abs() / exact.force_n.abs().max(k1));
        ws = ws.max((s - exact.setdown_m).abs());
        wt = wt.max((tn - exact.tension_n).abs());
    }
    eprintln!("set-down tables: force {wf:e} (relative), set-down {ws:e} m, tension {wt:e} N");
    assert!(wf < 1e-13, "{wf}");
    assert!(ws < 1e-12, "{ws} m");
    assert!(wt < 1e-6, "{wt} N");
}

#[test]
fn tabulated_and_exact_records_agree() {
    let sc = mit().sea_case().unwrap();
    let edit = |s: &mut SeaSettings| {
        s.duration_s = 300.0;
        s.dt_s = 0.25;
        s.transient = Transient::Seconds(60.0);
    };
    let a = sc
        .simulator(TendonModel::SetDown, edit)
        .unwrap()
        .simulate(&Phases::Seed(8))
        .unwrap();
    let b = sc
        .simulator(TendonModel::SetDown, edit)
        .unwrap()
        .with_force_evaluation(ForceEvaluation::Exact)
        .simulate(&Phases::Seed(8))
        .unwrap();
    let diff = |p: &[f64], q: &[f64]| {
        p.iter()
            .zip(q)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    assert!(diff(&a.surge, &b.surge) < 1e-12);
    assert!(diff(&a.setdown, &b.setdown) < 1e-12);
    assert!(diff(&a.tension_n, &b.tension_n) < 1e-6);
}

#[test]
fn a_tabulated_spectrum_gives_the_spectrums_components_and_phases() {
    // One synthesiser, one seeding scheme: the JONSWAP density tabulated at the grid's own
    // frequencies k dω (where linear interpolation reproduces it) gives the components of the
    // spectrum itself, the phases drawn from the same stream for the same seed.
    let s = jonswap(6.0, 10.0, 3.3);
    let grid = Grid::new(3600.0, 0.5).unwrap();
    let dw = grid.d_omega();
    let c = Components::new(&s, &grid, 3.0, Amplitudes::Deterministic, &Phases::Seed(5)).unwrap();
    let omega: Vec<f64> = (0..=c.len()).map(|k| k as f64 * dw).collect();
    let density: Vec<f64> = omega.iter().map(|&w| s.density(w)).collect();
    let t = Components::from_table(
        &omega,
        &density,
        &grid,
        Amplitudes::Deterministic,
        &Phases::Seed(5),
    )
    .unwrap();
    assert_eq!(t.len(), c.len());
    assert_eq!(t.phases(), c.phases());
    for (a, b) in t.amplitudes().iter().zip(c.amplitudes()) {
        assert!((a - b).abs() <= 1e-14 * b.max(1e-300), "{a} vs {b}");
    }
    // Halfway between the nodes the table is the chord: the density of a triangle.
    let t = Components::from_table(
        &[0.0, 1.0, 2.0],
        &[0.0, 1.0, 0.0],
        &grid,
        Amplitudes::Deterministic,
        &Phases::Seed(1),
    )
    .unwrap();
    for (i, &d) in t.density().iter().enumerate() {
        let w = t.omega(i);
        assert!(
            (d - (1.0 - (w - 1.0).abs()).max(0.0)).abs() < 1e-12,
            "{w}: {d}"
        );
    }
    // Refused tables name what is wrong.
    let e = Components::from_table(
        &[0.0, 1.0],
        &[0.0],
        &grid,
        Amplitudes::Deterministic,
        &Phases::Seed(1),
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("omega has 2 entries and density 1"),
        "{e}"
    );
    let e = Components::from_table(
        &[1.0, 0.5],
        &[0.0, 1.0],
        &grid,
        Amplitudes::Deterministic,
        &Phases::Seed(1),
    )
    .unwrap_err();
    assert!(e.to_string().contains("invalid omega = 0.5"), "{e}");
}
