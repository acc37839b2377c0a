//! Hydrostatics of the hull members: exact buoyancy of each circular cylinder cut by the
//! still-water plane at the displaced position, and the small-displacement stiffness.
//!
//! A cylinder of area A = π R², second moment I = π R⁴ / 4, whose axis crosses the plane z = 0
//! at axial distance L_s from its submerged end, making an angle φ with the vertical, has (while
//! the plane cuts neither end cap, |R tan φ| < L_s) the displaced volume V = A L_s and, in its
//! own frame (ζ along the axis from the submerged end, ξ across it in the vertical plane through
//! the axis, positive up-slope), the centre of buoyancy ζ_c = L_s / 2 + tan²φ I / (2 A L_s),
//! ξ_c = −tan φ I / (A L_s): the integral of the wedge ζ ≤ L_s − ξ tan φ over the disc.
//! A fully submerged member displaces A L at its mid-point. A cut through an end cap (extreme
//! tilt) keeps the same formulas with the cap ignored (stated simplification).

use super::body::Rotation;
use super::members::Member;
use std::f64::consts::PI;

/// Buoyancy of the members at body position q = (x, z, θ) [m, m, rad], as (generalised force
/// (surge [N], heave [N], pitch [N m]), displaced volume [m³]). The force is ρ g V upwards at
/// the centre of buoyancy; waves are not included (their pressure is in the wave loads).
pub fn buoyancy(members: &[Member], rho: f64, g: f64, q: [f64; 3]) -> ([f64; 3], f64) {
    buoyancy_rotated(members, rho, g, q, Rotation::cached(q[2]))
}

/// [`buoyancy`] with the pitch's rotation `rot` (of q[2]) given.
#[inline]
pub fn buoyancy_rotated(
    members: &[Member],
    rho: f64,
    g: f64,
    q: [f64; 3],
    rot: Rotation,
) -> ([f64; 3], f64) {
    let mut out = [0.0; 3];
    let mut vol = 0.0;
    for m in members {
        let (v, c) = displaced_rotated(m, q, rot);
        if v > 0.0 {
            let f = rho * g * v;
            // moment of (0, f) at arm (c − origin): −f r_x
            out[1] += f;
            out[2] -= f * (c[0] - q[0]);
            vol += v;
        }
    }
    (out, vol)
}

/// Displaced volume [m³] and centre of buoyancy (x, z) [m] of one member at q.
pub fn displaced(m: &Member, q: [f64; 3]) -> (f64, [f64; 2]) {
    displaced_rotated(m, q, Rotation::cached(q[2]))
}

/// [`displaced`] with the pitch's rotation `rot` (of q[2]) given.
#[inline]
pub fn displaced_rotated(m: &Member, q: [f64; 3], rot: Rotation) -> (f64, [f64; 2]) {
    let a = m.world_point_rotated(m.from_m, q, rot);
    let b = m.world_point_rotated(m.to_m, q, rot);
    let area = m.area_m2();
    let len = m.length_m;
    // lower end first
    let (lo, hi) = if a[2] <= b[2] { (a, b) } else { (b, a) };
    if lo[2] >= 0.0 {
        return (0.0, [0.0, 0.0]);
    }
    if hi[2] <= 0.0 {
        return (area * len, [0.5 * (lo[0] + hi[0]), 0.5 * (lo[2] + hi[2])]);
    }
    // (one division per quantity: this runs at every stage of the time-domain integration)
    let inv_len = 1.0 / len;
    let e = [
        (hi[0] - lo[0]) * inv_len,
        (hi[1] - lo[1]) * inv_len,
        (hi[2] - lo[2]) * inv_len,
    ];
    let ls = -lo[2] / e[2];
    // unit vector across the axis, in the vertical plane through the axis, pointing up-slope
    let nz = [-e[2] * e[0], -e[2] * e[1], 1.0 - e[2] * e[2]];
    let nn = (nz[0] * nz[0] + nz[1] * nz[1] + nz[2] * nz[2]).sqrt();
    let sin_phi = nn;
    let cos_phi = e[2];
    let (zeta, xi, nx, nzz) = if nn > 0.0 {
        let t = sin_phi / cos_phi;
        let r2 = m.radius_m() * m.radius_m();
        let i = 0.25 * PI * r2 * r2;
        let ti_over = t * i / (area * ls);
        let inv_nn = 1.0 / nn;
        (
            0.5 * ls + 0.5 * t * ti_over,
            -ti_over,
            nz[0] * inv_nn,
            nz[2] * inv_nn,
        )
    } else {
        (0.5 * ls, 0.0, 0.0, 0.0)
    };
    (
        area * ls,
        [
            lo[0] + zeta * e[0] + xi * nx,
            lo[2] + zeta * e[2] + xi * nzz,
        ],
    )
}

/// Hydrostatic summary at rest (q = 0) for vertical surface-piercing members and submerged ones.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Waterplane {
    /// Waterplane area A_wp [m²] (surface-piercing members, their cross-section over cos φ).
    pub area_m2: f64,
    /// First moment Σ A x [m³] about the y axis.
    pub first_moment_m3: f64,
    /// Second moment about the y axis through the origin Σ (I + A x²) [m⁴].
    pub second_moment_m4: f64,
    /// Displaced volume V [m³].
    pub volume_m3: f64,
    /// Centre of buoyancy x_B [m].
    pub cb_x_m: f64,
    /// Centre of buoyancy z_B [m].
    pub cb_z_m: f64,
}

/// Waterplane properties and displaced volume at rest. Surface-piercing members are taken as
/// vertical for the waterplane (a tilted one is counted with its horizontal cut A / cos φ and
/// the second moment of a circle: stated simplification).
pub fn waterplane(members: &[Member]) -> Waterplane {
    let q = [0.0; 3];
    let mut w = Waterplane {
        area_m2: 0.0,
        first_moment_m3: 0.0,
        second_moment_m4: 0.0,
        volume_m3: 0.0,
        cb_x_m: 0.0,
        cb_z_m: 0.0,
    };
    let (mut sx, mut sz) = (0.0, 0.0);
    for m in members {
        let (v, c) = displaced(m, q);
        w.volume_m3 += v;
        sx += v * c[0];
        sz += v * c[1];
        let (za, zb) = (m.from_m[2], m.to_m[2]);
        if za.min(zb) < 0.0 && za.max(zb) > 0.0 || (za.min(zb) < 0.0 && za.max(zb) == 0.0) {
            let t = za.max(zb) - za.min(zb);
            let cos_phi = t / m.length_m;
            let s = -za.min(zb) / t;
            let (lo, hi) = if za <= zb {
                (m.from_m, m.to_m)
            } else {
                (m.to_m, m.from_m)
            };
            let x = lo[0] + s * (hi[0] - lo[0]);
            let a = m.area_m2() / cos_phi;
            w.area_m2 += a;
            w.first_moment_m3 += a * x;
            w.second_moment_m4 += 0.25 * PI * m.radius_m().powi(4) + a * x * x;
        }
    }
    if w.volume_m3 > 0.0 {
        w.cb_x_m = sx / w.volume_m3;
        w.cb_z_m = sz / w.volume_m3;
    }
    w
}

/// Small-displacement hydrostatic-plus-gravity stiffness at rest (closed form, for checks):
/// K33 = ρ g A_wp, K35 = K53 = −ρ g Σ A x, K55 = ρ g (Σ(I + A x²) + V z_B) − m g z_G, the rest
/// ρ g V x_B and m g x_G terms in K15/K51 are zero for a body with x_B, x_G on the axis; they are
/// kept here as K55-only terms (the general sway coupling needs the centre offsets: K35 uses the
/// waterplane first moment).
pub fn small_displacement_stiffness(
    w: &Waterplane,
    rho: f64,
    g: f64,
    mass_kg: f64,
    cg_z_m: f64,
) -> [[f64; 3]; 3] {
    let rg = rho * g;
    let mut k = [[0.0; 3]; 3];
    k[1][1] = rg * w.area_m2;
    k[1][2] = -rg * w.first_moment_m3;
    k[2][1] = k[1][2];
    k[2][2] = rg * (w.second_moment_m4 + w.volume_m3 * w.cb_z_m) - mass_kg * g * cg_z_m;
    k
}
