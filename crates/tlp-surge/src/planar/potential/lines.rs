//! The numeric lines of a WAMIT output file: whitespace-separated numbers, Fortran `D`
//! exponents accepted, blank lines skipped, 1-based line numbers kept for the messages.

use super::PotentialError;

/// One numeric line: its 1-based number and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Line number (1-based).
    pub number: usize,
    /// The numbers on it.
    pub values: Vec<f64>,
}

/// Reads `path` into numeric lines.
///
/// # Errors
/// [`PotentialError::Io`] when the file cannot be read; [`PotentialError::Line`] naming the
/// line and the token that is not a number, or a non-finite value.
pub fn read(path: &str) -> Result<Vec<Line>, PotentialError> {
    let text = std::fs::read_to_string(path).map_err(|e| PotentialError::Io {
        path: path.to_string(),
        message: e.to_string(),
    })?;
    parse(path, &text)
}

/// Parses `text` (named `path` in messages) into numeric lines.
///
/// # Errors
/// As [`read`].
pub fn parse(path: &str, text: &str) -> Result<Vec<Line>, PotentialError> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let number = i + 1;
        let mut values = Vec::new();
        for tok in raw.split_whitespace() {
            let v: f64 =
                tok.replace(['D', 'd'], "E")
                    .parse()
                    .map_err(|_| PotentialError::Line {
                        path: path.to_string(),
                        line: number,
                        message: format!("`{tok}` is not a number"),
                    })?;
            if !v.is_finite() {
                return Err(PotentialError::Line {
                    path: path.to_string(),
                    line: number,
                    message: format!("non-finite value `{tok}`"),
                });
            }
            values.push(v);
        }
        if !values.is_empty() {
            out.push(Line { number, values });
        }
    }
    Ok(out)
}

/// A WAMIT DOF index (1..6) from a value, or an error naming the line.
pub fn dof(path: &str, line: usize, v: f64) -> Result<usize, PotentialError> {
    let i = v.round();
    if (v - i).abs() > 0.0 || !(1.0..=6.0).contains(&i) {
        return Err(PotentialError::Line {
            path: path.to_string(),
            line,
            message: format!("DOF index {v} is not an integer from 1 to 6"),
        });
    }
    Ok(i as usize)
}

/// The planar index (surge 0, heave 1, pitch 2) of WAMIT DOF `i`, None for sway, roll, yaw.
pub fn planar(i: usize) -> Option<usize> {
    match i {
        1 => Some(0),
        3 => Some(1),
        5 => Some(2),
        _ => None,
    }
}

/// Whether WAMIT DOF `i` is a rotation (4, 5, 6).
pub fn rotation(i: usize) -> bool {
    i >= 4
}

/// Groups consecutive lines by their first value (the period), checking that a period's
/// lines are contiguous and that the periods are strictly monotonic (either way) across the
/// groups with a positive period. Returns (period, lines) per group in file order.
///
/// # Errors
/// [`PotentialError::Line`] for a period that comes back after other periods, or out of order.
pub fn blocks<'a>(
    path: &str,
    lines: &'a [Line],
) -> Result<Vec<(f64, Vec<&'a Line>)>, PotentialError> {
    let mut out: Vec<(f64, Vec<&Line>)> = Vec::new();
    for l in lines {
        let per = l.values[0];
        match out.last_mut() {
            Some((p, v)) if p.to_bits() == per.to_bits() => v.push(l),
            _ => {
                if out.iter().any(|(p, _)| p.to_bits() == per.to_bits()) {
                    return Err(PotentialError::Line {
                        path: path.to_string(),
                        line: l.number,
                        message: format!(
                            "period {per} s comes again after other periods (each period's \
                             lines must be together)"
                        ),
                    });
                }
                out.push((per, vec![l]));
            }
        }
    }
    let regular: Vec<(f64, usize)> = out
        .iter()
        .filter(|(p, _)| *p > 0.0)
        .map(|(p, v)| (*p, v[0].number))
        .collect();
    if regular.len() >= 2 {
        let up = regular[1].0 > regular[0].0;
        for w in regular.windows(2) {
            if (w[1].0 > w[0].0) != up {
                return Err(PotentialError::Line {
                    path: path.to_string(),
                    line: w[1].1,
                    message: format!(
                        "period {} s out of order: the periods {} from {} s but the previous \
                         one is {} s",
                        w[1].0,
                        if up { "increase" } else { "decrease" },
                        regular[0].0,
                        w[0].0
                    ),
                });
            }
        }
    }
    Ok(out)
}
