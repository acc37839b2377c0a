//! `tlp-surge fatigue`: long-term tendon fatigue over sea states and seeds, sharded for a
//! cluster; `tlp-surge fatigue merge`: combine shard files into the unsharded result.

use super::print_json;
use crate::numeric::{number, Range};
use crate::output::{format_number, Csv, OutputDir, TextTable};
use crate::UsageError;
use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::{json, Map, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;
use tlp_surge::case::Case;
use tlp_surge::fatigue::study::{
    aggregate, merge_shards, Scatter, Shard, ShardFile, Study, StudyResult, StudySettings,
    SHARD_FORMAT,
};
use tlp_surge::fatigue::FatigueError;
use tlp_surge::model::TendonModel;

/// Flags of `fatigue`.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct FatigueArgs {
    /// `merge`: combine shard files.
    #[command(subcommand)]
    pub sub: Option<FatigueSub>,
    /// The case file (TOML) with [hydro] (and optional [sea], [fatigue]; see cases/README.md).
    #[arg(long, value_name = "CASE.toml", required = true)]
    pub case: Option<PathBuf>,
    /// Tendon model: paper, geometric or setdown
    /// [default: setdown when the case gives waterplane_area_m2, else geometric].
    #[arg(long)]
    pub tendon: Option<String>,
    /// Platform model: surge (the surge equation, one tension for every tendon) or planar
    /// (surge, heave and pitch with elastic tendons, the damage of every tendon group; needs a
    /// planar case; sharded as the surge study) [default: surge].
    #[arg(long, value_name = "MODEL")]
    pub model: Option<String>,
    /// Significant wave height Hs [m] of a single sea state [default: the case's [sea] hs_m].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("m")), conflicts_with = "scatter")]
    pub hs: Option<f64>,
    /// Peak period Tp [s] of a single sea state [default: the case's [sea] tp_s].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")), conflicts_with = "scatter")]
    pub tp: Option<f64>,
    /// Scatter diagram: CSV hs,tp,probability (header optional) or TOML [[sea_state]] tables
    /// (hs_m, tp_s, probability); probabilities sum to 1 within 1e-6.
    #[arg(long, value_name = "FILE")]
    pub scatter: Option<PathBuf>,
    /// Seeds (records) per sea state.
    #[arg(long, default_value_t = 10)]
    pub seeds: usize,
    /// Record length [s] [default: the case's [sea] duration_s, else 10800 (3 h)].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub duration: Option<f64>,
    /// S-N curve [default: the case's [fatigue] sn_curve, else DNV-RP-C203:2016:D:seawater-cp].
    #[arg(long, value_name = "CURVE")]
    pub sn: Option<String>,
    /// Design fatigue factor, >= 1 [default: the case's [fatigue] dff, else 10].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("")))]
    pub dff: Option<f64>,
    /// Worker threads [default: all cores].
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run only shard K of N (0 <= K < N) and write DIR/shard-K-of-N.json (DIR from --out,
    /// default the current folder); combine with `tlp-surge fatigue merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Study seed: record (i, j) uses a portable hash of (S, i, j). (`--seed` is a deprecated
    /// spelling.)
    #[arg(
        long = "study-seed",
        alias = "seed",
        value_name = "S",
        default_value_t = 1
    )]
    pub seed: u64,
    /// Output folder: result.json and seeds.csv (or, with --shard, the shard file).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace an existing non-empty --out folder or shard file.
    #[arg(long, alias = "force")]
    pub overwrite: bool,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Time stepping of the surge records: double-step (RK4 steps of 2 dt on forcing at the
    /// output dt, odd samples by cubic Hermite interpolation: half the work; damage within
    /// 1e-4 of output-step) or output-step (RK4 steps of dt on forcing at dt/2, as `sea`)
    /// [default: double-step]. The surge model only.
    #[arg(long, value_name = "STEPPING")]
    pub stepping: Option<String>,
}

/// Subcommands of `fatigue`.
#[derive(Debug, Subcommand)]
pub enum FatigueSub {
    /// Combine shard files (any order) into the result one unsharded run gives, bit for bit.
    Merge(MergeArgs),
}

/// Flags of `fatigue merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shard files, one per shard K = 0..N-1.
    #[arg(value_name = "SHARD", required = true)]
    pub shards: Vec<PathBuf>,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

fn usage(msg: String) -> anyhow::Error {
    UsageError(msg).into()
}

/// `tlp-surge fatigue`.
pub fn run(a: FatigueArgs) -> Result<()> {
    if let Some(FatigueSub::Merge(m)) = a.sub {
        return run_merge(m);
    }
    let case_path = a
        .case
        .clone()
        .ok_or_else(|| usage("missing --case".to_string()))?;
    // A curve given as --sn is refused as the flag, not as the case file's [fatigue] section.
    if let Some(name) = &a.sn {
        tlp_surge::fatigue::sn::SnCurve::parse(name).map_err(|e| {
            usage(format!(
                "invalid --sn = {name:?}: {}",
                tlp_surge::Error::from(e)
            ))
        })?;
    }
    let case = Case::from_path(&case_path)?;
    let model = TendonModel::resolve(a.tendon.as_deref(), case.platform()).map_err(|e| {
        usage(format!(
            "invalid --tendon = {}: {e}",
            a.tendon.as_deref().unwrap_or_default()
        ))
    })?;
    let scatter = match &a.scatter {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| usage(format!("cannot read {}: {e}", p.display())))?;
            let toml = p
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("toml"));
            Some(
                Scatter::parse(&text, toml)
                    .with_context(|| format!("--scatter {}", p.display()))?,
            )
        }
        None => None,
    };
    let shard = a
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()?
        .unwrap_or(Shard::WHOLE);
    let threads = match a.threads {
        Some(0) => return Err(usage("invalid --threads = 0: must be >= 1".to_string())),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let planar = super::planar_model(a.model.as_deref())?;
    if planar && case.planar().is_none() {
        return Err(usage(format!(
            "--model planar: {} is not a planar case: give [body], [[tendon]] and \
             [[hydro.members]] (see cases/mit-nrel-5mw-tlp-planar.toml)",
            case_path.display()
        )));
    }
    let study = Study::new(
        case.study_input(),
        StudySettings {
            origin: case_path.display().to_string(),
            tendon: model,
            hs: a.hs,
            tp: a.tp,
            scatter,
            seeds: a.seeds,
            duration_s: a.duration,
            sn_curve: a.sn.clone(),
            dff: a.dff,
            study_seed: a.seed,
        },
    )
    .map_err(study_error)?;
    let study = match &a.stepping {
        Some(_) if planar => {
            return Err(usage(
                "--stepping applies to the surge model; the planar model steps its own way"
                    .to_string(),
            ))
        }
        Some(s) => study.with_stepping(
            s.parse()
                .map_err(|e| usage(format!("invalid --stepping = {s:?}: {e}")))?,
        ),
        None => study,
    };
    let config = &study.config;
    let shard_target = if a.shard.is_some() {
        Some(prepare_shard_file(a.out.as_deref(), shard, a.overwrite)?)
    } else {
        None
    };
    let out_dir = match (&a.out, &shard_target) {
        (Some(dir), None) => Some(OutputDir::create(
            dir,
            "fatigue",
            crate::output::Replace::WithFlag {
                flag: "--overwrite",
                given: a.overwrite,
            },
        )?),
        _ => None,
    };
    let n_tasks = shard.owned(config.tasks());
    let bar = ProgressBar::new(n_tasks as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} records ({elapsed}, eta {eta})")
            .expect("template"),
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("starting the worker threads")?;
    let start = Instant::now();
    let cpu0 = cpu_seconds();
    if planar {
        use tlp_surge::fatigue::planar_study as ps;
        let model = case.planar().expect("checked above");
        let tasks =
            pool.install(|| ps::run_planar_tasks(&study, model, shard, &|| bar.inc(1), &|| false))?;
        bar.finish_and_clear();
        let (core_seconds, wall_seconds) = (cpu_seconds() - cpu0, start.elapsed().as_secs_f64());
        let config = ps::planar_config(&study.config, model);
        if let Some(file) = shard_target {
            let doc = ps::planar_shard_file(&config, shard, &tasks, core_seconds);
            return report_shard(&file, &doc, shard, tasks.len(), core_seconds, &a);
        }
        let result = ps::aggregate_planar(&config, &tasks)?;
        let mut doc = planar_json(&result, core_seconds, Some(threads));
        add_wall_rate(&mut doc, result.records, wall_seconds);
        let step_note = tlp_surge::fatigue::planar_study::step_note(&config);
        if let Some(dir) = out_dir {
            dir.write("result.json", super::json_text(&doc)? + "\n")?;
            dir.write("seeds.csv", seeds_csv(&result.worst().result))?;
            dir.write("tendons.csv", tendons_csv(&result))?;
            let path = dir.commit()?;
            if !a.json {
                println!("wrote {}", path.display());
            }
        }
        if a.json {
            return print_json(&doc);
        }
        print_tables(&result.worst().result, core_seconds);
        print_tendons(&result);
        if let Some(c) = step_note {
            println!("note: {c}");
        }
        return Ok(());
    }
    let tasks = pool.install(|| study.run(shard, &|| bar.inc(1)))?;
    bar.finish_and_clear();
    let (core_seconds, wall_seconds) = (cpu_seconds() - cpu0, start.elapsed().as_secs_f64());
    if let Some(file) = shard_target {
        let doc = ShardFile::new(config, shard, &tasks, core_seconds);
        return report_shard(&file, &doc, shard, tasks.len(), core_seconds, &a);
    }
    let result = aggregate(config, &tasks)?;
    let mut doc = result_json(&result, core_seconds, Some(threads));
    add_wall_rate(&mut doc, result.records, wall_seconds);
    let comment = result.life_comment(case.platform().pretension_n(), case.planar().is_some());
    if let (Some(c), Value::Object(m)) = (&comment, &mut doc) {
        m.insert("warnings".into(), json!([c]));
    }
    if let Some(dir) = out_dir {
        dir.write("result.json", super::json_text(&doc)? + "\n")?;
        dir.write("seeds.csv", seeds_csv(&result))?;
        let path = dir.commit()?;
        if !a.json {
            println!("wrote {}", path.display());
        }
    }
    if a.json {
        return print_json(&doc);
    }
    print_tables(&result, core_seconds);
    if let Some(c) = comment {
        println!("note: {c}");
    }
    Ok(())
}

/// Writes a shard file (no-replace unless `--overwrite`) and says so.
fn report_shard(
    file: &Path,
    doc: &ShardFile,
    shard: Shard,
    records: usize,
    core_seconds: f64,
    a: &FatigueArgs,
) -> Result<()> {
    let text = serde_json::to_string_pretty(doc)? + "\n";
    write_shard(file, &text, a.overwrite)?;
    let rate = per_core_minute(records, core_seconds);
    if a.json {
        return print_json(&json!({
            "shard": format!("{}/{}", shard.index, shard.count),
            "file": file.display().to_string(),
            "fingerprint": doc.fingerprint,
            "records": records,
            "records_per_core_minute": rate,
        }));
    }
    println!(
        "shard {}/{}: {} records written to {} ({} records per core-minute)",
        shard.index,
        shard.count,
        records,
        file.display(),
        format_number(rate)
    );
    Ok(())
}

/// CPU time of this process so far [s] (user + system, every thread: `CLOCK_PROCESS_CPUTIME_ID`),
/// so that `records_per_core_minute` counts the CPU the records took, not wall time x threads
/// (issue 23.3).
fn cpu_seconds() -> f64 {
    let t = rustix::time::clock_gettime(rustix::time::ClockId::ProcessCPUTime);
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

/// Adds `records_per_wall_minute` (records per minute of elapsed time, all threads together).
fn add_wall_rate(doc: &mut Value, records: usize, wall_seconds: f64) {
    if let Value::Object(m) = doc {
        m.insert(
            "records_per_wall_minute".into(),
            json!(per_core_minute(records, wall_seconds)),
        );
    }
}

fn per_core_minute(records: usize, core_seconds: f64) -> f64 {
    if core_seconds > 0.0 {
        records as f64 * 60.0 / core_seconds
    } else {
        0.0
    }
}

/// Library refusals of a study's settings in the CLI's words (`--seeds`, exit 2).
fn study_error(e: FatigueError) -> anyhow::Error {
    match e {
        FatigueError::Setting(s) => usage(s.message("--")),
        FatigueError::Case { .. } => usage(e.to_string()),
        other => anyhow::Error::new(tlp_surge::Error::from(other)),
    }
}

/// The shard file's path, checked before computing: DIR (from --out, default `.`) is created
/// if missing; an existing entry at the path (a file, a link, dangling or not) needs
/// `--overwrite`, and a folder there is refused even with it.
fn prepare_shard_file(out: Option<&Path>, shard: Shard, overwrite: bool) -> Result<PathBuf> {
    let dir = out.map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let file = dir.join(format!("shard-{}-of-{}.json", shard.index, shard.count));
    if let Ok(m) = std::fs::metadata(&dir) {
        if !m.is_dir() {
            return Err(usage(format!(
                "invalid --out = {}: is a file, not a folder",
                dir.display()
            )));
        }
    } else {
        // create_dir_all succeeds when another run creates the folder at the same time.
        std::fs::create_dir_all(&dir).map_err(|e| {
            usage(format!(
                "invalid --out = {}: cannot create it: {e}",
                dir.display()
            ))
        })?;
    }
    check_shard_target(&file, overwrite)?;
    Ok(file)
}

/// Refuses what is at a shard file's path: anything without `--overwrite`, a folder always.
fn check_shard_target(file: &Path, overwrite: bool) -> Result<()> {
    match std::fs::symlink_metadata(file) {
        Err(_) => Ok(()),
        Ok(m) if m.is_dir() => Err(usage(format!(
            "{} is a folder; a shard file is never written over a folder, not even with \
             --overwrite: remove it or choose another --out",
            file.display()
        ))),
        Ok(_) if overwrite => Ok(()),
        Ok(m) => Err(usage(format!(
            "{} exists{}; pass --overwrite to replace it",
            file.display(),
            if m.file_type().is_symlink() {
                " (a symbolic link)"
            } else {
                ""
            }
        ))),
    }
}

/// Writes a shard file atomically: a temporary sibling, then a hard link into place (which
/// fails if anything, a dangling link included, is at the path: of two runs writing the same
/// shard at once exactly one succeeds and the other is refused), or with `--overwrite` a rename
/// over it. The temporary file is removed in every case.
fn write_shard(file: &Path, text: &str, overwrite: bool) -> Result<()> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = file.with_file_name(format!(
        ".{name}.tmp-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let result = place_shard(&tmp, file, text, overwrite);
    std::fs::remove_file(&tmp).ok();
    result
}

/// Writes `tmp`, then links (or with `overwrite` renames) it to `file`.
fn place_shard(tmp: &Path, file: &Path, text: &str, overwrite: bool) -> Result<()> {
    {
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(tmp)
            .with_context(|| format!("creating {}", tmp.display()))?;
        f.write_all(text.as_bytes())
            .and_then(|()| f.sync_all())
            .with_context(|| format!("writing {}", tmp.display()))?;
    }
    check_shard_target(file, overwrite)?;
    if overwrite {
        return std::fs::rename(tmp, file)
            .with_context(|| format!("renaming {} into {}", tmp.display(), file.display()));
    }
    create_from(tmp, file, text)
}

/// Puts the written `tmp` (holding `text`) at `file` only if nothing is there, in one step: a
/// hard link (which fails if anything, a dangling link included, appeared since the check),
/// else an exclusive create (O_EXCL) on file systems without hard links. Something at `file`
/// is refused and left as it is.
fn create_from(tmp: &Path, file: &Path, text: &str) -> Result<()> {
    match std::fs::hard_link(tmp, file) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Err(usage(format!(
            "{} was written by another run meanwhile; this run's results were not written \
             (pass --overwrite to replace it)",
            file.display()
        ))),
        Err(_) => {
            // No hard links on this file system: create the file exclusively (O_EXCL).
            use std::io::Write;
            let mut f = match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(file)
            {
                Ok(f) => f,
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    return Err(usage(format!(
                        "{} was written by another run meanwhile; this run's results were \
                         not written (pass --overwrite to replace it)",
                        file.display()
                    )))
                }
                Err(e) => return Err(e).with_context(|| format!("creating {}", file.display())),
            };
            f.write_all(text.as_bytes())
                .and_then(|()| f.sync_all())
                .with_context(|| format!("writing {}", file.display()))
        }
    }
}

fn result_json(r: &StudyResult, core_seconds: f64, threads: Option<usize>) -> Value {
    let states: Vec<Value> = r
        .sea_states
        .iter()
        .map(|s| {
            json!({
                "hs": s.state.hs,
                "tp": s.state.tp,
                "probability": s.state.probability,
                "damage_mean": s.damage_mean,
                "damage_std": s.damage_std,
                "seeds": s.seeds.iter().map(|t| json!({
                    "seed": t.seed, "damage": t.damage, "tension_max": t.tension_max,
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    let mut doc = Map::new();
    doc.insert("source".into(), json!(r.config.source));
    doc.insert("fingerprint".into(), json!(r.config.fingerprint()));
    doc.insert("tendon_model".into(), json!(r.config.tendon_model));
    if let Some(s) = &r.config.stepping {
        doc.insert("stepping".into(), json!(s));
    }
    doc.insert("sn_curve".into(), json!(r.config.sn_curve));
    doc.insert("scf".into(), json!(r.config.scf));
    doc.insert("thickness_factor".into(), json!(r.config.thickness_factor));
    doc.insert("steel_area_m2".into(), json!(r.config.area_m2));
    doc.insert("duration".into(), json!(r.config.duration_s));
    doc.insert("study_seed".into(), json!(r.config.study_seed));
    doc.insert("sea_states".into(), Value::Array(states));
    doc.insert("annual_damage".into(), json!(r.check.annual_damage));
    if r.check.life_years.is_finite() {
        doc.insert("life_years".into(), json!(r.check.life_years));
    } else {
        doc.insert("life_unbounded".into(), json!(true));
    }
    doc.insert("dff".into(), json!(r.check.dff));
    doc.insert("design_life_years".into(), json!(r.check.design_life_years));
    doc.insert("passes".into(), json!(r.check.passes));
    doc.insert("records".into(), json!(r.records));
    doc.insert(
        "records_per_core_minute".into(),
        json!(per_core_minute(r.records, core_seconds)),
    );
    if let Some(t) = threads {
        doc.insert("threads".into(), json!(t));
    }
    Value::Object(doc)
}

/// The planar study's document: the surge study's keys for the worst tendon group (its damage
/// per sea state and seed, its steel area, its design check) and the library's planar keys
/// ([`tlp_surge::fatigue::planar_study::PlanarStudyResult::document_keys`]).
fn planar_json(
    r: &tlp_surge::fatigue::planar_study::PlanarStudyResult,
    core_seconds: f64,
    threads: Option<usize>,
) -> Value {
    let mut doc = result_json(&r.worst().result, core_seconds, threads);
    if let Value::Object(m) = &mut doc {
        m.extend(r.document_keys());
    }
    doc
}

fn tendons_csv(r: &tlp_surge::fatigue::planar_study::PlanarStudyResult) -> String {
    let mut csv = Csv::new(&[
        "tendon",
        "count",
        "steel_area_m2",
        "annual_damage",
        "life_years",
        "passes",
        "tension_min_n",
        "tension_max_n",
        "slack_s",
    ]);
    for t in &r.tendons {
        csv.row_text(&[
            t.name.clone(),
            t.count.to_string(),
            format_number(t.steel_area_m2),
            format_number(t.result.check.annual_damage),
            format_number(t.result.check.life_years),
            t.result.check.passes.to_string(),
            format_number(t.tension_min),
            format_number(t.tension_max),
            format_number(t.slack_s),
        ]);
    }
    csv.into_string()
}

fn print_tendons(r: &tlp_surge::fatigue::planar_study::PlanarStudyResult) {
    println!("\nper tendon group (planar model; the worst group decides the life):");
    let mut t = TextTable::new(&[
        "tendon",
        "lines",
        "area [m²]",
        "annual damage",
        "life [years]",
        "min tension [N]",
        "max tension [N]",
        "slack [s]",
    ]);
    for g in &r.tendons {
        t.row(vec![
            g.name.clone(),
            g.count.to_string(),
            format_number(g.steel_area_m2),
            crate::output::format_sig(g.result.check.annual_damage, 5),
            if g.result.check.life_years.is_finite() {
                crate::output::format_sig(g.result.check.life_years, 5)
            } else {
                "unbounded".to_string()
            },
            crate::output::format_sig(g.tension_min, 7),
            crate::output::format_sig(g.tension_max, 7),
            format_number(g.slack_s),
        ]);
    }
    print!("{}", t.render());
}

fn seeds_csv(r: &StudyResult) -> String {
    let mut csv = Csv::new(&[
        "sea_state",
        "hs_m",
        "tp_s",
        "probability",
        "seed_index",
        "seed",
        "damage",
        "tension_max_n",
    ]);
    for (i, s) in r.sea_states.iter().enumerate() {
        for t in &s.seeds {
            csv.row_text(&[
                i.to_string(),
                format_number(s.state.hs),
                format_number(s.state.tp),
                format_number(s.state.probability),
                t.seed_index.to_string(),
                t.seed.to_string(),
                format_number(t.damage),
                format_number(t.tension_max),
            ]);
        }
    }
    csv.into_string()
}

fn print_tables(r: &StudyResult, core_seconds: f64) {
    println!(
        "{}\n{} sea state(s) x {} seeds of {} s; {} on {} m² steel (SCF {}, thickness factor {})\n",
        r.config.source,
        r.config.sea_states.len(),
        r.config.seeds,
        r.config.duration_s,
        r.config.sn_curve,
        crate::output::format_sig(r.config.area_m2, 4),
        r.config.scf,
        crate::output::format_sig(r.config.thickness_factor, 4)
    );
    let mut t = TextTable::new(&[
        "Hs [m]",
        "Tp [s]",
        "probability",
        "damage mean",
        "damage std",
        "max tension [N]",
    ]);
    for s in &r.sea_states {
        let tmax = s
            .seeds
            .iter()
            .map(|t| t.tension_max)
            .fold(f64::NEG_INFINITY, f64::max);
        t.row(vec![
            format_number(s.state.hs),
            format_number(s.state.tp),
            format_number(s.state.probability),
            crate::output::format_sig(s.damage_mean, 5),
            crate::output::format_sig(s.damage_std, 5),
            crate::output::format_sig(tmax, 7),
        ]);
    }
    print!("{}", t.render());
    println!(
        "\nannual damage {}, life {} years; DFF {} x design life {} years: {}",
        crate::output::format_sig(r.check.annual_damage, 5),
        if r.check.life_years.is_finite() {
            crate::output::format_sig(r.check.life_years, 5)
        } else {
            "unbounded".to_string()
        },
        r.check.dff,
        r.check.design_life_years,
        if r.check.passes { "passes" } else { "FAILS" }
    );
    println!(
        "{} records, {} records per core-minute",
        r.records,
        format_number(per_core_minute(r.records, core_seconds).round())
    );
}

/// `tlp-surge fatigue merge`.
fn run_merge(m: MergeArgs) -> Result<()> {
    let mut shards = Vec::with_capacity(m.shards.len());
    for p in &m.shards {
        let text = std::fs::read_to_string(p)
            .map_err(|e| usage(format!("cannot read shard {}: {e}", p.display())))?;
        let value: Value = serde_json::from_str(&text)
            .map_err(|e| usage(format!("{} is not a shard file: {e}", p.display())))?;
        if let Some(format) = value.get("format").and_then(Value::as_str) {
            if format != SHARD_FORMAT {
                return Err(usage(format!(
                    "{}: shard format `{format}`, expected `{SHARD_FORMAT}` (a shard of another \
                     tlp-surge version: rerun it with this one)",
                    p.display()
                )));
            }
        }
        let doc: ShardFile = serde_json::from_value(value)
            .map_err(|e| usage(format!("{} is not a shard file: {e}", p.display())))?;
        shards.push(doc);
    }
    if shards.first().is_some_and(|s| s.config.planar.is_some()) {
        let (result, core_seconds) =
            tlp_surge::fatigue::planar_study::merge_planar_shards(&shards)?;
        let doc = planar_json(&result, core_seconds, None);
        let step_note = tlp_surge::fatigue::planar_study::step_note(&shards[0].config);
        if m.json {
            return print_json(&doc);
        }
        print_tables(&result.worst().result, core_seconds);
        print_tendons(&result);
        if let Some(c) = step_note {
            println!("note: {c}");
        }
        return Ok(());
    }
    let (result, core_seconds) = merge_shards(&shards)?;
    let doc = result_json(&result, core_seconds, None);
    if m.json {
        return print_json(&doc);
    }
    print_tables(&result, core_seconds);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 17 item 2: of two runs writing the same shard, the one that finishes second is
    /// refused and the first one's file is kept, even when the target appears between the
    /// check and the commit (a rename there replaced it: one result lost, both runs exit 0).
    #[test]
    fn a_shard_file_that_appeared_meanwhile_is_never_replaced() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("shard-0-of-2.json");
        let tmp = dir.path().join(".shard-0-of-2.json.tmp");
        std::fs::write(&tmp, "second").unwrap();
        std::fs::write(&file, "first").unwrap();
        let e = create_from(&tmp, &file, "second").unwrap_err();
        assert!(e.downcast_ref::<UsageError>().is_some(), "{e:#}");
        assert!(
            format!("{e:#}").contains("written by another run meanwhile"),
            "{e:#}"
        );
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "first");
        // A dangling link that appeared meanwhile is kept too.
        #[cfg(unix)]
        {
            std::fs::remove_file(&file).unwrap();
            std::os::unix::fs::symlink(dir.path().join("nowhere"), &file).unwrap();
            assert!(create_from(&tmp, &file, "second").is_err());
            assert!(std::fs::symlink_metadata(&file)
                .unwrap()
                .file_type()
                .is_symlink());
            std::fs::remove_file(&file).unwrap();
        }
        // Nothing there: created with the content.
        create_from(&tmp, &file, "second").unwrap();
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "second");
    }
}
