"""Speed-adapted gait timing, the effort limits engaged by speed, the lateral envelope (issue 10:
HyQ trots at 1.0 m/s by default)."""
import pytest

import legato
from legato import errors
from legato.sim.runner import CommandPoint, CommandSchedule, Simulation


def fast_trot():
    g = legato.Gait.trot(0.8, 0.65)
    g.fast_speed, g.fast_from_speed, g.fast_cycle_time, g.fast_duty_factor = 1.0, 0.6, 0.42, 0.5
    g.validate(4)
    return g


def test_timing_follows_the_speed_linearly_between_the_two_timings():
    g = fast_trot()
    for v, s in ((0.0, 0.0), (0.3, 0.0), (0.6, 0.0), (0.7, 0.25), (0.9, 0.75), (1.0, 1.0), (1.4, 1.0)):
        T, df = g.timing_at(v)
        assert T == pytest.approx(0.8 + s * (0.42 - 0.8), abs=1e-12)
        assert df == pytest.approx(0.65 + s * (0.5 - 0.65), abs=1e-12)
    fixed = legato.Gait.trot(0.8, 0.65)
    assert fixed.timing_at(1.2) == (0.8, 0.65)


@pytest.mark.parametrize("stride", [0.2, 0.3, 0.35, 0.45])
def test_reach_speed_is_a_boundary_of_the_strides_that_fit(stride):
    """Against v T_stance(v) <= max_stride computed here: the limit where it fits there, else a
    boundary below it (feasible at it, not just above)."""
    g = fast_trot()

    def fits(v):
        s = min(max((v - 0.6) / 0.4, 0.0), 1.0)
        return v * (0.8 + s * (0.42 - 0.8)) * (0.65 + s * (0.5 - 0.65)) <= stride + 1e-12

    for limit in (0.5, 1.0, 3.0):
        r = g.reach_speed(stride, limit)
        if fits(limit):
            assert r == limit
        else:
            assert r < limit and fits(r) and not fits(r + 1e-9)
    fixed = legato.Gait.trot(0.8, 0.65)
    assert fixed.reach_speed(stride) == stride / fixed.stance_time  # exactly the former cap
    g.max_speed = 0.9
    assert g.reach_speed(stride) <= 0.9


def test_fast_timing_is_checked():
    for field, value, match in (("fast_duty_factor", 1.2, "fast_duty_factor must be in \\(0, 1\\), got 1.2"),
                                ("fast_cycle_time", 0.0, "fast_cycle_time must be a finite number > 0 s"),
                                ("fast_from_speed", 1.0, "fast_from_speed must be in \\[0, fast_speed = 1.0"),
                                ("fast_speed", float("nan"), "fast_speed must be a finite number >= 0")):
        g = fast_trot()
        setattr(g, field, value)
        with pytest.raises(errors.InvalidParameterError, match=match):
            g.validate(4)
    for name, value in (("torque_limits_speed", 0.0), ("max_command_lateral_speed", -1.0)):
        p = legato.LocomotionParameters()
        setattr(p, name, value)
        with pytest.raises(errors.InvalidParameterError, match=f"LocomotionParameters.{name} must be > 0"):
            p.validate(12, 4)


def test_the_scheduler_adapts_from_its_nominal_timing():
    s = legato._core.GaitScheduler(4, fast_trot())
    s.set_speed(0.8)
    assert (s.gait.cycle_time, s.gait.duty_factor) == pytest.approx(fast_trot().timing_at(0.8))
    assert (s.nominal_gait.cycle_time, s.nominal_gait.duty_factor) == (0.8, 0.65)
    s.set_timing(1.0, 0.7)  # the user's timing becomes the nominal one, and still adapts
    g = fast_trot()
    g.cycle_time, g.duty_factor = 1.0, 0.7
    assert (s.gait.cycle_time, s.gait.duty_factor) == pytest.approx(g.timing_at(0.8))
    s.set_speed(0.0)
    assert (s.gait.cycle_time, s.gait.duty_factor) == (1.0, 0.7)


@pytest.mark.parametrize("robot, top", [("hyq", 1.0), ("anymal_c", 0.8)])
@pytest.mark.parametrize("stack", ["S1", "S3"])
def test_the_trot_reaches_the_envelopes_top_speed_by_default(robot, top, stack):
    """The profiles' defaults: at the top speed the cycle is the fast one and the limits are in
    the QP; the trot tracks the command (the mean over the run, the ramp included); at 0.3 m/s
    the torques are clipped and the cycle is the profile's."""
    sim = Simulation(robot, stack=stack, seed=3)
    ctrl = sim.ctrl
    trot = next(g for g in ctrl.gaits if g.name == "trot")
    assert legato.locomotion.envelope(robot)["gaits"]["trot"]["speed"] == pytest.approx(top)
    log = sim.run(10.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=2.0)]))
    s = log.summary
    assert not s["fell"] and s["safe_mode"] is None
    assert ctrl.twist[0] == pytest.approx(top, rel=1e-9)  # scaled onto the envelope
    assert s["mean_velocity"]["vx"] == pytest.approx(top, rel=0.15)
    assert ctrl.torque_limits_engaged
    assert (ctrl.gait.cycle_time, ctrl.gait.duty_factor) == pytest.approx((trot.fast_cycle_time, trot.fast_duty_factor))
    slow = Simulation(robot, stack=stack, seed=3)
    slow.run(3.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]))
    assert not slow.ctrl.torque_limits_engaged  # clipped, as before, at low speed
    assert (slow.ctrl.gait.cycle_time, slow.ctrl.gait.duty_factor) == (trot.cycle_time, trot.duty_factor)


def test_the_lateral_speed_bounds_an_ellipse():
    """max_command_lateral_speed: a diagonal command is scaled onto (vx / a)^2 + (vy / b)^2 = 1,
    its direction kept."""
    sim = Simulation("hyq", stack="S1")
    p = sim.ctrl.parameters
    a, b = p.max_command_speed, p.max_command_lateral_speed
    assert (a, b) == (1.0, 0.4)
    log = sim.run(6.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=2.0, vy=2.0)]))
    assert not log.summary["fell"]
    vx, vy, _ = sim.ctrl.twist
    assert vx == pytest.approx(vy, rel=1e-9)
    assert (vx / a) ** 2 + (vy / b) ** 2 == pytest.approx(1.0, rel=1e-9)
    assert log.summary["command_clamped_ticks"]["twist"] > 0


def test_anymal_holds_its_top_speed_for_20_s(tmp_path):
    """The fast cycle's duty factor 0.6 (ANYmal C's profile): 0.8 m/s trotted backward for 20 s,
    no noise, S1. With 0.55 (the former profile) the same run falls about 11 s in, its output at
    an effort limit on more of the ticks (18 of 20 trots of 30 s fell, 0 of 20 with 0.6; README,
    "The top speed, held")."""
    import re

    base = (legato.robots._HERE / "anymal_c.toml").read_text()
    assert re.search(r"^fast_duty_factor = 0.6$", base, flags=re.M)
    former = tmp_path / "anymal_c.toml"
    former_text = re.sub(r"^fast_duty_factor = .*$", "fast_duty_factor = 0.55", base, flags=re.M)
    # ...and the lift-off rule of its time: since a late leg keeps its turn (README, "A late leg
    # keeps its turn") the former timing holds this run too.
    former.write_text(former_text.replace("[locomotion]\n", "[locomotion]\nliftoff_queue_in_swing = false\n", 1))
    out = {}
    for name, robot in (("default", "anymal_c"), ("df 0.55", str(former))):
        sim = Simulation(robot, stack="S1", seed=3)
        log = sim.run(20.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=-2.0)]))
        s = log.column("controller", "torque_saturation")
        out[name] = (log.summary["fell"], log.summary["mean_velocity"]["vx"], float(s[log.t > 6.0].mean()))
    fell, vx, saturation = out["default"]
    assert not fell and vx == pytest.approx(-0.8, rel=0.15), out
    assert out["df 0.55"][0], out  # the former timing falls
    assert saturation < out["df 0.55"][2], out
