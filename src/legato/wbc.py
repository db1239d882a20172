"""The paper's whole-body controller for a robot profile, stacks S3 and S1, in a few lines.

Everything here is the C++ core's: the tasks and constraints (``legato.StandardTasks``), the
stacks S1 (Eq. 15) and S3 (Eq. 14) and the stack notation (``+``, ``*``, ``/``, ``<<``), bound
from C++; this module only reads the robot profile.

    >>> import legato
    >>> ctrl = legato.make_controller("hyq", stack="S3")
    >>> ctrl.wbc.update(quat_xyzw, gyro, q, dq)
    >>> ctrl.wbc.torques
"""

from __future__ import annotations

import dataclasses

from legato._core import (
    ContactSet,
    HqpSettings,
    RobotModel,
    S1Weights,
    Stack,
    StandardTasks,
    WholeBodyController,
    configure_tasks,
    parse_stack_kind,
)
from legato.robots import RobotProfile, load_robot

__all__ = ["Controller", "make_controller", "s1", "s3"]


def s3(tasks: StandardTasks) -> Stack:
    """Eq. 14: contacts / orientation / posture << C_fb << C_fc << C_qdd << C_Fc."""
    return tasks.s3()


def s1(tasks: StandardTasks, weights: S1Weights | tuple | None = None) -> Stack:
    """Eq. 15: one level, the same tasks weighted (default 1e6, 1e3, 1), the same constraints."""
    return tasks.s1(_weights(weights))


def _weights(weights) -> S1Weights:
    if weights is None:
        return S1Weights()
    if isinstance(weights, S1Weights):
        return weights
    return S1Weights(*[float(w) for w in weights])


@dataclasses.dataclass
class Controller:
    """A whole-body controller and the pieces it was made of."""

    model: RobotModel
    profile: RobotProfile
    contacts: ContactSet
    tasks: StandardTasks
    wbc: WholeBodyController

    def __repr__(self) -> str:
        return f"Controller(robot={self.profile.name!r}, wbc={self.wbc!r})"


def make_controller(
    robot: str | RobotProfile = "hyq",
    stack: str = "S1",
    backend: str = "activeset",
    regularization: float = 1e-6,
    force_regularization: float = 1e-6,
    s1_weights: S1Weights | tuple | None = None,
    incremental_elimination: bool = True,
    active_set_warm_start: bool = True,
) -> Controller:
    """A ready whole-body controller for a robot profile with stack "S1" or "S3": the profile's
    friction, stance gains, nominal posture, orientation gains and joint acceleration bound."""
    from legato.locomotion import locomotion_parameters

    kind = parse_stack_kind(str(stack))
    model, profile = load_robot(robot)
    contacts = ContactSet(model.n_feet)
    for i in range(model.n_feet):
        contacts.set_friction(i, profile.friction)
    tasks = StandardTasks(model)
    configure_tasks(tasks, locomotion_parameters(profile))
    settings = HqpSettings()
    settings.backend = backend
    settings.regularization = regularization
    settings.force_regularization = force_regularization
    settings.incremental_elimination = bool(incremental_elimination)
    settings.qp.active_set_warm_start = bool(active_set_warm_start)
    wbc = WholeBodyController(model, contacts, tasks.stack(kind.name, _weights(s1_weights)), settings)
    return Controller(model, profile, contacts, tasks, wbc)
