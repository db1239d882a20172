"""Terrains generated from parameters and a seed (issue 4), added to the MuJoCo spec.

Every terrain keeps a flat start pad around the origin (the robot stands up there) and puts its
features ahead in +x, where the scenarios walk. The controller is blind: nothing here reaches it.

    flat                          the floor plane only
    rough    amplitude, cell      a heightfield, smooth random heights within +-amplitude (5 cm)
    blocks   height, density      "ruins and cobble-stones": blocks up to `height` (10 cm) and tilted stones
    slope    angle                a ramp up at `angle` degrees, then a plateau; a negative angle is a
                                  ramp down from a raised start pad to the floor
    steps    height, run, count   a staircase up, then down
"""
from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from legato.errors import InvalidParameterError, UnknownNameError

__all__ = ["Terrain", "TERRAINS"]

TERRAINS = ("flat", "rough", "blocks", "slope", "steps")
STAIRS_LANDING = 1.0  # [m] the staircase's flat top between its steps up and down

_DEFAULTS = {
    "flat": {},
    "rough": {"amplitude": 0.05, "cell": 0.25, "length": 10.0, "width": 6.0, "start": 0.8},
    "blocks": {"height": 0.10, "density": 2.5, "length": 6.0, "width": 3.0, "start": 1.0,
               "min_size": 0.12, "max_size": 0.45},
    "slope": {"angle": 10.0, "length": 4.0, "width": 4.0, "start": 1.0},
    "steps": {"height": 0.05, "run": 0.45, "count": 4, "width": 3.0, "start": 1.0},
}
_LIMITS = {
    ("rough", "amplitude"): (0.0, 0.1),
    ("blocks", "height"): (0.0, 0.2),
    ("slope", "angle"): (-30.0, 30.0),
    ("steps", "height"): (0.0, 0.2),
}


def _height_color(g) -> list:
    """Terrain coloured by the height of its top (visual only): sand at the floor, through
    ochre, to brown at 20 cm and above, so that blocks and steps stand out in videos."""
    if g.type != mujoco.mjtGeom.mjGEOM_BOX:
        return [0.62, 0.55, 0.42, 1.0]  # the heightfield: one colour (MuJoCo shades its relief)
    top = float(g.pos[2] + g.size[2])
    a = min(max(top / 0.2, 0.0), 1.0)
    lo, hi = np.array([0.86, 0.78, 0.58]), np.array([0.45, 0.3, 0.18])
    return [*(lo + a * (hi - lo)), 1.0]


@dataclasses.dataclass
class Terrain:
    kind: str = "flat"
    params: dict = dataclasses.field(default_factory=dict)
    seed: int = 0

    def __post_init__(self):
        if self.kind not in TERRAINS:
            raise UnknownNameError(f"unknown terrain {self.kind!r}; terrains are {list(TERRAINS)}")
        unknown = set(self.params) - set(_DEFAULTS[self.kind])
        if unknown:
            raise UnknownNameError(f"terrain {self.kind!r}: unknown parameters {sorted(unknown)}; "
                                   f"known: {sorted(_DEFAULTS[self.kind])}")
        merged = {**_DEFAULTS[self.kind], **self.params}
        for (kind, key), (lo, hi) in _LIMITS.items():
            if kind == self.kind and not (lo <= merged[key] <= hi):
                raise InvalidParameterError(f"terrain {kind!r}: {key} must be in [{lo}, {hi}], got {merged[key]}")
        self.params = merged

    def staircase_end(self) -> float:
        """x [m] where a staircase's last step down meets the floor (steps only)."""
        if self.kind != "steps":
            raise InvalidParameterError(f"staircase_end: the terrain is {self.kind!r}, not 'steps'")
        p = self.params
        n = int(p["count"])
        return p["start"] + n * p["run"] + STAIRS_LANDING + (n - 1) * p["run"]  # up, the landing, down

    @classmethod
    def from_dict(cls, d: dict | str | None) -> Terrain:
        if d is None:
            return cls()
        if isinstance(d, str):
            return cls(d)
        d = dict(d)
        return cls(d.pop("kind", "flat"), d.pop("params", {}) or {k: v for k, v in d.items() if k != "seed"},
                   int(d.get("seed", 0)))

    def to_dict(self) -> dict:
        return {"kind": self.kind, "seed": self.seed, "params": dict(self.params)}

    # ------------------------------------------------------------------ MjSpec
    def add_to(self, spec) -> None:
        getattr(self, f"_add_{self.kind}")(spec)

    def _add_flat(self, spec) -> None:
        pass

    def _geom(self, spec, **kw):
        g = spec.worldbody.add_geom(**kw)
        g.contype = 0
        g.conaffinity = 1
        g.friction = [0.8, 0.005, 0.0001]
        g.rgba = _height_color(g)
        return g

    def _add_rough(self, spec) -> None:
        p, rng = self.params, np.random.default_rng(self.seed)
        res = 0.05
        nx, ny = int(p["length"] / res) + 1, int(p["width"] / res) + 1
        # Smooth random field: a coarse random grid (cell size), bilinearly interpolated.
        cx, cy = int(p["length"] / p["cell"]) + 2, int(p["width"] / p["cell"]) + 2
        coarse = rng.uniform(-1.0, 1.0, (cy, cx))
        xs = np.linspace(0, cx - 1.001, nx)
        ys = np.linspace(0, cy - 1.001, ny)
        x0, y0 = np.floor(xs).astype(int), np.floor(ys).astype(int)
        fx, fy = xs - x0, ys - y0
        c00 = coarse[np.ix_(y0, x0)]
        c01 = coarse[np.ix_(y0, x0 + 1)]
        c10 = coarse[np.ix_(y0 + 1, x0)]
        c11 = coarse[np.ix_(y0 + 1, x0 + 1)]
        field = (c00 * (1 - fx) * (1 - fy)[:, None] + c01 * fx * (1 - fy)[:, None]
                 + c10 * (1 - fx) * fy[:, None] + c11 * fx * fy[:, None])
        field *= p["amplitude"] / max(np.abs(field).max(), 1e-9)
        # Flat where the robot starts, blending in over 0.5 m.
        X = np.linspace(-p["length"] / 2, p["length"] / 2, nx) + p["length"] / 2 - 1.0
        r = np.hypot(X[None, :], np.linspace(-p["width"] / 2, p["width"] / 2, ny)[:, None])
        field *= np.clip((r - p["start"]) / 0.5, 0.0, 1.0)
        amp = max(p["amplitude"], 1e-4)
        data = (field + amp) / (2 * amp)  # MuJoCo's elevation data: [0, 1]
        spec.add_hfield(name="rough", size=[p["length"] / 2, p["width"] / 2, 2 * amp, 0.05],
                        nrow=ny, ncol=nx, userdata=data.astype(np.float32).ravel().tolist())
        # 2 mm below the floor: a heightfield exactly coplanar with the floor plane gave ANYmal's
        # lying contacts penetrations of 4 cm and threw it over at stand-up (measured); offset,
        # the floor carries the flat pad alone.
        self._geom(spec, name="terrain_rough", type=mujoco.mjtGeom.mjGEOM_HFIELD, hfieldname="rough",
                   pos=[p["length"] / 2 - 1.0, 0.0, -amp - 0.002])

    def _add_blocks(self, spec) -> None:
        p, rng = self.params, np.random.default_rng(self.seed)
        n = int(p["density"] * p["length"] * p["width"])
        for i in range(n):
            x = p["start"] + rng.uniform(0.0, p["length"])
            y = rng.uniform(-p["width"] / 2, p["width"] / 2)
            h = rng.uniform(0.2, 1.0) * p["height"]
            yaw = rng.uniform(0.0, math.pi)
            quat = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
            if rng.uniform() < 0.6:  # a block (ruins)
                sx, sy = rng.uniform(p["min_size"], p["max_size"], 2) / 2
                self._geom(spec, name=f"block_{i}", type=mujoco.mjtGeom.mjGEOM_BOX, size=[sx, sy, h / 2],
                           pos=[x, y, h / 2], quat=quat)
            else:  # a cobble-stone: smaller, lower, tilted by up to 10 degrees, half sunk
                sx, sy = rng.uniform(0.5 * p["min_size"], 0.5 * p["max_size"], 2) / 2
                tilt = rng.uniform(-0.17, 0.17, 2)
                q = np.zeros(4)
                mujoco.mju_euler2Quat(q, np.array([tilt[0], tilt[1], yaw]), "xyz")
                hc = 0.6 * h
                self._geom(spec, name=f"stone_{i}", type=mujoco.mjtGeom.mjGEOM_BOX, size=[sx, sy, hc / 2],
                           pos=[x, y, 0.25 * hc], quat=q)

    def start_height(self) -> float:
        """The height [m] of the ground where the robot starts (the origin): 0 but downhill."""
        if self.kind == "slope" and self.params["angle"] < 0:
            return -self.params["length"] * math.sin(math.radians(self.params["angle"]))
        return 0.0

    def _add_slope(self, spec) -> None:
        p = self.params
        a = math.radians(p["angle"])
        L, W = p["length"], p["width"]
        thick = 0.2
        z0 = self.start_height()
        if z0 > 0:  # downhill: the start pad, raised to the ramp's top, 3 m behind its start
            self._geom(spec, name="start_pad", type=mujoco.mjtGeom.mjGEOM_BOX, size=[(p["start"] + 3.0) / 2, W / 2, z0 / 2],
                       pos=[(p["start"] - 3.0) / 2, 0.0, z0 / 2])
        # A tilted slab whose top surface starts at (start, 0, z0) and rises (falls) along +x.
        cx = p["start"] + 0.5 * L * math.cos(a) + 0.5 * thick * math.sin(a)
        cz = z0 + 0.5 * L * math.sin(a) - 0.5 * thick * math.cos(a)
        quat = [math.cos(-a / 2), 0.0, math.sin(-a / 2), 0.0]
        self._geom(spec, name="slope", type=mujoco.mjtGeom.mjGEOM_BOX, size=[L / 2, W / 2, thick / 2],
                   pos=[cx, 0.0, cz], quat=quat)
        top = L * math.sin(a)
        if top > 0:
            x_end = p["start"] + L * math.cos(a)
            self._geom(spec, name="plateau", type=mujoco.mjtGeom.mjGEOM_BOX, size=[2.0, W / 2, top / 2],
                       pos=[x_end + 2.0, 0.0, top / 2])

    def _add_steps(self, spec) -> None:
        p = self.params
        h, run, n = p["height"], p["run"], int(p["count"])
        for i in range(n):  # up
            z = (i + 1) * h
            self._geom(spec, name=f"step_up_{i}", type=mujoco.mjtGeom.mjGEOM_BOX,
                       size=[run / 2, p["width"] / 2, z / 2], pos=[p["start"] + (i + 0.5) * run, 0.0, z / 2])
        top_x = p["start"] + n * run
        self._geom(spec, name="landing", type=mujoco.mjtGeom.mjGEOM_BOX,
                   size=[STAIRS_LANDING / 2, p["width"] / 2, n * h / 2], pos=[top_x + STAIRS_LANDING / 2, 0.0, n * h / 2])
        for i in range(n):  # down
            z = (n - i - 1) * h
            if z <= 0:
                continue
            self._geom(spec, name=f"step_down_{i}", type=mujoco.mjtGeom.mjGEOM_BOX,
                       size=[run / 2, p["width"] / 2, z / 2], pos=[top_x + STAIRS_LANDING + (i + 0.5) * run, 0.0, z / 2])
