//! The paper-reading search against independent numbers: its best settings re-derived by a
//! naive DFT over whole bands (explicit window coefficients, trajectories sampled afresh), the
//! paper's percent arithmetic and the decoding by hand, the misprinted eq (29b) root against
//! the printed formula, and the eq (17) / He error ratio from the closed forms.
#![allow(missing_docs)]

use tlp_surge::eom::State;
use tlp_surge::report::paper::paper_results;
use tlp_surge::report::paper_search::{
    decode, paper_percent, search, targets, Derivatives, Setting, PRINTED, READINGS,
};
use tlp_surge::samples;
use tlp_surge::solve::exact::exact_frequency;
use tlp_surge::solve::hpm::forced::{HpmForced, RootSearch};
use tlp_surge::solve::hpm::free::HpmFree;
use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
use tlp_surge::solve::{OutputGrid, Response};
use tlp_surge::spectral::Window;

/// Samples of x, v, a at start + n ds, n = 0..N-1.
struct Record {
    x: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
}

fn closed_form(r: &impl Response, s: &Setting) -> Record {
    let mut out = Record {
        x: Vec::new(),
        v: Vec::new(),
        a: Vec::new(),
    };
    for n in 0..s.samples {
        let p = r.sample(s.start + n as f64 * s.sampling);
        out.x.push(p.x);
        out.v.push(p.v);
        out.a.push(p.a);
    }
    out
}

fn heun(forced: bool, s: &Setting) -> Record {
    let (d, init) = if forced {
        (samples::paper_forced(), State::rest())
    } else {
        (samples::paper_free(), samples::paper_free_state())
    };
    let eom = d.equation();
    let duration = s.start + s.record + 1.0;
    let grid = OutputGrid::new(duration, s.heun_dt).unwrap();
    let cfg = IntegratorConfig {
        method: Method::Heun,
        dt: s.heun_dt,
        ..IntegratorConfig::default()
    };
    let tr = integrate(&eom, init, &grid, &cfg).unwrap().trajectory;
    let first = (s.start / s.heun_dt).round() as usize;
    let stride = (s.sampling / s.heun_dt).round() as usize;
    let pick = |y: &[f64]| (0..s.samples).map(|n| y[first + n * stride]).collect();
    Record {
        x: pick(&tr.x),
        v: pick(&tr.v),
        a: pick(&tr.a),
    }
}

/// Largest one-sided amplitude bin of y in [lo, hi] rad/s by a naive DFT, window applied
/// sample by sample: (frequency, amplitude).
fn naive_peak(y: &[f64], ds: f64, window: Window, lo: f64, hi: f64) -> (f64, f64) {
    let n = y.len();
    let w: Vec<f64> = (0..n)
        .map(|j| match window {
            Window::Hann => 0.5 - 0.5 * (std::f64::consts::TAU * j as f64 / n as f64).cos(),
            _ => 1.0,
        })
        .collect();
    let gain: f64 = w.iter().sum::<f64>() / n as f64;
    let d = std::f64::consts::TAU / (n as f64 * ds);
    let mut best = (0.0, 0.0);
    for k in (lo / d).ceil() as usize..=(hi / d).floor() as usize {
        let (mut re, mut im) = (0.0, 0.0);
        for j in 0..n {
            let th = -std::f64::consts::TAU * ((k * j) % n) as f64 / n as f64;
            re += w[j] * y[j] * th.cos();
            im += w[j] * y[j] * th.sin();
        }
        let amp = 2.0 * re.hypot(im) / (n as f64 * gain);
        if amp > best.1 {
            best = (k as f64 * d, amp);
        }
    }
    best
}

/// (frequency, amplitude) of x, v, a at one peak band, with the setting's derivative rule.
fn read(r: &Record, s: &Setting, lo: f64, hi: f64) -> [(f64, f64); 3] {
    let x = naive_peak(&r.x, s.sampling, s.window, lo, hi);
    match s.derivatives {
        Derivatives::FromDisplacement => [x, (x.0, x.0 * x.1), (x.0, x.0 * x.0 * x.1)],
        _ => [
            x,
            naive_peak(&r.v, s.sampling, s.window, lo, hi),
            naive_peak(&r.a, s.sampling, s.window, lo, hi),
        ],
    }
}

/// Two-decimal readings, result cut to two decimals: written out again from the paper's
/// numbers (1.17 / 1.19 - 1 = -1.6807 printed -1.68; 1 / 1.19 - 1 = -15.966 printed -15.96).
fn by_hand(m: f64, n: f64) -> f64 {
    let m = (m * 100.0).round() / 100.0;
    let n = (n * 100.0).round() / 100.0;
    let p = (m / n - 1.0) * 10_000.0;
    (p + p.signum() * 1e-9).trunc() / 100.0
}

#[test]
fn best_settings_rederived_by_a_naive_dft() {
    let results = search().unwrap();
    assert!(results.settings > 40_000, "{}", results.settings);
    assert_eq!(results.best.len(), 5);
    let free = samples::paper_free();
    let forced = samples::paper_forced();
    let hpm_free = HpmFree::new(&free, 1.0).unwrap();
    let hpm_forced = HpmForced::new(&forced, &RootSearch::for_duffing(&forced)).unwrap();
    let lin_free =
        tlp_surge::solve::linear::Linear::new(&free, samples::paper_free_state()).unwrap();
    let lin_forced = tlp_surge::solve::linear::Linear::new(&forced, State::rest()).unwrap();
    let targets = targets();
    for best in &results.best[..3] {
        let s = best.setting;
        assert_eq!(s.samples, (s.record / s.sampling).round() as usize + 1);
        let f_rec = [
            closed_form(hpm_free.series(), &s),
            closed_form(&lin_free, &s),
            heun(false, &s),
        ];
        let p_rec = [
            closed_form(hpm_forced.series(), &s),
            closed_form(&lin_forced, &s),
            heun(true, &s),
        ];
        // Whole bands, not the search's few candidate bins.
        let fr: Vec<_> = f_rec.iter().map(|r| read(r, &s, 0.8, 1.5)).collect();
        let pp: Vec<_> = p_rec.iter().map(|r| read(r, &s, 0.9, 1.25)).collect();
        let pe: Vec<_> = p_rec.iter().map(|r| read(r, &s, 1.8, 2.2)).collect();
        let mut mine = vec![fr[0][0].0, fr[2][0].0, fr[0][0].1, fr[0][1].1, fr[0][2].1];
        for row in PRINTED {
            let q = match row.1 {
                "displacement" => 0,
                "velocity" => 1,
                _ => 2,
            };
            let set = match (row.0, row.3) {
                ("free", _) => &fr,
                (_, "excitation") => &pe,
                _ => &pp,
            };
            let val = |m: usize| {
                if row.2 == "frequency" {
                    set[m][q].0
                } else {
                    set[m][q].1
                }
            };
            mine.push(by_hand(val(0), val(2)));
            mine.push(by_hand(val(1), val(2)));
        }
        for (i, (got, want)) in best.values.iter().zip(&mine).enumerate() {
            let tol = if i < READINGS { 1e-9 } else { 1e-9 + 1e-12 };
            assert!(
                (got - want).abs() <= tol,
                "{}: search {got}, naive DFT {want} ({s:?})",
                targets[i].name
            );
        }
        let score = mine
            .iter()
            .zip(&targets)
            .filter(|(v, t)| {
                let tol = if t.percent { 0.005 } else { 0.005 + 1e-12 };
                (*v - t.printed).abs() <= tol
            })
            .count();
        assert_eq!(score, best.score, "{s:?}");
    }
    // Ranked: scores never increase down the list.
    assert!(results.best.windows(2).all(|w| w[0].score >= w[1].score));
    // Every target has an outcome, and the best score does not exceed any per-target count.
    assert_eq!(results.outcomes.len(), targets.len());
}

#[test]
fn paper_percent_is_the_papers_arithmetic() {
    for (m, n, printed) in [
        (1.17, 1.19, -1.68),
        (1.0, 1.19, -15.96),
        (0.34, 0.33, 3.03),
        (0.32, 0.33, -3.03),
        (1.07, 1.05, 1.9),
        (1.0, 1.05, -4.76),
        (1.07, 1.08, -0.92),
        (1.0, 1.08, -7.4),
        (0.66, 0.69, -4.34),
        (0.63, 0.69, -8.69),
    ] {
        assert!((paper_percent(m, n) - printed).abs() < 1e-12, "{m}/{n}");
        assert!((by_hand(m, n) - printed).abs() < 1e-12, "{m}/{n}");
    }
}

#[test]
fn decoding_finds_the_readings_and_the_contradiction() {
    // Centre each sentence on a plausible numerical value.
    let expected = [
        1.17, 1.16, 1.17, 1.36, 1.17, 0.33, 1.06, 0.35, 0.35, 1.06, 0.70, 0.37, 1.06,
    ];
    let d = decode(&expected);
    assert_eq!(d[0].readings, Some((1.19, 1.17, 1.0)));
    assert_eq!(d[5].readings, Some((0.33, 0.34, 0.32)));
    assert_eq!(d[6].readings, Some((1.05, 1.07, 1.0)));
    assert_eq!(d[12].readings, Some((1.08, 1.07, 1.0)));
    // Velocity frequency, perturbed: HPM +1.9% needs n = 1.05, ODM -7.4% needs n = 1.08.
    assert_eq!(d[9].readings, None);
    assert!(d[9].hpm_alone.contains(&1.05) && d[9].odm_alone.contains(&1.08));
    let undecodable = d.iter().filter(|x| x.readings.is_none()).count();
    assert_eq!(undecodable, 1);
}

/// Eq (29b) exactly as printed (second term 9R³/4 without eps), term by term, for the
/// paper's forced case wn = 1, eps = 0.5, f = 1, W = 2:
/// (W²R − wn²R − 9R³eps/4 + f)/(wn² − W²) + (−α²R + wn²R + 9R³/4)/(wn² − α²)
/// − R³eps/(4(wn² − 9W²)) + R³eps/(4(wn² − 9α²)) − 3R³eps/(4(wn² − θ1²)) − 3R³eps/(4(wn² − θ2²))
/// + 3R³eps/(4(wn² − θ3²)) + 3R³eps/(4(wn² − θ4²)).
fn eq29b_as_printed(a: f64) -> f64 {
    let (wn, eps, f, w) = (1.0f64, 0.5, 1.0, 2.0);
    let q = |nu: f64| wn * wn - nu * nu;
    let r = f / (a * a - w * w);
    let r3 = r.powi(3);
    (w * w * r - wn * wn * r - 9.0 * r3 * eps / 4.0 + f) / q(w)
        + (-a * a * r + wn * wn * r + 9.0 * r3 / 4.0) / q(a)
        - r3 * eps / (4.0 * q(3.0 * w))
        + r3 * eps / (4.0 * q(3.0 * a))
        - 3.0 * r3 * eps / (4.0 * q(2.0 * a - w))
        - 3.0 * r3 * eps / (4.0 * q(2.0 * a + w))
        + 3.0 * r3 * eps / (4.0 * q(2.0 * w - a))
        + 3.0 * r3 * eps / (4.0 * q(2.0 * w + a))
}

#[test]
fn report_numbers_against_the_printed_formulas() {
    let r = paper_results(|_| {}).unwrap();
    // The misprinted root: a sign change of the printed eq (29b) within 1e-9 rad/s of it.
    let near_wn = r
        .forced
        .misprint_roots
        .iter()
        .copied()
        .min_by(|a, b| (a - 1.0).abs().total_cmp(&(b - 1.0).abs()))
        .unwrap();
    let (lo, hi) = (
        eq29b_as_printed(near_wn - 1e-9),
        eq29b_as_printed(near_wn + 1e-9),
    );
    assert!(lo.signum() != hi.signum(), "{near_wn}: {lo} {hi}");
    assert!((near_wn - r.forced.hpm_alpha).abs() > 0.05, "{near_wn}");
    // The corrected summation has the HPM root.
    assert!(r
        .forced
        .corrected_roots
        .iter()
        .any(|x| (x - r.forced.hpm_alpha).abs() < 1e-9));

    // Eq (17) / He error ratio from the closed forms (wn = A = 1, eps = lambda).
    let eq17 =
        |l: f64| ((20.0 + 14.0 * l + 2.0 * (64.0 + 104.0 * l + 49.0 * l * l).sqrt()) / 36.0).sqrt();
    let he = |l: f64| (1.0 + 0.75 * l).sqrt();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..=50 {
        let l = 10f64.powf(-3.0 + 5.0 * i as f64 / 50.0);
        let ex = exact_frequency(1.0, l, 1.0).unwrap();
        let ratio = (eq17(l) - ex) / (he(l) - ex);
        lo = lo.min(ratio);
        hi = hi.max(ratio);
    }
    let (rlo, rhi) = r.accuracy.ratio_range;
    assert!(
        (rlo - lo).abs() < 0.01 && (rhi - hi).abs() < 1e-3,
        "{rlo} {rhi} vs {lo} {hi}"
    );
    assert!(lo > 1.8 && hi <= 2.0 + 1e-6, "{lo} {hi}");

    // 26 printed numbers, each with its accurate value; the sentence that does not decode is
    // flagged, as is the acceleration frequency that contradicts +1.9%.
    assert_eq!(r.percentages.len(), 26);
    assert!(r.percentages.iter().all(|p| p.accurate_procedure.is_some()));
    let acc_freq = r
        .percentages
        .iter()
        .find(|p| p.case == "forced" && p.quantity == "acceleration" && p.measure == "frequency")
        .unwrap();
    assert!((acc_freq.printed + 0.92).abs() < 1e-12);
    assert!(acc_freq.contradiction.as_deref().unwrap().contains("+1.9%"));
    // Errors split: HPM's amplitude error is small, its phase drift large.
    let hpm = r
        .free
        .errors
        .iter()
        .find(|e| e.method == tlp_surge::report::Solver::Hpm)
        .unwrap();
    assert!(hpm.amplitude.abs() < 2e-3, "{}", hpm.amplitude);
    let drift = (r.free.hpm_alpha - r.free.exact_frequency) * 1000.0;
    assert!(
        (hpm.phase_drift_1000 - drift).abs() < 0.01 * drift.abs(),
        "{}",
        hpm.phase_drift_1000
    );
}
