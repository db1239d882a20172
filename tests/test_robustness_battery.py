"""`legato robustness` (issue 10): CI runs the quick subset and asserts that no trial falls; the
full battery's figures are in README's Robustness section."""
import json

import pytest

from legato import errors
from legato.eval.robustness import CHECKS, QUICK_CHECKS, results_markdown, run_battery, trials


def test_quick_battery_does_not_fall_on_either_robot():
    report = run_battery(["hyq", "anymal_c"], ["S1"], quick=True, workers=2)
    bad = [r for r in report["results"] if not r["ok"]]
    assert not bad, bad
    assert {r["check"] for r in report["results"]} == set(QUICK_CHECKS)
    table = results_markdown(report)
    assert "| kick |" in table and "hyq S1" in table and "anymal_c S1" in table
    friction = [r for r in report["results"] if r["check"] == "friction"]
    assert all(r["mean_vx"] > 0.15 for r in friction)  # walks, not only stands


def test_trials_are_reproducible_and_checked():
    a, b = trials("hyq", "S1"), trials("hyq", "S1")
    assert a == b
    assert len([t for t in a if t.check == "kick"]) == 8  # the full battery bisects at 8 phases
    assert {t.check for t in a} == set(CHECKS)
    assert {t.check for t in trials("hyq", "S1", quick=True, checks=["blocks"])} == {"blocks"}
    with pytest.raises(errors.InvalidParameterError, match=r"unknown checks \['kicks'\]"):
        trials("hyq", "S1", checks=["kicks"])


def test_the_long_run_draws_twists_across_the_envelope_every_3_to_6_s():
    """The `long` check's 10 minutes: reproducible commands, a new one every 3 to 6 s, each bound
    drawn within the robot's own envelope and reaching near its corners."""
    from legato.eval.robustness import LONG_DURATION, long_commands
    from legato.locomotion import envelope

    g = envelope("hyq")["gaits"]["trot"]
    pts = long_commands("hyq", 7000, LONG_DURATION)
    assert pts == long_commands("hyq", 7000, LONG_DURATION) and pts != long_commands("hyq", 7001, LONG_DURATION)
    assert LONG_DURATION == 600.0 and pts[0].t == 0.0 and pts[-1].t < LONG_DURATION
    gaps = [b.t - a.t for a, b in zip(pts[:-1], pts[1:], strict=True)]
    assert min(gaps) >= 3.0 - 1e-3 and max(gaps) <= 6.0 + 1e-3 and len(pts) >= 100
    for key, bound in (("vx", g["speed"]), ("vy", g["lateral_speed"]), ("yaw_rate", g["yaw_rate"])):
        values = [getattr(p, key) for p in pts]
        assert max(abs(v) for v in values) <= bound and max(values) > 0.9 * bound and min(values) < -0.9 * bound
    assert [t.params for t in trials("hyq", "S1", checks=["long"])] == [(("duration", 600.0),)] * 2


def test_cli(tmp_path, capsys):
    from legato.cli import main

    out = tmp_path / "rb"
    rc = main(["robustness", "--robot", "hyq", "--checks", "friction,twists", "--quick", "--workers", "1",
               "--out", str(out)])
    assert rc == 0
    report = json.loads((out / "results.json").read_text())
    assert {r["check"] for r in report["results"]} == {"friction", "twists"}
    assert "| friction |" in (out / "results.md").read_text()
    assert main(["robustness", "--robot", "spot"]) == 2
    assert main(["robustness", "--robot", "hyq", "--samples", "0"]) == 2
    assert "unknown robots ['spot']" in capsys.readouterr().err


def test_controller_settings_reach_every_trial_and_are_checked(monkeypatch, capsys, tmp_path):
    """`--set KEY=VALUE` (legato run, legato robustness): the overrides build every controller of a
    trial; an unknown key or a wrong type is a typed error before anything runs."""
    import argparse

    import legato.locomotion as loco
    from legato.cli import _setting, main, overrides
    from legato.errors import InvalidParameterError, UnknownNameError
    from legato.eval.robustness import Trial, run_trial

    assert _setting("torque_limits=true") == ("torque_limits", True)
    assert _setting("max_stride = 0.3") == ("max_stride", 0.3)
    with pytest.raises(argparse.ArgumentTypeError, match="KEY=VALUE"):
        _setting("torque_limits")
    with pytest.raises(argparse.ArgumentTypeError, match="true, false or a number"):
        _setting("torque_limits=maybe")
    with pytest.raises(UnknownNameError, match="bogus"):
        overrides("hyq", [("bogus", 1.0)])
    with pytest.raises(InvalidParameterError, match="--set torque_limits"):
        overrides("hyq", [("torque_limits", 0.5)])
    assert main(["robustness", "--robot", "hyq", "--set", "bogus=1", "--out", str(tmp_path)]) == 2
    assert "bogus" in capsys.readouterr().err
    built = []
    real = loco.make_locomotion

    def spy(*a, **kw):
        built.append(real(*a, **kw))
        return built[-1]

    monkeypatch.setattr(loco, "make_locomotion", spy)
    trial = Trial("twists", "hyq", "S1", 1, (("vx", 0.1), ("vy", 0.0), ("yaw_rate", 0.0), ("duration", 0.3)),
                  overrides=(("torque_limits", True),))
    rec = run_trial(trial)
    assert rec["overrides"] == {"torque_limits": True}
    assert built and all(c.parameters.torque_limits for c in built)
    monkeypatch.undo()
    assert main(["run", "--duration", "0.3", "--walk-start", "0.5", "--set", "torque_limits=true",
                 "--log", str(tmp_path / "run.npz")]) == 0
    assert "torque_limits = True" in capsys.readouterr().out


def test_a_safety_trip_counts_as_a_fall_at_its_own_time():
    """The supervisor's trip lowers the robot in Damping; its trunk may touch the ground much later
    (the long run's seed 47, HyQ S1: tripped at 10.7 s, trunk down at 30.9 s), or never in a short
    trial. The battery counts the trip, at the earlier of the two times."""
    from types import SimpleNamespace

    from legato.eval.robustness import _fall_time, _fell

    def log(**kw):
        s = {"fell": False, "fall_time_s": None, "safe_mode": None, "safe_mode_time_s": None, "failed": False}
        s.update(kw)
        return SimpleNamespace(summary=s)

    assert not _fell(log()) and _fall_time(log()) is None
    tripped = log(safe_mode="damping", safe_mode_time_s=10.661)
    assert _fell(tripped) and _fall_time(tripped) == 10.661
    both = log(fell=True, fall_time_s=30.91, safe_mode="damping", safe_mode_time_s=10.661)
    assert _fell(both) and _fall_time(both) == 10.661
    fell_first = log(fell=True, fall_time_s=5.0, safe_mode="damping", safe_mode_time_s=5.2)
    assert _fall_time(fell_first) == 5.0
    assert _fell(log(failed=True))


def test_samples_turn_the_single_run_checks_into_rates():
    """`samples` repeats each setting of the single-run checks on that many seeds with realistic
    sensor noise (the rest of the battery is unchanged), and their cells become rates."""
    from legato.eval.robustness import SAMPLED_CHECKS, _describe

    base = trials("hyq", "S1")
    assert trials("hyq", "S1", samples=1) == base
    sampled = trials("hyq", "S1", samples=3)
    for c in CHECKS:
        one = [t for t in base if t.check == c]
        many = [t for t in sampled if t.check == c]
        if c in SAMPLED_CHECKS:
            assert len(many) == 3 * len(one)
            for t in one:
                copies = [m for m in many if m.params == t.params + (("noise", "realistic"),)]
                assert [m.seed for m in copies] == [t.seed, t.seed + 1, t.seed + 2]
        else:
            assert many == one
    for bad in (0, -1, 1.5, True):
        with pytest.raises(errors.InvalidParameterError, match="samples must be an integer >= 1"):
            trials("hyq", "S1", samples=bad)

    def rec(check, ok, **kw):
        params = {k: v for k, v in kw.items() if k in ("angle", "height", "max_ms")}
        return {"check": check, "ok": ok, "params": params, **{k: v for k, v in kw.items() if k not in params}}

    steps = [rec("steps", True, height=0.05), rec("steps", True, height=0.05),
             rec("steps", False, height=0.1, stalled=True), rec("steps", False, height=0.1), rec("steps", True, height=0.1)]
    assert _describe(steps) == "0.05 m: 0 of 2 fall, 0.1 m: 1 of 3 fall, 1 stall"
    assert _describe([rec("slope", False, angle=20.0)]) == "20 deg: FALLS"  # one run: as before
    delay = [rec("delay", m >= 3, max_ms=5, margin=m) for m in (5, 3, 2)]
    assert _describe(delay) == "walks at 3 ms in 2 of 3 (largest survived 2 to 5 ms)"
    friction = [rec("friction", ok, mean_vx=v) for ok, v in ((True, 0.31), (False, 0.05))]
    assert _describe(friction) == "1 of 2 fall (mean vx 0.05 to 0.31 m/s)"


def test_sampled_trials_run_with_sensor_noise():
    """Two seeds of the sampled friction check: both walk on mu 0.3, and differ, as only the
    sensor noise (drawn from the seed) can make them (the simulation is otherwise deterministic)."""
    report = run_battery(["hyq"], ["S1"], quick=True, workers=2, checks=["friction"], samples=2)
    recs = report["results"]
    assert report["samples"] == 2 and len(recs) == 2 and all(r["ok"] for r in recs), recs
    assert [r["seed"] for r in recs] == [7000, 7001]
    assert all(r["params"] == {"mu": 0.3, "noise": "realistic"} for r in recs)
    assert recs[0]["mean_vx"] != recs[1]["mean_vx"]
    assert "| friction |" in results_markdown(report) and "0 of 2 fall" in results_markdown(report)
