"""Irregular seas and wave loads: :func:`loads` (regular-wave Morison loads on the fixed hull)
and :func:`sea` (an irregular sea state: spectrum, record, loads and the platform's surge
response), with the keys of the CLI's ``loads --json`` and ``sea --json`` documents."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _check, _native
from ._native import Platform

FloatArray = NDArray[np.float64]
PlatformLike = Union[Platform, str, "os.PathLike[str]"]


def _platform(p: PlatformLike) -> Platform:
    if isinstance(p, Platform):
        return p
    if not isinstance(p, (str, os.PathLike)):
        raise TypeError(
            f"case must be a Platform or a case-file path, not {type(p).__name__} ({p!r:.60})"
        )
    return Platform.from_toml(os.fspath(p))


def _frozen(a: Any) -> FloatArray:
    arr: FloatArray = np.asarray(a, dtype=np.float64)
    arr.flags.writeable = False
    return arr


@dataclass(frozen=True, eq=False)
class Loads:
    """Regular-wave Morison loads on the fixed hull (the CLI's ``loads --json``)."""

    case: str
    """The case file named in messages."""
    omega_rad_s: float
    """Wave frequency [rad/s]."""
    amplitude_m: float
    """Wave amplitude [m]."""
    water_depth_m: float
    """Water depth [m]."""
    current_m_s: float
    """Uniform current speed [m/s]."""
    wave: Dict[str, float]
    """Airy wave: k [rad/m], wavelength [m], kh [-]."""
    total: Dict[str, float]
    """Totals over the columns: inertia_n (amplitude), drag_n (largest), max_force_n [N]."""
    columns: Tuple[Dict[str, float], ...]
    """Per column: diameter_m, draft_m, x_m, ca, cd, inertia_n, drag_n [N], cm_morison,
    cm_maccamy_fuchs, diameter_over_wavelength."""
    warnings: Tuple[str, ...]
    """Range warnings (e.g. D / wavelength > 0.2: diffraction)."""


def loads(case: PlatformLike, *, omega: float, amplitude: float) -> Loads:
    """Regular-wave Morison loads on the fixed hull of a case with ``[hydro]`` columns.

    Args:
        case: a :class:`Platform` or a case-file path.
        omega: wave frequency [rad/s], > 0.
        amplitude: wave amplitude [m], > 0.

    Raises:
        InvalidParameterError: an invalid value or a case without the sea sections.
    """
    d = _native.loads(
        _platform(case),
        omega=_check.real("omega", omega),
        amplitude=_check.real("amplitude", amplitude),
    )
    d["columns"] = tuple(d["columns"])
    d["warnings"] = tuple(d["warnings"])
    out = Loads(**d)
    _check.finite_result("loads", out, {"omega": omega, "amplitude": amplitude})
    return out


@dataclass(frozen=True, eq=False)
class SeaState:
    """An irregular sea state on a platform (the CLI's ``sea --json`` plus the series)."""

    tendon: str
    """Tendon model of the response."""
    tendon_model: str
    """Tendon model (the key every output that uses one has; the same as ``tendon``)."""
    spectrum: Dict[str, Any]
    """kind, hs [m], tp [s], gamma, a_gamma, renormalised, m0 [m^2], m1 [m^2 rad/s],
    m2 [m^2 rad^2/s^2], hs_m0 [m], tz [s], tm01 [s]."""
    record: Dict[str, Any]
    """components, d_omega [rad/s], omega_max [rad/s], seed (None for given phases), rng,
    amplitudes, duration [s], dt [s], discrete_m0 [m^2], eta_mean [m], eta_var [m^2],
    tz_discrete [s], tz_record [s]."""
    loads: Dict[str, float]
    """mean_drift_n, current_n, wind_n, force_std [N]."""
    hydro: Dict[str, Any]
    """water_depth_m, added_mass_kg, omega_peak [rad/s], wavelength_at_peak [m], columns."""
    response: Optional[Dict[str, Any]]
    """Surge response statistics (after the start-up window): surge [m], velocity [m/s],
    setdown [m], tension_per_tendon [N], force [N] (each mean/std/min/max), static_offset_m,
    mean_load_n, mean_drag_n, transient_s, zeta_effective, mass_kg, steps; None without it.
    With ``model="planar"``: model, surge, heave, pitch, tendons, frequency_domain and planar
    are the planar model's (as the CLI's ``sea --model planar``)."""
    warnings: Tuple[str, ...]
    """Range warnings."""
    t: FloatArray
    """Times [s]."""
    eta: FloatArray
    """Wave elevation [m]."""
    fixed_hull_force: FloatArray
    """Wave force on the fixed hull [N]."""
    surge: Optional[FloatArray]
    """Surge [m] (None without the response)."""
    velocity: Optional[FloatArray]
    """Surge velocity [m/s]."""
    setdown: Optional[FloatArray]
    """Set-down [m]."""
    tension: Optional[FloatArray]
    """Tension per tendon [N]."""
    force: Optional[FloatArray]
    """Wave force on the moving hull [N]."""


def sea(
    case: PlatformLike,
    *,
    tendon: Optional[str] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    spectrum: Optional[str] = None,
    gamma: Union[float, str, None] = None,
    renormalise: bool = False,
    duration: Optional[float] = None,
    dt: Optional[float] = None,
    omega_max: Optional[float] = None,
    seed: Optional[int] = None,
    phases: Optional[ArrayLike] = None,
    amplitudes: Optional[str] = None,
    transient: Optional[float] = None,
    response: bool = True,
    model: str = "surge",
) -> SeaState:
    """An irregular sea state on a platform case (its ``[sea]``, ``[hydro]`` sections), as the
    CLI's ``tlp-surge sea``; arguments left None take the case's values.

    Args:
        case: a :class:`Platform` or a case-file path.
        tendon: tendon model (default: setdown with a waterplane area, else geometric).
        hs: significant wave height [m]. tp: peak period [s].
        spectrum: "jonswap" or "pm"; gamma: JONSWAP peak enhancement (a number or "dnv").
        renormalise: scale the spectrum so that 4 sqrt(m0) = hs.
        duration: record length [s]; dt: time step [s]; omega_max: cut-off [rad/s].
        seed: phase seed (ChaCha20); phases: given phases [rad], one per component.
        amplitudes: "deterministic" or "rayleigh".
        transient: start-up window excluded from the statistics [s].
        response: integrate the surge response (False: the wave record and loads only).
        model: "surge" (the surge model's response) or "planar" (the CLI's
            ``--model planar``: also the planar surge-heave-pitch record of the same sea,
            whose keys model, surge, heave, pitch, tendons, frequency_domain and planar
            replace or join the response's; the case needs the planar keys).

    Raises:
        InvalidParameterError: an invalid value.
        TlpSurgeError: the response integration failed.
    """
    ph = None if phases is None else _check.array("phases", phases, ndim=1)
    if gamma is not None and not isinstance(gamma, str):
        gamma = repr(_check.real("gamma", gamma))
    args = dict(
        hs=_check.opt_real("hs", hs),
        tp=_check.opt_real("tp", tp),
        duration=_check.opt_real("duration", duration),
        dt=_check.opt_real("dt", dt),
        omega_max=_check.opt_real("omega_max", omega_max),
        transient=_check.opt_real("transient", transient),
    )
    d = _native.sea(
        _platform(case),
        tendon=_check.opt_string("tendon", tendon, ("paper", "geometric", "setdown")),
        spectrum=_check.opt_string("spectrum", spectrum),
        gamma=gamma,
        renormalise=_check.boolean("renormalise", renormalise),
        seed=_check.opt_integer("seed", seed, 0, _check.U64_MAX),
        phases=ph,
        amplitudes=_check.opt_string("amplitudes", amplitudes),
        response=_check.boolean("response", response),
        model=_check.string("model", model, ("surge", "planar")),
        **args,
    )
    arrays: Dict[str, Any] = {
        k: (_frozen(d.pop(k)) if k in d else None)
        for k in ("t", "eta", "fixed_hull_force", "surge", "velocity", "setdown", "tension", "force")
    }
    d["warnings"] = tuple(d["warnings"])
    out = SeaState(**arrays, **d)
    _check.finite_result("sea", out, {k: v for k, v in args.items() if v is not None})
    return out
