//! Natural periods and mode shapes of (M + A, K): the generalised symmetric eigenproblem
//! K φ = ω² (M + A) φ, reduced by the Cholesky factor L of M + A to the standard symmetric
//! problem (L⁻¹ K L⁻ᵀ) y = ω² y (solved by Jacobi rotations, see [`super::linalg::jacobi_eigen`]),
//! φ = L⁻ᵀ y. K is symmetrised, (K + Kᵀ)/2, first (it is symmetric at rest; the wind moment at a
//! displaced hub and an offset equilibrium make it slightly non-symmetric).

use super::linalg::{cholesky, jacobi_eigen, Mat3};
use super::PlanarError;
use std::f64::consts::PI;

/// One natural mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Mode {
    /// The DOF that dominates the shape (by its share of the modal kinetic energy): surge,
    /// heave or pitch.
    pub name: String,
    /// Natural period [s].
    pub period_s: f64,
    /// Natural frequency [rad/s].
    pub omega_rad_s: f64,
    /// Shape (surge [m], heave [m], pitch [rad]) scaled so that its largest component in
    /// metres (pitch times the lever arm given to [`modes`]) is +1 m.
    pub shape: [f64; 3],
}

/// The natural modes, longest period first.
///
/// # Errors
/// [`PlanarError::NoEquilibrium`] when M + A is not positive definite or K has a non-positive
/// eigenvalue (no restoring in some direction).
pub fn modes(mass: &Mat3, stiffness: &Mat3, lever_m: f64) -> Result<Vec<Mode>, PlanarError> {
    let l = cholesky(mass).ok_or_else(|| {
        PlanarError::NoEquilibrium("the mass matrix M + A is not positive definite".into())
    })?;
    let mut k = *stiffness;
    for i in 0..3 {
        for j in 0..i {
            let s = 0.5 * (k[i][j] + k[j][i]);
            k[i][j] = s;
            k[j][i] = s;
        }
    }
    // C = L⁻¹ K L⁻ᵀ
    let linv = lower_inverse(&l);
    let mut c = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let mut s = 0.0;
            for a in 0..3 {
                for b in 0..3 {
                    s += linv[i][a] * k[a][b] * linv[j][b];
                }
            }
            c[i][j] = s;
        }
    }
    for i in 0..3 {
        for j in 0..i {
            let s = 0.5 * (c[i][j] + c[j][i]);
            c[i][j] = s;
            c[j][i] = s;
        }
    }
    let (vals, vecs) = jacobi_eigen(&c);
    let mut out = Vec::new();
    for m in 0..3 {
        let w2 = vals[m];
        if !(w2 > 0.0) {
            return Err(PlanarError::NoEquilibrium(format!(
                "the stiffness matrix has a non-positive eigenvalue ω² = {w2} (no restoring \
                 force in some direction)"
            )));
        }
        let y = [vecs[0][m], vecs[1][m], vecs[2][m]];
        // φ = L⁻ᵀ y
        let mut phi = [0.0; 3];
        for (i, p) in phi.iter_mut().enumerate() {
            *p = (0..3).map(|a| linv[a][i] * y[a]).sum();
        }
        let metres = [phi[0], phi[1], phi[2] * lever_m];
        let big = (0..3)
            .max_by(|&a, &b| metres[a].abs().total_cmp(&metres[b].abs()))
            .unwrap_or(0);
        let scale = 1.0 / metres[big];
        let shape = [phi[0] * scale, phi[1] * scale, phi[2] * scale];
        // dominant DOF by modal kinetic energy share φ_i (M φ)_i
        let mphi: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| mass[i][j] * shape[j]).sum())
            .collect();
        let energy: Vec<f64> = (0..3).map(|i| (shape[i] * mphi[i]).abs()).collect();
        let dom = (0..3)
            .max_by(|&a, &b| energy[a].total_cmp(&energy[b]))
            .unwrap_or(0);
        let w = w2.sqrt();
        out.push(Mode {
            name: ["surge", "heave", "pitch"][dom].to_string(),
            period_s: 2.0 * PI / w,
            omega_rad_s: w,
            shape,
        });
    }
    out.sort_by(|a, b| b.period_s.total_cmp(&a.period_s));
    Ok(out)
}

fn lower_inverse(l: &Mat3) -> Mat3 {
    let mut inv = [[0.0; 3]; 3];
    for j in 0..3 {
        // solve L x = e_j
        let mut x = [0.0; 3];
        for i in 0..3 {
            let mut s = if i == j { 1.0 } else { 0.0 };
            for k in 0..i {
                s -= l[i][k] * x[k];
            }
            x[i] = s / l[i][i];
        }
        for i in 0..3 {
            inv[i][j] = x[i];
        }
    }
    inv
}

/// A natural mode with frequency-dependent added mass, iterated to ω_n = ω(A(ω_n)).
#[derive(Debug, Clone, PartialEq)]
pub struct IteratedMode {
    /// The mode, from (M + A(ω_n), K).
    pub mode: Mode,
    /// The added mass at ω_n [kg, kg m, kg m²].
    pub added_mass: Mat3,
    /// Fixed-point iterations.
    pub iterations: u32,
    /// Whether |Δω| fell below 1e-10 ω within 100 iterations.
    pub converged: bool,
}

/// The natural modes of (M + A(ω), K), each iterated on its own frequency: starting from the
/// modes of (M + `added_mass(∞)`), mode m's ω is updated to the m-th (longest period first)
/// eigenfrequency of (M + A(ω), K) until it changes by less than 1e-10 ω (at most 100 times).
/// `added_mass(ω)` returns the full added-mass matrix at ω [rad/s]; `start` the one to begin
/// with. M + A is symmetrised, (M + A + (M + A)ᵀ)/2, before each solve (a boundary-element
/// A_ij equals A_ji only to its discretisation error; [`modes`] reads the lower triangle).
///
/// # Errors
/// As [`modes`].
pub fn iterated_modes(
    mass: &Mat3,
    start: &Mat3,
    stiffness: &Mat3,
    lever_m: f64,
    added_mass: &dyn Fn(f64) -> Mat3,
) -> Result<Vec<IteratedMode>, PlanarError> {
    let sym = |a: &Mat3| -> Mat3 {
        let t = super::linalg::add(mass, a);
        let mut o = t;
        for i in 0..3 {
            for j in 0..3 {
                o[i][j] = 0.5 * (t[i][j] + t[j][i]);
            }
        }
        o
    };
    let first = modes(&sym(start), stiffness, lever_m)?;
    let mut out = Vec::new();
    for (m, m0) in first.iter().enumerate() {
        let mut w = m0.omega_rad_s;
        let mut iterations = 0;
        let mut converged = false;
        let mut last = m0.clone();
        let mut a = *start;
        for it in 1..=100 {
            iterations = it;
            a = added_mass(w);
            let md = modes(&sym(&a), stiffness, lever_m)?;
            last = md[m].clone();
            let dw = (last.omega_rad_s - w).abs();
            w = last.omega_rad_s;
            if dw < 1e-10 * w {
                converged = true;
                break;
            }
        }
        out.push(IteratedMode {
            mode: last,
            added_mass: a,
            iterations,
            converged,
        });
    }
    Ok(out)
}
