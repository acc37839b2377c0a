//! The extremes documents: `contour` (an IFORM or ISORM environmental contour of a
//! DNV-RP-C205 Hs-Tz model, with the surge model's design point along it) and `extremes`
//! (short-term extremes of surge and tendon tension in one sea state).

use super::DocError;
use crate::case::Case;
use crate::extremes::contour::{
    contour, fit, Contour, ContourMethod, ContourSpec, HsWeibull, JointModel, PeriodKind,
    ScatterCell, TpRelation, TzLognormal,
};
use crate::extremes::planar::{planar_extremes, PlanarExtremes};
use crate::extremes::surge::{
    along_contour, surge_extremes, AlongContour, AlongContourSpec, SurgeExtremes, SurgeExtremesSpec,
};
use crate::extremes::{check_quantile, ExtremeSettings};
use crate::fatigue::study::Scatter;
use crate::model::TendonModel;
use crate::sea::{parse_gamma, Phases, SeaCase};
use serde_json::{json, Value};

fn usage(msg: String) -> DocError {
    DocError::Usage(msg)
}

/// The sea sections of a case; every failure is the user's input.
pub fn sea_case(case: &Case, origin: &str) -> Result<SeaCase, DocError> {
    case.sea_case().map_err(|e| usage(format!("{origin}: {e}")))
}

/// The tendon model by name, or the default ([`TendonModel::default_for`]).
pub fn tendon_model(sc: &SeaCase, name: Option<&str>) -> Result<TendonModel, DocError> {
    TendonModel::resolve(name, sc.platform()).map_err(|e| {
        usage(format!(
            "invalid --tendon = {:?}: {e}",
            name.unwrap_or_default()
        ))
    })
}

/// A scatter diagram to fit the joint model to (`contour --fit`).
#[derive(Debug, Clone, PartialEq)]
pub struct FitSource {
    /// The file, as messages and the document name it.
    pub file: String,
    /// Its text: CSV hs,tp,probability (a header `hs,tz,...` makes the second column Tz).
    pub text: String,
    /// The period of the second column, "tp" or "tz" (`--fit-period`; default from the
    /// header, else tp).
    pub period: Option<String>,
}

/// The joint model of a contour.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelSource {
    /// A built-in model by name (`--model`): dnv-rp-c205:north-atlantic or vanem-2012.
    Named(String),
    /// Given parameters (`--hs-weibull ALPHA,BETA,GAMMA --tz-lognormal A0,A1,A2,B0,B1,B2`).
    Given {
        /// Hs 3-parameter Weibull: alpha [m], beta, gamma [m].
        hs_weibull: [f64; 3],
        /// Tz | Hs log-normal: a0, a1, a2, b0, b1, b2.
        tz_lognormal: [f64; 6],
    },
    /// Fitted to a scatter diagram (`--fit`).
    Fit(FitSource),
}

/// The surge model's design point along a contour (`contour --case`).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignRequest<'a> {
    /// The case (with [hydro]).
    pub case: &'a Case,
    /// Its name in messages.
    pub origin: &'a str,
    /// How many of the worst points to simulate (`--worst`, default 3).
    pub worst: usize,
    /// Seeds per simulated point (`--seeds`, default 10; 0: spectral only).
    pub seeds: usize,
    /// Probability level of the design value, in (0, 1) (`--quantile`, default 0.9).
    pub quantile: f64,
    /// Tendon model (`--tendon`; default by the case).
    pub tendon: Option<String>,
}

/// The flags of `contour`.
#[derive(Debug, Clone, PartialEq)]
pub struct ContourRequest<'a> {
    /// The joint model.
    pub model: ModelSource,
    /// Return period [years] (`--return-period`).
    pub return_period_years: f64,
    /// Sea-state duration [h] (`--state-hours`, default 3).
    pub state_hours: f64,
    /// "iform" or "isorm" (`--method`).
    pub method: String,
    /// Contour points, from 4 to 100000 (`--points`, default 72).
    pub points: usize,
    /// JONSWAP gamma of the Tp/Tz relation: a number from 1 to 20 or "dnv" (`--gamma`).
    pub gamma: String,
    /// The design point along the contour, when a case is given.
    pub design: Option<DesignRequest<'a>>,
}

/// The `contour --json` document.
pub fn contour_document(a: &ContourRequest<'_>) -> Result<Value, DocError> {
    let method: ContourMethod = a
        .method
        .parse()
        .map_err(|e: crate::extremes::ExtremesError| {
            usage(
                e.to_string()
                    .replacen("invalid method", "invalid --method", 1),
            )
        })?;
    let gamma = parse_gamma(&a.gamma)
        .map_err(|e| usage(format!("invalid --gamma = {:?}: {e}", a.gamma)))?;
    let rel = TpRelation { gamma };
    let mut warnings: Vec<String> = Vec::new();
    let mut fit_json = None;
    let model = match &a.model {
        ModelSource::Fit(src) => {
            let text = &src.text;
            let header_tz = text
                .lines()
                .map(str::trim)
                .find(|l| !l.is_empty() && !l.starts_with('#'))
                .and_then(|l| l.split(',').nth(1))
                .is_some_and(|c| c.trim().eq_ignore_ascii_case("tz"));
            let period = match src.period.as_deref().map(|s| s.trim().to_ascii_lowercase()) {
                Some(s) if s == "tz" => PeriodKind::Tz,
                Some(s) if s == "tp" => PeriodKind::Tp,
                Some(s) => {
                    return Err(usage(format!(
                        "invalid --fit-period = {s:?}: expected tp or tz"
                    )))
                }
                None if header_tz => PeriodKind::Tz,
                None => PeriodKind::Tp,
            };
            let scatter = Scatter::parse(text, false)
                .map_err(|e| usage(format!("--fit {}: {e}", src.file)))?;
            let cells: Vec<ScatterCell> = scatter
                .states()
                .iter()
                .map(|s| ScatterCell {
                    hs: s.hs,
                    period: s.tp,
                    weight: s.probability,
                })
                .collect();
            let r = fit(&cells, period, &rel)
                .map_err(|e| DocError::from_error(&format!("--fit {}", src.file), e))?;
            warnings.push(
                "fit: grouped maximum likelihood with the Tz distribution taken at each Hs class \
                 mid; weights are the scatter's probabilities, so the log-likelihood is per sea \
                 state"
                    .to_string(),
            );
            fit_json = Some(json!({
                "file": src.file,
                "period": if period == PeriodKind::Tz { "tz" } else { "tp" },
                "log_likelihood": r.log_likelihood,
                "hs_log_likelihood": r.hs_log_likelihood,
                "tz_log_likelihood": r.tz_log_likelihood,
                "hs_classes": r.hs_classes,
                "period_classes": r.period_classes,
            }));
            r.model
        }
        ModelSource::Given {
            hs_weibull: h,
            tz_lognormal: t,
        } => JointModel::new(
            "given",
            HsWeibull {
                alpha: h[0],
                beta: h[1],
                gamma: h[2],
            },
            TzLognormal {
                a0: t[0],
                a1: t[1],
                a2: t[2],
                b0: t[3],
                b1: t[4],
                b2: t[5],
            },
        )
        .map_err(|e| DocError::from_error("--hs-weibull / --tz-lognormal", e))?,
        ModelSource::Named(name) => {
            let m = JointModel::by_name(name).map_err(|e| {
                usage(
                    e.to_string()
                        .replacen("invalid model", "invalid --model", 1),
                )
            })?;
            if m.name == "dnv-rp-c205:north-atlantic" {
                warnings.push(
                    "dnv-rp-c205:north-atlantic: DNV-RP-C205 Table 3-4 as the project's brief \
                     gives it; not checked against an independent copy of the table"
                        .to_string(),
                );
            }
            m
        }
    };
    let spec = ContourSpec {
        return_period_years: a.return_period_years,
        state_hours: a.state_hours,
        method,
        points: a.points,
    };
    if let Some(d) = &a.design {
        if !(d.quantile > 0.0 && d.quantile < 1.0) {
            return Err(usage(format!(
                "invalid --quantile = {}: must be a probability strictly between 0 and 1",
                d.quantile
            )));
        }
    }
    let c = contour(&model, &spec, &rel).map_err(|e| DocError::from_error("", e))?;
    let design = match &a.design {
        Some(d) => Some(design(a.state_hours, d, &c)?),
        None => None,
    };
    let mut mj = json!({
        "name": model.name,
        "hs_weibull": {"alpha": model.hs.alpha, "beta": model.hs.beta, "gamma": model.hs.gamma},
        "tz_lognormal": {
            "a0": model.tz.a0, "a1": model.tz.a1, "a2": model.tz.a2,
            "b0": model.tz.b0, "b1": model.tz.b1, "b2": model.tz.b2,
        },
    });
    if let Some(f) = fit_json {
        mj["log_likelihood"] = f["log_likelihood"].clone();
        mj["fit"] = f;
    }
    let relation = format!(
        "Tp solves Tz = 2 pi sqrt(m0/m2) of the JONSWAP spectrum (sea::spectrum) with gamma = {}",
        a.gamma
    );
    let mut doc = json!({
        "method": method.name(),
        "return_period_years": c.return_period_years,
        "state_hours": c.state_hours,
        "alpha": c.alpha,
        "beta": c.beta,
        "hs_max": c.hs_max,
        "tz_at_hs_max": c.tz_at_hs_max,
        "tp_at_hs_max": c.tp_at_hs_max,
        "points": c.points.iter().map(|p| json!({"hs": p.hs, "tz": p.tz, "tp": p.tp, "angle_rad": p.angle})).collect::<Vec<_>>(),
        "model": mj,
        "tp_relation": relation,
        "warnings": warnings,
    });
    if let Some((d, tendon)) = &design {
        doc["design"] = serde_json::to_value(d)
            .map_err(|e| DocError::Failure(format!("internal: design: {e}")))?;
        doc["design"]["tendon_model"] = json!(tendon.name());
        if let Some(path) = super::find_null(&doc) {
            return Err(DocError::Failure(format!(
                "internal: a non-finite value at {path}"
            )));
        }
    }
    Ok(doc)
}

fn design(
    state_hours: f64,
    d: &DesignRequest<'_>,
    c: &Contour,
) -> Result<(AlongContour, TendonModel), DocError> {
    let sc = sea_case(d.case, d.origin)?;
    let tendon = tendon_model(&sc, d.tendon.as_deref())?;
    let pts: Vec<(f64, f64, f64)> = c.points.iter().map(|p| (p.hs, p.tz, p.tp)).collect();
    let spec = AlongContourSpec {
        settings: ExtremeSettings {
            duration_s: state_hours * 3600.0,
            quantile: d.quantile,
            ..Default::default()
        },
        worst: d.worst,
        seeds: d.seeds,
        first_seed: 1,
    };
    along_contour(&sc, tendon, &pts, &spec)
        .map(|r| (r, tendon))
        .map_err(|e| DocError::from_error(d.origin, e))
}

/// The flags of `extremes`.
#[derive(Debug, Clone, PartialEq)]
pub struct ExtremesRequest {
    /// Hs [m] (`--hs`, default the case's).
    pub hs: Option<f64>,
    /// Tp [s] (`--tp`, default the case's).
    pub tp: Option<f64>,
    /// Sea-state duration [s] (`--duration`, default 10800).
    pub duration: f64,
    /// Seeds to simulate, at most 100000 (`--seeds`, default 10; 0: spectral only).
    pub seeds: usize,
    /// First phase seed (`--phase-seed`, default 1).
    pub seed: u64,
    /// Response model (`--model`): surge, or planar (a planar case's surge, pitch and every
    /// tendon group).
    pub model: String,
    /// Probability level of the reported quantiles, in (0, 1) (`--quantile`, default 0.9).
    pub quantile: f64,
    /// Tendon model (`--tendon`; default by the case).
    pub tendon: Option<String>,
    /// Output step of the records [s] (`--dt`, default the case's, else 0.1).
    pub dt: Option<f64>,
}

impl Default for ExtremesRequest {
    fn default() -> Self {
        Self {
            hs: None,
            tp: None,
            duration: 10800.0,
            seeds: 10,
            seed: 1,
            model: "surge".into(),
            quantile: 0.9,
            tendon: None,
            dt: None,
        }
    }
}

impl ExtremesRequest {
    /// The checks made before the case is read: the quantile, the model and the seeds.
    pub fn validate(&self) -> Result<(), DocError> {
        if check_quantile("quantile", self.quantile).is_err() {
            return Err(usage(format!(
                "invalid --quantile = {}: must be a probability strictly between 0 and 1",
                self.quantile
            )));
        }
        match self.model.trim().to_ascii_lowercase().as_str() {
            "surge" => {}
            "planar" => {}
            m => {
                return Err(usage(format!(
                    "invalid --model = {m:?}: expected surge or planar"
                )))
            }
        }
        if self.seeds > 100_000 {
            return Err(usage(format!(
                "invalid --seeds = {}: at most 100000",
                self.seeds
            )));
        }
        for (flag, v, unit) in [
            ("--hs", self.hs, "m"),
            ("--tp", self.tp, "s"),
            ("--duration", Some(self.duration), "s"),
            ("--dt", self.dt, "s"),
        ] {
            if let Some(x) = v {
                if !(x.is_finite() && x > 0.0) {
                    return Err(usage(format!(
                        "invalid {flag} = {x}: must be a finite number > 0 {unit}"
                    )));
                }
            }
        }
        Ok(())
    }
}

/// The `extremes --json` document of the case `case` (named `origin`).
pub fn extremes_document(
    case: &Case,
    origin: &str,
    a: &ExtremesRequest,
) -> Result<Value, DocError> {
    extremes_report(case, origin, a).map(|(doc, _)| doc)
}

/// The library's result an `extremes` document was built from.
#[derive(Debug, Clone, PartialEq)]
pub enum ExtremesResult {
    /// The surge model's.
    Surge(SurgeExtremes),
    /// The planar model's.
    Planar(PlanarExtremes),
}

impl ExtremesResult {
    /// The responses' extremes.
    pub fn responses(&self) -> &[crate::extremes::ResponseExtremes] {
        match self {
            ExtremesResult::Surge(r) => &r.responses,
            ExtremesResult::Planar(r) => &r.responses,
        }
    }
}

/// The `extremes --json` document and the library's result it was built from.
pub fn extremes_report(
    case: &Case,
    origin: &str,
    a: &ExtremesRequest,
) -> Result<(Value, ExtremesResult), DocError> {
    a.validate()?;
    let planar = a.model.trim().eq_ignore_ascii_case("planar");
    if planar && case.planar().is_none() {
        return Err(usage(format!(
            "--model planar: {origin} is not a planar case: give [body], [[tendon]] and \
             [[hydro.members]] (see cases/mit-nrel-5mw-tlp-planar.toml)"
        )));
    }
    let sc = sea_case(case, origin)?;
    let platform = sc.platform().clone();
    let tendon = tendon_model(&sc, a.tendon.as_deref())?;
    let mut sim = sc
        .simulator(tendon, |s| {
            if let Some(v) = a.hs {
                s.hs_m = Some(v);
            }
            if let Some(v) = a.tp {
                s.tp_s = Some(v);
            }
            if let Some(v) = a.dt {
                s.dt_s = v;
            }
            s.duration_s = a.duration;
            s.phases = Phases::Seed(a.seed);
        })
        .map_err(|e| DocError::from_error(origin, e))?;
    let settings = ExtremeSettings {
        duration_s: a.duration,
        quantile: a.quantile,
        ..Default::default()
    };
    // The model's own keys (`planar` or `linear`) beside the shared ones.
    let (result, own_key, own_value) = match case.planar().filter(|_| planar) {
        Some(model) => {
            let r = planar_extremes(
                model,
                &sim,
                sc.settings().transient,
                &settings,
                a.seeds,
                a.seed,
            )
            .map_err(|e| DocError::from_error(origin, e))?;
            let [x, z, th] = r.equilibrium;
            let own = json!({
                "equilibrium": {"surge_m": x, "heave_m": z, "pitch_rad": th},
                "mean_drift_n": r.mean_drift_n,
                "drag_linearisation_iterations": r.drag_iterations,
            });
            (ExtremesResult::Planar(r), "planar", own)
        }
        None => {
            let spec = SurgeExtremesSpec {
                settings,
                seeds: a.seeds,
                first_seed: a.seed,
            };
            let r = surge_extremes(&platform, &mut sim, &spec)
                .map_err(|e| DocError::from_error("", e))?;
            let own = json!(r.linear);
            (ExtremesResult::Surge(r), "linear", own)
        }
    };
    let (seeds, slack, mut warnings) = match &result {
        ExtremesResult::Surge(r) => (&r.seeds, json!(r.slack_probability), r.warnings.clone()),
        ExtremesResult::Planar(r) => (&r.seeds, json!(r.slack_probability), r.warnings.clone()),
    };
    if a.seeds < 3 {
        warnings.push(format!(
            "{} seed(s): no Gumbel fit (at least 3 are needed); `simulated` gives the seed extremes only",
            a.seeds
        ));
    }
    let spec_sea = &sim.sea().spectrum;
    let mut doc = json!({
        "case": origin,
        "model": if own_key == "planar" { "planar" } else { "surge" },
        "tendon": tendon.name(),
        "tendon_model": tendon.name(),
        "hs": spec_sea.hs(),
        "tp": spec_sea.tp(),
        "gamma": spec_sea.gamma(),
        "duration": a.duration,
        "dt": sim.sea().grid.dt(),
        "quantile": a.quantile,
        "seeds": seeds,
        "responses": result.responses(),
        "slack_probability": slack,
        "warnings": warnings,
    });
    doc[own_key] = own_value;
    if let Some(path) = super::find_null(&doc) {
        return Err(DocError::Failure(format!(
            "internal: a non-finite value at {path}"
        )));
    }
    Ok((doc, result))
}
