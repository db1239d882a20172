"""Legato: whole-body locomotion for quadruped robots (Raiola et al., 2020).

The C++ core (``legato._core``) holds the model, tasks, constraints and the QP cascade; this
package adds robot profiles, the stack notation (``/``, ``+``, ``*``, ``<<``), the locomotion
controller's factory (:func:`make_locomotion`) and the MuJoCo simulation (:mod:`legato.sim`).
"""
from legato._core import (  # noqa: F401
    ContactSet, ContactTask, Constraint, DynamicsConstraint, ForceBoundsConstraint,
    FrictionConeConstraint, HqpSettings, JointAccelerationBounds, Level, LinearConstraint,
    LinearTask, OrientationFrame, OrientationTask, PosturalGainMode, PosturalTask, QpSettings,
    QpStatus, RobotModel, Stack, Task, Term, TickStatus, TorqueLimitsConstraint, VariableLayout,
    WholeBodyController, available_qp_backends, orientation_error_world, solve_qp,
    FootholdPlan, Gait, GaitScheduler, LegPhase, LocomotionCommand, LocomotionController,
    LocomotionMode, LocomotionParameters, estimate_base_height, estimate_contact_force,
    plan_foothold, swing_frame_rotation, swing_trajectory,
)
from legato import stack  # noqa: F401  (installs the composition operators)
from legato.controller import Controller, StandardTasks, make_controller, s1, s3  # noqa: F401
from legato.errors import *  # noqa: F401,F403
from legato.locomotion import command, make_locomotion  # noqa: F401
from legato.robots import available_robots, load_profile, load_robot  # noqa: F401

__version__ = "0.3.0"
