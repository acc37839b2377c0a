//! CPU-time check of the sea-state hot paths: run under `time` (user CPU is not inflated by a
//! busy machine the way wall-clock benchmarks are).
//!
//! `time cargo run --release -p tlp-surge --example sea_cpu -- synthesis 1000`
//! `time cargo run --release -p tlp-surge --example sea_cpu -- record 20`
use tlp_surge::model::TendonModel;
use tlp_surge::sea::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map(String::as_str).unwrap_or("synthesis");
    let n: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let sc = tlp_surge::samples::mit_nrel_case()
        .sea_case()
        .expect("shipped case");
    match what {
        "synthesis" => {
            let sea = {
                let mut s = sc.settings().clone();
                s.duration_s = 10800.0;
                s.dt_s = 0.1;
                s.omega_max_rad_s = Some(4.0);
                s.sea_state().expect("valid")
            };
            let comps = Components::new(
                &sea.spectrum,
                &sea.grid,
                sea.omega_max,
                Amplitudes::Deterministic,
                &Phases::Seed(1),
            )
            .expect("valid");
            let mut syn = Synthesizer::new(sea.grid);
            let mut eta = vec![0.0; sea.grid.len()];
            let mut acc = 0.0;
            for _ in 0..n {
                syn.elevation(&comps, &mut eta);
                acc += eta[7];
            }
            println!("{n} syntheses of {} samples ({acc})", eta.len());
        }
        _ => {
            let mut sim = sc
                .simulator(TendonModel::SetDown, |s| {
                    s.duration_s = 10800.0;
                    s.dt_s = 0.1;
                })
                .expect("valid");
            let mut peak = 0.0f64;
            for seed in 0..n {
                let s = sim
                    .stream(&Phases::Seed(seed), &mut |s| peak = peak.max(s.tension))
                    .expect("runs");
                if seed == 0 {
                    println!(
                        "steps per record {}, transient {} s",
                        s.steps, s.transient_s
                    );
                }
            }
            println!("{n} records, peak tension {peak} N");
        }
    }
}
