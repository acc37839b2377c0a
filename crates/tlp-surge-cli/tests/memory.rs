//! The memory guard of `free` and `forced`: a record too large is refused before it runs, with
//! the estimate and the flags that reduce it; the DOP853 statistics in the JSON.
#![allow(missing_docs)]

use assert_cmd::Command;

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

#[test]
fn a_record_beyond_half_the_physical_memory_is_refused_up_front() {
    // 5e8 samples x (8 methods x 32 B + 24 B) + 8 MB = 140 GB, on any machine below 280 GB.
    let out = cmd()
        .args(["free", "--duration", "5e6", "--json"])
        .timeout(std::time::Duration::from_secs(10))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    for part in [
        "8 methods x 500000001 samples: about 140 GB",
        "more than half the physical memory",
        "--duration",
        "--output-dt",
        "--method",
        "--max-samples 500000001",
    ] {
        assert!(err.contains(part), "{part:?} not in {err}");
    }
}

#[test]
fn max_samples_sets_the_limit() {
    let out = cmd()
        .args([
            "forced",
            "--duration",
            "100",
            "--method",
            "rk4",
            "--max-samples",
            "10000",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("10001 samples per method, more than --max-samples = 10000")
            && err.contains("1 method x 10001 samples: about 8.56 MB"),
        "{err}"
    );
    let ok = cmd()
        .args([
            "forced",
            "--duration",
            "100",
            "--method",
            "rk4",
            "--max-samples",
            "10001",
        ])
        .arg("--json")
        .output()
        .unwrap();
    assert!(
        ok.status.success(),
        "{}",
        String::from_utf8_lossy(&ok.stderr)
    );
}

#[test]
fn dop853_statistics_separate_stepping_dense_output_and_samples() {
    let out = cmd()
        .args(["free", "--method", "dop853", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let s = &doc["methods"]["dop853"]["stats"];
    // Hairer's counts on the paper's case (see tests/integrate.rs in the library).
    assert_eq!(s["steps"], 6338);
    assert_eq!(s["accepted_steps"], 5965);
    assert_eq!(s["rejected_steps"], 373);
    assert_eq!(s["rhs_evaluations"], 2 + 11 * 6338 + 5965);
    assert_eq!(s["dense_evaluations"], 3 * 5964);
    assert_eq!(s["output_evaluations"], 99_999);
}
