"""A quadruped's leg geometry from its URDF, with Pinocchio's Python bindings: what the profile
checks and ``legato robot init`` measure (hips, leg lengths, feet, centre of mass, leg inertia),
and a damped least-squares inverse kinematics of one leg.

Frames: the base frame B (the URDF's root link); postures are joint vectors in the order of
Pinocchio's model (the URDF's joint order), converted by the callers.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pinocchio as pin

from legato.errors import ModelError

__all__ = ["LegGeometry", "Quadruped", "FOOT_ORDER"]

#: The feet order every profile uses (wpg.hpp): left front, right front, left hind, right hind.
FOOT_ORDER = ("LF", "RF", "LH", "RH")


@dataclasses.dataclass
class LegGeometry:
    foot: str
    foot_frame: int
    joints: list[int]        #: Pinocchio joint ids, hip to knee
    q_index: list[int]       #: indices in the joint vector (model order, no base)
    hip: np.ndarray          #: first joint's position in B at the neutral posture [m]
    thigh: float             #: distance of the second joint to the third [m]
    shank: float             #: distance of the third joint to the foot [m]

    @property
    def length(self) -> float:
        return self.thigh + self.shank


class Quadruped:
    """A floating-base model with four three-joint legs ending at the given foot frames."""

    def __init__(self, urdf: str | Path, feet: list[str]):
        try:
            self.model = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
        except (RuntimeError, ValueError) as exc:
            raise ModelError(f"cannot read the URDF {urdf}: {exc}") from None
        self.data = self.model.createData()
        m = self.model
        self.joint_names = [m.names[j] for j in range(2, m.njoints)]
        self.n = m.nv - 6
        q0 = pin.neutral(m)
        pin.framesForwardKinematics(m, self.data, q0)
        self.legs: list[LegGeometry] = []
        for foot in feet:
            if not m.existFrame(foot):
                raise ModelError(f"foot frame {foot!r} is not in the URDF")
            fid = m.getFrameId(foot)
            chain = [j for j in m.supports[m.frames[fid].parentJoint] if j >= 2]
            if len(chain) != 3:
                raise ModelError(f"foot {foot!r}: its leg has {len(chain)} joints; Legato's legs have 3 "
                                 "(hip abduction, hip flexion, knee)")
            pos = [self.data.oMi[j].translation.copy() for j in chain]
            foot_pos = self.data.oMf[fid].translation
            self.legs.append(LegGeometry(
                foot=foot, foot_frame=fid, joints=chain, q_index=[m.joints[j].idx_v - 6 for j in chain],
                hip=pos[0].copy(), thigh=float(np.linalg.norm(pos[2] - pos[1])),
                shank=float(np.linalg.norm(foot_pos - pos[2]))))
        self.mass = float(sum(i.mass for i in m.inertias))
        self.weight = self.mass * float(np.linalg.norm(m.gravity.linear))
        self.lower = m.lowerPositionLimit[7:].copy()
        self.upper = m.upperPositionLimit[7:].copy()
        self.effort = m.effortLimit[6:].copy()
        self.velocity = m.velocityLimit[6:].copy()

    @property
    def leg_length(self) -> float:
        """The mean of the legs' thigh + shank [m]."""
        return float(np.mean([leg.length for leg in self.legs]))

    def q_full(self, q_joints) -> np.ndarray:
        q = pin.neutral(self.model)
        q[7:] = q_joints
        return q

    def feet_base(self, q_joints) -> np.ndarray:
        """Feet positions in B, 4 x 3."""
        pin.framesForwardKinematics(self.model, self.data, self.q_full(q_joints))
        return np.array([self.data.oMf[leg.foot_frame].translation for leg in self.legs])

    def joint_positions(self, q_joints, leg: int) -> np.ndarray:
        pin.forwardKinematics(self.model, self.data, self.q_full(q_joints))
        return np.array([self.data.oMi[j].translation for j in self.legs[leg].joints])

    def com_base(self, q_joints) -> np.ndarray:
        return pin.centerOfMass(self.model, self.data, self.q_full(q_joints)).copy()

    def leg_inertia(self, q_joints) -> np.ndarray:
        """Diagonal of each leg's joint-space inertia (4 x 3) [kg m^2], without armature."""
        M = pin.crba(self.model, self.data, self.q_full(q_joints))
        return np.array([[M[6 + i, 6 + i] for i in leg.q_index] for leg in self.legs])

    def stance_torques(self, q_joints) -> np.ndarray:
        """Joint torques that hold the weight on the four feet, equally shared, standing still."""
        q = self.q_full(q_joints)
        pin.computeJointJacobians(self.model, self.data, q)
        pin.framesForwardKinematics(self.model, self.data, q)
        tau = np.zeros(self.n)
        f = np.array([0.0, 0.0, self.weight / len(self.legs)])
        for leg in self.legs:
            J = pin.getFrameJacobian(self.model, self.data, leg.foot_frame, pin.LOCAL_WORLD_ALIGNED)[:3, 6:]
            tau -= J.T @ f
        g = pin.computeGeneralizedGravity(self.model, self.data, q)[6:]
        return g + tau

    def leg_ik(self, q_joints, leg: int, target, iterations: int = 200) -> tuple[np.ndarray, float]:
        """Joint vector with leg `leg` moved so its foot reaches `target` (in B), within the
        joint limits (damped least squares). Returns the posture and the residual [m]."""
        q = np.array(q_joints, dtype=float)
        g = self.legs[leg]
        idx = g.q_index
        target = np.asarray(target, dtype=float)
        err = np.inf
        for _ in range(iterations):
            full = self.q_full(q)
            pin.computeJointJacobians(self.model, self.data, full)
            pin.framesForwardKinematics(self.model, self.data, full)
            e = target - self.data.oMf[g.foot_frame].translation
            err = float(np.linalg.norm(e))
            if err < 1e-7:
                break
            J = pin.getFrameJacobian(self.model, self.data, g.foot_frame, pin.LOCAL_WORLD_ALIGNED)[:3, 6:][:, idx]
            dq = J.T @ np.linalg.solve(J @ J.T + 1e-6 * np.eye(3), e)
            step = np.clip(dq, -0.2, 0.2)
            q[idx] = np.clip(q[idx] + step, self.lower[idx], self.upper[idx])
        return q, err
