//! Table-driven and property tests of the validated constructors: every invalid input gives its
//! specific error naming the field and the value, and every valid one is accepted.
#![allow(missing_docs)]

use proptest::prelude::*;
use tlp_surge::eom::{Duffing, DuffingParams, State};
use tlp_surge::solve::exact::{ExactError, ExactFree};
use tlp_surge::solve::hpm::free::HpmFree;
use tlp_surge::solve::hpm::HpmError;
use tlp_surge::solve::integrate::{IntegrateError, IntegratorConfig, Method};
use tlp_surge::solve::OutputGrid;

fn params(wn: f64, eps: f64, zeta: f64, force: f64, omega: f64) -> DuffingParams {
    DuffingParams {
        wn,
        eps,
        zeta,
        force,
        omega,
    }
}

#[test]
fn duffing_rejects_each_invalid_field_by_name() {
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let cases = [
        (params(0.0, 0.5, 0.0, 0.0, 0.0), "invalid wn = 0"),
        (params(-1.0, 0.5, 0.0, 0.0, 0.0), "invalid wn = -1"),
        (params(nan, 0.5, 0.0, 0.0, 0.0), "invalid wn = NaN"),
        (params(inf, 0.5, 0.0, 0.0, 0.0), "invalid wn = inf"),
        (params(1.0, nan, 0.0, 0.0, 0.0), "invalid eps = NaN"),
        (params(1.0, -inf, 0.0, 0.0, 0.0), "invalid eps = -inf"),
        (params(1.0, 0.5, 1.0, 0.0, 0.0), "invalid zeta = 1"),
        (params(1.0, 0.5, -0.1, 0.0, 0.0), "invalid zeta = -0.1"),
        (params(1.0, 0.5, nan, 0.0, 0.0), "invalid zeta = NaN"),
        (params(1.0, 0.5, 0.0, nan, 2.0), "invalid force = NaN"),
        (params(1.0, 0.5, 0.0, 1.0, 0.0), "invalid omega = 0"),
        (params(1.0, 0.5, 0.0, 1.0, -2.0), "invalid omega = -2"),
        (params(1.0, 0.5, 0.0, 1.0, nan), "invalid omega = NaN"),
    ];
    for (p, message) in cases {
        let err = Duffing::new(p).expect_err(message);
        assert!(err.to_string().starts_with(message), "{err} vs {message}");
    }
    // W is irrelevant without forcing; softening eps is allowed.
    assert!(Duffing::new(params(1.0, -0.5, 0.0, 0.0, 0.0)).is_ok());
    assert!(Duffing::new(params(1.0, 0.5, 0.999, 1.0, 2.0)).is_ok());
}

#[test]
fn grid_state_and_integrator_config_reject_each_invalid_field() {
    let grids = [
        ((0.0, 0.01), "invalid duration = 0"),
        ((-1.0, 0.01), "invalid duration = -1"),
        ((f64::INFINITY, 0.01), "invalid duration = inf"),
        ((10.0, 0.0), "invalid output_dt = 0"),
        ((10.0, f64::NAN), "invalid output_dt = NaN"),
        ((10.0, 20.0), "invalid output_dt = 20"),
    ];
    for ((d, h), message) in grids {
        let err = OutputGrid::new(d, h).expect_err(message);
        assert!(err.to_string().starts_with(message), "{err}");
    }
    assert!(State::new(f64::NAN, 0.0)
        .unwrap_err()
        .to_string()
        .starts_with("invalid x0 = NaN"));
    assert!(State::new(0.0, f64::INFINITY)
        .unwrap_err()
        .to_string()
        .starts_with("invalid v0 = inf"));
    let d = IntegratorConfig::default();
    let configs = [
        (IntegratorConfig { dt: 0.0, ..d }, "invalid dt = 0"),
        (IntegratorConfig { dt: -0.1, ..d }, "invalid dt = -0.1"),
        (IntegratorConfig { rtol: 0.0, ..d }, "invalid rtol = 0"),
        (
            IntegratorConfig {
                rtol: f64::NAN,
                ..d
            },
            "invalid rtol = NaN",
        ),
        (IntegratorConfig { atol: -1.0, ..d }, "invalid atol = -1"),
    ];
    for (c, message) in configs {
        let err = c.validate().expect_err(message);
        assert!(err.to_string().starts_with(message), "{err}");
        assert!(matches!(err, IntegrateError::Invalid(_)));
    }
}

#[test]
fn closed_forms_refuse_cases_they_cannot_solve() {
    let forced = Duffing::new(params(1.0, 0.5, 0.0, 1.0, 2.0)).unwrap();
    let damped = Duffing::new(params(1.0, 0.5, 0.05, 0.0, 0.0)).unwrap();
    let soft = Duffing::new(params(1.0, -1.0, 0.0, 0.0, 0.0)).unwrap();
    assert!(matches!(
        ExactFree::new(&forced, 1.0),
        Err(ExactError::Forced { .. })
    ));
    assert!(matches!(
        ExactFree::new(&damped, 1.0),
        Err(ExactError::Damped { .. })
    ));
    // Softening eps A^2 <= -wn^2 escapes: the message names the escape amplitude wn/sqrt(-eps).
    let err = ExactFree::new(&soft, 2.0).unwrap_err();
    assert!(matches!(err, ExactError::Unbounded { .. }));
    assert!(err.to_string().contains("escape amplitude 1"), "{err}");
    assert!(matches!(
        HpmFree::new(&forced, 1.0),
        Err(HpmError::Forced { .. })
    ));
    assert!(matches!(
        HpmFree::new(&damped, 1.0),
        Err(HpmError::Damped { .. })
    ));
    // The symplectic methods refuse damping.
    let grid = OutputGrid::new(1.0, 0.1).unwrap();
    for method in [Method::Symplectic, Method::Yoshida4] {
        let cfg = IntegratorConfig {
            method,
            ..IntegratorConfig::default()
        };
        let r = tlp_surge::solve::integrate::integrate(
            &damped.equation(),
            State::new(1.0, 0.0).unwrap(),
            &grid,
            &cfg,
        );
        assert!(matches!(r, Err(IntegrateError::SymplecticNeedsUndamped)));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(2014), ..ProptestConfig::default() })]

    /// Every finite parameter set inside the documented ranges is accepted, and the getters return
    /// what was given.
    #[test]
    fn valid_duffing_parameters_are_accepted(
        wn in 1e-6f64..1e3, eps in -1e3f64..1e3, zeta in 0.0f64..0.999_999,
        force in -1e3f64..1e3, omega in 1e-6f64..1e3,
    ) {
        let d = Duffing::new(params(wn, eps, zeta, force, omega)).unwrap();
        prop_assert_eq!(d.wn().to_bits(), wn.to_bits());
        prop_assert_eq!(d.eps().to_bits(), eps.to_bits());
        prop_assert!((d.damping() - 2.0 * zeta * wn).abs() <= 1e-12 * wn);
    }

    /// Non-positive natural frequencies are always rejected, naming wn.
    #[test]
    fn non_positive_wn_is_rejected(wn in -1e6f64..=0.0) {
        let err = Duffing::new(params(wn, 0.5, 0.0, 0.0, 0.0)).unwrap_err();
        prop_assert_eq!(err.name, "wn");
    }
}
