"""Irregular seas and wave loads: :func:`loads` (regular-wave Morison loads on the fixed hull)
and :func:`sea` (an irregular sea state: spectrum, record, loads and the platform's surge
response), with the keys of the CLI's ``loads --json`` and ``sea --json`` documents."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _native
from ._native import Platform

FloatArray = NDArray[np.float64]
PlatformLike = Union[Platform, str, "os.PathLike[str]"]


def _platform(p: PlatformLike) -> Platform:
    if isinstance(p, Platform):
        return p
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
    d = _native.loads(_platform(case), omega=float(omega), amplitude=float(amplitude))
    d["columns"] = tuple(d["columns"])
    d["warnings"] = tuple(d["warnings"])
    return Loads(**d)


@dataclass(frozen=True, eq=False)
class SeaState:
    """An irregular sea state on a platform (the CLI's ``sea --json`` plus the series)."""

    tendon: str
    """Tendon model of the response."""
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
    mean_load_n, mean_drag_n, transient_s, zeta_effective, mass_kg, steps; None without it."""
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

    Raises:
        InvalidParameterError: an invalid value.
        TlpSurgeError: the response integration failed.
    """
    ph = None if phases is None else np.ascontiguousarray(phases, dtype=np.float64)
    d = _native.sea(
        _platform(case),
        tendon=tendon,
        hs=None if hs is None else float(hs),
        tp=None if tp is None else float(tp),
        spectrum=spectrum,
        gamma=None if gamma is None else str(gamma),
        renormalise=renormalise,
        duration=None if duration is None else float(duration),
        dt=None if dt is None else float(dt),
        omega_max=None if omega_max is None else float(omega_max),
        seed=seed,
        phases=ph,
        amplitudes=amplitudes,
        transient=None if transient is None else float(transient),
        response=response,
    )
    arrays: Dict[str, Any] = {
        k: (_frozen(d.pop(k)) if k in d else None)
        for k in ("t", "eta", "fixed_hull_force", "surge", "velocity", "setdown", "tension", "force")
    }
    d["warnings"] = tuple(d["warnings"])
    return SeaState(**arrays, **d)
