//! The WAMIT `.3` file: wave excitation per unit wave amplitude, per period and heading.
//!
//! Each line is `PER BETA I Mod(Xbar) Pha(Xbar) Re(Xbar) Im(Xbar)`, BETA the heading [deg] (the
//! direction the waves travel to, 0 = towards +x), the phase in degrees, e^{iωt} convention
//! relative to the wave elevation at the origin (Capytaine's `export_wamit_3` conjugates its
//! e^{−iωt} forces to this convention). Dimensional values (WAMIT manual):
//!
//! X_i = ρ g L^m Xbar_i,  m = 2 for forces (DOFs 1-3), 3 for moments (DOFs 4-6).
//!
//! Re and Im are used (Mod and Pha are their polar form). The planar model's waves travel
//! along +x: heading 0 is used when the file has it (also written 360 or −360), otherwise the
//! two headings nearest either side of 0 are interpolated linearly in the heading (complex
//! values). Lines with PER ≤ 0 (limits) are skipped. DOFs 1, 3, 5 are required at every
//! period; 2, 4, 6 are read and ignored.

use super::lines::{self, Line};
use super::PotentialError;
use crate::sea::Complex64;
use std::f64::consts::PI;

/// Excitation per unit amplitude from a `.3` file (surge [N/m], heave [N/m], pitch [N m/m]).
#[derive(Debug, Clone, PartialEq)]
pub struct Excitation {
    /// Frequencies ω [rad/s], ascending.
    pub omega: Vec<f64>,
    /// X(ω) at each frequency.
    pub force: Vec<[Complex64; 3]>,
    /// The headings used [deg]: (β, β) for heading 0, else the two interpolated.
    pub headings_deg: (f64, f64),
}

fn wrap(beta: f64) -> f64 {
    let b = beta.rem_euclid(360.0);
    if b > 180.0 {
        b - 360.0
    } else {
        b
    }
}

/// Reads a `.3` file with length scale `ulen` [m], density `rho` [kg/m³], gravity `g` [m/s²].
///
/// # Errors
/// [`PotentialError`] naming the file (and line): unreadable, not numbers, a line without 7
/// numbers, a DOF outside 1..6, a DOF given twice for a period and heading, a missing DOF 1, 3
/// or 5, no heading at or either side of 0, periods out of order or split, fewer than two.
pub fn read(path: &str, ulen: f64, rho: f64, g: f64) -> Result<Excitation, PotentialError> {
    let ls = lines::read(path)?;
    parse(path, &ls, ulen, rho, g)
}

/// As [`read`], from parsed lines.
///
/// # Errors
/// As [`read`].
pub fn parse(
    path: &str,
    ls: &[Line],
    ulen: f64,
    rho: f64,
    g: f64,
) -> Result<Excitation, PotentialError> {
    for l in ls {
        if l.values.len() != 7 {
            return Err(PotentialError::Line {
                path: path.into(),
                line: l.number,
                message: format!(
                    "{} numbers: a .3 line has 7 (PER BETA I Mod Pha Re Im)",
                    l.values.len()
                ),
            });
        }
    }
    let mut rows: Vec<(f64, [Complex64; 3])> = Vec::new();
    let mut used = (0.0, 0.0);
    for (per, bl) in lines::blocks(path, ls)? {
        if per <= 0.0 {
            continue;
        }
        // heading -> per-DOF values
        let mut heads: Vec<(f64, [Option<Complex64>; 3], usize)> = Vec::new();
        for l in &bl {
            let beta = wrap(l.values[1]);
            let i = lines::dof(path, l.number, l.values[2])?;
            let Some(pi) = lines::planar(i) else {
                continue;
            };
            let m = 2 + i32::from(lines::rotation(i));
            let x = Complex64::new(l.values[5], l.values[6]) * (rho * g * ulen.powi(m));
            let h = match heads.iter().position(|h| (h.0 - beta).abs() < 1e-9) {
                Some(k) => k,
                None => {
                    heads.push((beta, [None; 3], l.number));
                    heads.len() - 1
                }
            };
            if heads[h].1[pi].is_some() {
                return Err(PotentialError::Line {
                    path: path.into(),
                    line: l.number,
                    message: format!("DOF {i} given twice for period {per} s, heading {beta} deg"),
                });
            }
            heads[h].1[pi] = Some(x);
        }
        let first = bl[0].number;
        let full =
            |h: &(f64, [Option<Complex64>; 3], usize)| -> Result<[Complex64; 3], PotentialError> {
                let mut o = [Complex64::new(0.0, 0.0); 3];
                for (k, v) in h.1.iter().enumerate() {
                    o[k] = v.ok_or_else(|| PotentialError::Line {
                        path: path.into(),
                        line: h.2,
                        message: format!(
                            "no DOF {} for period {per} s, heading {} deg (DOFs 1, 3 and 5 are \
                         required)",
                            [1, 3, 5][k],
                            h.0
                        ),
                    })?;
                }
                Ok(o)
            };
        let x = if let Some(h) = heads.iter().find(|h| h.0.abs() < 1e-9) {
            used = (h.0, h.0);
            full(h)?
        } else {
            let below = heads
                .iter()
                .filter(|h| h.0 < 0.0)
                .max_by(|a, b| a.0.total_cmp(&b.0));
            let above = heads
                .iter()
                .filter(|h| h.0 > 0.0)
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let (Some(lo), Some(hi)) = (below, above) else {
                return Err(PotentialError::Line {
                    path: path.into(),
                    line: first,
                    message: format!(
                        "no heading 0 deg for period {per} s and none on both sides of it to \
                         interpolate (headings: {:?} deg)",
                        heads.iter().map(|h| h.0).collect::<Vec<_>>()
                    ),
                });
            };
            let (xl, xh) = (full(lo)?, full(hi)?);
            let t = -lo.0 / (hi.0 - lo.0);
            used = (lo.0, hi.0);
            [0, 1, 2].map(|k| xl[k] * (1.0 - t) + xh[k] * t)
        };
        rows.push((2.0 * PI / per, x));
    }
    if rows.len() < 2 {
        return Err(PotentialError::File {
            path: path.into(),
            message: format!(
                "{} positive period(s): at least 2 are needed to interpolate",
                rows.len()
            ),
        });
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(Excitation {
        omega: rows.iter().map(|r| r.0).collect(),
        force: rows.iter().map(|r| r.1).collect(),
        headings_deg: used,
    })
}
