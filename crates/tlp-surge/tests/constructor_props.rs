//! Property tests of the validated constructors of the frequency-response, sea and fatigue
//! modules: any finite input in range constructs (and the getters give it back); any input out
//! of range or non-finite returns the error naming the field, with the value; nothing panics.
//! Fixed seeds; failures are kept in `proptest-regressions/` beside this file.
#![allow(missing_docs)]

use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, RngSeed};
use tlp_surge::eom::Cubic;
use tlp_surge::error::InvalidParameter;
use tlp_surge::fatigue::miner::{annual_damage, SECONDS_PER_YEAR};
use tlp_surge::fatigue::sn::SnCurve;
use tlp_surge::fatigue::spectral::StressPsd;
use tlp_surge::fatigue::study::Scatter;
use tlp_surge::fatigue::FatigueError;
use tlp_surge::response::sweep::SweepConfig;
use tlp_surge::response::{Basis, FrcConfig, Harmonics, Oscillator, Parity, ResponseError};
use tlp_surge::sea::{Airy, Grid, SeaError};

/// Any f64 a caller could pass: ordinary values of both signs and every magnitude, zeros,
/// infinities, NaN, subnormals.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -1e3f64..1e3,
        2 => any::<f64>(),
        1 => prop::sample::select(vec![
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -f64::MAX,
            1.0,
            -1.0,
        ]),
    ]
}

/// The same value (NaN equals NaN).
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// The invalid parameter inside a response, sea or fatigue error.
fn invalid_of_response(e: &ResponseError) -> &InvalidParameter {
    match e {
        ResponseError::Invalid(i) => i,
        other => panic!("not an invalid parameter: {other}"),
    }
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 512,
        rng_seed: RngSeed::Fixed(2014),
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn oscillator_accepts_its_range_and_names_the_field_otherwise(
        wn2 in any_f64(), eps in -1e3f64..1e3, damping in any_f64(), force in any_f64(),
    ) {
        let r = Oscillator::new(Cubic::new(wn2, eps), damping, force);
        let damping_ok = damping.is_finite() && damping >= 0.0;
        let force_ok = force.is_finite();
        let wn2_ok = wn2.is_finite() && wn2 > 0.0;
        match r {
            Ok(o) => {
                prop_assert!(damping_ok && force_ok && wn2_ok);
                prop_assert!(same(o.damping(), damping) && same(o.force(), force));
                prop_assert!(same(o.wn(), wn2.sqrt()));
            }
            Err(e) => {
                prop_assert!(e.is_usage() && tlp_surge::Error::from(e.clone()).is_usage());
                let i = invalid_of_response(&e);
                // the first invalid field, in the documented order
                let (name, value) = if !damping_ok {
                    ("damping", damping)
                } else if !force_ok {
                    ("force", force)
                } else {
                    prop_assert!(!wn2_ok);
                    ("wn^2", wn2)
                };
                prop_assert_eq!(i.name, name);
                // (g'(0) of a zero of either sign is +0: the tangent adds 0)
                prop_assert!(same(i.value + 0.0, value + 0.0), "{} vs {}", i.value, value);
                let prefix = format!("invalid {name} = ");
                prop_assert!(e.to_string().starts_with(&prefix), "{}", e);
            }
        }
    }

    #[test]
    fn bases_accept_1_to_99_and_odd_h_for_odd_parity(h in 0usize..200) {
        match Basis::odd(h) {
            Ok(b) => {
                prop_assert!(h % 2 == 1 && h <= 99);
                prop_assert_eq!(b.len(), h + 1);
                prop_assert_eq!(b.harmonics().len(), h.div_ceil(2));
                prop_assert_eq!(b.parity(), Parity::Odd);
            }
            Err(e) => {
                prop_assert!(h == 0 || h % 2 == 0 || h > 99);
                prop_assert_eq!(invalid_of_response(&e).name, "harmonics");
                prop_assert!(same(invalid_of_response(&e).value, h as f64));
            }
        }
        match Basis::all(h) {
            Ok(b) => {
                prop_assert!((1..=99).contains(&h));
                prop_assert_eq!(b.len(), 2 * h + 1);
                prop_assert_eq!(b.max_harmonic(), h);
            }
            Err(e) => {
                prop_assert!(h == 0 || h > 99);
                let prefix = format!("invalid harmonics = {}:", h);
                prop_assert!(e.to_string().starts_with(&prefix));
            }
        }
    }

    #[test]
    fn frc_config_accepts_its_range_and_names_the_field_otherwise(
        w0 in any_f64(), w1 in any_f64(), tol in any_f64(), h in 0usize..120,
        auto in any::<bool>(), all in any::<bool>(),
    ) {
        let mut c = FrcConfig::new(w0, w1);
        c.parity = if all { Parity::All } else { Parity::Odd };
        c.harmonics = if auto { Harmonics::Auto { tol, max: h } } else { Harmonics::Fixed(h) };
        let from_ok = w0.is_finite() && w0 > 0.0;
        let to_ok = w1.is_finite() && w1 > w0;
        let tol_ok = !auto || (tol.is_finite() && tol > 0.0);
        let h_ok = (1..=99).contains(&h) && (all || h % 2 == 1);
        match c.validate() {
            Ok(()) => prop_assert!(from_ok && to_ok && tol_ok && h_ok),
            Err(e) => {
                let i = invalid_of_response(&e);
                let (name, value) = if !from_ok {
                    ("from", w0)
                } else if !to_ok {
                    ("to", w1)
                } else if !tol_ok {
                    ("tol", tol)
                } else {
                    prop_assert!(!h_ok);
                    ("harmonics", h as f64)
                };
                prop_assert_eq!(i.name, name);
                prop_assert!(same(i.value, value));
                prop_assert!(tlp_surge::Error::from(e).is_usage());
            }
        }
    }

    #[test]
    fn sweep_config_accepts_its_range_and_names_the_field_otherwise(
        points in 0usize..2_000_000, refine_step in any_f64(), refine_width in any_f64(),
        steady_tol in any_f64(), max_periods in 0usize..2_000_000_000, rtol in any_f64(),
    ) {
        let c = SweepConfig { points, refine_step, refine_width, steady_tol, max_periods, rtol };
        let checks = [
            ("points", (1..=1_000_000).contains(&points), points as f64),
            ("refine_step", refine_step.is_finite() && refine_step > 0.0, refine_step),
            ("refine_width", refine_width.is_finite() && refine_width >= 0.0, refine_width),
            ("steady_tol", steady_tol.is_finite() && steady_tol > 0.0, steady_tol),
            ("max_periods", (1..=1_000_000_000).contains(&max_periods), max_periods as f64),
            ("rtol", rtol.is_finite() && (1e-14..1.0).contains(&rtol), rtol),
        ];
        match (c.validate(), checks.iter().find(|c| !c.1)) {
            (Ok(()), None) => {}
            (Err(e), Some(&(name, _, value))) => {
                let i = invalid_of_response(&e);
                prop_assert_eq!(i.name, name);
                prop_assert!(same(i.value, value));
            }
            (r, first) => prop_assert!(false, "{:?} but first invalid {:?}", r, first),
        }
    }

    #[test]
    fn airy_accepts_positive_depth_and_gravity(depth in any_f64(), g in any_f64()) {
        // the order of the checks: both positive and finite, then depth <= 1e5 m, then
        // gravity in [0.01, 100] m/s²
        let depth_pos = depth.is_finite() && depth > 0.0;
        let g_pos = g.is_finite() && g > 0.0;
        let depth_ok = depth_pos && depth <= 1e5;
        let g_ok = g_pos && (0.01..=100.0).contains(&g);
        match Airy::new(depth, g) {
            Ok(a) => {
                prop_assert!(depth_ok && g_ok);
                prop_assert!(same(a.depth(), depth) && same(a.gravity(), g));
            }
            Err(SeaError::Invalid(i)) => {
                let depth_first = !depth_pos || (g_pos && !depth_ok);
                let (name, value) = if depth_first { ("water_depth_m", depth) } else { ("gravity_m_s2", g) };
                prop_assert_eq!(i.name, name);
                prop_assert!(same(i.value, value));
            }
            Err(e) => prop_assert!(false, "{}", e),
        }
    }

    #[test]
    fn sea_grid_accepts_integer_sample_counts(duration in 1e-3f64..1e5, n in 2usize..100_000) {
        let dt = duration / n as f64;
        let g = Grid::new(duration, dt).unwrap();
        prop_assert_eq!(g.len(), n);
        prop_assert!((g.dt() - dt).abs() <= 1e-12 * dt);
        prop_assert!(same(g.duration(), duration));
    }

    #[test]
    fn sea_grid_names_the_field_of_bad_input(duration in any_f64(), dt in any_f64()) {
        let duration_ok = duration.is_finite() && duration > 0.0;
        let dt_ok = dt.is_finite() && dt > 0.0;
        match Grid::new(duration, dt) {
            Ok(g) => {
                prop_assert!(duration_ok && dt_ok);
                prop_assert!((2..=tlp_surge::sea::synthesis::MAX_SAMPLES).contains(&g.len()));
            }
            Err(SeaError::Invalid(i)) => {
                if !duration_ok {
                    prop_assert_eq!(i.name, "duration");
                    prop_assert!(same(i.value, duration));
                } else {
                    prop_assert_eq!(i.name, "dt");
                    prop_assert!(same(i.value, dt));
                }
            }
            Err(e) => prop_assert!(false, "{}", e),
        }
    }

    #[test]
    fn stress_psd_accepts_valid_tables_and_names_the_bad_row(
        steps in prop::collection::vec(1e-3f64..1.0, 2..40),
        levels in prop::collection::vec(0.0f64..100.0, 40),
        bad_row in 0usize..40, bad in prop::sample::select(vec![f64::NAN, f64::INFINITY, -1.0]),
        in_omega in any::<bool>(),
    ) {
        let omega: Vec<f64> = steps.iter().scan(0.0, |w, d| { *w += d; Some(*w) }).collect();
        let mut s: Vec<f64> = levels[..omega.len()].to_vec();
        s[0] = s[0].max(1.0); // a non-zero variance
        prop_assert!(StressPsd::new(omega.clone(), s.clone()).is_ok());
        let row = bad_row % omega.len();
        let (mut o, mut v) = (omega, s);
        if in_omega { o[row] = bad } else { v[row] = bad }
        match StressPsd::new(o, v) {
            Err(FatigueError::Psd { reason }) => {
                // a bad value names its row; a value that only breaks the ordering names the
                // row after it
                prop_assert!(
                    reason.contains(&format!("row {}", row + 1))
                        || reason.contains(&format!("row {}", row + 2)),
                    "{}", reason
                );
            }
            other => prop_assert!(false, "{:?}", other),
        }
    }

    #[test]
    fn scatter_single_accepts_positive_hs_and_tp(hs in any_f64(), tp in any_f64()) {
        let ok = hs.is_finite() && hs > 0.0 && tp.is_finite() && tp > 0.0;
        match Scatter::single(hs, tp) {
            Ok(_) => prop_assert!(ok),
            Err(FatigueError::Scatter { reason }) => {
                prop_assert!(!ok);
                let needle = if !(hs.is_finite() && hs > 0.0) { "hs = " } else { "tp = " };
                prop_assert!(reason.contains(needle), "{}", reason);
            }
            Err(e) => prop_assert!(false, "{}", e),
        }
    }

    #[test]
    fn sn_curve_factors_and_annual_damage_accept_their_range(
        scf in any_f64(), thickness in any_f64(), damage in any_f64(), duration in any_f64(),
    ) {
        let curve = SnCurve::parse("DNV-RP-C203:2016:D:air").unwrap();
        match curve.clone().with_scf(scf) {
            Ok(_) => prop_assert!(scf.is_finite() && scf >= 1.0),
            Err(FatigueError::Invalid(i)) => {
                prop_assert_eq!(i.name, "scf");
                prop_assert!(same(i.value, scf));
            }
            Err(e) => prop_assert!(false, "{}", e),
        }
        match curve.with_thickness(thickness) {
            Ok(_) => prop_assert!(thickness.is_finite() && thickness > 0.0),
            Err(FatigueError::Invalid(i)) => {
                prop_assert_eq!(i.name, "thickness_mm");
                prop_assert!(same(i.value, thickness));
            }
            Err(e) => prop_assert!(false, "{}", e),
        }
        let duration_ok = duration.is_finite() && duration > 0.0;
        let damage_ok = damage.is_finite() && damage >= 0.0;
        match annual_damage(damage, duration) {
            Ok(d) => {
                prop_assert!(duration_ok && damage_ok);
                let expect = damage * SECONDS_PER_YEAR / duration;
                prop_assert!(same(d, expect));
            }
            Err(FatigueError::Invalid(i)) => {
                let (name, value) = if !duration_ok { ("duration", duration) } else { ("damage", damage) };
                prop_assert_eq!(i.name, name);
                prop_assert!(same(i.value, value));
            }
            Err(e) => prop_assert!(false, "{}", e),
        }
    }
}
