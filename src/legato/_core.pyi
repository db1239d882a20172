"""
Legato C++ core: whole-body locomotion for quadrupeds (Raiola et al. 2020)
"""

from collections.abc import Sequence
import enum
from typing import Annotated, overload

import numpy
import numpy.typing
from numpy.typing import NDArray


class LegatoError(RuntimeError):
    pass

class DimensionError(LegatoError):
    pass

class NonFiniteError(LegatoError):
    pass

class InvalidParameterError(LegatoError):
    pass

class UnknownNameError(LegatoError):
    pass

class ModelError(LegatoError):
    pass

class StackError(LegatoError):
    pass

class StateError(LegatoError):
    pass

def rotation_from_rpy(roll: float, pitch: float, yaw: float) -> Annotated[NDArray[numpy.float64], dict(shape=(3, 3), order='F')]:
    """
    R = Rz(yaw) Ry(pitch) Rx(roll), the URDF's and the paper's ZYX convention [rad].
    """

def quaternion_from_rpy(roll: float, pitch: float, yaw: float) -> Annotated[NDArray[numpy.float64], dict(shape=(4), order='C', writable=False)]:
    """The same rotation as rotation_from_rpy, as a quaternion (x, y, z, w)."""

class RobotModel:
    """
    The floating-base model of a quadruped from its URDF (Pinocchio), evaluated from the IMU and the joint sensors only.
    """

    @staticmethod
    def from_urdf_file(urdf_path: str, foot_frames: Sequence[str]) -> RobotModel: ...

    @staticmethod
    def from_urdf_string(urdf_xml: str, foot_frames: Sequence[str]) -> RobotModel: ...

    @property
    def nq(self) -> int: ...

    @property
    def nv(self) -> int: ...

    @property
    def n_joints(self) -> int: ...

    @property
    def n_feet(self) -> int: ...

    @property
    def joint_names(self) -> list[str]: ...

    @property
    def foot_names(self) -> list[str]: ...

    def joint_index(self, name: str) -> int: ...

    def foot_index(self, name: str) -> int: ...

    @property
    def total_mass(self) -> float: ...

    @property
    def gravity(self) -> float: ...

    @property
    def joint_position_lower(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def joint_position_upper(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def joint_torque_limit(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def joint_velocity_limit(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def armature(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]:
        """Rotor inertia at each joint [kg m^2], added to M's diagonal"""

    @armature.setter
    def armature(self, arg: numpy.typing.ArrayLike, /) -> None: ...

    def set_joint_torque_limit(self, limit: numpy.typing.ArrayLike) -> None:
        """Replaces the URDF's effort limits [N m]"""

    def update(self, quat_base_to_world: numpy.typing.ArrayLike, omega_base_local: numpy.typing.ArrayLike, q_joints: numpy.typing.ArrayLike, v_joints: numpy.typing.ArrayLike) -> None: ...

    @property
    def q(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def v(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def mass_matrix(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')]: ...

    @property
    def nonlinear_effects(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def rotation_base_to_world(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3, 3), order='F')]: ...

    @property
    def rotation_horizontal_to_world(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3, 3), order='F')]: ...

    @property
    def base_yaw(self) -> float: ...

    @property
    def base_angular_velocity_world(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @property
    def feet_jacobian(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')]: ...

    @property
    def base_orientation_jacobian(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')]: ...

    @property
    def base_orientation_drift(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def foot_position_world(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def foot_position_base(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def foot_position_horizontal(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def foot_velocity_world(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def foot_jacobian(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')]: ...

    def foot_drift(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def leg_joints(self, foot: int) -> list[int]: ...

    def leg_jacobian(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(3, 3), order='F')]: ...

    def leg_mass_matrix(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(3, 3), order='F')]: ...

    def legs_to_joints(self, per_leg: Sequence[numpy.typing.ArrayLike]) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]:
        """
        A joint vector (model order) from one (hip, thigh, knee) triple per foot (feet order).
        """

    def hip_position_base(self, foot: int) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def com_base(self, q_joints: numpy.typing.ArrayLike) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def reference_kinematics(self, q_joints: numpy.typing.ArrayLike) -> tuple[Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')], Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')]]:
        """Feet in the base frame (3 x n_feet) and 3 x 3 leg Jacobians (stacked)."""

    def inverse_dynamics(self, a: numpy.typing.ArrayLike, forces: numpy.typing.ArrayLike) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    def __repr__(self) -> str: ...

NO_BOUND: float = 1e+20

class QpStatus(enum.Enum):
    SOLVED = 0

    MAX_ITERATIONS = 1

    PRIMAL_INFEASIBLE = 2

    DUAL_INFEASIBLE = 3

    NON_FINITE = 4

    FAILED = 5

    NOT_RUN = 6

class QpSettings:
    def __init__(self) -> None: ...

    @property
    def eps_abs(self) -> float: ...

    @eps_abs.setter
    def eps_abs(self, arg: float, /) -> None: ...

    @property
    def max_iter(self) -> int: ...

    @max_iter.setter
    def max_iter(self, arg: int, /) -> None: ...

    @property
    def warm_start(self) -> bool: ...

    @warm_start.setter
    def warm_start(self, arg: bool, /) -> None: ...

    @property
    def active_set_hints(self) -> bool: ...

    @active_set_hints.setter
    def active_set_hints(self, arg: bool, /) -> None: ...

    @property
    def active_set_warm_start(self) -> bool: ...

    @active_set_warm_start.setter
    def active_set_warm_start(self, arg: bool, /) -> None: ...

    def __repr__(self) -> str: ...

class HqpSettings:
    def __init__(self) -> None: ...

    @property
    def regularization(self) -> float: ...

    @regularization.setter
    def regularization(self, arg: float, /) -> None: ...

    @property
    def force_regularization(self) -> float: ...

    @force_regularization.setter
    def force_regularization(self, arg: float, /) -> None: ...

    @property
    def backend(self) -> str: ...

    @backend.setter
    def backend(self, arg: str, /) -> None: ...

    @property
    def incremental_elimination(self) -> bool: ...

    @incremental_elimination.setter
    def incremental_elimination(self, arg: bool, /) -> None: ...

    @property
    def qp(self) -> QpSettings: ...

    @qp.setter
    def qp(self, arg: QpSettings, /) -> None: ...

    def __repr__(self) -> str: ...

class QpProblem:
    @property
    def H(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='C', writable=False)]: ...

    @property
    def g(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def A(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='C', writable=False)]: ...

    @property
    def b(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def C(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='C', writable=False)]: ...

    @property
    def l(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def u(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def lb(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def ub(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    def __repr__(self) -> str: ...

class LevelResult:
    @property
    def status(self) -> QpStatus: ...

    @property
    def iterations(self) -> int: ...

    @property
    def cost(self) -> float: ...

    def __repr__(self) -> str: ...

class QpSolver:
    def __init__(self, backend: str, n: int, n_eq: int, n_in: int, settings: QpSettings = ...) -> None: ...

    def solve(self, problem: QpProblem) -> tuple[QpStatus, Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]]:
        """Solves a problem of this solver's size; returns (status, x)."""

    @property
    def solve_us(self) -> float:
        """the last solve's time [us], in C++"""

    @property
    def iterations(self) -> int: ...

    @property
    def backend(self) -> str: ...

def available_qp_backends() -> list[str]: ...

def solve_qp(H: numpy.typing.ArrayLike, g: numpy.typing.ArrayLike, A: numpy.typing.ArrayLike, b: numpy.typing.ArrayLike, C: numpy.typing.ArrayLike, l: numpy.typing.ArrayLike, u: numpy.typing.ArrayLike, lb: numpy.typing.ArrayLike, ub: numpy.typing.ArrayLike, backend: str = 'activeset', settings: QpSettings = ...) -> tuple[QpStatus, Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]]:
    """
    Solves one QP with a back-end: min 1/2 x'Hx + g'x s.t. Ax = b, l <= Cx <= u, lb <= x <= ub. A bound of magnitude NO_BOUND or more (or infinite) is no bound.
    """

class ContactParameters:
    @property
    def friction(self) -> float: ...

    @property
    def friction_margin(self) -> float: ...

    @property
    def effective_friction(self) -> float: ...

    @property
    def normal(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @property
    def force_min(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @property
    def force_max(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

class ContactSet:
    def __init__(self, n_feet: int) -> None: ...

    @property
    def size(self) -> int: ...

    def set_stance(self, foot: int, in_stance: bool) -> None: ...

    def in_stance(self, foot: int) -> bool: ...

    @property
    def n_stance(self) -> int: ...

    def set_friction(self, foot: int, mu: float) -> None: ...

    def set_friction_margin(self, foot: int, angle: float) -> None: ...

    def set_normal(self, foot: int, normal_world: numpy.typing.ArrayLike) -> None: ...

    def set_force_bounds(self, foot: int, force_min: numpy.typing.ArrayLike, force_max: numpy.typing.ArrayLike) -> None: ...

    def set_normal_force_limit(self, foot: int, value: float) -> None: ...

    def normal_force_limit(self, foot: int) -> float: ...

    def parameters(self, foot: int) -> ContactParameters: ...

    def effective_bounds(self, foot: int) -> tuple[Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)], Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]]: ...

    def __repr__(self) -> str: ...

class VariableLayout:
    def __init__(self) -> None: ...

    @staticmethod
    def of(model: RobotModel) -> VariableLayout: ...

    @property
    def nv(self) -> int: ...

    @nv.setter
    def nv(self, arg: int, /) -> None: ...

    @property
    def n_feet(self) -> int: ...

    @n_feet.setter
    def n_feet(self, arg: int, /) -> None: ...

    @property
    def nx(self) -> int: ...

    def __repr__(self) -> str: ...

class Task:
    @property
    def name(self) -> str: ...

    @property
    def rows(self) -> int: ...

    @property
    def layout(self) -> VariableLayout: ...

    def update(self, model: RobotModel, contacts: ContactSet) -> None: ...

    @property
    def A(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')]: ...

    @property
    def b(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    def set_weight(self, w: float) -> None: ...

    def set_weight_diagonal(self, w: numpy.typing.ArrayLike) -> None: ...

    def set_weight_matrix(self, W: numpy.typing.ArrayLike) -> None: ...

    @property
    def weight(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')]: ...

    def cost(self, x: numpy.typing.ArrayLike) -> float: ...

    def __repr__(self) -> str: ...

    def __add__(self, arg: object, /) -> object: ...

    def __mul__(self, arg: object, /) -> object: ...

    def __rmul__(self, arg: object, /) -> object: ...

    def __truediv__(self, arg: object, /) -> object: ...

    def __lshift__(self, arg: object, /) -> Stack: ...

class ContactTask(Task):
    def __init__(self, model: RobotModel, foot: int, name: str = '') -> None: ...

    @property
    def foot(self) -> int: ...

class OrientationFrame(enum.Enum):
    WORLD = 0

    HORIZONTAL = 1

class OrientationTask(Task):
    def __init__(self, model: RobotModel, name: str = 'orientation') -> None: ...

    def set_gains(self, kp: numpy.typing.ArrayLike, kd: numpy.typing.ArrayLike) -> None: ...

    @property
    def kp(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @property
    def kd(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def set_reference(self, quat_xyzw: numpy.typing.ArrayLike, frame: OrientationFrame, omega_d: numpy.typing.ArrayLike, omegadot_d: numpy.typing.ArrayLike) -> None: ...

    def set_reference_rpy(self, roll: float, pitch: float, yaw: float, frame: OrientationFrame = OrientationFrame.HORIZONTAL) -> None: ...

    @property
    def error(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @property
    def desired_rotation_world(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3, 3), order='F')]: ...

def orientation_error_world(actual_xyzw: numpy.typing.ArrayLike, desired_xyzw: numpy.typing.ArrayLike) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

class PosturalGainMode(enum.Enum):
    ACCELERATION = 0

    IMPEDANCE = 1

    MIXED = 2

class PosturalTask(Task):
    def __init__(self, model: RobotModel, name: str = 'posture') -> None: ...

    def set_gains(self, kp: numpy.typing.ArrayLike, kd: numpy.typing.ArrayLike) -> None: ...

    def set_joint_gains(self, joint: int, kp: float, kd: float) -> None: ...

    @property
    def kp(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def kd(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @overload
    def set_reference(self, q_d: numpy.typing.ArrayLike, dq_d: numpy.typing.ArrayLike) -> None: ...

    @overload
    def set_reference(self, q_d: numpy.typing.ArrayLike, dq_d: numpy.typing.ArrayLike, ddq_d: numpy.typing.ArrayLike) -> None: ...

    @property
    def q_reference(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def dq_reference(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def gain_mode(self) -> PosturalGainMode:
        """Every leg's gain mode (MIXED when legs differ)."""

    @gain_mode.setter
    def gain_mode(self, arg: PosturalGainMode, /) -> None: ...

    def set_leg_gain_mode(self, foot: int, mode: PosturalGainMode) -> None: ...

    def leg_gain_mode(self, foot: int) -> PosturalGainMode: ...

def leg_impedance_acceleration(model: RobotModel, foot: int, tau_r: numpy.typing.ArrayLike) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]:
    """
    Eq. A3 on one leg: M_ll^-1 tau_r, the leg's own inertia block at the model's update.
    """

class LinearTask(Task):
    def __init__(self, layout: VariableLayout, rows: int, name: str = 'linear') -> None: ...

    def set(self, A: numpy.typing.ArrayLike, b: numpy.typing.ArrayLike) -> None: ...

class Constraint:
    class Type(enum.Enum):
        EQUALITY = 0

        INEQUALITY = 1

        BOUNDS = 2

    @property
    def name(self) -> str: ...

    @property
    def type(self) -> Constraint.Type: ...

    @property
    def rows(self) -> int: ...

    def update(self, model: RobotModel, contacts: ContactSet) -> None: ...

    @property
    def C(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None, None), order='F')]: ...

    @property
    def lower(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def upper(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    def violation(self, x: numpy.typing.ArrayLike) -> float: ...

    def __repr__(self) -> str: ...

class DynamicsConstraint(Constraint):
    def __init__(self, model: RobotModel, name: str = 'dynamics') -> None: ...

class FrictionConeConstraint(Constraint):
    def __init__(self, model: RobotModel, name: str = 'friction_cone') -> None: ...

class ForceBoundsConstraint(Constraint):
    def __init__(self, model: RobotModel, name: str = 'force_bounds') -> None: ...

class JointAccelerationBounds(Constraint):
    def __init__(self, model: RobotModel, limit: float = 500.0, name: str = 'joint_acceleration') -> None: ...

    def set_limit(self, limit: float) -> None: ...

    def set_limits(self, limits: numpy.typing.ArrayLike) -> None: ...

    def set_end_stops(self, tolerance: float) -> None: ...

    @property
    def end_stop_tolerance(self) -> float: ...

class TorqueLimitsConstraint(Constraint):
    def __init__(self, model: RobotModel, name: str = 'torque_limits') -> None: ...

    def set_limits(self, limits: numpy.typing.ArrayLike) -> None: ...

    @property
    def scale(self) -> float: ...

    @scale.setter
    def scale(self, arg: float, /) -> None: ...

    @property
    def enabled(self) -> bool: ...

    @enabled.setter
    def enabled(self, arg: bool, /) -> None: ...

    @property
    def limits(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

class LinearConstraint(Constraint):
    def __init__(self, layout: VariableLayout, type: Constraint.Type, rows: int, name: str = 'linear') -> None: ...

    def set(self, C: numpy.typing.ArrayLike, lower: numpy.typing.ArrayLike, upper: numpy.typing.ArrayLike) -> None: ...

class Term:
    def __init__(self, task: Task, scale: float = 1.0) -> None: ...

    @property
    def task(self) -> Task: ...

    @task.setter
    def task(self, arg: Task, /) -> None: ...

    @property
    def scale(self) -> float: ...

    @scale.setter
    def scale(self, arg: float, /) -> None: ...

class Level:
    @overload
    def __init__(self) -> None: ...

    @overload
    def __init__(self, task: Task) -> None: ...

    @property
    def terms(self) -> list[Term]: ...

    @terms.setter
    def terms(self, arg: Sequence[Term], /) -> None: ...

    @property
    def rows(self) -> int: ...

    def __repr__(self) -> str: ...

    def __add__(self, arg: object, /) -> object: ...

    def __mul__(self, arg: object, /) -> object: ...

    def __rmul__(self, arg: object, /) -> object: ...

    def __truediv__(self, arg: object, /) -> object: ...

    def __lshift__(self, arg: object, /) -> Stack: ...

class Stack:
    @overload
    def __init__(self) -> None: ...

    @overload
    def __init__(self, level: Level) -> None: ...

    @property
    def levels(self) -> list[Level]: ...

    @levels.setter
    def levels(self, arg: Sequence[Level], /) -> None: ...

    @property
    def constraints(self) -> list[Constraint]: ...

    @constraints.setter
    def constraints(self, arg: Sequence[Constraint], /) -> None: ...

    @property
    def n_levels(self) -> int: ...

    def describe(self) -> str: ...

    def __repr__(self) -> str: ...

    def __truediv__(self, arg: object, /) -> object: ...

    def __lshift__(self, arg: object, /) -> Stack: ...

class StackKind(enum.Enum):
    S1 = 0

    S3 = 1

def parse_stack_kind(name: str) -> StackKind:
    """'S1' or 'S3' (either case); UnknownNameError otherwise."""

class S1Weights:
    @overload
    def __init__(self) -> None: ...

    @overload
    def __init__(self, contact: float, orientation: float, posture: float = 1.0) -> None: ...

    @property
    def contact(self) -> float: ...

    @contact.setter
    def contact(self, arg: float, /) -> None: ...

    @property
    def orientation(self) -> float: ...

    @orientation.setter
    def orientation(self, arg: float, /) -> None: ...

    @property
    def posture(self) -> float: ...

    @posture.setter
    def posture(self, arg: float, /) -> None: ...

    def __repr__(self) -> str: ...

class StandardTasks:
    """
    The paper's tasks (Eq. 7-9) and constraints (Eq. 4, 10-12) for a robot.
    """

    def __init__(self, model: RobotModel) -> None: ...

    @property
    def contacts(self) -> list[ContactTask]: ...

    @property
    def orientation(self) -> OrientationTask: ...

    @property
    def posture(self) -> PosturalTask: ...

    @property
    def dynamics(self) -> DynamicsConstraint: ...

    @property
    def friction(self) -> FrictionConeConstraint: ...

    @property
    def joint_acceleration(self) -> JointAccelerationBounds: ...

    @property
    def force_bounds(self) -> ForceBoundsConstraint: ...

    def all_contacts(self) -> Level: ...

    def constraints(self) -> list[Constraint]: ...

    def s3(self) -> Stack:
        """
        Eq. 14: contacts / orientation / posture << C_fb << C_fc << C_qdd << C_Fc.
        """

    def s1(self, weights: S1Weights = ...) -> Stack:
        """
        Eq. 15: one level, w_c contacts + w_o orientation + w_p posture, the same constraints.
        """

    def stack(self, name: str, weights: S1Weights = ...) -> Stack:
        """The stack named 'S1' or 'S3'."""

def configure_tasks(tasks: StandardTasks, parameters: LocomotionParameters) -> None:
    """
    Stance postural gains, nominal posture, orientation gains, joint acceleration bound.
    """

class TickStatus(enum.Enum):
    OK = 0

    DEGRADED = 1

    FAILED = 2

    CLIPPED = 3

class TickTimings:
    @property
    def model_update_us(self) -> float: ...

    @property
    def tasks_us(self) -> float: ...

    @property
    def qp_build_us(self) -> float: ...

    @property
    def qp_solve_us(self) -> float: ...

    @property
    def total_us(self) -> float: ...

class WholeBodyController:
    def __init__(self, model: RobotModel | None, contacts: ContactSet | None, stack: Stack, settings: HqpSettings = ...) -> None: ...

    def update(self, quat_base_to_world: numpy.typing.ArrayLike, omega_base_local: numpy.typing.ArrayLike, q_joints: numpy.typing.ArrayLike, v_joints: numpy.typing.ArrayLike) -> TickStatus: ...

    def compute(self) -> TickStatus: ...

    @property
    def status(self) -> TickStatus: ...

    @property
    def solution(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def joint_accelerations(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def contact_forces(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def torques(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def clip_excess(self) -> float: ...

    @property
    def clipped_ticks(self) -> int: ...

    @property
    def clip_tolerance(self) -> float: ...

    @clip_tolerance.setter
    def clip_tolerance(self, arg: float, /) -> None: ...

    @property
    def generalized_forces(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def timings(self) -> TickTimings: ...

    @property
    def ticks(self) -> int: ...

    @property
    def model(self) -> RobotModel: ...

    @property
    def contacts(self) -> ContactSet: ...

    @property
    def layout(self) -> VariableLayout: ...

    @property
    def stack(self) -> Stack: ...

    @property
    def n_levels(self) -> int: ...

    def level_result(self, k: int) -> LevelResult: ...

    def level_solution(self, k: int) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    def problem(self, k: int) -> QpProblem: ...

    @property
    def backend(self) -> str: ...

    def reset_warm_start(self) -> None: ...

    def task(self, name: str) -> Task: ...

    def __repr__(self) -> str: ...

class Gait:
    @overload
    def __init__(self) -> None: ...

    @overload
    def __init__(self, name: str, cycle_time: float, duty_factor: float, liftoff_phase: Sequence[float]) -> None: ...

    @property
    def name(self) -> str: ...

    @name.setter
    def name(self, arg: str, /) -> None: ...

    @property
    def cycle_time(self) -> float: ...

    @cycle_time.setter
    def cycle_time(self, arg: float, /) -> None: ...

    @property
    def duty_factor(self) -> float: ...

    @duty_factor.setter
    def duty_factor(self, arg: float, /) -> None: ...

    @property
    def liftoff_phase(self) -> list[float]: ...

    @liftoff_phase.setter
    def liftoff_phase(self, arg: Sequence[float], /) -> None: ...

    @property
    def max_speed(self) -> float: ...

    @max_speed.setter
    def max_speed(self, arg: float, /) -> None: ...

    @property
    def fast_speed(self) -> float: ...

    @fast_speed.setter
    def fast_speed(self, arg: float, /) -> None: ...

    @property
    def fast_from_speed(self) -> float: ...

    @fast_from_speed.setter
    def fast_from_speed(self, arg: float, /) -> None: ...

    @property
    def fast_cycle_time(self) -> float: ...

    @fast_cycle_time.setter
    def fast_cycle_time(self, arg: float, /) -> None: ...

    @property
    def fast_duty_factor(self) -> float: ...

    @fast_duty_factor.setter
    def fast_duty_factor(self, arg: float, /) -> None: ...

    @property
    def speed_adapted(self) -> bool: ...

    def timing_at(self, speed: float) -> tuple[float, float]:
        """
        (cycle_time [s], duty_factor) at speed [m/s] (|v_xy| + |yaw rate| r_hip).
        """

    def reach_speed(self, max_stride: float, limit: float = 1000.0) -> float:
        """
        The speed [m/s] the legs' reach lets through for a command of `limit`: the limit where a stance foot travels at most max_stride [m] in one stance at that speed's timing, else a boundary below it.
        """

    @property
    def swing_time(self) -> float: ...

    @property
    def stance_time(self) -> float: ...

    @property
    def swing_frequency(self) -> float: ...

    @property
    def max_concurrent_swings(self) -> int: ...

    def validate(self, n_legs: int) -> None: ...

    @staticmethod
    def trot(cycle_time: float = 0.9, duty_factor: float = 0.55) -> Gait: ...

    @staticmethod
    def crawl(cycle_time: float = 2.4, duty_factor: float = 0.8) -> Gait: ...

    def __repr__(self) -> str: ...

class GaitScheduler:
    def __init__(self, n_legs: int, gait: Gait) -> None: ...

    def start(self) -> None: ...

    def stop(self) -> None: ...

    @property
    def running(self) -> bool: ...

    def step(self, dt: float) -> Annotated[NDArray[numpy.int32], dict(shape=(None,), order='C')]:
        """
        Advances the clock; returns 1 for each leg whose lift-off phase was crossed.
        """

    def set_gait(self, gait: Gait) -> None: ...

    def set_timing(self, cycle_time: float, duty_factor: float) -> None: ...

    def set_speed(self, speed: float) -> None: ...

    @property
    def gait(self) -> Gait: ...

    @property
    def nominal_gait(self) -> Gait: ...

    @property
    def gait_change_pending(self) -> bool: ...

    @property
    def phase(self) -> float: ...

    @property
    def cycles(self) -> int: ...

class LegPhase(enum.Enum):
    STANCE = 0

    SWING = 1

class FootholdPlan:
    @property
    def linear(self) -> Annotated[NDArray[numpy.float64], dict(shape=(2), order='C', writable=False)]: ...

    @property
    def angular(self) -> Annotated[NDArray[numpy.float64], dict(shape=(2), order='C', writable=False)]: ...

    @property
    def offset(self) -> Annotated[NDArray[numpy.float64], dict(shape=(2), order='C', writable=False)]: ...

    @property
    def feedback(self) -> Annotated[NDArray[numpy.float64], dict(shape=(2), order='C', writable=False)]: ...

    @property
    def delta(self) -> Annotated[NDArray[numpy.float64], dict(shape=(2), order='C', writable=False)]: ...

    @property
    def length(self) -> float: ...

    @property
    def heading(self) -> float: ...

    def __repr__(self) -> str: ...

def plan_foothold(velocity: numpy.typing.ArrayLike, yaw_rate: float, swing_frequency: float, hip: numpy.typing.ArrayLike, virtual_foothold: numpy.typing.ArrayLike, foot: numpy.typing.ArrayLike, feedback: numpy.typing.ArrayLike = ...) -> FootholdPlan:
    """
    Eq. 19 to 25, in the horizontal frame H; `feedback` [m] is added to Delta L_xy (not in the paper).
    """

def swing_trajectory(s: float, step_length: float, step_height: float, swing_frequency: float, reach_depth: float = 0.0, stride_end: float = 1.0) -> tuple[Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)], Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]]:
    """
    Eq. 26 and 29 in the swing frame: (position, velocity) at swing phase s = f_sw t; the horizontal motion over [0, stride_end] (1: the paper).
    """

def step_reflex_trajectory(s: float, step_length: float, step_height: float, swing_frequency: float, reach_depth: float, phase: float, hold: float, lift: float, rise: float = 0.2) -> tuple[Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)], Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]]:
    """
    A swing after a step reflex at swing phase `phase` (not in the paper): (position, velocity) in the swing frame at s; the foot waits at x = hold while it rises by `lift` over `rise` phases, then moves on to step_length.
    """

def swing_frame_rotation(heading_world: float, terrain_roll: float = 0.0, terrain_pitch: float = 0.0) -> Annotated[NDArray[numpy.float64], dict(shape=(3, 3), order='F')]: ...

@overload
def estimate_contact_force(model: RobotModel, foot: int, tau_joints: numpy.typing.ArrayLike) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]:
    """
    Eq. 18 on the model's current update: the foot's contact force in W [N].
    """

@overload
def estimate_contact_force(model: RobotModel, foot: int, tau_joints: numpy.typing.ArrayLike, qdd: numpy.typing.ArrayLike) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]:
    """Eq. 18 with the inertial term (M qdd)_leg."""

def estimate_base_height(model: RobotModel, stance: Sequence[bool]) -> float:
    """Eq. 16, 17 [m]."""

class LocomotionMode(enum.Enum):
    IDLE = 0

    STANDING_UP = 1

    STANDING = 2

    WALKING = 3

    STANDING_DOWN = 4

    DOWN = 5

    DAMPING = 6

    PASSIVE = 7

class SafetyReason(enum.Enum):
    NONE = 0

    REQUESTED = 1

    TILT = 2

    HEIGHT_COLLAPSE = 3

    NO_CONTACT = 4

    JOINT_VELOCITY = 5

    JOINT_POSITION = 6

    TORQUE_SATURATION = 7

    QP_FAILURE = 8

    SENSOR_FAULT = 9

    STALE_SENSORS = 10

class LocomotionParameters:
    def __init__(self) -> None: ...

    @property
    def dt(self) -> float: ...

    @dt.setter
    def dt(self, arg: float, /) -> None: ...

    @property
    def contact_threshold(self) -> float: ...

    @contact_threshold.setter
    def contact_threshold(self, arg: float, /) -> None: ...

    @property
    def haptic_enable_phase(self) -> float: ...

    @haptic_enable_phase.setter
    def haptic_enable_phase(self, arg: float, /) -> None: ...

    @property
    def contact_confirm_time(self) -> float: ...

    @contact_confirm_time.setter
    def contact_confirm_time(self, arg: float, /) -> None: ...

    @property
    def min_normal_force(self) -> float: ...

    @min_normal_force.setter
    def min_normal_force(self, arg: float, /) -> None: ...

    @property
    def idle_damping(self) -> bool: ...

    @idle_damping.setter
    def idle_damping(self, arg: bool, /) -> None: ...

    @property
    def min_height_fraction(self) -> float: ...

    @min_height_fraction.setter
    def min_height_fraction(self, arg: float, /) -> None: ...

    @property
    def max_command_speed(self) -> float: ...

    @max_command_speed.setter
    def max_command_speed(self, arg: float, /) -> None: ...

    @property
    def tilt_envelope(self) -> float: ...

    @tilt_envelope.setter
    def tilt_envelope(self, arg: float, /) -> None: ...

    @property
    def max_command_yaw_rate(self) -> float: ...

    @max_command_yaw_rate.setter
    def max_command_yaw_rate(self, arg: float, /) -> None: ...

    @property
    def max_height_fraction(self) -> float: ...

    @max_height_fraction.setter
    def max_height_fraction(self, arg: float, /) -> None: ...

    @property
    def max_normal_force(self) -> float: ...

    @max_normal_force.setter
    def max_normal_force(self, arg: float, /) -> None: ...

    @property
    def step_height(self) -> float: ...

    @step_height.setter
    def step_height(self, arg: float, /) -> None: ...

    @property
    def clik_gain(self) -> float: ...

    @clik_gain.setter
    def clik_gain(self, arg: float, /) -> None: ...

    @property
    def reach_depth(self) -> float: ...

    @reach_depth.setter
    def reach_depth(self, arg: float, /) -> None: ...

    @property
    def swing_joint_margin(self) -> float: ...

    @swing_joint_margin.setter
    def swing_joint_margin(self, arg: float, /) -> None: ...

    @property
    def end_stop_tolerance(self) -> float: ...

    @end_stop_tolerance.setter
    def end_stop_tolerance(self, arg: float, /) -> None: ...

    @property
    def swing_joint_braking(self) -> float: ...

    @swing_joint_braking.setter
    def swing_joint_braking(self, arg: float, /) -> None: ...

    @property
    def swing_height_weight(self) -> float: ...

    @swing_height_weight.setter
    def swing_height_weight(self, arg: float, /) -> None: ...

    @property
    def touchdown_timeout_phase(self) -> float: ...

    @touchdown_timeout_phase.setter
    def touchdown_timeout_phase(self, arg: float, /) -> None: ...

    @property
    def load_time(self) -> float: ...

    @load_time.setter
    def load_time(self, arg: float, /) -> None: ...

    @property
    def stand_up_time(self) -> float: ...

    @stand_up_time.setter
    def stand_up_time(self, arg: float, /) -> None: ...

    @property
    def stand_down_time(self) -> float: ...

    @stand_down_time.setter
    def stand_down_time(self, arg: float, /) -> None: ...

    @property
    def nominal_height(self) -> float: ...

    @nominal_height.setter
    def nominal_height(self, arg: float, /) -> None: ...

    @property
    def yaw_tracking_window(self) -> float: ...

    @yaw_tracking_window.setter
    def yaw_tracking_window(self, arg: float, /) -> None: ...

    @property
    def orientation_kp(self) -> float: ...

    @orientation_kp.setter
    def orientation_kp(self, arg: float, /) -> None: ...

    @property
    def orientation_kd(self) -> float: ...

    @orientation_kd.setter
    def orientation_kd(self, arg: float, /) -> None: ...

    @property
    def joint_acceleration_limit(self) -> float: ...

    @joint_acceleration_limit.setter
    def joint_acceleration_limit(self, arg: float, /) -> None: ...

    @property
    def height_rate(self) -> float: ...

    @height_rate.setter
    def height_rate(self, arg: float, /) -> None: ...

    @property
    def height_estimate_rate(self) -> float: ...

    @height_estimate_rate.setter
    def height_estimate_rate(self, arg: float, /) -> None: ...

    @property
    def max_height_correction(self) -> float: ...

    @max_height_correction.setter
    def max_height_correction(self, arg: float, /) -> None: ...

    @property
    def linear_acceleration_limit(self) -> float: ...

    @linear_acceleration_limit.setter
    def linear_acceleration_limit(self, arg: float, /) -> None: ...

    @property
    def max_stride(self) -> float: ...

    @max_stride.setter
    def max_stride(self, arg: float, /) -> None: ...

    @property
    def yaw_acceleration_limit(self) -> float: ...

    @yaw_acceleration_limit.setter
    def yaw_acceleration_limit(self, arg: float, /) -> None: ...

    @property
    def orientation_rate(self) -> float: ...

    @orientation_rate.setter
    def orientation_rate(self, arg: float, /) -> None: ...

    @property
    def max_command_tilt(self) -> float: ...

    @max_command_tilt.setter
    def max_command_tilt(self, arg: float, /) -> None: ...

    @property
    def max_step_height(self) -> float: ...

    @max_step_height.setter
    def max_step_height(self, arg: float, /) -> None: ...

    @property
    def swing_impedance(self) -> bool: ...

    @swing_impedance.setter
    def swing_impedance(self, arg: bool, /) -> None: ...

    @property
    def min_stance_legs(self) -> int: ...

    @min_stance_legs.setter
    def min_stance_legs(self, arg: int, /) -> None: ...

    @property
    def liftoff_min_stance_fraction(self) -> float: ...

    @liftoff_min_stance_fraction.setter
    def liftoff_min_stance_fraction(self, arg: float, /) -> None: ...

    @property
    def liftoff_support_wait(self) -> float: ...

    @liftoff_support_wait.setter
    def liftoff_support_wait(self, arg: float, /) -> None: ...

    @property
    def foothold_feedback_gain(self) -> float: ...

    @foothold_feedback_gain.setter
    def foothold_feedback_gain(self, arg: float, /) -> None: ...

    @property
    def swing_stride_end(self) -> float: ...

    @swing_stride_end.setter
    def swing_stride_end(self, arg: float, /) -> None: ...

    @property
    def swing_stride_end_slope(self) -> float: ...

    @swing_stride_end_slope.setter
    def swing_stride_end_slope(self, arg: float, /) -> None: ...

    @property
    def step_reflex_height(self) -> float: ...

    @step_reflex_height.setter
    def step_reflex_height(self, arg: float, /) -> None: ...

    @property
    def step_reflex_error(self) -> float: ...

    @step_reflex_error.setter
    def step_reflex_error(self, arg: float, /) -> None: ...

    @property
    def step_reflex_retract(self) -> float: ...

    @step_reflex_retract.setter
    def step_reflex_retract(self, arg: float, /) -> None: ...

    @property
    def step_reflex_rise(self) -> float: ...

    @step_reflex_rise.setter
    def step_reflex_rise(self, arg: float, /) -> None: ...

    @property
    def step_reflex_max_phase(self) -> float: ...

    @step_reflex_max_phase.setter
    def step_reflex_max_phase(self, arg: float, /) -> None: ...

    @property
    def torque_limits_release_error(self) -> float: ...

    @torque_limits_release_error.setter
    def torque_limits_release_error(self, arg: float, /) -> None: ...

    @property
    def torque_limits_release_time(self) -> float: ...

    @torque_limits_release_time.setter
    def torque_limits_release_time(self, arg: float, /) -> None: ...

    @property
    def torque_limits_release_confirm_time(self) -> float: ...

    @torque_limits_release_confirm_time.setter
    def torque_limits_release_confirm_time(self, arg: float, /) -> None: ...

    @property
    def torque_limits_speed(self) -> float: ...

    @torque_limits_speed.setter
    def torque_limits_speed(self, arg: float, /) -> None: ...

    @property
    def torque_limits_saturation(self) -> float: ...

    @torque_limits_saturation.setter
    def torque_limits_saturation(self, arg: float, /) -> None: ...

    @property
    def torque_limits_saturation_time(self) -> float: ...

    @torque_limits_saturation_time.setter
    def torque_limits_saturation_time(self, arg: float, /) -> None: ...

    @property
    def torque_limits_saturation_hold(self) -> float: ...

    @torque_limits_saturation_hold.setter
    def torque_limits_saturation_hold(self, arg: float, /) -> None: ...

    @property
    def torque_limits_walk_start(self) -> bool: ...

    @torque_limits_walk_start.setter
    def torque_limits_walk_start(self, arg: bool, /) -> None: ...

    @property
    def velocity_accelerometer(self) -> bool: ...

    @velocity_accelerometer.setter
    def velocity_accelerometer(self, arg: bool, /) -> None: ...

    @property
    def velocity_fusion_time(self) -> float: ...

    @velocity_fusion_time.setter
    def velocity_fusion_time(self, arg: float, /) -> None: ...

    @property
    def max_command_lateral_speed(self) -> float: ...

    @max_command_lateral_speed.setter
    def max_command_lateral_speed(self, arg: float, /) -> None: ...

    @property
    def foothold_feedback_max(self) -> float: ...

    @foothold_feedback_max.setter
    def foothold_feedback_max(self, arg: float, /) -> None: ...

    @property
    def foothold_feedback_time(self) -> float: ...

    @foothold_feedback_time.setter
    def foothold_feedback_time(self, arg: float, /) -> None: ...

    @property
    def velocity_filter_time(self) -> float: ...

    @velocity_filter_time.setter
    def velocity_filter_time(self, arg: float, /) -> None: ...

    @property
    def velocity_consensus_gate(self) -> float: ...

    @velocity_consensus_gate.setter
    def velocity_consensus_gate(self, arg: float, /) -> None: ...

    @property
    def contact_estimator_acceleration(self) -> bool: ...

    @contact_estimator_acceleration.setter
    def contact_estimator_acceleration(self, arg: bool, /) -> None: ...

    @property
    def acceleration_filter_time(self) -> float: ...

    @acceleration_filter_time.setter
    def acceleration_filter_time(self, arg: float, /) -> None: ...

    @property
    def torque_limits(self) -> bool: ...

    @torque_limits.setter
    def torque_limits(self, arg: bool, /) -> None: ...

    @property
    def carry_stance_lag(self) -> bool: ...

    @carry_stance_lag.setter
    def carry_stance_lag(self, arg: bool, /) -> None: ...

    @property
    def max_stance_lag(self) -> float: ...

    @max_stance_lag.setter
    def max_stance_lag(self, arg: float, /) -> None: ...

    @property
    def center_footholds_on_com(self) -> bool: ...

    @center_footholds_on_com.setter
    def center_footholds_on_com(self, arg: bool, /) -> None: ...

    @property
    def liftoff_keep_pairs(self) -> bool: ...

    @liftoff_keep_pairs.setter
    def liftoff_keep_pairs(self, arg: bool, /) -> None: ...

    @property
    def liftoff_queue_in_swing(self) -> bool: ...

    @liftoff_queue_in_swing.setter
    def liftoff_queue_in_swing(self, arg: bool, /) -> None: ...

    @property
    def heading_rate_filter_time(self) -> float: ...

    @heading_rate_filter_time.setter
    def heading_rate_filter_time(self, arg: float, /) -> None: ...

    @property
    def stance_kp(self) -> float: ...

    @stance_kp.setter
    def stance_kp(self, arg: float, /) -> None: ...

    @property
    def stance_kd(self) -> float: ...

    @stance_kd.setter
    def stance_kd(self, arg: float, /) -> None: ...

    @property
    def swing_kp(self) -> float: ...

    @swing_kp.setter
    def swing_kp(self, arg: float, /) -> None: ...

    @property
    def swing_kd(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @swing_kd.setter
    def swing_kd(self, arg: numpy.typing.ArrayLike, /) -> None: ...

    @property
    def nominal_posture(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @nominal_posture.setter
    def nominal_posture(self, arg: numpy.typing.ArrayLike, /) -> None: ...

    @property
    def rest_posture(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @rest_posture.setter
    def rest_posture(self, arg: numpy.typing.ArrayLike, /) -> None: ...

    @property
    def terrain_rpy(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @terrain_rpy.setter
    def terrain_rpy(self, arg: numpy.typing.ArrayLike, /) -> None: ...

    @property
    def terrain_estimation(self) -> bool: ...

    @terrain_estimation.setter
    def terrain_estimation(self, arg: bool, /) -> None: ...

    @property
    def terrain_filter_time(self) -> float: ...

    @terrain_filter_time.setter
    def terrain_filter_time(self, arg: float, /) -> None: ...

    @property
    def terrain_max_inclination(self) -> float: ...

    @terrain_max_inclination.setter
    def terrain_max_inclination(self, arg: float, /) -> None: ...

    @property
    def terrain_orientation_fraction(self) -> float: ...

    @terrain_orientation_fraction.setter
    def terrain_orientation_fraction(self, arg: float, /) -> None: ...

    @property
    def friction_margin_gain(self) -> float: ...

    @friction_margin_gain.setter
    def friction_margin_gain(self, arg: float, /) -> None: ...

    @property
    def friction_margin_max(self) -> float: ...

    @friction_margin_max.setter
    def friction_margin_max(self, arg: float, /) -> None: ...

    @property
    def friction_margin_distance(self) -> float: ...

    @friction_margin_distance.setter
    def friction_margin_distance(self, arg: float, /) -> None: ...

    @property
    def safety_supervisor(self) -> bool: ...

    @safety_supervisor.setter
    def safety_supervisor(self, arg: bool, /) -> None: ...

    @property
    def safety_max_tilt(self) -> float: ...

    @safety_max_tilt.setter
    def safety_max_tilt(self, arg: float, /) -> None: ...

    @property
    def safety_min_height_fraction(self) -> float: ...

    @safety_min_height_fraction.setter
    def safety_min_height_fraction(self, arg: float, /) -> None: ...

    @property
    def safety_height_time(self) -> float: ...

    @safety_height_time.setter
    def safety_height_time(self, arg: float, /) -> None: ...

    @property
    def safety_no_contact_time(self) -> float: ...

    @safety_no_contact_time.setter
    def safety_no_contact_time(self, arg: float, /) -> None: ...

    @property
    def safety_velocity_margin(self) -> float: ...

    @safety_velocity_margin.setter
    def safety_velocity_margin(self, arg: float, /) -> None: ...

    @property
    def safety_velocity_time(self) -> float: ...

    @safety_velocity_time.setter
    def safety_velocity_time(self, arg: float, /) -> None: ...

    @property
    def safety_position_margin(self) -> float: ...

    @safety_position_margin.setter
    def safety_position_margin(self, arg: float, /) -> None: ...

    @property
    def safety_position_time(self) -> float: ...

    @safety_position_time.setter
    def safety_position_time(self, arg: float, /) -> None: ...

    @property
    def safety_saturation_time(self) -> float: ...

    @safety_saturation_time.setter
    def safety_saturation_time(self, arg: float, /) -> None: ...

    @property
    def safety_qp_failure_time(self) -> float: ...

    @safety_qp_failure_time.setter
    def safety_qp_failure_time(self, arg: float, /) -> None: ...

    @property
    def safety_sensor_fault_time(self) -> float: ...

    @safety_sensor_fault_time.setter
    def safety_sensor_fault_time(self, arg: float, /) -> None: ...

    @property
    def safety_stale_time(self) -> float: ...

    @safety_stale_time.setter
    def safety_stale_time(self, arg: float, /) -> None: ...

    @property
    def damping_kd(self) -> float: ...

    @damping_kd.setter
    def damping_kd(self, arg: float, /) -> None: ...

    @property
    def damping_torque_fraction(self) -> float: ...

    @damping_torque_fraction.setter
    def damping_torque_fraction(self, arg: float, /) -> None: ...

    @property
    def safety_upright_tilt(self) -> float: ...

    @safety_upright_tilt.setter
    def safety_upright_tilt(self, arg: float, /) -> None: ...

    @property
    def safety_still_speed(self) -> float: ...

    @safety_still_speed.setter
    def safety_still_speed(self, arg: float, /) -> None: ...

    @property
    def safety_still_time(self) -> float: ...

    @safety_still_time.setter
    def safety_still_time(self, arg: float, /) -> None: ...

    def validate(self, n_joints: int, n_feet: int) -> None: ...

    def __repr__(self) -> str: ...

class ParametersView(LocomotionParameters):
    """
    A controller's parameters, read-only: change them with set_parameters().
    """

    def __setattr__(self, arg0: str, arg1: object, /) -> None: ...

    def copy(self) -> LocomotionParameters:
        """A modifiable copy (for set_parameters or a new controller)."""

def with_changes(parameters: LocomotionParameters, **changes) -> LocomotionParameters:
    """
    A copy of the parameters with keyword changes; UnknownNameError for a name that is no field.
    """

class LocomotionCommand:
    def __init__(self) -> None: ...

    @property
    def twist(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @twist.setter
    def twist(self, arg: numpy.typing.ArrayLike, /) -> None: ...

    @property
    def rpy(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @rpy.setter
    def rpy(self, arg: numpy.typing.ArrayLike, /) -> None: ...

    @property
    def height(self) -> float: ...

    @height.setter
    def height(self, arg: float, /) -> None: ...

    @property
    def step_height(self) -> float: ...

    @step_height.setter
    def step_height(self, arg: float, /) -> None: ...

    def validate(self, parameters: LocomotionParameters) -> None:
        """
        NonFiniteError or InvalidParameterError against the parameters' limits.
        """

    def __repr__(self) -> str: ...

class LocomotionTimings:
    @property
    def model_us(self) -> float: ...

    @property
    def wpg_us(self) -> float: ...

    @property
    def wbc_us(self) -> float: ...

    @property
    def total_us(self) -> float: ...

class LocomotionController:
    def __init__(self, model: RobotModel | None, parameters: LocomotionParameters, gaits: Sequence[Gait], stack: str = 'S1', settings: HqpSettings = ..., friction: float = 0.8, s1_weights: S1Weights = ...) -> None: ...

    @overload
    def update(self, quat: numpy.typing.ArrayLike, gyro: numpy.typing.ArrayLike, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau_measured: numpy.typing.ArrayLike) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]:
        """
        One tick from the sensors; returns the torques (a read-only view, valid until the next tick).
        """

    @overload
    def update(self, quat: numpy.typing.ArrayLike, gyro: numpy.typing.ArrayLike, accelerometer: numpy.typing.ArrayLike, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau_measured: numpy.typing.ArrayLike) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]:
        """
        One tick with the IMU's accelerometer too (specific force in the base frame [m/s^2], +g up at rest; used by velocity_accelerometer); returns the torques.
        """

    @property
    def accelerometer_rejected(self) -> int:
        """
        Accelerometer readings not used (non-finite or above kMaxSpecificForce) since construction.
        """

    def set_command(self, command: LocomotionCommand) -> None: ...

    @property
    def command(self) -> LocomotionCommand: ...

    @property
    def twist(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    def stand_up(self) -> None: ...

    def stand_down(self) -> None: ...

    def start_walking(self) -> None: ...

    def stop_walking(self) -> None: ...

    def set_gait(self, name: str) -> None: ...

    def set_gait_timing(self, cycle_time: float, duty_factor: float) -> None: ...

    def damp(self) -> None:
        """Safe mode Damping now: tau = -Kd dq, bounded."""

    def passive(self) -> None:
        """Safe mode Passive now: zero torques."""

    def reset(self) -> None:
        """
        Leaves a safe mode for Idle, the robot upright or lying still (else StateError).
        """

    @property
    def can_leave_safe_mode(self) -> bool: ...

    @property
    def in_safe_mode(self) -> bool: ...

    @property
    def safety_reason(self) -> SafetyReason: ...

    @property
    def safety_time(self) -> float:
        """When the safe mode began [s of the controller's time]."""

    @property
    def sensors_replaced(self) -> int:
        """Readings replaced by their last good value this tick."""

    @property
    def parameters(self) -> ParametersView:
        """The parameters in use (read-only; see set_parameters)."""

    def set_parameters(self, parameters: LocomotionParameters | None = None, **changes) -> None:
        """
        New parameters (a LocomotionParameters, or keyword changes to the current ones), checked; dt, nominal_posture, rest_posture, torque_limits, torque_limits_speed's finiteness, whether torque_limits_saturation is 0, and center_footholds_on_com are fixed.
        """

    @property
    def mode(self) -> LocomotionMode: ...

    @property
    def stack(self) -> str: ...

    @property
    def walk_requested(self) -> bool: ...

    @property
    def time(self) -> float: ...

    @property
    def gait(self) -> Gait: ...

    @property
    def gait_index(self) -> int: ...

    @property
    def gaits(self) -> list[Gait]: ...

    @property
    def gait_phase(self) -> float: ...

    @property
    def gait_change_pending(self) -> bool: ...

    def leg_phase(self, leg: int) -> LegPhase: ...

    def swing_phase(self, leg: int) -> float: ...

    def contact_detected(self, leg: int) -> bool: ...

    def slip_detected(self, leg: int) -> bool: ...

    def foothold(self, leg: int) -> FootholdPlan: ...

    @property
    def estimated_forces(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3, None), order='F')]: ...

    @property
    def estimated_height(self) -> float: ...

    @property
    def height_reference(self) -> float: ...

    @property
    def foot_reference(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3, None), order='F')]: ...

    @property
    def foot_velocity_reference(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3, None), order='F')]: ...

    @property
    def joint_reference(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def joint_velocity_reference(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def orientation_reference_rpy(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @property
    def terrain_inclination(self) -> Annotated[NDArray[numpy.float64], dict(shape=(2), order='C', writable=False)]: ...

    @property
    def estimated_velocity(self) -> Annotated[NDArray[numpy.float64], dict(shape=(3), order='C', writable=False)]: ...

    @property
    def released_ticks(self) -> int: ...

    @property
    def torque_limits_engaged(self) -> bool: ...

    @property
    def saturation(self) -> float:
        """
        Low-pass fraction of the ticks with an output torque at its effort limit (torque_limits_saturation).
        """

    @property
    def torques(self) -> Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', writable=False)]: ...

    @property
    def late_touchdowns(self) -> int: ...

    @property
    def step_reflexes(self) -> int: ...

    @property
    def touchdowns(self) -> int: ...

    @property
    def saturated_ticks(self) -> int: ...

    @property
    def timings(self) -> LocomotionTimings: ...

    @property
    def wbc(self) -> WholeBodyController: ...

    @property
    def model(self) -> RobotModel: ...

    @property
    def orientation_task(self) -> OrientationTask: ...

    @property
    def posture_task(self) -> PosturalTask: ...

    @property
    def contacts(self) -> ContactSet: ...

    def log_fields(self) -> list[str]:
        """Names of the columns write_log fills, in order."""

    @property
    def log_size(self) -> int: ...

    def write_log(self, row: Annotated[NDArray[numpy.float64], dict(shape=(None,), order='C', device='cpu')]) -> None:
        """
        Writes this tick's diagnostics into a float64 row (see log_fields); no allocation.
        """

    def __repr__(self) -> str: ...
