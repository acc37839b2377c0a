"""rainflow, sn_curve, damage and spectral_damage against the CLI's rainflow/sn/damage --json
(bit for bit), ASTM E1049-85's worked example, the S-N closed form and Miner's sum done here."""

from __future__ import annotations

import math
import pickle
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import tlp_surge

CURVE = "DNV-RP-C203:2016:D:seawater-cp"
ASTM = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0]


def write_series(path: Path, x: Any) -> Path:
    path.write_text("stress\n" + "\n".join(repr(float(v)) for v in x) + "\n")
    return path


def test_astm_worked_example() -> None:
    # ASTM E1049-85 Fig. 6 / Table 4 (rainflow counting of the 9-point history).
    c = tlp_surge.rainflow(ASTM)
    assert sorted(zip(c.range, c.count)) == sorted(
        [(3, 0.5), (4, 0.5), (4, 1.0), (8, 0.5), (9, 0.5), (8, 0.5), (6, 0.5)]
    )
    assert (c.full_cycles, c.half_cycles, c.total_cycles, c.max_range) == (1, 6, 4.0, 9.0)
    for arr in (c.range, c.mean, c.count):
        assert arr.dtype == np.float64 and arr.shape == (7,) and not arr.flags.writeable


@pytest.mark.parametrize("residue", ["half", "repeat"])
def test_rainflow_equals_cli(cli, tmp_path: Path, residue: str) -> None:
    rng = np.random.default_rng(7)
    x = np.cumsum(rng.normal(size=2000)) * 10.0
    path = write_series(tmp_path / "s.csv", x)
    doc = cli.json("rainflow", str(path), "--cycles", "--residue", residue, "--sn", CURVE)
    c = tlp_surge.rainflow(x, residue=residue)
    got = [(r, m, n) for r, m, n in zip(c.range, c.mean, c.count)]
    assert got == [(d["range"], d["mean"], d["count"]) for d in doc["cycles"]]
    for key in ("total_cycles", "full_cycles", "half_cycles", "max_range", "range_count_sum"):
        assert getattr(c, key) == doc[key], key
    assert c.samples == doc["samples"]
    assert tlp_surge.damage(c, CURVE) == doc["damage"]


def test_sn_equals_cli_and_closed_form(cli) -> None:
    stress = [10.0, 50.0, 83.0, 84.0, 100.0, 250.0]
    flag = ",".join(map(repr, stress))
    for thickness in (None, 40.0):
        args = ["sn", "--sn", CURVE, "--stress", flag]
        if thickness is not None:
            args += ["--thickness-mm", repr(thickness)]
        doc = cli.json(*args)
        k = tlp_surge.sn_curve(CURVE, thickness_mm=thickness)
        np.testing.assert_array_equal(k.cycles(stress), doc["cycles"])
        assert [k.cycles(s) for s in stress] == doc["cycles"]
        for key in ("m1", "log_a1", "m2", "log_a2", "log_a2_printed", "n_switch", "knee_mpa"):
            assert getattr(k, key) == doc[key], key
        assert k.thickness_factor == doc["thickness_factor"]
        assert k.name == doc["curve"]
    # DNV-RP-C203 Table 2-2, curve D in seawater with CP: log a1 = 11.764, m1 = 3 above the
    # knee at N = 1e6; N = a1 S^-m1 there.
    k = tlp_surge.sn_curve(CURVE)
    assert (k.m1, k.log_a1, k.m2, k.n_switch) == (3.0, 11.764, 5.0, 1e6)
    assert k.cycles(100.0) == pytest.approx(10**11.764 * 100.0**-3, rel=1e-12)
    assert k.cycles(20.0) == pytest.approx(10 ** k.log_a2 * 20.0**-5, rel=1e-12)


def test_miner_sum_done_here() -> None:
    k = tlp_surge.sn_curve(CURVE)
    ranges = np.array([20.0, 60.0, 90.0, 150.0])
    counts = np.array([1e5, 1e4, 0.5, 3.0])
    want = sum(n / k.cycles(float(s)) for s, n in zip(ranges, counts))
    assert tlp_surge.damage(ranges, k, counts=counts) == pytest.approx(want, rel=1e-13)
    assert tlp_surge.damage([100.0], k) == pytest.approx(1 / k.cycles(100.0), rel=1e-15)


def test_spectral_damage_equals_cli(cli, tmp_path: Path) -> None:
    w = np.linspace(0.05, 3.0, 400)
    s = 200.0 * np.exp(-((w - 0.6) ** 2) / 0.01) + 80.0 * np.exp(-((w - 1.8) ** 2) / 0.02)
    path = tmp_path / "psd.csv"
    path.write_text("omega,S\n" + "".join(f"{float(a)!r},{float(b)!r}\n" for a, b in zip(w, s)))
    doc = cli.json("damage", "--psd", str(path), "--sn", CURVE, "--duration", "10800")
    d = tlp_surge.spectral_damage(w, s, CURVE, duration=10800.0)
    for key, value in doc["moments"].items():
        assert getattr(d, key) == value, key
    for key in ("nu0_hz", "nu_p_hz", "irregularity", "jiao_moan_split_rad_s"):
        assert getattr(d, key) == doc[key], key
    for key, value in doc["damage"].items():
        assert getattr(d, key) == value, key
    # Invariant: m0 is the trapezoidal integral of S.
    trapezoid = float(np.sum((s[1:] + s[:-1]) * np.diff(w)) / 2)
    assert d.m0 == pytest.approx(trapezoid, rel=1e-12)


def test_fatigue_errors_equal_cli(cli, tmp_path: Path) -> None:
    code, message = cli.error("sn", "--sn", "nope", "--stress", "10")
    with pytest.raises(tlp_surge.InvalidParameterError) as e:
        tlp_surge.sn_curve("nope")
    # The same library message; Python names the keyword (name), the CLI the flag (--sn).
    assert str(e.value).startswith('invalid name = "nope": ')
    assert code == 2 and message == "invalid --sn: " + str(e.value).split(": ", 1)[1]
    path = write_series(tmp_path / "bad.csv", [1.0, float("nan"), 2.0])
    code, message = cli.error("rainflow", str(path))
    with pytest.raises(tlp_surge.InvalidParameterError):
        tlp_surge.rainflow([1.0, float("nan"), 2.0])
    assert code == 2
    with pytest.raises(tlp_surge.InvalidParameterError, match="empty"):
        tlp_surge.rainflow([])
    with pytest.raises(tlp_surge.InvalidParameterError, match="invalid residue = 'full': must be one of 'half', 'repeat'"):
        tlp_surge.rainflow(ASTM, residue="full")
    with pytest.raises(tlp_surge.InvalidParameterError, match="invalid stress = -1: must be a finite stress range > 0 MPa"):
        tlp_surge.sn_curve(CURVE).cycles(-1.0)
    with pytest.raises(tlp_surge.InvalidParameterError, match="invalid counts: 1 counts for 2"):
        tlp_surge.damage([1.0, 2.0], CURVE, counts=[1.0])
    with pytest.raises(tlp_surge.InvalidParameterError, match="invalid duration = 0"):
        tlp_surge.spectral_damage([0.1, 1.0], [1.0, 1.0], CURVE, duration=0.0)
    with pytest.raises(tlp_surge.InvalidParameterError, match="stress PSD"):
        tlp_surge.spectral_damage([1.0, 0.1], [1.0, 1.0], CURVE, duration=1.0)


def test_fatigue_results_pickle() -> None:
    k = tlp_surge.sn_curve(CURVE, thickness_mm=40.0)
    back = pickle.loads(pickle.dumps(k))
    assert (back.name, back.thickness_factor, back.cycles(50.0)) == (
        k.name,
        k.thickness_factor,
        k.cycles(50.0),
    )
    c = tlp_surge.rainflow(ASTM)
    b = pickle.loads(pickle.dumps(c))
    np.testing.assert_array_equal(b.range, c.range)
    assert b.total_cycles == c.total_cycles and not math.isnan(b.max_range)
