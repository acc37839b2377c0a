//! `tlp-surge assess`: the design assessment of a case as one report (checks first, then the
//! platform, the contour with the design point, the extremes, the fatigue life per tendon).
//! The computation is the library's ([`tlp_surge::report::assess`]); this file gathers the
//! flags, prints, and writes the report folder.

use super::print_json;
use crate::numeric::{number, Range};
use crate::output::{format_number, Csv, OutputDir, TextTable};
use crate::UsageError;
use anyhow::{Context, Result};
use clap::Args;
use serde_json::Value;
use std::path::PathBuf;
use tlp_surge::case::Case;
use tlp_surge::fatigue::study::Scatter;
use tlp_surge::report::assess::{assess_report, AssessError, AssessRequest, Assessment};
use tlp_surge_plot::{render_png_scaled, render_svg, Color, Figure, LineStyle, Series};

/// Flags of `assess`.
#[derive(Debug, Args)]
pub struct AssessArgs {
    /// The case file (TOML) with [hydro], [sea] and optional [checks] (see cases/README.md).
    #[arg(long, value_name = "CASE.toml")]
    pub case: PathBuf,
    /// The environmental contour: a built-in joint model (dnv-rp-c205:north-atlantic,
    /// vanem-2012) or a scatter diagram CSV to fit it to (hs,tp,probability; a header
    /// `hs,tz,...` makes the second column Tz).
    #[arg(
        long,
        value_name = "NAME|FILE",
        default_value = "dnv-rp-c205:north-atlantic"
    )]
    pub contour: String,
    /// Return period of the contour [years].
    #[arg(long, default_value_t = 50.0, allow_hyphen_values = true, value_parser = number(Range::positive("years")))]
    pub return_period: f64,
    /// Sea-state duration [h].
    #[arg(long, default_value_t = 3.0, allow_hyphen_values = true, value_parser = number(Range::positive("h")))]
    pub state_hours: f64,
    /// Contour method: iform or isorm.
    #[arg(long, default_value = "iform")]
    pub method: String,
    /// Contour points (from 4 to 100000).
    #[arg(long, default_value_t = 24)]
    pub points: usize,
    /// Records simulated on each worst contour point (at least 3 for a Gumbel fit; 0: spectral
    /// only).
    #[arg(long, default_value_t = 3)]
    pub seeds: usize,
    /// First phase seed of those records (S, S+1, ...). (`--seed` is a deprecated spelling.)
    #[arg(
        long = "phase-seed",
        alias = "seed",
        value_name = "S",
        default_value_t = 1
    )]
    pub seed: u64,
    /// Fatigue: records per sea state.
    #[arg(long, default_value_t = 2)]
    pub fatigue_seeds: usize,
    /// Fatigue: record length [s].
    #[arg(long, default_value_t = 3600.0, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub fatigue_duration: f64,
    /// Fatigue: a scatter diagram (CSV hs,tp,probability) [default: the case's [sea] state].
    #[arg(long, value_name = "FILE")]
    pub scatter: Option<PathBuf>,
    /// Output folder: report.md, index.html, assessment.json, CSV tables, SVG and PNG figures.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace an existing --out folder written by another tlp-surge command (a folder of an
    /// earlier `assess` is replaced without it, as `paper`'s).
    #[arg(long)]
    pub overwrite: bool,
    /// Print the JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

fn usage(m: String) -> anyhow::Error {
    UsageError(m).into()
}

/// Runs `assess`.
pub fn run(a: AssessArgs) -> Result<()> {
    let case = Case::from_path(&a.case).map_err(|e| usage(e.to_string()))?;
    let origin = a.case.display().to_string();
    let scatter = match &a.scatter {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| usage(format!("cannot read --scatter {}: {e}", p.display())))?;
            Some(
                Scatter::parse(&text, false)
                    .map_err(|e| usage(format!("--scatter {}: {e}", p.display())))?,
            )
        }
        None => None,
    };
    // The output folder is checked before anything is computed.
    let out_dir = match &a.out {
        Some(dir) => Some(OutputDir::create(
            dir,
            "assess",
            crate::output::Replace::SameCommand {
                flag: "--overwrite",
                given: a.overwrite,
            },
        )?),
        None => None,
    };
    let req = AssessRequest {
        contour: a.contour.clone(),
        return_period_years: a.return_period,
        state_hours: a.state_hours,
        method: a.method.clone(),
        points: a.points,
        seeds: a.seeds,
        first_seed: a.seed,
        fatigue_seeds: a.fatigue_seeds,
        fatigue_duration_s: a.fatigue_duration,
        fatigue_scatter: scatter,
    };
    let quiet = a.json;
    let (doc, r, contour) = assess_report(&case, &origin, &req, &|stage| {
        if !quiet {
            eprintln!("assess: {stage} ...");
        }
    })
    .map_err(|e| match e {
        AssessError::Usage(m) => usage(m),
        AssessError::Failure(m) => anyhow::anyhow!(m),
    })?;
    super::checked(&doc)?;
    if let Some(dir) = out_dir {
        write_report(&dir, &origin, &r, &doc, &contour)?;
        let path = dir.commit()?;
        if !a.json {
            println!("wrote {}", path.display());
        }
    }
    if a.json {
        return print_json(&doc);
    }
    print!("{}", checks_table(&r));
    println!(
        "design point: Hs = {} m, Tz = {} s, Tp = {} s ({} model{})",
        crate::output::format_sig(r.design_point.0, 4),
        crate::output::format_sig(r.design_point.1, 4),
        crate::output::format_sig(r.design_point.2, 4),
        r.model,
        tendon_note(&r)
    );
    for w in &r.warnings {
        eprintln!("warning: {w}");
    }
    Ok(())
}

fn checks_table(r: &Assessment) -> String {
    let mut t = TextTable::new(&["check", "value", "limit", "unit", "result"]);
    for c in &r.checks {
        t.row(vec![
            c.name.clone(),
            crate::output::format_sig(c.value, 7),
            crate::output::format_sig(c.limit, 7),
            c.unit.clone(),
            if c.pass { "pass" } else { "FAIL" }.to_string(),
        ]);
    }
    t.render()
}

fn figures(r: &Assessment, contour: &Value) -> Result<Vec<(&'static str, &'static str, Figure)>> {
    let pts: Vec<(f64, f64)> = contour["points"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|p| {
            (
                p["tp"].as_f64().unwrap_or(f64::NAN),
                p["hs"].as_f64().unwrap_or(f64::NAN),
            )
        })
        .collect();
    let mut closed = pts.clone();
    if let Some(&first) = pts.first() {
        closed.push(first);
    }
    let contour_fig = Figure::new(
        "Environmental contour and the design point",
        "peak period Tp [s]",
        "significant wave height Hs [m]",
    )
    .with_series(Series::line("contour", Color(0, 114, 178), closed))
    .with_series(Series::new(
        "design point (largest tendon tension)",
        Color(213, 94, 0),
        LineStyle::Points,
        [(r.design_point.2, r.design_point.0)],
    ));
    let mut tension_fig = Figure::new(
        "Largest tendon tension along the contour (spectral most probable maximum)",
        "contour point",
        "tension per line [N]",
    );
    let palette = [
        Color(0, 114, 178),
        Color(213, 94, 0),
        Color(0, 158, 115),
        Color(204, 121, 167),
        Color(86, 180, 233),
        Color(230, 159, 0),
    ];
    for (g, (name, _, _, _)) in r.tendons.iter().enumerate() {
        tension_fig = tension_fig.with_series(Series::line(
            name.clone(),
            palette[g % palette.len()],
            r.along_contour
                .iter()
                .enumerate()
                .map(|(i, p)| (i as f64, p.tension_max_mpm_n[g])),
        ));
    }
    Ok(vec![
        (
            "contour",
            "The contour (Tp, Hs) and the design point.",
            contour_fig,
        ),
        (
            "tension-along-contour",
            "Each tendon group's largest tension per line along the contour.",
            tension_fig,
        ),
    ])
}

fn write_report(
    dir: &OutputDir,
    origin: &str,
    r: &Assessment,
    doc: &Value,
    contour: &Value,
) -> Result<()> {
    use super::paper::markup::{escape, render, Block};
    dir.write("assessment.json", super::json_text(doc)? + "\n")?;
    let check_rows: Vec<Vec<String>> = r
        .checks
        .iter()
        .map(|c| {
            vec![
                c.name.clone(),
                format_number(c.value),
                format_number(c.limit),
                c.unit.clone(),
                if c.pass { "pass" } else { "FAIL" }.to_string(),
                c.location.clone(),
            ]
        })
        .collect();
    let mut checks = Csv::new(&["check", "value", "limit", "unit", "pass", "where"]);
    for (c, row) in r.checks.iter().zip(&check_rows) {
        let mut row = row.clone();
        row[4] = c.pass.to_string();
        checks.row_text(&row);
    }
    dir.write("checks.csv", checks.into_string())?;
    let mut header = vec![
        "hs_m".to_string(),
        "tz_s".into(),
        "tp_s".into(),
        "surge_mpm_m".into(),
    ];
    for (n, _, _, _) in &r.tendons {
        header.push(format!("{n}_tension_max_mpm_n"));
        header.push(format!("{n}_tension_min_mpm_n"));
    }
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut along = Csv::new(&refs);
    for p in &r.along_contour {
        let mut row = vec![
            format_number(p.hs),
            format_number(p.tz),
            format_number(p.tp),
            format_number(p.surge_mpm_m),
        ];
        for g in 0..r.tendons.len() {
            row.push(format_number(p.tension_max_mpm_n[g]));
            row.push(format_number(p.tension_min_mpm_n[g]));
        }
        along.row_text(&row);
    }
    dir.write("along-contour.csv", along.into_string())?;
    let figs = figures(r, contour)?;
    for (name, _, fig) in &figs {
        let svg = render_svg(fig).with_context(|| format!("drawing {name}"))?;
        dir.write(&format!("figures/{name}.svg"), svg)?;
        let png = render_png_scaled(fig, 2.0).with_context(|| format!("drawing {name}.png"))?;
        dir.write(&format!("figures/{name}.png"), png)?;
    }
    // The report: the checks first.
    let all_pass = r.checks.iter().all(|c| c.pass);
    let mut blocks = vec![
        Block::Heading(1, format!("Design assessment: {origin}")),
        Block::Para(format!(
            "Model: **{}**{}. Overall: **{}**.",
            r.model,
            tendon_note(r),
            if all_pass {
                "every check passes"
            } else {
                "at least one check FAILS"
            }
        )),
        Block::Heading(2, "Checks".into()),
        Block::Table(
            ["check", "value", "limit", "unit", "result", "where"]
                .map(String::from)
                .to_vec(),
            check_rows,
        ),
        Block::Heading(2, "Platform".into()),
        Block::Table(
            vec!["mode".into(), "natural period [s]".into()],
            r.natural_periods
                .iter()
                .map(|m| vec![m.name.clone(), format_number(m.period_s)])
                .collect(),
        ),
        Block::Table(
            [
                "tendon group",
                "lines",
                "steel area per line [m²]",
                "capacity per line [N]",
            ]
            .map(String::from)
            .to_vec(),
            r.tendons
                .iter()
                .map(|(n, c, a, cap)| {
                    vec![
                        n.clone(),
                        c.to_string(),
                        format_number(*a),
                        format_number(*cap),
                    ]
                })
                .collect(),
        ),
        Block::Heading(2, "Environmental contour and design point".into()),
        Block::Para(format!(
            "{} contour of {}, return period {} years, sea states of {} h; design point Hs = {} \
             m, Tz = {} s, Tp = {} s (the largest tendon tension).",
            contour["method"].as_str().unwrap_or("").to_uppercase(),
            contour["model"]["name"].as_str().unwrap_or(""),
            contour["return_period_years"],
            contour["state_hours"],
            format_number(r.design_point.0),
            format_number(r.design_point.1),
            format_number(r.design_point.2)
        )),
    ];
    for (name, caption, _) in &figs {
        blocks.push(Block::Figure(name.to_string(), caption.to_string()));
    }
    blocks.push(Block::Heading(2, "Design values".into()));
    blocks.push(Block::Table(
        ["response", "value", "unit", "Hs [m]", "Tp [s]", "basis"]
            .map(String::from)
            .to_vec(),
        r.design_values
            .iter()
            .map(|d| {
                vec![
                    d.response.clone(),
                    format_number(d.value),
                    d.unit.clone(),
                    format_number(d.hs),
                    format_number(d.tp),
                    d.basis.clone(),
                ]
            })
            .collect(),
    ));
    blocks.push(Block::Heading(2, "Fatigue".into()));
    blocks.push(Block::Para(r.fatigue_basis.clone()));
    blocks.push(Block::Table(
        ["tendon group", "annual damage", "life [years]"]
            .map(String::from)
            .to_vec(),
        r.fatigue
            .iter()
            .map(|t| {
                let life = if t.life_years.is_finite() {
                    format_number(t.life_years)
                } else {
                    "unbounded".into()
                };
                vec![t.name.clone(), format_number(t.annual_damage), life]
            })
            .collect(),
    ));
    blocks.push(Block::Heading(2, "Simplifications".into()));
    blocks.push(Block::List(r.warnings.clone()));
    let title = format!("Design assessment: {}", escape(origin));
    let (md, html) = render(&title, blocks, "Every number is also in assessment.json.");
    dir.write("report.md", &md)?;
    dir.write("index.html", html)?;
    Ok(())
}

/// ", tendon model setdown" for the surge model, nothing for the planar one.
fn tendon_note(r: &tlp_surge::report::assess::Assessment) -> String {
    r.tendon_model
        .map(|m| format!(", tendon model {m}"))
        .unwrap_or_default()
}
