"""The type stubs match the built module (mypy's stubtest), the package is clean under
mypy --strict, the example type-checks, and py.typed ships with the package."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import tlp_surge

pytest.importorskip("mypy")
REPO = Path(__file__).resolve().parents[3]
PACKAGE = Path(tlp_surge.__file__).parent


def mypy(*args: str) -> None:
    p = subprocess.run([sys.executable, "-m", *args], capture_output=True, text=True, cwd=REPO)
    assert p.returncode == 0, p.stdout + p.stderr


def test_stubtest() -> None:
    mypy("mypy.stubtest", "tlp_surge")


def test_mypy_strict_on_the_package() -> None:
    mypy("mypy", "--strict", "-p", "tlp_surge")


def test_mypy_on_the_example() -> None:
    mypy("mypy", str(REPO / "examples" / "dask_scatter.py"))


def test_mypy_on_the_fatigue_example() -> None:
    mypy("mypy", str(REPO / "examples" / "dask_fatigue.py"))


def test_py_typed_and_stub_installed() -> None:
    assert (PACKAGE / "py.typed").exists()
    assert (PACKAGE / "_native.pyi").exists()
