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
    return tlp_surge.response(**NLVIB)  # type: ignore[arg-type]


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
    a = tlp_surge.response(platform=p, tendon="paper", zeta=0.05, **kw)  # type: ignore[arg-type]
    b = tlp_surge.response(wn=d["wn"], eps=d["eps"], force=d["force"], zeta=0.05, **kw)  # type: ignore[arg-type]
    assert a.peak.omega == pytest.approx(b.peak.omega, rel=1e-9)
    assert a.peak.max_abs_x == pytest.approx(b.peak.max_abs_x, rel=1e-9)


@pytest.mark.parametrize(
    "kwargs,pattern",
    [
        (dict(harmonics=2), r"invalid harmonics = 2"),
        (dict(omega_from=2.0, omega_to=1.0), r"invalid to = 1"),
        (dict(omega_from=0.0), r"invalid from = 0"),
        (dict(force=0.0), r"invalid force = 0"),
        (dict(parity="even"), r"invalid parity"),
        (dict(zeta=-0.1), r"invalid zeta = -0.1"),
    ],
)
def test_response_errors(kwargs: dict, pattern: str) -> None:
    with pytest.raises(tlp_surge.InvalidParameterError, match=pattern):
        tlp_surge.response(**kwargs)
