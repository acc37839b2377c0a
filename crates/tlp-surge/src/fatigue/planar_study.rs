//! Fatigue studies on the planar (surge-heave-pitch) model: the damage of every tendon group.
//!
//! The study is the surge study's ([`super::study`]): the same validated [`Study`] (sea states,
//! seeds, record length, S-N curve, DFF, design life), the same record seeds
//! [`task_seed`]`(study_seed, i, j)` and the same waves (the surge simulator's
//! [`crate::sea::Components`] of that seed), so a planar and a surge study of one case see the
//! same seas. Each record is simulated once by [`PlanarSimulator`] and every tendon group's
//! tension per line [N] is streamed through its own rainflow counter (ASTM half-cycle residue)
//! into its own Miner sum, with the stress range ΔT / A_g (A_g the group's steel section,
//! `π (D² − (D − 2t)²) / 4` from its `outer_diameter_m` and `wall_thickness_m`; SCF and
//! thickness act through the S-N curve, as in the surge study). The per-group damages are then
//! aggregated exactly as [`aggregate`] does (seed order, then sea-state order), so each group's
//! result is the surge study's result for that group's tension records.
//!
//! The design check is the worst group's (largest annual damage): one tendon failing decides
//! the platform. Simplification: the `[fatigue] steel_area_m2` key is not used (each group's own
//! section is).
//!
//! Sharding: the study's configuration carries the planar model ([`planar_config`]: its groups,
//! and the whole validated model in the fingerprint); a shard file ([`planar_shard_file`]) holds
//! every group's damage, largest and smallest tension and slack time per record as bits, under
//! the surge shards' checksum; [`merge_planar_shards`] gives the unsharded result bit for bit.

use super::miner::MinerSum;
use super::rainflow::{RainflowCounter, Residue};
use super::study::{
    aggregate, merged_tasks, PlanarGroupSpec, PlanarStudySpec, Shard, ShardFile, ShardGroup, Study,
    StudyConfig, StudyResult, TaskResult,
};
use super::FatigueError;
use crate::planar::sea::{PlanarSimulator, WaveSet};
use crate::planar::Planar;
use crate::sea::task_seed;
use crate::sea::Phases;
use rayon::prelude::*;
use serde::Serialize;

/// One record's result for one tendon group.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GroupRecord {
    /// Miner damage of the record.
    pub damage: f64,
    /// Largest tension per line in the record [N].
    pub tension_max: f64,
    /// Smallest tension per line in the record [N] (0 when the line went slack).
    pub tension_min: f64,
    /// Time the line was slack in the record [s].
    pub slack_s: f64,
}

/// The result of one record (sea state i, seed j) of a planar study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanarTask {
    /// Task number t = i · seeds + j.
    pub task: usize,
    /// Sea state index, from 0.
    pub sea_state: usize,
    /// Seed index, from 0.
    pub seed_index: usize,
    /// The record's phase seed.
    pub seed: u64,
    /// Per tendon group, in the case's order.
    pub groups: Vec<GroupRecord>,
}

/// One tendon group's fatigue result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TendonFatigue {
    /// The group's name.
    pub name: String,
    /// Lines in the group.
    pub count: u32,
    /// Steel area of one line [m²].
    pub steel_area_m2: f64,
    /// The study's result for this group's tension records (its `config.area_m2` is the
    /// group's area; `check` its annual damage, life and DFF check).
    pub result: StudyResult,
    /// Smallest tension per line over every record [N].
    pub tension_min: f64,
    /// Largest tension per line over every record [N].
    pub tension_max: f64,
    /// Slack time summed over every record [s].
    pub slack_s: f64,
}

/// The result of a planar fatigue study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanarStudyResult {
    /// Per tendon group, in the case's order.
    pub tendons: Vec<TendonFatigue>,
    /// Index of the group with the largest annual damage (the first of equals).
    pub worst: usize,
    /// Records simulated.
    pub records: usize,
}

impl PlanarStudyResult {
    /// The worst group's result (the design check of the platform).
    pub fn worst(&self) -> &TendonFatigue {
        &self.tendons[self.worst]
    }
}

/// Runs `study` on the planar model `planar` (the case's `[body]` and `[[tendon]]`) on the
/// current rayon pool; `progress` is called after each record.
///
/// # Errors
/// [`FatigueError::SeaState`] when a sea state cannot be simulated, [`FatigueError::Record`]
/// for the first record (in task order) whose simulation failed (no equilibrium, a non-finite
/// response).
pub fn run_planar(
    study: &Study,
    planar: &Planar,
    progress: &(dyn Fn() + Sync),
) -> Result<PlanarStudyResult, FatigueError> {
    run_planar_cancellable(study, planar, progress, &|| false)
}

/// [`run_planar`] that stops early when `cancelled()` turns true (checked before each record;
/// the Python bindings' Ctrl-C): the records not run fail with the message "cancelled".
///
/// # Errors
/// As [`run_planar`].
pub fn run_planar_cancellable(
    study: &Study,
    planar: &Planar,
    progress: &(dyn Fn() + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<PlanarStudyResult, FatigueError> {
    let tasks = run_planar_tasks(study, planar, Shard::WHOLE, progress, cancelled)?;
    aggregate_planar(&planar_config(&study.config, planar), &tasks)
}

/// The configuration of a planar study of `planar`: `config` with its
/// [`StudyConfig::planar`] set (the fingerprint then covers the planar model).
pub fn planar_config(config: &StudyConfig, planar: &Planar) -> StudyConfig {
    let model = serde_json::json!({
        "body": planar.body(),
        "tendons": planar.tendons(),
        "members": planar.members(),
        "water_density_kg_m3": planar.rho(),
        "gravity_m_s2": planar.gravity(),
        "water_depth_m": planar.airy().depth(),
        "current_m_s": planar.current_m_s(),
        "wind": planar.wind(),
        "drift": planar.drift(),
        "drift_source": planar.drift_source().name(),
        "linear_damping": planar.linear_damping(),
        // FNV-1a of the potential-flow coefficients as read (their Debug form: every value at
        // full precision; the program version is in the configuration too)
        "potential_flow": planar
            .potential()
            .map(|pf| super::study::fnv1a(format!("{pf:?}").as_bytes())),
    });
    StudyConfig {
        planar: Some(PlanarStudySpec {
            groups: planar
                .tendons()
                .iter()
                .map(|t| PlanarGroupSpec {
                    name: t.name.clone(),
                    count: t.count,
                    steel_area_m2: t.steel_area_m2,
                })
                .collect(),
            model,
        }),
        // the planar records have their own time stepping
        stepping: None,
        ..config.clone()
    }
}

/// The records of `study` that `shard` owns, on the planar model (the work of
/// [`run_planar_cancellable`] before aggregation), in task order.
///
/// # Errors
/// As [`run_planar`].
pub fn run_planar_tasks(
    study: &Study,
    planar: &Planar,
    shard: Shard,
    progress: &(dyn Fn() + Sync),
    cancelled: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<PlanarTask>, FatigueError> {
    let config = &study.config;
    config.check()?;
    shard.check()?;
    let sea_case = study.source.sea_case();
    let model = study.source.tendon_model();
    let groups = planar.tendons();
    let curve = &study.stress.curve;
    // One surge simulator (it draws each seed's waves) and one planar simulator per sea state,
    // shared by that state's seeds; records are independent of which thread runs them.
    type StateResults = Result<Vec<Result<PlanarTask, FatigueError>>, FatigueError>;
    let per_state: Vec<StateResults> = (0..config.sea_states.len())
        .into_par_iter()
        .map(|i| {
            let state = config.sea_states[i];
            if !(0..config.seeds).any(|j| shard.owns(i * config.seeds + j)) {
                return Ok(Vec::new());
            }
            let sim = sea_case
                .simulator(model, |s| {
                    s.hs_m = Some(state.hs);
                    s.tp_s = Some(state.tp);
                    s.duration_s = config.duration_s;
                })
                .map_err(|e| FatigueError::SeaState {
                    sea_state: i,
                    hs: state.hs,
                    tp: state.tp,
                    message: e.to_string(),
                })?;
            let planar_sim = PlanarSimulator::new(
                planar.clone(),
                sim.sea().clone(),
                sea_case.settings().transient,
            );
            Ok((0..config.seeds)
                .into_par_iter()
                .filter(|&j| shard.owns(i * config.seeds + j))
                .map(|j| {
                    let err = |message: String| FatigueError::Record {
                        sea_state: i,
                        hs: state.hs,
                        tp: state.tp,
                        seed: j,
                        message,
                    };
                    if cancelled() {
                        return Err(err("cancelled".into()));
                    }
                    let seed = task_seed(config.study_seed, i, j);
                    let comps = sim
                        .components(&Phases::Seed(seed))
                        .map_err(|e| err(e.to_string()))?;
                    let mut counters: Vec<RainflowCounter> = groups
                        .iter()
                        .map(|_| RainflowCounter::new(Residue::Half))
                        .collect();
                    let mut miners: Vec<MinerSum> = groups
                        .iter()
                        .map(|g| MinerSum::with_scale(curve, 1e-6 / g.steel_area_m2))
                        .collect();
                    let mut bad: Option<f64> = None;
                    let summary = planar_sim
                        .stream(&WaveSet::of(&comps), Some(&comps), &mut |s| {
                            for (g, &x) in s.tension.iter().enumerate() {
                                if counters[g].push(x, &mut miners[g]).is_err() && bad.is_none() {
                                    bad = Some(x);
                                }
                            }
                        })
                        .map_err(|e| err(e.to_string()))?;
                    if let Some(x) = bad {
                        return Err(err(format!("a tension record holds {x}")));
                    }
                    let mut out = Vec::with_capacity(groups.len());
                    for ((mut counter, mut miner), stats) in
                        counters.into_iter().zip(miners).zip(&summary.tendons)
                    {
                        counter.finish(&mut miner);
                        out.push(GroupRecord {
                            damage: miner.damage(),
                            tension_max: stats.tension.max,
                            tension_min: stats.tension.min,
                            slack_s: stats.slack_s,
                        });
                    }
                    progress();
                    Ok(PlanarTask {
                        task: i * config.seeds + j,
                        sea_state: i,
                        seed_index: j,
                        seed,
                        groups: out,
                    })
                })
                .collect())
        })
        .collect();
    // In task order, so that the first error (a refused state or a failed record) is the
    // first one met.
    let mut results = Vec::with_capacity(config.tasks());
    for state in per_state {
        match state {
            Ok(tasks) => results.extend(tasks),
            Err(e) => results.push(Err(e)),
        }
    }
    results.into_iter().collect()
}

/// The planar study's result from its records (all of them, any order of threads; in task
/// order), with the groups of `config.planar`.
///
/// # Errors
/// [`FatigueError::Shard`] when `config` is not a planar study's or a record does not hold one
/// result per group; as [`aggregate`].
pub fn aggregate_planar(
    config: &StudyConfig,
    tasks: &[PlanarTask],
) -> Result<PlanarStudyResult, FatigueError> {
    let shard_error = |reason: String| FatigueError::Shard { reason };
    let groups = &config
        .planar
        .as_ref()
        .ok_or_else(|| shard_error("not a planar study's configuration".to_string()))?
        .groups;
    if let Some(t) = tasks.iter().find(|t| t.groups.len() != groups.len()) {
        return Err(shard_error(format!(
            "task {} holds {} tendon groups where the study has {}",
            t.task,
            t.groups.len(),
            groups.len()
        )));
    }
    let mut tendons = Vec::with_capacity(groups.len());
    for (g, group) in groups.iter().enumerate() {
        let per: Vec<TaskResult> = tasks
            .iter()
            .map(|k| TaskResult {
                task: k.task,
                sea_state: k.sea_state,
                seed_index: k.seed_index,
                seed: k.seed,
                damage: k.groups[g].damage,
                tension_max: k.groups[g].tension_max,
            })
            .collect();
        let group_config = StudyConfig {
            area_m2: group.steel_area_m2,
            ..config.clone()
        };
        let result = aggregate(&group_config, &per)?;
        let fold = |f: &dyn Fn(&GroupRecord) -> f64, init: f64, pick: fn(f64, f64) -> f64| {
            tasks.iter().map(|k| f(&k.groups[g])).fold(init, pick)
        };
        tendons.push(TendonFatigue {
            name: group.name.clone(),
            count: group.count,
            steel_area_m2: group.steel_area_m2,
            result,
            tension_min: fold(&|r| r.tension_min, f64::INFINITY, f64::min),
            tension_max: fold(&|r| r.tension_max, f64::NEG_INFINITY, f64::max),
            slack_s: tasks.iter().map(|k| k.groups[g].slack_s).sum(),
        });
    }
    let mut worst = 0;
    for (g, t) in tendons.iter().enumerate() {
        if t.result.check.annual_damage > tendons[worst].result.check.annual_damage {
            worst = g;
        }
    }
    Ok(PlanarStudyResult {
        tendons,
        worst,
        records: tasks.len(),
    })
}

impl PlanarStudyResult {
    /// The keys a planar study adds to the surge study's document (the CLI's `fatigue --model
    /// planar --json` and Python's `fatigue(model="planar")`): `model`, `worst_tendon`,
    /// `tendons` (every group: name, count, steel_area_m2, annual_damage, life_years or
    /// life_unbounded, passes, tension_min, tension_max, slack_s, damage_mean_per_sea_state)
    /// and `warnings`.
    pub fn document_keys(&self) -> serde_json::Map<String, serde_json::Value> {
        use serde_json::{json, Map, Value};
        let tendons: Vec<Value> = self
            .tendons
            .iter()
            .map(|t| {
                let mut m = Map::new();
                m.insert("name".into(), json!(t.name));
                m.insert("count".into(), json!(t.count));
                m.insert("steel_area_m2".into(), json!(t.steel_area_m2));
                m.insert("annual_damage".into(), json!(t.result.check.annual_damage));
                if t.result.check.life_years.is_finite() {
                    m.insert("life_years".into(), json!(t.result.check.life_years));
                } else {
                    m.insert("life_unbounded".into(), json!(true));
                }
                m.insert("passes".into(), json!(t.result.check.passes));
                m.insert("tension_min".into(), json!(t.tension_min));
                m.insert("tension_max".into(), json!(t.tension_max));
                m.insert("slack_s".into(), json!(t.slack_s));
                m.insert(
                    "damage_mean_per_sea_state".into(),
                    json!(t
                        .result
                        .sea_states
                        .iter()
                        .map(|s| s.damage_mean)
                        .collect::<Vec<_>>()),
                );
                Value::Object(m)
            })
            .collect();
        let mut m = Map::new();
        m.insert("model".into(), json!("planar"));
        m.insert("worst_tendon".into(), json!(self.worst().name));
        m.insert("tendons".into(), Value::Array(tendons));
        m.insert(
            "warnings".into(),
            json!([
                "fatigue --model planar: annual_damage, life_years, passes, steel_area_m2 and \
                 sea_states are the worst tendon group's (largest annual damage); each group's \
                 stress is its tension per line over its own steel section (outer_diameter_m, \
                 wall_thickness_m), [fatigue] steel_area_m2 is not used",
                "the planar model's simplifications (strip theory at the rest position, no \
                 radiation damping unless [hydro] additional_linear_damping gives it, RK4 at \
                 the output step) are listed by `tlp-surge modes --case C --json` under warnings"
            ]),
        );
        if let (Some(note), Some(Value::Array(w))) = (
            step_note(&self.worst().result.config),
            m.get_mut("warnings"),
        ) {
            w.push(json!(note));
        }
        m
    }
}

/// A note for a planar study whose records step by more than 0.05 s (the case's `[sea] dt_s`,
/// default 0.1 s): the heave mode is all but undamped, so the damage rests on the step (issue
/// 23.2's measurement; `tests/planar_pins.rs` asserts its bands). None at 0.05 s or less.
pub fn step_note(config: &StudyConfig) -> Option<String> {
    let dt_s = config
        .case
        .sea
        .sea
        .as_ref()
        .and_then(|s| s.dt_s)
        .unwrap_or(0.1);
    (dt_s > 0.05 + 1e-12).then(|| {
        format!(
            "the planar records step by dt_s = {dt_s} s: heave is all but undamped (Haskind \
             damping only), and its ringing under the tendons' snaps makes the damage depend on \
             the step: against 0.025 s, 0.1 s is off by +9 % (up-/down-wave tendons) and +22 % \
             (port/starboard) on 3-hour records at Hs 6 m, 0.2 s by -47 % and -87 %, 0.05 s by \
             less than 6e-4; set dt_s = 0.05 in [sea] for the damage to a per cent"
        )
    })
}

/// A planar shard file: the configuration of [`planar_config`], every owned record with each
/// group's results as bits (`damage`/`tension_max` of a task are the largest over its groups,
/// for reading) and the checksum over all of them.
pub fn planar_shard_file(
    config: &StudyConfig,
    shard: Shard,
    tasks: &[PlanarTask],
    core_seconds: f64,
) -> ShardFile {
    let summary: Vec<TaskResult> = tasks
        .iter()
        .map(|t| TaskResult {
            task: t.task,
            sea_state: t.sea_state,
            seed_index: t.seed_index,
            seed: t.seed,
            damage: t.groups.iter().map(|g| g.damage).fold(0.0, f64::max),
            tension_max: t
                .groups
                .iter()
                .map(|g| g.tension_max)
                .fold(f64::NEG_INFINITY, f64::max),
        })
        .collect();
    let mut file = ShardFile::new(config, shard, &summary, core_seconds);
    for (st, t) in file.tasks.iter_mut().zip(tasks) {
        st.groups = Some(
            t.groups
                .iter()
                .map(|g| ShardGroup {
                    damage_bits: g.damage.to_bits(),
                    tension_max_bits: g.tension_max.to_bits(),
                    tension_min_bits: g.tension_min.to_bits(),
                    slack_s_bits: g.slack_s.to_bits(),
                    damage: g.damage,
                    tension_max: g.tension_max,
                    tension_min: g.tension_min,
                    slack_s: g.slack_s,
                })
                .collect(),
        );
    }
    file.checksum = file.results_checksum();
    file
}

/// Merges planar shard files (any order) into the result one unsharded planar run gives, bit for
/// bit, plus the total core-seconds.
///
/// # Errors
/// As [`super::study::merge_shards`]; [`FatigueError::Shard`] for shards of a surge study.
pub fn merge_planar_shards(shards: &[ShardFile]) -> Result<(PlanarStudyResult, f64), FatigueError> {
    let (config, tasks, core_seconds) = merged_tasks(shards)?;
    if config.planar.is_none() {
        return Err(FatigueError::Shard {
            reason: "these are shards of a surge study: merge them with merge_shards".into(),
        });
    }
    let seeds = config.seeds;
    let mut planar: Vec<PlanarTask> = tasks
        .iter()
        .map(|t| PlanarTask {
            task: t.task,
            sea_state: t.task / seeds,
            seed_index: t.task % seeds,
            seed: t.seed,
            groups: t
                .groups
                .iter()
                .flatten()
                .map(|g| {
                    let [damage, tension_max, tension_min, slack_s] = g.values();
                    GroupRecord {
                        damage,
                        tension_max,
                        tension_min,
                        slack_s,
                    }
                })
                .collect(),
        })
        .collect();
    planar.sort_by_key(|t| t.task);
    Ok((aggregate_planar(config, &planar)?, core_seconds))
}
