"""The simulated sensors: what a real robot measures, from MuJoCo's sensor data, with noise.

The controller's only inputs: IMU orientation quaternion (x, y, z, w), gyro and accelerometer
(base frame), joint positions, velocities and torques. Noise is white per sample, biases are
drawn once per run, from seeded generators (runs are reproducible); the accelerometer's from a
generator of its own, so that adding it left every other reading's noise as it was.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from legato._checks import check_number

__all__ = ["SensorNoise", "Sensors"]


@dataclasses.dataclass
class SensorNoise:
    """Standard deviations of white noise per sample, and constant biases drawn once per run."""

    gyro_std: float = 0.0        #: [rad/s]
    gyro_bias_std: float = 0.0   #: [rad/s], the bias of each axis ~ N(0, std)
    orientation_std: float = 0.0  #: [rad], a small random rotation of the IMU quaternion
    q_std: float = 0.0           #: [rad]
    dq_std: float = 0.0          #: [rad/s]
    tau_std: float = 0.0         #: [N m]
    accel_std: float = 0.0       #: [m/s^2], the accelerometer's white noise
    accel_bias_std: float = 0.0  #: [m/s^2], its bias of each axis ~ N(0, std)

    def __post_init__(self):
        for f in dataclasses.fields(self):
            check_number(getattr(self, f.name), f"SensorNoise.{f.name}", 0.0)

    #: The torque noise's robot size, mass x leg length [kg m] (ANYmal C: 52.1 kg x 0.652 m).
    REFERENCE_SIZE = 34.0

    @classmethod
    def realistic(cls, model=None) -> SensorNoise:
        """Orders of magnitude of a tactical-grade IMU (accelerometer: 0.02 m/s^2 per sample, a
        0.02 m/s^2 bias) and 16-bit encoders, and 0.5 N m of torque
        noise for a robot of ANYmal C's size or larger; for a smaller `model` (a RobotModel), the
        torque noise shrinks with mass x leg length (Go1 0.08 N m, Solo-12 0.012 N m): 0.5 N m on a
        2.5 kg robot is a quarter of what it needs to stand."""
        tau = 0.5
        if model is not None:
            hips = np.array([model.hip_position_base(i) for i in range(model.n_feet)])
            legs = np.mean([np.linalg.norm(model.reference_kinematics(np.zeros(model.n_joints))[0][:, i] - hips[i])
                            for i in range(model.n_feet)])
            tau *= min(1.0, model.total_mass * legs / cls.REFERENCE_SIZE)
        return cls(gyro_std=0.005, gyro_bias_std=0.002, orientation_std=0.002, q_std=1e-4,
                   dq_std=0.01, tau_std=tau, accel_std=0.02, accel_bias_std=0.02)

    def any(self) -> bool:
        return any(v > 0 for v in dataclasses.astuple(self))


def quat_mul_xyzw(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of two (x, y, z, w) quaternions."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ])


class Sensors:
    """Reads MuJoCo's sensor block into one buffer, `values` = [quat xyzw, gyro, q, dq, tau,
    accel], and adds the noise. `views` are (quat, gyro, q, dq, tau) slices of it and `accel` the
    accelerometer's (the specific force in the base frame, +g up at rest), never reallocated.
    `accel_rng` draws the accelerometer's noise (default: a generator seeded from `rng`)."""

    def __init__(self, slices: dict, n_joints: int, noise: SensorNoise | None, rng: np.random.Generator,
                 accel_rng: np.random.Generator | None = None):
        self.noise = noise or SensorNoise()
        nz = self.noise
        # once (read() runs every tick): the noise of the readings other than the accelerometer's
        self._noisy = any(v > 0 for v in (nz.orientation_std, nz.gyro_std, nz.gyro_bias_std,
                                          nz.q_std, nz.dq_std, nz.tau_std))
        self.rng = rng
        self.gyro_bias = rng.normal(0.0, nz.gyro_bias_std, 3) if nz.gyro_bias_std > 0 else np.zeros(3)
        self.accel_rng = accel_rng if accel_rng is not None else rng.spawn(1)[0]  # rng's stream untouched
        self.accel_bias = (self.accel_rng.normal(0.0, nz.accel_bias_std, 3) if nz.accel_bias_std > 0
                           else np.zeros(3))
        self._accel_noisy = nz.accel_std > 0 or nz.accel_bias_std > 0
        q0 = slices["quat"].start
        self._quat_idx = np.array([q0 + 1, q0 + 2, q0 + 3, q0])  # MuJoCo's (w, x, y, z) to (x, y, z, w)
        self._gyro, self._q, self._dq, self._tau = slices["gyro"], slices["q"], slices["dq"], slices["tau"]
        self._accel = slices["accel"]
        n = self.n = n_joints
        self.values = np.zeros(10 + 3 * n)
        v = self.values
        self.views = (v[0:4], v[4:7], v[7:7 + n], v[7 + n:7 + 2 * n], v[7 + 2 * n:7 + 3 * n])
        self.accel = v[7 + 3 * n:]

    def accel_noise(self, n_ticks: int) -> np.ndarray:
        """What read() would add to the accelerometer on each of the next n_ticks ticks, bias
        included, drawn now in read()'s order (the C++ loop's input); (0, 0) when noiseless."""
        if not self._accel_noisy:
            return np.zeros((0, 0))
        nz = self.noise
        z = self.accel_rng.normal(0.0, nz.accel_std, (n_ticks, 3)) if nz.accel_std > 0 else np.zeros((n_ticks, 3))
        return np.ascontiguousarray(self.accel_bias + z)

    def read(self, sensordata: np.ndarray) -> None:
        quat, gyro, q, dq, tau = self.views
        np.take(sensordata, self._quat_idx, out=quat)
        gyro[:] = sensordata[self._gyro]
        q[:] = sensordata[self._q]
        dq[:] = sensordata[self._dq]
        tau[:] = sensordata[self._tau]
        self.accel[:] = sensordata[self._accel]
        if self._accel_noisy:
            nz = self.noise
            self.accel += self.accel_bias + (self.accel_rng.normal(0.0, nz.accel_std, 3) if nz.accel_std > 0 else 0.0)
        if not self._noisy:
            return
        nz, rng = self.noise, self.rng
        if nz.orientation_std > 0:
            dtheta = rng.normal(0.0, nz.orientation_std, 3)
            dquat = np.concatenate([0.5 * dtheta, [1.0]])
            # The norm summed in a fixed order (the C++ loop's): np.linalg.norm's BLAS may not.
            norm = math.sqrt(dquat[0] * dquat[0] + dquat[1] * dquat[1] + dquat[2] * dquat[2] + dquat[3] * dquat[3])
            quat[:] = quat_mul_xyzw(quat, dquat / norm)
        gyro += self.gyro_bias + (rng.normal(0.0, nz.gyro_std, 3) if nz.gyro_std > 0 else 0.0)
        if nz.q_std > 0:
            q += rng.normal(0.0, nz.q_std, self.n)
        if nz.dq_std > 0:
            dq += rng.normal(0.0, nz.dq_std, self.n)
        if nz.tau_std > 0:
            tau += rng.normal(0.0, nz.tau_std, self.n)
