"""Replays of saved runs: a run's log holds every state, so any run, swept headless, can be
looked at afterwards (`legato replay RUN [RUN2] --video out.mp4 | --viewer`).

The MuJoCo model is rebuilt from the log's metadata (robot, terrain, start, plant options: the
payload box, the floor's friction), with the URDF's visual meshes (Plant.visual_model); each
frame sets the logged qpos (float32 on disk: 7 significant digits) and runs MuJoCo's kinematics
(and the CoMs and cameras), nothing else. Two runs side by side: the
frames of each, at the same times, next to each other (e.g. S1 against S3, before against
after).
"""
from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from legato.errors import InvalidParameterError
from legato.sim.runlog import RunLog

__all__ = ["load_run", "ReplayScene", "replay_video"]


def load_run(path) -> RunLog:
    """A RunLog from a .npz log or a run directory holding log.npz (legato scenario's)."""
    p = Path(path)
    if p.is_dir():
        p = p / "log.npz"
    if not p.exists():
        raise InvalidParameterError(f"no run log at {path!r} (a .npz log, or a run directory with log.npz)")
    if p.suffix != ".npz":
        raise InvalidParameterError(f"a replay reads a .npz run log, got {str(p)!r}")
    return RunLog.load(p)


class ReplayScene:
    """A saved run's MuJoCo model, posed at any logged tick."""

    def __init__(self, log: RunLog):
        from legato.robots import load_robot
        from legato.sim.plant import Plant, PlantOptions

        meta = log.meta
        if "qpos" not in log.arrays or len(log.t) == 0:
            raise InvalidParameterError("this log has no states to replay (a run with log=False?)")
        try:
            model, profile = load_robot(meta["robot"])
        except Exception as exc:
            raise InvalidParameterError(f"the log's robot {meta['robot']!r} cannot be loaded here: {exc}") from None
        plant_opts = PlantOptions(**meta.get("plant", {}))
        self.log = log
        self.plant = Plant(profile, list(model.joint_names), terrain=meta.get("terrain"), start=meta.get("start", "lying"),
                           plant=plant_opts)
        self.model, self.data = self.plant.visual_model()  # the URDF's meshes, drawn
        self.qpos = log.arrays["qpos"].astype(float)
        self._full = self.plant.data.qpos.copy()

    @property
    def duration(self) -> float:
        return float(self.log.t[-1])

    #: Overlays drawn by `overlay`: true contact forces (green), Eq. 18's estimates (orange),
    #: the support polygon of the feet in detected contact (white), the swing feet's references
    #: (blue dots) and the commanded planar velocity from the trunk (red, 2 s of it). Forces: 1 m
    #: per the robot's weight.
    OVERLAYS = ("forces", "estimates", "support", "footholds", "command")

    def overlay(self, scene, k: int, which=OVERLAYS) -> None:
        """Adds tick k's overlays to an mjvScene (after Renderer.update_scene)."""
        log, nf = self.log, len(self.log.meta["feet"])
        c, cols = log.arrays["controller"][k], log.columns["controller"]
        col = {n: i for i, n in enumerate(cols)}
        feet = log.arrays["feet"][k].reshape(nf, 3).astype(float)
        base = self.qpos[k, :3]
        scale = 1.0 / (float(self.model.body_subtreemass[self.plant.root_body]) * 9.81)  # 1 m = the weight

        def connector(kind, p0, p1, rgba, width):
            if scene.ngeom >= scene.maxgeom or np.linalg.norm(np.asarray(p1) - np.asarray(p0)) < 1e-6:
                return
            g = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(g, kind, np.zeros(3), np.zeros(3), np.zeros(9), np.asarray(rgba, dtype=np.float32))
            mujoco.mjv_connector(g, kind, width, np.asarray(p0, float), np.asarray(p1, float))
            scene.ngeom += 1

        def dot(p, rgba, r=0.015):
            if scene.ngeom >= scene.maxgeom:
                return
            g = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_SPHERE, np.array([r, 0, 0]), np.asarray(p, float),
                                np.eye(3).ravel(), np.asarray(rgba, dtype=np.float32))
            scene.ngeom += 1

        arrow = mujoco.mjtGeom.mjGEOM_ARROW
        if "forces" in which:
            f = log.arrays["contact_forces"][k].reshape(nf, 3).astype(float)
            for i in range(nf):
                connector(arrow, feet[i], feet[i] + scale * f[i], [0.1, 0.75, 0.2, 0.9], 0.012)
        if "estimates" in which and "force_estimate_0_x" in col:
            for i in range(nf):
                fe = np.array([c[col[f"force_estimate_{i}_{a}"]] for a in "xyz"], dtype=float)
                connector(arrow, feet[i], feet[i] + scale * fe, [1.0, 0.55, 0.1, 0.7], 0.02)
        stance = [i for i in range(nf) if c[col.get(f"contact_detected_{i}", 0)] > 0.5] if nf else []
        if "support" in which and len(stance) >= 2:
            pts = feet[stance]
            centre = pts.mean(axis=0)
            order = np.argsort(np.arctan2(pts[:, 1] - centre[1], pts[:, 0] - centre[0]))
            ring = pts[order]
            for a, b in zip(ring, np.roll(ring, -1, axis=0), strict=True):
                if len(ring) == 2 and a is ring[-1]:
                    break
                connector(mujoco.mjtGeom.mjGEOM_CAPSULE, a, b, [1.0, 1.0, 1.0, 0.8], 0.006)
        if "footholds" in which and "foot_reference_0_x" in col:
            for i in range(nf):
                if c[col[f"leg_phase_{i}"]] > 0.5:  # in swing
                    ref = base + np.array([c[col[f"foot_reference_{i}_{a}"]] for a in "xyz"], dtype=float)
                    dot(ref, [0.2, 0.4, 1.0, 0.9])
        if "command" in which and "command" in log.arrays:
            cmd = log.arrays["command"][k]
            w, x, y, z = self.qpos[k, 3:7]
            yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
            v = np.array([cmd[0] * np.cos(yaw) - cmd[1] * np.sin(yaw), cmd[0] * np.sin(yaw) + cmd[1] * np.cos(yaw), 0.0])
            top = base + np.array([0.0, 0.0, 0.25])
            connector(arrow, top, top + 2.0 * v, [0.9, 0.15, 0.15, 0.9], 0.02)

    def pose(self, t: float) -> int:
        """Poses the model at the logged tick nearest to time t [s]; returns the tick."""
        k = int(np.clip(np.searchsorted(self.log.t, t), 0, len(self.log.t) - 1))
        q = self.qpos[k].copy()
        q[3:7] /= np.linalg.norm(q[3:7])
        self._full[self.plant.qpos_order] = q
        self.plant.pose_visual(self._full)
        return k


def replay_video(paths, out, fps: int = 30, width: int = 640, height: int = 360, start: float = 0.0,
                 end: float | None = None, overlays=ReplayScene.OVERLAYS) -> dict:
    """Renders one run, or several side by side, to an MP4 (the tracking camera of legato.sim.video),
    with `overlays` (ReplayScene.OVERLAYS; () for none). Returns {"path", "frames", "duration"}."""
    unknown = set(overlays) - set(ReplayScene.OVERLAYS)
    if unknown:
        raise InvalidParameterError(f"unknown overlays {sorted(unknown)}; known: {list(ReplayScene.OVERLAYS)}")
    import imageio_ffmpeg

    scenes = [ReplayScene(load_run(p)) for p in paths]
    if not 1 <= len(scenes) <= 4:
        raise InvalidParameterError(f"a replay shows 1 to 4 runs side by side, got {len(scenes)}")
    stop = min(s.duration for s in scenes) if end is None else float(end)
    if not 0.0 <= start < stop:
        raise InvalidParameterError(f"replay times must satisfy 0 <= start < end <= the run's length, got "
                                    f"start={start}, end={stop}")
    from legato.sim.video import tracking_camera

    renderers = [mujoco.Renderer(s.model, height, width) for s in scenes]
    cameras = [tracking_camera(s.plant.root_body) for s in scenes]  # (the visual model's bodies are the physics')
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    writer = imageio_ffmpeg.write_frames(str(out), (width * len(scenes), height), fps=fps, quality=6,
                                         macro_block_size=8)
    writer.send(None)
    frames = 0
    try:
        for t in np.arange(start, stop, 1.0 / fps):
            images = []
            for s, r, cam in zip(scenes, renderers, cameras, strict=True):
                k = s.pose(t)
                r.update_scene(s.data, cam)
                if overlays:
                    s.overlay(r.scene, k, overlays)
                images.append(r.render())
            writer.send(np.ascontiguousarray(np.concatenate(images, axis=1)))
            frames += 1
    finally:
        writer.close()
        for r in renderers:
            r.close()
    return {"path": out, "frames": frames, "duration": stop - start}
