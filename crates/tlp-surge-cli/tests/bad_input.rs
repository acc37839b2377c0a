//! Regression tests of issue 8 (bad input and output safety), items 1-8: one test per item,
//! each of which failed before the fix. Output folders (item 9) are in `output_dirs.rs`.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::time::{Duration, Instant};

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

const PLATFORM: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../cases/mit-nrel-5mw-tlp.toml"
);
const PAPER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cases/paper.toml");

/// Runs and returns (exit status, stdout, stderr).
fn run(args: &[&str]) -> (i32, String, String) {
    let out = cmd().args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Asserts a refusal with exit status 2 whose message holds every needle.
fn refused(args: &[&str], needles: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 2, "{args:?}: stdout {out}\nstderr {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: {err:?} lacks {n:?}");
    }
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    err
}

fn ok_json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: {e}: {out}"))
}

/// Item 1: every numeric flag takes every number a user can type, signed exponents and `-inf`
/// included, and then refuses it by range.
#[test]
fn item1_negative_numbers_with_signed_exponents_are_numbers() {
    for eps in ["-1e-6", "-1.5e-3", "-1e-2", "+1e-3", "-.5"] {
        let v = ok_json(&["frequency", "--eps", eps, "--json"]);
        // Bit for bit: the value typed is the value used.
        assert_eq!(
            v["eps"].as_f64().unwrap().to_bits(),
            eps.parse::<f64>().unwrap().to_bits()
        );
    }
    // -1e+6 is a number; it is refused by physics (escape), not by the parser.
    refused(&["frequency", "--eps", "-1e+6"], &["escape amplitude"]);
    let v = ok_json(&[
        "forced",
        "--x0",
        "-2.5e-1",
        "--duration",
        "20",
        "--method",
        "linear",
        "--json",
    ]);
    assert_eq!(
        v["case"]["x0"].as_f64().unwrap().to_bits(),
        (-0.25f64).to_bits()
    );
    let v = ok_json(&["platform", PLATFORM, "--offsets", "-1e-3,2", "--json"]);
    assert_eq!(
        v["offsets"][0]["x"].as_f64().unwrap().to_bits(),
        (-1e-3f64).to_bits()
    );
    refused(
        &["frequency", "--eps", "-inf"],
        &["invalid --eps = -inf: must be a finite number"],
    );
    refused(
        &["free", "--zeta", "-1e-6"],
        &["invalid --zeta = -1e-6: must be a number in [0, 1)"],
    );
}

/// Item 2: a value that is not a number names the flag, the value and the valid range.
#[test]
fn item2_parse_errors_name_the_flag_the_value_and_the_range() {
    for (args, msg) in [
        (
            &["frequency", "--wn", "abc"][..],
            "invalid --wn = abc: not a number; must be a finite number > 0 rad/s",
        ),
        (
            &["free", "--dt", "1,5"][..],
            "invalid --dt = 1,5: not a number; must be a finite number > 0 s",
        ),
        (
            &["free", "--peaks", "x"][..],
            "invalid --peaks = x: not a number; must be an integer in [1, 1000]",
        ),
        (
            &["free", "--peaks", "2.5"][..],
            "invalid --peaks = 2.5: must be an integer in [1, 1000]",
        ),
        (
            &["platform", PLATFORM, "--offsets", "1,x"][..],
            "invalid --offsets = x: not a number; must be a finite number m",
        ),
    ] {
        refused(args, &[msg]);
    }
}

/// Item 3: a control character in a case file (even in a comment) gets a message.
#[test]
fn item3_control_characters_in_case_files_are_named() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("ctl.toml");
    let mut text = b"# a \x01 b\n".to_vec();
    text.extend(std::fs::read(PAPER).unwrap());
    std::fs::write(&path, text).unwrap();
    let p = path.to_str().unwrap();
    let err = refused(&["platform", p], &[":1:5: control character U+0001"]);
    assert!(
        err.trim_end().len() > "error: ctl.toml:1:5:".len() + 20,
        "{err}"
    );
}

/// Item 4: a result that floating point cannot hold is refused with the input that caused it,
/// and no JSON document holds a null.
#[test]
fn item4_nan_and_inf_are_refused_with_the_input_named() {
    refused(
        &["platform", PLATFORM, "--offsets", "1e155"],
        &["invalid --offsets = 1e155 m"],
    );
    refused(
        &["platform", PLATFORM, "--offsets", "1e102", "--json"],
        &["invalid --offsets = 1e102 m"],
    );
    refused(
        &["platform", PLATFORM, "--surge-amplitude", "1e150"],
        &["invalid --surge-amplitude = 1e150 m"],
    );
    refused(&["frequency", "--eps", "1e308"], &["invalid eps = 1e308"]);
    let tmp = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(PLATFORM).unwrap();
    for (key, value) in [
        ("tendon_length_m", "1e-308"),
        ("water_density_kg_m3", "1e308"),
    ] {
        let mut text = String::new();
        let mut replaced = false;
        for line in base.lines() {
            if line.trim_start().starts_with(&format!("{key} ")) {
                text.push_str(&format!("{key} = {value}\n"));
                replaced = true;
            } else {
                text.push_str(line);
                text.push('\n');
            }
        }
        if !replaced {
            // Optional keys go into the top-level table, before the first [table].
            let at = text.find("\n[").map_or(text.len(), |i| i + 1);
            text.insert_str(at, &format!("{key} = {value}\n"));
        }
        let path = tmp.path().join(format!("{key}.toml"));
        std::fs::write(&path, text).unwrap();
        let err = refused(
            &["platform", path.to_str().unwrap()],
            &[&format!("invalid {key} = {value}")],
        );
        assert!(
            !err.contains("eps ="),
            "the key, not a derived quantity: {err}"
        );
    }
    // The standard outputs hold no null anywhere.
    for args in [
        &["frequency", "--json"][..],
        &["table1", "--json"][..],
        &["free", "--duration", "20", "--json"][..],
        &["forced", "--duration", "20", "--json"][..],
        &["platform", PLATFORM, "--json"][..],
        &["platform", PAPER, "--json"][..],
    ] {
        let v = ok_json(args);
        let text = v.to_string();
        assert!(!text.contains("null"), "{args:?}: {text}");
    }
}

/// Item 5: an output step that cannot resolve the motion is refused (it used to report an
/// aliased 256.637 rad/s for a 1000 rad/s oscillator), and the step it suggests works.
#[test]
fn item5_aliased_spectra_are_refused() {
    let base = [
        "free",
        "--wn",
        "1000",
        "--eps",
        "0",
        "--duration",
        "10",
        "--method",
        "exact,linear,dop853",
    ];
    let err = refused(
        &base,
        &["invalid --output-dt = 0.01 s", "Nyquist", "1000 rad/s"],
    );
    let suggested = err
        .split("use --output-dt <= ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .expect("a suggested step")
        .to_string();
    let mut args = base.to_vec();
    args.extend(["--output-dt", &suggested, "--json"]);
    let v = ok_json(&args);
    for m in ["exact", "linear", "dop853"] {
        let f = v["methods"][m]["peaks"]["displacement"][0]["frequency"]
            .as_f64()
            .unwrap();
        assert!((f / 1000.0 - 1.0).abs() < 1e-6, "{m}: {f}");
    }
    // The forcing frequency counts too.
    refused(
        &[
            "forced",
            "--omega",
            "400",
            "--duration",
            "10",
            "--method",
            "linear",
        ],
        &["W, the forcing frequency"],
    );
}

/// Item 6: a fixed step larger than the output step, or far beyond the method's stability
/// limit for the case, is refused.
#[test]
fn item6_steps_beyond_the_record_or_the_stability_limit_are_refused() {
    refused(
        &[
            "forced",
            "--duration",
            "20",
            "--output-dt",
            "0.05",
            "--dt",
            "25",
        ],
        &["invalid --dt = 25 s", "at most --output-dt = 0.05 s"],
    );
    // Heun at wn dt = 0.5 over 2000 steps grows an oscillation ~5e6-fold: refused, and the
    // suggested step passes.
    let err = refused(
        &[
            "free",
            "--eps",
            "0",
            "--dt",
            "0.5",
            "--output-dt",
            "0.5",
            "--duration",
            "1000",
            "--method",
            "heun",
        ],
        &[
            "invalid --dt = 0.5 s",
            "stability limit of heun",
            "use --dt <= 0.25 s",
        ],
    );
    assert!(err.contains("5.4e6"), "{err}");
    ok_json(&[
        "free",
        "--eps",
        "0",
        "--dt",
        "0.25",
        "--output-dt",
        "0.5",
        "--duration",
        "1000",
        "--method",
        "heun",
        "--json",
    ]);
    // RK4 is stable up to wn dt = 2 sqrt(2): on the hardening case the local frequency
    // sqrt(wn^2 + 3 eps A^2) = sqrt(1 + 3 * 2 * 4) = 5 rad/s, so dt = 0.57 (5 dt = 2.85) is refused while the output step still resolves the exact
    // frequency 2.73 rad/s.
    refused(
        &[
            "free",
            "--eps",
            "2",
            "--initial-amplitude",
            "2",
            "--dt",
            "0.57",
            "--output-dt",
            "0.57",
            "--duration",
            "600",
            "--method",
            "rk4",
        ],
        &["stability limit of rk4", "omega = 5 rad/s"],
    );
}

/// Item 7: messages name the right thing and keep the magnitude of numbers.
#[test]
fn item7_messages_name_the_right_thing() {
    refused(
        &["free", "--initial-amplitude", "nan"],
        &["invalid --initial-amplitude = nan"],
    );
    let err = refused(&["forced", "--wn", "1e308"], &["invalid wn = 1e308"]);
    assert!(!err.contains("hi ="), "{err}");
    let err = refused(&["frequency", "--wn", "1e308"], &["invalid wn = 1e308"]);
    assert!(!err.contains("amplitude = 1"), "{err}");
    refused(
        &["free", "--duration", "0.04", "--output-dt", "0.05"],
        &["--output-dt = 0.05 s", "--duration = 0.04 s"],
    );
    refused(
        &["free", "--reference", "bogus"],
        &["invalid --reference", "bogus"],
    );
    refused(
        &["free", "--method", "bogus"],
        &["invalid --method", "bogus"],
    );
    refused(&["free", "--eps", "1e308"], &["--eps = 1e308"]);
    let err = refused(
        &["free", "--at", "1e308", "--duration", "10"],
        &["--at = 1e308"],
    );
    assert!(!err.contains("000000000000"), "{err}");
    refused(
        &["free", "--eps", "-1e20", "--method", "exact"],
        &["escape amplitude 1.0000e-10 m"],
    );
    let (_, help, _) = run(&["forced", "--help"]);
    for line in help.lines() {
        assert!(line.matches("[default:").count() <= 1, "{line}");
    }
    let (code, out, _) = run(&[
        "free",
        "--duration",
        "10",
        "--at",
        "5,5",
        "--method",
        "exact",
    ]);
    assert_eq!(code, 0);
    let rows = out.lines().filter(|l| l.contains(" 5.0000 ")).count();
    assert_eq!(rows, 1, "{out}");
    refused(
        &[
            "free", "--rtol", "5e-324", "--atol", "0", "--method", "dop853",
        ],
        &["invalid --rtol = 5e-324: must be a number in [1e-14, 1)"],
    );
    let tmp = tempfile::tempdir().unwrap();
    let file = tmp.path().join("afile");
    std::fs::write(&file, "x").unwrap();
    let out = file.join("sub");
    refused(
        &["free", "--duration", "10", "--out", out.to_str().unwrap()],
        &["is a file, not a folder"],
    );
    // The smallest accepted tolerance is met without a step-size underflow.
    let v = ok_json(&[
        "free",
        "--rtol",
        "1e-14",
        "--atol",
        "0",
        "--duration",
        "20",
        "--method",
        "exact,dop853",
        "--json",
    ]);
    let x = |m: &str| v["methods"][m]["samples"][1]["x"].as_f64().unwrap();
    assert!((x("dop853") - x("exact")).abs() < 1e-11);
}

/// Item 8: a run whose step count exceeds --max-steps is refused at once, naming the flag
/// that raises the limit; DOP853, whose step count is not known before, stops at the limit
/// and names the flag too (a failure, exit 1).
#[test]
fn item8_long_runs_are_refused_before_they_start() {
    let (code, _, err) = run(&[
        "free",
        "--method",
        "dop853",
        "--max-steps",
        "5",
        "--duration",
        "10",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("--max-steps = 5 was reached"), "{err}");
    for dt in ["1e-9", "1e-300"] {
        let start = Instant::now();
        refused(
            &["free", "--dt", dt, "--duration", "50", "--method", "heun"],
            &[&format!("invalid --dt = {dt} s"), "--max-steps"],
        );
        assert!(start.elapsed() < Duration::from_secs(20));
    }
    refused(
        &[
            "free",
            "--dt",
            "1e-3",
            "--duration",
            "20",
            "--method",
            "rk4",
            "--max-steps",
            "1000",
        ],
        &["20000 steps", "--max-steps = 1000"],
    );
    ok_json(&[
        "free",
        "--dt",
        "1e-3",
        "--duration",
        "20",
        "--method",
        "rk4",
        "--max-steps",
        "1e5",
        "--json",
    ]);
}

/// Issue 17 item 5: a case with `ea_n = 1e300` (or 1e200) panicked in the sea simulator (a clamp
/// on a NaN natural period); `ea_n` above 1e20 N is refused where the case is read, naming it.
/// Item 6: `sea` caps columns × samples (2000 columns over 3 h asked for 13.8 GB).
#[test]
fn issue17_items5_6_huge_stiffness_and_column_counts_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(PLATFORM).unwrap();
    for ea in ["1e300", "1e200", "1e21"] {
        let p = dir.path().join(format!("ea{ea}.toml"));
        std::fs::write(&p, text.replace("ea_n = 1.5e9", &format!("ea_n = {ea}"))).unwrap();
        let p = p.to_str().unwrap();
        for args in [
            vec!["fatigue", "--case", p, "--seeds", "1", "--duration", "60"],
            vec!["sea", "--case", p, "--duration", "60"],
        ] {
            refused(&args, &["ea_n", "1e20"]);
        }
    }
    // 1e20 itself is accepted and gives the inextensible answer.
    let p = dir.path().join("ea1e20.toml");
    std::fs::write(&p, text.replace("ea_n = 1.5e9", "ea_n = 1e20")).unwrap();
    let v = ok_json(&[
        "sea",
        "--case",
        p.to_str().unwrap(),
        "--duration",
        "60",
        "--json",
    ]);
    assert!(v["response"]["surge"]["std"].as_f64().unwrap() > 0.0);
    let column =
        "\n[[hydro.columns]]\ndiameter_m = 1.0\ndraft_m = 20.0\nca = 1.0\ncd = 1.0\nx_m = 0.0\n";
    let at = text.find("\n[sea]").unwrap();
    let many = format!("{}{}{}", &text[..at], column.repeat(2000), &text[at..]);
    let p = dir.path().join("columns.toml");
    std::fs::write(&p, many).unwrap();
    refused(
        &[
            "sea",
            "--case",
            p.to_str().unwrap(),
            "--duration",
            "10800",
            "--no-response",
        ],
        &["2001 [hydro] columns", "50000000"],
    );
}

/// A refusal says its reason once: `fatigue` printed a case file's refusal twice
/// ("ea.toml:26:1: invalid ea_n = 1e300: ... overflow: invalid ea_n = 1e300: ... overflow"),
/// the location wrapper's text and then its source again, where every other command printed
/// it once. Every command that reads a surge case, with the same bad case.
#[test]
fn a_case_files_refusal_is_said_once_by_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(PLATFORM).unwrap();
    let p = dir.path().join("ea.toml");
    std::fs::write(&p, text.replace("ea_n = 1.5e9", "ea_n = 1e300")).unwrap();
    let p = p.to_str().unwrap();
    for args in [
        vec!["fatigue", "--case", p, "--seeds", "1", "--duration", "60"],
        vec!["sea", "--case", p, "--duration", "60"],
        vec!["extremes", "--case", p],
        vec!["assess", "--case", p],
        vec![
            "loads",
            "--case",
            p,
            "--omega",
            "1",
            "--wave-amplitude",
            "1",
        ],
        vec!["platform", p],
    ] {
        let err = refused(&args, &["invalid ea_n = 1e300"]);
        assert_eq!(
            err.matches("invalid ea_n").count(),
            1,
            "{args:?}: the reason is repeated: {err}"
        );
    }
}
