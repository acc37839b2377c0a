//! End-to-end tests of `tlp-surge response`: the JSON contract of issue 9, bad input (exit 2),
//! output folders and figures.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use tlp_surge::response::classical::SingleHarmonic;

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

fn json(args: &[&str]) -> Value {
    let out = cmd()
        .arg("response")
        .args(args)
        .arg("--json")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document on stdout")
}

/// No null anywhere (a number that could not be computed must not be printed as null).
fn assert_no_null(v: &Value, path: &str) {
    match v {
        Value::Null => panic!("null at {path}"),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| assert_no_null(x, &format!("{path}[{i}]"))),
        Value::Object(o) => o
            .iter()
            .for_each(|(k, x)| assert_no_null(x, &format!("{path}.{k}"))),
        _ => {}
    }
}

const NLVIB: [&str; 10] = [
    "--wn",
    "1",
    "--eps",
    "0.1",
    "--zeta",
    "0.025",
    "--force",
    "0.18",
    "--omega-from",
    "0.5",
];

#[test]
fn json_contract_and_h1_folds_equal_the_closed_form() {
    let mut args = NLVIB.to_vec();
    args.extend(["--omega-to", "1.6", "--harmonics", "1"]);
    let v = json(&args);
    assert_no_null(&v, "");
    assert_eq!(v["harmonics"], 1);
    let curve = v["curve"].as_array().unwrap();
    assert!(curve.len() > 20);
    for p in curve {
        for k in ["omega", "amp1", "max_abs_x", "x0", "v0"] {
            assert!(p[k].as_f64().unwrap().is_finite(), "{k}");
        }
        assert!(p["stable"].is_boolean());
        let m = p["multipliers"].as_array().unwrap();
        assert_eq!(m.len(), 2);
        assert!(m.iter().all(|z| z.as_array().unwrap().len() == 2));
    }
    assert_eq!(
        curve[0]["omega"].as_f64().unwrap().to_bits(),
        0.5f64.to_bits()
    );
    assert_eq!(
        curve.last().unwrap()["omega"].as_f64().unwrap().to_bits(),
        1.6f64.to_bits()
    );
    let exact = SingleHarmonic {
        wn: 1.0,
        eps: 0.1,
        damping: 0.05,
        force: 0.18,
    }
    .folds();
    let folds = v["folds"].as_array().unwrap();
    assert_eq!(folds.len(), 2);
    let mut w: Vec<f64> = folds.iter().map(|f| f["omega"].as_f64().unwrap()).collect();
    w.sort_by(|a, b| a.total_cmp(b));
    for (a, e) in w.iter().zip(&exact) {
        assert!((a - e.omega).abs() < 1e-12, "{a} {}", e.omega);
    }
    for f in folds {
        for k in ["omega", "amp1", "max_abs_x"] {
            assert!(f[k].is_number());
        }
        assert!(f["jump_to"]["amp1"].is_number() && f["jump_to"]["max_abs_x"].is_number());
    }
    let peak = &v["peak"];
    let e = SingleHarmonic {
        wn: 1.0,
        eps: 0.1,
        damping: 0.05,
        force: 0.18,
    }
    .peak()
    .unwrap();
    assert!((peak["omega"].as_f64().unwrap() - e.omega).abs() < 1e-12);
    assert!(peak["max_abs_x"].is_number() && peak["amp1"].is_number());
    let bb = v["backbone"].as_array().unwrap();
    assert!(!bb.is_empty());
    assert!(bb
        .iter()
        .all(|b| b["omega"].is_number() && b["amplitude"].is_number()));
    assert!(v.get("convergence").is_none());
    assert!(v.get("sweeps").is_none());
}

#[test]
fn auto_harmonics_report_the_convergence_table() {
    let mut args = NLVIB.to_vec();
    args.extend(["--omega-to", "1.6", "--tol", "1e-8"]);
    let v = json(&args);
    let conv = v["convergence"].as_array().unwrap();
    assert!(!conv.is_empty());
    let h = v["harmonics"].as_u64().unwrap();
    assert_eq!(conv.last().unwrap()["harmonics"].as_u64().unwrap(), h);
    let last = conv.last().unwrap()["change"].as_f64().unwrap();
    let peak = v["peak"]["max_abs_x"].as_f64().unwrap();
    assert!(last <= 1e-8 * peak.max(1.0));
    // NLvib's example needs H = 11 for 1e-8 (the change from 9 is 3e-9 m, from 7 to 9 it is 2e-7 m)
    assert_eq!(h, 11);
}

#[test]
fn sweeps_report_jumps_at_the_folds() {
    let mut args = NLVIB.to_vec();
    args.extend(["--omega-to", "1.6", "--harmonics", "9", "--sweep"]);
    let v = json(&args);
    let s = &v["sweeps"];
    let (up, down) = (s["up"].as_array().unwrap(), s["down"].as_array().unwrap());
    assert!(up.len() > 100 && down.len() == up.len());
    assert!(
        up[0]["omega"].is_number() && up[0]["amp1"].is_number() && up[0]["max_abs_x"].is_number()
    );
    let jumps = s["jumps"].as_array().unwrap();
    assert_eq!(jumps.len(), 2);
    let folds: Vec<(String, f64)> = v["folds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            (
                f["sweep"].as_str().unwrap().to_string(),
                f["omega"].as_f64().unwrap(),
            )
        })
        .collect();
    for j in jumps {
        let dir = j["direction"].as_str().unwrap();
        let from = j["from_omega"].as_f64().unwrap();
        let to = j["to_omega"].as_f64().unwrap();
        let fold = folds.iter().find(|(d, _)| d == dir).unwrap().1;
        assert!(
            (from - fold).abs() < 1e-3 && (to - fold).abs() < 1e-3,
            "{dir}: {from} {to} {fold}"
        );
    }
}

#[test]
fn case_with_the_setdown_tendon_model() {
    let case = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp.toml"
    );
    let v = json(&[
        "--case",
        case,
        "--tendon",
        "setdown",
        "--zeta",
        "0.05",
        "--omega-from",
        "0.07",
        "--omega-to",
        "0.3",
        "--harmonics",
        "5",
    ]);
    assert_no_null(&v, "");
    assert_eq!(v["system"]["tendon"], "setdown");
    assert_eq!(v["system"]["force_n"], 1.0e6); // the case's wave force
    assert_eq!(v["samples_per_period"], 128); // oversampled AFT for the exact force
    assert_eq!(v["folds"].as_array().unwrap().len(), 2);
}

fn fails(args: &[&str], needle: &str) {
    let out = cmd().arg("response").args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(needle), "{args:?}: {err}");
    assert!(!err.contains("panicked"));
}

#[test]
fn bad_input_exits_2_with_the_flag_value_and_range() {
    fails(
        &["--omega-from", "2", "--omega-to", "1"],
        "invalid --omega-to = 1: must be > --omega-from = 2",
    );
    fails(
        &["--omega-from", "2", "--omega-to", "2"],
        "invalid --omega-to = 2",
    );
    fails(
        &["--omega-from", "0", "--omega-to", "1"],
        "invalid --omega-from = 0: must be > 0 rad/s",
    );
    fails(
        &["--omega-from", "-1e-6", "--omega-to", "1"],
        "invalid --omega-from = -0.000001",
    );
    fails(
        &["--omega-from", "nan", "--omega-to", "1"],
        "invalid --omega-from = NaN: must be a finite number",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "inf"],
        "invalid --omega-to = inf",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--harmonics", "0"],
        "invalid --harmonics = 0",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--harmonics", "4"],
        "must be odd",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--harmonics", "x"],
        "invalid --harmonics = \"x\"",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--zeta", "1"],
        "invalid --zeta = 1: must be in [0, 1)",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--zeta", "-0.1"],
        "invalid --zeta = -0.1",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--force", "0"],
        "invalid --force = 0",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--tol", "0"],
        "invalid --tol = 0",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--wn", "0"],
        "invalid --wn = 0",
    );
    fails(
        &["--omega-from", "1", "--omega-to", "2", "--eps", "nan"],
        "invalid --eps = NaN",
    );
    fails(&["--omega-to", "2"], "--omega-from");
    let case = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp.toml"
    );
    fails(
        &[
            "--case",
            case,
            "--tendon",
            "rope",
            "--omega-from",
            "0.1",
            "--omega-to",
            "0.2",
        ],
        "invalid --tendon",
    );
    // even harmonics are fine with every harmonic
    let v = json(&[
        "--omega-from",
        "0.5",
        "--omega-to",
        "1",
        "--harmonics",
        "2",
        "--all-harmonics",
    ]);
    assert_eq!(v["parity"], "all");
}

#[test]
fn backbone_only_accepts_no_force() {
    let v = json(&[
        "--force",
        "0",
        "--backbone-only",
        "--backbone-amplitude",
        "2",
        "--harmonics",
        "21",
    ]);
    let bb = v["backbone"].as_array().unwrap();
    let last = bb.last().unwrap();
    assert_eq!(last["amplitude"], 2.0);
    let w = last["omega"].as_f64().unwrap();
    let e = tlp_surge::solve::exact::exact_frequency(1.0, 0.5, 2.0).unwrap();
    assert!((w - e).abs() < 1e-12 * e, "{w} {e}");
}

#[test]
fn out_folder_holds_tables_and_figures_and_is_not_overwritten() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("frc");
    let o = out.to_str().unwrap();
    let mut args = NLVIB.to_vec();
    args.extend(["--omega-to", "1.6", "--harmonics", "7", "--out", o]);
    let run = cmd().arg("response").args(&args).output().unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    for f in [
        "response.json",
        "curve.csv",
        "folds.csv",
        "backbone.csv",
        "frc_max_abs_x.svg",
        "frc_max_abs_x.png",
        "frc_amp1.svg",
        "frc_amp1.png",
        "multipliers.svg",
        "multipliers.png",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    // Booleans are written `true`/`false` in every CSV (curve.csv as sweeps.csv).
    let curve = std::fs::read_to_string(out.join("curve.csv")).unwrap();
    let stable: Vec<&str> = curve
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap())
        .collect();
    assert!(
        stable.contains(&"true") && stable.contains(&"false"),
        "{stable:?}"
    );
    assert!(stable.iter().all(|s| *s == "true" || *s == "false"));
    let svg = std::fs::read_to_string(out.join("frc_max_abs_x.svg")).unwrap();
    assert!(svg.contains("HB unstable") && svg.contains("backbone") && svg.contains("fold 1"));
    let png = std::fs::File::open(out.join("multipliers.png")).unwrap();
    let decoder = png::Decoder::new(png);
    assert!(decoder.read_info().is_ok());
    let again = cmd().arg("response").args(&args).output().unwrap();
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("--overwrite"));
    let mut forced = args.clone();
    forced.push("--overwrite");
    assert!(cmd()
        .arg("response")
        .args(&forced)
        .output()
        .unwrap()
        .status
        .success());
}

/// `--hill eigenvalues` (every eigenvalue of the Hill matrix) is the reference for the default
/// `--hill newton`: the same stability of every point and the same multipliers.
#[test]
fn hill_methods_agree_on_every_point() {
    let args = |m: &'static str| {
        [
            "--wn",
            "1",
            "--eps",
            "0.1",
            "--zeta",
            "0.025",
            "--force",
            "0.18",
            "--omega-from",
            "0.5",
            "--omega-to",
            "1.6",
            "--harmonics",
            "13",
            "--hill",
            m,
        ]
    };
    let newton = json(&args("newton"));
    let eig = json(&args("eigenvalues"));
    assert_eq!(newton["hill_method"], "newton");
    assert_eq!(eig["hill_method"], "eigenvalues");
    let (a, b) = (
        newton["curve"].as_array().unwrap(),
        eig["curve"].as_array().unwrap(),
    );
    assert_eq!(a.len(), b.len());
    for (p, q) in a.iter().zip(b) {
        assert_eq!(p["stable"], q["stable"], "W = {}", p["omega"]);
        for (m, n) in p["multipliers"]
            .as_array()
            .unwrap()
            .iter()
            .zip(q["multipliers"].as_array().unwrap())
        {
            for k in 0..2 {
                let (x, y) = (m[k].as_f64().unwrap(), n[k].as_f64().unwrap());
                assert!((x - y).abs() < 1e-10, "W = {}: {x} {y}", p["omega"]);
            }
        }
    }
    cmd()
        .args([
            "response",
            "--omega-from",
            "0.5",
            "--omega-to",
            "1.6",
            "--hill",
            "qr",
        ])
        .assert()
        .code(2);
}

/// An undamped curve stalls at the backbone; the message says why and what to give (issue
/// 19.10), and the damped curve over the same range completes.
#[test]
fn undamped_curve_that_stalls_suggests_a_damping_ratio() {
    let out = cmd()
        .args(["response", "--omega-from", "0.5", "--omega-to", "3.5"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("without damping") && err.contains("--zeta"),
        "{err}"
    );
    let out = cmd()
        .args([
            "response",
            "--omega-from",
            "0.5",
            "--omega-to",
            "3.5",
            "--zeta",
            "0.02",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Issue 23 item 6: the speed-ups of harmonic balance, Hill's method and max|x| must leave the
/// analysis unchanged, so the JSON of NLvib's example at H = 13 (every number at full
/// precision: the curve, multipliers, Floquet differences, folds, jumps, peaks, backbone) and
/// of the paper's damped case (automatic H) is pinned byte for byte: length and FNV-1a 64 of
/// the documents printed before them. The numbers go through libm's sin, cos and log, so the
/// pin holds for the platform it was taken on (x86-64 Linux, glibc).
#[test]
fn response_json_is_pinned_byte_for_byte() {
    if !cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        return;
    }
    let nlvib = [
        "response",
        "--wn",
        "1",
        "--eps",
        "0.1",
        "--zeta",
        "0.025",
        "--force",
        "0.18",
        "--omega-from",
        "0.5",
        "--omega-to",
        "1.6",
        "--harmonics",
        "13",
        "--json",
    ];
    let paper = [
        "response",
        "--zeta",
        "0.05",
        "--omega-from",
        "0.5",
        "--omega-to",
        "3.5",
        "--json",
    ];
    for (args, want) in [
        (&nlvib[..], (41_635, 0x849a_9c06_a025_1cee_u64)),
        (&paper[..], (88_336, 0x10a1_019c_880b_cf25)),
    ] {
        let out = cmd().args(args).output().unwrap();
        assert!(out.status.success());
        let fnv = out.stdout.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
            (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
        });
        assert_eq!((out.stdout.len(), fnv), want, "{args:?}: the JSON changed");
    }
}
