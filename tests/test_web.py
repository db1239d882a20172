"""The web viewer (legato.sim.web, `legato run --web`, `legato replay --web`) and teleop.

The scene is checked against MuJoCo (every drawn geom sent, bodies at MuJoCo's poses, primitive
meshes of the right size); the page itself in headless Chromium: the robot is drawn (hiding it
changes the picture, showing it again restores it) and a button on the page changes the
controller's commanded velocity."""
from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import mujoco
import numpy as np
import pytest

from legato.errors import InvalidParameterError, UnknownNameError

viser = pytest.importorskip("viser")
sys.path.insert(0, str(Path(__file__).parent))
from chromium import Browser, chromium_path, free_port, wait_port  # noqa: E402


def test_primitive_meshes_match_mujoco_sizes():
    import trimesh

    from legato.sim.web import geom_mesh

    spec = mujoco.MjSpec()
    b = spec.worldbody
    G = mujoco.mjtGeom
    b.add_geom(type=G.mjGEOM_BOX, size=[0.1, 0.2, 0.3])
    b.add_geom(type=G.mjGEOM_SPHERE, size=[0.15, 0, 0])
    b.add_geom(type=G.mjGEOM_CAPSULE, size=[0.05, 0.2, 0])
    b.add_geom(type=G.mjGEOM_CYLINDER, size=[0.07, 0.1, 0])
    b.add_geom(type=G.mjGEOM_ELLIPSOID, size=[0.1, 0.2, 0.05])
    m = spec.compile()
    r, h = 0.05, 0.4
    exact = [8 * 0.1 * 0.2 * 0.3, 4 / 3 * np.pi * 0.15**3, np.pi * r**2 * h + 4 / 3 * np.pi * r**3,
             np.pi * 0.07**2 * 0.2, 4 / 3 * np.pi * 0.1 * 0.2 * 0.05]
    for g, vol in enumerate(exact):
        v, f = geom_mesh(m, g)
        mesh = trimesh.Trimesh(v, f)
        assert mesh.is_watertight
        assert abs(mesh.volume - vol) / vol < 0.05, (g, mesh.volume, vol)  # tessellated: a few % below
        # the bounding box is MuJoCo's geom extent
        assert np.allclose(np.abs(v).max(axis=0), {0: [0.1, 0.2, 0.3], 2: [r, r, 0.25], 3: [0.07, 0.07, 0.1]}.get(
            g, np.abs(v).max(axis=0)), atol=1e-6)


def test_heightfield_mesh_is_the_terrain():
    from legato.robots import load_robot
    from legato.sim.plant import Plant
    from legato.sim.web import geom_mesh

    model, profile = load_robot("hyq")
    plant = Plant(profile, list(model.joint_names), terrain={"kind": "rough", "amplitude": 0.05, "seed": 3})
    m, d = plant.model, plant.data
    g = next(i for i in range(m.ngeom) if m.geom_type[i] == mujoco.mjtGeom.mjGEOM_HFIELD)
    v, _ = geom_mesh(m, g)
    # MuJoCo's own ray casts hit the mesh's surface: vertex heights (in W) against mj_ray from above
    R = d.geom_xmat[g].reshape(3, 3)
    rng = np.random.default_rng(0)
    world = d.geom_xpos[g] + v @ R.T
    # not under the robot, above the floor plane (the field dips below it in places)
    away = np.flatnonzero((np.linalg.norm(world[:, :2] - d.qpos[:2], axis=1) > 1.5) & (world[:, 2] > 0.005))
    for i in rng.choice(away, 20, replace=False):
        p = world[i]
        geomid = np.zeros(1, dtype=np.int32)
        dist = mujoco.mj_ray(m, d, p + [0, 0, 1.0], np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid)
        assert geomid[0] == g
        assert abs(dist - 1.0) < 1e-3, (v[i], dist)


def _scene(robot="hyq"):
    from legato.sim.runner import Simulation
    from legato.sim.web import WebScene, _server

    sim = Simulation(robot)
    server = _server("127.0.0.1", free_port())
    model, data = sim.plant.visual_model()
    return sim, server, WebScene(server, model), model


def test_scene_sends_every_drawn_geom_and_moves_bodies_to_mujoco_poses():
    sim, server, scene, model = _scene()
    try:
        drawn = [g for g in range(model.ngeom) if model.geom_group[g] <= 2 and model.geom_rgba[g][3] > 0]
        assert scene.geoms == len(drawn)
        assert model.nmesh == 13 and sum(model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH for g in drawn) == 13
        q = sim.data.qpos.copy()
        q[7:] += np.random.default_rng(1).uniform(-0.3, 0.3, len(q) - 7)
        q[:3] = [0.4, -0.2, 0.6]
        data = sim.plant.pose_visual(q)
        scene.update(data)
        bodies = {int(model.geom_bodyid[g]) for g in drawn} - {0}
        assert set(scene.frames) == bodies
        for b, frame in scene.frames.items():
            assert np.allclose(frame.position, data.xpos[b]) and np.allclose(frame.wxyz, data.xquat[b])
    finally:
        server.stop()


def test_teleop_clamps_to_the_envelope_and_applies_only_changes():
    from legato.locomotion import envelope, make_locomotion
    from legato.sim.teleop import Teleop

    env = envelope("hyq")
    t = Teleop(env)
    t.set(vx=5.0, yaw_rate=-9.0, roll=1.0, height=0.1)
    assert t.values["vx"] == pytest.approx(env["gaits"]["trot"]["speed"])
    assert t.values["yaw_rate"] == pytest.approx(-env["gaits"]["trot"]["yaw_rate"])
    assert t.values["roll"] == pytest.approx(env["tilt"]) and t.values["height"] == pytest.approx(env["height"][0])
    t.set_gait("crawl")  # the crawl's envelope is smaller: the twist follows it
    assert t.values["vx"] == pytest.approx(env["gaits"]["crawl"]["speed"])
    ctrl = make_locomotion("hyq")
    assert t.apply(ctrl) and not t.apply(ctrl)
    assert ctrl.command.twist[0] == pytest.approx(env["gaits"]["crawl"]["speed"])
    t.nudge(vx=-0.05, vy=0.05)
    assert t.apply(ctrl)
    assert np.allclose(ctrl.command.twist[:2], [env["gaits"]["crawl"]["speed"] - 0.05, 0.05])
    for bad in (lambda: t.set(vz=1.0), lambda: t.set_gait("gallop"), lambda: t.request("jump")):
        with pytest.raises(UnknownNameError):
            bad()


def test_web_options_are_checked(tmp_path, capsys):
    from legato.cli import main
    from legato.sim.runner import Simulation
    from legato.sim.web import WebRun, _server

    with pytest.raises(InvalidParameterError, match="port"):
        _server("127.0.0.1", 70000)
    port = free_port()
    busy = _server("127.0.0.1", port)
    try:
        with pytest.raises(InvalidParameterError, match=f"cannot listen on 127.0.0.1:{port}"):
            _server("127.0.0.1", port)
    finally:
        busy.stop()
    with pytest.raises(InvalidParameterError, match="rate"):
        WebRun(Simulation("hyq"), port=free_port(), rate=100.0)
    assert main(["run", "--web", "--viewer"]) == 2
    assert "--viewer and --web cannot be combined" in capsys.readouterr().err
    assert main(["run", "--web", "--log", str(tmp_path / "x.npz")]) == 2
    assert "--web runs without a log" in capsys.readouterr().err
    assert main(["run", "--web", "--overlays", "forces,sparkles"]) == 2
    assert "unknown overlays ['sparkles']" in capsys.readouterr().err
    assert main(["replay", str(tmp_path / "none.npz"), "--web"]) == 2
    assert "no run log at" in capsys.readouterr().err


def _click_label(text: str) -> str:
    return (f"(() => {{ const l = [...document.querySelectorAll('label')].find(l => l.textContent.trim() == {text!r});"
            " document.getElementById(l.htmlFor).click(); return true; })()")


def _click_button(text: str) -> str:
    return (f"(() => {{ [...document.querySelectorAll('button')].find(b => b.textContent.trim() == {text!r}).click();"
            " return true; })()")


def _changed(a, b) -> float:
    """The fraction of the 3D view's pixels that differ between two screenshots."""
    return float((np.abs(_view(a) - _view(b)).max(axis=2) > 30).mean())


def _settled(browser, timeout: float = 40.0, unlike=None):
    """A screenshot once the page stops changing (software WebGL draws a few frames a second):
    three screenshots, a second apart, alike. With `unlike` (the picture before a click), the
    click's effect must show first: on a busy machine the round trip through the server can take
    longer than the two still seconds, and the page before the update is also still."""
    end = time.time() + timeout
    last, png = browser.screenshot()
    while unlike is not None and _changed(last, unlike) < 0.005:
        if time.time() > end:
            raise TimeoutError("the page did not change after the click")
        time.sleep(0.5)
        last, png = browser.screenshot()
    still = 0
    while time.time() < end:
        time.sleep(1.0)
        img, png = browser.screenshot()
        still = still + 1 if _changed(img, last) < 0.001 else 0
        if still == 2:
            return img, png
        last = img
    raise TimeoutError("the page kept changing")


def _wait_log(path, pattern: str, timeout: float = 30.0) -> None:
    end = time.time() + timeout
    while time.time() < end:
        if re.search(pattern, path.read_text()):
            return
        time.sleep(0.2)
    raise TimeoutError(f"the server did not print {pattern!r}: {path.read_text()[-2000:]}")


def _view(img):
    """The 3D view: the screenshot left of the control panel, below the notifications."""
    return img[160:, :900].astype(float)


@pytest.mark.skipif(chromium_path() is None, reason="needs chromium (the README's test command installs it)")
def test_live_web_viewer_in_headless_chromium(tmp_path):
    """`legato run --web` on a headless machine: the page shows the robot, its buttons drive it."""
    port = free_port()
    out = open(tmp_path / "server.log", "w")
    proc = subprocess.Popen([sys.executable, "-m", "legato.cli", "run", "--web", "--port", str(port), "--walk-start",
                             "1.0", "--duration", "300"], stdout=out, stderr=subprocess.STDOUT,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    browser = None
    try:
        wait_port(port, 120, proc)
        browser = Browser(f"http://127.0.0.1:{port}/")
        browser.wait_for("document.body && document.body.innerText.includes('mode walking')", 90)
        browser.wait_for("document.querySelector('canvas') !== null", 30)
        browser.js(_click_label("pause"))
        _wait_log(tmp_path / "server.log", r"web: paused at")  # no frame is sent after this
        # Hide the robot and show it again: hiding changes the picture, showing restores it. Up
        # to three cycles, each from the picture the last one left: in some runs of the whole
        # file the paused page changes once by itself (the robot drawn lighter, the floor's grid
        # shifted: 5 % of the view; before this loop, 3 of 3 runs of the file failed on it, 0 of
        # 7 of this test alone) and the cycle across that change does not match.
        shown, png = _settled(browser)  # the paused robot
        cycles = []
        for _ in range(3):
            browser.js(_click_label("robot"))
            hidden, png_hidden = _settled(browser, unlike=shown)
            browser.js(_click_label("robot"))
            again, png_again = _settled(browser, unlike=hidden)
            assert _view(shown).std() > 10  # not a blank canvas
            changed, restored = _changed(shown, hidden), _changed(shown, again)
            cycles.append((round(changed, 4), round(restored, 4)))
            assert changed > 0.01, cycles  # the robot covers a good part of the view
            if restored < 0.2 * changed:  # and it is the robot that was hidden
                break
            shown, png = again, png_again
        (tmp_path / "shown.png").write_bytes(png)
        (tmp_path / "hidden.png").write_bytes(png_hidden)
        (tmp_path / "again.png").write_bytes(png_again)
        (tmp_path / "cycles.txt").write_text(repr(cycles))
        assert restored < 0.2 * changed, cycles
        browser.js(_click_label("pause"))
        for _ in range(3):  # vx +0.05 each
            browser.js(_click_button("▲ forward"))
            time.sleep(0.5)
        pattern = re.compile(r"command vx \+0\.15 vy \+0\.00")
        end = time.time() + 30
        while time.time() < end and not pattern.search((tmp_path / "server.log").read_text()):
            time.sleep(0.5)
        log = (tmp_path / "server.log").read_text()
        assert pattern.search(log), log[-2000:]
        # the page shows what the controller holds
        browser.wait_for("document.body.innerText.includes('command vx +0.15')", 30)
        # keyboard teleop: arrow up steps vx again
        for kind in ("keyDown", "keyUp"):
            browser.call("Input.dispatchKeyEvent", type=kind, key="ArrowUp", code="ArrowUp", windowsVirtualKeyCode=38)
        browser.wait_for("document.body.innerText.includes('command vx +0.20')", 30)
        assert "command vx +0.20 vy +0.00" in (tmp_path / "server.log").read_text()
        # the live plots are drawn
        assert browser.js("document.querySelectorAll('.uplot').length") == 4
    finally:
        if browser is not None:
            browser.close()
        proc.terminate()
        try:
            proc.wait(30)
        except subprocess.TimeoutExpired:
            proc.kill()
        out.close()
    if os.environ.get("LEGATO_WEB_SCREENSHOT"):  # the docs' picture
        Path(os.environ["LEGATO_WEB_SCREENSHOT"]).write_bytes(png)


def test_web_replay_shows_the_logged_states(tmp_path):
    from legato.sim.commands import CommandPoint, CommandSchedule
    from legato.sim.replay import ReplayScene, load_run
    from legato.sim.runner import Simulation
    from legato.sim.web import WebReplay

    trot = CommandSchedule([CommandPoint(t=0.0, walk=True, gait="trot", vx=0.2)])
    path = Simulation("hyq").run(0.6, trot, walk_start=0.5).save(tmp_path / "run.npz")
    view = WebReplay(path, port=free_port(), start=0.3)
    try:
        ref = ReplayScene(load_run(path))
        for t in (0.3, 0.77, 1.05):
            k = view.show(t)
            assert k == ref.pose(t)
            for b, frame in view.scene.frames.items():
                assert np.allclose(frame.position, ref.data.xpos[b]) and np.allclose(frame.wxyz, ref.data.xquat[b])
            # the view follows the logged base
            assert np.allclose(view.scene.root.position, [-ref.qpos[k, 0], -ref.qpos[k, 1], 0.0])
        drawn = {o for o, _ in view.scene._overlays}
        assert {"forces", "estimates", "support", "command"} <= drawn
        view.speed.value = 4.0
        view.t = 0.0
        view.run(loop=False)  # plays to the end and stops (the server with it)
        assert view.t > view.replay.duration
    finally:
        view.server.stop()
    with pytest.raises(InvalidParameterError, match="start must be within the run"):
        WebReplay(path, port=free_port(), start=5.0)


def test_swing_trails_follow_the_reference_live_and_replayed(tmp_path):
    """The swing overlay: per swing foot, the path its reference took since lift-off, the same
    from the live controller (LiveOverlays) and from the saved log (swing_trails)."""
    from legato.sim.commands import CommandSchedule
    from legato.sim.overlays import TRAIL_EVERY, LiveOverlays
    from legato.sim.replay import ReplayScene, load_run
    from legato.sim.runner import Simulation

    sim = Simulation("hyq", start="drop")
    live = LiveOverlays(sim)
    seen = {}

    def hook(s, k):
        if k % TRAIL_EVERY == 0:
            live.sample(k)
        if k > 3100 and k % 50 == 0:
            seen[k] = [np.array(t) for t in live.trails if len(t) >= 2]

    log = sim.run(1.0, CommandSchedule.constant("trot", vx=0.3), walk_start=3.0, viewer=hook)
    scene = ReplayScene(load_run(log.save(tmp_path / "run.npz")))
    c, col = log.arrays["controller"], {n: i for i, n in enumerate(log.columns["controller"])}
    checked = 0
    for k, trails in seen.items():
        # a trail needs two points: a swing at least TRAIL_EVERY ticks old
        swinging = [i for i in range(4) if (c[k - TRAIL_EVERY:k + 1, col[f"leg_phase_{i}"]] > 0.5).all()]
        if not swinging:
            continue
        checked += 1
        assert len(trails) == len(swinging), (k, swinging)
        replayed = [sh for sh in scene.shapes(k) if sh.overlay == "swing"]
        for i, trail in zip(swinging, trails, strict=True):
            offset = np.array([c[k, col[f"foot_reference_{i}_{a}"]] for a in "xyz"])
            # the hook runs after tick k's step: the base has moved on (the log's next row)
            assert np.linalg.norm(trail[-1] - (log.arrays["qpos"][k + 1, :3] + offset)) < 1e-5
            ref = log.arrays["qpos"][k, :3] + offset
            assert np.ptp(trail[:, 2]) > 0.01  # and climbs: it is the swing, not a point
            assert min(np.linalg.norm(sh.p1 - ref) for sh in replayed) < 1e-5  # the replay ends at tick k's
    assert checked >= 5
