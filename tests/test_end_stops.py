"""The summary's end-stop count: walking ticks on which a joint of the simulated robot is within
END_STOP_RAD of its position limit, against an independent count from the URDF's limits (the
controller's model), and what it shows: HyQ's trot at 0.8 m/s swings its hind legs onto their
HFE stops (README, "The long run"); ANYmal C's at 0.5 m/s never touches one."""
from __future__ import annotations

import numpy as np

from legato.eval.summary import END_STOP_RAD
from legato.locomotion import make_locomotion
from legato.sim.runner import CommandPoint, CommandSchedule, Simulation


def _walk(robot, vx, seconds=6.0):
    ctrl = make_locomotion(robot)
    log = Simulation(robot, ctrl, seed=1).run(seconds, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=vx)]))
    return ctrl.model, log


def _count(model, log):
    names = list(model.joint_names)
    q = np.stack([log.column("qpos", f"q_{n}") for n in names], axis=1)[log.t >= log.walk_start]
    lo, hi = np.asarray(model.joint_position_lower), np.asarray(model.joint_position_upper)
    at = (q < lo + END_STOP_RAD) | (q > hi - END_STOP_RAD)
    return int(at.any(axis=1).sum()), {n: int(k) for n, k in zip(names, at.sum(axis=0), strict=True) if k}


def test_hyq_fast_trot_swings_onto_its_hind_hfe_stops():
    model, log = _walk("hyq", 0.8)
    e = log.summary["end_stop_ticks"]
    ticks, by_joint = _count(model, log)
    assert not log.summary["fell"]
    assert e["ticks"] == ticks and e["by_joint"] == by_joint
    assert e["fraction"] == ticks / int((log.t >= log.walk_start).sum())
    assert e["fraction"] > 0.05, e  # measured 0.31 (realistic noise, 15 s runs)
    hind_hfe = by_joint.get("lh_hfe_joint", 0) + by_joint.get("rh_hfe_joint", 0)
    assert hind_hfe > 0.8 * sum(by_joint.values()), by_joint


def test_anymal_trot_keeps_off_its_end_stops(capsys):
    from legato.cli.run import print_summary

    model, log = _walk("anymal_c", 0.5, seconds=5.0)
    assert _count(model, log) == (0, {})
    assert log.summary["end_stop_ticks"] == {"ticks": 0, "fraction": 0.0, "by_joint": {}}
    print_summary(log)
    assert "end stops          no joint within 0.01 rad of a limit" in capsys.readouterr().out
