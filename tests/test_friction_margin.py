"""The friction margin (issue 10; not in the paper): each stance foot's cone narrowed by how far its
ground departs from the terrain plane since its last stance. Seeds and robots' runs here are not the
ones the gain was chosen on (noise seeds 44-52 on the ramps, terrain seeds 210-339 on the blocks)."""
import numpy as np
import pytest

import legato
from legato import errors
from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation
from legato.sim.terrain import Terrain

TROT = CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)])


def ramp_run(gain, seed, angle=20.0, stack="S1", viewer=None, duration=20.0):
    ctrl = legato.make_locomotion("anymal_c", stack=stack, friction_margin_gain=gain, terrain_estimation=True)
    sim = Simulation("anymal_c", ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model),
                     terrain=Terrain("slope", {"angle": angle}))
    return sim, sim.run(duration, TROT, viewer=viewer, loop="python" if viewer else "auto")


def test_anymal_climbs_a_20_deg_ramp_with_the_margin_and_slides_off_its_toe_without():
    """At the ramp's toe the plane through the four feet is near flat while the front feet stand on
    20 deg: their cones about the plane's normal let their forces leave the real cone (the floor's
    mu is the cones' 0.8), and they slide back down."""
    _, log = ramp_run(2.0, seed=61)
    assert not log.summary["fell"], f"fell at {log.summary['fall_time_s']:.2f} s"
    assert log.column("qpos", "base_x")[-1] > 2.0  # the toe is at x = 1 m: 1 m up the ramp (0.34 m high)
    _, without = ramp_run(0.0, seed=61)
    assert without.summary["fell"]


def test_the_margin_is_small_on_the_flat_and_large_at_the_toe():
    ctrl_margins, feet_x = [], []

    def record(sim, k):
        if k % 5 == 0 and k > 3500:
            ctrl_margins.append([sim.ctrl.contacts.parameters(i).friction_margin if sim.ctrl.contacts.in_stance(i)
                                 else np.nan for i in range(4)])
            feet_x.append(sim.plant.feet_positions().reshape(-1, 3)[:, 0])

    sim, log = ramp_run(2.0, seed=62, viewer=record, duration=8.0)
    m, x = np.array(ctrl_margins), np.array(feet_x)
    # Stance feet while every foot is on the floor, before the toe (x = 1 m); then the front feet
    # just up the ramp.
    flat = (x.max(axis=1) < 0.95)[:, None] & ~np.isnan(m)
    toe = (x > 1.0) & (x < 1.3) & ~np.isnan(m)
    assert flat.sum() > 500 and toe.sum() > 100
    assert np.percentile(m[flat], 95) < 0.15     # noise, odometry drift, the lift-off: a few degrees
    assert np.max(m[flat]) < 0.2
    assert np.max(m[toe]) > 0.25                 # the ramp's 20 deg against a near-flat plane
    assert np.nanmax(m) <= sim.ctrl.parameters.friction_margin_max + 1e-12


def test_parameters_are_checked():
    for key, bad, match in (("friction_margin_gain", -1.0, "friction_margin_gain"),
                            ("friction_margin_max", 2.0, "friction_margin_max"),
                            ("friction_margin_distance", 0.0, "friction_margin_distance")):
        with pytest.raises(errors.InvalidParameterError, match=match):
            legato.make_locomotion("hyq", **{key: bad})
    assert legato.make_locomotion("hyq").parameters.friction_margin_gain == 2.0


def test_turning_the_margin_off_while_walking_restores_the_papers_cones():
    seen = {"on": 0.0, "off": []}

    def toggle(sim, k):
        c = sim.ctrl
        margins = [c.contacts.parameters(i).friction_margin for i in range(4)]
        if k < 7000:
            seen["on"] = max(seen["on"], *margins)
        elif k == 7000:
            c.set_parameters(friction_margin_gain=0.0)
        else:
            seen["off"].append(max(margins))

    ramp_run(2.0, seed=63, viewer=toggle, duration=5.0)
    assert seen["on"] > 0.2  # the front feet at the toe
    assert max(seen["off"]) == 0.0
