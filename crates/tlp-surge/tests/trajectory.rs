//! `Trajectory::at`: quintic Hermite interpolation between grid samples.
//!
//! The reference is a sampled x = sin(t) (v = cos t, a = -sin t), written into the trajectory
//! by hand (no solver involved), so the interpolant is compared with the function it samples.
//!
//! Expected orders: the quintic Hermite interpolant matches x, x', x'' at both ends of a step,
//! so its error is x⁽⁶⁾(ξ) s³(1 - s)³ h⁶ / 6! in x (at most h⁶ / (64 · 720) for |x⁽⁶⁾| <= 1),
//! O(h⁵) in v and O(h⁴) in a.

use tlp_surge::solve::{Sample, Trajectory};

/// Least-squares slope of log(err) against log(h).
fn slope(h: &[f64], err: &[f64]) -> f64 {
    let lx: Vec<f64> = h.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = err.iter().map(|v| v.ln()).collect();
    let n = lx.len() as f64;
    let mx = lx.iter().sum::<f64>() / n;
    let my = ly.iter().sum::<f64>() / n;
    let sxy: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// sin, cos, -sin sampled at t_k = k h over [0, duration].
fn sampled_sine(h: f64, duration: f64) -> Trajectory {
    let n = (duration / h).round() as usize + 1;
    let mut traj = Trajectory::with_capacity(h, n);
    for k in 0..n {
        let t = k as f64 * h;
        traj.push(Sample {
            t,
            x: t.sin(),
            v: t.cos(),
            a: -t.sin(),
        });
    }
    traj
}

/// Max errors of x, v, a over 200 off-grid points per unit of time in [0, 8].
fn max_errors(traj: &Trajectory) -> (f64, f64, f64) {
    let (mut ex, mut ev, mut ea) = (0.0_f64, 0.0_f64, 0.0_f64);
    let last = *traj.t.last().unwrap();
    let points = 1601;
    for j in 0..points {
        // Irrational-ish offsets so that no point lands on the grid.
        let t = (j as f64 + 0.371) / points as f64 * last;
        let s = traj.at(t).expect("inside the record");
        assert!((s.t - t).abs() < 1e-15);
        ex = ex.max((s.x - t.sin()).abs());
        ev = ev.max((s.v - t.cos()).abs());
        ea = ea.max((s.a + t.sin()).abs());
    }
    (ex, ev, ea)
}

#[test]
fn interpolation_error_is_order_six_in_x_five_in_v_four_in_a() {
    let hs = [0.8, 0.4, 0.2, 0.1];
    let mut errs = (Vec::new(), Vec::new(), Vec::new());
    for &h in &hs {
        let traj = sampled_sine(h, 8.0);
        let (ex, ev, ea) = max_errors(&traj);
        println!("h = {h}: max err x {ex:.3e}, v {ev:.3e}, a {ea:.3e}");
        // The a priori bound of the module doc (|sin⁽⁶⁾| <= 1), for x.
        assert!(
            ex <= h.powi(6) / (64.0 * 720.0) * 1.0001 + 1e-15,
            "h = {h}: {ex:e}"
        );
        errs.0.push(ex);
        errs.1.push(ev);
        errs.2.push(ea);
    }
    let (px, pv, pa) = (
        slope(&hs, &errs.0),
        slope(&hs, &errs.1),
        slope(&hs, &errs.2),
    );
    println!("fitted orders: x {px:.3}, v {pv:.3}, a {pa:.3}");
    assert!((5.7..6.3).contains(&px), "x order {px}");
    assert!((4.7..5.3).contains(&pv), "v order {pv}");
    assert!((3.7..4.3).contains(&pa), "a order {pa}");
}

#[test]
fn exact_on_grid_points() {
    let traj = sampled_sine(0.1, 8.0);
    for k in 0..traj.len() {
        let t = k as f64 * 0.1;
        let s = traj.at(t).unwrap();
        let g = traj.get(k);
        // On the grid the stored sample itself is returned, bit for bit.
        assert_eq!(s.x.to_bits(), g.x.to_bits(), "k = {k}");
        assert_eq!(s.v.to_bits(), g.v.to_bits(), "k = {k}");
        assert_eq!(s.a.to_bits(), g.a.to_bits(), "k = {k}");
    }
    // The last time, and a time within rounding of it.
    let last = traj.len() - 1;
    let t_end = traj.t[last];
    let s = traj.at(t_end * (1.0 + 1e-15)).unwrap();
    assert_eq!(s.x.to_bits(), traj.x[last].to_bits());
}

#[test]
fn none_outside_the_record() {
    let traj = sampled_sine(0.1, 8.0);
    let t_end = *traj.t.last().unwrap();
    assert!(traj.at(-1e-6).is_none());
    assert!(traj.at(-1.0).is_none());
    assert!(traj.at(t_end + 1e-6).is_none());
    assert!(traj.at(t_end + 1.0).is_none());
    assert!(traj.at(f64::NAN).is_none());
    assert!(traj.at(f64::INFINITY).is_none());
    assert!(traj.at(f64::NEG_INFINITY).is_none());
    assert!(Trajectory::default().at(0.0).is_none());
    // Just inside both ends is fine.
    assert!(traj.at(0.0).is_some());
    assert!(traj.at(1e-9).is_some());
    assert!(traj.at(t_end - 1e-9).is_some());
}

#[test]
fn velocity_and_acceleration_are_derivatives_of_the_interpolant() {
    // Within one interval the interpolant is a quintic polynomial: central differences of x
    // give v, and of v give a, to the differencing error (d ~ 1e-5: truncation ~ d² x''' ~ 1e-10,
    // rounding ~ 1e-16 / 1e-5 ~ 1e-11).
    let traj = sampled_sine(0.25, 8.0);
    let d = 1e-5;
    for j in 0..200 {
        let t = 0.01 + j as f64 * 0.0397;
        // Keep t ± d inside one interval (away from the grid points).
        let frac = (t / 0.25).fract();
        if !(0.01..0.99).contains(&frac) {
            continue;
        }
        let p = traj.at(t + d).unwrap();
        let m = traj.at(t - d).unwrap();
        let c = traj.at(t).unwrap();
        let dx = (p.x - m.x) / (2.0 * d);
        let dv = (p.v - m.v) / (2.0 * d);
        assert!((dx - c.v).abs() < 1e-9, "t = {t}: dx/dt {dx} vs v {}", c.v);
        assert!((dv - c.a).abs() < 1e-8, "t = {t}: dv/dt {dv} vs a {}", c.a);
    }
}

#[test]
fn continuous_across_grid_points() {
    // The interpolant matches x, v, a at both ends, so approaching a grid point from either
    // side gives the stored sample (to O(distance)).
    let traj = sampled_sine(0.2, 8.0);
    for k in 1..traj.len() - 1 {
        let t = k as f64 * 0.2;
        let g = traj.get(k);
        for t_near in [t - 1e-8, t + 1e-8] {
            let s = traj.at(t_near).unwrap();
            assert!((s.x - g.x).abs() < 1e-7);
            assert!((s.v - g.v).abs() < 1e-7);
            assert!((s.a - g.a).abs() < 1e-6);
        }
    }
}
