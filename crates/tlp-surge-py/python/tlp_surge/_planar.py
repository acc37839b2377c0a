"""The planar (surge-heave-pitch) model of a case with [body], [[tendon]] and
[[hydro.members]]: :func:`modes` (equilibrium, matrices, natural modes) and :func:`rao`
(linear RAOs, response statistics and spectra), with the keys of the CLI's ``modes --json``
and ``rao --json`` documents."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _check, _document, _native
from ._sea import PlatformLike, _platform

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Modes:
    """Equilibrium, mass, added mass, stiffness and natural modes of a planar case (the CLI's
    ``modes --json``; :meth:`to_json` gives that document)."""

    case: str
    """The case file named in messages."""
    dofs: Tuple[str, ...]
    """("surge", "heave", "pitch"): the order of the matrices' rows and the shapes."""
    units: Dict[str, str]
    """Units of the DOFs and matrices."""
    mass: FloatArray
    """Rigid-body mass matrix at the equilibrium, shape (3, 3) [kg, kg m, kg m^2]."""
    added_mass: FloatArray
    """Added mass matrix, shape (3, 3)."""
    stiffness: FloatArray
    """Stiffness matrix at the equilibrium, shape (3, 3) [N/m, N/rad, N m/rad]."""
    modes: Tuple[Dict[str, Any], ...]
    """Per mode: name, period_s, omega_rad_s, shape (array of 3: surge m, heave m, pitch
    rad)."""
    tendons: Tuple[Dict[str, Any], ...]
    """Per tendon group: name, x_m, y_m, count, pretension_n, axial_stiffness_n_per_m,
    steel_area_m2, stress_mpa, slack."""
    equilibrium: Dict[str, float]
    """surge_m, heave_m, pitch_rad."""
    mean_loads: Dict[str, float]
    """wind_thrust_n, hub_height_m, current_m_s, mean_drift_n."""
    hydrostatics: Dict[str, float]
    """waterplane_area_m2, waterplane_second_moment_m4, displaced_volume_m3,
    centre_of_buoyancy_z_m."""
    body: Dict[str, float]
    """mass_kg, cg_x_m, cg_z_m, iyy_cg_kg_m2."""
    linear_damping: NDArray[np.float64]
    """The stated linear damping matrix (additional_linear_damping plus the modal radiation
    damping), shape (3, 3) [N s/m, N s, N m s]."""
    radiation_damping: Optional[Dict[str, Any]]
    """With ``radiation_damping = "haskind"``: the method and each mode's damping ratio."""
    warnings: Tuple[str, ...]
    """The model's simplifications and range warnings."""
    hydro: Optional[str]
    """"potential-flow" with ``[hydro] potential_flow`` (then each mode also carries its
    added_mass, radiation_damping, iterations, converged); None for strip theory."""
    potential_flow: Optional[Dict[str, Any]]
    """With potential flow: the files' root, ULEN, members, frequency ranges, A(inf), .hst."""

    def to_json(self) -> Dict[str, Any]:
        """The CLI's ``modes --json`` document."""
        out: Dict[str, Any] = _document.to_json(self)
        return out


def modes(case: PlatformLike) -> Modes:
    """Equilibrium, mass, added mass, stiffness and natural modes of a planar case, as the
    CLI's ``tlp-surge modes --case C --json``.

    Args:
        case: a :class:`Platform` or a case-file path of a planar case.

    Raises:
        InvalidParameterError: not a planar case, or an invalid case.
        TlpSurgeError: no equilibrium, or the mass matrix is not positive definite.
    """
    out: Modes = _document.build(Modes, _native.modes(_platform(case)))
    return out


@dataclass(frozen=True, eq=False)
class Rao:
    """Linear RAOs of a planar case (the CLI's ``rao --json``; :meth:`to_json` gives that
    document). Per metre of wave amplitude; phases relative to the wave elevation at x = 0,
    e^{i omega t} convention."""

    case: str
    """The case file named in messages."""
    omega: FloatArray
    """Frequencies [rad/s]."""
    surge: Dict[str, FloatArray]
    """amplitude [m/m], phase_rad."""
    heave: Dict[str, FloatArray]
    """amplitude [m/m], phase_rad."""
    pitch: Dict[str, FloatArray]
    """amplitude [rad/m], phase_rad."""
    tendons: Tuple[Dict[str, Any], ...]
    """Per tendon group: name, amplitude_n_per_m (per line), phase_rad."""
    excitation: Dict[str, Dict[str, FloatArray]]
    """surge, heave, pitch wave excitation: amplitude [N/m, N m/m], phase_rad."""
    units: str
    """The units, in words."""
    damping: Dict[str, Any]
    """method ("stochastic" or "linear"), description, linear_damping_ratio, hs_m, tp_s,
    iterations, converged, drag_matrix and linear_matrix (3, 3)."""
    equilibrium: Dict[str, float]
    """surge_m, heave_m, pitch_rad."""
    warnings: Tuple[str, ...]
    """The model's simplifications."""
    std: Optional[Dict[str, Any]]
    """Standard deviations in the sea state: hs_m, tp_s, surge_m, heave_m, pitch_rad, tendons
    (name, std [N], stress_std_mpa); None without a sea state."""
    spectra: Optional[Dict[str, Any]]
    """One-sided spectra on omega: wave, surge, heave, pitch, units; None without a sea
    state."""
    hydro: str
    """"strip" or "potential-flow"."""
    added_mass: Tuple[FloatArray, ...]
    """The added mass at each frequency, one (3, 3) array each [kg, kg m, kg m^2]."""
    radiation_damping: Tuple[FloatArray, ...]
    """The radiation damping at each frequency, one (3, 3) array each [N s/m, N s, N m s]: B(omega)
    with potential flow, the modal Haskind matrix or zero for strip theory."""
    potential_flow: Optional[Dict[str, Any]]
    """With potential flow: the files' root, ULEN, members, frequency ranges, A(inf), .hst."""

    def to_json(self) -> Dict[str, Any]:
        """The CLI's ``rao --json`` document."""
        out: Dict[str, Any] = _document.to_json(self)
        return out


def rao(
    case: PlatformLike,
    *,
    omega: Optional[ArrayLike] = None,
    omega_from: Optional[float] = None,
    omega_to: Optional[float] = None,
    points: Optional[int] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    linear_damping: Optional[float] = None,
) -> Rao:
    """Linear RAOs of surge, heave, pitch and tendon tension of a planar case, with the drag
    linearised for a sea state (or a stated linear damping), and the response standard
    deviations in that sea state, as the CLI's ``tlp-surge rao``.

    Args:
        case: a :class:`Platform` or a case-file path of a planar case.
        omega: frequencies [rad/s] (a 1-D array-like), instead of the grid.
        omega_from: lowest grid frequency [rad/s] (the CLI's ``--omega-from``; default 0.05).
        omega_to: highest grid frequency [rad/s] (``--omega-to``; default 4).
        points: grid frequencies, from 2 to 100000 (default 200).
        hs: significant wave height [m] of the drag linearisation and the statistics
            (default: the case's [sea] hs_m). tp: peak period [s] (default the case's).
        linear_damping: drop the drag and use this fraction of critical damping on each DOF,
            in [0, 1) (not with hs, tp).

    Raises:
        InvalidParameterError: an invalid value or combination, not a planar case.
        TlpSurgeError: no equilibrium or a singular system.
    """
    w = None if omega is None else _check.array("omega", omega, ndim=1)
    d = _native.rao(
        _platform(case),
        omega=w,
        omega_from=_check.opt_real("omega_from", omega_from),
        omega_to=_check.opt_real("omega_to", omega_to),
        points=_check.opt_integer("points", points, 0, _check.U64_MAX),
        hs=_check.opt_real("hs", hs),
        tp=_check.opt_real("tp", tp),
        linear_damping=_check.opt_real("linear_damping", linear_damping),
    )
    out: Rao = _document.build(Rao, d)
    return out
