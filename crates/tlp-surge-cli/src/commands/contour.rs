//! `tlp-surge contour`: an IFORM or ISORM environmental contour of a DNV-RP-C205 Hs-Tz model
//! (built in, given, or fitted to a scatter diagram). The document is the library's
//! ([`tlp_surge::report::document::extremes::contour_document`], shared with Python).

use super::{fmt, print_json};
use crate::numeric::{number, Range};
use crate::output::TextTable;
use crate::UsageError;
use anyhow::Result;
use clap::Args;
use serde_json::Value;
use std::path::PathBuf;
use tlp_surge::case::Case;
use tlp_surge::report::document::extremes::{
    contour_document, ContourRequest, DesignRequest, FitSource, ModelSource,
};

/// Flags of `contour`.
#[derive(Debug, Args)]
pub struct ContourArgs {
    /// A built-in joint model: dnv-rp-c205:north-atlantic (DNV-RP-C205 Table 3-4) or
    /// vanem-2012 (Vanem & Bitner-Gregersen 2012) [default: dnv-rp-c205:north-atlantic].
    #[arg(long, conflicts_with_all = ["hs_weibull", "tz_lognormal", "fit"])]
    pub model: Option<String>,
    /// Hs 3-parameter Weibull: scale alpha [m], shape beta, location gamma [m].
    #[arg(
        long,
        value_name = "ALPHA,BETA,GAMMA",
        allow_hyphen_values = true,
        requires = "tz_lognormal",
        conflicts_with = "fit"
    )]
    pub hs_weibull: Option<String>,
    /// Tz | Hs log-normal: mu = A0 + A1 Hs^A2, sigma = B0 + B1 exp(B2 Hs).
    #[arg(
        long,
        value_name = "A0,A1,A2,B0,B1,B2",
        allow_hyphen_values = true,
        requires = "hs_weibull",
        conflicts_with = "fit"
    )]
    pub tz_lognormal: Option<String>,
    /// Fit the model to a scatter diagram: CSV hs,tp,probability (the `fatigue --scatter`
    /// format; a header `hs,tz,...` makes the second column Tz), one line per cell.
    #[arg(long, value_name = "SCATTER.csv")]
    pub fit: Option<PathBuf>,
    /// The period in the scatter's second column: tp or tz [default: from the header, else tp].
    #[arg(long, requires = "fit")]
    pub fit_period: Option<String>,
    /// Return period [years].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("years")))]
    pub return_period: f64,
    /// Sea-state duration [h].
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true, value_parser = number(Range::positive("h")))]
    pub state_hours: f64,
    /// Contour method: iform or isorm.
    #[arg(long, default_value = "iform")]
    pub method: String,
    /// Number of contour points (from 4 to 100000).
    #[arg(long, default_value_t = 72)]
    pub points: usize,
    /// JONSWAP gamma of the Tp/Tz relation: a number from 1 to 20, or dnv (the DNV-RP-C205 rule
    /// from Tp / sqrt(Hs)).
    #[arg(long, default_value = "dnv", allow_hyphen_values = true)]
    pub gamma: String,
    /// A case with [hydro]: add the surge model's short-term extremes along the contour
    /// (frequency domain on every point, seeds on the worst), the design point and value
    /// (`design` in the JSON).
    #[arg(long, value_name = "CASE.toml")]
    pub case: Option<PathBuf>,
    /// With --case: how many of the worst points (spectral most probable surge) to simulate.
    #[arg(long, default_value_t = 3, requires = "case")]
    pub worst: usize,
    /// With --case: seeds per simulated point (0: spectral only).
    #[arg(long, default_value_t = 10, requires = "case")]
    pub seeds: usize,
    /// With --case: probability level Q of the design value, in (0, 1).
    #[arg(long, default_value_t = 0.9, requires = "case", allow_hyphen_values = true, value_parser = number(Range::finite("")))]
    pub quantile: f64,
    /// With --case: tendon model (paper, geometric, setdown) [default: setdown when the case
    /// gives waterplane_area_m2, else geometric].
    #[arg(long, requires = "case")]
    pub tendon: Option<String>,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

fn usage(msg: String) -> anyhow::Error {
    UsageError(msg).into()
}

fn numbers<const N: usize>(flag: &str, text: &str) -> Result<[f64; N]> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| {
            usage(format!(
                "invalid {flag} = {text:?}: expected {N} comma-separated numbers"
            ))
        })?;
    let n = v.len();
    v.try_into().map_err(|_| {
        usage(format!(
            "invalid {flag} = {text:?}: {n} numbers given, expected {N}"
        ))
    })
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// Runs `contour`.
pub fn run(a: ContourArgs) -> Result<()> {
    let model = if let Some(p) = &a.fit {
        let text = std::fs::read_to_string(p)
            .map_err(|e| usage(format!("cannot read --fit {}: {e}", p.display())))?;
        ModelSource::Fit(FitSource {
            file: p.display().to_string(),
            text,
            period: a.fit_period.clone(),
        })
    } else if let (Some(h), Some(t)) = (&a.hs_weibull, &a.tz_lognormal) {
        ModelSource::Given {
            hs_weibull: numbers("--hs-weibull", h)?,
            tz_lognormal: numbers("--tz-lognormal", t)?,
        }
    } else {
        ModelSource::Named(
            a.model
                .clone()
                .unwrap_or_else(|| "dnv-rp-c205:north-atlantic".to_string()),
        )
    };
    let case: Option<(Case, String)> = match &a.case {
        Some(path) => Some(super::modes::load_case(path)?),
        None => None,
    };
    let req = ContourRequest {
        model,
        return_period_years: a.return_period,
        state_hours: a.state_hours,
        method: a.method.clone(),
        points: a.points,
        gamma: a.gamma.clone(),
        design: case.as_ref().map(|(c, origin)| DesignRequest {
            case: c,
            origin,
            worst: a.worst,
            seeds: a.seeds,
            quantile: a.quantile,
            tendon: a.tendon.clone(),
        }),
    };
    let doc = contour_document(&req)?;
    if a.json {
        return print_json(&doc);
    }
    let method = doc["method"].as_str().unwrap_or("");
    println!(
        "{} contour of {}: return period {} years, sea states of {} h: alpha = {}, beta = {}",
        method.to_uppercase(),
        doc["model"]["name"].as_str().unwrap_or(""),
        f(&doc["return_period_years"]),
        f(&doc["state_hours"]),
        fmt(f(&doc["alpha"]), 4),
        fmt(f(&doc["beta"]), 4)
    );
    println!(
        "largest Hs = {} m at Tz = {} s (Tp = {} s)",
        fmt(f(&doc["hs_max"]), 3),
        fmt(f(&doc["tz_at_hs_max"]), 3),
        fmt(f(&doc["tp_at_hs_max"]), 3)
    );
    let mut t = TextTable::new(&["angle [deg]", "Hs [m]", "Tz [s]", "Tp [s]"]);
    for p in doc["points"].as_array().into_iter().flatten() {
        t.row(vec![
            format!("{:.1}", f(&p["angle_rad"]).to_degrees()),
            fmt(f(&p["hs"]), 3),
            fmt(f(&p["tz"]), 3),
            fmt(f(&p["tp"]), 3),
        ]);
    }
    print!("{}", t.render());
    println!("{}", doc["tp_relation"].as_str().unwrap_or(""));
    let d = &doc["design"];
    if !d.is_null() {
        let p = &d["design_point"];
        println!(
            "design point (surge model, {} tendons): Hs = {} m, Tz = {} s, Tp = {} s; design surge {} m, \
             tension per tendon {} N ({})",
            d["tendon_model"].as_str().unwrap_or(""),
            fmt(f(&p["hs"]), 3),
            fmt(f(&p["tz"]), 3),
            fmt(f(&p["tp"]), 3),
            fmt(f(&d["design_value_surge_m"]), 4),
            fmt(f(&d["design_value_tension_max_n"]), 1),
            d["design_value_basis"].as_str().unwrap_or("")
        );
    }
    for w in doc["warnings"].as_array().into_iter().flatten() {
        eprintln!("warning: {}", w.as_str().unwrap_or(""));
    }
    Ok(())
}
