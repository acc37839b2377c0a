//! Potential-flow hydrodynamics from WAMIT-format files: files written here from known
//! coefficients read back by the documented rule, every malformed file refused with its file,
//! line and value, the interpolation and extrapolation rules, and the plumbing: a file holding
//! the strip-theory coefficients gives the strip-theory RAOs and natural periods.
#![allow(clippy::needless_range_loop, clippy::float_cmp)]

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use tlp_surge::case::Case;
use tlp_surge::planar::linalg;
use tlp_surge::planar::potential::{PotentialError, PotentialFlow};
use tlp_surge::planar::rao::{diagonal_damping, Damping};
use tlp_surge::sea::Complex64;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("potential")
        .join(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(root: &Path, ext: &str, text: &str) {
    let mut s = root.as_os_str().to_owned();
    s.push(ext);
    std::fs::write(PathBuf::from(s), text).unwrap();
}

const PERIODS: [f64; 3] = [20.0, 10.0, 5.0];
/// WAMIT DOF pairs written (with sway/roll/yaw lines too, to be ignored).
const DOFS: [usize; 6] = [1, 2, 3, 4, 5, 6];

/// Non-dimensional Abar(i, j) at period index p (p = 3: infinite, p = 4: zero frequency).
fn abar(p: usize, i: usize, j: usize) -> f64 {
    let (a, b) = (i.min(j) as f64, i.max(j) as f64);
    1.0 + 0.25 * p as f64 + 0.5 * a + 0.125 * b
}
fn bbar(p: usize, i: usize, j: usize) -> f64 {
    0.01 * (1 + p) as f64 + 0.001 * (i * j) as f64
}
fn xbar(p: usize, i: usize) -> (f64, f64) {
    (0.3 + 0.1 * i as f64 + 0.02 * p as f64, -0.05 * i as f64)
}

fn file_1(limits: bool) -> String {
    let mut s = String::new();
    if limits {
        for (per, p) in [(-1.0, 4), (0.0, 3)] {
            for i in DOFS {
                for j in DOFS {
                    s += &format!("{per:e} {i} {j} {:e}\n", abar(p, i, j));
                }
            }
        }
    }
    for (p, per) in PERIODS.iter().enumerate() {
        for i in DOFS {
            for j in DOFS {
                s += &format!(
                    "  {per:e}\t{i}\t{j}\t{:e}\t{:e}\n",
                    abar(p, i, j),
                    bbar(p, i, j)
                );
            }
        }
    }
    s
}

fn file_3(headings: &[f64]) -> String {
    let mut s = String::new();
    for (p, per) in PERIODS.iter().enumerate() {
        for (h, beta) in headings.iter().enumerate() {
            for i in DOFS {
                let (re, im) = xbar(p, i);
                let (re, im) = (re + 0.1 * h as f64, im);
                let c = Complex64::new(re, im);
                s += &format!(
                    "{per:e} {beta:e} {i} {:e} {:e} {re:e} {im:e}\n",
                    c.norm(),
                    c.arg().to_degrees()
                );
            }
        }
    }
    s
}

fn file_hst() -> String {
    let mut s = String::new();
    for i in DOFS {
        for j in DOFS {
            s += &format!("{i} {j} {:e}\n", 10.0 * abar(0, i, j));
        }
    }
    s
}

fn write_set(name: &str, one: &str, three: &str, hst: &str) -> PathBuf {
    let root = dir(name).join("hull");
    write(&root, ".1", one);
    write(&root, ".3", three);
    write(&root, ".hst", hst);
    root
}

fn rot(i: usize) -> i32 {
    i32::from(i >= 4)
}

#[test]
fn files_read_back_by_the_documented_rule() {
    let root = write_set("exact", &file_1(true), &file_3(&[0.0, 30.0]), &file_hst());
    let l = 2.5;
    let pf = PotentialFlow::from_wamit(&root, l, RHO, G).unwrap();
    let r = pf.radiation();
    // ascending frequency: the periods reversed
    let omega: Vec<f64> = PERIODS.iter().map(|t| 2.0 * PI / t).collect();
    assert_eq!(r.omega, omega);
    let planar = [1usize, 3, 5];
    for (q, &w) in omega.iter().enumerate() {
        let p = q;
        for (a, &i) in planar.iter().enumerate() {
            for (b, &j) in planar.iter().enumerate() {
                let k = 3 + rot(i) + rot(j);
                assert_eq!(
                    r.added_mass[q][a][b],
                    RHO * 1.0 * l.powi(k) * abar(p, i, j),
                    "A({i},{j}) at T = {}",
                    PERIODS[p]
                );
                assert_eq!(r.damping[q][a][b], RHO * w * l.powi(k) * bbar(p, i, j));
            }
        }
        for (a, &i) in planar.iter().enumerate() {
            let m = 2 + rot(i);
            let (re, im) = xbar(p, i);
            let x = pf.excitation().force[q][a];
            assert_eq!(x, Complex64::new(re, im) * (RHO * G * l.powi(m)), "X({i})");
        }
    }
    for (a, &i) in planar.iter().enumerate() {
        for (b, &j) in planar.iter().enumerate() {
            let k = 3 + rot(i) + rot(j);
            assert_eq!(
                pf.added_mass_infinite()[a][b],
                RHO * 1.0 * l.powi(k) * abar(3, i, j)
            );
            assert_eq!(
                r.added_mass_zero.unwrap()[a][b],
                RHO * 1.0 * l.powi(k) * abar(4, i, j)
            );
            let kc = 2 + rot(i) + rot(j);
            assert_eq!(
                pf.hydrostatic()[a][b],
                RHO * G * l.powi(kc) * 10.0 * abar(0, i, j)
            );
        }
    }
    // the concrete powers: A11 ~ L^3, A15 ~ L^4, A55 ~ L^5; X1 ~ L^2, X5 ~ L^3; C33 ~ L^2
    let a = &r.added_mass[0];
    assert!((a[0][0] / (RHO * abar(0, 1, 1)) - l.powi(3)).abs() < 1e-12);
    assert!((a[0][2] / (RHO * abar(0, 1, 5)) - l.powi(4)).abs() < 1e-12);
    assert!((a[2][2] / (RHO * abar(0, 5, 5)) - l.powi(5)).abs() < 1e-11);
    assert!((pf.hydrostatic()[1][1] / (RHO * G * 10.0 * abar(0, 3, 3)) - l * l).abs() < 1e-12);
}

#[test]
fn interpolation_and_extrapolation_rules() {
    let root = write_set(
        "interp",
        &file_1(true),
        &file_3(&[-10.0, 10.0]),
        &file_hst(),
    );
    let pf = PotentialFlow::from_wamit(&root, 1.0, RHO, G).unwrap();
    let r = pf.radiation();
    let (w0, w1) = (r.omega[0], r.omega[1]);
    let mid = 0.25 * w0 + 0.75 * w1;
    let a = pf.added_mass(mid);
    let expect = 0.25 * r.added_mass[0][0][0] + 0.75 * r.added_mass[1][0][0];
    assert!((a[0][0] - expect).abs() < 1e-9 * expect.abs());
    // at the tabulated frequencies: the table
    assert_eq!(pf.added_mass(w1), r.added_mass[1]);
    assert_eq!(pf.damping(w0), r.damping[0]);
    // below: A towards A(0), B towards 0; above: A(inf), B = 0, X = 0
    let a0 = r.added_mass_zero.unwrap();
    let half = pf.added_mass(0.5 * w0);
    assert!((half[1][1] - 0.5 * (a0[1][1] + r.added_mass[0][1][1])).abs() < 1e-9 * a0[1][1]);
    assert!((pf.damping(0.5 * w0)[0][0] - 0.5 * r.damping[0][0][0]).abs() < 1e-12);
    let hi = pf.omega_range().1 * 1.01;
    assert_eq!(pf.added_mass(hi), *pf.added_mass_infinite());
    let last = pf.radiation().damping[2][0][0];
    assert!((pf.damping(pf.omega_range().1 * 1.25)[0][0] - 0.5 * last).abs() < 1e-9 * last);
    assert_eq!(pf.damping(pf.omega_range().1 * 1.5), [[0.0; 3]; 3]);
    assert_eq!(pf.wave_excitation(hi)[0], Complex64::new(0.0, 0.0));
    assert_eq!(pf.wave_excitation(0.1 * w0), pf.excitation().force[0]);
    // headings -10 and +10: the mean of the two
    assert_eq!(pf.excitation().headings_deg, (-10.0, 10.0));
    let (re, im) = xbar(0, 1);
    let x = pf.excitation().force[0][0];
    let want = Complex64::new(re + 0.05, im) * (RHO * G);
    assert!((x - want).norm() < 1e-9 * want.norm(), "{x} vs {want}");
}

fn err_of(name: &str, one: &str, three: &str, hst: &str) -> String {
    let root = write_set(name, one, three, hst);
    PotentialFlow::from_wamit(&root, 1.0, RHO, G)
        .unwrap_err()
        .to_string()
}

#[test]
fn malformed_files_are_refused_with_file_line_and_value() {
    let (one, three, hst) = (file_1(true), file_3(&[0.0]), file_hst());
    let good_lines: Vec<&str> = one.lines().collect();
    // no infinite-frequency limit
    let no_inf: String = one
        .lines()
        .filter(|l| !l.starts_with("0e0"))
        .map(|l| format!("{l}\n"))
        .collect();
    let e = err_of("no-inf", &no_inf, &three, &hst);
    assert!(
        e.contains("hull.1") && e.contains("no infinite-frequency limit"),
        "{e}"
    );
    // periods out of order: 20, 10, 5 -> 20, 5, 10
    let n = DOFS.len() * DOFS.len();
    let mut swapped: Vec<&str> = good_lines[..2 * n].to_vec();
    swapped.extend(&good_lines[2 * n..3 * n]);
    swapped.extend(&good_lines[4 * n..5 * n]);
    swapped.extend(&good_lines[3 * n..4 * n]);
    let e = err_of("order", &(swapped.join("\n") + "\n"), &three, &hst);
    assert!(
        e.contains(&format!("hull.1:{}:", 4 * n + 1)) && e.contains("period 1e1 s out of order")
            || e.contains("period 10 s out of order"),
        "{e}"
    );
    // a period split in two blocks
    let mut split: Vec<&str> = good_lines[..2 * n + 1].to_vec();
    split.extend(&good_lines[3 * n..]);
    split.push(good_lines[2 * n + 1]);
    let e = err_of("split", &(split.join("\n") + "\n"), &three, &hst);
    assert!(e.contains("comes again after other periods"), "{e}");
    // a missing diagonal pair (3,3) at T = 10 s
    let no33: String = one
        .lines()
        .filter(|l| !(l.trim_start().starts_with("1e1") && l.contains("\t3\t3\t")))
        .map(|l| format!("{l}\n"))
        .collect();
    let e = err_of("no33", &no33, &three, &hst);
    assert!(
        e.contains("no entry for DOF pair (3,3)") && e.contains("period 10 s"),
        "{e}"
    );
    // a regular line without B
    let short = one.replacen(&format!("\t{:e}\n", bbar(0, 1, 1)), "\n", 1);
    let e = err_of("short", &short, &three, &hst);
    assert!(e.contains("4 numbers: a .1 line has 5"), "{e}");
    // not a number, with the line
    let bad = one.replacen("-1e0", "-1x0", 1);
    let e = err_of("nan", &bad, &three, &hst);
    assert!(
        e.contains("hull.1:1:") && e.contains("`-1x0` is not a number"),
        "{e}"
    );
    // a DOF index out of range
    let bad = one.replacen("-1e0 1 1", "-1e0 7 1", 1);
    let e = err_of("dof7", &bad, &three, &hst);
    assert!(e.contains("hull.1:1:") && e.contains("DOF index 7"), "{e}");
    // a pair given twice
    let twice = format!("{}{}\n{}", good_lines[0], "", one);
    let e = err_of("twice", &twice, &three, &hst);
    assert!(e.contains("given twice"), "{e}");
    // .3: a missing DOF 5
    let no5: String = three
        .lines()
        .filter(|l| l.split_whitespace().nth(2) != Some("5"))
        .map(|l| format!("{l}\n"))
        .collect();
    let e = err_of("x-no5", &one, &no5, &hst);
    assert!(e.contains("hull.3:") && e.contains("no DOF 5"), "{e}");
    // .3: headings all on one side of 0
    let e = err_of("x-side", &one, &file_3(&[20.0, 40.0]), &hst);
    assert!(
        e.contains("no heading 0 deg") && e.contains("[20.0, 40.0]"),
        "{e}"
    );
    // .3: a line of 6 numbers
    let bad3 = three.replacen('\n', " \n", 0);
    let first = bad3.lines().next().unwrap().to_string();
    let cut: Vec<&str> = first.split_whitespace().collect();
    let bad3 = bad3.replacen(&first, &cut[..6].join(" "), 1);
    let e = err_of("x-six", &one, &bad3, &hst);
    assert!(e.contains("hull.3:1:") && e.contains("6 numbers"), "{e}");
    // .hst: no (5,5)
    let no55: String = hst
        .lines()
        .filter(|l| !l.starts_with("5 5 "))
        .map(|l| format!("{l}\n"))
        .collect();
    let e = err_of("h-no55", &one, &three, &no55);
    assert!(e.contains("hull.hst") && e.contains("(5,5)"), "{e}");
    // a missing file
    let root = dir("missing").join("nothing");
    let e = PotentialFlow::from_wamit(&root, 1.0, RHO, G).unwrap_err();
    assert!(matches!(e, PotentialError::Io { .. }), "{e}");
    assert!(e.to_string().contains("nothing.1"), "{e}");
    // ULEN not > 0
    let root = write_set("ulen", &one, &three, &hst);
    let e = PotentialFlow::from_wamit(&root, 0.0, RHO, G).unwrap_err();
    assert!(e.to_string().contains("ulen_m = 0"), "{e}");
    // off-diagonal pairs may be missing (symmetry): transposes fill them, else zero
    let sparse: String = one
        .lines()
        .filter(|l| {
            let t: Vec<&str> = l.split_whitespace().collect();
            !((t[1] == "1" && t[2] == "5")
                || (t[1] == "3" && (t[2] == "1" || t[2] == "5"))
                || (t[1] == "1" && t[2] == "3")
                || (t[1] == "5" && t[2] == "3"))
        })
        .map(|l| format!("{l}\n"))
        .collect();
    let root = write_set("sparse", &sparse, &three, &hst);
    let pf = PotentialFlow::from_wamit(&root, 1.0, RHO, G).unwrap();
    let a = pf.radiation().added_mass[0];
    assert_eq!(a[0][2], a[2][0]);
    assert_eq!(a[0][2], RHO * abar(0, 5, 1));
    assert_eq!(a[0][1], 0.0);
    assert_eq!(a[1][2], 0.0);
}

/// A one-column case (Cd as given, Ca = 1, no MacCamy-Fuchs), optionally naming the files.
fn column_case(cd: f64, potential: Option<&Path>, ulen: Option<f64>) -> Case {
    Case::from_toml_str(&column_case_text(cd, potential, ulen)).unwrap()
}

/// Writes the strip-theory coefficients of the column case as WAMIT files (ULEN = `l`).
fn strip_files(name: &str, l: f64, omegas: &[f64]) -> PathBuf {
    let case = column_case(0.0, None, None);
    let p = case.planar().unwrap();
    let a = p.added_mass();
    let wam = [1usize, 3, 5];
    let k = |a: usize, b: usize| 3 + rot(wam[a]) + rot(wam[b]);
    let mut one = String::new();
    for a_ in 0..3 {
        for b_ in 0..3 {
            one += &format!(
                "0.0 {} {} {:e}\n",
                wam[a_],
                wam[b_],
                a[a_][b_] / (RHO * l.powi(k(a_, b_)))
            );
        }
    }
    let mut three = String::new();
    for &w in omegas {
        let per = 2.0 * PI / w;
        for a_ in 0..3 {
            for b_ in 0..3 {
                one += &format!(
                    "{per:e} {} {} {:e} 0.0\n",
                    wam[a_],
                    wam[b_],
                    a[a_][b_] / (RHO * l.powi(k(a_, b_)))
                );
            }
        }
        let x = p.frequency(w).unwrap().inertia;
        for a_ in 0..3 {
            let m = 2 + rot(wam[a_]);
            let xb = x[a_] / (RHO * G * l.powi(m));
            three += &format!(
                "{per:e} 0.0 {} {:e} {:e} {:e} {:e}\n",
                wam[a_],
                xb.norm(),
                xb.arg().to_degrees(),
                xb.re,
                xb.im
            );
        }
    }
    let hst = "3 3 1.0\n5 5 1.0\n";
    write_set(name, &one, &three, hst)
}

#[test]
fn strip_coefficients_in_the_files_give_the_strip_theory_rao() {
    let omegas: Vec<f64> = (1..=40).map(|i| 0.05 * i as f64).collect();
    let l = 3.0;
    let root = strip_files("strip", l, &omegas);
    let strip = column_case(0.6, None, None);
    let with_ulen = column_case(0.6, Some(&root), Some(l));
    let ps = strip.planar().unwrap();
    let pp = with_ulen.planar().unwrap();
    assert_eq!(pp.hydro_kind(), "potential-flow");
    assert_eq!(ps.hydro_kind(), "strip");
    let ls = ps.linearise(ps.equilibrium(0.0).unwrap());
    let lp = pp.linearise(pp.equilibrium(0.0).unwrap());
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (ls.added_mass[i][j] - lp.added_mass[i][j]).abs() <= 1e-12 * ls.added_mass[0][0]
            );
        }
    }
    // drag dropped and the same stated damping (5 % of critical per DOF) on both: the
    // frequencies asked for are the file's, so no interpolation enters
    let mut ls = ls;
    let mut lp = lp;
    let b = diagonal_damping(&ls, 0.05);
    ls.damping = linalg::add(&ls.damping, &b);
    lp.damping = linalg::add(&lp.damping, &b);
    let ds = ps.linearise_drag(&ls, &Damping::Linear).unwrap();
    let dp = pp.linearise_drag(&lp, &Damping::Linear).unwrap();
    for &w in &omegas {
        let rs = ps.response(&ls, &ds.strip_damping, w).unwrap();
        let rp = pp.response(&lp, &dp.strip_damping, w).unwrap();
        for d in 0..3 {
            let scale = rs.motion[d].norm().max(1e-30);
            assert!(
                (rs.motion[d] - rp.motion[d]).norm() <= 1e-9 * scale,
                "omega {w} dof {d}: strip {} vs potential {}",
                rs.motion[d],
                rp.motion[d]
            );
        }
    }
}

fn column_case_text(cd: f64, potential: Option<&Path>, ulen: Option<f64>) -> String {
    let pf_key = match potential {
        Some(root) => format!(
            "potential_flow = {:?}\n{}",
            root.display().to_string(),
            ulen.map(|u| format!("ulen_m = {u:e}\n"))
                .unwrap_or_default()
        ),
        None => String::new(),
    };
    let member_key = if potential.is_some() {
        "potential_flow = true\n"
    } else {
        ""
    };
    format!(
        "water_density_kg_m3 = 1025.0\ngravity_m_s2 = 9.81\n\
         [body]\nmass_kg = 9297260.0\ncg_z_m = -32.78\niyy_cg_kg_m2 = 8.32e9\n\
         [hydro]\nwater_depth_m = 200.0\n{pf_key}\
         [[hydro.members]]\nname = \"column\"\nfrom_m = [0.0, 0.0, -47.89]\nto_m = [0.0, 0.0, 10.0]\n\
         diameter_m = 18.0\ncd = {cd:e}\nca = 1.0\n{member_key}\
         [[tendon]]\nname = \"down\"\nfairlead_m = [27.0, 0.0, -47.89]\nanchor_m = [27.0, 0.0, -200.0]\n\
         count = 4\nea_n = 1.5e9\nunstretched_length_m = 151.73\nouter_diameter_m = 0.127\nwall_thickness_m = 0.02196\n\
         [[tendon]]\nname = \"up\"\nfairlead_m = [-27.0, 0.0, -47.89]\nanchor_m = [-27.0, 0.0, -200.0]\n\
         count = 4\nea_n = 1.5e9\nunstretched_length_m = 151.73\nouter_diameter_m = 0.127\nwall_thickness_m = 0.02196\n"
    )
}

/// The shipped Capytaine data of the MIT/NREL hull (cases/wamit/, scripts/make-wamit-mit-nrel-tlp.py)
/// against strip theory with Ca = 1: the surge added mass at the lowest frequency and at the
/// surge natural frequency is a few percent below ρ π R² T, as a finite-draft cylinder's must be
/// (the flow escapes round the bottom).
#[test]
fn mit_nrel_capytaine_surge_added_mass_against_strip_theory() {
    let cases = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let pf = PotentialFlow::from_wamit(&cases.join("wamit/mit-nrel-5mw-tlp"), 1.0, RHO, G).unwrap();
    let strip = RHO * PI * 9.0 * 9.0 * 47.89;
    let low = pf.radiation().added_mass[0][0][0];
    let at_surge = pf.added_mass(0.1)[0][0];
    let inf = pf.added_mass_infinite()[0][0];
    let pct = |a: f64| 100.0 * (a - strip) / strip;
    println!(
        "strip {strip:.4e} kg; Capytaine A11 at {:.3} rad/s {low:.4e} kg ({:+.2} %), at 0.1 rad/s \
         {at_surge:.4e} kg ({:+.2} %), A11(inf) {inf:.4e} kg ({:+.2} %)",
        pf.omega_range().0,
        pct(low),
        pct(at_surge),
        pct(inf)
    );
    assert!((-12.0..-3.0).contains(&pct(low)), "{}", pct(low));
    assert!((-12.0..-3.0).contains(&pct(at_surge)), "{}", pct(at_surge));
    // heave added mass of the bottom, about that of a half sphere of the column's radius
    // (ρ (2/3) π R³ = 1.565e6 kg) for a deep column
    let a33 = pf.radiation().added_mass[0][1][1];
    let half_sphere = RHO * 2.0 / 3.0 * PI * 9.0f64.powi(3);
    assert!(
        (a33 / half_sphere - 1.0).abs() < 0.1,
        "{a33} vs {half_sphere}"
    );
    // the radiation damping is positive in surge and pitch at every frequency; the deep
    // column's heave damping is tiny (Capytaine's is noise of either sign, below 1e-5 of the
    // largest surge damping)
    let b11_max = pf
        .radiation()
        .damping
        .iter()
        .map(|b| b[0][0])
        .fold(0.0, f64::max);
    for b in &pf.radiation().damping {
        assert!(b[0][0] > 0.0 && b[2][2] > 0.0, "{b:?}");
        assert!(b[1][1] > -1e-5 * b11_max, "{b:?}");
    }
    // the surge excitation at long waves against Morison with Cm = 2 on the column
    // (X = ρ Cm A g [sinh kh − sinh k(h − d)] / cosh kh, leading η by 90°)
    let w = pf.excitation().omega[0];
    let airy = tlp_surge::sea::Airy::new(200.0, G).unwrap();
    let k = airy.wavenumber(w).unwrap();
    let h = 200.0;
    let morison =
        RHO * 2.0 * PI * 81.0 * G * ((k * h).sinh() - (k * (h - 47.89)).sinh()) / (k * h).cosh();
    let x = pf.excitation().force[0][0];
    println!("X1 at {w} rad/s: {x} (Morison Cm = 2: {morison} i)");
    assert!(
        (x.norm() / morison - 1.0).abs() < 0.1,
        "{} vs {morison}",
        x.norm()
    );
    assert!((x.arg() - 0.5 * PI).abs() < 0.1, "{}", x.arg());
}

fn mit_pf() -> PotentialFlow {
    let cases = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    PotentialFlow::from_wamit(&cases.join("wamit/mit-nrel-5mw-tlp"), 1.0, RHO, G).unwrap()
}

/// The exact piecewise-linear cosine transform against a fine midpoint quadrature of
/// (2/π) ∫ B(ω) cos ωt dω with the model's own B(ω).
#[test]
fn retardation_kernel_against_quadrature() {
    use tlp_surge::planar::potential::retardation::kernel;
    let pf = mit_pf();
    let top = 1.5 * pf.omega_range().1;
    let n = 200_000;
    let dw = top / n as f64;
    for t in [0.0, 0.7, 3.0, 12.5, 40.0] {
        let k = kernel(&pf, t);
        let mut q = [[0.0; 3]; 3];
        for m in 0..n {
            let w = (m as f64 + 0.5) * dw;
            let b = pf.damping(w);
            for i in 0..3 {
                for j in 0..3 {
                    q[i][j] += 2.0 / PI * 0.5 * (b[i][j] + b[j][i]) * (w * t).cos() * dw;
                }
            }
        }
        for (i, j) in [(0, 0), (0, 2), (2, 2)] {
            let peak = kernel(&pf, 0.0)[i][i]
                .abs()
                .max(kernel(&pf, 0.0)[j][j].abs());
            let _ = peak;
            let scale = kernel(&pf, 0.0)[i][j].abs();
            assert!(
                (k[i][j] - q[i][j]).abs() < 1e-5 * scale,
                "t {t} ({i},{j}): {} vs {}",
                k[i][j],
                q[i][j]
            );
        }
    }
}

/// The state-space fit of the MIT/NREL kernels within 1e-3 of each kernel's peak, stable by
/// construction and passive on its grid; and the state-space radiation force of a velocity
/// history against the convolution with the exact kernel.
#[test]
fn state_space_fit_against_the_convolution() {
    use tlp_surge::planar::potential::retardation::{convolution, Fit};
    let pf = mit_pf();
    let fit = Fit::new(&pf, 1e-3);
    for p in &fit.pairs {
        println!(
            "pair ({},{}): order {} (complex states), error {:.2e} of peak {:.3e}, converged {}",
            p.i,
            p.j,
            p.coef.len(),
            p.error,
            p.peak,
            p.converged
        );
    }
    println!("states {}, passivity {:.2e}", fit.states(), fit.passivity);
    for p in &fit.pairs {
        assert!(
            p.converged && p.error <= 1e-3,
            "({},{}): {}",
            p.i,
            p.j,
            p.error
        );
    }
    // passivity proven by the fit (the independent check: the next test)
    assert!(fit.passivity >= 0.0, "{}", fit.passivity);
    // the radiation force of a velocity history: the states stepped by RK4 against the
    // trapezoidal convolution with the exact kernel (dt = 0.02 s over 80 s)
    let states = fit.state_list();
    let dt = 0.02;
    let n = 4000;
    let vel = |t: f64| -> [f64; 3] {
        let ramp = (t / 20.0).min(1.0);
        [
            ramp * (0.4 * (0.3 * t).sin() + 0.2 * (1.1 * t + 0.5).sin()),
            ramp * 0.05 * (2.0 * t).cos(),
            ramp * 0.01 * ((0.9 * t).sin() + (1.7 * t).cos() - 1.0),
        ]
    };
    let mut z = vec![Complex64::new(0.0, 0.0); states.len()];
    let mut hist = vec![vel(0.0)];
    let mut worst = [0.0f64; 3];
    let mut peak = [0.0f64; 3];
    for m in 0..n {
        let t = m as f64 * dt;
        let (v0, vh, v1) = (vel(t), vel(t + 0.5 * dt), vel(t + dt));
        for (s, zr) in states.iter().zip(z.iter_mut()) {
            let f = |z: Complex64, v: f64| s.pole * z + v;
            let k1 = f(*zr, v0[s.col]);
            let k2 = f(*zr + k1 * (0.5 * dt), vh[s.col]);
            let k3 = f(*zr + k2 * (0.5 * dt), vh[s.col]);
            let k4 = f(*zr + k3 * dt, v1[s.col]);
            *zr += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        }
        hist.push(v1);
        if (m + 1) % 200 == 0 {
            let mut fss = [0.0; 3];
            for (s, zr) in states.iter().zip(&z) {
                fss[s.row] -= s.b * zr.re + s.c * zr.im;
            }
            let fc = convolution(&pf, &hist, dt);
            for d in 0..3 {
                worst[d] = worst[d].max((fss[d] - fc[d]).abs());
                peak[d] = peak[d].max(fc[d].abs());
            }
        }
    }
    println!("state space vs convolution: worst {worst:?} of peak {peak:?}");
    for d in [0, 2] {
        assert!(
            worst[d] <= 2e-3 * peak[d],
            "dof {d}: {} of {}",
            worst[d],
            peak[d]
        );
    }
}

/// B̂(ω) of one DOF's states, from their poles and coefficients alone: a state
/// ż = p z + cos ωt has the steady state z = (α e^{iωt} + β e^{−iωt})/2 with α = 1/(iω − p),
/// β = 1/(−iω − p), and the in-phase part of its force −(b Re z + c Im z) is −B̂ cos ωt.
fn damping_of_states(states: &[tlp_surge::planar::potential::retardation::State], w: f64) -> f64 {
    states
        .iter()
        .map(|s| {
            let iw = Complex64::new(0.0, w);
            let sum = (iw - s.pole).inv() + (-iw - s.pole).inv();
            0.5 * (s.b * sum.re + s.c * sum.im)
        })
        .sum()
}

/// Smallest of f on [a, b] by golden section (to the resolution of f64).
fn golden_min(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..200 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if f(c) < f(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let m = 0.5 * (a + b);
    (f(m), m)
}

/// Exact passivity of the MIT/NREL fit, checked independently of the fit's own grids and
/// formulas: B̂_ii(ω) from the time domain's states (poles and coefficients), on 200 001
/// frequencies to 6 ω_N and 2 000 log-spaced ones from there to 6e6 ω_N, every local minimum
/// refined by golden section; the smallest over max B_ii of the data must be ≥ −1e-14
/// (rounding), and the high-frequency limit ω² B̂ → Σ (−Re p b − Im p c) must be > 0 (so
/// B̂ > 0 beyond the scan). Without the constraints the fit's smallest is −6.4e-4.
#[test]
fn state_space_fit_is_passive_on_the_whole_axis() {
    use tlp_surge::planar::potential::retardation::{damping_nodes, Fit};
    let pf = mit_pf();
    let fit = Fit::new(&pf, 1e-3);
    let states = fit.state_list();
    let wn = pf.radiation().omega.last().copied().unwrap();
    for d in 0..3 {
        let own: Vec<_> = states
            .iter()
            .filter(|s| s.row == d && s.col == d)
            .copied()
            .collect();
        let bmax = damping_nodes(&pf, d, d)
            .iter()
            .fold(0.0f64, |m, n| m.max(n.1));
        let f = |w: f64| damping_of_states(&own, w);
        let mut grid: Vec<f64> = (0..=200_000).map(|k| 6.0 * wn * k as f64 / 2e5).collect();
        grid.extend((1..=2000).map(|k| 6.0 * wn * 1e6f64.powf(k as f64 / 2000.0)));
        let v: Vec<f64> = grid.iter().map(|&w| f(w)).collect();
        let mut worst = (f64::INFINITY, 0.0);
        let mut band = f64::INFINITY;
        for k in 0..grid.len() {
            let left = k == 0 || v[k] <= v[k - 1];
            let right = k + 1 == grid.len() || v[k] <= v[k + 1];
            if left && right {
                let (a, b) = (grid[k.saturating_sub(1)], grid[(k + 1).min(grid.len() - 1)]);
                let m = golden_min(&f, a, b);
                let m = if v[k] < m.0 { (v[k], grid[k]) } else { m };
                if m.0 < worst.0 {
                    worst = m;
                }
                if k <= 200_000 {
                    band = band.min(m.0);
                }
            }
        }
        let limit: f64 = own.iter().map(|s| -s.pole.re * s.b - s.pole.im * s.c).sum();
        println!(
            "dof {d}: smallest B/max B {:.3e} on [0, 6 omega_N], {:.3e} at {:.4e} rad/s on the \
             whole scan; omega^2 B -> {limit:.4e}",
            band / bmax,
            worst.0 / bmax,
            worst.1
        );
        assert!(
            worst.0 >= -1e-14 * bmax,
            "dof {d}: {:e} at {}",
            worst.0 / bmax,
            worst.1
        );
        assert!(limit > 0.0, "dof {d}: {limit}");
        // the two formulas of B̂ agree
        let pair = fit.pairs.iter().find(|p| p.i == d && p.j == d).unwrap();
        for w in [0.0, 0.3, 1.7, 4.9, 50.0] {
            let (a, b) = (pair.transforms(w).0, f(w));
            assert!((a - b).abs() <= 1e-9 * bmax, "dof {d} at {w}: {a} vs {b}");
        }
    }
}

/// The Cummins time domain in a regular wave (no drag, 5 % of critical stated damping on each
/// DOF, potential flow on the column) against the frequency-domain RAO with the same added
/// mass and damping: the fitted memory's own Â(ω) − A(∞) and B̂(ω).
#[test]
fn cummins_regular_wave_matches_the_rao_with_the_same_a_and_b() {
    use tlp_surge::planar::sea::{PlanarSimulator, WaveSet};
    use tlp_surge::sea::{Amplitudes, Grid, SeaState, Transient};
    let cases = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../cases");
    let text = std::fs::read_to_string(cases.join("mit-nrel-5mw-tlp-planar-potential.toml"))
        .unwrap()
        .replacen("cd = 0.6", "cd = 0.0", 1);
    let case = Case::from_toml_in(&text, "potential", Some(&cases)).unwrap();
    let p = case.planar().unwrap().clone();
    let lin = p.linearise(p.equilibrium(0.0).unwrap());
    let p = p.with_linear_damping(diagonal_damping(&lin, 0.05));
    let lin = p.linearise(p.equilibrium(0.0).unwrap());
    let spectrum = tlp_surge::sea::Spectrum::new(tlp_surge::sea::SpectrumSpec {
        kind: tlp_surge::sea::SpectrumKind::Jonswap,
        hs_m: 1.0,
        tp_s: 10.0,
        gamma: tlp_surge::sea::Gamma::Dnv,
        renormalise: tlp_surge::sea::Renormalise::No,
    })
    .unwrap();
    let grid = Grid::new(600.0, 0.05).unwrap();
    let sea = SeaState {
        spectrum,
        grid,
        omega_max: 4.0,
        amplitudes: Amplitudes::Deterministic,
    };
    for (k, a, phase) in [(60, 1e-3, 0.3), (120, 1e-3, -1.0)] {
        let wave = WaveSet::regular(&grid, k, a, phase);
        let w = wave.omega(k - 1);
        let sim = PlanarSimulator::new(p.clone(), sea.clone(), Transient::Seconds(4000.0));
        let fit = sim.memory().unwrap().clone();
        let n = grid.len();
        let mut coef = [Complex64::new(0.0, 0.0); 3];
        sim.stream(&wave, None, &mut |s| {
            let e = Complex64::from_polar(2.0 / n as f64, -w * s.t);
            for d in 0..3 {
                coef[d] += e * s.q[d];
            }
        })
        .unwrap();
        let mut f = p.frequency(w).unwrap();
        f.potential = Some(fit.transfer(w));
        let r = p
            .response_at(&lin, &vec![0.0; p.strips().len()], &f)
            .unwrap();
        let unit = Complex64::from_polar(a, phase);
        for d in 0..3 {
            let expected = r.motion[d] * unit;
            println!("omega {w:.4}: dof {d}: TD {} vs FD {expected}", coef[d]);
            assert!(
                (coef[d] - expected).norm() < 1e-3 * expected.norm(),
                "omega {w}: dof {d}: {} vs {expected}",
                coef[d]
            );
        }
        // the fit's B against the file's at this frequency; the file's A and the fit's
        // Kramers-Kronig A differ by the BEM data's own inconsistency (printed)
        let (da, b) = fit.transfer(w);
        let pf = p.potential().unwrap();
        let bf = pf.damping(w);
        assert!(
            (b[0][0] / bf[0][0] - 1.0).abs() < 0.02,
            "{} vs {}",
            b[0][0],
            bf[0][0]
        );
        let af = pf.added_mass(w)[0][0] - pf.added_mass_infinite()[0][0];
        println!(
            "A11 - A11(inf) at {w:.4}: fit {:.4e}, file {af:.4e}",
            da[0][0]
        );
    }
}
