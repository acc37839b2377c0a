//! Fatigue studies on the planar model (`fatigue --model planar`): each tendon group's damage
//! against an independent recount of the same records (batch rainflow + the S-N curve on the
//! stress computed here from the section), the design check's worst group, symmetry, and the
//! physics the surge model cannot give (pitch drives the up- and down-wave tendons).

#![allow(clippy::float_cmp)] // exact equalities: the same records, the same bits
use std::f64::consts::PI;
use tlp_surge::case::Case;
use tlp_surge::fatigue::miner::{damage, SECONDS_PER_YEAR};
use tlp_surge::fatigue::planar_study::run_planar;
use tlp_surge::fatigue::rainflow::{rainflow, Residue};
use tlp_surge::fatigue::study::{Study, StudySettings};
use tlp_surge::model::TendonModel;
use tlp_surge::planar::sea::{PlanarSimulator, WaveSet};
use tlp_surge::sea::task_seed;
use tlp_surge::sea::Phases;

fn mit() -> Case {
    Case::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp-planar.toml"
    ))
    .unwrap()
}

fn settings(seeds: usize, duration: f64) -> StudySettings {
    StudySettings {
        origin: "mit-nrel-5mw-tlp-planar.toml".into(),
        tendon: TendonModel::SetDown,
        hs: Some(6.0),
        tp: Some(10.0),
        scatter: None,
        seeds,
        duration_s: Some(duration),
        sn_curve: None,
        dff: None,
        study_seed: 3,
    }
}

/// Every group's annual damage equals the recount of the same records done here: the record
/// simulated directly, the tension series kept, counted by the batch `rainflow`, converted to
/// MPa with the section area computed from D and t here, damaged by `miner::damage`, and
/// averaged over the seeds and scaled to a year by hand.
#[test]
fn each_tendon_damage_is_the_recount_of_its_records() {
    let case = mit();
    let (seeds, duration) = (2, 900.0);
    let study = Study::new(case.study_input(), settings(seeds, duration)).unwrap();
    let planar = case.planar().unwrap();
    let result = run_planar(&study, planar, &|| {}).unwrap();
    assert_eq!(result.records, seeds);
    assert_eq!(result.tendons.len(), 4);

    let area = PI * (0.127f64.powi(2) - (0.127f64 - 2.0 * 0.02196).powi(2)) / 4.0;
    let sea_case = case.sea_case().unwrap();
    let mut sums = [0.0f64; 4];
    let mut tmax = [f64::NEG_INFINITY; 4];
    for j in 0..seeds {
        let sim = sea_case
            .simulator(TendonModel::SetDown, |s| {
                s.hs_m = Some(6.0);
                s.tp_s = Some(10.0);
                s.duration_s = duration;
            })
            .unwrap();
        let comps = sim.components(&Phases::Seed(task_seed(3, 0, j))).unwrap();
        let psim = PlanarSimulator::new(
            planar.clone(),
            sim.sea().clone(),
            sea_case.settings().transient,
        );
        let mut series: Vec<Vec<f64>> = vec![Vec::new(); 4];
        psim.stream(&WaveSet::of(&comps), Some(&comps), &mut |s| {
            for (g, &x) in s.tension.iter().enumerate() {
                series[g].push(x * 1e-6 / area);
                tmax[g] = tmax[g].max(x);
            }
        })
        .unwrap();
        for g in 0..4 {
            let cycles = rainflow(&series[g], Residue::Half).unwrap();
            sums[g] += damage(&cycles, &study.stress.curve);
        }
    }
    for (g, t) in result.tendons.iter().enumerate() {
        assert!((t.steel_area_m2 - area).abs() <= 1e-15 * area, "{}", t.name);
        let annual = sums[g] / seeds as f64 * SECONDS_PER_YEAR / duration;
        let rel = (t.result.check.annual_damage - annual).abs() / annual;
        // streaming and batch counts extract the same cycles; the sums differ in order only
        assert!(
            rel < 1e-12,
            "{}: {} vs {annual} ({rel:e})",
            t.name,
            t.result.check.annual_damage
        );
        assert_eq!(t.tension_max, tmax[g], "{}", t.name);
        assert!(
            (t.result.check.life_years - 1.0 / annual).abs() <= 1e-12 / annual,
            "{}",
            t.name
        );
    }
    // the worst group decides: largest annual damage
    let worst = result
        .tendons
        .iter()
        .map(|t| t.result.check.annual_damage)
        .fold(0.0, f64::max);
    assert_eq!(result.worst().result.check.annual_damage, worst);
    // port and starboard (x = 0, y = ±27 m) see the same tension exactly: pitch and heave
    // move them alike, and the model is planar
    assert_eq!(
        result.tendons[1].result.check.annual_damage,
        result.tendons[3].result.check.annual_damage
    );
    // pitch drives the up- and down-wave tendons: each of them accumulates more damage
    // than the tendons on the pitch axis
    for g in [0, 2] {
        assert!(
            result.tendons[g].result.check.annual_damage
                > 2.0 * result.tendons[1].result.check.annual_damage,
            "{}",
            result.tendons[g].name
        );
    }
}

/// The planar study's records are those of the surge study (same seeds, same waves): the
/// planar tendon damage is far above the surge model's, whose set-down tension hardly moves
/// (issue 20: about 7 kN of 3.83 MN), and a study is reproducible bit for bit.
#[test]
fn planar_damage_dwarfs_the_surge_models_and_repeats_bit_for_bit() {
    let case = mit();
    let study = Study::new(case.study_input(), settings(1, 600.0)).unwrap();
    let planar = case.planar().unwrap();
    let a = run_planar(&study, planar, &|| {}).unwrap();
    let b = run_planar(&study, planar, &|| {}).unwrap();
    assert_eq!(a, b);
    let surge_tasks = study
        .run(tlp_surge::fatigue::study::Shard::WHOLE, &|| {})
        .unwrap();
    let surge = tlp_surge::fatigue::study::aggregate(&study.config, &surge_tasks).unwrap();
    let ratio = a.worst().result.check.annual_damage / surge.check.annual_damage;
    assert!(ratio > 100.0, "planar / surge damage = {ratio}");
}
