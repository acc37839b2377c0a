# Types of the extension module tlp_surge._native (crates/tlp-surge-py/src). Checked against the
# built module by mypy's stubtest (tests/test_typing.py). Users call the wrappers in
# tlp_surge/__init__.py, which turn these dicts into dataclasses.
from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union, final, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "Platform",
    "assess",
    "SnCurve",
    "Hydro",
    "Tendons",
    "__version__",
    "contour",
    "damage",
    "extremes",
    "fatigue",
    "fatigue_combine",
    "fatigue_sea_state",
    "forced",
    "free",
    "frequency",
    "loads",
    "modes",
    "rainflow",
    "rao",
    "response",
    "sea",
    "spectral_damage",
    "table1",
]
__version__: str

def frequency(
    wn: Optional[float] = None, eps: Optional[float] = None, amplitude: Optional[float] = None
) -> Dict[str, float]: ...
def table1() -> List[Dict[str, float]]: ...
def free(
    *,
    wn: Optional[float] = None,
    eps: Optional[float] = None,
    amplitude: Optional[float] = None,
    zeta: Optional[float] = None,
    methods: Optional[List[str]] = None,
    dt: float = 0.01,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    duration: Optional[float] = None,
    output_dt: Optional[float] = None,
    spectrum: str = "accurate",
    peaks: int = 3,
    ignore_damping: bool = False,
    platform: Optional[Platform] = None,
    tendon: Optional[str] = None,
) -> Dict[str, Any]: ...
def forced(
    *,
    wn: Optional[float] = None,
    eps: Optional[float] = None,
    force: Optional[float] = None,
    omega: Optional[float] = None,
    x0: float = 0.0,
    v0: float = 0.0,
    zeta: Optional[float] = None,
    alpha_min: Optional[float] = None,
    alpha_max: Optional[float] = None,
    methods: Optional[List[str]] = None,
    dt: float = 0.01,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    duration: Optional[float] = None,
    output_dt: Optional[float] = None,
    spectrum: str = "accurate",
    peaks: int = 3,
    ignore_damping: bool = False,
    platform: Optional[Platform] = None,
    tendon: Optional[str] = None,
) -> Dict[str, Any]: ...

@final
class Platform:
    """A platform case file: the validated platform and its [analysis] settings."""

    @staticmethod
    def from_toml(path: Union[str, PathLike[str]]) -> Platform: ...
    @staticmethod
    def from_toml_str(text: str, origin: Optional[str] = None) -> Platform: ...
    def __reduce__(self) -> Tuple[Any, Tuple[str, str]]: ...
    @property
    def name(self) -> Optional[str]: ...
    @property
    def origin(self) -> str: ...
    @property
    def mass_kg(self) -> float: ...
    @property
    def hull_mass_kg(self) -> float: ...
    @property
    def added_mass_kg(self) -> float: ...
    @property
    def tendon_count(self) -> int: ...
    @property
    def pretension_n(self) -> float: ...
    @property
    def tendon_length_m(self) -> float: ...
    @property
    def ea_n(self) -> float: ...
    @property
    def waterplane_stiffness_n_m(self) -> Optional[float]: ...
    @property
    def natural_frequency_rad_s(self) -> float: ...
    @property
    def natural_period_s(self) -> float: ...
    @property
    def damping_ratio(self) -> float: ...
    @property
    def amplitude_m(self) -> Optional[float]: ...
    @property
    def duration_s(self) -> Optional[float]: ...
    @property
    def output_dt_s(self) -> Optional[float]: ...
    def models(self) -> List[str]: ...
    def tendons(self, model: Optional[str] = None) -> Tendons: ...
    def duffing(self, model: Optional[str] = None) -> Dict[str, float]: ...

@final
class Tendons:
    """A platform's tendons under one model; forces in N, offsets in m."""

    @property
    def model(self) -> str: ...
    @property
    def k1(self) -> float: ...
    @property
    def k3(self) -> float: ...
    @property
    def setdown_coefficient(self) -> float: ...
    @overload
    def force(self, x: float) -> float: ...
    @overload
    def force(self, x: ArrayLike) -> NDArray[np.float64]: ...
    @overload
    def tension(self, x: float) -> float: ...
    @overload
    def tension(self, x: ArrayLike) -> NDArray[np.float64]: ...
    @overload
    def setdown(self, x: float) -> float: ...
    @overload
    def setdown(self, x: ArrayLike) -> NDArray[np.float64]: ...
    @overload
    def stiffness(self, x: float) -> float: ...
    @overload
    def stiffness(self, x: ArrayLike) -> NDArray[np.float64]: ...
    @overload
    def potential(self, x: float) -> float: ...
    @overload
    def potential(self, x: ArrayLike) -> NDArray[np.float64]: ...

def response(
    *,
    wn: Optional[float] = None,
    eps: Optional[float] = None,
    zeta: Optional[float] = None,
    force: Optional[float] = None,
    omega_from: float = 0.5,
    omega_to: float = 3.5,
    harmonics: Union[int, str, None] = None,
    tol: Optional[float] = None,
    parity: str = "odd",
    oversampling: Optional[int] = None,
    backbone_points: int = 60,
    floquet_check: bool = True,
    sweep: bool = False,
    platform: Optional[Platform] = None,
    tendon: Optional[str] = None,
) -> Dict[str, Any]: ...
def loads(platform: Platform, *, omega: float, amplitude: float) -> Dict[str, Any]: ...
def sea(
    platform: Platform,
    *,
    tendon: Optional[str] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    spectrum: Optional[str] = None,
    gamma: Optional[str] = None,
    renormalise: bool = False,
    duration: Optional[float] = None,
    dt: Optional[float] = None,
    omega_max: Optional[float] = None,
    seed: Optional[int] = None,
    phases: Optional[NDArray[np.float64]] = None,
    amplitudes: Optional[str] = None,
    transient: Optional[float] = None,
    response: bool = True,
    model: Optional[str] = None,
) -> Dict[str, Any]: ...
def modes(platform: Platform) -> Dict[str, Any]: ...
def rao(
    platform: Platform,
    *,
    omega: Optional[NDArray[np.float64]] = None,
    omega_from: Optional[float] = None,
    omega_to: Optional[float] = None,
    points: Optional[int] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    linear_damping: Optional[float] = None,
) -> Dict[str, Any]: ...
def contour(
    *,
    return_period: float,
    state_hours: float = 3.0,
    method: str = "iform",
    points: int = 72,
    gamma: str = "dnv",
    model: Optional[str] = None,
    hs_weibull: Optional[Sequence[float]] = None,
    tz_lognormal: Optional[Sequence[float]] = None,
    fit: Optional[str] = None,
    fit_text: Optional[str] = None,
    fit_period: Optional[str] = None,
    platform: Optional[Platform] = None,
    worst: int = 3,
    seeds: int = 10,
    quantile: float = 0.9,
    tendon: Optional[str] = None,
) -> Dict[str, Any]: ...
def extremes(
    platform: Platform,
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
) -> Dict[str, Any]: ...
def assess(
    platform: Platform,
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
    scatter: Optional[List[Tuple[float, float, float]]] = None,
) -> Dict[str, Any]: ...
def fatigue(
    platform: Platform,
    *,
    tendon: Optional[str] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    scatter: Optional[List[Tuple[float, float, float]]] = None,
    seeds: int = 10,
    duration: Optional[float] = None,
    sn: Optional[str] = None,
    dff: Optional[float] = None,
    threads: Optional[int] = None,
    seed: int = 1,
    model: str = "surge",
) -> Dict[str, Any]: ...
def fatigue_sea_state(
    platform: Platform,
    index: int,
    *,
    tendon: Optional[str] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    scatter: Optional[List[Tuple[float, float, float]]] = None,
    seeds: int = 10,
    duration: Optional[float] = None,
    sn: Optional[str] = None,
    dff: Optional[float] = None,
    threads: Optional[int] = None,
    seed: int = 1,
) -> List[Dict[str, Any]]: ...
def fatigue_combine(
    platform: Platform,
    tasks: List[Dict[str, Any]],
    *,
    tendon: Optional[str] = None,
    hs: Optional[float] = None,
    tp: Optional[float] = None,
    scatter: Optional[List[Tuple[float, float, float]]] = None,
    seeds: int = 10,
    duration: Optional[float] = None,
    sn: Optional[str] = None,
    dff: Optional[float] = None,
    seed: int = 1,
) -> Dict[str, Any]: ...
def rainflow(series: ArrayLike, residue: str = "half") -> Dict[str, Any]: ...
def damage(ranges: ArrayLike, counts: ArrayLike, curve: SnCurve) -> float: ...
def spectral_damage(
    omega: ArrayLike,
    psd: ArrayLike,
    curve: SnCurve,
    duration: float,
    split: Optional[float] = None,
) -> Dict[str, Any]: ...
@final
class Hydro:
    """Potential-flow hydrodynamics from WAMIT-format files (`root.1`, `root.3`, `root.hst`)."""

    @staticmethod
    def from_wamit(root: Union[str, PathLike[str]], ulen: float = 1.0, rho: float = 1025.0, g: float = 9.81) -> Hydro: ...
    @property
    def ulen(self) -> float: ...
    @property
    def omega(self) -> NDArray[np.float64]: ...
    @property
    def added_mass(self) -> NDArray[np.float64]: ...
    @property
    def radiation_damping(self) -> NDArray[np.float64]: ...
    @property
    def added_mass_infinite(self) -> NDArray[np.float64]: ...
    @property
    def added_mass_zero(self) -> Optional[NDArray[np.float64]]: ...
    @property
    def excitation_omega(self) -> NDArray[np.float64]: ...
    @property
    def excitation(self) -> NDArray[np.complex128]: ...
    @property
    def hydrostatic_stiffness(self) -> NDArray[np.float64]: ...

@final
class SnCurve:
    """An S-N curve (DNV-RP-C203:2016 by name, or custom), with its thickness correction."""

    def __new__(cls, name: str, thickness_mm: Optional[float] = None) -> SnCurve: ...
    def __getnewargs__(self) -> Tuple[str, Optional[float]]: ...
    @property
    def name(self) -> str: ...
    @property
    def m1(self) -> float: ...
    @property
    def log_a1(self) -> float: ...
    @property
    def m2(self) -> Optional[float]: ...
    @property
    def log_a2(self) -> Optional[float]: ...
    @property
    def log_a2_printed(self) -> Optional[float]: ...
    @property
    def n_switch(self) -> Optional[float]: ...
    @property
    def knee_mpa(self) -> Optional[float]: ...
    @property
    def thickness_factor(self) -> float: ...
    @overload
    def cycles(self, stress: float) -> float: ...
    @overload
    def cycles(self, stress: ArrayLike) -> NDArray[np.float64]: ...
