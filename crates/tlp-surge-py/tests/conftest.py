"""Shared fixtures: the repository, the `tlp-surge` CLI (the oracle every binding is checked
against), and the canonical case file."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from typing import Any, Tuple

import pytest

REPO = Path(__file__).resolve().parents[3]
CASE = REPO / "cases" / "mit-nrel-5mw-tlp.toml"


def _cli_binary() -> Path:
    given = os.environ.get("TLP_SURGE_BIN")
    if given:
        return Path(given)
    path = REPO / "target" / "release" / "tlp-surge"
    if not path.exists():
        subprocess.run(
            ["cargo", "build", "--release", "-p", "tlp-surge-cli"], cwd=REPO, check=True
        )
    return path


class Cli:
    """Runs the CLI; `json(...)` parses its --json document, `error(...)` returns
    (exit status, message after 'error: ')."""

    def __init__(self, binary: Path) -> None:
        self.binary = binary

    def run(self, *args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [str(self.binary), *args], capture_output=True, text=True, cwd=REPO
        )

    def json(self, *args: str) -> Any:
        p = self.run(*args, "--json")
        assert p.returncode == 0, p.stderr
        return json.loads(p.stdout)

    def error(self, *args: str) -> Tuple[int, str]:
        p = self.run(*args)
        assert p.returncode != 0, p.stdout
        # The message may span lines (a TOML parser's caret diagram).
        assert p.stderr.startswith("error: "), p.stderr
        return p.returncode, p.stderr[len("error: ") :].rstrip("\n")


@pytest.fixture(scope="session")
def cli() -> Cli:
    return Cli(_cli_binary())


@pytest.fixture(scope="session")
def case_path() -> Path:
    return CASE
