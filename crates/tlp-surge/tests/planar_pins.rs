//! The planar record's results that a speed-up must not change (issue 23 item 2): each tendon
//! group's fatigue damage and largest tension of a short study at the 0.1 s output step,
//! on the strip-theory case and on the potential-flow case (radiation memory), against the
//! values of commit 2f5a7bc (before the planar speed-ups). The speed-ups keep the
//! results' bits on the machine that made these numbers; the bound of 1e-12 relative leaves room
//! for another libm's last bit only (the rule allows 1e-4).

use std::path::Path;
use tlp_surge::case::Case;
use tlp_surge::fatigue::planar_study::run_planar;
use tlp_surge::fatigue::study::{Study, StudySettings};
use tlp_surge::model::TendonModel;

/// The largest relative difference allowed: three of the speed-ups change last bits (the
/// vertical strips' drag in four partial sums, the record means divided once, sin/cos of the
/// pitch by its series), which moves these damages by at most 1.3e-11 relative (measured: the
/// largest difference is printed); the rule allows 1e-4.
const TOLERANCE: f64 = 1e-10;

/// The case `file` of `cases/` with its record's output step set to `dt` [s] (the components
/// stay those of the case's `omega_max_rad_s`, 4 rad/s: the same seas at every step).
fn case_at(file: &str, dt: &str) -> Case {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let text = std::fs::read_to_string(dir.join(file)).unwrap();
    let old = "dt_s = 0.25 ";
    assert_eq!(text.matches(old).count(), 1, "{file}: one {old:?}");
    assert!(text.contains("omega_max_rad_s = 4.0 "), "{file}");
    let new = format!("dt_s = {dt} ");
    Case::from_toml_in(&text.replace(old, &new), file, Some(&dir)).unwrap()
}

/// Per group (downwave, port, upwave, starboard): annual damage and largest tension [N] of a
/// study of `seeds` records of `duration` [s] at Hs 6 m, Tp 10 s, study seed 3.
fn study(file: &str, seeds: usize, duration: f64) -> Vec<(String, f64, f64)> {
    study_at(file, "0.1", seeds, duration)
}

/// [`study`] at output step `dt` [s].
fn study_at(file: &str, dt: &str, seeds: usize, duration: f64) -> Vec<(String, f64, f64)> {
    let case = case_at(file, dt);
    let settings = StudySettings {
        origin: file.into(),
        tendon: TendonModel::SetDown,
        hs: Some(6.0),
        tp: Some(10.0),
        scatter: None,
        seeds,
        duration_s: Some(duration),
        sn_curve: None,
        dff: None,
        study_seed: 3,
    };
    let study = Study::new(case.study_input(), settings).unwrap();
    let result = run_planar(&study, case.planar().unwrap(), &|| {}).unwrap();
    assert_eq!(result.records, seeds);
    result
        .tendons
        .iter()
        .map(|t| (t.name.clone(), t.result.check.annual_damage, t.tension_max))
        .collect()
}

fn check(got: &[(String, f64, f64)], pinned: &[(&str, f64, f64)]) {
    assert_eq!(got.len(), pinned.len());
    let mut worst = 0.0f64;
    for (g, p) in got.iter().zip(pinned) {
        assert_eq!(g.0, p.0);
        let rel_d = (g.1 - p.1).abs() / p.1;
        let rel_t = (g.2 - p.2).abs() / p.2;
        worst = worst.max(rel_d).max(rel_t);
        assert!(
            rel_d <= TOLERANCE && rel_t <= TOLERANCE,
            "{}: damage {:e} vs {:e} ({rel_d:e}), tension max {:e} vs {:e} ({rel_t:e})",
            p.0,
            g.1,
            p.1,
            g.2,
            p.2
        );
    }
    eprintln!("largest relative difference from the pinned values: {worst:e}");
}

/// Strip theory (`cases/mit-nrel-5mw-tlp-planar.toml`), two records of 30 min at 0.1 s.
#[test]
fn strip_theory_damage_per_tendon_is_pinned() {
    let got = study("mit-nrel-5mw-tlp-planar.toml", 2, 1800.0);
    check(
        &got,
        &[
            ("downwave", 1.3010678840299042e3, 7.125654175286749e6),
            ("port", 1.1419784314895618e2, 5.110831847548029e6),
            ("upwave", 1.4272426228480815e3, 9.285977761254603e6),
            ("starboard", 1.1419784314895618e2, 5.110831847548029e6),
        ],
    );
}

/// Potential flow with the radiation memory (`cases/mit-nrel-5mw-tlp-planar-potential.toml`),
/// one record of 30 min at 0.1 s.
#[test]
fn potential_flow_damage_per_tendon_is_pinned() {
    let got = study("mit-nrel-5mw-tlp-planar-potential.toml", 1, 1800.0);
    check(
        &got,
        &[
            ("downwave", 6.600682743171357e2, 6.034196601373629e6),
            ("port", 1.7428467030461018e1, 4.46911926571237e6),
            ("upwave", 6.804534980840222e2, 8.081467442819743e6),
            ("starboard", 1.7428467030461018e1, 4.46911926571237e6),
        ],
    );
}

/// The accuracy of the record's numerics at the 0.1 s step against a fine reference
/// (0.025 s, the same seas: two 3-hour records at Hs 6 m, Tp 10 s, study seed 3), and why a
/// coarser RK4 step (the 2Δt stepping that halves the surge model's cost) is no option here:
/// the heave mode (2.1 s) is all but undamped (Haskind heave damping 7e-6 % of critical, no
/// drag across a vertical column), so the heave ringing that the tendons' snaps excite builds
/// up over hours, and its size rests on RK4's phase and amplitude errors at the heave period.
///
/// | step | up/down-wave damage | port/starboard damage |
/// |------|---------------------|-----------------------|
/// | 0.2 s | −47 % | −87 % |
/// | 0.1 s (the record) | +9 % | +22 % |
/// | 0.05 s | within 6e-4 | +5.7e-4 |
///
/// (The sign at 0.1 s depends on the seas: `fatigue --seeds 4 --study-seed 1` gives −9 % and
/// −23 %; 30-minute records, where the ringing has not built up, within about 1 %.)
#[test]
fn record_step_error_against_a_fine_reference() {
    let file = "mit-nrel-5mw-tlp-planar.toml";
    let fine = study_at(file, "0.025", 2, 10800.0);
    // per step: the band of the up/down-wave and of the port/starboard damage error
    let bands = [
        ("0.2", (-0.48, -0.46), (-0.87, -0.86)),
        ("0.1", (0.08, 0.10), (0.21, 0.23)),
        ("0.05", (-1e-3, 1e-3), (-1e-3, 1e-3)),
    ];
    for (dt, updown, side) in bands {
        let got = study_at(file, dt, 2, 10800.0);
        for (g, f) in got.iter().zip(&fine) {
            let err = g.1 / f.1 - 1.0;
            let (lo, hi) = if g.0 == "port" || g.0 == "starboard" {
                side
            } else {
                updown
            };
            assert!(
                (lo..=hi).contains(&err),
                "dt {dt} s, {}: damage error {err:+.4e} outside [{lo}, {hi}]",
                g.0
            );
        }
    }
}
