"""Legato: whole-body locomotion for quadruped robots (Raiola et al., 2020)."""
from legato._core import (  # noqa: F401
    ContactSet, ContactTask, Constraint, DynamicsConstraint, ForceBoundsConstraint,
    FrictionConeConstraint, HqpSettings, JointAccelerationBounds, LinearConstraint, LinearTask,
    OrientationFrame, OrientationTask, PosturalGainMode, PosturalTask, QpSettings, QpStatus,
    RobotModel, Task, TickStatus, TorqueLimitsConstraint, VariableLayout, WholeBodyController,
    available_qp_backends, orientation_error_world,
)
