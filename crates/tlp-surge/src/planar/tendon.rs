//! Elastic tendons with exact geometry: massless straight springs that go slack in compression.

use super::body::Rotation;
use super::PlanarError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Raw `[[tendon]]` entry: one fairlead position with `count` identical lines.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TendonSpec {
    /// Name; default `tendon-K` (K from 1, in file order).
    #[serde(default)]
    pub name: Option<String>,
    /// Fairlead (x, y, z) [m] in the body frame (equal to the world frame at rest).
    pub fairlead_m: [f64; 3],
    /// Anchor (x, y, z) [m] on the sea bed (world frame, fixed).
    pub anchor_m: [f64; 3],
    /// Number of identical lines at this fairlead; default 1.
    #[serde(default)]
    pub count: Option<i64>,
    /// Axial stiffness EA per line [N].
    pub ea_n: f64,
    /// Unstretched length L0 [m]; exclusive with `pretension_n`.
    #[serde(default)]
    pub unstretched_length_m: Option<f64>,
    /// Tension per line at the rest geometry [N] (then L0 = l_rest EA / (EA + T)); exclusive
    /// with `unstretched_length_m`.
    #[serde(default)]
    pub pretension_n: Option<f64>,
    /// Steel pipe outer diameter [m].
    pub outer_diameter_m: f64,
    /// Steel pipe wall thickness [m] (at most the radius).
    pub wall_thickness_m: f64,
}

/// A validated tendon group (one fairlead, `count` lines).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tendon {
    /// Name.
    pub name: String,
    /// Fairlead (x, y, z) in the body frame [m].
    pub fairlead_m: [f64; 3],
    /// Anchor (x, y, z) [m].
    pub anchor_m: [f64; 3],
    /// Lines at this fairlead.
    pub count: u32,
    /// EA per line [N].
    pub ea_n: f64,
    /// Unstretched length L0 [m].
    pub unstretched_length_m: f64,
    /// Steel area of one line [m²] = π (D² − (D − 2t)²) / 4.
    pub steel_area_m2: f64,
}

/// The state of a tendon group at one body position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TendonForce {
    /// Tension per line [N] (0 when slack).
    pub tension_n: f64,
    /// Stretched length l [m].
    pub length_m: f64,
    /// Generalised force of all `count` lines on the body (surge [N], heave [N], pitch [N m]).
    pub q: [f64; 3],
    /// Whether the line is slack (l ≤ L0).
    pub slack: bool,
    /// Unit vector fairlead → anchor, x and z components.
    pub dir_xz: [f64; 2],
    /// Fairlead offset from the reference point in the world frame (r_x, r_z) [m].
    pub arm: [f64; 2],
}

impl Tendon {
    /// Validates entry `index` (0-based) of `[[tendon]]`.
    ///
    /// # Errors
    /// [`PlanarError::Invalid`] naming the key for a non-finite position, an anchor not below its
    /// fairlead, a count outside 1..=1000, EA, length or section not > 0, a wall thicker than the
    /// radius, or a pretension not > 0; [`PlanarError::Conflict`]/[`PlanarError::Missing`] for
    /// the length/pretension pair.
    pub fn new(index: usize, spec: &TendonSpec) -> Result<Tendon, PlanarError> {
        let name = spec
            .name
            .clone()
            .unwrap_or_else(|| format!("tendon-{}", index + 1));
        let key = |f: &str| format!("[[tendon]] {name} {f}");
        for (i, v) in spec.fairlead_m.iter().enumerate() {
            if !v.is_finite() {
                return Err(PlanarError::invalid(
                    &format!("{}[{i}]", key("fairlead_m")),
                    *v,
                    "a finite number (m)",
                ));
            }
        }
        for (i, v) in spec.anchor_m.iter().enumerate() {
            if !v.is_finite() {
                return Err(PlanarError::invalid(
                    &format!("{}[{i}]", key("anchor_m")),
                    *v,
                    "a finite number (m)",
                ));
            }
        }
        if spec.anchor_m[2] >= spec.fairlead_m[2] {
            return Err(PlanarError::invalid(
                &format!("{}[2]", key("anchor_m")),
                spec.anchor_m[2],
                &format!(
                    "below the fairlead, z < {} m (an anchor above its fairlead)",
                    spec.fairlead_m[2]
                ),
            ));
        }
        let count = spec.count.unwrap_or(1);
        if !(1..=1000).contains(&count) {
            return Err(PlanarError::invalid(
                &key("count"),
                count as f64,
                "an integer from 1 to 1000",
            ));
        }
        let positive = |f: &str, v: f64, unit: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(PlanarError::invalid(
                    &key(f),
                    v,
                    &format!("a finite number > 0 {unit}"),
                ))
            }
        };
        let ea = positive("ea_n", spec.ea_n, "N")?;
        let d = positive("outer_diameter_m", spec.outer_diameter_m, "m")?;
        let t = positive("wall_thickness_m", spec.wall_thickness_m, "m")?;
        if t > 0.5 * d {
            return Err(PlanarError::invalid(
                &key("wall_thickness_m"),
                t,
                &format!(
                    "at most the outer radius {} m (a wall thicker than the radius)",
                    0.5 * d
                ),
            ));
        }
        let di = d - 2.0 * t;
        let area = 0.25 * PI * (d * d - di * di);
        let rest = dist(spec.fairlead_m, spec.anchor_m);
        let l0 = match (spec.unstretched_length_m, spec.pretension_n) {
            (Some(_), Some(_)) => {
                return Err(PlanarError::Conflict(format!(
                    "both `{}` and `{}` given: give one",
                    key("unstretched_length_m"),
                    key("pretension_n")
                )))
            }
            (Some(l), None) => positive("unstretched_length_m", l, "m")?,
            (None, Some(p)) => {
                let p = positive("pretension_n", p, "N")?;
                rest * ea / (ea + p)
            }
            (None, None) => {
                return Err(PlanarError::Missing(format!(
                    "`{}`: give the unstretched length or the pretension per line",
                    key("unstretched_length_m")
                )))
            }
        };
        Ok(Tendon {
            name,
            fairlead_m: spec.fairlead_m,
            anchor_m: spec.anchor_m,
            count: count as u32,
            ea_n: ea,
            unstretched_length_m: l0,
            steel_area_m2: area,
        })
    }

    /// Axial stiffness of one taut line EA / L0 [N/m].
    pub fn axial_stiffness_n_per_m(&self) -> f64 {
        self.ea_n / self.unstretched_length_m
    }

    /// Tension per line, force and geometry at body position q = (x, z, θ) [m, m, rad].
    ///
    /// Fairlead P = (x + p_x cos θ + p_z sin θ, p_y, z − p_x sin θ + p_z cos θ); l = |A − P|;
    /// T = EA/L0 (l − L0) when l > L0, else 0; the force T (A − P)/l acts at P, its moment
    /// about the reference point is F_x r_z − F_z r_x (r = P − (x, 0, z)).
    pub fn at(&self, q: [f64; 3]) -> TendonForce {
        self.at_rotated(q, Rotation::cached(q[2]))
    }

    /// [`Tendon::at`] with the pitch's rotation `rot` (of q[2]) given.
    #[inline]
    pub fn at_rotated(&self, q: [f64; 3], rot: Rotation) -> TendonForce {
        let [px, py, pz] = self.fairlead_m;
        let (rx, rz) = rot.apply(px, pz);
        let p = [q[0] + rx, py, q[1] + rz];
        let d = [
            self.anchor_m[0] - p[0],
            self.anchor_m[1] - p[1],
            self.anchor_m[2] - p[2],
        ];
        let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let slack = l <= self.unstretched_length_m;
        let t = if slack {
            0.0
        } else {
            self.axial_stiffness_n_per_m() * (l - self.unstretched_length_m)
        };
        let n = f64::from(self.count);
        let (fx, fz) = (n * t * d[0] / l, n * t * d[2] / l);
        TendonForce {
            tension_n: t,
            length_m: l,
            q: [fx, fz, fx * rz - fz * rx],
            slack,
            dir_xz: [d[0] / l, d[2] / l],
            arm: [rx, rz],
        }
    }

    /// Tangent stiffness −∂Q/∂q (3×3) of the group at q (analytic):
    /// K = Jᵀ S J + e₃ e₃ᵀ (F_x r_x + F_z r_z), J = [[1, 0, r_z], [0, 1, −r_x]],
    /// S = n [k u uᵀ + (T/l)(I − u uᵀ)] restricted to x-z (u the unit vector to the anchor,
    /// k = EA/L0 when taut, 0 when slack).
    pub fn stiffness(&self, q: [f64; 3]) -> [[f64; 3]; 3] {
        let f = self.at(q);
        let n = f64::from(self.count);
        let k = if f.slack {
            0.0
        } else {
            self.axial_stiffness_n_per_m()
        };
        let tl = f.tension_n / f.length_m;
        let u = f.dir_xz;
        let mut s = [[0.0; 2]; 2];
        for (i, row) in s.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let delta = if i == j { 1.0 } else { 0.0 };
                *v = n * (k * u[i] * u[j] + tl * (delta - u[i] * u[j]));
            }
        }
        let [rx, rz] = f.arm;
        let jac = [[1.0, 0.0, rz], [0.0, 1.0, -rx]];
        let mut out = [[0.0; 3]; 3];
        for (a, row) in out.iter_mut().enumerate() {
            for (b, v) in row.iter_mut().enumerate() {
                let mut sum = 0.0;
                for i in 0..2 {
                    for j in 0..2 {
                        sum += jac[i][a] * s[i][j] * jac[j][b];
                    }
                }
                *v = sum;
            }
        }
        out[2][2] += f.q[0] * rx + f.q[1] * rz;
        out
    }

    /// Linearised tension per line per unit generalised displacement at q:
    /// dT = −k u · (J dq) [N per m, m, rad] (0 when slack).
    pub fn tension_gradient(&self, q: [f64; 3]) -> [f64; 3] {
        let f = self.at(q);
        if f.slack {
            return [0.0; 3];
        }
        let k = self.axial_stiffness_n_per_m();
        let [ux, uz] = f.dir_xz;
        let [rx, rz] = f.arm;
        [-k * ux, -k * uz, -k * (ux * rz - uz * rx)]
    }
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}
