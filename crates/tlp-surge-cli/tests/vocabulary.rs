//! One name per meaning (issue 19.6): every renamed flag works under its new name, its older
//! spelling still works with a one-line deprecation note on stderr, and both give the same
//! stdout byte for byte. The seeds also show that the value reaches the computation (another
//! seed gives another record).
#![allow(missing_docs)]
#![allow(clippy::float_cmp)] // the flags' values come back exactly as typed

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn case(name: &str) -> String {
    root()
        .join("cases")
        .join(name)
        .to_str()
        .unwrap()
        .to_string()
}

struct Run {
    stdout: Vec<u8>,
    stderr: String,
}

fn run(args: &[String]) -> Run {
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{args:?}: {stderr}");
    Run {
        stdout: out.stdout,
        stderr,
    }
}

/// `base` with `flag value` inserted after the command word(s).
fn with(base: &[&str], flag: &str, value: &str) -> Vec<String> {
    let mut v: Vec<String> = base.iter().map(|s| s.to_string()).collect();
    v.push(flag.into());
    v.push(value.into());
    v
}

/// Runs `base` once with `new value` and once with `old value`: identical stdout, a note naming
/// both spellings for the old one, no note for the new one. Returns the stdout.
fn same_under_both(base: &[&str], new: &str, old: &str, value: &str) -> Vec<u8> {
    let command = base[0];
    let a = run(&with(base, new, value));
    let b = run(&with(base, old, value));
    assert_eq!(
        String::from_utf8_lossy(&a.stdout),
        String::from_utf8_lossy(&b.stdout),
        "{command}: {new} and {old} differ"
    );
    let note = format!("note: {old} is deprecated on `{command}`; use {new} (the same meaning)");
    assert!(
        b.stderr.contains(&note),
        "{command} {old}: no note in {:?}",
        b.stderr
    );
    assert!(
        !a.stderr.contains("deprecated"),
        "{command} {new}: {:?}",
        a.stderr
    );
    a.stdout
}

#[test]
fn initial_amplitude_on_frequency_and_free() {
    let out = same_under_both(
        &["frequency", "--json"],
        "--initial-amplitude",
        "--amplitude",
        "2",
    );
    let v: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["amplitude"].as_f64(), Some(2.0));
    same_under_both(
        &["free", "--duration", "20", "--method", "exact,rk4"],
        "--initial-amplitude",
        "--amplitude",
        "0.5",
    );
}

#[test]
fn surge_wave_and_backbone_amplitudes() {
    let mit = case("mit-nrel-5mw-tlp.toml");
    let out = same_under_both(
        &["platform", "--case", &mit, "--json"],
        "--surge-amplitude",
        "--amplitude",
        "7",
    );
    let v: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["amplitude"].as_f64(), Some(7.0));
    let out = same_under_both(
        &["loads", "--case", &mit, "--omega", "0.6", "--json"],
        "--wave-amplitude",
        "--amplitude",
        "2",
    );
    let v: Value = serde_json::from_slice(&out).unwrap();
    assert_eq!(v["amplitude_m"].as_f64(), Some(2.0), "{v}");
    same_under_both(
        &["response", "--backbone-only"],
        "--backbone-amplitude",
        "--amplitude",
        "1.5",
    );
}

#[test]
fn omega_from_and_omega_to_on_response_and_rao() {
    // both renamed flags at once: each old spelling gets its own note
    let both = |cmd: &[&str], from: &str, to: &str| {
        let mut v: Vec<String> = cmd.iter().map(|s| s.to_string()).collect();
        v.extend([from.into(), "0.5".into(), to.into(), "1.6".into()]);
        v
    };
    for cmd in [
        &["response", "--zeta", "0.05", "--harmonics", "1", "--json"][..],
        &[
            "rao",
            "--case",
            &case("mit-nrel-5mw-tlp-planar.toml"),
            "--points",
            "5",
            "--json",
        ][..],
    ] {
        let new = run(&both(cmd, "--omega-from", "--omega-to"));
        let old = run(&both(cmd, "--from", "--to"));
        assert_eq!(new.stdout, old.stdout, "{}", cmd[0]);
        assert!(!new.stderr.contains("deprecated"), "{}", new.stderr);
        for (o, n) in [("--from", "--omega-from"), ("--to", "--omega-to")] {
            let note = format!("note: {o} is deprecated on `{}`; use {n}", cmd[0]);
            assert!(old.stderr.contains(&note), "{}", old.stderr);
        }
        let v: Value = serde_json::from_slice(&new.stdout).unwrap();
        let (lo, hi) = if cmd[0] == "rao" {
            let w = v["omega"].as_array().unwrap();
            (w[0].as_f64(), w[w.len() - 1].as_f64())
        } else {
            (v["from"].as_f64(), v["to"].as_f64())
        };
        assert_eq!((lo, hi), (Some(0.5), Some(1.6)), "{}", cmd[0]);
    }
    // the `=` form is caught too
    let old = run(&[
        "response".into(),
        "--from=0.5".into(),
        "--to=1.6".into(),
        "--zeta".into(),
        "0.05".into(),
        "--harmonics".into(),
        "1".into(),
    ]);
    assert!(
        old.stderr.contains("--from is deprecated"),
        "{}",
        old.stderr
    );
}

#[test]
fn phase_seed_on_sea_and_extremes() {
    let mit = case("mit-nrel-5mw-tlp.toml");
    let sea = [
        "sea",
        "--case",
        &mit,
        "--duration",
        "600",
        "--dt",
        "0.5",
        "--omega-max",
        "3",
        "--no-response",
        "--json",
    ];
    let four = same_under_both(&sea, "--phase-seed", "--seed", "4");
    let five = run(&with(&sea, "--phase-seed", "5")).stdout;
    assert_ne!(four, five, "the seed reaches the phases");
    let v: Value = serde_json::from_slice(&four).unwrap();
    assert_eq!(v["record"]["seed"].as_u64(), Some(4));
    let extremes = [
        "extremes",
        "--case",
        &mit,
        "--duration",
        "600",
        "--seeds",
        "1",
        "--json",
    ];
    let seven = same_under_both(&extremes, "--phase-seed", "--seed", "7");
    assert_ne!(seven, run(&with(&extremes, "--phase-seed", "8")).stdout);
}

#[test]
fn study_seed_on_fatigue() {
    let mit = case("mit-nrel-5mw-tlp.toml");
    let base = [
        "fatigue",
        "--case",
        &mit,
        "--seeds",
        "1",
        "--duration",
        "300",
        "--json",
    ];
    // the rates (records per minute) are measured: compare everything else
    let strip = |out: &[u8]| {
        let mut v: Value = serde_json::from_slice(out).unwrap();
        let o = v.as_object_mut().unwrap();
        o.remove("records_per_core_minute");
        o.remove("records_per_wall_minute");
        v
    };
    let new = run(&with(&base, "--study-seed", "3"));
    let old = run(&with(&base, "--seed", "3"));
    assert_eq!(strip(&new.stdout), strip(&old.stdout));
    assert!(old
        .stderr
        .contains("note: --seed is deprecated on `fatigue`; use --study-seed"));
    assert!(!new.stderr.contains("deprecated"));
    assert_eq!(strip(&new.stdout)["study_seed"].as_u64(), Some(3));
    let other = strip(&run(&with(&base, "--study-seed", "4")).stdout);
    assert_ne!(strip(&new.stdout)["annual_damage"], other["annual_damage"]);
}

#[test]
fn phase_seed_on_assess() {
    let mit = case("mit-nrel-5mw-tlp.toml");
    same_under_both(
        &[
            "assess",
            "--case",
            &mit,
            "--points",
            "12",
            "--seeds",
            "3",
            "--fatigue-seeds",
            "1",
            "--fatigue-duration",
            "300",
            "--json",
        ],
        "--phase-seed",
        "--seed",
        "2",
    );
}

#[test]
fn help_shows_only_the_new_names() {
    for (cmd, new, old) in [
        ("frequency", "--initial-amplitude", "--amplitude <"),
        ("free", "--initial-amplitude", "--amplitude <"),
        ("platform", "--surge-amplitude", "--amplitude <"),
        ("loads", "--wave-amplitude", "--amplitude <"),
        ("response", "--backbone-amplitude", "--amplitude <"),
        ("response", "--omega-from", "--from <"),
        ("rao", "--omega-to", "--to <"),
        ("sea", "--phase-seed", "--seed <"),
        ("extremes", "--phase-seed", "--seed <"),
        ("assess", "--phase-seed", "--seed <"),
        ("fatigue", "--study-seed", "--seed <"),
    ] {
        let out = run(&[cmd.into(), "--help".into()]);
        let help = String::from_utf8(out.stdout).unwrap();
        assert!(help.contains(new), "{cmd}: {help}");
        assert!(!help.contains(&format!("  {old}")), "{cmd}: {old} shown");
    }
}
