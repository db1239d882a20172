"""Stack composition in the paper's notation (Eq. 14, 15), on top of the C++ Level and Stack.

    a + b        same level, costs summed            (soft priority)
    w * a        task a weighted by w in its level
    a / b        b strictly below a                  (hard priority)
    s << c       constraint c on every level

Python's precedence is the C++ one: ``/`` binds tighter than ``+``, ``<<`` looser than both, so
write ``(c1 + c2) / orientation / posture << dynamics << friction``.
"""
from __future__ import annotations

from numbers import Real

from legato import _core
from legato._core import Constraint, Level, Stack, Task, Term

__all__ = ["as_level", "as_stack", "priority"]


def as_level(x) -> Level:
    if isinstance(x, Level):
        return x
    if isinstance(x, Task):
        level = Level()
        level.terms = [Term(x, 1.0)]
        return level
    raise _core.StackError(f"expected a Task or a Level, got {type(x).__name__}")


def as_stack(x) -> Stack:
    if isinstance(x, Stack):
        return x
    stack = Stack()
    stack.levels = [as_level(x)]
    return stack


def _sum(a, b) -> Level:
    level = Level()
    level.terms = list(as_level(a).terms) + list(as_level(b).terms)
    return level


def _scale(w, a) -> Level:
    if not isinstance(w, Real) or not (w >= 0.0) or w == float("inf"):
        raise _core.InvalidParameterError(f"a task weight must be a finite number >= 0, got {w!r}")
    level = Level()
    level.terms = [Term(t.task, t.scale * float(w)) for t in as_level(a).terms]
    return level


def priority(high, low) -> Stack:
    hi, lo = as_stack(high), as_stack(low)
    out = Stack()
    out.levels = list(hi.levels) + list(lo.levels)
    constraints = list(hi.constraints)
    for c in lo.constraints:
        if not any(c is d for d in constraints):
            constraints.append(c)
    out.constraints = constraints
    return out


def _add_constraint(s, c) -> Stack:
    if not isinstance(c, Constraint):
        raise _core.StackError(f"'<<' expects a Constraint, got {type(c).__name__}")
    stack = as_stack(s)
    out = Stack()
    out.levels = list(stack.levels)
    out.constraints = list(stack.constraints) + ([] if any(c is d for d in stack.constraints) else [c])
    return out


def _level_repr(level: Level) -> str:
    return " + ".join(
        (f"{t.scale:g}*" if t.scale != 1.0 else "") + t.task.name for t in level.terms
    )


for _cls in (Task, Level):
    _cls.__add__ = lambda a, b: _sum(a, b) if isinstance(b, (Task, Level)) else NotImplemented
    _cls.__rmul__ = lambda a, w: _scale(w, a)
    _cls.__mul__ = lambda a, w: _scale(w, a)
for _cls in (Task, Level, Stack):
    _cls.__truediv__ = lambda a, b: priority(a, b)
    _cls.__lshift__ = _add_constraint
Level.__repr__ = lambda self: f"Level({_level_repr(self)})"
Stack.__repr__ = lambda self: f"Stack({self.describe()})"
