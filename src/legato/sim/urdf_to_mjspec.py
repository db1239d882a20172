"""A MuJoCo model of a robot, built with ``mujoco.MjSpec`` from the same URDF the controller reads.

What the builder does, and why (issue 3):

* links become bodies, revolute joints hinges (axis, range, and the URDF's damping and friction),
  fixed joints merge their child into the parent (MuJoCo's ``fusestatic``, as Pinocchio does);
* inertials are taken as written, rotated into the body frame. An inertial that MuJoCo cannot use
  is repaired in code, never by editing files: HyQ's ``base_link`` carries a 1e-6 kg dummy with a
  singular tensor (its products of inertia equal its moments), so inertials under 1e-4 kg are
  dropped (HyQ: 0.018 kg of 86.8 kg), and a tensor that is not positive definite or breaks the
  triangle inequality (ANYmal's camera links) is replaced by the nearest one that is valid;
* collision primitives (box, cylinder, sphere) are kept; meshes, which MuJoCo cannot read from
  these packages (COLLADA), become primitives: the heaviest link (the trunk) a box with its
  inertia's equivalent dimensions, any other link a capsule from its origin to each child joint;
* every foot frame gets a sphere (the URDF's, or ``foot_radius``) and a site;
* a torque actuator per joint, limited to the URDF's effort limit; optional rotor armature;
* a floor plane with friction mu (0.8, Sec. 5), 1 kHz, the robot's self-collisions off;
* sensors: an IMU site on the root body (frame quaternion, gyro, accelerometer), joint encoders,
  actuator forces.
"""
from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np

from legato._core import rotation_from_rpy
from legato.errors import ModelError

__all__ = ["SimModelOptions", "build_spec", "build_model", "RobotSimModel"]


@dataclasses.dataclass
class SimModelOptions:
    timestep: float = 0.001          #: [s], 1 kHz (Sec. 4.4)
    friction: float = 0.8            #: ground and feet (Sec. 5)
    foot_radius: float | None = None  #: sphere radius when the URDF has none at a foot [m]
    limb_radius: float = 0.03        #: capsules that replace mesh links [m]
    armature: float | dict = 0.0     #: rotor inertia [kg m^2]: one for every joint, or by joint name
    extra_damping: float = 0.0       #: added to the URDF's joint damping [N m s/rad]
    floor: bool = True
    #: effort limits by joint name [N m] that replace the URDF's (a profile's torque_limit)
    effort_limits: dict | None = None
    #: The URDF's visual meshes as drawn-only geoms (legato.sim.meshes), the collision geoms then
    #: hidden (group 3). For rendering models only: videos and replays build one beside the
    #: physics model, whose results it never touches.
    visual_meshes: bool = False

    @classmethod
    def from_profile(cls, profile) -> SimModelOptions:
        """The options a robot profile's [simulation] table and torque_limit give."""
        sim = profile.simulation
        arm = profile.armature()
        kw = {"armature": dict(zip(profile.joints, (float(a) for a in arm), strict=True))}
        for key in ("friction", "foot_radius", "limb_radius"):
            if key in sim:
                kw[key] = float(sim[key])
        if profile.torque_limit is not None:
            kw["effort_limits"] = dict(zip(profile.joints, (float(t) for t in profile.torque_limit), strict=True))
        return cls(**kw)


def _floats(text: str | None, n: int, default: float = 0.0) -> np.ndarray:
    if text is None:
        return np.full(n, default)
    values = np.array([float(v) for v in text.split()])
    if values.size != n:
        raise ModelError(f"URDF: expected {n} numbers, got {text!r}")
    return values


def _quat_wxyz(R: np.ndarray) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R).reshape(9))
    return q


def _origin(el: ET.Element | None) -> tuple[np.ndarray, np.ndarray]:
    if el is None:
        return np.zeros(3), np.eye(3)
    return _floats(el.get("xyz"), 3), np.asarray(rotation_from_rpy(*_floats(el.get("rpy"), 3)))


@dataclasses.dataclass
class RobotSimModel:
    """The compiled model and the names and indices the simulation needs."""

    model: mujoco.MjModel
    joint_names: list[str]
    foot_names: list[str]
    foot_geoms: list[int]
    foot_sites: list[int]
    root_body: int
    qpos_joints: np.ndarray   #: qpos index of each joint, in joint_names order
    qvel_joints: np.ndarray
    sensor_slices: dict
    replaced_meshes: list[str]
    dropped_inertials: list[str]
    repaired_inertials: list[str]


def _readable_scene(spec) -> None:
    """What the eye needs and the physics never reads: a sky, a checker floor with a 0.5 m grid
    (distances and speeds can be read off a video), a light that casts shadows and a headlight."""
    sky = spec.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX, builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
                           width=512, height=512)
    sky.rgb1, sky.rgb2 = [0.42, 0.6, 0.8], [0.93, 0.95, 0.97]
    grid = spec.add_texture(name="floor_grid", type=mujoco.mjtTexture.mjTEXTURE_2D,
                            builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, width=512, height=512)
    grid.rgb1, grid.rgb2 = [0.82, 0.84, 0.86], [0.7, 0.73, 0.76]
    grid.mark, grid.markrgb = mujoco.mjtMark.mjMARK_EDGE, [0.45, 0.48, 0.52]
    mat = spec.add_material(name="floor_grid")
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "floor_grid"
    mat.texrepeat = [1.0, 1.0]  # one checker square per texture: texuniform, 1 m per repeat
    mat.texuniform = True
    mat.reflectance = 0.05
    spec.worldbody.add_light(pos=[1.0, -1.0, 5.0], dir=[-0.2, 0.2, -1.0], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
                             castshadow=True, diffuse=[0.7, 0.7, 0.7], specular=[0.2, 0.2, 0.2])
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.35, 0.35, 0.35]
    spec.visual.quality.shadowsize = 4096


def build_spec(urdf_path: str | Path, joint_names: list[str], foot_names: list[str],
               options: SimModelOptions | None = None) -> tuple[mujoco.MjSpec, dict]:
    """The MjSpec of the robot on a floor, and a report of the repairs made."""
    opt = options or SimModelOptions()
    root_xml = ET.parse(str(urdf_path)).getroot()
    links = {l.get("name"): l for l in root_xml.findall("link")}
    joints = root_xml.findall("joint")
    children: dict[str, list[ET.Element]] = {}
    child_links = set()
    for j in joints:
        parent = j.find("parent").get("link")
        child = j.find("child").get("link")
        children.setdefault(parent, []).append(j)
        child_links.add(child)
    roots = [n for n in links if n not in child_links]
    if len(roots) != 1:
        raise ModelError(f"URDF {urdf_path}: expected one root link, got {roots}")
    masses = {}
    for name, link in links.items():
        m = link.find("inertial/mass")
        masses[name] = float(m.get("value")) if m is not None else 0.0
    trunk = max(masses, key=masses.get)

    spec = mujoco.MjSpec()
    spec.modelname = root_xml.get("name", "robot")
    spec.option.timestep = opt.timestep
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
    spec.compiler.fusestatic = True
    spec.compiler.autolimits = True
    spec.compiler.degree = False  # URDF angles are radians
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    report = {"replaced_meshes": [], "dropped_inertials": [], "repaired_inertials": [], "visual_meshes": 0}

    if opt.floor:
        floor = spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[0, 0, 0.05])
        floor.friction = [opt.friction, 0.005, 0.0001]
        floor.contype = 0
        floor.conaffinity = 1
        _readable_scene(spec)
        floor.material = "floor_grid"
        floor.rgba = [1.0, 1.0, 1.0, 1.0]

    found_joints = []

    def add_link(body, name: str):
        link = links[name]
        inertial = link.find("inertial")
        if inertial is not None:
            mass = float(inertial.find("mass").get("value"))
            pos, R = _origin(inertial.find("origin"))
            ie = inertial.find("inertia")
            I = np.array([
                [float(ie.get("ixx", 0)), float(ie.get("ixy", 0)), float(ie.get("ixz", 0))],
                [float(ie.get("ixy", 0)), float(ie.get("iyy", 0)), float(ie.get("iyz", 0))],
                [float(ie.get("ixz", 0)), float(ie.get("iyz", 0)), float(ie.get("izz", 0))],
            ])
            I = R @ I @ R.T
            w, V = np.linalg.eigh(I)
            if mass < 1e-4:
                report["dropped_inertials"].append(name)
            else:
                if w.min() <= 1e-9 or 2 * w.max() > w.sum() + 1e-12:
                    # Not positive definite, or principal moments that no body has (A + B < C):
                    # the nearest tensor with moments >= 1e-8 that satisfies the inequality.
                    w = np.maximum(w, 1e-8)
                    w[np.argmax(w)] = min(w.max(), w.sum() - w.max())
                    I = V @ np.diag(w) @ V.T
                    report["repaired_inertials"].append(name)
                body.explicitinertial = True
                body.mass = mass
                body.ipos = pos
                body.fullinertia = [I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]
        for c in link.findall("collision"):
            pos, R = _origin(c.find("origin"))
            g = c.find("geometry")
            shape = g[0] if len(g) else None
            if shape is None:
                continue
            geom = None
            if shape.tag == "box":
                geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=0.5 * _floats(shape.get("size"), 3))
            elif shape.tag == "cylinder":
                geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                                     size=[float(shape.get("radius")), 0.5 * float(shape.get("length")), 0])
            elif shape.tag == "sphere":
                geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[float(shape.get("radius")), 0, 0])
            elif shape.tag == "mesh":
                report["replaced_meshes"].append(name)
                _mesh_substitute(body, name, link, children.get(name, []), opt, name == trunk)
                continue
            if geom is not None:
                geom.pos = pos
                geom.quat = _quat_wxyz(R)
                _robot_geom(geom, opt)
        if opt.visual_meshes:
            _add_visuals(spec, body, link, Path(urdf_path), report)
        if name in foot_names:
            body.add_site(name=f"{name}_site", size=[0.01, 0, 0])
            has_sphere = any(
                c.find("geometry") is not None and len(c.find("geometry")) and c.find("geometry")[0].tag == "sphere"
                for c in link.findall("collision")
            )
            if not has_sphere:
                r = opt.foot_radius or 0.02
                geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[r, 0, 0])
                _robot_geom(geom, opt)
            # The foot's sphere is named so contacts can be attributed to it.
            for geom in body.geoms:
                if geom.type == mujoco.mjtGeom.mjGEOM_SPHERE and not geom.name:
                    geom.name = f"{name}_geom"
                    geom.friction = [opt.friction, 0.005, 0.0001]
                    geom.rgba = [0.15, 0.15, 0.15, 1]
                    break
        for j in children.get(name, []):
            child = j.find("child").get("link")
            pos, R = _origin(j.find("origin"))
            cb = body.add_body(name=child, pos=pos, quat=_quat_wxyz(R))
            jtype = j.get("type")
            if jtype in ("revolute", "continuous", "prismatic"):
                jn = j.get("name")
                joint = cb.add_joint(name=jn)
                joint.type = mujoco.mjtJoint.mjJNT_SLIDE if jtype == "prismatic" else mujoco.mjtJoint.mjJNT_HINGE
                joint.axis = _floats(j.find("axis").get("xyz") if j.find("axis") is not None else "1 0 0", 3)
                lim = j.find("limit")
                if lim is not None and jtype != "continuous" and lim.get("lower") is not None:
                    joint.range = [float(lim.get("lower")), float(lim.get("upper"))]
                    joint.limited = mujoco.mjtLimited.mjLIMITED_TRUE
                dyn = j.find("dynamics")
                damping = float(dyn.get("damping", 0.0)) if dyn is not None else 0.0
                friction = float(dyn.get("friction", 0.0)) if dyn is not None else 0.0
                joint.damping = [damping + opt.extra_damping, 0.0, 0.0]
                joint.frictionloss = friction
                joint.armature = opt.armature.get(jn, 0.0) if isinstance(opt.armature, dict) else opt.armature
                effort = float(lim.get("effort", 0.0)) if lim is not None else 0.0
                if opt.effort_limits and jn in opt.effort_limits:
                    effort = opt.effort_limits[jn]
                found_joints.append((jn, effort))
            elif jtype != "fixed":
                raise ModelError(f"URDF {urdf_path}: joint type {jtype!r} of {j.get('name')} is not supported")
            add_link(cb, child)

    root = spec.worldbody.add_body(name=roots[0], pos=[0, 0, 1.0])
    root.add_freejoint(name="root")
    root.add_site(name="imu", size=[0.01, 0, 0])
    add_link(root, roots[0])

    names = [n for n, _ in found_joints]
    missing = [n for n in joint_names if n not in names]
    if missing:
        raise ModelError(f"URDF {urdf_path}: joints {missing} not found")
    effort = dict(found_joints)
    for jn in joint_names:
        act = spec.add_actuator(name=f"{jn}_motor", target=jn, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.gainprm[0] = 1.0
        lim = effort[jn]
        if lim > 0:
            act.ctrlrange = [-lim, lim]
            act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
            act.forcerange = [-lim, lim]
            act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    # Sensors, in one contiguous block: the IMU, encoders, torques.
    spec.add_sensor(name="imu_quat", type=mujoco.mjtSensor.mjSENS_FRAMEQUAT,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname="imu")
    spec.add_sensor(name="imu_gyro", type=mujoco.mjtSensor.mjSENS_GYRO,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname="imu")
    spec.add_sensor(name="imu_accel", type=mujoco.mjtSensor.mjSENS_ACCELEROMETER,
                    objtype=mujoco.mjtObj.mjOBJ_SITE, objname="imu")
    for jn in joint_names:
        spec.add_sensor(name=f"{jn}_pos", type=mujoco.mjtSensor.mjSENS_JOINTPOS,
                        objtype=mujoco.mjtObj.mjOBJ_JOINT, objname=jn)
    for jn in joint_names:
        spec.add_sensor(name=f"{jn}_vel", type=mujoco.mjtSensor.mjSENS_JOINTVEL,
                        objtype=mujoco.mjtObj.mjOBJ_JOINT, objname=jn)
    for jn in joint_names:
        spec.add_sensor(name=f"{jn}_tau", type=mujoco.mjtSensor.mjSENS_ACTUATORFRC,
                        objtype=mujoco.mjtObj.mjOBJ_ACTUATOR, objname=f"{jn}_motor")
    report["joint_names"] = list(joint_names)
    return spec, report


def _add_visuals(spec, body, link, urdf_path: Path, report: dict) -> None:
    """The link's <visual> meshes as geoms that are drawn and never collide (group 2)."""
    from legato.sim.meshes import mesh_file, resolve_mesh

    added = 0
    for v in link.findall("visual"):
        g = v.find("geometry")
        shape = g[0] if g is not None and len(g) else None
        if shape is None or shape.tag != "mesh":
            continue
        src = resolve_mesh(shape.get("filename", ""), urdf_path)
        f = mesh_file(src) if src is not None else None
        if f is None:
            continue
        mesh_name = f"vis_{report['visual_meshes']}"
        m = spec.add_mesh(name=mesh_name, file=str(f))
        m.scale = _floats(shape.get("scale") or "1 1 1", 3)
        pos, R = _origin(v.find("origin"))
        geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh_name, pos=pos, quat=_quat_wxyz(R))
        geom.contype = geom.conaffinity = 0
        geom.group = 2
        geom.mass = 0.0
        color = v.find("material/color")
        geom.rgba = _floats(color.get("rgba"), 4) if color is not None else [0.35, 0.37, 0.4, 1.0]
        report["visual_meshes"] += 1
        added += 1
    if added:
        for geom in body.geoms:
            if geom.contype == 1:
                geom.group = 3  # collision geoms: hidden where the meshes are drawn


def _robot_geom(geom, opt: SimModelOptions) -> None:
    # The robot collides with the world, never with itself.
    geom.contype = 1
    geom.conaffinity = 0
    geom.friction = [opt.friction, 0.005, 0.0001]
    geom.rgba = [0.55, 0.6, 0.68, 1]


def _mesh_substitute(body, name, link, child_joints, opt: SimModelOptions, is_trunk: bool) -> None:
    inertial = link.find("inertial")
    if is_trunk and inertial is not None:
        # The box with the same principal moments as the link's inertia (uniform density).
        mass = float(inertial.find("mass").get("value"))
        ie = inertial.find("inertia")
        I = np.array([float(ie.get(k, 0)) for k in ("ixx", "iyy", "izz")])
        sq = np.maximum(6.0 / mass * (I.sum() - 2 * I), 1e-4)
        half = 0.5 * np.sqrt(sq)
        pos, _ = _origin(inertial.find("origin"))
        # No longer or wider than the hips (mass concentrated at the ends inflates the box).
        hips = [np.abs(_origin(j.find("origin"))[0]) for j in child_joints]
        if hips:
            extent = np.max(hips, axis=0) + opt.limb_radius
            half[:2] = np.minimum(half[:2], np.maximum(extent[:2], 0.05))
        geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=half, pos=pos)
        _robot_geom(geom, opt)
        return
    ends = []
    for j in child_joints:
        p, _ = _origin(j.find("origin"))
        if np.linalg.norm(p) > 1e-3:
            ends.append(p)
    if not ends:
        geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[opt.limb_radius, 0, 0])
        _robot_geom(geom, opt)
        return
    for p in ends:
        geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[opt.limb_radius, 0, 0],
                             fromto=[0, 0, 0, *p])
        _robot_geom(geom, opt)


def build_model(urdf_path: str | Path, joint_names: list[str], foot_names: list[str],
                options: SimModelOptions | None = None, spec_hook=None) -> RobotSimModel:
    """Compiles the spec; `spec_hook(spec)` may add terrain or bodies before compiling."""
    spec, report = build_spec(urdf_path, joint_names, foot_names, options)
    if spec_hook is not None:
        spec_hook(spec)
    model = spec.compile()
    n = len(joint_names)
    jids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in joint_names]
    foot_geoms = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"{f}_geom") for f in foot_names]
    foot_sites = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"{f}_site") for f in foot_names]
    if min(foot_geoms) < 0 or min(foot_sites) < 0:
        raise ModelError(f"feet {foot_names} have no sphere or site in the MuJoCo model")
    root_body = int(model.jnt_bodyid[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "root")])
    adr = model.sensor_adr
    sid = lambda name: mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)  # noqa: E731
    slices = {
        "quat": slice(adr[sid("imu_quat")], adr[sid("imu_quat")] + 4),
        "gyro": slice(adr[sid("imu_gyro")], adr[sid("imu_gyro")] + 3),
        "accel": slice(adr[sid("imu_accel")], adr[sid("imu_accel")] + 3),
        "q": slice(adr[sid(f"{joint_names[0]}_pos")], adr[sid(f"{joint_names[0]}_pos")] + n),
        "dq": slice(adr[sid(f"{joint_names[0]}_vel")], adr[sid(f"{joint_names[0]}_vel")] + n),
        "tau": slice(adr[sid(f"{joint_names[0]}_tau")], adr[sid(f"{joint_names[0]}_tau")] + n),
    }
    return RobotSimModel(
        model=model,
        joint_names=list(joint_names),
        foot_names=list(foot_names),
        foot_geoms=foot_geoms,
        foot_sites=foot_sites,
        root_body=root_body,
        qpos_joints=np.array([model.jnt_qposadr[j] for j in jids]),
        qvel_joints=np.array([model.jnt_dofadr[j] for j in jids]),
        sensor_slices=slices,
        replaced_meshes=report["replaced_meshes"],
        dropped_inertials=report["dropped_inertials"],
        repaired_inertials=report["repaired_inertials"],
    )
