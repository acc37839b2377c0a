//! The rigid body: mass, centre of gravity and pitch inertia, from `[body]` or `[[body.parts]]`.

use super::PlanarError;
use serde::{Deserialize, Serialize};

/// One part of the body (`[[body.parts]]`): a mass with its own pitch inertia.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartSpec {
    /// Name (optional, for messages).
    #[serde(default)]
    pub name: Option<String>,
    /// Mass [kg].
    pub mass_kg: f64,
    /// Centre of mass x [m] (body frame, forward).
    #[serde(default)]
    pub x_m: f64,
    /// Centre of mass z [m] (body frame, up from the still-water level).
    pub z_m: f64,
    /// Own pitch inertia about the part's centre of mass [kg m²].
    pub iyy_cg_kg_m2: f64,
}

/// Raw `[body]` table: totals, or a list of parts (exclusive).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Total mass [kg].
    pub mass_kg: Option<f64>,
    /// Centre of gravity x [m]; default 0.
    pub cg_x_m: Option<f64>,
    /// Centre of gravity z [m].
    pub cg_z_m: Option<f64>,
    /// Pitch inertia about the centre of gravity [kg m²].
    pub iyy_cg_kg_m2: Option<f64>,
    /// Parts summed instead of the totals.
    #[serde(default)]
    pub parts: Vec<PartSpec>,
}

/// A validated rigid body in the x-z plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Body {
    /// Mass m [kg].
    pub mass_kg: f64,
    /// Centre of gravity x_G [m] (body frame).
    pub cg_x_m: f64,
    /// Centre of gravity z_G [m] (body frame).
    pub cg_z_m: f64,
    /// Pitch inertia about the centre of gravity I_G [kg m²].
    pub iyy_cg_kg_m2: f64,
}

fn pos(key: &str, v: f64, unit: &str) -> Result<f64, PlanarError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(PlanarError::invalid(
            key,
            v,
            &format!("a finite number > 0 {unit}"),
        ))
    }
}

fn fin(key: &str, v: f64) -> Result<f64, PlanarError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(PlanarError::invalid(key, v, "a finite number"))
    }
}

impl Body {
    /// Validates `[body]`.
    ///
    /// # Errors
    /// [`PlanarError::Invalid`] naming the key for a mass or inertia that is not finite and > 0
    /// or a position that is not finite; [`PlanarError::Conflict`] when totals and parts are both
    /// given; [`PlanarError::Missing`] when neither is complete.
    pub fn new(spec: &BodySpec) -> Result<Body, PlanarError> {
        if !spec.parts.is_empty() {
            for (key, given) in [
                ("[body] mass_kg", spec.mass_kg.is_some()),
                ("[body] cg_x_m", spec.cg_x_m.is_some()),
                ("[body] cg_z_m", spec.cg_z_m.is_some()),
                ("[body] iyy_cg_kg_m2", spec.iyy_cg_kg_m2.is_some()),
            ] {
                if given {
                    return Err(PlanarError::Conflict(format!(
                        "both `{key}` and `[[body.parts]]` given: give the totals or the parts, \
                         not both"
                    )));
                }
            }
            let mut m = 0.0;
            let mut sx = 0.0;
            let mut sz = 0.0;
            for (i, p) in spec.parts.iter().enumerate() {
                let k = |f: &str| format!("[[body.parts]] #{} {}", i + 1, f);
                pos(&k("mass_kg"), p.mass_kg, "kg")?;
                fin(&k("x_m"), p.x_m)?;
                fin(&k("z_m"), p.z_m)?;
                pos(&k("iyy_cg_kg_m2"), p.iyy_cg_kg_m2, "kg m²")?;
                m += p.mass_kg;
                sx += p.mass_kg * p.x_m;
                sz += p.mass_kg * p.z_m;
            }
            let (xg, zg) = (sx / m, sz / m);
            let iyy = spec
                .parts
                .iter()
                .map(|p| p.iyy_cg_kg_m2 + p.mass_kg * ((p.x_m - xg).powi(2) + (p.z_m - zg).powi(2)))
                .sum();
            return Ok(Body {
                mass_kg: m,
                cg_x_m: xg,
                cg_z_m: zg,
                iyy_cg_kg_m2: iyy,
            });
        }
        let missing = |key: &str| {
            PlanarError::Missing(format!(
                "`[body] {key}`: give mass_kg, cg_z_m and iyy_cg_kg_m2 (cg_x_m optional), or a \
                 list of [[body.parts]]"
            ))
        };
        let m = pos(
            "[body] mass_kg",
            spec.mass_kg.ok_or_else(|| missing("mass_kg"))?,
            "kg",
        )?;
        let zg = fin(
            "[body] cg_z_m",
            spec.cg_z_m.ok_or_else(|| missing("cg_z_m"))?,
        )?;
        let xg = fin("[body] cg_x_m", spec.cg_x_m.unwrap_or(0.0))?;
        let iyy = pos(
            "[body] iyy_cg_kg_m2",
            spec.iyy_cg_kg_m2.ok_or_else(|| missing("iyy_cg_kg_m2"))?,
            "kg m²",
        )?;
        Ok(Body {
            mass_kg: m,
            cg_x_m: xg,
            cg_z_m: zg,
            iyy_cg_kg_m2: iyy,
        })
    }

    /// The rigid-body mass matrix about the origin for (surge, heave, pitch) at pitch `theta`
    /// [rad] (the CG offset rotates with the body):
    /// `[[m, 0, m r_z], [0, m, −m r_x], [m r_z, −m r_x, I_G + m (r_x² + r_z²)]]` with
    /// (r_x, r_z) the rotated CG offset. At θ = 0, r = (x_G, z_G).
    pub fn mass_matrix(&self, theta: f64) -> [[f64; 3]; 3] {
        self.mass_matrix_rotated(Rotation::cached(theta))
    }

    /// [`Body::mass_matrix`] at the pitch of `rot`.
    #[inline]
    pub fn mass_matrix_rotated(&self, rot: Rotation) -> [[f64; 3]; 3] {
        let (rx, rz) = self.cg_offset_rotated(rot);
        let m = self.mass_kg;
        [
            [m, 0.0, m * rz],
            [0.0, m, -m * rx],
            [m * rz, -m * rx, self.iyy_cg_kg_m2 + m * (rx * rx + rz * rz)],
        ]
    }

    /// The CG offset from the reference point in the world frame at pitch `theta` [rad]:
    /// (x_G cos θ + z_G sin θ, −x_G sin θ + z_G cos θ) [m].
    pub fn cg_offset(&self, theta: f64) -> (f64, f64) {
        rotate(self.cg_x_m, self.cg_z_m, theta)
    }

    /// [`Body::cg_offset`] at the pitch of `rot`.
    #[inline]
    pub fn cg_offset_rotated(&self, rot: Rotation) -> (f64, f64) {
        rot.apply(self.cg_x_m, self.cg_z_m)
    }
}

/// A body-frame offset (px, pz) [m] rotated by pitch θ [rad] (positive about +y: a point at +x
/// moves down, a point above the origin towards +x).
///
/// sin θ and cos θ of the last θ are kept per thread: one evaluation of the equations of motion
/// rotates the CG, every fairlead and every member end by the same θ (about ten calls), and
/// `sin_cos` was a tenth of a planar record's time. The values are the same bits either way.
#[inline]
pub fn rotate(px: f64, pz: f64, theta: f64) -> (f64, f64) {
    Rotation::cached(theta).apply(px, pz)
}

/// The largest |pitch| [rad] [`Rotation::of_series`] takes by its series.
pub(crate) const SERIES_PITCH_RAD: f64 = 0.1;

/// sin θ and cos θ of one pitch θ, for rotating every body-frame offset of one evaluation of
/// the equations of motion by the same θ ([`rotate`]'s arithmetic, so the same bits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation {
    s: f64,
    c: f64,
}

impl Rotation {
    /// The rotation by pitch `theta` [rad].
    #[inline]
    pub fn of(theta: f64) -> Rotation {
        let (s, c) = theta.sin_cos();
        Rotation { s, c }
    }
    /// [`Rotation::of`] by the Taylor series of sin and cos to θ¹¹ and θ¹² where |θ| ≤
    /// [`SERIES_PITCH_RAD`] (the first term left out is below 2e-22 relative there; the values
    /// are within 1 ulp of libm's, `series_rotation_is_within_one_ulp_of_libm`), libm's beyond:
    /// a polynomial instead of a libm call at every stage of the planar time domain.
    #[inline]
    pub(crate) fn of_series(theta: f64) -> Rotation {
        if theta.abs() > SERIES_PITCH_RAD {
            return Rotation::of(theta);
        }
        let x = theta * theta;
        let s = theta
            * (1.0
                + x * (-1.0 / 6.0
                    + x * (1.0 / 120.0
                        + x * (-1.0 / 5040.0
                            + x * (1.0 / 362_880.0 + x * (-1.0 / 39_916_800.0))))));
        let c = 1.0
            + x * (-0.5
                + x * (1.0 / 24.0
                    + x * (-1.0 / 720.0
                        + x * (1.0 / 40_320.0
                            + x * (-1.0 / 3_628_800.0 + x * (1.0 / 479_001_600.0))))));
        Rotation { s, c }
    }
    /// [`Rotation::of`] through [`rotate`]'s per-thread cache of the last θ.
    #[inline]
    pub(crate) fn cached(theta: f64) -> Rotation {
        let (s, c) = sin_cos_cached(theta);
        Rotation { s, c }
    }
    /// The body-frame offset (px, pz) [m] rotated: (px cos θ + pz sin θ, −px sin θ + pz cos θ).
    #[inline]
    pub fn apply(&self, px: f64, pz: f64) -> (f64, f64) {
        let (s, c) = (self.s, self.c);
        (px * c + pz * s, -px * s + pz * c)
    }
}

fn sin_cos_cached(theta: f64) -> (f64, f64) {
    use std::cell::Cell;
    thread_local! {
        static LAST: Cell<(u64, f64, f64)> = const { Cell::new((0, 0.0, 1.0)) };
    }
    LAST.with(|last| {
        let (bits, s, c) = last.get();
        if bits == theta.to_bits() {
            (s, c)
        } else {
            let (s, c) = theta.sin_cos();
            last.set((theta.to_bits(), s, c));
            (s, c)
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series' sin and cos against libm's at 200,001 pitches over ±0.1 rad and at the
    /// edges: within 1 ulp (of the value; measured 0.99993); beyond the range, libm's own bits.
    #[test]
    fn series_rotation_is_within_one_ulp_of_libm() {
        let mut worst = 0.0f64;
        let n = 100_000;
        for i in -n..=n {
            let theta = SERIES_PITCH_RAD * f64::from(i) / f64::from(n);
            let r = Rotation::of_series(theta);
            let (s, c) = theta.sin_cos();
            for (got, want) in [(r.s, s), (r.c, c)] {
                if want != 0.0 {
                    worst = worst.max((got - want).abs() / (want.abs() * f64::EPSILON));
                } else {
                    assert!(got.abs() <= f64::MIN_POSITIVE, "θ = {theta}: {got}");
                }
            }
        }
        assert!(worst <= 1.0, "{worst} ulp");
        let out = Rotation::of_series(0.1 + 1e-12);
        assert_eq!(out, Rotation::of(0.1 + 1e-12));
    }
}
