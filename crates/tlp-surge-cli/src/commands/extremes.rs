//! `tlp-surge extremes`: short-term extremes of surge and tendon tension in one sea state,
//! spectral (linearised frequency domain) and simulated (seeds, Gumbel, peaks over threshold)
//! side by side. The document is the library's
//! ([`tlp_surge::report::document::extremes::extremes_document`], shared with Python).

use super::{fmt, print_json};
use crate::numeric::{number, Range};
use crate::output::TextTable;
use anyhow::Result;
use clap::Args;
use serde_json::Value;
use std::path::PathBuf;
use tlp_surge::report::document::extremes::{extremes_report, ExtremesRequest, ExtremesResult};

/// Flags of `extremes`.
#[derive(Debug, Args)]
pub struct ExtremesArgs {
    /// The case file (TOML) with [hydro] and usually [sea] tables.
    #[arg(long, value_name = "CASE.toml")]
    pub case: PathBuf,
    /// Significant wave height Hs [m] [default: the case's hs_m].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("m")))]
    pub hs: Option<f64>,
    /// Peak period Tp [s] [default: the case's tp_s].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub tp: Option<f64>,
    /// Sea-state duration [s]: the length of each simulated record and of the extremes.
    #[arg(long, default_value_t = 10800.0, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub duration: f64,
    /// Seeds (records) to simulate; 0 gives the spectral estimate only.
    #[arg(long, default_value_t = 10)]
    pub seeds: usize,
    /// First phase seed (the records' seeds are S, S+1, ...). (`--seed` is a deprecated
    /// spelling.)
    #[arg(
        long = "phase-seed",
        alias = "seed",
        value_name = "S",
        default_value_t = 1
    )]
    pub seed: u64,
    /// Response model: surge (the one-degree-of-freedom surge simulator) or planar (surge,
    /// heave and pitch with elastic tendons: the extremes of every tendon group; needs a
    /// planar case).
    #[arg(long, default_value = "surge")]
    pub model: String,
    /// Probability level of the reported quantile of each extreme, in (0, 1).
    #[arg(long, default_value_t = 0.9, allow_hyphen_values = true, value_parser = number(Range::finite("")))]
    pub quantile: f64,
    /// Tendon model: paper, geometric or setdown [default: setdown when the case gives
    /// waterplane_area_m2, else geometric].
    #[arg(long)]
    pub tendon: Option<String>,
    /// Output step of the records [s] [default: the case's dt_s, else 0.1].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub dt: Option<f64>,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Runs `extremes`.
pub fn run(a: ExtremesArgs) -> Result<()> {
    let req = ExtremesRequest {
        hs: a.hs,
        tp: a.tp,
        duration: a.duration,
        seeds: a.seeds,
        seed: a.seed,
        model: a.model.clone(),
        quantile: a.quantile,
        tendon: a.tendon.clone(),
        dt: a.dt,
    };
    // The flags are checked before the case is read.
    req.validate()?;
    let (case, origin) = super::modes::load_case(&a.case)?;
    let (doc, r) = extremes_report(&case, &origin, &req)?;
    if a.json {
        return print_json(&doc);
    }
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let seeds = doc["seeds"].as_array().map_or(0, Vec::len);
    match &r {
        ExtremesResult::Surge(r) => {
            let linear = &r.linear;
            println!(
                "extremes in {} s of JONSWAP Hs = {} m, Tp = {} s on {} (surge model, {} tendons), {} seed(s)",
                a.duration,
                f(&doc["hs"]),
                f(&doc["tp"]),
                a.case.display(),
                doc["tendon"].as_str().unwrap_or(""),
                seeds
            );
            println!(
                "linearised surge: mean offset {} m, std {} m, Tz {} s, bandwidth {}",
                fmt(linear.mean_offset_m, 4),
                fmt(linear.moments.std(), 4),
                fmt(linear.moments.tz_s(), 3),
                fmt(linear.moments.bandwidth().unwrap_or(f64::NAN), 3)
            );
        }
        ExtremesResult::Planar(p) => {
            println!(
                "extremes in {} s of JONSWAP Hs = {} m, Tp = {} s on {} (planar model: surge, \
                 heave, pitch, {} tendon groups), {} seed(s)",
                a.duration,
                f(&doc["hs"]),
                f(&doc["tp"]),
                a.case.display(),
                p.slack_probability.len(),
                seeds
            );
            println!(
                "equilibrium: surge {} m, heave {} m, pitch {} rad",
                fmt(p.equilibrium[0], 4),
                fmt(p.equilibrium[1], 4),
                fmt(p.equilibrium[2], 4)
            );
        }
    }
    let responses = r.responses();
    let q = format!("Q{}", a.quantile);
    let mut t = TextTable::new(&[
        "response",
        "spectral MPM",
        &format!("spectral {q}"),
        "simulated MPM (Gumbel)",
        &format!("simulated {q}"),
        "POT MPM",
    ]);
    for x in responses {
        let sp = x.spectral.as_ref();
        let si = x.simulated.as_ref();
        let d = |v: Option<f64>| v.map_or("-".to_string(), |v| crate::output::format_sig(v, 7));
        t.row(vec![
            format!("{} [{}]", x.name, x.unit),
            d(sp.map(|s| s.most_probable)),
            d(sp.map(|s| s.quantile)),
            d(si.map(|s| s.most_probable)),
            d(si.and_then(|s| s.quantile)),
            d(si.and_then(|s| s.pot.as_ref().map(|p| p.most_probable))),
        ]);
    }
    print!("{}", t.render());
    for s in doc["slack_probability"].as_array().into_iter().flatten() {
        println!(
            "slack probability, tendon {}: spectral {}, simulated {}",
            s["tendon"].as_str().unwrap_or(""),
            fmt(f(&s["spectral"]), 4),
            s["simulated"]
                .as_f64()
                .map_or("-".to_string(), |v| fmt(v, 4))
        );
    }
    for w in doc["warnings"].as_array().into_iter().flatten() {
        eprintln!("warning: {}", w.as_str().unwrap_or(""));
    }
    Ok(())
}
