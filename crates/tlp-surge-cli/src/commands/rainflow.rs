//! `tlp-surge rainflow`, `tlp-surge sn` and `tlp-surge damage`: cycle counting, S-N curves and
//! spectral damage from files.

use super::series::{read_csv, read_series};
use super::{checked, print_json};
use crate::numeric::{number, Range};
use crate::output::{format_number, format_sig, TextTable};
use crate::UsageError;
use anyhow::{Context, Result};
use clap::Args;
use serde_json::{json, Map, Value};
use std::path::PathBuf;
use tlp_surge::fatigue::miner;
use tlp_surge::fatigue::rainflow::{rainflow, CycleSummary, Histogram, Residue};
use tlp_surge::fatigue::sn::{Knee, SnCurve};
use tlp_surge::fatigue::spectral::StressPsd;

/// Flags of `rainflow`.
#[derive(Debug, Args)]
pub struct RainflowArgs {
    /// The series: a CSV file (header optional; `#` comments skipped) or a 1-D float64 .npy.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// CSV column to count, by header name or index from 0 (needed when there are several).
    #[arg(long, value_name = "NAME|INDEX")]
    pub column: Option<String>,
    /// Residue policy: half (each open range is a half cycle, ASTM E1049 default) or repeat
    /// (the record is one period of a periodic load: the residue closes into full cycles).
    #[arg(long, default_value = "half")]
    pub residue: String,
    /// Range histogram bin edges, comma-separated, increasing; bins are left-closed [lo, hi),
    /// the last also includes hi.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true, value_parser = number(Range::finite("")),
        value_name = "E0,E1,..."
    )]
    pub bins: Vec<f64>,
    /// S-N curve for the Miner damage of the series, read as a stress in MPa (e.g.
    /// DNV-RP-C203:2016:D:seawater-cp, or m=3,log_a=12.164).
    #[arg(long, value_name = "CURVE")]
    pub sn: Option<String>,
    /// List every cycle (range, mean, count) in extraction order.
    #[arg(long)]
    pub cycles: bool,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Flags of `sn`.
#[derive(Debug, Args)]
pub struct SnArgs {
    /// The curve: DNV-RP-C203:2016:<detail>:<air|seawater-cp|free-corrosion>, or custom
    /// m=3,log_a=12.164 or m1=3,log_a1=..,m2=5,log_a2=..,n_switch=1e7. Line 2 of a bilinear
    /// curve is as printed (log a2 of the table); add `:continuous-knee` (custom:
    /// `,knee=continuous`) for line 2 through the knee of line 1.
    /// (`--sn`, as on rainflow, damage and fatigue; `--curve` is a deprecated spelling.)
    #[arg(long = "sn", alias = "curve", value_name = "CURVE")]
    pub curve: String,
    /// Plate or wall thickness [mm] for the thickness correction (t/t_ref)^k above t_ref.
    #[arg(long, value_name = "T", allow_hyphen_values = true, value_parser = number(Range::positive("mm")))]
    pub thickness_mm: Option<f64>,
    /// Stress ranges [MPa], comma-separated, each > 0.
    #[arg(
        long,
        value_delimiter = ',',
        required = true,
        allow_hyphen_values = true, value_parser = number(Range::non_negative("MPa")),
        value_name = "S1,S2,..."
    )]
    pub stress: Vec<f64>,
    /// Print one JSON document on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Flags of `damage`.
#[derive(Debug, Args)]
pub struct DamageArgs {
    /// Stress PSD table (CSV, header optional): columns omega [rad/s] (strictly increasing) and
    /// S [MPa^2 s/rad] (one-sided, m0 = integral of S d omega).
    #[arg(long, value_name = "FILE.csv")]
    pub psd: PathBuf,
    /// S-N curve (as for `sn --sn`).
    #[arg(long, value_name = "CURVE")]
    pub sn: String,
    /// Exposure time [s], > 0.
    #[arg(long, value_name = "T", allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub duration: f64,
    /// Split frequency of the Jiao-Moan method [rad/s] [default: the lowest S between the two
    /// largest peaks].
    #[arg(long, value_name = "W", allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub split: Option<f64>,
    /// Print one JSON document on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
}

fn curve(name: &str, flag: &str) -> Result<SnCurve> {
    SnCurve::parse(name).with_context(|| format!("invalid {flag}"))
}

/// `tlp-surge rainflow`.
pub fn run_rainflow(a: RainflowArgs) -> Result<()> {
    let residue = Residue::parse(&a.residue).map_err(|_| {
        UsageError(format!(
            "invalid --residue = {}: use half or repeat",
            a.residue
        ))
    })?;
    let sn = a.sn.as_deref().map(|n| curve(n, "--sn")).transpose()?;
    let mut hist = if a.bins.is_empty() {
        None
    } else {
        Some(Histogram::new(a.bins.clone()).context("invalid --bins")?)
    };
    let series = read_series(&a.file, a.column.as_deref())?;
    let cycles =
        rainflow(&series, residue).with_context(|| format!("counting {}", a.file.display()))?;
    let s = CycleSummary::of(&cycles);
    if let Some(h) = hist.as_mut() {
        h.add(&cycles);
    }
    let damage = sn.as_ref().map(|c| miner::damage(&cycles, c));
    if let (Some(d), Some(c)) = (damage, &sn) {
        crate::numeric::finite_result(
            &format!("the Miner damage with {}", c.name()),
            d,
            &[("the largest range", s.max_range)],
        )?;
    }
    {
        let mut doc = Map::new();
        doc.insert("file".into(), json!(a.file.display().to_string()));
        doc.insert("samples".into(), json!(series.len()));
        doc.insert(
            "residue".into(),
            json!(match residue {
                Residue::Repeat => "repeat",
                _ => "half",
            }),
        );
        doc.insert("total_cycles".into(), json!(s.total_cycles));
        doc.insert("full_cycles".into(), json!(s.full_cycles));
        doc.insert("half_cycles".into(), json!(s.half_cycles));
        doc.insert("max_range".into(), json!(s.max_range));
        doc.insert("range_count_sum".into(), json!(s.range_count_sum));
        if let Some(h) = &hist {
            let bins: Vec<Value> = h
                .edges()
                .windows(2)
                .zip(h.counts())
                .map(|(e, c)| json!({"lo": e[0], "hi": e[1], "count": c}))
                .collect();
            doc.insert("histogram".into(), Value::Array(bins));
            doc.insert("outside_bins".into(), json!(h.outside()));
        }
        if a.cycles {
            let list: Vec<Value> = cycles
                .iter()
                .map(|c| json!({"range": c.range, "mean": c.mean, "count": c.count}))
                .collect();
            doc.insert("cycles".into(), Value::Array(list));
        }
        if let (Some(d), Some(c)) = (damage, &sn) {
            doc.insert("sn".into(), json!(c.name()));
            doc.insert("damage".into(), json!(d));
        }
        let doc = Value::Object(doc);
        if a.json {
            return print_json(&doc);
        }
        checked(&doc)?;
    }
    println!(
        "{}: {} samples, residue {}\n",
        a.file.display(),
        series.len(),
        a.residue
    );
    println!(
        "cycles {} ({} full, {} half), max range {}, sum range x count {} (ranges in the \
         column's unit: MPa for the S-N damage)",
        format_number(s.total_cycles),
        s.full_cycles,
        s.half_cycles,
        crate::output::format_sig(s.max_range, 5),
        crate::output::format_sig(s.range_count_sum, 5)
    );
    if let (Some(d), Some(c)) = (damage, &sn) {
        println!(
            "Miner damage with {}: {}",
            c.name(),
            crate::output::format_sig(d, 5)
        );
    }
    if let Some(h) = &hist {
        println!();
        let mut t = TextTable::new(&["lo", "hi", "count"]);
        for (e, c) in h.edges().windows(2).zip(h.counts()) {
            t.row(vec![
                format_number(e[0]),
                format_number(e[1]),
                format_number(*c),
            ]);
        }
        print!("{}", t.render());
        if h.outside() > 0.0 {
            println!("outside the bins: {}", format_number(h.outside()));
        }
    }
    if a.cycles {
        println!();
        let mut t = TextTable::new(&["range", "mean", "count"]);
        for c in &cycles {
            t.row(vec![
                format_number(c.range),
                format_number(c.mean),
                format_number(c.count),
            ]);
        }
        print!("{}", t.render());
    }
    Ok(())
}

/// `tlp-surge sn`.
pub fn run_sn(a: SnArgs) -> Result<()> {
    let mut c = curve(&a.curve, "--sn")?;
    if let Some(t) = a.thickness_mm {
        c = c.with_thickness(t).context("invalid --thickness-mm")?;
    }
    for &s in &a.stress {
        if !(s.is_finite() && s > 0.0) {
            return Err(UsageError(format!(
                "invalid --stress = {s}: every stress range must be a finite number > 0 MPa"
            ))
            .into());
        }
    }
    let n: Vec<f64> = a
        .stress
        .iter()
        .map(|&s| c.cycles(s))
        .collect::<Result<_, _>>()?;
    {
        let mut doc = Map::new();
        doc.insert("curve".into(), json!(c.name()));
        doc.insert("stress".into(), json!(a.stress));
        doc.insert("cycles".into(), json!(n));
        doc.insert("m1".into(), json!(c.m1()));
        doc.insert("log_a1".into(), json!(c.log_a1()));
        if let Some(s2) = c.second() {
            doc.insert("m2".into(), json!(s2.m2));
            doc.insert("log_a2".into(), json!(s2.log_a2));
            doc.insert("log_a2_printed".into(), json!(s2.log_a2_printed));
            doc.insert("n_switch".into(), json!(s2.n_switch));
            if let Some(k) = c.knee_effective_mpa() {
                doc.insert("knee_mpa".into(), json!(k));
            }
            doc.insert("knee".into(), json!(s2.knee.name()));
        }
        doc.insert("thickness_factor".into(), json!(c.thickness_factor()));
        let doc = Value::Object(doc);
        if a.json {
            return print_json(&doc);
        }
        checked(&doc)?;
    }
    println!(
        "{}: m1 = {}, log a1 = {}{}; thickness factor {}\n",
        c.name(),
        c.m1(),
        c.log_a1(),
        match c.second() {
            Some(s2) => match s2.knee {
                Knee::Continuous => format!(
                    ", m2 = {} with log a2 = {:.4} through the knee (printed {}) below N = {:e}",
                    s2.m2, s2.log_a2, s2.log_a2_printed, s2.n_switch
                ),
                _ => format!(
                    ", m2 = {} with log a2 = {} as printed below N = {:e}",
                    s2.m2, s2.log_a2, s2.n_switch
                ),
            },
            None => String::new(),
        },
        crate::output::format_sig(c.thickness_factor(), 4)
    );
    let mut t = TextTable::new(&["stress range [MPa]", "cycles N"]);
    for (s, n) in a.stress.iter().zip(&n) {
        t.row(vec![format_number(*s), crate::output::format_sig(*n, 7)]);
    }
    print!("{}", t.render());
    Ok(())
}

/// `tlp-surge damage`.
pub fn run_damage(a: DamageArgs) -> Result<()> {
    let c = curve(&a.sn, "--sn")?;
    if !(a.duration.is_finite() && a.duration > 0.0) {
        return Err(UsageError(format!(
            "invalid --duration = {}: must be a finite number > 0 s",
            a.duration
        ))
        .into());
    }
    if let Some(w) = a.split {
        if !(w.is_finite() && w > 0.0) {
            return Err(UsageError(format!("invalid --split = {w}: must be > 0 rad/s")).into());
        }
    }
    let table = read_csv(&a.psd)?;
    if table.columns.len() != 2 {
        return Err(UsageError(format!(
            "{}: {} columns; a stress PSD has two, omega [rad/s] and S [MPa^2 s/rad]",
            a.psd.display(),
            table.columns.len()
        ))
        .into());
    }
    let mut cols = table.columns.into_iter();
    let (omega, s) = (
        cols.next().unwrap_or_default(),
        cols.next().unwrap_or_default(),
    );
    let psd = StressPsd::new(omega, s).with_context(|| format!("reading {}", a.psd.display()))?;
    let m = psd.moments();
    let split = a.split.or_else(|| psd.bimodal_split());
    let dirlik = psd.dirlik_parameters();
    let mut warnings = dirlik.warnings();
    // Each method on its own: what can be computed is printed, the rest is marked not
    // computable with the reason (never a null).
    let mut damage = Map::new();
    let mut not_computable = Map::new();
    let methods = [
        ("narrow_band", psd.narrow_band(&c, a.duration)),
        ("dirlik", psd.dirlik(&c, a.duration)),
        ("jiao_moan", psd.jiao_moan(&c, a.duration, a.split)),
    ];
    for (name, v) in methods {
        if v.is_finite() {
            damage.insert(name.into(), json!(v));
        } else {
            // Dirlik's parameters themselves not finite (any of them: Q = .../D1 with D1 = 0
            // for gamma = 1 - 1e-16 while R stays finite) is the single-frequency case.
            let why = if name == "dirlik" && !dirlik.is_finite() {
                format!(
                    "Dirlik's parameters are not finite for this spectrum (gamma = {}, x_m = \
                     {}): a (nearly) single-frequency spectrum, for which the narrow-band \
                     result holds",
                    crate::numeric::show(dirlik.gamma),
                    crate::numeric::show(dirlik.x_m)
                )
            } else {
                format!(
                    "the damage {} in floating point for this PSD (m0 = {} MPa^2) and curve: \
                     scale the PSD down",
                    if v.is_nan() {
                        "is undefined (0/0 or inf - inf)"
                    } else {
                        "overflows"
                    },
                    crate::numeric::show(m.m0)
                )
            };
            not_computable.insert(name.into(), json!(why));
        }
    }
    if damage.is_empty() {
        return Err(UsageError(format!(
            "{}: no damage can be computed: {}",
            a.psd.display(),
            not_computable
                .iter()
                .map(|(k, v)| format!("{k}: {}", v.as_str().unwrap_or("")))
                .collect::<Vec<_>>()
                .join("; ")
        ))
        .into());
    }
    if not_computable.contains_key("dirlik") {
        warnings.retain(|w| !w.contains("not finite numbers"));
    }
    for (k, v) in &not_computable {
        warnings.push(format!("{k} not computable: {}", v.as_str().unwrap_or("")));
    }
    let mut doc = Map::new();
    doc.insert("psd".into(), json!(a.psd.display().to_string()));
    doc.insert("sn".into(), json!(c.name()));
    doc.insert("duration".into(), json!(a.duration));
    let moments = [("m0", m.m0), ("m1", m.m1), ("m2", m.m2), ("m4", m.m4)];
    for (k, v) in moments.iter().chain(&[
        ("nu0_hz", m.nu0()),
        ("nu_p_hz", m.nu_p()),
        ("irregularity", m.irregularity()),
    ]) {
        crate::numeric::finite_result(
            &format!("the spectral moment {k}"),
            *v,
            &[("m0 [MPa^2]", m.m0)],
        )
        .map_err(|e| UsageError(format!("{}: {e}: scale the PSD down", a.psd.display())))?;
    }
    doc.insert(
        "moments".into(),
        json!({"m0": m.m0, "m1": m.m1, "m2": m.m2, "m4": m.m4}),
    );
    doc.insert("nu0_hz".into(), json!(m.nu0()));
    doc.insert("nu_p_hz".into(), json!(m.nu_p()));
    // The same rates as angular frequencies, the unit of every other frequency here.
    doc.insert(
        "nu0_rad_s".into(),
        json!(2.0 * std::f64::consts::PI * m.nu0()),
    );
    doc.insert(
        "nu_p_rad_s".into(),
        json!(2.0 * std::f64::consts::PI * m.nu_p()),
    );
    doc.insert("irregularity".into(), json!(m.irregularity()));
    if let Some(w) = split {
        doc.insert("jiao_moan_split_rad_s".into(), json!(w));
    }
    doc.insert("damage".into(), Value::Object(damage.clone()));
    if !not_computable.is_empty() {
        doc.insert(
            "not_computable".into(),
            Value::Object(not_computable.clone()),
        );
    }
    doc.insert("warnings".into(), json!(warnings));
    let doc = Value::Object(doc);
    if a.json {
        return print_json(&doc);
    }
    checked(&doc)?;
    println!(
        "{}: m0 = {} MPa^2, m1 = {} MPa^2 rad/s, m2 = {} MPa^2 (rad/s)^2, m4 = {} MPa^2 \
         (rad/s)^4 (trapezoidal rule, cutoff {} rad/s)",
        a.psd.display(),
        format_sig(m.m0, 6),
        format_sig(m.m1, 6),
        format_sig(m.m2, 6),
        format_sig(m.m4, 6),
        format_sig(*psd.omega().last().unwrap_or(&0.0), 6)
    );
    let two_pi = 2.0 * std::f64::consts::PI;
    println!(
        "zero up-crossings nu0 = {} rad/s ({} per second), peaks nu_p = {} rad/s ({} per \
         second), irregularity alpha2 = {}; {} over {} s\n",
        format_sig(two_pi * m.nu0(), 6),
        format_sig(m.nu0(), 6),
        format_sig(two_pi * m.nu_p(), 6),
        format_sig(m.nu_p(), 6),
        format_sig(m.irregularity(), 4),
        c.name(),
        a.duration
    );
    let mut t = TextTable::new(&["method", "damage"]);
    let cell = |name: &str| match damage.get(name).and_then(Value::as_f64) {
        Some(v) => crate::output::format_sig(v, 7),
        None => "not computable (see warning)".to_string(),
    };
    t.row(vec!["narrow band (Rayleigh)".into(), cell("narrow_band")]);
    t.row(vec!["Dirlik".into(), cell("dirlik")]);
    t.row(vec![
        match split {
            Some(w) => format!("Jiao-Moan (split {w:.4} rad/s)"),
            None => "Jiao-Moan (one peak: narrow band)".into(),
        },
        cell("jiao_moan"),
    ]);
    print!("{}", t.render());
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    Ok(())
}
