//! `tlp-surge paper`'s frequency-response section: the figures exist and are not blank, the
//! section is in the page, and its numbers agree with computations made here from the
//! equations alone (the H = 1 amplitude equation's folds from the discriminant of its cubic,
//! the exact elliptic backbone by the arithmetic-geometric mean, the TLP's wn from the tendon
//! data).
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::f64::consts::PI;
use std::path::Path;

const FIGURES: [&str; 3] = [
    "frc-paper-forced",
    "frc-paper-forced-w2",
    "frc-tlp-tendon-models",
];

const TABLES: [(&str, &str); 5] = [
    (
        "frc_paper_curve",
        "omega [rad/s],amp1 [m],max|x| [m],stable",
    ),
    (
        "frc_paper_backbone",
        "amplitude max|x| [m],omega HB [rad/s],omega exact [rad/s]",
    ),
    ("frc_tlp_cubic_curve", "omega [rad/s],amp1 [m]"),
    ("frc_tlp_setdown_curve", "omega [rad/s],amp1 [m]"),
    ("frc_folds_peaks", "case,kind,omega [rad/s]"),
];

fn check_svg(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut reader = quick_xml::Reader::from_str(&text);
    let mut elements = 0;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(quick_xml::events::Event::Start(_)) | Ok(quick_xml::events::Event::Empty(_)) => {
                elements += 1
            }
            Ok(_) => {}
            Err(e) => panic!("{}: not XML: {e}", path.display()),
        }
    }
    assert!(elements > 50, "{}: {elements} elements", path.display());
}

fn check_png(path: &Path) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert!(
        info.width >= 600 && info.height >= 400,
        "{}",
        path.display()
    );
    let distinct = buf[..info.buffer_size()]
        .iter()
        .collect::<std::collections::BTreeSet<_>>()
        .len();
    assert!(distinct > 20, "{}: looks blank", path.display());
}

/// Folds of the single-harmonic amplitude equation A² [(wn² + kappa A² − W²)² + (c W)²] = f²,
/// kappa = 3 eps / 4: a cubic a z³ + b z² + c1 z + d in z = A², which has three positive roots
/// exactly where its discriminant is positive; the folds are the discriminant's zeros in W
/// (found by scanning and bisection). Highest first.
fn single_harmonic_folds(wn: f64, eps: f64, c: f64, f: f64, w0: f64, w1: f64) -> Vec<f64> {
    let kappa = 0.75 * eps;
    let disc = |w: f64| {
        let d0 = wn * wn - w * w;
        let (a, b, c1, d) = (
            kappa * kappa,
            2.0 * kappa * d0,
            d0 * d0 + c * c * w * w,
            -f * f,
        );
        18.0 * a * b * c1 * d - 4.0 * b.powi(3) * d + b * b * c1 * c1
            - 4.0 * a * c1.powi(3)
            - 27.0 * a * a * d * d
    };
    let n = 20_000;
    let mut out = Vec::new();
    for i in 0..n {
        let (mut lo, mut hi) = (
            w0 + (w1 - w0) * i as f64 / n as f64,
            w0 + (w1 - w0) * (i + 1) as f64 / n as f64,
        );
        if disc(lo).signum() == disc(hi).signum() {
            continue;
        }
        for _ in 0..100 {
            let m = 0.5 * (lo + hi);
            if disc(lo).signum() == disc(m).signum() {
                lo = m;
            } else {
                hi = m;
            }
        }
        out.push(0.5 * (lo + hi));
    }
    out.sort_by(|a, b| b.total_cmp(a));
    out
}

/// The exact free frequency of x'' + wn² x + eps x³ = 0 from x(0) = A, x'(0) = 0 (eps > 0):
/// pi sqrt(wn² + eps A²) / (2 K(m)), m = eps A² / (2 (wn² + eps A²)), with
/// K(m) = pi / (2 AGM(1, sqrt(1 − m))).
fn exact_frequency(wn: f64, eps: f64, a: f64) -> f64 {
    let s = wn * wn + eps * a * a;
    let m = eps * a * a / (2.0 * s);
    let (mut x, mut y) = (1.0f64, (1.0 - m).sqrt());
    for _ in 0..40 {
        let (ax, gy) = (0.5 * (x + y), (x * y).sqrt());
        x = ax;
        y = gy;
    }
    let k = PI / (2.0 * x);
    PI * s.sqrt() / (2.0 * k)
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn paper_report_has_the_frequency_response_section() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("report");
    Command::cargo_bin("tlp-surge")
        .unwrap()
        .arg("paper")
        .arg("--out")
        .arg(&dir)
        .assert()
        .success();
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(html.contains("<h2>Frequency-response curves (harmonic balance)</h2>"));
    assert!(md.contains("### MIT/NREL 5-MW TLP: the paper's cubic and the set-down tendon models"));
    for name in FIGURES {
        check_svg(&dir.join(format!("figures/{name}.svg")));
        check_png(&dir.join(format!("figures/{name}.png")));
        assert!(html.contains(&format!("figures/{name}.svg")), "{name}");
    }
    for (name, header) in TABLES {
        let text = std::fs::read_to_string(dir.join(format!("tables/{name}.csv"))).unwrap();
        assert!(
            text.starts_with(header),
            "{name}: {}",
            text.lines().next().unwrap()
        );
        assert!(text.lines().count() > 3, "{name}");
    }

    let text = std::fs::read_to_string(dir.join("results.json")).unwrap();
    assert!(!text.contains("NaN") && !text.contains("null"));
    let v: Value = serde_json::from_str(&text).unwrap();
    let s = &v["frequency_response"];

    // The paper's case: its parameters, the zeta stated in the text, its folds.
    let p = &s["paper"];
    let (wn, eps, force, zeta) = (f(&p["wn"]), f(&p["eps"]), f(&p["force"]), f(&p["zeta"]));
    assert_eq!((wn, eps, force), (1.0, 0.5, 1.0));
    assert!(md.contains(&format!("zeta = {zeta}")));
    let folds = p["folds"].as_array().unwrap();
    let h1 = single_harmonic_folds(wn, eps, 2.0 * zeta * wn, force, 0.5, 4.5);
    assert_eq!((folds.len(), h1.len()), (2, 2));
    // H = 1 is within its truncation error of the converged folds (measured 0.32 % and 0.08 %)
    for (fo, w1) in folds.iter().zip(&h1) {
        let w = f(&fo["omega"]);
        assert!((w / w1 - 1.0).abs() < 5e-3, "fold {w} vs H = 1 {w1}");
        // the fold table prints W to 8 decimals
        assert!(md.contains(&format!("{w:.8}")), "{w}");
    }
    assert_eq!(folds[0]["sweep"], "up");
    // The paper's point: the stable lower branch, one of three responses at W = 2 rad/s.
    let at = p["at_paper_omega"].as_array().unwrap();
    assert_eq!(at.len(), 3);
    assert_eq!(p["point"]["branch"], "lower");
    assert_eq!(p["point"]["stable"], true);
    assert_eq!(
        at.iter()
            .map(|b| b["stable"].as_bool().unwrap())
            .collect::<Vec<_>>(),
        [true, false, true]
    );
    let amp = f(&p["point"]["hb_amplitude"]);
    assert!((amp - f(&at[0]["amp1"])).abs() < 1e-15);
    assert!(md.contains(&format!("first harmonic {amp:.6} m")));
    // |R| of the HPM from the report's own alpha
    let alpha = f(&v["forced"]["hpm_alpha"]);
    assert!((f(&p["point"]["hpm_r"]) - 1.0 / (4.0 - alpha * alpha)).abs() < 1e-14);

    // The backbone table against the exact frequency computed here.
    let bb = std::fs::read_to_string(dir.join("tables/frc_paper_backbone.csv")).unwrap();
    let mut n = 0;
    for line in bb.lines().skip(1) {
        let c: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let exact = exact_frequency(wn, eps, c[0]);
        assert!(
            (c[1] / exact - 1.0).abs() < 1e-11,
            "A = {}: {} vs {exact}",
            c[0],
            c[1]
        );
        n += 1;
    }
    assert!(n >= 20);

    // The TLP: wn = sqrt(n T0 / l0 / M) from the case's tendon data; the peak shift sentence.
    let t = &s["tlp"];
    let wn_tlp = (8.0 * 3_833_338.0 / 152.11 / 9_358_024.0f64).sqrt();
    assert!((f(&t["wn"]) / wn_tlp - 1.0).abs() < 1e-12);
    let models = t["models"].as_array().unwrap();
    assert_eq!(
        (models[0]["model"].as_str(), models[1]["model"].as_str()),
        (Some("paper"), Some("setdown"))
    );
    let shift = |m: &Value| f(&m["peak"]["omega"]) / wn_tlp - 1.0;
    let ratio = shift(&models[1]) / shift(&models[0]);
    assert!((f(&t["shift_ratio"]) - ratio).abs() < 1e-12);
    assert!(md.contains(&format!("{ratio:.3} times the cubic's shift")));
    // the cubic model's folds against its own H = 1 closed form, eps = n EA / (2 l0³) / M
    // (measured 0.33 % and 0.06 %)
    let eps_tlp = 8.0 * 1.5e9 / (2.0 * 152.11f64.powi(3)) / 9_358_024.0;
    let zt = f(&t["zeta"]);
    let (w0, w1) = (f(&t["omega_range"][0]), f(&t["omega_range"][1]));
    let h1 = single_harmonic_folds(
        wn_tlp,
        eps_tlp,
        2.0 * zt * wn_tlp,
        1e6 / 9_358_024.0,
        w0,
        w1,
    );
    let tf = models[0]["folds"].as_array().unwrap();
    assert_eq!((tf.len(), h1.len()), (2, 2));
    for (fo, w1) in tf.iter().zip(&h1) {
        let w = f(&fo["omega"]);
        eprintln!(
            "tlp cubic fold {w} vs H = 1 {w1}: {:e}",
            (w / w1 - 1.0).abs()
        );
        assert!((w / w1 - 1.0).abs() < 5e-3, "fold {w} vs H = 1 {w1}");
    }
    // findings of the section, in the page
    for key in ["frc_paper_point", "frc_tlp_setdown"] {
        let title = v["findings"][key]["title"].as_str().unwrap();
        assert!(html.contains(&title.replace('&', "&amp;")), "{key}");
    }
}
