"""The long-term tendon fatigue study (the CLI's ``fatigue``): :func:`fatigue` runs it whole;
:func:`fatigue_sea_state` runs every seed of one sea state (one task of a distributed run, e.g.
on Dask) and :func:`fatigue_combine` reduces those tasks to the same result, bit for bit."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, Iterable, Optional, Sequence, Tuple

from . import _check, _native
from ._sea import PlatformLike, _platform

ScatterRows = Sequence[Tuple[float, float, float]]


@dataclass(frozen=True, eq=False)
class FatigueStudy:
    """Result of a fatigue study (the keys of the CLI's ``fatigue --json``)."""

    source: str
    """Case, name and tendon model of the records."""
    fingerprint: str
    """FNV-1a 64 of the study configuration (as the CLI's; shards and merges check it)."""
    tendon_model: str
    """Tendon model of the records (the key every output that uses one has)."""
    sn_curve: str
    """S-N curve name."""
    scf: float
    """Stress concentration factor."""
    thickness_factor: float
    """Thickness correction (t / t_ref)^k of the curve."""
    steel_area_m2: float
    """Tendon steel area [m^2]."""
    duration: float
    """Record length [s]."""
    study_seed: int
    """The study seed."""
    sea_states: Tuple[Dict[str, Any], ...]
    """Per sea state: hs [m], tp [s], probability, damage_mean, damage_std (per record) and
    seeds (seed, damage, tension_max [N])."""
    annual_damage: float
    """Long-term Miner damage per year."""
    life_years: Optional[float]
    """Fatigue life 1 / annual_damage [years]; None when unbounded (zero damage)."""
    dff: float
    """Design fatigue factor."""
    design_life_years: float
    """Design life [years]."""
    passes: bool
    """life_years >= dff x design_life_years."""
    records: int
    """Records simulated (sea states x seeds)."""
    model: Optional[str] = None
    """ "planar" for a planar study (None: the surge model's)."""
    worst_tendon: Optional[str] = None
    """Planar: the tendon group with the largest annual damage (the keys above are its)."""
    tendons: Optional[Tuple[Dict[str, Any], ...]] = None
    """Planar: every group's name, count, steel_area_m2, annual_damage, life_years (or
    life_unbounded), passes, tension_min, tension_max [N], slack_s [s],
    damage_mean_per_sea_state."""
    warnings: Optional[Tuple[str, ...]] = None
    """Planar: what the numbers rest on."""
    stepping: Optional[str] = None
    """The surge records' time stepping ("double-step": RK4 steps of 2 dt, the odd samples by
    cubic Hermite interpolation; damage within 1.9e-5 per record of "output-step"); None for a
    planar study."""


def _args(
    tendon: Optional[str],
    hs: Optional[float],
    tp: Optional[float],
    scatter: Optional[ScatterRows],
    seeds: int,
    duration: Optional[float],
    sn: Optional[str],
    dff: Optional[float],
    seed: int,
) -> Dict[str, Any]:
    return dict(
        tendon=_check.opt_string("tendon", tendon, ("paper", "geometric", "setdown")),
        hs=_check.opt_real("hs", hs),
        tp=_check.opt_real("tp", tp),
        scatter=None if scatter is None else _check.scatter("scatter", scatter),
        seeds=_check.integer("seeds", seeds, 1, MAX_SEEDS),
        duration=_check.opt_real("duration", duration),
        sn=_check.opt_string("sn", sn),
        dff=_check.opt_real("dff", dff),
        seed=_check.integer("seed", seed, 0, _check.U64_MAX),
    )


def _threads(threads: Any) -> Optional[int]:
    return _check.opt_integer("threads", threads, 1, MAX_THREADS)


#: Most records per sea state (a study of more is not one a machine finishes; the task count
#: sea states x seeds must not overflow).
MAX_SEEDS = 1_000_000

#: Most worker threads a call starts.
MAX_THREADS = 1024


def _study(d: Dict[str, Any]) -> FatigueStudy:
    d["sea_states"] = tuple(d["sea_states"])
    for k in ("tendons", "warnings"):
        if k in d:
            d[k] = tuple(d[k])
    out = FatigueStudy(**d)
    _check.finite_result("fatigue", out)
    return out


def fatigue(
    case: PlatformLike,
    *,
    tendon: Optional[str] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    scatter: Optional[ScatterRows] = None,
    seeds: int = 10,
    duration: Optional[float] = None,
    sn: Optional[str] = None,
    dff: Optional[float] = None,
    threads: Optional[int] = None,
    seed: int = 1,
    model: str = "surge",
) -> FatigueStudy:
    """Long-term tendon fatigue: rainflow + Miner damage of ``seeds`` irregular-sea tension
    records per sea state, weighted by the probabilities, and the design check.

    Args:
        case: a :class:`Platform` or a case-file path (with ``[hydro]``; ``[sea]``,
            ``[fatigue]`` optional).
        tendon: tendon model ("paper", "geometric", "setdown"; default: setdown when the case
            gives ``waterplane_area_m2``, else geometric).
        hs, tp: one sea state [m], [s] (default: the case's ``[sea]``); or
        scatter: sea states as (hs [m], tp [s], probability) rows, probabilities summing to 1.
        seeds: records per sea state, >= 1.
        duration: record length [s] (default: the case's ``[sea]`` duration_s, else 10800).
        sn: S-N curve name (default: the case's, else DNV-RP-C203:2016:D:seawater-cp).
        dff: design fatigue factor >= 1 (default: the case's, else 10).
        threads: worker threads (default: all cores). The result does not depend on it.
        seed: study seed; record (i, j) uses a portable hash of (seed, i, j).
        model: "surge" (the surge model, one tension for every tendon) or "planar" (a planar
            case: every tendon group damaged with its own tension and section; the result's
            keys are the worst group's, ``tendons`` lists them all), as the CLI's ``--model``.

    Raises:
        InvalidParameterError: an invalid value.
        TlpSurgeError: a record's simulation failed.
    """
    a = _args(tendon, hs, tp, scatter, seeds, duration, sn, dff, seed)
    m = _check.string("model", model, ("surge", "planar"))
    return _study(_native.fatigue(_platform(case), threads=_threads(threads), model=m, **a))


def fatigue_sea_state(
    case: PlatformLike,
    index: int,
    *,
    tendon: Optional[str] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    scatter: Optional[ScatterRows] = None,
    seeds: int = 10,
    duration: Optional[float] = None,
    sn: Optional[str] = None,
    dff: Optional[float] = None,
    threads: Optional[int] = None,
    seed: int = 1,
) -> Tuple[Dict[str, Any], ...]:
    """Every seed of sea state ``index`` (from 0) of the study :func:`fatigue` describes with
    the same arguments: a tuple of task dicts (task, sea_state, seed_index, seed, damage,
    tension_max [N]) for :func:`fatigue_combine`. One task of a distributed run."""
    a = _args(tendon, hs, tp, scatter, seeds, duration, sn, dff, seed)
    i = _check.integer("index", index, 0, _check.U64_MAX)
    out = tuple(_native.fatigue_sea_state(_platform(case), i, threads=_threads(threads), **a))
    _check.finite_result("fatigue_sea_state", out)
    return out


def fatigue_combine(
    case: PlatformLike,
    tasks: Iterable[Dict[str, Any]],
    *,
    tendon: Optional[str] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    scatter: Optional[ScatterRows] = None,
    seeds: int = 10,
    duration: Optional[float] = None,
    sn: Optional[str] = None,
    dff: Optional[float] = None,
    seed: int = 1,
) -> FatigueStudy:
    """Reduces the task dicts of every sea state (any order) to the study's result, equal to
    :func:`fatigue` with the same arguments bit for bit.

    Raises:
        InvalidParameterError: a task missing or given twice, or an invalid value.
    """
    a = _args(tendon, hs, tp, scatter, seeds, duration, sn, dff, seed)
    if isinstance(tasks, (str, bytes, dict)) or not isinstance(tasks, Iterable):
        raise TypeError(f"tasks must be an iterable of task dicts, not {type(tasks).__name__}")
    items = list(tasks)
    for k, t in enumerate(items):
        if not isinstance(t, dict):
            raise TypeError(f"tasks[{k}] must be a task dict, not {type(t).__name__}")
    return _study(_native.fatigue_combine(_platform(case), items, **a))
