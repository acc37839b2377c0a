//! Sharded planar fatigue studies (issue 20): shards merged give the unsharded result bit for
//! bit; a planar shard's per-group results are under its checksum; planar and surge shards of
//! one case are different studies; a surge shard file is unchanged by the planar fields.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;

const PLANAR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../cases/mit-nrel-5mw-tlp-planar.toml"
);
const SCATTER: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../examples/data/scatter.csv"
);

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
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

fn study<'a>(model: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![
        "fatigue",
        "--model",
        model,
        "--case",
        PLANAR,
        "--scatter",
        SCATTER,
        "--seeds",
        "2",
        "--duration",
        "400",
    ];
    v.extend_from_slice(extra);
    v
}

fn shards(dir: &Path, model: &str, n: usize) -> Vec<String> {
    let out = dir.to_str().unwrap().to_string();
    for k in 0..n {
        let spec = format!("{k}/{n}");
        ok(&study(model, &["--shard", &spec, "--out", &out]));
    }
    (0..n)
        .map(|k| {
            dir.join(format!("shard-{k}-of-{n}.json"))
                .to_str()
                .unwrap()
                .to_string()
        })
        .collect()
}

/// The result keys that do not depend on timing.
fn result(doc: &str) -> Value {
    let mut v: Value = serde_json::from_str(doc).unwrap();
    let m = v.as_object_mut().unwrap();
    for k in [
        "records_per_core_minute",
        "records_per_wall_minute",
        "threads",
    ] {
        m.remove(k);
    }
    v
}

#[test]
fn planar_shards_merge_to_the_unsharded_result_bit_for_bit() {
    let tmp = tempfile::tempdir().unwrap();
    let files = shards(tmp.path(), "planar", 3);
    // in another order than written
    let mut args = vec!["fatigue", "merge", "--json"];
    args.extend(files.iter().rev().map(String::as_str));
    let merged = result(&ok(&args));
    let whole = result(&ok(&study("planar", &["--json"])));
    assert_eq!(merged, whole);
    assert_eq!(merged["tendons"].as_array().unwrap().len(), 4);
    // per group, damage and tension extremes all came through the shard files
    let shard: Value = serde_json::from_str(&std::fs::read_to_string(&files[0]).unwrap()).unwrap();
    let groups = shard["tasks"][0]["groups"].as_array().unwrap();
    assert_eq!(groups.len(), 4);
    assert_eq!(
        shard["config"]["planar"]["groups"]
            .as_array()
            .unwrap()
            .len(),
        4
    );
}

#[test]
fn planar_group_results_are_under_the_checksum_and_studies_do_not_mix() {
    let tmp = tempfile::tempdir().unwrap();
    let files = shards(tmp.path(), "planar", 2);
    // a group's damage bits edited (decimals with them): the checksum refuses it
    let text = std::fs::read_to_string(&files[1]).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    let g = &mut v["tasks"][0]["groups"][2];
    let d = g["damage"].as_f64().unwrap() * 0.5;
    g["damage"] = serde_json::json!(d);
    g["damage_bits"] = serde_json::json!(d.to_bits());
    std::fs::write(&files[1], serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let (code, _, err) = run(&["fatigue", "merge", &files[0], &files[1]]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("checksum"), "{err}");
    // a surge shard of the same case is another study
    std::fs::write(&files[1], &text).unwrap();
    let surge = tmp.path().join("surge");
    let surge_files = shards(&surge, "surge", 2);
    let (code, _, err) = run(&["fatigue", "merge", &files[0], &surge_files[1]]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("different study"), "{err}");
    // and a surge shard file carries no planar fields
    let s = std::fs::read_to_string(&surge_files[0]).unwrap();
    assert!(
        !s.contains("\"planar\"") && !s.contains("\"groups\""),
        "{s}"
    );
    ok(&["fatigue", "merge", &files[0], &files[1]]);
}
