//! Issue 8's parsing rules bind the commands added after it (sea, loads, sn, damage, fatigue):
//! every number a user can type reaches the range check, and the refusal names the flag, the
//! value as typed and the valid range.

use assert_cmd::Command;
use std::path::PathBuf;

fn case() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml")
}

fn refused(args: &[&str], needle: &str) {
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: {err:?} lacks {needle:?}");
    assert!(!err.contains("unexpected argument"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn signed_exponents_and_infinities_reach_the_range_check() {
    let c = case();
    let c = c.to_str().unwrap();
    refused(
        &["sea", "--case", c, "--hs", "-1e-6", "--no-response"],
        "invalid --hs = -1e-6: must be a finite number > 0 m",
    );
    refused(
        &["sea", "--case", c, "--tp", "-inf", "--no-response"],
        "invalid --tp = -inf: must be a finite number > 0 s",
    );
    refused(
        &["sea", "--case", c, "--at", "-1.5e-3,2", "--no-response"],
        "invalid --at = -1.5e-3: must be a finite number >= 0 s",
    );
    refused(
        &[
            "loads",
            "--case",
            c,
            "--omega",
            "-1e+6",
            "--wave-amplitude",
            "1",
        ],
        "invalid --omega = -1e+6: must be a finite number > 0 rad/s",
    );
    refused(
        &[
            "loads",
            "--case",
            c,
            "--omega",
            "abc",
            "--wave-amplitude",
            "1",
        ],
        "invalid --omega = abc: not a number; must be a finite number > 0 rad/s",
    );
    refused(
        &[
            "sn",
            "--curve",
            "DNV-RP-C203:2016:D:air",
            "--stress",
            "-1e-3",
        ],
        "invalid --stress = -1e-3: must be a finite number >= 0 MPa",
    );
    refused(
        &["fatigue", "--case", c, "--hs", "-2.5e-1"],
        "invalid --hs = -2.5e-1: must be a finite number > 0 m",
    );
}

/// A wave frequency so small that the wavenumber underflows printed NaN and -inf in `loads`'s
/// text output (found by the big fuzz run): refused with the valid range, in text and JSON.
#[test]
fn loads_refuses_a_vanishing_wave_frequency() {
    let c = case();
    let c = c.to_str().unwrap();
    for extra in [&[][..], &["--json"][..]] {
        let mut args = vec![
            "loads",
            "--case",
            c,
            "--omega",
            "1e-300",
            "--wave-amplitude",
            "0.1",
        ];
        args.extend_from_slice(extra);
        refused(&args, "[0.001, 20] rad/s");
    }
}

/// Inputs beyond any sea, found by the big fuzz run as exit 1 (a failure) where they are the
/// input's fault: a significant wave height above 100 m, RAO frequencies outside linear wave
/// theory, a contour point of an absurd return period in `assess` — each refused, exit 2.
#[test]
fn inputs_beyond_any_sea_are_refused_not_failed() {
    let planar = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp-planar.toml"
    );
    let c = case();
    let c = c.to_str().unwrap();
    refused(
        &[
            "sea",
            "--case",
            planar,
            "--model",
            "planar",
            "--hs",
            "1e150",
            "--duration",
            "300",
        ],
        "[1e-6, 100] m",
    );
    // A vanishing Hs: the spectrum's moments underflow (1e-160 was refused as "invalid
    // omega_max", 1e-300 as "record.tz_discrete cannot be computed", "invalid m0 = 0" in
    // `extremes`, and `rao` printed zeros); refused naming hs and its range in every command.
    for args in [
        vec!["sea", "--case", c, "--hs", "1e-300", "--duration", "300"],
        vec!["sea", "--case", c, "--hs", "1e-160", "--duration", "300"],
        vec!["extremes", "--case", c, "--hs", "1e-300"],
        vec![
            "fatigue",
            "--case",
            c,
            "--hs",
            "1e-300",
            "--seeds",
            "1",
            "--duration",
            "300",
        ],
        vec!["rao", "--case", planar, "--hs", "1e-300"],
        vec!["extremes", "--case", planar, "--hs", "9e-7"],
    ] {
        refused(&args, "invalid hs = ");
        refused(&args, "[1e-6, 100] m");
    }
    // A Tp outside any sea (found by the big fuzz run): 5e-324 s failed in the planar study as
    // "the stiffness matrix is singular" and 9e-288 s in `rao` as "invalid omega = 2.3e287"
    // (both exit 1, their numbers in 300 digits); 1e300 s gave "invalid m0 = 0" and `rao`
    // printed a response. Refused naming tp and its range.
    for tp in ["5e-324", "9.235275557313929e-288", "0.4", "1e300"] {
        for args in [
            vec!["rao", "--case", planar, "--hs", "7.7", "--tp", tp],
            vec![
                "fatigue",
                "--case",
                planar,
                "--model",
                "planar",
                "--hs",
                "17.6",
                "--tp",
                tp,
                "--seeds",
                "1",
                "--duration",
                "300",
            ],
            vec!["extremes", "--case", c, "--tp", tp],
            vec!["sea", "--case", c, "--tp", tp, "--duration", "300"],
        ] {
            refused(&args, "invalid tp = ");
            refused(&args, "[0.5, 100] s");
        }
    }
    refused(
        &[
            "rao",
            "--case",
            planar,
            "--omega-from",
            "0.4",
            "--omega-to",
            "1e308",
            "--points",
            "10",
        ],
        "[0.001, 20] rad/s",
    );
    refused(
        &[
            "assess",
            "--case",
            c,
            "--return-period",
            "1e102",
            "--points",
            "11",
            "--seeds",
            "0",
            "--fatigue-seeds",
            "1",
            "--fatigue-duration",
            "600",
        ],
        "invalid hs",
    );
}

/// Found by the big fuzz run: a three-row PSD whose irregularity is 1 - 1e-16 gives finite R
/// but D1 = 0 and Q = .../D1 not finite; `damage` marked Dirlik not computable with "(NaN)
/// ... scale the PSD down" (wrong advice for m0 = 1.1 MPa², and a NaN in an exit-0 document).
/// Any non-finite Dirlik parameter is the single-frequency case, said in words.
#[test]
fn damage_names_the_single_frequency_case_and_prints_no_nan() {
    let dir = tempfile::tempdir().unwrap();
    let psd = dir.path().join("psd.csv");
    std::fs::write(
        &psd,
        "0.000000001,-0e0\n0.21447392036964794,2.196853187834421\n1.0006956137143075,1e-300\n",
    )
    .unwrap();
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(["damage", "--psd"])
        .arg(&psd)
        .args([
            "--sn",
            "DNV-RP-C203:2016:D:air",
            "--duration",
            "3600",
            "--json",
        ])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let why = doc["not_computable"]["dirlik"].as_str().unwrap();
    assert!(why.contains("single-frequency spectrum"), "{why}");
    assert!(
        !stdout.contains("NaN") && !stdout.contains("scale the PSD down"),
        "{stdout}"
    );
    assert!(doc["damage"]["narrow_band"].as_f64().unwrap() > 0.0);
}

/// Found by the big fuzz run: a planar case with `water_depth_m = 1e308` made `rao` fail
/// (exit 1) with the false "invalid omega = 1.66: must be a finite number > 0 rad/s" (omega^2
/// h / g overflowed in the wavenumber). The depth is refused where it is read, naming it.
#[test]
fn a_water_depth_beyond_any_ocean_is_refused_naming_it() {
    let planar = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp-planar.toml"
    );
    let text = std::fs::read_to_string(planar).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("deep.toml");
    let deep = text.replacen("water_depth_m = 200.0", "water_depth_m = 1e308", 1);
    assert_ne!(deep, text);
    std::fs::write(&p, deep).unwrap();
    let p = p.to_str().unwrap();
    for args in [
        vec![
            "rao",
            "--case",
            p,
            "--points",
            "4",
            "--linear-damping",
            "0.02",
        ],
        vec!["modes", "--case", p],
    ] {
        refused(&args, "invalid water_depth_m = 1e308");
        refused(&args, "(0, 1e5] m");
    }
}
