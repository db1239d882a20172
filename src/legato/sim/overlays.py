"""What the overlays draw, as plain shapes: one computation for replays (MuJoCo's renderer) and
the web viewer (viser), from one tick's state and controller log row.

Overlays: true contact forces (green arrows), Eq. 18's estimates (orange arrows), the support
polygon of the feet in detected contact (white), the swing feet's references (blue dots), the path
each swing foot's reference took since lift-off (light blue: the swing trajectory of Eq. 26-28 as
the controller tracked it, re-planned footholds included), and the commanded planar velocity from
the trunk (red arrow, 2 s of it). Forces: 1 m per the robot's weight.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["OVERLAYS", "Shape", "overlay_shapes", "LiveOverlays", "draw_mjv", "swing_trails", "parse_overlays",
           "check_overlays"]

OVERLAYS = ("forces", "estimates", "support", "footholds", "swing", "command")

#: Colours (RGBA 0-1) and widths [m] of each overlay.
STYLE = {
    "forces": ((0.1, 0.75, 0.2, 0.9), 0.012),
    "estimates": ((1.0, 0.55, 0.1, 0.7), 0.02),
    "support": ((1.0, 1.0, 1.0, 0.8), 0.006),
    "footholds": ((0.2, 0.4, 1.0, 0.9), 0.015),
    "swing": ((0.35, 0.7, 1.0, 0.9), 0.005),
    "command": ((0.9, 0.15, 0.15, 0.9), 0.02),
}


def check_overlays(names) -> tuple:
    """`names` as a tuple, each one of OVERLAYS (InvalidParameterError naming the others)."""
    from legato.errors import InvalidParameterError

    unknown = sorted(set(names) - set(OVERLAYS))
    if unknown:
        raise InvalidParameterError(f"unknown overlays {unknown}; known: {list(OVERLAYS)}, all or none")
    return tuple(names)


def parse_overlays(text: str) -> tuple:
    """The command line's overlay list: comma-separated names, "all" or "none"."""
    text = (text or "").strip()
    if text in ("", "none"):
        return ()
    if text == "all":
        return OVERLAYS
    return check_overlays([o.strip() for o in text.split(",") if o.strip()])


@dataclass(frozen=True)
class Shape:
    """An arrow or a segment from p0 to p1, or a dot at p0 (p1 is p0): in W [m]."""

    overlay: str  # one of OVERLAYS
    kind: str  # "arrow", "segment" or "dot"
    p0: np.ndarray
    p1: np.ndarray

    @property
    def rgba(self):
        return STYLE[self.overlay][0]

    @property
    def width(self) -> float:
        return STYLE[self.overlay][1]


def overlay_shapes(which, row, col: dict, feet, forces, qpos, cmd, weight: float, trails=None) -> list[Shape]:
    """The shapes of the overlays in `which` at one tick.

    row, col: the controller's log row and its column index by name; feet, forces: (n, 3) foot
    positions and true contact forces in W; qpos: the logged state (base position, quaternion
    wxyz, joints); cmd: the command row (vx, vy, yaw rate first) or None; weight: the robot's
    weight [N] (1 m of arrow); trails: per swing foot, the (m, 3) points its reference passed
    since lift-off, in W (swing_trails, LiveOverlays)."""
    nf = len(feet)
    feet = np.asarray(feet, dtype=float)
    base = np.asarray(qpos[:3], dtype=float)
    scale = 1.0 / weight
    out: list[Shape] = []

    def add(overlay, kind, p0, p1=None):
        p0 = np.asarray(p0, dtype=float)
        p1 = p0 if p1 is None else np.asarray(p1, dtype=float)
        if kind != "dot" and np.linalg.norm(p1 - p0) < 1e-6:
            return
        out.append(Shape(overlay, kind, p0, p1))

    def vec(name, i):
        return np.array([row[col[f"{name}_{i}_{a}"]] for a in "xyz"], dtype=float)

    if "forces" in which and forces is not None:
        f = np.asarray(forces, dtype=float).reshape(nf, 3)
        for i in range(nf):
            add("forces", "arrow", feet[i], feet[i] + scale * f[i])
    if "estimates" in which and "force_estimate_0_x" in col:
        for i in range(nf):
            add("estimates", "arrow", feet[i], feet[i] + scale * vec("force_estimate", i))
    if "support" in which and "contact_detected_0" in col:
        stance = [i for i in range(nf) if row[col[f"contact_detected_{i}"]] > 0.5]
        if len(stance) >= 2:
            pts = feet[stance]
            centre = pts.mean(axis=0)
            ring = pts[np.argsort(np.arctan2(pts[:, 1] - centre[1], pts[:, 0] - centre[0]))]
            edges = 1 if len(ring) == 2 else len(ring)
            for j in range(edges):
                add("support", "segment", ring[j], ring[(j + 1) % len(ring)])
    if "footholds" in which and "foot_reference_0_x" in col:
        for i in range(nf):
            if row[col[f"leg_phase_{i}"]] > 0.5:  # in swing: the reference is the base's, in W axes
                add("footholds", "dot", base + vec("foot_reference", i))
    if "swing" in which and trails:
        for pts in trails:
            for a, b in zip(pts[:-1], pts[1:], strict=True):
                add("swing", "segment", a, b)
    if "command" in which and cmd is not None:
        w, x, y, z = (float(v) for v in qpos[3:7])
        yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        v = np.array([cmd[0] * np.cos(yaw) - cmd[1] * np.sin(yaw), cmd[0] * np.sin(yaw) + cmd[1] * np.cos(yaw), 0.0])
        top = base + np.array([0.0, 0.0, 0.25])
        add("command", "arrow", top, top + 2.0 * v)
    return out


#: Ticks between two points of a swing trail (10 ms at 1 kHz).
TRAIL_EVERY = 10


def swing_trails(controller, columns, qpos, k: int, every: int = TRAIL_EVERY) -> list:
    """From a run log: per foot in swing at tick k, the W points its reference passed since the
    swing began (one per `every` ticks, and tick k's)."""
    col = {n: i for i, n in enumerate(columns)}
    if "leg_phase_0" not in col:
        return []
    trails, nf = [], sum(1 for n in columns if n.startswith("leg_phase_"))
    for i in range(nf):
        phase = controller[: k + 1, col[f"leg_phase_{i}"]]
        if phase[k] <= 0.5:
            continue
        start = k
        while start > 0 and phase[start - 1] > 0.5:
            start -= 1
        ticks = list(range(start, k, every)) + [k]
        ref = controller[ticks][:, [col[f"foot_reference_{i}_{a}"] for a in "xyz"]].astype(float)
        trails.append(ref + np.asarray(qpos[ticks, :3], dtype=float))
    return trails


class LiveOverlays:
    """The overlays of a running Simulation (the web viewer, live videos): reads the controller's
    log row and the plant's ground truth into buffers made once, and keeps the swing trails."""

    def __init__(self, sim):
        self.sim = sim
        fields = list(sim.ctrl.log_fields())
        self.col = {n: i for i, n in enumerate(fields)}
        nf = sim.plant.nf
        self.row = np.zeros(len(fields))
        self.qpos, self.qvel = np.zeros(sim.model.nq), np.zeros(sim.model.nv)
        self.feet, self.grf = np.zeros(3 * nf), np.zeros(3 * nf)
        self.trails: list[list] = [[] for _ in range(nf)]
        self.weight = float(sim.model.body_subtreemass[sim.plant.root_body]) * 9.81
        self._last = -1

    def sample(self, k: int) -> None:
        """Reads tick k (call every tick or every few: the trails take one point per TRAIL_EVERY ticks)."""
        sim, col = self.sim, self.col
        sim.ctrl.write_log(self.row)
        sim.plant.record_state(self.qpos, self.qvel, self.feet, self.grf)
        if "leg_phase_0" not in col:
            return
        for i, trail in enumerate(self.trails):
            if self.row[col[f"leg_phase_{i}"]] <= 0.5:
                trail.clear()
            elif not trail or k - self._last >= TRAIL_EVERY or k < self._last:
                trail.append(self.qpos[:3] + self.row[[col[f"foot_reference_{i}_{a}"] for a in "xyz"]])
        if k - self._last >= TRAIL_EVERY or k < self._last:
            self._last = k

    def track(self, k: int, which) -> None:
        """Every tick: samples the swing trails' points when `which` draws them."""
        if k % TRAIL_EVERY == 0 and "swing" in which:
            self.sample(k)

    def shapes(self, k: int, which=OVERLAYS) -> list[Shape]:
        self.sample(k)
        trails = [np.array(t) for t in self.trails if len(t) >= 2]
        return overlay_shapes(which, self.row, self.col, self.feet.reshape(-1, 3), self.grf, self.qpos,
                              self.sim.ctrl.command.twist, self.weight, trails)


def draw_mjv(scene, shapes) -> None:
    """Adds shapes to an mjvScene (after Renderer.update_scene), as many as it has room for."""
    import mujoco

    kinds = {"arrow": mujoco.mjtGeom.mjGEOM_ARROW, "segment": mujoco.mjtGeom.mjGEOM_CAPSULE}
    for sh in shapes:
        if scene.ngeom >= scene.maxgeom:
            return
        g = scene.geoms[scene.ngeom]
        rgba = np.asarray(sh.rgba, dtype=np.float32)
        if sh.kind == "dot":
            mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_SPHERE, np.array([sh.width, 0, 0]), sh.p0,
                                np.eye(3).ravel(), rgba)
        else:
            mujoco.mjv_initGeom(g, kinds[sh.kind], np.zeros(3), np.zeros(3), np.zeros(9), rgba)
            mujoco.mjv_connector(g, kinds[sh.kind], sh.width, sh.p0, sh.p1)
        scene.ngeom += 1
