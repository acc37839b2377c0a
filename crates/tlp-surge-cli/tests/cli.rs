//! End-to-end tests of the `tlp-surge` binary: the JSON contract, bad input and exit codes.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

fn json(args: &[&str]) -> Value {
    let out = cmd().args(args).arg("--json").output().unwrap();
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document on stdout")
}

#[test]
fn help_is_complete() {
    for sub in [
        "",
        "paper",
        "frequency",
        "table1",
        "free",
        "forced",
        "platform",
        "response",
    ] {
        let mut c = cmd();
        if !sub.is_empty() {
            c.arg(sub);
        }
        let out = c.arg("--help").output().unwrap();
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains("Usage"), "{sub}: {text}");
    }
}

#[test]
fn frequency_json_matches_the_elliptic_reference() {
    let v = json(&[
        "frequency",
        "--wn",
        "1",
        "--eps",
        "0.5",
        "--initial-amplitude",
        "1",
    ]);
    let f = &v["frequencies"];
    // Independent reference: omega = pi sqrt(wn^2 + eps A^2) / (2 K(m)), m = 1/6, with
    // K(1/6) = 1.6431971304442 (mpmath.ellipk(1/6), 50-digit arithmetic).
    let k = 1.643_197_130_444_2;
    let exact = std::f64::consts::PI * 1.5f64.sqrt() / (2.0 * k);
    assert!((f["exact"].as_f64().unwrap() - exact).abs() < 1e-9, "{f}");
    assert!((f["he"].as_f64().unwrap() - (1.0f64 + 0.375).sqrt()).abs() < 1e-14);
    assert!((f["lindstedt"].as_f64().unwrap() - 1.1875).abs() < 1e-14);
    for key in ["hpm", "he", "lindstedt"] {
        let e = v["relative_errors"][key].as_f64().unwrap();
        let expected = f[key].as_f64().unwrap() / f["exact"].as_f64().unwrap() - 1.0;
        assert!((e - expected).abs() < 1e-14);
    }
}

#[test]
fn table1_json_reproduces_the_printed_table() {
    let v = json(&["table1"]);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 9);
    for r in rows {
        let alpha = r["alpha"].as_f64().unwrap();
        let printed = r["printed"].as_f64().unwrap();
        assert!((alpha - printed).abs() <= 0.5e-4 + 1e-12, "{r}");
        assert!(r["exact"].as_f64().unwrap() > 1.0);
        assert!(r["eps"].is_number() && r["amplitude"].is_number());
    }
}

#[test]
fn free_json_has_every_method_and_the_contract_keys() {
    let v = json(&["free", "--duration", "100", "--at", "0,50"]);
    let methods = v["methods"].as_object().unwrap();
    for m in [
        "exact",
        "hpm",
        "linear",
        "heun",
        "rk4",
        "dop853",
        "symplectic",
    ] {
        let e = &methods[m];
        assert_eq!(e["samples"].as_array().unwrap().len(), 2, "{m}");
        let s0 = &e["samples"][0];
        assert!(
            (s0["x"].as_f64().unwrap() - 1.0).abs() < 1e-12,
            "{m}: x(0) = A"
        );
        for q in ["displacement", "velocity", "acceleration"] {
            let p = &e["peaks"][q][0];
            assert!(
                p["frequency"].as_f64().unwrap() > 0.0 && p["amplitude"].as_f64().unwrap() > 0.0
            );
        }
        // Step statistics for the integrators only; no key is ever null.
        assert_eq!(
            e.get("stats").is_some(),
            ["heun", "rk4", "dop853", "symplectic"].contains(&m),
            "{m}"
        );
    }
    assert!(v["hpm"]["alpha"].as_f64().unwrap() > 1.17);
    assert!(v["hpm"]["coefficients"].as_array().unwrap().len() >= 2);
    // Methods agree at t = 50 s with the exact solution (DOP853 closely, RK4 at dt = 0.01 well).
    let x = |m: &str| methods[m]["samples"][1]["x"].as_f64().unwrap();
    assert!((x("dop853") - x("exact")).abs() < 1e-8);
    assert!((x("rk4") - x("exact")).abs() < 1e-6);
}

#[test]
fn forced_json_has_hpm_roots() {
    let v = json(&["forced", "--duration", "100", "--method", "hpm,linear,rk4"]);
    let alpha = v["hpm"]["alpha"].as_f64().unwrap();
    let roots = v["hpm"]["roots"].as_array().unwrap();
    assert!(roots
        .iter()
        .any(|r| (r.as_f64().unwrap() - alpha).abs() < 1e-12));
    let s0 = &v["methods"]["hpm"]["samples"][0];
    assert!(s0["x"].as_f64().unwrap().abs() < 1e-12);
    assert!(s0["v"].as_f64().unwrap().abs() < 1e-12);
}

/// Every invalid value: (args, exit status, text the message must contain).
#[test]
fn bad_input_gives_one_clear_line_and_the_right_status() {
    let cases: &[(&[&str], i32, &str)] = &[
        (&["frequency", "--wn", "0"], 2, "wn = 0"),
        (&["frequency", "--wn", "-1"], 2, "wn = -1"),
        (&["frequency", "--wn", "NaN"], 2, "wn = NaN"),
        (
            &["frequency", "--eps", "-1", "--initial-amplitude", "2"],
            2,
            "escape",
        ),
        (&["free", "--dt", "0"], 2, "dt = 0"),
        (&["free", "--dt", "-0.1"], 2, "dt = -0.1"),
        (&["free", "--duration", "0"], 2, "duration = 0"),
        (&["free", "--duration", "inf"], 2, "duration = inf"),
        (&["free", "--output-dt", "0"], 2, "--output-dt = 0"),
        (&["free", "--zeta", "1"], 2, "zeta = 1"),
        (&["free", "--zeta", "-0.1"], 2, "zeta = -0.1"),
        (&["free", "--at", "2000"], 2, "at = 2000"),
        (&["free", "--at", "-1"], 2, "at = -1"),
        (&["free", "--method", "euler"], 2, "euler"),
        (&["free", "--spectrum", "fancy"], 2, "fancy"),
        (&["free", "--zeta", "0.05", "--method", "exact"], 2, "damp"),
        (&["free", "--zeta", "0.05", "--method", "hpm"], 2, "damp"),
        (
            &["free", "--zeta", "0.05", "--method", "symplectic"],
            2,
            "damp",
        ),
        (
            &[
                "free",
                "--eps",
                "-1",
                "--initial-amplitude",
                "2",
                "--method",
                "exact",
            ],
            2,
            "escape",
        ),
        (&["forced", "--omega", "0"], 2, "omega = 0"),
        (&["forced", "--omega", "-2"], 2, "omega = -2"),
        (&["forced", "--method", "exact"], 2, "free vibration only"),
        (
            &["free", "--rtol", "0", "--method", "dop853"],
            2,
            "rtol = 0",
        ),
        (&["free", "--bogus"], 2, "bogus"),
        (&["nonsense"], 2, "nonsense"),
    ];
    for (args, status, needle) in cases {
        let out = cmd().args(*args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(*status), "{args:?}: {err}");
        assert!(
            err.to_lowercase().contains(&needle.to_lowercase()),
            "{args:?}: message {err:?} lacks {needle:?}"
        );
        assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
        assert!(out.stdout.is_empty() || !String::from_utf8_lossy(&out.stdout).contains("NaN"));
    }
}

#[test]
fn dop853_tolerance_below_rounding_is_a_range_error_not_an_underflow() {
    // A tolerance far below rounding would force the step to underflow after computing: it is
    // refused up front with the valid range (issue 8, item 7).
    let out = cmd()
        .args([
            "free",
            "--method",
            "dop853",
            "--rtol",
            "1e-300",
            "--atol",
            "0",
            "--duration",
            "10",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("invalid --rtol = 1e-300: must be a number in [1e-14, 1)"),
        "{err}"
    );
}

#[test]
fn out_dir_is_written_atomically_and_not_overwritten() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    let args = |extra: &[&str]| {
        let mut c = cmd();
        c.args(["free", "--duration", "20", "--method", "exact,rk4", "--out"])
            .arg(&dir)
            .args(extra);
        c
    };
    args(&[]).assert().success();
    let series = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let header = series.lines().next().unwrap();
    assert!(header.starts_with("t_s,exact_x_m,exact_v_m_s,exact_a_m_s2,rk4_x_m"));
    assert_eq!(series.lines().count(), 2002);
    let spectra = std::fs::read_to_string(dir.join("spectra.csv")).unwrap();
    assert!(spectra.starts_with("omega_rad_s,exact_x_amplitude_m"));
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!(summary["methods"]["exact"].is_object());
    // A second run is refused (exit 2), leaves the old files, and writes nothing beside them.
    let before = std::fs::read(dir.join("series.csv")).unwrap();
    let out = args(&[]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--overwrite"));
    assert_eq!(std::fs::read(dir.join("series.csv")).unwrap(), before);
    let entries: Vec<_> = std::fs::read_dir(tmp.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "no temporary folders left behind");
    // --overwrite replaces it.
    args(&["--overwrite"]).assert().success();
    // A failing run (DOP853 stopped by its step limit) leaves nothing.
    let failed = tmp.path().join("failed");
    let out = cmd()
        .args([
            "free",
            "--method",
            "dop853",
            "--max-steps",
            "5",
            "--duration",
            "10",
            "--out",
        ])
        .arg(&failed)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(!failed.exists());
    assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), 1);
}
