"""torque_limits_saturation: the effort limits become a QP constraint while the output saturates
steadily (a load unknown to the controller, actuation delay), from the stand-up on, and are
released once the output has been quiet for torque_limits_saturation_hold."""
from __future__ import annotations

import numpy as np
import pytest

from legato import errors
from legato.locomotion import make_locomotion
from legato.sim.plant import PlantOptions
from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation

OFF = {"torque_limits_saturation": 0.0, "torque_limits_release_error": 0.0}  # the profiles' trigger undone
ACTIVE = (1, 2, 3, 4, 5)  # standing up, standing, walking, standing down, down: the modes with a QP


def trot(vx):
    return CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=vx)])


def test_saturation_is_the_filtered_fraction_of_ticks_at_a_limit():
    """The log's torque_saturation, replayed from its own torques: s_k = s_k-1 + dt/T (at_k - s_k-1),
    at_k = 1 where any |tau_j| >= 0.99 of its effort limit, on every tick with a QP."""
    ctrl = make_locomotion("hyq")
    mass = ctrl.model.total_mass
    log = Simulation("hyq", ctrl, plant=PlantOptions(payload_kg=0.5 * mass)).run(8.0, trot(0.3))
    lim = np.asarray(ctrl.model.joint_torque_limit)
    tau = np.stack([log.column("controller", f"tau_{j}") for j in range(lim.size)], axis=1)
    s = log.column("controller", "torque_saturation")
    mode = log.column("controller", "mode").astype(int)
    at = (np.abs(tau) >= 0.99 * lim).any(axis=1)
    a = ctrl.parameters.dt / ctrl.parameters.torque_limits_saturation_time
    rows = np.isin(mode[1:], ACTIVE) & np.isin(mode[:-1], ACTIVE)
    predicted = s[:-1] + a * (at[1:] - s[:-1])
    assert rows.sum() > 7000
    np.testing.assert_allclose(s[1:][rows], predicted[rows], atol=1e-12)
    assert at[rows.nonzero()[0] + 1].mean() > 0.3  # the payload saturates: the filter is exercised
    assert s.max() > ctrl.parameters.torque_limits_saturation
    assert ctrl.saturation == s[-1]


def test_limits_start_engaged_and_release_only_after_the_hold():
    """A plain trot: the stand-up starts with the limits engaged; they are released once the
    saturation has stayed below half the threshold for the hold, and stay released while walking."""
    ctrl = make_locomotion("hyq")
    p = ctrl.parameters
    assert p.torque_limits_saturation == 0.2 and p.torque_limits_saturation_hold == 2.0
    log = Simulation("hyq", ctrl).run(8.0, trot(0.3))
    assert not log.summary["fell"]
    engaged = log.column("controller", "torque_limits_engaged").astype(bool)
    s = log.column("controller", "torque_saturation")
    mode = log.column("controller", "mode").astype(int)
    up = np.flatnonzero(mode == 1)
    assert engaged[up[:100]].all()
    released = np.flatnonzero(engaged[:-1] & ~engaged[1:]) + 1
    assert released.size >= 1
    hold = round(p.torque_limits_saturation_hold / p.dt)
    for k in released:  # quiet for the whole hold before each release (no push, no speed limit here)
        assert k >= hold and (s[k - hold:k] < 0.5 * p.torque_limits_saturation).all()
    walking = mode == 3
    assert walking.sum() > 7000 and not engaged[walking].any()


@pytest.mark.parametrize("stack", ["S1", "S3"])
def test_an_unknown_payload_engages_the_limits_and_walks(stack):
    """+50 % of HyQ's mass on the trunk, unknown to the controller: clipped, the height collapses
    (README, Robustness); with the saturation trigger the limits engage and the trot goes on."""
    mass = make_locomotion("hyq").model.total_mass
    runs = {}
    for name, kwargs in (("default", {}), ("clipped", OFF)):
        ctrl = make_locomotion("hyq", stack=stack, **kwargs)
        log = Simulation("hyq", ctrl, plant=PlantOptions(payload_kg=0.5 * mass)).run(15.0, trot(0.3))
        walking = log.column("controller", "mode") == 3
        runs[name] = (log.summary["fell"], log.column("controller", "torque_limits_engaged")[walking].mean(),
                      log.summary["mean_velocity"]["vx"])
    fell, engaged, vx = runs["default"]
    assert not fell and engaged > 0.9 and vx > 0.2, runs
    assert runs["clipped"][0], runs  # the same run without the trigger falls


def test_actuation_delay_engages_the_limits_on_anymal():
    """3 ms between the controller's output and ANYmal C's actuators at 0.5 m/s: clipped, a roll
    oscillation grows until the trot falls; the saturation it causes engages the limits first.
    Compared without the friction margin, with which the clipped trot falls less often (1 of 10
    noise seeds against 9 of 10; the defaults, margin included, fall on none)."""
    no_margin = {"friction_margin_gain": 0.0}
    for seed in (0, 1):
        falls = {}
        for name, kwargs in (("default", {}), ("no margin", no_margin), ("clipped, no margin", {**OFF, **no_margin})):
            ctrl = make_locomotion("anymal_c", stack="S1", **kwargs)
            sim = Simulation("anymal_c", ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model),
                             plant=PlantOptions(actuation_delay=0.003))
            log = sim.run(10.0, trot(0.5))
            falls[name] = log.summary["fell"]
        assert falls == {"default": False, "no margin": False, "clipped, no margin": True}, (seed, falls)


def test_a_walk_start_engages_the_limits_when_asked():
    """torque_limits_walk_start (off by default): the limits, released while the robot stood,
    are engaged from the walk's first tick, as at the stand-up; without it the trot starts clipped."""
    for robot, kwargs, expected in (("anymal_c", {"torque_limits_walk_start": True}, True),
                                    ("anymal_c", {}, False), ("hyq", {"torque_limits_walk_start": True}, True)):
        ctrl = make_locomotion(robot, **kwargs)
        assert ctrl.parameters.torque_limits_walk_start is expected
        log = Simulation(robot, ctrl).run(3.0, trot(0.3))
        assert not log.summary["fell"]
        engaged = log.column("controller", "torque_limits_engaged").astype(bool)
        mode = log.column("controller", "mode").astype(int)
        first = np.flatnonzero(mode == 3)[0]
        assert mode[first - 1] == 2 and not engaged[first - 100:first].any(), robot  # released, standing
        assert engaged[first] == expected, (robot, kwargs)


@pytest.mark.parametrize("seed, vx", [(130, 0.3), (133, 0.5)])
def test_the_engaged_walk_start_carries_anymal_through_actuation_delay(seed, vx):
    """3 ms of actuation delay, realistic noise, S3 (seeds no other file uses): with the walk start
    clipped these runs roll over within 2.2 s of it, before the saturation filter has risen (13 of
    168 such walk starts fell, 0.3 to 0.7 m/s); with the limits engaged from the first stride they
    walk (0 of 168; README, Robustness)."""
    falls = {}
    for walk_start in (True, False):
        ctrl = make_locomotion("anymal_c", stack="S3", torque_limits_walk_start=walk_start)
        sim = Simulation("anymal_c", ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model),
                         plant=PlantOptions(actuation_delay=0.003))
        log = sim.run(6.0, trot(vx))
        falls[walk_start] = log.summary["fell"]
    assert falls == {True: False, False: True}


def test_bad_saturation_parameters_are_typed_errors():
    for name, value in (("torque_limits_saturation", 1.0), ("torque_limits_saturation", -0.1),
                        ("torque_limits_saturation", float("nan")), ("torque_limits_saturation_time", 0.0),
                        ("torque_limits_saturation_hold", -1.0)):
        with pytest.raises(errors.InvalidParameterError, match=name):
            make_locomotion("hyq", **{name: value})
    ctrl = make_locomotion("hyq")
    with pytest.raises(errors.InvalidParameterError, match="torque_limits_saturation"):
        ctrl.set_parameters(torque_limits_saturation=0.0)  # the constraint is built or not with the controller
    ctrl.set_parameters(torque_limits_saturation=0.3, torque_limits_saturation_hold=1.0)
    assert ctrl.parameters.torque_limits_saturation == 0.3

