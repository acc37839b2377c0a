//! End-to-end tests of `tlp-surge loads` and `tlp-surge sea`: the JSON contract, numbers against
//! hand formulas from the case file's inputs, bad inputs (exit 2), output folders.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

fn mit_case() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml")
}

fn run_json(c: &mut Command) -> Value {
    let out = c.arg("--json").output().unwrap();
    assert!(
        out.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(!text.contains("null") && !text.contains("NaN"), "{text}");
    serde_json::from_str(&text).expect("one JSON document on stdout")
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn fails_with(c: &mut Command, code: i32, needle: &str) {
    let out = c.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(code), "{err}");
    assert!(err.contains(needle), "{err:?} lacks {needle:?}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn loads_match_the_closed_form_inertia_of_the_mit_column() {
    let v = run_json(cmd().args(["loads", "--case"]).arg(mit_case()).args([
        "--omega",
        "0.6283",
        "--wave-amplitude",
        "3",
    ]));
    let (w, a, h, d, dia, rho, g) = (0.6283f64, 3.0, 200.0, 47.89, 18.0, 1025.0, 9.81);
    let k = num(&v["wave"]["k"]);
    assert!((w * w - g * k * (k * h).tanh()).abs() < 1e-14);
    assert!(rel(num(&v["wave"]["wavelength"]), 2.0 * PI / k) < 1e-15);
    assert!(rel(num(&v["wave"]["kh"]), k * h) < 1e-15);
    let area = PI * dia * dia / 4.0;
    let inertia = rho * 2.0 * area * w * w * a * ((k * h).sinh() - (k * (h - d)).sinh())
        / (k * (k * h).sinh());
    assert!(rel(num(&v["total"]["inertia_n"]), inertia) < 1e-13);
    let s = |z: f64| (2.0 * k * (z + h)).sinh() / (4.0 * k) + (z + h) / 2.0;
    let drag = 0.5 * rho * 0.6 * dia * a * a * w * w * (s(0.0) - s(-d)) / (k * h).sinh().powi(2);
    assert!(rel(num(&v["total"]["drag_n"]), drag) < 1e-12);
    assert!(num(&v["total"]["max_force_n"]) >= inertia * (1.0 - 1e-12));
    let col = &v["columns"][0];
    assert!(rel(num(&col["diameter_over_wavelength"]), dia * k / (2.0 * PI)) < 1e-14);
    assert!(num(&col["cm_maccamy_fuchs"]) > 1.5);
    assert_eq!(v["warnings"].as_array().unwrap().len(), 0);
    // a short wave: D / L > 0.2 warns
    let v = run_json(cmd().args(["loads", "--case"]).arg(mit_case()).args([
        "--omega",
        "2",
        "--wave-amplitude",
        "1",
    ]));
    let w = v["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1);
    assert!(w[0].as_str().unwrap().contains("MacCamy-Fuchs"));
}

fn short_sea() -> Command {
    sea_with_omega_max("3")
}

fn sea_with_omega_max(w: &str) -> Command {
    let mut c = cmd();
    c.args(["sea", "--case"]).arg(mit_case()).args([
        "--duration",
        "600",
        "--dt",
        "0.5",
        "--omega-max",
        w,
    ]);
    c
}

#[test]
fn sea_json_contract_and_exact_record_moments() {
    let v = run_json(short_sea().args(["--no-response", "--phase-seed", "4", "--at", "0,10.25"]));
    let sp = &v["spectrum"];
    for key in [
        "kind", "hs", "tp", "gamma", "a_gamma", "m0", "m1", "m2", "hs_m0", "tz", "tm01",
    ] {
        assert!(!sp[key].is_null(), "spectrum.{key}");
    }
    assert_eq!(sp["kind"], "jonswap");
    // DNV rule gamma for Hs 6 m, Tp 10 s
    let gamma = (5.75f64 - 1.15 * 10.0 / 6f64.sqrt()).exp();
    assert!(rel(num(&sp["gamma"]), gamma) < 1e-14);
    assert!(rel(num(&sp["a_gamma"]), 1.0 - 0.287 * gamma.ln()) < 1e-14);
    assert!(rel(num(&sp["hs_m0"]), 4.0 * num(&sp["m0"]).sqrt()) < 1e-15);
    assert!(
        rel(
            num(&sp["tz"]),
            2.0 * PI * (num(&sp["m0"]) / num(&sp["m2"])).sqrt()
        ) < 1e-14
    );
    let r = &v["record"];
    assert_eq!(
        num(&r["components"]) as usize,
        (3.0 / (2.0 * PI / 600.0)) as usize
    );
    assert!(rel(num(&r["d_omega"]), 2.0 * PI / 600.0) < 1e-15);
    assert_eq!(r["seed"].as_u64(), Some(4));
    assert!(r["rng"].as_str().unwrap().contains("ChaCha20"));
    assert!(num(&r["eta_mean"]).abs() < 1e-12);
    assert!(rel(num(&r["eta_var"]), num(&r["discrete_m0"])) < 1e-12);
    assert!(rel(num(&r["tz_record"]), num(&r["tz_discrete"])) < 0.05);
    let samples = r["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 2);
    assert!((num(&samples[1]["t"]) - 10.25).abs() < 1e-15);
    let l = &v["loads"];
    for key in ["mean_drift_n", "current_n", "wind_n", "force_std"] {
        assert!(!l[key].is_null(), "loads.{key}");
    }
    assert!(num(&l["force_std"]) > 0.0);
    assert!(v.get("response").is_none());
    let hy = &v["hydro"];
    assert!(rel(num(&hy["added_mass_kg"]), 1025.0 * PI * 81.0 * 47.89) < 1e-14);
    let cm = num(&hy["columns"][0]["cm_maccamy_fuchs_at_peak"]);
    assert!(cm > 1.9 && cm < 2.1, "{cm}");
    // same seed, same record; another seed, another record
    let again =
        run_json(short_sea().args(["--no-response", "--phase-seed", "4", "--at", "0,10.25"]));
    assert_eq!(again["record"], v["record"]);
    let other =
        run_json(short_sea().args(["--no-response", "--phase-seed", "5", "--at", "0,10.25"]));
    assert_ne!(other["record"]["samples"], v["record"]["samples"]);
}

#[test]
fn sea_response_statistics() {
    let v = run_json(short_sea().args(["--tendon", "setdown", "--transient", "300"]));
    let resp = &v["response"];
    for key in ["surge", "setdown", "tension_per_tendon"] {
        for s in ["mean", "std", "min", "max"] {
            assert!(resp[key][s].is_number(), "{key}.{s}");
        }
        assert!(num(&resp[key]["min"]) <= num(&resp[key]["mean"]));
        assert!(num(&resp[key]["mean"]) <= num(&resp[key]["max"]));
    }
    // tendons only gain tension with offset (set-down model), the pretension is 3,833,338 N
    assert!(num(&resp["tension_per_tendon"]["min"]) >= 3_833_338.0 * (1.0 - 1e-12));
    assert!(num(&resp["setdown"]["min"]) >= 0.0);
    assert!(num(&resp["surge"]["std"]) > 0.1);
    assert!((num(&resp["transient_s"]) - 300.0).abs() < 1e-9);
}

#[test]
fn phases_file_csv_and_npy_and_wrong_length() {
    let dir = tempfile::tempdir().unwrap();
    let k = (3.0 / (2.0 * PI / 600.0)) as usize;
    let csv = dir.path().join("phases.csv");
    let phases: Vec<f64> = (0..k).map(|i| (i as f64 * 0.37) % (2.0 * PI)).collect();
    let text: String = std::iter::once("phase_rad".to_string())
        .chain(phases.iter().map(|p| format!("{p}")))
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&csv, text).unwrap();
    let a = run_json(
        short_sea()
            .args(["--no-response", "--at", "3"])
            .arg("--phases")
            .arg(&csv),
    );
    // the same phases as .npy
    let npy = dir.path().join("phases.npy");
    let mut b = b"\x93NUMPY\x01\x00".to_vec();
    let mut header = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({k},), }}");
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    b.extend_from_slice(&(header.len() as u16).to_le_bytes());
    b.extend_from_slice(header.as_bytes());
    for p in &phases {
        b.extend_from_slice(&p.to_le_bytes());
    }
    std::fs::write(&npy, b).unwrap();
    let n = run_json(
        short_sea()
            .args(["--no-response", "--at", "3"])
            .arg("--phases")
            .arg(&npy),
    );
    assert_eq!(a["record"]["samples"], n["record"]["samples"]);
    assert!(a["record"].get("seed").is_none());
    // eta at t = 3 s by hand from the phases and the spectrum
    let sp = &a["spectrum"];
    let (hs, wp, g) = (6.0f64, 2.0 * PI / 10.0, num(&sp["gamma"]));
    let dw = 2.0 * PI / 600.0;
    let s = |w: f64| {
        let sigma: f64 = if w <= wp { 0.07 } else { 0.09 };
        (1.0 - 0.287 * g.ln()) * 5.0 / 16.0
            * hs
            * hs
            * wp.powi(4)
            * w.powi(-5)
            * (-1.25 * (wp / w).powi(4)).exp()
            * g.powf((-(w - wp).powi(2) / (2.0 * sigma * sigma * wp * wp)).exp())
    };
    let eta: f64 = (1..=k)
        .map(|i| {
            let w = i as f64 * dw;
            (2.0 * s(w) * dw).sqrt() * (w * 3.0 + phases[i - 1]).cos()
        })
        .sum();
    assert!((num(&a["record"]["samples"][0]["eta"]) - eta).abs() < 1e-12);
    // wrong length
    std::fs::write(&csv, "0.1\n0.2\n").unwrap();
    fails_with(
        short_sea().arg("--no-response").arg("--phases").arg(&csv),
        2,
        &format!("phases: 2 values given, the record has K = {k} components"),
    );
}

fn case_with(extra: &str, replace: (&str, &str)) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(mit_case())
        .unwrap()
        .replace(replace.0, replace.1)
        + extra;
    let p = dir.path().join("case.toml");
    std::fs::write(&p, text).unwrap();
    (dir, p)
}

#[test]
fn bad_inputs_exit_2_naming_the_key() {
    fails_with(
        short_sea().args(["--hs", "0"]),
        2,
        "invalid --hs = 0: must be a finite number > 0 m",
    );
    fails_with(
        short_sea().args(["--transient", "1e9"]),
        2,
        "invalid transient = 1000000000",
    );
    fails_with(
        cmd()
            .args(["sea", "--case"])
            .arg(mit_case())
            .args(["--duration", "1e6", "--dt", "0.01"]),
        2,
        "invalid dt = 0.01",
    );
    fails_with(
        short_sea().args(["--tp", "-1"]),
        2,
        "invalid --tp = -1: must be a finite number > 0 s",
    );
    fails_with(
        &mut sea_with_omega_max("7"),
        2,
        "invalid omega_max = 7 rad/s",
    );
    fails_with(
        &mut sea_with_omega_max("7"),
        2,
        "Nyquist frequency pi/dt = 6.28",
    );
    fails_with(
        &mut sea_with_omega_max("0.5"),
        2,
        "99 % of the spectrum's m0",
    );
    fails_with(
        cmd()
            .args(["sea", "--case"])
            .arg(mit_case())
            .args(["--dt", "0.7", "--duration", "600"]),
        2,
        "invalid dt = 0.7",
    );
    fails_with(
        short_sea().args(["--gamma", "0.5"]),
        2,
        "invalid gamma = 0.5",
    );
    fails_with(
        short_sea().args(["--spectrum", "bretschneider"]),
        2,
        "unknown spectrum",
    );
    let (_d, p) = case_with("", ("draft_m = 47.89", "draft_m = 250.0"));
    fails_with(
        cmd().args(["sea", "--case"]).arg(&p),
        2,
        "invalid draft_m = 250",
    );
    let (_d, p) = case_with(
        "\n[drift]\nomega_rad_s = [0.2, 0.5, 0.4]\ncoefficient_n_m2 = [1e4, 2e4, 3e4]\n",
        ("", ""),
    );
    fails_with(
        cmd().args(["sea", "--case"]).arg(&p),
        2,
        "invalid omega_rad_s = 0.4",
    );
    fails_with(
        cmd().args(["loads", "--case"]).arg(mit_case()).args([
            "--omega",
            "-1",
            "--wave-amplitude",
            "1",
        ]),
        2,
        "invalid --omega = -1: must be a finite number > 0 rad/s",
    );
}

#[test]
fn drift_and_wind_and_current_enter_the_mean_loads() {
    let (_d, p) = case_with(
        "\n[drift]\nomega_rad_s = [0.2, 2.0]\ncoefficient_n_m2 = [5e4, 5e4]\n\
         [wind]\nthrust_n = 8e5\n[current]\nspeed_m_s = 0.5\n",
        ("", ""),
    );
    let v = run_json(cmd().args(["sea", "--case"]).arg(&p).args([
        "--duration",
        "600",
        "--dt",
        "0.5",
        "--omega-max",
        "2",
        "--transient",
        "0",
    ]));
    let l = &v["loads"];
    // constant T = 5e4 N/m^2 over the components: mean drift = T * 2 * discrete m0
    assert!(
        rel(
            num(&l["mean_drift_n"]),
            5e4 * 2.0 * num(&v["record"]["discrete_m0"])
        ) < 1e-12
    );
    assert!((num(&l["wind_n"]) - 8e5).abs() < 1e-9);
    assert!(
        rel(
            num(&l["current_n"]),
            0.5 * 1025.0 * 0.6 * 18.0 * 47.89 * 0.25
        ) < 1e-14
    );
    let r = &v["response"];
    assert!(num(&r["static_offset_m"]) > 3.0);
    assert!(num(&r["mean_load_n"]) > 8e5 + num(&l["mean_drift_n"]) + num(&l["current_n"]));
}

#[test]
fn out_folder_written_atomically_and_not_overwritten() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sea-out");
    let o = short_sea()
        .args(["--transient", "100"])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "records.csv",
        "spectrum.csv",
        "response_spectra.csv",
        "results.json",
        "spectrum.svg",
        "record.svg",
        "surge.svg",
        "tension.svg",
        "surge_spectrum.png",
        "tension_spectrum.svg",
    ] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let csv = std::fs::read_to_string(out.join("records.csv")).unwrap();
    assert!(csv.starts_with("t_s,eta_m,fixed_hull_force_n,surge_m,"));
    assert_eq!(csv.lines().count(), 1 + 1200);
    fails_with(
        short_sea().arg("--out").arg(&out),
        2,
        "holds an earlier result written by `tlp-surge sea`; pass --overwrite",
    );
    let o = short_sea()
        .args(["--no-response", "--overwrite"])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(!out.join("surge.svg").exists());
    // The old spelling still works, with a deprecation note.
    let o = short_sea()
        .args(["--no-response", "--force"])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("--force is deprecated here; use --overwrite")
    );
}
