//! Strip theory on the hull members: Froude-Krylov plus added-mass inertia, relative-velocity
//! drag, the dynamic pressure on submerged member ends, the added-mass matrix, MacCamy-Fuchs
//! inertia on vertical surface-piercing columns, and the wind thrust at hub height.
//!
//! Each member's submerged part at rest (the segment below z = 0) is cut into
//! [`STRIPS_PER_MEMBER`] Gauss-Legendre strips of length dl at (x_s, z_s), axis e (3-D unit
//! vector). N = I − e eᵀ (restricted to x-z) projects on the plane normal to the axis, and
//! J_s = [[1, 0, z_s], [0, 1, −x_s]] maps the body velocity (ẋ, ż, θ̇) to the strip's (linear,
//! at rest). Per strip, with A = π D²/4:
//!
//! - inertia ρ (1 + Ca) A dl N a_w, a_w the wave acceleration (Airy, at the strip's rest
//!   position, to the still-water level: no stretching);
//! - added mass Ca ρ A dl J_sᵀ N J_s (summed: the added-mass matrix, frequency independent);
//! - drag ½ ρ Cd D dl |v_n| v_n, v_n the normal part of u_w + U_c − (strip velocity);
//! - MacCamy-Fuchs (vertical surface-piercing members with `maccamy_fuchs = true`): the
//!   horizontal inertia coefficient becomes the complex Cm = −4i / (π (kR)² (J1'(kR) − i Y1'(kR)))
//!   (e^{iωt} convention: |Cm| = the MacCamy-Fuchs coefficient, its phase a lag that grows with
//!   kR, Cm → 2 as kR → 0); the added mass keeps Ca.
//!
//! Each submerged member end carries the dynamic pressure p = ρ g a K(z) cos(ωt − kx) on its
//! area, pushing along the axis into the member (the bottom of a column lifts it); members that
//! meet end to end are not detected (each submerged end counts as a free end cap).

use super::body::Rotation;
use super::PlanarError;
use crate::sea::gauss::GaussLegendre;
use crate::sea::{Airy, Complex64};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Gauss-Legendre strips per member (over its submerged part at rest).
pub const STRIPS_PER_MEMBER: usize = 20;

/// Raw `[[hydro.members]]` entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MemberSpec {
    /// Name; default `member-K`.
    #[serde(default)]
    pub name: Option<String>,
    /// First end (x, y, z) [m], body frame.
    pub from_m: [f64; 3],
    /// Second end (x, y, z) [m], body frame.
    pub to_m: [f64; 3],
    /// Diameter D [m].
    pub diameter_m: f64,
    /// Drag coefficient Cd [-].
    pub cd: f64,
    /// Added-mass coefficient Ca [-].
    pub ca: f64,
    /// MacCamy-Fuchs inertia (vertical surface-piercing members only); default false.
    #[serde(default)]
    pub maccamy_fuchs: bool,
    /// The member's inertia (Froude-Krylov, added mass, end pressure) comes from the case's
    /// `[hydro] potential_flow` files; its drag stays strip theory. Default false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub potential_flow: bool,
}

/// A validated member.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Member {
    /// Name.
    pub name: String,
    /// First end [m], body frame.
    pub from_m: [f64; 3],
    /// Second end [m], body frame.
    pub to_m: [f64; 3],
    /// Diameter [m].
    pub diameter_m: f64,
    /// Cd [-].
    pub cd: f64,
    /// Ca [-].
    pub ca: f64,
    /// MacCamy-Fuchs inertia.
    pub maccamy_fuchs: bool,
    /// Inertia from the potential-flow files (drag from the strips).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub potential_flow: bool,
    /// Length [m].
    pub length_m: f64,
}

impl Member {
    /// Validates entry `index` (0-based) of `[[hydro.members]]` in water of depth `depth` [m].
    ///
    /// # Errors
    /// [`PlanarError::Invalid`] naming the key: non-finite ends, zero length, ends below the sea
    /// bed, D not > 0, Cd or Ca negative, MacCamy-Fuchs on a member that is not vertical and
    /// surface piercing.
    #[allow(clippy::float_cmp)] // exact equality of the given coordinates defines "vertical"
    pub fn new(index: usize, spec: &MemberSpec, depth: f64) -> Result<Member, PlanarError> {
        let name = spec
            .name
            .clone()
            .unwrap_or_else(|| format!("member-{}", index + 1));
        let key = |f: &str| format!("[[hydro.members]] {name} {f}");
        for (f, p) in [("from_m", spec.from_m), ("to_m", spec.to_m)] {
            for (i, v) in p.iter().enumerate() {
                if !v.is_finite() {
                    return Err(PlanarError::invalid(
                        &format!("{}[{i}]", key(f)),
                        *v,
                        "a finite number (m)",
                    ));
                }
            }
            if p[2] < -depth {
                return Err(PlanarError::invalid(
                    &format!("{}[2]", key(f)),
                    p[2],
                    "at or above the sea bed, z >= -water_depth_m",
                ));
            }
        }
        let d = [
            spec.to_m[0] - spec.from_m[0],
            spec.to_m[1] - spec.from_m[1],
            spec.to_m[2] - spec.from_m[2],
        ];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        if !(len > 0.0) {
            return Err(PlanarError::invalid(
                &key("to_m"),
                len,
                "a point other than from_m (a member of zero length)",
            ));
        }
        if !(spec.diameter_m.is_finite() && spec.diameter_m > 0.0) {
            return Err(PlanarError::invalid(
                &key("diameter_m"),
                spec.diameter_m,
                "a finite number > 0 m",
            ));
        }
        for (f, v) in [("cd", spec.cd), ("ca", spec.ca)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(PlanarError::invalid(&key(f), v, "a finite number >= 0"));
            }
        }
        if spec.maccamy_fuchs {
            let vertical = d[0] == 0.0 && d[1] == 0.0;
            let piercing =
                spec.from_m[2].min(spec.to_m[2]) < 0.0 && spec.from_m[2].max(spec.to_m[2]) >= 0.0;
            if !(vertical && piercing) {
                return Err(PlanarError::invalid(
                    &key("maccamy_fuchs"),
                    1.0,
                    "false unless the member is vertical (same x and y at both ends) and \
                     pierces the surface",
                ));
            }
        }
        if spec.potential_flow && spec.maccamy_fuchs {
            return Err(PlanarError::invalid(
                &key("maccamy_fuchs"),
                1.0,
                "false on a member with potential_flow = true (its inertia comes from the \
                 potential-flow files)",
            ));
        }
        Ok(Member {
            name,
            from_m: spec.from_m,
            to_m: spec.to_m,
            diameter_m: spec.diameter_m,
            cd: spec.cd,
            ca: spec.ca,
            maccamy_fuchs: spec.maccamy_fuchs,
            potential_flow: spec.potential_flow,
            length_m: len,
        })
    }

    /// Radius [m].
    pub fn radius_m(&self) -> f64 {
        0.5 * self.diameter_m
    }
    /// Cross-section area π D² / 4 [m²].
    pub fn area_m2(&self) -> f64 {
        0.25 * PI * self.diameter_m * self.diameter_m
    }
    /// World position of body-frame point `p` at body position q (x, y, z) [m].
    pub fn world_point(&self, p: [f64; 3], q: [f64; 3]) -> [f64; 3] {
        self.world_point_rotated(p, q, Rotation::cached(q[2]))
    }
    /// [`Member::world_point`] with the pitch's rotation `rot` (of q[2]) given.
    #[inline]
    pub fn world_point_rotated(&self, p: [f64; 3], q: [f64; 3], rot: Rotation) -> [f64; 3] {
        let (rx, rz) = rot.apply(p[0], p[2]);
        [q[0] + rx, p[1], q[1] + rz]
    }
}

/// One strip at rest.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Strip {
    /// Member index.
    pub member: usize,
    /// Rest position x [m].
    pub x_m: f64,
    /// Rest position z [m].
    pub z_m: f64,
    /// Axis unit vector (x, y, z).
    pub axis: [f64; 3],
    /// Strip length dl [m] (Gauss weight).
    pub length_m: f64,
    /// Diameter [m].
    pub diameter_m: f64,
    /// Cd [-].
    pub cd: f64,
    /// Ca [-].
    pub ca: f64,
    /// MacCamy-Fuchs inertia.
    pub maccamy_fuchs: bool,
    /// Inertia from the potential-flow files: the strip carries drag only.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub potential_flow: bool,
}

impl Strip {
    /// Normal projection N = I − e eᵀ restricted to x-z.
    pub fn normal(&self) -> [[f64; 2]; 2] {
        let (ex, ez) = (self.axis[0], self.axis[2]);
        [[1.0 - ex * ex, -ex * ez], [-ex * ez, 1.0 - ez * ez]]
    }
    /// J_s = [[1, 0, z_s], [0, 1, −x_s]].
    pub fn jacobian(&self) -> [[f64; 3]; 2] {
        [[1.0, 0.0, self.z_m], [0.0, 1.0, -self.x_m]]
    }
    /// ½ ρ Cd D dl [kg/m].
    pub fn drag_coefficient(&self, rho: f64) -> f64 {
        0.5 * rho * self.cd * self.diameter_m * self.length_m
    }
}

/// A submerged member end at rest.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EndCap {
    /// Position x [m].
    pub x_m: f64,
    /// Position z [m].
    pub z_m: f64,
    /// Unit vector along the axis into the member (x, z components).
    pub inward: [f64; 2],
    /// Area [m²].
    pub area_m2: f64,
    /// On a potential-flow member (its pressure is in the files' excitation).
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub potential_flow: bool,
}

/// The strips and end caps of the members' submerged parts at rest.
pub fn discretise(members: &[Member]) -> (Vec<Strip>, Vec<EndCap>) {
    let gl = GaussLegendre::new(STRIPS_PER_MEMBER);
    let mut strips = Vec::new();
    let mut caps = Vec::new();
    for (mi, m) in members.iter().enumerate() {
        let (a, b) = (m.from_m, m.to_m);
        let e = [
            (b[0] - a[0]) / m.length_m,
            (b[1] - a[1]) / m.length_m,
            (b[2] - a[2]) / m.length_m,
        ];
        // submerged parameter range s ∈ [s0, s1] ⊂ [0, L]
        let (s0, s1) = if a[2] < 0.0 && b[2] <= 0.0 {
            (0.0, m.length_m)
        } else if a[2] >= 0.0 && b[2] >= 0.0 {
            continue;
        } else {
            let sc = -a[2] / e[2];
            if a[2] < 0.0 {
                (0.0, sc)
            } else {
                (sc, m.length_m)
            }
        };
        for (s, w) in gl.mapped(s0, s1) {
            strips.push(Strip {
                member: mi,
                x_m: a[0] + s * e[0],
                z_m: a[2] + s * e[2],
                axis: e,
                length_m: w,
                diameter_m: m.diameter_m,
                cd: m.cd,
                ca: m.ca,
                maccamy_fuchs: m.maccamy_fuchs,
                potential_flow: m.potential_flow,
            });
        }
        for (p, inward) in [(a, [e[0], e[2]]), (b, [-e[0], -e[2]])] {
            if p[2] < 0.0 {
                caps.push(EndCap {
                    x_m: p[0],
                    z_m: p[2],
                    inward,
                    area_m2: m.area_m2(),
                    potential_flow: m.potential_flow,
                });
            }
        }
    }
    (strips, caps)
}

/// Adds c Jᵀ N J to `out` (a 3×3 matrix from a strip's 2×2 normal block).
pub fn add_strip_matrix(out: &mut [[f64; 3]; 3], s: &Strip, c: f64) {
    let n = s.normal();
    let j = s.jacobian();
    for (a, row) in out.iter_mut().enumerate() {
        for (b, v) in row.iter_mut().enumerate() {
            let mut sum = 0.0;
            for i in 0..2 {
                for k in 0..2 {
                    sum += j[i][a] * n[i][k] * j[k][b];
                }
            }
            *v += c * sum;
        }
    }
}

/// The strip-theory added-mass matrix Σ Ca ρ A dl J_sᵀ N J_s [kg, kg m, kg m²] (strips of
/// potential-flow members left out: their added mass is in the files).
pub fn added_mass(strips: &[Strip], rho: f64) -> [[f64; 3]; 3] {
    let mut a = [[0.0; 3]; 3];
    for s in strips.iter().filter(|s| !s.potential_flow) {
        add_strip_matrix(
            &mut a,
            s,
            s.ca * rho * 0.25 * PI * s.diameter_m * s.diameter_m * s.length_m,
        );
    }
    a
}

/// Airy transfer functions at a point (x, z) per unit wave amplitude (e^{iωt}, phase relative
/// to η at x = 0): horizontal and vertical velocity [m/s per m] and dynamic pressure [Pa per m].
#[derive(Debug, Clone, Copy)]
pub struct PointKinematics {
    /// u.
    pub u: Complex64,
    /// w.
    pub w: Complex64,
    /// p / (ρ g) [m per m].
    pub p_over_rho_g: Complex64,
}

/// Linear kinematics at (x, z) for frequency ω with wavenumber k (z clamped to ≤ 0).
pub fn kinematics(airy: &Airy, omega: f64, k: f64, x: f64, z: f64) -> PointKinematics {
    let f = WaveFactors::new(airy, omega, k);
    f.at(f.phase(x), z)
}

/// The depth factors of one frequency that [`kinematics`] shares between points: the RAO
/// grids and the records' transfer functions evaluate every strip at every frequency, and a
/// column's strips share one x (so one phase). The same operations as [`kinematics`], so the
/// same bits.
#[derive(Debug, Clone, Copy)]
pub struct WaveFactors {
    omega: f64,
    k: f64,
    h: f64,
    /// 1 − e^{−2kh}.
    den_s: f64,
    /// 1 + e^{−2kh}.
    den_k: f64,
}

impl WaveFactors {
    /// The factors of ω [rad/s] with wavenumber k [rad/m] in `airy`'s depth.
    #[inline]
    pub fn new(airy: &Airy, omega: f64, k: f64) -> WaveFactors {
        let h = airy.depth();
        WaveFactors {
            omega,
            k,
            h,
            den_s: -(-2.0 * k * h).exp_m1(),
            den_k: 1.0 + (-2.0 * k * h).exp(),
        }
    }
    /// The phase e^{−ikx} of abscissa x [m].
    #[inline]
    pub fn phase(&self, x: f64) -> Complex64 {
        Complex64::from_polar(1.0, -self.k * x)
    }
    /// The kinematics at depth z [m] (clamped to ≤ 0) of a point whose phase is
    /// [`WaveFactors::phase`]`(x)`.
    #[inline]
    pub fn at(&self, ph: Complex64, z: f64) -> PointKinematics {
        let (k, h, omega) = (self.k, self.h, self.omega);
        let z = z.min(0.0);
        let ez = (k * z).exp();
        let c = ez * (1.0 + (-2.0 * k * (z + h)).exp()) / self.den_s;
        let s = ez * -(-2.0 * k * (z + h)).exp_m1() / self.den_s;
        let kk = ez * (1.0 + (-2.0 * k * (z + h)).exp()) / self.den_k;
        PointKinematics {
            u: ph * (omega * c),
            w: ph * Complex64::new(0.0, -omega * s),
            p_over_rho_g: ph * kk,
        }
    }
}

/// (u, w) per unit amplitude at every strip for frequency ω with wavenumber k, appended to
/// `out` in the strips' order: [`kinematics`] at each strip's rest position, the phase
/// evaluated once per run of strips with the same x (the same bits).
pub fn strip_kinematics(
    strips: &[Strip],
    airy: &Airy,
    omega: f64,
    k: f64,
    out: &mut Vec<[Complex64; 2]>,
) {
    let f = WaveFactors::new(airy, omega, k);
    let mut last: Option<(u64, Complex64)> = None;
    for s in strips {
        let ph = match last {
            Some((bits, ph)) if bits == s.x_m.to_bits() => ph,
            _ => {
                let ph = f.phase(s.x_m);
                last = Some((s.x_m.to_bits(), ph));
                ph
            }
        };
        let p = f.at(ph, s.z_m);
        out.push([p.u, p.w]);
    }
}

/// The complex MacCamy-Fuchs inertia coefficient for kR (e^{iωt} convention).
///
/// The Bessel functions are libm's `j0`, `j1`, `y0`, `y1` (a few times more accurate than
/// [`crate::sea::bessel`]'s quadrature and about 1000 times faster, measured in that module's
/// doc): the planar model evaluates the coefficient at every frequency of its variance and
/// drag-linearisation grid (20000 frequencies) and of every record's wave components, where the
/// quadrature made a 60-frequency `rao --hs` take seconds. The surge model's reported Cm keeps
/// the quadrature so that its printed bits do not change.
pub fn maccamy_fuchs(kr: f64) -> Complex64 {
    let j1p = libm::j0(kr) - libm::j1(kr) / kr;
    let y1p = libm::y0(kr) - libm::y1(kr) / kr;
    Complex64::new(0.0, -4.0) / (Complex64::new(j1p, -y1p) * (PI * kr * kr))
}

/// Complex generalised force at rest of the horizontal and vertical strip force `f` (x, z) at
/// (x_s, z_s): (f_x, f_z, f_x z_s − f_z x_s).
fn generalised(f: [Complex64; 2], x: f64, z: f64) -> [Complex64; 3] {
    [f[0], f[1], f[0] * z - f[1] * x]
}

/// Wave-inertia and end-pressure excitation per unit wave amplitude at ω (no drag):
/// (surge [N/m], heave [N/m], pitch [N m/m]). Strips and ends of potential-flow members are
/// left out (their excitation is in the files).
pub fn inertia_excitation(
    strips: &[Strip],
    caps: &[EndCap],
    airy: &Airy,
    rho: f64,
    omega: f64,
    k: f64,
) -> [Complex64; 3] {
    let mut kin = Vec::with_capacity(strips.len());
    strip_kinematics(strips, airy, omega, k, &mut kin);
    inertia_excitation_from(strips, caps, airy, rho, omega, k, &kin)
}

/// [`inertia_excitation`] with the strips' (u, w) of [`strip_kinematics`] given (`kin[s]` for
/// strip s).
pub fn inertia_excitation_from(
    strips: &[Strip],
    caps: &[EndCap],
    airy: &Airy,
    rho: f64,
    omega: f64,
    k: f64,
    kin: &[[Complex64; 2]],
) -> [Complex64; 3] {
    let g = airy.gravity();
    let mut out = [Complex64::new(0.0, 0.0); 3];
    let iw = Complex64::new(0.0, omega);
    // The MacCamy-Fuchs coefficient depends on kR only: computed once per diameter (the
    // strips of a member share it; the Bessel functions are the costly part).
    let mut mf_cache: Option<(f64, Complex64)> = None;
    for (s, kin) in strips.iter().zip(kin).filter(|(s, _)| !s.potential_flow) {
        let a = [iw * kin[0], iw * kin[1]];
        let n = s.normal();
        let area = 0.25 * PI * s.diameter_m * s.diameter_m;
        let base = rho * area * s.length_m;
        let cm_x = if s.maccamy_fuchs {
            match mf_cache {
                Some((d, c)) if d.to_bits() == s.diameter_m.to_bits() => c,
                _ => {
                    let c = maccamy_fuchs(k * 0.5 * s.diameter_m);
                    mf_cache = Some((s.diameter_m, c));
                    c
                }
            }
        } else {
            Complex64::new(1.0 + s.ca, 0.0)
        };
        let cm_z = Complex64::new(1.0 + s.ca, 0.0);
        let an = [
            n[0][0] * a[0] + n[0][1] * a[1],
            n[1][0] * a[0] + n[1][1] * a[1],
        ];
        let f = [an[0] * cm_x * base, an[1] * cm_z * base];
        let q = generalised(f, s.x_m, s.z_m);
        for i in 0..3 {
            out[i] += q[i];
        }
    }
    let wf = WaveFactors::new(airy, omega, k);
    for c in caps.iter().filter(|c| !c.potential_flow) {
        let p = wf.at(wf.phase(c.x_m), c.z_m).p_over_rho_g * (rho * g * c.area_m2);
        let q = generalised([p * c.inward[0], p * c.inward[1]], c.x_m, c.z_m);
        for i in 0..3 {
            out[i] += q[i];
        }
    }
    out
}

/// Linear drag excitation per unit amplitude of strip weights `c_lin[s]` [N s/m per strip]:
/// Σ c J_sᵀ N (u, w).
pub fn drag_excitation(
    strips: &[Strip],
    c_lin: &[f64],
    airy: &Airy,
    omega: f64,
    k: f64,
) -> [Complex64; 3] {
    let mut out = [Complex64::new(0.0, 0.0); 3];
    for (s, &c) in strips.iter().zip(c_lin) {
        if c == 0.0 {
            continue;
        }
        let kin = kinematics(airy, omega, k, s.x_m, s.z_m);
        let n = s.normal();
        let f = [
            (kin.u * n[0][0] + kin.w * n[0][1]) * c,
            (kin.u * n[1][0] + kin.w * n[1][1]) * c,
        ];
        let q = generalised(f, s.x_m, s.z_m);
        for i in 0..3 {
            out[i] += q[i];
        }
    }
    out
}

/// Normal relative velocity of a strip (x-z components) and its 3-D magnitude, for the
/// relative velocity v = (v_x, v_z) (fluid minus strip; no y component).
#[inline]
pub fn normal_velocity(s: &Strip, v: [f64; 2]) -> ([f64; 2], f64) {
    let dot = v[0] * s.axis[0] + v[1] * s.axis[2];
    let vn = [v[0] - dot * s.axis[0], v[1] - dot * s.axis[2]];
    let mag2 = (v[0] * v[0] + v[1] * v[1] - dot * dot).max(0.0);
    (vn, mag2.sqrt())
}

/// Generalised quadratic drag of one strip for the relative velocity v (fluid − strip) [m/s].
#[inline]
pub fn strip_drag(s: &Strip, rho: f64, v: [f64; 2]) -> [f64; 3] {
    strip_drag_with(s, s.drag_coefficient(rho), v)
}

/// [`strip_drag`] with the strip's ½ ρ Cd D dl ([`Strip::drag_coefficient`]) given.
#[inline]
pub fn strip_drag_with(s: &Strip, drag_coefficient: f64, v: [f64; 2]) -> [f64; 3] {
    let (vn, mag) = normal_velocity(s, v);
    let c = drag_coefficient * mag;
    let f = [c * vn[0], c * vn[1]];
    [f[0], f[1], f[0] * s.z_m - f[1] * s.x_m]
}

/// Mean drag of a uniform current `uc` [m/s] along x on the resting members.
pub fn current_load(strips: &[Strip], rho: f64, uc: f64) -> [f64; 3] {
    let mut out = [0.0; 3];
    for s in strips {
        let q = strip_drag(s, rho, [uc, 0.0]);
        for i in 0..3 {
            out[i] += q[i];
        }
    }
    out
}

/// Raw `[wind]` keys of the planar model (besides today's `thrust_n`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WindExtra {
    /// Hub height [m] (body frame), where the thrust acts.
    pub hub_height_m: Option<f64>,
    /// Aerodynamic damping on the hub's horizontal velocity [N s/m]; default 0.
    pub aero_damping_n_s_m: Option<f64>,
}

/// Validated wind: a mean thrust at hub height with optional aerodynamic damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Wind {
    /// Mean thrust [N] (along +x).
    pub thrust_n: f64,
    /// Hub height [m] (body frame).
    pub hub_height_m: f64,
    /// Aerodynamic damping [N s/m] on the hub's horizontal velocity.
    pub aero_damping_n_s_m: f64,
}

impl Wind {
    /// Validates.
    ///
    /// # Errors
    /// [`PlanarError::Invalid`] for non-finite values or negative damping;
    /// [`PlanarError::Missing`] for a thrust without hub height.
    pub fn new(thrust: f64, extra: WindExtra) -> Result<Wind, PlanarError> {
        if !thrust.is_finite() {
            return Err(PlanarError::invalid(
                "[wind] thrust_n",
                thrust,
                "a finite number (N)",
            ));
        }
        let hub =
            match extra.hub_height_m {
                Some(h) if h.is_finite() => h,
                Some(h) => {
                    return Err(PlanarError::invalid(
                        "[wind] hub_height_m",
                        h,
                        "a finite number (m)",
                    ))
                }
                None if thrust != 0.0 => return Err(PlanarError::Missing(
                    "`[wind] hub_height_m`: the planar model needs the height where the thrust \
                     acts"
                        .into(),
                )),
                None => 0.0,
            };
        let c = extra.aero_damping_n_s_m.unwrap_or(0.0);
        if !(c.is_finite() && c >= 0.0) {
            return Err(PlanarError::invalid(
                "[wind] aero_damping_n_s_m",
                c,
                "a finite number >= 0 N s/m",
            ));
        }
        Ok(Wind {
            thrust_n: thrust,
            hub_height_m: hub,
            aero_damping_n_s_m: c,
        })
    }

    /// Thrust as a generalised force at body position q (horizontal, at the displaced hub).
    pub fn load(&self, q: [f64; 3]) -> [f64; 3] {
        self.load_rotated(Rotation::cached(q[2]))
    }

    /// [`Wind::load`] at the pitch of `rot` (the thrust does not depend on the position).
    #[inline]
    pub fn load_rotated(&self, rot: Rotation) -> [f64; 3] {
        let (_, rz) = rot.apply(0.0, self.hub_height_m);
        [self.thrust_n, 0.0, self.thrust_n * rz]
    }

    /// Linear aerodynamic damping matrix c Jᵀ e_x e_xᵀ J at the hub.
    pub fn damping(&self) -> [[f64; 3]; 3] {
        let c = self.aero_damping_n_s_m;
        let h = self.hub_height_m;
        [[c, 0.0, c * h], [0.0, 0.0, 0.0], [c * h, 0.0, c * h * h]]
    }
}
