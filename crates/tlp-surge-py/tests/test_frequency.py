"""frequency() and table1() against the CLI's --json output (bit for bit) and against
closed forms computed here independently (AGM for the complete elliptic integral)."""

from __future__ import annotations

import math

import pytest

import tlp_surge


def exact_frequency(wn: float, eps: float, a: float) -> float:
    """Hardening Duffing, x = A cn(w t | m): w^2 = wn^2 + eps A^2, m = eps A^2 / (2 w^2),
    period 4 K(m) / w with K(m) = pi / (2 AGM(1, sqrt(1 - m)))."""
    w = math.sqrt(wn * wn + eps * a * a)
    m = eps * a * a / (2 * w * w)
    x, y = 1.0, math.sqrt(1 - m)
    for _ in range(40):
        x, y = (x + y) / 2, math.sqrt(x * y)
    k = math.pi / (2 * x)
    return 2 * math.pi / (4 * k / w)


CASES = [(1.0, 0.5, 1.0), (1.0, 0.01, 1.0), (2.0, 3.0, 0.7), (0.3, 0.1, 2.5), (1.0, -0.2, 1.0)]


@pytest.mark.parametrize("wn,eps,a", CASES)
def test_frequency_equals_cli(cli, wn: float, eps: float, a: float) -> None:
    doc = cli.json("frequency", "--wn", str(wn), "--eps", str(eps), "--initial-amplitude", str(a))
    f = tlp_surge.frequency(wn=wn, eps=eps, amplitude=a)
    assert isinstance(f, tlp_surge.Frequencies)
    for key in ("exact", "hpm", "he", "lindstedt"):
        assert getattr(f, key) == doc["frequencies"][key], key
    for key in ("hpm", "he", "lindstedt"):
        assert getattr(f, key + "_error") == doc["relative_errors"][key], key
    assert f.nonlinearity == doc["nonlinearity"]
    assert (f.wn, f.eps, f.amplitude) == (wn, eps, a)


@pytest.mark.parametrize("wn,eps,a", [c for c in CASES if c[1] > 0])
def test_frequency_closed_forms(wn: float, eps: float, a: float) -> None:
    f = tlp_surge.frequency(wn=wn, eps=eps, amplitude=a)
    assert f.exact == pytest.approx(exact_frequency(wn, eps, a), rel=1e-13)
    assert f.he == pytest.approx(math.sqrt(wn * wn + 0.75 * eps * a * a), rel=1e-15)
    assert f.lindstedt == pytest.approx(wn + 3 * eps * a * a / (8 * wn), rel=1e-15)


def test_frequency_paper_case_prints_all_four() -> None:
    text = str(tlp_surge.frequency(wn=1, eps=0.5, amplitude=1))
    for key in ("exact=1.1707", "hpm=1.1743", "he=1.1726", "lindstedt=1.1875"):
        assert key in text


def test_table1_equals_cli(cli) -> None:
    doc = cli.json("table1")
    rows = tlp_surge.table1()
    assert len(rows) == len(doc["rows"]) > 0
    for row, ref in zip(rows, doc["rows"]):
        assert isinstance(row, tlp_surge.Table1Row)
        for key, value in ref.items():
            assert getattr(row, key) == value, key


def test_table1_matches_printed_values() -> None:
    # Published data: the paper prints alpha to 4 decimals.
    for row in tlp_surge.table1():
        assert abs(row.alpha - row.printed) <= 0.5e-4 + 1e-12, row
