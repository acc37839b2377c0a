//! `tlp-surge rao`: linear RAOs of surge, heave, pitch and tendon tension of a planar case, with
//! the drag linearised for a sea state (or a stated linear damping), and the response standard
//! deviations in that sea state. The document is the library's
//! ([`tlp_surge::report::document::planar::rao_document`], shared with Python).

use super::modes::load_case;
use super::{fmt, print_json};
use crate::numeric::{count, number, Range};
use crate::output::TextTable;
use anyhow::Result;
use clap::Args;
use serde_json::Value;
use std::path::PathBuf;
use tlp_surge::report::document::planar::{rao_document, PlanarRun, RaoRequest};

/// Flags of `rao`.
#[derive(Debug, Args)]
pub struct RaoArgs {
    /// The planar case file (TOML with [body], [[tendon]] and [[hydro.members]]).
    #[arg(long, value_name = "CASE.toml")]
    pub case: PathBuf,
    /// Lowest frequency [rad/s] of the grid [default: 0.05]. (`--from` is a deprecated spelling.)
    #[arg(long = "omega-from", alias = "from", value_name = "W0", allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")), conflicts_with = "omega")]
    pub from: Option<f64>,
    /// Highest frequency [rad/s] of the grid [default: 4]. (`--to` is a deprecated spelling.)
    #[arg(long = "omega-to", alias = "to", value_name = "W1", allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")), conflicts_with = "omega")]
    pub to: Option<f64>,
    /// Number of grid frequencies, uniformly spaced from --omega-from to --omega-to [default: 200].
    #[arg(long, value_parser = count(2, 100_000), conflicts_with = "omega")]
    pub points: Option<u64>,
    /// Frequencies [rad/s], comma-separated, instead of a grid.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub omega: Option<Vec<f64>>,
    /// Significant wave height Hs [m] of the drag linearisation and the response statistics
    /// [default: the case's [sea] hs_m].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("m")), conflicts_with = "linear_damping")]
    pub hs: Option<f64>,
    /// Peak period Tp [s] [default: the case's [sea] tp_s].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")), conflicts_with = "linear_damping")]
    pub tp: Option<f64>,
    /// Drop the drag and use a linear damping of this fraction of critical on each DOF's
    /// diagonal, B_ii = 2 zeta sqrt(K_ii (M + A)_ii), in [0, 1).
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::non_negative("")))]
    pub linear_damping: Option<f64>,
    /// Print one JSON document instead of tables.
    #[arg(long)]
    pub json: bool,
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn column(v: &Value) -> Vec<f64> {
    v.as_array().into_iter().flatten().map(f).collect()
}

/// Runs `rao`.
pub fn run(a: RaoArgs) -> Result<()> {
    let (case, origin) = load_case(&a.case)?;
    let run = PlanarRun::new(&case, &origin)?;
    let req = RaoRequest {
        omega: a.omega.clone(),
        from: a.from,
        to: a.to,
        points: a.points,
        hs: a.hs,
        tp: a.tp,
        linear_damping: a.linear_damping,
    };
    let doc = rao_document(&run, &req)?;
    crate::numeric::no_null(&doc, &[]).map_err(anyhow::Error::from)?;
    if a.json {
        return print_json(&doc);
    }
    let method = doc["damping"]["method"].as_str().unwrap_or("");
    println!("{origin}: linear RAOs ({method} damping), per metre of wave amplitude");
    let mut header = vec![
        "omega [rad/s]",
        "surge [m/m]",
        "heave [m/m]",
        "pitch [rad/m]",
    ];
    let tendons: Vec<&Value> = doc["tendons"].as_array().into_iter().flatten().collect();
    let names: Vec<String> = tendons
        .iter()
        .map(|t| format!("T {} [N/m]", t["name"].as_str().unwrap_or("")))
        .collect();
    header.extend(names.iter().map(String::as_str));
    let omega = column(&doc["omega"]);
    let motion = ["surge", "heave", "pitch"].map(|k| column(&doc[k]["amplitude"]));
    let tension: Vec<Vec<f64>> = tendons
        .iter()
        .map(|t| column(&t["amplitude_n_per_m"]))
        .collect();
    let mut t = TextTable::new(&header);
    for (i, w) in omega.iter().enumerate() {
        let mut row = vec![
            fmt(*w, 4),
            fmt(motion[0][i], 4),
            fmt(motion[1][i], 5),
            fmt(motion[2][i], 6),
        ];
        row.extend(tension.iter().map(|v| fmt(v[i], 0)));
        t.row(row);
    }
    println!("{}", t.render());
    let std = &doc["std"];
    if !std.is_null() {
        println!(
            "in Hs {} m / Tp {} s: std surge {} m, heave {} m, pitch {} rad",
            f(&std["hs_m"]),
            f(&std["tp_s"]),
            fmt(f(&std["surge_m"]), 4),
            fmt(f(&std["heave_m"]), 5),
            fmt(f(&std["pitch_rad"]), 6)
        );
        for t in std["tendons"].as_array().into_iter().flatten() {
            println!(
                "  tendon {}: tension std {} N per line",
                t["name"].as_str().unwrap_or(""),
                fmt(f(&t["std"]), 0)
            );
        }
    }
    Ok(())
}
