//! The WAMIT `.1` file: added mass and radiation damping per period.
//!
//! Each line is `PER I J Abar(I,J) Bbar(I,J)`; PER < 0 (WAMIT writes −1) is the zero-frequency
//! limit and PER = 0 the infinite-frequency limit, whose lines carry Abar only. Dimensional
//! values (WAMIT manual, "Definitions of nondimensional quantities"; Capytaine's
//! `export_wamit_1` writes the same):
//!
//! A_ij = ρ L^k Abar_ij,  B_ij = ρ ω L^k Bbar_ij,  k = 3 + (number of rotational DOFs among
//! i, j): 3 translation-translation, 4 translation-rotation, 5 rotation-rotation.
//!
//! Per period the diagonal pairs (1,1), (3,3), (5,5) are required; a missing off-diagonal pair
//! (WAMIT leaves out coefficients that vanish by symmetry) takes its transpose's value, or zero
//! when both are missing. DOFs 2, 4, 6 are read and ignored.

use super::lines::{self, Line};
use super::PotentialError;
use crate::planar::linalg::Mat3;
use std::f64::consts::PI;

/// Added mass and radiation damping from a `.1` file, dimensional (surge, heave, pitch).
#[derive(Debug, Clone, PartialEq)]
pub struct Radiation {
    /// Frequencies ω [rad/s], ascending.
    pub omega: Vec<f64>,
    /// A(ω) [kg, kg m, kg m²] at each frequency.
    pub added_mass: Vec<Mat3>,
    /// B(ω) [N s/m, N s, N m s] at each frequency.
    pub damping: Vec<Mat3>,
    /// A(∞) (PER = 0).
    pub added_mass_infinite: Mat3,
    /// A(0) (PER < 0), when the file has it.
    pub added_mass_zero: Option<Mat3>,
}

const PAIRS: [(usize, usize); 9] = [
    (1, 1),
    (1, 3),
    (1, 5),
    (3, 1),
    (3, 3),
    (3, 5),
    (5, 1),
    (5, 3),
    (5, 5),
];

fn power(i: usize, j: usize) -> i32 {
    3 + i32::from(lines::rotation(i)) + i32::from(lines::rotation(j))
}

/// One period's 3×3 matrices (Abar, Bbar) from its lines.
fn block(
    path: &str,
    per: f64,
    ls: &[&Line],
    needs_b: bool,
) -> Result<(Mat3, Mat3), PotentialError> {
    let mut a: [[Option<f64>; 3]; 3] = [[None; 3]; 3];
    let mut b = [[0.0; 3]; 3];
    for l in ls {
        let n = l.values.len();
        let want = if needs_b {
            "5 numbers (PER I J A B)"
        } else {
            "4 or 5 numbers (PER I J A)"
        };
        if (needs_b && n != 5) || (!needs_b && !(4..=5).contains(&n)) {
            return Err(PotentialError::Line {
                path: path.into(),
                line: l.number,
                message: format!("{n} numbers: a .1 line has {want}"),
            });
        }
        let i = lines::dof(path, l.number, l.values[1])?;
        let j = lines::dof(path, l.number, l.values[2])?;
        let (Some(pi), Some(pj)) = (lines::planar(i), lines::planar(j)) else {
            continue;
        };
        if a[pi][pj].is_some() {
            return Err(PotentialError::Line {
                path: path.into(),
                line: l.number,
                message: format!("DOF pair ({i},{j}) given twice for period {per} s"),
            });
        }
        a[pi][pj] = Some(l.values[3]);
        if needs_b {
            b[pi][pj] = l.values[4];
        }
    }
    let first = ls[0].number;
    let mut out_a = [[0.0; 3]; 3];
    let mut out_b = [[0.0; 3]; 3];
    for (i, j) in PAIRS {
        let (pi, pj) = (lines::planar(i).unwrap_or(0), lines::planar(j).unwrap_or(0));
        match (a[pi][pj], a[pj][pi]) {
            (Some(v), _) => {
                out_a[pi][pj] = v;
                out_b[pi][pj] = b[pi][pj];
            }
            (None, Some(v)) if i != j => {
                out_a[pi][pj] = v;
                out_b[pi][pj] = b[pj][pi];
            }
            (None, _) if i == j => {
                return Err(PotentialError::Line {
                    path: path.into(),
                    line: first,
                    message: format!(
                        "no entry for DOF pair ({i},{i}) in the lines of period {per} s \
                         (surge, heave and pitch, DOFs 1, 3 and 5, are required)"
                    ),
                })
            }
            _ => {}
        }
    }
    Ok((out_a, out_b))
}

/// Reads a `.1` file with length scale `ulen` [m] in water of density `rho` [kg/m³].
///
/// # Errors
/// [`PotentialError`] naming the file (and line): unreadable, not numbers, a line of the
/// wrong length, a DOF outside 1..6, a pair given twice, a missing diagonal pair, periods out
/// of order or split, no infinite-frequency limit (PER = 0), fewer than two periods.
pub fn read(path: &str, ulen: f64, rho: f64) -> Result<Radiation, PotentialError> {
    let ls = lines::read(path)?;
    parse(path, &ls, ulen, rho)
}

/// As [`read`], from parsed lines.
///
/// # Errors
/// As [`read`].
pub fn parse(path: &str, ls: &[Line], ulen: f64, rho: f64) -> Result<Radiation, PotentialError> {
    let mut inf = None;
    let mut zero = None;
    let mut rows: Vec<(f64, Mat3, Mat3)> = Vec::new();
    for (per, block_lines) in lines::blocks(path, ls)? {
        if per == 0.0 {
            inf = Some(block(path, per, &block_lines, false)?.0);
        } else if per < 0.0 {
            if zero.is_some() {
                return Err(PotentialError::Line {
                    path: path.into(),
                    line: block_lines[0].number,
                    message: format!(
                        "a second zero-frequency block (period {per} s; negative periods mean \
                         the zero-frequency limit)"
                    ),
                });
            }
            zero = Some(block(path, per, &block_lines, false)?.0);
        } else {
            let (a, b) = block(path, per, &block_lines, true)?;
            rows.push((2.0 * PI / per, a, b));
        }
    }
    let Some(inf) = inf else {
        return Err(PotentialError::File {
            path: path.into(),
            message: "no infinite-frequency limit (lines with period 0): the time domain's \
                      A(inf) and the high-frequency extrapolation need it (WAMIT: IPERIN/PER \
                      = 0; Capytaine: omega = inf)"
                .into(),
        });
    };
    if rows.len() < 2 {
        return Err(PotentialError::File {
            path: path.into(),
            message: format!(
                "{} positive period(s): at least 2 are needed to interpolate",
                rows.len()
            ),
        });
    }
    rows.sort_by(|x, y| x.0.total_cmp(&y.0));
    let scale = |m: &Mat3, w: f64| -> Mat3 {
        let mut o = [[0.0; 3]; 3];
        for (i, j) in PAIRS {
            let (pi, pj) = (lines::planar(i).unwrap_or(0), lines::planar(j).unwrap_or(0));
            o[pi][pj] = rho * w * ulen.powi(power(i, j)) * m[pi][pj];
        }
        o
    };
    Ok(Radiation {
        omega: rows.iter().map(|r| r.0).collect(),
        added_mass: rows.iter().map(|r| scale(&r.1, 1.0)).collect(),
        damping: rows.iter().map(|r| scale(&r.2, r.0)).collect(),
        added_mass_infinite: scale(&inf, 1.0),
        added_mass_zero: zero.map(|z| scale(&z, 1.0)),
    })
}
