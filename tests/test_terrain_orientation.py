"""terrain_orientation_fraction: how much of the estimated ground inclination the trunk follows."""
from __future__ import annotations

import numpy as np
import pytest

from _former import hyq_trot_08
from legato import errors
from legato.locomotion import make_locomotion
from legato.sim.runner import CommandPoint, CommandSchedule, Simulation
from legato.sim.terrain import Terrain


def test_the_trunk_follows_a_fraction_of_the_terrain():
    """terrain_orientation_fraction: the pitch reference is that fraction of the terrain estimate's
    pitch (the log's own columns); HyQ ships 0.25, with which its trot climbs a 20 deg ramp that
    the trunk parallel to the ground (1.0, Sec. 4.6) fell on. Without the friction margin and
    with Eq. 26's stride and with the 0.1 s lift-off wait (as when the fraction was chosen); the
    defaults climbed this run 2.6 m up the ramp with the wait, 2.0 m with HyQ's profile (no wait;
    with realistic noise, 3 seeds x S1 and S3, 1 of 6 such climbs fell without the wait and 2 of 6
    with it: README, "The lift-off wait")."""
    runs = {}
    paper = {"friction_margin_gain": 0.0, "swing_stride_end": 1.0, "liftoff_support_wait": 0.1}
    for name, kwargs in ((0.25, paper), (1.0, paper), ("default", None)):
        # The fraction was chosen, and is compared here, on the trot's 0.8 s cycle of the time.
        ctrl = make_locomotion("hyq") if kwargs is None else make_locomotion(
            hyq_trot_08(), terrain_orientation_fraction=name, **kwargs)
        ctrl.set_parameters(terrain_estimation=True)
        log = Simulation("hyq", ctrl, terrain=Terrain("slope", {"angle": 20.0})).run(20.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]))
        walking = log.column("controller", "mode") == 3
        pitch_ref = log.column("controller", "pitch_reference")[walking]
        terrain = log.column("controller", "terrain_pitch")[walking]
        assert np.abs(terrain).max() > 0.3  # on the ramp
        np.testing.assert_allclose(pitch_ref, ctrl.parameters.terrain_orientation_fraction * terrain, atol=1e-12)
        runs[name] = (log.summary["fell"], float(log.column("qpos", "base_x")[-1]))
    assert make_locomotion("hyq").parameters.terrain_orientation_fraction == 0.25
    assert runs[0.25][0] is False and runs[0.25][1] > 1.3, runs  # onto the ramp (its toe is at x = 1 m), slowly
    assert runs[1.0][0] is True, runs
    assert runs["default"][0] is False and runs["default"][1] > 2.5, runs
    for bad in (-0.1, 1.5, float("nan")):
        with pytest.raises(errors.InvalidParameterError, match="terrain_orientation_fraction"):
            make_locomotion("hyq", terrain_orientation_fraction=bad)
