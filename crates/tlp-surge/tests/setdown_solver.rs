//! The set-down solve of `model/tendon.rs`: accuracy against independent solutions, and its cost
//! in residual evaluations.
//!
//! Oracles: the vertical balance solved at 50 digits with mpmath (constants below, script in the
//! comment), a bisection written here that runs until its bracket ends are adjacent floats, the
//! quartic expansion of the set-down against the solved set-down (its error must fall as x⁶),
//! and exact counts of the residual evaluations over an RK4 trajectory.

// The mpmath constants keep 20 digits.
#![allow(clippy::excessive_precision)]

use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use tlp_surge::case::Case;
use tlp_surge::eom::State;
use tlp_surge::eom::{RestoringForce, SurgeEquation};
use tlp_surge::model::{Platform, PlatformSpec, TendonModel, Tendons};
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

fn mit() -> Platform {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml");
    Case::from_path(path).unwrap().platform().clone()
}

/// A soft toy platform: EA only 5 T0 and the waterplane as stiff as the tendons' axial
/// stiffness, so every term of the vertical balance matters and offsets reach 0.6 l0.
fn soft() -> Platform {
    Platform::new(PlatformSpec {
        tendons: 2,
        pretension_n: 100.0,
        tendon_length_m: 10.0,
        ea_n: Some(500.0),
        hull_mass_kg: 1000.0,
        waterplane_area_m2: Some(100.0 / (1025.0 * 9.81)),
        ..Default::default()
    })
    .unwrap()
}

/// n, T0, l0, EA, Kw of a platform.
fn params(p: &Platform) -> (f64, f64, f64, f64, f64) {
    (
        f64::from(p.tendon_count()),
        p.pretension_n(),
        p.tendon_length_m(),
        p.ea_n(),
        p.waterplane_stiffness_n_m().unwrap(),
    )
}

/// The vertical balance written from the module doc's definition,
/// G(s) = Kw s + n T0 − n T h / L with T = T0 + EA (L − l0) / l0, rearranged as
/// Kw s + n [T0 (L − h) − (T − T0) h] / L with L − h = x² / (L + h) and
/// L − l0 = (x² − s (l0 + h)) / (L + l0), so that no term cancels at small offsets.
fn balance(p: (f64, f64, f64, f64, f64), x: f64, s: f64) -> f64 {
    let (n, t0, l0, ea, kw) = p;
    let h = l0 - s;
    let l = x.hypot(h);
    let stretch = (x * x - s * (l0 + h)) / (l + l0);
    kw * s + n * (t0 * x * x / (l + h) - ea * stretch / l0 * h) / l
}

/// Bisection on [0, l0) until the bracket ends are adjacent floats (G is increasing in s).
fn bisect(p: (f64, f64, f64, f64, f64), x: f64) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, p.2 * (1.0 - 1e-12));
    assert!(balance(p, x, lo) < 0.0 && balance(p, x, hi) > 0.0);
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if balance(p, x, mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    if balance(p, x, lo).abs() <= balance(p, x, hi).abs() {
        lo
    } else {
        hi
    }
}

fn ulps(a: f64, b: f64) -> f64 {
    (a - b).abs() / (f64::EPSILON * b.abs())
}

/// mpmath, 50 digits, on the exact binary values of the case's f64 inputs (n = 8,
/// T0 = 3833338, l0 = 152.11, EA = 1.5e9, Kw = 1025.0 * 9.81 * 254.469 rounded as f64 does):
/// `findroot` of Kw s + n T0 − n T h / L from a x², then F = n T x / L, at x = 0.6 l0 k / 40,
/// k = 1..=40. Columns: x [m], s [m], F [N].
#[rustfmt::skip]
const MIT_MPMATH: [(f64, f64, f64); 40] = [
    (2.28165, 0.016533229924323203548, 460685.1989529006185),
    (4.5633, 0.066142570542954003731, 925480.81825352579193),
    (6.84495, 0.14885699993194782787, 1398510.2311644545751),
    (9.1266, 0.26472490015408435019, 1883922.8092623872183),
    (11.40825, 0.41381418565088874314, 2385907.1539627997219),
    (13.6899, 0.59621248397137057749, 2908704.6101462045006),
    (15.971550000000002, 0.81202736982658127891, 3456623.1614209956689),
    (18.2532, 1.061386653754868306, 4034051.811408853399),
    (20.53485, 1.3444387269884796959, 4645475.5616765185539),
    (22.8165, 1.6613529644302129764, 5295491.1046852104462),
    (25.09815, 2.0123201879815315274, 5988823.3595409058688),
    (27.3798, 2.3975531928133425728, 6730342.989595819842),
    (29.661450000000002, 2.8172873395398945814, 7525085.0543062016517),
    (31.943100000000005, 3.2717812156474906849, 8378268.9634748261197),
    (34.22475, 3.7613173699453262528, 9295319.9204357479638),
    (36.5064, 4.2862031242481192971, 10281892.062278483438),
    (38.788050000000005, 4.8467714669715005579, 11343893.530342703078),
    (41.0697, 5.4433820338233713624, 12487513.733521711668),
    (43.351350000000004, 6.076422181309099979, 13719253.101085945358),
    (45.633, 6.7463081593362960388, 15045955.661605667111),
    (47.91465, 7.4534863898062933033, 16474844.831110413916),
    (50.1963, 8.1984348587123903815, 18013562.848065387192),
    (52.47795, 8.9816646299266497221, 19670214.356511450068),
    (54.7596, 9.8037214895411831598, 21453414.713539917319),
    (57.041250000000005, 10.665187730326910236, 23372343.685254272957),
    (59.322900000000004, 11.566684086567858807, 25436805.2990508104),
    (61.60455, 12.508871830200530188, 27657294.742518790566),
    (63.88620000000001, 13.492455039804147387, 30045073.344281246638),
    (66.16785, 14.518183054504779836, 32612252.84426753554),
    (68.4495, 15.586853125212283774, 35371890.365856747795),
    (70.73115, 16.699313275717683503, 38338095.746967465768),
    (73.0128, 17.856465385922162405, 41526153.180001351685),
    (75.29445000000001, 19.059268508683763289, 44952659.462068425267),
    (77.57610000000001, 20.308742430231852816, 48635681.580110407287),
    (79.85775000000001, 21.605971481507269969, 52594936.86647882785),
    (82.1394, 22.95210860372036329, 56851999.579184595915),
    (84.42105000000001, 24.3483796653107621, 61430538.512249143607),
    (86.70270000000001, 25.796088018560673777, 66356591.156257770968),
    (88.98435, 27.296619271291914976, 71658881.045834943026),
    (91.266, 28.851446230900460808, 77369186.297223770224),
];

#[test]
fn setdown_and_force_match_a_50_digit_solution() {
    let t = mit().tendons(TendonModel::SetDown).unwrap();
    for (x, s_ref, f_ref) in MIT_MPMATH {
        let st = t.at(x);
        // Measured: at most 0.94 ulp in s and 1.64 ulps in F over the 40 offsets.
        assert!(
            ulps(st.setdown_m, s_ref) <= 1.0,
            "x = {x}: s = {} vs {s_ref}",
            st.setdown_m
        );
        assert!(
            ulps(st.force_n, f_ref) <= 2.0,
            "x = {x}: F = {} vs {f_ref} ({} ulps)",
            st.force_n,
            ulps(st.force_n, f_ref)
        );
        assert_eq!(
            t.force(x).to_bits(),
            st.force_n.to_bits(),
            "force() is at().force_n"
        );
        assert_eq!(t.force(-x).to_bits(), (-t.force(x)).to_bits());
    }
}

/// The set-down to 3 ulps of the bisection (whose bracket ends are adjacent floats) over
/// 0 < x <= 0.6 l0 on two platforms. (The force is checked against mpmath above: recomputing it
/// here from a rounded s would not be an oracle, since F is ill-conditioned in s at large
/// offsets: dF/F = (EA / (l0 T)) ds, one ulp of s = 29 m moves F by 14 ulps.)
#[test]
fn setdown_matches_a_full_precision_bisection() {
    for (name, p, span) in [("mit", mit(), 0.6), ("soft", soft(), 0.6)] {
        let t = p.tendons(TendonModel::SetDown).unwrap();
        let pp = params(&p);
        for k in 1..=300 {
            let x = span * pp.2 * f64::from(k) / 300.0;
            let s_ref = bisect(pp, x);
            let s = t.setdown(x);
            // Measured: at most 1.6 ulps (mit), 2.7 (soft).
            assert!(
                (s - s_ref).abs() <= 3.0 * f64::EPSILON * s_ref.abs(),
                "{name} x = {x}: s = {s} vs {s_ref}"
            );
        }
    }
}

#[test]
fn quartic_expansion_error_falls_as_x_to_the_sixth() {
    let t = mit().tendons(TendonModel::SetDown).unwrap();
    let (a, b) = (t.setdown_coefficient(), t.setdown_quartic_coefficient());
    let xs = [2.0, 4.0, 8.0, 16.0];
    let errs: Vec<f64> = xs
        .iter()
        .map(|&x| (t.setdown(x) - x * x * (a + b * x * x)).abs())
        .collect();
    let slope = (errs[3] / errs[0]).ln() / (xs[3] / xs[0]).ln();
    assert!((slope - 6.0).abs() < 0.1, "slope {slope}, {errs:?}");
    // Without the quartic term the error falls only as x⁴.
    let errs2: Vec<f64> = xs
        .iter()
        .map(|&x| (t.setdown(x) - a * x * x).abs())
        .collect();
    let slope2 = (errs2[3] / errs2[0]).ln() / (xs[3] / xs[0]).ln();
    assert!((slope2 - 4.0).abs() < 0.05, "slope {slope2}");
}

/// Counts the residual evaluations of every restoring-force call.
struct Counting {
    tendons: Tendons,
    mass: f64,
    calls: AtomicU64,
    evals: AtomicU64,
    max: AtomicU64,
}

impl RestoringForce for Counting {
    fn restoring(&self, x: f64) -> f64 {
        let e = u64::from(self.tendons.setdown_solution(x).residual_evaluations);
        self.calls.fetch_add(1, Ordering::Relaxed);
        self.evals.fetch_add(e, Ordering::Relaxed);
        self.max.fetch_max(e, Ordering::Relaxed);
        self.tendons.force(x) / self.mass
    }
    fn tangent(&self, x: f64) -> f64 {
        self.tendons.stiffness(x) / self.mass
    }
    fn potential(&self, x: f64) -> f64 {
        self.tendons.potential(x) / self.mass
    }
}

/// Residual evaluations per call (mean, max) over an RK4 free run from amplitude `a` [m].
fn count_over_trajectory(p: &Platform, a: f64) -> (f64, u64, u64) {
    let g = Counting {
        tendons: p.tendons(TendonModel::SetDown).unwrap(),
        mass: p.mass_kg(),
        calls: AtomicU64::new(0),
        evals: AtomicU64::new(0),
        max: AtomicU64::new(0),
    };
    let eom = SurgeEquation::new(g, 0.0, 0.0, 0.0).unwrap();
    let period = p.natural_period_s();
    let grid = OutputGrid::new(5.0 * period, period / 50.0).unwrap();
    let config = IntegratorConfig {
        method: Method::Rk4,
        dt: period / 200.0,
        ..Default::default()
    };
    integrate(&eom, State::new(a, 0.0).unwrap(), &grid, &config).unwrap();
    let g = eom.restoring();
    let calls = g.calls.load(Ordering::Relaxed);
    let evals = g.evals.load(Ordering::Relaxed);
    (
        evals as f64 / calls as f64,
        g.max.load(Ordering::Relaxed),
        calls,
    )
}

#[test]
fn two_residual_evaluations_per_call_over_a_trajectory() {
    // MIT/NREL at 10 m (the case: 13.8 evaluations per call on average, 78 at most
    // before): two per call, one near x = 0 where the quartic guess is already converged
    // (|x| below about 2 m, a tenth of the time of a 10 m oscillation).
    let (mean, max, calls) = count_over_trajectory(&mit(), 10.0);
    eprintln!("10 m: mean {mean}, max {max}, calls {calls}");
    assert_eq!(max, 2);
    assert!(calls > 4000);
    // Measured 1.8990 (7598 evaluations in 4001 calls).
    assert!((1.89..=1.91).contains(&mean), "mean {mean}");
    // At 30 m (0.2 l0) still two at most.
    let (mean, max, _) = count_over_trajectory(&mit(), 30.0);
    eprintln!("30 m: mean {mean}, max {max}");
    assert_eq!(max, 2);
    // Measured 1.9660.
    assert!((1.96..=1.97).contains(&mean), "mean {mean}");
}

#[test]
fn evaluation_counts_per_offset_are_exact() {
    let t = mit().tendons(TendonModel::SetDown).unwrap();
    assert_eq!(t.setdown_solution(0.0).residual_evaluations, 0);
    // The quartic guess is within 1e-9 relative: the first Newton step is the converged one.
    for x in [1e-6, 1e-3, 0.1, 1.0] {
        assert_eq!(t.setdown_solution(x).residual_evaluations, 1, "x = {x}");
    }
    for x in [5.0, 10.0, 15.0, 20.0, 30.0] {
        assert_eq!(t.setdown_solution(x).residual_evaluations, 2, "x = {x}");
    }
    // Far offsets (a third and two thirds of l0) still converge by Newton alone.
    for x in [50.0, 100.0] {
        assert_eq!(t.setdown_solution(x).residual_evaluations, 3, "x = {x}");
    }
    // Non-finite offsets: NaN, no evaluations, no panic.
    let s = t.setdown_solution(f64::NAN);
    assert!(s.setdown_m.is_nan());
    assert_eq!(s.residual_evaluations, 0);
    assert!(t.force(f64::INFINITY).is_nan());
}

#[test]
fn constant_heave_models_report_no_solve() {
    let p = mit();
    for m in [TendonModel::Paper, TendonModel::Geometric] {
        let s = p.tendons(m).unwrap().setdown_solution(10.0);
        assert_eq!(s.residual_evaluations, 0);
        assert_eq!(s.setdown_m.to_bits(), 0.0_f64.to_bits());
        assert_eq!(
            p.tendons(m)
                .unwrap()
                .setdown_quartic_coefficient()
                .to_bits(),
            0
        );
    }
}
/// Offsets far beyond any real platform's (up to 1000 l0) still solve to the bisection's answer;
/// at 1.5 l0 on MIT/NREL plain Newton leaves the admissible range and the bracketed fallback
/// takes over (32 evaluations).
#[test]
fn extreme_offsets_solve_including_the_bracketed_fallback() {
    let mut fallback_seen = false;
    for (name, p) in [("mit", mit()), ("soft", soft())] {
        let t = p.tendons(TendonModel::SetDown).unwrap();
        let pp = params(&p);
        for f in [0.8, 1.0, 1.5, 2.0, 5.0, 20.0, 1e3] {
            let x = f * pp.2;
            let sol = t.setdown_solution(x);
            let s_ref = bisect(pp, x);
            assert!(
                (sol.setdown_m - s_ref).abs() <= 4.0 * f64::EPSILON * s_ref,
                "{name} x = {f} l0: s = {} vs {s_ref}",
                sol.setdown_m
            );
            assert!(sol.residual_evaluations <= 40, "{name} x = {f} l0: {sol:?}");
            fallback_seen |= sol.residual_evaluations > 8;
        }
    }
    assert!(fallback_seen, "no offset exercised the bracketed fallback");
}
