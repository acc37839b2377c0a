"""tlp_surge: nonlinear surge dynamics of tension leg platforms, from Rust.

The surge of a TLP reduces to a Duffing oscillator (Tabeshpour & Shoghi 2014, eq 4)::

    x'' + 2 zeta wn x' + wn^2 x + eps x^3 = f cos(W t)

This package binds the ``tlp-surge`` Rust library: the exact elliptic solution, the paper's
homotopy perturbation method (HPM), the linear solution, Heun, RK4, DOP853 and symplectic
integrators, spectral peaks, and real platforms with three tendon models.

Quick start::

    >>> import tlp_surge
    >>> f = tlp_surge.frequency(wn=1.0, eps=0.5, amplitude=1.0)
    >>> round(f.exact, 4), round(f.hpm, 4)       # rad/s: elliptic, eq (17)
    (1.1708, 1.1744)
    >>> run = tlp_surge.free(eps=0.5, amplitude=1.0, duration=100.0, methods=["exact", "rk4"])
    >>> run.methods["rk4"].x.dtype, run.methods["rk4"].x.shape
    (dtype('float64'), (10001,))

Conventions:

- Units are SI: t in s, x in m, v in m/s, a in m/s^2, forces in N, masses in kg. Every
  frequency is angular, in rad/s (never Hz). eps is per unit mass, in 1/(m^2 s^2); f in m/s^2.
- Spectral peak amplitudes are one-sided sinusoid amplitudes (A of A cos(w t)), not PSD values.
- Series are new, read-only ``float64`` numpy arrays. Results are frozen dataclasses and pickle.
- Long computations release the GIL, so threads (and Dask's threaded workers) run in parallel.
- :func:`response` traces the steady-state frequency-response curve by harmonic balance
  (continuation, Hill stability, folds, peaks, backbone).
- :func:`loads` gives regular-wave Morison loads on the fixed hull; :func:`sea` an irregular
  sea state (spectrum, record, loads, surge response and its series), as the CLI's --json.
- :func:`modes` and :func:`rao` give the planar (surge-heave-pitch) model's equilibrium,
  natural modes and linear RAOs; :func:`contour` an IFORM/ISORM environmental contour and
  :func:`extremes` short-term extremes in one sea state, :func:`assess` the design
  assessment: the CLI's ``--json`` documents
  (``to_json()`` gives them back bit for bit), vectors as numpy arrays.
- :func:`fatigue` runs the long-term tendon fatigue study; :func:`fatigue_sea_state` and
  :func:`fatigue_combine` split it into one task per sea state (Dask) and the reduction.
- Fatigue: stress ranges in MPa; :func:`rainflow` counts cycles (ASTM E1049), :func:`sn_curve`
  gives DNV-RP-C203:2016 curves, :func:`damage` sums Miner's rule, :func:`spectral_damage`
  evaluates narrow-band, Dirlik and Jiao-Moan damage of a stress PSD.
- Errors: ``TypeError`` for an argument of the wrong type, :class:`InvalidParameterError`
  (a :class:`ValueError`) for a bad value, both naming the keyword; :class:`TlpSurgeError` for
  failed computations, with the message the CLI prints; ``FileNotFoundError`` (an
  ``OSError``) for a case file that cannot be read. Results never hold NaN or infinities: a
  result that would is refused as an :class:`InvalidParameterError`.
- Ctrl-C: long calls (:func:`free`, :func:`forced`, :func:`response`, :func:`sea`,
  :func:`fatigue`, :func:`fatigue_sea_state`, :func:`modes`, :func:`rao`, :func:`contour`,
  :func:`extremes`) raise ``KeyboardInterrupt`` within about 50 ms.
  The fatigue study stops at its next record; the other calls have no stopping point, finish
  in a background thread and their result is dropped.
- Keywords and defaults are the CLI's: ``case=`` names a case file everywhere (``platform=``
  is a deprecated alias); :func:`response` and :func:`frequency` default as the CLI does.
"""

from __future__ import annotations

import math as _math
import os as _os
from dataclasses import dataclass as _dataclass
from dataclasses import field as _field
from typing import Any as _Any
from typing import Dict as _Dict
from typing import Iterable as _Iterable
from typing import List as _List
from typing import Mapping as _Mapping
from typing import Optional as _Optional
from typing import Tuple as _Tuple
from typing import TypeVar as _TypeVar
from typing import Union as _Union

import numpy as _np
from numpy.typing import ArrayLike as _ArrayLike
from numpy.typing import NDArray as _NDArray

from . import _check
from . import _native
from ._errors import InvalidParameterError, TlpSurgeError
from ._native import Hydro, Platform, SnCurve, Tendons
from ._extremes import Assessment, Contour, Extremes, assess, contour, extremes
from ._planar import Modes, Rao, modes, rao
from ._sea import Loads, SeaState, loads, sea
from ._study import FatigueStudy, fatigue, fatigue_combine, fatigue_sea_state

__all__ = [
    "__version__",
    "TlpSurgeError",
    "InvalidParameterError",
    "Frequencies",
    "Table1Row",
    "Peak",
    "Peaks",
    "Stats",
    "Term",
    "HpmSummary",
    "Settings",
    "PlatformSummary",
    "MethodResult",
    "Run",
    "Platform",
    "Tendons",
    "SnCurve",
    "Hydro",
    "Cycles",
    "SpectralDamage",
    "FrequencyResponse",
    "Fold",
    "ResponsePeak",
    "ConvergenceRow",
    "Sweep",
    "SweepJump",
    "Sweeps",
    "frequency",
    "table1",
    "free",
    "forced",
    "response",
    "loads",
    "sea",
    "Loads",
    "SeaState",
    "modes",
    "rao",
    "Modes",
    "Rao",
    "contour",
    "extremes",
    "Contour",
    "Extremes",
    "assess",
    "Assessment",
    "fatigue",
    "fatigue_sea_state",
    "fatigue_combine",
    "FatigueStudy",
    "rainflow",
    "sn_curve",
    "damage",
    "spectral_damage",
    "METHODS",
    "TENDON_MODELS",
]

__version__: str = _native.__version__

#: Method names, in the order results are reported.
METHODS: _Tuple[str, ...] = (
    "exact",
    "hpm",
    "linear",
    "heun",
    "rk4",
    "dop853",
    "symplectic",
    "yoshida4",
)

#: Tendon model names of :meth:`Platform.tendons` and the ``tendon`` argument.
TENDON_MODELS: _Tuple[str, ...] = ("paper", "geometric", "setdown")

_FloatArray = _NDArray[_np.float64]


@_dataclass(frozen=True)
class Frequencies:
    """Free-vibration frequencies [rad/s] of x'' + wn^2 x + eps x^3 = 0, x(0) = A, x'(0) = 0."""

    wn: float
    """Linear natural frequency [rad/s]."""
    eps: float
    """Cubic coefficient [1/(m^2 s^2)]."""
    amplitude: float
    """Initial amplitude A [m]."""
    exact: float
    """Exact frequency 2 pi / T from the complete elliptic integral [rad/s]."""
    hpm: float
    """The paper's HPM frequency alpha, eq (17) [rad/s]."""
    he: float
    """He's first-order HPM frequency sqrt(wn^2 + 3 eps A^2 / 4) [rad/s]."""
    lindstedt: float
    """Lindstedt-Poincare frequency wn + 3 eps A^2 / (8 wn) [rad/s]."""
    nonlinearity: float = _field(repr=False)
    """eps A^2 / wn^2 (dimensionless)."""
    hpm_error: float = _field(repr=False)
    """(hpm - exact) / exact."""
    he_error: float = _field(repr=False)
    """(he - exact) / exact."""
    lindstedt_error: float = _field(repr=False)
    """(lindstedt - exact) / exact."""


@_dataclass(frozen=True)
class Table1Row:
    """One row of the paper's Table 1 (wn = 1 rad/s), recomputed."""

    eps: float
    """Cubic coefficient [1/(m^2 s^2)]."""
    amplitude: float
    """Amplitude A [m]."""
    printed: float
    """alpha as printed in the paper [rad/s]."""
    alpha: float
    """alpha from eq (17), recomputed [rad/s]."""
    exact: float
    """Exact frequency [rad/s]."""
    he: float
    """He's classic HPM frequency [rad/s]."""
    alpha_error: float
    """(alpha - exact) / exact."""
    he_error: float
    """(he - exact) / exact."""


@_dataclass(frozen=True)
class Peak:
    """A spectral peak: angular frequency [rad/s] and one-sided amplitude (unit of the series)."""

    frequency: float
    amplitude: float


@_dataclass(frozen=True)
class Term:
    """A cosine term amplitude cos(frequency t): frequency [rad/s], amplitude [m]."""

    frequency: float
    amplitude: float


@_dataclass(frozen=True)
class Peaks:
    """Dominant spectral peaks, largest first: x [m], v [m/s], a [m/s^2] amplitudes."""

    displacement: _Tuple[Peak, ...]
    velocity: _Tuple[Peak, ...]
    acceleration: _Tuple[Peak, ...]


@_dataclass(frozen=True)
class Stats:
    """Integrator statistics."""

    steps: int
    """Steps attempted (accepted plus rejected)."""
    accepted_steps: int
    """Steps accepted."""
    rejected_steps: int
    """Steps rejected by the error control (0 for fixed-step methods)."""
    rhs_evaluations: int
    """Evaluations of the acceleration by the integrator's steps (as scipy's nfev counts them,
    without the rejected steps' final stage)."""
    dense_evaluations: int
    """Extra evaluations for DOP853's 7th-order dense output (0 for the other methods)."""
    output_evaluations: int
    """Evaluations of the acceleration at the output samples."""


@_dataclass(frozen=True)
class HpmSummary:
    """The HPM frequency and terms of the case."""

    alpha: float
    """Perturbed frequency alpha [rad/s]."""
    roots: _Tuple[float, ...]
    """Every real root of the forced frequency condition in the search interval [rad/s]
    (empty for free vibration)."""
    coefficients: _Tuple[Term, ...]
    """The response's cosine terms."""


@_dataclass(frozen=True)
class Settings:
    """The settings a run used."""

    duration: float
    """Length of the record [s]."""
    output_dt: float
    """Spacing of the output samples [s]."""
    dt: float
    """Fixed step of heun, rk4, symplectic, yoshida4 [s]."""
    rtol: float
    """Relative tolerance of dop853."""
    atol: float
    """Absolute tolerance of dop853 [m, m/s]."""
    spectrum: str
    """Spectral procedure: "accurate" or "paper"."""
    peaks: int
    """Peaks reported per quantity."""


@_dataclass(frozen=True)
class PlatformSummary:
    """The platform and tendon model of a run on a case file."""

    case: str
    """The case file (or ``<input>``)."""
    name: _Optional[str]
    """The case's name."""
    tendon_model: str
    """"paper", "geometric" or "setdown"."""
    mass: float
    """Mass Mst = hull + added [kg]."""
    k1: float
    """Linear stiffness [N/m]."""
    k3: float
    """Cubic stiffness [N/m^3]."""
    natural_period: float
    """Linear natural period [s]."""


@_dataclass(frozen=True, eq=False)
class MethodResult:
    """One method's response on the output grid and its spectral peaks."""

    name: str
    """The method (one of :data:`METHODS`)."""
    time: _FloatArray
    """Times t_k = k output_dt [s]."""
    x: _FloatArray
    """Displacement [m]."""
    v: _FloatArray
    """Velocity [m/s]."""
    a: _FloatArray
    """Acceleration [m/s^2]."""
    peaks: Peaks
    """Dominant spectral peaks of x, v and a."""
    stats: _Optional[Stats]
    """Integrator statistics (numerical methods only)."""
    notes: _Tuple[str, ...]
    """Caveats (damping ignored, cubic expansion of a tendon model used, ...)."""


@_dataclass(frozen=True, eq=False)
class Run:
    """All methods' results on one case (the CLI's ``free``/``forced`` ``--json`` document,
    with whole series instead of samples)."""

    kind: str
    """"free" or "forced"."""
    wn: float
    """Linear natural frequency [rad/s]."""
    eps: float
    """Cubic coefficient [1/(m^2 s^2)]."""
    zeta: float
    """Damping ratio."""
    force: float
    """Forcing amplitude per unit mass [m/s^2]."""
    omega: float
    """Forcing frequency [rad/s]."""
    x0: float
    """Initial displacement [m]."""
    v0: float
    """Initial velocity [m/s]."""
    settings: Settings
    methods: _Dict[str, MethodResult]
    """Results by method name, in the order of :data:`METHODS`."""
    hpm: _Optional[HpmSummary]
    """HPM details when HPM ran."""
    platform: _Optional[PlatformSummary]
    """The platform, for runs on a case file."""


def _frozen(a: _Any) -> _FloatArray:
    arr: _FloatArray = _np.asarray(a, dtype=_np.float64)
    arr.flags.writeable = False
    return arr


def _peaks(d: _Mapping[str, _Any]) -> Peaks:
    def conv(key: str) -> _Tuple[Peak, ...]:
        return tuple(Peak(float(f), float(a)) for f, a in d[key])

    return Peaks(conv("displacement"), conv("velocity"), conv("acceleration"))


def _run(d: _Mapping[str, _Any]) -> Run:
    methods: _Dict[str, MethodResult] = {}
    for name, m in d["methods"].items():
        st = m["stats"]
        methods[name] = MethodResult(
            name=name,
            time=_frozen(m["t"]),
            x=_frozen(m["x"]),
            v=_frozen(m["v"]),
            a=_frozen(m["a"]),
            peaks=_peaks(m["peaks"]),
            stats=None if st is None else Stats(**st),
            notes=tuple(m["notes"]),
        )
    h = d["hpm"]
    hpm = (
        None
        if h is None
        else HpmSummary(
            alpha=h["alpha"],
            roots=tuple(h["roots"]),
            coefficients=tuple(Term(f, a) for f, a in h["coefficients"]),
        )
    )
    p = d["platform"]
    c = d["case"]
    return Run(
        kind=d["kind"],
        settings=Settings(**d["settings"]),
        methods=methods,
        hpm=hpm,
        platform=None if p is None else PlatformSummary(**p),
        **c,
    )


def frequency(
    wn: _Optional[float] = None,
    eps: _Optional[float] = None,
    amplitude: _Optional[float] = None,
) -> Frequencies:
    """Free-vibration frequencies by every formula (the CLI's ``frequency``, with its defaults).

    Args:
        wn: linear natural frequency [rad/s], > 0 (default 1, the paper's case).
        eps: cubic coefficient [1/(m^2 s^2)] (negative: softening; default 0.5).
        amplitude: initial amplitude A [m] (x(0) = A, x'(0) = 0; default 1).

    Returns:
        The exact (elliptic), eq (17), He and Lindstedt frequencies [rad/s].

    Raises:
        InvalidParameterError: invalid wn, eps or A, or softening beyond the escape amplitude.
        TlpSurgeError: an HPM formula without a real root.
    """
    d = _native.frequency(
        _check.opt_real("wn", wn), _check.opt_real("eps", eps), _check.opt_real("amplitude", amplitude)
    )
    return _checked("frequency", Frequencies(**d), wn=wn, eps=eps, amplitude=amplitude)


def table1() -> _Tuple[Table1Row, ...]:
    """The paper's Table 1 (wn = 1 rad/s) recomputed beside the printed and exact values."""
    return tuple(Table1Row(**r) for r in _native.table1())


_PlatformLike = _Union[Platform, str, "_os.PathLike[str]"]


def _platform(p: _Optional[_PlatformLike]) -> _Optional[Platform]:
    if p is None or isinstance(p, Platform):
        return p
    if not isinstance(p, (str, _os.PathLike)):
        raise TypeError(
            f"case must be a Platform or a case-file path, not {type(p).__name__} ({p!r:.60})"
        )
    return Platform.from_toml(_os.fspath(p))


def _methods(methods: _Union[str, _Iterable[str], None]) -> _Optional[_List[str]]:
    if methods is None:
        return None
    return _check.strings("methods", methods)


_R = _TypeVar("_R")


def _checked(what: str, result: _R, **inputs: _Any) -> _R:
    """``result``, after checking that it holds no NaN or infinity."""
    _check.finite_result(what, result, {k: v for k, v in inputs.items() if v is not None})
    return result


def _run_args(
    dt: _Any, rtol: _Any, atol: _Any, duration: _Any, output_dt: _Any, spectrum: _Any, peaks: _Any,
    ignore_damping: _Any, tendon: _Any,
) -> _Dict[str, _Any]:
    return dict(
        dt=_check.real("dt", dt),
        rtol=_check.real("rtol", rtol),
        atol=_check.real("atol", atol),
        duration=_check.opt_real("duration", duration),
        output_dt=_check.opt_real("output_dt", output_dt),
        spectrum=_check.string("spectrum", spectrum),
        peaks=_check.integer("peaks", peaks, 1, 10_000),
        ignore_damping=_check.boolean("ignore_damping", ignore_damping),
        tendon=_check.opt_string("tendon", tendon, TENDON_MODELS),
    )


def free(
    *,
    wn: _Optional[float] = None,
    eps: _Optional[float] = None,
    amplitude: _Optional[float] = None,
    zeta: _Optional[float] = None,
    methods: _Union[str, _Iterable[str], None] = None,
    dt: float = 0.01,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    duration: _Optional[float] = None,
    output_dt: _Optional[float] = None,
    spectrum: str = "accurate",
    peaks: int = 3,
    ignore_damping: bool = False,
    case: _Optional[_PlatformLike] = None,
    tendon: _Optional[str] = None,
    platform: _Optional[_PlatformLike] = None,
) -> Run:
    """Free vibration x(0) = A, x'(0) = 0 by every method (the CLI's ``free``).

    Args:
        wn: linear natural frequency [rad/s], > 0 (default 1, the paper's case).
        eps: cubic coefficient [1/(m^2 s^2)] (default 0.5).
        amplitude: initial amplitude A [m] (default 1, or the case's ``amplitude_m``).
        zeta: damping ratio in [0, 1) (default 0, or the case's damping).
        methods: names from :data:`METHODS` (a list or "a,b"); default: all that apply
            (exact, HPM and the symplectic ones only without damping).
        dt: fixed step of heun, rk4, symplectic, yoshida4 [s].
        rtol: relative tolerance of dop853.
        atol: absolute tolerance of dop853 [m, m/s].
        duration: length of the record [s] (default 1000, or the case's ``duration_s``).
        output_dt: spacing of the output samples [s] (default 0.01, or ``output_dt_s``).
        spectrum: "accurate" (Hann, least-squares refined) or "paper" (largest bin).
        peaks: spectral peaks reported per quantity, >= 1.
        ignore_damping: run exact and HPM on a damped case by dropping the damping.
        case: a :class:`Platform` or a case-file path instead of wn/eps (SI units).
        tendon: tendon model of ``case``: "paper", "geometric" or "setdown" (default: setdown
            when the case gives ``waterplane_area_m2``, else geometric; the CLI's rule).
        platform: deprecated alias of ``case`` (DeprecationWarning).

    Raises:
        InvalidParameterError: an invalid value (the message names it and its range).
        TlpSurgeError: a method failed (the message names it).
    """
    case = _check.alias("case", case, "platform", platform)
    run = _run(
        _native.free(
            wn=_check.opt_real("wn", wn),
            eps=_check.opt_real("eps", eps),
            amplitude=_check.opt_real("amplitude", amplitude),
            zeta=_check.opt_real("zeta", zeta),
            methods=_methods(methods),
            platform=_platform(case),
            **_run_args(dt, rtol, atol, duration, output_dt, spectrum, peaks, ignore_damping, tendon),
        )
    )
    return _checked("free", run)


def forced(
    *,
    wn: _Optional[float] = None,
    eps: _Optional[float] = None,
    force: _Optional[float] = None,
    omega: _Optional[float] = None,
    x0: float = 0.0,
    v0: float = 0.0,
    zeta: _Optional[float] = None,
    alpha_min: _Optional[float] = None,
    alpha_max: _Optional[float] = None,
    methods: _Union[str, _Iterable[str], None] = None,
    dt: float = 0.01,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    duration: _Optional[float] = None,
    output_dt: _Optional[float] = None,
    spectrum: str = "accurate",
    peaks: int = 3,
    ignore_damping: bool = False,
    case: _Optional[_PlatformLike] = None,
    tendon: _Optional[str] = None,
    platform: _Optional[_PlatformLike] = None,
) -> Run:
    """Forced vibration x'' + 2 zeta wn x' + wn^2 x + eps x^3 = f cos(W t) from (x0, v0) by every
    method (the CLI's ``forced``).

    Args:
        wn: linear natural frequency [rad/s], > 0 (default 1).
        eps: cubic coefficient [1/(m^2 s^2)] (default 0.5).
        force: forcing amplitude per unit mass f [m/s^2], non-zero (default 1).
        omega: forcing frequency W [rad/s], > 0 (default 2).
        x0: initial displacement [m].
        v0: initial velocity [m/s].
        zeta: damping ratio in [0, 1) (default 0, or the case's damping).
        alpha_min: lower end of the HPM root search for alpha [rad/s].
        alpha_max: upper end of the HPM root search for alpha [rad/s].
        methods, dt, rtol, atol, duration, output_dt, spectrum, peaks, ignore_damping,
        case, tendon: as in :func:`free`; a case needs a ``[wave]`` table.
        platform: deprecated alias of ``case`` (DeprecationWarning).

    Raises:
        InvalidParameterError: an invalid value (the message names it and its range).
        TlpSurgeError: a method failed (e.g. no HPM root in the search interval).
    """
    case = _check.alias("case", case, "platform", platform)
    run = _run(
        _native.forced(
            wn=_check.opt_real("wn", wn),
            eps=_check.opt_real("eps", eps),
            force=_check.opt_real("force", force),
            omega=_check.opt_real("omega", omega),
            x0=_check.real("x0", x0),
            v0=_check.real("v0", v0),
            zeta=_check.opt_real("zeta", zeta),
            alpha_min=_check.opt_real("alpha_min", alpha_min),
            alpha_max=_check.opt_real("alpha_max", alpha_max),
            methods=_methods(methods),
            platform=_platform(case),
            **_run_args(dt, rtol, atol, duration, output_dt, spectrum, peaks, ignore_damping, tendon),
        )
    )
    return _checked("forced", run)


@_dataclass(frozen=True, eq=False)
class Cycles:
    """Rainflow cycles in extraction order (ASTM E1049-85 5.4.4) and their summary."""

    range: _FloatArray
    """Range |a - b| of each cycle (unit of the series, e.g. MPa)."""
    mean: _FloatArray
    """Mean (a + b) / 2 of each cycle (unit of the series)."""
    count: _FloatArray
    """1 for a full cycle, 0.5 for a half cycle."""
    samples: int
    """Samples of the series counted."""
    residue: str
    """"half" or "repeat"."""
    total_cycles: float
    """Sum of the counts."""
    full_cycles: int
    """Number of full cycles."""
    half_cycles: int
    """Number of half cycles."""
    max_range: float
    """Largest range (0 without cycles)."""
    range_count_sum: float
    """Sum of range x count, in extraction order."""


@_dataclass(frozen=True)
class SpectralDamage:
    """Fatigue damage of a stress PSD over a duration, by three methods, and the PSD's moments."""

    m0: float
    """Variance [MPa^2]."""
    m1: float
    """First moment [MPa^2 rad/s]."""
    m2: float
    """Second moment [MPa^2 (rad/s)^2]."""
    m4: float
    """Fourth moment [MPa^2 (rad/s)^4]."""
    nu0_hz: float
    """Mean zero up-crossing rate [Hz]."""
    nu_p_hz: float
    """Peak rate [Hz]."""
    irregularity: float
    """Irregularity factor m2 / sqrt(m0 m4)."""
    jiao_moan_split_rad_s: _Optional[float]
    """Split frequency the Jiao-Moan method used [rad/s] (None: unimodal)."""
    narrow_band: float
    """Narrow-band (Rayleigh) damage."""
    dirlik: float
    """Dirlik's damage."""
    jiao_moan: float
    """Jiao-Moan bimodal damage."""


def rainflow(series: _ArrayLike, residue: str = "half") -> Cycles:
    """Rainflow-counts a series (the CLI's ``rainflow``; ASTM E1049-85 5.4.4 on exact values).

    Args:
        series: the load or stress history (a 1-D array-like of floats).
        residue: "half" (each open range at the end is a half cycle, the ASTM default) or
            "repeat" (the record is one period of a periodic load: the residue closes into
            full cycles).

    Raises:
        InvalidParameterError: an empty series, a non-finite value, a series that is not 1-D,
            an unknown residue.
    """
    d = _native.rainflow(
        _check.array("series", series, ndim=1),
        residue=_check.string("residue", residue, ("half", "repeat")),
    )
    c = Cycles(
        range=_frozen(d.pop("range")),
        mean=_frozen(d.pop("mean")),
        count=_frozen(d.pop("count")),
        **d,
    )
    return _checked("rainflow", c)


def sn_curve(name: str, thickness_mm: _Optional[float] = None) -> SnCurve:
    """An S-N curve by name (the CLI's ``sn --sn``): ``DNV-RP-C203:2016:<detail>:<air|
    seawater-cp|free-corrosion>``, or custom ``m=3,log_a=12.164`` or
    ``m1=..,log_a1=..,m2=..,log_a2=..,n_switch=..``; ``thickness_mm`` [mm] applies the
    thickness correction (t / t_ref)^k above t_ref. Stress ranges in MPa.

    Raises:
        InvalidParameterError: an unknown or malformed name, an invalid thickness.
    """
    return SnCurve(_check.string("name", name), _check.opt_real("thickness_mm", thickness_mm))


def _curve(curve: _Union[SnCurve, str]) -> SnCurve:
    if isinstance(curve, SnCurve):
        return curve
    try:
        return SnCurve(_check.string("curve", curve))
    except InvalidParameterError as e:
        raise InvalidParameterError(str(e).replace("invalid name =", "invalid curve =", 1)) from None


def damage(
    cycles: _Union[Cycles, _ArrayLike],
    curve: _Union[SnCurve, str],
    counts: _Optional[_ArrayLike] = None,
) -> float:
    """Miner damage sum(count / N(range)) of rainflow cycles on an S-N curve.

    Args:
        cycles: a :class:`Cycles` from :func:`rainflow`, or stress ranges [MPa].
        curve: an :class:`SnCurve` or its name.
        counts: cycle counts of the ranges (default 1 each); not with a :class:`Cycles`.

    Raises:
        InvalidParameterError: negative or non-finite ranges or counts, mismatched lengths.
    """
    c = _curve(curve)
    if isinstance(cycles, Cycles):
        if counts is not None:
            raise InvalidParameterError("counts cannot be given with a Cycles result")
        return _checked("damage", _native.damage(cycles.range, cycles.count, c))
    ranges = _check.array("cycles", cycles, ndim=1)
    n = _np.ones_like(ranges) if counts is None else _check.array("counts", counts, ndim=1)
    return _checked("damage", _native.damage(ranges, n, c))


def spectral_damage(
    omega: _ArrayLike,
    psd: _ArrayLike,
    curve: _Union[SnCurve, str],
    duration: float,
    split: _Optional[float] = None,
) -> SpectralDamage:
    """Spectral fatigue damage of a one-sided stress PSD (the CLI's ``damage``).

    Args:
        omega: angular frequencies [rad/s], strictly increasing.
        psd: one-sided stress PSD S(omega) [MPa^2 s/rad] (m0 = integral of S d omega).
        curve: an :class:`SnCurve` or its name.
        duration: exposure time [s], > 0.
        split: Jiao-Moan split frequency [rad/s] (default: the lowest S between the two largest
            peaks).

    Raises:
        InvalidParameterError: an invalid table, duration or split.
    """
    d = _native.spectral_damage(
        _check.array("omega", omega, ndim=1),
        _check.array("psd", psd, ndim=1),
        _curve(curve),
        _check.real("duration", duration),
        split=_check.opt_real("split", split),
    )
    return _checked("spectral_damage", SpectralDamage(**d))


@_dataclass(frozen=True)
class Fold:
    """A fold (turning point in W) of a frequency-response curve: where a sweep jumps."""

    omega: float
    """Fold frequency [rad/s]."""
    amp1: float
    """First-harmonic amplitude at the fold [m]."""
    max_abs_x: float
    """max|x| at the fold [m]."""
    sweep: str
    """The sweep that jumps here: "up" or "down"."""
    jump_to: _Optional[_Tuple[float, float]]
    """(amp1, max|x|) [m] on the branch the response lands on, when found."""


@_dataclass(frozen=True)
class ResponsePeak:
    """The peak of a frequency-response curve."""

    omega: float
    """Frequency of the peak [rad/s]."""
    max_abs_x: float
    """max|x| there [m]."""
    amp1: float
    """First-harmonic amplitude there [m]."""


@_dataclass(frozen=True)
class ConvergenceRow:
    """One row of the ``harmonics="auto"`` convergence table."""

    harmonics: int
    """H."""
    change: float
    """Largest change of amp1 and max|x| from H - 2 [m] (at the folds, the peaks and along the
    curve; at the peaks only when ``comparable`` is false)."""
    comparable: bool
    """False when the curves at H and H - 2 differ in their folds (H is then not converged)."""


@_dataclass(frozen=True, eq=False)
class Sweep:
    """One quasi-static time-domain sweep (DOP853), in sweep order."""

    omega: _FloatArray
    """Forcing frequency [rad/s]."""
    amp1: _FloatArray
    """First-harmonic amplitude of the steady state [m]."""
    max_abs_x: _FloatArray
    """max|x| of the steady state [m]."""
    periods: _NDArray[_np.int64]
    """Periods integrated at each frequency."""
    steady_change: _FloatArray
    """Change |dx| + |dv| / W of the state over the last period integrated [m]."""
    steady: _NDArray[_np.bool_]
    """Whether the change met :attr:`Sweeps.steady_tolerance` within ``max_periods``."""


@_dataclass(frozen=True)
class SweepJump:
    """Where a sweep jumps."""

    direction: str
    """"up" or "down"."""
    from_omega: float
    """Last frequency before the jump [rad/s]."""
    to_omega: float
    """First frequency after it [rad/s]."""


@_dataclass(frozen=True, eq=False)
class Sweeps:
    """The up and down sweeps, their jumps and how steady they were (the CLI's ``sweeps``)."""

    up: Sweep
    """W0 to W1."""
    down: Sweep
    """W1 to W0."""
    jumps: _Tuple[SweepJump, ...]
    """The jumps of both sweeps."""
    steady_tolerance: float
    """Steady when the change over one period is at most this [m]."""
    steady_tol: float
    """The same relative to the amplitude scale f / (c wn) [-]."""
    max_periods: int
    """Most periods integrated per frequency."""
    unsteady: int
    """Frequencies that did not settle within ``max_periods`` (flagged in ``steady``)."""


@_dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """A steady-state frequency-response curve by harmonic balance, in continuation order."""

    harmonics: int
    """Harmonics H used."""
    parity: str
    """"odd" (odd harmonics only) or "all"."""
    samples_per_period: int
    """AFT samples per period."""
    omega: _FloatArray
    """Forcing frequency W of each point [rad/s]."""
    amp1: _FloatArray
    """First-harmonic amplitude sqrt(a1^2 + b1^2) [m]."""
    max_abs_x: _FloatArray
    """max over t of |x(t)| [m]."""
    x0: _FloatArray
    """Displacement of the periodic orbit at t = 0 [m]."""
    v0: _FloatArray
    """Velocity of the periodic orbit at t = 0 [m/s]."""
    stable: _NDArray[_np.bool_]
    """Both Floquet multipliers |mu| <= 1 + 1e-9 (Hill's method)."""
    multipliers: _FloatArray
    """Multipliers, shape (n, 2, 2): [point, multiplier (largest modulus first), (re, im)]."""
    folds: _Tuple[Fold, ...]
    """The folds along the curve."""
    peak: ResponsePeak
    """The peak of max|x|."""
    peak_amp1: ResponsePeak
    """The peak of amp1."""
    backbone_omega: _FloatArray
    """Backbone: free-vibration frequency by harmonic balance [rad/s]."""
    backbone_amplitude: _FloatArray
    """Backbone: amplitude max|x| [m]."""
    backbone_omega_exact: _FloatArray
    """Backbone: the exact free-vibration frequency [rad/s]."""
    max_floquet_difference: _Optional[float]
    """Largest |mu_Hill - mu_Floquet| over the curve, when checked."""
    stats: _Tuple[int, int, int]
    """Continuation (accepted steps, rejected steps, Newton iterations)."""
    convergence: _Tuple[ConvergenceRow, ...]
    """The convergence table of ``harmonics="auto"`` (empty for a fixed H)."""
    tol: _Optional[float]
    """The tolerance of ``harmonics="auto"`` [m] (None for a fixed H)."""
    sweeps: _Optional[Sweeps]
    """The time-domain sweeps (``sweep=True``), else None."""


def response(
    *,
    wn: _Optional[float] = None,
    eps: _Optional[float] = None,
    zeta: _Optional[float] = None,
    force: _Optional[float] = None,
    omega_from: float = 0.5,
    omega_to: float = 3.5,
    harmonics: _Union[int, str, None] = None,
    tol: _Optional[float] = None,
    parity: str = "odd",
    oversampling: _Optional[int] = None,
    backbone_points: int = 60,
    floquet_check: bool = True,
    sweep: bool = False,
    case: _Optional[_PlatformLike] = None,
    tendon: _Optional[str] = None,
    platform: _Optional[_PlatformLike] = None,
) -> FrequencyResponse:
    """The steady-state frequency-response curve of x'' + 2 zeta wn x' + g(x) = f cos(W t) by
    harmonic balance with pseudo-arclength continuation in W.

    Args:
        wn: linear natural frequency [rad/s] (default 1).
        eps: cubic coefficient [1/(m^2 s^2)] (default 0.5).
        zeta: damping ratio in [0, 1) (default 0, as the CLI's ``response``; with a case, its
            damping ratio). Undamped curves go to infinity along the backbone: give a zeta > 0
            for a curve through the resonance.
        force: forcing amplitude per unit mass f [m/s^2], non-zero (default 1).
        omega_from: start frequency W0 [rad/s], > 0.
        omega_to: end frequency W1 [rad/s], > W0.
        harmonics: H, an odd integer in [1, 99] for parity "odd", any in [1, 99] for "all";
            or "auto" (the default, as the CLI's): raise H (by 2 for "odd") until the
            amplitudes at the folds, the peaks and along the curve change by at most ``tol``
            max(1, peak max|x|) from H - 2 (at most H = 41), and report the table in
            ``convergence``.
        tol: the tolerance of ``harmonics="auto"`` [m], > 0 (default 1e-10, as the CLI's).
        parity: "odd" (odd harmonics only) or "all".
        oversampling: AFT oversampling factor (default 1 for the cubic, exact; 4 for a
            platform's non-polynomial tendon force).
        backbone_points: backbone points (0: none).
        floquet_check: check every point's Hill multipliers against a Floquet integration.
        sweep: also run quasi-static up and down sweeps in the time domain (DOP853), refined
            near the folds, and report the jumps (``sweeps``).
        case: a :class:`Platform` or case-file path (its exact tendon force, its wave force
            F / M and damping) instead of wn/eps/force.
        tendon: tendon model of ``case``.
        platform: deprecated alias of ``case`` (DeprecationWarning).

    The defaults are the library's (``tlp_surge::defaults``), the ones the CLI's ``response``
    uses.

    Raises:
        InvalidParameterError: an invalid value.
        TlpSurgeError: the continuation or Newton's method failed, or ``harmonics="auto"``
            did not meet ``tol`` by H = 41.
    """
    case = _check.alias("case", case, "platform", platform)
    w0 = _check.real("omega_from", omega_from)
    w1 = _check.real("omega_to", omega_to)
    if not (_math.isfinite(w0) and w0 > 0.0):
        raise InvalidParameterError(
            f"invalid omega_from = {_check.num(w0)}: must be a finite number > 0 rad/s"
        )
    if not (_math.isfinite(w1) and w1 > w0):
        raise InvalidParameterError(
            f"invalid omega_to = {_check.num(w1)}: must be finite and > omega_from = "
            f"{_check.num(w0)} rad/s"
        )
    if harmonics is not None and not isinstance(harmonics, str):
        harmonics = _check.integer("harmonics", harmonics, 1, 99)
    d = _native.response(
        wn=_check.opt_real("wn", wn),
        eps=_check.opt_real("eps", eps),
        zeta=_check.opt_real("zeta", zeta),
        force=_check.opt_real("force", force),
        omega_from=w0,
        omega_to=w1,
        harmonics=harmonics,
        tol=_tol(tol),
        parity=_check.string("parity", parity, ("odd", "all")),
        oversampling=_check.opt_integer("oversampling", oversampling, 1, 64),
        backbone_points=_check.integer("backbone_points", backbone_points, 0, 100_000),
        floquet_check=_check.boolean("floquet_check", floquet_check),
        sweep=_check.boolean("sweep", sweep),
        platform=_platform(case),
        tendon=_check.opt_string("tendon", tendon, TENDON_MODELS),
    )
    arrays: _Dict[str, _Any] = {
        k: _frozen(d.pop(k))
        for k in (
            "omega",
            "amp1",
            "max_abs_x",
            "x0",
            "v0",
            "multipliers",
            "backbone_omega",
            "backbone_amplitude",
            "backbone_omega_exact",
        )
    }
    stable = _np.asarray(d.pop("stable"), dtype=_np.bool_)
    stable.flags.writeable = False
    sw = d.pop("sweeps")
    r = FrequencyResponse(
        stable=stable,
        convergence=tuple(ConvergenceRow(*r) for r in d.pop("convergence")),
        sweeps=None if sw is None else _sweeps(sw),
        folds=tuple(Fold(**f) for f in d.pop("folds")),
        peak=ResponsePeak(*d.pop("peak")),
        peak_amp1=ResponsePeak(*d.pop("peak_amp1")),
        stats=tuple(d.pop("stats")),
        **arrays,
        **d,
    )
    return _checked("response", r)


def _tol(tol: _Any) -> _Optional[float]:
    t = _check.opt_real("tol", tol)
    if t is not None and not (_math.isfinite(t) and t > 0.0):
        raise InvalidParameterError(f"invalid tol = {_check.num(t)}: must be a finite number > 0 (m)")
    return t


def _sweep(d: _Dict[str, _Any]) -> Sweep:
    fields: _Dict[str, _Any] = {}
    for k in ("omega", "amp1", "max_abs_x", "steady_change", "periods", "steady"):
        a = _np.asarray(d[k])
        a.flags.writeable = False
        fields[k] = a
    return Sweep(**fields)


def _sweeps(d: _Dict[str, _Any]) -> Sweeps:
    return Sweeps(
        up=_sweep(d["up"]),
        down=_sweep(d["down"]),
        jumps=tuple(SweepJump(*j) for j in d["jumps"]),
        steady_tolerance=d["steady_tolerance"],
        steady_tol=d["steady_tol"],
        max_periods=d["max_periods"],
        unsteady=d["unsteady"],
    )


# `from __future__ import annotations` binds the name `annotations` here: not part of the API.
del annotations


def __dir__() -> _List[str]:
    """The public API (:data:`__all__`) and the module's dunder attributes: the private
    imports and helpers (``_np``, ``_check``, ...) stay out of ``dir(tlp_surge)``."""
    dunders = {n for n in globals() if n.startswith("__") and n.endswith("__")}
    return sorted(set(__all__) | dunders)
