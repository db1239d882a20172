"""End stops in Eq. 12's bounds (LocomotionParameters.end_stop_tolerance, off by default): a joint
on its URDF position limit and not moving away may not accelerate into it; checked against the
rule computed here from the model's limits, and on the long run's fall it was built for."""
from __future__ import annotations

import numpy as np
import pytest

import legato
from legato import errors
from legato.eval.robustness import long_commands
from legato.locomotion import make_locomotion
from legato.robots import load_robot
from legato.sim.runner import CommandSchedule, SensorNoise, Simulation


def test_bounds_close_only_towards_a_stop_the_joint_is_on(hyq):
    model, profile = hyq
    lo, hi = np.asarray(model.joint_position_lower), np.asarray(model.joint_position_upper)
    c = legato.JointAccelerationBounds(model, 500.0)
    contacts = legato.ContactSet(4)
    rng = np.random.default_rng(3)
    tol = 0.01
    c.set_end_stops(tol)
    assert c.end_stop_tolerance == tol
    for _ in range(40):
        q = np.asarray(profile.nominal_posture, dtype=float).copy()
        v = rng.uniform(-1.0, 1.0, q.size)
        # some joints on or just inside a limit, some beyond it (the plant's soft stop), the rest free
        where = rng.integers(0, 4, q.size)
        q[where == 1] = (lo + rng.uniform(-0.02, 0.015, q.size))[where == 1]
        q[where == 2] = (hi - rng.uniform(-0.02, 0.015, q.size))[where == 2]
        model.update(np.array([0.0, 0.0, 0.0, 1.0]), np.zeros(3), q, v)
        c.update(model, contacts)
        n = q.size
        lower, upper = np.asarray(c.lower)[6:6 + n], np.asarray(c.upper)[6:6 + n]
        expect_lo = np.where((q <= lo + tol) & (v <= 0.0), 0.0, -500.0)
        expect_hi = np.where((q >= hi - tol) & (v >= 0.0), 0.0, 500.0)
        np.testing.assert_array_equal(lower, expect_lo)
        np.testing.assert_array_equal(upper, expect_hi)
        others = np.r_[0:6, 6 + n:len(c.lower)]  # the base's accelerations and the forces: unbounded
        assert np.all(np.isneginf(np.asarray(c.lower)[others])) and np.all(np.isposinf(np.asarray(c.upper)[others]))
    c.set_end_stops(0.0)
    c.update(model, contacts)
    np.testing.assert_array_equal(np.asarray(c.lower)[6:6 + len(lo)], -500.0)
    np.testing.assert_array_equal(np.asarray(c.upper)[6:6 + len(lo)], 500.0)
    for bad in (-0.01, float("nan"), float("inf")):
        with pytest.raises(errors.InvalidParameterError, match="end-stop tolerance"):
            c.set_end_stops(bad)
    with pytest.raises(errors.InvalidParameterError, match="end_stop_tolerance"):
        make_locomotion("hyq", end_stop_tolerance=-0.01)


def test_the_leg_that_lifted_off_from_its_stop_no_longer_drops_hyq():
    """The long run's seed 23, S1 (README, "The long run"): accelerating to 0.87 m/s, the right
    front leg lifted off from its HFE stop, the QP pushed it into the stop while its swing
    reference went forward, and HyQ fell at 66.5 s. With the end stops in the QP it walks on.
    Both with the lift-off wait and the trot cycle of the time (0.1 s, 0.8 s; 0 and 0.6 s since):
    the reproducer needs them."""
    from _former import hyq_trot_08

    cmds = long_commands("hyq", 23, 600.0)
    runs = {}
    for tol in (0.0, 0.01):
        ctrl = make_locomotion(hyq_trot_08(), stack="S1", end_stop_tolerance=tol, liftoff_support_wait=0.1)
        sim = Simulation("hyq", ctrl, seed=23, noise=SensorNoise.realistic(load_robot("hyq")[0]))
        runs[tol] = sim.run(70.0, CommandSchedule(cmds)).summary
    assert runs[0.0]["fell"] and 60.0 < runs[0.0]["fall_time_s"] < 70.0, runs[0.0]["fall_time_s"]
    assert not runs[0.01]["fell"], runs[0.01]["fall_time_s"]
