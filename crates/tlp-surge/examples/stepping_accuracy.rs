//! The accuracy of the surge record's time stepping (`sea::stepping::Stepping`), measured
//! against fine references on the MIT/NREL case (set-down tendons, JONSWAP Hs 6 m, Tp 10 s,
//! 3-hour records at 0.1 s output): per seed, the largest surge and tension differences and
//! the Miner damage of the tension record, for
//!
//! - `output-step` at Δt = 0.1 s (RK4 step 0.1 s, forcing at 0.05 s: the reference stepping),
//! - `double-step` at Δt = 0.1 s (RK4 step 0.2 s, forcing at 0.1 s, odd samples by Hermite),
//!
//! each against `output-step` at Δt = 0.025 s (RK4 step 0.025 s) read at every fourth sample
//! (the same times). Every record starts at the same time (an explicit start-up window of
//! 1800 s, a multiple of every step), so the differences are the stepping's alone.
//!
//! Run: `cargo run --release -p tlp-surge --example stepping_accuracy [SEEDS]`.
use tlp_surge::fatigue::miner::MinerSum;
use tlp_surge::fatigue::rainflow::{RainflowCounter, Residue};
use tlp_surge::fatigue::study::TendonStress;
use tlp_surge::model::TendonModel;
use tlp_surge::sea::stepping::Stepping;
use tlp_surge::sea::{Phases, Transient};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(8);
    let case = tlp_surge::samples::mit_nrel_case();
    let sc = case.sea_case()?;
    let stress = TendonStress::new(&Default::default(), case.platform(), None, None)?;
    let sim = |dt: f64, stepping: Stepping| {
        sc.simulator(TendonModel::SetDown, |s| {
            s.hs_m = Some(6.0);
            s.tp_s = Some(10.0);
            s.duration_s = 10800.0;
            s.dt_s = dt;
            s.transient = Transient::Seconds(1800.0);
        })
        .map(|s| s.with_stepping(stepping))
    };
    let mut reference = sim(0.025, Stepping::OutputStep)?;
    let mut methods = [
        ("output-step", sim(0.1, Stepping::OutputStep)?),
        ("double-step", sim(0.1, Stepping::DoubleStep)?),
    ];
    let damage = |t: &[f64]| {
        let mut c = RainflowCounter::new(Residue::Half);
        let mut m = MinerSum::with_scale(&stress.curve, stress.mpa_per_newton());
        for &x in t {
            c.push(x, &mut m).expect("finite");
        }
        c.finish(&mut m);
        m.damage()
    };
    println!("seed  method        max|dx| [m]  max|dT| [N]  damage rel. error");
    let mut worst = [0.0f64; 2];
    let mut sums = [0.0f64; 3];
    for seed in 1..=seeds {
        let p = Phases::Seed(seed);
        let r = reference.simulate(&p)?;
        let rx: Vec<f64> = r.surge.iter().step_by(4).copied().collect();
        let rt: Vec<f64> = r.tension_n.iter().step_by(4).copied().collect();
        let d_ref = damage(&rt);
        sums[0] += d_ref;
        for (k, (name, s)) in methods.iter_mut().enumerate() {
            let rec = s.simulate(&p)?;
            let dx = rec
                .surge
                .iter()
                .zip(&rx)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            let dtn = rec
                .tension_n
                .iter()
                .zip(&rt)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            let d = damage(&rec.tension_n);
            sums[k + 1] += d;
            let rel = d / d_ref - 1.0;
            worst[k] = worst[k].max(rel.abs());
            println!("{seed:4}  {name:12}  {dx:11.3e}  {dtn:11.3e}  {rel:+.3e}");
        }
    }
    println!(
        "worst |damage error| per record: output-step {:.2e}, double-step {:.2e}",
        worst[0], worst[1]
    );
    println!(
        "mean damage error over the seeds: output-step {:+.2e}, double-step {:+.2e}",
        sums[1] / sums[0] - 1.0,
        sums[2] / sums[0] - 1.0
    );
    Ok(())
}
