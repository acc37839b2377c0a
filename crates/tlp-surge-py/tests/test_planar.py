"""modes() and rao() (and sea(model="planar")) against the CLI's `modes --json`, `rao --json`
and `sea --model planar --json` documents: the same numbers, bit for bit (the CLI and the
bindings build the document with the same library function)."""

from __future__ import annotations

import pickle
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import tlp_surge

from conftest import REPO, Cli

PLANAR = REPO / "cases" / "mit-nrel-5mw-tlp-planar.toml"
SURGE = REPO / "cases" / "mit-nrel-5mw-tlp.toml"


def test_modes_equals_cli(cli: Cli) -> None:
    want = cli.json("modes", "--case", str(PLANAR))
    got = tlp_surge.modes(PLANAR)
    assert got.to_json() == want
    assert got.case == str(PLANAR)
    assert got.dofs == ("surge", "heave", "pitch")
    for k in ("mass", "added_mass", "stiffness"):
        a = getattr(got, k)
        assert a.dtype == np.float64 and a.shape == (3, 3) and not a.flags.writeable
        np.testing.assert_array_equal(a, np.array(want[k]))
    assert [m["name"] for m in got.modes] == [m["name"] for m in want["modes"]]
    assert got.modes[0]["shape"].shape == (3,)
    # From a Platform and by keyword; picklable.
    again = tlp_surge.modes(case=tlp_surge.Platform.from_toml(PLANAR))
    assert again.to_json() == want
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(got)).stiffness, got.stiffness)


def test_rao_grid_equals_cli(cli: Cli) -> None:
    args = ("--omega-from", "0.2", "--omega-to", "2", "--points", "7")
    want = cli.json("rao", "--case", str(PLANAR), *args)
    got = tlp_surge.rao(PLANAR, omega_from=0.2, omega_to=2, points=7)
    assert got.to_json() == want
    assert got.omega.dtype == np.float64 and got.omega.shape == (7,)
    assert not got.omega.flags.writeable
    for k in ("surge", "heave", "pitch"):
        d = getattr(got, k)
        assert isinstance(d["amplitude"], np.ndarray) and d["amplitude"].shape == (7,)
        assert isinstance(d["phase_rad"], np.ndarray)
    assert got.tendons[0]["amplitude_n_per_m"].shape == (7,)
    assert got.damping["drag_matrix"].shape == (3, 3)
    assert got.std is not None and got.spectra is not None
    assert got.spectra["wave"].shape == (7,)


def test_rao_defaults_omega_list_and_linear_damping_equal_cli(cli: Cli) -> None:
    assert tlp_surge.rao(PLANAR).to_json() == cli.json("rao", "--case", str(PLANAR))
    want = cli.json(
        "rao", "--case", str(PLANAR), "--omega", "0.5,1.0", "--linear-damping", "0.05"
    )
    got = tlp_surge.rao(PLANAR, omega=np.array([0.5, 1.0]), linear_damping=0.05)
    assert got.to_json() == want
    assert got.damping["method"] == "linear"
    want = cli.json("rao", "--case", str(PLANAR), "--hs", "3", "--tp", "9", "--points", "4")
    got = tlp_surge.rao(PLANAR, hs=3, tp=9.0, points=4)
    assert got.to_json() == want
    assert got.std is not None and got.std["hs_m"] == 3.0


def test_sea_model_planar_equals_cli(cli: Cli) -> None:
    flags = ("--hs", "1", "--duration", "600", "--dt", "0.5", "--transient", "600", "--phase-seed", "3")
    want = cli.json("sea", "--case", str(PLANAR), "--model", "planar", *flags)
    got = tlp_surge.sea(
        PLANAR, hs=1, duration=600, dt=0.5, transient=600, seed=3, model="planar"
    )
    assert got.response == want["response"]
    assert got.response is not None and got.response["model"] == "planar"
    assert list(got.warnings) == want["warnings"]
    # The default is the surge model, as the CLI's.
    surge = tlp_surge.sea(PLANAR, hs=1, duration=600, dt=0.5, transient=600, seed=3)
    assert surge.response is not None and "model" not in surge.response
    plain = cli.json("sea", "--case", str(PLANAR), *flags)
    assert surge.response == plain["response"]
    # Without the response there is no planar record (as the CLI's --no-response).
    none = tlp_surge.sea(PLANAR, hs=1, duration=600, dt=0.5, seed=3, model="planar", response=False)
    assert none.response is None


def test_bad_keyword_types_raise_type_error() -> None:
    bad: Any
    for bad in ("0.2", [0.2], True):
        with pytest.raises(TypeError, match="omega_from"):
            tlp_surge.rao(PLANAR, omega_from=bad)
    with pytest.raises(TypeError, match="points"):
        tlp_surge.rao(PLANAR, points=5.0)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="points"):
        tlp_surge.rao(PLANAR, points=True)
    with pytest.raises(TypeError, match="linear_damping"):
        tlp_surge.rao(PLANAR, linear_damping="0.1")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="omega"):
        tlp_surge.rao(PLANAR, omega="0.5,1")
    with pytest.raises(TypeError, match="case"):
        tlp_surge.modes(case=3)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="model"):
        tlp_surge.sea(PLANAR, model=1)  # type: ignore[arg-type]


def test_bad_values_raise_invalid_parameter_error(cli: Cli) -> None:
    E = tlp_surge.InvalidParameterError
    with pytest.raises(E, match="not a planar case"):
        tlp_surge.modes(SURGE)
    status, msg = cli.error("modes", "--case", str(SURGE))
    assert status == 2 and "not a planar case" in msg
    with pytest.raises(E, match="not a planar case"):
        tlp_surge.rao(SURGE)
    # The CLI's message with the keywords for the flags.
    status, msg = cli.error("rao", "--case", str(PLANAR), "--omega-from", "2", "--omega-to", "1")
    with pytest.raises(E) as e:
        tlp_surge.rao(PLANAR, omega_from=2, omega_to=1)
    assert status == 2 and msg == "invalid --omega-to = 1: must be above --omega-from = 2 rad/s"
    assert str(e.value) == "invalid omega_to = 1: must be above omega_from = 2 rad/s"
    status, msg = cli.error("rao", "--case", str(PLANAR), "--linear-damping", "1")
    with pytest.raises(E) as e:
        tlp_surge.rao(PLANAR, linear_damping=1)
    assert str(e.value) == msg.replace("--linear-damping", "linear_damping")
    with pytest.raises(E, match="invalid hs = -1: must be a finite number > 0 m"):
        tlp_surge.rao(PLANAR, hs=-1)
    with pytest.raises(E, match="invalid omega = 0"):
        tlp_surge.rao(PLANAR, omega=[0.5, 0.0])
    with pytest.raises(E, match="invalid omega: must be a 1-D array"):
        tlp_surge.rao(PLANAR, omega=np.ones((2, 2)))
    with pytest.raises(E, match="invalid points = 1"):
        tlp_surge.rao(PLANAR, points=1)
    with pytest.raises(E, match="points"):
        tlp_surge.rao(PLANAR, points=-1)
    with pytest.raises(E, match="omega cannot be given with omega_from"):
        tlp_surge.rao(PLANAR, omega=[0.5], omega_from=0.1)
    with pytest.raises(E, match="linear_damping cannot be given with hs"):
        tlp_surge.rao(PLANAR, linear_damping=0.1, hs=2)
    with pytest.raises(E, match="model"):
        tlp_surge.sea(PLANAR, model="heave", duration=60, dt=0.5)
    with pytest.raises(E, match="not a planar case"):
        tlp_surge.sea(SURGE, model="planar", duration=60, dt=0.5)
    with pytest.raises(FileNotFoundError):
        tlp_surge.modes(REPO / "cases" / "no-such-case.toml")


def test_fatigue_planar_equals_cli(cli: Cli) -> None:
    want = cli.json(
        "fatigue", "--case", str(PLANAR), "--model", "planar", "--seeds", "2", "--duration",
        "600", "--threads", "1",
    )
    got = tlp_surge.fatigue(PLANAR, model="planar", seeds=2, duration=600.0, threads=2)
    assert got.model == "planar" and got.worst_tendon == want["worst_tendon"]
    assert got.annual_damage == want["annual_damage"]
    assert got.steel_area_m2 == want["steel_area_m2"]
    assert got.fingerprint == want["fingerprint"]
    assert list(got.tendons) == want["tendons"]
    assert list(got.warnings) == want["warnings"]
    worst = max(want["tendons"], key=lambda t: t["annual_damage"])
    assert worst["name"] == got.worst_tendon
    with pytest.raises(tlp_surge.InvalidParameterError, match="not a planar case"):
        tlp_surge.fatigue(SURGE, model="planar", seeds=1, duration=600.0)
    with pytest.raises(tlp_surge.InvalidParameterError, match="model"):
        tlp_surge.fatigue(PLANAR, model="heave", seeds=1, duration=600.0)
    surge = tlp_surge.fatigue(PLANAR, seeds=1, duration=600.0)
    assert surge.model is None and surge.tendons is None
