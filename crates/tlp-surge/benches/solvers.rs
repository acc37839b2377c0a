//! Criterion benchmarks on the canonical cases: RK4, DOP853, the HPM response and the spectrum.
//!
//! Run with `cargo bench -p tlp-surge`; CI only compiles them. Ratios against a C loop and
//! against scipy are measured by the scripts in `bench/`.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use tlp_surge::case::Case;
use tlp_surge::eom::{State, SurgeEquation};
use tlp_surge::model::TendonModel;
use tlp_surge::samples;
use tlp_surge::solve::hpm::free::HpmFree;
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::{OutputGrid, Response};
use tlp_surge::spectral::{Procedure, SpectrumAnalyzer, Window};

fn integrators(c: &mut Criterion) {
    let duffing = samples::paper_free();
    let eom = duffing.equation();
    let initial = samples::paper_free_state();
    let grid = OutputGrid::new(100.0, 0.01).unwrap();
    let rk4 = IntegratorConfig {
        method: Method::Rk4,
        dt: 0.01,
        ..IntegratorConfig::default()
    };
    c.bench_function("rk4 paper free, 1e4 steps, 100 s", |b| {
        b.iter(|| integrate(black_box(&eom), initial, &grid, &rk4).unwrap())
    });
    let long = OutputGrid::new(1000.0, 0.01).unwrap();
    let dop = IntegratorConfig {
        method: Method::Dop853,
        rtol: 1e-10,
        atol: 1e-12,
        ..IntegratorConfig::default()
    };
    c.bench_function("dop853 paper free, rtol 1e-10, 1000 s", |b| {
        b.iter(|| integrate(black_box(&eom), initial, &long, &dop).unwrap())
    });
}

/// The three restoring forces side by side inside RK4 on the MIT/NREL 5-MW TLP, free from
/// x = 10 m, 1e4 steps of T/200 (4e4 force evaluations per iteration): divide the time by 4e4
/// for the cost of one evaluation including the RK4 step around it.
fn restoring_forces(c: &mut Criterion) {
    let case = Case::from_toml_str(include_str!("../../../cases/mit-nrel-5mw-tlp.toml")).unwrap();
    let p = case.platform();
    let period = p.natural_period_s();
    let steps = 10_000.0;
    let grid = OutputGrid::new(steps * period / 200.0, steps * period / 2000.0).unwrap();
    let config = IntegratorConfig {
        method: Method::Rk4,
        dt: period / 200.0,
        ..IntegratorConfig::default()
    };
    let initial = State::new(10.0, 0.0).unwrap();
    let mut group = c.benchmark_group("restoring force in rk4, mit-nrel 10 m, 4e4 evaluations");
    let cubic = p.duffing(TendonModel::Geometric).unwrap().equation();
    group.bench_function("cubic", |b| {
        b.iter(|| integrate(black_box(&cubic), initial, &grid, &config).unwrap())
    });
    for model in [TendonModel::Geometric, TendonModel::SetDown] {
        let g = p.restoring(model).unwrap();
        let eom = SurgeEquation::new(g, 0.0, 0.0, 0.0).unwrap();
        group.bench_function(model.name(), |b| {
            b.iter(|| integrate(black_box(&eom), initial, &grid, &config).unwrap())
        });
    }
    group.finish();
}

fn hpm(c: &mut Criterion) {
    let duffing = samples::paper_free();
    let grid = OutputGrid::new(1000.0, 0.01).unwrap();
    let h = HpmFree::new(&duffing, samples::PAPER_FREE_AMPLITUDE).unwrap();
    c.bench_function("hpm free response, 1e5 samples", |b| {
        b.iter(|| black_box(&h).trajectory(&grid))
    });
}

fn spectrum(c: &mut Criterion) {
    let duffing = samples::paper_free();
    let grid = OutputGrid::new(1000.0, 0.01).unwrap();
    let tr = HpmFree::new(&duffing, 1.0).unwrap().trajectory(&grid);
    let mut analyzer = SpectrumAnalyzer::new();
    c.bench_function("amplitude spectrum, Hann, 100001 samples", |b| {
        b.iter(|| {
            analyzer
                .amplitude_spectrum(black_box(&tr.x), tr.output_dt, Window::Hann)
                .unwrap()
        })
    });
    c.bench_function("accurate peaks of x, v, a, 100001 samples", |b| {
        b.iter(|| {
            analyzer
                .peaks(black_box(&tr), Procedure::Accurate, 3)
                .unwrap()
        })
    });
}

criterion_group!(benches, integrators, restoring_forces, hpm, spectrum);
criterion_main!(benches);
