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
from legato.sim.overlays import OVERLAYS, check_overlays, draw_mjv, overlay_shapes, swing_trails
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

    #: The overlays `overlay` draws (legato.sim.overlays): true contact forces (green), Eq. 18's
    #: estimates (orange), the support polygon (white), the swing feet's references (blue dots)
    #: and their paths since lift-off (light blue), the commanded planar velocity (red, 2 s of
    #: it). Forces: 1 m per the robot's weight.
    OVERLAYS = OVERLAYS

    def shapes(self, k: int, which=OVERLAYS) -> list:
        """Tick k's overlays as shapes (legato.sim.overlays.Shape), in W."""
        log, nf = self.log, len(self.log.meta["feet"])
        c, cols = log.arrays["controller"], log.columns["controller"]
        col = {n: i for i, n in enumerate(cols)}
        weight = float(self.model.body_subtreemass[self.plant.root_body]) * 9.81
        cmd = log.arrays["command"][k] if "command" in log.arrays else None
        trails = swing_trails(c, cols, self.qpos, k) if "swing" in which else None
        return overlay_shapes(which, c[k], col, log.arrays["feet"][k].reshape(nf, 3), log.arrays["contact_forces"][k],
                              self.qpos[k], cmd, weight, trails)

    def overlay(self, scene, k: int, which=OVERLAYS) -> None:
        """Adds tick k's overlays to an mjvScene (after Renderer.update_scene)."""
        draw_mjv(scene, self.shapes(k, which))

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
    overlays = check_overlays(overlays)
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
