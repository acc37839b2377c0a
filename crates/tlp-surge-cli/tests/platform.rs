//! End-to-end tests of the physical-platform commands: `platform`, `free --case`, `forced --case`.
//!
//! The MIT/NREL numbers are checked against hand formulas evaluated here from the case file's
//! inputs (copied below), never against the program's own output.
#![allow(missing_docs)]

use assert_cmd::Command;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn cmd() -> Command {
    Command::cargo_bin("tlp-surge").unwrap()
}

fn mit_case() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml")
}

/// The inputs of cases/mit-nrel-5mw-tlp.toml.
const N: f64 = 8.0;
const T0: f64 = 3_833_338.0;
const L0: f64 = 152.11;
const EA: f64 = 1.5e9;
const MASS: f64 = 9_358_024.0;
const AWP: f64 = 254.469;
const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn run_json(c: &mut Command) -> Value {
    let out = c.arg("--json").output().unwrap();
    assert!(
        out.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document on stdout")
}

fn num(v: &Value, what: &str) -> f64 {
    v.as_f64()
        .unwrap_or_else(|| panic!("{what} is not a number: {v}"))
}

fn assert_rel(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol * want.abs(),
        "{what}: got {got}, want {want} (rel diff {:e})",
        (got - want) / want
    );
}

#[test]
fn platform_json_matches_hand_formulas() {
    let v = run_json(cmd().arg("platform").arg(mit_case()).args([
        "--offsets",
        "0,2,10,20",
        "--surge-amplitude",
        "10",
    ]));
    assert_rel(num(&v["mass"], "mass"), MASS, 1e-15, "mass [kg]");
    assert_rel(num(&v["pretension"], "T0"), T0, 1e-15, "T0");
    assert_rel(num(&v["tendon_length"], "l0"), L0, 1e-15, "l0");
    assert_rel(num(&v["ea"], "EA"), EA, 1e-15, "EA");

    let k1 = N * T0 / L0;
    let kw = RHO * G * AWP;
    let kt = N * EA / L0;
    let k3 = [
        ("paper", N * EA / (2.0 * L0.powi(3))),
        ("geometric", N * (EA - T0) / (2.0 * L0.powi(3))),
        // setdown.md: k3 = n (EA - T0) (Kw + k1) / (2 l0^3 (Kw + kt)).
        (
            "setdown",
            N * (EA - T0) * (kw + k1) / (2.0 * L0.powi(3) * (kw + kt)),
        ),
    ];
    let wn = (k1 / MASS).sqrt();
    let a = 10.0;
    for (model, k3) in k3 {
        let m = &v["models"][model];
        assert!(m.is_object(), "models.{model} missing: {v}");
        assert_rel(num(&m["k1"], "k1"), k1, 1e-12, &format!("{model} k1"));
        assert_rel(num(&m["k3"], "k3"), k3, 1e-9, &format!("{model} k3"));
        assert_rel(num(&m["wn"], "wn"), wn, 1e-12, &format!("{model} wn"));
        assert_rel(
            num(&m["natural_period"], "period"),
            2.0 * std::f64::consts::PI / wn,
            1e-12,
            &format!("{model} period"),
        );
        let eps = k3 / MASS;
        assert_rel(num(&m["eps"], "eps"), eps, 1e-9, &format!("{model} eps"));
        assert_rel(
            num(&m["nonlinearity"], "eps A^2/wn^2"),
            eps * a * a / (wn * wn),
            1e-9,
            &format!("{model} eps A^2/wn^2"),
        );
    }
    // The MIT/NREL linear surge period is about 42.8 s.
    assert!((num(&v["models"]["paper"]["natural_period"], "T") - 42.807).abs() < 1e-3);

    let rows = v["offsets"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for (row, x) in rows.iter().zip([0.0, 2.0, 10.0, 20.0]) {
        assert!((num(&row["x"], "x") - x).abs() < 1e-15);
        for model in ["paper", "geometric", "setdown"] {
            for key in ["force", "tension_per_tendon", "setdown"] {
                assert!(row[model][key].is_number(), "x = {x}: {model}.{key}: {row}");
            }
        }
        let paper = &row["paper"];
        assert_rel(
            num(&paper["force"], "F") + 1.0,
            k1 * x + N * EA / (2.0 * L0.powi(3)) * x.powi(3) + 1.0,
            1e-12,
            "paper force",
        );
        // Constant heave: L = sqrt(l0^2 + x^2), T = T0 + EA (L - l0) / l0, F = n T x / L.
        let l = (L0 * L0 + x * x).sqrt();
        let t = T0 + EA * (l - L0) / L0;
        let geo = &row["geometric"];
        assert_rel(
            num(&geo["tension_per_tendon"], "T"),
            t,
            1e-12,
            "geometric T",
        );
        assert_rel(
            num(&geo["force"], "F") + 1.0,
            N * t * x / l + 1.0,
            1e-12,
            "geometric F",
        );
        assert!(num(&geo["setdown"], "s").abs() < 1e-15);
        assert!(num(&paper["setdown"], "s").abs() < 1e-15);

        // Set-down (setdown.md): h = l0 - s, L = sqrt(x^2 + h^2), T = T0 + EA (L - l0) / l0,
        // vertical balance n T h / L = n T0 + Kw s, force n T x / L.
        let sd = &row["setdown"];
        let s = num(&sd["setdown"], "s");
        let ts = num(&sd["tension_per_tendon"], "T");
        let h = L0 - s;
        let ls = (x * x + h * h).sqrt();
        let cos = h / ls;
        let balance = N * ts * cos - (N * T0 + kw * s);
        assert!(
            balance.abs() < 1e-9 * N * T0,
            "x = {x}: vertical balance off by {balance} N"
        );
        assert_rel(ts, T0 + EA * (ls - L0) / L0, 1e-9, "setdown tension law");
        assert_rel(
            num(&sd["force"], "F") + 1.0,
            N * ts * x / ls + 1.0,
            1e-9,
            "setdown F",
        );
        if x > 0.0 {
            // Small-offset set-down s = a x^2, a = (kt - k1) / (2 l0 (Kw + kt)): within 1 %.
            let a2 = (kt - k1) / (2.0 * L0 * (kw + kt)) * x * x;
            assert_rel(s, a2, 1e-2, "setdown against a x^2");
        }
    }
    // The tension rise at 10 m per model, by hand.
    let x = 10.0f64;
    let geo_rise = EA * ((L0 * L0 + x * x).sqrt() - L0) / L0;
    let ten = &rows[2];
    assert_rel(
        num(
            &v["models"]["geometric"]["tension_rise_at_amplitude"],
            "rise",
        ),
        geo_rise,
        1e-12,
        "geometric rise at 10 m",
    );
    assert_rel(
        num(&v["models"]["setdown"]["tension_rise_at_amplitude"], "rise"),
        num(&ten["setdown"]["tension_per_tendon"], "T") - T0,
        1e-12,
        "setdown rise at 10 m",
    );
    // Set-down relieves most of the tension rise: about 0.11 MN against 3.24 MN.
    assert!(num(&v["models"]["setdown"]["tension_rise_at_amplitude"], "r") < 0.05 * geo_rise);
}

#[test]
fn platform_text_names_every_model_and_quantity() {
    let out = cmd().arg("platform").arg(mit_case()).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "MIT/NREL",
        "mass used 9358024 kg",
        "paper",
        "geometric",
        "setdown",
        "k1 [N/m]",
        "k3 [N/m^3]",
        "period [s]",
        "eps A^2/wn^2 at 10 m",
        "Tension per tendon",
        "Set-down",
        "restoring force",
        "42.807",
    ] {
        assert!(
            text.to_lowercase().contains(&needle.to_lowercase()),
            "lacks {needle:?}:\n{text}"
        );
    }
    assert!(!text.contains("NaN"));
}

/// A valid case with a wave and a short analysis, as (key, value) lines and the tables after.
const TOP: &[(&str, &str)] = &[
    ("tendons", "8"),
    ("pretension_n", "3833338.0"),
    ("tendon_length_m", "152.11"),
    ("ea_n", "1.5e9"),
    ("hull_mass_kg", "9358024.0"),
    ("waterplane_area_m2", "254.469"),
];
const TABLES: &str = "[wave]\nforce_n = 1.0e6\nomega_rad_s = 0.628\n\n\
                      [analysis]\namplitude_m = 10.0\nduration_s = 60.0\noutput_dt_s = 0.5\n";

/// The valid case with `drop` removed and `add` appended to the top-level keys.
fn case_text(drop: &[&str], add: &[(&str, &str)]) -> String {
    let mut s = String::new();
    for (k, v) in TOP.iter().chain(add) {
        if !drop.contains(k) {
            s.push_str(&format!("{k} = {v}\n"));
        }
    }
    s.push('\n');
    s + TABLES
}

/// The valid case with the value of `key` replaced by `value`.
fn replace(key: &str, value: &str) -> String {
    let mut s = String::new();
    for (k, v) in TOP {
        let v = if *k == key { value } else { v };
        s.push_str(&format!("{k} = {v}\n"));
    }
    s.push('\n');
    s + TABLES
}

/// The 1-based line of `key = ` in `text`, to check the reported location independently.
fn line_of(text: &str, key: &str) -> usize {
    text.lines()
        .position(|l| l.starts_with(&format!("{key} =")))
        .expect("key in text")
        + 1
}

#[test]
fn valid_generated_case_runs_every_command() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("ok.toml");
    std::fs::write(&path, case_text(&[], &[])).unwrap();
    cmd().arg("platform").arg(&path).assert().success();
    for sub in ["free", "forced"] {
        cmd()
            .args([
                sub,
                "--tendon",
                "setdown",
                "--method",
                "linear,rk4",
                "--case",
            ])
            .arg(&path)
            .assert()
            .success();
    }
}

/// Every bad case file: exit 2, a message naming the problem (and its place), nothing written.
#[test]
fn bad_case_files_are_refused_with_exit_2_and_nothing_written() {
    // (label, file text, needles the message must contain, key whose line:1 must be reported)
    let malformed = {
        let mut s = case_text(&[], &[]);
        s = s.replacen("tendon_length_m = 152.11", "tendon_length_m 152.11", 1);
        s
    };
    let cases: Vec<(&str, String, Vec<&str>, Option<&str>)> = vec![
        (
            "missing pretension",
            case_text(&["pretension_n"], &[]),
            vec!["missing field `pretension_n`"],
            None,
        ),
        (
            "missing stiffness",
            case_text(&["ea_n"], &[]),
            vec!["missing `ea_n`", "tendon_area_m2", "youngs_modulus_pa"],
            None,
        ),
        (
            "E without At",
            case_text(&["ea_n"], &[("youngs_modulus_pa", "2.0e11")]),
            vec!["missing `tendon_area_m2`"],
            None,
        ),
        (
            "EA with At and E",
            case_text(
                &[],
                &[
                    ("tendon_area_m2", "0.0075"),
                    ("youngs_modulus_pa", "2.0e11"),
                ],
            ),
            vec!["both `ea_n` and `tendon_area_m2`"],
            Some("tendon_area_m2"),
        ),
        (
            "negative pretension",
            replace("pretension_n", "-1.0"),
            vec!["pretension_n = -1", "> 0 N"],
            Some("pretension_n"),
        ),
        (
            "zero length",
            replace("tendon_length_m", "0.0"),
            vec!["tendon_length_m = 0"],
            Some("tendon_length_m"),
        ),
        (
            "zero mass",
            replace("hull_mass_kg", "0"),
            vec!["hull_mass_kg = 0"],
            Some("hull_mass_kg"),
        ),
        (
            "negative EA",
            replace("ea_n", "-1.5e9"),
            vec!["ea_n = -1500000000"],
            Some("ea_n"),
        ),
        (
            "zero tendons",
            replace("tendons", "0"),
            vec!["tendons = 0"],
            Some("tendons"),
        ),
        (
            "fractional tendons",
            replace("tendons", "2.5"),
            vec!["2.5", "i64"],
            Some("tendons"),
        ),
        (
            "negative waterplane",
            replace("waterplane_area_m2", "-254.469"),
            vec!["waterplane_area_m2 = -254.469"],
            Some("waterplane_area_m2"),
        ),
        (
            "negative damping ratio",
            case_text(&[], &[("damping_ratio", "-0.1")]),
            vec!["damping_ratio = -0.1"],
            Some("damping_ratio"),
        ),
        (
            "both damping keys",
            case_text(
                &[],
                &[("damping_ratio", "0.05"), ("damping_n_s_m", "1.0e5")],
            ),
            vec!["both `damping_ratio` and `damping_n_s_m`"],
            Some("damping_n_s_m"),
        ),
        (
            "setdown without waterplane",
            case_text(&["waterplane_area_m2"], &[]),
            vec!["tendon model `setdown` needs `waterplane_area_m2`"],
            None,
        ),
        (
            "unknown key",
            case_text(&[], &[("pretension_kn", "3833.0")]),
            vec!["unknown field `pretension_kn`", "expected one of"],
            Some("pretension_kn"),
        ),
        (
            "unknown wave key",
            case_text(&[], &[]).replace("omega_rad_s = 0.628", "period_s = 10.0"),
            vec!["unknown field `period_s`"],
            None,
        ),
        (
            "malformed TOML",
            malformed.clone(),
            vec![":3:17:", "expected"],
            None,
        ),
    ];
    let tmp = tempfile::tempdir().unwrap();
    for (i, (label, text, needles, key)) in cases.iter().enumerate() {
        let path = tmp.path().join(format!("bad{i}.toml"));
        std::fs::write(&path, text).unwrap();
        let shown = path.display().to_string();
        let runs: Vec<Vec<String>> = vec![
            vec![
                "platform".into(),
                shown.clone(),
                "--tendon".into(),
                "setdown".into(),
            ],
            vec![
                "platform".into(),
                shown.clone(),
                "--json".into(),
                "--tendon".into(),
                "setdown".into(),
            ],
            vec![
                "free".into(),
                "--case".into(),
                shown.clone(),
                "--tendon".into(),
                "setdown".into(),
            ],
            vec![
                "forced".into(),
                "--case".into(),
                shown.clone(),
                "--tendon".into(),
                "setdown".into(),
            ],
        ];
        for args in runs {
            let out_dir = tmp.path().join(format!("out{i}"));
            let mut c = cmd();
            c.args(&args);
            if args[0] != "platform" {
                c.arg("--out").arg(&out_dir);
            }
            let out = c.output().unwrap();
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{label} {args:?}: {err}");
            assert!(out.stdout.is_empty(), "{label} {args:?}: wrote to stdout");
            assert!(!out_dir.exists(), "{label} {args:?}: created --out");
            assert!(!err.contains("panicked"), "{label}: {err}");
            assert_eq!(err.lines().count(), 1, "{label}: one line: {err}");
            assert!(err.contains(&shown), "{label}: names the file: {err}");
            for n in needles {
                assert!(err.contains(n), "{label} {args:?}: {err:?} lacks {n:?}");
            }
            assert_eq!(
                err.matches(needles[0]).count(),
                1,
                "{label}: the message is said once: {err}"
            );
            if let Some(k) = key {
                let at = format!("{shown}:{}:", line_of(text, k));
                assert!(err.contains(&at), "{label}: {err:?} lacks {at:?}");
            }
        }
    }
    // Only the case files are left: nothing else was written.
    assert_eq!(std::fs::read_dir(tmp.path()).unwrap().count(), cases.len());
}

#[test]
fn free_case_json_reports_platform_models_and_tension() {
    let v = run_json(
        cmd()
            .args([
                "free",
                "--tendon",
                "geometric",
                "--duration",
                "200",
                "--case",
            ])
            .arg(mit_case()),
    );
    let k1 = N * T0 / L0;
    let k3 = N * (EA - T0) / (2.0 * L0.powi(3));
    let p = &v["platform"];
    assert_eq!(p["tendon_model"], "geometric");
    assert_rel(num(&p["mass"], "mass"), MASS, 1e-15, "mass");
    assert_rel(num(&p["k1"], "k1"), k1, 1e-12, "k1");
    assert_rel(num(&p["k3"], "k3"), k3, 1e-9, "k3");
    // The normalised equation: wn = sqrt(k1 / M), eps = k3 / M, x(0) = A = 10 m.
    assert_rel(num(&v["case"]["wn"], "wn"), (k1 / MASS).sqrt(), 1e-12, "wn");
    assert_rel(num(&v["case"]["eps"], "eps"), k3 / MASS, 1e-9, "eps");
    assert_rel(num(&v["case"]["x0"], "x0"), 10.0, 1e-15, "x0");

    // The largest offset of an undamped free run is x(0) = 10 m, so every integrator's peak
    // tension is the geometric tension at 10 m, by hand.
    let t10 = T0 + EA * ((L0 * L0 + 100.0).sqrt() - L0) / L0;
    let methods = v["methods"].as_object().unwrap();
    for m in [
        "exact",
        "hpm",
        "linear",
        "heun",
        "rk4",
        "dop853",
        "symplectic",
    ] {
        let t = &methods[m]["tension"];
        for key in ["pretension_n", "min_n", "max_n", "max_rise_n"] {
            assert!(t[key].is_number(), "{m}: tension.{key}: {t}");
        }
        assert_rel(num(&t["max_n"], "max"), t10, 1e-6, &format!("{m} max T"));
        assert!(
            num(&t["min_n"], "min") >= T0 - 1e-6,
            "{m}: T >= T0 in surge"
        );
        let notes: Vec<&str> = methods[m]["notes"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(Value::as_str)
            .collect();
        let cubic = notes.iter().any(|n| n.contains("cubic expansion"));
        let closed_form = matches!(m, "exact" | "hpm" | "linear");
        assert_eq!(cubic, closed_form, "{m}: notes {notes:?}");
    }
    assert!(p["integrators_use"].as_str().unwrap().contains("exact"));
    assert!(p["closed_forms_use"].as_str().unwrap().contains("cubic"));

    // The linear peak frequency is wn; the hardening models are faster, set-down much less so.
    let wn = (k1 / MASS).sqrt();
    let lin = num(
        &methods["linear"]["peaks"]["displacement"][0]["frequency"],
        "f",
    );
    assert_rel(lin, wn, 1e-3, "linear peak frequency");
    let models = v["tendon_models"].as_array().unwrap();
    let names: Vec<&str> = models.iter().filter_map(|m| m["model"].as_str()).collect();
    assert_eq!(names, ["paper", "geometric", "setdown"]);
    let f = |i: usize| num(&models[i]["frequency"], "frequency");
    assert!(f(0) > f(1) && f(1) > f(2) && f(2) > wn, "{models:?}");
    let rise = |i: usize| num(&models[i]["max_rise"], "rise");
    assert_rel(rise(1), t10 - T0, 1e-6, "geometric max rise");
    assert!(rise(2) < 0.05 * rise(1));
    for m in models {
        assert!(m["amplitude"].is_number() && m["max_tension"].is_number());
    }
}

#[test]
fn free_case_out_has_tension_series() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("run");
    cmd()
        .args([
            "free",
            "--method",
            "exact,rk4",
            "--duration",
            "50",
            "--tendon",
            "paper",
            "--case",
        ])
        .arg(mit_case())
        .arg("--out")
        .arg(&dir)
        .assert()
        .success();
    let series = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    let header = series.lines().next().unwrap();
    assert!(
        header.contains("exact_tension_per_tendon_n")
            && header.contains("rk4_tension_per_tendon_n"),
        "{header}"
    );
    // Row 1 is t = 0, x = 10 m: the paper model's tension T0 + EA x^2 / (2 l0^2).
    let first: Vec<f64> = series
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    let want = T0 + EA * 100.0 / (2.0 * L0 * L0);
    assert_rel(first[4], want, 1e-12, "paper tension at x = 10 m");
}

fn forced_case(dir: &Path, extra: &str) -> PathBuf {
    let path = dir.join("forced.toml");
    let text = format!(
        "name = \"test forced\"\n{}{extra}\n[wave]\nforce_n = 1.0e6\nomega_rad_s = 0.628\n\n\
         [analysis]\nduration_s = 100.0\noutput_dt_s = 0.25\n",
        TOP.iter()
            .map(|(k, v)| format!("{k} = {v}\n"))
            .collect::<String>()
    );
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn forced_case_json_reports_platform_models_and_tension() {
    let tmp = tempfile::tempdir().unwrap();
    let path = forced_case(tmp.path(), "");
    let v = run_json(
        cmd()
            .args(["forced", "--tendon", "setdown", "--case"])
            .arg(&path),
    );
    assert_eq!(v["kind"], "forced");
    assert_eq!(v["platform"]["tendon_model"], "setdown");
    assert_eq!(v["platform"]["name"], "test forced");
    // f = F / M, W as given.
    assert_rel(num(&v["case"]["force"], "f"), 1.0e6 / MASS, 1e-12, "f");
    assert_rel(num(&v["case"]["omega"], "W"), 0.628, 1e-15, "W");
    assert_rel(
        num(&v["settings"]["duration"], "duration"),
        100.0,
        1e-15,
        "duration",
    );
    let methods = v["methods"].as_object().unwrap();
    assert!(methods.contains_key("hpm") && methods.contains_key("dop853"));
    assert!(!methods.contains_key("exact"), "exact is free-only");
    for (m, e) in methods {
        let t = &e["tension"];
        assert!(
            num(&t["max_n"], "max") >= T0 && num(&t["min_n"], "min") >= T0 - 1e-6,
            "{m}"
        );
        assert!(num(&t["max_rise_n"], "rise") > 0.0, "{m}");
    }
    let models = v["tendon_models"].as_array().unwrap();
    assert_eq!(models.len(), 3);
    for m in models {
        for k in ["frequency", "amplitude", "max_tension", "max_rise", "k3"] {
            assert!(m[k].is_number(), "{k}: {m}");
        }
    }
    // The text output names the models and carries the tension columns.
    let out = cmd()
        .args([
            "forced",
            "--tendon",
            "setdown",
            "--method",
            "hpm,dop853",
            "--case",
        ])
        .arg(&path)
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for n in [
        "paper",
        "geometric",
        "setdown",
        "max T per tendon [N]",
        "cubic expansion",
    ] {
        assert!(text.contains(n), "lacks {n:?}:\n{text}");
    }
    // A case without a wave cannot be forced: the MIT case with its [wave] table removed.
    let mit = std::fs::read_to_string(mit_case()).unwrap();
    let (before, after) = mit.split_once("[wave]").unwrap();
    let no_wave = format!("{before}{}", &after[after.find("[analysis]").unwrap()..]);
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("no-wave.toml");
    std::fs::write(&path, no_wave).unwrap();
    let out = cmd()
        .args(["forced", "--case"])
        .arg(&path)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("[wave]"));
}

#[test]
fn damped_case_refuses_exact_and_hpm_unless_told_to_ignore_damping() {
    let tmp = tempfile::tempdir().unwrap();
    let path = forced_case(tmp.path(), "damping_ratio = 0.05\n");
    let out_dir = tmp.path().join("out");
    let refused: &[&[&str]] = &[
        &["free", "--initial-amplitude", "10", "--method", "exact"],
        &["free", "--initial-amplitude", "10", "--method", "hpm,rk4"],
        &["forced", "--method", "hpm"],
    ];
    for args in refused {
        let out = cmd()
            .args(*args)
            .arg("--case")
            .arg(&path)
            .arg("--out")
            .arg(&out_dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("damping") && err.contains("--ignore-damping"),
            "{err}"
        );
        assert!(!out_dir.exists(), "{args:?} created --out");
    }
    // By default the damped case runs only the methods that carry damping.
    let v = run_json(
        cmd()
            .args(["free", "--initial-amplitude", "10", "--case"])
            .arg(&path),
    );
    assert_rel(num(&v["case"]["zeta"], "zeta"), 0.05, 1e-15, "zeta");
    let methods = v["methods"].as_object().unwrap();
    assert!(!methods.contains_key("exact") && !methods.contains_key("hpm"));
    assert!(methods.contains_key("dop853"));
    // With --ignore-damping they run, and say so.
    for (sub, list) in [("free", "exact,hpm,dop853"), ("forced", "hpm,dop853")] {
        let mut c = cmd();
        c.args([sub, "--ignore-damping", "--method", list, "--case"])
            .arg(&path);
        if sub == "free" {
            c.args(["--initial-amplitude", "10"]);
        }
        let v = run_json(&mut c);
        let methods = v["methods"].as_object().unwrap();
        for m in list.split(',') {
            let notes = methods[m]["notes"].to_string();
            let ignored = notes.contains("damping") && notes.contains("ignored");
            assert_eq!(ignored, m != "dop853", "{sub} {m}: {notes}");
        }
    }
}
