//! `fatigue(...)`: the long-term tendon fatigue study of the library's
//! `tlp_surge::fatigue::study` (the CLI's `fatigue`), and its two halves for a distributed run:
//! `fatigue_sea_state(...)` (every seed of one sea state: one Dask task) and
//! `fatigue_combine(...)` (the reduction, in the library's fixed summation order, so the result
//! equals the serial study bit for bit).

use crate::errors::{invalid, to_py};
use crate::interrupt::Cancel;
use crate::platform::Platform;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use tlp_surge::fatigue::study::{
    aggregate, run_task_list, run_tasks, RecordSource, Scatter, SeaStateEntry, Shard,
    Study as LibStudy, StudyResult, StudySettings, TaskResult, TensionSimulator,
};
use tlp_surge::model::TendonModel;

/// A validated study (the library's builder, as the CLI's) and its thread count.
struct Study {
    study: LibStudy,
    threads: usize,
}

#[allow(clippy::too_many_arguments)]
fn study(
    p: &Platform,
    tendon: Option<&str>,
    hs: Option<f64>,
    tp: Option<f64>,
    scatter: Option<Vec<(f64, f64, f64)>>,
    seeds: usize,
    duration: Option<f64>,
    sn: Option<&str>,
    dff: Option<f64>,
    threads: Option<usize>,
    seed: u64,
) -> PyResult<Study> {
    let model = TendonModel::resolve(tendon, p.case().platform()).map_err(|e| {
        invalid(format!(
            "invalid tendon = {}: {e}",
            tendon.unwrap_or_default()
        ))
    })?;
    // A curve given as `sn` is refused as such, not as the case file's [fatigue] section.
    if let Some(name) = sn {
        tlp_surge::fatigue::sn::SnCurve::parse(name).map_err(|e| {
            invalid(format!(
                "invalid sn = {name:?}: {}",
                tlp_surge::Error::from(e)
            ))
        })?;
    }
    let scatter = match scatter {
        Some(rows) => {
            let states = rows
                .into_iter()
                .map(|(hs, tp, probability)| SeaStateEntry {
                    hs,
                    tp,
                    probability,
                })
                .collect();
            Some(
                Scatter::new(states)
                    .map_err(|e| invalid(format!("scatter: {}", tlp_surge::Error::from(e))))?,
            )
        }
        None => None,
    };
    let threads = match threads {
        Some(0) => return Err(invalid("invalid threads = 0: must be >= 1".to_string())),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let study = LibStudy::new(
        p.case().study_input(),
        StudySettings {
            origin: p.origin().to_string(),
            tendon: model,
            hs,
            tp,
            scatter,
            seeds,
            duration_s: duration,
            sn_curve: sn.map(str::to_string),
            dff,
            study_seed: seed,
        },
    )
    .map_err(|e| invalid(tlp_surge::Error::from(e).to_string()))?;
    Ok(Study { study, threads })
}

/// A record source whose simulators refuse to start a record once the call was interrupted:
/// the study stops at its next record boundary (each worker thread finishes the record it is
/// streaming).
struct Cancellable<'a> {
    inner: &'a dyn RecordSource,
    cancel: Cancel,
}

struct CancellableSimulator {
    inner: Box<dyn TensionSimulator>,
    cancel: Cancel,
}

impl RecordSource for Cancellable<'_> {
    fn simulator(
        &self,
        state: &SeaStateEntry,
        duration_s: f64,
    ) -> Result<Box<dyn TensionSimulator>, String> {
        Ok(Box::new(CancellableSimulator {
            inner: self.inner.simulator(state, duration_s)?,
            cancel: self.cancel.clone(),
        }))
    }
}

impl TensionSimulator for CancellableSimulator {
    fn stream(&mut self, seed: u64, sink: &mut dyn FnMut(f64)) -> Result<(), String> {
        if self.cancel.is_set() {
            return Err("interrupted".to_string());
        }
        self.inner.stream(seed, sink)
    }
}

impl Study {
    /// Runs the tasks of sea state `only` (all with None) on a pool of `threads` threads,
    /// stopping at the next record once `cancel` is set.
    fn run(&self, only: Option<usize>, cancel: &Cancel) -> Result<Vec<TaskResult>, Failed> {
        let source = Cancellable {
            inner: &self.study.source,
            cancel: cancel.clone(),
        };
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(self.threads)
            .build()
            .map_err(|e| Failed::Pool(format!("starting the worker threads: {e}")))?;
        pool.install(|| match only {
            None => run_tasks(
                &self.study.config,
                &self.study.stress,
                &source,
                Shard::WHOLE,
                &|| {},
            )
            .map_err(|e| Failed::Lib(e.into())),
            // The seeds of sea state i together: one simulator per worker thread, shared by
            // the seeds it runs (a record is a function of its seed only).
            Some(i) => {
                let s = self.study.config.seeds;
                let tasks: Vec<usize> = (i * s..(i + 1) * s).collect();
                run_task_list(
                    &self.study.config,
                    &self.study.stress,
                    &source,
                    &tasks,
                    &|| {},
                )
                .map_err(|e| Failed::Lib(e.into()))
            }
        })
    }
}

/// Why a run failed: the library, or the worker pool.
enum Failed {
    Lib(tlp_surge::Error),
    Pool(String),
}

fn failed(e: Failed) -> PyErr {
    match e {
        Failed::Lib(e) => to_py(e),
        Failed::Pool(m) => crate::errors::failure(m),
    }
}

fn task_dict<'py>(py: Python<'py>, t: &TaskResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("task", t.task)?;
    d.set_item("sea_state", t.sea_state)?;
    d.set_item("seed_index", t.seed_index)?;
    d.set_item("seed", t.seed)?;
    d.set_item("damage", t.damage)?;
    d.set_item("tension_max", t.tension_max)?;
    Ok(d)
}

fn result_dict<'py>(py: Python<'py>, r: &StudyResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("source", &r.config.source)?;
    d.set_item("fingerprint", r.config.fingerprint())?;
    d.set_item("tendon_model", &r.config.tendon_model)?;
    if let Some(s) = &r.config.stepping {
        d.set_item("stepping", s)?;
    }
    d.set_item("sn_curve", &r.config.sn_curve)?;
    d.set_item("scf", r.config.scf)?;
    d.set_item("thickness_factor", r.config.thickness_factor)?;
    d.set_item("steel_area_m2", r.config.area_m2)?;
    d.set_item("duration", r.config.duration_s)?;
    d.set_item("study_seed", r.config.study_seed)?;
    let states = PyList::empty(py);
    for s in &r.sea_states {
        let sd = PyDict::new(py);
        sd.set_item("hs", s.state.hs)?;
        sd.set_item("tp", s.state.tp)?;
        sd.set_item("probability", s.state.probability)?;
        sd.set_item("damage_mean", s.damage_mean)?;
        sd.set_item("damage_std", s.damage_std)?;
        let seeds = PyList::empty(py);
        for t in &s.seeds {
            let td = PyDict::new(py);
            td.set_item("seed", t.seed)?;
            td.set_item("damage", t.damage)?;
            td.set_item("tension_max", t.tension_max)?;
            seeds.append(td)?;
        }
        sd.set_item("seeds", seeds)?;
        states.append(sd)?;
    }
    d.set_item("sea_states", states)?;
    d.set_item("annual_damage", r.check.annual_damage)?;
    // None for an unbounded life (the CLI prints "life_unbounded": true instead).
    d.set_item(
        "life_years",
        r.check.life_years.is_finite().then_some(r.check.life_years),
    )?;
    d.set_item("dff", r.check.dff)?;
    d.set_item("design_life_years", r.check.design_life_years)?;
    d.set_item("passes", r.check.passes)?;
    d.set_item("records", r.records)?;
    Ok(d)
}

/// The whole study (every sea state × seed) on `threads` threads, as the CLI's `fatigue --json`;
/// with `model = "planar"` the planar model's study of every tendon group (the CLI's `fatigue
/// --model planar`): the worst group's keys plus `model`, `worst_tendon`, `tendons`, `warnings`.
#[pyfunction]
#[pyo3(signature = (
    platform, *, tendon=None, hs=None, tp=None, scatter=None, seeds=10, duration=None,
    sn=None, dff=None, threads=None, seed=1, model="surge"
))]
#[allow(clippy::too_many_arguments)]
pub fn fatigue<'py>(
    py: Python<'py>,
    platform: PyRef<'py, Platform>,
    tendon: Option<&str>,
    hs: Option<f64>,
    tp: Option<f64>,
    scatter: Option<Vec<(f64, f64, f64)>>,
    seeds: usize,
    duration: Option<f64>,
    sn: Option<&str>,
    dff: Option<f64>,
    threads: Option<usize>,
    seed: u64,
    model: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let planar = match model {
        "surge" => None,
        "planar" => Some(platform.case().planar().cloned().ok_or_else(|| {
            invalid(format!(
                "model = planar: {} is not a planar case: give [body], [[tendon]] and \
                 [[hydro.members]] (see cases/mit-nrel-5mw-tlp-planar.toml)",
                platform.origin()
            ))
        })?),
        m => {
            return Err(invalid(format!(
                "invalid model = {m:?}: expected surge or planar"
            )))
        }
    };
    let s = study(
        &platform, tendon, hs, tp, scatter, seeds, duration, sn, dff, threads, seed,
    )?;
    let cancel = Cancel::new();
    if let Some(p) = planar {
        let c = cancel.clone();
        let r = crate::interrupt::run(py, &cancel, move || {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(s.threads)
                .build()
                .map_err(|e| Failed::Pool(format!("starting the worker threads: {e}")))?;
            pool.install(|| {
                tlp_surge::fatigue::planar_study::run_planar_cancellable(
                    &s.study,
                    &p,
                    &|| {},
                    &|| c.is_set(),
                )
            })
            .map_err(|e| Failed::Lib(e.into()))
        })?
        .map_err(failed)?;
        let d = result_dict(py, &r.worst().result)?;
        for (k, v) in r.document_keys() {
            d.set_item(k, crate::documents::to_py(py, &v)?)?;
        }
        return Ok(d);
    }
    let c = cancel.clone();
    let r = crate::interrupt::run(py, &cancel, move || {
        let tasks = s.run(None, &c)?;
        aggregate(&s.study.config, &tasks).map_err(|e| Failed::Lib(e.into()))
    })?
    .map_err(failed)?;
    let d = result_dict(py, &r)?;
    let case = platform.case();
    if let Some(c) = r.life_comment(case.platform().pretension_n(), case.planar().is_some()) {
        d.set_item("warnings", vec![c])?;
    }
    Ok(d)
}

/// Every seed of sea state `index` (from 0) of the study: a list of task dicts (task,
/// sea_state, seed_index, seed, damage, tension_max) for `fatigue_combine`.
#[pyfunction]
#[pyo3(signature = (
    platform, index, *, tendon=None, hs=None, tp=None, scatter=None, seeds=10,
    duration=None, sn=None, dff=None, threads=None, seed=1
))]
#[allow(clippy::too_many_arguments)]
pub fn fatigue_sea_state<'py>(
    py: Python<'py>,
    platform: PyRef<'py, Platform>,
    index: usize,
    tendon: Option<&str>,
    hs: Option<f64>,
    tp: Option<f64>,
    scatter: Option<Vec<(f64, f64, f64)>>,
    seeds: usize,
    duration: Option<f64>,
    sn: Option<&str>,
    dff: Option<f64>,
    threads: Option<usize>,
    seed: u64,
) -> PyResult<Bound<'py, PyList>> {
    let s = study(
        &platform, tendon, hs, tp, scatter, seeds, duration, sn, dff, threads, seed,
    )?;
    let n = s.study.config.sea_states.len();
    if index >= n {
        return Err(invalid(format!(
            "invalid index = {index}: the study has {n} sea state(s) (0..{n})"
        )));
    }
    let cancel = Cancel::new();
    let c = cancel.clone();
    let tasks =
        crate::interrupt::run(py, &cancel, move || s.run(Some(index), &c))?.map_err(failed)?;
    let list = PyList::empty(py);
    for t in &tasks {
        list.append(task_dict(py, t)?)?;
    }
    Ok(list)
}

/// Combines the task dicts of every sea state (any order) into the study's result.
#[pyfunction]
#[pyo3(signature = (
    platform, tasks, *, tendon=None, hs=None, tp=None, scatter=None, seeds=10,
    duration=None, sn=None, dff=None, seed=1
))]
#[allow(clippy::too_many_arguments)]
pub fn fatigue_combine<'py>(
    py: Python<'py>,
    platform: PyRef<'py, Platform>,
    tasks: Vec<Bound<'py, PyDict>>,
    tendon: Option<&str>,
    hs: Option<f64>,
    tp: Option<f64>,
    scatter: Option<Vec<(f64, f64, f64)>>,
    seeds: usize,
    duration: Option<f64>,
    sn: Option<&str>,
    dff: Option<f64>,
    seed: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let s = study(
        &platform,
        tendon,
        hs,
        tp,
        scatter,
        seeds,
        duration,
        sn,
        dff,
        Some(1),
        seed,
    )?;
    let get = |d: &Bound<'py, PyDict>, k: &str| -> PyResult<Bound<'py, PyAny>> {
        d.get_item(k)?
            .ok_or_else(|| invalid(format!("invalid tasks: a task dict lacks the key {k:?}")))
    };
    let mut all = Vec::with_capacity(tasks.len());
    for d in &tasks {
        all.push(TaskResult {
            task: get(d, "task")?.extract()?,
            sea_state: get(d, "sea_state")?.extract()?,
            seed_index: get(d, "seed_index")?.extract()?,
            seed: get(d, "seed")?.extract()?,
            damage: get(d, "damage")?.extract()?,
            tension_max: get(d, "tension_max")?.extract()?,
        });
    }
    let r = aggregate(&s.study.config, &all).map_err(to_py)?;
    let d = result_dict(py, &r)?;
    let case = platform.case();
    if let Some(c) = r.life_comment(case.platform().pretension_n(), case.planar().is_some()) {
        d.set_item("warnings", vec![c])?;
    }
    Ok(d)
}
