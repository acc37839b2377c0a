//! The planar surge-heave-pitch model: statics against closed forms and an independent residual,
//! stiffness, natural periods against the characteristic polynomial, the tension split of a pitch
//! moment, the set-down surge model, added mass, excitation, MacCamy-Fuchs, bad input.
#![allow(clippy::needless_range_loop, clippy::float_cmp)]

use std::f64::consts::PI;
use tlp_surge::case::Case;
use tlp_surge::model::TendonModel;
use tlp_surge::planar::{linalg, modes::modes};

const RHO: f64 = 1025.0;
const G: f64 = 9.81;
const R: f64 = 10.0; // column radius [m]
const DRAFT: f64 = 30.0;
const MASS: f64 = 6.0e6;
const ZG: f64 = -10.0;
const IYY: f64 = 2.0e9;
const XF: f64 = 20.0; // fairlead radius [m]
const ZF: f64 = -30.0;
const ZA: f64 = -300.0;

fn pretension() -> f64 {
    (RHO * G * PI * R * R * DRAFT - MASS * G) / 4.0
}

/// Two tendon groups of two lines at x = ±20 m, balanced exactly at rest.
fn simple(ea: f64) -> Case {
    simple_with(ea, "")
}

fn simple_with(ea: f64, extra: &str) -> Case {
    let text = format!(
        "water_density_kg_m3 = {RHO:e}\ngravity_m_s2 = {G:e}\n\
         [body]\nmass_kg = {MASS:e}\ncg_z_m = {ZG:e}\niyy_cg_kg_m2 = {IYY:e}\n\
         [hydro]\nwater_depth_m = 300.0\n\
         [[hydro.members]]\nfrom_m = [0.0, 0.0, {:e}]\nto_m = [0.0, 0.0, 10.0]\n\
         diameter_m = {:e}\ncd = 0.0\nca = 1.0\n\
         [[tendon]]\nname = \"down\"\nfairlead_m = [{XF:e}, 0.0, {ZF:e}]\nanchor_m = [{XF:e}, 0.0, {ZA:e}]\n\
         count = 2\nea_n = {ea:e}\npretension_n = {:e}\nouter_diameter_m = 0.5\nwall_thickness_m = 0.03\n\
         [[tendon]]\nname = \"up\"\nfairlead_m = [{:e}, 0.0, {ZF:e}]\nanchor_m = [{:e}, 0.0, {ZA:e}]\n\
         count = 2\nea_n = {ea:e}\npretension_n = {:e}\nouter_diameter_m = 0.5\nwall_thickness_m = 0.03\n",
        -DRAFT,
        2.0 * R,
        pretension(),
        -XF,
        -XF,
        pretension()
    ) + extra;
    Case::from_toml_str(&text).unwrap()
}

fn mit() -> Case {
    Case::from_path(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp-planar.toml"
    ))
    .unwrap()
}

/// The MIT/NREL case with plain Morison inertia (Cm = 1 + Ca) on the column instead of the
/// shipped MacCamy-Fuchs, for the closed-form Morison integrals.
fn mit_morison() -> Case {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp-planar.toml"
    ))
    .unwrap();
    assert!(text.contains("maccamy_fuchs = true"));
    Case::from_toml_str(&text.replace("maccamy_fuchs = true", "maccamy_fuchs = false")).unwrap()
}

/// Small-displacement stiffness at rest of the simple model, written out by hand.
fn closed_form_stiffness(ea: f64) -> [[f64; 3]; 3] {
    let t = pretension();
    let l = ZF - ZA;
    let l0 = l * ea / (ea + t);
    let k = ea / l0;
    let n = 2.0;
    let area = PI * R * R;
    let inertia = PI * R.powi(4) / 4.0;
    let vol = area * DRAFT;
    let zb = -DRAFT / 2.0;
    let mut kk = [[0.0; 3]; 3];
    for x in [XF, -XF] {
        kk[0][0] += n * t / l;
        kk[0][2] += n * t / l * ZF;
        kk[1][1] += n * k;
        kk[1][2] += -n * k * x;
        kk[2][2] += n * (t / l * ZF * ZF + k * x * x - t * ZF);
    }
    kk[2][0] = kk[0][2];
    kk[2][1] = kk[1][2];
    kk[1][1] += RHO * G * area;
    kk[2][2] += RHO * G * (inertia + vol * zb) - MASS * G * ZG;
    kk
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn stiffness_at_rest_matches_closed_form() {
    let ea = 2.0e9;
    let case = simple(ea);
    let p = case.planar().unwrap();
    let eq = p.equilibrium_under([0.0; 3], false).unwrap();
    assert!(
        eq.surge_m.abs() < 1e-9 && eq.heave_m.abs() < 1e-9 && eq.pitch_rad.abs() < 1e-12,
        "{eq:?}"
    );
    let k = p.stiffness([0.0; 3], false);
    let c = closed_form_stiffness(ea);
    let scale = [c[0][0], c[1][1], c[2][2]];
    for i in 0..3 {
        for j in 0..3 {
            let tol = 1e-7 * (scale[i] * scale[j]).sqrt();
            assert!(
                (k[i][j] - c[i][j]).abs() < tol,
                "K[{i}][{j}] = {} vs {}",
                k[i][j],
                c[i][j]
            );
        }
    }
}

/// Buoyancy of the vertical column at (x, z, θ) by quadrature over its disc (independent of the
/// wedge formulas): (vertical force, moment about the reference point).
fn disc_buoyancy(q: [f64; 3]) -> (f64, f64) {
    let (s, c) = q[2].sin_cos();
    let gl = tlp_surge::sea::GaussLegendre::new(16);
    let (mut v, mut mx) = (0.0, 0.0);
    let na = 64;
    for (r, wr) in gl.mapped(0.0, R) {
        for ia in 0..na {
            let a = 2.0 * PI * (ia as f64 + 0.5) / na as f64;
            let xi = r * a.cos();
            let w = wr * r * 2.0 * PI / na as f64;
            // body point (xi, zeta) has world z = z − xi sinθ + zeta cosθ; submerged below 0
            let zstar = ((xi * s - q[1]) / c).min(10.0);
            let len = zstar + DRAFT;
            if len <= 0.0 {
                continue;
            }
            let zeta_mean = 0.5 * (zstar - DRAFT);
            v += w * len;
            // world x of the element's centroid relative to the reference point
            mx += w * len * (xi * c + zeta_mean * s);
        }
    }
    (RHO * G * v, -RHO * G * mx)
}

/// The exact residual of the simple model at q under a force F at height h, written
/// independently of the library (tendon geometry by hand, buoyancy by disc quadrature).
fn independent_residual(ea: f64, q: [f64; 3], f: f64, h: f64) -> [f64; 3] {
    let t0 = pretension();
    let l_rest = ZF - ZA;
    let l0 = l_rest * ea / (ea + t0);
    let (s, c) = q[2].sin_cos();
    let mut r = [0.0; 3];
    for x in [XF, -XF] {
        let px = q[0] + x * c + ZF * s;
        let pz = q[1] - x * s + ZF * c;
        let (dx, dz) = (x - px, ZA - pz);
        let l = dx.hypot(dz);
        let t = (ea / l0 * (l - l0)).max(0.0);
        let (fx, fz) = (2.0 * t * dx / l, 2.0 * t * dz / l);
        r[0] += fx;
        r[1] += fz;
        r[2] += fx * (pz - q[1]) - fz * (px - q[0]);
    }
    let (b, mb) = disc_buoyancy(q);
    r[1] += b - MASS * G;
    r[2] += mb + MASS * G * (ZG * s); // gravity at the CG (0, ZG): moment m g r_x
    r[0] += f;
    r[2] += f * h * c; // horizontal force at body point (0, h): arm r_z = h cos θ
    r
}

#[test]
fn static_equilibrium_small_force_matches_closed_form_and_large_force_the_exact_residual() {
    let ea = 2.0e9;
    let case = simple(ea);
    let p = case.planar().unwrap();
    let k = closed_form_stiffness(ea);
    // small force: linear theory
    let (f, h) = (1.0e4, 40.0);
    let eq = p.equilibrium_under([f, 0.0, f * h], false).unwrap();
    let lin = linalg::solve_real(&k, [f, 0.0, f * h]).unwrap();
    assert!(
        rel(eq.surge_m, lin[0]) < 1e-4,
        "{} vs {}",
        eq.surge_m,
        lin[0]
    );
    assert!(
        rel(eq.pitch_rad, lin[2]) < 1e-4,
        "{} vs {}",
        eq.pitch_rad,
        lin[2]
    );
    assert!(
        (eq.heave_m - lin[1]).abs() < 1e-4,
        "{} vs {}",
        eq.heave_m,
        lin[1]
    );
    // large force at a fixed body point (the library's constant load acts at the rest arm, so
    // compare against a residual with the moment F h: use the locked form h cos θ ≈ h by giving
    // the moment explicitly and checking the independent residual with the same load)
    let (f, h) = (2.0e6, 0.0);
    let eq = p.equilibrium_under([f, 0.0, f * h], false).unwrap();
    assert!(eq.surge_m > 5.0, "{eq:?}");
    let r = independent_residual(ea, eq.q(), f, h);
    let w = MASS * G;
    assert!(
        r[0].abs() < 1e-9 * w && r[1].abs() < 1e-9 * w && r[2].abs() < 1e-9 * w * XF,
        "{r:?}"
    );
    // and the linear estimate is off by the geometric nonlinearity (set-down), not by 10x
    let lin = linalg::solve_real(&k, [f, 0.0, 0.0]).unwrap();
    assert!(
        rel(eq.surge_m, lin[0]) < 0.05,
        "{} vs {}",
        eq.surge_m,
        lin[0]
    );
}

#[test]
fn wind_thrust_at_hub_satisfies_the_independent_residual() {
    let ea = 2.0e9;
    let (f, h) = (1.0e6, 60.0);
    let case = simple_with(
        ea,
        &format!("[wind]\nthrust_n = {f:e}\nhub_height_m = {h:e}\n"),
    );
    let p = case.planar().unwrap();
    let eq = p.equilibrium(0.0).unwrap();
    assert!(eq.pitch_rad > 1e-4, "{eq:?}");
    let r = independent_residual(ea, eq.q(), f, h);
    let w = MASS * G;
    assert!(
        r[0].abs() < 1e-9 * w && r[1].abs() < 1e-9 * w && r[2].abs() < 1e-9 * w * XF,
        "{r:?}"
    );
}

#[test]
fn buoyancy_matches_disc_quadrature_when_tilted() {
    let case = simple(2.0e9);
    let p = case.planar().unwrap();
    for q in [[0.0, 0.0, 0.1], [3.0, -2.0, -0.2], [0.0, 1.5, 0.3]] {
        let gb = p.gravity_and_buoyancy(q);
        let (b, mb) = disc_buoyancy(q);
        let (s, _) = q[2].sin_cos();
        assert!(
            rel(gb[1] + MASS * G, b) < 1e-12,
            "{q:?}: {} vs {b}",
            gb[1] + MASS * G
        );
        let m_expected = mb + MASS * G * ZG * s;
        assert!(
            (gb[2] - m_expected).abs() < 1e-10 * b * R,
            "{q:?}: {} vs {m_expected}",
            gb[2]
        );
    }
}

#[test]
fn tendon_stiffness_matches_finite_differences_of_the_force() {
    use tlp_surge::planar::tendon::{Tendon, TendonSpec};
    let t = Tendon::new(
        0,
        &TendonSpec {
            name: None,
            fairlead_m: [12.0, 5.0, -20.0],
            anchor_m: [15.0, 7.0, -150.0],
            count: Some(3),
            ea_n: 1e9,
            unstretched_length_m: Some(129.0),
            pretension_n: None,
            outer_diameter_m: 0.5,
            wall_thickness_m: 0.02,
        },
    )
    .unwrap();
    let q = [2.0, -0.3, 0.05];
    let k = t.stiffness(q);
    let steps = [1e-4, 1e-4, 1e-6];
    for j in 0..3 {
        let (mut qp, mut qm) = (q, q);
        qp[j] += steps[j];
        qm[j] -= steps[j];
        let (fp, fm) = (t.at(qp).q, t.at(qm).q);
        for i in 0..3 {
            let fd = -(fp[i] - fm[i]) / (2.0 * steps[j]);
            assert!(
                (k[i][j] - fd).abs() < 1e-6 * k[i][i].abs().max(k[j][j].abs()),
                "K[{i}][{j}] {} vs {fd}",
                k[i][j]
            );
        }
        let g = t.tension_gradient(q);
        let fd = (t.at(qp).tension_n - t.at(qm).tension_n) / (2.0 * steps[j]);
        assert!(
            (g[j] - fd).abs() < 1e-6 * g[0].abs().max(g[1].abs()),
            "dT/dq{j} {} vs {fd}",
            g[j]
        );
    }
}

/// det(K − λ M) by hand.
fn det3(a: [[f64; 3]; 3]) -> f64 {
    a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
}

#[test]
fn natural_periods_match_the_characteristic_polynomial() {
    let case = mit();
    let p = case.planar().unwrap();
    let eq = p.equilibrium(0.0).unwrap();
    let lin = p.linearise(eq);
    let m = linalg::add(&lin.mass, &lin.added_mass);
    let mut k = lin.stiffness;
    for i in 0..3 {
        for j in 0..i {
            let s = 0.5 * (k[i][j] + k[j][i]);
            k[i][j] = s;
            k[j][i] = s;
        }
    }
    let f = |lam: f64| {
        let mut a = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = k[i][j] - lam * m[i][j];
            }
        }
        det3(a)
    };
    // roots of det(K − λ M) by a log scan and bisection
    let mut roots = Vec::new();
    let mut lam = 1e-4;
    let mut prev = f(lam);
    while lam < 1e3 {
        let next = lam * 1.01;
        let fv = f(next);
        if prev.signum() != fv.signum() {
            let (mut lo, mut hi) = (lam, next);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if f(mid).signum() == f(lo).signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        lam = next;
        prev = fv;
    }
    assert_eq!(roots.len(), 3, "{roots:?}");
    let md = modes(&m, &lin.stiffness, p.lever_m()).unwrap();
    let mut w2: Vec<f64> = md.iter().map(|m| m.omega_rad_s.powi(2)).collect();
    w2.sort_by(f64::total_cmp);
    for (a, b) in w2.iter().zip(&roots) {
        assert!(rel(*a, *b) < 1e-9, "{a} vs {b}");
    }
    // surge longest, then pitch and heave of a few seconds
    assert_eq!(md[0].name, "surge");
    assert!(md[0].period_s > 40.0 && md[0].period_s < 80.0, "{md:?}");
    assert!(md[1].period_s > 1.0 && md[1].period_s < 6.0, "{md:?}");
    assert!(md[2].period_s > 1.0 && md[2].period_s < 6.0, "{md:?}");
    // each shape satisfies K φ = ω² M φ
    for mode in &md {
        let w2 = mode.omega_rad_s.powi(2);
        for i in 0..3 {
            let kp: f64 = (0..3).map(|j| k[i][j] * mode.shape[j]).sum();
            let mp: f64 = (0..3).map(|j| m[i][j] * mode.shape[j]).sum();
            assert!(
                (kp - w2 * mp).abs() < 1e-8 * k[i][i].abs() * 30.0,
                "{mode:?} row {i}"
            );
        }
    }
}

#[test]
fn pitch_moment_splits_over_the_tendons_as_m_x_over_sum_x2() {
    // stiff tendons: the tendons' axial stiffness dominates the pitch stiffness
    let ea = 1.0e13;
    let case = simple(ea);
    let p = case.planar().unwrap();
    let moment = 1.0e6;
    let eq = p.equilibrium_under([0.0, 0.0, moment], false).unwrap();
    let sum_x2: f64 = p
        .tendons()
        .iter()
        .map(|t| f64::from(t.count) * t.fairlead_m[0].powi(2))
        .sum();
    for t in p.tendons() {
        let dt = t.at(eq.q()).tension_n - t.at([0.0; 3]).tension_n;
        let expected = -moment * t.fairlead_m[0] / sum_x2;
        assert!(rel(dt, expected) < 2e-3, "{}: {dt} vs {expected}", t.name);
    }
    // and for real tendons the split is M k x_i / K55 (the rest of K55 carries the remainder)
    let ea = 2.0e9;
    let case = simple(ea);
    let p = case.planar().unwrap();
    let k = closed_form_stiffness(ea);
    let eq = p.equilibrium_under([0.0, 0.0, moment], false).unwrap();
    let theta = linalg::solve_real(&k, [0.0, 0.0, moment]).unwrap();
    for t in p.tendons() {
        let dt = t.at(eq.q()).tension_n - t.at([0.0; 3]).tension_n;
        // dT = k (dz − x dθ) for a vertical tendon (linear)
        let expected = t.axial_stiffness_n_per_m() * (theta[1] - t.fairlead_m[0] * theta[2]);
        assert!(rel(dt, expected) < 1e-3, "{}: {dt} vs {expected}", t.name);
    }
}

#[test]
fn pitch_locked_reproduces_the_set_down_surge_model() {
    for ea in [2.0e9, 1.0e12] {
        let case = simple(ea);
        let p = case.planar().unwrap();
        let setdown = case.platform().tendons(TendonModel::SetDown).unwrap();
        for x in [0.5, 5.0, 20.0, 60.0] {
            let eq = p
                .equilibrium_locked([0.0; 3], false, [Some(x), None, Some(0.0)])
                .unwrap();
            let force = -p.restoring(eq.q())[0];
            let expected = setdown.force(x);
            assert!(
                rel(force, expected) < 1e-9,
                "EA {ea}, x {x}: {force} vs {expected}"
            );
            assert!(
                (-eq.heave_m - setdown.setdown(x)).abs() < 1e-9 * (1.0 + setdown.setdown(x)),
                "x {x}: set-down {} vs {}",
                -eq.heave_m,
                setdown.setdown(x)
            );
        }
    }
}

#[test]
fn mit_strip_added_mass_in_surge_is_the_cylinders() {
    let case = mit();
    let a = case.planar().unwrap().added_mass();
    let expected = RHO * PI * 18.0f64.powi(2) / 4.0 * 47.89;
    // the issue asks for 10 %; strip theory with Ca = 1 gives it to quadrature rounding
    assert!(rel(a[0][0], expected) < 0.10);
    assert!(rel(a[0][0], expected) < 1e-12, "{} vs {expected}", a[0][0]);
    // pitch coupling: ∫ z dz over the draft, and ∫ z² dz
    assert!(rel(a[0][2], -expected * 47.89 / 2.0) < 1e-12);
    assert!(rel(a[2][2], expected * 47.89f64.powi(2) / 3.0) < 1e-12);
    assert_eq!(a[1][1], 0.0);
    // and the surge model sees it
    assert!(rel(case.platform().added_mass_kg(), expected) < 1e-12);
}

#[test]
fn column_excitation_matches_the_closed_form_integrals() {
    use tlp_surge::planar::members::inertia_excitation;
    let case = mit_morison();
    let p = case.planar().unwrap();
    let airy = p.airy();
    for omega in [0.3, 0.628, 1.2, 2.5] {
        let k = airy.wavenumber(omega).unwrap();
        let x = inertia_excitation(p.strips(), p.caps(), airy, RHO, omega, k);
        let area = PI * 81.0;
        let surge = RHO * 2.0 * area * omega * omega * airy.depth_integral(k, 47.89);
        assert!(
            rel(x[0].im, surge) < 1e-10 && x[0].re.abs() < 1e-10 * surge,
            "{omega}: {:?} vs {surge}",
            x[0]
        );
        let heave = RHO * G * area * (k * (200.0 - 47.89)).cosh() / (k * 200.0).cosh();
        assert!(
            rel(x[1].re, heave) < 1e-10 && x[1].im.abs() < 1e-10 * heave,
            "{omega}: {:?} vs {heave}",
            x[1]
        );
        // pitch: ∫ z C(z) dz in closed form: [z sinh k(z+h) / k − cosh k(z+h) / k²] / sinh kh
        let h = 200.0;
        let prim = |z: f64| {
            (z * (k * (z + h)).sinh() / k - (k * (z + h)).cosh() / (k * k)) / (k * h).sinh()
        };
        let pitch = RHO * 2.0 * area * omega * omega * (prim(0.0) - prim(-47.89));
        assert!(rel(x[2].im, pitch) < 1e-9, "{omega}: {:?} vs {pitch}", x[2]);
    }
}

#[test]
fn maccamy_fuchs_coefficient_matches_the_existing_magnitude_and_lags() {
    use tlp_surge::planar::members::maccamy_fuchs;
    for kr in [0.05, 0.3, 1.0, 1.5, 2.0, 3.0] {
        let c = maccamy_fuchs(kr);
        assert!(rel(c.norm(), tlp_surge::sea::bessel::maccamy_fuchs_cm(kr)) < 1e-12);
        // a lag while J1'(kR) > 0 (kR below its first zero, 1.8412), a lead beyond
        assert_eq!(c.arg() < 0.0, kr < 1.8412, "{kr}: {c}");
    }
    let c = maccamy_fuchs(1e-3);
    assert!((c.re - 2.0).abs() < 1e-5 && c.im.abs() < 1e-5, "{c}");
}

#[test]
fn mit_mean_thrust_splits_the_up_and_down_wave_tendons_by_about_one_meganewton() {
    let case = mit();
    let p = case.planar().unwrap();
    let eq = p.equilibrium(0.0).unwrap();
    let rest = p.equilibrium_under([0.0; 3], false).unwrap();
    let t = |name: &str, q: [f64; 3]| {
        p.tendons()
            .iter()
            .find(|t| t.name == name)
            .unwrap()
            .at(q)
            .tension_n
    };
    let down = t("downwave", eq.q()) - t("downwave", rest.q());
    let up = t("upwave", eq.q()) - t("upwave", rest.q());
    // 800 kN at about 90 + 48 m above the fairleads over a 54 m lever: ±1 MN
    assert!(down < -0.8e6 && down > -1.2e6, "{down}");
    assert!(up > 0.8e6 && up < 1.2e6, "{up}");
    // pretension from the vertical balance at the equilibrium heave: (rho g V(z) − m g) / 8
    let w = p.waterplane();
    let t0 = (RHO * G * (w.volume_m3 - w.area_m2 * rest.heave_m) - 9297260.0 * G) / 8.0;
    assert!(rest.heave_m > 0.01 && rest.heave_m < 0.03, "{rest:?}"); // rises to stretch the tendons
    assert!(
        rel(case.platform().pretension_n(), t0) < 1e-9,
        "{} vs {t0}",
        case.platform().pretension_n()
    );
}

#[test]
fn far_field_mean_drift_is_the_default_without_a_table_and_offsets_by_the_stiffness() {
    use tlp_surge::planar::DriftSource;
    use tlp_surge::sea::{Gamma, Renormalise, Spectrum, SpectrumKind, SpectrumSpec};
    let case = mit();
    let p = case.planar().unwrap();
    assert_eq!(p.drift_source(), DriftSource::FarField);
    assert!(p.slow_drift().is_none());
    assert!(p
        .warnings()
        .iter()
        .any(|w| w.contains("MacCamy-Fuchs far-field")));
    let s = Spectrum::new(SpectrumSpec {
        kind: SpectrumKind::Jonswap,
        hs_m: 6.0,
        tp_s: 10.0,
        gamma: Gamma::Dnv,
        renormalise: Renormalise::No,
    })
    .unwrap();
    let f = p.mean_drift_n(&s);
    // 2 ∫ S T dω ∝ Hs²: a positive force of order 1e5 N on the 18 m column at Hs 6 m
    assert!(f > 5e4 && f < 3e5, "{f}");
    // the mean offset it causes is K⁻¹ (F, 0, 0) for a force this small (1e-3 of the pretension)
    let q0 = p.equilibrium(0.0).unwrap().q();
    let q1 = p.equilibrium(f).unwrap().q();
    let k = p.linearise(p.equilibrium(0.0).unwrap()).stiffness;
    let want = linalg::solve_real(&k, [f, 0.0, 0.0]).unwrap();
    for d in [0, 2] {
        assert!(
            rel(q1[d] - q0[d], want[d]) < 2e-3,
            "dof {d}: {} vs {}",
            q1[d] - q0[d],
            want[d]
        );
    }
    // "none" turns it off; a [drift] table and mean_drift together are refused
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp-planar.toml"
    ))
    .unwrap();
    let none = text.replace("[hydro]\n", "[hydro]\nmean_drift = \"none\"\n");
    let p = Case::from_toml_str(&none)
        .unwrap()
        .planar()
        .unwrap()
        .clone();
    assert_eq!(p.drift_source(), DriftSource::None);
    assert_eq!(p.mean_drift_n(&s), 0.0);
    let both = format!(
        "{}\n[drift]\nomega_rad_s = [0.1, 2.0]\ncoefficient_n_m2 = [0.0, 1e4]\n",
        text.replace("[hydro]\n", "[hydro]\nmean_drift = \"maccamy-fuchs\"\n")
    );
    let e = err(&both);
    assert!(e.contains("mean_drift") && e.contains("[drift]"), "{e}");
    let table =
        format!("{text}\n[drift]\nomega_rad_s = [0.1, 2.0]\ncoefficient_n_m2 = [0.0, 1e4]\n");
    let p = Case::from_toml_str(&table)
        .unwrap()
        .planar()
        .unwrap()
        .clone();
    assert_eq!(p.drift_source(), DriftSource::Table);
    assert!(p.slow_drift().is_some());
    let e = err(&text.replace("[hydro]\n", "[hydro]\nmean_drift = \"newman\"\n"));
    assert!(e.contains("mean_drift") && e.contains("newman"), "{e}");
}

fn err(text: &str) -> String {
    Case::from_toml_str(text).unwrap_err().to_string()
}

#[test]
fn bad_planar_input_names_the_key() {
    let good = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../cases/mit-nrel-5mw-tlp-planar.toml"
    ))
    .unwrap();
    let cases = [
        (
            "anchor_m = [27.0, 0.0, -200.0]",
            "anchor_m = [27.0, 0.0, -10.0]",
            "downwave anchor_m[2]",
        ),
        ("ea_n = 1.5e9", "ea_n = -1.0", "downwave ea_n"),
        (
            "unstretched_length_m = 151.73",
            "unstretched_length_m = 0.0",
            "downwave unstretched_length_m",
        ),
        (
            "outer_diameter_m = 0.127     #",
            "outer_diameter_m = 0.0     #",
            "downwave outer_diameter_m",
        ),
        (
            "wall_thickness_m = 0.02196   #",
            "wall_thickness_m = 0.07   #",
            "downwave wall_thickness_m",
        ),
        ("mass_kg = 9297260.0", "mass_kg = 1.3e7", "[body] mass_kg"),
        ("mass_kg = 9297260.0", "mass_kg = 0.0", "[body] mass_kg"),
        (
            "iyy_cg_kg_m2 = 8.32e9",
            "iyy_cg_kg_m2 = -1.0",
            "[body] iyy_cg_kg_m2",
        ),
        (
            "to_m = [0.0, 0.0, 10.0]",
            "to_m = [0.0, 0.0, -47.89]",
            "column to_m",
        ),
        ("hub_height_m = 90.0", "", "hub_height_m"),
        ("name = \"MIT", "tendons = 8\nname = \"MIT", "`tendons`"),
        ("cd = 0.6", "cd = 0.6\nfoo = 1", "unknown field `foo`"),
    ];
    for (from, to, key) in cases {
        assert!(good.contains(from), "{from}");
        let text = good.replacen(from, to, 1);
        let e = err(&text);
        assert!(e.contains(key), "{key}: {e}");
    }
    let mixed = good.replacen(
        "[[hydro.members]]\n",
        "[[hydro.columns]]\ndiameter_m = 1.0\ndraft_m = 1.0\nca = 1.0\ncd = 1.0\n[[hydro.members]]\n",
        1,
    );
    assert!(err(&mixed).contains("[[hydro.columns]]"), "{}", err(&mixed));
}

mod time_domain {
    use super::*;
    use tlp_surge::planar::rao::diagonal_damping;
    use tlp_surge::planar::sea::{PlanarSimulator, WaveSet};
    use tlp_surge::planar::Planar;
    use tlp_surge::sea::Complex64;
    use tlp_surge::sea::{
        Amplitudes, Components, Gamma, Grid, Phases, Renormalise, SeaState, Spectrum, SpectrumKind,
        SpectrumSpec, Transient,
    };

    fn mit_no_drag() -> Case {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../cases/mit-nrel-5mw-tlp-planar.toml"
        ))
        .unwrap()
        .replacen("cd = 0.6", "cd = 0.0", 1)
        .replacen(
            "radiation_damping = \"haskind\"",
            "radiation_damping = \"none\"",
            1,
        );
        Case::from_toml_str(&text).unwrap()
    }

    fn spectrum() -> Spectrum {
        Spectrum::new(SpectrumSpec {
            kind: SpectrumKind::Jonswap,
            hs_m: 6.0,
            tp_s: 10.0,
            gamma: Gamma::Dnv,
            renormalise: Renormalise::No,
        })
        .unwrap()
    }

    /// The MIT model without drag, with 5 % of critical damping on each DOF's diagonal.
    fn damped() -> tlp_surge::planar::Planar {
        let case = mit_no_drag();
        let p = case.planar().unwrap().clone();
        let lin = p.linearise(p.equilibrium(0.0).unwrap());
        let b = diagonal_damping(&lin, 0.05);
        p.with_linear_damping(b)
    }

    #[test]
    fn regular_wave_steady_state_matches_the_rao() {
        let p = damped();
        let lin = p.linearise(p.equilibrium(0.0).unwrap());
        let grid = Grid::new(600.0, 0.05).unwrap();
        let sea = SeaState {
            spectrum: spectrum(),
            grid,
            omega_max: 4.0,
            amplitudes: Amplitudes::Deterministic,
        };
        let (k, a, phase) = (60, 1e-3, 0.3);
        let wave = WaveSet::regular(&grid, k, a, phase);
        let w = wave.omega(k - 1);
        let sim = PlanarSimulator::new(p.clone(), sea, Transient::Seconds(4000.0));
        let n = grid.len();
        let mut coef = [Complex64::new(0.0, 0.0); 3];
        let mut tcoef = vec![Complex64::new(0.0, 0.0); p.tendons().len()];
        let mut mean_t = vec![0.0; p.tendons().len()];
        sim.stream(&wave, None, &mut |s| {
            let e = Complex64::from_polar(2.0 / n as f64, -w * s.t);
            for d in 0..3 {
                coef[d] += e * s.q[d];
            }
            for (g, t) in s.tension.iter().enumerate() {
                tcoef[g] += e * *t;
                mean_t[g] += t / n as f64;
            }
        })
        .unwrap();
        let r = p.response(&lin, &vec![0.0; p.strips().len()], w).unwrap();
        let unit = Complex64::from_polar(a, phase);
        for d in 0..3 {
            let expected = r.motion[d] * unit;
            assert!(
                (coef[d] - expected).norm() < 1e-4 * expected.norm(),
                "dof {d}: {} vs {expected}",
                coef[d]
            );
        }
        for g in 0..p.tendons().len() {
            let expected = Planar::tension_response(&lin, g, &r.motion) * unit;
            assert!(
                (tcoef[g] - expected).norm() < 1e-4 * expected.norm(),
                "tendon {g}: {} vs {expected}",
                tcoef[g]
            );
        }
    }

    /// JONSWAP Hs 1 m, Tp 10 s: small enough that no tendon goes slack and the geometric
    /// nonlinearity is below 1e-3 (at Hs 6 m the down-wave tendons of the MIT case go slack
    /// under the mean thrust and the time-domain heave std exceeds the linear one by a third).
    fn small_spectrum() -> Spectrum {
        Spectrum::new(SpectrumSpec {
            kind: SpectrumKind::Jonswap,
            hs_m: 1.0,
            tp_s: 10.0,
            gamma: Gamma::Dnv,
            renormalise: Renormalise::No,
        })
        .unwrap()
    }

    #[test]
    fn irregular_sea_std_matches_the_spectral_std_without_drag() {
        let p = damped();
        let grid = Grid::new(1200.0, 0.1).unwrap();
        let sea = SeaState {
            spectrum: small_spectrum(),
            grid,
            omega_max: 4.0,
            amplitudes: Amplitudes::Deterministic,
        };
        let sim = PlanarSimulator::new(p.clone(), sea.clone(), Transient::Seconds(3000.0));
        for seed in [1, 2, 3] {
            let c = Components::new(
                &sea.spectrum,
                &grid,
                4.0,
                Amplitudes::Deterministic,
                &Phases::Seed(seed),
            )
            .unwrap();
            let wave = WaveSet::of(&c);
            // linearised at the record's mean position, under its mean (far-field) drift
            let drift = p.drift().map_or(0.0, |t| t.mean_force(&c));
            let lin = p.linearise(p.equilibrium(drift).unwrap());
            let fd = sim.frequency_domain(&lin, &wave).unwrap();
            let s = sim.stream(&wave, Some(&c), &mut |_| {}).unwrap();
            // the issue asks for 1 %; at Hs 1 m the heave's second-order set-down leaves 1.3e-3
            for (td, f) in [
                (s.surge.std, fd.surge_std),
                (s.heave.std, fd.heave_std),
                (s.pitch.std, fd.pitch_std),
            ] {
                assert!(rel(td, f) < 3e-3, "seed {seed}: {td} vs {f}");
            }
            for (t, (_, f)) in s.tendons.iter().zip(&fd.tendons) {
                // the side tendons (x = 0) respond to heave only: their small std (12 kN) carries
                // the second-order set-down at 2e-3
                assert!(
                    rel(t.tension.std, *f) < 5e-3,
                    "seed {seed} {}: {} vs {f}",
                    t.name,
                    t.tension.std
                );
                assert_eq!(t.slack_s, 0.0);
            }
        }
    }

    #[test]
    fn energy_is_conserved_without_damping_and_waves() {
        let coarse = energy_drift(0.02);
        let fine = energy_drift(0.01);
        // RK4's energy error falls with the step (a non-conservative force would not)
        assert!(fine.0 < coarse.0 / 10.0, "{coarse:?} -> {fine:?}");
        assert!(
            fine.0 < 1e-6 * fine.1,
            "energy drift {} of {}",
            fine.0,
            fine.1
        );
    }

    /// Kinetic energy ½ q̇ᵀ (M(θ) + A) q̇ plus the potential of the restoring and wind loads
    /// relative to the equilibrium `eq` (−∫ Q·dq along the straight line, 24-point Gauss).
    fn mechanical_energy(
        p: &tlp_surge::planar::Planar,
        eq: [f64; 3],
    ) -> impl Fn([f64; 3], [f64; 3]) -> f64 + '_ {
        let a_mat = p.added_mass();
        let gl = tlp_surge::sea::GaussLegendre::new(24);
        move |q: [f64; 3], v: [f64; 3]| {
            let d = [q[0] - eq[0], q[1] - eq[1], q[2] - eq[2]];
            let potential: f64 = gl
                .mapped(0.0, 1.0)
                .map(|(s, w)| {
                    let x = [eq[0] + s * d[0], eq[1] + s * d[1], eq[2] + s * d[2]];
                    let r = p.restoring(x);
                    let wl = p.wind().load(x);
                    -w * ((r[0] + wl[0]) * d[0] + (r[1] + wl[1]) * d[1] + (r[2] + wl[2]) * d[2])
                })
                .sum();
            let m = linalg::add(&p.body().mass_matrix(q[2]), &a_mat);
            let mut t = 0.0;
            for i in 0..3 {
                for j in 0..3 {
                    t += 0.5 * v[i] * m[i][j] * v[j];
                }
            }
            t + potential
        }
    }

    /// (largest |E(t) − E(0)|, E(0)) over 400 s of free motion at step `dt`.
    fn energy_drift(dt: f64) -> (f64, f64) {
        let case = mit_no_drag();
        let p = case.planar().unwrap().clone();
        let grid = Grid::new(400.0, dt).unwrap();
        let sea = SeaState {
            spectrum: spectrum(),
            grid,
            omega_max: 4.0,
            amplitudes: Amplitudes::Deterministic,
        };
        let sim = PlanarSimulator::new(p.clone(), sea, Transient::Seconds(0.0));
        let eq = p.equilibrium(0.0).unwrap().q();
        let q0 = [eq[0] + 3.0, eq[1] + 0.05, eq[2] + 0.002];
        let energy = mechanical_energy(&p, eq);
        let e0 = energy(q0, [0.0; 3]);
        let mut worst = 0.0f64;
        sim.free(q0, [0.0; 3], &mut |q, v| {
            worst = worst.max((energy(q, v) - e0).abs())
        })
        .unwrap();
        assert!(e0 > 0.0);
        (worst, e0)
    }

    /// `[hydro] additional_linear_damping` (HydroDyn's AddBLin for surge, heave, pitch) enters
    /// the equations of motion as −B q̇: in free motion without waves and drag, the energy lost
    /// equals ∫ q̇ᵀ B q̇ dt (integrated here by the trapezoid rule on the RK4 output), to 0.2 %
    /// of the loss; the key with an asymmetric or energy-feeding matrix is refused by name.
    #[test]
    fn additional_linear_damping_dissipates_its_own_power() {
        let b = [[2.0e5, 0.0, 1.0e6], [0.0, 3.0e5, 0.0], [1.0e6, 0.0, 4.0e8]];
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../cases/mit-nrel-5mw-tlp-planar.toml"
        ))
        .unwrap()
        .replacen("cd = 0.6", "cd = 0.0", 1)
        .replacen("radiation_damping = \"haskind\"", "radiation_damping = \"none\"", 1)
        .replacen(
            "water_depth_m = 200.0",
            &format!(
                "water_depth_m = 200.0\nadditional_linear_damping = [[{:e}, {:e}, {:e}], [{:e}, {:e}, {:e}], [{:e}, {:e}, {:e}]]",
                b[0][0], b[0][1], b[0][2], b[1][0], b[1][1], b[1][2], b[2][0], b[2][1], b[2][2]
            ),
            1,
        );
        let case = Case::from_toml_str(&text).unwrap();
        let p = case.planar().unwrap().clone();
        assert_eq!(p.linear_damping(), &b);
        let dt = 0.05;
        let grid = Grid::new(200.0, dt).unwrap();
        let sea = SeaState {
            spectrum: spectrum(),
            grid,
            omega_max: 4.0,
            amplitudes: Amplitudes::Deterministic,
        };
        let sim = PlanarSimulator::new(p.clone(), sea, Transient::Seconds(0.0));
        let eq = p.equilibrium(0.0).unwrap().q();
        let q0 = [eq[0] + 3.0, eq[1] + 0.05, eq[2] + 0.002];
        let quad = |m: &[[f64; 3]; 3], v: [f64; 3]| -> f64 {
            let mut t = 0.0;
            for i in 0..3 {
                for j in 0..3 {
                    t += v[i] * m[i][j] * v[j];
                }
            }
            t
        };
        let energy = mechanical_energy(&p, eq);
        let e0 = energy(q0, [0.0; 3]);
        let (mut last_power, mut dissipated, mut e_end) = (0.0, 0.0, e0);
        sim.free(q0, [0.0; 3], &mut |q, v| {
            let power = quad(&b, v);
            dissipated += 0.5 * dt * (power + last_power);
            last_power = power;
            e_end = energy(q, v);
        })
        .unwrap();
        let lost = e0 - e_end;
        assert!(
            lost > 0.1 * e0,
            "the damping takes a good share out: {lost} of {e0}"
        );
        assert!(
            (lost - dissipated).abs() < 2e-3 * lost,
            "energy lost {lost} vs dissipated {dissipated}"
        );
        // refused: asymmetric, negative diagonal, energy-feeding off-diagonal
        for (m, needle) in [
            (
                "[[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]",
                "symmetric",
            ),
            (
                "[[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]",
                "additional_linear_damping[0][0]",
            ),
            (
                "[[1.0, 5.0, 0.0], [5.0, 1.0, 0.0], [0.0, 0.0, 1.0]]",
                "takes energy out",
            ),
        ] {
            let bad = text
                .replacen(
                    "additional_linear_damping = [[",
                    "additional_linear_damping_was = [[",
                    1,
                )
                .replacen(
                    "water_depth_m = 200.0",
                    &format!("water_depth_m = 200.0\nadditional_linear_damping = {m}"),
                    1,
                );
            let bad = bad
                .lines()
                .filter(|l| !l.starts_with("additional_linear_damping_was"))
                .collect::<Vec<_>>()
                .join("\n");
            let e = Case::from_toml_str(&bad).unwrap_err().to_string();
            assert!(e.contains(needle), "{m}: {e}");
        }
    }

    fn mit_radiation() -> Case {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../cases/mit-nrel-5mw-tlp-planar.toml"
        ))
        .unwrap()
        .replacen("cd = 0.6", "cd = 0.0", 1);
        let text = if text.contains("radiation_damping = \"haskind\"") {
            text
        } else {
            text.replacen(
                "water_depth_m = 200.0",
                "water_depth_m = 200.0\nradiation_damping = \"haskind\"",
                1,
            )
        };
        Case::from_toml_str(&text).unwrap()
    }

    /// The Haskind damping against the maximum-absorption theorem: |X|² / (8 B) equals the
    /// incident wave power J = ρ g C_g / 2 per unit amplitude times the capture width, 1/k for
    /// heave (a monopole) and 2/k for surge and pitch (dipoles); C_g from k found here by
    /// bisection of the dispersion relation.
    #[test]
    fn haskind_damping_meets_the_maximum_absorption_widths() {
        use tlp_surge::planar::radiation::haskind;
        let case = mit_no_drag();
        let p = case.planar().unwrap();
        let (g, h) = (G, 200.0f64);
        for omega in [0.3f64, 0.8, 1.656, 2.5] {
            let (mut lo, mut hi) = (1e-8f64, 10.0f64);
            for _ in 0..200 {
                let k = 0.5 * (lo + hi);
                if g * k * (k * h).tanh() < omega * omega {
                    lo = k;
                } else {
                    hi = k;
                }
            }
            let k = 0.5 * (lo + hi);
            let cg = omega / (2.0 * k) * (1.0 + 2.0 * k * h / (2.0 * k * h).sinh());
            let j = RHO * g * cg / 2.0;
            let x = p.frequency(omega).unwrap().inertia;
            let b = haskind(p, omega).unwrap();
            for (d, width) in [(0usize, 2.0 / k), (1, 1.0 / k), (2, 2.0 / k)] {
                if x[d].norm() < 1e-6 {
                    continue;
                }
                let absorbed = x[d].norm_sqr() / (8.0 * b[d][d]);
                assert!(
                    rel(absorbed, j * width) < 1e-9,
                    "{omega} dof {d}: {absorbed} vs {}",
                    j * width
                );
            }
            // heave does not couple with the horizontal modes; surge-pitch is Re(X1 X5*)
            assert!(b[0][1].abs() <= 0.0 && b[1][2].abs() <= 0.0);
            let cross = (x[0] * x[2].conj()).re;
            assert!(rel(b[0][2], cross * b[0][0] / x[0].norm_sqr()) < 1e-12);
        }
    }

    /// The modal radiation damping gives each mode the Haskind damping at its own frequency
    /// and couples no two modes: φ_mᵀ B φ_n = φ_mᵀ B(ω_m) φ_m δ_mn; and the pitch resonance of
    /// the MIT/NREL case decays in the time domain (no waves, no drag) with the logarithmic
    /// decrement 2π ζ / √(1 − ζ²) of that damping, to 3 %.
    #[test]
    fn modal_radiation_damping_damps_each_mode_at_its_frequency() {
        use tlp_surge::planar::radiation::haskind;
        let case = mit_radiation();
        let p = case.planar().unwrap().clone();
        let lin = p.linearise(p.equilibrium(0.0).unwrap());
        let m = linalg::add(&lin.mass, &lin.added_mass);
        let md = modes(&m, &lin.stiffness, p.lever_m()).unwrap();
        let b = p.linear_damping();
        let quad = |a: &[[f64; 3]; 3], u: [f64; 3], v: [f64; 3]| -> f64 {
            let mut s = 0.0;
            for i in 0..3 {
                for j in 0..3 {
                    s += u[i] * a[i][j] * v[j];
                }
            }
            s
        };
        for (i, mi) in md.iter().enumerate() {
            let own = quad(&haskind(&p, mi.omega_rad_s).unwrap(), mi.shape, mi.shape);
            assert!(rel(quad(b, mi.shape, mi.shape), own) < 1e-9, "{}", mi.name);
            for (j, mj) in md.iter().enumerate() {
                if i != j {
                    let c = quad(b, mi.shape, mj.shape);
                    assert!(
                        c.abs() < 1e-9 * own.max(quad(b, mj.shape, mj.shape)),
                        "{i}{j}: {c}"
                    );
                }
            }
        }
        let pitch = md.iter().find(|x| x.name == "pitch").unwrap();
        let zeta = p
            .radiation()
            .iter()
            .find(|x| x.name == "pitch")
            .unwrap()
            .damping_ratio;
        assert!(zeta > 0.005 && zeta < 0.05, "{zeta}");
        let dt = 0.02;
        let grid = Grid::new(60.0, dt).unwrap();
        let sea = SeaState {
            spectrum: spectrum(),
            grid,
            omega_max: 4.0,
            amplitudes: Amplitudes::Deterministic,
        };
        let sim = PlanarSimulator::new(p.clone(), sea, Transient::Seconds(0.0));
        let eq = p.equilibrium(0.0).unwrap().q();
        let a = 0.01;
        let q0 = [
            eq[0] + a * pitch.shape[0],
            eq[1] + a * pitch.shape[1],
            eq[2] + a * pitch.shape[2],
        ];
        let mut th = Vec::new();
        sim.free(q0, [0.0; 3], &mut |q, _| th.push(q[2] - eq[2]))
            .unwrap();
        let peaks: Vec<f64> = (1..th.len() - 1)
            .filter(|&i| th[i] > th[i - 1] && th[i] >= th[i + 1] && th[i] > 0.0)
            .map(|i| th[i])
            .collect();
        assert!(peaks.len() > 10, "{}", peaks.len());
        let n = peaks.len() - 1;
        let delta = (peaks[0] / peaks[n]).ln() / n as f64;
        let want = 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt();
        assert!(rel(delta, want) < 0.03, "decrement {delta} vs {want}");
    }
}

#[test]
fn strip_kinematics_are_the_pointwise_kinematics_bit_for_bit() {
    // a column, a pontoon along x (one z, many x) and a brace (x and z vary): the per-frequency
    // factors and the phase shared along a run of equal x must not change a bit
    use tlp_surge::planar::members::{inertia_excitation, kinematics, strip_kinematics};
    let case = simple_with(
        1e9,
        "[[hydro.members]]\nfrom_m = [-20.0, 0.0, -25.0]\nto_m = [20.0, 0.0, -25.0]\n\
         diameter_m = 3.0\ncd = 1.0\nca = 1.0\n\
         [[hydro.members]]\nfrom_m = [-20.0, 0.0, -25.0]\nto_m = [0.0, 0.0, -5.0]\n\
         diameter_m = 1.0\ncd = 0.7\nca = 0.8\n",
    );
    let p = case.planar().unwrap();
    assert_eq!(p.strips().len(), 60);
    let airy = p.airy();
    for omega in [0.05, 0.628, 1.7, 4.0] {
        let k = airy.wavenumber(omega).unwrap();
        let mut kin = Vec::new();
        strip_kinematics(p.strips(), airy, omega, k, &mut kin);
        assert_eq!(kin.len(), 60);
        let f = p.frequency(omega).unwrap();
        for (s, (a, b)) in p.strips().iter().zip(kin.iter().zip(&f.kinematics)) {
            let e = kinematics(airy, omega, k, s.x_m, s.z_m);
            for (x, y) in [(a[0], e.u), (a[1], e.w), (b[0], e.u), (b[1], e.w)] {
                assert_eq!(x.re.to_bits(), y.re.to_bits(), "{omega} {s:?}");
                assert_eq!(x.im.to_bits(), y.im.to_bits(), "{omega} {s:?}");
            }
        }
        let x = inertia_excitation(p.strips(), p.caps(), airy, RHO, omega, k);
        for d in 0..3 {
            assert_eq!(x[d].re.to_bits(), f.inertia[d].re.to_bits());
            assert_eq!(x[d].im.to_bits(), f.inertia[d].im.to_bits());
        }
    }
}
