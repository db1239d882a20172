"""The paper's whole-body controller for a robot profile, stacks S3 and S1, in a few lines.

    >>> import legato
    >>> ctrl = legato.make_controller("hyq", stack="S3")
    >>> ctrl.wbc.update(quat_xyzw, gyro, q, dq)
    >>> ctrl.wbc.torques
"""
from __future__ import annotations

import dataclasses
import functools
import operator

import numpy as np

from legato import stack as _stack  # noqa: F401  (installs the operators)
from legato._core import (
    ContactSet,
    ContactTask,
    DynamicsConstraint,
    ForceBoundsConstraint,
    FrictionConeConstraint,
    HqpSettings,
    JointAccelerationBounds,
    OrientationTask,
    PosturalTask,
    RobotModel,
    Stack,
    WholeBodyController,
)
from legato.errors import UnknownNameError
from legato.robots import RobotProfile, load_robot

__all__ = ["StandardTasks", "Controller", "make_controller", "s1", "s3"]

#: Default S1 level weights: ratios of 1e3 between what S3 puts on different levels (Sec. 2.3).
S1_WEIGHTS = (1e6, 1e3, 1.0)


@dataclasses.dataclass
class StandardTasks:
    """The tasks (Eq. 7-9) and constraints (Eq. 4, 10-12) of the paper for one robot."""

    contacts: list[ContactTask]
    orientation: OrientationTask
    posture: PosturalTask
    dynamics: DynamicsConstraint
    friction: FrictionConeConstraint
    joint_acceleration: JointAccelerationBounds
    force_bounds: ForceBoundsConstraint

    @classmethod
    def create(cls, model: RobotModel, profile: RobotProfile | None = None) -> "StandardTasks":
        limit = profile.joint_acceleration_limit if profile else 500.0
        tasks = cls(
            contacts=[ContactTask(model, i) for i in range(model.n_feet)],
            orientation=OrientationTask(model),
            posture=PosturalTask(model),
            dynamics=DynamicsConstraint(model),
            friction=FrictionConeConstraint(model),
            joint_acceleration=JointAccelerationBounds(model, limit),
            force_bounds=ForceBoundsConstraint(model),
        )
        if profile is not None:
            g = profile.gains
            n = model.n_joints
            tasks.posture.set_gains(np.full(n, g.get("stance_kp", 500.0)), np.full(n, g.get("stance_kd", 20.0)))
            tasks.posture.set_reference(profile.nominal_posture, np.zeros(n))
            tasks.orientation.set_gains(
                np.full(3, g.get("orientation_kp", 1000.0)), np.full(3, g.get("orientation_kd", 100.0))
            )
        return tasks

    def all_contacts(self):
        """The sum of the contact tasks (level 1 of S3)."""
        return functools.reduce(operator.add, self.contacts)

    def constraints(self):
        return [self.dynamics, self.friction, self.joint_acceleration, self.force_bounds]


def s3(t: StandardTasks) -> Stack:
    """Eq. 14: contacts / orientation / posture << C_fb << C_fc << C_qdd << C_Fc."""
    return t.all_contacts() / t.orientation / t.posture << t.dynamics << t.friction << t.joint_acceleration << t.force_bounds


def s1(t: StandardTasks, weights=S1_WEIGHTS) -> Stack:
    """Eq. 15: one level, weighted sum of the same tasks, the same constraints."""
    wc, wo, wp = weights
    return (wc * t.all_contacts() + wo * t.orientation + wp * t.posture) << t.dynamics << t.friction << t.joint_acceleration << t.force_bounds


@dataclasses.dataclass
class Controller:
    model: RobotModel
    profile: RobotProfile
    contacts: ContactSet
    tasks: StandardTasks
    wbc: WholeBodyController


def make_controller(
    robot: str | RobotProfile = "hyq",
    stack: str = "S1",
    backend: str = "activeset",
    regularization: float = 1e-6,
    force_regularization: float = 1e-6,
    s1_weights=S1_WEIGHTS,
) -> Controller:
    """A ready whole-body controller for a robot profile with stack "S1" or "S3"."""
    model, profile = load_robot(robot)
    contacts = ContactSet(model.n_feet)
    for i in range(model.n_feet):
        contacts.set_friction(i, profile.friction)
    tasks = StandardTasks.create(model, profile)
    key = str(stack).upper()
    if key == "S3":
        composed = s3(tasks)
    elif key == "S1":
        composed = s1(tasks, s1_weights)
    else:
        raise UnknownNameError(f"stack must be 'S1' or 'S3', got {stack!r}")
    settings = HqpSettings()
    settings.backend = backend
    settings.regularization = regularization
    settings.force_regularization = force_regularization
    wbc = WholeBodyController(model, contacts, composed, settings)
    return Controller(model, profile, contacts, tasks, wbc)
