"""examples/dask_fatigue.py on a LocalCluster with 2 worker processes: the long-term damage
mapped one task per sea state equals the serial fatigue() run bit for bit."""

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
    # Imported, the example's functions pickle by reference: the workers import it too.
    saved = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(EXAMPLES), saved]))
    sys.path.insert(0, str(EXAMPLES))
    try:
        yield importlib.import_module("dask_fatigue")
    finally:
        sys.path.remove(str(EXAMPLES))
        if saved is None:
            del os.environ["PYTHONPATH"]
        else:
            os.environ["PYTHONPATH"] = saved


def test_local_cluster_equals_serial(example: ModuleType) -> None:
    study = example.QUICK
    case = str(example.CASE)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        result = example.distributed_study(client, case, study)
    reference = example.serial(case, study)
    assert example.same(result, reference)
    assert result.records == len(study.scatter) * study.seeds
    # Long-term damage: the probability-weighted mean damage per record, per year.
    per_record = sum(s["probability"] * s["damage_mean"] for s in result.sea_states)
    year = 365.25 * 24 * 3600
    assert result.annual_damage == pytest.approx(per_record * year / study.duration, rel=1e-12)
    # Damage grows with the sea state (Hs and Tp rise together along the scatter).
    means = [s["damage_mean"] for s in result.sea_states]
    assert means == sorted(means) and means[0] > 0


def test_main_reports_bit_equality(example: ModuleType, capsys: pytest.CaptureFixture[str]) -> None:
    assert example.main(["--quick", "--workers", "2"]) == 0
    assert "bit for bit" in capsys.readouterr().out
