//! Sea-state benchmarks: synthesis of a 3-hour record at 0.1 s (one inverse real FFT, plan
//! reused) against direct summation of a 1000-sample excerpt, and a full 3-hour record
//! simulation (set-down tendons, MIT/NREL case).
//!
//! `cargo bench -p tlp-surge --bench sea -- --warm-up-time 1 --measurement-time 3`

#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tlp_surge::model::TendonModel;
use tlp_surge::sea::*;

fn bench(c: &mut Criterion) {
    let s = Spectrum::new(SpectrumSpec {
        kind: SpectrumKind::Jonswap,
        hs_m: 6.0,
        tp_s: 10.0,
        gamma: Gamma::Dnv,
        renormalise: Renormalise::No,
    })
    .unwrap();
    let grid = Grid::new(10800.0, 0.1).unwrap();
    let comps =
        Components::new(&s, &grid, 4.0, Amplitudes::Deterministic, &Phases::Seed(1)).unwrap();
    let mut syn = Synthesizer::new(grid);
    let mut eta = vec![0.0; grid.len()];
    c.bench_function("sea/synthesis_3h_0.1s_ifft", |b| {
        b.iter(|| {
            syn.elevation(black_box(&comps), &mut eta);
            black_box(eta[17])
        })
    });
    let one = |_: usize, _: f64| realfft::num_complex::Complex64::new(1.0, 0.0);
    c.bench_function("sea/direct_sum_1000_samples", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for j in 0..1000 {
                acc += comps.evaluate(j as f64 * 0.1, &one);
            }
            black_box(acc)
        })
    });
    c.bench_function("sea/components_3h_seeded", |b| {
        b.iter(|| {
            black_box(
                Components::new(&s, &grid, 4.0, Amplitudes::Deterministic, &Phases::Seed(2))
                    .unwrap(),
            )
        })
    });
    let sc = tlp_surge::samples::mit_nrel_case().sea_case().unwrap();
    let mut sim = sc
        .simulator(TendonModel::SetDown, |st| {
            st.duration_s = 10800.0;
            st.dt_s = 0.1;
        })
        .unwrap();
    let mut seed = 0;
    let mut group = c.benchmark_group("sea/record");
    group.sample_size(10);
    group.bench_function("simulate_3h_0.1s_setdown", |b| {
        b.iter(|| {
            seed += 1;
            let mut peak = 0.0f64;
            sim.stream(&Phases::Seed(seed), &mut |s| peak = peak.max(s.tension))
                .unwrap();
            black_box(peak)
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
