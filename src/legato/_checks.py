"""Checks of user input shared by the Python side (commands, disturbances, noise, scenarios,
runs): one definition each, typed errors that name the field, what was expected and what came."""

from __future__ import annotations

import dataclasses
import math

from legato.errors import InvalidParameterError, UnknownNameError

__all__ = ["is_number", "check_number", "from_dict"]


def is_number(v) -> bool:
    """An int or a float, finite (a bool is no number here)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_number(v, what: str, low: float | None = None, strict: bool = False, unit: str = "") -> float:
    """v as a float: finite, and >= low (> low when strict); InvalidParameterError otherwise."""
    ok = is_number(v) and (low is None or (v > low if strict else v >= low))
    if not ok:
        bound = "" if low is None else f" {'>' if strict else '>='} {low:g}"
        raise InvalidParameterError(f"{what} must be a finite number{bound}{' ' + unit if unit else ''}, got {v!r}")
    return float(v)


def from_dict(cls, entry, where: str, required: tuple = ()):
    """An instance of the dataclass `cls` from a mapping, every key checked: unknown keys are an
    UnknownNameError, missing required ones and the class's own checks an InvalidParameterError,
    each message prefixed with `where`."""
    fields = [f.name for f in dataclasses.fields(cls)]
    if not isinstance(entry, dict):
        raise InvalidParameterError(f"{where} must be a table of keys ({', '.join(fields[:4])}, ...), got {entry!r}")
    unknown = set(entry) - set(fields)
    if unknown:
        raise UnknownNameError(f"{where} has unknown keys {sorted(unknown)}; known keys are {sorted(fields)}")
    missing = [k for k in required if k not in entry]
    if missing:
        raise InvalidParameterError(f"{where} has no {', '.join(repr(k) for k in missing)}")
    try:
        return cls(**entry)
    except InvalidParameterError as exc:
        raise InvalidParameterError(f"{where}: {exc}") from None
