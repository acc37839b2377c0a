"""loads() and sea() against the CLI's `loads --json` / `sea --json` documents and the series
the CLI writes to records.csv (shortest round-trip decimals, so equality is exact)."""

from __future__ import annotations

import csv
import pickle
from pathlib import Path
from typing import Any, Dict

import numpy as np
import pytest

import tlp_surge

from conftest import REPO, Cli

SHORT = ("--duration", "300", "--dt", "0.5", "--phase-seed", "7")


def _without_case(doc: Dict[str, Any]) -> Dict[str, Any]:
    return {k: v for k, v in doc.items() if k != "case"}


def test_loads_equals_cli(cli: Cli, case_path: Path) -> None:
    want = cli.json("loads", "--case", str(case_path), "--omega", "0.6", "--wave-amplitude", "2")
    got = tlp_surge.loads(case_path, omega=0.6, amplitude=2.0)
    assert got.case == str(case_path)
    got_doc = {k: getattr(got, k) for k in want if k != "case"}
    got_doc["columns"] = list(got_doc["columns"])
    got_doc["warnings"] = list(got_doc["warnings"])
    assert got_doc == _without_case(want)
    # Same object from a Platform; picklable.
    again = tlp_surge.loads(tlp_surge.Platform.from_toml(case_path), omega=0.6, amplitude=2.0)
    assert again.total == got.total
    assert pickle.loads(pickle.dumps(got)).columns == got.columns


def _records(path: Path) -> Dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    cols = np.array([[float(x) for x in r] for r in rows[1:]]).T
    return dict(zip(rows[0], cols))


def test_sea_equals_cli(cli: Cli, case_path: Path, tmp_path: Path) -> None:
    out = tmp_path / "sea"
    want = cli.json("sea", "--case", str(case_path), *SHORT, "--out", str(out))
    got = tlp_surge.sea(case_path, duration=300, dt=0.5, seed=7)
    assert got.tendon == want["tendon"]
    assert got.spectrum == want["spectrum"]
    rec = dict(want["record"])
    assert rec.pop("samples") == []
    assert got.record == rec
    assert got.loads == want["loads"]
    assert got.hydro == want["hydro"]
    assert got.response == want["response"]
    assert list(got.warnings) == want["warnings"]
    series = _records(out / "records.csv")
    n = series["t_s"].shape[0]
    pairs = {
        "t": "t_s",
        "eta": "eta_m",
        "fixed_hull_force": "fixed_hull_force_n",
        "surge": "surge_m",
        "velocity": "velocity_m_s",
        "setdown": "setdown_m",
        "tension": "tension_per_tendon_n",
        "force": "force_n",
    }
    for attr, col in pairs.items():
        arr = getattr(got, attr)
        assert arr.dtype == np.float64 and arr.shape == (n,) and not arr.flags.writeable
        np.testing.assert_array_equal(arr, series[col], err_msg=attr)
    back = pickle.loads(pickle.dumps(got))
    np.testing.assert_array_equal(back.surge, got.surge)


def test_sea_overrides_and_no_response(cli: Cli, case_path: Path) -> None:
    args = ("--hs", "4", "--tp", "9", "--spectrum", "jonswap", "--gamma", "2.5")
    want = cli.json("sea", "--case", str(case_path), *SHORT, *args, "--no-response")
    got = tlp_surge.sea(
        case_path, duration=300, dt=0.5, seed=7, hs=4, tp=9, spectrum="jonswap", gamma=2.5,
        response=False,
    )
    assert got.spectrum == want["spectrum"]
    assert got.loads == want["loads"]
    assert got.response is None and "response" not in want
    assert got.surge is None and got.tension is None
    assert got.eta.shape == got.t.shape


def test_given_phases(case_path: Path) -> None:
    # Given phases (an array, copied before the GIL is released) replace the seed.
    base = tlp_surge.sea(case_path, duration=300, dt=0.5, seed=7, response=False)
    k = base.record["components"]
    z = tlp_surge.sea(case_path, duration=300, dt=0.5, phases=np.zeros(k), response=False)
    assert z.record["seed"] is None
    # Deterministic amplitudes A_k = sqrt(2 S dω): sum A_k^2 / 2 = discrete m0 whatever the
    # phases (Parseval over the periodic record), and zero phases make eta(0) = sum A_k, the
    # record's maximum.
    assert np.mean(z.eta**2) == pytest.approx(z.record["discrete_m0"], rel=1e-12)
    assert z.eta[0] == z.eta.max() and z.eta[0] > 3 * np.sqrt(z.record["discrete_m0"])
    assert not np.array_equal(z.eta, base.eta)
    with pytest.raises(tlp_surge.InvalidParameterError):
        tlp_surge.sea(case_path, duration=300, dt=0.5, phases=np.zeros(k + 1), response=False)


def test_errors_carry_the_cli_message(cli: Cli, case_path: Path) -> None:
    status, msg = cli.error("sea", "--case", str(case_path), "--hs", "-1")
    assert status == 2
    with pytest.raises(tlp_surge.InvalidParameterError) as e:
        tlp_surge.sea(case_path, hs=-1)
    assert str(e.value) == "invalid hs = -1: must be a finite number > 0 m"
    assert msg.startswith("invalid --hs = -1: must be a finite number > 0 m")
    status, msg = cli.error("loads", "--case", str(case_path), "--omega", "-1", "--wave-amplitude", "2")
    assert status == 2
    with pytest.raises(tlp_surge.InvalidParameterError) as e:
        tlp_surge.loads(case_path, omega=-1, amplitude=2)
    assert str(e.value).startswith("invalid omega = -1")
    assert msg.startswith("invalid --omega = -1: must be a finite number > 0 rad/s")
    paper = REPO / "cases" / "paper.toml"
    status, msg = cli.error("sea", "--case", str(paper))
    with pytest.raises(tlp_surge.InvalidParameterError) as e:
        tlp_surge.sea(paper)
    assert "missing [hydro]" in str(e.value) and "missing [hydro]" in msg
    with pytest.raises(tlp_surge.InvalidParameterError, match="tendon"):
        tlp_surge.sea(case_path, tendon="rope", duration=300, dt=0.5)
