"""Finding a quadruped's legs and feet in its URDF (and SRDF), ordered LF, RF, LH, RH.

Without an SRDF, the legs are the kinematic tree's leaf chains of three or more actuated joints;
a leg's foot is the last frame hanging from its last joint, preferring a frame named like a foot
(foot, toe, paw, contact, tip) and, among those, the farthest from the joint. With an SRDF, its
end effectors name the feet and its groups the legs. The legs are then ordered by the hips'
positions in the base frame: front (x above the hips' mean) or hind, left (y above) or right.
"""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin

from legato.errors import ModelError

__all__ = ["find_feet", "srdf_states", "FOOT_NAME"]

#: Frame names that look like a foot.
FOOT_NAME = re.compile(r"foot|toe|paw|contact|tip|sole", re.IGNORECASE)


def _leaf_frames(model, joint: int) -> list[int]:
    parents = {model.frames[f].parentFrame for f in range(len(model.frames))}
    return [f for f in range(len(model.frames))
            if model.frames[f].parentJoint == joint and f not in parents
            and model.frames[f].type in (pin.FrameType.BODY, pin.FrameType.FIXED_JOINT, pin.FrameType.OP_FRAME)]


def _foot_of(model, data, joint: int) -> str:
    frames = _leaf_frames(model, joint) or [f for f in range(len(model.frames)) if model.frames[f].parentJoint == joint]
    named = [f for f in frames if FOOT_NAME.search(model.frames[f].name)]
    pool = named or frames
    far = max(pool, key=lambda f: np.linalg.norm(model.frames[f].placement.translation))
    return model.frames[far].name


def _order(model, data, feet: list[str]) -> list[str]:
    """The feet as LF, RF, LH, RH by their hips' positions (the first joint of each leg)."""
    q0 = pin.neutral(model)
    pin.framesForwardKinematics(model, data, q0)
    hips = []
    for f in feet:
        chain = [j for j in model.supports[model.frames[model.getFrameId(f)].parentJoint] if j >= 2]
        hips.append(data.oMi[chain[0]].translation[:2].copy())
    hips = np.array(hips)
    centre = hips.mean(axis=0)
    slots = {}
    for f, (x, y) in zip(feet, hips - centre, strict=True):
        key = ("L" if y > 0 else "R", "F" if x > 0 else "H")
        slots.setdefault(key, []).append(f)
    order = [("L", "F"), ("R", "F"), ("L", "H"), ("R", "H")]
    if any(len(slots.get(k, [])) != 1 for k in order):
        raise ModelError(f"the legs' hips do not form a front-left, front-right, hind-left, hind-right "
                         f"pattern: feet {feet}, hips (x, y) about their centre {np.round(hips - centre, 3).tolist()}")
    return [slots[k][0] for k in order]


def find_feet(urdf: str | Path, srdf: str | Path | None = None) -> list[str]:
    """The four foot frames, ordered LF, RF, LH, RH."""
    try:
        model = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    except (RuntimeError, ValueError) as exc:
        raise ModelError(f"cannot read the URDF {urdf}: {exc}") from None
    data = model.createData()
    feet: list[str] = []
    if srdf is not None:
        root = ET.parse(srdf).getroot()
        for ee in root.findall("end_effector"):
            link = ee.get("parent_link")
            if link and model.existFrame(link):
                fid = model.getFrameId(link)
                is_leaf = not any(model.frames[f].parentFrame == fid for f in range(len(model.frames)))
                named = [f for f in _leaf_frames(model, model.frames[fid].parentJoint)
                         if FOOT_NAME.search(model.frames[f].name)]
                # A link with frames below it: the foot is the frame named like one beneath it.
                feet.append(link if is_leaf or not named else model.frames[named[0]].name)
        if len(feet) != 4:  # the SRDF's leg groups: each one's last joint
            feet = []
            for group in root.findall("group"):
                joints = [j.get("name") for j in group.findall("joint")]
                ids = [model.getJointId(j) for j in joints if model.existJointName(j)]
                if len(ids) == 3 and len(joints) == 3:
                    last = max(ids, key=lambda j: len(model.supports[j]))
                    feet.append(_foot_of(model, data, last))
            feet = list(dict.fromkeys(feet))
    if len(feet) != 4:
        children = {int(model.parents[j]) for j in range(2, model.njoints)}
        leaves = [j for j in range(2, model.njoints) if j not in children]
        chains = {j: [k for k in model.supports[j] if k >= 2] for j in leaves}
        legs = [j for j, c in chains.items() if len(c) >= 3]
        if len(legs) > 4:  # an arm or a head: keep the chains that end in a frame named like a foot
            named = [j for j in legs if FOOT_NAME.search(_foot_of(model, data, j))]
            legs = named if len(named) == 4 else legs
        if len(legs) != 4:
            lengths = {model.names[j]: len(c) for j, c in chains.items()}
            raise ModelError(
                f"{Path(urdf).name}: found {len(legs)} leaf chains of three or more joints, not 4 legs "
                f"(leaf joints and their chains' joint counts: {lengths}; Legato's legs have 3 joints: "
                "hip abduction, hip flexion, knee); give the feet with --feet LF,RF,LH,RH")
        feet = [_foot_of(model, data, j) for j in legs]
    return _order(model, data, feet)


def srdf_states(srdf: str | Path) -> dict[str, dict[str, float]]:
    """The SRDF's group states: name -> {joint: value} (single-value joints only)."""
    root = ET.parse(srdf).getroot()
    states = {}
    for gs in root.findall("group_state"):
        values = {}
        for j in gs.findall("joint"):
            v = j.get("value", "").split()
            if len(v) == 1:
                values[j.get("name")] = float(v[0])
        states[gs.get("name")] = values
    return states
