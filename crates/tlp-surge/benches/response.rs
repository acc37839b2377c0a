//! Criterion benchmarks of the frequency-response analysis on NLvib's Duffing example.
//! The comparison with numpy/scipy is `bench/compare-response-numpy.sh`.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, Criterion};
use tlp_surge::response::stability::{Hill, HillMethod};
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
    // one point on the upper branch and one on the middle (unstable) branch, by each method
    let upper = &r.curve[r.curve.len() / 3];
    let middle = r.curve.iter().find(|p| !p.stable).unwrap();
    for (name, method) in [
        ("newton", HillMethod::Newton),
        ("determinant", HillMethod::Determinant),
        ("eigenvalues", HillMethod::Eigenvalues),
    ] {
        let mut hill = Hill::new(&osc, 13, 1).unwrap().with_method(method);
        for (branch, p) in [("upper", upper), ("middle", middle)] {
            c.bench_function(&format!("response/hill_{name}_{branch}_point_h13"), |b| {
                b.iter(|| hill.multipliers(&basis, &p.coeffs, p.omega).unwrap())
            });
        }
    }
}

criterion_group!(benches, frc);
criterion_main!(benches);
