"""The package's namespace is its documented API; one vocabulary and one set of defaults with
the CLI (case=, the response and frequency defaults); the Dask extra is declared."""

from __future__ import annotations

import re
import sys
import warnings
from pathlib import Path

import pytest

import tlp_surge

from conftest import REPO, Cli

CASE = str(REPO / "cases" / "mit-nrel-5mw-tlp.toml")


def test_dir_is_the_documented_api() -> None:
    public = {n for n in dir(tlp_surge) if not (n.startswith("__") and n.endswith("__"))}
    assert public == set(tlp_surge.__all__) - {"__version__"}
    # Nothing public beyond __all__ in the module either (private imports: _np, _os, ...).
    names = {n for n in vars(tlp_surge) if not n.startswith("_")}
    assert names <= set(tlp_surge.__all__), names - set(tlp_surge.__all__)
    for gone in ("Any", "Dict", "np", "os", "dataclass", "field", "Optional"):
        assert not hasattr(tlp_surge, gone), gone
    assert all(hasattr(tlp_surge, n) for n in tlp_surge.__all__)


def test_case_everywhere_platform_deprecated() -> None:
    for fn in (tlp_surge.free, tlp_surge.forced, tlp_surge.response):
        with pytest.warns(DeprecationWarning, match=r"`platform=` is deprecated: use `case=`"):
            with pytest.raises(tlp_surge.InvalidParameterError, match="cannot be given together with `case`"):
                fn(platform=CASE, wn=1.0)
    with pytest.raises(tlp_surge.InvalidParameterError, match="not both"):
        tlp_surge.free(case=CASE, platform=CASE)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        a = tlp_surge.free(case=CASE, duration=20.0, methods=["rk4"])
    with pytest.warns(DeprecationWarning):
        b = tlp_surge.free(platform=CASE, duration=20.0, methods=["rk4"])
    assert (a.methods["rk4"].x == b.methods["rk4"].x).all()


def test_frequency_defaults_equal_the_cli(cli: Cli) -> None:
    doc = cli.json("frequency")
    f = tlp_surge.frequency()
    assert (f.wn, f.eps, f.amplitude) == (doc["wn"], doc["eps"], doc["amplitude"]) == (1.0, 0.5, 1.0)
    assert (f.exact, f.hpm) == (doc["frequencies"]["exact"], doc["frequencies"]["hpm"])


def test_response_defaults_equal_the_cli(cli: Cli) -> None:
    # The CLI's defaults (the library's tlp_surge::defaults): zeta 0, harmonics auto, tol
    # 1e-10. Undamped, the curve goes to infinity along the backbone: both stall at the same W.
    code, message = cli.error("response", "--omega-from", "0.5", "--omega-to", "3.5")
    with pytest.raises(tlp_surge.TlpSurgeError) as e:
        tlp_surge.response(omega_from=0.5, omega_to=3.5)
    assert code == 1 and message == "frequency response: " + str(e.value)
    assert "continuation stalled" in message
    # Damped (NLvib's Duffing): the same H chosen by the same convergence table.
    flags = ["--wn", "1", "--eps", "0.1", "--zeta", "0.025", "--force", "0.18"]
    doc = cli.json("response", *flags, "--omega-from", "0.5", "--omega-to", "1.6")
    r = tlp_surge.response(wn=1, eps=0.1, zeta=0.025, force=0.18, omega_from=0.5, omega_to=1.6)
    assert r.harmonics == doc["harmonics"] == 13 and r.tol == doc["tol"] == 1e-10
    assert [(c.harmonics, c.change) for c in r.convergence] == [
        (row["harmonics"], row["change"]) for row in doc["convergence"]
    ]
    assert list(r.amp1) == [p["amp1"] for p in doc["curve"]]


def _pyproject() -> dict:
    if sys.version_info < (3, 11):
        pytest.skip("tomllib needs Python 3.11")
    import tomllib

    return tomllib.loads((REPO / "crates" / "tlp-surge-py" / "pyproject.toml").read_text())


def test_dask_extra_is_declared_and_named() -> None:
    extras = _pyproject()["project"]["optional-dependencies"]
    assert extras["dask"] == ["dask[distributed]>=2023.1"]
    for path in ("examples/dask_fatigue.py", "examples/dask_scatter.py", "crates/tlp-surge-py/README.md"):
        assert re.search(r"crates/tlp-surge-py\[dask\]", (REPO / path).read_text()), path
