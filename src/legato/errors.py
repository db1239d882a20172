"""Legato's exceptions: one root, :class:`LegatoError`, raised by the C++ core and by Python."""
from legato._core import (  # noqa: F401
    DimensionError,
    InvalidParameterError,
    LegatoError,
    ModelError,
    NonFiniteError,
    StackError,
    StateError,
    UnknownNameError,
)

__all__ = [
    "LegatoError",
    "DimensionError",
    "NonFiniteError",
    "InvalidParameterError",
    "UnknownNameError",
    "ModelError",
    "StackError",
    "StateError",
]
