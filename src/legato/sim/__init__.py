"""MuJoCo simulation of Legato's robots (the ``sim`` extra).

The plant and the controller meet at one seam, sensors out and torques in:

* :mod:`legato.sim.urdf_to_mjspec`  the MuJoCo model, built with MjSpec from the controller's URDF
* :mod:`legato.sim.terrain`         terrains from parameters and a seed
* :mod:`legato.sim.sensors`         the simulated IMU, encoders and torque sensors, with noise
* :mod:`legato.sim.plant`           the simulated robot: model, sensors, disturbances, ground truth
* :mod:`legato.sim.commands`        timed command sequences (command files)
* :mod:`legato.sim.runlog`          the run log (every signal, every tick) and its files
* :mod:`legato.sim.runner`          :class:`Simulation`: a plant and a controller stepped together
* :mod:`legato.sim.video`           MP4 from MuJoCo's offscreen renderer
"""

import os as _os

# Headless rendering (video) needs an offscreen GL back-end, chosen before MuJoCo is imported.
if not (_os.environ.get("DISPLAY") or _os.environ.get("WAYLAND_DISPLAY")):
    _os.environ.setdefault("MUJOCO_GL", "egl")

try:
    import mujoco as _mujoco  # noqa: F401
except ImportError as _exc:  # pragma: no cover - exercised by a test that hides MuJoCo
    raise ImportError("legato.sim needs MuJoCo and the simulation's other dependencies: "
                      "pip install 'legato[sim]'") from _exc
