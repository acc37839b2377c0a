//! Reading numeric input files of the fatigue commands: CSV tables (header optional) and 1-D
//! float64 `.npy` arrays.

use crate::UsageError;
use anyhow::Result;
use std::path::Path;

/// A numeric table: optional column names and rows of numbers (all rows the same width).
pub struct Table {
    /// Column names when the first line was a header.
    pub header: Option<Vec<String>>,
    /// Columns of numbers.
    pub columns: Vec<Vec<f64>>,
}

fn usage(msg: String) -> anyhow::Error {
    UsageError(msg).into()
}

/// Reads a CSV file: `#` comments and blank lines skipped; the first line is a header when one
/// of its fields is not a number; every other field must be a finite number.
pub fn read_csv(path: &Path) -> Result<Table> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| usage(format!("cannot read {}: {e}", path.display())))?;
    let mut header = None;
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let mut width = None;
    for (ln, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let parsed: Vec<Option<f64>> = fields.iter().map(|f| f.parse::<f64>().ok()).collect();
        if width.is_none() {
            width = Some(fields.len());
            columns = vec![Vec::new(); fields.len()];
            if parsed.iter().any(Option::is_none) {
                header = Some(fields.iter().map(|s| s.to_string()).collect());
                continue;
            }
        }
        let w = width.unwrap_or(0);
        if fields.len() != w {
            return Err(usage(format!(
                "{}:{}: {} fields, but the first line has {w}",
                path.display(),
                ln + 1,
                fields.len()
            )));
        }
        for (i, (f, p)) in fields.iter().zip(&parsed).enumerate() {
            match p {
                Some(v) if v.is_finite() => columns[i].push(*v),
                _ => {
                    return Err(usage(format!(
                        "{}:{}: field {} = `{f}` is not a finite number",
                        path.display(),
                        ln + 1,
                        i + 1
                    )))
                }
            }
        }
    }
    Ok(Table { header, columns })
}

/// Reads a 1-D little-endian float64 `.npy` array (format versions 1, 2 and 3).
pub fn read_npy(path: &Path) -> Result<Vec<f64>> {
    let bytes =
        std::fs::read(path).map_err(|e| usage(format!("cannot read {}: {e}", path.display())))?;
    let bad = |why: &str| {
        usage(format!(
            "{}: not a 1-D float64 .npy file: {why}",
            path.display()
        ))
    };
    if bytes.len() < 10 || &bytes[..6] != b"\x93NUMPY" {
        return Err(bad("no NUMPY magic"));
    }
    let major = bytes[6];
    let (len, start) = match major {
        1 => (u16::from_le_bytes([bytes[8], bytes[9]]) as usize, 10),
        2 | 3 if bytes.len() >= 12 => (
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        ),
        _ => return Err(bad(&format!("format version {major}"))),
    };
    let end = start + len;
    if bytes.len() < end {
        return Err(bad("truncated header"));
    }
    let header = String::from_utf8_lossy(&bytes[start..end]).replace(' ', "");
    if !(header.contains("'descr':'<f8'") || header.contains("'descr':'f8'")) {
        return Err(bad(&format!("dtype in {header} is not '<f8'")));
    }
    let shape = header
        .split("'shape':(")
        .nth(1)
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| bad("no shape"))?;
    let dims: Vec<&str> = shape.split(',').filter(|s| !s.is_empty()).collect();
    if dims.len() != 1 {
        return Err(bad(&format!("shape ({shape}) is not 1-D")));
    }
    let n: usize = dims[0].parse().map_err(|_| bad("shape not a number"))?;
    let data = &bytes[end..];
    if data.len() != 8 * n {
        return Err(bad(&format!(
            "{} data bytes for {n} float64 values",
            data.len()
        )));
    }
    Ok(data
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect())
}

/// Reads one series from a CSV column (by name, or index from 0) or a `.npy` file.
pub fn read_series(path: &Path, column: Option<&str>) -> Result<Vec<f64>> {
    let is_npy = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("npy"));
    if is_npy {
        if column.is_some() {
            return Err(usage(format!(
                "--column does not apply to the 1-D array {}",
                path.display()
            )));
        }
        return read_npy(path);
    }
    let table = read_csv(path)?;
    let ncol = table.columns.len();
    let index = match column {
        None if ncol <= 1 => 0,
        None => {
            let names = match &table.header {
                Some(h) => h.join(", "),
                None => format!("indices 0 to {}", ncol - 1),
            };
            return Err(usage(format!(
                "{} has {ncol} columns: choose one with --column NAME|INDEX ({names})",
                path.display()
            )));
        }
        Some(c) => {
            let by_name = table
                .header
                .as_ref()
                .and_then(|h| h.iter().position(|n| n == c));
            match (by_name, c.parse::<usize>()) {
                (Some(i), _) => i,
                (None, Ok(i)) if i < ncol => i,
                _ => {
                    let names = table
                        .header
                        .as_ref()
                        .map(|h| format!("names {}, or ", h.join(", ")))
                        .unwrap_or_default();
                    return Err(usage(format!(
                        "invalid --column = {c}: not a column of {}; use {names}an index from 0 \
                         to {}",
                        path.display(),
                        ncol.saturating_sub(1)
                    )));
                }
            }
        }
    };
    Ok(table.columns.into_iter().nth(index).unwrap_or_default())
}
