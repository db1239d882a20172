"""The swing legs' range-aware CLIK (LocomotionParameters.swing_joint_margin): HyQ's trot at
0.8 m/s swings its hind HFEs onto their end stops with the paper's clamped references; with the
margin the references slow down before it and the foot gives up progress, not height, so the
trot keeps off the stops, lands no swing in mid-air and keeps its speed (README, "The end stops").
Measured, and kept here, with the trot's 0.8 s cycle of the time (0.6 s since: at 0.8 m/s the
margin then costs 9 % of the speed)."""
from __future__ import annotations

import numpy as np
import pytest

from _former import hyq_trot_08
from legato import errors
from legato.locomotion import make_locomotion
from legato.sim.runner import CommandPoint, CommandSchedule, Simulation

HIND = (2, 3)  # LH, RH in the feet order LF, RF, LH, RH


def _trot(vx=0.8, seconds=6.0, **kwargs):
    ctrl = make_locomotion(hyq_trot_08(), **kwargs)
    log = Simulation("hyq", ctrl, seed=1).run(seconds, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=vx)]))
    return ctrl, log


def _touchdowns(log, leg):
    """(tick, swing phase, ground-truth foot height) of each of the leg's touch-downs."""
    ph = log.column("controller", f"leg_phase_{leg}")
    k = np.where((ph[:-1] == 1) & (ph[1:] == 0))[0]
    foot = ("lf", "rf", "lh", "rh")[leg]
    return k, log.column("controller", f"swing_phase_{leg}")[k], log.column("feet", f"{foot}_foot_z")[k]


def test_the_margin_keeps_hyq_fast_trot_off_its_end_stops():
    paper_ctrl, paper = _trot()
    ctrl, log = _trot(swing_joint_margin=0.05)
    assert not paper.summary["fell"] and not log.summary["fell"]
    assert paper.summary["end_stop_ticks"]["fraction"] > 0.1, paper.summary["end_stop_ticks"]  # measured 0.26
    assert log.summary["end_stop_ticks"]["fraction"] < 0.02, log.summary["end_stop_ticks"]  # measured 0.00

    # The references of the hind HFEs in swing: the paper's reach the limit, the margin's stop short.
    model = ctrl.model
    names = list(model.joint_names)
    walking = log.t >= log.walk_start + 1.0
    for leg, joint in zip(HIND, ("lh_hfe_joint", "rh_hfe_joint"), strict=True):
        j = names.index(joint)
        lo = model.joint_position_lower[j]
        for run, below in ((paper, 1e-3), (log, 0.05 - 0.01)):
            swing = (run.column("controller", f"leg_phase_{leg}") == 1) & walking
            ref = run.column("controller", f"q_reference_{j}")[swing]
            if run is paper:
                assert ref.min() < lo + below, (joint, ref.min(), lo)
            else:
                assert ref.min() > lo + below, (joint, ref.min(), lo)

    # Height, not progress, is given up: every hind touch-down is on the ground (a held reference
    # without braking read its torque spike as a contact at mid-swing, 12-17 cm up).
    for leg in HIND:
        k, s, z = _touchdowns(log, leg)
        on = k > np.searchsorted(log.t, log.walk_start + 0.5)
        assert len(k[on]) >= 6
        assert z[on].max() < 0.04, (leg, z[on], s[on])
    v = log.summary["mean_velocity"]["vx"]
    assert abs(v - paper.summary["mean_velocity"]["vx"]) < 0.05 * 0.8, (v, paper.summary["mean_velocity"])


def test_swing_joint_range_parameters_are_checked():
    for kwargs in ({"swing_joint_margin": -0.01}, {"swing_joint_braking": 0.0},
                   {"swing_height_weight": 0.5}, {"swing_height_weight": float("inf")}):
        name = next(iter(kwargs))
        with pytest.raises(errors.InvalidParameterError, match=name):
            make_locomotion("hyq", **kwargs)
