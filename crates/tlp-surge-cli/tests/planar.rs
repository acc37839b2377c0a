//! `tlp-surge modes` and `tlp-surge rao` on the MIT/NREL planar case: the JSON contract, numbers
//! against hand formulas from the case's inputs, exit codes of bad input.
#![allow(clippy::float_cmp)]
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn case() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp-planar.toml")
}

fn json(args: &[&str]) -> Value {
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(args)
        .arg("--json")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn modes_json_has_the_contract_keys_and_physical_numbers() {
    let c = case();
    let d = json(&["modes", "--case", c.to_str().unwrap()]);
    assert_eq!(d["dofs"], serde_json::json!(["surge", "heave", "pitch"]));
    for k in ["mass", "added_mass", "stiffness"] {
        assert_eq!(d[k].as_array().unwrap().len(), 3, "{k}");
    }
    let m = d["mass"][0][0].as_f64().unwrap();
    assert_eq!(m, 9297260.0);
    // surge added mass of the column, Ca = 1: rho pi D^2/4 draft
    let a11 = d["added_mass"][0][0].as_f64().unwrap();
    let expected = 1025.0 * std::f64::consts::PI * 81.0 * 47.89;
    assert!((a11 - expected).abs() < 1e-9 * expected);
    // heave stiffness: 8 EA / L0 + rho g Awp
    let k33 = d["stiffness"][1][1].as_f64().unwrap();
    let k33_hand = 8.0 * 1.5e9 / 151.73 + 1025.0 * 9.81 * std::f64::consts::PI * 81.0;
    assert!(
        (k33 - k33_hand).abs() < 2e-3 * k33_hand,
        "{k33} vs {k33_hand}"
    );
    let modes = d["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    let periods: Vec<f64> = modes
        .iter()
        .map(|m| m["period_s"].as_f64().unwrap())
        .collect();
    assert!(
        periods[0] > periods[1] && periods[1] > periods[2],
        "{periods:?}"
    );
    assert_eq!(modes[0]["name"], "surge");
    for m in modes {
        for k in ["name", "period_s", "omega_rad_s", "shape"] {
            assert!(!m[k].is_null(), "{k}");
        }
    }
    // heave period: 2 pi sqrt(m / K33) (heave decoupled to first order)
    let heave = modes.iter().find(|m| m["name"] == "heave").unwrap()["period_s"]
        .as_f64()
        .unwrap();
    let t_hand = 2.0 * std::f64::consts::PI * (m / k33_hand).sqrt();
    assert!(
        (heave - t_hand).abs() < 0.01 * t_hand,
        "{heave} vs {t_hand}"
    );
    let tendons = d["tendons"].as_array().unwrap();
    assert_eq!(tendons.len(), 4);
    for t in tendons {
        for k in [
            "name",
            "x_m",
            "y_m",
            "count",
            "pretension_n",
            "axial_stiffness_n_per_m",
        ] {
            assert!(!t[k].is_null(), "{k}");
        }
    }
    // the thrust tilts the platform: the down-wave tendon loses, the up-wave one gains
    let t = |n: &str| {
        tendons.iter().find(|t| t["name"] == n).unwrap()["pretension_n"]
            .as_f64()
            .unwrap()
    };
    assert!(t("downwave") < t("port") && t("port") < t("upwave"));
    for k in ["surge_m", "heave_m", "pitch_rad"] {
        assert!(d["equilibrium"][k].is_f64(), "{k}");
    }
    assert!(d["equilibrium"]["surge_m"].as_f64().unwrap() > 1.0);
    assert!(!d["warnings"].as_array().unwrap().is_empty());
}

#[test]
fn rao_json_has_the_contract_keys() {
    let c = case();
    let d = json(&[
        "rao",
        "--case",
        c.to_str().unwrap(),
        "--omega-from",
        "0.2",
        "--omega-to",
        "2",
        "--points",
        "5",
    ]);
    assert_eq!(d["omega"].as_array().unwrap().len(), 5);
    for k in ["surge", "heave", "pitch"] {
        assert_eq!(d[k]["amplitude"].as_array().unwrap().len(), 5);
        assert_eq!(d[k]["phase_rad"].as_array().unwrap().len(), 5);
        assert_eq!(d["excitation"][k]["amplitude"].as_array().unwrap().len(), 5);
    }
    let t = d["tendons"].as_array().unwrap();
    assert_eq!(t.len(), 4);
    assert_eq!(t[0]["amplitude_n_per_m"].as_array().unwrap().len(), 5);
    assert_eq!(d["damping"]["method"], "stochastic");
    assert_eq!(d["damping"]["converged"], true);
    assert!(d["std"]["tendons"][0]["std"].as_f64().unwrap() > 1e5);
    // excitation in surge at omega = 0.2 rad/s against the closed-form Morison force on the
    // column in 200 m of water: rho Cm A g [sinh kh - sinh k(h - d)] / cosh kh per metre of
    // wave amplitude (Cm = 2, A = pi 9^2, draft d = 47.89 m, k from the dispersion relation
    // by bisection). The shipped case uses MacCamy-Fuchs inertia, which at k R = 0.047 is
    // within 0.2 % of Cm = 2; with the strips' quadrature, measured 0.34 % (0.16 % for plain
    // Morison)
    let (w, g, h, draft) = (0.2f64, 9.81f64, 200.0f64, 47.89f64);
    let (mut lo, mut hi) = (1e-6f64, 1.0f64);
    for _ in 0..200 {
        let k = 0.5 * (lo + hi);
        if g * k * (k * h).tanh() < w * w {
            lo = k;
        } else {
            hi = k;
        }
    }
    let k = 0.5 * (lo + hi);
    let fx = d["excitation"]["surge"]["amplitude"][0].as_f64().unwrap();
    let area = std::f64::consts::PI * 81.0;
    let exact =
        1025.0 * 2.0 * area * g * ((k * h).sinh() - (k * (h - draft)).sinh()) / (k * h).cosh();
    assert!((fx - exact).abs() < 5e-3 * exact, "{fx} vs {exact}");
    // the linear damping form and an explicit omega list
    let d = json(&[
        "rao",
        "--case",
        c.to_str().unwrap(),
        "--omega",
        "0.5,1.0",
        "--linear-damping",
        "0.05",
    ]);
    assert_eq!(d["damping"]["method"], "linear");
    assert_eq!(d["omega"].as_array().unwrap().len(), 2);
}

#[test]
fn planar_commands_reject_bad_input_with_exit_2() {
    let surge = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml");
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(["modes", "--case", surge.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a planar case"));
    let text = std::fs::read_to_string(case())
        .unwrap()
        .replacen("ea_n = 1.5e9", "ea_n = 0.0", 1);
    let dir = std::env::temp_dir().join(format!("tlp-planar-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, text).unwrap();
    for cmd in ["modes", "rao", "platform"] {
        let mut c = Command::cargo_bin("tlp-surge").unwrap();
        if cmd == "platform" {
            c.args([cmd, bad.to_str().unwrap()]);
        } else {
            c.args([cmd, "--case", bad.to_str().unwrap()]);
        }
        let out = c.output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{cmd}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("downwave ea_n"),
            "{cmd}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    // the surge commands run on the planar case
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(["platform", case().to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn sea_model_planar_adds_the_planar_response_keys() {
    let c = case();
    let d = json(&[
        "sea",
        "--case",
        c.to_str().unwrap(),
        "--model",
        "planar",
        "--hs",
        "1",
        "--duration",
        "600",
        "--dt",
        "0.5",
        "--transient",
        "600",
    ]);
    let r = &d["response"];
    assert_eq!(r["model"], "planar");
    for k in ["surge", "heave", "pitch"] {
        for s in ["mean", "std", "min", "max"] {
            assert!(r[k][s].is_f64(), "{k}.{s}");
        }
    }
    let t = r["tendons"].as_array().unwrap();
    assert_eq!(t.len(), 4);
    for k in [
        "name",
        "mean",
        "std",
        "min",
        "max",
        "slack_s",
        "stress_std_mpa",
    ] {
        assert!(!t[0][k].is_null(), "{k}");
    }
    // Hs 1 m: no tendon goes slack; the stress is the tension over the steel area
    for tt in t {
        assert_eq!(tt["slack_s"].as_f64().unwrap(), 0.0);
        let area = std::f64::consts::PI * 0.02196 * (0.127 - 0.02196);
        let s = tt["std"].as_f64().unwrap() / area / 1e6;
        assert!((tt["stress_std_mpa"].as_f64().unwrap() - s).abs() < 1e-6 * s.max(1.0));
    }
    let fd = &r["frequency_domain"];
    for k in ["surge_std", "heave_std", "pitch_std"] {
        assert!(fd[k].as_f64().unwrap() > 0.0, "{k}");
    }
    assert_eq!(fd["tendons"].as_array().unwrap().len(), 4);
    // today's keys are still there
    assert!(r["tension_per_tendon"]["std"].is_f64());
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(["sea", "--case", c.to_str().unwrap(), "--model", "x"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn fatigue_model_planar_reports_every_tendon_and_the_worst_decides() {
    let c = case();
    let d = json(&[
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
    assert_eq!(d["model"], "planar");
    let tendons = d["tendons"].as_array().unwrap();
    let names: Vec<&str> = tendons
        .iter()
        .map(|t| t["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["downwave", "port", "upwave", "starboard"]);
    let worst = tendons
        .iter()
        .max_by(|a, b| {
            let (x, y) = (a["annual_damage"].as_f64(), b["annual_damage"].as_f64());
            x.partial_cmp(&y).unwrap()
        })
        .unwrap();
    assert_eq!(d["annual_damage"], worst["annual_damage"]);
    assert_eq!(d["life_years"], worst["life_years"]);
    assert_eq!(d["worst_tendon"], worst["name"]);
    for t in tendons {
        let dmg = t["annual_damage"].as_f64().unwrap();
        let life = t["life_years"].as_f64().unwrap();
        assert!((life * dmg - 1.0).abs() < 1e-12, "{t}");
    }
    // the surge model's study of the same case and seeds: one tension for all tendons
    let s = json(&[
        "fatigue",
        "--case",
        c.to_str().unwrap(),
        "--seeds",
        "1",
        "--duration",
        "600",
    ]);
    assert!(s.get("tendons").is_none());
    assert!(s["annual_damage"].as_f64().unwrap() < d["annual_damage"].as_f64().unwrap() / 100.0);
}

#[test]
fn fatigue_model_planar_refuses_surge_cases_and_unknown_models() {
    // (sharded planar studies: tests/planar_shards.rs)
    let c = case();
    let surge_case =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml");
    for (args, needle) in [
        (
            vec!["--case", surge_case.to_str().unwrap(), "--model", "planar"],
            "not a planar case",
        ),
        (
            vec!["--case", c.to_str().unwrap(), "--model", "heave"],
            "--model",
        ),
    ] {
        let out = Command::cargo_bin("tlp-surge")
            .unwrap()
            .arg("fatigue")
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn extremes_model_planar_gives_every_tendon_and_the_rayleigh_maximum() {
    let c = case();
    let cs = c.to_str().unwrap();
    let d = json(&[
        "extremes",
        "--case",
        cs,
        "--model",
        "planar",
        "--hs",
        "3",
        "--tp",
        "10",
        "--duration",
        "3600",
        "--seeds",
        "2",
    ]);
    assert_eq!(d["model"], "planar");
    let names: Vec<&str> = d["responses"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["name"].as_str().unwrap())
        .collect();
    assert_eq!(names.len(), 2 + 2 * 4);
    assert_eq!(
        &names[..4],
        [
            "surge",
            "pitch",
            "tendon:downwave:max",
            "tendon:downwave:min"
        ]
    );
    assert_eq!(d["slack_probability"].as_array().unwrap().len(), 4);
    // the spectral standard deviations are the rao command's for the same sea state
    let r = json(&[
        "rao", "--case", cs, "--hs", "3", "--tp", "10", "--points", "3",
    ]);
    let sd = |name: &str| {
        d["responses"]
            .as_array()
            .unwrap()
            .iter()
            .find(|x| x["name"] == name)
            .unwrap()["spectral"]
            .clone()
    };
    let surge = sd("surge");
    let rao_surge = r["std"]["surge_m"].as_f64().unwrap();
    let s = surge["std"].as_f64().unwrap();
    assert!(
        (s - rao_surge).abs() < 1e-9 * rao_surge,
        "{s} vs {rao_surge}"
    );
    let up = sd("tendon:upwave:max");
    let rao_up = r["std"]["tendons"][2]["std"].as_f64().unwrap();
    let s_up = up["std"].as_f64().unwrap();
    assert!((s_up - rao_up).abs() < 1e-9 * rao_up, "{s_up} vs {rao_up}");
    // narrow-band Rayleigh: most probable maximum = mean + sigma sqrt(2 ln(T / Tz))
    let (mean, tz) = (
        surge["mean"].as_f64().unwrap(),
        surge["tz"].as_f64().unwrap(),
    );
    let mpm = mean + s * (2.0 * (3600.0 / tz).ln()).sqrt();
    let got = surge["most_probable"].as_f64().unwrap();
    assert!((got - mpm).abs() < 1e-9 * mpm.abs(), "{got} vs {mpm}");
    // a surge case has no planar model
    let surge_case =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml");
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args([
            "extremes",
            "--case",
            surge_case.to_str().unwrap(),
            "--model",
            "planar",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a planar case"));
}
