//! Numbers as an engineer reads them (issue 19.11): text output has significant digits, no
//! padded mantissas (`1.500000e9`, `0.000000e0`); the JSON keeps full precision.
#![allow(missing_docs)]

use assert_cmd::Command;
use std::path::{Path, PathBuf};

fn mit() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml")
}

fn text(args: &[&str]) -> String {
    let out = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Significant digits of a number as printed (`0.00714` has 3).
fn significant_digits(token: &str) -> usize {
    let mantissa = token.split(['e', 'E']).next().unwrap_or("");
    mantissa
        .chars()
        .filter(char::is_ascii_digit)
        .skip_while(|&c| c == '0')
        .count()
}

fn assert_no_padded_exponents(what: &str, t: &str) {
    for bad in ["0000e", "e0 ", "e0\n", "e0,"] {
        assert!(!t.contains(bad), "{what} prints {bad:?}:\n{t}");
    }
    // a raw f64 has 15 to 17 digits; text keeps at most 12 (the sample tables print 10 decimals)
    for token in t.split(|c: char| c.is_whitespace() || c == ',' || c == '(' || c == ')') {
        let token = token.trim_end_matches(['.', ';', ':']);
        if token.parse::<f64>().is_ok() {
            assert!(
                significant_digits(token) <= 12,
                "{what} prints the raw float {token}:\n{t}"
            );
        }
    }
}

#[test]
fn platform_prints_significant_digits() {
    let m = mit();
    let t = text(&["platform", m.to_str().unwrap()]);
    assert!(t.contains("EA = 1.5e9 N"), "{t}");
    assert_no_padded_exponents("platform", &t);
}

#[test]
fn sea_fatigue_loads_free_print_significant_digits() {
    let m = mit();
    let m = m.to_str().unwrap();
    for args in [
        &["sea", "--case", m, "--duration", "300"][..],
        &["fatigue", "--case", m, "--seeds", "1", "--duration", "400"],
        &[
            "loads",
            "--case",
            m,
            "--omega",
            "0.6",
            "--wave-amplitude",
            "2",
        ],
        &["free", "--case", m, "--duration", "50"],
        &["forced", "--case", m, "--duration", "50"],
        &["extremes", "--case", m, "--seeds", "0"],
        &[
            "response",
            "--zeta",
            "0.05",
            "--omega-from",
            "0.5",
            "--omega-to",
            "3.5",
        ],
        &[
            "sn",
            "--curve",
            "DNV-RP-C203:2016:D:air",
            "--thickness-mm",
            "50",
            "--stress",
            "20,50",
        ],
    ] {
        assert_no_padded_exponents(args[0], &text(args));
    }
}

#[test]
fn rainflow_and_damage_print_significant_digits() {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/data");
    let stress = data.join("stress.csv");
    let t = text(&["rainflow", stress.to_str().unwrap(), "--column", "sigma"]);
    assert!(t.contains("max range 0.74206,"), "{t}");
    assert_no_padded_exponents("rainflow", &t);
    let psd = data.join("stress-psd.csv");
    let t = text(&[
        "damage",
        "--psd",
        psd.to_str().unwrap(),
        "--sn",
        "m=3,log_a=12.164",
        "--duration",
        "10800",
    ]);
    assert_no_padded_exponents("damage", &t);
}
