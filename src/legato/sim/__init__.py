"""MuJoCo simulation of Legato's robots: model from the URDF, terrains, closed-loop runner, video."""
import os as _os

# Headless rendering (video) needs an offscreen GL back-end, chosen before MuJoCo is imported.
if not (_os.environ.get("DISPLAY") or _os.environ.get("WAYLAND_DISPLAY")):
    _os.environ.setdefault("MUJOCO_GL", "egl")
