"""MP4 video of a run from MuJoCo's offscreen renderer (EGL or OSMesa, headless).

The GL back-end is chosen by MUJOCO_GL before MuJoCo is imported; `legato.sim` sets it to "egl"
when no display is present. Frames are encoded by the ffmpeg binary of `imageio-ffmpeg`.
"""
from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

__all__ = ["VideoRecorder", "tracking_camera"]


def tracking_camera(body: int) -> mujoco.MjvCamera:
    """The videos' camera: it follows `body` (the robot's root) from behind and to its left."""
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
    cam.trackbodyid = body
    cam.distance, cam.elevation, cam.azimuth = 2.8, -18.0, 125.0
    return cam


class VideoRecorder:
    """A `viewer` callback for Simulation.run that renders a tracking camera at `fps`, with
    `overlays` (legato.sim.overlays.OVERLAYS; none by default)."""

    def __init__(self, sim, path, fps: int = 30, width: int = 640, height: int = 360, overlays=()):
        import imageio_ffmpeg

        from legato.sim.overlays import LiveOverlays, check_overlays

        self.overlays = check_overlays(overlays)
        self.live = LiveOverlays(sim) if self.overlays else None

        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.every = max(1, int(round(1.0 / (fps * sim.dt))))
        # Drawn from a second model with the URDF's visual meshes, posed at the physics state each
        # frame (the physics model, and so the run, stays exactly as without video).
        try:
            model, _ = sim.plant.visual_model()
            self._pose = sim.plant.pose_visual
        except Exception as exc:  # meshes that cannot be had: the physics model's primitives
            import warnings

            warnings.warn(f"video: drawing the collision primitives ({type(exc).__name__}: {exc})", stacklevel=2)
            model, self._pose = sim.model, (lambda: sim.data)
        self.renderer = mujoco.Renderer(model, height, width)
        self.camera = tracking_camera(sim.plant.root_body)
        self.writer = imageio_ffmpeg.write_frames(str(self.path), (width, height), fps=fps, quality=6,
                                                  macro_block_size=8)
        self.writer.send(None)
        self.frames = 0

    def __call__(self, sim, k: int) -> None:
        if self.live is not None:
            self.live.track(k, self.overlays)
        if k % self.every:
            return
        self.renderer.update_scene(self._pose(), self.camera)
        if self.live is not None:
            from legato.sim.overlays import draw_mjv

            draw_mjv(self.renderer.scene, self.live.shapes(k, self.overlays))
        self.writer.send(np.ascontiguousarray(self.renderer.render()))
        self.frames += 1

    def close(self) -> Path:
        self.writer.close()
        self.renderer.close()
        return self.path
