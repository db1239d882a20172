"""Bad input raises a typed error (root legato.LegatoError) that names what was expected."""
import numpy as np
import pytest

import legato
from legato import errors

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])


@pytest.fixture(scope="module")
def ctrl():
    return legato.make_controller("hyq", stack="S1")


def test_wrong_sizes(ctrl):
    with pytest.raises(errors.DimensionError, match="q_joints must have 12 entries, got 11"):
        ctrl.wbc.update(IDENTITY, np.zeros(3), np.zeros(11), np.zeros(12))
    with pytest.raises(errors.DimensionError, match="postural q_d must have 12"):
        ctrl.tasks.posture.set_reference(np.zeros(13), np.zeros(12))
    layout = legato.VariableLayout.of(ctrl.model)
    t = legato.LinearTask(layout, 2)
    with pytest.raises(errors.DimensionError, match="must be 2x30, got 2x29"):
        t.set(np.zeros((2, 29)), np.zeros(2))


def test_non_finite_inputs(ctrl):
    q = ctrl.profile.nominal_posture.copy()
    q[3] = np.nan
    with pytest.raises(errors.NonFiniteError, match="q_joints must be finite.*index 3"):
        ctrl.wbc.update(IDENTITY, np.zeros(3), q, np.zeros(12))
    with pytest.raises(errors.NonFiniteError, match="omega_base_local"):
        ctrl.wbc.update(IDENTITY, np.array([0, np.inf, 0]), ctrl.profile.nominal_posture, np.zeros(12))
    with pytest.raises(errors.InvalidParameterError, match="non-zero quaternion"):
        ctrl.wbc.update(np.zeros(4), np.zeros(3), ctrl.profile.nominal_posture, np.zeros(12))


def test_gains_not_positive_definite(ctrl):
    with pytest.raises(errors.InvalidParameterError, match="postural Kp must be non-negative.*-1"):
        kp = np.full(12, 500.0)
        kp[4] = -1.0
        ctrl.tasks.posture.set_gains(kp, np.full(12, 20.0))
    with pytest.raises(errors.InvalidParameterError, match="orientation Kd must be positive"):
        ctrl.tasks.orientation.set_gains(np.full(3, 1000.0), np.zeros(3))
    with pytest.raises(errors.InvalidParameterError, match="positive semi-definite"):
        ctrl.tasks.orientation.set_weight_matrix(np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(errors.InvalidParameterError, match="weight"):
        ctrl.tasks.orientation.set_weight(-2.0)


def test_friction_and_bounds(ctrl):
    with pytest.raises(errors.InvalidParameterError, match="friction coefficient must be.*> 0, got 0"):
        ctrl.contacts.set_friction(0, 0.0)
    with pytest.raises(errors.InvalidParameterError, match="friction"):
        ctrl.contacts.set_friction(0, -0.5)
    with pytest.raises(errors.InvalidParameterError, match="force_min must be <= force_max"):
        ctrl.contacts.set_force_bounds(0, np.array([0, 0, 30.0]), np.array([10, 10, 20.0]))
    with pytest.raises(errors.UnknownNameError, match=r"foot index must be in \[0, 4\), got 7"):
        ctrl.contacts.set_stance(7, True)
    with pytest.raises(errors.InvalidParameterError, match="force regularization must be > 0"):
        legato.make_controller("hyq", force_regularization=0.0)


def test_unknown_names(ctrl):
    with pytest.raises(errors.UnknownNameError, match="unknown joint 'knee'; joints are: lf_haa_joint"):
        ctrl.model.joint_index("knee")
    with pytest.raises(errors.UnknownNameError, match="no task 'swing'"):
        ctrl.wbc.task("swing")
    with pytest.raises(errors.UnknownNameError, match="foot frame 'paw' is not in the model"):
        legato.RobotModel.from_urdf_file(str(ctrl.profile.urdf), ["paw"])
    with pytest.raises(errors.UnknownNameError, match="unknown robot 'spot'"):
        legato.load_profile("spot")
    with pytest.raises(errors.UnknownNameError, match="stack must be 'S1' or 'S3'"):
        legato.make_controller("hyq", stack="S2")
    with pytest.raises(errors.InvalidParameterError, match="unknown QP back-end 'osqp'"):
        legato.make_controller("hyq", backend="osqp")


def test_unreadable_urdf(tmp_path):
    with pytest.raises(errors.ModelError, match="cannot read the URDF file"):
        legato.RobotModel.from_urdf_file(str(tmp_path / "missing.urdf"), ["foot"])
    with pytest.raises(errors.ModelError, match="cannot build a model from the URDF"):
        legato.RobotModel.from_urdf_string("<robot name='x'><link", ["foot"])


def test_errors_share_one_root():
    for cls in (errors.DimensionError, errors.NonFiniteError, errors.InvalidParameterError,
                errors.UnknownNameError, errors.ModelError, errors.StackError):
        assert issubclass(cls, legato.LegatoError)


def test_bad_stack(ctrl):
    with pytest.raises(errors.StackError, match="'<<' expects a Constraint, got int"):
        ctrl.tasks.posture << 3
    with pytest.raises(errors.StackError, match="needs at least one level"):
        legato.WholeBodyController(ctrl.model, ctrl.contacts, legato.Stack())
    # A task built for a model of another size (HyQ with three feet: 27 variables, not 30).
    three_feet = legato.RobotModel.from_urdf_file(str(ctrl.profile.urdf), ["lf_foot", "rf_foot", "lh_foot"])
    with pytest.raises(errors.StackError, match="has 27 variables, the controller 30"):
        legato.WholeBodyController(ctrl.model, ctrl.contacts, legato.Stack(legato.Level(legato.OrientationTask(three_feet))))
    with pytest.raises(errors.InvalidParameterError, match="weight must be finite and >= 0"):
        -1.0 * ctrl.tasks.posture
    with pytest.raises(TypeError):
        ctrl.tasks.posture + 3
