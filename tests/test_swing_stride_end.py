"""Downhill, the swing's horizontal motion ends before the swing does (issue 10; `swing_stride_end`,
not in the paper): Eq. 26's x over [0, stride_end], z unchanged, where the terrain estimate falls
away along the step; Eq. 26 elsewhere. Down a 20 deg ramp Eq. 26's front feet met the ground early,
still moving forward, and skidded down it. The ramp seed here (73) is not one the value was chosen
on (noise seeds 47-58)."""
import math

import numpy as np
import pytest

import legato
from _former import RELEASE_UNCONFIRMED
from legato import errors
from legato.sim.runner import CommandPoint, CommandSchedule, SensorNoise, Simulation
from legato.sim.terrain import Terrain

TROT = CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)])


@pytest.mark.parametrize("e", [0.6, 0.85])
def test_the_stride_ends_at_stride_end_and_the_height_is_eq_26s(e):
    L, H, f = 0.25, 0.09, 3.0
    for s in np.linspace(0.0, 1.0, 21):
        x, v = legato.swing_trajectory(s, L, H, f, 0.0, e)
        x1, v1 = legato.swing_trajectory(s, L, H, f)  # the paper's
        sx = min(s / e, 1.0)
        assert x[0] == pytest.approx(0.5 * L * (1.0 - math.cos(math.pi * sx)), abs=1e-12)
        assert v[0] == pytest.approx(0.5 * L * math.pi * f / e * math.sin(math.pi * sx), abs=1e-12)
        assert x[2] == pytest.approx(x1[2], abs=1e-12) and v[2] == pytest.approx(v1[2], abs=1e-12)
        assert x[1] == 0.0 and v[1] == 0.0
    # Past stride_end the foot only descends: at the foothold's x, moving along the normal.
    x, v = legato.swing_trajectory(0.5 * (1.0 + e), L, H, f, 0.0, e)
    assert x[0] == pytest.approx(L) and v[0] == 0.0 and v[2] < 0.0
    x, v = legato.swing_trajectory(1.2, L, H, f, 0.1, e)  # reaching: as the paper's
    np.testing.assert_allclose(np.array([x, v]), np.array(legato.swing_trajectory(1.2, L, H, f, 0.1)), atol=1e-12)


@pytest.mark.parametrize("s", [0.1, 0.4, 0.69, 0.71, 0.95, 1.2])
def test_the_velocity_is_the_time_derivative(s):
    L, H, f, depth, e, dt = 0.2, 0.1, 2.5, 0.1, 0.7, 1e-6
    xa, _ = legato.swing_trajectory(s - f * dt, L, H, f, depth, e)
    xb, _ = legato.swing_trajectory(s + f * dt, L, H, f, depth, e)
    _, v = legato.swing_trajectory(s, L, H, f, depth, e)
    np.testing.assert_allclose((xb - xa) / (2 * dt), v, atol=1e-5)


def test_bad_values_are_refused():
    for bad in (0.0, -0.2, 1.1, math.nan):
        with pytest.raises(errors.InvalidParameterError, match="swing_stride_end"):
            legato.make_locomotion("hyq", swing_stride_end=bad)
        with pytest.raises(errors.InvalidParameterError, match="stride_end"):
            legato.swing_trajectory(0.5, 0.2, 0.1, 2.0, 0.0, bad)
    assert legato.make_locomotion("anymal_c").parameters.swing_stride_end == 0.85


def test_level_ground_keeps_eq_26_exactly():
    """With terrain estimation on flat ground (and sensor noise), the plane's pitch stays below half
    of swing_stride_end_slope: the run is bit-identical to the paper's swing."""
    runs = []
    for stride_end in (0.85, 1.0):
        ctrl = legato.make_locomotion("anymal_c", swing_stride_end=stride_end, terrain_estimation=True)
        sim = Simulation("anymal_c", ctrl, seed=5, noise=SensorNoise.realistic(ctrl.model))
        runs.append(sim.run(6.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.4, yaw_rate=0.3)])))
    assert np.abs(runs[0].column("controller", "terrain_pitch")).max() > 0.0  # the estimate moves, a little
    np.testing.assert_array_equal(runs[0].arrays["qpos"], runs[1].arrays["qpos"])
    taus = [[r.column("controller", f"tau_{j}") for j in range(12)] for r in runs]
    np.testing.assert_array_equal(taus[0], taus[1])
    with pytest.raises(errors.InvalidParameterError, match="swing_stride_end_slope"):
        legato.make_locomotion("hyq", swing_stride_end_slope=0.0)


def front_skid(log, on_ramp=(1.6, 4.0)):
    """How far [m] each front foot slid along x in the 0.1 s after its touch-downs on the ramp."""
    phase = [log.column("controller", f"leg_phase_{k}") for k in range(2)]
    feet, base_x = log.arrays["feet"], log.column("qpos", "base_x")
    skid = []
    for k in range(2):
        for i in np.where((phase[k][1:] == 0) & (phase[k][:-1] != 0))[0] + 1:
            if on_ramp[0] < base_x[i] < on_ramp[1] and i + 100 < len(base_x):
                skid.append(feet[i + 100, 3 * k] - feet[i, 3 * k])
    return np.array(skid)


def downhill(stride_end, seed, stack="S1", **former):
    ctrl = legato.make_locomotion("anymal_c", stack=stack, swing_stride_end=stride_end, terrain_estimation=True,
                                  **former)
    sim = Simulation("anymal_c", ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model),
                     terrain=Terrain("slope", {"angle": -20.0}))
    return sim.run(20.0, TROT)


def test_anymal_walks_down_a_20_deg_ramp_and_its_front_feet_no_longer_skid():
    log = downhill(0.85, seed=73)
    assert not log.summary["fell"], f"fell at {log.summary['fall_time_s']:.2f} s"
    assert log.column("qpos", "base_x")[-1] > 5.0  # the ramp ends at x = 4.76 m
    skid = front_skid(log)
    assert len(skid) >= 10
    assert np.mean(skid) < 0.03 and np.max(skid) < 0.06
    # The same run with Eq. 26's x, and the torque limits' release of the time (unconfirmed: with
    # today's it falls too, its front feet skidding 3 cm on average).
    paper = downhill(1.0, seed=73, **RELEASE_UNCONFIRMED)
    assert paper.summary["fell"]
    skid = front_skid(paper)
    assert len(skid) >= 6 and np.mean(skid) > 0.04
