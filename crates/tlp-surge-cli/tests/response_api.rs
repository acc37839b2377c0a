//! End-to-end audit of `tlp-surge response` against issue 9, beside `tests/response.rs`: exit
//! status 1 for a computation that fails and 2 for every bad input (each flag, non-finite
//! values, case files), the sweeps' steadiness keys, the `--harmonics auto` change table in the
//! text output, the Hill-Floquet agreement in the document, and a random-input run that never
//! panics or prints NaN, inf or null.
#![allow(missing_docs)]

use assert_cmd::Command;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use serde_json::Value;
use std::time::Duration;

const CASE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../cases/mit-nrel-5mw-tlp.toml"
);

const NLVIB: [&str; 12] = [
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
];

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

fn run(args: &[&str]) -> std::process::Output {
    cmd()
        .arg("response")
        .args(args)
        .timeout(Duration::from_secs(120))
        .output()
        .unwrap()
}

fn json(args: &[&str]) -> Value {
    let mut a = args.to_vec();
    a.push("--json");
    let out = run(&a);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document")
}

/// A failure of the computation on valid input (here `--harmonics auto` with a tolerance below
/// rounding) exits 1 with the library's message, not 2.
#[test]
fn a_computation_that_fails_exits_1() {
    let mut args = NLVIB.to_vec();
    args.extend(["--tol", "1e-300"]);
    let out = run(&args);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("error: frequency response: harmonics did not converge: change")
            && err.contains("at H = 41 is above the tolerance 1e-300"),
        "{err}"
    );
    assert!(out.stdout.is_empty());
}

/// Every bad input of the list exits 2 naming the flag, the value and the range, with
/// nothing on stdout.
#[test]
fn every_bad_input_exits_2_with_the_flag_value_and_range() {
    let w = ["--omega-from", "0.5", "--omega-to", "1.6"];
    let with = |extra: &[&'static str]| {
        let mut a: Vec<&str> = w.to_vec();
        a.extend_from_slice(extra);
        a
    };
    let table: Vec<(Vec<&str>, &str)> = vec![
        // W0 >= W1, W0 <= 0, non-finite W
        (
            vec!["--omega-from", "1.6", "--omega-to", "0.5"],
            "invalid --omega-to = 0.5: must be > --omega-from = 1.6 rad/s",
        ),
        (
            vec!["--omega-from", "-0", "--omega-to", "1"],
            "invalid --omega-from = -0: must be > 0 rad/s",
        ),
        (
            vec!["--omega-from", "-inf", "--omega-to", "1"],
            "invalid --omega-from = -inf: must be a finite number",
        ),
        (
            vec!["--omega-from", "0.5", "--omega-to", "NaN"],
            "invalid --omega-to = NaN: must be a finite number",
        ),
        // H < 1, even H with odd-only, H too large, not an integer
        (
            with(&["--harmonics", "0", "--all-harmonics"]),
            "invalid --harmonics = 0: must be an integer in [1, 99]",
        ),
        (
            with(&["--harmonics", "6"]),
            "invalid --harmonics = 6: must be odd (odd harmonics only; pass --all-harmonics",
        ),
        (
            with(&["--harmonics", "101"]),
            "invalid --harmonics = 101: must be an integer in [1, 99]",
        ),
        (
            with(&["--harmonics", "-1"]),
            "invalid --harmonics = \"-1\": must be `auto` or an integer H >= 1",
        ),
        (
            with(&["--harmonics", "2.5"]),
            "invalid --harmonics = \"2.5\"",
        ),
        // zeta outside [0, 1), non-finite
        (
            with(&["--zeta", "1.5"]),
            "invalid --zeta = 1.5: must be in [0, 1)",
        ),
        (with(&["--zeta", "nan"]), "invalid --zeta = NaN"),
        (with(&["--zeta", "inf"]), "invalid --zeta = inf"),
        // f = 0 without --backbone-only, non-finite f
        (
            with(&["--force", "0"]),
            "invalid --force = 0: must be non-zero for a frequency-response curve (or pass --backbone-only)",
        ),
        (
            with(&["--force", "-0"]),
            "invalid --force = 0: must be non-zero",
        ),
        (
            with(&["--force", "nan"]),
            "invalid --force = NaN: must be a finite number",
        ),
        (with(&["--force", "-inf"]), "invalid --force = -inf"),
        // the oscillator
        (
            with(&["--wn", "-1"]),
            "invalid --wn = -1: must be a finite number > 0 rad/s",
        ),
        (with(&["--wn", "inf"]), "invalid --wn = inf"),
        (with(&["--eps", "inf"]), "invalid --eps = inf"),
        // the tolerance of --harmonics auto
        (
            with(&["--tol", "-1e-9"]),
            "invalid --tol = -0.000000001: must be a finite number > 0 (m)",
        ),
        (with(&["--tol", "nan"]), "invalid --tol = NaN"),
        (with(&["--tol", "inf"]), "invalid --tol = inf"),
        // --backbone-only
        (
            vec!["--backbone-only", "--backbone-amplitude", "0"],
            "invalid --backbone-amplitude = 0: must be a finite number > 0 m",
        ),
        (
            vec!["--backbone-only", "--backbone-amplitude", "nan"],
            "invalid --backbone-amplitude = NaN",
        ),
        // with a case file: zeta, F [N] = 0, non-finite F
        (
            vec![
                "--case", CASE, "--omega-from", "0.1", "--omega-to", "0.3", "--zeta", "1",
            ],
            "invalid --zeta = 1: must be in [0, 1)",
        ),
        (
            vec![
                "--case", CASE, "--omega-from", "0.1", "--omega-to", "0.3", "--force", "0",
            ],
            "invalid --force = 0: must be non-zero",
        ),
        (
            vec![
                "--case", CASE, "--omega-from", "0.1", "--omega-to", "0.3", "--force", "inf",
            ],
            "invalid --force = inf",
        ),
    ];
    for (args, needle) in table {
        let out = run(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.starts_with(&format!("error: {needle}")),
            "{args:?}: {err}"
        );
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

/// Every sweep point reports how steady it was, and the document states the tolerance; the
/// shipped defaults settle every point of NLvib's example.
#[test]
fn sweep_points_report_their_steadiness() {
    let mut args = NLVIB.to_vec();
    args.extend(["--harmonics", "9", "--sweep"]);
    let v = json(&args);
    let s = &v["sweeps"];
    let tol = s["steady_tolerance"].as_f64().unwrap();
    // steady_tol (1e-9) times the amplitude scale f / (c wn) = 0.18 / 0.05 = 3.6 m
    assert!((tol - 3.6e-9).abs() < 1e-22, "{tol}");
    assert_eq!(s["steady_tol"], 1e-9);
    assert_eq!(s["max_periods"], 20000);
    assert_eq!(s["unsteady"], 0);
    assert!(s["steady_definition"].is_string());
    for dir in ["up", "down"] {
        for p in s[dir].as_array().unwrap() {
            assert_eq!(p["steady"], true);
            let n = p["periods"].as_u64().unwrap();
            assert!((1..20000).contains(&n));
            let c = p["steady_change"].as_f64().unwrap();
            assert!((0.0..=tol).contains(&c), "{c}");
        }
    }
    // the text output says it too
    let out = run(&args[..args.len()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("steady to 3.600e-9 m per period")
            && text.contains("0 frequencies did not settle"),
        "{text}"
    );
}

/// `--harmonics auto` prints the change table and the H chosen; the document carries `tol`,
/// `convergence` and the Hill-Floquet agreement.
#[test]
fn auto_harmonics_print_the_change_table_and_the_hill_floquet_agreement() {
    let mut args = NLVIB.to_vec();
    args.extend(["--tol", "1e-8"]);
    let out = run(&args);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("Harmonic balance: H = 11 (odd harmonics)"),
        "{text}"
    );
    assert!(text.contains("Convergence in H") && text.contains("change from H - 2 [m]"));
    for h in ["3", "5", "7", "9", "11"] {
        assert!(
            text.lines()
                .any(|l| l.split_whitespace().next() == Some(h) && l.contains("e-")),
            "row {h}: {text}"
        );
    }
    assert!(text.contains("Hill against Floquet (DOP853): largest multiplier difference"));
    let v = json(&args);
    assert_eq!(v["tol"], 1e-8);
    let rows = v["convergence"].as_array().unwrap();
    assert_eq!(
        rows.iter()
            .map(|r| r["harmonics"].as_u64().unwrap())
            .collect::<Vec<_>>(),
        vec![3, 5, 7, 9, 11]
    );
    let d = v["stability_check"]["max_hill_floquet_difference"]
        .as_f64()
        .unwrap();
    assert!(d < 1e-8, "{d}");
}

/// Numbers as a user could type them, mostly plausible.
fn value(lo: f64, hi: f64) -> BoxedStrategy<String> {
    prop_oneof![
        8 => (lo..=hi).prop_map(|v| format!("{v}")),
        1 => prop::sample::select(vec![
            "0", "-0", "-1", "1e-300", "1e300", "1e155", "5e-324", "inf", "-inf", "nan", "abc",
            "", "1e", "0x10", "-1e-6", "0.999999", "2",
        ])
        .prop_map(str::to_string),
    ]
    .boxed()
}

fn response_flags() -> impl Strategy<Value = Vec<String>> {
    let opt = |p: f64, s: BoxedStrategy<String>, flag: &'static str| {
        prop::option::weighted(p, s)
            .prop_map(move |v| v.map(|v| vec![flag.to_string(), v]).unwrap_or_default())
    };
    (
        (
            opt(0.3, value(0.2, 3.0), "--wn"),
            opt(0.3, value(-0.5, 0.5), "--eps"),
            opt(0.5, value(0.01, 0.2), "--zeta"),
            opt(0.3, value(-1.0, 1.0), "--force"),
        ),
        (
            opt(0.97, value(0.1, 1.0), "--omega-from"),
            opt(0.97, value(1.0, 3.0), "--omega-to"),
            opt(
                0.7,
                prop::sample::select(vec![
                    "1", "3", "5", "7", "9", "1", "3", "5", "4", "0", "auto", "x", "99", "100",
                ])
                .prop_map(str::to_string)
                .boxed(),
                "--harmonics",
            ),
            opt(0.2, value(1e-12, 1e-6), "--tol"),
        ),
        (
            prop::sample::select(vec![
                vec![],
                vec![],
                vec![],
                vec!["--all-harmonics"],
                vec!["--backbone-only"],
                vec!["--sweep"],
                vec!["--case", CASE],
                vec!["--case", CASE, "--tendon", "setdown"],
                vec!["--case", CASE, "--tendon", "geometric"],
            ]),
            opt(0.1, value(0.1, 3.0), "--backbone-amplitude"),
        ),
    )
        .prop_map(|((a, b, c, d), (e, f, g, h), (extra, i))| {
            let mut v: Vec<String> = [a, b, c, d, e, f, g, h, i].concat();
            v.extend(extra.iter().map(|s| s.to_string()));
            v
        })
}

fn no_null(v: &Value) -> bool {
    match v {
        Value::Null => false,
        Value::Array(a) => a.iter().all(no_null),
        Value::Object(o) => o.values().all(no_null),
        _ => true,
    }
}

/// Random `response` command lines (fixed seed; `RESPONSE_FUZZ_CASES` sets how many, default
/// 40, a few seconds): no panic, an exit status in {0, 1, 2}, a message on every refusal, no NaN
/// or inf in the output, and with `--json` one document without null. A bigger run:
/// `RESPONSE_FUZZ_CASES=250 cargo test -p tlp-surge-cli --release --test response_api random`
/// (about 6 minutes on 2 cores; 104 runs computed, 17 failed with exit 1, 129 refused).
#[test]
fn random_response_command_lines_never_panic_or_print_nan_inf_or_null() {
    let cases = std::env::var("RESPONSE_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(40);
    let mut runner = TestRunner::new_with_rng(
        Config {
            cases,
            failure_persistence: None,
            ..Config::default()
        },
        TestRng::from_seed(RngAlgorithm::ChaCha, &[9; 32]),
    );
    let flags = (response_flags(), any::<bool>());
    let codes: [std::sync::atomic::AtomicUsize; 3] = Default::default();
    runner
        .run(&flags, |(args, as_json)| {
            let mut args = args;
            if as_json {
                args.push("--json".into());
            }
            let out = cmd()
                .arg("response")
                .args(&args)
                .timeout(Duration::from_secs(120))
                .output()
                .unwrap();
            let stdout = String::from_utf8_lossy(&out.stdout);
            let stderr = String::from_utf8_lossy(&out.stderr);
            let code = out.status.code();
            if let Some(c @ 0..=2) = code {
                codes[c as usize].fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            prop_assert!(
                matches!(code, Some(0..=2)),
                "{args:?}: status {code:?} (killed: silent or panicked?) {stderr}"
            );
            prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
            if code != Some(0) {
                prop_assert!(
                    stderr.starts_with("error: ") && stderr.len() > 12,
                    "{args:?}: {stderr}"
                );
            } else {
                let lower = stdout.to_lowercase();
                prop_assert!(
                    !lower.contains("nan") && !lower.contains("inf"),
                    "{args:?}: {stdout}"
                );
                if as_json {
                    let v: Value = serde_json::from_str(&stdout).map_err(|e| {
                        TestCaseError::fail(format!("{args:?}: not one JSON document: {e}"))
                    })?;
                    prop_assert!(no_null(&v), "{args:?}: null in {stdout}");
                }
            }
            Ok(())
        })
        .unwrap();
    let n: Vec<usize> = codes
        .iter()
        .map(|c| c.load(std::sync::atomic::Ordering::Relaxed))
        .collect();
    eprintln!("exit 0: {}, exit 1: {}, exit 2: {}", n[0], n[1], n[2]);
    // not vacuous: many runs compute, many are refused
    assert!(
        n[0] >= cases as usize / 10 && n[2] >= cases as usize / 10,
        "{n:?}"
    );
}

/// With --case, --force is F [N] (f = F / M in the equation) and amplitudes are in metres;
/// without it the case's wave force is used. At small amplitudes (F = 10 and 20 kN give about
/// 5 and 10 cm at W = 0.05 rad/s, where the tendons are nearly linear) doubling F doubles the
/// amplitude.
#[test]
fn case_force_is_in_newtons() {
    let base = [
        "--case",
        CASE,
        "--zeta",
        "0.05",
        "--omega-from",
        "0.05",
        "--omega-to",
        "0.1",
        "--harmonics",
        "5",
    ];
    let v0 = json(&base);
    assert_eq!(v0["system"]["force_n"], 1.0e6); // the case's wave force
    let run_with = |f: &'static str| {
        let mut args = base.to_vec();
        args.extend(["--force", f]);
        json(&args)
    };
    let (v1, v2) = (run_with("1e4"), run_with("2e4"));
    let s2 = &v2["system"];
    assert_eq!(v1["system"]["force_n"], 1.0e4);
    assert_eq!(s2["force_n"], 2.0e4);
    let m = s2["mass_kg"].as_f64().unwrap();
    assert!((s2["force"].as_f64().unwrap() - 2.0e4 / m).abs() <= 1e-15 * 2.0e4 / m);
    assert_eq!(s2["units"]["amplitude"], "m");
    let a1 = v1["curve"][0]["amp1"].as_f64().unwrap();
    let a2 = v2["curve"][0]["amp1"].as_f64().unwrap();
    assert!(a1 > 0.01 && a1 < 0.2, "{a1}");
    assert!((a2 / a1 - 2.0).abs() < 2e-3, "{a1} {a2}");
}
