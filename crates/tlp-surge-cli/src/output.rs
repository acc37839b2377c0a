//! Writing results: output folders built in a temporary sibling and renamed into place, so a
//! failed run leaves nothing half-written and an existing result is never replaced silently.

use anyhow::{bail, Context, Result};
use std::fs;
use std::path::{Path, PathBuf};

use crate::UsageError;

/// An output folder under construction. Files go into a hidden temporary sibling of the target;
/// [`OutputDir::commit`] renames it into place. Dropping it without committing removes it.
pub struct OutputDir {
    target: PathBuf,
    staging: PathBuf,
    force: bool,
    flag: &'static str,
    committed: bool,
}

impl OutputDir {
    /// Prepares to write `target`. Refuses an existing non-empty folder (or a file) unless
    /// `force` (the flag named `flag` in messages); the check is repeated at commit time.
    pub fn create(target: &Path, force: bool, flag: &'static str) -> Result<Self> {
        check_target(target, force, flag)?;
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "out".to_string());
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !parent.is_dir() {
            return Err(UsageError(format!(
                "invalid --out = {}: parent folder {} does not exist",
                target.display(),
                parent.display()
            ))
            .into());
        }
        let staging = parent.join(format!(".{name}.tmp-{}", std::process::id()));
        if staging.exists() {
            fs::remove_dir_all(&staging)
                .with_context(|| format!("removing stale {}", staging.display()))?;
        }
        fs::create_dir(&staging).with_context(|| format!("creating {}", staging.display()))?;
        Ok(Self {
            target: target.to_path_buf(),
            staging,
            force,
            flag,
            committed: false,
        })
    }

    /// Writes one file (relative name) into the staging folder.
    pub fn write(&self, name: &str, bytes: impl AsRef<[u8]>) -> Result<()> {
        let path = self.staging.join(name);
        if let Some(dir) = path.parent() {
            fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        fs::write(&path, bytes).with_context(|| format!("writing {}", path.display()))
    }

    /// Moves the finished folder into place, replacing an old one only when forced.
    pub fn commit(mut self) -> Result<PathBuf> {
        check_target(&self.target, self.force, self.flag)?;
        if self.target.exists() {
            let old = self.staging.with_extension("old");
            fs::rename(&self.target, &old)
                .with_context(|| format!("moving aside {}", self.target.display()))?;
            fs::rename(&self.staging, &self.target)
                .with_context(|| format!("renaming into {}", self.target.display()))?;
            if old.is_dir() {
                fs::remove_dir_all(&old).ok();
            } else {
                fs::remove_file(&old).ok();
            }
        } else {
            fs::rename(&self.staging, &self.target)
                .with_context(|| format!("renaming into {}", self.target.display()))?;
        }
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed {
            fs::remove_dir_all(&self.staging).ok();
        }
    }
}

fn check_target(target: &Path, force: bool, flag: &str) -> Result<()> {
    if target.is_file() && !force {
        bail!(UsageError(format!(
            "invalid --out = {}: it is a file; pass {flag} to replace it",
            target.display()
        )));
    }
    if target.is_dir() && !force {
        let non_empty = fs::read_dir(target)
            .with_context(|| format!("reading {}", target.display()))?
            .next()
            .is_some();
        if non_empty {
            bail!(UsageError(format!(
                "invalid --out = {}: folder exists and is not empty; pass {flag} to replace it",
                target.display()
            )));
        }
    }
    Ok(())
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

/// Shortest round-trip formatting of a float (Rust's `{}` for f64), empty for NaN.
pub fn format_number(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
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
