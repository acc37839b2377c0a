"""Extremes: :func:`contour` (an IFORM or ISORM environmental contour of a DNV-RP-C205 Hs-Tz
model, with the surge model's design point along it for a case) and :func:`extremes`
(short-term extremes of surge and tendon tension in one sea state), with the keys of the CLI's
``contour --json`` and ``extremes --json`` documents."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import NDArray

from . import _check, _document, _native
from ._errors import InvalidParameterError
from ._sea import PlatformLike, _platform

_TENDONS = ("paper", "geometric", "setdown")


@dataclass(frozen=True, eq=False)
class Contour:
    """An environmental contour (the CLI's ``contour --json``; :meth:`to_json` gives that
    document)."""

    method: str
    """"iform" or "isorm"."""
    return_period_years: float
    """Return period [years]."""
    state_hours: float
    """Sea-state duration [h]."""
    alpha: float
    """Exceedance probability per sea state."""
    beta: float
    """Reliability index (radius in the standard normal space)."""
    hs_max: float
    """Largest Hs on the contour [m]."""
    tz_at_hs_max: float
    """Tz there [s]."""
    tp_at_hs_max: float
    """Tp there [s]."""
    points: Tuple[Dict[str, float], ...]
    """The contour: hs [m], tz [s], tp [s], angle_rad per point."""
    model: Dict[str, Any]
    """The joint model: name, hs_weibull, tz_lognormal (and log_likelihood, fit when
    fitted)."""
    tp_relation: str
    """How Tp follows from Tz."""
    warnings: Tuple[str, ...]
    """Caveats."""
    design: Optional[Dict[str, Any]]
    """The surge model's short-term extremes along the contour, the design point and values
    (with ``case``); None without."""

    def to_json(self) -> Dict[str, Any]:
        """The CLI's ``contour --json`` document."""
        out: Dict[str, Any] = _document.to_json(self)
        return out


def _reals(name: str, v: Any, n: int) -> Tuple[float, ...]:
    if isinstance(v, (str, bytes, dict)) or not isinstance(v, Sequence) and not isinstance(
        v, np.ndarray
    ):
        raise TypeError(f"{name} must be a sequence of {n} real numbers, not {type(v).__name__}")
    items = list(v)
    if len(items) != n:
        raise InvalidParameterError(
            f"invalid {name} = {_check._show(v)}: {len(items)} numbers given, expected {n}"
        )
    return tuple(_check.real(f"{name}[{k}]", x) for k, x in enumerate(items))


def _gamma(gamma: Any) -> str:
    if isinstance(gamma, str):
        return gamma
    return repr(_check.real("gamma", gamma))


def contour(
    *,
    return_period: float,
    state_hours: float = 3.0,
    method: str = "iform",
    points: int = 72,
    gamma: Union[float, str] = "dnv",
    model: Optional[str] = None,
    hs_weibull: Optional[Sequence[float]] = None,
    tz_lognormal: Optional[Sequence[float]] = None,
    fit: Union[str, "os.PathLike[str]", None] = None,
    fit_period: Optional[str] = None,
    case: Optional[PlatformLike] = None,
    worst: Optional[int] = None,
    seeds: Optional[int] = None,
    quantile: Optional[float] = None,
    tendon: Optional[str] = None,
) -> Contour:
    """An IFORM or ISORM environmental contour of a DNV-RP-C205 Hs-Tz joint model, as the
    CLI's ``tlp-surge contour``.

    Args:
        return_period: return period [years], > 0.
        state_hours: sea-state duration [h], > 0.
        method: "iform" or "isorm".
        points: contour points, from 4 to 100000.
        gamma: JONSWAP gamma of the Tp/Tz relation: a number from 1 to 20, or "dnv".
        model: a built-in joint model, "dnv-rp-c205:north-atlantic" (the default) or
            "vanem-2012".
        hs_weibull: given Hs Weibull (alpha [m], beta, gamma [m]); with ``tz_lognormal``.
        tz_lognormal: given Tz | Hs log-normal (a0, a1, a2, b0, b1, b2); with ``hs_weibull``.
        fit: a scatter-diagram CSV (hs,tp,probability; a header ``hs,tz,...`` makes the
            second column Tz) to fit the model to.
        fit_period: the period of the scatter's second column, "tp" or "tz" (with ``fit``).
        case: a :class:`Platform` or case-file path with [hydro]: add the surge model's
            short-term extremes along the contour and the design point (``design``).
        worst: with ``case``: worst points simulated (default 3).
        seeds: with ``case``: seeds per simulated point (default 10; 0: spectral only).
        quantile: with ``case``: probability level of the design value (default 0.9).
        tendon: with ``case``: tendon model (default setdown with a waterplane area, else
            geometric).

    Raises:
        InvalidParameterError: an invalid value or combination.
        FileNotFoundError: ``fit`` cannot be read.
    """
    # Types first (TypeError naming the keyword), then the combinations the CLI's parser
    # refuses (--model with --fit, --worst without --case, ...).
    hw = None if hs_weibull is None else _reals("hs_weibull", hs_weibull, 3)
    tz = None if tz_lognormal is None else _reals("tz_lognormal", tz_lognormal, 6)
    if fit is not None and not isinstance(fit, (str, os.PathLike)):
        raise TypeError(f"fit must be a file path, not {type(fit).__name__}")
    args: Dict[str, Any] = dict(
        return_period=_check.real("return_period", return_period),
        state_hours=_check.real("state_hours", state_hours),
        method=_check.string("method", method),
        points=_check.integer("points", points, 0, _check.U64_MAX),
        gamma=_gamma(gamma),
        model=_check.opt_string("model", model),
        fit_period=_check.opt_string("fit_period", fit_period),
    )
    with_case: Dict[str, Any] = dict(
        worst=_check.opt_integer("worst", worst, 0, _check.U64_MAX),
        seeds=_check.opt_integer("seeds", seeds, 0, _check.U64_MAX),
        quantile=_check.opt_real("quantile", quantile),
        tendon=_check.opt_string("tendon", tendon, _TENDONS),
    )
    platform = None if case is None else _platform(case)
    given = {"hs_weibull": hw, "tz_lognormal": tz, "fit": fit}
    if model is not None:
        clash = [k for k, v in given.items() if v is not None]
        if clash:
            raise InvalidParameterError(f"model cannot be given with {clash[0]}")
    if fit is not None and (hw is not None or tz is not None):
        raise InvalidParameterError("fit cannot be given with hs_weibull / tz_lognormal")
    if (hw is None) != (tz is None):
        raise InvalidParameterError("hs_weibull and tz_lognormal must be given together")
    if fit_period is not None and fit is None:
        raise InvalidParameterError("fit_period needs fit")
    if platform is None:
        for k, v in with_case.items():
            if v is not None:
                raise InvalidParameterError(f"{k} needs case")
    fit_file: Optional[str] = None
    fit_text: Optional[str] = None
    if fit is not None:
        fit_file = os.fspath(fit)
        with open(fit_file, encoding="utf-8") as f:
            fit_text = f.read()
    defaults: Dict[str, Any] = dict(worst=3, seeds=10, quantile=0.9, tendon=None)
    d = _native.contour(
        hs_weibull=hw,
        tz_lognormal=tz,
        fit=fit_file,
        fit_text=fit_text,
        platform=platform,
        **args,
        **{k: (defaults[k] if v is None else v) for k, v in with_case.items()},
    )
    out: Contour = _document.build(Contour, d)
    return out


@dataclass(frozen=True, eq=False)
class Extremes:
    """Short-term extremes in one sea state (the CLI's ``extremes --json``; :meth:`to_json`
    gives that document)."""

    case: str
    """The case file named in messages."""
    model: str
    """Response model ("surge" or "planar")."""
    tendon: str
    """Tendon model."""
    tendon_model: str
    """Tendon model (the key every output that uses one has; the same as ``tendon``)."""
    hs: float
    """Significant wave height [m]."""
    tp: float
    """Peak period [s]."""
    gamma: float
    """JONSWAP peak enhancement."""
    duration: float
    """Sea-state duration [s]."""
    dt: float
    """Output step of the records [s]."""
    quantile: float
    """Probability level of the quantiles."""
    seeds: Union[NDArray[np.int64], Tuple[int, ...]]
    """The phase seeds simulated (empty for the spectral estimate only)."""
    linear: Optional[Dict[str, Any]]
    """The linearised surge model: mean offset, stiffness, drag damping, spectral moments
    (the surge model only)."""
    planar: Optional[Dict[str, Any]]
    """The planar model's equilibrium, mean drift and drag linearisation (the planar model
    only)."""
    responses: Tuple[Dict[str, Any], ...]
    """Per response (surge, tensions): name, side, unit, spectral and simulated estimates."""
    slack_probability: Tuple[Dict[str, Any], ...]
    """Per tendon: spectral (and simulated, gumbel) probability of slack."""
    warnings: Tuple[str, ...]
    """Caveats."""

    def to_json(self) -> Dict[str, Any]:
        """The CLI's ``extremes --json`` document."""
        out: Dict[str, Any] = _document.to_json(self)
        return out


def extremes(
    case: PlatformLike,
    *,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    duration: float = 10800.0,
    seeds: int = 10,
    seed: int = 1,
    model: str = "surge",
    quantile: float = 0.9,
    tendon: Optional[str] = None,
    dt: Optional[float] = None,
) -> Extremes:
    """Short-term extremes of surge and tendon tension in one sea state, spectral and
    simulated (seeds, Gumbel, peaks over threshold), as the CLI's ``tlp-surge extremes``.

    Args:
        case: a :class:`Platform` or a case-file path with [hydro].
        hs: significant wave height [m] (default the case's). tp: peak period [s].
        duration: sea-state duration [s]: each record's length and the extremes' window.
        seeds: records to simulate, at most 100000 (0: the spectral estimate only).
        seed: first phase seed (the seeds are seed, seed + 1, ...).
        model: response model: "surge", or "planar" (a planar case's surge, pitch and
            every tendon group's tension).
        quantile: probability level of the reported quantiles, in (0, 1).
        tendon: tendon model (default setdown with a waterplane area, else geometric).
        dt: output step of the records [s] (default the case's dt_s, else 0.1).

    Raises:
        InvalidParameterError: an invalid value.
        TlpSurgeError: a simulation failed.
    """
    d = _native.extremes(
        _platform(case),
        hs=_check.opt_real("hs", hs),
        tp=_check.opt_real("tp", tp),
        duration=_check.real("duration", duration),
        seeds=_check.integer("seeds", seeds, 0, _check.U64_MAX),
        seed=_check.integer("seed", seed, 0, _check.U64_MAX),
        model=_check.string("model", model),
        quantile=_check.real("quantile", quantile),
        tendon=_check.opt_string("tendon", tendon, _TENDONS),
        dt=_check.opt_real("dt", dt),
    )
    out: Extremes = _document.build(Extremes, d)
    return out


@dataclass(frozen=True, eq=False)
class Assessment:
    """The design assessment of a case (the CLI's ``assess --json``; :meth:`to_json` gives
    that document)."""

    case: str
    """The case file named in messages."""
    model: str
    """The response model: "planar" when the case has one, else "surge"."""
    checks: Tuple[Dict[str, Any], ...]
    """The design checks: name, value, limit, unit, pass, where."""
    passes: bool
    """Whether every check passes."""
    design_point: Dict[str, Any]
    """The contour point of the largest tendon tension: hs [m], tz [s], tp [s]."""
    natural_periods: Tuple[Dict[str, Any], ...]
    """Per mode: name and period_s [s]."""
    tendons: Tuple[Dict[str, Any], ...]
    """Per tendon group: name, count, steel_area_m2, capacity_n."""
    design_values: Tuple[Dict[str, Any], ...]
    """The extremes the checks use: response, value, unit, hs, tp, basis."""
    along_contour: Tuple[Dict[str, Any], ...]
    """The spectral most probable extremes at every contour point."""
    worst_points: Tuple[Dict[str, Any], ...]
    """The simulated worst points: hs, tp and their responses' extremes."""
    fatigue: Dict[str, Any]
    """The fatigue study's basis and each group's annual damage and life."""
    contour: Dict[str, Any]
    """The contour document (as ``contour()``'s)."""
    warnings: Tuple[str, ...]
    """The simplifications the numbers rest on."""
    tendon_model: Optional[str] = None
    """The surge model's tendon model; None for the planar model (its own elastic lines)."""

    def to_json(self) -> Dict[str, Any]:
        """The CLI's ``assess --json`` document."""
        out: Dict[str, Any] = _document.to_json(self)
        return out


def assess(
    case: PlatformLike,
    *,
    contour: str = "dnv-rp-c205:north-atlantic",
    return_period: float = 50.0,
    state_hours: float = 3.0,
    method: str = "iform",
    points: int = 24,
    seeds: int = 3,
    seed: int = 1,
    fatigue_seeds: int = 2,
    fatigue_duration: float = 3600.0,
    scatter: Optional[Sequence[Tuple[float, float, float]]] = None,
) -> Assessment:
    """The design assessment of a case, as the CLI's ``tlp-surge assess``: natural periods,
    the environmental contour and its design point, the response extremes along it, the
    fatigue life per tendon and the design checks of its ``[checks]`` section.

    Args:
        case: a :class:`Platform` or a case-file path (with [hydro] and [sea]).
        contour: a built-in joint model (dnv-rp-c205:north-atlantic, vanem-2012) or the path
            of a scatter diagram CSV to fit it to.
        return_period: years. state_hours: sea-state duration [h]. method: iform or isorm.
        points: contour points (4 to 100000).
        seeds: records on each worst contour point (3 or more for a Gumbel fit; 0: spectral).
        seed: first phase seed.
        fatigue_seeds: fatigue records per sea state. fatigue_duration: their length [s].
        scatter: fatigue sea states as (hs [m], tp [s], probability) rows (default: the
            case's [sea] state).

    Raises:
        InvalidParameterError: an invalid value.
        TlpSurgeError: a computation failed.
    """
    d = _native.assess(
        _platform(case),
        contour=os.fspath(_check.string("contour", contour)),
        return_period=_check.real("return_period", return_period),
        state_hours=_check.real("state_hours", state_hours),
        method=_check.string("method", method),
        points=_check.integer("points", points, 0, _check.U64_MAX),
        seeds=_check.integer("seeds", seeds, 0, _check.U64_MAX),
        seed=_check.integer("seed", seed, 0, _check.U64_MAX),
        fatigue_seeds=_check.integer("fatigue_seeds", fatigue_seeds, 0, _check.U64_MAX),
        fatigue_duration=_check.real("fatigue_duration", fatigue_duration),
        scatter=None if scatter is None else _check.scatter("scatter", scatter),
    )
    out: Assessment = _document.build(Assessment, d)
    return out
