"""response() (harmonic balance) against the library's documented numbers (NLvib's Duffing
example), the closed-form H = 1 amplitude equation evaluated here, and the Duffing form of a
platform's `paper` tendon model."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import tlp_surge

NLVIB = dict(wn=1.0, eps=0.1, zeta=0.025, force=0.18, omega_from=0.5, omega_to=1.6)


@pytest.fixture(scope="module")
def nlvib() -> tlp_surge.FrequencyResponse:
    return tlp_surge.response(**NLVIB, harmonics=13)  # type: ignore[arg-type]


def test_nlvib_folds_and_stability(nlvib: tlp_surge.FrequencyResponse) -> None:
    # The library's tested values (equal to shooting on the exact periodic orbits to 1e-9).
    up, down = nlvib.folds
    assert (up.sweep, down.sweep) == ("up", "down")
    assert up.omega == pytest.approx(1.269601955546, abs=1e-11)
    assert down.omega == pytest.approx(1.115700251771, abs=1e-11)
    unstable = nlvib.omega[~nlvib.stable]
    assert unstable.size > 0
    assert np.all((unstable > down.omega - 1e-9) & (unstable < up.omega + 1e-9))
    assert nlvib.max_floquet_difference is not None and nlvib.max_floquet_difference < 1e-8
    # Floquet multipliers of a damped oscillator: mu1 mu2 = exp(-c T), c = 2 zeta wn, T = 2 pi / W.
    mu = nlvib.multipliers[..., 0] + 1j * nlvib.multipliers[..., 1]
    np.testing.assert_allclose(
        np.abs(mu[:, 0] * mu[:, 1]), np.exp(-0.05 * 2 * np.pi / nlvib.omega), rtol=1e-9
    )


def test_h1_points_satisfy_the_amplitude_equation() -> None:
    # H = 1: ((wn^2 - W^2) A + 3/4 eps A^3)^2 + (2 zeta wn W A)^2 = f^2 at every point.
    wn, eps, zeta, f = 1.0, 0.5, 0.05, 1.0
    r = tlp_surge.response(wn=wn, eps=eps, zeta=zeta, force=f, harmonics=1, backbone_points=0)
    w, a = r.omega, r.amp1
    lhs = ((wn**2 - w**2) * a + 0.75 * eps * a**3) ** 2 + (2 * zeta * wn * w * a) ** 2
    np.testing.assert_allclose(lhs, f**2, rtol=1e-12)
    assert r.omega[0] == 0.5 and r.omega[-1] == 3.5


def test_arrays_and_pickle(nlvib: tlp_surge.FrequencyResponse) -> None:
    n = nlvib.omega.shape[0]
    for arr in (nlvib.omega, nlvib.amp1, nlvib.max_abs_x, nlvib.x0, nlvib.v0):
        assert arr.dtype == np.float64 and arr.shape == (n,) and not arr.flags.writeable
    assert nlvib.stable.dtype == np.bool_ and nlvib.stable.shape == (n,)
    assert nlvib.multipliers.shape == (n, 2, 2)
    assert np.all(nlvib.max_abs_x >= nlvib.amp1 * (1 - 1e-12))
    back = pickle.loads(pickle.dumps(nlvib))
    np.testing.assert_array_equal(back.amp1, nlvib.amp1)
    assert back.folds == nlvib.folds and back.peak == nlvib.peak
    # The backbone: harmonic balance against the exact (elliptic) free frequency.
    np.testing.assert_allclose(nlvib.backbone_omega, nlvib.backbone_omega_exact, rtol=1e-9)


def test_platform_paper_model_is_its_duffing_form(case_path) -> None:
    p = tlp_surge.Platform.from_toml(case_path)
    d = p.duffing("paper")
    kw = dict(omega_from=0.1, omega_to=0.2, harmonics=5, oversampling=1, backbone_points=0)
    a = tlp_surge.response(case=p, tendon="paper", zeta=0.05, **kw)  # type: ignore[arg-type]
    b = tlp_surge.response(wn=d["wn"], eps=d["eps"], force=d["force"], zeta=0.05, **kw)  # type: ignore[arg-type]
    assert a.peak.omega == pytest.approx(b.peak.omega, rel=1e-9)
    assert a.peak.max_abs_x == pytest.approx(b.peak.max_abs_x, rel=1e-9)


@pytest.mark.parametrize(
    "kwargs,pattern",
    [
        (dict(harmonics=2), r"invalid harmonics = 2"),
        (dict(omega_from=2.0, omega_to=1.0), r"invalid omega_to = 1: must be finite and > omega_from = 2 rad/s"),
        (dict(omega_from=0.0), r"invalid omega_from = 0: must be a finite number > 0 rad/s"),
        (dict(force=0.0), r"invalid force = 0"),
        (dict(parity="even"), r"invalid parity"),
        (dict(zeta=-0.1), r"invalid zeta = -0.1"),
    ],
)
def test_response_errors(kwargs: dict, pattern: str) -> None:
    with pytest.raises(tlp_surge.InvalidParameterError, match=pattern):
        tlp_surge.response(**kwargs)


NLVIB_CLI = [
    "response", "--wn", "1", "--eps", "0.1", "--zeta", "0.025", "--force", "0.18",
    "--omega-from", "0.5", "--omega-to", "1.6",
]  # fmt: skip


def test_auto_harmonics_mirror_the_cli(cli) -> None:
    # The CLI's --harmonics auto --tol 1e-8 document is the oracle: same H, same table.
    r = tlp_surge.response(**NLVIB, harmonics="auto", tol=1e-8)  # type: ignore[arg-type]
    doc = cli.json(*NLVIB_CLI, "--tol", "1e-8")
    assert r.harmonics == doc["harmonics"] == 11
    assert r.tol == doc["tol"] == 1e-8
    assert [c.harmonics for c in r.convergence] == [3, 5, 7, 9, 11]
    for mine, theirs in zip(r.convergence, doc["convergence"]):
        assert mine.harmonics == theirs["harmonics"]
        assert mine.change == theirs["change"] and mine.comparable == theirs["comparable"]
    assert r.convergence[-1].change <= 1e-8 * max(1.0, r.peak.max_abs_x)
    assert all(c.change > 1e-8 for c in r.convergence[:-1])
    assert r.peak.omega == doc["peak"]["omega"]
    # a fixed H has no table
    fixed = tlp_surge.response(**NLVIB, harmonics=11, backbone_points=0)  # type: ignore[arg-type]
    assert fixed.convergence == () and fixed.tol is None and fixed.sweeps is None
    assert fixed.peak.omega == pytest.approx(r.peak.omega, abs=1e-12)


def test_sweeps_mirror_the_cli(cli) -> None:
    r = tlp_surge.response(**NLVIB, harmonics=9, sweep=True, backbone_points=0)  # type: ignore[arg-type]
    doc = cli.json(*NLVIB_CLI, "--harmonics", "9", "--sweep")["sweeps"]
    s = r.sweeps
    assert s is not None
    for direction in ("up", "down"):
        mine, theirs = getattr(s, direction), doc[direction]
        assert mine.omega.shape == (len(theirs),)
        for key in ("omega", "amp1", "max_abs_x", "steady_change"):
            np.testing.assert_array_equal(getattr(mine, key), [p[key] for p in theirs])
        np.testing.assert_array_equal(mine.periods, [p["periods"] for p in theirs])
        np.testing.assert_array_equal(mine.steady, [p["steady"] for p in theirs])
        assert mine.steady.all() and np.all(mine.steady_change <= s.steady_tolerance)
    assert [(j.direction, j.from_omega, j.to_omega) for j in s.jumps] == [
        (j["direction"], j["from_omega"], j["to_omega"]) for j in doc["jumps"]
    ]
    assert (s.steady_tolerance, s.steady_tol, s.max_periods, s.unsteady) == (
        doc["steady_tolerance"],
        doc["steady_tol"],
        doc["max_periods"],
        doc["unsteady"],
    )
    # up jumps at the up-sweep fold, down at the down-sweep fold, within 1e-3 wn
    for j in s.jumps:
        fold = next(f for f in r.folds if f.sweep == j.direction)
        assert abs(j.from_omega - fold.omega) < 1e-3 and abs(j.to_omega - fold.omega) < 1e-3


@pytest.mark.parametrize(
    "kwargs,pattern",
    [
        (dict(harmonics="x"), r'invalid harmonics = "x": must be "auto" or an integer H >= 1'),
        (dict(harmonics=-3), r"invalid harmonics = -3"),
        (dict(harmonics=0), r"invalid harmonics = 0"),
        (dict(harmonics="auto", tol=0.0), r"invalid tol = 0: must be a finite number > 0"),
        (dict(harmonics="auto", tol=float("nan")), r"invalid tol = NaN"),
        (dict(omega_to=float("inf")), r"invalid omega_to = inf"),
        (dict(force=float("nan")), r"invalid force = NaN"),
        (dict(zeta=1.0), r"invalid zeta = 1"),
        # Issue 17 item 8: outside [wn / 100, 100 wn] the method cannot be meant; wn = 2**64
        # over the default 0.5-3.5 rad/s ran for minutes before the library checked it.
        (dict(wn=2.0**64), r"invalid omega_from = 0.5: must be >= wn / 100 = 1.8446744073709552e17 rad/s"),
        (dict(wn=1e6, omega_from=1.6, omega_to=2.5), r"invalid omega_from = 1.6: must be >= wn / 100"),
        (dict(omega_to=1e3), r"invalid omega_to = 1000: must be <= 100 wn = 100 rad/s"),
    ],
)
def test_response_usage_errors_are_value_errors(kwargs: dict, pattern: str) -> None:
    with pytest.raises(tlp_surge.InvalidParameterError, match=pattern) as e:
        tlp_surge.response(**kwargs)
    assert isinstance(e.value, ValueError)


def test_response_failures_are_not_value_errors(cli) -> None:
    # A tolerance below rounding: the computation fails on valid input (CLI exit status 1).
    with pytest.raises(tlp_surge.TlpSurgeError) as e:
        tlp_surge.response(**NLVIB, harmonics="auto", tol=1e-300, backbone_points=0)  # type: ignore[arg-type]
    assert not isinstance(e.value, ValueError)
    code, message = cli.error(*NLVIB_CLI, "--tol", "1e-300")
    assert code == 1
    assert message == "frequency response: " + str(e.value)


def test_auto_and_sweeps_pickle() -> None:
    r = tlp_surge.response(**NLVIB, harmonics="auto", tol=1e-6, sweep=True, backbone_points=0)  # type: ignore[arg-type]
    back = pickle.loads(pickle.dumps(r))
    assert back.convergence == r.convergence
    assert back.sweeps is not None and r.sweeps is not None
    np.testing.assert_array_equal(back.sweeps.up.amp1, r.sweeps.up.amp1)
    assert back.sweeps.jumps == r.sweeps.jumps


@pytest.mark.parametrize("harmonics", [2.5, True, [3]])
def test_harmonics_of_the_wrong_type(harmonics: object) -> None:
    with pytest.raises(TypeError, match=r"harmonics must be an integer"):
        tlp_surge.response(harmonics=harmonics)  # type: ignore[arg-type]
