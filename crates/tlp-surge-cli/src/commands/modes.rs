//! `tlp-surge modes`: equilibrium, mass, added mass, stiffness and natural modes of a planar
//! (surge-heave-pitch) case. The document is the library's
//! ([`tlp_surge::report::document::planar::modes_document`], shared with Python).

use super::{fmt, print_json};
use crate::output::TextTable;
use crate::UsageError;
use anyhow::Result;
use clap::Args;
use serde_json::Value;
use std::path::{Path, PathBuf};
use tlp_surge::case::Case;
use tlp_surge::report::document::planar::{modes_document, PlanarRun};

/// Flags of `modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// The planar case file (TOML with [body], [[tendon]] and [[hydro.members]]).
    #[arg(long, value_name = "CASE.toml")]
    pub case: PathBuf,
    /// Print one JSON document instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Reads a case file (exit 2 when it cannot be read or is invalid) and its name in messages.
pub(super) fn load_case(path: &Path) -> Result<(Case, String)> {
    let case = Case::from_path(path).map_err(|e| UsageError(e.to_string()))?;
    Ok((case, path.display().to_string()))
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// Runs `modes`.
pub fn run(a: ModesArgs) -> Result<()> {
    let (case, origin) = load_case(&a.case)?;
    let run = PlanarRun::new(&case, &origin)?;
    let doc = modes_document(&run)?;
    crate::numeric::no_null(&doc, &[]).map_err(anyhow::Error::from)?;
    if a.json {
        return print_json(&doc);
    }
    let eq = &doc["equilibrium"];
    println!("{origin}: planar model (surge, heave, pitch)");
    println!(
        "equilibrium: surge {} m, heave {} m, pitch {} rad",
        fmt(f(&eq["surge_m"]), 4),
        fmt(f(&eq["heave_m"]), 4),
        fmt(f(&eq["pitch_rad"]), 6)
    );
    let mut t = TextTable::new(&[
        "mode",
        "period [s]",
        "omega [rad/s]",
        "surge",
        "heave",
        "pitch [rad]",
    ]);
    for m in doc["modes"].as_array().into_iter().flatten() {
        t.row(vec![
            m["name"].as_str().unwrap_or("").to_string(),
            fmt(f(&m["period_s"]), 3),
            fmt(f(&m["omega_rad_s"]), 4),
            fmt(f(&m["shape"][0]), 4),
            fmt(f(&m["shape"][1]), 4),
            fmt(f(&m["shape"][2]), 6),
        ]);
    }
    println!("{}", t.render());
    let mut t = TextTable::new(&[
        "tendon",
        "x [m]",
        "y [m]",
        "lines",
        "tension/line [N]",
        "EA/L0 [N/m]",
    ]);
    for tn in doc["tendons"].as_array().into_iter().flatten() {
        t.row(vec![
            tn["name"].as_str().unwrap_or("").to_string(),
            fmt(f(&tn["x_m"]), 2),
            fmt(f(&tn["y_m"]), 2),
            tn["count"].to_string(),
            fmt(f(&tn["pretension_n"]), 0),
            fmt(f(&tn["axial_stiffness_n_per_m"]), 0),
        ]);
    }
    println!("{}", t.render());
    if doc["hydro"] == "potential-flow" {
        let pf = &doc["potential_flow"];
        println!(
            "hydrodynamics: potential flow from {} (ULEN {} m) on {}; natural periods iterated \
             on A(omega_n)",
            pf["root"].as_str().unwrap_or(""),
            f(&pf["ulen_m"]),
            pf["members"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(Value::as_str)
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    if let Some(modes) = doc["radiation_damping"]["modes"].as_array() {
        let ratios: Vec<String> = modes
            .iter()
            .map(|m| {
                format!(
                    "{} {} %",
                    m["name"].as_str().unwrap_or(""),
                    crate::output::format_sig(100.0 * f(&m["damping_ratio"]), 3)
                )
            })
            .collect();
        println!(
            "radiation damping (Haskind, modal): {} of critical",
            ratios.join(", ")
        );
    }
    Ok(())
}
