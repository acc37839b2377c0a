//! End-to-end tests of `rainflow`, `sn`, `damage`: the JSON contract, bad input, exit codes.
#![allow(missing_docs)]
#![allow(clippy::float_cmp)] // counts and ranges of the ASTM example are exact

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;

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
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(!text.contains("null") && !text.contains("NaN") && !text.contains("inf"));
    serde_json::from_str(&text).expect("one JSON document on stdout")
}

fn fails(args: &[&str], code: i32, needle: &str) {
    let out = cmd().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(code), "{args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(needle), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().into_owned()
}

fn npy(dir: &Path, name: &str, values: &[f64]) -> String {
    let header = format!(
        "{{'descr': '<f8', 'fortran_order': False, 'shape': ({},), }}",
        values.len()
    );
    let mut h = header.into_bytes();
    while (10 + h.len() + 1) % 64 != 0 {
        h.push(b' ');
    }
    h.push(b'\n');
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend_from_slice(&(h.len() as u16).to_le_bytes());
    bytes.extend_from_slice(&h);
    for v in values {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p.to_string_lossy().into_owned()
}

const ASTM: [f64; 9] = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];

#[test]
fn rainflow_json_contract_on_the_astm_example() {
    let dir = tempfile::tempdir().unwrap();
    let csv = write(
        dir.path(),
        "h.csv",
        "t,load\n0,-2\n1,1\n2,-3\n3,5\n4,-1\n5,3\n6,-4\n7,4\n8,-2\n",
    );
    let v = json(&[
        "rainflow",
        &csv,
        "--column",
        "load",
        "--bins",
        "0,4,8,9",
        "--cycles",
        "--sn",
        "m=3,log_a=12",
    ]);
    assert_eq!(v["total_cycles"], 4.0);
    assert_eq!(v["full_cycles"], 1);
    assert_eq!(v["half_cycles"], 6);
    assert_eq!(v["max_range"], 9.0);
    assert_eq!(v["range_count_sum"], 23.0);
    let h = v["histogram"].as_array().unwrap();
    let counts: Vec<f64> = h.iter().map(|b| b["count"].as_f64().unwrap()).collect();
    assert_eq!(counts, vec![0.5, 2.0, 1.5]);
    assert_eq!(h[1]["lo"], 4.0);
    assert_eq!(h[1]["hi"], 8.0);
    let cycles = v["cycles"].as_array().unwrap();
    assert_eq!(cycles.len(), 7);
    assert_eq!(cycles[2]["range"], 4.0);
    assert_eq!(cycles[2]["mean"], 1.0);
    assert_eq!(cycles[2]["count"], 1.0);
    let d = (0.5 * 27.0 + 1.5 * 64.0 + 0.5 * 216.0 + 512.0 + 0.5 * 729.0) / 1e12;
    assert!((v["damage"].as_f64().unwrap() / d - 1.0).abs() < 1e-14);
    // The same by column index, from a .npy, and with the repeated residue.
    let by_index = json(&["rainflow", &csv, "--column", "1"]);
    assert_eq!(by_index["total_cycles"], 4.0);
    let n = npy(dir.path(), "h.npy", &ASTM);
    let from_npy = json(&["rainflow", &n]);
    assert_eq!(from_npy["range_count_sum"], 23.0);
    let rep = json(&["rainflow", &n, "--residue", "repeat"]);
    assert_eq!(rep["half_cycles"], 0);
    // Header-less single column.
    let plain = write(dir.path(), "p.csv", "-2\n1\n-3\n5\n-1\n3\n-4\n4\n-2\n");
    assert_eq!(json(&["rainflow", &plain])["max_range"], 9.0);
    // Text output works too.
    let out = cmd()
        .args(["rainflow", &plain, "--cycles"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("1 full, 6 half"));
}

#[test]
fn rainflow_bad_input_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let empty = write(dir.path(), "e.csv", "# nothing\n");
    fails(&["rainflow", &empty], 2, "empty");
    let nan = write(dir.path(), "n.csv", "1\n2\nnan\n");
    fails(&["rainflow", &nan], 2, "n.csv: line 3");
    let inf = npy(dir.path(), "i.npy", &[1.0, f64::INFINITY, 0.0]);
    fails(&["rainflow", &inf], 2, "value 1 (from 0) is inf");
    let two = write(dir.path(), "t.csv", "a,b\n1,2\n3,4\n");
    fails(&["rainflow", &two], 2, "--column");
    fails(
        &["rainflow", &two, "--column", "c"],
        2,
        "invalid --column = c",
    );
    fails(
        &["rainflow", &two, "--column", "5"],
        2,
        "invalid --column = 5",
    );
    let ok = write(dir.path(), "o.csv", "1\n2\n1\n");
    fails(&["rainflow", &ok, "--residue", "full"], 2, "--residue");
    fails(&["rainflow", &ok, "--bins", "3,1"], 2, "--bins");
    fails(&["rainflow", &ok, "--sn", "nope"], 2, "unknown S-N curve");
    fails(&["rainflow", "/nonexistent/x.csv"], 2, "cannot read");
    let bad_npy = write(dir.path(), "b.npy", "not numpy");
    fails(&["rainflow", &bad_npy], 2, "npy");
}

#[test]
fn sn_json_contract() {
    let v = json(&[
        "sn",
        "--curve",
        "DNV-RP-C203:2016:D:air",
        "--stress",
        "100,200",
    ]);
    let n: Vec<f64> = v["cycles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!((n[0] / 10f64.powf(12.164 - 6.0) - 1.0).abs() < 1e-12);
    assert!((n[1] / 10f64.powf(12.164 - 3.0 * 200f64.log10()) - 1.0).abs() < 1e-12);
    let t = json(&[
        "sn",
        "--curve",
        "DNV-RP-C203:2016:D:seawater-cp",
        "--thickness-mm",
        "50",
        "--stress",
        "100",
    ]);
    let f = 2f64.powf(0.2);
    let n = t["cycles"][0].as_f64().unwrap();
    assert!((n / 10f64.powf(11.764 - 3.0 * (100.0 * f).log10()) - 1.0).abs() < 1e-12);
    let c = json(&["sn", "--curve", "m=3,log_a=12.164", "--stress", "10"]);
    assert!((c["cycles"][0].as_f64().unwrap() / 10f64.powf(9.164) - 1.0).abs() < 1e-12);
    fails(
        &["sn", "--curve", "DNV-RP-C203:2016:D:mud", "--stress", "1"],
        2,
        "environment `mud`",
    );
    fails(
        &["sn", "--curve", "DNV-RP-C203:2016:D:air", "--stress", "-5"],
        2,
        "invalid --stress = -5",
    );
    fails(
        &[
            "sn",
            "--curve",
            "DNV-RP-C203:2016:D:air",
            "--stress",
            "5",
            "--thickness-mm",
            "0",
        ],
        2,
        "invalid --thickness-mm = 0: must be a finite number > 0 mm",
    );
}

#[test]
fn damage_json_contract_and_refusals() {
    let dir = tempfile::tempdir().unwrap();
    // S = 2 MPa^2 s/rad on [1, 3] rad/s: m0 = 4, m2 = 20 (trapezoid), nu0 = sqrt(5)/2pi.
    let psd = write(dir.path(), "psd.csv", "omega,S\n1,2\n3,2\n");
    let v = json(&[
        "damage",
        "--psd",
        &psd,
        "--sn",
        "m=3,log_a=12",
        "--duration",
        "3600",
    ]);
    assert_eq!(v["moments"]["m0"], 4.0);
    assert_eq!(v["moments"]["m1"], 8.0);
    assert_eq!(v["moments"]["m2"], 20.0);
    assert_eq!(v["moments"]["m4"], 164.0);
    let nu0 = 5f64.sqrt() / (2.0 * std::f64::consts::PI);
    let gamma_2_5 = 0.75 * std::f64::consts::PI.sqrt();
    let nb = nu0 * 3600.0 * (2.0 * 8f64.sqrt()).powi(3) * gamma_2_5 / 1e12;
    let got = v["damage"]["narrow_band"].as_f64().unwrap();
    assert!((got / nb - 1.0).abs() < 1e-12, "{got} {nb}");
    assert!(v["damage"]["dirlik"].as_f64().unwrap() > 0.0);
    assert!(v["damage"]["jiao_moan"].as_f64().unwrap() > 0.0);
    let dec = write(dir.path(), "d.csv", "1,1\n0.5,1\n");
    fails(
        &[
            "damage",
            "--psd",
            &dec,
            "--sn",
            "m=3,log_a=12",
            "--duration",
            "1",
        ],
        2,
        "omega must increase strictly",
    );
    fails(
        &[
            "damage",
            "--psd",
            &psd,
            "--sn",
            "m=3,log_a=12",
            "--duration",
            "-1",
        ],
        2,
        "invalid --duration",
    );
    fails(
        &["damage", "--psd", &psd, "--sn", "m=3", "--duration", "1"],
        2,
        "missing `log_a`",
    );
    let three = write(dir.path(), "3.csv", "1,1,1\n2,1,1\n");
    fails(
        &[
            "damage",
            "--psd",
            &three,
            "--sn",
            "m=3,log_a=12",
            "--duration",
            "1",
        ],
        2,
        "3 columns",
    );
}

fn case_path() -> String {
    concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp.toml"
    )
    .to_string()
}

/// The fields of a study result that must be identical between runs, shards and merges.
fn numbers(v: &Value) -> Value {
    serde_json::json!({
        "sea_states": v["sea_states"], "annual_damage": v["annual_damage"],
        "life_years": v["life_years"], "dff": v["dff"], "passes": v["passes"],
        "records": v["records"], "fingerprint": v["fingerprint"],
    })
}

#[test]
fn fatigue_study_shards_and_merge() {
    let dir = tempfile::tempdir().unwrap();
    let scatter = write(
        dir.path(),
        "scatter.csv",
        "hs,tp,probability\n3,8,0.6\n6,10,0.4\n",
    );
    let case = case_path();
    let base = [
        "fatigue",
        "--case",
        &case,
        "--scatter",
        &scatter,
        "--seeds",
        "2",
        "--duration",
        "300",
    ];
    let whole = json(&[&base[..], &["--threads", "2"]].concat());
    let states = whole["sea_states"].as_array().unwrap();
    assert_eq!(states.len(), 2);
    for key in ["hs", "tp", "probability", "damage_mean", "damage_std"] {
        assert!(states[0][key].is_number(), "{key}");
    }
    let seeds = states[1]["seeds"].as_array().unwrap();
    assert_eq!(seeds.len(), 2);
    for key in ["seed", "damage", "tension_max"] {
        assert!(seeds[0][key].is_number(), "{key}");
    }
    for key in [
        "annual_damage",
        "life_years",
        "dff",
        "records",
        "records_per_core_minute",
    ] {
        assert!(whole[key].is_number(), "{key}");
    }
    assert!(whole["passes"].is_boolean());
    assert_eq!(whole["records"], 4);
    // One thread gives the same numbers.
    let serial = json(&[&base[..], &["--threads", "1"]].concat());
    assert_eq!(numbers(&serial), numbers(&whole));
    // Three shards, merged in another order.
    let out = dir.path().join("shards");
    std::fs::create_dir(&out).unwrap();
    let out_s = out.to_string_lossy().into_owned();
    for k in 0..3 {
        let shard = format!("{k}/3");
        json(&[&base[..], &["--shard", &shard, "--out", &out_s]].concat());
    }
    let f = |k: usize| {
        out.join(format!("shard-{k}-of-3.json"))
            .to_string_lossy()
            .into_owned()
    };
    let merged = json(&["fatigue", "merge", &f(2), &f(0), &f(1)]);
    assert_eq!(numbers(&merged), numbers(&whole));
    // Missing and duplicate shards, an existing shard file.
    fails(
        &["fatigue", "merge", &f(0), &f(1)],
        2,
        "missing shard(s) 2/3",
    );
    fails(
        &["fatigue", "merge", &f(0), &f(1), &f(1), &f(2)],
        2,
        "given twice",
    );
    fails(
        &[&base[..], &["--shard", "0/3", "--out", &out_s]].concat(),
        2,
        "--overwrite",
    );
    // Output folder.
    let res = dir.path().join("res");
    let res_s = res.to_string_lossy().into_owned();
    json(&[&base[..], &["--out", &res_s]].concat());
    assert!(res.join("result.json").is_file() && res.join("seeds.csv").is_file());
    fails(&[&base[..], &["--out", &res_s]].concat(), 2, "--overwrite");
}

#[test]
fn fatigue_bad_input_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let case = case_path();
    let bad_p = write(dir.path(), "s.csv", "3,8,0.6\n6,10,0.3\n");
    fails(
        &[
            "fatigue",
            "--case",
            &case,
            "--scatter",
            &bad_p,
            "--duration",
            "100",
        ],
        2,
        "probabilities sum to 0.8999",
    );
    fails(
        &[
            "fatigue",
            "--case",
            &case,
            "--shard",
            "3/3",
            "--duration",
            "100",
        ],
        2,
        "invalid --shard = 3/3",
    );
    fails(
        &["fatigue", "--case", &case, "--sn", "DNV-RP-C203:2016:Z:air"],
        2,
        "detail `Z`",
    );
    // the flag is blamed, not the case file's [fatigue] section (issue 19.9)
    let out = cmd()
        .args(["fatigue", "--case", &case, "--sn", "X"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(err.contains("invalid --sn = \"X\""), "{err}");
    assert!(!err.contains("[fatigue]"), "{err}");
    fails(
        &[
            "fatigue",
            "--case",
            &case,
            "--dff",
            "0.5",
            "--duration",
            "100",
        ],
        2,
        "dff",
    );
    fails(
        &[
            "fatigue",
            "--case",
            &case,
            "--hs",
            "-1",
            "--tp",
            "10",
            "--duration",
            "100",
        ],
        2,
        "hs = -1",
    );
    fails(&["fatigue", "--case", &case, "--seeds", "0"], 2, "--seeds");
    let garbage = write(dir.path(), "g.json", "{}");
    fails(&["fatigue", "merge", &garbage], 2, "not a shard file");
}

/// A sea state whose wave components are refused (here omega_max below 99 % of a Tp 3.58 s
/// sea's energy) is the input's fault, exit 2 before any record runs, for the surge and the planar
/// study alike (the fuzz run found exit 1: the check was in the record's components).
#[test]
fn a_sea_state_the_components_refuse_exits_2() {
    let planar = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp-planar.toml"
    );
    for model in ["surge", "planar"] {
        fails(
            &[
                "fatigue",
                "--case",
                planar,
                "--model",
                model,
                "--hs",
                "5",
                "--tp",
                "3.58",
                "--seeds",
                "1",
                "--duration",
                "300",
            ],
            2,
            "refused: invalid omega_max",
        );
    }
}
