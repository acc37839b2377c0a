"""Error mapping: every invalid input raises InvalidParameterError (a ValueError and a
TlpSurgeError) where the CLI exits with status 2, failed computations raise TlpSurgeError (not a
ValueError) where the CLI exits with status 1, and the message is the CLI's."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, List

import pytest

import tlp_surge

CASE = str(Path(__file__).resolve().parents[3] / "cases" / "mit-nrel-5mw-tlp.toml")

# The flags whose Python keyword is not the flag's name (the table of flags in cases/README.md).
KEYWORDS = {"initial_amplitude": "amplitude", "wave_amplitude": "amplitude", "phase_seed": "seed", "study_seed": "seed"}

# (python call, CLI arguments); the CLI's exit status says which exception is expected.
CASES: List[Any] = [
    (lambda: tlp_surge.frequency(wn=-1, eps=0.5, amplitude=1), ["frequency", "--wn", "-1"]),
    (lambda: tlp_surge.frequency(wn=1, eps=0.5, amplitude=float("nan")), ["frequency", "--initial-amplitude", "NaN"]),
    (lambda: tlp_surge.frequency(wn=1, eps=-2, amplitude=1), ["frequency", "--eps", "-2"]),
    (lambda: tlp_surge.free(eps=-2, duration=10), ["free", "--eps", "-2", "--duration", "10"]),
    (lambda: tlp_surge.free(zeta=1.5), ["free", "--zeta", "1.5"]),
    (lambda: tlp_surge.free(wn=0), ["free", "--wn", "0"]),
    (lambda: tlp_surge.free(duration=-1), ["free", "--duration", "-1"]),
    (lambda: tlp_surge.free(output_dt=0), ["free", "--output-dt", "0"]),
    (lambda: tlp_surge.free(duration=0.02), ["free", "--duration", "0.02"]),
    (lambda: tlp_surge.free(dt=0, duration=10), ["free", "--dt", "0", "--duration", "10"]),
    (lambda: tlp_surge.free(rtol=-1, duration=10), ["free", "--rtol", "-1", "--duration", "10"]),
    (lambda: tlp_surge.free(methods=["rk5"]), ["free", "--method", "rk5"]),
    (lambda: tlp_surge.free(spectrum="fast"), ["free", "--spectrum", "fast"]),
    (lambda: tlp_surge.free(peaks=0, duration=10), ["free", "--peaks", "0", "--duration", "10"]),
    (
        lambda: tlp_surge.free(zeta=0.1, methods=["symplectic"], duration=10),
        ["free", "--zeta", "0.1", "--method", "symplectic", "--duration", "10"],
    ),
    (
        lambda: tlp_surge.forced(x0=1, methods=["hpm"], duration=10),
        ["forced", "--x0", "1", "--method", "hpm", "--duration", "10"],
    ),
    (
        lambda: tlp_surge.forced(alpha_min=5, alpha_max=6, methods=["hpm"], duration=10),
        ["forced", "--alpha-min", "5", "--alpha-max", "6", "--method", "hpm", "--duration", "10"],
    ),
    (
        lambda: tlp_surge.free(case=CASE, tendon="rigid"),
        ["free", "--case", CASE, "--tendon", "rigid"],
    ),
]


def _ids() -> List[str]:
    return [" ".join(args) for _, args in CASES]


@pytest.mark.parametrize("call,args", CASES, ids=_ids())
def test_error_equals_cli(cli, call: Callable[[], Any], args: List[str]) -> None:
    code, message = cli.error(*args)
    with pytest.raises(tlp_surge.TlpSurgeError) as e:
        call()
    got = str(e.value)
    assert got, "empty message"
    if got != message:
        # The CLI refuses many values while parsing its flags ("invalid --output-dt = 0: ..."),
        # before the library sees them; the binding gets the library's refusal, which names the
        # keyword instead ("invalid output_dt = 0: ..."). Either message must name the input.
        names = {a.lstrip("-").replace("-", "_") for a in args if a.startswith("--")}
        names |= {a.lstrip("-") for a in args if a.startswith("--")}
        names |= {KEYWORDS[n] for n in names if n in KEYWORDS}
        assert any(n in got for n in names), (got, message)
    if code == 2:
        assert isinstance(e.value, tlp_surge.InvalidParameterError)
        assert isinstance(e.value, ValueError)
    else:
        assert code == 1
        assert not isinstance(e.value, ValueError)


@pytest.mark.parametrize(
    "text,fragment",
    [
        ("tendons = 8\npretension_n = 1e6\n", "missing field"),
        ("tendons = 8\nfoo = 1\n", "unknown field `foo`"),
        ("tendons = 8\npretension_n = 1e6\ntendon_length_m = -1\nea_n = 1e9\nhull_mass_kg = 1e6\n", "tendon_length_m"),
        ("tendons = [", "TOML"),
    ],
)
def test_bad_case_file_equals_cli(cli, tmp_path, text: str, fragment: str) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text)
    code, message = cli.error("platform", str(path))
    with pytest.raises(tlp_surge.InvalidParameterError) as e:
        tlp_surge.Platform.from_toml(path)
    assert code == 2 and str(e.value) == message
    assert fragment.lower() in message.lower() or fragment in message


def test_checks_of_the_cli_spelled_in_python() -> None:
    # Where the check is the CLI's own, the message names the Python keyword instead of the flag.
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"ignore_damping=True"):
        tlp_surge.free(zeta=0.1, methods=["exact"])
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"invalid force = 0: .*tlp_surge.free"):
        tlp_surge.forced(force=0.0)
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"invalid alpha_min = -1: must be"):
        tlp_surge.forced(alpha_min=-1.0)
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"invalid alpha_max = 0.5: must be"):
        tlp_surge.forced(alpha_min=1.0, alpha_max=0.5)
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"`wn` cannot be given together"):
        tlp_surge.free(case=CASE, wn=1.0)
    with pytest.raises(tlp_surge.InvalidParameterError, match=r"`omega` cannot be given together"):
        tlp_surge.forced(case=CASE, omega=1.0)


def test_forced_platform_without_wave(cli, tmp_path) -> None:
    path = tmp_path / "nowave.toml"
    path.write_text(
        "tendons = 2\npretension_n = 1e6\ntendon_length_m = 100\nea_n = 1e8\nhull_mass_kg = 1e6\n"
    )
    code, message = cli.error("forced", "--case", str(path))
    with pytest.raises(tlp_surge.InvalidParameterError) as e:
        tlp_surge.forced(case=str(path))
    assert code == 2 and str(e.value) == message


def test_exception_hierarchy() -> None:
    assert issubclass(tlp_surge.InvalidParameterError, tlp_surge.TlpSurgeError)
    assert issubclass(tlp_surge.InvalidParameterError, ValueError)
    assert not issubclass(tlp_surge.TlpSurgeError, ValueError)
    assert tlp_surge.TlpSurgeError.__module__ == "tlp_surge"


def test_missing_case_file_is_file_not_found(cli) -> None:
    # An OSError (FileNotFoundError), not an invalid value; the message is the CLI's.
    code, message = cli.error("platform", "no/such/case.toml")
    with pytest.raises(FileNotFoundError) as e:
        tlp_surge.Platform.from_toml("no/such/case.toml")
    assert code == 2 and e.value.strerror == message
    assert e.value.filename == "no/such/case.toml" and e.value.errno == 2
