//! The figures of `tlp-surge response --out`: the FRC of max|x| and of amp1, and the multipliers.

use crate::output::{format_short, OutputDir};
use anyhow::Result;
use serde_json::Value;
use tlp_surge::response::sweep::Sweeps;
use tlp_surge::response::FrequencyResponse;
use tlp_surge_plot::frc::{frc_figure, multipliers_figure, CurveSample, FrcData};
use tlp_surge_plot::{render_png, render_svg, Figure};

fn save(dir: &OutputDir, name: &str, fig: &Figure) -> Result<()> {
    dir.write(&format!("{name}.svg"), render_svg(fig)?)?;
    dir.write(&format!("{name}.png"), render_png(fig)?)?;
    Ok(())
}

/// What the figures show, from the document's `system`: wn, eps, zeta, f of the normalised
/// equation, or the tendon model, wn, zeta and F of a case.
fn parameters(system: &Value) -> String {
    let v = |k: &str| format_short(system[k].as_f64().unwrap_or(f64::NAN), 4);
    match system["tendon_model"].as_str() {
        Some(model) => format!(
            "{model} tendons, wn = {} rad/s, zeta = {}, F = {} N",
            v("wn"),
            v("zeta"),
            v("force_n")
        ),
        None => format!(
            "wn = {} rad/s, eps = {} 1/(m²\u{a0}s²), zeta = {}, f = {} m/s²",
            v("wn"),
            v("eps"),
            v("zeta"),
            v("force")
        ),
    }
}

/// Writes frc_max_abs_x, frc_amp1 and multipliers (SVG and PNG) into `dir`.
pub fn write(
    dir: &OutputDir,
    system: &Value,
    frc: &FrequencyResponse,
    sw: Option<&Sweeps>,
) -> Result<()> {
    let h = frc.harmonics;
    let what = parameters(system);
    for (name, label, pick) in [
        (
            "frc_max_abs_x",
            "max|x| [m]",
            (|a: f64, _: f64| a) as fn(f64, f64) -> f64,
        ),
        ("frc_amp1", "first-harmonic amplitude [m]", |_, b| b),
    ] {
        let curve = frc
            .curve
            .iter()
            .map(|p| CurveSample {
                omega: p.omega,
                value: pick(p.max_abs_x, p.amp1),
                stable: p.stable,
            })
            .collect();
        let data = FrcData {
            title: format!("Frequency response, harmonic balance H = {h}: {what}"),
            y_label: label.to_string(),
            curve,
            folds: frc
                .folds
                .iter()
                .map(|f| (f.omega, pick(f.max_abs_x, f.amp1)))
                .collect(),
            peak: Some(if name == "frc_amp1" {
                (frc.peak_amp1.omega, frc.peak_amp1.amp1)
            } else {
                (frc.peak.omega, frc.peak.max_abs_x)
            }),
            // the backbone's amplitude is max|x| of the free oscillation
            backbone: if name == "frc_max_abs_x" {
                frc.backbone
                    .iter()
                    .map(|b| (b.omega, b.amplitude))
                    .collect()
            } else {
                Vec::new()
            },
            sweep_up: sw.map_or(Vec::new(), |s| {
                s.up.iter()
                    .map(|p| (p.omega, pick(p.max_abs_x, p.amp1)))
                    .collect()
            }),
            sweep_down: sw.map_or(Vec::new(), |s| {
                s.down
                    .iter()
                    .map(|p| (p.omega, pick(p.max_abs_x, p.amp1)))
                    .collect()
            }),
        };
        save(dir, name, &frc_figure(&data))?;
    }
    let modulus = |k: usize| -> Vec<CurveSample> {
        frc.curve
            .iter()
            .map(|p| CurveSample {
                omega: p.omega,
                value: p.multipliers[k][0].hypot(p.multipliers[k][1]),
                stable: p.stable,
            })
            .collect()
    };
    let folds: Vec<f64> = frc.folds.iter().map(|f| f.omega).collect();
    let fig = multipliers_figure(
        &format!("Floquet multipliers along the curve (Hill, H = {h}): {what}"),
        &modulus(0),
        &modulus(1),
        &folds,
    );
    save(dir, "multipliers", &fig)
}
