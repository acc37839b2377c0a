//! Writing results: the one place that decides where output folders go and when an existing one
//! may be replaced. Every command that writes a folder uses [`OutputDir`].
//!
//! # Rules
//!
//! - A folder is built in a hidden temporary sibling `.NAME.tmp-PID` and moved into place in one
//!   atomic step when complete, so a failed or killed run never leaves a half-written folder.
//! - Every folder tlp-surge writes holds a marker file, [`MARKER`], naming the command that wrote
//!   it. Only such folders are ever replaced; a non-empty folder without the marker (user data,
//!   the working directory, a folder of an older tlp-surge) is refused, **even with
//!   `--force`/`--overwrite`**. An empty folder is used as if it did not exist. A file is refused.
//! - [`Replace::SameCommand`] (`paper`): a folder written by the same command is replaced without
//!   asking, so rerunning a command just works; a folder of another command needs the flag.
//!   [`Replace::WithFlag`] (`free`, `forced`): any earlier result needs the flag
//!   (`--overwrite`).
//! - `--out` naming a symbolic link (dangling or not) is refused: the link would be replaced by a
//!   real folder, or followed to a place the user did not name. Pass the link's target instead.
//! - The marker lists every file the run wrote. A folder holding anything else (a user's
//!   `notes.md`, a folder `mydata/`, or anything in a folder whose marker lists no files) is
//!   refused with the flag too (exit 2, naming the foreign entries): replacing it would delete
//!   them. A folder the tool wrote and nobody added to is replaced as the rules above say.
//! - The folder that holds the working directory is refused.
//! - Everything is checked in [`OutputDir::create`], before computing, and again at commit.
//!
//! # Atomicity
//!
//! On Linux the commit is `renameat2(2)`: `RENAME_NOREPLACE` to create (so of two runs started
//! together exactly one wins and the other is refused, never silently replaced) and
//! `RENAME_EXCHANGE` to replace (the old folder and the new one swap in one step; the old one is
//! then deleted, and a kill in between leaves the old folder in the run's temporary sibling,
//! which the next run cleans). The `rustix` crate gives a safe wrapper for the system call
//! (the workspace forbids `unsafe`). Where the OS or the file system lacks `renameat2` (other
//! systems, some network file systems) the check and the rename are done under a lock file
//! `.NAME.lock` created with `O_EXCL`; a replaced folder is moved aside to `.NAME.old-PID` first,
//! and the next run restores it (if the new one never arrived) or deletes it.
//!
//! The environment variable `TLP_SURGE_RENAME_FALLBACK` (any value) forces the lock-file
//! scheme; the tests use it to check both.
//!
//! Temporary siblings, moved-aside folders and lock files of runs whose process is gone (and
//! that carry the marker) are cleaned by the next run on the same target.

use anyhow::{Context, Result};
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use crate::UsageError;

/// Name of the marker file in every folder tlp-surge writes. It holds one JSON object:
/// `{"tool": "tlp-surge", "command": "paper", "version": "0.1.0", "files": [...]}`, `files`
/// listing every file the run wrote (paths relative to the folder, `/`-separated).
pub const MARKER: &str = ".tlp-surge-output";

/// When an existing tlp-surge folder may be replaced.
#[derive(Debug, Clone, Copy)]
pub enum Replace {
    /// A folder written by the same command is replaced without asking; one written by another
    /// command needs the flag `flag` (`given`: whether the user passed it).
    SameCommand {
        /// The flag as the user types it, e.g. `--force`.
        flag: &'static str,
        /// Whether it was passed.
        given: bool,
    },
    /// Any existing tlp-surge folder needs the flag.
    WithFlag {
        /// The flag as the user types it, e.g. `--overwrite`.
        flag: &'static str,
        /// Whether it was passed.
        given: bool,
    },
}

/// What is at the target path.
#[derive(Debug)]
enum Found {
    Missing,
    EmptyDir,
    /// A tlp-surge folder, the command that wrote it ("" when the marker is unreadable) and
    /// what it holds that the tool did not write (a few entries; empty when none).
    Ours(String, Vec<String>),
}

/// How many foreign entries a refusal names.
const FOREIGN_LISTED: usize = 5;

/// What the commit does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Action {
    Create,
    Replace,
}

/// An output folder under construction. Files go into a hidden temporary sibling of the target;
/// [`OutputDir::commit`] moves it into place. Dropping it without committing removes it.
pub struct OutputDir {
    target: PathBuf,
    parent: PathBuf,
    name: String,
    staging: PathBuf,
    command: &'static str,
    replace: Replace,
    committed: bool,
    /// The files written so far (relative names), listed in the marker at commit.
    written: std::sync::Mutex<Vec<String>>,
}

impl OutputDir {
    /// Prepares to write `target` for `command` (e.g. "paper"): checks that the target may be
    /// written under the rules of the module documentation, cleans stale temporary siblings of
    /// earlier killed runs, and creates the staging folder with the marker.
    ///
    /// # Errors
    /// A [`UsageError`] (exit status 2) naming `--out` for every refusal; I/O failures otherwise.
    pub fn create(target: &Path, command: &'static str, replace: Replace) -> Result<Self> {
        // `.`, `..`, `dir/..`: the folder they name, so that the rules below see it.
        let resolved;
        let target = if target.file_name().is_none() {
            resolved = fs::canonicalize(target).unwrap_or_else(|_| target.to_path_buf());
            resolved.as_path()
        } else {
            target
        };
        let name = match target.file_name() {
            Some(n)
                if target
                    .components()
                    .next_back()
                    .is_some_and(|c| matches!(c, std::path::Component::Normal(_))) =>
            {
                n.to_string_lossy().into_owned()
            }
            _ => {
                return Err(usage(
                    target,
                    "must name a folder (its last component cannot be `.`, `..` or `/`)",
                ))
            }
        };
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        match fs::metadata(&parent) {
            Ok(m) if m.is_dir() => {}
            Ok(_) => {
                return Err(usage(
                    target,
                    &format!("{} is a file, not a folder", parent.display()),
                ))
            }
            Err(_) => {
                return Err(usage(
                    target,
                    &format!("parent folder {} does not exist", parent.display()),
                ))
            }
        }
        let mut out = Self {
            target: target.to_path_buf(),
            parent,
            name,
            staging: PathBuf::new(),
            command,
            replace,
            committed: false,
            written: std::sync::Mutex::new(Vec::new()),
        };
        out.clean_stale();
        let found = out.inspect()?;
        out.decide(&found)?;
        out.staging = out.sibling("tmp", std::process::id());
        if fs::symlink_metadata(&out.staging).is_ok() {
            // A leftover of an earlier process with our PID: remove it only if it is ours.
            if is_marked_dir(&out.staging) {
                fs::remove_dir_all(&out.staging)
                    .with_context(|| format!("removing stale {}", out.staging.display()))?;
            } else {
                anyhow::bail!(
                    "cannot stage {}: {} exists and was not written by tlp-surge",
                    target.display(),
                    out.staging.display()
                );
            }
        }
        fs::create_dir(&out.staging)
            .with_context(|| format!("creating {}", out.staging.display()))?;
        if let Err(e) = out.write_marker() {
            fs::remove_dir_all(&out.staging).ok();
            return Err(e);
        }
        Ok(out)
    }

    /// (Re)writes the marker with the files written so far.
    fn write_marker(&self) -> Result<()> {
        let mut files = self
            .written
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .clone();
        files.sort();
        files.dedup();
        let marker = serde_json::json!({
            "tool": "tlp-surge", "command": self.command, "version": env!("CARGO_PKG_VERSION"),
            "files": files,
        });
        let path = self.staging.join(MARKER);
        fs::write(&path, marker.to_string() + "\n")
            .with_context(|| format!("writing {}", path.display()))
    }

    fn record(&self, name: &str) {
        self.written
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .push(name.replace('\\', "/"));
    }

    /// Writes one file (relative name) into the staging folder.
    pub fn write(&self, name: &str, bytes: impl AsRef<[u8]>) -> Result<()> {
        self.record(name);
        let path = self.staging.join(name);
        if let Some(dir) = path.parent() {
            fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        fs::write(&path, bytes).with_context(|| format!("writing {}", path.display()))
    }

    /// Writes one file (relative name) into the staging folder through a buffered writer, so
    /// that a large table is streamed to disk instead of being built in memory first: `fill`
    /// writes the contents (e.g. with a [`CsvWriter`]).
    pub fn write_with(
        &self,
        name: &str,
        fill: impl FnOnce(&mut dyn io::Write) -> io::Result<()>,
    ) -> Result<()> {
        self.record(name);
        let path = self.staging.join(name);
        if let Some(dir) = path.parent() {
            fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        let file =
            fs::File::create(&path).with_context(|| format!("creating {}", path.display()))?;
        let mut writer = io::BufWriter::with_capacity(1 << 16, file);
        fill(&mut writer)
            .and_then(|()| io::Write::flush(&mut writer))
            .with_context(|| format!("writing {}", path.display()))
    }

    /// Moves the finished folder into place in one atomic step (see the module documentation),
    /// re-checking the target first.
    ///
    /// # Errors
    /// A [`UsageError`] when the target changed while computing into something that may not be
    /// replaced (e.g. another run wrote it first); I/O failures otherwise.
    pub fn commit(mut self) -> Result<PathBuf> {
        self.write_marker()?;
        // A few attempts: the target may change between the check and the rename (another run);
        // each attempt re-checks, and the rename itself never replaces what was not checked.
        for _ in 0..5 {
            let found = self.inspect()?;
            let action = self.decide(&found)?;
            if let Found::EmptyDir = found {
                // An empty folder is used as if absent; if it filled up meanwhile, this fails
                // and the rename below refuses.
                fs::remove_dir(&self.target).ok();
            }
            let done = match atomic::commit(&self, action)? {
                atomic::Outcome::Done => true,
                atomic::Outcome::Raced => false,
            };
            if done {
                self.committed = true;
                return Ok(self.target.clone());
            }
        }
        Err(usage(
            &self.target,
            "keeps changing while this run tries to write it (another run?); nothing was written",
        ))
    }

    /// `.NAME.KIND-PID` beside the target.
    fn sibling(&self, kind: &str, pid: u32) -> PathBuf {
        self.parent.join(format!(".{}.{kind}-{pid}", self.name))
    }

    /// What is at the target; refuses what is never written over.
    fn inspect(&self) -> Result<Found> {
        let meta = match fs::symlink_metadata(&self.target) {
            Ok(m) => m,
            Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(Found::Missing),
            Err(e) => return Err(e).with_context(|| format!("reading {}", self.target.display())),
        };
        if meta.file_type().is_symlink() {
            return Err(usage(
                &self.target,
                "is a symbolic link; tlp-surge writes only real folders: pass the link's target \
                 instead",
            ));
        }
        if !meta.is_dir() {
            return Err(usage(
                &self.target,
                "is a file, not a folder; it is never replaced: choose another --out",
            ));
        }
        if let (Ok(cwd), Ok(target)) = (
            std::env::current_dir().and_then(fs::canonicalize),
            fs::canonicalize(&self.target),
        ) {
            if cwd.starts_with(&target) {
                return Err(usage(
                    &self.target,
                    "holds the working directory; it is never replaced: choose another --out",
                ));
            }
        }
        if let Some(command) = marker_command(&self.target) {
            return Ok(Found::Ours(command, foreign_entries(&self.target)));
        }
        let empty = fs::read_dir(&self.target)
            .with_context(|| format!("reading {}", self.target.display()))?
            .next()
            .is_none();
        if empty {
            Ok(Found::EmptyDir)
        } else {
            Err(usage(
                &self.target,
                &format!(
                    "folder exists, is not empty and was not written by tlp-surge (no {MARKER} \
                     marker); it is never replaced, not even with --force/--overwrite: choose \
                     another --out or remove it yourself"
                ),
            ))
        }
    }

    /// Whether the target may be written, and how.
    fn decide(&self, found: &Found) -> Result<Action> {
        let Found::Ours(command, foreign) = found else {
            return Ok(Action::Create);
        };
        let (flag, given, same) = match self.replace {
            Replace::SameCommand { flag, given } => (flag, given, command == self.command),
            Replace::WithFlag { flag, given } => (flag, given, false),
        };
        if (same || given) && !foreign.is_empty() {
            return Err(usage(
                &self.target,
                &format!(
                    "holds files tlp-surge did not write ({}); replacing the folder would \
                     delete them: move them out or choose another --out",
                    foreign.join(", ")
                ),
            ));
        }
        if same || given {
            return Ok(Action::Replace);
        }
        let by = if command.is_empty() {
            "tlp-surge".to_string()
        } else {
            format!("`tlp-surge {command}`")
        };
        Err(usage(
            &self.target,
            &format!("holds an earlier result written by {by}; pass {flag} to replace it"),
        ))
    }

    /// Removes temporary siblings, moved-aside folders and lock files left by runs whose process
    /// is gone; restores a moved-aside folder whose replacement never arrived.
    fn clean_stale(&self) {
        let Ok(entries) = fs::read_dir(&self.parent) else {
            return;
        };
        let own = std::process::id();
        for entry in entries.flatten() {
            let file_name = entry.file_name();
            let file_name = file_name.to_string_lossy();
            let Some(rest) = file_name.strip_prefix(&format!(".{}.", self.name)) else {
                continue;
            };
            let Some((kind, pid)) = rest.split_once('-') else {
                continue;
            };
            let Ok(pid) = pid.parse::<u32>() else {
                continue;
            };
            if pid == own || process_alive(pid) {
                continue;
            }
            let path = entry.path();
            match kind {
                "tmp" if is_marked_dir(&path) => {
                    fs::remove_dir_all(&path).ok();
                }
                "old" if is_marked_dir(&path) => {
                    if fs::symlink_metadata(&self.target).is_err() {
                        fs::rename(&path, &self.target).ok();
                    } else {
                        fs::remove_dir_all(&path).ok();
                    }
                }
                _ => {}
            }
        }
        let lock = self.parent.join(format!(".{}.lock", self.name));
        if let Ok(text) = fs::read_to_string(&lock) {
            if let Ok(pid) = text.trim().parse::<u32>() {
                if pid != own && !process_alive(pid) {
                    fs::remove_file(&lock).ok();
                }
            }
        }
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed && !self.staging.as_os_str().is_empty() {
            fs::remove_dir_all(&self.staging).ok();
        }
    }
}

/// A refusal naming `--out`.
fn usage(target: &Path, why: &str) -> anyhow::Error {
    UsageError(format!("invalid --out = {}: {why}", target.display())).into()
}

/// The command recorded in a folder's marker: `Some("")` when the marker is there but
/// unreadable, `None` without a marker.
fn marker_command(dir: &Path) -> Option<String> {
    let path = dir.join(MARKER);
    if !fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
        return None;
    }
    let text = fs::read_to_string(&path).unwrap_or_default();
    let value: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
    Some(
        value["command"]
            .as_str()
            .map(str::to_string)
            .unwrap_or_default(),
    )
}

/// The entries of a tlp-surge folder that its marker does not list as written by the tool
/// (relative paths, a folder with a trailing `/`; at most [`FOREIGN_LISTED`] and `...`). A
/// marker without a `files` list (an older tlp-surge) lists nothing: everything is foreign.
fn foreign_entries(dir: &Path) -> Vec<String> {
    let text = fs::read_to_string(dir.join(MARKER)).unwrap_or_default();
    let value: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
    let Some(files) = value["files"].as_array() else {
        return vec![format!(
            "any: its {MARKER} lists no files (an older tlp-surge or an unreadable marker)"
        )];
    };
    let listed: std::collections::BTreeSet<String> = files
        .iter()
        .filter_map(|v| v.as_str().map(str::to_string))
        .collect();
    let mut out = Vec::new();
    walk_foreign(dir, "", &listed, &mut out);
    out
}

fn walk_foreign(
    dir: &Path,
    prefix: &str,
    listed: &std::collections::BTreeSet<String>,
    out: &mut Vec<String>,
) {
    let Ok(entries) = fs::read_dir(dir) else {
        out.push(format!("{prefix}(unreadable)"));
        return;
    };
    let mut names: Vec<(String, bool)> = entries
        .flatten()
        .map(|e| {
            let is_dir = e.file_type().is_ok_and(|t| t.is_dir());
            (e.file_name().to_string_lossy().into_owned(), is_dir)
        })
        .collect();
    names.sort();
    for (name, is_dir) in names {
        if out.len() > FOREIGN_LISTED {
            return;
        }
        let rel = format!("{prefix}{name}");
        if prefix.is_empty() && name == MARKER {
            continue;
        }
        if is_dir {
            let sub = format!("{rel}/");
            if listed.iter().any(|f| f.starts_with(&sub)) {
                walk_foreign(&dir.join(&name), &sub, listed, out);
            } else {
                out.push(sub);
            }
        } else if !listed.contains(&rel) {
            out.push(rel);
        }
    }
    if out.len() > FOREIGN_LISTED {
        out.truncate(FOREIGN_LISTED);
        out.push("...".to_string());
    }
}

/// A real folder (not a link) holding the marker.
fn is_marked_dir(path: &Path) -> bool {
    fs::symlink_metadata(path).is_ok_and(|m| m.is_dir()) && marker_command(path).is_some()
}

/// Whether a process with this id exists (signal 0). Without a way to tell, assume it does, so
/// nothing of a live run is ever removed.
fn process_alive(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Some(pid) = i32::try_from(pid)
            .ok()
            .and_then(rustix::process::Pid::from_raw)
        else {
            return true;
        };
        !matches!(
            rustix::process::test_kill_process(pid),
            Err(rustix::io::Errno::SRCH)
        )
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// The commit's atomic step.
mod atomic {
    use super::{fs, io, is_marked_dir, Action, OutputDir};
    use anyhow::{Context, Result};
    use std::path::Path;

    /// Set (to anything) in the environment, the commit uses the lock-file fallback even where
    /// `renameat2` is available, so that the fallback is tested too.
    pub const FALLBACK_ENV: &str = "TLP_SURGE_RENAME_FALLBACK";

    /// The result of one attempt.
    pub enum Outcome {
        /// The folder is in place.
        Done,
        /// The target changed between the check and the rename; nothing was changed.
        Raced,
    }

    pub fn commit(out: &OutputDir, action: Action) -> Result<Outcome> {
        // FALLBACK_ENV forces the lock-file scheme (for its tests on systems with renameat2).
        #[cfg(target_os = "linux")]
        if std::env::var_os(FALLBACK_ENV).is_none() {
            if let Some(result) = renameat2(out, action) {
                return result;
            }
        }
        // Not supported here: use the lock file.
        with_lock(out, action)
    }

    /// `renameat2` with NOREPLACE or EXCHANGE; `None` when the system or file system lacks it.
    #[cfg(target_os = "linux")]
    fn renameat2(out: &OutputDir, action: Action) -> Option<Result<Outcome>> {
        use rustix::fs::{renameat_with, RenameFlags, CWD};
        use rustix::io::Errno;
        let flags = match action {
            Action::Create => RenameFlags::NOREPLACE,
            Action::Replace => RenameFlags::EXCHANGE,
        };
        match renameat_with(CWD, &out.staging, CWD, &out.target, flags) {
            Ok(()) => {}
            Err(Errno::INVAL | Errno::NOSYS | Errno::OPNOTSUPP) => return None,
            // NOREPLACE: something appeared; EXCHANGE: the target vanished.
            Err(Errno::EXIST | Errno::NOTEMPTY | Errno::NOENT) => return Some(Ok(Outcome::Raced)),
            Err(e) => {
                return Some(Err(io::Error::from(e)).with_context(|| {
                    format!(
                        "renaming {} into {}",
                        out.staging.display(),
                        out.target.display()
                    )
                }))
            }
        }
        if action == Action::Replace {
            // The old folder is now at the staging path. If it is not a tlp-surge folder (the
            // target was swapped for user data after the check), swap back and refuse.
            if !is_marked_dir(&out.staging) || !super::foreign_entries(&out.staging).is_empty() {
                let back = renameat_with(CWD, &out.staging, CWD, &out.target, flags);
                return Some(match back {
                    Ok(()) => Ok(Outcome::Raced),
                    Err(e) => Err(io::Error::from(e)).context("restoring the target"),
                });
            }
            fs::remove_dir_all(&out.staging).ok();
        }
        Some(Ok(Outcome::Done))
    }

    /// The portable fallback: check and rename under a lock file.
    fn with_lock(out: &OutputDir, action: Action) -> Result<Outcome> {
        let lock = out.parent.join(format!(".{}.lock", out.name));
        let _guard = Lock::acquire(&lock)?;
        let exists = fs::symlink_metadata(&out.target).is_ok();
        match action {
            Action::Create if exists => return Ok(Outcome::Raced),
            Action::Create => {
                fs::rename(&out.staging, &out.target)
                    .with_context(|| format!("renaming into {}", out.target.display()))?;
            }
            Action::Replace => {
                if !is_marked_dir(&out.target) || !super::foreign_entries(&out.target).is_empty() {
                    return Ok(Outcome::Raced);
                }
                let old = out.sibling("old", std::process::id());
                fs::rename(&out.target, &old)
                    .with_context(|| format!("moving aside {}", out.target.display()))?;
                if let Err(e) = fs::rename(&out.staging, &out.target) {
                    fs::rename(&old, &out.target).ok();
                    return Err(e)
                        .with_context(|| format!("renaming into {}", out.target.display()));
                }
                fs::remove_dir_all(&old).ok();
            }
        }
        Ok(Outcome::Done)
    }

    /// A lock file holding the PID; removed on drop.
    struct Lock(std::path::PathBuf);

    impl Lock {
        fn acquire(path: &Path) -> Result<Self> {
            let start = std::time::Instant::now();
            loop {
                match fs::OpenOptions::new()
                    .write(true)
                    .create_new(true)
                    .open(path)
                {
                    Ok(mut f) => {
                        use std::io::Write;
                        let _ = writeln!(f, "{}", std::process::id());
                        return Ok(Self(path.to_path_buf()));
                    }
                    Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {
                        let stale = fs::read_to_string(path)
                            .ok()
                            .and_then(|t| t.trim().parse::<u32>().ok())
                            .is_some_and(|pid| !super::process_alive(pid));
                        if stale {
                            fs::remove_file(path).ok();
                        } else if start.elapsed() > std::time::Duration::from_secs(30) {
                            anyhow::bail!(
                                "{} is held by another run for more than 30 s; remove it if no \
                                 tlp-surge run is writing there",
                                path.display()
                            );
                        } else {
                            std::thread::sleep(std::time::Duration::from_millis(50));
                        }
                    }
                    Err(e) => {
                        return Err(e).with_context(|| format!("creating {}", path.display()))
                    }
                }
            }
        }
    }

    impl Drop for Lock {
        fn drop(&mut self) {
            fs::remove_file(&self.0).ok();
        }
    }
}

/// A CSV table built in memory: a header line, then rows of numbers formatted losslessly.
pub struct Csv {
    text: String,
}

impl Csv {
    /// Starts a table with the given column names (units belong in the names).
    pub fn new(header: &[&str]) -> Self {
        let mut text = header.join(",");
        text.push('\n');
        Self { text }
    }
    /// Appends a row of numbers.
    pub fn row(&mut self, values: &[f64]) {
        let mut first = true;
        for v in values {
            if !first {
                self.text.push(',');
            }
            first = false;
            self.text.push_str(&format_number(*v));
        }
        self.text.push('\n');
    }
    /// Appends a row of pre-formatted cells.
    pub fn row_text(&mut self, cells: &[String]) {
        self.text.push_str(&cells.join(","));
        self.text.push('\n');
    }
    /// The CSV text.
    pub fn into_string(self) -> String {
        self.text
    }
}

/// A CSV table streamed to a writer, row by row, formatted as [`Csv`] formats it (a header
/// line, then numbers by [`format_number`]).
pub struct CsvWriter<'a> {
    out: &'a mut dyn io::Write,
}

impl<'a> CsvWriter<'a> {
    /// Writes the header line (column names with their units).
    pub fn new(out: &'a mut dyn io::Write, header: &[&str]) -> io::Result<Self> {
        writeln!(out, "{}", header.join(","))?;
        Ok(Self { out })
    }

    /// Writes a row of numbers (an empty cell for a non-finite one, as [`format_number`]).
    pub fn row(&mut self, values: &[f64]) -> io::Result<()> {
        for (i, v) in values.iter().enumerate() {
            if i > 0 {
                self.out.write_all(b",")?;
            }
            if v.is_finite() {
                self.out.write_all(format_number(*v).as_bytes())?;
            }
        }
        self.out.write_all(b"\n")
    }
}

/// Shortest round-trip formatting of a float, empty for NaN and infinities: positional
/// (Rust's `{}`) for 1e-4 <= |v| < 1e15 and for 0, exponent notation (`{:e}`, e.g. `5.51e-32`,
/// `1.5e9`... from 1e15) outside, so that CSV cells of very small or large values stay short.
/// Both forms read back to the same bits.
pub fn format_number(v: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let a = v.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A float for text output, with `digits` significant digits (exponent notation below 1e-3
/// and from 1e7), `0` for zero, `-` for NaN and infinities. Files and JSON keep full precision.
pub fn format_sig(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return "-".to_string();
    }
    let a = v.abs();
    let digits = digits.max(1);
    if a == 0.0 {
        return "0".to_string();
    }
    if !(1e-3..1e7).contains(&a) {
        // 1.5e9, not 1.500000e9: the mantissa's trailing zeros say nothing
        let s = format!("{:.*e}", digits - 1, v);
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        return format!("{mantissa}e{exponent}");
    }
    let decimals = (digits as i32 - 1 - a.log10().floor() as i32).max(0) as usize;
    format!("{v:.decimals$}")
}

/// [`format_sig`] without the trailing zeros of a positional number: `1`, `0.5`, `0.1467785`,
/// for parameters quoted in a sentence (a table keeps [`format_sig`]'s aligned digits).
pub fn format_short(v: f64, digits: usize) -> String {
    let s = format_sig(v, digits);
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A plain-text table with right-aligned columns.
pub struct TextTable {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl TextTable {
    /// A table with these column titles.
    pub fn new(header: &[&str]) -> Self {
        Self {
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }
    /// Adds a row.
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }
    /// Renders the table.
    pub fn render(&self) -> String {
        let ncol = self.header.len();
        let mut width = vec![0usize; ncol];
        for row in std::iter::once(&self.header).chain(self.rows.iter()) {
            for (i, c) in row.iter().enumerate().take(ncol) {
                width[i] = width[i].max(c.chars().count());
            }
        }
        let mut out = String::new();
        let line = |out: &mut String, row: &Vec<String>| {
            for (i, c) in row.iter().enumerate().take(ncol) {
                if i > 0 {
                    out.push_str("  ");
                }
                let pad = width[i] - c.chars().count();
                out.push_str(&" ".repeat(pad));
                out.push_str(c);
            }
            out.push('\n');
        };
        line(&mut out, &self.header);
        let total: usize = width.iter().sum::<usize>() + 2 * (ncol.saturating_sub(1));
        out.push_str(&"-".repeat(total));
        out.push('\n');
        for r in &self.rows {
            line(&mut out, r);
        }
        out
    }
}

/// A byte count as an engineer reads it: `812 B`, `3.4 kB`, `77.3 MB`, `1.20 GB` (SI prefixes).
pub fn show_bytes(bytes: f64) -> String {
    if bytes < 1e3 {
        format!("{bytes:.0} B")
    } else if bytes < 1e6 {
        format!("{:.1} kB", bytes / 1e3)
    } else if bytes < 1e9 {
        format!("{:.1} MB", bytes / 1e6)
    } else {
        format!("{:.2} GB", bytes / 1e9)
    }
}

/// Total size [bytes] of the regular files directly in `dir` (0 for what cannot be read).
pub fn folder_bytes(dir: &Path) -> u64 {
    std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok()?.metadata().ok())
                .filter(|m| m.is_file())
                .map(|m| m.len())
                .sum()
        })
        .unwrap_or(0)
}

#[cfg(test)]
mod size_tests {
    use super::{format_number, format_short, format_sig, show_bytes};

    /// CSV numbers: positional in [1e-4, 1e15), exponent outside, every one read back to the
    /// same bits (issue 19.11: 0.0000000000000000000000000000000551 was written).
    #[test]
    fn format_number_uses_exponents_outside_1e_4_to_1e15_and_round_trips() {
        for (v, text) in [
            (5.51e-32, "5.51e-32"),
            (1.5e9, "1500000000"),
            (2.5e15, "2.5e15"),
            (0.000125, "0.000125"),
            (0.0, "0"),
            (-3.25e-7, "-3.25e-7"),
        ] {
            assert_eq!(format_number(v), text);
            assert_eq!(text.parse::<f64>().unwrap().to_bits(), v.to_bits());
        }
        assert_eq!(format_number(f64::NAN), "");
    }

    /// Text numbers with significant digits (issue 19.11).
    #[test]
    fn format_sig_rounds_to_significant_digits() {
        assert_eq!(format_sig(1.148698354997035, 4), "1.149");
        assert_eq!(format_sig(0.007142857142857143, 4), "0.007143");
        assert_eq!(format_sig(0.0000714, 3), "7.14e-5");
        assert_eq!(format_sig(3336.5789596220557, 4), "3337");
        assert_eq!(format_sig(0.146153, 3), "0.146");
        assert_eq!(format_sig(0.0, 3), "0");
        assert_eq!(format_sig(-0.0, 3), "0");
        assert_eq!(format_sig(7.5e10, 3), "7.5e10");
        assert_eq!(format_sig(1.5e9, 7), "1.5e9");
        assert_eq!(format_sig(1.767072e7, 7), "1.767072e7");
        assert_eq!(format_sig(f64::INFINITY, 3), "-");
        assert_eq!(format_short(1.0, 7), "1");
        assert_eq!(format_short(0.5, 7), "0.5");
        assert_eq!(format_short(0.1467785490198653, 7), "0.1467785");
        assert_eq!(format_short(6.1583171089268546e-6, 7), "6.158317e-6");
    }

    #[test]
    fn bytes_are_shown_with_si_prefixes() {
        assert_eq!(show_bytes(812.0), "812 B");
        assert_eq!(show_bytes(3_400.0), "3.4 kB");
        assert_eq!(show_bytes(77_300_000.0), "77.3 MB");
        assert_eq!(show_bytes(1.2e9), "1.20 GB");
    }
}
