"""examples/dask_scatter.py on a LocalCluster with 2 worker processes: the distributed result
equals the serial run bit for bit, and its numbers agree with the exact frequency."""

from __future__ import annotations

import importlib
import os
import sys
from pathlib import Path
from types import ModuleType
from typing import Iterator

import pytest

distributed = pytest.importorskip("distributed")

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


@pytest.fixture(scope="module")
def example() -> Iterator[ModuleType]:
    # Imported (not run as __main__), the example's functions pickle by reference: the worker
    # processes import it from the same path.
    saved = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(EXAMPLES), saved]))
    sys.path.insert(0, str(EXAMPLES))
    try:
        yield importlib.import_module("dask_scatter")
    finally:
        sys.path.remove(str(EXAMPLES))
        if saved is None:
            del os.environ["PYTHONPATH"]
        else:
            os.environ["PYTHONPATH"] = saved


def test_local_cluster_equals_serial(example: ModuleType) -> None:
    sweep = example.QUICK
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        result = example.study(client, sweep)
    reference = example.serial(sweep)
    assert result == reference  # frozen dataclasses of floats: exact equality
    assert len(result.rows) == len(sweep.eps) * len(sweep.amplitudes)
    # The numbers themselves: DOP853's spectral peak is the exact frequency to 1e-7 (the
    # accurate procedure's least-squares fit on a 200 s record); eq (17) is worse, more so
    # for larger eps A^2 (Table 1's trend).
    assert result.worst_dop853 < 1e-7
    assert 1e-2 < result.worst_hpm < 5e-2
    assert result.worst_hpm_case == (max(sweep.eps), max(sweep.amplitudes))


def test_main_reports_bit_equality(example: ModuleType, capsys: pytest.CaptureFixture[str]) -> None:
    assert example.main(["--quick", "--workers", "2"]) == 0
    assert "bit for bit" in capsys.readouterr().out
