//! `modes` and `rao` with potential-flow hydrodynamics (the shipped Capytaine data of the
//! MIT/NREL hull): the JSON keys, A(omega) and B(omega) per frequency, the iterated natural
//! periods; `sea` and `fatigue` with `--model planar` run the Cummins time domain; bad files and
//! keys exit 2 naming them.
#![allow(clippy::float_cmp)]
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn cases() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases")
}
fn potential_case() -> PathBuf {
    cases().join("mit-nrel-5mw-tlp-planar-potential.toml")
}

fn run(args: &[&str]) -> std::process::Output {
    Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(args)
        .output()
        .unwrap()
}

fn json(args: &[&str]) -> Value {
    let mut a = args.to_vec();
    a.push("--json");
    let out = run(&a);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn rao_json_carries_the_potential_flow_coefficients() {
    let c = potential_case();
    let d = json(&[
        "rao",
        "--case",
        c.to_str().unwrap(),
        "--omega",
        "0.1,0.5,1.0,4.6",
        "--linear-damping",
        "0.02",
    ]);
    assert_eq!(d["hydro"], "potential-flow");
    let a = d["added_mass"].as_array().unwrap();
    let b = d["radiation_damping"].as_array().unwrap();
    assert_eq!(a.len(), 4);
    assert_eq!(b.len(), 4);
    // surge added mass a few percent below Ca = 1 at low frequency; A(inf) above the data
    let strip = 1025.0 * std::f64::consts::PI * 81.0 * 47.89;
    let a11 = a[0][0][0].as_f64().unwrap();
    assert!(a11 < 0.95 * strip && a11 > 0.85 * strip, "{a11}");
    let ainf = d["potential_flow"]["added_mass_infinite"][0][0]
        .as_f64()
        .unwrap();
    assert_eq!(a[3][0][0].as_f64().unwrap(), ainf);
    assert!(b[2][0][0].as_f64().unwrap() > 0.0);
    assert_eq!(b[3][0][0].as_f64().unwrap(), 0.0);
    assert_eq!(d["potential_flow"]["members"][0], "column");
    let w: Vec<String> = d["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    assert!(w.iter().any(|s| s.contains("potential flow from")), "{w:?}");
    // the strip case says so, with its constant added mass and no radiation damping
    let s = json(&[
        "rao",
        "--case",
        cases()
            .join("mit-nrel-5mw-tlp-planar.toml")
            .to_str()
            .unwrap(),
        "--omega",
        "0.1,0.5",
        "--linear-damping",
        "0.02",
    ]);
    assert_eq!(s["hydro"], "strip");
    assert_eq!(s["added_mass"][0], s["added_mass"][1]);
    assert!((s["added_mass"][0][0][0].as_f64().unwrap() / strip - 1.0).abs() < 1e-3);
}

#[test]
fn modes_iterate_the_natural_periods_on_the_added_mass() {
    let c = potential_case();
    let d = json(&["modes", "--case", c.to_str().unwrap()]);
    assert_eq!(d["hydro"], "potential-flow");
    let modes = d["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    for m in modes {
        assert_eq!(m["converged"], true);
        // the period is that of (M + A(omega_n), K): check the surge one by its 1-DOF estimate
        assert!(m["iterations"].as_u64().unwrap() >= 1);
    }
    // each omega_n and shape satisfy omega_n^2 = phi' K phi / phi' (M + A(omega_n)) phi (the
    // Rayleigh quotient, exact for an eigenvector), and its A(omega_n) is the one `rao` gives
    // at omega_n
    let m = |v: &Value| -> [[f64; 3]; 3] {
        let mut o = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                o[i][j] = v[i][j].as_f64().unwrap();
            }
        }
        o
    };
    let (mass, k) = (m(&d["mass"]), m(&d["stiffness"]));
    let mut ks = k;
    for i in 0..3 {
        for j in 0..3 {
            ks[i][j] = 0.5 * (k[i][j] + k[j][i]);
        }
    }
    for mode in modes {
        let w = mode["omega_rad_s"].as_f64().unwrap();
        let a = m(&mode["added_mass"]);
        let phi: Vec<f64> = (0..3).map(|i| mode["shape"][i].as_f64().unwrap()).collect();
        let quad = |x: &[[f64; 3]; 3]| -> f64 {
            (0..3)
                .map(|i| (0..3).map(|j| phi[i] * x[i][j] * phi[j]).sum::<f64>())
                .sum()
        };
        // M + A symmetrised, as documented (Capytaine's A15 and A51 differ by 3e-5)
        let mut total = mass;
        for i in 0..3 {
            for j in 0..3 {
                total[i][j] += 0.5 * (a[i][j] + a[j][i]);
            }
        }
        let rayleigh = (quad(&ks) / quad(&total)).sqrt();
        assert!(
            (rayleigh / w - 1.0).abs() < 1e-6,
            "{}: Rayleigh quotient {rayleigh} vs omega_n {w}",
            mode["name"]
        );
        let r = json(&[
            "rao",
            "--case",
            c.to_str().unwrap(),
            "--omega",
            &format!("{w}"),
            "--linear-damping",
            "0.02",
        ]);
        let ar = m(&r["added_mass"][0]);
        for i in 0..3 {
            for j in 0..3 {
                assert!(
                    (ar[i][j] - a[i][j]).abs() <= 1e-9 * a[0][0],
                    "{}: rao's A({i},{j}) {} vs the mode's {}",
                    mode["name"],
                    ar[i][j],
                    a[i][j]
                );
            }
        }
    }
    // surge, pitch, heave, longest first, as the strip-theory modes
    let names: Vec<&str> = modes.iter().map(|m| m["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["surge", "pitch", "heave"]);
}

/// `sea --model planar` with potential flow: the Cummins record, its memory fit within the
/// tolerance, the time-domain standard deviations near the frequency-domain ones (drag is
/// nonlinear in the record, linearised in the estimate), the same sea as the strip-theory run
/// of the same seed; `fatigue --model planar` runs on it.
#[test]
fn sea_and_fatigue_run_the_cummins_time_domain() {
    let c = potential_case();
    let d = json(&[
        "sea",
        "--case",
        c.to_str().unwrap(),
        "--model",
        "planar",
        "--duration",
        "1800",
    ]);
    let r = &d["response"];
    assert_eq!(r["hydro"], "potential-flow");
    let m = &r["radiation_memory"];
    assert!(m["kernel_error"].as_f64().unwrap() <= 1e-3);
    assert!(m["states"].as_u64().unwrap() > 0);
    // >= 0: B(omega) >= 0 proven on the whole axis (the library's independent check:
    // tests/potential.rs state_space_fit_is_passive_on_the_whole_axis)
    assert!(m["passivity"].as_f64().unwrap() >= 0.0);
    for (k, fd) in [
        ("surge", "surge_std"),
        ("heave", "heave_std"),
        ("pitch", "pitch_std"),
    ] {
        let td = r[k]["std"].as_f64().unwrap();
        let f = r["frequency_domain"][fd].as_f64().unwrap();
        assert!((td / f - 1.0).abs() < 0.15, "{k}: {td} vs {f}");
    }
    let strip = json(&[
        "sea",
        "--case",
        cases()
            .join("mit-nrel-5mw-tlp-planar.toml")
            .to_str()
            .unwrap(),
        "--model",
        "planar",
        "--duration",
        "1800",
    ]);
    assert_eq!(d["record"], strip["record"]);
    assert!(strip["response"].get("radiation_memory").is_none());
    let f = json(&[
        "fatigue",
        "--case",
        c.to_str().unwrap(),
        "--model",
        "planar",
        "--seeds",
        "1",
        "--duration",
        "600",
        "--threads",
        "1",
    ]);
    assert_eq!(f["model"], "planar");
    assert!(f["annual_damage"].as_f64().unwrap() > 0.0);
}

fn temp_case(name: &str, text: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("potential-cli");
    std::fs::create_dir_all(&d).unwrap();
    let p = d.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn bad_potential_flow_input_exits_2_naming_it() {
    let base = std::fs::read_to_string(potential_case()).unwrap();
    // a root that does not exist: the .1 file is named (relative to the case's folder)
    let c = temp_case(
        "missing.toml",
        &base.replace("\"wamit/mit-nrel-5mw-tlp\"", "\"nowhere/hull\""),
    );
    let out = run(&["modes", "--case", c.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("nowhere/hull.1"), "{err}");
    // the member flag without the files
    let no_root: String = base
        .lines()
        .filter(|l| !l.starts_with("potential_flow = \"") && !l.starts_with("ulen_m"))
        .map(|l| format!("{l}\n"))
        .collect();
    let c = temp_case("no-root.toml", &no_root);
    let out = run(&["modes", "--case", c.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("column has potential_flow = true"), "{err}");
    // potential flow together with the Haskind estimate
    let both = base.replace(
        "ulen_m = 1.0",
        "ulen_m = 1.0\nradiation_damping = \"haskind\"",
    );
    let c = temp_case("both.toml", &both);
    let out = run(&["modes", "--case", c.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("radiation_damping"), "{err}");
    // ULEN not > 0
    let c = temp_case(
        "ulen.toml",
        &base
            .replace("ulen_m = 1.0", "ulen_m = -2.0")
            .replace("\"wamit/", &format!("\"{}/wamit/", cases().display())),
    );
    let out = run(&["modes", "--case", c.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("ulen_m = -2"), "{err}");
}
