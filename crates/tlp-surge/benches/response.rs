//! Criterion benchmarks of the frequency-response analysis on NLvib's Duffing example.
//! The comparison with numpy/scipy is `bench/compare-response-numpy.sh`.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use tlp_surge::response::stability::Hill;
use tlp_surge::response::{frequency_response, Basis, FrcConfig, Harmonics, Oscillator};
use tlp_surge::samples;

fn frc(c: &mut Criterion) {
    let osc = Oscillator::from_duffing(&samples::nlvib_duffing());
    let mut config = FrcConfig::new(0.5, 1.6);
    config.harmonics = Harmonics::Fixed(13);
    config.backbone_points = 0;
    config.floquet_check = false;
    c.bench_function("response/nlvib_h13_curve_folds_peaks_hill", |b| {
        b.iter(|| frequency_response(&osc, &config).unwrap())
    });
    let r = frequency_response(&osc, &config).unwrap();
    let basis = Basis::odd(13).unwrap();
    let mut hill = Hill::new(&osc, 13, 1).unwrap();
    let p = &r.curve[r.curve.len() / 2];
    c.bench_function("response/hill_one_point_h13", |b| {
        b.iter(|| hill.multipliers(&basis, &p.coeffs, p.omega).unwrap())
    });
}

criterion_group!(benches, frc);
criterion_main!(benches);
