//! The surge record's two time steppings (`sea::stepping::Stepping`): `double-step` (RK4 of
//! 2Δt on forcing at Δt, odd samples by cubic Hermite) against `output-step` (RK4 of Δt on
//! forcing at Δt/2) and against a fine reference (`output-step` at Δt/4, read at the same
//! times), on the MIT/NREL case (set-down tendons, JONSWAP Hs 6 m, Tp 10 s).
use tlp_surge::fatigue::miner::MinerSum;
use tlp_surge::fatigue::rainflow::{RainflowCounter, Residue};
use tlp_surge::fatigue::study::TendonStress;
use tlp_surge::model::TendonModel;
use tlp_surge::sea::stepping::Stepping;
use tlp_surge::sea::{Phases, SeaSimulator, Transient};

fn simulator(duration: f64, dt: f64, transient: Transient, stepping: Stepping) -> SeaSimulator {
    let case = tlp_surge::samples::mit_nrel_case();
    case.sea_case()
        .unwrap()
        .simulator(TendonModel::SetDown, |s| {
            s.hs_m = Some(6.0);
            s.tp_s = Some(10.0);
            s.duration_s = duration;
            s.dt_s = dt;
            s.transient = transient;
        })
        .unwrap()
        .with_stepping(stepping)
}

fn damage(tension: &[f64]) -> f64 {
    let case = tlp_surge::samples::mit_nrel_case();
    let stress = TendonStress::new(&Default::default(), case.platform(), None, None).unwrap();
    let mut c = RainflowCounter::new(Residue::Half);
    let mut m = MinerSum::with_scale(&stress.curve, stress.mpa_per_newton());
    for &x in tension {
        c.push(x, &mut m).unwrap();
    }
    c.finish(&mut m);
    m.damage()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Issue 23.1: `fatigue`'s records (double-step, the default) give the damage of today's
/// (output-step) records on the same seeds within 1e-4; measured: at most 1.9e-5 per
/// 3-hour record over 64 seeds, 8.8e-6 on their sum. Both start their window at the same time
/// (the default window, an odd number of steps for some seeds).
#[test]
fn double_step_damage_is_output_steps_within_1e_4() {
    let mut fine = simulator(10800.0, 0.1, Transient::Default, Stepping::OutputStep);
    let mut fast = simulator(10800.0, 0.1, Transient::Default, Stepping::DoubleStep);
    let (mut sum_a, mut sum_b, mut worst) = (0.0, 0.0, 0.0f64);
    // the records of `fatigue --hs 6 --tp 10` (study seed 1): with the window started Δt
    // late on odd windows (the start-up residual then differs), records 0 and 5 move by 2e-3
    for j in 0..8 {
        let p = Phases::Seed(tlp_surge::sea::task_seed(1, 0, j));
        let a = fine.simulate(&p).unwrap();
        let b = fast.simulate(&p).unwrap();
        assert_eq!(
            a.summary.transient_s.to_bits(),
            b.summary.transient_s.to_bits()
        );
        assert_eq!(a.t, b.t);
        let (da, db) = (damage(&a.tension_n), damage(&b.tension_n));
        worst = worst.max((db / da - 1.0).abs());
        sum_a += da;
        sum_b += db;
    }
    assert!(worst < 3e-5, "worst per-record damage difference {worst:e}");
    assert!((sum_b / sum_a - 1.0).abs() < 1e-4);
}

/// The accuracy of each stepping against output-step at Δt/4 (RK4 step 0.025 s), read at the
/// same 0.1 s times, with one start for all (an explicit 1800 s window): measured over 8 seeds,
/// double-step's surge within 2.5e-5 m, tension within 0.11 N (of 3.8 MN) and damage within
/// 1.1e-5; output-step's within 2.6e-6 m, 0.01 N and 2.7e-7 (examples/stepping_accuracy.rs).
#[test]
fn both_steppings_match_a_fine_reference() {
    let tr = Transient::Seconds(1800.0);
    let mut reference = simulator(10800.0, 0.025, tr, Stepping::OutputStep);
    let mut fine = simulator(10800.0, 0.1, tr, Stepping::OutputStep);
    let mut fast = simulator(10800.0, 0.1, tr, Stepping::DoubleStep);
    for seed in [1, 6] {
        let p = Phases::Seed(seed);
        let r = reference.simulate(&p).unwrap();
        let rx: Vec<f64> = r.surge.iter().step_by(4).copied().collect();
        let rt: Vec<f64> = r.tension_n.iter().step_by(4).copied().collect();
        let d_ref = damage(&rt);
        let a = fine.simulate(&p).unwrap();
        let b = fast.simulate(&p).unwrap();
        assert!(max_diff(&a.surge, &rx) < 3e-6);
        assert!(max_diff(&a.tension_n, &rt) < 0.012);
        assert!((damage(&a.tension_n) / d_ref - 1.0).abs() < 4e-7);
        let ex = max_diff(&b.surge, &rx);
        let et = max_diff(&b.tension_n, &rt);
        let ed = (damage(&b.tension_n) / d_ref - 1.0).abs();
        assert!(ex < 3e-5, "seed {seed}: surge error {ex:e} m");
        assert!(et < 0.13, "seed {seed}: tension error {et:e} N");
        assert!(ed < 1.3e-5, "seed {seed}: damage error {ed:e}");
    }
}

/// double-step converges at fourth order in the step at the step ends and at the Hermite
/// midpoints alike (errors against output-step at 0.025 s over a 600 s record, for output
/// steps of 0.4, 0.2 and 0.1 s; the midpoints' error stays within twice the ends').
#[test]
fn double_step_converges_at_fourth_order_ends_and_midpoints() {
    let tr = Transient::Seconds(800.0);
    let mut reference = simulator(600.0, 0.025, tr, Stepping::OutputStep);
    let p = Phases::Seed(3);
    let r = reference.simulate(&p).unwrap();
    let mut errs = Vec::new();
    for dt in [0.4, 0.2, 0.1] {
        let every = (dt / 0.025_f64).round() as usize;
        let b = simulator(600.0, dt, tr, Stepping::DoubleStep)
            .simulate(&p)
            .unwrap();
        let (mut ends, mut mids) = (0.0f64, 0.0f64);
        for (i, x) in b.surge.iter().enumerate() {
            let e = (x - r.surge[i * every]).abs();
            if i % 2 == 0 {
                ends = ends.max(e);
            } else {
                mids = mids.max(e);
            }
        }
        assert!(
            mids < 2.0 * ends,
            "dt {dt}: midpoints {mids:e}, ends {ends:e}"
        );
        errs.push((dt, ends.max(mids)));
    }
    let (x, y): (Vec<f64>, Vec<f64>) = errs.iter().map(|(h, e)| (h.ln(), e.ln())).unzip();
    let mx = x.iter().sum::<f64>() / 3.0;
    let my = y.iter().sum::<f64>() / 3.0;
    let slope = x
        .iter()
        .zip(&y)
        .map(|(a, b)| (a - mx) * (b - my))
        .sum::<f64>()
        / x.iter().map(|a| (a - mx).powi(2)).sum::<f64>();
    assert!(slope > 3.3 && slope < 4.7, "order {slope}: {errs:?}");
}

/// The tension-only stream (what `fatigue` runs) gives `stream`'s tensions bit for bit, for
/// both steppings.
#[test]
fn tension_stream_is_the_records_tension() {
    for stepping in [Stepping::OutputStep, Stepping::DoubleStep] {
        let mut sim = simulator(600.0, 0.1, Transient::Default, stepping);
        let p = Phases::Seed(2);
        let rec = sim.simulate(&p).unwrap();
        let mut t = Vec::new();
        sim.stream_tension(&p, &mut |x| t.push(x)).unwrap();
        assert!(t == rec.tension_n, "{stepping:?}");
    }
}

#[test]
fn stepping_names_parse_back() {
    for s in [Stepping::OutputStep, Stepping::DoubleStep] {
        assert_eq!(s.name().parse::<Stepping>().unwrap(), s);
    }
    let e = "rk4".parse::<Stepping>().unwrap_err().to_string();
    assert!(e.contains("output-step or double-step"), "{e}");
}
