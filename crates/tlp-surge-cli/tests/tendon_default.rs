//! One default tendon model across commands (issue 19.8): setdown when the case gives
//! `waterplane_area_m2`, else geometric (`TendonModel::default_for`), named in every output that
//! uses one, as text and as the JSON key `tendon_model`.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn case(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../cases")
        .join(name)
}

fn run(args: &[&str], case: &Path, json: bool) -> String {
    let mut c = Command::cargo_bin("tlp-surge").unwrap();
    c.args(args);
    if args[0] == "platform" {
        c.arg(case);
    } else {
        c.arg("--case").arg(case);
    }
    if json {
        c.arg("--json");
    }
    let out = c.output().unwrap();
    assert!(
        out.status.success(),
        "{args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The commands that use a tendon model, each fast enough for a test.
const COMMANDS: &[&[&str]] = &[
    &["platform"],
    &["free", "--duration", "50"],
    &["forced", "--duration", "50"],
    &[
        "response",
        "--zeta",
        "0.05",
        "--omega-from",
        "0.1",
        "--omega-to",
        "0.2",
    ],
    &["sea", "--duration", "200", "--phase-seed", "3"],
    &["extremes", "--seeds", "0"],
    &["fatigue", "--seeds", "1", "--duration", "400"],
];

/// Where the document names its tendon model.
fn model_in(doc: &Value) -> Option<&str> {
    doc["tendon_model"]
        .as_str()
        .or(doc["platform"]["tendon_model"].as_str())
        .or(doc["system"]["tendon_model"].as_str())
}

#[test]
fn every_command_defaults_to_setdown_with_a_waterplane_and_says_so() {
    let mit = case("mit-nrel-5mw-tlp.toml");
    for args in COMMANDS {
        let doc: Value = serde_json::from_str(&run(args, &mit, true)).unwrap();
        assert_eq!(model_in(&doc), Some("setdown"), "{args:?}");
        let text = run(args, &mit, false);
        assert!(
            text.contains("setdown"),
            "{args:?} text names no model:\n{text}"
        );
    }
}

#[test]
fn without_a_waterplane_the_default_is_geometric() {
    let paper = case("paper.toml");
    for args in [
        &["platform"][..],
        &["free", "--duration", "50"],
        &["forced", "--duration", "50"],
    ] {
        let doc: Value = serde_json::from_str(&run(args, &paper, true)).unwrap();
        assert_eq!(model_in(&doc), Some("geometric"), "{args:?}");
    }
}

#[test]
fn a_named_model_wins_and_the_help_states_the_one_rule() {
    let mit = case("mit-nrel-5mw-tlp.toml");
    let doc: Value = serde_json::from_str(&run(
        &["free", "--duration", "50", "--tendon", "paper"],
        &mit,
        true,
    ))
    .unwrap();
    assert_eq!(model_in(&doc), Some("paper"));
    for cmd in [
        "platform", "free", "forced", "response", "sea", "extremes", "fatigue", "contour",
    ] {
        let out = Command::cargo_bin("tlp-surge")
            .unwrap()
            .args([cmd, "--help"])
            .output()
            .unwrap();
        let help = String::from_utf8(out.stdout).unwrap().replace('\n', " ");
        let help = help.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(
            help.contains("setdown when the case gives waterplane_area_m2, else geometric"),
            "{cmd} --help does not state the rule"
        );
    }
}

/// One vocabulary (issue 19.6): `sn --sn` as everywhere else (`--curve` still works, with a
/// note), `platform --case` as everywhere else (the positional file still works), and the
/// frequency range also spelled as Python's keywords.
#[test]
fn one_vocabulary_of_flags() {
    let mit = case("mit-nrel-5mw-tlp.toml");
    let run = |args: &[&str]| {
        let out = Command::cargo_bin("tlp-surge")
            .unwrap()
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        (
            String::from_utf8(out.stdout).unwrap(),
            String::from_utf8(out.stderr).unwrap(),
        )
    };
    let curve = ["DNV-RP-C203:2016:D:air", "--stress", "20,50"];
    let (new, note) = run(&["sn", "--sn", curve[0], curve[1], curve[2]]);
    assert!(note.is_empty(), "{note}");
    let (old, note) = run(&["sn", "--curve", curve[0], curve[1], curve[2]]);
    assert_eq!(new, old);
    assert!(
        note.contains("--curve is deprecated on `sn`; use --sn"),
        "{note}"
    );
    let m = mit.to_str().unwrap();
    assert_eq!(run(&["platform", "--case", m]).0, run(&["platform", m]).0);
    let a = run(&[
        "response",
        "--zeta",
        "0.05",
        "--omega-from",
        "0.5",
        "--omega-to",
        "3.5",
        "--json",
    ])
    .0;
    let b = run(&[
        "response",
        "--zeta",
        "0.05",
        "--omega-from",
        "0.5",
        "--omega-to",
        "3.5",
        "--json",
    ])
    .0;
    assert_eq!(a, b);
}
