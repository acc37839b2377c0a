//! The WAMIT `.hst` file: hydrostatic restoring, `I J Cbar(I,J)` per line.
//!
//! Dimensional values (WAMIT manual): C_ij = ρ g L^k Cbar_ij, k = 2 + (number of rotational
//! DOFs among i, j): 2 for (3,3), 3 for (3,5), 4 for (5,5). (3,3) and (5,5) are required; a
//! missing off-diagonal pair takes its transpose's value or zero. DOFs 2, 4, 6 are ignored.
//!
//! Capytaine 3.0's `export_wamit_hst` divides by ρ g L^(3, 4, 5) instead (its added-mass
//! powers): the two agree only for L = 1 m, which is what `scripts/make-wamit-mit-nrel-tlp.py`
//! writes.

use super::lines::{self, Line};
use super::PotentialError;
use crate::planar::linalg::Mat3;

/// Reads a `.hst` file: the dimensional restoring matrix [N/m, N/rad, N m/rad].
///
/// # Errors
/// [`PotentialError`] naming the file (and line): unreadable, not numbers, a line without 3
/// numbers, a DOF outside 1..6, a pair given twice, no (3,3) or (5,5).
pub fn read(path: &str, ulen: f64, rho: f64, g: f64) -> Result<Mat3, PotentialError> {
    let ls = lines::read(path)?;
    parse(path, &ls, ulen, rho, g)
}

/// As [`read`], from parsed lines.
///
/// # Errors
/// As [`read`].
pub fn parse(path: &str, ls: &[Line], ulen: f64, rho: f64, g: f64) -> Result<Mat3, PotentialError> {
    let mut c: [[Option<f64>; 3]; 3] = [[None; 3]; 3];
    for l in ls {
        if l.values.len() != 3 {
            return Err(PotentialError::Line {
                path: path.into(),
                line: l.number,
                message: format!("{} numbers: a .hst line has 3 (I J C)", l.values.len()),
            });
        }
        let i = lines::dof(path, l.number, l.values[0])?;
        let j = lines::dof(path, l.number, l.values[1])?;
        let (Some(pi), Some(pj)) = (lines::planar(i), lines::planar(j)) else {
            continue;
        };
        if c[pi][pj].is_some() {
            return Err(PotentialError::Line {
                path: path.into(),
                line: l.number,
                message: format!("DOF pair ({i},{j}) given twice"),
            });
        }
        let k = 2 + i32::from(lines::rotation(i)) + i32::from(lines::rotation(j));
        c[pi][pj] = Some(rho * g * ulen.powi(k) * l.values[2]);
    }
    let mut out = [[0.0; 3]; 3];
    for pi in 0..3 {
        for pj in 0..3 {
            out[pi][pj] = match (c[pi][pj], c[pj][pi]) {
                (Some(v), _) | (None, Some(v)) => v,
                (None, None) if pi == pj && pi > 0 => {
                    return Err(PotentialError::File {
                        path: path.into(),
                        message: format!(
                            "no entry for DOF pair ({0},{0}) (heave and pitch restoring are \
                             required)",
                            [1, 3, 5][pi]
                        ),
                    })
                }
                (None, None) => 0.0,
            };
        }
    }
    Ok(out)
}
