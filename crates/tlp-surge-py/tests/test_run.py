"""free() and forced() against the CLI's --json output, bit for bit: samples of every method's
series, spectral peaks, integrator statistics, notes, HPM details; plus dtype, shape, pickling."""

from __future__ import annotations

import pathlib
import pickle
from typing import Any, Dict, List, Sequence

import numpy as np
import pytest

import tlp_surge

AT = [0.0, 0.01, 1.5, 17.37, 50.0, 99.99, 100.0]


def at_flag(at: Sequence[float]) -> List[str]:
    return ["--at", ",".join(repr(t) for t in at)]


def check_against_cli(run: tlp_surge.Run, doc: Dict[str, Any], at: Sequence[float]) -> None:
    assert sorted(run.methods) == sorted(doc["methods"])  # the CLI sorts its JSON keys
    for key, value in doc["case"].items():
        assert getattr(run, key) == value, key
    for key, value in doc["settings"].items():
        assert getattr(run.settings, key) == value, key
    assert run.kind == doc["kind"]
    for name, ref in doc["methods"].items():
        m = run.methods[name]
        assert m.name == name
        # Samples at the requested times: the grid point nearest t.
        assert len(ref["samples"]) == len(at)
        for t, s in zip(at, ref["samples"]):
            k = int(round(t / run.settings.output_dt))
            assert (m.time[k], m.x[k], m.v[k], m.a[k]) == (s["t"], s["x"], s["v"], s["a"]), (
                name,
                t,
            )
        for q in ("displacement", "velocity", "acceleration"):
            got = [(p.frequency, p.amplitude) for p in getattr(m.peaks, q)]
            assert got == [(p["frequency"], p["amplitude"]) for p in ref["peaks"][q]], (name, q)
        if ref.get("stats") is None:
            assert m.stats is None
        else:
            assert m.stats is not None
            assert vars(m.stats) == ref["stats"]
        assert list(m.notes) == ref["notes"]
    if "hpm" in doc:
        assert run.hpm is not None
        assert run.hpm.alpha == doc["hpm"]["alpha"]
        assert list(run.hpm.roots) == doc["hpm"].get("roots", [])
        assert [(c.frequency, c.amplitude) for c in run.hpm.coefficients] == [
            (c["frequency"], c["amplitude"]) for c in doc["hpm"]["coefficients"]
        ]
    else:
        assert run.hpm is None


def test_free_paper_case_equals_cli(cli) -> None:
    doc = cli.json("free", "--duration", "100", *at_flag(AT))
    run = tlp_surge.free(duration=100.0)
    assert list(run.methods) == list(tlp_surge.METHODS)
    check_against_cli(run, doc, AT)


def test_free_options_equal_cli(cli) -> None:
    args = ["--wn", "0.8", "--eps", "1.5", "--initial-amplitude", "0.6", "--zeta", "0.02"]
    args += ["--method", "linear,heun,dop853", "--dt", "0.005", "--rtol", "1e-9"]
    args += ["--duration", "100", "--output-dt", "0.01", "--spectrum", "paper", "--peaks", "2"]
    doc = cli.json("free", *args, *at_flag(AT))
    run = tlp_surge.free(
        wn=0.8,
        eps=1.5,
        amplitude=0.6,
        zeta=0.02,
        methods="linear,heun,dop853",
        dt=0.005,
        rtol=1e-9,
        duration=100.0,
        output_dt=0.01,
        spectrum="paper",
        peaks=2,
    )
    check_against_cli(run, doc, AT)


def test_free_ignore_damping_note_equals_cli(cli) -> None:
    args = ["--zeta", "0.05", "--method", "exact,hpm,rk4", "--ignore-damping"]
    doc = cli.json("free", *args, "--duration", "100", *at_flag(AT))
    run = tlp_surge.free(
        zeta=0.05, methods=["exact", "hpm", "rk4"], ignore_damping=True, duration=100.0
    )
    check_against_cli(run, doc, AT)
    assert run.methods["exact"].notes


def test_forced_equals_cli(cli) -> None:
    doc = cli.json("forced", "--duration", "100", *at_flag(AT))
    run = tlp_surge.forced(duration=100.0)
    check_against_cli(run, doc, AT)
    assert run.hpm is not None and run.hpm.roots


def test_forced_damped_from_a_state_equals_cli(cli) -> None:
    args = ["--force", "0.3", "--omega", "1.3", "--zeta", "0.03", "--x0", "0.2", "--v0", "-0.1"]
    doc = cli.json("forced", *args, "--duration", "100", *at_flag(AT))
    run = tlp_surge.forced(force=0.3, omega=1.3, zeta=0.03, x0=0.2, v0=-0.1, duration=100.0)
    check_against_cli(run, doc, AT)
    assert "hpm" not in run.methods


def test_forced_root_search_equals_cli(cli) -> None:
    args = ["--method", "hpm", "--alpha-min", "0.5", "--alpha-max", "3"]
    doc = cli.json("forced", *args, "--duration", "100", *at_flag(AT))
    run = tlp_surge.forced(methods=["hpm"], alpha_min=0.5, alpha_max=3.0, duration=100.0)
    check_against_cli(run, doc, AT)


@pytest.mark.parametrize("tendon", ["paper", "geometric", "setdown"])
def test_free_platform_equals_cli(cli, case_path, tendon: str) -> None:
    at = [0.0, 10.0, 123.5, 300.0]
    args = ["--case", str(case_path), "--tendon", tendon, "--duration", "300"]
    doc = cli.json("free", *args, *at_flag(at))
    run = tlp_surge.free(case=str(case_path), tendon=tendon, duration=300.0)
    check_against_cli(run, doc, at)
    assert run.platform is not None
    for key, value in doc["platform"].items():
        if hasattr(run.platform, key):
            assert getattr(run.platform, key) == value, key


def test_forced_platform_equals_cli(cli, case_path) -> None:
    at = [0.0, 10.0, 300.0]
    args = ["--case", str(case_path), "--tendon", "setdown", "--duration", "300"]
    doc = cli.json("forced", *args, *at_flag(at))
    platform = tlp_surge.Platform.from_toml(case_path)
    run = tlp_surge.forced(case=platform, tendon="setdown", duration=300.0)
    check_against_cli(run, doc, at)


def test_arrays_dtype_shape_and_grid() -> None:
    run = tlp_surge.free(duration=50.0, output_dt=0.02, methods=["exact", "rk4"])
    n = 2501
    for m in run.methods.values():
        for arr in (m.time, m.x, m.v, m.a):
            assert isinstance(arr, np.ndarray)
            assert arr.dtype == np.float64 and arr.shape == (n,) and arr.ndim == 1
            assert not arr.flags.writeable
        np.testing.assert_array_equal(m.time, np.arange(n) * 0.02)
    exact = run.methods["exact"]
    assert (exact.x[0], exact.v[0]) == (1.0, 0.0)


def test_rk4_against_exact_series() -> None:
    # Independent oracle: the exact elliptic solution; RK4's global error is O(dt^4).
    errs = []
    for dt in (0.04, 0.02, 0.01):
        run = tlp_surge.free(duration=50.0, output_dt=0.04, dt=dt, methods=["exact", "rk4"])
        errs.append(np.max(np.abs(run.methods["rk4"].x - run.methods["exact"].x)))
    slopes = np.diff(np.log(errs)) / np.diff(np.log([0.04, 0.02, 0.01]))
    assert np.all((slopes > 3.7) & (slopes < 4.3)), (errs, slopes)


def test_results_pickle() -> None:
    run = tlp_surge.free(duration=20.0, methods=["hpm", "dop853"])
    back = pickle.loads(pickle.dumps(run))
    assert isinstance(back, tlp_surge.Run)
    assert back.settings == run.settings and back.hpm == run.hpm
    for name, m in run.methods.items():
        b = back.methods[name]
        for q in ("time", "x", "v", "a"):
            np.testing.assert_array_equal(getattr(b, q), getattr(m, q))
        assert (b.peaks, b.stats, b.notes) == (m.peaks, m.stats, m.notes)
    for obj in (tlp_surge.frequency(wn=1, eps=0.5, amplitude=1), tlp_surge.table1()):
        assert pickle.loads(pickle.dumps(obj)) == obj


def test_default_tendon_model_is_the_one_rule() -> None:
    # Issue 19.8: setdown when the case gives waterplane_area_m2, else geometric, as the CLI.
    cases = pathlib.Path(__file__).resolve().parents[3] / "cases"
    mit = tlp_surge.free(case=str(cases / "mit-nrel-5mw-tlp.toml"), duration=20.0)
    assert mit.platform is not None and mit.platform.tendon_model == "setdown"
    paper = tlp_surge.free(case=str(cases / "paper.toml"), duration=20.0)
    assert paper.platform is not None and paper.platform.tendon_model == "geometric"
