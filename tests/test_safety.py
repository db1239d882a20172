"""The supervisor, the safe modes, sensor faults and bad input (issue 9). Falls and faults are
made on the plant's side only (pushes, the readings the plant hands over); the controller is
never told."""

import json
import subprocess
import sys

import numpy as np
import pytest

import legato
from legato import errors
from legato.sim.plant import Disturbance, Plant
from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation

TROT = [CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]


def kicked(robot, stack="S1", speed=3.0, t_kick=1.0, after=2.0):
    """A sideways push that gives the trunk `speed` [m/s] in 0.1 s while it trots."""
    sim = Simulation(robot, stack=stack)
    mass = sim.robot_model.total_mass
    push = Disturbance(t=t_kick, duration=0.1, force=(0.0, mass * speed / 0.1, 0.0))
    log = sim.run(t_kick + after, CommandSchedule(TROT), disturbances=[push])
    return sim, log


@pytest.mark.parametrize("robot", ["hyq", "anymal_c"])
def test_a_kicked_over_robot_is_damped(robot):
    sim, log = kicked(robot)
    s = log.summary
    assert s["fell"], "a 3 m/s sideways kick should knock it over"
    assert s["safe_mode"] == "damping"
    assert s["safe_mode_reason"] in ("tilt", "height_collapse", "no_contact", "joint_velocity")
    delay = s["safe_mode_time_s"] - s["fall_time_s"]
    assert delay <= 0.1, f"Damping {1000 * delay:.0f} ms after the fall"
    t = log.t - log.walk_start
    n = sim.robot_model.n_joints
    c = log.arrays["controller"]
    col = log.columns["controller"].index
    tau = c[:, [col(f"tau_{j}") for j in range(n)]]
    limit = sim.robot_model.joint_torque_limit
    after = (t >= s["safe_mode_time_s"]) & (t < s["safe_mode_time_s"] + 1.0)
    assert (np.abs(tau[after]) / limit).mean() < 0.1
    dq = log.arrays["qvel"][:, 6:]
    settled = t >= s["safe_mode_time_s"] + 1.0
    assert np.abs(dq[settled]).max() < sim.robot_model.joint_velocity_limit.min()
    # Damping only takes energy out of the legs.
    assert ((tau[t >= s["safe_mode_time_s"]] * dq[t >= s["safe_mode_time_s"]]).sum(axis=1) <= 1e-9).all()
    assert (c[t >= s["safe_mode_time_s"], col("mode")] == legato.LocomotionMode.DAMPING.value).all()


def test_failing_qps_time_out_into_damping():
    """Contacts that cannot hold the robot (a sideways force floor beyond a friction cone of
    0.01): every QP is infeasible from the walk start on."""
    sim = Simulation("hyq")

    def break_contacts(s, k):
        if k == int(3.0 / s.dt):
            for i in range(4):
                s.ctrl.contacts.set_friction(i, 0.01)
                s.ctrl.contacts.set_force_bounds(i, np.array([200.0, 0.0, 20.0]), np.full(3, 1000.0))

    log = sim.run(1.0, CommandSchedule(TROT), viewer=break_contacts)
    s = log.summary
    assert s["safe_mode"] == "damping" and s["safe_mode_reason"] == "qp_failure"
    p = sim.ctrl.parameters
    assert 0.0 < s["safe_mode_time_s"] <= p.safety_qp_failure_time + 0.01


def _walk_with_faulty_encoder(fault_ticks, value=np.nan, joint=4, seconds=5.0):
    """A plant and a controller stepped by hand, the plant handing over a bad encoder reading
    for `fault_ticks` ticks from 4 s on (1 s into the trot)."""
    loco = legato.make_locomotion("hyq")
    model, profile = legato.load_robot("hyq")
    plant = Plant(profile, list(model.joint_names))
    schedule = CommandSchedule(TROT)
    schedule.reset()
    replaced, modes = 0, []
    for k in range(int(seconds / plant.dt)):
        if k == 200:
            loco.stand_up()
        if k == 3000:
            schedule.apply_due(loco, 0.0)
        quat, gyro, q, dq, tau = plant.read_sensors()
        if 4000 <= k < 4000 + fault_ticks:
            q[joint] = value
        out = loco.update(quat, gyro, q, dq, tau)
        assert np.all(np.isfinite(out))
        replaced += loco.sensors_replaced
        modes.append(loco.mode)
        plant.apply_torques(out)
        plant.step()
    return loco, replaced, modes, plant


def test_a_nan_encoder_reading_for_one_tick_keeps_walking():
    loco, replaced, modes, plant = _walk_with_faulty_encoder(1)
    assert replaced == 1
    assert modes[-1] == legato.LocomotionMode.WALKING and not loco.in_safe_mode
    assert plant.data.qpos[2] > 0.4  # still up


@pytest.mark.parametrize("value", [np.nan, 1e6])
def test_a_bad_encoder_for_100_ticks_trips_the_supervisor(value):
    loco, replaced, modes, _ = _walk_with_faulty_encoder(100, value)
    assert loco.safety_reason == legato.SafetyReason.SENSOR_FAULT
    tripped = modes.index(legato.LocomotionMode.DAMPING)
    assert 4000 < tripped <= 4000 + int(loco.parameters.safety_sensor_fault_time / 0.001) + 2
    assert replaced >= 20


def test_frozen_readings_trip_the_supervisor():
    loco, _, modes, _ = _walk_with_faulty_encoder(0, seconds=3.5)
    q = legato.load_robot("hyq")[1].nominal_posture
    frozen = (np.array([0, 0, 0, 1.0]), np.zeros(3), q, np.zeros(12), np.zeros(12))
    for _ in range(150):
        loco.update(*frozen)
    assert loco.safety_reason == legato.SafetyReason.STALE_SENSORS


def test_safe_modes_from_the_api_and_leaving_them():
    loco = legato.make_locomotion("hyq")
    q = loco.profile.nominal_posture
    rng = np.random.default_rng(0)

    def tick(gyro=(0.0, 0.0, 0.0), quat=(0, 0, 0, 1.0), speed=0.0):
        return loco.update(np.array(quat), np.array(gyro), q + 1e-6 * rng.standard_normal(12),
                           speed * np.ones(12) + 1e-6 * rng.standard_normal(12), np.zeros(12))

    tick()
    loco.stand_up()
    loco.damp()
    assert loco.mode == legato.LocomotionMode.DAMPING and loco.safety_reason == legato.SafetyReason.REQUESTED
    tau = tick(speed=2.0)  # tau = -Kd dq, bounded
    np.testing.assert_allclose(tau, -loco.parameters.damping_kd * 2.0, rtol=1e-3)
    loco.passive()
    assert np.array_equal(tick(speed=2.0), np.zeros(12))
    # Tilted and moving: a safe mode is not left.
    tilted = (np.sin(0.4), 0.0, 0.0, np.cos(0.4))  # 0.8 rad of roll
    for _ in range(10):
        tick(gyro=(1.0, 0.0, 0.0), quat=tilted)
    with pytest.raises(errors.StateError, match="only with the robot upright"):
        loco.reset()
    with pytest.raises(errors.StateError):
        loco.stand_up()
    # Lying still, tilted or not, for half a second: it is.
    for _ in range(600):
        tick(quat=tilted)
    assert loco.can_leave_safe_mode
    loco.reset()
    assert loco.mode == legato.LocomotionMode.IDLE and loco.safety_reason == legato.SafetyReason.NONE
    with pytest.raises(errors.StateError, match="reset\\(\\) leaves a safe mode; the controller is idle"):
        loco.reset()
    loco.damp()
    tick()  # upright: stand_up() leaves Damping directly
    loco.stand_up()
    assert loco.mode == legato.LocomotionMode.STANDING_UP


def test_wbc_torques_stay_within_the_effort_limits():
    """The WBC alone reported OK with 574 N m at 50 rad/s: now it clips and says so."""
    ctrl = legato.make_controller("hyq")
    q = ctrl.profile.nominal_posture
    status = ctrl.wbc.update(np.array([0, 0, 0, 1.0]), np.zeros(3), q, np.full(12, 50.0))
    limit = ctrl.model.joint_torque_limit
    assert status == legato.TickStatus.CLIPPED
    assert np.all(np.abs(ctrl.wbc.torques) <= limit) and ctrl.wbc.clip_excess > 1.0
    assert np.abs(ctrl.wbc.generalized_forces[6:]).max() > limit.max()  # the unclipped solution
    assert ctrl.wbc.update(np.array([0, 0, 0, 1.0]), np.zeros(3), q, np.zeros(12)) == legato.TickStatus.OK
    with pytest.raises(errors.InvalidParameterError, match="more than a turn beyond the URDF's limits"):
        ctrl.wbc.update(np.array([0, 0, 0, 1.0]), np.zeros(3), q + 1e6, np.zeros(12))
    with pytest.raises(errors.InvalidParameterError, match="beyond any encoder's reading"):
        ctrl.wbc.update(np.array([0, 0, 0, 1.0]), np.zeros(3), q, np.full(12, 1e4))


def test_mujoco_failure_ends_the_run_as_failed():
    sim = Simulation("hyq")

    def blow_up(s, k):
        if k == 3500:
            s.data.qvel[6] = 1e12  # MuJoCo resets a state this fast

    log = sim.run(2.0, CommandSchedule(TROT), viewer=blow_up)
    s = log.summary
    assert s["failed"] and "MuJoCo" in s["failure"] and "mjWARN_BADQVEL" in s["failure"]
    assert len(log.t) == 3502  # the log stops at the failure, not on the reset state
    assert log.meta["mujoco_warnings"]["mjWARN_BADQVEL"] >= 1


# ------------------------------------------------------------------ bad input
def _cli(*args, cwd=None):
    out = subprocess.run([sys.executable, "-m", "legato.cli", *args], capture_output=True, text=True, timeout=300,
                         cwd=cwd)
    return out.returncode, out.stdout, out.stderr


@pytest.mark.parametrize("args,message", [
    (["--duration", "inf"], "--duration: expected a finite number of seconds > 0"),
    (["--duration", "-2"], "--duration: expected a finite number of seconds > 0"),
    (["--walk-start", "nan"], "--walk-start: expected a finite number of seconds >= 0"),
    (["--walk-start", "-1"], "--walk-start: expected a finite number of seconds >= 0"),
    (["--seed", "-1"], "--seed: expected a whole number >= 0"),
    (["--vx", "fast"], "--vx: expected a finite number"),
    (["--stack", "S2"], "stack must be 'S1' or 'S3'"),
    (["--noise", "loud"], "--noise: invalid choice: 'loud'"),
    (["--roll", "0.9"], "roll and pitch must be within"),
    (["--gait", "gallop"], "unknown gait 'gallop'; gaits are: trot, crawl"),
])
def test_cli_bad_arguments_are_one_line_and_exit_2(args, message):
    code, _, err = _cli("run", "--duration", "1", *args)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("legato: error:") and message in lines[0], err


@pytest.mark.parametrize("text,suffix,message", [
    ('{"t": 0, "vx": 0.1}', ".json", "expected a list of commands, got dict"),
    ("[1, 2, 3]", ".json", "command 0 must be a table of keys"),
    ('[{"t": 0, "vx": "fast"}]', ".json", "vx must be a finite number, got 'fast'"),
    ('[{"t": 0, "walk": "yes"}]', ".json", "walk must be true or false, got 'yes'"),
    ('[{"t": 0, "cycle_time": 0}]', ".json", "cycle_time must be > 0 s, got 0"),
    ('[{"t": 0, "duty_factor": 0}]', ".json", "duty_factor must be in (0, 1), got 0"),
    ('[{"vx": 0.1}]', ".json", "has no 't'"),
    ('[{"t": 0, "gait": "gallop"}]', ".json", "unknown gait 'gallop'"),
    ('[{"t": 1, "roll": 0.8}]', ".json", "roll and pitch must be within"),
    ("", ".toml", "holds no command"),
    ('[[commands]]\nt = 0\nvx = 0.2\n', ".toml", "unknown tables or keys ['commands']"),
    ('[[command]]\nt = 0\nspeed = 0.2\n', ".toml", "unknown keys ['speed']"),
    ("[[command]\n", ".toml", "is not valid TOML"),
])
def test_command_file_errors_before_the_run(tmp_path, text, suffix, message):
    f = tmp_path / f"cmd{suffix}"
    f.write_text(text)
    code, out, err = _cli("run", "--duration", "30", "--commands", str(f), "--log", str(tmp_path / "x.npz"))
    assert code == 2 and len(err.strip().splitlines()) == 1 and message in err, err
    assert "t   " not in out  # nothing ran


def test_cli_motion_options_with_a_command_file(tmp_path):
    f = tmp_path / "c.json"
    f.write_text('[{"t": 0, "vx": 0.1, "walk": true}]')
    code, _, err = _cli("run", "--commands", str(f), "--vx", "0.3")
    assert code == 2 and "--vx cannot be combined with --commands" in err


def test_cli_unwritable_log_is_refused_before_the_run(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, out, err = _cli("run", "--duration", "30", "--log", str(blocker / "sub" / "run.npz"))
    assert code == 2 and "cannot write the log to" in err and "legato run:" not in out


def test_cli_exit_status(tmp_path):
    f = tmp_path / "kick.toml"
    f.write_text('[[command]]\nt = 0\ngait = "trot"\nwalk = true\nstand_down = false\n')
    from legato.cli import main
    from legato.cli.run import exit_status

    assert exit_status({"fell": True}) == 1 and exit_status({"fell": False, "safe_mode": "damping"}) == 1
    assert exit_status({"fell": False, "failed": False, "safe_mode": None}) == 0
    assert main(["run", "--duration", "0.5", "--commands", str(f), "--log", str(tmp_path / "ok.npz"), "--quiet"]) == 0


def test_scenario_errors(tmp_path):
    from legato.scenarios import Scenario, run_scenario

    cases = [
        ({"name": "x", "noise": "loud"}, "noise must be 'none' or 'realistic', got 'loud'"),
        ({"name": "x", "command": [{"t": 0, "vxx": 1}]}, "command 0 has unknown keys ['vxx']"),
        ({"name": "x", "disturbance": [{"t": 1, "duration": 0.1, "force": [1, 2]}]}, "force must be 3 numbers"),
        ({"name": "x", "disturbance": [{"t": 1, "duration": -0.1}]}, "duration must be a finite number >= 0 s, got -0.1"),
        ({"name": "x", "disturbance": [{"t": 1, "force": [1, 0, 0]}]}, "duration must be > 0 s for a force or a torque"),
        ({"name": "x", "disturbance": [{"t": 1, "duration": 0.1}]}, "needs a force, a torque or a velocity"),
        ({"name": "x", "disturbance": [{"t": 1, "duration": 0.1, "force": [float("nan"), 0, 0]}]}, "must be finite"),
        ({"name": "x", "disturbance": [{"t": 1, "duration": 0.1, "force": [1e9, 0, 0]}]}, "within +-100000"),
        ({"name": "x", "duration": float("inf")}, "duration must be a finite number > 0"),
        ({"name": "x", "seed": -1}, "seed must be a whole number >= 0"),
        ({"name": "x", "stack": "S2"}, "stack must be 'S1' or 'S3'"),
    ]
    for d, message in cases:
        with pytest.raises(errors.LegatoError) as info:
            Scenario.from_dict(d)
        assert message in str(info.value), (d, str(info.value))
    with pytest.raises(errors.UnknownNameError, match="unknown locomotion parameter 'stepheight'"):
        run_scenario(Scenario.from_dict({"name": "x", "controller": {"stepheight": 0.1}}), None)


def test_model_and_parameter_errors(tmp_path):
    _, profile = legato.load_robot("hyq")
    with pytest.raises(errors.ModelError, match="'lf_foot' is given twice"):
        legato.RobotModel.from_urdf_file(str(profile.urdf), ["lf_foot"] * 4)
    with pytest.raises(errors.ModelError, match="'lf_lowerleg' is not a foot"):
        legato.RobotModel.from_urdf_file(str(profile.urdf), ["lf_lowerleg", "rf_foot", "lh_foot", "rh_foot"])
    with pytest.raises(errors.InvalidParameterError, match="contact_threshold must be below the robot's weight"):
        legato.make_locomotion("hyq", contact_threshold=1e9)
    for value in (0, 4):
        with pytest.raises(errors.InvalidParameterError, match="min_stance_legs must be in \\[1, 3\\]"):
            legato.make_locomotion("hyq", min_stance_legs=value)
    for bad in (-0.1, float("nan")):
        with pytest.raises(errors.InvalidParameterError, match="SensorNoise.q_std must be a finite number >= 0"):
            SensorNoise(q_std=bad)
    broken = tmp_path / "broken.toml"
    broken.write_text(f'name = "broken"\nurdf_path = "{profile.urdf}"\njoints = ["a"]\nnominal_posture = [0.0]\n'
                      'joint_acceleration_limit = 500.0\nfriction = 0.8\n')
    with pytest.raises(errors.ModelError, match="missing \\['feet'\\]"):
        legato.load_profile(broken)
    typo = tmp_path / "typo.toml"
    from legato import robots

    typo.write_text('fet = ["x"]\n' + (robots._HERE / "hyq.toml").read_text())
    with pytest.raises(errors.UnknownNameError, match="unknown key 'fet' \\(did you mean 'feet'\\?\\)"):
        legato.load_profile(typo)
    # Every [locomotion] key is a LocomotionParameters field (the supervisor's too), or an error.
    text = (robots._HERE / "hyq.toml").read_text().replace("[locomotion]\n", "[locomotion]\nsafety_max_tilt = 0.7\n")
    good = tmp_path / "good.toml"
    good.write_text(text.replace('urdf_package = "hyq_description"\nurdf_path = "robots/hyq_no_sensors.urdf"',
                                 f'urdf_path = "{profile.urdf}"'))
    assert legato.make_locomotion(str(good)).parameters.safety_max_tilt == 0.7
    good.write_text(good.read_text().replace("safety_max_tilt", "contact_treshold"))
    with pytest.raises(errors.UnknownNameError,
                       match="\\[locomotion\\]: unknown key 'contact_treshold' \\(did you mean 'contact_threshold'\\?\\)"):
        legato.make_locomotion(str(good))


def test_summary_records_the_safe_mode(tmp_path):
    """summary.json carries safe_mode, its reason and time, and `legato run` prints them."""
    from legato.cli.run import print_summary

    sim, log = kicked("hyq", after=1.0)
    s = json.loads(json.dumps(log.summary))
    assert s["safe_mode"] == "damping" and isinstance(s["safe_mode_time_s"], float)
    import io

    buf = io.StringIO()
    print_summary(log, buf)
    assert f"damping from {s['safe_mode_time_s']:.2f} s ({s['safe_mode_reason']})" in buf.getvalue()


def test_passive_and_stand_down_from_the_api_while_walking():
    """Zero torque is reachable from the API at any time; stand_down() does not leave a safe mode."""
    sim = Simulation("anymal_c")
    seen = {}

    def operator(s, k):
        if k == 4000:
            s.ctrl.damp()
            s.ctrl.stand_down()  # no way out of Damping but reset() / stand_up()
        if k == 4001:
            seen["after_stand_down"] = s.ctrl.mode
        if k == 4500:
            s.ctrl.passive()

    log = sim.run(2.0, CommandSchedule(TROT), viewer=operator)
    c, col = log.arrays["controller"], log.columns["controller"].index
    tau = c[:, [col(f"tau_{j}") for j in range(12)]]
    assert seen["after_stand_down"] == legato.LocomotionMode.DAMPING
    assert np.all(tau[4502:] == 0.0)
    assert log.summary["safe_mode"] == "damping" and log.summary["safe_mode_reason"] == "requested"
