//! `tlp-surge response`: the frequency-response curve by harmonic balance, with stability,
//! folds, jumps, the peak, the backbone and optional time-domain sweeps.

use super::{fmt, print_json};
use crate::args::ResponseArgs;
use crate::output::{Csv, OutputDir, TextTable};
use crate::UsageError;
use anyhow::{Context, Result};
use serde_json::{json, Value};
use std::path::PathBuf;
use tlp_surge::case::Case;
use tlp_surge::eom::{Duffing, DuffingParams, RestoringForce};
use tlp_surge::model::TendonModel;
use tlp_surge::response::stability::HillMethod;
use tlp_surge::response::sweep::{sweeps, SweepConfig, Sweeps};
use tlp_surge::response::{
    backbone_points, frequency_response, FrcConfig, FrequencyResponse, Harmonics, Oscillator,
    Parity, ResponseError,
};

/// Largest H tried by `--harmonics auto` (the library's default, shared with Python).
const AUTO_MAX_HARMONICS: usize = tlp_surge::defaults::RESPONSE_AUTO_MAX_HARMONICS;
/// H of `--backbone-only` with `--harmonics auto`.
const BACKBONE_HARMONICS: usize = 25;

/// The validated request.
struct Request {
    /// What the oscillator is, for the report.
    describe: Value,
    /// Text heading.
    heading: String,
    source: Source,
    config: FrcConfig,
    sweep: bool,
    backbone_only: Option<f64>,
    out: Option<PathBuf>,
    overwrite: bool,
    json: bool,
}

enum Source {
    Normalised(Duffing),
    Case {
        restoring: tlp_surge::model::PerUnitMass,
        damping: f64,
        force: f64,
    },
}

fn usage(flag: &str, value: impl std::fmt::Display, range: &str) -> anyhow::Error {
    UsageError(format!("invalid {flag} = {value}: must be {range}")).into()
}

fn finite(flag: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(usage(flag, v, "a finite number"))
    }
}

/// Every check of the flags, in one place: the flag, its value and the valid range.
fn validate(a: &ResponseArgs) -> Result<Request> {
    let parity = if a.all_harmonics {
        Parity::All
    } else {
        Parity::Odd
    };
    let harmonics = match a.harmonics.trim() {
        "auto" => {
            if !(a.tol.is_finite() && a.tol > 0.0) {
                return Err(usage("--tol", a.tol, "a finite number > 0 (m)"));
            }
            Harmonics::Auto {
                tol: a.tol,
                max: if parity == Parity::Odd {
                    AUTO_MAX_HARMONICS
                } else {
                    AUTO_MAX_HARMONICS - 1
                },
            }
        }
        s => {
            let h: usize = s.parse().map_err(|_| {
                usage(
                    "--harmonics",
                    format!("{s:?}"),
                    "`auto` or an integer H >= 1",
                )
            })?;
            let max = tlp_surge::response::MAX_HARMONICS;
            if h < 1 || h > max {
                return Err(usage("--harmonics", h, "an integer in [1, 99]"));
            }
            if parity == Parity::Odd && h % 2 == 0 {
                return Err(usage(
                    "--harmonics",
                    h,
                    "odd (odd harmonics only; pass --all-harmonics for every harmonic)",
                ));
            }
            Harmonics::Fixed(h)
        }
    };
    if let Some(z) = a.zeta {
        if !(z.is_finite() && (0.0..1.0).contains(&z)) {
            return Err(usage("--zeta", z, "in [0, 1) (damping ratio)"));
        }
    }
    let (omega0, omega1) = if a.backbone_only {
        (a.from.unwrap_or(1.0), a.to.unwrap_or(2.0))
    } else {
        let w0 = finite("--omega-from", a.from.unwrap_or(f64::NAN))?;
        let w1 = finite("--omega-to", a.to.unwrap_or(f64::NAN))?;
        if w0 <= 0.0 {
            return Err(usage("--omega-from", w0, "> 0 rad/s"));
        }
        if w1 <= w0 {
            return Err(usage(
                "--omega-to",
                w1,
                &format!("> --omega-from = {w0} rad/s"),
            ));
        }
        (w0, w1)
    };
    if let Some(f) = a.force {
        finite("--force", f)?;
    }
    if let Some(amp) = a.amplitude {
        if !(amp.is_finite() && amp > 0.0) {
            return Err(usage("--backbone-amplitude", amp, "a finite number > 0 m"));
        }
    }
    let (source, describe, heading, case_amplitude) = match &a.case {
        None => {
            let wn = a.wn.unwrap_or(tlp_surge::defaults::WN);
            if !(wn.is_finite() && wn > 0.0) {
                return Err(usage("--wn", wn, "a finite number > 0 rad/s"));
            }
            let eps = finite("--eps", a.eps.unwrap_or(tlp_surge::defaults::EPS))?;
            let f = a.force.unwrap_or(tlp_surge::defaults::RESPONSE_FORCE);
            let zeta = a.zeta.unwrap_or(tlp_surge::defaults::RESPONSE_ZETA);
            let d = Duffing::new(DuffingParams::forced(wn, eps, f, 1.0).with_zeta(zeta))
                .map_err(|e| UsageError(e.to_string()))?;
            let describe = json!({
                "equation": "x'' + 2 zeta wn x' + wn^2 x + eps x^3 = f cos(W t)",
                "wn": wn, "eps": eps, "zeta": zeta, "force": f, "damping": d.damping(),
                "units": {"omega": "rad/s", "amplitude": "m", "force": "m/s^2"},
            });
            let heading = format!(
                "x'' + 2 zeta wn x' + wn^2 x + eps x^3 = f cos(W t): wn = {wn} rad/s, eps = {eps} 1/(m^2 s^2), zeta = {zeta}, f = {f} m/s^2"
            );
            (Source::Normalised(d), describe, heading, None)
        }
        Some(path) => {
            let case = Case::from_path(path).map_err(|e| UsageError(e.to_string()))?;
            let p = case.platform();
            let model = TendonModel::resolve(a.tendon.as_deref(), p).map_err(|e| {
                UsageError(format!(
                    "invalid --tendon = {:?}: {e}",
                    a.tendon.as_deref().unwrap_or_default()
                ))
            })?;
            let restoring = p
                .restoring(model)
                .map_err(|e| UsageError(format!("{}: {e}", path.display())))?;
            let m = p.mass_kg();
            let force_n = match a.force {
                Some(f) => f,
                None => p.wave().map(|w| w.force_n()).ok_or_else(|| {
                    UsageError(format!(
                        "{}: no [wave] force_n in the case; give --force F [N]",
                        path.display()
                    ))
                })?,
            };
            let zeta = a.zeta.unwrap_or(p.damping_ratio());
            let wn = restoring.tangent(0.0).sqrt();
            let damping = 2.0 * zeta * wn;
            let describe = json!({
                "case": path.display().to_string(), "name": case.name(),
                "tendon": model.name(), "tendon_model": model.name(), "mass_kg": m, "wn": wn, "zeta": zeta,
                "force_n": force_n, "force": force_n / m, "damping": damping,
                "units": {"omega": "rad/s", "amplitude": "m", "force_n": "N", "force": "m/s^2"},
            });
            let heading = format!(
                "{} ({}), tendon model {}: M = {} kg, wn = {} rad/s, zeta = {zeta}, F = {force_n:e} N",
                case.name().unwrap_or("case"),
                path.display(),
                model.name(),
                crate::output::format_sig(m, 7),
                fmt(wn, 6)
            );
            let amp = case.analysis().amplitude_m();
            (
                Source::Case {
                    restoring,
                    damping,
                    force: force_n / m,
                },
                describe,
                heading,
                amp,
            )
        }
    };
    // The method's range (wn / 100 to 100 wn), before any work.
    let wn_linear = match &source {
        Source::Normalised(d) => d.wn(),
        Source::Case { restoring, .. } => restoring.tangent(0.0).sqrt(),
    };
    if !a.backbone_only {
        tlp_surge::response::check_frequency_range(wn_linear, omega0, omega1).map_err(lib_error)?;
    }
    let force = match &source {
        Source::Normalised(d) => d.force(),
        Source::Case { force, .. } => *force,
    };
    if force == 0.0 && !a.backbone_only {
        return Err(usage(
            "--force",
            0,
            "non-zero for a frequency-response curve (or pass --backbone-only)",
        ));
    }
    let mut config = FrcConfig::new(omega0, omega1);
    config.harmonics = harmonics;
    config.parity = parity;
    config.hill = if a.hill == "eigenvalues" {
        HillMethod::Eigenvalues
    } else {
        HillMethod::Newton
    };
    // The exact tendon forces are not polynomial: oversample the AFT (see harmonic_balance).
    config.oversampling = match &source {
        Source::Case { restoring, .. } if restoring.tendons().model() != TendonModel::Paper => 4,
        _ => 1,
    };
    Ok(Request {
        describe,
        heading,
        source,
        config,
        sweep: a.sweep,
        backbone_only: a
            .backbone_only
            .then(|| a.amplitude.or(case_amplitude).unwrap_or(1.0)),
        out: a.out.clone(),
        overwrite: a.overwrite,
        json: a.json,
    })
}

/// Library errors by the library's rule ([`tlp_surge::Error::is_usage`]): invalid values are
/// usage errors (exit 2, the message names the field, its value and the range), the rest
/// failures of the computation (exit 1).
fn lib_error(e: ResponseError) -> anyhow::Error {
    let e = tlp_surge::Error::from(e);
    if e.is_usage() {
        UsageError(e.to_string()).into()
    } else {
        anyhow::Error::new(e).context("frequency response")
    }
}

pub fn run(a: ResponseArgs) -> Result<()> {
    let req = validate(&a)?;
    match &req.source {
        Source::Normalised(d) => execute(&req, &Oscillator::from_duffing(d)),
        Source::Case {
            restoring,
            damping,
            force,
        } => {
            let osc = Oscillator::new(*restoring, *damping, *force).map_err(lib_error)?;
            execute(&req, &osc)
        }
    }
}

/// The output folder, checked (and refused) before anything is computed.
fn out_dir(req: &Request) -> Result<Option<OutputDir>> {
    req.out
        .as_ref()
        .map(|out| {
            OutputDir::create(
                out,
                "response",
                crate::output::Replace::WithFlag {
                    flag: "--overwrite",
                    given: req.overwrite,
                },
            )
        })
        .transpose()
}

fn execute<R: RestoringForce + Clone>(req: &Request, osc: &Oscillator<R>) -> Result<()> {
    let dir = out_dir(req)?;
    if let Some(amax) = req.backbone_only {
        return backbone_only(req, osc, amax, dir);
    }
    let frc = frequency_response(osc, &req.config).map_err(lib_error)?;
    let sw = if req.sweep {
        let folds: Vec<f64> = frc.folds.iter().map(|f| f.omega).collect();
        Some(
            sweeps(
                osc,
                req.config.omega0,
                req.config.omega1,
                &folds,
                &SweepConfig::default(),
            )
            .map_err(lib_error)?,
        )
    } else {
        None
    };
    if let Some(s) = &sw {
        if s.unsteady > 0 {
            eprintln!(
                "warning: {} sweep frequencies did not settle within {} periods (\"steady\": false in the sweeps)",
                s.unsteady, s.max_periods
            );
        }
    }
    let doc = document(req, &frc, sw.as_ref());
    if let Some(dir) = dir {
        write_outputs(&dir, &doc, &frc, sw.as_ref())?;
        let path = dir.commit()?;
        if !req.json {
            println!("wrote {}", path.display());
        }
    }
    if req.json {
        return print_json(&doc);
    }
    print_text(req, &frc, sw.as_ref());
    Ok(())
}

fn backbone_only<R: RestoringForce + Clone>(
    req: &Request,
    osc: &Oscillator<R>,
    amax: f64,
    dir: Option<OutputDir>,
) -> Result<()> {
    let h = match req.config.harmonics {
        Harmonics::Fixed(h) if h % 2 == 1 => h,
        Harmonics::Fixed(h) => h + 1,
        _ => BACKBONE_HARMONICS,
    };
    let bb = backbone_points(osc, h, &req.config, amax).map_err(lib_error)?;
    if bb.len() < req.config.backbone_points {
        eprintln!(
            "warning: the backbone ends at amplitude {} m: no free oscillation converged above it (a softening force escapes)",
            bb.last().map_or("0".to_string(), |b| fmt(b.amplitude, 6))
        );
    }
    let doc = json!({
        "system": req.describe, "harmonics": h,
        "backbone": bb.iter().map(|b| json!({
            "omega": b.omega, "amplitude": b.amplitude, "omega_exact": b.omega_exact,
        })).collect::<Vec<_>>(),
    });
    if let Some(dir) = dir {
        dir.write("response.json", super::json_text(&doc)?)?;
        dir.write("backbone.csv", backbone_csv(&bb))?;
        dir.commit()?;
    }
    if req.json {
        return print_json(&doc);
    }
    println!("{}\n\nBackbone (free, undamped), H = {h}\n", req.heading);
    let mut t = TextTable::new(&["amplitude [m]", "W (HB) [rad/s]", "W exact [rad/s]"]);
    for b in &bb {
        t.row(vec![
            fmt(b.amplitude, 6),
            fmt(b.omega, 10),
            fmt(b.omega_exact, 10),
        ]);
    }
    print!("{}", t.render());
    Ok(())
}

fn backbone_csv(bb: &[tlp_surge::response::backbone::BackbonePoint]) -> String {
    let mut c = Csv::new(&["amplitude_m", "omega_rad_s", "omega_exact_rad_s"]);
    for b in bb {
        c.row(&[b.amplitude, b.omega, b.omega_exact]);
    }
    c.into_string()
}

/// The JSON document (the CLI contract of issue 9).
fn document(req: &Request, frc: &FrequencyResponse, sw: Option<&Sweeps>) -> Value {
    let mut doc = json!({
        "system": req.describe,
        "from": req.config.omega0,
        "to": req.config.omega1,
        "harmonics": frc.harmonics,
        "parity": frc.parity,
        "samples_per_period": frc.samples_per_period,
        "curve": frc.curve,
        "folds": frc.folds,
        "peak": frc.peak,
        "peak_amp1": frc.peak_amp1,
        "backbone": frc.backbone,
        "continuation": frc.stats,
        "hill_method": req.config.hill,
    });
    if let Harmonics::Auto { tol, .. } = req.config.harmonics {
        doc["convergence"] = json!(frc.convergence);
        doc["tol"] = json!(tol);
    }
    if let Some(d) = frc.max_floquet_difference {
        doc["stability_check"] = json!({
            "max_hill_floquet_difference": d,
            "method": "Hill (all harmonics) against Floquet multipliers of the variational equation by DOP853 (rtol 1e-12)",
        });
    }
    if let Some(s) = sw {
        let cfg = SweepConfig::default();
        doc["sweeps"] = json!({
            "up": s.up, "down": s.down, "jumps": s.jumps,
            "steady_tolerance": s.steady_tolerance,
            "steady_tol": cfg.steady_tol,
            "max_periods": s.max_periods,
            "unsteady": s.unsteady,
            "steady_definition": "steady_change = |dx| + |dv| / W over one period [m], steady when <= steady_tolerance = steady_tol * the amplitude scale",
        });
    }
    doc
}

fn write_outputs(
    dir: &OutputDir,
    doc: &Value,
    frc: &FrequencyResponse,
    sw: Option<&Sweeps>,
) -> Result<()> {
    dir.write("response.json", super::json_text(doc)?)?;
    let mut c = Csv::new(&[
        "omega_rad_s",
        "amp1_m",
        "max_abs_x_m",
        "stable",
        "mu1_re",
        "mu1_im",
        "mu2_re",
        "mu2_im",
        "x0_m",
        "v0_m_s",
    ]);
    // Booleans as `true`/`false`, as in sweeps.csv.
    let num = crate::output::format_number;
    for p in &frc.curve {
        c.row_text(&[
            num(p.omega),
            num(p.amp1),
            num(p.max_abs_x),
            p.stable.to_string(),
            num(p.multipliers[0][0]),
            num(p.multipliers[0][1]),
            num(p.multipliers[1][0]),
            num(p.multipliers[1][1]),
            num(p.x0),
            num(p.v0),
        ]);
    }
    dir.write("curve.csv", c.into_string())?;
    let mut c = Csv::new(&[
        "omega_rad_s",
        "amp1_m",
        "max_abs_x_m",
        "jump_to_amp1_m",
        "jump_to_max_abs_x_m",
    ]);
    for f in &frc.folds {
        let (a, m) = f
            .jump_to
            .map_or((f64::NAN, f64::NAN), |j| (j.amp1, j.max_abs_x));
        c.row(&[f.omega, f.amp1, f.max_abs_x, a, m]);
    }
    dir.write("folds.csv", c.into_string())?;
    dir.write("backbone.csv", backbone_csv(&frc.backbone))?;
    if let Some(s) = sw {
        let mut c = Csv::new(&[
            "direction",
            "omega_rad_s",
            "amp1_m",
            "max_abs_x_m",
            "periods",
            "steady_change_m",
            "steady",
        ]);
        for (name, pts) in [("up", &s.up), ("down", &s.down)] {
            for p in pts.iter() {
                c.row_text(&[
                    name.to_string(),
                    crate::output::format_number(p.omega),
                    crate::output::format_number(p.amp1),
                    crate::output::format_number(p.max_abs_x),
                    p.periods.to_string(),
                    crate::output::format_number(p.steady_change),
                    p.steady.to_string(),
                ]);
            }
        }
        dir.write("sweeps.csv", c.into_string())?;
    }
    super::response_figures::write(dir, &doc["system"], frc, sw).context("drawing the figures")?;
    Ok(())
}

fn print_text(req: &Request, frc: &FrequencyResponse, sw: Option<&Sweeps>) {
    println!("{}\n", req.heading);
    let parity = match frc.parity {
        Parity::Odd => "odd harmonics",
        _ => "all harmonics",
    };
    println!(
        "Harmonic balance: H = {} ({parity}), {} AFT samples per period; {} continuation points over [{}, {}] rad/s",
        frc.harmonics,
        frc.samples_per_period,
        frc.curve.len(),
        req.config.omega0,
        req.config.omega1
    );
    if !frc.convergence.is_empty() {
        let mut t = TextTable::new(&["H", "change from H - 2 [m]", ""]);
        for r in &frc.convergence {
            t.row(vec![
                r.harmonics.to_string(),
                format!("{:.3e}", r.change),
                if r.comparable {
                    String::new()
                } else {
                    "peaks only: curves not comparable".to_string()
                },
            ]);
        }
        println!("\nConvergence in H\n{}", t.render());
    }
    let mut t = TextTable::new(&[
        "fold",
        "W [rad/s]",
        "amp1 [m]",
        "max|x| [m]",
        "jumps to amp1 [m]",
        "jumps to max|x| [m]",
    ]);
    for f in &frc.folds {
        let (a, m) = f.jump_to.map_or(("-".into(), "-".into()), |j| {
            (fmt(j.amp1, 6), fmt(j.max_abs_x, 6))
        });
        t.row(vec![
            format!("{}-sweep", f.sweep),
            fmt(f.omega, 10),
            fmt(f.amp1, 6),
            fmt(f.max_abs_x, 6),
            a,
            m,
        ]);
    }
    if frc.folds.is_empty() {
        println!("\nNo folds in the range: the response is single-valued.");
    } else {
        println!("\nFolds (Moore-Spence)\n{}", t.render());
    }
    println!(
        "Peak of max|x|: {} m at W = {} rad/s (amp1 {} m); peak of amp1: {} m at W = {} rad/s",
        fmt(frc.peak.max_abs_x, 6),
        fmt(frc.peak.omega, 10),
        fmt(frc.peak.amp1, 6),
        fmt(frc.peak_amp1.amp1, 6),
        fmt(frc.peak_amp1.omega, 10)
    );
    let unstable = frc.curve.iter().filter(|p| !p.stable).count();
    println!(
        "Stability (Hill, all harmonics): {unstable} of {} points unstable",
        frc.curve.len()
    );
    if let Some(d) = frc.max_floquet_difference {
        println!("Hill against Floquet (DOP853): largest multiplier difference {d:.2e}");
    }
    if let Some(s) = sw {
        println!(
            "\nSweeps (DOP853, quasi-static): {} up and {} down frequencies",
            s.up.len(),
            s.down.len()
        );
        for j in &s.jumps {
            println!(
                "  {}-sweep jumps between W = {} and {} rad/s",
                j.direction,
                fmt(j.from_omega, 6),
                fmt(j.to_omega, 6)
            );
        }
        let most =
            s.up.iter()
                .chain(&s.down)
                .map(|p| p.periods)
                .max()
                .unwrap_or(0);
        println!(
            "  steady to {} m per period (at most {most} periods at one frequency); {} frequencies did not settle within {} periods",
            fmt(s.steady_tolerance, 3),
            s.unsteady,
            s.max_periods
        );
    }
}
