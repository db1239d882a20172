"""The step reflex (issue 10; `step_reflex_height`, not in the paper; after HyQ's step reflex,
Focchi et al. 2013): a swing foot held below its path on its way up met an obstacle that a blind
foothold put there (a block's side, a riser); it waits a little behind where it stopped while it
rises, then goes on to its foothold. Where nothing stops the feet it changes nothing."""
import math

import numpy as np
import pytest

import legato
from _former import hyq_trot_08
from legato import errors
from legato.sim.runner import CommandPoint, CommandSchedule, Simulation
from legato.sim.terrain import Terrain

L, H, F, DEPTH = 0.25, 0.13, 3.5, 0.13
PHASE, HOLD, LIFT, RISE = 0.25, 0.01, 0.1, 0.2


def reflex(s):
    x, v = legato.step_reflex_trajectory(s, L, H, F, DEPTH, PHASE, HOLD, LIFT, RISE)
    return np.asarray(x), np.asarray(v)


def test_the_foot_waits_while_it_rises_then_reaches_its_foothold_higher():
    for s in np.linspace(0.0, PHASE - 1e-9, 7):  # Eq. 26 up to the trigger
        np.testing.assert_array_equal(np.array(reflex(s)), np.array(legato.swing_trajectory(s, L, H, F, DEPTH + LIFT)))
    for s in np.linspace(PHASE, PHASE + RISE - 1e-9, 9):
        x, v = reflex(s)
        paper, _ = legato.swing_trajectory(s, L, H, F)
        u = (s - PHASE) / RISE
        assert x[0] == HOLD and v[0] == 0.0
        assert x[2] == pytest.approx(paper[2] + LIFT * 0.5 * (1.0 - math.cos(math.pi * u)), abs=1e-12)
    x, v = reflex(PHASE + RISE)  # risen: Eq. 26's height plus the lift
    assert x[2] == pytest.approx(legato.swing_trajectory(PHASE + RISE, L, H, F)[0][2] + LIFT, abs=1e-12)
    x, v = reflex(1.0)
    assert x[0] == pytest.approx(L) and x[2] == pytest.approx(LIFT, abs=1e-12)
    xs = [reflex(s)[0][0] for s in np.linspace(PHASE + RISE, 1.0, 30)]
    assert np.all(np.diff(xs) >= 0.0)  # on towards the foothold, never back
    # Reaching goes on below the raised landing, as deep below the lift-off height as before.
    x, v = reflex(1.6)
    assert x[0] == pytest.approx(L) and x[2] == pytest.approx(LIFT - min(DEPTH + LIFT, H))


@pytest.mark.parametrize("s", [0.3, 0.44, 0.46, 0.7, 0.99, 1.2])
def test_the_velocity_is_the_time_derivative(s):
    dt = 1e-6
    xa, _ = reflex(s - F * dt)
    xb, _ = reflex(s + F * dt)
    _, v = reflex(s)
    np.testing.assert_allclose((xb - xa) / (2 * dt), v, atol=1e-5)


def test_bad_values_are_refused():
    with pytest.raises(errors.InvalidParameterError, match="step_reflex_height"):
        legato.make_locomotion("hyq", step_reflex_height=-0.1)
    with pytest.raises(errors.InvalidParameterError, match="step_reflex_rise"):
        legato.make_locomotion("hyq", step_reflex_rise=0.5, step_reflex_max_phase=0.6)
    with pytest.raises(errors.InvalidParameterError, match="step_reflex_error"):
        legato.make_locomotion("hyq", step_reflex_error=0.0)
    with pytest.raises(errors.InvalidParameterError, match="phase"):
        legato.step_reflex_trajectory(0.5, L, H, F, DEPTH, 0.9, HOLD, LIFT, 0.2)


def trot(robot, stack, vx, reflex_height, terrain=None, seed=0, duration=8.0, profile=None, **params):
    ctrl = legato.make_locomotion(profile or robot, stack=stack, step_reflex_height=reflex_height, **params)
    sim = Simulation(robot, ctrl, seed=seed, terrain=terrain)
    return sim.run(duration, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=vx)]))


@pytest.mark.parametrize("robot,vx", [("hyq", 1.0), ("anymal_c", 0.8)])
def test_nothing_triggers_it_on_a_flat_floor_at_top_speed(robot, vx):
    """The fast trot's feet lag their references by up to 8 cm horizontally but stay within 2 cm
    of their height: the reflex never fires, and the run is the paper's swing bit for bit."""
    on, off = trot(robot, "S1", vx, 0.1), trot(robot, "S1", vx, 0.0)
    assert on.summary["step_reflexes"] == 0 and not on.summary["fell"]
    np.testing.assert_array_equal(on.arrays["qpos"], off.arrays["qpos"])


def test_a_foot_stopped_by_a_block_rises_over_it():
    """HyQ S3 on blind 10 cm blocks (seed 151, a seed of the sweep the reflex was measured on, not
    tuned on), with the trot's 0.8 s cycle of the time (0.6 s since: its shorter strides walk this
    run either way): the paper's swing falls at 7.2 s; with the reflex the feet that meet a block's
    side rise over it and the trot walks on."""
    params = {"step_height": 0.13, "reach_depth": 0.13}  # the battery's terrain settings
    terrain = Terrain("blocks", {"height": 0.10}, seed=151)
    params["profile"] = hyq_trot_08()
    paper = trot("hyq", "S3", 0.3, 0.0, terrain=terrain, seed=151, duration=15.0, **params)
    assert paper.summary["fell"] and paper.summary["step_reflexes"] == 0
    log = trot("hyq", "S3", 0.3, 0.1, terrain=terrain, seed=151, duration=15.0, **params)
    assert not log.summary["fell"], f"fell at {log.summary['fall_time_s']:.2f} s"
    assert log.summary["step_reflexes"] >= 1
    flags = np.stack([log.column("controller", f"step_reflex_{i}") for i in range(4)])
    phase = np.stack([log.column("controller", f"leg_phase_{i}") for i in range(4)])
    assert np.all(phase[flags > 0.5] == 1.0)  # a swing's state, cleared at touch-down


def test_hyq_crosses_the_10_cm_staircase_since_its_0_6_s_trot():
    """The battery's staircase (4 steps of 10 cm up and down, blind, terrain estimation on, trot
    0.3 m/s): with the 0.8 s trot a front foot that landed at a riser's foot lifted off 10 cm behind
    its hip and could not rise clear of the riser; the 0.6 s trot crosses it (README, "HyQ's 0.6 s
    trot": 4 of 60 noisy runs still fall)."""
    from legato.eval.robustness import STAIRS_DURATION, _fell, _terrain_params, crossed_staircase

    terrain = Terrain("steps", {"height": 0.10})
    params = {**_terrain_params("hyq"), "terrain_estimation": True}
    runs = {}
    for name, profile in (("0.6 s", "hyq"), ("0.8 s", hyq_trot_08())):
        ctrl = legato.make_locomotion(profile, stack="S1")
        ctrl.set_parameters(**params)
        log = Simulation("hyq", ctrl, terrain=terrain).run(
            STAIRS_DURATION, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]))
        runs[name] = (_fell(log), crossed_staircase(log, terrain))
    assert legato.make_locomotion("hyq").gait.cycle_time == 0.6
    assert runs["0.6 s"] == (False, True), runs
    assert runs["0.8 s"][0], runs
