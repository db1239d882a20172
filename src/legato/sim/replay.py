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

    def pose(self, t: float) -> int:
        """Poses the model at the logged tick nearest to time t [s]; returns the tick."""
        k = int(np.clip(np.searchsorted(self.log.t, t), 0, len(self.log.t) - 1))
        q = self.qpos[k].copy()
        q[3:7] /= np.linalg.norm(q[3:7])
        self._full[self.plant.qpos_order] = q
        self.plant.pose_visual(self._full)
        return k


def replay_video(paths, out, fps: int = 30, width: int = 640, height: int = 360, start: float = 0.0,
                 end: float | None = None) -> dict:
    """Renders one run, or several side by side, to an MP4 (the tracking camera of legato.sim.video).
    Returns {"path", "frames", "duration"}."""
    import imageio_ffmpeg

    scenes = [ReplayScene(load_run(p)) for p in paths]
    if not 1 <= len(scenes) <= 4:
        raise InvalidParameterError(f"a replay shows 1 to 4 runs side by side, got {len(scenes)}")
    stop = min(s.duration for s in scenes) if end is None else float(end)
    if not 0.0 <= start < stop:
        raise InvalidParameterError(f"replay times must satisfy 0 <= start < end <= the run's length, got "
                                    f"start={start}, end={stop}")
    renderers, cameras = [], []
    for s in scenes:
        renderers.append(mujoco.Renderer(s.model, height, width))
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        cam.trackbodyid = s.plant.root_body  # (the visual model's bodies are the physics model's)
        cam.distance, cam.elevation, cam.azimuth = 2.8, -18.0, 125.0
        cameras.append(cam)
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
                s.pose(t)
                r.update_scene(s.data, cam)
                images.append(r.render())
            writer.send(np.ascontiguousarray(np.concatenate(images, axis=1)))
            frames += 1
    finally:
        writer.close()
        for r in renderers:
            r.close()
    return {"path": out, "frames": frames, "duration": stop - start}
