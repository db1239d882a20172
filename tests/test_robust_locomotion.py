"""Robust locomotion (issue 10): gait switches at any phase, the crawl's speed envelope, leg
odometry against MuJoCo's ground truth, and the foothold feedback that uses it. Seeds and
commands here are not the ones the defaults were tuned on (those are in the closing notes)."""
import dataclasses

import numpy as np
import pytest

import legato
from _former import RELEASE_UNCONFIRMED, hyq_trot_08
from legato import errors
from legato.eval.robustness import switch_commands
from legato.robots import load_profile
from legato.sim.runner import CommandPoint, CommandSchedule, Simulation


@pytest.mark.parametrize("stack", ["S1", "S3"])
@pytest.mark.parametrize("robot", ["hyq", "anymal_c"])
def test_60_s_of_random_gait_switches_do_not_fall(robot, stack):
    seed = 1000 + 10 * ("anymal" in robot) + (stack == "S3")
    points = switch_commands(seed, 60.0)  # the battery's generator; seeds it does not use
    assert len(points) >= 12
    log = Simulation(robot, stack=stack, seed=seed).run(60.0, CommandSchedule(points))
    s = log.summary
    assert not s["fell"], f"fell at {s['fall_time_s']:.2f} s of walking"
    assert not s["safe_mode_reason"], s["safe_mode_reason"]
    assert s["non_foot_contact_ticks"] == 0


def test_naming_the_gait_already_walked_changes_nothing():
    """A command stream that names the gait with every twist (`gait = "trot"` in each point, as
    the long run's commands do): the run is bit-identical to the same twists without the name.
    Set again as a change, the same gait once reset the first-cycle rule, the legs not ready
    for their triggers skipped them, and HyQ's trot stood on four feet for half a cycle. A
    change to another gait not yet taken is cancelled by naming the current one."""
    from legato.eval.robustness import long_commands

    named = long_commands("hyq", 7001, 12.0)  # the long run's: every point names the trot
    assert len(named) >= 3 and all(p.gait == "trot" for p in named)
    unnamed = [dataclasses.replace(p, gait=None) if k else p for k, p in enumerate(named)]
    cancelled = sorted(unnamed + [CommandPoint(t=6.0, gait="crawl"), CommandPoint(t=6.0, gait="trot")], key=lambda p: p.t)
    logs = [Simulation("hyq", stack="S1", seed=5).run(12.0, CommandSchedule(points)) for points in (unnamed, named, cancelled)]
    for log in logs:
        assert not log.summary["fell"]
        assert set(log.column("controller", "gait_index")) == {0.0}  # trotted throughout
    state = [i for i, name in enumerate(logs[0].columns["controller"]) if not name.startswith("time_")]  # not the timers
    assert len(state) > 100
    for other in logs[1:]:
        np.testing.assert_array_equal(other.arrays["qpos"], logs[0].arrays["qpos"])
        np.testing.assert_array_equal(other.arrays["controller"][:, state], logs[0].arrays["controller"][:, state])


def test_crawl_speed_is_capped_by_the_gait():
    sim = Simulation("anymal_c", stack="S1")
    cap = next(g for g in sim.ctrl.gaits if g.name == "crawl").max_speed
    assert cap == pytest.approx(0.25)  # the profile's [gaits.crawl] max_speed
    log = sim.run(6.0, CommandSchedule([CommandPoint(t=0.0, gait="crawl", walk=True, vx=0.6, yaw_rate=0.3)]))
    assert not log.summary["fell"]
    model = sim.ctrl.model
    hip_radius = max(np.linalg.norm(model.hip_position_base(i)[:2]) for i in range(model.n_feet))
    twist = sim.ctrl.twist
    # |v| + |yaw rate| r_hip is the cap; the command's direction is kept (vx : yaw rate = 2 : 1).
    assert twist[0] / twist[2] == pytest.approx(2.0, rel=1e-6)
    assert twist[0] + abs(twist[2]) * hip_radius == pytest.approx(cap, rel=1e-6)
    trot = Simulation("anymal_c", stack="S1")
    trot.run(6.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.6, yaw_rate=0.3)]))
    assert trot.ctrl.twist[0] > 2 * twist[0]  # the trot has no such cap


def test_gait_max_speed_is_checked():
    g = legato.Gait.crawl()
    g.max_speed = -0.1
    with pytest.raises(errors.InvalidParameterError, match="max_speed must be a finite number >= 0 m/s"):
        g.validate(4)
    g.max_speed = float("nan")
    with pytest.raises(errors.InvalidParameterError, match="max_speed"):
        g.validate(4)
    g.max_speed = 0.0  # no cap
    g.validate(4)


def test_profile_gait_keys_are_checked():
    profile = dataclasses.replace(load_profile("hyq"), gaits={"crawl": {"cycle_time": 1.2, "max_sped": 0.2}})
    with pytest.raises(errors.UnknownNameError, match=r"\[gaits.crawl\]: unknown keys \['max_sped'\]"):
        legato.locomotion.profile_gaits(profile)


def test_new_parameters_are_checked():
    for name, value in (("contact_confirm_time", -0.001), ("liftoff_support_wait", float("nan")),
                        ("foothold_feedback_gain", -0.1), ("foothold_feedback_max", -1.0),
                        ("velocity_filter_time", 0.0), ("velocity_consensus_gate", 0.0)):
        p = legato.LocomotionParameters()
        setattr(p, name, value)
        with pytest.raises(errors.InvalidParameterError, match=f"LocomotionParameters.{name}"):
            p.validate(12, 4)


@pytest.mark.parametrize("robot, gait, v", [("hyq", "trot", (0.3, 0.0)), ("anymal_c", "trot", (0.0, 0.2)),
                                            ("anymal_c", "crawl", (0.2, 0.0))])
def test_leg_odometry_tracks_mujocos_base_velocity(robot, gait, v):
    log = Simulation(robot, stack="S1", seed=3).run(
        8.0, CommandSchedule([CommandPoint(t=0.0, gait=gait, walk=True, vx=v[0], vy=v[1])]))
    c = log.columns["controller"]
    est = log.arrays["controller"][:, [c.index(f"velocity_estimate_{a}") for a in "xyz"]]
    true = log.arrays["qvel"][:, :3]  # MuJoCo's free joint: the trunk's linear velocity in W
    walking = log.t >= log.walk_start + 2.0
    err = est[walking] - true[walking]
    mean_err = np.abs(err.mean(axis=0))
    rms = np.sqrt((err ** 2).mean(axis=0))
    assert mean_err.max() < 0.03, f"mean error {mean_err} m/s"
    assert rms.max() < 0.1, f"RMS error {rms} m/s"
    moving = int(np.argmax(np.abs(v)))
    assert np.corrcoef(est[walking, moving], true[walking, moving])[0, 1] > 0.7


def slip_statistics(log):
    """The fraction of stance ticks with a detected contact that the odometry flags as slipping,
    and MuJoCo's foot speeds on flagged and unflagged such ticks."""
    c, a = log.columns["controller"], log.arrays["controller"]
    flags = a[:, [c.index(f"slip_detected_{i}") for i in range(4)]] > 0.5
    down = (a[:, [c.index(f"leg_phase_{i}") for i in range(4)]] < 0.5) & \
        (a[:, [c.index(f"contact_detected_{i}") for i in range(4)]] > 0.5)
    down &= (log.t >= log.walk_start + 1.0)[:, None]
    feet = log.arrays["feet"].reshape(-1, 4, 3)
    speed = np.linalg.norm(np.gradient(feet, log.meta["dt"], axis=0)[:, :, :2], axis=2)
    return (flags & down).sum() / down.sum(), np.median(speed[flags & down]), np.median(speed[~flags & down])


def test_odometry_flags_slipping_feet_and_keeps_the_consensus():
    """mu 0.2 under the feet (and in the cones), a 0.3 m/s trot: HyQ's feet slide at three times
    the rate of a normal floor. The feet the odometry flags are the ones MuJoCo sees sliding,
    and the estimate stays near MuJoCo's velocity."""
    from legato.sim.plant import PlantOptions

    cmd = [CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]
    normal = Simulation("hyq", stack="S1", seed=5).run(8.0, CommandSchedule(cmd))
    icy = Simulation("hyq", legato.make_locomotion("hyq", friction=0.2), seed=5,
                     plant=PlantOptions(friction=0.2)).run(8.0, CommandSchedule(cmd))
    assert not icy.summary["fell"]
    frac_normal, _, _ = slip_statistics(normal)
    frac_icy, flagged, unflagged = slip_statistics(icy)
    assert frac_normal < 0.12  # support exchanges: a landing or lifting foot still moves
    assert frac_icy > 2 * frac_normal
    assert flagged > 4 * unflagged, (flagged, unflagged)
    c = icy.columns["controller"]
    est = icy.arrays["controller"][:, [c.index(f"velocity_estimate_{a}") for a in "xy"]]
    walking = icy.t >= icy.walk_start + 2.0
    err = est[walking] - icy.arrays["qvel"][walking, :2]
    assert np.sqrt((err ** 2).mean(axis=0)).max() < 0.12


def test_foothold_feedback_follows_the_odometry():
    """A lateral kick: the swings' footholds move along it by gain x (e - mean(e)), e the odometry's
    velocity minus the shaped command in H and mean(e) its low-pass over foothold_feedback_time
    (replicated here), at most foothold_feedback_max; with the gain 0, the paper's planner. On the
    trot's 0.8 s cycle of the time (on the 0.6 s one, since, the same kick's footholds move 4 to 7 mm
    30-60 ms after it, 1 cm and more on this one)."""
    from legato.sim.plant import Disturbance

    def run(gain):
        sim = Simulation("hyq", legato.make_locomotion(hyq_trot_08(), stack="S1"), seed=2)
        sim.ctrl.set_parameters(foothold_feedback_gain=gain)
        p = sim.ctrl.parameters
        rows, state = [], {"mean": None}

        def record(s, k):
            ctrl = s.ctrl
            if ctrl.mode != legato.LocomotionMode.WALKING:
                state["mean"] = None
                return
            yaw = ctrl.model.base_yaw
            v = ctrl.estimated_velocity
            v_h = np.array([np.cos(yaw) * v[0] + np.sin(yaw) * v[1], -np.sin(yaw) * v[0] + np.cos(yaw) * v[1]])
            e = v_h - np.asarray(ctrl.twist)[:2]
            mean = np.zeros(2) if state["mean"] is None else state["mean"]
            state["mean"] = mean = mean + p.dt / (p.dt + p.foothold_feedback_time) * (e - mean)
            expected = gain * (e - mean)
            if np.linalg.norm(expected) > p.foothold_feedback_max:
                expected *= p.foothold_feedback_max / np.linalg.norm(expected)
            for i in range(4):
                if ctrl.leg_phase(i) == legato.LegPhase.SWING:
                    rows.append((k, *np.asarray(ctrl.foothold(i).feedback), *expected))

        sim.run(3.3, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.2)]),
                disturbances=[Disturbance(t=3.0, velocity=(0.0, 0.4, 0.0))], viewer=record)
        return np.array(rows), sim

    fb, sim = run(0.05)
    np.testing.assert_allclose(fb[:, 1:3], fb[:, 3:5], atol=1e-9)
    assert np.abs(fb[:, 1:3]).max() <= sim.ctrl.parameters.foothold_feedback_max + 1e-12
    kick = 6000  # the tick of the kick: walk_start 3 s + 3 s
    just_after = fb[(fb[:, 0] > kick + 30) & (fb[:, 0] < kick + 60)]  # the odometry filters over 20 ms
    assert len(just_after) > 10 and just_after[:, 2].min() > 0.01, "the footholds move along the kick"
    fb0, _ = run(0.0)
    assert np.all(fb0[:, 1:3] == 0.0)


def test_friction_cones_follow_the_terrain_normal():
    """Eq. 10's cones about the terrain's normal: the given (terrain_rpy) plus the estimated
    roll and pitch, in H, turned into W by the base's yaw."""
    sim = Simulation("hyq", stack="S1")
    sim.ctrl.set_parameters(terrain_rpy=np.array([0.1, 0.2, 0.0]))
    sim.run(0.5, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=False)]))
    r, p, y = 0.1, 0.2, sim.ctrl.model.base_yaw
    expected = [np.cos(y) * np.sin(p) * np.cos(r) + np.sin(y) * np.sin(r),
                np.sin(y) * np.sin(p) * np.cos(r) - np.cos(y) * np.sin(r), np.cos(p) * np.cos(r)]
    for i in range(4):
        np.testing.assert_allclose(sim.ctrl.contacts.parameters(i).normal, expected, atol=1e-4)


@pytest.mark.parametrize("robot", ["hyq", "anymal_c"])
def test_a_slippery_floor_walks_with_the_controllers_friction_set_to_it(robot):
    """mu 0.3 under the feet, 0.3 m/s: with the cones at the profile's 0.8, both robots fall
    (measured); told the floor's friction, both robots walk at over half the command."""
    from legato.sim.plant import PlantOptions

    ctrl = legato.make_locomotion(robot, friction=0.3)
    assert ctrl.contacts.parameters(0).friction == 0.3
    sim = Simulation(robot, ctrl, seed=4, plant=PlantOptions(friction=0.3))
    log = sim.run(12.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]))
    assert not log.summary["fell"]
    assert log.summary["mean_velocity"]["vx"] > 0.15
    with pytest.raises(errors.InvalidParameterError, match="friction must be a finite number > 0"):
        legato.make_locomotion(robot, friction=0.0)


def test_commands_outside_the_envelope_are_clamped_and_flagged():
    """A twist beyond the legs' reach is scaled to it and a height beyond its range clamped; the
    log's command_clamped column and the summary say so; the robot walks at the boundary."""
    import warnings

    from legato.robots.checks import ProfileWarning

    warnings.simplefilter("ignore", ProfileWarning)
    sim = Simulation("go1", stack="S1")
    p = sim.ctrl.parameters
    trot = sim.ctrl.gaits[0]
    # The trot's top: the reach at the fast timing, the gait's max_speed, max_command_speed.
    fast_stance = trot.fast_cycle_time * trot.fast_duty_factor
    v_max = min(p.max_stride / fast_stance, trot.max_speed, p.max_command_speed)
    assert v_max == pytest.approx(legato.locomotion.envelope("go1")["gaits"]["trot"]["speed"])
    log = sim.run(5.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=3.0, height=1.0,
                                                      roll=0.3)]), walk_start=3.0)
    s = log.summary
    assert not s["fell"] and s["safe_mode"] is None
    walking = log.t >= 3.0
    assert s["command_clamped_ticks"] == {"twist": walking.sum(), "height": walking.sum(), "tilt": walking.sum()}
    roll_ref = log.arrays["controller"][:, log.columns["controller"].index("roll_reference")]
    assert np.abs(roll_ref).max() <= p.tilt_envelope + 1e-9
    assert sim.ctrl.twist[0] == pytest.approx(v_max, rel=1e-9)
    assert s["mean_velocity"]["vx"] == pytest.approx(v_max, rel=0.15)
    h_ref = log.arrays["controller"][:, log.columns["controller"].index("height_reference")]
    assert h_ref.max() <= p.max_height_fraction * p.nominal_height + 1e-9
    inside = Simulation("go1", stack="S1").run(3.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.2)]),
                                               walk_start=3.0)
    assert inside.summary["command_clamped_ticks"] == {"twist": 0, "height": 0, "tilt": 0}
    with pytest.raises(errors.InvalidParameterError, match="min_height_fraction must be in \\(0, 1\\]"):
        legato.make_locomotion("go1", min_height_fraction=1.2)


def test_torque_limits_scale_moves_the_bounds_by_the_limits():
    """TorqueLimitsConstraint.scale: the bounds of Eq. 3's actuated rows are +-scale x limits minus h."""
    ctrl = legato.make_controller("hyq")
    model = ctrl.model
    p = ctrl.profile.nominal_posture
    model.update(np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3), p, np.zeros(p.size))
    c = legato._core.TorqueLimitsConstraint(model)
    c.update(model, ctrl.wbc.contacts)
    lo1, up1 = c.lower, c.upper
    c.scale = 2.5
    c.update(model, ctrl.wbc.contacts)
    np.testing.assert_allclose(c.upper - up1, 1.5 * c.limits, atol=1e-9)
    np.testing.assert_allclose(lo1 - c.lower, 1.5 * c.limits, atol=1e-9)
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(errors.InvalidParameterError, match="scale"):
            c.scale = bad


def test_torque_limits_are_released_after_a_push_and_only_then():
    """torque_limits_release_error: a steady trot keeps the limits in the QP; a lateral kick
    releases them for torque_limits_release_time after the last large velocity error."""
    from legato.locomotion import make_locomotion
    from legato.sim.plant import Disturbance

    trot = CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)])
    counts, before_end = {}, {}
    for kick in (False, True):
        ctrl = make_locomotion("hyq", torque_limits=True, torque_limits_release_error=0.5,
                               torque_limits_release_time=0.5)
        # 1.0 m/s: the 0.6 s trot (0.8 s before 2026-12-24) caught a kick of 0.6 m/s without the
        # odometry's error reaching 0.5 m/s, and one of 0.8 m/s with it above 0.5 m/s for less
        # than torque_limits_release_confirm_time (0.05 s since 2026-12-24).
        pushes = [Disturbance(t=2.0, velocity=(0.0, 1.0, 0.0))] if kick else []

        def hook(s, k, kick=kick):
            if k == 9000:  # 2 s before the end
                before_end[kick] = s.ctrl.released_ticks

        log = Simulation("hyq", ctrl).run(8.0, trot, disturbances=pushes, viewer=hook)
        assert not log.summary["fell"]
        counts[kick] = ctrl.released_ticks
    assert counts[False] == 0
    assert 500 <= counts[True] <= 4000, counts  # released after the push, for at least release_time
    assert before_end[True] == counts[True]  # and the limits are back once the push is caught
    off = make_locomotion("hyq", torque_limits=True, torque_limits_release_error=0.0)  # 0: never (the profile's is 1.0)
    Simulation("hyq", off).run(5.0, trot, disturbances=[Disturbance(t=2.0, velocity=(0.0, 0.9, 0.0))])
    assert off.released_ticks == 0
    with pytest.raises(errors.InvalidParameterError, match="torque_limits_release_error"):
        make_locomotion("hyq", torque_limits_release_error=-0.1)


def test_a_touchdown_spike_in_the_odometry_does_not_release_the_limits():
    """torque_limits_release_confirm_time: HyQ with +75 % payload unknown to the controller, trot
    0.3 m/s, realistic sensor noise, seed 7008 (a run of `legato robustness --samples 10`, S1).
    At 1.6 s of walking a support exchange puts a 35 ms spike of 1.7 m/s into the leg odometry
    (the trunk moves at 0.35 m/s); released on the spike's first tick, the limits left the loaded
    trot's output clipped and its height collapsed (the supervisor trips). Confirmed over the
    default 0.05 s, the spike releases nothing and the trot walks its 20 s."""
    from legato.locomotion import make_locomotion
    from legato.robots import load_robot
    from legato.sim.plant import PlantOptions
    from legato.sim.sensors import SensorNoise

    model = load_robot("hyq")[0]
    plant = PlantOptions(payload_kg=round(0.75 * model.total_mass, 2))
    trot = CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)])
    runs = {}
    for confirm in (0.0, None):
        ctrl = make_locomotion("hyq", **({} if confirm is None else {"torque_limits_release_confirm_time": confirm}))
        log = Simulation("hyq", ctrl, seed=7008, noise=SensorNoise.realistic(model), plant=plant).run(20.0, trot)
        runs[confirm] = (log.summary, ctrl.released_ticks)
    (first, first_released), (confirmed, confirmed_released) = runs[0.0], runs[None]
    assert make_locomotion("hyq").parameters.torque_limits_release_confirm_time == 0.05
    assert first["fell"] or first["safe_mode"] is not None, first
    assert first_released > 0
    assert not confirmed["fell"] and confirmed["safe_mode"] is None, confirmed
    assert confirmed_released == 0
    with pytest.raises(errors.InvalidParameterError, match="torque_limits_release_confirm_time"):
        make_locomotion("hyq", torque_limits_release_confirm_time=-0.01)


@pytest.mark.parametrize(("seed", "stack", "old_fall_s"), [(43, "S3", 7.0), (47, "S1", 10.7)])
def test_lift_offs_follow_the_schedule_through_fast_command_changes(seed, stack, old_fall_s):
    """The long run's quickest falls with the former lift-off wait (0.1 s until the staying legs
    had detected contacts; README, "The long run"): at the envelope's corner a contact flickering
    on a loaded leg held the trot's pair down, all four feet stood while the trunk moved on, the
    stance legs reached their end stops and HyQ fell (seed 43, S3) or the supervisor tripped on
    the trunk's height (seed 47, S1). With HyQ's profile (no wait, as in the paper) both walk.
    ANYmal C keeps the wait (slippery floors). With the trot's 0.8 s cycle of the time (0.6 s
    since, on which both walk either way) and the torque limits' release on the first tick (with
    the release confirmed over 0.05 s, since 2026-12-24, the former wait walks seed 47 too)."""
    from legato.eval.robustness import _fall_time, _fell, long_commands
    from legato.locomotion import make_locomotion
    from legato.robots import load_robot
    from legato.sim.runner import SensorNoise

    assert make_locomotion("hyq").parameters.liftoff_support_wait == 0.0
    assert make_locomotion("anymal_c").parameters.liftoff_support_wait == 0.1
    cmds = long_commands("hyq", seed, 600.0)
    noise = SensorNoise.realistic(load_robot("hyq")[0])
    logs = {}
    for wait in (0.0, 0.1):
        # The wait with the lift-off rule of its time: since a late leg keeps its turn (README, "A
        # late leg keeps its turn") the wait walks these two runs too.
        ctrl = make_locomotion(hyq_trot_08(), stack=stack, liftoff_support_wait=wait, liftoff_queue_in_swing=wait == 0.0,
                               **RELEASE_UNCONFIRMED)
        logs[wait] = Simulation("hyq", ctrl, seed=seed, noise=noise).run(old_fall_s + 4.0, CommandSchedule(cmds))
    assert _fell(logs[0.1]), "the former wait no longer fails here: the test lost its reproducer"
    assert abs(_fall_time(logs[0.1]) - old_fall_s) < 1.0, _fall_time(logs[0.1])
    assert not _fell(logs[0.0]), (_fall_time(logs[0.0]), logs[0.0].summary.get("safe_mode_reason"))


def test_a_trot_never_stops_stepping_on_two_ready_legs_of_different_pairs():
    """HyQ's long run, seed 71 (README, "The long run"): after a late touch-down split the trot's
    pairs, LF and LH became ready on the same tick while RF and RH stood. Together they would
    have left two legs of one side, so with the pair rule neither lifted, ever: all four feet
    stood from 98.6 s while the yaw reference turned on, and HyQ fell at 99.6 s. Now the longest
    pending of them lifts alone; the trot goes on (cpp/tests/test_leg_state_machine.cpp has the
    state machine's own case)."""
    from legato.eval.robustness import _fell, long_commands
    from legato.locomotion import make_locomotion
    from legato.robots import load_robot
    from legato.sim.runner import SensorNoise

    ctrl = make_locomotion("hyq", stack="S1")
    log = Simulation("hyq", ctrl, seed=71, noise=SensorNoise.realistic(load_robot("hyq")[0])).run(
        102.0, CommandSchedule(long_commands("hyq", 71, 600.0)))
    assert not _fell(log), log.summary.get("fall_time_s")
    t = log.t - 3.0  # walking time (after the stand-up)
    swing = np.array([log.column("controller", f"leg_phase_{i}") for i in range(4)]).any(axis=0)
    k0, k1 = np.searchsorted(t, 98.0), np.searchsorted(t, 102.0)
    # The longest stretch with all four feet in stance: 0.11 s here, 0.12 s in the 95 s before
    # (a late pair's wait); the former run stood from 98.6 s until it fell.
    longest = run = 0
    for k in range(k0, k1):
        run = 0 if swing[k] else run + 1
        longest = max(longest, run)
    assert longest * 1e-3 < 0.3, longest


def test_a_late_leg_keeps_its_turn():
    """HyQ's long run, seed 51 (README, "The long run"): with a turn that came while its leg
    still swung (a late touch-down) dropped, the trot's pairs ran up to half a cycle behind their
    turns through a fast command (0.94 m/s after a reversal), a hind leg reached its HFE and KFE
    stops in stance, its swing never left them and HyQ fell at 59.8 s. Kept
    (`liftoff_queue_in_swing`), the late leg lifts off once it has stood its minimum stance, and
    the run walks on (cpp/tests/test_leg_state_machine.cpp has the state machine's case). With the
    trot's 0.8 s cycle of the time (0.6 s since, on which this run walks either way)."""
    from legato.eval.robustness import _fall_time, _fell, long_commands
    from legato.locomotion import make_locomotion
    from legato.robots import load_robot
    from legato.sim.runner import SensorNoise

    assert make_locomotion("hyq").parameters.liftoff_queue_in_swing
    cmds = long_commands("hyq", 51, 600.0)
    noise = SensorNoise.realistic(load_robot("hyq")[0])
    logs = {}
    for keep in (False, True):
        ctrl = make_locomotion(hyq_trot_08(), stack="S1", liftoff_queue_in_swing=keep)
        logs[keep] = Simulation("hyq", ctrl, seed=51, noise=noise).run(62.0, CommandSchedule(cmds))
    assert _fell(logs[False]), "the dropped turn no longer fails here: the test lost its reproducer"
    assert abs(_fall_time(logs[False]) - 59.8) < 1.0, _fall_time(logs[False])
    assert not _fell(logs[True]), _fall_time(logs[True])
