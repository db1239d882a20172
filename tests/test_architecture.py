"""One definition of each thing, the plant apart from the controller, and the defects found on
the way (issue 8): each test here failed on the code before that issue."""

import importlib.metadata
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import legato
from legato import errors

ROOT = Path(__file__).resolve().parents[1]
IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])


# ------------------------------------------------------------------ one definition of each thing
def test_one_version_number():
    cmake = (ROOT / "CMakeLists.txt").read_text()
    version = re.search(r"project\(legato VERSION ([0-9.]+)", cmake).group(1)
    assert legato.__version__ == version == importlib.metadata.version("legato")
    assert legato._core.__version__ == version


def test_stacks_come_from_the_cpp_core():
    """S1, S3 and the notation are the core's: the same stack whichever way it is built."""
    ctrl = legato.make_controller("hyq", stack="S3")
    t = ctrl.tasks
    assert isinstance(t, legato.StandardTasks)
    by_hand = t.all_contacts() / t.orientation / t.posture << t.dynamics << t.friction << t.joint_acceleration << t.force_bounds
    assert by_hand.describe() == t.s3().describe() == ctrl.wbc.stack.describe()
    weighted = (1e6 * t.all_contacts() + 1e3 * t.orientation + t.posture) << t.dynamics << t.friction << t.joint_acceleration << t.force_bounds
    assert weighted.describe() == t.s1().describe() == legato.s1(t).describe()
    assert t.s1(legato.S1Weights(1e4, 10.0)).describe().startswith("10000*contact_lf_foot")
    for name in ("s1", "S1", "s3", "S3"):
        assert legato.parse_stack_kind(name).name == name.upper()
    with pytest.raises(errors.UnknownNameError, match="stack must be 'S1' or 'S3', got 'S2'"):
        legato.parse_stack_kind("S2")
    with pytest.raises(errors.UnknownNameError, match="stack must be 'S1' or 'S3'"):
        legato.make_locomotion("hyq", stack="S2")


def test_no_bound_is_one_constant():
    """The cascade writes +-NO_BOUND for a free side, which every back-end reads as no bound (it
    used to write 1e9, which the active-set back-end took as 32 real rows)."""
    ctrl = legato.make_controller("hyq", stack="S1")
    p = ctrl.profile.nominal_posture
    ctrl.wbc.update(IDENTITY, np.zeros(3), p, np.zeros(12))
    P = ctrl.wbc.problem(0)
    np.testing.assert_array_equal(P.lb[:6], -legato.NO_BOUND)  # the base's accelerations are free
    np.testing.assert_array_equal(P.ub[:6], legato.NO_BOUND)
    np.testing.assert_array_equal(P.lb[6:18], -ctrl.profile.joint_acceleration_limit)
    # A finite large bound is a bound; NO_BOUND and infinity are none.
    for backend in ("activeset", "proxqp"):
        for lb, expected in ((-1e6, -1e6), (-legato.NO_BOUND, -1e7), (-np.inf, -1e7)):
            status, x = legato.solve_qp(np.eye(1), np.array([1e7]), np.zeros((0, 1)), np.zeros(0), np.zeros((0, 1)),
                                        np.zeros(0), np.zeros(0), np.array([lb]), np.array([legato.NO_BOUND]),
                                        backend=backend)
            assert status == legato.QpStatus.SOLVED
            assert x[0] == pytest.approx(expected, rel=1e-6), (backend, lb)


def test_run_log_schema_is_the_controllers():
    loco = legato.make_locomotion("anymal_c")
    fields = loco.log_fields()
    assert len(fields) == loco.log_size == len(set(fields))
    q = loco.profile.nominal_posture
    loco.stand_up()
    for _ in range(5):
        loco.update(IDENTITY, np.zeros(3), q, np.zeros(12), np.zeros(12))
    row = np.zeros(loco.log_size)
    loco.write_log(row)
    col = fields.index
    assert row[col("mode")] == loco.mode.value == legato.LocomotionMode.STANDING_UP.value
    np.testing.assert_array_equal(row[[col(f"tau_{j}") for j in range(12)]], loco.torques)
    np.testing.assert_array_equal(row[[col(f"force_estimate_{i}_{a}") for i in range(4) for a in "xyz"]],
                                  loco.estimated_forces.T.ravel())
    assert row[col("wbc_status")] == loco.wbc.status.value
    with pytest.raises(errors.DimensionError, match="the log row must have"):
        loco.write_log(np.zeros(loco.log_size - 1))


def test_rpy_composition_in_both_representations():
    import pinocchio as pin

    rng = np.random.default_rng(4)
    for r, p, y in rng.uniform(-3, 3, (50, 3)):
        R = np.asarray(legato.rotation_from_rpy(r, p, y))
        np.testing.assert_allclose(R, pin.rpy.rpyToMatrix(r, p, y), atol=1e-15)
        x, yq, z, w = legato.quaternion_from_rpy(r, p, y)
        np.testing.assert_allclose(R, pin.Quaternion(w, x, yq, z).toRotationMatrix(), atol=1e-15)


def test_legs_to_joints_maps_the_feet_order_to_the_models():
    model, profile = legato.load_robot("hyq")
    # Pinocchio orders HyQ's joints LF, LH, RF, RH; the feet are LF, RF, LH, RH.
    assert model.joint_names[3] == "lh_haa_joint"
    front, hind = [-0.2, 0.75, -1.5], [-0.2, -0.75, 1.5]
    np.testing.assert_array_equal(model.legs_to_joints([front, front, hind, hind]), profile.nominal_posture)
    with pytest.raises(errors.DimensionError, match="one \\(hip, thigh, knee\\) triple per foot \\(4\\), got 3"):
        model.legs_to_joints([front, front, hind])


def test_leg_jacobian_and_mass_block():
    model, profile = legato.load_robot("hyq")
    rng = np.random.default_rng(2)
    model.update(IDENTITY, rng.normal(0, 0.2, 3), profile.nominal_posture + rng.normal(0, 0.1, 12), rng.normal(0, 1, 12))
    for foot in range(4):
        leg = [6 + j for j in model.leg_joints(foot)]
        np.testing.assert_array_equal(model.leg_jacobian(foot), model.foot_jacobian(foot)[:, leg])
        np.testing.assert_array_equal(model.leg_mass_matrix(foot), model.mass_matrix[np.ix_(leg, leg)])


# ------------------------------------------------------------------ defects found on the way
def test_parameters_cannot_be_changed_silently():
    """`loco.parameters.max_stride = 0.1` used to change a copy and nothing else."""
    loco = legato.make_locomotion("hyq", safety_supervisor=False)  # fed a frozen state below
    with pytest.raises(errors.InvalidParameterError, match="read-only; use loco.set_parameters\\(max_stride"):
        loco.parameters.max_stride = 0.1
    loco.set_parameters(max_stride=0.1)
    assert loco.parameters.max_stride == 0.1
    with pytest.raises(errors.InvalidParameterError, match="max_stride must be a finite value > 0"):
        loco.set_parameters(max_stride=-1.0)
    assert loco.parameters.max_stride == 0.1  # a refused change leaves the parameters as they were
    with pytest.raises(errors.InvalidParameterError, match="nominal_posture is fixed"):
        loco.set_parameters(nominal_posture=np.zeros(12))
    with pytest.raises(errors.UnknownNameError, match="unknown locomotion parameter 'max_strid'"):
        loco.set_parameters(max_strid=0.1)
    # It takes effect: the twist in use is scaled to the new stride.
    q = loco.profile.nominal_posture
    loco.set_command(legato.command(vx=1.0))
    loco.stand_up()
    loco.start_walking()
    for _ in range(3000):  # Idle -> stand-up (2 s) -> walking; the twist ramps at 0.5 m/s^2
        loco.update(IDENTITY, np.zeros(3), q, np.zeros(12), np.zeros(12))
    v_max = 0.1 / loco.gait.stance_time  # 0.19 m/s, where 0.35 m of stride allowed 0.67
    assert loco.mode == legato.LocomotionMode.WALKING
    assert loco.twist[0] == pytest.approx(v_max, rel=1e-9)


def test_null_model_is_a_typed_error():
    """The controller dereferenced its model before checking it (a crash, not an error)."""
    with pytest.raises(errors.ModelError, match="needs a robot model, got none"):
        legato.LocomotionController(None, legato.LocomotionParameters(), [legato.Gait.trot()])


def test_tick_constants_are_named_parameters():
    loco = legato.make_locomotion("hyq", max_command_tilt=0.2, max_step_height=0.2)
    loco.set_command(legato.command(roll=0.15, step_height=0.15))
    with pytest.raises(errors.InvalidParameterError, match="within \\+-0.200000 rad"):
        loco.set_command(legato.command(roll=0.25))
    with pytest.raises(errors.InvalidParameterError, match="step_height must be <= 0.200000 m"):
        loco.set_command(legato.command(step_height=0.3))
    for name, bad in (("liftoff_min_stance_fraction", 1.5), ("max_stance_lag", 0.0),
                      ("heading_rate_filter_time", -0.02), ("min_stance_legs", 0), ("min_stance_legs", 4)):
        with pytest.raises(errors.InvalidParameterError, match=name):
            legato.make_locomotion("hyq", **{name: bad})


def test_each_foot_is_detected_along_its_own_terrain_normal():
    """Contact detection read foot 0's terrain normal for every foot."""
    loco = legato.make_locomotion("hyq", contact_estimator_acceleration=False)
    model = loco.model
    q = loco.profile.nominal_posture
    loco.update(IDENTITY, np.zeros(3), q, np.zeros(12), np.zeros(12))
    # Measured torques of a static leg pushed by 80 N along x at RF, nothing elsewhere.
    F = np.zeros(12)
    F[3:6] = [80.0, 0.0, 0.0]
    tau = (model.nonlinear_effects - model.feet_jacobian.T @ F)[6:]
    loco.update(IDENTITY, np.zeros(3), q, np.zeros(12), tau)
    np.testing.assert_allclose(loco.estimated_forces[:, 1], [80.0, 0.0, 0.0], atol=1e-6)
    assert not loco.contact_detected(1)  # along z, 0 N < 50 N
    loco.contacts.set_normal(1, np.array([1.0, 0.0, 0.0]))
    loco.update(IDENTITY, np.zeros(3), q, np.zeros(12), tau)
    assert loco.contact_detected(1)  # along its own normal, 80 N > 50 N
    assert not loco.contact_detected(0)


def test_log_joint_columns_match_their_labels():
    """qpos / qvel joint columns were in MuJoCo's joint order, labelled in the model's."""
    from legato.sim.runner import CommandSchedule, Simulation

    log = Simulation("hyq").run(0.3, CommandSchedule([]), walk_start=0.3)
    names = log.meta["joint_names"]
    assert names[3] == "lh_haa_joint"  # HyQ: the model's order differs from MuJoCo's
    # MuJoCo's sensors hold the state before the last step: the encoders at tick k+1 read qpos at k.
    for j in names:
        np.testing.assert_array_equal(log.column("qpos", f"q_{j}")[:-1], log.column("inputs", f"q_{j}")[1:])
        np.testing.assert_array_equal(log.column("qvel", f"dq_{j}")[:-1], log.column("inputs", f"dq_{j}")[1:])


# ------------------------------------------------------------------ the plant apart from the controller
def test_simulation_is_handed_its_controller():
    from legato.sim.runner import CommandPoint, CommandSchedule, Simulation

    loco = legato.make_locomotion("anymal_c", stack="S3", step_height=0.12)
    sim = Simulation("anymal_c", loco)
    assert sim.ctrl is loco and sim.stack == "S3"
    log = sim.run(1.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True)]), walk_start=2.5)
    assert log.meta["stack"] == "S3" and not log.summary["fell"]
    with pytest.raises(errors.InvalidParameterError, match="not for hyq"):
        Simulation("hyq", legato.make_locomotion("anymal_c"))
    with pytest.raises(errors.InvalidParameterError, match="stack 'S1' differs from the controller's 'S3'"):
        Simulation("anymal_c", legato.make_locomotion("anymal_c", stack="S3"), stack="S1")


def test_plant_knows_nothing_of_the_controller():
    """The plant's modules import no controller; the controller's none of MuJoCo."""
    import ast

    def imports(path):
        names = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                names |= {f"{node.module}.{a.name}" for a in node.names} | {node.module}
            elif isinstance(node, ast.Import):
                names |= {a.name for a in node.names}
        return names

    src = ROOT / "src" / "legato"
    for f in ("plant.py", "sensors.py", "urdf_to_mjspec.py", "terrain.py"):
        found = imports(src / "sim" / f)
        assert not {n for n in found if n.startswith(("legato.locomotion", "legato.wbc", "legato.sim.runner"))
                    or "Controller" in n or "Locomotion" in n}, (f, found)
    for f in ("locomotion.py", "wbc.py", "robots/__init__.py"):
        assert not {n for n in imports(src / f) if n.startswith(("mujoco", "legato.sim"))}, f
    assert not list((ROOT / "cpp").rglob("*mujoco*"))


# ------------------------------------------------------------------ packaging and the Python API
def test_core_imports_without_the_sim_extra(tmp_path):
    """Without MuJoCo, matplotlib and imageio, the controller works and legato.sim names the extra."""
    script = tmp_path / "no_sim.py"
    script.write_text(
        "import sys\n"
        "for m in ('mujoco', 'matplotlib', 'imageio_ffmpeg'):\n"
        "    sys.modules[m] = None\n"
        "import legato\n"
        "loco = legato.make_locomotion('hyq')\n"
        "ctrl = legato.make_controller('anymal_c', stack='S3')\n"
        "import legato.eval.metrics, legato.scenarios\n"
        "try:\n"
        "    import legato.sim\n"
        "except ImportError as e:\n"
        "    print('IMPORT-ERROR', e)\n")
    out = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "IMPORT-ERROR legato.sim needs MuJoCo" in out.stdout and "pip install 'legato[sim]'" in out.stdout


def test_all_names_exist_and_the_core_is_exported():
    for name in legato.__all__:
        assert hasattr(legato, name), name
    public = {n for n in dir(legato._core) if not n.startswith("_")}
    assert public - set(legato.__all__) == set(), "core names missing from legato.__all__"


def test_type_stubs_match_the_compiled_module(tmp_path):
    """src/legato/_core.pyi is nanobind's stubgen output for this build (regenerate it with
    `python -m nanobind.stubgen -m legato._core -o src/legato/_core.pyi`)."""
    stubgen = pytest.importorskip("nanobind.stubgen")
    out = tmp_path / "_core.pyi"
    subprocess.run([sys.executable, "-m", "nanobind.stubgen", "-m", "legato._core", "-o", str(out)], check=True,
                   capture_output=True, timeout=120)
    assert stubgen is not None
    assert out.read_text() == (ROOT / "src" / "legato" / "_core.pyi").read_text()


def test_arrays_from_lists_and_clear_shape_errors():
    loco = legato.make_locomotion("hyq")
    q = list(loco.profile.nominal_posture)
    tau = loco.update([0, 0, 0, 1], (0, 0, 0), q, [0.0] * 12, [0] * 12)  # lists, tuples, ints
    assert tau.shape == (12,) and not tau.flags.writeable  # a read-only view of the torques
    with pytest.raises(errors.DimensionError, match="expected an array of 4 numbers, got shape \\(3,\\)"):
        loco.update([0, 0, 1], [0, 0, 0], q, [0.0] * 12, [0.0] * 12)
    with pytest.raises(errors.DimensionError, match="expected an array of 3 numbers, got shape \\(2, 2\\)"):
        loco.update([0, 0, 0, 1], [[0, 0], [0, 0]], q, [0.0] * 12, [0.0] * 12)
    with pytest.raises(errors.DimensionError, match="expected an array of numbers, got str"):
        loco.update("abc", [0, 0, 0], q, [0.0] * 12, [0.0] * 12)
    with pytest.raises(errors.DimensionError, match="q must have 12 entries, got 11"):
        loco.update([0, 0, 0, 1], [0, 0, 0], q[:11], [0.0] * 12, [0.0] * 12)
    c = legato.LocomotionCommand()
    c.twist = [0.2, 0.0, 0.1]
    np.testing.assert_array_equal(c.twist, [0.2, 0.0, 0.1])
    ctrl = legato.make_controller("hyq")
    ctrl.tasks.orientation.set_gains([100, 100, 100], [10, 10, 10])
    ctrl.contacts.set_force_bounds(0, [-500, -500, 10], [500, 500, 800])
    t = legato.LinearTask(legato.VariableLayout.of(ctrl.model), 1)
    t.set([[0.0] * 30], [1.0])
    with pytest.raises(errors.DimensionError, match="must be 1x30, got 1x29"):
        t.set([[0.0] * 29], [1.0])


def test_reprs_say_what_an_object_is():
    ctrl = legato.make_controller("hyq", stack="S3")
    assert repr(ctrl.model) == "RobotModel(joints=12, feet=['lf_foot', 'rf_foot', 'lh_foot', 'rh_foot'], mass=86.774 kg)"
    assert repr(ctrl.tasks.posture) == "PosturalTask('posture', rows=12)"
    assert repr(ctrl.tasks.friction) == "FrictionConeConstraint('friction_cone', rows=20)"
    assert repr(ctrl.wbc).startswith("WholeBodyController(stack='(contact_lf_foot + ")
    assert repr(legato.make_locomotion("hyq")) == "LocomotionController(stack=S1, feet=4, mode=idle, gait='trot')"
    assert repr(legato.command(vx=0.2)) == "LocomotionCommand(twist=[0.2, 0, 0], rpy=[0, 0, 0], height=-1, step_height=-1)"
    assert "Gait(name='crawl'" in repr(legato.Gait.crawl())


def test_cmake_package_of_the_wheel(tmp_path):
    """A C++ program finds legato::legato_core in the installed wheel and runs a tick."""
    import shutil

    cmake = shutil.which("cmake")
    if cmake is None:
        pytest.skip("cmake is not installed")
    src = ROOT / "cpp" / "examples" / "consumer"
    build = tmp_path / "build"
    prefix = legato.cmake_prefix_path()
    cfg = subprocess.run([cmake, "-S", str(src), "-B", str(build), f"-DCMAKE_PREFIX_PATH={prefix}",
                          "-DCMAKE_BUILD_TYPE=Release"], capture_output=True, text=True, timeout=300)
    assert cfg.returncode == 0, cfg.stdout + cfg.stderr
    bld = subprocess.run([cmake, "--build", str(build), "-j", "2"], capture_output=True, text=True, timeout=600)
    assert bld.returncode == 0, bld.stdout + bld.stderr
    _, profile = legato.load_robot("hyq")
    run = subprocess.run([str(build / "legato_consumer"), str(profile.urdf)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stdout + run.stderr
    out = json.loads(run.stdout)
    assert out["version"] == legato.__version__ and out["status"] == "ok"
