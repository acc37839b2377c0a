//! `--out` figures say what they show (issue 19.16-17): the parameters in the titles, an
//! offset axis for the tension, legend entries of hidden lines that say where they are.
#![allow(missing_docs)]

use assert_cmd::Command;
use std::path::Path;

fn run(args: &[&str], out: &Path) {
    let o = Command::cargo_bin("tlp-surge")
        .unwrap()
        .args(args)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// The SVG's text without its tags, lines joined by one space (a wrapped title reads whole),
/// the entities the titles use decoded.
fn svg_text(path: &Path) -> String {
    let svg = std::fs::read_to_string(path).unwrap();
    let mut text = String::new();
    let mut in_tag = false;
    for c in svg.chars() {
        match c {
            '<' => {
                in_tag = true;
                text.push(' ');
            }
            '>' => in_tag = false,
            c if !in_tag => text.push(c),
            _ => {}
        }
    }
    text.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .replace("&amp;", "&")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
}

#[test]
fn response_figures_name_wn_eps_zeta_f() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("frc");
    run(
        &[
            "response",
            "--zeta",
            "0.05",
            "--omega-from",
            "0.5",
            "--omega-to",
            "3.5",
        ],
        &out,
    );
    let svg = svg_text(&out.join("frc_max_abs_x.svg"));
    for part in ["wn = 1 rad/s", "eps = 0.5", "zeta = 0.05", "f = 1 m/s²"] {
        assert!(svg.contains(part), "frc_max_abs_x title lacks {part:?}");
    }
    let svg = svg_text(&out.join("multipliers.svg"));
    assert!(svg.contains("|mu2| stable, under |mu1|"));
}

#[test]
fn sea_figures_name_the_sea_state_seed_and_tendon_model() {
    let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases/mit-nrel-5mw-tlp.toml");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("sea");
    run(
        &[
            "sea",
            "--case",
            case.to_str().unwrap(),
            "--duration",
            "600",
            "--phase-seed",
            "4",
        ],
        &out,
    );
    for name in ["spectrum", "record", "surge", "tension", "tension_spectrum"] {
        let svg = svg_text(&out.join(format!("{name}.svg")));
        for part in ["Hs = 6 m", "Tp = 10 s", "seed 4", "setdown tendons"] {
            assert!(svg.contains(part), "{name}.svg title lacks {part:?}");
        }
    }
    let tension = svg_text(&out.join("tension.svg"));
    assert!(tension.contains("T − 3.834 MN [kN]"), "no offset axis");
    assert!(svg_text(&out.join("spectrum.svg")).contains("target (dashed, over the record)"));
}
