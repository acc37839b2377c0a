//! `tlp-surge platform`, and the physical case behind `free --case` and `forced --case`.

use super::{fmt, print_json};
use crate::args::PlatformArgs;
use crate::output::TextTable;
use anyhow::{Context, Result};
use serde_json::{json, Map, Value};
use std::path::{Path, PathBuf};
use tlp_surge::case::Case;
use tlp_surge::eom::{Duffing, DuffingParams, SurgeEquation};
use tlp_surge::error::InvalidParameter;
use tlp_surge::model::{PerUnitMass, Platform, TendonModel, Tendons, Wave};
use tlp_surge::solve::Trajectory;

/// A platform case resolved for one tendon model: the normalised Duffing equation of its cubic
/// expansion (for exact, HPM and linear) and its exact restoring force (for the integrators).
pub struct PhysicalCase {
    pub path: PathBuf,
    pub name: Option<String>,
    pub platform: Platform,
    pub model: TendonModel,
    pub tendons: Tendons,
    pub duffing: Duffing,
    /// The exact-force equation, concrete so that the integrators run monomorphised on it.
    pub eom: SurgeEquation<PerUnitMass>,
    pub amplitude: Option<f64>,
    pub duration: Option<f64>,
    pub output_dt: Option<f64>,
}

fn parse_model(s: &str) -> Result<TendonModel> {
    s.parse::<TendonModel>()
        .map_err(|e| crate::UsageError(format!("invalid tendon = {s:?}: {e}")).into())
}

/// Reads and validates a case file. Every failure is the user's input (exit status 2). The
/// message is taken whole: `ModelError::Case` both prints its inner error and exposes it as its
/// `source()`, so passing the typed error on would print the message twice in the `{:#}` chain.
fn load_case(path: &Path) -> Result<Case> {
    Case::from_path(path).map_err(|e| crate::UsageError(e.to_string()).into())
}

impl PhysicalCase {
    /// Loads `path` for tendon model `tendon` (`None`: [`TendonModel::default_for`] the case); `zeta` overrides the case's damping ratio,
    /// `amplitude` (free runs) the case's `[analysis] amplitude_m`. Free runs drop the wave.
    pub fn load(
        path: &Path,
        tendon: Option<&str>,
        zeta: Option<f64>,
        amplitude: Option<Option<f64>>,
        forced: bool,
    ) -> Result<Self> {
        let case = load_case(path)?;
        let model = match tendon {
            Some(t) => parse_model(t)?,
            None => TendonModel::default_for(case.platform()),
        };
        let (name, platform, analysis) = case.into_parts();
        let platform = if forced {
            if platform.wave().is_none() {
                return Err(crate::UsageError(format!(
                    "{}: a forced run needs a [wave] table with force_n and omega_rad_s",
                    path.display()
                ))
                .into());
            }
            platform
        } else {
            platform.with_wave(None::<Wave>)
        };
        let in_case = || path.display().to_string();
        let tendons = platform
            .tendons(model)
            .map_err(tlp_surge::Error::from)
            .with_context(in_case)?;
        let base = platform
            .duffing(model)
            .map_err(tlp_surge::Error::from)
            .with_context(in_case)?;
        let zeta = zeta.unwrap_or(base.zeta());
        let duffing = Duffing::new(DuffingParams {
            zeta,
            ..DuffingParams {
                wn: base.wn(),
                eps: base.eps(),
                zeta: base.zeta(),
                force: base.force(),
                omega: base.omega(),
            }
        })?;
        let restoring: PerUnitMass = platform
            .restoring(model)
            .map_err(tlp_surge::Error::from)
            .with_context(in_case)?;
        let eom = SurgeEquation::new(
            restoring,
            duffing.damping(),
            duffing.force(),
            duffing.omega(),
        )?;
        let amplitude = match amplitude {
            Some(Some(a)) => Some(a),
            Some(None) => Some(analysis.amplitude_m().ok_or_else(|| {
                crate::UsageError(format!(
                    "{}: a free run needs --initial-amplitude or [analysis] amplitude_m",
                    path.display()
                ))
            })?),
            None => None,
        };
        Ok(Self {
            path: path.to_path_buf(),
            name,
            platform,
            model,
            tendons,
            duffing,
            eom,
            amplitude,
            duration: analysis.duration_s(),
            output_dt: analysis.output_dt_s(),
        })
    }

    /// One line describing the case.
    pub fn describe(&self) -> String {
        let (k1, k3) = self.tendons.cubic();
        format!(
            "Platform {} ({}), tendon model `{}`: mass {} kg, k1 = {} N/m, k3 = {} N/m^3, natural period {} s.\n\
             Integrators use the model's exact restoring force; exact, HPM and linear use its cubic expansion (k1, k3).",
            self.name.as_deref().unwrap_or("(unnamed)"),
            self.path.display(),
            self.model.name(),
            fmt(self.platform.mass_kg(), 0),
            fmt(k1, 1),
            fmt(k3, 4),
            fmt(self.platform.natural_period_s(), 3)
        )
    }

    /// Tendon tension statistics of a response: the tension per tendon at each sample.
    pub fn tension_summary(&self, tr: &Trajectory) -> Value {
        let t0 = self.platform.pretension_n();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &x in &tr.x {
            let t = self.tendons.tension_per_tendon(x);
            lo = lo.min(t);
            hi = hi.max(t);
        }
        json!({"pretension_n": t0, "min_n": lo, "max_n": hi, "max_rise_n": hi - t0})
    }

    /// Tension per tendon at displacement `x` [m], in N.
    pub fn tension(&self, x: f64) -> f64 {
        self.tendons.tension_per_tendon(x)
    }

    /// The platform and model in JSON.
    pub fn summary_json(&self) -> Value {
        let (k1, k3) = self.tendons.cubic();
        let mut doc = json!({
            "case": self.path.display().to_string(),
            "tendon_model": self.model.name(), "mass": self.platform.mass_kg(),
            "k1": k1, "k3": k3, "natural_period": self.platform.natural_period_s(),
            "closed_forms_use": "cubic expansion (k1, k3)", "integrators_use": "exact restoring force",
        });
        if let Some(name) = &self.name {
            doc["name"] = json!(name);
        }
        doc
    }
}

/// Whether every number of a tendon state is finite.
fn state_finite(s: &tlp_surge::model::TendonState) -> bool {
    [
        s.offset_m,
        s.setdown_m,
        s.tension_n,
        s.force_n,
        s.stiffness_n_m,
        s.potential_j,
    ]
    .iter()
    .all(|v| v.is_finite())
}

pub fn run(mut a: PlatformArgs) -> Result<()> {
    let path = a
        .case
        .take()
        .or(a.case_positional.take())
        .ok_or_else(|| crate::UsageError("missing --case".to_string()))?;
    let explicit = a.tendon.as_deref().map(parse_model).transpose()?;
    let case = load_case(&path)?;
    let platform = case.platform();
    let headline = explicit.unwrap_or(TendonModel::default_for(platform));
    let amplitude = match a.amplitude {
        Some(v) if !(v.is_finite() && v >= 0.0) => {
            return Err(
                InvalidParameter::new("--surge-amplitude", v, "a finite number >= 0 m").into(),
            )
        }
        Some(v) => v,
        None => case.analysis().amplitude_m().unwrap_or(10.0),
    };
    let amplitude_name = if a.amplitude.is_some() {
        "--surge-amplitude"
    } else {
        "amplitude_m (case file)"
    };
    for &x in &a.offsets {
        if !x.is_finite() {
            return Err(InvalidParameter::new("offsets", x, "finite numbers [m]").into());
        }
    }
    let offsets = if a.offsets.is_empty() {
        vec![0.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0]
    } else {
        a.offsets.clone()
    };
    // The models this case supports (set-down needs the waterplane area).
    let mut models = Vec::new();
    for m in TendonModel::ALL {
        match platform.tendons(m) {
            Ok(t) => models.push((m, t)),
            Err(e) if m == headline => {
                return Err(anyhow::Error::from(tlp_surge::Error::from(e)))
                    .with_context(|| path.display().to_string())
            }
            Err(_) => {}
        }
    }
    let mass = platform.mass_kg();
    // Results that floating point cannot hold are refused, naming the input that caused them.
    for (m, t) in &models {
        let (k1, k3) = t.cubic();
        let nonlinearity = k3 / k1 * amplitude * amplitude;
        let rise = t.tension_per_tendon(amplitude) - platform.pretension_n();
        if !(nonlinearity.is_finite() && rise.is_finite() && state_finite(&t.at(amplitude))) {
            return Err(crate::UsageError(format!(
                "invalid {amplitude_name} = {} m: the `{}` model's eps A^2/wn^2 or tension at \
                 this amplitude cannot be computed in floating point; use a smaller amplitude",
                crate::numeric::show(amplitude),
                m.name()
            ))
            .into());
        }
        for &x in &offsets {
            if !state_finite(&t.at(x)) {
                return Err(crate::UsageError(format!(
                    "invalid --offsets = {} m: the `{}` model's force, tension or set-down at \
                     this offset cannot be computed in floating point; use smaller offsets",
                    crate::numeric::show(x),
                    m.name()
                ))
                .into());
            }
        }
    }
    let mut model_json = Map::new();
    for (m, t) in &models {
        let (k1, k3) = t.cubic();
        let wn = (k1 / mass).sqrt();
        let eps = k3 / mass;
        model_json.insert(
            m.name().to_string(),
            json!({
                "k1": k1, "k3": k3, "wn": wn, "natural_period": 2.0 * std::f64::consts::PI / wn,
                "eps": eps, "nonlinearity": eps * amplitude * amplitude / (wn * wn),
                "setdown_coefficient": t.setdown_coefficient(),
                "tension_rise_at_amplitude": t.tension_per_tendon(amplitude) - platform.pretension_n(),
            }),
        );
    }
    let rows: Vec<Value> = offsets
        .iter()
        .map(|&x| {
            let mut row = Map::new();
            row.insert("x".into(), json!(x));
            for (m, t) in &models {
                let s = t.at(x);
                row.insert(
                    m.name().into(),
                    json!({"force": s.force_n, "tension_per_tendon": s.tension_n, "setdown": s.setdown_m,
                           "stiffness": s.stiffness_n_m}),
                );
            }
            Value::Object(row)
        })
        .collect();
    if a.json {
        let mut doc = json!({
            "case": path.display().to_string(),
            "mass": mass, "hull_mass": platform.hull_mass_kg(), "added_mass": platform.added_mass_kg(),
            "tendons": platform.tendon_count(), "pretension": platform.pretension_n(),
            "tendon_length": platform.tendon_length_m(), "ea": platform.ea_n(),

            "amplitude": amplitude, "headline_model": headline.name(), "tendon_model": headline.name(),
            "units": {"mass": "kg", "k1": "N/m", "k3": "N/m^3", "wn": "rad/s", "natural_period": "s",
                      "eps": "1/(m^2 s^2)", "x": "m", "force": "N", "tension_per_tendon": "N", "setdown": "m"},
            "models": model_json, "offsets": rows,
        });
        if let Some(name) = case.name() {
            doc["name"] = json!(name);
        }
        if let Some(k) = platform.waterplane_stiffness_n_m() {
            doc["waterplane_stiffness"] = json!(k);
        }
        crate::numeric::no_null(&doc, &[(amplitude_name, amplitude)])?;
        return print_json(&doc);
    }
    println!(
        "{} ({})",
        case.name().unwrap_or("(unnamed platform)"),
        path.display()
    );
    println!(
        "mass used {} kg (hull {} + added {}), {} tendons, T0 = {} N, l0 = {} m, EA = {} N, waterplane stiffness {}",
        fmt(mass, 0),
        fmt(platform.hull_mass_kg(), 0),
        fmt(platform.added_mass_kg(), 0),
        platform.tendon_count(),
        fmt(platform.pretension_n(), 0),
        platform.tendon_length_m(),
        crate::output::format_sig(platform.ea_n(), 7),
        platform
            .waterplane_stiffness_n_m()
            .map_or("not given".into(), |k| format!("{} N/m", fmt(k, 0)))
    );
    println!();
    let mut t = TextTable::new(&[
        "model",
        "k1 [N/m]",
        "k3 [N/m^3]",
        "wn [rad/s]",
        "period [s]",
        "eps [1/(m^2 s^2)]",
        &format!("eps A^2/wn^2 at {} m", crate::numeric::show(amplitude)),
        &format!("tension rise at {} m [N]", crate::numeric::show(amplitude)),
    ]);
    for (m, _) in &models {
        let v = &model_json[m.name()];
        let mark = if *m == headline { " *" } else { "" };
        t.row(vec![
            format!("{}{mark}", m.name()),
            crate::output::format_sig(v["k1"].as_f64().unwrap_or(f64::NAN), 7),
            crate::output::format_sig(v["k3"].as_f64().unwrap_or(f64::NAN), 7),
            fmt(v["wn"].as_f64().unwrap_or(f64::NAN), 6),
            fmt(v["natural_period"].as_f64().unwrap_or(f64::NAN), 3),
            crate::output::format_sig(v["eps"].as_f64().unwrap_or(f64::NAN), 5),
            crate::output::format_sig(v["nonlinearity"].as_f64().unwrap_or(f64::NAN), 5),
            crate::output::format_sig(
                v["tension_rise_at_amplitude"].as_f64().unwrap_or(f64::NAN),
                7,
            ),
        ]);
    }
    print!("{}", t.render());
    println!("(* headline model; k1 is n T0 / l0 in every model)");
    println!("  paper:     the paper's cubic k1 x + k3 x^3 (eq 3e), heave fixed");
    println!("  geometric: exact force n T x / L of straight elastic tendons, heave fixed");
    println!("  setdown:   exact force with the hull sinking (set-down) against the waterplane stiffness\n");
    // One table per quantity, the models side by side, so each stays narrow.
    type Pick = fn(&tlp_surge::model::TendonState) -> String;
    let quantities: [(&str, Pick); 3] = [
        ("Horizontal restoring force F [N] (all tendons)", |s| {
            crate::output::format_sig(s.force_n, 7)
        }),
        ("Tension per tendon T [N]", |s| {
            crate::output::format_sig(s.tension_n, 7)
        }),
        ("Set-down s [m] (0 in the constant-heave models)", |s| {
            fmt(s.setdown_m, 6)
        }),
    ];
    let mut header = vec!["x [m]".to_string()];
    header.extend(models.iter().map(|(m, _)| m.name().to_string()));
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let states: Vec<Vec<_>> = offsets
        .iter()
        .map(|&x| models.iter().map(|(_, td)| td.at(x)).collect())
        .collect();
    for (title, pick) in quantities {
        let mut t = TextTable::new(&refs);
        for (&x, row_states) in offsets.iter().zip(&states) {
            let mut row = vec![fmt(x, 2)];
            row.extend(row_states.iter().map(pick));
            t.row(row);
        }
        println!("{title} against surge offset x:");
        print!("{}", t.render());
        println!();
    }
    Ok(())
}
