//! Criterion benchmarks of the fatigue pipeline: rainflow of a 3-hour stress record at 0.1 s
//! (108,000 samples, a Gaussian record synthesised from a PM stress PSD), the same streamed into
//! a Miner sum, and the spectral methods on the PSD.
//!
//! Run with `cargo bench -p tlp-surge --bench fatigue -- --warm-up-time 1 --measurement-time 3`;
//! CI only compiles them. The ratio against fatpack is measured by
//! `bench/fatigue/compare-fatpack.sh`, full-record throughput by
//! `bench/fatigue/records-per-minute.sh`.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::f64::consts::PI;
use tlp_surge::fatigue::miner::MinerSum;
use tlp_surge::fatigue::rainflow::{count_into, rainflow, Residue};
use tlp_surge::fatigue::sn::SnCurve;
use tlp_surge::fatigue::spectral::GaussianRecords;
use tlp_surge::fatigue::spectral::StressPsd;

fn pm_stress_psd() -> StressPsd {
    let wp = 2.0 * PI / 10.0;
    let omega: Vec<f64> = (0..400)
        .map(|i| 0.2 * wp + 4.0 * i as f64 / 399.0)
        .collect();
    let s = omega
        .iter()
        .map(|&w| 900.0 * w.powi(-5) * (-1.25 * (wp / w).powi(4)).exp())
        .collect();
    StressPsd::new(omega, s).expect("valid table")
}

fn fatigue(c: &mut Criterion) {
    let psd = pm_stress_psd();
    let mut syn = GaussianRecords::new(&psd, 108_000, 0.1).expect("valid grid");
    let record = syn.record(1);
    let curve = SnCurve::parse("DNV-RP-C203:2016:D:seawater-cp").expect("known curve");
    c.bench_function("rainflow 3 h record at 0.1 s, cycles collected", |b| {
        b.iter(|| rainflow(black_box(&record), Residue::Half).expect("finite"))
    });
    c.bench_function("rainflow + Miner 3 h record at 0.1 s, streamed", |b| {
        b.iter(|| {
            let mut sum = MinerSum::new(&curve);
            count_into(black_box(&record), Residue::Half, &mut sum).expect("finite");
            sum.damage()
        })
    });
    c.bench_function("synthesise a 3 h Gaussian record at 0.1 s", |b| {
        b.iter(|| syn.record(black_box(7)))
    });
    c.bench_function("narrow band + Dirlik + Jiao-Moan on a 400-row PSD", |b| {
        b.iter(|| {
            let p = black_box(&psd);
            p.narrow_band(&curve, 10800.0)
                + p.dirlik(&curve, 10800.0)
                + p.jiao_moan(&curve, 10800.0, None)
        })
    });
}

criterion_group!(benches, fatigue);
criterion_main!(benches);
