//! Potential-flow hydrodynamics from WAMIT-format files (WAMIT, Capytaine, HAMS, NEMOH):
//! frequency-dependent added mass A(ω) and radiation damping B(ω) (`.1`), wave excitation
//! X(ω) per unit amplitude (`.3`) and hydrostatic restoring (`.hst`), for surge, heave and
//! pitch (WAMIT DOFs 1, 3, 5; the others are read and ignored).
//!
//! Case keys: `[hydro] potential_flow = "path/root"` (the files `root.1`, `root.3`,
//! `root.hst`; a relative root is relative to the case file's folder), `[hydro] ulen_m` (the
//! files' length scale ULEN, default 1 m), and `potential_flow = true` on the
//! `[[hydro.members]]` the files describe: those members' inertia (Froude-Krylov, added mass
//! and the dynamic pressure on their ends) then comes from the files and their drag stays
//! strip theory; the other members keep their strip-theory inertia, added on top.
//!
//! Uses: `modes` (natural periods iterated on A(ω_n)), `rao` (A(ω), B(ω), X(ω) at each
//! frequency), and the time domain (`sea`, `fatigue`, `extremes` with `--model planar`): the
//! Cummins equation (M + A(∞)) q̈ + ∫ K(t − τ) q̇(τ) dτ + ... with the radiation memory as the
//! state-space fit of [`retardation`] and the wave force synthesised from X(ω) with the sea's
//! own amplitudes and phases (the same seeds as strip theory).
//!
//! Conventions: the files' first column is the wave period [s] (WAMIT's default output;
//! Capytaine writes periods); PER < 0 is the zero-frequency limit, PER = 0 the infinite one
//! (see [`wamit1`]); the powers of ULEN are in [`wamit1`], [`wamit3`] and [`hst`]; phases are
//! e^{iωt} relative to the wave elevation at the origin, as the planar model's. The origin of
//! the files must be the planar model's (on the hull axis at the still-water level) and pitch
//! is taken about it.
//!
//! # Simplifications (stated in the outputs' `warnings`)
//!
//! - Between tabulated frequencies A, B and X are interpolated linearly in ω (X in its real
//!   and imaginary parts). Below the lowest frequency ω₁: A linearly to A(0) when the file has
//!   the zero-frequency limit (else held at A(ω₁)), B linearly to 0 at ω = 0, X held at X(ω₁).
//!   Above the highest ω_N: A = A(∞), B linearly to 0 at 1.5 ω_N (so that the retardation
//!   kernel has no slowly decaying sin(ω_N t)/t tail) and 0 beyond, X = 0 (the waves shorter
//!   than the data do not excite the hull).
//! - The model's restoring stays its own (the members' exact buoyancy, gravity, tendons): the
//!   `.hst` matrix is read and reported beside the model's hydrostatic stiffness, not used.
//! - Only the heading along +x (0 deg, or interpolated between the headings either side).
//! - The time domain's added mass is the memory fit's own (Kramers-Kronig) A(ω), not the
//!   file's: the two differ by the data's own inconsistency (about 1 % for the shipped
//!   Capytaine data); the frequency domain uses the file's A(ω).
//! - A(ω) from a boundary-element code is symmetric to its discretisation error only: the
//!   natural modes use (A + Aᵀ)/2; the off-diagonal memory kernels use (B_ij + B_ji)/2.

pub mod hst;
pub mod lines;
mod passivity;
pub mod retardation;
pub mod wamit1;
pub mod wamit3;

use super::linalg::Mat3;
use crate::sea::Complex64;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Errors reading potential-flow files; each names the file, and the line when there is one.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum PotentialError {
    /// The file cannot be read.
    #[error("{path}: cannot read the potential-flow file: {message}")]
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
    /// A bad line.
    #[error("{path}:{line}: {message}")]
    Line {
        /// The file.
        path: String,
        /// Line number (1-based).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// Something missing from a whole file.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: String,
        /// What is missing.
        message: String,
    },
    /// A parameter outside its range.
    #[error("invalid {key} = {value}: must be {expected}")]
    Invalid {
        /// The key.
        key: String,
        /// The value.
        value: f64,
        /// The valid range.
        expected: String,
    },
}

/// Potential-flow coefficients of the hull, dimensional, for surge, heave and pitch.
#[derive(Debug, Clone, PartialEq)]
pub struct PotentialFlow {
    root: PathBuf,
    ulen_m: f64,
    radiation: wamit1::Radiation,
    excitation: wamit3::Excitation,
    hydrostatic: Mat3,
}

fn lerp_mat(a: &Mat3, b: &Mat3, t: f64) -> Mat3 {
    let mut o = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            o[i][j] = a[i][j] + t * (b[i][j] - a[i][j]);
        }
    }
    o
}

impl PotentialFlow {
    /// Reads `root.1`, `root.3` and `root.hst` with length scale `ulen_m` [m], water density
    /// `rho` [kg/m³] and gravity `g` [m/s²].
    ///
    /// # Errors
    /// [`PotentialError::Invalid`] for ULEN, ρ or g not finite and > 0; otherwise as
    /// [`wamit1::read`], [`wamit3::read`], [`hst::read`].
    pub fn from_wamit(
        root: &Path,
        ulen_m: f64,
        rho: f64,
        g: f64,
    ) -> Result<PotentialFlow, PotentialError> {
        for (key, v) in [
            ("[hydro] ulen_m", ulen_m),
            ("water_density_kg_m3", rho),
            ("gravity_m_s2", g),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(PotentialError::Invalid {
                    key: key.into(),
                    value: v,
                    expected: "a finite number > 0".into(),
                });
            }
        }
        let file = |ext: &str| {
            let mut s = root.as_os_str().to_owned();
            s.push(ext);
            PathBuf::from(s).display().to_string()
        };
        let radiation = wamit1::read(&file(".1"), ulen_m, rho)?;
        let excitation = wamit3::read(&file(".3"), ulen_m, rho, g)?;
        let hydrostatic = hst::read(&file(".hst"), ulen_m, rho, g)?;
        Ok(PotentialFlow {
            root: root.to_path_buf(),
            ulen_m,
            radiation,
            excitation,
            hydrostatic,
        })
    }

    /// The files' root (as given, resolved against the case's folder).
    pub fn root(&self) -> &Path {
        &self.root
    }
    /// ULEN [m].
    pub fn ulen_m(&self) -> f64 {
        self.ulen_m
    }
    /// The `.1` data.
    pub fn radiation(&self) -> &wamit1::Radiation {
        &self.radiation
    }
    /// The `.3` data.
    pub fn excitation(&self) -> &wamit3::Excitation {
        &self.excitation
    }
    /// The `.hst` restoring [N/m, N/rad, N m/rad] (reported, not used by the model).
    pub fn hydrostatic(&self) -> &Mat3 {
        &self.hydrostatic
    }
    /// A(∞) [kg, kg m, kg m²].
    pub fn added_mass_infinite(&self) -> &Mat3 {
        &self.radiation.added_mass_infinite
    }
    /// The frequency range of the radiation data [rad/s].
    pub fn omega_range(&self) -> (f64, f64) {
        let w = &self.radiation.omega;
        (w[0], w[w.len() - 1])
    }
    /// The frequency range of the excitation data [rad/s].
    pub fn excitation_range(&self) -> (f64, f64) {
        let w = &self.excitation.omega;
        (w[0], w[w.len() - 1])
    }

    /// A(ω) [kg, kg m, kg m²] at ω [rad/s] ≥ 0 (module doc for the extrapolation).
    pub fn added_mass(&self, omega: f64) -> Mat3 {
        let r = &self.radiation;
        let (lo, hi) = self.omega_range();
        if omega > hi {
            r.added_mass_infinite
        } else if omega < lo {
            match &r.added_mass_zero {
                Some(a0) => lerp_mat(a0, &r.added_mass[0], omega / lo),
                None => r.added_mass[0],
            }
        } else {
            let (i, t) = crate::numeric::interpolate::bracket(&r.omega, omega);
            lerp_mat(&r.added_mass[i], &r.added_mass[i + 1], t)
        }
    }

    /// B(ω) [N s/m, N s, N m s] at ω [rad/s] ≥ 0 (module doc for the extrapolation).
    pub fn damping(&self, omega: f64) -> Mat3 {
        let r = &self.radiation;
        let (lo, hi) = self.omega_range();
        if omega >= 1.5 * hi {
            [[0.0; 3]; 3]
        } else if omega > hi {
            let last = &r.damping[r.damping.len() - 1];
            lerp_mat(last, &[[0.0; 3]; 3], (omega - hi) / (0.5 * hi))
        } else if omega < lo {
            lerp_mat(&[[0.0; 3]; 3], &r.damping[0], omega / lo)
        } else {
            let (i, t) = crate::numeric::interpolate::bracket(&r.omega, omega);
            lerp_mat(&r.damping[i], &r.damping[i + 1], t)
        }
    }

    /// X(ω) per unit wave amplitude (surge [N/m], heave [N/m], pitch [N m/m]) at ω [rad/s]
    /// (module doc for the extrapolation).
    pub fn wave_excitation(&self, omega: f64) -> [Complex64; 3] {
        let e = &self.excitation;
        let (lo, hi) = self.excitation_range();
        if omega > hi {
            [Complex64::new(0.0, 0.0); 3]
        } else if omega < lo {
            e.force[0]
        } else {
            let (i, t) = crate::numeric::interpolate::bracket(&e.omega, omega);
            [0, 1, 2].map(|k| e.force[i][k] + (e.force[i + 1][k] - e.force[i][k]) * t)
        }
    }

    /// The warnings that go with this data (extrapolation and what is not used).
    pub fn warnings(&self) -> Vec<String> {
        let (lo, hi) = self.omega_range();
        let (xl, xh) = self.excitation_range();
        let mut w = vec![
            format!(
                "potential flow from {} (ULEN {} m): A, B interpolated linearly in omega on \
                 {lo:.4}..{hi:.4} rad/s, X on {xl:.4}..{xh:.4} rad/s; below: A {}, B -> 0 \
                 linearly, X held; above: A = A(inf), B linearly to 0 at 1.5 omega_N, X = 0",
                self.root.display(),
                self.ulen_m,
                if self.radiation.added_mass_zero.is_some() {
                    "linearly to A(0)"
                } else {
                    "held (no zero-frequency limit in the file)"
                }
            ),
            "potential flow: the .hst restoring is reported, not used (the model's restoring is \
             its members' exact buoyancy, gravity and tendons)"
                .to_string(),
        ];
        let (a, b) = self.excitation.headings_deg;
        #[allow(clippy::float_cmp)] // the same heading stored twice
        if a != b {
            w.push(format!(
                "potential flow: excitation interpolated between headings {a} and {b} deg"
            ));
        }
        w
    }
}
