//! Linear frequency-domain response: RAOs of surge, heave, pitch and of each tendon's tension,
//! the excitation, stochastic drag linearisation and response spectra in a sea state.
//!
//! At the equilibrium q₀ under the mean loads, per unit wave amplitude (e^{iωt}, phases relative
//! to η at x = 0):
//!
//! [−ω² (M(θ₀) + A) + iω (B + B_drag) + K] ξ = X(ω) = X_inertia + X_pressure + X_drag,
//!
//! with B the stated linear plus aerodynamic damping, and per strip the linearised drag
//! c_s = ½ ρ Cd D dl √(8/π) σ_s (Borgman), σ_s the standard deviation of the strip's normal
//! relative velocity N (u_w − J_s iω ξ) in the sea state, iterated from the fixed hull until σ
//! changes by less than 1e-8 (relative) per iteration; B_drag = Σ c_s J_sᵀ N J_s, X_drag =
//! Σ c_s J_sᵀ N u_w. The tension per line responds as dT = ∇T · ξ ([`super::tendon::Tendon::tension_gradient`]).
//!
//! Response spectra S_r(ω) = |H_r(ω)|² S_η(ω); standard deviations by the trapezoidal rule on
//! [`FINE_POINTS`] uniform frequencies up to max(5 rad/s, 8 ω_p, 1.5 ω_n,max).

use super::linalg::{add, solve_complex, Mat3};
use super::members::{add_strip_matrix, inertia_excitation_from, strip_kinematics};
use super::{Equilibrium, Planar, PlanarError};
use crate::sea::{Complex64, Spectrum};
use std::f64::consts::PI;

/// Frequencies of the response-variance quadrature.
pub const FINE_POINTS: usize = 20000;

/// The linearisation of the model at an equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Linear {
    /// The equilibrium.
    pub equilibrium: Equilibrium,
    /// Rigid-body mass matrix at the equilibrium pitch.
    pub mass: Mat3,
    /// Added mass.
    pub added_mass: Mat3,
    /// Stiffness (Jacobian of the restoring and wind moment).
    pub stiffness: Mat3,
    /// Stated linear plus aerodynamic damping.
    pub damping: Mat3,
    /// Tension per line at the equilibrium [N], per tendon group.
    pub pretension_n: Vec<f64>,
    /// ∇T per line [N/m, N/m, N/rad], per tendon group.
    pub tension_gradient: Vec<[f64; 3]>,
}

/// How drag is linearised.
#[derive(Debug, Clone, PartialEq)]
pub enum Damping {
    /// Stochastic (Borgman) linearisation for this sea state.
    Stochastic(Spectrum),
    /// Only the stated linear damping (drag dropped).
    Linear,
}

/// The response at one frequency, per unit wave amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Response {
    /// (surge [m/m], heave [m/m], pitch [rad/m]).
    pub motion: [Complex64; 3],
    /// Excitation (surge [N/m], heave [N/m], pitch [N m/m]), drag part included.
    pub excitation: [Complex64; 3],
}

/// Wave quantities of one frequency: ω, the inertia and end-pressure excitation, and the
/// strips' (u, w) per unit amplitude.
#[derive(Debug, Clone, PartialEq)]
pub struct Frequency {
    /// ω [rad/s].
    pub omega: f64,
    /// Inertia + end-pressure excitation per unit amplitude.
    pub inertia: [Complex64; 3],
    /// (u, w) at each strip per unit amplitude.
    pub kinematics: Vec<[Complex64; 2]>,
    /// With potential flow: A(ω) − A(∞) and B(ω) (added to the linearisation's added mass,
    /// which holds A(∞), and damping).
    pub potential: Option<(Mat3, Mat3)>,
}

/// The linearised drag of every strip and how it was found.
#[derive(Debug, Clone, PartialEq)]
pub struct DragLinearisation {
    /// Linear drag coefficient per strip c_s [N s/m].
    pub strip_damping: Vec<f64>,
    /// Iterations (0 for [`Damping::Linear`]).
    pub iterations: u32,
    /// Whether the iteration converged.
    pub converged: bool,
    /// The resulting drag damping matrix Σ c_s J_sᵀ N J_s.
    pub matrix: Mat3,
}

impl Planar {
    /// The linearisation at `eq`.
    pub fn linearise(&self, eq: Equilibrium) -> Linear {
        let q = eq.q();
        Linear {
            equilibrium: eq,
            mass: self.body().mass_matrix(q[2]),
            added_mass: self.added_mass(),
            stiffness: self.stiffness(q, true),
            damping: add(self.linear_damping(), &self.wind().damping()),
            pretension_n: self.tendons().iter().map(|t| t.at(q).tension_n).collect(),
            tension_gradient: self
                .tendons()
                .iter()
                .map(|t| t.tension_gradient(q))
                .collect(),
        }
    }

    /// The response at ω [rad/s] for strip drag coefficients `c_lin`.
    ///
    /// # Errors
    /// [`PlanarError::Invalid`] for ω not > 0; [`PlanarError::NoEquilibrium`] when the system
    /// matrix is singular (undamped resonance).
    pub fn response(
        &self,
        lin: &Linear,
        c_lin: &[f64],
        omega: f64,
    ) -> Result<Response, PlanarError> {
        let f = self.frequency(omega)?;
        self.response_at(lin, c_lin, &f)
    }

    /// The wave quantities of one frequency that do not depend on the response.
    ///
    /// # Errors
    /// [`PlanarError::Invalid`] for ω not > 0.
    pub fn frequency(&self, omega: f64) -> Result<Frequency, PlanarError> {
        let mut kinematics = Vec::with_capacity(self.strips().len());
        let (inertia, potential) = self.frequency_into(omega, &mut kinematics)?;
        Ok(Frequency {
            omega,
            inertia,
            kinematics,
            potential,
        })
    }

    /// [`Planar::frequency`] with the strips' (u, w) appended to `kin` (the sea grid keeps
    /// every frequency's in one array): (inertia, potential).
    fn frequency_into(
        &self,
        omega: f64,
        kin: &mut Vec<[Complex64; 2]>,
    ) -> Result<FrequencyParts, PlanarError> {
        let k = self
            .airy()
            .wavenumber(omega)
            .map_err(|_| PlanarError::invalid("omega", omega, "a finite number > 0 rad/s"))?;
        let start = kin.len();
        strip_kinematics(self.strips(), self.airy(), omega, k, kin);
        let mut inertia = inertia_excitation_from(
            self.strips(),
            self.caps(),
            self.airy(),
            self.rho(),
            omega,
            k,
            &kin[start..],
        );
        let potential = self.potential().map(|pf| {
            let x = pf.wave_excitation(omega);
            for i in 0..3 {
                inertia[i] += x[i];
            }
            let a = pf.added_mass(omega);
            let ainf = pf.added_mass_infinite();
            let mut da = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    da[i][j] = a[i][j] - ainf[i][j];
                }
            }
            (da, pf.damping(omega))
        });
        Ok((inertia, potential))
    }

    /// The response at a prepared frequency.
    ///
    /// # Errors
    /// As [`Planar::response`].
    pub fn response_at(
        &self,
        lin: &Linear,
        c_lin: &[f64],
        f: &Frequency,
    ) -> Result<Response, PlanarError> {
        self.response_prepared(lin, &self.damping_with_drag(lin, c_lin), c_lin, f)
    }

    /// The linear damping matrix plus the linearised drag of every strip with coefficient
    /// `c_lin` (Σ c Jᵀ N J, added strip by strip in order).
    pub fn damping_with_drag(&self, lin: &Linear, c_lin: &[f64]) -> Mat3 {
        let mut bd = lin.damping;
        for (s, &c) in self.strips().iter().zip(c_lin) {
            if c != 0.0 {
                add_strip_matrix(&mut bd, s, c);
            }
        }
        bd
    }

    /// [`Planar::response_at`] with the damping matrix `bd` of [`Planar::damping_with_drag`]
    /// for the same `c_lin` computed once (it does not depend on the frequency).
    ///
    /// # Errors
    /// As [`Planar::response`].
    pub fn response_prepared(
        &self,
        lin: &Linear,
        bd: &Mat3,
        c_lin: &[f64],
        f: &Frequency,
    ) -> Result<Response, PlanarError> {
        self.response_of(
            lin,
            bd,
            c_lin,
            FrequencyRef {
                omega: f.omega,
                inertia: &f.inertia,
                kinematics: Kinematics::Pairs(&f.kinematics),
                potential: f.potential.as_ref(),
            },
        )
    }

    /// [`Planar::response_prepared`] on a borrowed frequency.
    fn response_of(
        &self,
        lin: &Linear,
        bd: &Mat3,
        c_lin: &[f64],
        f: FrequencyRef<'_>,
    ) -> Result<Response, PlanarError> {
        let omega = f.omega;
        let mut x = *f.inertia;
        let bd = *bd;
        for (si, (s, &c)) in self.strips().iter().zip(c_lin).enumerate() {
            if c != 0.0 {
                let kin = f.kinematics.get(si);
                let n = s.normal();
                let fx = (kin[0] * n[0][0] + kin[1] * n[0][1]) * c;
                let fz = (kin[0] * n[1][0] + kin[1] * n[1][1]) * c;
                x[0] += fx;
                x[1] += fz;
                x[2] += fx * s.z_m - fz * s.x_m;
            }
        }
        let mut z = [[Complex64::new(0.0, 0.0); 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                z[i][j] = Complex64::new(
                    lin.stiffness[i][j] - omega * omega * (lin.mass[i][j] + lin.added_mass[i][j]),
                    omega * bd[i][j],
                );
            }
        }
        if let Some((da, b)) = f.potential {
            for i in 0..3 {
                for j in 0..3 {
                    z[i][j] += Complex64::new(-omega * omega * da[i][j], omega * b[i][j]);
                }
            }
        }
        let motion = solve_complex(z, x).ok_or_else(|| {
            PlanarError::NoEquilibrium(format!(
                "the frequency-response matrix is singular at omega = {omega} rad/s (an \
                 undamped natural frequency: give damping)"
            ))
        })?;
        Ok(Response {
            motion,
            excitation: x,
        })
    }

    /// Tension RAO per line of tendon group `i` for a motion RAO [N per m of wave amplitude].
    pub fn tension_response(lin: &Linear, i: usize, motion: &[Complex64; 3]) -> Complex64 {
        let g = lin.tension_gradient[i];
        motion[0] * g[0] + motion[1] * g[1] + motion[2] * g[2]
    }

    /// The fine frequency grid of the variance quadrature for a spectrum (ω_k, trapezoid
    /// weights).
    pub fn fine_grid(&self, lin: &Linear, spectrum: &Spectrum) -> Vec<(f64, f64)> {
        let wn_max = super::modes::modes(&add(&lin.mass, &lin.added_mass), &lin.stiffness, 1.0)
            .map(|m| m.iter().map(|m| m.omega_rad_s).fold(0.0, f64::max))
            .unwrap_or(0.0);
        let hi = 5.0f64.max(8.0 * spectrum.omega_peak()).max(1.5 * wn_max);
        let n = FINE_POINTS;
        let dw = hi / n as f64;
        (1..=n)
            .map(|i| (i as f64 * dw, if i == n { 0.5 * dw } else { dw }))
            .collect()
    }

    /// The fine grid's prepared frequencies with their weights S(ω) dω (zero weights dropped),
    /// for [`Planar::linearise_drag_on`] and [`Planar::response_std_on`] to share.
    ///
    /// # Errors
    /// As [`Planar::frequency`].
    pub fn sea_grid(&self, lin: &Linear, spectrum: &Spectrum) -> Result<SeaGrid, PlanarError> {
        let fine = self.fine_grid(lin, spectrum);
        let mut g = SeaGrid {
            strips: self.strips().len(),
            omega: Vec::with_capacity(fine.len()),
            weight: Vec::with_capacity(fine.len()),
            inertia: Vec::with_capacity(fine.len()),
            kinematics: Vec::with_capacity(4 * fine.len() * self.strips().len()),
            potential: Vec::new(),
        };
        let mut kin = Vec::with_capacity(self.strips().len());
        for (w, dw) in fine {
            let sw = spectrum.density(w) * dw;
            if sw > 0.0 {
                kin.clear();
                let (inertia, potential) = self.frequency_into(w, &mut kin)?;
                let parts: [fn(&[Complex64; 2]) -> f64; 4] =
                    [|k| k[0].re, |k| k[0].im, |k| k[1].re, |k| k[1].im];
                for part in parts {
                    g.kinematics.extend(kin.iter().map(part));
                }
                g.omega.push(w);
                g.weight.push(sw);
                g.inertia.push(inertia);
                g.potential.extend(potential);
            }
        }
        Ok(g)
    }

    /// Drag linearisation for `damping`.
    ///
    /// # Errors
    /// As [`Planar::response`].
    pub fn linearise_drag(
        &self,
        lin: &Linear,
        damping: &Damping,
    ) -> Result<DragLinearisation, PlanarError> {
        let ns = self.strips().len();
        let spectrum = match damping {
            Damping::Linear => {
                return Ok(DragLinearisation {
                    strip_damping: vec![0.0; ns],
                    iterations: 0,
                    converged: true,
                    matrix: [[0.0; 3]; 3],
                })
            }
            Damping::Stochastic(s) => s,
        };
        self.linearise_drag_on(lin, &self.sea_grid(lin, spectrum)?)
    }

    /// The stochastic drag linearisation on a prepared sea-state grid ([`Planar::sea_grid`]).
    ///
    /// # Errors
    /// As [`Planar::response`].
    pub fn linearise_drag_on(
        &self,
        lin: &Linear,
        grid: &SeaGrid,
    ) -> Result<DragLinearisation, PlanarError> {
        let ns = self.strips().len();
        let base: Vec<f64> = self
            .strips()
            .iter()
            .map(|s| s.drag_coefficient(self.rho()) * (8.0 / PI).sqrt())
            .collect();
        // the strips' positions and axes as arrays, for the loop over strips below
        let sx: Vec<f64> = self.strips().iter().map(|s| s.x_m).collect();
        let sz: Vec<f64> = self.strips().iter().map(|s| s.z_m).collect();
        let ax: Vec<f64> = self.strips().iter().map(|s| s.axis[0]).collect();
        let az: Vec<f64> = self.strips().iter().map(|s| s.axis[2]).collect();
        let active: Vec<bool> = base.iter().map(|&b| b != 0.0).collect();
        let mut c = vec![0.0; ns];
        let mut sigma = vec![0.0; ns];
        let mut iterations = 0;
        let mut converged = false;
        for it in 0..200 {
            iterations = it + 1;
            let mut var = vec![0.0; ns];
            let bd = self.damping_with_drag(lin, &c);
            for i in 0..grid.len() {
                let f = grid.at(i);
                let (w, sw) = (f.omega, grid.weight[i]);
                let motion = if it == 0 {
                    [Complex64::new(0.0, 0.0); 3]
                } else {
                    self.response_of(lin, &bd, &c, f)?.motion
                };
                let Kinematics::Split { ur, ui, wr, wi } = f.kinematics else {
                    unreachable!("a sea grid stores its kinematics split")
                };
                // per strip, with vs = iω J_s ξ the strip's velocity and v = (u, w) − vs:
                // var += S dω max(|v|² − |v·e|², 0), complex arithmetic written out in real
                // parts (num-complex's operations, in its order: the same bits) so that the
                // loop over strips vectorises
                let [m0, m1, m2] = motion;
                for si in 0..ns {
                    let (x, z) = (sx[si], sz[si]);
                    // iω (ξ0 + ξ2 z) and iω (ξ1 − ξ2 x), iω = (0, w)
                    let (a0r, a0i) = (m0.re + m2.re * z, m0.im + m2.im * z);
                    let (a1r, a1i) = (m1.re - m2.re * x, m1.im - m2.im * x);
                    let (vs0r, vs0i) = (0.0 * a0r - w * a0i, 0.0 * a0i + w * a0r);
                    let (vs1r, vs1i) = (0.0 * a1r - w * a1i, 0.0 * a1i + w * a1r);
                    let (v0r, v0i) = (ur[si] - vs0r, ui[si] - vs0i);
                    let (v1r, v1i) = (wr[si] - vs1r, wi[si] - vs1i);
                    let (dr, di) = (v0r * ax[si] + v1r * az[si], v0i * ax[si] + v1i * az[si]);
                    let mag2 =
                        (v0r * v0r + v0i * v0i) + (v1r * v1r + v1i * v1i) - (dr * dr + di * di);
                    let add = sw * mag2.max(0.0);
                    // a strip without drag keeps var = +0.0 (0.0 + 0.0 = +0.0)
                    var[si] += if active[si] { add } else { 0.0 };
                }
            }
            let mut change = 0.0f64;
            for si in 0..ns {
                let sg = var[si].sqrt();
                if sigma[si] > 0.0 || sg > 0.0 {
                    change = change.max((sg - sigma[si]).abs() / sg.max(sigma[si]));
                }
                sigma[si] = sg;
                c[si] = base[si] * sg;
            }
            if it > 0 && change < 1e-8 {
                converged = true;
                break;
            }
        }
        let mut matrix = [[0.0; 3]; 3];
        for (s, &cs) in self.strips().iter().zip(&c) {
            add_strip_matrix(&mut matrix, s, cs);
        }
        Ok(DragLinearisation {
            strip_damping: c,
            iterations,
            converged,
            matrix,
        })
    }

    /// Mean drift force [N] in the sea state `spectrum` from the case's `[drift]` table:
    /// 2 ∫ S(ω) D(ω) dω by the rectangle rule on 20000 frequencies up to 10 ω_p (0 without a
    /// table).
    pub fn mean_drift_n(&self, spectrum: &Spectrum) -> f64 {
        let Some(table) = self.drift() else {
            return 0.0;
        };
        let n = 20000;
        let hi = 10.0 * spectrum.omega_peak();
        let dw = hi / n as f64;
        (1..=n)
            .map(|i| {
                let w = i as f64 * dw;
                2.0 * spectrum.density(w) * table.at(w) * dw
            })
            .sum()
    }

    /// Standard deviations of surge [m], heave [m], pitch [rad] and of each group's tension per
    /// line [N] in the sea state `spectrum` with drag coefficients `c_lin`.
    ///
    /// # Errors
    /// As [`Planar::response`].
    pub fn response_std(
        &self,
        lin: &Linear,
        c_lin: &[f64],
        spectrum: &Spectrum,
    ) -> Result<([f64; 3], Vec<f64>), PlanarError> {
        self.response_std_on(lin, c_lin, &self.sea_grid(lin, spectrum)?)
    }

    /// [`Planar::response_std`] on a prepared sea-state grid ([`Planar::sea_grid`]).
    ///
    /// # Errors
    /// As [`Planar::response`].
    pub fn response_std_on(
        &self,
        lin: &Linear,
        c_lin: &[f64],
        grid: &SeaGrid,
    ) -> Result<([f64; 3], Vec<f64>), PlanarError> {
        let mut var = [0.0; 3];
        let mut tv = vec![0.0; self.tendons().len()];
        let bd = self.damping_with_drag(lin, c_lin);
        for i in 0..grid.len() {
            let sw = grid.weight[i];
            let r = self.response_of(lin, &bd, c_lin, grid.at(i))?;
            for i in 0..3 {
                var[i] += sw * r.motion[i].norm_sqr();
            }
            for (i, t) in tv.iter_mut().enumerate() {
                *t += sw * Self::tension_response(lin, i, &r.motion).norm_sqr();
            }
        }
        Ok((var.map(f64::sqrt), tv.into_iter().map(f64::sqrt).collect()))
    }
}

/// A sea state's variance quadrature grid: the prepared frequencies of [`Planar::fine_grid`]
/// with their weights S(ω) dω.
#[derive(Debug, Clone)]
pub struct SeaGrid {
    /// Strips per frequency in `kinematics`.
    strips: usize,
    /// ω [rad/s] per point.
    omega: Vec<f64>,
    /// S(ω) dω per point.
    weight: Vec<f64>,
    /// Inertia + end-pressure excitation per point.
    inertia: Vec<[Complex64; 3]>,
    /// Per point, the strips' Re u, Im u, Re w, Im w as four runs of `strips` values (one
    /// array: no allocation per frequency).
    kinematics: Vec<f64>,
    /// With potential flow, per point: A(ω) − A(∞) and B(ω) (empty without).
    potential: Vec<(Mat3, Mat3)>,
}

impl SeaGrid {
    /// The number of frequencies.
    pub fn len(&self) -> usize {
        self.omega.len()
    }
    /// Whether the grid has no frequency (a spectrum with no energy on it).
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }
    fn at(&self, i: usize) -> FrequencyRef<'_> {
        FrequencyRef {
            omega: self.omega[i],
            inertia: &self.inertia[i],
            kinematics: {
                let ns = self.strips;
                let k = &self.kinematics[4 * i * ns..4 * (i + 1) * ns];
                let (ur, rest) = k.split_at(ns);
                let (ui, rest) = rest.split_at(ns);
                let (wr, wi) = rest.split_at(ns);
                Kinematics::Split { ur, ui, wr, wi }
            },
            potential: self.potential.get(i),
        }
    }
}

/// The strips' (u, w) of one frequency, borrowed.
#[derive(Clone, Copy)]
enum Kinematics<'a> {
    /// As [`Frequency::kinematics`].
    Pairs(&'a [[Complex64; 2]]),
    /// Re u, Im u, Re w, Im w per strip (a [`SeaGrid`]'s).
    Split {
        ur: &'a [f64],
        ui: &'a [f64],
        wr: &'a [f64],
        wi: &'a [f64],
    },
}

impl Kinematics<'_> {
    #[inline]
    fn get(&self, si: usize) -> [Complex64; 2] {
        match self {
            Kinematics::Pairs(k) => k[si],
            Kinematics::Split { ur, ui, wr, wi } => [
                Complex64::new(ur[si], ui[si]),
                Complex64::new(wr[si], wi[si]),
            ],
        }
    }
}

/// (inertia, potential) of [`Planar::frequency_into`].
type FrequencyParts = ([Complex64; 3], Option<(Mat3, Mat3)>);

/// A [`Frequency`]'s quantities, borrowed (from a [`Frequency`] or a [`SeaGrid`]).
#[derive(Clone, Copy)]
struct FrequencyRef<'a> {
    omega: f64,
    inertia: &'a [Complex64; 3],
    kinematics: Kinematics<'a>,
    potential: Option<&'a (Mat3, Mat3)>,
}

/// A damping-ratio diagonal: B_ii = 2 ζ √(K_ii (M + A)_ii) for each DOF.
pub fn diagonal_damping(lin: &Linear, zeta: f64) -> Mat3 {
    let mut b = [[0.0; 3]; 3];
    for i in 0..3 {
        let m = lin.mass[i][i] + lin.added_mass[i][i];
        b[i][i] = 2.0 * zeta * (lin.stiffness[i][i].max(0.0) * m).sqrt();
    }
    b
}
