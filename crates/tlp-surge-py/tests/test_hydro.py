"""`tlp_surge.Hydro.from_wamit`: the shipped Capytaine files of the MIT/NREL hull, read as the
CLI reads them (the added mass per frequency of `rao --json` on the potential-flow case)."""

from __future__ import annotations

import numpy as np
import pytest

import tlp_surge

from conftest import REPO, Cli

ROOT = REPO / "cases" / "wamit" / "mit-nrel-5mw-tlp"
CASE = REPO / "cases" / "mit-nrel-5mw-tlp-planar-potential.toml"


def test_from_wamit_reads_the_coefficients(cli: Cli) -> None:
    h = tlp_surge.Hydro.from_wamit(ROOT, 1.0)
    n = len(h.omega)
    assert n == 60
    assert np.all(np.diff(h.omega) > 0)
    assert h.added_mass.shape == (n, 3, 3)
    assert h.radiation_damping.shape == (n, 3, 3)
    assert h.added_mass_infinite.shape == (3, 3)
    assert h.added_mass_zero is None
    assert h.excitation.shape == (len(h.excitation_omega), 3)
    assert h.excitation.dtype == np.complex128
    assert h.hydrostatic_stiffness.shape == (3, 3)
    strip = 1025.0 * np.pi * 81.0 * 47.89
    assert 0.9 < h.added_mass[0, 0, 0] / strip < 0.95
    # the CLI's added mass at the file's frequencies: A(omega) of the column (the case's only
    # member), bit for bit
    omegas = ",".join(repr(float(w)) for w in h.omega[:3])
    d = cli.json("rao", "--case", str(CASE), "--omega", omegas, "--linear-damping", "0.02")
    assert np.array_equal(np.array(d["added_mass"]), h.added_mass[:3])
    assert "Hydro(" in repr(h)


def test_from_wamit_errors_name_the_file(tmp_path) -> None:
    with pytest.raises(tlp_surge.InvalidParameterError, match="nothing.1"):
        tlp_surge.Hydro.from_wamit(tmp_path / "nothing", 1.0)
    with pytest.raises(tlp_surge.InvalidParameterError, match="ulen_m = 0"):
        tlp_surge.Hydro.from_wamit(ROOT, 0.0)


def test_potential_flow_case_documents_equal_cli(cli: Cli) -> None:
    assert tlp_surge.modes(CASE).to_json() == cli.json("modes", "--case", str(CASE))
    got = tlp_surge.rao(CASE, omega=np.array([0.5, 1.0]), linear_damping=0.05)
    want = cli.json("rao", "--case", str(CASE), "--omega", "0.5,1.0", "--linear-damping", "0.05")
    assert got.to_json() == want
    assert got.hydro == "potential-flow"
    assert np.asarray(got.added_mass).shape == (2, 3, 3)
    flags = ("--hs", "1", "--duration", "600", "--dt", "0.5", "--transient", "600", "--phase-seed", "3")
    want = cli.json("sea", "--case", str(CASE), "--model", "planar", *flags)
    got = tlp_surge.sea(
        CASE, hs=1, duration=600, dt=0.5, transient=600, seed=3, model="planar"
    )
    assert got.response == want["response"]
    assert got.response is not None and got.response["hydro"] == "potential-flow"
