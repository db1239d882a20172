import os

# Headless video: MuJoCo picks its GL back-end when first imported (legato.sim does the same).
if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
    os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402
import pytest

import legato

FEET_HYQ = ["lf_foot", "rf_foot", "lh_foot", "rh_foot"]


@pytest.fixture(scope="module")
def hyq():
    model, profile = legato.load_robot("hyq")
    return model, profile


def random_state(rng, q0, scale=1.0):
    quat = np.r_[0.1 * scale * rng.standard_normal(3), 1.0]
    quat /= np.linalg.norm(quat)
    omega = 0.3 * scale * rng.standard_normal(3)
    q = q0 + 0.1 * scale * rng.standard_normal(q0.size)
    v = 0.5 * scale * rng.standard_normal(q0.size)
    return quat, omega, q, v
