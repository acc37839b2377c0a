//! Fatigue studies on a Gaussian tension source synthesised from a PSD: thread-count and shard
//! independence bit for bit, the merge's refusals, the long-term sum, spectral agreement, the
//! portable seeds; and one short record of the irregular-sea model.

use std::f64::consts::PI;
use tlp_surge::fatigue::miner::SECONDS_PER_YEAR;
use tlp_surge::fatigue::sn::SnCurve;
use tlp_surge::fatigue::spectral::GaussianRecords;
use tlp_surge::fatigue::spectral::StressPsd;
use tlp_surge::fatigue::study::{
    aggregate, merge_shards, run_task_list, run_tasks, FatigueSpec, RecordSource, Scatter,
    SeaStateEntry, SeaTensionSource, Shard, ShardFile, StudyCase, StudyConfig, TendonStress,
    TensionSimulator,
};
use tlp_surge::fatigue::FatigueError;
use tlp_surge::sea::{mix64, task_seed};

const AREA_M2: f64 = 0.01; // 1 MPa per 10 kN
const T0_N: f64 = 3.8e6;

/// A tension PSD [N² s/rad]: PM shape at Tp, standard deviation 12 kN per metre of Hs.
fn tension_psd(hs: f64, tp: f64) -> StressPsd {
    let wp = 2.0 * PI / tp;
    let omega: Vec<f64> = (0..300)
        .map(|i| 0.3 * wp + 3.0 * wp * i as f64 / 299.0)
        .collect();
    let shape: Vec<f64> = omega
        .iter()
        .map(|&w| w.powi(-5) * (-1.25 * (wp / w).powi(4)).exp())
        .collect();
    let m0 = StressPsd::new(omega.clone(), shape.clone())
        .unwrap()
        .moments()
        .m0;
    let sigma = 12e3 * hs;
    let s = shape.iter().map(|v| v * sigma * sigma / m0).collect();
    StressPsd::new(omega, s).unwrap()
}

/// Gaussian tension records sampled every `0` seconds.
struct Gauss(f64);
struct GaussSim(GaussianRecords);

impl TensionSimulator for GaussSim {
    fn stream(&mut self, seed: u64, sink: &mut dyn FnMut(f64)) -> Result<(), String> {
        for x in self.0.record(seed) {
            sink(T0_N + x);
        }
        Ok(())
    }
}

impl RecordSource for Gauss {
    fn simulator(
        &self,
        state: &SeaStateEntry,
        duration_s: f64,
    ) -> Result<Box<dyn TensionSimulator>, String> {
        let n = (duration_s / self.0).round() as usize;
        let syn = GaussianRecords::new(&tension_psd(state.hs, state.tp), n, self.0)
            .map_err(|e| e.to_string())?;
        Ok(Box::new(GaussSim(syn)))
    }
}

fn stress() -> TendonStress {
    TendonStress {
        area_m2: AREA_M2,
        curve: SnCurve::parse("DNV-RP-C203:2016:D:seawater-cp").unwrap(),
        dff: 10.0,
        design_life_years: 20.0,
    }
}

fn config(states: Vec<SeaStateEntry>, seeds: usize, duration_s: f64) -> StudyConfig {
    let s = stress();
    StudyConfig {
        source: "gaussian test source".to_string(),
        program_version: env!("CARGO_PKG_VERSION").to_string(),
        case: StudyCase {
            platform: Default::default(),
            sea: Default::default(),
            fatigue: None,
        },
        tendon_model: "gaussian".to_string(),
        sea_states: states,
        seeds,
        study_seed: 2026,
        duration_s,
        sn_curve: s.curve.name().to_string(),
        scf: s.curve.scf(),
        thickness_factor: s.curve.thickness_factor(),
        area_m2: s.area_m2,
        dff: s.dff,
        design_life_years: s.design_life_years,
        planar: None,
        stepping: None,
    }
}

fn scatter() -> Vec<SeaStateEntry> {
    Scatter::parse(
        "hs,tp,probability\n2,7,0.5\n4,9,0.3\n6,11,0.15\n8,12,0.05\n",
        false,
    )
    .unwrap()
    .states()
    .to_vec()
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

/// A source that counts the simulators it builds.
struct Counting<'a>(&'a Gauss, &'a std::sync::atomic::AtomicUsize);

impl RecordSource for Counting<'_> {
    fn simulator(
        &self,
        state: &SeaStateEntry,
        duration_s: f64,
    ) -> Result<Box<dyn TensionSimulator>, String> {
        self.1.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        self.0.simulator(state, duration_s)
    }
}

#[test]
fn the_seeds_of_one_sea_state_share_a_simulator_and_give_the_whole_studys_results() {
    // One task of a distributed study (issue 23.4): every seed of a sea state, on one
    // simulator per worker thread, bit for bit the results the whole study gives them.
    let cfg = config(scatter(), 5, 600.0);
    let s = stress();
    let whole = pool(1)
        .install(|| run_tasks(&cfg, &s, &Gauss(0.2), Shard::WHOLE, &|| {}))
        .unwrap();
    let built = std::sync::atomic::AtomicUsize::new(0);
    let source = Counting(&Gauss(0.2), &built);
    for i in 0..cfg.sea_states.len() {
        let tasks: Vec<usize> = (i * cfg.seeds..(i + 1) * cfg.seeds).collect();
        let part = pool(1)
            .install(|| run_task_list(&cfg, &s, &source, &tasks, &|| {}))
            .unwrap();
        assert_eq!(part, whole[i * cfg.seeds..(i + 1) * cfg.seeds]);
        assert_eq!(built.load(std::sync::atomic::Ordering::Relaxed), i + 1);
    }
    let e = run_task_list(&cfg, &s, &source, &[cfg.tasks()], &|| {}).unwrap_err();
    assert!(
        e.to_string().contains("outside the study's 20 tasks"),
        "{e}"
    );
}

#[test]
fn result_is_independent_of_threads_and_shards_bit_for_bit() {
    let cfg = config(scatter(), 5, 1200.0);
    let s = stress();
    let one = pool(1)
        .install(|| run_tasks(&cfg, &s, &Gauss(0.2), Shard::WHOLE, &|| {}))
        .unwrap();
    let two = pool(2)
        .install(|| run_tasks(&cfg, &s, &Gauss(0.2), Shard::WHOLE, &|| {}))
        .unwrap();
    assert_eq!(one, two);
    let whole = aggregate(&cfg, &one).unwrap();
    // Three shards, merged in any order.
    let shards: Vec<ShardFile> = (0..3)
        .map(|k| {
            let shard = Shard { index: k, count: 3 };
            let r = pool(2)
                .install(|| run_tasks(&cfg, &s, &Gauss(0.2), shard, &|| {}))
                .unwrap();
            // Through JSON, as on disk.
            let text = serde_json::to_string(&ShardFile::new(&cfg, shard, &r, 1.0)).unwrap();
            serde_json::from_str(&text).unwrap()
        })
        .collect();
    for order in [[0, 1, 2], [2, 0, 1], [1, 2, 0]] {
        let given: Vec<ShardFile> = order.iter().map(|&k| shards[k].clone()).collect();
        let (merged, core_s) = merge_shards(&given).unwrap();
        assert_eq!(merged, whole);
        assert_eq!(
            merged.check.annual_damage.to_bits(),
            whole.check.annual_damage.to_bits()
        );
        assert!((core_s - 3.0).abs() < 1e-12);
    }
    // Missing, duplicate and foreign shards are errors, not a smaller damage.
    let err = merge_shards(&shards[..2]).unwrap_err().to_string();
    assert!(err.contains("missing shard(s) 2/3"), "{err}");
    let dup = vec![shards[0].clone(), shards[1].clone(), shards[1].clone()];
    assert!(merge_shards(&dup)
        .unwrap_err()
        .to_string()
        .contains("given twice"));
    let mut foreign = shards[2].clone();
    foreign.config.dff = 3.0; // another study with the same tasks
    foreign.fingerprint = foreign.config.fingerprint();
    foreign.checksum = foreign.results_checksum();
    let mixed = vec![shards[0].clone(), shards[1].clone(), foreign];
    assert!(merge_shards(&mixed)
        .unwrap_err()
        .to_string()
        .contains("different study"));
    let mut tampered = shards[2].clone();
    tampered.tasks[0].damage_bits ^= 1;
    tampered.config.study_seed += 1; // same fingerprint string, other config
    let t = vec![shards[0].clone(), shards[1].clone(), tampered];
    assert!(merge_shards(&t).is_err());
    assert!(merge_shards(&[]).is_err());
}

#[test]
fn long_term_sum_and_per_seed_spread() {
    let cfg = config(scatter(), 4, 1200.0);
    let s = stress();
    let tasks = pool(2)
        .install(|| run_tasks(&cfg, &s, &Gauss(0.2), Shard::WHOLE, &|| {}))
        .unwrap();
    let r = aggregate(&cfg, &tasks).unwrap();
    assert_eq!(r.records, 16);
    let mut annual = 0.0;
    for (i, ss) in r.sea_states.iter().enumerate() {
        let d: Vec<f64> = ss.seeds.iter().map(|t| t.damage).collect();
        let mean = d.iter().sum::<f64>() / 4.0;
        let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 3.0;
        assert!((ss.damage_mean - mean).abs() <= 1e-15 * mean);
        assert!((ss.damage_std - var.sqrt()).abs() <= 1e-12 * mean);
        for (j, t) in ss.seeds.iter().enumerate() {
            assert_eq!(t.seed, task_seed(2026, i, j));
            assert!(t.tension_max > T0_N);
        }
        annual += ss.state.probability * mean;
    }
    annual *= SECONDS_PER_YEAR / 1200.0;
    assert!((r.check.annual_damage - annual).abs() <= 1e-14 * annual);
    assert!((r.check.life_years * r.check.annual_damage - 1.0).abs() < 1e-15);
    assert_eq!(r.check.passes, 10.0 * r.check.annual_damage * 20.0 <= 1.0);
    // Damage grows with Hs.
    for w in r.sea_states.windows(2) {
        assert!(w[1].damage_mean > w[0].damage_mean);
    }
}

#[test]
fn study_damage_agrees_with_spectral_damage() {
    // One sea state, 3-hour records at 0.1 s: the study's mean record damage against Dirlik on
    // the stress PSD (tension PSD / A², in MPa²) within 2 % (m = 3: Dirlik is within 1 % of
    // rainflow on such spectra, tests/fatigue.rs).
    let hs = 6.0;
    let tp = 10.0;
    let mut cfg = config(
        vec![Scatter::single(hs, tp).unwrap().states()[0]],
        16,
        10800.0,
    );
    let mut s = stress();
    s.curve = SnCurve::parse("m=3,log_a=12.164").unwrap();
    cfg.sn_curve = s.curve.name().to_string();
    let tasks = pool(2)
        .install(|| run_tasks(&cfg, &s, &Gauss(0.1), Shard::WHOLE, &|| {}))
        .unwrap();
    let r = aggregate(&cfg, &tasks).unwrap();
    let t = tension_psd(hs, tp);
    let k = (1e-6 / AREA_M2).powi(2);
    let stress_psd = StressPsd::new(
        t.omega().to_vec(),
        t.values().iter().map(|v| v * k).collect(),
    )
    .unwrap();
    let dk = stress_psd.dirlik(&s.curve, 10800.0);
    let ratio = r.sea_states[0].damage_mean / dk;
    println!("study / Dirlik = {ratio:.4}");
    assert!((ratio - 1.0).abs() < 0.02, "{ratio}");
}

#[test]
fn scatter_and_shard_refusals() {
    let e = Scatter::parse("2,7,0.5\n4,9,0.3\n", false).unwrap_err();
    assert!(e.to_string().contains("sum to 0.8"), "{e}");
    assert!(Scatter::parse("2,7,0.5\n4,9,0.5000001\n", false).is_ok());
    assert!(Scatter::parse("2,7,0.5\n4,9,0.500002\n", false).is_err());
    assert!(Scatter::parse("2,-7,1\n", false).is_err());
    assert!(Scatter::parse("2,7\n", false).is_err());
    assert!(Scatter::parse("", false).is_err());
    let toml = "[[sea_state]]\nhs_m = 2.0\ntp_s = 7.0\nprobability = 0.25\n\
                [[sea_state]]\nhs_m = 3.0\ntp_s = 8.0\nprobability = 0.75\n";
    assert_eq!(Scatter::parse(toml, true).unwrap().states().len(), 2);
    for bad in [
        "3/3",
        "4/3",
        "a/3",
        "1",
        "0/0",
        "-1/2",
        "0/1000001",
        "0/18446744073709551615",
    ] {
        assert!(
            matches!(Shard::parse(bad), Err(FatigueError::Shard { .. })),
            "{bad}"
        );
    }
    assert_eq!(Shard::parse("2/3").unwrap(), Shard { index: 2, count: 3 });
    let max = Shard::parse("999999/1000000").unwrap();
    assert_eq!((max.owned(10), max.owned(1_000_000)), (0, 1));
    let s = Shard { index: 1, count: 3 };
    let owned: Vec<usize> = (0..s.owned(8)).map(|k| s.task(k)).collect();
    assert_eq!(owned, (0..8).filter(|&t| s.owns(t)).collect::<Vec<_>>());
}

#[test]
fn seeds_are_portable() {
    // Values from an independent Python implementation of the same formulas.
    assert_eq!(mix64(0x9e37_79b9_7f4a_7c15), 0xe220_a839_7b1d_cdaf); // SplitMix64(0)'s first
    assert_eq!(task_seed(1, 0, 0), 14_111_765_311_180_910_790);
    assert_eq!(task_seed(1, 2, 3), 7_740_764_716_603_530_029);
    assert_eq!(task_seed(20_261_215, 7, 99), 16_404_346_449_108_239_357);
}

#[test]
fn tendon_stress_from_a_case_fatigue_section() {
    let case = tlp_surge::samples::mit_nrel_case();
    let spec = FatigueSpec::default();
    let s = TendonStress::new(&spec, case.platform(), None, None).unwrap();
    assert!((s.area_m2 - 1.5e9 / 2.1e11).abs() < 1e-15);
    assert_eq!(s.curve.name(), "DNV-RP-C203:2016:D:seawater-cp");
    let spec = FatigueSpec {
        steel_area_m2: Some(0.02),
        scf: Some(1.2),
        thickness_mm: Some(50.0),
        ..FatigueSpec::default()
    };
    let s = TendonStress::new(&spec, case.platform(), Some("m=3,log_a=12"), Some(3.0)).unwrap();
    assert!((s.mpa_per_newton() - 5e-5).abs() < 1e-18);
    assert!((s.curve.stress_factor() - 1.2).abs() < 1e-15); // k = 0 for a custom curve
    assert!((s.dff - 3.0).abs() < 1e-15);
    let bad = FatigueSpec {
        scf: Some(0.5),
        ..FatigueSpec::default()
    };
    assert!(TendonStress::new(&bad, case.platform(), None, None).is_err());
    assert!(TendonStress::new(&spec, case.platform(), None, Some(0.5)).is_err());
}

#[test]
fn one_short_record_of_the_sea_model() {
    // The irregular-sea model as a record source (600 s, so the test stays fast).
    let case = tlp_surge::samples::mit_nrel_case();
    let sea = case.sea_case().unwrap();
    let source = SeaTensionSource::new(sea, tlp_surge::model::TendonModel::SetDown);
    let s = TendonStress::new(&FatigueSpec::default(), case.platform(), None, None).unwrap();
    let mut cfg = config(
        vec![Scatter::single(6.0, 10.0).unwrap().states()[0]],
        2,
        600.0,
    );
    cfg.area_m2 = s.area_m2;
    let tasks = pool(2)
        .install(|| run_tasks(&cfg, &s, &source, Shard::WHOLE, &|| {}))
        .unwrap();
    let r = aggregate(&cfg, &tasks).unwrap();
    for t in &r.sea_states[0].seeds {
        assert!(t.damage > 0.0 && t.damage.is_finite());
        assert!(t.tension_max > case.platform().pretension_n());
    }
    let (d0, d1) = (
        r.sea_states[0].seeds[0].damage,
        r.sea_states[0].seeds[1].damage,
    );
    assert!((d0 - d1).abs() > 1e-6 * d0, "two seeds, two records");
}

/// Issue 17 item 1: the fingerprint covers the case's content and every setting, not the
/// path; a shard's results are checksummed and must be finite, their decimals equal to their
/// bits and their seeds the study's.
#[test]
fn fingerprint_over_content_and_checked_shard_results() {
    use tlp_surge::case::Case;
    use tlp_surge::fatigue::study::{Study, StudySettings};
    use tlp_surge::model::TendonModel;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp.toml"
    ))
    .unwrap();
    let settings = |origin: &str| StudySettings {
        origin: origin.to_string(),
        tendon: TendonModel::SetDown,
        hs: None,
        tp: None,
        scatter: None,
        seeds: 2,
        duration_s: Some(300.0),
        sn_curve: None,
        dff: None,
        study_seed: 1,
    };
    let case = Case::from_toml_str(&text).unwrap();
    let a = Study::new(case.study_input(), settings("case.toml"))
        .unwrap()
        .config;
    let b = Study::new(case.study_input(), settings("./case.toml"))
        .unwrap()
        .config;
    assert_ne!(a.source, b.source);
    assert_eq!(
        a.fingerprint(),
        b.fingerprint(),
        "the path is not the study"
    );
    // Comments and layout are not content either.
    let spaced = Case::from_toml_str(&text.replace("hs_m = 6.0", "hs_m   =   6.0 # six")).unwrap();
    let c = Study::new(spaced.study_input(), settings("x"))
        .unwrap()
        .config;
    assert_eq!(a.fingerprint(), c.fingerprint());
    // Content, every setting and the version are.
    let edited =
        Case::from_toml_str(&text.replace("omega_max_rad_s = 4.0", "omega_max_rad_s = 3.5"))
            .unwrap();
    let d = Study::new(edited.study_input(), settings("case.toml"))
        .unwrap()
        .config;
    assert_ne!(a.fingerprint(), d.fingerprint());
    assert_eq!(
        a.differences(&d, 4),
        vec!["case.sea.sea.omega_max_rad_s: 4.0 vs 3.5".to_string()]
    );
    type Edit = Box<dyn Fn(&mut StudySettings)>;
    let variants: Vec<Edit> = vec![
        Box::new(|s| s.seeds = 3),
        Box::new(|s| s.study_seed = 2),
        Box::new(|s| s.duration_s = Some(301.0)),
        Box::new(|s| s.dff = Some(3.0)),
        Box::new(|s| s.sn_curve = Some("DNV-RP-C203:2016:C1:air".into())),
        Box::new(|s| s.tendon = TendonModel::Geometric),
        Box::new(|s| s.hs = Some(5.0)),
    ];
    for v in &variants {
        let mut s = settings("case.toml");
        v(&mut s);
        let e = Study::new(case.study_input(), s).unwrap().config;
        assert_ne!(a.fingerprint(), e.fingerprint(), "{e:?}");
    }
    let mut v = a.clone();
    v.program_version = "0.0.0".into();
    assert_ne!(a.fingerprint(), v.fingerprint());

    // Shard files: any edit of a result is refused, also with a recomputed checksum when the
    // value is not finite or the seed is not the study's.
    let cfg = config(scatter(), 2, 600.0);
    let shard = Shard { index: 1, count: 2 };
    let r = pool(1)
        .install(|| run_tasks(&cfg, &stress(), &Gauss(0.2), shard, &|| {}))
        .unwrap();
    let good = ShardFile::new(&cfg, shard, &r, 1.0);
    good.verify().unwrap();
    let refused = |f: &ShardFile, needle: &str| {
        let e = f.verify().unwrap_err().to_string();
        assert!(e.contains(needle), "{needle}: {e}");
        assert!(merge_shards(std::slice::from_ref(f)).is_err());
    };
    let mut f = good.clone();
    f.tasks[0].damage_bits += 1;
    refused(&f, "checksum");
    let mut f = good.clone();
    f.tasks[1].seed ^= 1;
    refused(&f, "checksum");
    f.checksum = f.results_checksum();
    refused(&f, "is not the study's seed");
    for bits in [
        f64::NAN.to_bits(),
        f64::INFINITY.to_bits(),
        (-1.0f64).to_bits(),
    ] {
        let mut f = good.clone();
        f.tasks[0].damage_bits = bits;
        f.tasks[0].damage = f64::from_bits(bits);
        f.checksum = f.results_checksum();
        refused(&f, "must be finite");
    }
    let mut f = good.clone();
    f.tasks[0].tension_max *= 2.0;
    refused(&f, "differ from the bits");
    let mut f = good.clone();
    f.tasks.pop();
    f.checksum = f.results_checksum();
    refused(&f, "holds");
    let mut f = good.clone();
    f.shard.count = usize::MAX;
    refused(&f, "<= 1000000");
    let mut f = good.clone();
    f.config.seeds = usize::MAX / 2;
    f.fingerprint = f.config.fingerprint();
    refused(&f, "seeds");
}
