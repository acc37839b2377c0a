//! The design assessment (`tlp-surge assess`): natural periods, the environmental contour, the
//! response extremes along it, the fatigue life per tendon and the design checks of a case.
//!
//! # What is computed
//!
//! 1. The model: the planar (surge-heave-pitch) model when the case has one, else the surge
//!    model (every tendon carries the same tension, group `all`).
//! 2. Natural periods: the planar modes at the equilibrium under the case's mean loads, or the
//!    surge model's 2π/ω_n.
//! 3. The contour of the joint Hs-Tz model (a `contour` document: IFORM by default).
//! 4. Along the contour, the **spectral** most probable maximum (MPM) in one sea state of each
//!    response: surge offset, each tendon group's largest and smallest tension
//!    ([`crate::extremes`]: linearised frequency domain, Gaussian, Rayleigh maxima).
//! 5. The worst points (largest tension, smallest tension, largest offset; distinct points
//!    only) are simulated with `seeds` records of the sea state; with at least 3 seeds the
//!    **design value** is the Gumbel most probable extreme of the seed extremes (it carries the
//!    nonlinearity the spectral estimate cannot: drag, slack, set-down), else the spectral MPM.
//!    The basis is stated with every check.
//! 6. Fatigue: the fatigue study of the case ([`crate::fatigue::study`], planar:
//!    [`crate::fatigue::planar_study`]) in the case's `[sea]` state or a scatter diagram.
//! 7. Checks ([`ChecksSpec`], the case's `[checks]` section): minimum tension above a margin
//!    (no slack), maximum tension within capacity / safety factor, maximum offset within a
//!    share of the water depth, fatigue life at least DFF × design life.
//!
//! # Simplifications (also in the output's `warnings`)
//!
//! Short-term extremes in the contour's sea states only (the contour method's premise: the
//! response's extreme in the N-year sea state stands for the N-year response; no inflation of
//! the contour for response variability); unidirectional waves, wind and current along x; the
//! planar model's own simplifications (strip theory without radiation damping unless
//! `[hydro] additional_linear_damping` gives it).

use crate::case::Case;
use crate::extremes::planar::planar_extremes;
use crate::extremes::surge::{surge_extremes, SurgeExtremesSpec};
use crate::extremes::{ExtremeSettings, ResponseExtremes};
use crate::fatigue::study::{aggregate, Scatter, Shard, Study, StudySettings};
use crate::model::TendonModel;
use crate::sea::{Phases, SeaCase};
use serde::{Deserialize, Serialize};

/// Default yield strength of the tendon steel [Pa]: API 5L X65 (448 MPa), a common tendon
/// pipe grade (a CHOICE: give `yield_strength_pa` or `capacity_n` for the real pipe).
pub const DEFAULT_YIELD_STRENGTH_PA: f64 = 448e6;
/// Default safety factor on the tendon capacity: 1/0.6, a working-stress allowable of 0.6 Fy
/// (a CHOICE: the factors of API RP 2T / DNV-OS-C105 depend on the condition).
pub const DEFAULT_TENSION_SAFETY_FACTOR: f64 = 1.0 / 0.6;
/// Default largest offset as a share of the water depth [%] (a CHOICE; TLP designs commonly
/// limit the offset to 5-10 % of the depth).
pub const DEFAULT_MAX_OFFSET_PERCENT_DEPTH: f64 = 8.0;

/// The `[checks]` case section (every key optional).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChecksSpec {
    /// The smallest tendon tension allowed [N] (default 0: no slack).
    pub min_tension_n: Option<f64>,
    /// Tension capacity of one line [N] (a minimum breaking load or the yield load) [default:
    /// `yield_strength_pa` × the steel area].
    pub capacity_n: Option<f64>,
    /// Yield strength of the steel [Pa] (default [`DEFAULT_YIELD_STRENGTH_PA`]).
    pub yield_strength_pa: Option<f64>,
    /// Safety factor on the capacity, >= 1 (default [`DEFAULT_TENSION_SAFETY_FACTOR`]).
    pub tension_safety_factor: Option<f64>,
    /// Largest offset allowed [% of the water depth] (default
    /// [`DEFAULT_MAX_OFFSET_PERCENT_DEPTH`]).
    pub max_offset_percent_depth: Option<f64>,
}

/// A refused input of the assessment (the CLI's exit 2) or a failed computation (exit 1).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AssessError {
    /// Bad input, with the key or flag named.
    #[error("{0}")]
    Usage(String),
    /// A computation that failed on valid input.
    #[error("{0}")]
    Failure(String),
}

impl ChecksSpec {
    /// The case's `[checks]` section, validated.
    ///
    /// # Errors
    /// [`AssessError::Usage`] naming an unknown key or a value out of range.
    pub fn from_case(case: &Case) -> Result<ChecksSpec, AssessError> {
        let spec: ChecksSpec = match case.checks_section() {
            Some(t) => toml::Value::Table(t.clone())
                .try_into()
                .map_err(|e: toml::de::Error| {
                    AssessError::Usage(format!("[checks]: {}", e.message()))
                })?,
            None => ChecksSpec::default(),
        };
        let bad = |key: &str, v: f64, range: &str| {
            AssessError::Usage(format!(
                "[checks] {key} = {}: must be {range}",
                crate::validate::display_value(v)
            ))
        };
        if let Some(v) = spec.min_tension_n {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad("min_tension_n", v, "a finite tension >= 0 N"));
            }
        }
        for (key, v) in [
            ("capacity_n", spec.capacity_n),
            ("yield_strength_pa", spec.yield_strength_pa),
            ("max_offset_percent_depth", spec.max_offset_percent_depth),
        ] {
            if let Some(v) = v {
                if !(v.is_finite() && v > 0.0) {
                    return Err(bad(key, v, "a finite number > 0"));
                }
            }
        }
        if let Some(v) = spec.tension_safety_factor {
            if !(v.is_finite() && v >= 1.0) {
                return Err(bad("tension_safety_factor", v, "a finite number >= 1"));
            }
        }
        Ok(spec)
    }
}

/// The settings of an assessment besides its case and contour.
#[derive(Debug, Clone, PartialEq)]
pub struct AssessSpec {
    /// Contour points (hs [m], tz [s], tp [s]).
    pub contour_points: Vec<(f64, f64, f64)>,
    /// Sea-state duration of the contour [h].
    pub state_hours: f64,
    /// Records simulated on each worst point (0: spectral only; design values need >= 3 for a
    /// Gumbel fit).
    pub seeds: usize,
    /// First phase seed of those records.
    pub first_seed: u64,
    /// Fatigue: records per sea state.
    pub fatigue_seeds: usize,
    /// Fatigue: record length [s].
    pub fatigue_duration_s: f64,
    /// Fatigue: a scatter diagram (default the case's `[sea]` state).
    pub fatigue_scatter: Option<Scatter>,
}

/// One response's value at one contour point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointResponse {
    /// Hs [m].
    pub hs: f64,
    /// Tz [s].
    pub tz: f64,
    /// Tp [s].
    pub tp: f64,
    /// Spectral MPM of the surge offset [m].
    pub surge_mpm_m: f64,
    /// Spectral MPM of each group's largest tension [N].
    pub tension_max_mpm_n: Vec<f64>,
    /// Spectral MPM of each group's smallest tension [N].
    pub tension_min_mpm_n: Vec<f64>,
}

/// A design value: the extreme a check uses.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignValue {
    /// The response ("surge", "tendon:NAME:max", ...).
    pub response: String,
    /// The value [unit].
    pub value: f64,
    /// Its unit.
    pub unit: String,
    /// Where: the contour point (Hs [m], Tp [s]).
    pub hs: f64,
    /// Tp [s].
    pub tp: f64,
    /// How it was found.
    pub basis: String,
}

/// One design check.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// The check.
    pub name: String,
    /// The value found.
    pub value: f64,
    /// The limit.
    pub limit: f64,
    /// Unit of both.
    pub unit: String,
    /// Whether the value is within the limit.
    pub pass: bool,
    /// Where it was found (sea state, tendon) and on what basis.
    #[serde(rename = "where")]
    pub location: String,
}

/// One tendon group's fatigue result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TendonLife {
    /// Group name ("all" for the surge model).
    pub name: String,
    /// Annual damage.
    pub annual_damage: f64,
    /// Life [years] (infinite without damage; the JSON leaves it out then and says
    /// `life_unbounded`).
    pub life_years: f64,
}

/// A natural mode's period.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NaturalPeriod {
    /// The dominant DOF.
    pub name: String,
    /// Period [s].
    pub period_s: f64,
}

/// The assessment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Assessment {
    /// "planar" or "surge".
    pub model: String,
    /// The surge model's tendon model ([`TendonModel::default_for`] the case); `None` for the
    /// planar model, whose tendons are elastic lines of their own.
    pub tendon_model: Option<TendonModel>,
    /// Natural periods, longest first.
    pub natural_periods: Vec<NaturalPeriod>,
    /// Tendon groups (name, lines, steel area per line [m²], capacity per line [N]).
    pub tendons: Vec<(String, u32, f64, f64)>,
    /// The spectral responses at every contour point.
    pub along_contour: Vec<PointResponse>,
    /// The design point: where the largest tendon tension is found.
    pub design_point: (f64, f64, f64),
    /// The extremes on each simulated worst point: (hs, tp, responses).
    pub worst_points: Vec<(f64, f64, Vec<ResponseExtremes>)>,
    /// The design values.
    pub design_values: Vec<DesignValue>,
    /// Fatigue per group.
    pub fatigue: Vec<TendonLife>,
    /// Where the fatigue was computed.
    pub fatigue_basis: String,
    /// The checks, in the order: slack, tension, offset, fatigue.
    pub checks: Vec<Check>,
    /// The simplifications the numbers rest on.
    pub warnings: Vec<String>,
}

fn usage(m: String) -> AssessError {
    AssessError::Usage(m)
}

/// The responses of one sea state by the case's model.
fn responses(
    case: &Case,
    sc: &SeaCase,
    tendon: TendonModel,
    (hs, tp): (f64, f64),
    duration_s: f64,
    seeds: usize,
    first_seed: u64,
) -> Result<Vec<ResponseExtremes>, AssessError> {
    let mut sim = sc
        .simulator(tendon, |s| {
            s.hs_m = Some(hs);
            s.tp_s = Some(tp);
            s.duration_s = duration_s;
            s.phases = Phases::Seed(first_seed);
        })
        .map_err(|e| usage(format!("sea state Hs = {hs} m, Tp = {tp} s: {e}")))?;
    let settings = ExtremeSettings {
        duration_s,
        ..Default::default()
    };
    // A contour point the spectral or simulated estimate refuses (a sea state outside the
    // models' range, e.g. Tp below a second on a contour of an absurd return period) is the
    // input's fault; a failed computation is not.
    let fail = |e: crate::extremes::ExtremesError| {
        let m = format!("sea state Hs = {hs} m, Tp = {tp} s: {e}");
        if e.is_usage() {
            AssessError::Usage(m)
        } else {
            AssessError::Failure(m)
        }
    };
    match case.planar() {
        Some(p) => Ok(planar_extremes(
            p,
            &sim,
            sc.settings().transient,
            &settings,
            seeds,
            first_seed,
        )
        .map_err(fail)?
        .responses),
        None => Ok(surge_extremes(
            sc.platform(),
            &mut sim,
            &SurgeExtremesSpec {
                settings,
                seeds,
                first_seed,
            },
        )
        .map_err(fail)?
        .responses),
    }
}

fn find<'a>(r: &'a [ResponseExtremes], name: &str) -> Result<&'a ResponseExtremes, AssessError> {
    r.iter()
        .find(|x| x.name == name)
        .ok_or_else(|| AssessError::Failure(format!("internal: no response {name}")))
}

fn spectral_mpm(r: &[ResponseExtremes], name: &str) -> Result<f64, AssessError> {
    find(r, name)?
        .spectral
        .as_ref()
        .map(|s| s.most_probable)
        .ok_or_else(|| AssessError::Failure(format!("internal: no spectral estimate of {name}")))
}

/// The design value of a response from a simulated point's extremes: the Gumbel MPM with a
/// fit (>= 3 distinct seed extremes), else the spectral MPM; and its basis.
fn design_value(r: &[ResponseExtremes], name: &str) -> Result<(f64, String), AssessError> {
    let x = find(r, name)?;
    if let Some(s) = &x.simulated {
        if s.gumbel.is_some() {
            return Ok((
                s.most_probable,
                format!(
                    "simulated: Gumbel most probable extreme of {} seed extremes",
                    s.seed_extremes.len()
                ),
            ));
        }
        // every seed's extreme equal (e.g. the minimum clamped at 0 by slack): that value
        if s.seed_extremes.len() >= 3 {
            return Ok((
                s.most_probable,
                format!(
                    "simulated: every one of {} seeds reached this value",
                    s.seed_extremes.len()
                ),
            ));
        }
    }
    Ok((
        spectral_mpm(r, name)?,
        "spectral most probable maximum (Gaussian, Rayleigh)".into(),
    ))
}

/// Runs the assessment of `case` (named `origin`) on its contour; `progress` gets a short
/// message before each stage.
///
/// # Errors
/// [`AssessError::Usage`] for a refused case section, sea state or setting;
/// [`AssessError::Failure`] when a computation fails.
pub fn assess(
    case: &Case,
    origin: &str,
    spec: &AssessSpec,
    progress: &dyn Fn(&str),
) -> Result<Assessment, AssessError> {
    let checks = ChecksSpec::from_case(case)?;
    if spec.contour_points.is_empty() {
        return Err(usage("the contour has no points".into()));
    }
    let sc = case
        .sea_case()
        .map_err(|e| usage(format!("{origin}: {e}")))?;
    let tendon = TendonModel::default_for(sc.platform());
    let duration = spec.state_hours * 3600.0;
    let planar = case.planar();
    let model = if planar.is_some() { "planar" } else { "surge" };
    progress("natural periods");
    let natural_periods = match planar {
        Some(p) => {
            let lin = p.linearise(
                p.equilibrium(0.0)
                    .map_err(|e| AssessError::Failure(format!("{origin}: {e}")))?,
            );
            crate::planar::modes::modes(
                &crate::planar::linalg::add(&lin.mass, &lin.added_mass),
                &lin.stiffness,
                p.lever_m(),
            )
            .map_err(|e| AssessError::Failure(format!("{origin}: {e}")))?
            .into_iter()
            .map(|m| NaturalPeriod {
                name: m.name,
                period_s: m.period_s,
            })
            .collect()
        }
        None => vec![NaturalPeriod {
            name: "surge".into(),
            period_s: sc.platform().natural_period_s(),
        }],
    };
    // fatigue first: its study also gives the surge model's steel area
    progress("fatigue");
    let study = Study::new(
        case.study_input(),
        StudySettings {
            origin: origin.to_string(),
            tendon,
            hs: None,
            tp: None,
            scatter: spec.fatigue_scatter.clone(),
            seeds: spec.fatigue_seeds,
            duration_s: Some(spec.fatigue_duration_s),
            sn_curve: None,
            dff: None,
            study_seed: 1,
        },
    )
    .map_err(|e| usage(format!("fatigue: {e}")))?;
    let states = &study.config.sea_states;
    let fatigue_basis = if spec.fatigue_scatter.is_some() {
        format!(
            "{} sea states of the scatter diagram, {} seeds of {} s each",
            states.len(),
            spec.fatigue_seeds,
            spec.fatigue_duration_s
        )
    } else {
        format!(
            "the case's [sea] state Hs = {} m, Tp = {} s, {} seeds of {} s",
            states[0].hs, states[0].tp, spec.fatigue_seeds, spec.fatigue_duration_s
        )
    };
    let (fatigue, groups): (Vec<TendonLife>, Vec<(String, u32, f64)>) = match planar {
        Some(p) => {
            let r = crate::fatigue::planar_study::run_planar(&study, p, &|| {})
                .map_err(|e| AssessError::Failure(format!("fatigue: {e}")))?;
            (
                r.tendons
                    .iter()
                    .map(|t| TendonLife {
                        name: t.name.clone(),
                        annual_damage: t.result.check.annual_damage,
                        life_years: t.result.check.life_years,
                    })
                    .collect(),
                p.tendons()
                    .iter()
                    .map(|t| (t.name.clone(), t.count, t.steel_area_m2))
                    .collect(),
            )
        }
        None => {
            let tasks = study
                .run(Shard::WHOLE, &|| {})
                .map_err(|e| AssessError::Failure(format!("fatigue: {e}")))?;
            let r = aggregate(&study.config, &tasks)
                .map_err(|e| AssessError::Failure(format!("fatigue: {e}")))?;
            (
                vec![TendonLife {
                    name: "all".into(),
                    annual_damage: r.check.annual_damage,
                    life_years: r.check.life_years,
                }],
                vec![(
                    "all".into(),
                    sc.platform().tendon_count(),
                    study.stress.area_m2,
                )],
            )
        }
    };
    let yield_pa = checks
        .yield_strength_pa
        .unwrap_or(DEFAULT_YIELD_STRENGTH_PA);
    let tendons: Vec<(String, u32, f64, f64)> = groups
        .iter()
        .map(|(n, c, a)| (n.clone(), *c, *a, checks.capacity_n.unwrap_or(yield_pa * a)))
        .collect();
    // along the contour: spectral estimates
    progress("contour");
    let mut along = Vec::with_capacity(spec.contour_points.len());
    for &(hs, tz, tp) in &spec.contour_points {
        let r = responses(case, &sc, tendon, (hs, tp), duration, 0, 1)?;
        let mut tmax = Vec::with_capacity(groups.len());
        let mut tmin = Vec::with_capacity(groups.len());
        for (name, _, _) in &groups {
            tmax.push(spectral_mpm(&r, &format!("tendon:{name}:max"))?);
            tmin.push(spectral_mpm(&r, &format!("tendon:{name}:min"))?);
        }
        along.push(PointResponse {
            hs,
            tz,
            tp,
            surge_mpm_m: spectral_mpm(&r, "surge")?,
            tension_max_mpm_n: tmax,
            tension_min_mpm_n: tmin,
        });
    }
    let argbest = |key: &dyn Fn(&PointResponse) -> f64| {
        let mut best = 0;
        for (i, p) in along.iter().enumerate() {
            if key(p) > key(&along[best]) {
                best = i;
            }
        }
        best
    };
    let max_of = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min_of = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let i_tmax = argbest(&|p| max_of(&p.tension_max_mpm_n));
    let i_tmin = argbest(&|p| -min_of(&p.tension_min_mpm_n));
    let i_surge = argbest(&|p| p.surge_mpm_m);
    let mut worst_idx = vec![i_tmax];
    for i in [i_tmin, i_surge] {
        if !worst_idx.contains(&i) {
            worst_idx.push(i);
        }
    }
    progress("worst points");
    let mut worst_points = Vec::with_capacity(worst_idx.len());
    for &i in &worst_idx {
        let p = &along[i];
        let r = responses(
            case,
            &sc,
            tendon,
            (p.hs, p.tp),
            duration,
            spec.seeds,
            spec.first_seed,
        )?;
        worst_points.push((p.hs, p.tp, r));
    }
    let at = |i: usize| {
        let k = worst_idx.iter().position(|&j| j == i).expect("simulated");
        &worst_points[k]
    };
    let mut design_values = Vec::new();
    let mut value_of = |i: usize, name: String, unit: &str| -> Result<DesignValue, AssessError> {
        let (hs, tp, r) = at(i);
        let (value, basis) = design_value(r, &name)?;
        let d = DesignValue {
            response: name,
            value,
            unit: unit.into(),
            hs: *hs,
            tp: *tp,
            basis,
        };
        design_values.push(d.clone());
        Ok(d)
    };
    // the governing group at each worst point (by the spectral MPM there)
    let g_max = {
        let v = &along[i_tmax].tension_max_mpm_n;
        (0..v.len()).fold(0, |b, g| if v[g] > v[b] { g } else { b })
    };
    let g_min = {
        let v = &along[i_tmin].tension_min_mpm_n;
        (0..v.len()).fold(0, |b, g| if v[g] < v[b] { g } else { b })
    };
    let d_min = value_of(i_tmin, format!("tendon:{}:min", groups[g_min].0), "N")?;
    let d_max = value_of(i_tmax, format!("tendon:{}:max", groups[g_max].0), "N")?;
    let d_surge = value_of(i_surge, "surge".into(), "m")?;
    let depth = sc.environment().hydro.airy().depth();
    let where_ = |d: &DesignValue, tendon: Option<&str>| {
        format!(
            "Hs = {} m, Tp = {} s{}; {}",
            crate::validate::display_rounded(d.hs, 4),
            crate::validate::display_rounded(d.tp, 4),
            tendon.map_or(String::new(), |t| format!(", tendon {t}")),
            d.basis
        )
    };
    let sf = checks
        .tension_safety_factor
        .unwrap_or(DEFAULT_TENSION_SAFETY_FACTOR);
    let min_t = checks.min_tension_n.unwrap_or(0.0);
    let offset_limit = checks
        .max_offset_percent_depth
        .unwrap_or(DEFAULT_MAX_OFFSET_PERCENT_DEPTH);
    let capacity = tendons[g_max].3;
    // The fatigue check in its damage form, DFF x design life x annual damage <= 1 (the same
    // as life >= DFF x design life, and finite when there is no damage at all).
    let worst_g = (0..fatigue.len()).fold(0, |b, g| {
        if fatigue[g].annual_damage > fatigue[b].annual_damage {
            g
        } else {
            b
        }
    });
    let required_life = study.stress.dff * study.stress.design_life_years;
    let design_damage = required_life * fatigue[worst_g].annual_damage;
    let checks_out = vec![
        Check {
            name: "no slack: minimum tendon tension".into(),
            value: d_min.value,
            limit: min_t,
            unit: "N".into(),
            pass: d_min.value > min_t,
            location: where_(&d_min, Some(&groups[g_min].0)),
        },
        Check {
            name: "maximum tendon tension within capacity / safety factor".into(),
            value: d_max.value,
            limit: capacity / sf,
            unit: "N".into(),
            pass: d_max.value <= capacity / sf,
            location: where_(&d_max, Some(&groups[g_max].0)),
        },
        Check {
            name: "maximum offset as a share of the water depth".into(),
            value: 100.0 * d_surge.value.abs() / depth,
            limit: offset_limit,
            unit: "%".into(),
            pass: 100.0 * d_surge.value.abs() / depth <= offset_limit,
            location: where_(&d_surge, None),
        },
        Check {
            name:
                "fatigue: DFF x design life x annual damage at most 1 (life >= DFF x design life)"
                    .into(),
            value: design_damage,
            limit: 1.0,
            unit: "-".into(),
            pass: design_damage <= 1.0,
            location: format!(
                "tendon {}, life {} years against DFF {} x {} years; {}",
                fatigue[worst_g].name,
                if fatigue[worst_g].life_years.is_finite() {
                    crate::validate::display_rounded(fatigue[worst_g].life_years, 4)
                } else {
                    "unbounded".to_string()
                },
                study.stress.dff,
                study.stress.design_life_years,
                fatigue_basis
            ),
        },
    ];
    let mut warnings = vec![
        format!(
            "{model} model{}",
            if planar.is_some() {
                ": strip theory without radiation damping unless [hydro] \
                 additional_linear_damping gives it; tension near the pitch and heave \
                 resonances is then overestimated"
            } else {
                ": one degree of freedom, every tendon carries the same quasi-static tension"
            }
        ),
        "design values: short-term extremes in the contour's sea states (the environmental \
         contour method), unidirectional waves, wind and current along x"
            .to_string(),
    ];
    if spec.seeds < 3 {
        warnings.push(format!(
            "{} seed(s) on the worst points: design values are the spectral (Gaussian) \
             estimates; give at least 3 for a Gumbel fit of simulated extremes",
            spec.seeds
        ));
    }
    if checks.capacity_n.is_none() {
        warnings.push(format!(
            "tendon capacity = yield strength {} MPa x steel area (no capacity_n in [checks])",
            yield_pa / 1e6
        ));
    }
    Ok(Assessment {
        model: model.into(),
        tendon_model: planar.is_none().then_some(tendon),
        natural_periods,
        tendons,
        design_point: (along[i_tmax].hs, along[i_tmax].tz, along[i_tmax].tp),
        along_contour: along,
        worst_points,
        design_values,
        fatigue,
        fatigue_basis,
        checks: checks_out,
        warnings,
    })
}

/// The flags of `assess` (the Python keywords): the contour, the records, the fatigue study.
#[derive(Debug, Clone, PartialEq)]
pub struct AssessRequest {
    /// `--contour`: a built-in joint model's name, or a scatter diagram CSV to fit it to (a
    /// path to an existing file).
    pub contour: String,
    /// Return period [years] (`--return-period`, default 50).
    pub return_period_years: f64,
    /// Sea-state duration [h] (`--state-hours`, default 3).
    pub state_hours: f64,
    /// "iform" or "isorm" (`--method`).
    pub method: String,
    /// Contour points (`--points`, default 24).
    pub points: usize,
    /// Records on each worst point (`--seeds`, default 3, at most 1000).
    pub seeds: usize,
    /// First phase seed (`--phase-seed`, default 1).
    pub first_seed: u64,
    /// Fatigue records per sea state (`--fatigue-seeds`, default 2, at most 1000).
    pub fatigue_seeds: usize,
    /// Fatigue record length [s] (`--fatigue-duration`, default 3600).
    pub fatigue_duration_s: f64,
    /// Fatigue scatter diagram (`--scatter`), as parsed.
    pub fatigue_scatter: Option<Scatter>,
}

impl Default for AssessRequest {
    fn default() -> Self {
        Self {
            contour: "dnv-rp-c205:north-atlantic".into(),
            return_period_years: 50.0,
            state_hours: 3.0,
            method: "iform".into(),
            points: 24,
            seeds: 3,
            first_seed: 1,
            fatigue_seeds: 2,
            fatigue_duration_s: 3600.0,
            fatigue_scatter: None,
        }
    }
}

/// The assessment of `case` for `req`: the `assess --json` document, the assessment it was
/// built from, and the `contour` document of its contour. `progress` gets each stage's name.
///
/// # Errors
/// [`AssessError::Usage`] for a refused flag, case section or file; [`AssessError::Failure`]
/// for a failed computation.
pub fn assess_report(
    case: &Case,
    origin: &str,
    req: &AssessRequest,
    progress: &dyn Fn(&str),
) -> Result<(serde_json::Value, Assessment, serde_json::Value), AssessError> {
    use super::document::extremes::{contour_document, ContourRequest, FitSource, ModelSource};
    if req.seeds > 1000 || req.fatigue_seeds > 1000 {
        return Err(usage(format!(
            "invalid --seeds = {} / --fatigue-seeds = {}: at most 1000 each",
            req.seeds, req.fatigue_seeds
        )));
    }
    if !(req.fatigue_duration_s.is_finite() && req.fatigue_duration_s > 0.0) {
        return Err(usage(format!(
            "invalid --fatigue-duration = {}: must be a finite number > 0 s",
            crate::validate::display_value(req.fatigue_duration_s)
        )));
    }
    let named = !std::path::Path::new(&req.contour).is_file();
    let model = if !named {
        let text = std::fs::read_to_string(&req.contour)
            .map_err(|e| usage(format!("cannot read --contour {}: {e}", req.contour)))?;
        ModelSource::Fit(FitSource {
            file: req.contour.clone(),
            text,
            period: None,
        })
    } else {
        ModelSource::Named(req.contour.clone())
    };
    let contour = contour_document(&ContourRequest {
        model,
        return_period_years: req.return_period_years,
        state_hours: req.state_hours,
        method: req.method.clone(),
        points: req.points,
        gamma: "dnv".into(),
        design: None,
    })
    .map_err(|e| {
        // the joint model is `--contour` here (`--model` in `contour`)
        let m = e.to_string();
        let m = if named {
            m.replacen("invalid --model", "invalid --contour", 1)
        } else {
            m.replacen("--fit ", "--contour ", 1)
        };
        if e.is_usage() {
            AssessError::Usage(m)
        } else {
            AssessError::Failure(m)
        }
    })?;
    let points: Vec<(f64, f64, f64)> = contour["points"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|p| {
            (
                p["hs"].as_f64().unwrap_or(f64::NAN),
                p["tz"].as_f64().unwrap_or(f64::NAN),
                p["tp"].as_f64().unwrap_or(f64::NAN),
            )
        })
        .collect();
    let spec = AssessSpec {
        contour_points: points,
        state_hours: req.state_hours,
        seeds: req.seeds,
        first_seed: req.first_seed,
        fatigue_seeds: req.fatigue_seeds,
        fatigue_duration_s: req.fatigue_duration_s,
        fatigue_scatter: req.fatigue_scatter.clone(),
    };
    let r = assess(case, origin, &spec, progress)?;
    let doc = document(origin, &r, &contour);
    if let Some(path) = super::document::find_null(&doc) {
        return Err(AssessError::Failure(format!(
            "internal: a non-finite value at {path}"
        )));
    }
    Ok((doc, r, contour))
}

/// The `assess --json` document.
pub fn document(origin: &str, r: &Assessment, contour: &serde_json::Value) -> serde_json::Value {
    use serde_json::{json, Map, Value};
    let mut fatigue = Vec::new();
    for t in &r.fatigue {
        let mut m = Map::new();
        m.insert("name".into(), json!(t.name));
        m.insert("annual_damage".into(), json!(t.annual_damage));
        if t.life_years.is_finite() {
            m.insert("life_years".into(), json!(t.life_years));
        } else {
            m.insert("life_unbounded".into(), json!(true));
        }
        fatigue.push(Value::Object(m));
    }
    let mut doc = json!({
        "case": origin,
        "model": r.model,
        "checks": r.checks,
        "passes": r.checks.iter().all(|c| c.pass),
        "design_point": {"hs": r.design_point.0, "tz": r.design_point.1, "tp": r.design_point.2},
        "natural_periods": r.natural_periods,
        "tendons": r.tendons.iter().map(|(n, c, a, cap)| json!({
            "name": n, "count": c, "steel_area_m2": a, "capacity_n": cap,
        })).collect::<Vec<_>>(),
        "design_values": r.design_values,
        "along_contour": r.along_contour,
        "worst_points": r.worst_points.iter().map(|(hs, tp, x)| json!({
            "hs": hs, "tp": tp, "responses": x,
        })).collect::<Vec<_>>(),
        "fatigue": {"basis": r.fatigue_basis, "tendons": fatigue},
        "contour": contour,
        "warnings": r.warnings,
    });
    // the surge model's tendon model; the planar model's tendons are its own elastic lines
    if let Some(m) = r.tendon_model {
        doc["tendon_model"] = json!(m.name());
    }
    doc
}
