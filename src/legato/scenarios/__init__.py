"""Scenarios: the paper's experiments as data, run with one command, with metrics, plots, video.

A scenario is a TOML file (``src/legato/scenarios/*.toml``, beside this module, or any path): robot, stack, terrain
(kind, seed, parameters), controller parameter overrides, a timed command sequence, a duration,
disturbances (external wrenches on the trunk) and options (``table3``: print the paper's Table 3
beside ours). The matrix (`matrix_scenarios`) is every terrain for both robots and both stacks.

    legato scenario hyq-rough-omni --video      # one, into runs/scenarios/hyq-rough-omni/
    legato scenarios --workers 2                # all named scenarios and the matrix, in parallel
"""
from __future__ import annotations

import copy
import dataclasses
import json
import platform
import sys
import time
from pathlib import Path

import tomllib

from legato._checks import check_number
from legato._core import parse_stack_kind
from legato.errors import InvalidParameterError, UnknownNameError

__all__ = ["Scenario", "available_scenarios", "load_scenario", "matrix_scenarios", "run_scenario",
           "run_many", "results_markdown"]

_HERE = Path(__file__).parent
_KEYS = {"name", "description", "robot", "stack", "duration", "walk_start", "seed", "terrain", "controller",
         "command", "disturbance", "table3", "noise", "plant"}


@dataclasses.dataclass
class Scenario:
    name: str
    robot: str = "hyq"
    stack: str = "S1"
    duration: float = 20.0
    walk_start: float = 3.0
    seed: int = 0
    terrain: dict = dataclasses.field(default_factory=lambda: {"kind": "flat"})
    controller: dict = dataclasses.field(default_factory=dict)
    #: the plant's conditions the controller is not told: friction, actuation_delay, payload_kg
    plant: dict = dataclasses.field(default_factory=dict)
    command: list = dataclasses.field(default_factory=list)
    disturbance: list = dataclasses.field(default_factory=list)
    table3: bool = False
    noise: str = "none"
    description: str = ""

    @classmethod
    def from_dict(cls, d: dict, source: str = "scenario") -> Scenario:
        unknown = set(d) - _KEYS
        if unknown:
            raise UnknownNameError(f"{source}: unknown keys {sorted(unknown)}; known keys are {sorted(_KEYS)}")
        if "name" not in d:
            raise InvalidParameterError(f"{source}: a scenario needs a name")
        s = cls(**copy.deepcopy(d))
        s.validate(source)
        return s

    def validate(self, source: str = "scenario") -> None:
        """Every field checked before a run (typed errors that name the scenario and the field):
        numbers finite and in range, the stack's and the noise's names, the commands and the
        disturbances as command files and Disturbance check them, the terrain as Terrain does."""
        from legato.sim.commands import CommandPoint
        from legato.sim.plant import Disturbance, PlantOptions
        from legato.sim.terrain import Terrain

        check_number(self.duration, f"{source}: duration", 0.0, strict=True, unit="s")
        check_number(self.walk_start, f"{source}: walk_start", 0.0, unit="s")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool) or self.seed < 0:
            raise InvalidParameterError(f"{source}: seed must be a whole number >= 0, got {self.seed!r}")
        for name in ("name", "robot", "description"):
            if not isinstance(getattr(self, name), str):
                raise InvalidParameterError(f"{source}: {name} must be a string, got {getattr(self, name)!r}")
        if not isinstance(self.table3, bool):
            raise InvalidParameterError(f"{source}: table3 must be true or false, got {self.table3!r}")
        if self.noise not in ("none", "realistic"):
            raise InvalidParameterError(f"{source}: noise must be 'none' or 'realistic', got {self.noise!r}")
        try:
            self.stack = parse_stack_kind(str(self.stack)).name
        except UnknownNameError as exc:
            raise UnknownNameError(f"{source}: {exc}") from None
        for name, kind in (("terrain", dict), ("controller", dict), ("plant", dict), ("command", list),
                           ("disturbance", list)):
            if not isinstance(getattr(self, name), kind):
                raise InvalidParameterError(f"{source}: {name} must be a {'table' if kind is dict else 'list of tables'}, "
                                            f"got {getattr(self, name)!r}")
        for i, c in enumerate(self.command):
            CommandPoint.from_dict(c, f"{source}: command {i}")
        for i, d in enumerate(self.disturbance):
            Disturbance.from_dict(d, f"{source}: disturbance {i}")
        PlantOptions.from_dict(self.plant, f"{source}: [plant]")
        Terrain.from_dict(self.terrain)

    def to_toml(self) -> str:
        """The scenario as TOML (written into each run directory)."""
        lines = []
        for key in ("name", "description", "robot", "stack", "duration", "walk_start", "seed", "table3", "noise"):
            lines.append(f"{key} = {_toml_value(getattr(self, key))}")
        lines.append("\n[terrain]")
        lines += [f"{k} = {_toml_value(v)}" for k, v in self.terrain.items() if not isinstance(v, dict)]
        for k, v in self.terrain.items():
            if isinstance(v, dict):
                lines.append(f"\n[terrain.{k}]")
                lines += [f"{kk} = {_toml_value(vv)}" for kk, vv in v.items()]
        for table in ("controller", "plant"):
            if getattr(self, table):
                lines.append(f"\n[{table}]")
                lines += [f"{k} = {_toml_value(v)}" for k, v in getattr(self, table).items()]
        for table, rows in (("command", self.command), ("disturbance", self.disturbance)):
            for row in rows:
                lines.append(f"\n[[{table}]]")
                lines += [f"{k} = {_toml_value(v)}" for k, v in row.items()]
        return "\n".join(lines) + "\n"

    def shortened(self, duration: float) -> Scenario:
        s = copy.deepcopy(self)
        s.duration = min(self.duration, duration)
        return s


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return repr(float(v)) if isinstance(v, float) else str(v)


def available_scenarios() -> list[str]:
    return sorted(p.stem for p in _HERE.glob("*.toml"))


def load_scenario(name_or_path: str | Path) -> Scenario:
    """A named scenario, a scenario file, or a matrix entry ("matrix/hyq-blocks-S3")."""
    text = str(name_or_path)
    if text.startswith("matrix/"):
        for s in matrix_scenarios():
            if s.name == text:
                return s
        raise UnknownNameError(f"unknown matrix scenario {text!r}; e.g. {matrix_scenarios()[0].name!r}")
    path = Path(name_or_path)
    if path.suffix != ".toml":
        path = _HERE / f"{text}.toml"
    if not path.is_file():
        raise UnknownNameError(f"unknown scenario {text!r}; scenarios are {available_scenarios()} and "
                               "matrix/ROBOT-TERRAIN-STACK (or give a .toml path)")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise InvalidParameterError(f"scenario {path.name} is not valid TOML: {exc}") from None
    return Scenario.from_dict(data, path.name)


#: The matrix's walking: a trot at 0.2 m/s straight ahead (over the terrain's features).
_MATRIX_COMMANDS = [{"t": 0.0, "gait": "trot", "walk": True, "vx": 0.2}]


def matrix_scenarios(duration: float = 15.0) -> list[Scenario]:
    """Every terrain for both robots and both stacks (issue 4, item 6)."""
    from legato.robots import load_profile
    from legato.sim.terrain import TERRAINS

    out = []
    for robot in ("hyq", "anymal_c"):
        hs = float(load_profile(robot).locomotion.get("step_height", 0.1))
        for terrain in TERRAINS:
            controller = {}
            # Higher steps where there are edges to clear; the terrain inclination estimate
            # (Sec. 4.6) where the ground tilts on average (slope, stairs).
            if terrain in ("blocks", "steps", "rough"):
                controller = {"step_height": round(1.3 * hs, 3), "reach_depth": round(1.3 * hs, 3)}
            if terrain in ("slope", "steps"):
                controller["terrain_estimation"] = True
            for stack in ("S1", "S3"):
                out.append(Scenario(name=f"matrix/{robot}-{terrain}-{stack}", robot=robot, stack=stack,
                                    duration=duration, terrain={"kind": terrain, "seed": 0}, controller=controller,
                                    command=copy.deepcopy(_MATRIX_COMMANDS),
                                    description=f"{robot}, {terrain}, {stack}: trot at 0.2 m/s"))
    return out


def _versions() -> dict:
    from importlib.metadata import version

    v = {"python": sys.version.split()[0], "platform": platform.platform()}
    for pkg in ("legato", "mujoco", "pin", "proxsuite", "numpy", "example-robot-data"):
        try:
            v[pkg] = version(pkg)
        except Exception:  # pragma: no cover
            v[pkg] = "unknown"
    return v


def run_scenario(scenario: Scenario | str, out_dir: str | Path | None = "runs/scenarios", video: bool = False,
                 plots: bool = True, save_log: bool = True, overlays=()) -> dict:
    """Runs a scenario; writes its run directory (log, metrics, plots, video, the scenario file and
    the software versions) when `out_dir` is given. Returns the metrics. `overlays`: drawn in the
    video (legato.sim.overlays.OVERLAYS); the run is the same with or without them."""
    from legato.eval.metrics import compute_metrics, table3_markdown
    from legato.locomotion import make_locomotion
    from legato.sim.runner import CommandPoint, CommandSchedule, Disturbance, SensorNoise, Simulation
    from legato.sim.terrain import Terrain

    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    terrain = Terrain.from_dict(sc.terrain)
    controller = make_locomotion(sc.robot, stack=sc.stack, **sc.controller)
    noise = SensorNoise.realistic(controller.model) if sc.noise == "realistic" else SensorNoise()
    sim = Simulation(sc.robot, controller, seed=sc.seed, noise=noise, terrain=terrain, plant=sc.plant)
    points = [CommandPoint.from_dict(c, f"{sc.name}: command {i}") for i, c in enumerate(sc.command)]
    pushes = [Disturbance.from_dict(d, f"{sc.name}: disturbance {i}") for i, d in enumerate(sc.disturbance)]
    run_dir = None
    recorder = None
    if out_dir is not None:
        run_dir = Path(out_dir) / sc.name.replace("/", "_")
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "scenario.toml").write_text(sc.to_toml())
        (run_dir / "versions.json").write_text(json.dumps(_versions(), indent=2))
        if video:
            from legato.sim.video import VideoRecorder

            recorder = VideoRecorder(sim, run_dir / "video.mp4", overlays=overlays)
    t0 = time.perf_counter()
    try:
        log = sim.run(sc.duration, CommandSchedule(points), walk_start=sc.walk_start, viewer=recorder,
                      disturbances=pushes)
    finally:
        if recorder is not None:
            recorder.close()
    metrics = compute_metrics(log)
    metrics.update(scenario=sc.name, robot=sc.robot, stack=sc.stack, terrain=terrain.kind,
                   wall_s=time.perf_counter() - t0)
    if run_dir is not None:
        (run_dir / "metrics.json").write_text(json.dumps(metrics, indent=2))
        (run_dir / "summary.json").write_text(json.dumps(log.summary, indent=2))
        if save_log:
            log.save(run_dir / "log.npz")
        if plots:
            from legato.eval.plots import plot_contacts, plot_tracking

            plot_tracking(log, run_dir / "tracking.png", title=f"{sc.name}: references (dashed) and ground truth")
            plot_contacts(log, run_dir / "contacts.png", title=f"{sc.name}: contact forces and gait phases")
        if sc.table3:
            (run_dir / "table3.md").write_text(table3_markdown(metrics) + "\n")
        metrics["run_dir"] = str(run_dir)
    return metrics


def _worker(args):
    sc, out_dir, video = args
    try:
        return run_scenario(sc, out_dir, video=video)
    except Exception as exc:  # a scenario that crashes is reported, the others go on
        return _error_record(sc, f"{type(exc).__name__}: {exc}")


def _lost(job, exc) -> dict:
    """The record of a scenario whose worker was lost (Ray retried it and gave up)."""
    return _error_record(job[0], f"worker lost: {type(exc).__name__}: {exc}")


def _error_record(sc: Scenario, error: str) -> dict:
    return {"scenario": sc.name, "robot": sc.robot, "stack": sc.stack, "terrain": sc.terrain.get("kind"),
            "error": error}


def run_many(scenarios: list[Scenario], out_dir="runs/scenarios", workers: int | None = None, video=False,
             progress=True, ray: str | None = None) -> list[dict]:
    """Runs scenarios in parallel worker processes (all cores by default), or as Ray tasks
    (`ray`: "local", "auto" or an address, see legato.parallel), with a progress bar."""
    from legato.parallel import run_unordered

    jobs = [(s, out_dir, video) for s in scenarios]
    results = []
    t0 = time.perf_counter()
    for i, r in enumerate(run_unordered(_worker, jobs, workers, ray=ray, on_error=_lost), 1):
        results.append(r)
        if progress:
            n = len(jobs)
            bar = "#" * int(30 * i / n)
            status = "ERROR" if "error" in r else ("FELL" if r.get("falls") else "ok")
            print(f"\r[{bar:<30}] {i}/{n}  {time.perf_counter() - t0:6.1f} s  {r['scenario']} {status}".ljust(100),
                  end="\n" if i == n else "", flush=True)
    order = {s.name: i for i, s in enumerate(scenarios)}
    results.sort(key=lambda r: order[r["scenario"]])
    return results


def results_markdown(results: list[dict]) -> str:
    """The results table: one row per scenario."""
    lines = ["| scenario | robot | terrain | stack | distance [m] | vx err [m/s] | roll err [rad] | pitch err [rad] "
             "| height err [m] | falls | end stops [%] | ctrl median [µs] | RTF |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        if "error" in r:
            lines.append(f"| {r['scenario']} | {r['robot']} | {r['terrain']} | {r['stack']} | error: {r['error']} |||||||||")
            continue
        lines.append(
            f"| {r['scenario']} | {r['robot']} | {r['terrain']} | {r['stack']} | {r['distance_m']:.2f} | "
            f"{r['velocity_error']['vx']:.3f} | {r['roll']['mean']:.4f} | {r['pitch']['mean']:.4f} | "
            f"{r['height']['mean']:.4f} | {r['falls']} | {100 * r.get('end_stop_fraction', 0.0):.1f} | "
            f"{r['controller_us']['median']:.1f} | {r['real_time_factor']:.1f} |")
    return "\n".join(lines)
