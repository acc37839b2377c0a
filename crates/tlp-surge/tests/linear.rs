//! Tests of the closed-form linear solution against the ODE, the initial state, a Taylor
//! reference through resonance, and the steady-state amplitude.

use approx::assert_abs_diff_eq;
use tlp_surge::eom::{Duffing, DuffingParams, State};
use tlp_surge::solve::linear::{Linear, LinearError};
use tlp_surge::solve::Response;

struct Case {
    wn: f64,
    zeta: f64,
    force: f64,
    omega: f64,
    x0: f64,
    v0: f64,
}

const CASES: [Case; 10] = [
    // free undamped, free damped
    Case {
        wn: 1.0,
        zeta: 0.0,
        force: 0.0,
        omega: 0.0,
        x0: 1.0,
        v0: 0.0,
    },
    Case {
        wn: 2.0,
        zeta: 0.0,
        force: 0.0,
        omega: 0.0,
        x0: -0.3,
        v0: 1.7,
    },
    Case {
        wn: 1.0,
        zeta: 0.05,
        force: 0.0,
        omega: 0.0,
        x0: 1.0,
        v0: -0.5,
    },
    Case {
        wn: 0.4,
        zeta: 0.9,
        force: 0.0,
        omega: 0.0,
        x0: 0.2,
        v0: 0.3,
    },
    // forced undamped (paper case from rest), forced damped, exact and near resonance
    Case {
        wn: 1.0,
        zeta: 0.0,
        force: 1.0,
        omega: 2.0,
        x0: 0.0,
        v0: 0.0,
    },
    Case {
        wn: 1.0,
        zeta: 0.02,
        force: 1.0,
        omega: 2.0,
        x0: 0.5,
        v0: 0.1,
    },
    Case {
        wn: 1.0,
        zeta: 0.0,
        force: 1.0,
        omega: 1.0,
        x0: 0.0,
        v0: 0.0,
    },
    Case {
        wn: 1.0,
        zeta: 0.0,
        force: 0.7,
        omega: 1.0 + 1e-9,
        x0: 0.2,
        v0: -0.1,
    },
    Case {
        wn: 1.5,
        zeta: 0.1,
        force: 2.0,
        omega: 1.5,
        x0: 0.0,
        v0: 0.0,
    },
    Case {
        wn: 1.0,
        zeta: 0.0,
        force: 1.0,
        omega: 0.3,
        x0: 1.0,
        v0: 1.0,
    },
];

fn build(c: &Case) -> Linear {
    let p = DuffingParams::forced(c.wn, 0.5, c.force, c.omega).with_zeta(c.zeta);
    Linear::new(&Duffing::new(p).unwrap(), State::new(c.x0, c.v0).unwrap()).unwrap()
}

#[test]
fn initial_conditions_to_rounding() {
    for c in &CASES {
        let s = build(c).sample(0.0);
        assert_abs_diff_eq!(s.x, c.x0, epsilon = 4.0 * f64::EPSILON);
        assert_abs_diff_eq!(s.v, c.v0, epsilon = 8.0 * f64::EPSILON);
    }
}

#[test]
fn ode_residual_over_long_time() {
    for (i, c) in CASES.iter().enumerate() {
        let l = build(c);
        let mut worst: f64 = 0.0;
        for k in 0..=100_000 {
            let t = 1000.0 * k as f64 / 100_000.0;
            let s = l.sample(t);
            let terms = [
                s.a,
                2.0 * c.zeta * c.wn * s.v,
                c.wn * c.wn * s.x,
                c.force * (c.omega * t).cos(),
            ];
            let res = terms[0] + terms[1] + terms[2] - terms[3];
            let scale: f64 = terms.iter().map(|v| v.abs()).sum::<f64>().max(1.0);
            worst = worst.max(res.abs() / scale);
        }
        eprintln!("case {i}: max relative residual {worst:.2e}");
        assert!(worst < 1e-12, "case {i}: {worst:e}");
    }
}

/// Exact resonance W = wn undamped from rest: x = f t sin(wn t)/(2 wn).
#[test]
fn exact_resonance_secular_solution() {
    let l = build(&CASES[6]);
    for k in 0..=1000 {
        let t = k as f64;
        let s = l.sample(t);
        assert_abs_diff_eq!(s.x, t * t.sin() / 2.0, epsilon = 1e-13 * t.max(1.0));
        assert_abs_diff_eq!(
            s.v,
            (t.sin() + t * t.cos()) / 2.0,
            epsilon = 1e-13 * t.max(1.0)
        );
    }
}

/// Near resonance W = wn + eta, eta = 1e-9: reference is the Taylor expansion of
/// f (cos wn t - cos W t)/(W² - wn²) in eta,
/// f [t sin(wn t) + (eta t²/2) cos(wn t) - (eta² t³/6) sin(wn t)]/(2 wn + eta) + O(eta³ t⁴),
/// plus the free part x0 cos + v0/wn sin. The naive form would lose ~9 digits here.
#[test]
fn near_resonance_keeps_digits() {
    let c = &CASES[7];
    let l = build(c);
    let eta = c.omega - c.wn; // as represented
    for k in 0..=1000 {
        let t = k as f64;
        let (sn, cn) = t.sin_cos();
        let forced = c.force * (t * sn + 0.5 * eta * t * t * cn - eta * eta * t.powi(3) / 6.0 * sn)
            / (2.0 * c.wn + eta);
        let reference = c.x0 * cn + c.v0 * sn + forced;
        assert_abs_diff_eq!(l.sample(t).x, reference, epsilon = 1e-13 * t.max(1.0));
    }
}

#[test]
fn steady_state_amplitude_after_transients() {
    for c in CASES.iter().filter(|c| c.zeta > 0.0 && c.force != 0.0) {
        let l = build(c);
        let expected = c.force
            / ((c.wn * c.wn - c.omega * c.omega).powi(2) + (2.0 * c.zeta * c.wn * c.omega).powi(2))
                .sqrt();
        assert_abs_diff_eq!(l.steady_amplitude(), expected, epsilon = 1e-14 * expected);
        // e^{-zeta wn t} < 1e-13 at t = 30 / (zeta wn)
        let t0 = 30.0 / (c.zeta * c.wn);
        for k in 0..50 {
            let s = l.sample(t0 + 0.37 * k as f64);
            let amp = s.x.hypot(s.v / c.omega);
            assert_abs_diff_eq!(amp, expected, epsilon = 1e-10 * expected);
        }
    }
    // free damped decays to zero
    let l = build(&CASES[2]);
    assert!(l.sample(1000.0).x.abs() < 1e-20);
    assert_abs_diff_eq!(l.steady_amplitude(), 0.0, epsilon = 0.0);
}

#[test]
fn paper_linear_case_hand_value() {
    // x'' + x = cos 2t from rest: x = (cos 2t - cos t)/(1 - 4), a = (-4 cos 2t + cos t)/(-3).
    let l = build(&CASES[4]);
    for t in [0.1, 1.0, 7.5, 123.4] {
        let s = l.sample(t);
        assert_abs_diff_eq!(s.x, ((2.0 * t).cos() - t.cos()) / -3.0, epsilon = 1e-13);
        assert_abs_diff_eq!(
            s.a,
            (-4.0 * (2.0 * t).cos() + t.cos()) / -3.0,
            epsilon = 1e-12
        );
    }
}

#[test]
fn invalid_initial_state() {
    let d = Duffing::new(DuffingParams::free(1.0, 0.0)).unwrap();
    let e = Linear::new(
        &d,
        State {
            x: f64::NAN,
            v: 0.0,
        },
    )
    .unwrap_err();
    assert!(
        matches!(e, LinearError::Invalid(ref p) if p.name == "x0"),
        "{e}"
    );
    let e = Linear::new(
        &d,
        State {
            x: 0.0,
            v: f64::INFINITY,
        },
    )
    .unwrap_err();
    assert!(
        matches!(e, LinearError::Invalid(ref p) if p.name == "v0"),
        "{e}"
    );
}
