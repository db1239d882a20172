"""A live web viewer with teleop (`legato run --web`), and replays in the browser
(`legato replay RUN --web`), served by viser (``pip install legato[web]``).

The scene is the plant's visual model (legato.sim.plant.Plant.visual_model: the URDF's meshes,
the terrain, the payload), sent once per browser as meshes; each frame (30 per second of the
view) moves the bodies to MuJoCo's poses and redraws the overlays (legato.sim.overlays). The
simulation runs in this process on the main thread, paced at real time times a factor the page
can change; the page's controls only edit a Teleop (legato.sim.teleop), which the loop applies
between ticks, so a browser can never stall or race the controller.

The server listens on 127.0.0.1 unless told otherwise (`--host 0.0.0.0` to serve a network:
there is no authentication, anyone who reaches the port can drive the robot).
"""
from __future__ import annotations

import sys
import threading
import time

import mujoco
import numpy as np

from legato.errors import InvalidParameterError
from legato.sim.overlays import OVERLAYS, STYLE, LiveOverlays, check_overlays
from legato.sim.teleop import Teleop

__all__ = ["WebScene", "WebRun", "WebReplay", "geom_mesh", "available"]

#: Frames sent to the browser per second of wall time.
FPS = 30
#: The plots' window [s] and samples per second.
PLOT_WINDOW_S, PLOT_RATE = 10.0, 50


def available() -> bool:
    try:
        import viser  # noqa: F401
    except ImportError:
        return False
    return True


def _viser():
    try:
        import viser
    except ImportError:
        raise InvalidParameterError("the web viewer needs viser: pip install 'legato[web]'") from None
    return viser


def geom_mesh(model, g: int):
    """(vertices (n, 3), faces (m, 3)) of geom g in its own frame, or None for a plane (drawn as
    a grid) or an unsupported type."""
    import trimesh

    t, size = int(model.geom_type[g]), model.geom_size[g]
    G = mujoco.mjtGeom
    if t == G.mjGEOM_MESH:
        m = int(model.geom_dataid[g])
        v0, nv = model.mesh_vertadr[m], model.mesh_vertnum[m]
        f0, nf = model.mesh_faceadr[m], model.mesh_facenum[m]
        return model.mesh_vert[v0:v0 + nv].copy(), model.mesh_face[f0:f0 + nf].copy()
    if t == G.mjGEOM_HFIELD:
        h = int(model.geom_dataid[g])
        nrow, ncol = int(model.hfield_nrow[h]), int(model.hfield_ncol[h])
        sx, sy, sz, _ = model.hfield_size[h]
        z = model.hfield_data[model.hfield_adr[h]:model.hfield_adr[h] + nrow * ncol].reshape(nrow, ncol) * sz
        x, y = np.meshgrid(np.linspace(-sx, sx, ncol), np.linspace(-sy, sy, nrow))
        verts = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
        i = np.arange(nrow * ncol).reshape(nrow, ncol)
        a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, :-1].ravel(), i[1:, 1:].ravel()
        faces = np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)])
        return verts, faces
    if t == G.mjGEOM_BOX:
        mesh = trimesh.creation.box(extents=2 * size)
    elif t == G.mjGEOM_SPHERE:
        mesh = trimesh.creation.icosphere(subdivisions=2, radius=size[0])
    elif t == G.mjGEOM_ELLIPSOID:
        mesh = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        mesh.vertices *= size
    elif t == G.mjGEOM_CAPSULE:
        mesh = trimesh.creation.capsule(height=2 * size[1], radius=size[0], count=[16, 16])
    elif t == G.mjGEOM_CYLINDER:
        mesh = trimesh.creation.cylinder(radius=size[0], height=2 * size[1], sections=16)
    else:
        return None
    return np.asarray(mesh.vertices), np.asarray(mesh.faces)


def _rgb(rgba) -> tuple:
    return tuple(int(round(255 * float(c))) for c in rgba[:3])


class WebScene:
    """A MuJoCo model's drawn geoms (groups 0-2, the ones MuJoCo's renderer shows) in a viser
    scene: the world's once, each body's under a frame that `update` moves to MuJoCo's pose.
    "/scene/robot" holds every moving body (hide it to see only the overlays). Following the robot
    moves the whole scene ("/scene") under it, not the browsers' cameras: whoever orbits or zooms
    keeps the view they chose, and the floor's grid shows the motion."""

    def __init__(self, server, model):
        self.server, self.model = server, model
        scene = server.scene
        self.root = scene.add_frame("/scene", show_axes=False)
        self.robot = scene.add_frame("/scene/robot", show_axes=False)
        self.frames: dict[int, object] = {}
        self.geoms = 0
        for g in range(model.ngeom):
            rgba = model.mat_rgba[model.geom_matid[g]] if model.geom_matid[g] >= 0 else model.geom_rgba[g]
            if model.geom_group[g] > 2 or rgba[3] <= 0.0:
                continue
            b = int(model.geom_bodyid[g])
            if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE:
                sx, sy = model.geom_size[g][:2]
                w = 2 * sx if sx > 0 else 60.0
                h = 2 * sy if sy > 0 else 60.0
                scene.add_grid(f"/scene/world/plane{g}", width=w, height=h, cell_size=0.5, section_size=1.0,
                               plane_color=(225, 228, 232), plane_opacity=1.0, cell_color=(170, 175, 185),
                               section_color=(120, 125, 135), shadow_opacity=0.3,
                               position=tuple(model.geom_pos[g]), wxyz=tuple(model.geom_quat[g]))
                self.geoms += 1
                continue
            mesh = geom_mesh(model, g)
            if mesh is None:
                continue
            if b == 0:
                parent = "/scene/world"
            else:
                if b not in self.frames:
                    self.frames[b] = scene.add_frame(f"/scene/robot/body{b}", show_axes=False)
                parent = f"/scene/robot/body{b}"
            scene.add_mesh_simple(f"{parent}/geom{g}", mesh[0].astype(np.float32), mesh[1].astype(np.uint32),
                                  color=_rgb(rgba), opacity=float(rgba[3]) if rgba[3] < 1 else None,
                                  flat_shading=model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH,
                                  position=tuple(model.geom_pos[g]), wxyz=tuple(model.geom_quat[g]))
            self.geoms += 1
        # A sky: MuJoCo's scene's gradient (legato.sim.urdf_to_mjspec), as the page's background.
        f = np.linspace(0.0, 1.0, 256)[:, None, None]
        sky = (1 - f) * np.array([0.42, 0.62, 0.85]) + f * np.array([0.93, 0.95, 0.98])
        scene.set_background_image((255 * np.broadcast_to(sky, (256, 4, 3))).astype(np.uint8), format="png")
        scene.add_light_directional("/light", color=(255, 255, 255), intensity=2.0, cast_shadow=True,
                                    wxyz=(0.88, 0.28, -0.36, 0.0))
        self._overlays: dict[tuple, object] = {}

    def update(self, data) -> None:
        """Moves every body to its pose in `data` (after mj_kinematics)."""
        with self.server.atomic():
            for b, frame in self.frames.items():
                frame.position = data.xpos[b]
                frame.wxyz = data.xquat[b]

    def draw_overlays(self, shapes) -> None:
        """Replaces the overlays with `shapes` (legato.sim.overlays.Shape)."""
        scene = self.server.scene
        groups: dict[tuple, list] = {}
        for s in shapes:
            groups.setdefault((s.overlay, s.kind), []).append(s)
        with self.server.atomic():
            for key, handle in self._overlays.items():
                if key not in groups:
                    handle.visible = False
            for (overlay, kind), items in groups.items():
                rgb = _rgb(STYLE[overlay][0])
                name = f"/scene/overlays/{overlay}_{kind}"
                if kind == "dot":
                    pts = np.array([s.p0 for s in items], dtype=np.float32)
                    self._overlays[(overlay, kind)] = scene.add_point_cloud(name, pts, rgb, point_size=2 * STYLE[overlay][1],
                                                                            point_shape="circle")
                    continue
                seg = np.array([[s.p0, s.p1] for s in items], dtype=np.float32)
                if kind == "arrow":
                    width = STYLE[overlay][1]
                    self._overlays[(overlay, kind)] = scene.add_arrows(name, seg, rgb, shaft_radius=width / 2,
                                                                       head_radius=1.6 * width, head_length=3 * width)
                else:
                    self._overlays[(overlay, kind)] = scene.add_line_segments(name, seg, rgb, thickness=STYLE[overlay][1])

    def follow(self, base) -> None:
        """Keeps the point `base` (the robot's base; None: no following) above the origin of the view."""
        self.root.position = (0.0, 0.0, 0.0) if base is None else (-float(base[0]), -float(base[1]), 0.0)


class _Pacer:
    """Sleeps so that simulated time runs at `rate` times wall time; re-anchors on a rate change
    or after a pause."""

    def __init__(self, rate: float):
        self.rate = rate
        self._anchor = None

    def reset(self):
        self._anchor = None

    def wait(self, sim_t: float) -> None:
        now = time.perf_counter()
        if self._anchor is None or self._anchor[2] != self.rate:
            self._anchor = (now, sim_t, self.rate)
            return
        wall0, t0, rate = self._anchor
        lag = (sim_t - t0) / rate - (now - wall0)
        if lag > 0:
            time.sleep(lag)
        elif lag < -0.25:  # the simulation cannot keep up: do not try to catch up later
            self._anchor = (now, sim_t, rate)


def _initial_camera(server, profile) -> None:
    """Behind the robot's left, looking at its nominal base (the view follows the robot)."""
    h = float(profile.locomotion.get("nominal_height", 0.5))
    server.initial_camera.look_at = (0.0, 0.0, 0.6 * h)
    server.initial_camera.position = (-2.6 * h, -3.4 * h, 1.9 * h)


def _check_host_port(host: str, port: int) -> None:
    if not isinstance(port, int) or not 0 < port < 65536:
        raise InvalidParameterError(f"port must be an integer in 1..65535, got {port!r}")
    if not isinstance(host, str) or not host:
        raise InvalidParameterError(f"host must be an address such as 127.0.0.1, got {host!r}")


def _server(host: str, port: int):
    import socket

    _check_host_port(host, port)
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:  # viser would move to another port
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind((host, port))
        except OSError as exc:
            raise InvalidParameterError(f"cannot listen on {host}:{port}: {exc.strerror or exc}") from None
    viser = _viser()
    return viser.ViserServer(host=host, port=port, verbose=False)


class WebRun:
    """A live simulation in the browser: `run()` steps `sim` at real time (times the page's
    rate) while the page shows it and drives it.

    Controls: vx, vy, yaw rate, roll, pitch, height, step height (clamped to the envelope),
    the gait, stand up / stand down / damping / passive, stop, pause, the rate; teleop buttons
    (forward, back, left, right, turn) step the twist. Plots: commanded and true (MuJoCo)
    velocities, the controller's estimate, the yaw rate, the base's height and tilt."""

    def __init__(self, sim, host: str = "127.0.0.1", port: int = 8080, rate: float = 1.0,
                 overlays=OVERLAYS, out=None, initial=None):
        from legato.locomotion import envelope

        if not (isinstance(rate, (int, float)) and 0.05 <= rate <= 10.0):
            raise InvalidParameterError(f"rate must be within 0.05..10 (times real time), got {rate!r}")
        overlays = check_overlays(overlays)
        self.sim = sim
        self.out = out or sys.stdout
        self.server = _server(host, port)
        self.url = f"http://{host}:{self.server.get_port()}"
        vmodel, _ = sim.plant.visual_model()
        self.scene = WebScene(self.server, vmodel)
        env = envelope(sim.profile)
        initial = dict(initial or {})
        self.teleop = Teleop(env, gait=initial.pop("gait", None) or next(iter(env["gaits"])))
        self.teleop.set(**{k: v for k, v in initial.items() if v is not None})
        self.teleop.on_applied = self._announce
        self.pacer = _Pacer(float(rate))
        self.paused = threading.Event()
        self.quit = threading.Event()
        self.overlays = set(overlays)
        self.live = LiveOverlays(sim)
        self._frame_every = max(1, int(round(1.0 / (FPS * sim.dt))))
        self._plot_every = max(1, int(round(1.0 / (PLOT_RATE * sim.dt))))
        m = int(PLOT_WINDOW_S * PLOT_RATE)
        self._hist = np.full((11, m), np.nan)  # t, vx cmd/true/est, vy cmd/true, wz cmd/true, height, roll, pitch
        self._hist_n = 0
        self._frames = 0
        self._walk_tick = -1
        self._gui(env)
        _initial_camera(self.server, sim.plant.profile)

    # ------------------------------------------------------------------ GUI
    def _gui(self, env) -> None:
        gui, tp = self.server.gui, self.teleop
        self.status = gui.add_markdown("starting")
        with gui.add_folder("Teleop"):
            buttons = {"◀ left": "left", "▲ forward": "forward", "▼ back": "back", "right ▶": "right",
                       "⟲ left": "turn left", "■ stop": None, "⟳ right": "turn right"}
            pad = gui.add_button_group("twist", list(buttons)[:4])
            turn = gui.add_button_group("turn", list(buttons)[4:])

            def step(event):
                name = buttons[event.target.value]
                if name is None:
                    tp.stop()
                else:
                    tp.nudge(**Teleop.STEPS[name])
                self._sync_sliders()

            pad.on_click(step)
            turn.on_click(step)

        self._hotkeys(gui)
        self.sliders = {}
        with gui.add_folder("Command"):
            gaits = list(env["gaits"])
            gait = self.gait_box = gui.add_dropdown("gait", gaits, initial_value=tp.gait)

            @gait.on_update
            def _(_):
                if gait.value != tp.gait:
                    tp.set_gait(gait.value)
                    self._sync_sliders()

            labels = {"vx": "vx [m/s]", "vy": "vy [m/s]", "yaw_rate": "yaw rate [rad/s]", "roll": "roll [rad]",
                      "pitch": "pitch [rad]", "height": "height [m]", "step_height": "step height [m]"}
            for name, label in labels.items():
                lo, hi = tp.limits(name)
                value = tp.values[name]
                if name == "height" and value <= 0:
                    value = env["nominal_height"]
                if name == "step_height" and value <= 0:
                    value = env["step_height"][0]
                if name in ("vx", "vy", "yaw_rate"):  # any gait's range; the teleop clamps to the gait's
                    key = "yaw_rate" if name == "yaw_rate" else "speed"
                    hi = max(g[key] for g in env["gaits"].values())
                    lo = -hi
                lo, hi = np.ceil(lo * 100) / 100, np.floor(hi * 100) / 100  # readable ends, inside the envelope
                s = gui.add_slider(label, min=float(lo), max=float(hi), step=0.01 if name != "yaw_rate" else 0.02,
                                   initial_value=float(np.clip(value, lo, hi)))
                s.on_update(self._slider_changed(name, s))
                self.sliders[name] = s
        with gui.add_folder("Mode"):
            actions = gui.add_button_group("mode", ["stand up", "stand down", "damp", "passive"])

            @actions.on_click
            def _(event):
                tp.request(event.target.value.replace(" ", "_"))

            self.pause = gui.add_checkbox("pause", initial_value=False)
            self.pause.on_update(lambda _: self.paused.set() if self.pause.value else self.paused.clear())
            self.rate = gui.add_slider("rate [x real time]", min=0.1, max=4.0, step=0.1, initial_value=self.pacer.rate)
            self.rate.on_update(lambda _: setattr(self.pacer, "rate", float(self.rate.value)))
        with gui.add_folder("View"):
            self.show_robot = gui.add_checkbox("robot", initial_value=True)
            self.show_robot.on_update(lambda _: setattr(self.scene.robot, "visible", self.show_robot.value))
            self.follow = gui.add_checkbox("follow the robot", initial_value=True)
            for name in OVERLAYS:
                box = gui.add_checkbox(name, initial_value=name in self.overlays)
                box.on_update(self._overlay_toggled(name, box))
        with gui.add_folder("Plots"):
            self.plots = self._add_plots(gui)

    #: Keyboard teleop (the page's command palette hotkeys; MuJoCo's viewer's keys): arrows step
    #: vx and vy, Q / E the yaw rate, space stops, T / C trot / crawl, U stands up, D damps.
    HOTKEYS = {"arrowup": ("forward", Teleop.STEPS["forward"]), "arrowdown": ("back", Teleop.STEPS["back"]),
               "arrowleft": ("left", Teleop.STEPS["left"]), "arrowright": ("right", Teleop.STEPS["right"]),
               "Q": ("turn left", Teleop.STEPS["turn left"]), "E": ("turn right", Teleop.STEPS["turn right"]),
               "space": ("stop", None), "T": ("trot", "gait"), "C": ("crawl", "gait"),
               "U": ("stand up", "stand_up"), "D": ("damp", "damp")}

    def _hotkeys(self, gui) -> None:
        tp = self.teleop
        for key, (label, what) in self.HOTKEYS.items():
            if what == "gait" and label not in tp.envelope["gaits"]:
                continue
            cmd = gui.add_command(label, description=f"key {key}", hotkey=key)

            def run(_, what=what, label=label):
                if isinstance(what, dict):
                    tp.nudge(**what)
                elif what is None:
                    tp.stop()
                elif what == "gait":
                    tp.set_gait(label)
                    self.gait_box.value = label
                else:
                    tp.request(what)
                self._sync_sliders()

            cmd.on_trigger(run)

    def _add_plots(self, gui):
        import viser.uplot as up

        empty = tuple(np.zeros(1) for _ in range(4))

        def plot(title, names, colors):
            series = (up.Series(label="t [s]"),) + tuple(
                up.Series(label=n, stroke=c, width=1.5) for n, c in zip(names, colors, strict=True))
            return gui.add_uplot(data=empty[:1 + len(names)], series=series, title=title, aspect=2.0,
                                 scales={"x": up.Scale(time=False, auto=True)})

        return {
            "vx": plot("forward velocity [m/s]", ["command", "true", "estimate"], ["#d62728", "#2ca02c", "#ff7f0e"]),
            "vy": plot("lateral velocity [m/s]", ["command", "true"], ["#d62728", "#2ca02c"]),
            "wz": plot("yaw rate [rad/s]", ["command", "true"], ["#d62728", "#2ca02c"]),
            "tilt": plot("height [m], roll and pitch [rad]", ["height", "roll", "pitch"], ["#1f77b4", "#9467bd", "#8c564b"]),
        }

    def _slider_changed(self, name, slider):
        def cb(_):
            if getattr(self, "_syncing", False):
                return
            self.teleop.set(**{name: float(slider.value)})
        return cb

    def _overlay_toggled(self, name, box):
        def cb(_):
            (self.overlays.add if box.value else self.overlays.discard)(name)
        return cb

    def _sync_sliders(self) -> None:
        """The sliders show the teleop's values (after a button or a gait change clamped them)."""
        self._syncing = True
        try:
            for name in ("vx", "vy", "yaw_rate"):
                self.sliders[name].value = float(self.teleop.values[name])
        finally:
            self._syncing = False

    def _announce(self, values, gait) -> None:
        """Printed when the loop hands the controller a new command: what the controller now holds."""
        c = self.sim.ctrl.command
        print(f"web: t {self.sim.data.time:7.3f} s  command vx {c.twist[0]:+.2f} vy {c.twist[1]:+.2f} m/s  "
              f"yaw rate {c.twist[2]:+.2f} rad/s  gait {gait}", file=self.out, flush=True)

    # ------------------------------------------------------------------ the loop
    def tick(self, sim, k: int) -> None:
        """Simulation.run's viewer hook, after tick k's step."""
        self.live.track(k, self.overlays)
        if k == self._walk_tick:  # the schedule's walk start set its own command: the page's again
            self.teleop.touch()
        self.teleop.apply(sim.ctrl)
        if k % self._plot_every == 0:
            self._sample(sim)
        if k % self._frame_every == 0:
            self._frame(sim, k)
        if self.paused.is_set():
            print(f"web: paused at t {sim.data.time:.3f} s", file=self.out, flush=True)
            while self.paused.is_set() and not self.quit.is_set():
                time.sleep(0.05)
                self.teleop.apply(sim.ctrl)
                self.pacer.reset()
            print("web: resumed", file=self.out, flush=True)
        if self.quit.is_set():
            raise KeyboardInterrupt
        self.pacer.wait(k * sim.dt)

    def _sample(self, sim) -> None:
        from legato.eval.metrics import base_velocity_horizontal, quat_wxyz_to_rpy

        q, v = sim.data.qpos, sim.data.qvel
        vx, vy, wz = (float(a[0]) for a in base_velocity_horizontal(q[None, :7], v[None, :6]))
        rpy = quat_wxyz_to_rpy(q[3:7])
        yaw = rpy[2]
        ve = sim.ctrl.estimated_velocity  # W
        vxe = float(np.cos(yaw) * ve[0] + np.sin(yaw) * ve[1])
        tw = sim.ctrl.command.twist
        self._hist = np.roll(self._hist, -1, axis=1)
        self._hist[:, -1] = [sim.data.time, tw[0], vx, vxe, tw[1], vy, tw[2], wz, q[2], rpy[0], rpy[1]]
        self._hist_n += 1

    def _frame(self, sim, k: int) -> None:
        self._frames += 1
        data = sim.plant.pose_visual()
        self.scene.update(data)
        self.scene.follow(sim.data.qpos[:3] if self.follow.value else None)
        self.scene.draw_overlays(self.live.shapes(k, self.overlays) if self.overlays else [])
        if self._frames % 6 == 0:
            self._update_status(sim)
        if self._frames % 6 == 3 and self._hist_n > 1:
            self._update_plots()

    def _update_status(self, sim) -> None:
        c = sim.ctrl
        tw = c.command.twist
        self.status.content = (f"**{sim.robot}** · stack {sim.stack} · t {sim.data.time:.1f} s · "
                               f"mode **{c.mode.name.lower()}** · gait {self.teleop.gait}  \n"
                               f"command vx {tw[0]:+.2f}, vy {tw[1]:+.2f} m/s, yaw rate {tw[2]:+.2f} rad/s")

    def _update_plots(self) -> None:
        h = self._hist[:, -min(self._hist_n, self._hist.shape[1]):]
        t = h[0]
        self.plots["vx"].data = (t, h[1], h[2], h[3])
        self.plots["vy"].data = (t, h[4], h[5])
        self.plots["wz"].data = (t, h[6], h[7])
        self.plots["tilt"].data = (t, h[8], h[9], h[10])

    def run(self, duration: float, schedule=None, walk_start: float = 3.0):
        """Simulates (Simulation.run without a log) until `duration` or Ctrl-C; returns the
        seconds simulated."""
        from legato.sim.commands import CommandPoint, CommandSchedule

        self._walk_tick = int(round(walk_start / self.sim.dt))
        schedule = schedule or CommandSchedule([CommandPoint(t=0.0, walk=True, gait=self.teleop.gait)])
        try:
            self.sim.run(duration, schedule, walk_start=walk_start, log=False, viewer=self.tick, loop="python")
        except KeyboardInterrupt:
            pass
        finally:
            self.server.stop()
        return float(self.sim.data.time)

    def close(self) -> None:
        self.quit.set()


class WebReplay:
    """A saved run in the browser: play, pause, a time slider, the playback speed, the overlays
    (legato.sim.replay.ReplayScene poses the visual model at each logged tick)."""

    def __init__(self, path, host: str = "127.0.0.1", port: int = 8080, speed: float = 1.0, start: float = 0.0,
                 overlays=OVERLAYS):
        from legato.sim.replay import ReplayScene, load_run

        overlays = check_overlays(overlays)
        self.replay = ReplayScene(load_run(path))
        if not 0.0 <= start < self.replay.duration:
            raise InvalidParameterError(f"start must be within the run (0..{self.replay.duration:.2f} s), got {start}")
        self.server = _server(host, port)
        self.url = f"http://{host}:{self.server.get_port()}"
        self.scene = WebScene(self.server, self.replay.model)
        self.quit = threading.Event()
        self.t = float(start)
        gui, log = self.server.gui, self.replay.log
        s = log.summary
        gui.add_markdown(f"**{log.robot}** · stack {log.stack} · {self.replay.duration:.1f} s · "
                         + (f"fell at {s['fall_time_s']:.2f} s" if s.get("fell") else "no fall"))
        self.playing = gui.add_checkbox("play", initial_value=True)
        self.time = gui.add_slider("time [s]", min=0.0, max=float(np.floor(self.replay.duration * 100) / 100),
                                   step=0.01, initial_value=self.t)
        self.speed = gui.add_slider("speed [x real time]", min=0.1, max=4.0, step=0.1, initial_value=float(speed))

        @self.time.on_update
        def _(event):
            if event.client is not None:  # moved on the page, not by the player
                self.t = float(self.time.value)

        self.boxes = {name: gui.add_checkbox(name, initial_value=name in overlays) for name in OVERLAYS}
        self.follow = gui.add_checkbox("follow the robot", initial_value=True)
        _initial_camera(self.server, self.replay.plant.profile)

    def show(self, t: float) -> int:
        """Draws the run at time t; returns the tick shown."""
        k = self.replay.pose(t)
        self.scene.update(self.replay.data)
        self.scene.follow(self.replay.qpos[k, :3] if self.follow.value else None)
        which = [n for n, b in self.boxes.items() if b.value]
        self.scene.draw_overlays(self.replay.shapes(k, which) if which else [])
        return k

    def run(self, loop: bool = True) -> None:
        """Plays until Ctrl-C (from the start again at the end when `loop`)."""
        frame = 1.0 / FPS
        last = time.perf_counter()
        try:
            while not self.quit.is_set():
                wall = time.perf_counter()
                self.show(self.t)
                if self.playing.value:  # by the wall time that passed: real time even when a frame is slow
                    self.t += (wall - last) * float(self.speed.value)
                    if self.t > self.replay.duration:
                        if not loop:
                            break
                        self.t = 0.0
                    self.time.value = round(self.t, 2)
                last = wall
                time.sleep(max(0.0, frame - (time.perf_counter() - wall)))
        except KeyboardInterrupt:
            pass
        finally:
            self.server.stop()
