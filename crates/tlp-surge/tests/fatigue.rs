//! Fatigue: rainflow against ASTM E1049's example and the `rainflow` PyPI package, S-N curves
//! against their closed forms and the printed tables, Miner, the incomplete gamma function,
//! spectral damage against quadrature of the densities and against time-domain rainflow on
//! synthesised Gaussian records.
//!
//! Counts, ranges and means of rainflow cycles are exact sums and differences of samples, so
//! they are compared exactly.
#![allow(clippy::float_cmp)]

use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use serde_json::Value;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use tlp_surge::fatigue::miner::{self, annual_damage, design_check, MinerSum, SECONDS_PER_YEAR};
use tlp_surge::fatigue::rainflow::{
    count_into, rainflow, Cycle, CycleSummary, Histogram, RainflowCounter, RainflowError, Residue,
};
use tlp_surge::fatigue::sn::{Environment, Knee, SnCurve, DNV_2016};
use tlp_surge::fatigue::spectral::GaussianRecords;
use tlp_surge::fatigue::spectral::{rayleigh_sum_pdf, StressPsd};
use tlp_surge::fatigue::FatigueError;
use tlp_surge::sea::task_seed;
use tlp_surge::special::gamma::{erf, gamma, gamma_p, gamma_q, ln_gamma, normal_cdf};

const ASTM: [f64; 9] = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];

/// Σ count per range (ranges compared exactly: they are exact in these tests).
fn by_range(cycles: &[Cycle]) -> Vec<(f64, f64)> {
    let mut m: BTreeMap<u64, f64> = BTreeMap::new();
    for c in cycles {
        *m.entry(c.range.to_bits()).or_default() += c.count;
    }
    let mut v: Vec<(f64, f64)> = m.into_iter().map(|(k, c)| (f64::from_bits(k), c)).collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

/// Σ count per exact (range, mean).
fn by_range_mean(cycles: &[Cycle]) -> BTreeMap<(u64, u64), f64> {
    let mut m = BTreeMap::new();
    for c in cycles {
        *m.entry((c.range.to_bits(), c.mean.to_bits())).or_default() += c.count;
    }
    m.retain(|_, v| *v != 0.0);
    m
}

// ---------------------------------------------------------------- rainflow

#[test]
fn astm_e1049_example_exactly() {
    // ASTM E1049-85 (2017) 5.4.4, the worked rainflow example: range (count).
    let c = rainflow(&ASTM, Residue::Half).unwrap();
    assert_eq!(
        by_range(&c),
        vec![(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)]
    );
    // The standard's extraction order and means: half (-2, 1), half (1, -3), full (-1, 3),
    // half (-3, 5), then the residue 5, -4, 4, -2 as three half cycles.
    let pairs: Vec<(f64, f64, f64)> = c.iter().map(|c| (c.range, c.mean, c.count)).collect();
    assert_eq!(
        pairs,
        vec![
            (3.0, -0.5, 0.5),
            (4.0, -1.0, 0.5),
            (4.0, 1.0, 1.0),
            (8.0, 1.0, 0.5),
            (9.0, 0.5, 0.5),
            (8.0, 0.0, 0.5),
            (6.0, 1.0, 0.5),
        ]
    );
    let s = CycleSummary::of(&c);
    assert_eq!((s.full_cycles, s.half_cycles), (1, 6));
    assert_eq!(s.total_cycles, 4.0);
    assert_eq!(s.max_range, 9.0);
    assert_eq!(s.range_count_sum, 1.5 + 2.0 + 4.0 + 4.0 + 4.5 + 4.0 + 3.0);
}

fn bits_array(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| f64::from_bits(x.as_u64().unwrap()))
        .collect()
}

#[test]
fn equals_the_rainflow_pypi_package_exactly() {
    // Fixture written by bench/fatigue/rainflow_fixture.py with rainflow 3.2.0.
    let text = include_str!("data/rainflow_pypi.json");
    let doc: Value = serde_json::from_str(text).unwrap();
    let mut total = 0;
    for case in doc["cases"].as_array().unwrap() {
        let series = bits_array(&case["series"]);
        let expected: Vec<(f64, f64, f64)> = case["cycles"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| {
                (
                    f64::from_bits(c[0].as_u64().unwrap()),
                    f64::from_bits(c[1].as_u64().unwrap()),
                    c[2].as_f64().unwrap(),
                )
            })
            .collect();
        let got: Vec<(f64, f64, f64)> = rainflow(&series, Residue::Half)
            .unwrap()
            .iter()
            .map(|c| (c.range, c.mean, c.count))
            .collect();
        assert_eq!(got.len(), expected.len(), "{}", case["kind"]);
        for (i, (g, e)) in got.iter().zip(&expected).enumerate() {
            assert!(
                g.0.to_bits() == e.0.to_bits()
                    && g.1.to_bits() == e.1.to_bits()
                    && g.2.to_bits() == e.2.to_bits(),
                "{} cycle {i}: {g:?} vs {e:?}",
                case["kind"]
            );
        }
        total += got.len();
    }
    assert!(total > 500);
}

#[test]
fn edge_cases() {
    assert_eq!(rainflow(&[], Residue::Half), Err(RainflowError::Empty));
    match rainflow(&[1.0, f64::NAN, 2.0], Residue::Half) {
        Err(RainflowError::NonFinite { index: 1, value }) => assert!(value.is_nan()),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        rainflow(&[1.0, f64::INFINITY], Residue::Half),
        Err(RainflowError::NonFinite { index: 1, .. })
    ));
    assert!(rainflow(&[3.0], Residue::Half).unwrap().is_empty());
    assert!(rainflow(&[3.0; 10], Residue::Half).unwrap().is_empty());
    assert!(rainflow(&[3.0; 10], Residue::Repeat).unwrap().is_empty());
    let two = rainflow(&[1.0, 4.0], Residue::Half).unwrap();
    assert_eq!(
        two,
        vec![Cycle {
            range: 3.0,
            mean: 2.5,
            count: 0.5
        }]
    );
    let mono = rainflow(&[0.0, 1.0, 2.0, 2.0, 5.0], Residue::Half).unwrap();
    assert_eq!(by_range(&mono), vec![(5.0, 0.5)]);
    // A monotone record repeated is one full cycle.
    let mono_rep = rainflow(&[0.0, 1.0, 2.0, 5.0], Residue::Repeat).unwrap();
    assert_eq!(by_range(&mono_rep), vec![(5.0, 1.0)]);
    // Plateaus: repeating samples changes nothing.
    let stretched: Vec<f64> = ASTM.iter().flat_map(|&x| [x, x, x]).collect();
    assert_eq!(
        rainflow(&stretched, Residue::Half).unwrap(),
        rainflow(&ASTM, Residue::Half).unwrap()
    );
    // Points that are not turning points change nothing.
    let with_midpoints = [
        -2.0, 0.0, 1.0, -1.0, -3.0, 5.0, 2.0, -1.0, 3.0, -4.0, 0.0, 4.0, -2.0,
    ];
    assert_eq!(
        rainflow(&with_midpoints, Residue::Half).unwrap(),
        rainflow(&ASTM, Residue::Half).unwrap()
    );
    assert!(matches!(
        Residue::parse("full"),
        Err(RainflowError::UnknownResidue { .. })
    ));
}

#[test]
fn streaming_counter_refuses_nan_and_continues() {
    let mut counter = RainflowCounter::new(Residue::Half);
    let mut cycles: Vec<Cycle> = Vec::new();
    for (i, &x) in ASTM.iter().enumerate() {
        counter.push(x, &mut cycles).unwrap();
        if i == 3 {
            assert!(counter.push(f64::NAN, &mut cycles).is_err());
        }
    }
    counter.finish(&mut cycles);
    assert_eq!(cycles, rainflow(&ASTM, Residue::Half).unwrap());
    // finish() resets: the same counter counts a second history alike.
    let mut again: Vec<Cycle> = Vec::new();
    for &x in &ASTM {
        counter.push(x, &mut again).unwrap();
    }
    counter.finish(&mut again);
    assert_eq!(again, cycles);
}

fn random_series(seed: u64, n: usize, integer: bool) -> Vec<f64> {
    let mut rng = ChaCha20Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            if integer {
                (u * 9.0).floor() - 4.0
            } else {
                20.0 * u - 10.0
            }
        })
        .collect()
}

#[test]
fn repeat_residue_equals_one_more_period_of_a_long_repetition() {
    // Oracle: the cycles one period adds to K periods (K >= 2) with the ASTM half-cycle rule.
    for seed in 0..40u64 {
        let integer = seed % 2 == 0;
        let h = random_series(seed, 5 + (seed as usize * 7) % 60, integer);
        let repeat = by_range_mean(&rainflow(&h, Residue::Repeat).unwrap());
        let periods = |k: usize| -> Vec<f64> { (0..k).flat_map(|_| h.iter().copied()).collect() };
        let c3 = by_range_mean(&rainflow(&periods(3), Residue::Half).unwrap());
        let c4 = by_range_mean(&rainflow(&periods(4), Residue::Half).unwrap());
        let mut diff = c4.clone();
        for (k, v) in &c3 {
            *diff.entry(*k).or_default() -= v;
        }
        diff.retain(|_, v| *v != 0.0);
        assert_eq!(diff, repeat, "seed {seed}: {h:?}");
        // Every repeated-residue cycle is full.
        assert!(rainflow(&h, Residue::Repeat)
            .unwrap()
            .iter()
            .all(|c| c.count == 1.0));
    }
}

#[test]
fn histogram_bins_are_left_closed() {
    let cycles = rainflow(&ASTM, Residue::Half).unwrap();
    let mut h = Histogram::new(vec![0.0, 4.0, 8.0, 9.0]).unwrap();
    h.add(&cycles);
    // [0,4): 3 (0.5); [4,8): 4 (1.5), 6 (0.5); [8,9]: 8 (1.0), 9 (0.5) (last bin closed).
    assert_eq!(h.counts(), &[0.5, 2.0, 1.5]);
    assert_eq!(h.outside(), 0.0);
    let mut h2 = Histogram::new(vec![5.0, 8.5]).unwrap();
    h2.add(&cycles);
    assert_eq!(h2.counts(), &[1.5]);
    assert_eq!(h2.outside(), 2.5);
    assert!(Histogram::new(vec![1.0]).is_err());
    assert!(Histogram::new(vec![1.0, 1.0]).is_err());
    assert!(Histogram::new(vec![0.0, f64::NAN]).is_err());
}

// ---------------------------------------------------------------- S-N

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn dnv_curves_follow_their_closed_forms() {
    for d in &DNV_2016 {
        for env in [
            Environment::Air,
            Environment::SeawaterCp,
            Environment::FreeCorrosion,
        ] {
            let c = SnCurve::dnv_2016(d, env);
            let parsed =
                SnCurve::parse(&format!("DNV-RP-C203:2016:{}:{}", d.detail, env.name())).unwrap();
            assert_eq!(c, parsed);
            let (log_a1, n_switch) = match env {
                Environment::Air => (d.log_a1_air, Some(1e7_f64)),
                Environment::SeawaterCp => (d.log_a1_cp, Some(1e6)),
                _ => (d.log_a_fc, None),
            };
            let line1 = |s: f64| 10f64.powf(log_a1 - d.m1 * s.log10());
            match n_switch {
                None => {
                    for s in [1.0, 10.0, 50.0, 300.0] {
                        assert!(rel(c.cycles(s).unwrap(), line1(s)) < 1e-12);
                    }
                }
                Some(ns) => {
                    let knee = 10f64.powf((log_a1 - ns.log10()) / d.m1);
                    // Above the knee: line 1.
                    for s in [knee * 1.01, 2.0 * knee, 300.0_f64.max(knee * 3.0)] {
                        assert!(rel(c.cycles(s).unwrap(), line1(s)) < 1e-12, "{}", c.name());
                    }
                    // Below: line 2 as printed (the default), N = 10^(log a2 - 5 log S).
                    for s in [0.99 * knee, 0.5 * knee, 0.1 * knee] {
                        let printed = 10f64.powf(d.log_a2 - 5.0 * s.log10());
                        assert!(rel(c.cycles(s).unwrap(), printed) < 1e-12, "{}", c.name());
                    }
                    let s2 = c.second().unwrap();
                    assert_eq!(s2.log_a2, d.log_a2);
                    assert_eq!(s2.log_a2_printed, d.log_a2);
                    // The continuous variant: line 2 through the knee, N = ns (knee / s)^5,
                    // within the printed line's rounding (0.0015 in log10 N).
                    let cont = SnCurve::parse(&format!(
                        "DNV-RP-C203:2016:{}:{}:continuous-knee",
                        d.detail,
                        env.name()
                    ))
                    .unwrap();
                    assert_eq!(cont, SnCurve::dnv_2016_with_knee(d, env, Knee::Continuous));
                    for s in [0.99 * knee, 0.5 * knee, 0.1 * knee] {
                        let n2 = ns * (knee / s).powi(5);
                        assert!(rel(cont.cycles(s).unwrap(), n2) < 1e-11, "{}", cont.name());
                        let printed = 10f64.powf(d.log_a2 - 5.0 * s.log10());
                        assert!((cont.cycles(s).unwrap() / printed).log10().abs() < 0.0015);
                    }
                    assert!(rel(cont.cycles(knee * (1.0 + 1e-12)).unwrap(), ns) < 1e-9);
                    assert!(rel(cont.cycles(knee * (1.0 - 1e-12)).unwrap(), ns) < 1e-9);
                    let s2c = cont.second().unwrap();
                    assert!((s2c.log_a2 - s2c.log_a2_printed).abs() < 0.001);
                    // The knee is the printed fatigue limit at 1e7 cycles (air: at the switch).
                    if env == Environment::Air {
                        assert!(rel(knee, d.fatigue_limit_mpa) < 3e-4, "{}", c.name());
                    } else {
                        // Seawater with CP: line 2 is the same as in air, so at 1e7 cycles
                        // S is the same fatigue limit.
                        let s_at_1e7 = knee * (ns / 1e7f64).powf(0.2);
                        assert!(rel(s_at_1e7, d.fatigue_limit_mpa) < 3e-4, "{}", c.name());
                    }
                }
            }
        }
        // Free corrosion = a third of the life in air for the m = 3 details.
        if d.m1 == 3.0 {
            assert!((d.log_a1_air - d.log_a_fc - 3f64.log10()).abs() < 0.0015);
        }
    }
}

#[test]
fn thickness_and_scf() {
    let d = SnCurve::parse("DNV-RP-C203:2016:D:air").unwrap();
    let s = 80.0;
    let thick = d.clone().with_thickness(50.0).unwrap();
    let f = 2f64.powf(0.2);
    assert!(rel(thick.cycles(s).unwrap(), d.cycles(s * f).unwrap()) < 1e-12);
    // Thinner than t_ref: no correction (no credit).
    let thin = d.clone().with_thickness(16.0).unwrap();
    assert_eq!(thin.thickness_factor(), 1.0);
    let scf = d.clone().with_scf(1.5).unwrap();
    assert!(rel(scf.cycles(s).unwrap(), d.cycles(1.5 * s).unwrap()) < 1e-12);
    // B1: k = 0.
    let b1 = SnCurve::parse("DNV-RP-C203:2016:B1:air")
        .unwrap()
        .with_thickness(100.0)
        .unwrap();
    assert_eq!(b1.thickness_factor(), 1.0);
    assert!(d.clone().with_thickness(-1.0).is_err());
    assert!(d.clone().with_scf(0.5).is_err());
    assert!(d.cycles(-1.0).is_err());
    // N is not a finite number at S = 0 nor where it overflows: refused, with the range.
    assert!(matches!(d.cycles(0.0), Err(FatigueError::NotFinite { .. })));
    let e = SnCurve::parse("m=3,log_a=12.164")
        .unwrap()
        .cycles(1e-300)
        .unwrap_err()
        .to_string();
    assert!(e.contains("S must be >") && e.contains("1e-300"), "{e}");
}

#[test]
fn custom_curves_and_refusals() {
    let c = SnCurve::parse("m=3,log_a=12.164").unwrap();
    assert!(rel(c.cycles(100.0).unwrap(), 10f64.powf(6.164)) < 1e-12);
    let b = SnCurve::parse("m1=3,log_a1=12.164,m2=5,log_a2=15.606,n_switch=1e7").unwrap();
    let d = SnCurve::parse("DNV-RP-C203:2016:D:air").unwrap();
    for s in [10.0, 40.0, 52.0, 53.0, 200.0] {
        assert!(rel(b.cycles(s).unwrap(), d.cycles(s).unwrap()) < 1e-12);
    }
    let t = SnCurve::parse("m=3,log_a=12,k=0.25,t_ref_mm=16")
        .unwrap()
        .with_thickness(32.0)
        .unwrap();
    assert!(rel(t.thickness_factor(), 2f64.powf(0.25)) < 1e-15);
    let bad = [
        "DNV-RP-C203:2010:D:air",
        "DNV-RP-C203:2016:Q:air",
        "DNV-RP-C203:2016:D:oil",
        "DNV:D",
        "m=3",
        "m=3,log_a=x",
        "m=3,log_a=12,m1=3",
        "m=3,log_a=12,q=1",
        "m=3,m=4,log_a=12",
        "m=-3,log_a=12",
    ];
    for name in bad {
        assert!(SnCurve::parse(name).is_err(), "{name}");
    }
    assert!(matches!(
        SnCurve::parse("m1=3,log_a1=12.164,m2=5,log_a2=15.9,n_switch=1e7"),
        Err(FatigueError::KneeMismatch { .. })
    ));
    let e = SnCurve::parse("DNV-RP-C203:2016:Q:air")
        .unwrap_err()
        .to_string();
    assert!(e.contains("detail `Q`") && e.contains("W3"), "{e}");
}

/// DNVGL-RP-C203 (2016) N(20 MPa) in air for detail D from the printed line 2:
/// log N = 15.606 - 5 log10 20 = 9.100850, N = 1.26139e9 (the continuous knee gives 1.26333e9).
#[test]
fn dnv_d_in_air_at_20_mpa_is_the_printed_curve() {
    let d = SnCurve::parse("DNV-RP-C203:2016:D:air").unwrap();
    let n = d.cycles(20.0).unwrap();
    assert!((n / 1.26139e9 - 1.0).abs() < 5e-6, "{n}");
    let c = SnCurve::parse("DNV-RP-C203:2016:D:air:continuous-knee").unwrap();
    let nc = c.cycles(20.0).unwrap();
    assert!((nc / 1.26333e9 - 1.0).abs() < 5e-6, "{nc}");
    assert!((c.second().unwrap().log_a2 - 15.606667).abs() < 1e-6);
    // Custom curves: log_a2 as given unless knee=continuous.
    let b = SnCurve::parse("m1=3,log_a1=12.164,m2=5,log_a2=15.606,n_switch=1e7").unwrap();
    assert_eq!(b.cycles(20.0).unwrap(), n);
    let bc = SnCurve::parse("m1=3,log_a1=12.164,m2=5,log_a2=15.606,n_switch=1e7,knee=continuous")
        .unwrap();
    assert!((bc.cycles(20.0).unwrap() / nc - 1.0).abs() < 1e-12);
    for bad in [
        "DNV-RP-C203:2016:D:air:smooth",
        "DNV-RP-C203:2016:D:free-corrosion:continuous-knee",
        "m=3,log_a=12,knee=continuous",
        "m1=3,log_a1=12.164,m2=5,log_a2=15.606,n_switch=1e7,knee=round",
        "m=3,log_a=1e9",
        "m=1e300,log_a=12",
    ] {
        assert!(SnCurve::parse(bad).is_err(), "{bad}");
    }
}

/// One row of tests/data/dnv_rp_c203_2016.csv.
struct DnvRow {
    environment: String,
    detail: String,
    m1: f64,
    log_a1: f64,
    line2: Option<(f64, f64, f64, f64)>, // m2, log a2, n_switch, fatigue limit
    k: f64,
    t_ref_mm: f64,
}

fn dnv_transcription() -> Vec<DnvRow> {
    let text = include_str!("data/dnv_rp_c203_2016.csv");
    let mut rows = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 11, "{line}");
        let num = |i: usize| f[i].parse::<f64>().unwrap();
        rows.push(DnvRow {
            environment: f[1].to_string(),
            detail: f[2].to_string(),
            m1: num(3),
            log_a1: num(4),
            line2: (!f[5].is_empty()).then(|| (num(5), num(6), num(7), num(8))),
            k: num(9),
            t_ref_mm: num(10),
        });
    }
    rows
}

#[test]
fn dnv_tables_match_an_independent_transcription() {
    let rows = dnv_transcription();
    // Every detail in every environment, and nothing else.
    assert_eq!(rows.len(), 3 * DNV_2016.len());
    for d in &DNV_2016 {
        for env in ["air", "seawater-cp", "free-corrosion"] {
            assert_eq!(
                rows.iter()
                    .filter(|r| r.detail == d.detail && r.environment == env)
                    .count(),
                1,
                "{} {env}",
                d.detail
            );
        }
    }
    for r in &rows {
        let name = format!("DNV-RP-C203:2016:{}:{}", r.detail, r.environment);
        let c = SnCurve::parse(&name).unwrap();
        let d = DNV_2016.iter().find(|d| d.detail == r.detail).unwrap();
        // Column by column: the table constants, exactly as printed.
        assert_eq!(c.m1(), r.m1, "{name} m1");
        assert_eq!(c.log_a1(), r.log_a1, "{name} log a1");
        assert_eq!(c.k(), r.k, "{name} k");
        assert_eq!(d.k, r.k, "{name} k in DNV_2016");
        assert_eq!(c.t_ref_mm(), r.t_ref_mm, "{name} t_ref");
        match (r.line2, c.second()) {
            (Some((m2, log_a2, n_switch, limit)), Some(s2)) => {
                assert_eq!(s2.m2, m2, "{name} m2");
                assert_eq!(s2.log_a2, log_a2, "{name} log a2");
                assert_eq!(s2.log_a2_printed, log_a2, "{name} log a2 printed");
                assert_eq!(s2.n_switch, n_switch, "{name} switch");
                assert_eq!(d.fatigue_limit_mpa, limit, "{name} fatigue limit");
                // The printed fatigue limit is S at 1e7 cycles on the curve (4 digits).
                let s_1e7 = if n_switch == 1e7 {
                    c.knee_effective_mpa().unwrap()
                } else {
                    10f64.powf((log_a2 - 7.0) / m2)
                };
                // 4e-4: log a2 printed to 3 decimals moves S by up to 2.3e-4 (0.0005 / 5 in
                // log10), the limit printed to 0.01 MPa by up to 2.4e-4 (W3: 21.057 vs 21.05).
                assert!(rel(s_1e7, limit) < 4e-4, "{name}: {s_1e7} vs {limit}");
            }
            (None, None) => {}
            (want, got) => panic!("{name}: line 2 {want:?} vs {got:?}"),
        }
        // N from the printed constants, on both lines.
        for s in [5.0_f64, 20.0, 60.0, 150.0, 400.0] {
            let n1 = 10f64.powf(r.log_a1 - r.m1 * s.log10());
            let want = match r.line2 {
                Some((m2, log_a2, n_switch, _)) if n1 > n_switch => {
                    10f64.powf(log_a2 - m2 * s.log10())
                }
                _ => n1,
            };
            assert!(rel(c.cycles(s).unwrap(), want) < 1e-12, "{name} N({s})");
        }
        // The thickness exponent: factor (t / t_ref)^k above t_ref, 1 at and below it.
        for t in [10.0, 25.0, 40.0, 100.0] {
            let f = c.clone().with_thickness(t).unwrap().thickness_factor();
            let want = if t > r.t_ref_mm {
                (t / r.t_ref_mm).powf(r.k)
            } else {
                1.0
            };
            assert!(rel(f, want) < 1e-15, "{name} t = {t}: {f} vs {want}");
        }
    }
}

// ---------------------------------------------------------------- Miner

#[test]
fn miner_damage_life_and_design_check() {
    let curve = SnCurve::parse("m=3,log_a=12").unwrap();
    let cycles = rainflow(&ASTM, Residue::Half).unwrap();
    // Σ n S^3 / 1e12 over the ASTM table.
    let expected = (0.5 * 27.0 + 1.5 * 64.0 + 0.5 * 216.0 + 512.0 + 0.5 * 729.0) / 1e12;
    assert!(rel(miner::damage(&cycles, &curve), expected) < 1e-14);
    let mut sum = MinerSum::with_scale(&curve, 2.0);
    count_into(&ASTM, Residue::Half, &mut sum).unwrap();
    assert!(rel(sum.damage(), 8.0 * expected) < 1e-14);
    assert_eq!(sum.cycles(), 4.0);
    assert_eq!(sum.max_range(), 18.0);
    let a = annual_damage(1e-4, 3600.0).unwrap();
    assert!(rel(a, 1e-4 * 8766.0) < 1e-15);
    assert_eq!(SECONDS_PER_YEAR, 31_557_600.0);
    let c = design_check(0.004, 10.0, 25.0).unwrap();
    assert!(c.passes == (10.0 * 0.004 * 25.0 <= 1.0) && c.passes);
    assert!(!design_check(0.005, 10.0, 25.0).unwrap().passes || 10.0 * 0.005 * 25.0 <= 1.0);
    assert!(!design_check(0.0041, 10.0, 25.0).unwrap().passes);
    assert!(design_check(0.1, 0.5, 20.0).is_err());
    assert!(annual_damage(1.0, 0.0).is_err());
}

// ---------------------------------------------------------------- gamma

#[test]
fn gamma_functions_against_closed_forms() {
    let mut fact = 1.0;
    for n in 1..20 {
        assert!(rel(gamma(n as f64), fact) < 1e-13, "Γ({n})");
        fact *= n as f64;
    }
    assert!(rel(gamma(0.5), PI.sqrt()) < 1e-14);
    assert!(rel(gamma(2.5), 0.75 * PI.sqrt()) < 1e-14);
    assert!(rel(ln_gamma(100.0), 359.134_205_369_575_4) < 1e-14);
    // Q(n, x) = e^-x Σ_{k<n} x^k / k!
    for n in 1..8 {
        for x in [0.1_f64, 1.0, 3.0, 7.5, 20.0, 60.0] {
            let mut term = 1.0;
            let mut sum = 0.0;
            for k in 0..n {
                if k > 0 {
                    term *= x / k as f64;
                }
                sum += term;
            }
            let q = (-x).exp() * sum;
            assert!(rel(gamma_q(n as f64, x), q) < 1e-13, "Q({n},{x})");
            assert!((gamma_p(n as f64, x) + gamma_q(n as f64, x) - 1.0).abs() < 1e-15);
        }
    }
    // Γ(a+1, x) = a Γ(a, x) + x^a e^-x, for half-integers too.
    for a in [0.5, 1.5, 2.5, 3.5, 4.2] {
        for x in [0.05, 0.9, 2.6, 4.0, 11.0] {
            let lhs = gamma_q(a + 1.0, x) * gamma(a + 1.0);
            let rhs = a * gamma_q(a, x) * gamma(a) + x.powf(a) * (-x).exp();
            assert!(rel(lhs, rhs) < 1e-12, "a={a} x={x}");
        }
    }
    // Quadrature of t^(a-1) e^-t (Simpson, substitution t = u^2 removes the singularity).
    for a in [0.5, 2.5, 3.5] {
        let x: f64 = 2.0;
        let n = 20_000;
        let h = x.sqrt() / n as f64;
        let f = |u: f64| 2.0 * u.powf(2.0 * a - 1.0) * (-u * u).exp();
        let mut s = f(0.0) + f(x.sqrt());
        for i in 1..n {
            s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * h);
        }
        let lower = s * h / 3.0;
        assert!(rel(gamma_p(a, x), lower / gamma(a)) < 1e-11, "P({a},2)");
    }
    assert!((erf(0.5) - 0.520_499_877_813_046_5).abs() < 1e-15);
    assert!((erf(-2.0) + 0.995_322_265_018_952_7).abs() < 1e-15);
    assert!(rel(normal_cdf(-5.0), 2.866_515_718_791_939e-7) < 1e-12);
}

// ---------------------------------------------------------------- spectral

/// Composite Simpson on [a, b] with n panels.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + i as f64 * h);
    }
    s * h / 3.0
}

/// Damage per second from a range density (quadrature, 1/N from the curve), in pieces split
/// at the knee (the printed curves jump there), each piece evaluating its own line.
fn quadrature_damage(rate: f64, pdf: impl Fn(f64) -> f64, curve: &SnCurve, s_max: f64) -> f64 {
    let knee = curve.lines()[0].s_lo.min(s_max);
    let piece = |lo: f64, hi: f64, n: usize| {
        simpson(
            |s| {
                if s == 0.0 {
                    0.0
                } else {
                    let inside = s.clamp(lo * (1.0 + 1e-14), hi * (1.0 - 1e-14));
                    pdf(s) / curve.cycles(inside).unwrap()
                }
            },
            lo,
            hi,
            n,
        )
    };
    let below = if knee > 0.0 {
        piece(0.0, knee, 100_000)
    } else {
        0.0
    };
    rate * (below + piece(knee, s_max, 100_000))
}

fn pm_psd(hs_like: f64, tp: f64, w_max: f64, rows: usize) -> StressPsd {
    // A Pierson-Moskowitz shape S(w) = c w^-5 exp(-1.25 (wp/w)^4), scaled to m0 = hs_like^2.
    let wp = 2.0 * PI / tp;
    let omega: Vec<f64> = (0..rows)
        .map(|i| 0.2 * wp + (w_max - 0.2 * wp) * i as f64 / (rows - 1) as f64)
        .collect();
    let shape: Vec<f64> = omega
        .iter()
        .map(|&w| w.powi(-5) * (-1.25 * (wp / w).powi(4)).exp())
        .collect();
    let raw = StressPsd::new(omega.clone(), shape.clone())
        .unwrap()
        .moments()
        .m0;
    let s = shape.iter().map(|v| v * hs_like * hs_like / raw).collect();
    StressPsd::new(omega, s).unwrap()
}

#[test]
fn moments_by_the_trapezoidal_rule() {
    // S = 2 on [1, 3]: m0 = 4, m1 = 8, m2 = 52/3 exactly; trapezoid of w^2 on one panel
    // gives 2 * (1 + 9) = 20 instead: the rule is the table's trapezoid.
    let p = StressPsd::new(vec![1.0, 3.0], vec![2.0, 2.0]).unwrap();
    let m = p.moments();
    assert_eq!((m.m0, m.m1, m.m2, m.m4), (4.0, 8.0, 20.0, 164.0));
    // Refusals.
    assert!(StressPsd::new(vec![1.0, 1.0], vec![1.0, 1.0]).is_err());
    assert!(StressPsd::new(vec![2.0, 1.0], vec![1.0, 1.0]).is_err());
    assert!(StressPsd::new(vec![1.0, 2.0], vec![1.0, -1.0]).is_err());
    assert!(StressPsd::new(vec![1.0, 2.0], vec![0.0, 0.0]).is_err());
    assert!(StressPsd::new(vec![1.0], vec![1.0]).is_err());
    let e = StressPsd::new(vec![0.5, 1.0, 0.9], vec![1.0, 1.0, 1.0])
        .unwrap_err()
        .to_string();
    assert!(e.contains("row 3"), "{e}");
}

#[test]
fn narrow_band_closed_forms_single_and_bilinear() {
    let psd = pm_psd(30.0, 10.0, 4.0, 400);
    let m = psd.moments();
    let (m0, nu0) = (m.m0, m.nu0());
    let t = 3600.0;
    let single = SnCurve::parse("m=3,log_a=12.164").unwrap();
    let closed = nu0 * t * (2.0 * (2.0 * m0).sqrt()).powi(3) * gamma(2.5) / 10f64.powf(12.164);
    assert!(rel(psd.narrow_band(&single, t), closed) < 1e-12);
    // Bilinear: against quadrature of the Rayleigh range density.
    let rayleigh = |s: f64| s / (4.0 * m0) * (-s * s / (8.0 * m0)).exp();
    for name in [
        "DNV-RP-C203:2016:D:air",
        "DNV-RP-C203:2016:D:seawater-cp",
        "DNV-RP-C203:2016:F3:air",
    ] {
        let c = SnCurve::parse(name).unwrap();
        let q = t * quadrature_damage(nu0, rayleigh, &c, 20.0 * m0.sqrt());
        assert!(rel(psd.narrow_band(&c, t), q) < 1e-9, "{name}");
        let c2 = c
            .clone()
            .with_scf(1.3)
            .unwrap()
            .with_thickness(60.0)
            .unwrap();
        let q2 = t * quadrature_damage(nu0, rayleigh, &c2, 20.0 * m0.sqrt());
        assert!(rel(psd.narrow_band(&c2, t), q2) < 1e-9, "{name} scf");
    }
}

#[test]
fn dirlik_against_quadrature_of_its_density() {
    let psd = pm_psd(30.0, 10.0, 4.0, 400);
    let mo = psd.moments();
    let (m0, m1, m2, m4) = (mo.m0, mo.m1, mo.m2, mo.m4);
    // Dirlik's density, written out again independently.
    let xm = m1 / m0 * (m2 / m4).sqrt();
    let g = m2 / (m0 * m4).sqrt();
    let d1 = 2.0 * (xm - g * g) / (1.0 + g * g);
    let r = (g - xm - d1 * d1) / (1.0 - g - d1 + d1 * d1);
    let d2 = (1.0 - g - d1 + d1 * d1) / (1.0 - r);
    let d3 = 1.0 - d1 - d2;
    let q = 1.25 * (g - d3 - d2 * r) / d1;
    let pdf = |s: f64| {
        let z = s / (2.0 * m0.sqrt());
        (d1 / q * (-z / q).exp()
            + d2 * z / (r * r) * (-z * z / (2.0 * r * r)).exp()
            + d3 * z * (-z * z / 2.0).exp())
            / (2.0 * m0.sqrt())
    };
    let total = simpson(pdf, 0.0, 60.0 * m0.sqrt(), 200_000);
    assert!((total - 1.0).abs() < 1e-9);
    let nu_p = (m4 / m2).sqrt() / (2.0 * PI);
    for name in [
        "m=3,log_a=12.164",
        "DNV-RP-C203:2016:D:seawater-cp",
        "m=5,log_a=15",
    ] {
        let c = SnCurve::parse(name).unwrap();
        let expected = 1000.0 * quadrature_damage(nu_p, pdf, &c, 60.0 * m0.sqrt());
        assert!(rel(psd.dirlik(&c, 1000.0), expected) < 1e-8, "{name}");
    }
    // Single slope: Dirlik's closed form.
    let m = 3.0;
    let closed = nu_p
        * 1000.0
        * (2.0 * m0.sqrt()).powf(m)
        * (d1 * q.powf(m) * gamma(1.0 + m)
            + 2f64.sqrt().powf(m) * gamma(1.0 + m / 2.0) * (d2 * r.abs().powf(m) + d3))
        / 10f64.powf(12.164);
    let c = SnCurve::parse("m=3,log_a=12.164").unwrap();
    assert!(rel(psd.dirlik(&c, 1000.0), closed) < 1e-12);
}

#[test]
fn rayleigh_sum_density_is_the_convolution() {
    for (l1, l2) in [(0.7, 0.3), (0.5, 0.5), (0.95, 0.05)] {
        let r = |x: f64, s2: f64| x / s2 * (-x * x / (2.0 * s2)).exp();
        for q in [0.3, 1.0, 1.5, 2.7, 4.0] {
            let conv = simpson(|x| r(x, l1) * r(q - x, l2), 0.0, q, 20_000);
            assert!(
                (rayleigh_sum_pdf(l1, l2, q) - conv).abs() < 1e-10,
                "{l1} {l2} {q}"
            );
        }
        // Moments: E[P] = √(π/2)(√λ1 + √λ2), E[P²] = 2 + π √(λ1 λ2).
        let e1 = simpson(|q| q * rayleigh_sum_pdf(l1, l2, q), 0.0, 14.0, 40_000);
        let e2 = simpson(|q| q * q * rayleigh_sum_pdf(l1, l2, q), 0.0, 14.0, 40_000);
        assert!(rel(e1, (PI / 2.0).sqrt() * (l1.sqrt() + l2.sqrt())) < 1e-10);
        assert!(rel(e2, 2.0 + PI * (l1 * l2).sqrt()) < 1e-10);
    }
}

fn bimodal_psd() -> StressPsd {
    // A slow-drift peak at 0.2 rad/s and a wave peak at 0.9 rad/s, Gaussian bumps.
    let omega: Vec<f64> = (0..=1000)
        .map(|i| 0.02 + 1.98 * i as f64 / 1000.0)
        .collect();
    let s = omega
        .iter()
        .map(|&w| {
            100.0 * (-0.5 * ((w - 0.2) / 0.02_f64).powi(2)).exp()
                + 60.0 * (-0.5 * ((w - 0.9) / 0.08_f64).powi(2)).exp()
        })
        .collect();
    StressPsd::new(omega, s).unwrap()
}

#[test]
fn jiao_moan_reduces_and_splits() {
    // One peak: Jiao-Moan is the narrow-band result.
    let one = pm_psd(30.0, 10.0, 4.0, 400);
    let c = SnCurve::parse("DNV-RP-C203:2016:D:seawater-cp").unwrap();
    assert!(one.bimodal_split().is_none());
    assert_eq!(one.jiao_moan(&c, 100.0, None), one.narrow_band(&c, 100.0));
    // Two peaks: the split is between them; m = 3 result equals the formula with the exact
    // E[P^3] of the Rayleigh sum (closed form for m = 3 from the moments of each part).
    let p = bimodal_psd();
    let w = p.bimodal_split().unwrap();
    assert!(w > 0.3 && w < 0.7, "{w}");
    let lin = SnCurve::parse("m=3,log_a=12").unwrap();
    let om = p.omega();
    let k = om.iter().position(|&x| x == w).unwrap();
    let part = |lo: usize, hi: usize, n: i32| -> f64 {
        (lo..hi)
            .map(|i| {
                0.5 * (om[i + 1] - om[i])
                    * (om[i].powi(n) * p.values()[i] + om[i + 1].powi(n) * p.values()[i + 1])
            })
            .sum()
    };
    let (m0l, m1h, m2l) = (part(0, k, 0), part(k, om.len() - 1, 1), part(0, k, 2));
    let (m0h, m2h) = (part(k, om.len() - 1, 0), part(k, om.len() - 1, 2));
    let m0 = m0l + m0h;
    let (l1, l2) = (m0l / m0, m0h / m0);
    let nu_l = (m2l / m0l).sqrt() / (2.0 * PI);
    let nu_h = (m2h / m0h).sqrt() / (2.0 * PI);
    let dh2 = 1.0 - m1h * m1h / (m0h * m2h);
    let nu_p = (l1 * l1 * nu_l * nu_l + l1 * l2 * nu_h * nu_h * dh2).sqrt();
    // E[(R1 + R2)^3] = E R1^3 + 3 E R1^2 E R2 + 3 E R1 E R2^2 + E R2^3 with E R^n of Rayleigh.
    let er = |n: f64, s2: f64| (2.0 * s2).powf(n / 2.0) * gamma(1.0 + n / 2.0);
    let ep3 = er(3.0, l1)
        + 3.0 * er(2.0, l1) * er(1.0, l2)
        + 3.0 * er(1.0, l1) * er(2.0, l2)
        + er(3.0, l2);
    let large = nu_p * (2.0 * m0.sqrt()).powi(3) * ep3 / 1e12;
    let small = nu_h * (2.0 * (2.0 * m0h).sqrt()).powi(3) * gamma(2.5) / 1e12;
    let jm = p.jiao_moan(&lin, 1.0, None);
    assert!(rel(jm, large + small) < 1e-9, "{jm} {}", large + small);
    // Splitting by hand at the same frequency gives the same.
    assert_eq!(p.jiao_moan(&lin, 1.0, Some(w)), jm);
}

// ---------------------------------------------------------------- time domain vs spectral

/// Mean rainflow damage over `records` synthesised records of `n` samples at `dt`, and the
/// standard error of that mean (from the spread between records).
fn time_domain_damage(
    psd: &StressPsd,
    curve: &SnCurve,
    n: usize,
    dt: f64,
    records: u64,
) -> (f64, f64) {
    let mut syn = GaussianRecords::new(psd, n, dt).unwrap();
    let d: Vec<f64> = (0..records)
        .map(|r| {
            let x = syn.record(task_seed(42, 0, r as usize));
            let mut sum = MinerSum::new(curve);
            count_into(&x, Residue::Repeat, &mut sum).unwrap();
            sum.damage()
        })
        .collect();
    let k = records as f64;
    let mean = d.iter().sum::<f64>() / k;
    let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (k - 1.0);
    (mean, (var / k).sqrt())
}

#[test]
fn synthesised_records_have_the_psd_variance() {
    let psd = pm_psd(30.0, 10.0, 4.0, 400);
    let mut syn = GaussianRecords::new(&psd, 1 << 16, 0.25).unwrap();
    assert!(rel(syn.variance(), psd.moments().m0) < 2e-3);
    let x = syn.record(7);
    let var = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
    assert!(rel(var, syn.variance()) < 1e-10); // random phases: exact by Parseval
    assert_eq!(syn.record(7), x);
    assert_ne!(syn.record(8), x);
}

#[test]
fn narrow_band_rainflow_within_one_percent_of_rayleigh() {
    // A narrow spectrum (bandwidth 4 % of its centre, 1 rad/s): rainflow ≈ Rayleigh.
    let omega: Vec<f64> = (0..=200).map(|i| 0.98 + 0.04 * i as f64 / 200.0).collect();
    // σ = 30 MPa: ranges around the 83 MPa knee of the DNV curve in seawater.
    let s = vec![22_500.0; omega.len()];
    let psd = StressPsd::new(omega, s).unwrap();
    // Fine sampling (126 samples per cycle) so that sampled peaks are the true peaks.
    let dt = 0.05;
    let n = 1 << 20; // 52,429 s per record, ~8,300 cycles
    let records = 16;
    for (name, tol) in [
        ("m=3,log_a=12.164", 0.01),
        ("DNV-RP-C203:2016:D:seawater-cp", 0.01),
    ] {
        let c = SnCurve::parse(name).unwrap();
        let (td, se) = time_domain_damage(&psd, &c, n, dt, records);
        let nb = psd.narrow_band(&c, n as f64 * dt);
        let r = td / nb;
        println!(
            "narrow band {name}: rainflow / Rayleigh = {r:.5} (standard error {:.5})",
            se / nb
        );
        assert!((r - 1.0).abs() < tol, "{name}: {r}");
    }
}

#[test]
fn dirlik_within_two_percent_of_rainflow_on_a_pm_spectrum() {
    // Wide band: a PM stress spectrum (Tp = 10 s) to 4 rad/s (α2 ≈ 0.6).
    let psd = pm_psd(30.0, 10.0, 4.0, 400);
    println!("alpha2 = {:.3}", psd.moments().irregularity());
    let dt = 0.05; // 31 samples per period at the 4 rad/s cutoff
    let n = 1 << 19;
    let records = 32;
    for name in ["m=3,log_a=12.164", "DNV-RP-C203:2016:D:seawater-cp"] {
        let c = SnCurve::parse(name).unwrap();
        let (td, se) = time_domain_damage(&psd, &c, n, dt, records);
        let dk = psd.dirlik(&c, n as f64 * dt);
        let nb = psd.narrow_band(&c, n as f64 * dt);
        println!(
            "PM {name}: Dirlik / rainflow = {:.5}, narrow band / rainflow = {:.5} (rainflow \
             standard error {:.5})",
            dk / td,
            nb / td,
            se / td
        );
        // The band: Dirlik's own accuracy on wide-band spectra (2 % of rainflow) plus three
        // standard errors of the rainflow mean over the records (about 0.3 % here), so that
        // the test reflects the statistical error of its reference and not one seed's luck.
        let band = 0.02 + 3.0 * se / td;
        assert!(
            (dk / td - 1.0).abs() < band,
            "{name}: {} (band {band})",
            dk / td
        );
    }
}

#[test]
fn jiao_moan_against_rainflow_on_a_bimodal_spectrum() {
    let psd = bimodal_psd();
    let dt = 0.1;
    let n = 1 << 19;
    let c = SnCurve::parse("m=3,log_a=12.164").unwrap();
    let (td, se) = time_domain_damage(&psd, &c, n, dt, 12);
    let t = n as f64 * dt;
    let (jm, dk, nb) = (
        psd.jiao_moan(&c, t, None),
        psd.dirlik(&c, t),
        psd.narrow_band(&c, t),
    );
    println!(
        "bimodal: JM / rainflow = {:.4}, Dirlik / rainflow = {:.4}, NB / rainflow = {:.4} \
         (rainflow standard error {:.4})",
        jm / td,
        dk / td,
        nb / td,
        se / td
    );
    // Jiao-Moan is far closer than narrow band on such spectra and errs on the safe side:
    // measured JM / rainflow = 1.0030 (standard error 0.0015), so the band is 1 % above
    // rainflow plus three standard errors of the rainflow mean either side (was 0.98-1.10,
    // which a JM 9 % off would have passed).
    let band = 3.0 * se / td;
    assert!(
        jm / td > 1.0 - band && jm / td < 1.01 + band,
        "{} (band {band})",
        jm / td
    );
    assert!((jm / td - 1.0).abs() < (nb / td - 1.0).abs());
}
