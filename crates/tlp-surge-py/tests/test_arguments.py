"""Argument checks of every public function and keyword: a value of the wrong type raises
TypeError naming the keyword; a value of the right type outside the valid range raises
InvalidParameterError naming the keyword (never a bare ValueError/OverflowError from a plain
float()/int() conversion, never a PanicException). Every bad value is refused before any
computation starts, so the table runs in seconds."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any, Callable, Dict, List, Tuple

import numpy as np
import pytest

import tlp_surge

CASE = Path(__file__).resolve().parents[3] / "cases" / "mit-nrel-5mw-tlp.toml"
P = tlp_surge.Platform.from_toml(CASE)
PLANAR = tlp_surge.Platform.from_toml(CASE.with_name("mit-nrel-5mw-tlp-planar.toml"))
CURVE = tlp_surge.sn_curve("DNV-RP-C203:2016:D:seawater-cp")
TENDONS = P.tendons("paper")
OMEGA = np.linspace(0.1, 2.0, 50)
PSD = np.exp(-((OMEGA - 0.7) ** 2) / 0.02)

# Each function: a call with every keyword given as a valid base value, as (callable, base
# kwargs). A test replaces one keyword at a time.
F = Callable[..., Any]
FUNCTIONS: Dict[str, Tuple[F, Dict[str, Any]]] = {
    "frequency": (tlp_surge.frequency, dict(wn=1.0, eps=0.5, amplitude=1.0)),
    "free": (tlp_surge.free, dict(duration=10.0)),
    "forced": (tlp_surge.forced, dict(duration=10.0)),
    "response": (tlp_surge.response, dict(zeta=0.05, harmonics=3, backbone_points=0, floquet_check=False)),
    "loads": (lambda **k: tlp_surge.loads(k.pop("case", P), **k), dict(omega=0.6, amplitude=2.0)),
    "sea": (lambda **k: tlp_surge.sea(k.pop("case", P), **k), dict(duration=60.0, dt=0.5, response=False)),
    "modes": (lambda **k: tlp_surge.modes(k.pop("case", PLANAR), **k), {}),
    "rao": (lambda **k: tlp_surge.rao(k.pop("case", PLANAR), **k), {}),
    "contour": (tlp_surge.contour, dict(return_period=50.0, points=8)),
    "extremes": (lambda **k: tlp_surge.extremes(k.pop("case", P), **k), dict(seeds=0)),
    "assess": (
        lambda **k: tlp_surge.assess(k.pop("case", P), **k),
        dict(points=4, seeds=0, fatigue_seeds=1, fatigue_duration=600.0),
    ),
    "fatigue": (lambda **k: tlp_surge.fatigue(k.pop("case", P), **k), dict(seeds=1, duration=60.0)),
    "fatigue_sea_state": (
        lambda **k: tlp_surge.fatigue_sea_state(k.pop("case", P), k.pop("index", 0), **k),
        dict(seeds=1, duration=60.0),
    ),
    "fatigue_combine": (
        lambda **k: tlp_surge.fatigue_combine(k.pop("case", P), k.pop("tasks", []), **k),
        dict(seeds=1, duration=60.0),
    ),
    "rainflow": (lambda **k: tlp_surge.rainflow(k.pop("series", [0.0, 1.0, 0.0]), **k), {}),
    "sn_curve": (
        lambda **k: tlp_surge.sn_curve(k.pop("name", "DNV-RP-C203:2016:D:air"), **k),
        {},
    ),
    "damage": (
        lambda **k: tlp_surge.damage(k.pop("cycles", [10.0]), k.pop("curve", CURVE), **k),
        {},
    ),
    "spectral_damage": (
        lambda **k: tlp_surge.spectral_damage(
            k.pop("omega", OMEGA), k.pop("psd", PSD), k.pop("curve", CURVE),
            k.pop("duration", 3600.0), **k,
        ),
        {},
    ),
    "Platform.tendons": (lambda **k: P.tendons(**k), {}),
    "Platform.duffing": (lambda **k: P.duffing(**k), {}),
    "Platform.from_toml_str": (
        lambda **k: tlp_surge.Platform.from_toml_str(k.pop("text", CASE.read_text()), **k),
        {},
    ),
    "Tendons.force": (lambda **k: TENDONS.force(k.pop("x", 1.0)), {}),
    "Tendons.tension": (lambda **k: TENDONS.tension(k.pop("x", 1.0)), {}),
    "Tendons.setdown": (lambda **k: TENDONS.setdown(k.pop("x", 1.0)), {}),
    "Tendons.stiffness": (lambda **k: TENDONS.stiffness(k.pop("x", 1.0)), {}),
    "Tendons.potential": (lambda **k: TENDONS.potential(k.pop("x", 1.0)), {}),
    "SnCurve.cycles": (lambda **k: CURVE.cycles(k.pop("stress", 10.0)), {}),
}

# (function, keyword, a value of the wrong type, a value of the right type that is invalid).
RUN = [("wn", -1.0), ("eps", float("inf")), ("zeta", -1.0), ("dt", -1.0), ("rtol", -1.0),
       ("atol", -1.0), ("duration", -1.0), ("output_dt", -1.0)]  # fmt: skip
ROWS: List[Tuple[str, str, Any, Any]] = [
    ("frequency", "wn", "abc", -1.0),
    ("frequency", "eps", [1.0], float("inf")),
    ("frequency", "amplitude", b"1", float("nan")),
    *[("free", k, "abc", bad) for k, bad in RUN],
    ("free", "amplitude", "abc", float("nan")),
    ("free", "methods", 5, ["rk5"]),
    ("free", "spectrum", 1, "fast"),
    ("free", "peaks", 2.5, 0),
    ("free", "ignore_damping", "yes", None),
    ("free", "case", 5, None),
    ("free", "tendon", 1, "rigid"),
    *[("forced", k, "abc", bad) for k, bad in RUN],
    ("forced", "force", "abc", float("nan")),
    ("forced", "omega", "abc", -1.0),
    ("forced", "x0", "abc", float("inf")),
    ("forced", "v0", "abc", float("nan")),
    ("forced", "alpha_min", "abc", -1.0),
    ("forced", "alpha_max", "abc", -1.0),
    ("forced", "methods", 5, ["rk5"]),
    ("forced", "spectrum", 1, "fast"),
    ("forced", "peaks", 2.5, -1),
    ("forced", "ignore_damping", 1, None),
    ("forced", "case", 5.0, None),
    ("forced", "tendon", 1, "rigid"),
    ("response", "wn", "abc", 0.0),
    ("response", "eps", "abc", float("inf")),
    ("response", "zeta", "abc", 1.0),
    ("response", "force", "abc", float("nan")),
    ("response", "omega_from", "abc", 0.0),
    ("response", "omega_to", "abc", 0.1),
    ("response", "harmonics", 2.5, -3),
    ("response", "tol", "abc", 0.0),
    ("response", "parity", 1, "even"),
    ("response", "oversampling", 1.5, 0),
    ("response", "backbone_points", 1.5, -1),
    ("response", "floquet_check", "no", None),
    ("response", "sweep", 0, None),
    ("response", "case", 5, None),
    ("response", "tendon", 1, "rigid"),
    ("loads", "omega", "abc", -1.0),
    ("loads", "amplitude", "abc", -1.0),
    ("loads", "case", 5, None),
    ("sea", "tendon", 1, "rigid"),
    ("sea", "hs", "abc", -1.0),
    ("sea", "tp", "abc", -1.0),
    ("sea", "spectrum", 1, "bretschneider"),
    ("sea", "gamma", [1], 0.5),
    ("sea", "renormalise", "yes", None),
    ("sea", "duration", "abc", -1.0),
    ("sea", "dt", "abc", 0.0),
    ("sea", "omega_max", "abc", -1.0),
    ("sea", "seed", 1.5, -1),
    ("sea", "phases", "abc", np.zeros((2, 2))),
    ("sea", "amplitudes", 1, "random"),
    ("sea", "transient", "abc", -1.0),
    ("sea", "response", 1, None),
    ("sea", "case", 5, None),
    ("sea", "model", 1, "heave"),
    ("modes", "case", 5, None),
    ("rao", "case", 5, None),
    ("rao", "omega", "abc", [0.0]),
    ("rao", "omega_from", "abc", -1.0),
    ("rao", "omega_to", "abc", 0.0),
    ("rao", "points", 2.5, 1),
    ("rao", "hs", "abc", -1.0),
    ("rao", "tp", "abc", -1.0),
    ("rao", "linear_damping", "abc", 1.0),
    ("contour", "return_period", "abc", -1.0),
    ("contour", "state_hours", "abc", 0.0),
    ("contour", "method", 1, "direct"),
    ("contour", "points", 2.5, 3),
    ("contour", "gamma", [1], 0.5),
    ("contour", "model", 1, "nowhere"),
    ("contour", "hs_weibull", "abc", [1.0, 2.0]),
    ("contour", "tz_lognormal", "abc", [1.0]),
    ("contour", "fit", 5, None),
    ("contour", "fit_period", 1, "tz"),
    ("contour", "case", 5, None),
    ("contour", "worst", 2.5, -1),
    ("contour", "seeds", 2.5, -1),
    ("contour", "quantile", "abc", 1.5),
    ("contour", "tendon", 1, "rope"),
    ("extremes", "case", 5, None),
    ("extremes", "hs", "abc", -1.0),
    ("extremes", "tp", "abc", -1.0),
    ("extremes", "duration", "abc", -1.0),
    ("extremes", "seeds", 2.5, -1),
    ("extremes", "seed", 2.5, -1),
    ("extremes", "model", 1, "planar"),
    ("extremes", "quantile", "abc", 1.0),
    ("extremes", "tendon", 1, "rope"),
    ("extremes", "dt", "abc", 0.0),
    ("assess", "case", 5, None),
    ("assess", "contour", 1, "no-such-model"),
    ("assess", "return_period", "abc", -1.0),
    ("assess", "state_hours", "abc", 0.0),
    ("assess", "method", 1, "direct"),
    ("assess", "points", 2.5, 3),
    ("assess", "seeds", 2.5, -1),
    ("assess", "seed", 2.5, -1),
    ("assess", "fatigue_seeds", 2.5, -1),
    ("assess", "fatigue_duration", "abc", -1.0),
    ("assess", "scatter", 5, [(1.0, 5.0)]),
]
STUDY = [
    ("tendon", 1, "rigid"),
    ("hs", "abc", -1.0),
    ("tp", "abc", -1.0),
    ("scatter", 5, [(1.0, 5.0)]),
    ("seeds", 2.5, -1),
    ("duration", "abc", -1.0),
    ("sn", 1, "no-such-curve"),
    ("dff", "abc", 0.5),
    ("seed", 2.5, -1),
    ("case", 5, None),
]
for name in ("fatigue", "fatigue_sea_state", "fatigue_combine"):
    ROWS += [(name, k, t, b) for k, t, b in STUDY]
ROWS += [
    ("fatigue", "threads", 2.5, 0),
    ("fatigue", "model", 1, "heave"),
    ("fatigue_sea_state", "threads", 2.5, 0),
    ("fatigue_sea_state", "index", 0.5, 7),
    ("fatigue_combine", "tasks", 5, [dict(task=0)]),
    ("rainflow", "series", "abc", np.zeros((4, 2))),
    ("rainflow", "residue", 1, "full"),
    ("sn_curve", "name", 5, "no-such-curve"),
    ("sn_curve", "thickness_mm", "abc", -1.0),
    ("damage", "cycles", "abc", [-1.0]),
    ("damage", "curve", 5, "no-such-curve"),
    ("damage", "counts", "abc", [1.0, 2.0]),
    ("spectral_damage", "omega", "abc", [1.0, 0.5]),
    ("spectral_damage", "psd", "abc", np.zeros((50, 2))),
    ("spectral_damage", "curve", 5, "no-such-curve"),
    ("spectral_damage", "duration", "abc", -1.0),
    ("spectral_damage", "split", "abc", -1.0),
    ("Platform.tendons", "model", 1, "rigid"),
    ("Platform.duffing", "model", 1, "rigid"),
    # Bad TOML is refused naming the origin, line and column (test_errors.py).
    ("Platform.from_toml_str", "text", 5, None),
    ("Platform.from_toml_str", "origin", 5, None),
    *[(f"Tendons.{m}", "x", "abc", float("nan")) for m in ("force", "tension", "setdown", "stiffness", "potential")],
    ("SnCurve.cycles", "stress", "abc", 0.0),
]


def _call(name: str, keyword: str, value: Any) -> Any:
    fn, base = FUNCTIONS[name]
    kwargs = dict(base)
    kwargs[keyword] = value
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        return fn(**kwargs)


def _id(row: Tuple[str, str, Any, Any]) -> str:
    return f"{row[0]}-{row[1]}"


@pytest.mark.parametrize("row", ROWS, ids=_id)
def test_wrong_type_is_a_type_error_naming_the_keyword(row: Tuple[str, str, Any, Any]) -> None:
    name, keyword, wrong, _ = row
    with pytest.raises(TypeError) as e:
        _call(name, keyword, wrong)
    assert keyword in str(e.value), str(e.value)
    assert not isinstance(e.value, tlp_surge.TlpSurgeError)


@pytest.mark.parametrize("row", [r for r in ROWS if r[3] is not None], ids=_id)
def test_bad_value_is_an_invalid_parameter_naming_the_keyword(row: Tuple[str, str, Any, Any]) -> None:
    name, keyword, _, bad = row
    with pytest.raises(tlp_surge.InvalidParameterError) as e:
        _call(name, keyword, bad)
    assert keyword in str(e.value), str(e.value)


def test_every_keyword_of_every_function_is_in_the_table() -> None:
    import inspect

    tested = {(n, k) for n, k, _, _ in ROWS}
    public = {
        "frequency": tlp_surge.frequency, "free": tlp_surge.free, "forced": tlp_surge.forced,
        "response": tlp_surge.response, "loads": tlp_surge.loads, "sea": tlp_surge.sea,
        "fatigue": tlp_surge.fatigue, "fatigue_sea_state": tlp_surge.fatigue_sea_state,
        "fatigue_combine": tlp_surge.fatigue_combine, "rainflow": tlp_surge.rainflow,
        "sn_curve": tlp_surge.sn_curve, "damage": tlp_surge.damage,
        "spectral_damage": tlp_surge.spectral_damage, "modes": tlp_surge.modes,
        "rao": tlp_surge.rao, "contour": tlp_surge.contour, "extremes": tlp_surge.extremes,
        "assess": tlp_surge.assess,
    }  # fmt: skip
    missing = []
    for name, fn in public.items():
        for k in inspect.signature(fn).parameters:
            if k != "platform" and (name, k) not in tested:  # platform: the deprecated alias
                missing.append(f"{name}({k}=)")
    assert not missing, missing


# The examples the issues name.
def test_fractional_seeds_are_refused_not_truncated() -> None:
    with pytest.raises(TypeError, match=r"seeds must be an integer, not float \(2.5\)"):
        tlp_surge.fatigue(P, seeds=2.5, duration=60.0)  # type: ignore[arg-type]


def test_negative_seeds_and_text_hs() -> None:
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"invalid seeds = -1: must be an integer in \[1, "):
        tlp_surge.fatigue(P, seeds=-1)
    with pytest.raises(TypeError, match=r"hs must be a real number, not str \('abc'\)"):
        tlp_surge.fatigue(P, hs="abc")  # type: ignore[arg-type]


def test_scatter_rows_of_two_values() -> None:
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"invalid scatter\[0\] = \(1, 5\): must be 3 values"):
        tlp_surge.fatigue(P, scatter=[(1, 5)])  # type: ignore[list-item]


def test_rainflow_refuses_2d() -> None:
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"invalid series: must be a 1-D array, not of shape \(4, 2\)"):
        tlp_surge.rainflow(np.zeros((4, 2)))


@pytest.mark.parametrize(
    "call",
    [
        lambda big: tlp_surge.rainflow(big),
        lambda big: tlp_surge.damage(big, CURVE),
        lambda big: tlp_surge.spectral_damage(big, big, CURVE, 1.0),
        lambda big: TENDONS.force(big),
        lambda big: CURVE.cycles(big),
        lambda big: tlp_surge.sea(P, phases=big),
    ],
)
def test_huge_broadcast_views_are_refused_by_size(call: Callable[[Any], Any]) -> None:
    # 3e8 elements: a 2.4 GB copy that aborted the process (SIGABRT); refused before any copy.
    big = np.broadcast_to(0.0, (300_000_000,))
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"300000000 elements, more than the 100000000 accepted"):
        call(big)


def test_missing_file_is_file_not_found() -> None:
    with pytest.raises(FileNotFoundError) as e:
        tlp_surge.fatigue("no/such/case.toml")
    assert not isinstance(e.value, tlp_surge.InvalidParameterError)
    assert e.value.filename == "no/such/case.toml"
    assert "cannot read no/such/case.toml" in str(e.value)


def test_messages_use_python_keywords_not_cli_flags() -> None:
    with pytest.raises(tlp_surge.InvalidParameterError) as e:
        tlp_surge.response(omega_from=2, omega_to=1)
    assert str(e.value) == "invalid omega_to = 1: must be finite and > omega_from = 2 rad/s"


@pytest.mark.parametrize(
    "call,pattern",
    [
        (lambda: tlp_surge.loads(P, omega=0.6, amplitude=1e300), r"invalid amplitude = 1e\+?300: must be a wave amplitude > 0 m and at most the water depth"),
        (lambda: tlp_surge.sea(P, hs=1e-300, duration=60.0, dt=0.5, response=False), r"invalid hs = 1e-300: must be a significant wave height in \[1e-6, 100\] m"),
        (lambda: CURVE.cycles(0), r"invalid stress = 0: must be a finite stress range > 0 MPa"),
        (lambda: CURVE.cycles(1e-300), r"stress range S = 1e-300 MPa .*N overflows f64; S must be > "),
        (lambda: CURVE.cycles([10.0, 0.0]), r"invalid stress = 0"),
    ],
)
def test_non_finite_results_are_refused(call: Callable[[], Any], pattern: str) -> None:
    with pytest.raises(tlp_surge.InvalidParameterError, match=pattern):
        call()
