"""Legato: whole-body locomotion for quadruped robots (Raiola et al., 2020).

The C++ core (``legato._core``) holds the model, tasks, constraints, the stacks S1 and S3 and
their notation, the QP cascade, the walking pattern generator and the locomotion controller;
this package adds robot profiles, the factories :func:`make_controller` and
:func:`make_locomotion`, and (with the ``sim`` extra) the MuJoCo simulation (:mod:`legato.sim`),
the evaluation (:mod:`legato.eval`) and the scenarios (:mod:`legato.scenarios`).
"""

from legato._core import (
    NO_BOUND,
    Constraint,
    ContactParameters,
    ContactSet,
    ContactTask,
    DimensionError,
    DynamicsConstraint,
    FootholdPlan,
    ForceBoundsConstraint,
    FrictionConeConstraint,
    Gait,
    GaitScheduler,
    HqpSettings,
    InvalidParameterError,
    JointAccelerationBounds,
    LegatoError,
    LegPhase,
    Level,
    LevelResult,
    LinearConstraint,
    LinearTask,
    LocomotionCommand,
    LocomotionController,
    LocomotionMode,
    LocomotionParameters,
    LocomotionTimings,
    ModelError,
    NonFiniteError,
    OrientationFrame,
    OrientationTask,
    ParametersView,
    PosturalGainMode,
    PosturalTask,
    QpProblem,
    QpSettings,
    QpSolver,
    QpStatus,
    RobotModel,
    S1Weights,
    SafetyReason,
    Stack,
    StackError,
    StackKind,
    StandardTasks,
    StateError,
    Task,
    Term,
    TickStatus,
    TickTimings,
    TorqueLimitsConstraint,
    UnknownNameError,
    VariableLayout,
    WholeBodyController,
    available_qp_backends,
    configure_tasks,
    estimate_base_height,
    estimate_contact_force,
    leg_impedance_acceleration,
    orientation_error_world,
    parse_stack_kind,
    plan_foothold,
    quaternion_from_rpy,
    rotation_from_rpy,
    solve_qp,
    step_reflex_trajectory,
    swing_frame_rotation,
    swing_trajectory,
    with_changes,
)
from legato._core import __version__ as _core_version
from legato.locomotion import command, make_locomotion
from legato.robots import RobotProfile, available_robots, load_profile, load_robot
from legato.wbc import Controller, make_controller, s1, s3

__version__ = _core_version  # one version number: CMakeLists.txt's project(VERSION)

__all__ = [
    # the C++ core
    "NO_BOUND", "Constraint", "ContactParameters", "ContactSet", "ContactTask", "DynamicsConstraint",
    "FootholdPlan", "ForceBoundsConstraint", "FrictionConeConstraint", "Gait", "GaitScheduler", "HqpSettings",
    "JointAccelerationBounds", "LegPhase", "Level", "LevelResult", "LinearConstraint", "LinearTask",
    "LocomotionCommand", "LocomotionController", "LocomotionMode", "LocomotionParameters", "LocomotionTimings",
    "OrientationFrame", "OrientationTask", "ParametersView", "PosturalGainMode", "PosturalTask", "QpProblem", "QpSettings", "QpSolver",
    "QpStatus", "RobotModel", "S1Weights", "SafetyReason", "Stack", "StackKind", "StandardTasks", "Task", "Term", "TickStatus",
    "TickTimings", "TorqueLimitsConstraint", "VariableLayout", "WholeBodyController", "available_qp_backends",
    "configure_tasks", "with_changes", "estimate_base_height", "estimate_contact_force", "leg_impedance_acceleration",
    "orientation_error_world", "parse_stack_kind", "plan_foothold", "quaternion_from_rpy", "rotation_from_rpy", "solve_qp",
    "step_reflex_trajectory", "swing_frame_rotation", "swing_trajectory",
    # errors
    "LegatoError", "DimensionError", "NonFiniteError", "InvalidParameterError", "UnknownNameError", "ModelError",
    "StackError", "StateError",
    # Python
    "Controller", "make_controller", "s1", "s3", "command", "make_locomotion", "RobotProfile",
    "available_robots", "load_profile", "load_robot", "cmake_prefix_path", "__version__",
]


def cmake_prefix_path() -> str:
    """The CMAKE_PREFIX_PATH for a C++ program using this installation's legato::legato_core:
    the wheel's own prefix and the one of Pinocchio's wheels (cmeel), separated by ';'."""
    from pathlib import Path

    from legato.robots import cmeel_prefix

    return f"{Path(__file__).parent};{cmeel_prefix()}"
