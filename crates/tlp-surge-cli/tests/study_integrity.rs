//! Integrity of fatigue studies (issue 17 items 1-6): the shard fingerprint covers the case's
//! content, not its path; a shard's results carry a checksum; shard files are never replaced
//! without `--overwrite` (races, links, folders); `--out` is created; counts have limits.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

fn bin() -> PathBuf {
    assert_cmd::cargo::cargo_bin("tlp-surge")
}

fn shipped_case() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp.toml"
    ))
    .unwrap()
}

/// Runs and returns (exit code, stdout, stderr).
fn run(args: &[&str]) -> (i32, String, String) {
    let out = cmd().args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        err,
    )
}

fn ok(args: &[&str]) -> String {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    out
}

fn refused(args: &[&str], needles: &[&str]) -> String {
    let (code, _, err) = run(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    err
}

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

const SHORT: [&str; 4] = ["--seeds", "2", "--duration", "300"];

fn shard_args<'a>(case: &'a str, shard: &'a str, out: &'a str) -> Vec<&'a str> {
    let mut v = vec!["fatigue", "--case", case];
    v.extend_from_slice(&SHORT);
    v.extend_from_slice(&["--shard", shard, "--out", out]);
    v
}

#[test]
fn fingerprint_covers_the_case_content_not_its_path() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    std::fs::write(&case, shipped_case()).unwrap();
    let shards = dir.path().join("shards");
    let (case_s, out_s) = (s(&case), s(&shards));
    // The same file named two ways is the same study.
    let dotted = s(&dir.path().join(".").join("case.toml"));
    ok(&shard_args(&case_s, "0/2", &out_s));
    ok(&shard_args(&dotted, "1/2", &out_s));
    let f = |k: usize| s(&shards.join(format!("shard-{k}-of-2.json")));
    let merged: Value =
        serde_json::from_str(&ok(&["fatigue", "merge", &f(0), &f(1), "--json"])).unwrap();
    let mut whole = vec!["fatigue", "--case", &case_s, "--json"];
    whole.extend_from_slice(&SHORT);
    let whole: Value = serde_json::from_str(&ok(&whole)).unwrap();
    assert_eq!(merged["annual_damage"], whole["annual_damage"]);
    assert_eq!(merged["fingerprint"], whole["fingerprint"]);
    // The case edited between the shards (gamma and omega_max, as in the issue): refused, with
    // both fingerprints and what differs.
    let edited = shipped_case()
        .replace("omega_max_rad_s = 4.0 ", "omega_max_rad_s = 3.0 ")
        .replace("gamma = \"dnv\"", "gamma = 2.0");
    assert_ne!(edited, shipped_case());
    std::fs::write(&case, edited).unwrap();
    let mut again = shard_args(&case_s, "1/2", &out_s);
    again.push("--overwrite");
    ok(&again);
    let err = refused(
        &["fatigue", "merge", &f(0), &f(1)],
        &["different study", "omega_max_rad_s: 3.0 vs 4.0"],
    );
    let hex: Vec<&str> = err
        .split(|c: char| !c.is_ascii_hexdigit())
        .filter(|w| w.len() == 16)
        .collect();
    assert!(
        hex.len() >= 2 && hex[0] != hex[1],
        "two different fingerprints: {err}"
    );
}

/// Replaces the first `"key": <number>` in `text` by `"key": <with>`.
fn edit_first(text: &str, key: &str, with: &str) -> String {
    let at = text.find(&format!("\"{key}\": ")).unwrap() + key.len() + 4;
    let end = at + text[at..].find([',', '\n']).unwrap();
    format!("{}{with}{}", &text[..at], &text[end..])
}

#[test]
fn shard_results_carry_a_checked_checksum() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    std::fs::write(&case, shipped_case()).unwrap();
    let shards = dir.path().join("shards");
    ok(&shard_args(&s(&case), "0/1", &s(&shards)));
    let file = shards.join("shard-0-of-1.json");
    let text = std::fs::read_to_string(&file).unwrap();
    let doc: Value = serde_json::from_str(&text).unwrap();
    assert!(doc["checksum"].is_string());
    let bits = doc["tasks"][0]["damage_bits"].as_u64().unwrap();
    let tbits = doc["tasks"][0]["tension_max_bits"].as_u64().unwrap();
    let seed = doc["tasks"][0]["seed"].as_u64().unwrap();
    let cases = [
        edit_first(&text, "damage_bits", &(bits + 1).to_string()),
        edit_first(&text, "tension_max_bits", &(tbits ^ 1).to_string()),
        edit_first(&text, "seed", &(seed ^ 1).to_string()),
        edit_first(
            &text,
            "tension_max_bits",
            &0x7ff8_0000_0000_0000_u64.to_string(),
        ),
    ];
    for (i, edited) in cases.iter().enumerate() {
        assert_ne!(edited, &text);
        let bad = dir.path().join(format!("bad-{i}.json"));
        std::fs::write(&bad, edited).unwrap();
        let (code, out, err) = run(&["fatigue", "merge", &s(&bad), "--json"]);
        assert_eq!(code, 2, "edit {i} accepted: {out}{err}");
        assert!(!out.contains("null"), "{out}");
    }
    ok(&["fatigue", "merge", &s(&file), "--json"]);
}

#[test]
fn shard_files_are_never_replaced_without_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    std::fs::write(&case, shipped_case()).unwrap();
    let case_s = s(&case);
    // --out is created (nested), also by runs starting together.
    let nested = dir.path().join("a").join("b");
    let children: Vec<_> = (0..3)
        .map(|k| {
            std::process::Command::new(bin())
                .args(shard_args(&case_s, &format!("{k}/3"), &s(&nested)))
                .output()
                .unwrap()
        })
        .collect();
    for c in &children {
        assert!(c.status.success(), "{}", String::from_utf8_lossy(&c.stderr));
    }
    for k in 0..3 {
        assert!(nested.join(format!("shard-{k}-of-3.json")).is_file());
    }
    // Two runs of the same shard with different seeds, started together: one writes, the
    // other is refused (exit 2); the file holds the winner's study.
    let race = dir.path().join("race");
    let spawn = |seed: &str| {
        let mut a = shard_args(&case_s, "0/2", "");
        a.pop();
        let mut c = std::process::Command::new(bin());
        c.args(a)
            .arg(s(&race))
            .args(["--study-seed", seed, "--json"])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped());
        c.spawn().unwrap()
    };
    let (a, b) = (spawn("1"), spawn("2"));
    let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
    let codes = (a.status.code(), b.status.code());
    assert!(
        codes == (Some(0), Some(2)) || codes == (Some(2), Some(0)),
        "{codes:?}: {} / {}",
        String::from_utf8_lossy(&a.stderr),
        String::from_utf8_lossy(&b.stderr)
    );
    let winner = if a.status.success() { &a } else { &b };
    let said: Value = serde_json::from_slice(&winner.stdout).unwrap();
    let file = race.join("shard-0-of-2.json");
    let written: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    assert_eq!(said["fingerprint"], written["fingerprint"]);
    // A dangling link at the path is refused without --overwrite and left alone.
    #[cfg(unix)]
    {
        let link = race.join("shard-1-of-2.json");
        std::os::unix::fs::symlink(dir.path().join("nowhere"), &link).unwrap();
        refused(&shard_args(&case_s, "1/2", &s(&race)), &["--overwrite"]);
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        std::fs::remove_file(&link).unwrap();
    }
    // A folder at the path: refused even with --overwrite, before computing, no temporary left.
    std::fs::create_dir(race.join("shard-1-of-2.json")).unwrap();
    let mut a = shard_args(&case_s, "1/2", "");
    let race_s = s(&race);
    a.pop();
    a.push(&race_s);
    a.push("--overwrite");
    refused(&a, &["is a folder"]);
    let names: Vec<String> = std::fs::read_dir(&race)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        names.iter().all(|n| !n.contains("tmp")),
        "temporary files left: {names:?}"
    );
    // An --out that is a file is refused.
    let plain = dir.path().join("plain");
    std::fs::write(&plain, "x").unwrap();
    refused(&shard_args(&case_s, "0/2", &s(&plain)), &["not a folder"]);
}

#[test]
fn counts_have_limits_checked_before_work() {
    let dir = tempfile::tempdir().unwrap();
    let case = dir.path().join("case.toml");
    std::fs::write(&case, shipped_case()).unwrap();
    let case_s = s(&case);
    let scatter = dir.path().join("s.csv");
    std::fs::write(&scatter, "hs,tp,probability\n3,8,0.5\n6,10,0.5\n").unwrap();
    let sc = s(&scatter);
    let f = |extra: &[&str]| {
        let mut v = vec!["fatigue", "--case", &case_s, "--duration", "60"];
        v.extend_from_slice(extra);
        v.into_iter().map(str::to_string).collect::<Vec<_>>()
    };
    for (extra, needles) in [
        (
            vec!["--seeds", "1000000000"],
            vec!["--seeds = 1000000000", "1000000"],
        ),
        (
            vec!["--seeds", "18446744073709551615"],
            vec!["--seeds = 18446744073709551615", "1000000"],
        ),
        (
            vec!["--scatter", &sc, "--seeds", "9223372036854775808"],
            vec!["--seeds = 9223372036854775808"],
        ),
        (
            vec!["--scatter", &sc, "--seeds", "600000"],
            vec!["--seeds = 600000", "at most 500000 with 2 sea states"],
        ),
        (
            vec!["--shard", "0/18446744073709551615"],
            vec!["--shard = 0/18446744073709551615", "1000000"],
        ),
    ] {
        let args = f(&extra);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        refused(&refs, &needles);
    }
    // A legitimate shard of a million: merge counts the missing ones, lists a few.
    let out = dir.path().join("m");
    let mut a = vec![
        "fatigue",
        "--case",
        &case_s,
        "--seeds",
        "1",
        "--duration",
        "60",
    ];
    let out_s = s(&out);
    a.extend_from_slice(&["--shard", "0/1000000", "--out", &out_s]);
    ok(&a);
    let file = s(&out.join("shard-0-of-1000000.json"));
    refused(
        &["fatigue", "merge", &file],
        &[
            "missing shard(s) 1/1000000, 2/1000000, 3/1000000, 4/1000000, 5/1000000, ...",
            "(999999 of 1000000 missing)",
        ],
    );
}
