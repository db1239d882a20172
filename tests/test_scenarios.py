"""Scenarios, terrains, metrics, plots and video (issue 4)."""
import functools
import importlib.util
import json
import math

import mujoco
import numpy as np
import pytest

import legato
from legato import errors
from legato.eval.metrics import PAPER_TABLE3, compute_metrics, path_length, table3_markdown, tracking_stats
from legato.scenarios import (
    Scenario,
    available_scenarios,
    load_scenario,
    matrix_scenarios,
    results_markdown,
    run_scenario,
)
from legato.sim.runner import CommandPoint, CommandSchedule, Disturbance, Simulation
from legato.sim.terrain import TERRAINS, Terrain

FLAT = ["hyq-flat-orientation-height", "hyq-crawl-trot-switch", "anymal-orientation-height", "hyq-trunk-disturbance"]


@functools.cache
def scenario_metrics(name, stack=None, duration=None):
    sc = load_scenario(name)
    if stack:
        sc.stack = stack
    if duration:
        sc = sc.shortened(duration)
    return run_scenario(sc, None)


# ------------------------------------------------------------------ metrics on known signals
def test_tracking_stats_known_answers():
    s = tracking_stats([1.0, 2.0, 3.0], [1.0, 1.0, 1.0])
    assert s["mean"] == pytest.approx(1.0) and s["std"] == pytest.approx(np.std([0.0, 1.0, 2.0]))
    s = tracking_stats([math.pi - 0.1], [-math.pi + 0.1], angle=True)  # wraps across +-pi
    assert s["mean"] == pytest.approx(0.2)
    s = tracking_stats([0.5, -0.5], [0.0, 0.0])
    assert s["mean"] == pytest.approx(0.5) and s["std"] == pytest.approx(0.5)
    assert math.isnan(tracking_stats([np.nan], [0.0])["mean"])


def test_path_length_known_answer():
    side = np.linspace(0, 1, 101)
    square = np.concatenate([np.c_[side, 0 * side], np.c_[1 + 0 * side, side], np.c_[1 - side, 1 + 0 * side]])
    assert path_length(square, stride=1) == pytest.approx(3.0, abs=1e-9)


def _quat_wxyz(roll, pitch, yaw):
    """ZYX (yaw, pitch, roll) angles to a (w, x, y, z) quaternion."""
    cr, sr, cp, sp, cy, sy = (np.cos(roll / 2), np.sin(roll / 2), np.cos(pitch / 2), np.sin(pitch / 2),
                              np.cos(yaw / 2), np.sin(yaw / 2))
    return np.array([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])


def test_compute_metrics_on_synthetic_signals():
    """A log whose ground truth is the reference plus known offsets gives those offsets back."""
    log = Simulation("hyq").run(2.0, CommandSchedule([]), walk_start=1.0)
    n = len(log.t)
    a, col = log.arrays, log.columns["controller"].index
    c = a["controller"]
    t = log.t
    roll_ref, pitch_ref, yaw_ref = 0.1 * np.sin(t), 0.05 * np.cos(t), 0.2 * t
    c[:, col("roll_reference")], c[:, col("pitch_reference")], c[:, col("yaw_reference")] = roll_ref, pitch_ref, yaw_ref
    q = a["qpos"]
    q[:, 3:7] = np.array([_quat_wxyz(r + 0.01, p - 0.02, y + 0.03) for r, p, y in zip(roll_ref, pitch_ref, yaw_ref, strict=True)])
    # Height: base at 0.62, feet at 0.02, reference 0.55 -> error +0.05.
    q[:, :3] = np.c_[0.3 * t, 0 * t, 0.62 + 0 * t]
    feet = a["feet"].reshape(n, 4, 3)
    feet[:, :, 2] = 0.02
    a["contact_forces"].reshape(n, 4, 3)[:, :, 2] = 200.0
    c[:, col("height_reference")] = 0.55
    # LF foot 1 cm ahead of its reference in X, exactly on it in Y and Z.
    for k, axis in enumerate("xyz"):
        c[:, col(f"foot_reference_0_{axis}")] = feet[:, 0, k] - q[:, k] - (0.01 if axis == "x" else 0.0)
    # Velocity 0.3 m/s along the heading against a 0.25 command.
    a["qvel"][:] = 0.0
    yaw = yaw_ref + 0.03
    a["qvel"][:, 0], a["qvel"][:, 1] = 0.3 * np.cos(yaw), 0.3 * np.sin(yaw)
    a["command"][:, 0] = 0.25
    log.summary["fell"] = False
    log.summary["fall_time_s"] = None
    m = compute_metrics(log)
    assert m["roll"]["mean"] == pytest.approx(0.01, abs=1e-9) and m["roll"]["std"] == pytest.approx(0.0, abs=1e-9)
    assert m["pitch"]["mean"] == pytest.approx(0.02, abs=1e-9)
    assert m["yaw"]["mean"] == pytest.approx(0.03, abs=1e-9)
    assert m["height"]["mean"] == pytest.approx(0.05, abs=1e-9)
    assert m["LF-X"]["mean"] == pytest.approx(0.01, abs=1e-6) and m["LF-Y"]["mean"] == pytest.approx(0.0, abs=1e-9)
    assert m["velocity_error"]["vx"] == pytest.approx(0.05, abs=1e-9)
    assert m["distance_m"] == pytest.approx(0.3 * (t[-1] - 1.0), abs=0.05)
    md = table3_markdown(m)
    assert "| roll | 0.0100 rad | 0.0000 rad | 0.0050 rad | 0.0145 rad |" in md
    assert md.count("\n") == 11 and set(PAPER_TABLE3) <= set(m)


# ------------------------------------------------------------------ terrains
@pytest.mark.parametrize("kind", TERRAINS)
def test_terrains_build_and_are_reproducible(kind):
    def geoms(seed):
        spec = mujoco.MjSpec()
        Terrain(kind, seed=seed).add_to(spec)
        m = spec.compile()
        return m, np.r_[m.geom_pos.ravel(), m.geom_size.ravel(), m.hfield_data.ravel() if m.nhfield else []]
    m0, a = geoms(0)
    _, b = geoms(0)
    _, c = geoms(1)
    np.testing.assert_array_equal(a, b)
    if kind in ("rough", "blocks"):
        assert not np.array_equal(a, c)  # the seed matters
    if kind != "flat":
        assert m0.ngeom > 0


def _ray_height(model, x, y):
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    gid = np.zeros(1, np.int32)
    return 2.0 - mujoco.mj_ray(model, data, np.array([x, y, 2.0]), np.array([0.0, 0.0, -1.0]), None, 1, -1, gid)


def test_terrain_geometry():
    spec = mujoco.MjSpec()
    Terrain("slope", {"angle": 15.0}).add_to(spec)
    m = spec.compile()
    rise = _ray_height(m, 3.0, 0.0) - _ray_height(m, 2.0, 0.0)
    assert math.degrees(math.atan(rise)) == pytest.approx(15.0, abs=0.2)
    spec = mujoco.MjSpec()  # downhill: a raised start pad, then a ramp down to the floor
    down = Terrain("slope", {"angle": -15.0, "length": 4.0, "start": 1.0})
    down.add_to(spec)
    m = spec.compile()
    assert down.start_height() == pytest.approx(4.0 * math.sin(math.radians(15.0)))
    assert _ray_height(m, 0.0, 0.0) == pytest.approx(down.start_height(), abs=1e-6)
    drop = _ray_height(m, 2.0, 0.0) - _ray_height(m, 3.0, 0.0)
    assert math.degrees(math.atan(drop)) == pytest.approx(15.0, abs=0.2)
    bottom = 1.0 + 4.0 * math.cos(math.radians(15.0))  # the ramp meets the floor's level there
    assert _ray_height(m, bottom - 0.1, 0.0) == pytest.approx(0.1 * math.tan(math.radians(15.0)), abs=2e-3)
    assert Terrain("slope", {"angle": 15.0}).start_height() == 0.0
    spec = mujoco.MjSpec()
    Terrain("steps", {"height": 0.07, "run": 0.4, "count": 3, "start": 1.0}).add_to(spec)
    m = spec.compile()
    assert [round(_ray_height(m, 1.0 + 0.4 * i + 0.2, 0.0), 4) for i in range(3)] == [0.07, 0.14, 0.21]
    stairs = Terrain("steps", {"height": 0.07, "run": 0.4, "count": 3, "start": 1.0})
    end = stairs.staircase_end()  # where the last step down meets the floor: found by the rays
    assert _ray_height(m, end - 0.01, 0.0) == pytest.approx(0.07, abs=1e-6)
    assert _ray_height(m, end + 0.01, 0.0) == 3.0  # nothing there: the ray misses (no floor in this spec)
    with pytest.raises(errors.InvalidParameterError, match="not 'steps'"):
        Terrain("blocks").staircase_end()
    spec = mujoco.MjSpec()  # no floor: the rays see the heightfield's hollows too
    Terrain("rough", {"amplitude": 0.05}, seed=3).add_to(spec)
    m = spec.compile()
    heights = np.array([_ray_height(m, x, y) for x in np.linspace(2.0, 6.0, 17) for y in np.linspace(-2.0, 2.0, 17)])
    assert np.abs(heights + 0.002).max() <= 0.05 + 1e-3  # within +-5 cm (2 mm below the floor)
    assert heights.min() < -0.02 and heights.max() > 0.02 and np.std(heights) > 0.01
    assert abs(_ray_height(m, 0.0, 0.0) + 0.002) < 1e-3  # the start pad is flat
    spec = mujoco.MjSpec()
    Terrain("blocks", {"height": 0.1}).add_to(spec)
    m = spec.compile()
    tops = m.geom_pos[:, 2] + m.geom_size[:, 2]
    assert tops.max() <= 0.1 + 1e-9 and m.ngeom > 20


def test_terrain_errors():
    with pytest.raises(errors.UnknownNameError, match="unknown terrain 'lava'"):
        Terrain("lava")
    with pytest.raises(errors.UnknownNameError, match="unknown parameters \\['angel'\\]"):
        Terrain("slope", {"angel": 10})
    with pytest.raises(errors.InvalidParameterError, match="angle must be in \\[-30.0, 30.0\\], got 45"):
        Terrain("slope", {"angle": 45})


# ------------------------------------------------------------------ scenarios
def test_scenario_files_and_matrix():
    names = available_scenarios()
    for required in FLAT + ["hyq-rough-omni"]:
        assert required in names
    matrix = matrix_scenarios()
    assert len(matrix) == 2 * len(TERRAINS) * 2
    assert {(s.robot, s.terrain["kind"], s.stack) for s in matrix} == {
        (r, t, st) for r in ("hyq", "anymal_c") for t in TERRAINS for st in ("S1", "S3")}
    assert load_scenario("matrix/anymal_c-slope-S3").controller["terrain_estimation"] is True
    sc = load_scenario("hyq-trunk-disturbance")
    again = Scenario.from_dict(__import__("tomllib").loads(sc.to_toml()))
    assert again == sc  # the file written into each run directory reproduces the scenario
    with pytest.raises(errors.UnknownNameError, match="unknown keys \\['durtion'\\]"):
        Scenario.from_dict({"name": "x", "durtion": 3})
    with pytest.raises(errors.UnknownNameError, match="unknown scenario 'nope'"):
        load_scenario("nope")


@pytest.mark.parametrize("name", FLAT)
def test_flat_scenarios_stay_upright(name):
    m = scenario_metrics(name)
    assert m["falls"] == 0
    for key in ("roll", "pitch", "yaw", "height", "LF-X", "LF-Z", "RH-X", "RH-Z"):
        assert np.isfinite(m[key]["mean"]) and np.isfinite(m[key]["std"])
    # Orientation references are tracked to within a few hundredths of a radian on average.
    assert m["roll"]["mean"] < 0.03 and m["pitch"]["mean"] < 0.03 and m["height"]["mean"] < 0.03


@pytest.mark.parametrize("stack", ["S1", "S3"])
def test_rough_terrain_scenario_crosses_three_metres(stack):
    m = scenario_metrics("hyq-rough-omni", stack=stack)
    assert m["falls"] == 0
    assert m["progress_x_m"] > 3.0
    assert m["distance_m"] > 4.0


@pytest.mark.parametrize("name", [s.name for s in matrix_scenarios()])
def test_short_matrix_scenarios_walk_without_falling(name):
    m = scenario_metrics(name, duration=4.0)
    assert m["falls"] == 0, f"{name} fell at {m['fall_time_s']} s"
    assert m["progress_x_m"] > 0.4, f"{name} advanced {m['progress_x_m']:.2f} m in 4 s at 0.2 m/s"
    assert all(np.isfinite(m[k]["mean"]) for k in ("roll", "pitch", "height", "LF-X", "RH-Z"))
    assert np.isfinite(m["velocity_error"]["vx"]) and m["controller_us"]["median"] > 0


def test_terrain_estimate_on_the_slope():
    sc = load_scenario("matrix/hyq-slope-S1")
    sim = Simulation("hyq", legato.make_locomotion("hyq", **sc.controller), terrain=sc.terrain)
    log = sim.run(14.0, CommandSchedule([CommandPoint(**c) for c in sc.command]))
    x = log.arrays["qpos"][:, 0]
    on_slope = (x > 1.8) & (x < 4.0)
    assert on_slope.sum() > 2000
    pitch_est = log.column("controller", "terrain_pitch")[on_slope]
    assert np.median(pitch_est) == pytest.approx(-math.radians(10.0), abs=0.04)
    # ... and the trunk follows it (Sec. 4.6), by terrain_orientation_fraction (HyQ: a quarter).
    frac = sim.ctrl.parameters.terrain_orientation_fraction
    assert frac == 0.25
    pitch_ref = log.column("controller", "pitch_reference")[on_slope]
    assert np.median(pitch_ref) == pytest.approx(frac * np.median(pitch_est), abs=1e-3)
    assert np.median(pitch_ref) < -0.03


def test_disturbance_pushes_the_trunk():
    def lateral(pushes):
        sim = Simulation("hyq")
        log = sim.run(3.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True)]), disturbances=pushes)
        i = np.searchsorted(log.t, 3.0 + 1.6)
        return log.arrays["qpos"][i, 1], sim.data.xfrc_applied.copy()
    y0, _ = lateral([])
    y1, xfrc = lateral([Disturbance(t=1.0, duration=0.5, force=(0.0, 200.0, 0.0))])
    assert y1 - y0 > 0.02  # pushed to the left
    assert np.abs(xfrc).max() < 1e-9  # released after its duration


def test_run_directory_plots_table3_and_results(tmp_path):
    sc = load_scenario("hyq-trunk-disturbance").shortened(3.0)
    m = run_scenario(sc, tmp_path)
    d = tmp_path / "hyq-trunk-disturbance"
    for f in ("log.npz", "metrics.json", "summary.json", "tracking.png", "contacts.png", "scenario.toml",
              "versions.json", "table3.md"):
        assert (d / f).is_file(), f
    assert (d / "tracking.png").stat().st_size > 20000  # a real figure, not an empty canvas
    assert json.loads((d / "metrics.json").read_text())["scenario"] == sc.name
    assert "mujoco" in json.loads((d / "versions.json").read_text())
    assert "| LF-Z |" in (d / "table3.md").read_text()
    table = results_markdown([m, {"scenario": "x", "robot": "hyq", "terrain": "flat", "stack": "S1", "error": "boom"}])
    assert table.count("\n") == 3 and "| hyq-trunk-disturbance | hyq | flat | S1 |" in table and "error: boom" in table
    header, _, row, error = table.split("\n")
    assert "| end stops [%] |" in header and header.count("|") == row.count("|") == error.count("|")
    assert row.split("|")[header.split("|").index(" end stops [%] ")].strip() == f"{100 * m['end_stop_fraction']:.1f}"


def test_scenarios_command_runs_in_parallel(tmp_path, capsys):
    from legato.cli import main

    assert main(["scenarios", "--only", "named", "--duration", "2", "--workers", "2", "--out", str(tmp_path)]) == 0
    results = json.loads((tmp_path / "results.json").read_text())
    assert len(results["results"]) == len(available_scenarios()) and results["workers"] == 2
    assert (tmp_path / "results.md").read_text().count("\n") == len(available_scenarios()) + 2


def test_video(tmp_path):
    from legato.sim.video import VideoRecorder

    sim = Simulation("hyq")
    try:
        rec = VideoRecorder(sim, tmp_path / "v.mp4", fps=10, width=320, height=180)
    except Exception as exc:  # no offscreen GL on this machine
        pytest.skip(f"offscreen rendering unavailable: {exc}")
    sim.run(0.5, CommandSchedule([]), walk_start=0.5, viewer=rec, log=False)
    path = rec.close()
    assert rec.frames == 10 and path.stat().st_size > 1000
    assert path.read_bytes()[4:8] == b"ftyp"  # an MP4 container


needs_ray = pytest.mark.skipif(importlib.util.find_spec("ray") is None, reason="Ray is not installed")


@needs_ray
def test_scenarios_on_a_local_ray_cluster_equal_the_process_pool(tmp_path, capsys):
    """`legato scenarios --ray local`: every run a Ray task of a cluster started here (2 CPUs,
    loopback); the results equal the local pool's, run for run (timings aside)."""
    from legato.cli import main
    from legato.scenarios import load_scenario, run_many

    names = ["flat_trot_s1", "flat_crawl_s3"] if all(n in available_scenarios() for n in ("flat_trot_s1", "flat_crawl_s3")) \
        else available_scenarios()[:2]
    scs = []
    for n in names:
        sc = load_scenario(n)
        sc.duration = 2.0
        scs.append(sc)
    pool = run_many(scs, tmp_path / "pool", workers=2, progress=False)
    on_ray = run_many(scs, tmp_path / "ray", workers=2, progress=False, ray="local")
    import ray

    assert not ray.is_initialized()  # the cluster it started is shut down
    timing = ("wall_s", "real_time_factor", "controller_us", "versions", "run_dir", "time")
    strip = lambda r: {k: v for k, v in r.items() if not any(t in k for t in timing)}  # noqa: E731
    assert [strip(r) for r in pool] == [strip(r) for r in on_ray]
    assert all("error" not in r for r in on_ray)
    # the CLI's flag, and an address with no cluster behind it: a clear error
    assert main(["scenarios", "--only", "named", "--duration", "1", "--ray", "local", "--workers", "2",
                 "--out", str(tmp_path / "cli")]) == 0
    results = json.loads((tmp_path / "cli" / "results.json").read_text())
    assert results["ray"] == "local" and len(results["results"]) == len(available_scenarios())
    from legato.errors import InvalidParameterError

    with pytest.raises(InvalidParameterError, match="cannot join the Ray cluster"):
        run_many(scs[:1], tmp_path / "none", progress=False, ray="127.0.0.1:1")


@needs_ray
def test_a_lost_ray_worker_is_retried_then_reported(tmp_path):
    import sys

    from ray import cloudpickle

    from legato.parallel import run_unordered

    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the workers cannot import tests/
    out = list(run_unordered(_dies_on_odd, [1, 2, 3, 4], workers=2, ray="local", retries=1,
                             on_error=lambda job, exc: {"job": job, "error": type(exc).__name__}))
    assert sorted(r["job"] for r in out) == [1, 2, 3, 4]
    assert {r["job"] for r in out if "error" in r} == {1, 3}
    assert {r["job"] for r in out if r.get("ok")} == {2, 4}


def _dies_on_odd(job):
    import os

    if job % 2:
        os._exit(3)  # the worker process dies: Ray retries the task, then gives up
    return {"job": job, "ok": True}


def test_replay_renders_what_the_run_showed(tmp_path, capsys):
    """`legato replay`: a saved run's frame at a tick is the frame the live run rendered there
    (the model rebuilt from the log's metadata, the logged state, float32 on disk); two runs
    side by side; clear errors."""
    from legato.cli import main
    from legato.errors import InvalidParameterError
    from legato.sim.plant import PlantOptions
    from legato.sim.replay import ReplayScene, load_run

    sim = Simulation("hyq", terrain={"kind": "blocks", "seed": 3}, plant=PlantOptions(payload_kg=5.0))
    vis_model, _ = sim.plant.visual_model()
    try:
        live = mujoco.Renderer(vis_model, 120, 160)
    except Exception as exc:  # no offscreen GL on this machine
        pytest.skip(f"offscreen rendering unavailable: {exc}")
    cam = mujoco.MjvCamera()
    cam.type, cam.trackbodyid, cam.distance = mujoco.mjtCamera.mjCAMERA_TRACKING, sim.plant.root_body, 2.8
    frames = {}

    def grab(s, k):
        if k in (500, 1700):  # after tick k's step: the state the log holds at tick k + 1
            live.update_scene(s.plant.pose_visual(), cam)
            frames[k + 1] = live.render().astype(float)

    log = sim.run(1.0, CommandSchedule.constant("trot", vx=0.3), walk_start=1.0, viewer=grab)
    path = log.save(tmp_path / "a.npz")
    scene = ReplayScene(load_run(path))
    assert scene.model.nbody == sim.model.nbody  # the payload box and the terrain are rebuilt
    assert scene.model.nmesh == vis_model.nmesh == 13  # HyQ's COLLADA meshes, drawn
    r = mujoco.Renderer(scene.model, 120, 160)
    for k, img in frames.items():
        assert scene.pose(log.t[k]) == k
        r.update_scene(scene.data, cam)
        diff = np.abs(r.render().astype(float) - img)
        assert diff.mean() < 0.5, (k, diff.mean())
        assert img.std() > 5.0  # not a blank frame
    # overlays: true and estimated contact forces (arrows from the feet, 1 m per weight), the
    # support polygon, swing references, the command
    k = scene.pose(log.t[1700])
    r.update_scene(scene.data, cam)
    n0 = r.scene.ngeom
    scene.overlay(r.scene, k)
    added = [r.scene.geoms[i] for i in range(n0, r.scene.ngeom)]
    arrows = [g for g in added if g.type == mujoco.mjtGeom.mjGEOM_ARROW]
    f = log.arrays["contact_forces"][k].reshape(4, 3)
    loaded = [i for i in range(4) if np.linalg.norm(f[i]) > 1.0]
    assert len(arrows) >= 2 * len(loaded) >= 4  # true and estimated, per loaded foot
    weight = scene.model.body_subtreemass[scene.plant.root_body] * 9.81
    lengths = np.array([g.size[2] for g in arrows])
    for i in loaded:  # each loaded foot's true force has its arrow, 1 m per weight
        assert np.abs(lengths - np.linalg.norm(f[i]) / weight).min() < 1e-3
    from legato.sim.replay import replay_video

    with pytest.raises(InvalidParameterError, match="unknown overlays"):
        replay_video([path], tmp_path / "x.mp4", overlays=("sparkles",))
    # the CLI: a log and a run directory side by side, then the errors
    (tmp_path / "log.npz").write_bytes(path.read_bytes())
    assert main(["replay", str(path), str(tmp_path), "--video", str(tmp_path / "ab.mp4"), "--fps", "10",
                 "--start", "0.5", "--end", "1.5"]) == 0
    assert "10 frames (1.0 s of 2 runs side by side)" in capsys.readouterr().out
    assert (tmp_path / "ab.mp4").read_bytes()[4:8] == b"ftyp"
    with pytest.raises(InvalidParameterError, match="no run log"):
        load_run(tmp_path / "missing.npz")
    assert main(["replay", str(path), str(path), "--web"]) == 2
    assert "--web shows one run" in capsys.readouterr().err


def test_visual_meshes_are_drawn_and_never_touch_the_physics(tmp_path, monkeypatch):
    """The URDF's visual meshes (COLLADA converted once into the cache, keyed by SHA-1) live in a
    second model for drawing: a run with video (and its overlays) logs what the same run without
    video logs."""
    from legato.sim import meshes
    from legato.sim.video import VideoRecorder

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    runs = {}
    for video in (False, True):
        sim = Simulation("anymal_c", seed=4)
        rec = None
        if video:
            try:
                rec = VideoRecorder(sim, tmp_path / "v.mp4", fps=10, width=160, height=120,
                                    overlays=("forces", "estimates", "support", "footholds", "swing", "command"))
            except Exception as exc:  # no offscreen GL on this machine
                pytest.skip(f"offscreen rendering unavailable: {exc}")
        runs[video] = sim.run(0.8, CommandSchedule.constant("trot", vx=0.3), walk_start=1.0, viewer=rec)
        if rec is not None:
            assert rec.close().stat().st_size > 1000 and rec.frames == 18
    a, b = runs[False], runs[True]
    for k in ("qpos", "contact_forces", "inputs"):
        assert np.array_equal(a.arrays[k], b.arrays[k]), k
    m, _ = sim.plant.visual_model()
    assert m.nmesh > 20 and sim.model.nmesh == 0  # drawn meshes; the physics has primitives only
    drawn = [g for g in range(m.ngeom) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    assert all(m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0 and m.geom_group[g] == 2 for g in drawn)
    cached = sorted((tmp_path / "cache" / "legato" / "meshes").glob("*.stl"))
    assert cached  # ANYmal's .dae files, converted
    # the cache is keyed by the file's content, and a broken file is skipped with a warning
    dae = tmp_path / "broken.dae"
    dae.write_text("<COLLADA>not a mesh</COLLADA>")
    with pytest.warns(UserWarning, match="cannot convert"):
        assert meshes.mesh_file(dae) is None
    src = meshes.resolve_mesh("package://example-robot-data/robots/hyq_description/meshes/trunk/trunk.dae",
                              sim.profile.urdf)
    assert src is not None and src.exists()
    first = meshes.mesh_file(src)
    assert first.parent == tmp_path / "cache" / "legato" / "meshes" and meshes.mesh_file(src) == first
    assert meshes.resolve_mesh("package://no_such_package/x.dae", sim.profile.urdf) is None
