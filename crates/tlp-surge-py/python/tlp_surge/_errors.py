"""Exceptions raised by tlp_surge.

The extension module raises these classes by name; the message is the one the ``tlp-surge`` CLI
prints after ``error: `` for the same input (where a check is the CLI's own, the flag is spelled
as the Python keyword: ``methods`` for ``--method``, ``ignore_damping=True`` for
``--ignore-damping``).
"""

from __future__ import annotations

__all__ = ["TlpSurgeError", "InvalidParameterError"]


class TlpSurgeError(Exception):
    """Base class of every tlp_surge error; raised as such when a computation fails
    (the CLI's exit status 1), e.g. no HPM root continuing from wn, step-size underflow."""


class InvalidParameterError(TlpSurgeError, ValueError):
    """A parameter outside its valid range, an unknown name, or a rejected case file
    (the CLI's exit status 2). The message names the parameter, its value and the valid range."""


# Shown as tlp_surge.TlpSurgeError in tracebacks, where users import them from.
TlpSurgeError.__module__ = "tlp_surge"
InvalidParameterError.__module__ = "tlp_surge"
