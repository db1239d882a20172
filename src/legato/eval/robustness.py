"""The robustness battery (`legato robustness`, issue 10): the conditions a new user tries, on
seeds and phases no scenario file names, with MuJoCo's ground truth. Each check is a list of
independent trials (one simulation each, run in parallel); a margin (a kick's size, an actuation
delay) is found by bisection within one trial.

    >>> from legato.eval.robustness import run_battery
    >>> report = run_battery(["hyq"], ["S1"], quick=True, workers=2)
"""

from __future__ import annotations

import dataclasses
import functools
import json
import multiprocessing as mp
import time
from pathlib import Path

import numpy as np

from legato.errors import InvalidParameterError

__all__ = ["Trial", "CHECKS", "QUICK_CHECKS", "switch_commands", "trials", "run_trial", "run_battery", "results_markdown"]

#: The trot's envelope the random-twist check draws from (README, Robustness).
TWIST_ENVELOPE = {"vx": (-0.3, 0.6), "vy": (-0.3, 0.3), "yaw_rate": (-0.5, 0.5)}
#: The crawl's (its max_speed caps |v| + |yaw rate| r_hip at 0.25 m/s).
CRAWL_ENVELOPE = {"vx": (-0.1, 0.3), "vy": (-0.08, 0.08), "yaw_rate": (-0.15, 0.15)}


@dataclasses.dataclass(frozen=True)
class Trial:
    """One simulation of one check: `params` says what it varies."""

    check: str
    robot: str
    stack: str
    seed: int
    params: tuple = ()  # (key, value) pairs, hashable and JSON-friendly
    overrides: tuple = ()  # LocomotionParameters (key, value) pairs every controller of the trial is built with

    def get(self, key, default=None):
        return dict(self.params).get(key, default)


def _twists(robot, stack, n, seed0):
    rng = np.random.default_rng(seed0)
    out = []
    for k in range(n):
        cmd = tuple((key, round(float(rng.uniform(*TWIST_ENVELOPE[key])), 3)) for key in ("vx", "vy", "yaw_rate"))
        out.append(Trial("twists", robot, stack, seed0 + k, cmd + (("duration", 8.0),)))
    return out


def _envelope_twists(robot, stack, n, seed0):
    """Random twists anywhere in the robot's own trot envelope (legato.locomotion.envelope): the
    shaping scales those beyond it onto its boundary."""
    from legato.locomotion import envelope

    g = envelope(robot)["gaits"]["trot"]
    rng = np.random.default_rng(seed0 + 500)
    bounds = {"vx": g["speed"], "vy": g["lateral_speed"], "yaw_rate": g["yaw_rate"]}
    return [Trial("fast", robot, stack, seed0 + k,
                  tuple((key, round(float(rng.uniform(-b, b)), 3)) for key, b in bounds.items()) + (("duration", 8.0),))
            for k in range(n)]


#: Each check: (what it runs, the trials for a robot, a stack and quick or full).
CHECKS = {
    "twists": "random twists inside the trot's envelope, 8 s each",
    "fast": "the trot at the envelope's top speed forward, 10 s, then random twists anywhere in the robot's envelope, 8 s (ok: no fall, and the mean speed 0.8 of the top)",
    "posture": "roll and pitch offsets +-0.1 rad with the height 5 cm low, while trotting with a twist, 12 s",
    "switches": "trot <-> crawl switches every 3-5 s with random commands inside the crawl's envelope",
    "kick": "lateral velocity kick during a 0.5 m/s trot at 8 gait phases: the largest survived (bisection)",
    "friction": "ground friction 0.3, trot 0.3 m/s, the cones at the floor's friction",
    "delay": "actuation delay during a 0.5 m/s trot: the largest survived, in whole ms up to 5",
    "payload": "a payload unknown to the controller (fraction of the robot's mass), trot 0.3 m/s, 20 s",
    "noise": "sensor noise 1x, 2x, 5x the realistic model, trot 0.3 m/s, 15 s",
    "blocks": "blind 10 cm blocks, new terrain seeds, trot 0.3 m/s, 15 s",
    "rough": "rough ground +-8 cm, new terrain seeds, trot 0.3 m/s, 15 s",
    "slope": "slopes up (terrain estimation on), trot 0.3 m/s, 20 s",
    "downhill": "slopes down from a raised start pad (terrain estimation on), trot 0.3 m/s, 20 s",
    "long": "10 min of random twists anywhere in the robot's trot envelope, a new one every 3-6 s, realistic sensor noise",
    "steps": "a staircase of 4 steps up and down, blind (terrain estimation on), trot 0.3 m/s, 30 s: crossed without a fall",
}


#: The checks of the quick subset (CI's): the conditions README says both robots stand. The
#: terrains (blocks, rough ground) are measured by the full battery, not yet promised.
QUICK_CHECKS = ("twists", "fast", "posture", "switches", "kick", "friction", "delay", "payload", "noise", "slope", "downhill")


#: The checks that are a single run per setting (one seed, no sensor noise): `samples` repeats
#: each of their settings on that many seeds with realistic sensor noise.
SAMPLED_CHECKS = ("friction", "delay", "payload", "slope", "downhill", "steps")


def trials(robot: str, stack: str, quick: bool = False, checks=None, seed0: int = 7000, samples: int = 1) -> list[Trial]:
    """The battery's trials for one robot and stack. `quick`: a short subset (CI's): fewer seeds
    and phases, no bisection, and only QUICK_CHECKS unless `checks` names others. `samples` > 1:
    each setting of SAMPLED_CHECKS on `samples` seeds (seed0, seed0 + 1, ...) with realistic
    sensor noise, so that its cell is a rate ("2 of 10 fall"), not one run on a knife edge."""
    checks = list(checks or (QUICK_CHECKS if quick else CHECKS))
    unknown = [c for c in checks if c not in CHECKS]
    if unknown:
        raise InvalidParameterError(f"unknown checks {unknown}; known checks are {list(CHECKS)}")
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
        raise InvalidParameterError(f"samples must be an integer >= 1, got {samples!r}")
    out: list[Trial] = []
    n = 2 if quick else 12
    for c in checks:
        if c == "twists":
            out += _twists(robot, stack, n, seed0)
        elif c == "fast":
            out.append(Trial(c, robot, stack, seed0, (("top", True), ("duration", 10.0))))
            out += _envelope_twists(robot, stack, 1 if quick else 6, seed0)
        elif c == "posture":
            combos = [(r, p, tw) for r in (-0.1, 0.1) for p in (-0.1, 0.1) for tw in ((0.3, 0.0, 0.2), (0.0, 0.2, -0.3))]
            rng = np.random.default_rng(seed0)
            picks = [combos[i] for i in rng.choice(len(combos), 1 if quick else 4, replace=False)]
            out += [Trial(c, robot, stack, seed0 + k, (("roll", r), ("pitch", p), ("vx", tw[0]), ("vy", tw[1]),
                                                        ("yaw_rate", tw[2]))) for k, (r, p, tw) in enumerate(picks)]
        elif c == "switches":
            out += [Trial(c, robot, stack, seed0 + k, (("duration", 20.0 if quick else 60.0),)) for k in range(1 if quick else 4)]
        elif c == "kick":
            phases = (0.0, 0.5) if quick else tuple(k / 8 for k in range(8))
            out += [Trial(c, robot, stack, seed0, (("phase", ph), ("bisect", not quick))) for ph in phases]
        elif c == "friction":
            out.append(Trial(c, robot, stack, seed0, (("mu", 0.3),)))
        elif c == "delay":
            out.append(Trial(c, robot, stack, seed0, (("max_ms", 2 if quick else 5),)))
        elif c == "payload":
            out += [Trial(c, robot, stack, seed0, (("fraction", f),)) for f in ((0.15,) if quick else (0.25, 0.5, 0.75))]
        elif c == "noise":
            out += [Trial(c, robot, stack, seed0 + k, (("scale", s),)) for k, s in enumerate((1.0,) if quick else (1.0, 2.0, 5.0))]
        elif c in ("blocks", "rough"):
            out += [Trial(c, robot, stack, seed0 + k) for k in range(1 if quick else 10)]
        elif c == "slope":
            out += [Trial(c, robot, stack, seed0, (("angle", a),)) for a in ((10.0,) if quick else (10.0, 15.0, 20.0))]
        elif c == "downhill":
            out += [Trial(c, robot, stack, seed0, (("angle", a),)) for a in ((-10.0,) if quick else (-10.0, -15.0, -20.0))]
        elif c == "long":
            out += [Trial(c, robot, stack, seed0 + k, (("duration", LONG_DURATION),)) for k in range(1 if quick else 2)]
        elif c == "steps":
            out += [Trial(c, robot, stack, seed0, (("height", h),)) for h in ((0.05,) if quick else (0.05, 0.08, 0.10))]
    if samples == 1:
        return out
    sampled = []
    for t in out:
        if t.check in SAMPLED_CHECKS:
            sampled += [dataclasses.replace(t, seed=t.seed + k, params=t.params + (("noise", "realistic"),))
                        for k in range(samples)]
        else:
            sampled.append(t)
    return sampled


def _walk(robot, stack, seed, duration, points, *, controller=None, noise=None, terrain=None, plant=None,
          disturbances=None, parameters=None, overrides=None):
    from legato.locomotion import make_locomotion
    from legato.sim.runner import CommandSchedule, Simulation

    ctrl = controller or make_locomotion(robot, stack=stack, **(overrides or {}))
    if parameters:
        ctrl.set_parameters(**parameters)
    sim = Simulation(robot, ctrl, seed=seed, noise=noise, terrain=terrain, plant=plant)
    return sim.run(duration, CommandSchedule(points), disturbances=disturbances, log=True)


#: [s] of a 0.3 m/s trot over the staircase: time to end past its last step down at 0.2 m/s
#: (20 s, the former duration, ended with the hind feet still two steps up).
STAIRS_DURATION = 30.0


def crossed_staircase(log, terrain) -> bool:
    """The base ended 0.6 m past the staircase's last step down (the hind feet on the floor)."""
    return float(log.column("qpos", "base_x")[-1]) > terrain.staircase_end() + 0.6


def _fell(log) -> bool:
    """A fall, a failed run, or a safety trip (summary.run_failed; the long run's seed 47, HyQ S1,
    tripped on height_collapse at 10.7 s and its trunk touched at 30.9 s)."""
    from legato.eval.summary import run_failed

    return run_failed(log.summary)


def _fall_time(log) -> float | None:
    """[s] after the walk start: the fall or the safe mode's trip, whichever came first."""
    s = log.summary
    times = [x for x in (s.get("fall_time_s"), s.get("safe_mode_time_s")) if x is not None]
    return min(times) if times else None


#: [s] of the long random-command run (the issue's 10 minutes)
LONG_DURATION = 600.0


def long_commands(robot: str, seed: int, duration: float) -> list:
    """Random twists anywhere in the robot's trot envelope (each bound drawn independently, the
    shaping scales a corner beyond it onto the envelope), a new one every 3 to 6 s."""
    from legato.locomotion import envelope
    from legato.sim.runner import CommandPoint

    g = envelope(robot)["gaits"]["trot"]
    bounds = {"vx": g["speed"], "vy": g["lateral_speed"], "yaw_rate": g["yaw_rate"]}
    rng = np.random.default_rng(seed)
    t, points = 0.0, []
    while t < duration:
        points.append(CommandPoint(t=round(t, 3), gait="trot", walk=True,
                                   **{k: round(float(rng.uniform(-b, b)), 3) for k, b in bounds.items()}))
        t += float(rng.uniform(3.0, 6.0))
    return points


def switch_commands(seed: int, duration: float) -> list:
    """trot <-> crawl every 3-5 s, each switch with a random command inside the crawl's envelope."""
    from legato.sim.runner import CommandPoint

    rng = np.random.default_rng(seed)
    t, gait = 0.0, "trot"
    points = [CommandPoint(t=0.0, gait=gait, walk=True, vx=float(rng.choice([0.0, 0.15, 0.25])))]
    while True:
        t += float(rng.uniform(3.0, 5.0))
        if t >= duration:
            return points
        gait = "crawl" if gait == "trot" else "trot"
        points.append(CommandPoint(t=round(t, 3), gait=gait, **{k: float(rng.uniform(*r)) for k, r in CRAWL_ENVELOPE.items()}))


def _terrain_params(robot):
    from legato.robots import load_profile

    hs = float(load_profile(robot).locomotion.get("step_height", 0.1))
    return {"step_height": round(1.3 * hs, 3), "reach_depth": round(1.3 * hs, 3)}


def run_trial(trial: Trial) -> dict:
    """Runs one trial; returns its record: `ok` (no fall), a `margin` where the check has one."""
    from legato.locomotion import make_locomotion
    from legato.sim.plant import Disturbance, PlantOptions
    from legato.sim.runner import CommandPoint, SensorNoise
    from legato.sim.terrain import Terrain

    r, st, seed, c = trial.robot, trial.stack, trial.seed, trial.check
    ov = dict(trial.overrides)
    trot = [CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]
    rec = {"check": c, "robot": r, "stack": st, "seed": seed, "params": dict(trial.params)}
    if ov:
        rec["overrides"] = ov
    walk = functools.partial(_walk, overrides=ov)  # every controller of the trial with the overrides
    if trial.get("noise") == "realistic":  # a sampled check (trials' `samples`)
        from legato.robots import load_robot

        walk = functools.partial(walk, noise=SensorNoise.realistic(load_robot(r)[0]))
    t0 = time.perf_counter()
    if c == "fast" and trial.get("top"):
        from legato.locomotion import envelope

        top = envelope(r)["gaits"]["trot"]["speed"]
        log = walk(r, st, seed, trial.get("duration"), [CommandPoint(t=0.0, gait="trot", walk=True, vx=top)])
        rec["margin"] = round(log.summary["mean_velocity"]["vx"], 3)
        rec["top_speed"] = round(top, 3)
        rec["ok"] = not _fell(log) and rec["margin"] >= 0.8 * top  # walks at speed (a generated ANYmal C: 0.70 of 0.80)
    elif c == "long":
        from legato.robots import load_robot

        log = walk(r, st, seed, trial.get("duration"), long_commands(r, seed, trial.get("duration")),
                   noise=SensorNoise.realistic(load_robot(r)[0]))
        rec["ok"] = not _fell(log)
        rec["fall_time_s"] = _fall_time(log)
    elif c in ("twists", "fast"):
        cmd = {k: trial.get(k) for k in ("vx", "vy", "yaw_rate")}
        rec["ok"] = not _fell(walk(r, st, seed, trial.get("duration"), [CommandPoint(t=0.0, gait="trot", walk=True, **cmd)]))
    elif c == "posture":
        h = make_locomotion(r, stack=st, **ov).parameters.nominal_height - 0.05
        cmd = {k: trial.get(k) for k in ("roll", "pitch", "vx", "vy", "yaw_rate")}
        rec["ok"] = not _fell(walk(r, st, seed, 12.0, [CommandPoint(t=0.0, gait="trot", walk=True, height=h, **cmd)]))
    elif c == "switches":
        rec["ok"] = not _fell(walk(r, st, seed, trial.get("duration"), switch_commands(seed, trial.get("duration"))))
    elif c == "kick":
        ctrl_T = make_locomotion(r, stack=st, **ov).gait.cycle_time

        def survives(dv):
            kick = Disturbance(t=4.0 + trial.get("phase") * ctrl_T, velocity=(0.0, dv, 0.0))
            return not _fell(walk(r, st, seed, 8.0 + ctrl_T, [CommandPoint(t=0.0, gait="trot", walk=True, vx=0.5)],
                                   disturbances=[kick]))
        if trial.get("bisect"):
            lo, hi = 0.0, 2.0
            if survives(hi):
                lo = hi
            else:
                for _ in range(6):
                    mid = 0.5 * (lo + hi)
                    lo, hi = (mid, hi) if survives(mid) else (lo, mid)
            rec["margin"] = round(lo, 3)
            rec["ok"] = lo >= 0.5
        else:
            rec["margin"] = 0.5
            rec["ok"] = survives(0.5)
    elif c == "friction":
        mu = trial.get("mu")
        log = walk(r, st, seed, 12.0, trot, controller=make_locomotion(r, stack=st, friction=mu, **ov), plant=PlantOptions(friction=mu))
        rec["ok"] = not _fell(log)
        rec["mean_vx"] = round(log.summary["mean_velocity"]["vx"], 3)
    elif c == "delay":
        survived = 0
        for ms in range(1, trial.get("max_ms") + 1):
            fast = [CommandPoint(t=0.0, gait="trot", walk=True, vx=0.5)]
            if _fell(walk(r, st, seed, 10.0, fast, plant=PlantOptions(actuation_delay=ms / 1000.0))):
                break
            survived = ms
        rec["margin"] = survived
        rec["ok"] = survived >= min(3, trial.get("max_ms"))
    elif c == "payload":
        from legato.robots import load_robot

        mass = load_robot(r)[0].total_mass
        rec["payload_kg"] = round(trial.get("fraction") * mass, 2)
        rec["ok"] = not _fell(walk(r, st, seed, 20.0, trot, plant=PlantOptions(payload_kg=rec["payload_kg"])))
    elif c == "noise":
        from legato.robots import load_robot

        base = SensorNoise.realistic(load_robot(r)[0])
        noise = SensorNoise(**{f.name: getattr(base, f.name) * trial.get("scale") for f in dataclasses.fields(base)})
        rec["ok"] = not _fell(walk(r, st, seed, 15.0, trot, noise=noise))
    elif c in ("blocks", "rough"):
        params = {"height": 0.10} if c == "blocks" else {"amplitude": 0.08}
        rec["ok"] = not _fell(walk(r, st, seed, 15.0, trot, terrain=Terrain(c, params, seed=seed),
                                    parameters=_terrain_params(r)))
    elif c == "steps":
        terrain = Terrain("steps", {"height": trial.get("height")})
        log = walk(r, st, seed, STAIRS_DURATION, trot, terrain=terrain,
                   parameters={**_terrain_params(r), "terrain_estimation": True})
        fell = _fell(log)
        rec["stalled"] = not fell and not crossed_staircase(log, terrain)  # up, but short of the end
        rec["ok"] = not fell and not rec["stalled"]
    elif c in ("slope", "downhill"):
        rec["ok"] = not _fell(walk(r, st, seed, 20.0, trot, terrain=Terrain("slope", {"angle": trial.get("angle")}),
                                    parameters={"terrain_estimation": True}))
    rec["wall_s"] = round(time.perf_counter() - t0, 2)
    return rec


def _safe_run(trial):
    try:
        return run_trial(trial)
    except Exception as exc:  # a trial's error is a result, not the battery's end
        return _error_record(trial, f"{type(exc).__name__}: {exc}")


def _lost(trial, exc) -> dict:
    """The record of a trial whose worker was lost (Ray retried it and gave up)."""
    return _error_record(trial, f"worker lost: {type(exc).__name__}: {exc}")


def _error_record(trial, error: str) -> dict:
    return {"check": trial.check, "robot": trial.robot, "stack": trial.stack, "seed": trial.seed,
            "params": dict(trial.params), "ok": False, "error": error}


def run_battery(robots, stacks, quick: bool = False, workers: int | None = None, checks=None, progress=None,
                ray: str | None = None, overrides: dict | None = None, samples: int = 1) -> dict:
    """Every trial for every robot and stack, in `workers` processes or as Ray tasks (`ray`:
    "local", "auto" or an address, see legato.parallel). `overrides`: LocomotionParameters
    fields every controller is built with (e.g. {"torque_limits": True}), checked here first.
    `samples`: see trials(). Returns {"results": [...], "wall_s", "workers", "quick",
    "overrides", "samples"}; `progress(done, total, record)` after each trial."""
    from legato.locomotion import make_locomotion
    from legato.parallel import run_unordered

    overrides = dict(overrides or {})
    for r in robots:  # an unknown key or a wrong type fails before any trial runs
        make_locomotion(r, **overrides)
    jobs = [dataclasses.replace(t, overrides=tuple(sorted(overrides.items())))
            for r in robots for s in stacks for t in trials(r, s, quick, checks, samples=samples)]
    workers = workers or mp.cpu_count()
    t0 = time.perf_counter()
    results = []
    for rec in run_unordered(_safe_run, jobs, workers, ray=ray, on_error=_lost, start_method="spawn"):
        results.append(rec)
        if progress:
            progress(len(results), len(jobs), rec)
    results.sort(key=lambda x: (x["robot"], x["stack"], list(CHECKS).index(x["check"]), json.dumps(x["params"], sort_keys=True), x["seed"]))
    return {"results": results, "wall_s": round(time.perf_counter() - t0, 1), "workers": workers, "quick": quick,
            "overrides": overrides, "samples": samples}


def _describe(recs) -> str:
    c = recs[0]["check"]
    falls = sum(not r["ok"] for r in recs if "margin" not in r)
    errors = [r["error"] for r in recs if "error" in r]
    if errors:
        return f"error: {errors[0]}"
    if c == "kick":
        m = [r["margin"] for r in recs]
        worst = min(m)
        return (f"worst phase {worst:.2f} m/s (phases: {', '.join(f'{x:.2f}' for x in m)})" if recs[0]["params"].get("bisect")
                else f"{sum(r['ok'] for r in recs)} of {len(recs)} survive 0.5 m/s")
    if c == "fast":
        top = [r for r in recs if "margin" in r]
        rest = [r for r in recs if "margin" not in r]
        out = [f"{t['margin']:.2f} m/s at {t['top_speed']:.2f} commanded ({'ok' if t['ok'] else 'FELL or slow'})" for t in top]
        if rest:
            out.append(f"twists: {sum(not r['ok'] for r in rest)} of {len(rest)} fall")
        return "; ".join(out)
    if c == "long":
        fell = [r for r in recs if not r["ok"]]
        at = ", ".join(f"{r['fall_time_s']:.0f} s" for r in fell if r.get("fall_time_s") is not None)
        return f"{len(fell)} of {len(recs)} fall" + (f" (walking, at {at})" if at else "")
    if c == "delay":
        if len(recs) > 1:  # sampled: one bisection per seed
            m = [r["margin"] for r in recs]
            need = min(3, recs[0]["params"]["max_ms"])
            return (f"walks at {need} ms in {sum(r['ok'] for r in recs)} of {len(recs)} "
                    f"(largest survived {min(m)} to {max(m)} ms)")
        return f"walks at {recs[0]['margin']} ms" + (" (none)" if recs[0]["margin"] == 0 else "")
    if c == "friction":
        if len(recs) > 1:
            v = [r["mean_vx"] for r in recs]
            return f"{sum(not r['ok'] for r in recs)} of {len(recs)} fall (mean vx {min(v):.2f} to {max(v):.2f} m/s)"
        r = recs[0]
        return f"{'walks' if r['ok'] else 'falls'} (mean vx {r['mean_vx']:.2f} m/s)"
    if c in ("payload", "noise", "slope", "downhill", "steps"):
        key = {"payload": "fraction", "noise": "scale", "slope": "angle", "downhill": "angle", "steps": "height"}[c]
        unit = {"payload": " of the mass", "noise": "x", "slope": " deg", "downhill": " deg", "steps": " m"}[c]
        groups: dict = {}
        for r in recs:
            groups.setdefault(r["params"][key], []).append(r)
        cells = []
        for value, g in groups.items():
            if len(g) == 1:
                r = g[0]
                cells.append(f"{value:g}{unit}: {'ok' if r['ok'] else 'STALLS' if r.get('stalled') else 'FALLS'}")
            else:  # sampled: a rate
                fell = sum(not r["ok"] and not r.get("stalled") for r in g)
                stalled = sum(bool(r.get("stalled")) for r in g)
                cells.append(f"{value:g}{unit}: {fell} of {len(g)} fall" + (f", {stalled} stall" if stalled else ""))
        return ", ".join(cells)
    return f"{falls} of {len(recs)} fall"


def results_markdown(report: dict) -> str:
    """One table: a row per check, a column per robot and stack."""
    res = report["results"]
    cols = sorted({(r["robot"], r["stack"]) for r in res})
    lines = ["| check | what | " + " | ".join(f"{r} {s}" for r, s in cols) + " |",
             "|---|---|" + "---|" * len(cols)]
    for c, what in CHECKS.items():
        cells = []
        for rb, st in cols:
            recs = [r for r in res if r["check"] == c and r["robot"] == rb and r["stack"] == st]
            cells.append(_describe(recs) if recs else "")
        if any(cells):
            lines.append(f"| {c} | {what} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot_margins(report: dict, path: Path) -> None:
    """The kick margins per gait phase, a line per robot and stack."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.5))
    cols = sorted({(r["robot"], r["stack"]) for r in report["results"]})
    for rb, st in cols:
        recs = [r for r in report["results"] if r["check"] == "kick" and r["robot"] == rb and r["stack"] == st]
        if recs:
            ax.plot([r["params"]["phase"] for r in recs], [r["margin"] for r in recs], "o-", label=f"{rb} {st}")
    ax.set_xlabel("gait phase of the kick")
    ax.set_ylabel("largest survived kick [m/s]")
    ax.set_title("lateral velocity kick during a 0.5 m/s trot")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
