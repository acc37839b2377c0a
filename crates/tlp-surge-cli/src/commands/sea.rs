//! `tlp-surge sea`: an irregular sea state on a platform case.

use super::{fmt, print_json};
use crate::args::SeaArgs;
use crate::output::{Csv, OutputDir, TextTable};
use crate::UsageError;
use anyhow::{Context, Result};
use serde_json::{json, Map, Value};
use std::path::Path;
use tlp_surge::case::Case;
use tlp_surge::model::TendonModel;
use tlp_surge::sea::stepping::Stepping;
use tlp_surge::sea::{
    parse_gamma, psd, read_phases, Phases, Renormalise, SeaCase, SeaSimulator, Stats,
    SurgeRestoring, Synthesizer, Transient, RNG_NAME,
};
use tlp_surge_plot::{render_png, render_svg, Figure};

/// Reads a case and validates its sea sections; every failure is the user's input (exit 2).
pub(super) fn load_sea_case(path: &Path) -> Result<SeaCase> {
    let case = Case::from_path(path).map_err(|e| UsageError(e.to_string()))?;
    case.sea_case()
        .map_err(|e| UsageError(format!("{}: {e}", path.display())).into())
}

fn usage(msg: String) -> anyhow::Error {
    UsageError(msg).into()
}

fn stats_json(s: &Stats) -> Value {
    json!({"mean": s.mean, "std": s.std, "min": s.min, "max": s.max})
}

/// Runs `sea`.
pub fn run(a: SeaArgs) -> Result<()> {
    let planar = super::planar_model(a.model.as_deref())?;
    let sc = load_sea_case(&a.case)?;
    let platform = sc.platform().clone();
    let model = TendonModel::resolve(a.tendon.as_deref(), &platform).map_err(|e| {
        usage(format!(
            "invalid --tendon = {:?}: {e}",
            a.tendon.as_deref().unwrap_or_default()
        ))
    })?;
    let mut s = sc.settings().clone();
    if let Some(v) = a.hs {
        s.hs_m = Some(v);
    }
    if let Some(v) = a.tp {
        s.tp_s = Some(v);
    }
    if let Some(k) = &a.spectrum {
        s.kind = k
            .parse()
            .map_err(|e| usage(format!("invalid --spectrum = {k:?}: {e}")))?;
    }
    if let Some(g) = &a.gamma {
        s.gamma = parse_gamma(g).map_err(|e| usage(format!("invalid --gamma = {g:?}: {e}")))?;
    }
    if a.renormalise {
        s.renormalise = Renormalise::ToHs;
    }
    if let Some(v) = a.duration {
        s.duration_s = v;
    }
    if let Some(v) = a.dt {
        s.dt_s = v;
    }
    if let Some(v) = a.omega_max {
        s.omega_max_rad_s = Some(v);
    }
    if let Some(am) = &a.amplitudes {
        s.amplitudes = am
            .parse()
            .map_err(|e| usage(format!("invalid --amplitudes = {am:?}: {e}")))?;
    }
    if let Some(t) = a.transient {
        if !(t.is_finite() && t >= 0.0) {
            return Err(usage(format!(
                "invalid --transient = {t}: must be a finite number >= 0 s"
            )));
        }
        s.transient = Transient::Seconds(t);
    }
    let mut phases_file = None;
    if let Some(seed) = a.seed {
        s.phases = Phases::Seed(seed);
    }
    if let Some(p) = &a.phases {
        let v = read_phases(p).map_err(|e| usage(e.to_string()))?;
        s.phases = Phases::Given(v);
        phases_file = Some(p.display().to_string());
    }
    if let Some(t) = a.at.iter().find(|t| !t.is_finite()) {
        return Err(usage(format!(
            "invalid --at = {t}: times must be finite numbers (s)"
        )));
    }
    let phases = s.phases.clone();
    let sea = s
        .sea_state()
        .map_err(tlp_surge::Error::from)
        .context("sea state")?;
    // The output folder is checked (and refused) before the record is computed.
    let out_dir = match &a.out {
        Some(dir) => Some(OutputDir::create(
            dir,
            "sea",
            crate::output::Replace::WithFlag {
                flag: "--overwrite",
                given: crate::args::overwrite_flag(a.overwrite, a.force_deprecated),
            },
        )?),
        None => None,
    };
    let tendons = platform
        .tendons(model)
        .map_err(tlp_surge::Error::from)
        .with_context(|| a.case.display().to_string())?;
    let env = sc.environment().clone();
    let stepping: Stepping = match &a.stepping {
        Some(_) if planar => {
            return Err(usage(
                "--stepping applies to the surge model; the planar model steps its own way"
                    .to_string(),
            ))
        }
        Some(st) => st
            .parse()
            .map_err(|e| usage(format!("invalid --stepping = {st:?}: {e}")))?,
        None => Stepping::OutputStep,
    };
    let mut sim = SeaSimulator::new(
        &platform,
        SurgeRestoring::Tendons(tendons),
        env.clone(),
        sea.clone(),
        s.transient,
    )
    .map_err(tlp_surge::Error::from)?
    .with_stepping(stepping);
    let comps = sim
        .components(&phases)
        .map_err(tlp_surge::Error::from)
        .context("record")?;
    let grid = sea.grid;
    let mut eta = vec![0.0; grid.len()];
    Synthesizer::new(grid).elevation(&comps, &mut eta);
    let eta_stats = Stats::of(&eta);
    let upcrossings = (0..eta.len())
        .filter(|&j| eta[j] < 0.0 && eta[(j + 1) % eta.len()] >= 0.0)
        .count();
    let tz_record = grid.duration() / upcrossings.max(1) as f64;
    let fixed = sim
        .fixed_hull_force(&phases)
        .map_err(tlp_surge::Error::from)?;
    let force_stats = Stats::of(&fixed);
    let mut samples = Vec::new();
    for &t in &a.at {
        let one = |_: usize, _: f64| realfft_one();
        let e = comps.evaluate(t, &one);
        let f = sim
            .fixed_hull_force_at(&comps, t)
            .map_err(tlp_surge::Error::from)?;
        samples.push(json!({"t": t, "eta": e, "force": f}));
    }
    let mean_drift = env.drift.as_ref().map_or(0.0, |d| d.mean_force(&comps));
    let current_n = env.hydro.current_force_n(env.current_m_s);
    let spec = &sea.spectrum;
    let mut warnings = Vec::new();
    let wp = spec.omega_peak();
    let kp = env
        .hydro
        .airy()
        .wavenumber(wp)
        .map_err(tlp_surge::Error::from)?;
    let mut columns = Vec::new();
    for c in env.hydro.columns() {
        let ratio = c.diameter_m * kp / (2.0 * std::f64::consts::PI);
        columns.push(json!({
            "diameter_m": c.diameter_m,
            "diameter_over_wavelength_at_peak": ratio,
            "cm_morison": 1.0 + c.ca,
            "cm_maccamy_fuchs_at_peak":
                tlp_surge::sea::bessel::maccamy_fuchs_cm(0.5 * kp * c.diameter_m),
        }));
        if ratio > tlp_surge::sea::morison::DIFFRACTION_LIMIT {
            warnings.push(format!(
                "column D = {} m: D / wavelength = {ratio:.3} > 0.2 at the peak frequency {wp:.4} \
                 rad/s: Morison inertia (Cm = {}) is outside its range; MacCamy-Fuchs Cm = {:.4}",
                c.diameter_m,
                1.0 + c.ca,
                tlp_surge::sea::bessel::maccamy_fuchs_cm(0.5 * kp * c.diameter_m)
            ));
        }
    }
    if platform.added_mass_kg() > 0.0 {
        warnings.push(format!(
            "added_mass_kg = {} kg is not used by `sea`: the [hydro] columns' Ca give the added \
             mass ({} kg)",
            platform.added_mass_kg(),
            env.hydro.added_mass_kg()
        ));
    }
    let response = if a.no_response {
        None
    } else {
        Some(
            sim.simulate(&phases)
                .map_err(tlp_surge::Error::from)
                .context("surge response")?,
        )
    };

    let mut record = Map::new();
    record.insert("components".into(), json!(comps.len()));
    record.insert("d_omega".into(), json!(comps.d_omega()));
    record.insert("omega_max".into(), json!(sea.omega_max));
    if let Some(seed) = comps.seed() {
        record.insert("seed".into(), json!(seed));
    }
    if let Some(p) = &phases_file {
        record.insert("phases_file".into(), json!(p));
    }
    record.insert("rng".into(), json!(RNG_NAME));
    record.insert("amplitudes".into(), json!(sea.amplitudes));
    record.insert("duration".into(), json!(grid.duration()));
    record.insert("dt".into(), json!(grid.dt()));
    record.insert("discrete_m0".into(), json!(comps.discrete_m0()));
    record.insert("eta_mean".into(), json!(eta_stats.mean));
    record.insert("eta_var".into(), json!(eta_stats.std * eta_stats.std));
    record.insert(
        "tz_discrete".into(),
        json!(2.0 * std::f64::consts::PI * (comps.discrete_m0() / comps.discrete_m2()).sqrt()),
    );
    record.insert("tz_record".into(), json!(tz_record));
    record.insert("samples".into(), Value::Array(samples.clone()));
    let mut doc = json!({
        "case": a.case.display().to_string(),
        "tendon": model.name(),
        "tendon_model": model.name(),
        "spectrum": {
            "kind": spec.kind().name(),
            "hs": spec.hs(),
            "tp": spec.tp(),
            "gamma": spec.gamma(),
            "a_gamma": spec.a_gamma(),
            "renormalised": s.renormalise == Renormalise::ToHs,
            "m0": spec.m0(),
            "m1": spec.m1(),
            "m2": spec.m2(),
            "hs_m0": spec.hs_m0(),
            "tz": spec.tz(),
            "tm01": spec.tm01(),
        },
        "record": Value::Object(record),
        "loads": {
            "mean_drift_n": mean_drift,
            "current_n": current_n,
            "wind_n": env.wind_thrust_n,
            "force_std": force_stats.std,
        },
        "hydro": {
            "water_depth_m": env.hydro.airy().depth(),
            "added_mass_kg": env.hydro.added_mass_kg(),
            "omega_peak": wp,
            "wavelength_at_peak": 2.0 * std::f64::consts::PI / kp,
            "columns": columns,
        },
        "warnings": warnings,
    });
    // The damping convention: `damping_ratio` (and the platform's c) is relative to the
    // [platform]'s own mass, hull_mass_kg + added_mass_kg, without the [hydro] columns' added
    // mass; the surge mode of `sea` has the columns' added mass, so its damping ratio is lower.
    let c_linear = platform.damping_n_s_m();
    let k1 = platform.linear_stiffness_n_m();
    let sea_mass = sim.mass_kg(); // hull_mass_kg + the columns' added mass
    doc["damping_ratio"] = json!(platform.damping_ratio());
    doc["damping_n_s_m"] = json!(c_linear);
    doc["effective_damping_ratio_surge"] = json!(c_linear / (2.0 * (k1 * sea_mass).sqrt()));
    doc["damping_ratio_convention"] = json!(DAMPING_CONVENTION);
    if let Some(rec) = &response {
        let sm = &rec.summary;
        doc["response"] = json!({
            "surge": stats_json(&sm.surge),
            "velocity": stats_json(&sm.velocity),
            "setdown": stats_json(&sm.setdown),
            "tension_per_tendon": stats_json(&sm.tension_per_tendon),
            "force": stats_json(&sm.force),
            "static_offset_m": sm.static_offset_m,
            "mean_load_n": sm.mean_load_n,
            "mean_drag_n": sm.mean_drag_n,
            "transient_s": sm.transient_s,
            "zeta_effective": sm.zeta_effective,
            "mass_kg": sim.mass_kg(),
            "steps": sm.steps,
            "stepping": stepping.name(),
        });
    }

    if planar && response.is_some() {
        super::sea_planar::add(&a.case, &sea, &comps, s.transient, &mut doc)?;
    }

    super::checked(&doc)?;
    if let Some(out) = out_dir {
        let mut csv = Csv::new(match &response {
            Some(_) => &[
                "t_s",
                "eta_m",
                "fixed_hull_force_n",
                "surge_m",
                "velocity_m_s",
                "setdown_m",
                "tension_per_tendon_n",
                "force_n",
            ][..],
            None => &["t_s", "eta_m", "fixed_hull_force_n"][..],
        });
        for j in 0..grid.len() {
            let t = j as f64 * grid.dt();
            match &response {
                Some(r) => csv.row(&[
                    t,
                    eta[j],
                    fixed[j],
                    r.surge[j],
                    r.velocity[j],
                    r.setdown[j],
                    r.tension_n[j],
                    r.force[j],
                ]),
                None => csv.row(&[t, eta[j], fixed[j]]),
            }
        }
        out.write("records.csv", csv.into_string())?;
        let (w, s_rec) = psd(&eta, grid.dt());
        let keep = w.iter().take_while(|&&x| x <= sea.omega_max).count();
        let w = &w[..keep];
        let s_rec = &s_rec[..keep];
        let s_target: Vec<f64> = w.iter().map(|&x| spec.density(x)).collect();
        let mut csv = Csv::new(&["omega_rad_s", "s_target_m2_s_rad", "s_record_m2_s_rad"]);
        for i in 0..keep {
            csv.row(&[w[i], s_target[i], s_rec[i]]);
        }
        out.write("spectrum.csv", csv.into_string())?;
        let mut figures: Vec<(&str, Figure)> = Vec::new();
        let plot = |e: tlp_surge_plot::PlotError| anyhow::Error::from(e);
        // every title says what it shows: the sea state, the seed and the tendon model
        let sp = &doc["spectrum"];
        let what = format!(
            "{} Hs = {} m, Tp = {} s, {}, {} tendons",
            sp["kind"].as_str().unwrap_or("").to_uppercase(),
            crate::output::format_short(sp["hs"].as_f64().unwrap_or(f64::NAN), 4),
            crate::output::format_short(sp["tp"].as_f64().unwrap_or(f64::NAN), 4),
            match doc["record"]["seed"].as_u64() {
                Some(seed) => format!("seed {seed}"),
                None => "phases from a file".to_string(),
            },
            model.name()
        );
        let titled = |t: &str| format!("{t}: {what}");
        // the record first, the target dashed over it: where they agree both stay visible
        let mut spectrum_fig = tlp_surge_plot::sea::spectrum(
            &titled("Wave spectrum, record and target"),
            "S(ω) [m² s/rad]",
            w,
            &[
                ("record", s_rec),
                ("target (dashed, over the record)", &s_target),
            ],
        )
        .map_err(plot)?;
        spectrum_fig.series[1].style = tlp_surge_plot::LineStyle::Dashed;
        figures.push(("spectrum", spectrum_fig));
        let excerpt = grid.len().min((600.0 / grid.dt()).round() as usize).max(2);
        let t: Vec<f64> = (0..grid.len()).map(|j| j as f64 * grid.dt()).collect();
        figures.push((
            "record",
            tlp_surge_plot::sea::history(
                &titled("Wave elevation (first 600 s)"),
                "η [m]",
                &t[..excerpt],
                &[("eta", &eta[..excerpt])],
            )
            .map_err(plot)?,
        ));
        figures.push((
            "force",
            tlp_surge_plot::sea::history(
                &titled("Wave force on the fixed hull (first 600 s)"),
                "force [N]",
                &t[..excerpt],
                &[("fixed hull", &fixed[..excerpt])],
            )
            .map_err(plot)?,
        ));
        if let Some(r) = &response {
            figures.push((
                "surge",
                tlp_surge_plot::sea::history(&titled("Surge"), "x [m]", &t, &[("surge", &r.surge)])
                    .map_err(plot)?,
            ));
            // an offset axis: the tension moves by kN about MN, "T − 3.834 MN [kN]"
            let (offset, rel_kn) = tension_offset(&r.tension_n);
            figures.push((
                "tension",
                tlp_surge_plot::sea::history(
                    &titled("Tension per tendon"),
                    &format!(
                        "T − {} MN [kN]",
                        crate::output::format_short(offset / 1e6, 4)
                    ),
                    &t,
                    &[("tension", &rel_kn)],
                )
                .map_err(plot)?,
            ));
            let (w, sx) = psd(&r.surge, grid.dt());
            let (_, st) = psd(&r.tension_n, grid.dt());
            let keep = w.iter().take_while(|&&x| x <= sea.omega_max).count();
            let mut csv = Csv::new(&["omega_rad_s", "surge_psd_m2_s_rad", "tension_psd_n2_s_rad"]);
            for i in 0..keep {
                csv.row(&[w[i], sx[i], st[i]]);
            }
            out.write("response_spectra.csv", csv.into_string())?;
            figures.push((
                "surge_spectrum",
                tlp_surge_plot::sea::spectrum(
                    &titled("Surge spectrum"),
                    "S_x(ω) [m² s/rad]",
                    &w[..keep],
                    &[("surge", &sx[..keep])],
                )
                .map_err(plot)?,
            ));
            figures.push((
                "tension_spectrum",
                tlp_surge_plot::sea::spectrum(
                    &titled("Tension spectrum"),
                    "S_T(ω) [N² s/rad]",
                    &w[..keep],
                    &[("tension", &st[..keep])],
                )
                .map_err(plot)?,
            ));
        }
        for (name, fig) in &figures {
            let svg = render_svg(fig).with_context(|| format!("drawing {name}"))?;
            out.write(&format!("{name}.svg"), svg)?;
            let png = render_png(fig).with_context(|| format!("drawing {name}"))?;
            out.write(&format!("{name}.png"), png)?;
        }
        out.write("results.json", super::json_text(&doc)?)?;
        let path = out.commit()?;
        if !a.json {
            println!("wrote {}", path.display());
        }
    }

    if a.json {
        return print_json(&doc);
    }
    println!(
        "{} sea Hs = {} m, Tp = {} s, gamma = {} (A_gamma = {}) on {} with {} tendons",
        spec.kind().name(),
        spec.hs(),
        spec.tp(),
        fmt(spec.gamma(), 4),
        fmt(spec.a_gamma(), 4),
        a.case.display(),
        model.name()
    );
    println!(
        "spectrum: m0 = {} m², Hs_m0 = {} m, Tz = {} s, Tm01 = {} s",
        fmt(spec.m0(), 6),
        fmt(spec.hs_m0(), 4),
        fmt(spec.tz(), 4),
        fmt(spec.tm01(), 4)
    );
    println!(
        "record: T = {} s, dt = {} s, K = {} components up to {} rad/s, var(eta) = {} m², \
         Tz from up-crossings = {} s",
        grid.duration(),
        grid.dt(),
        comps.len(),
        sea.omega_max,
        fmt(eta_stats.std * eta_stats.std, 6),
        fmt(tz_record, 3)
    );
    println!(
        "loads: mean drift {} N, current {} N, wind {} N, wave force std {} N",
        fmt(mean_drift, 1),
        fmt(current_n, 1),
        fmt(env.wind_thrust_n, 1),
        fmt(force_stats.std, 1)
    );
    for sm in &samples {
        println!(
            "  t = {} s: eta = {} m, force = {} N",
            sm["t"], sm["eta"], sm["force"]
        );
    }
    println!(
        "damping: c = {} N s/m (damping_ratio {} of the [platform]'s critical damping, without \
         the columns' added mass); effective damping ratio of the surge mode with the added mass \
         {}",
        fmt(c_linear, 1),
        fmt(platform.damping_ratio(), 4),
        fmt(
            doc["effective_damping_ratio_surge"]
                .as_f64()
                .unwrap_or(f64::NAN),
            4
        )
    );
    if let Some(rec) = &response {
        let sm = &rec.summary;
        println!(
            "response (after a {} s start-up window, from the static offset {} m):",
            fmt(sm.transient_s, 1),
            fmt(sm.static_offset_m, 4)
        );
        let mut t = TextTable::new(&["", "mean", "std", "min", "max"]);
        for (name, st) in [
            ("surge [m]", &sm.surge),
            ("set-down [m]", &sm.setdown),
            ("tension per tendon [N]", &sm.tension_per_tendon),
        ] {
            t.row(vec![
                name.to_string(),
                crate::output::format_sig(st.mean, 7),
                crate::output::format_sig(st.std, 7),
                crate::output::format_sig(st.min, 7),
                crate::output::format_sig(st.max, 7),
            ]);
        }
        print!("{}", t.render());
    }
    for w in doc["warnings"].as_array().into_iter().flatten() {
        eprintln!("warning: {}", w.as_str().unwrap_or_default());
    }
    Ok(())
}

/// What `damping_ratio` is relative to, printed with the effective damping ratio.
const DAMPING_CONVENTION: &str = "damping_ratio is the fraction of the critical damping \
    2 sqrt(k1 M) with k1 = n T0 / l0 and M = hull_mass_kg + added_mass_kg of [platform] (the \
    [hydro] columns' Morison added mass is not included); effective_damping_ratio_surge = \
    c / (2 sqrt(k1 (hull_mass_kg + the columns' added mass))) is the damping ratio of the surge \
    mode that `sea` integrates";

fn realfft_one() -> tlp_surge::sea::Complex64 {
    tlp_surge::sea::Complex64::new(1.0, 0.0)
}

/// The tension figure's offset [N] (the record's mean to 4 significant digits) and the record
/// relative to it in kN.
fn tension_offset(tension_n: &[f64]) -> (f64, Vec<f64>) {
    let mean = tension_n.iter().sum::<f64>() / tension_n.len().max(1) as f64;
    let offset = if mean.is_finite() && mean != 0.0 {
        let scale = 10f64.powi(mean.abs().log10().floor() as i32 - 3);
        (mean / scale).round() * scale
    } else {
        0.0
    };
    (
        offset,
        tension_n.iter().map(|t| (t - offset) / 1e3).collect(),
    )
}
