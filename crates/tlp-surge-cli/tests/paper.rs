//! `tlp-surge paper`: every file exists and parses, the numbers agree with independent
//! references, the output is deterministic, and bad flags or existing folders are refused.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

const FIGURES: [&str; 22] = [
    "fig2-alpha-vs-amplitude",
    "fig2b-alpha-vs-amplitude-wide",
    "fig3-alpha-vs-eps",
    "fig3b-alpha-vs-eps-wide",
    "frequency-accuracy",
    "free-history",
    "fig6-free-displacement-fft",
    "fig6-free-displacement-fft-zoom",
    "fig7-free-velocity-from-displacement",
    "fig7-free-velocity-from-displacement-zoom",
    "fig8-free-velocity-fft",
    "fig8-free-velocity-fft-zoom",
    "fig9-free-acceleration-fft",
    "fig9-free-acceleration-fft-zoom",
    "fig-bins-100s",
    "forced-history",
    "fig10-forced-displacement-fft",
    "fig10-forced-displacement-fft-zoom",
    "fig11-forced-velocity-fft",
    "fig11-forced-velocity-fft-zoom",
    "fig12-forced-acceleration-fft",
    "fig12-forced-acceleration-fft-zoom",
];

const TABLES: [(&str, &str); 17] = [
    ("search_best", "rank,score,misfit,record [s]"),
    ("search_targets", "target,printed,setting 1"),
    ("bin_spectra_100s", "omega [rad/s],exact x amplitude [m]"),
    (
        "free_histories",
        "t [s],exact x [m],exact v [m/s],exact a [m/s^2],hpm x [m]",
    ),
    ("forced_histories", "t [s],hpm x [m]"),
    ("free_spectra", "omega [rad/s],exact x amplitude [m]"),
    ("forced_spectra", "omega [rad/s],hpm x amplitude [m]"),
    ("table1", "eps [1/(m^2 s^2)],A [m],printed alpha [rad/s]"),
    ("figure2", "A [m],exact [rad/s]"),
    ("figure3", "eps [1/(m^2 s^2)],exact [rad/s]"),
    ("frequency_accuracy", "eps A^2/wn^2,"),
    (
        "percentages",
        "case,quantity,measure,peak,method,printed [%]",
    ),
    ("heun_steps", "dt [s],energy change at 100 s"),
    ("fft_bins", "record [s],bin spacing [rad/s]"),
    ("free_peaks", "method,procedure,quantity,rank"),
    ("forced_peaks", "method,procedure,quantity,rank"),
    ("free_errors", "method,max |x - x_exact|"),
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
    assert!(
        elements > 50,
        "{}: only {elements} elements",
        path.display()
    );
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
    let bytes = &buf[..info.buffer_size()];
    let distinct = bytes
        .iter()
        .collect::<std::collections::BTreeSet<_>>()
        .len();
    assert!(distinct > 20, "{}: looks blank", path.display());
}

#[test]
fn paper_writes_a_complete_deterministic_report() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("report");
    cmd().arg("paper").arg("--out").arg(&dir).assert().success();

    for f in FIGURES {
        check_svg(&dir.join(format!("figures/{f}.svg")));
        check_png(&dir.join(format!("figures/{f}.png")));
    }
    for (name, header) in TABLES {
        let text = std::fs::read_to_string(dir.join(format!("tables/{name}.csv"))).unwrap();
        assert!(
            text.starts_with(header),
            "{name}: {}",
            text.lines().next().unwrap()
        );
        assert!(text.lines().count() > 1, "{name} has no rows");
    }
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") && html.contains("<style>"));
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "no network"
    );
    for f in FIGURES {
        assert!(
            html.contains(&format!("figures/{f}.svg")),
            "{f} not in index.html"
        );
    }
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("## Findings") && md.contains("Table 1"));

    let text = std::fs::read_to_string(dir.join("results.json")).unwrap();
    // Issue 23 item 5: the speed-ups of the reading search must leave the report unchanged, so
    // results.json (every number at full precision) is pinned byte for byte: length and
    // FNV-1a 64 of the file as written before them. The numbers go through libm's sin and
    // cos, so the pin holds for the platform it was taken on (x86-64 Linux, glibc).
    if cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        let fnv = text.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
        });
        assert_eq!(
            (text.len(), fnv),
            (227_126, 0xa42a_a021_b69f_53c0),
            "results.json changed"
        );
    }
    let v: Value = serde_json::from_str(&text).unwrap();
    for key in [
        "table1",
        "free",
        "forced",
        "findings",
        "percentages",
        "figure2",
        "figure3",
    ] {
        assert!(v.get(key).is_some(), "results.json lacks {key}");
    }
    assert!(!text.contains("NaN") && !text.contains("null"));
    assert_eq!(v["percentages"].as_array().unwrap().len(), 26);
    for key in [
        "eq17_vs_he",
        "hpm_frequency_sign",
        "misprint_29b",
        "contradictions",
        "search_best",
        "search_never",
        "fft_bins",
    ] {
        let f = &v["findings"][key];
        assert!(
            f["title"].is_string() && f["text"].is_string(),
            "finding {key}"
        );
        assert!(html.contains(f["title"].as_str().unwrap().split('“').next().unwrap()));
    }
    assert!(v["search"]["best"].as_array().unwrap().len() >= 3);

    // Independent references: the exact frequencies by mpmath (50 digits):
    // omega = pi sqrt(wn^2 + eps A^2) / (2 K(m)), m = eps A^2 / (2 (wn^2 + eps A^2)).
    let exact_free = 1.170_781_465_960_041_2;
    let got = v["free"]["exact_frequency"].as_f64().unwrap();
    assert!((got - exact_free).abs() < 1e-12, "{got}");
    let table1_exact = [
        (0.01, 1.0, 1.003_741_836_177_742_3),
        (0.05, 2.0, 1.072_000_173_909_430_3),
        (0.1, 3.0, 1.289_810_530_168_513_7),
    ];
    for (eps, a, w) in table1_exact {
        let row = v["table1"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["eps"] == eps && r["amplitude"] == a)
            .unwrap();
        assert!((row["exact"].as_f64().unwrap() - w).abs() < 1e-13, "{row}");
        let printed = row["printed"].as_f64().unwrap();
        assert!((row["alpha"].as_f64().unwrap() - printed).abs() <= 0.5e-4 + 1e-12);
    }
    // Two independent methods agree: the forced HPM alpha and the perturbed frequency measured
    // on the DOP853 response are within 1%.
    let alpha = v["forced"]["hpm_alpha"].as_f64().unwrap();
    let measured = v["forced"]["measured_perturbed"].as_f64().unwrap();
    assert!(
        (alpha / measured - 1.0).abs() < 0.01,
        "{alpha} vs {measured}"
    );

    // Deterministic: a second run gives byte-identical results.json.
    let again = tmp.path().join("again");
    cmd()
        .arg("paper")
        .arg("--out")
        .arg(&again)
        .assert()
        .success();
    assert_eq!(
        text,
        std::fs::read_to_string(again.join("results.json")).unwrap()
    );

    // Rerunning the same command replaces the folder it wrote, without --force (issue 8,
    // item 9f: the README's main command run twice works both times); a file in it that
    // tlp-surge did not write (not in the marker's list) is never deleted: the rerun is
    // refused naming it, and works once it is moved out (issue 17, item 14).
    assert!(dir.join(".tlp-surge-output").is_file(), "the marker file");
    cmd().arg("paper").arg("--out").arg(&dir).assert().success();
    assert_eq!(
        text,
        std::fs::read_to_string(dir.join("results.json")).unwrap()
    );
    std::fs::write(dir.join("stale.txt"), "a user's note").unwrap();
    let out = cmd().arg("paper").arg("--out").arg(&dir).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("stale.txt"));
    assert!(dir.join("stale.txt").exists(), "the user's file is kept");
    std::fs::remove_file(dir.join("stale.txt")).unwrap();
    cmd().arg("paper").arg("--out").arg(&dir).assert().success();
    let names: Vec<_> = std::fs::read_dir(tmp.path()).unwrap().collect();
    assert_eq!(names.len(), 2, "no temporary folders left behind");

    // A folder tlp-surge did not write is refused even with --force, and left alone.
    let user = tmp.path().join("user");
    std::fs::create_dir(&user).unwrap();
    std::fs::write(user.join("thesis.tex"), "precious").unwrap();
    let out = cmd()
        .args(["paper", "--force", "--out"])
        .arg(&user)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("not written by tlp-surge"), "{err}");
    assert_eq!(
        std::fs::read_to_string(user.join("thesis.tex")).unwrap(),
        "precious"
    );
}

#[test]
fn paper_refuses_bad_flags() {
    for args in [&["paper", "--bogus"][..], &["paper", "--out"][..]] {
        let out = cmd().args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
    }
    let tmp = tempfile::tempdir().unwrap();
    let missing_parent = tmp.path().join("no/such/dir");
    let out = cmd()
        .arg("paper")
        .arg("--out")
        .arg(&missing_parent)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(!missing_parent.exists());
}
