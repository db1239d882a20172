"""``legato robot init``: a robot profile generated from a URDF (and optionally an SRDF).

Every value is derived, and the profile says how beside it:

* the legs and feet from the kinematic tree (or the SRDF), ordered LF, RF, LH, RH by the hips;
* the nominal posture by inverse kinematics: each foot under its hip-flexion joint, in the leg's
  plane, at 0.8 of the leg length below it (ANYmal C stands at 0.80, HyQ at 0.72), the knees bent
  the way the joint limits allow (or the SRDF's standing posture bends them), else towards the
  body's centre as on HyQ, ANYmal and Solo; then all feet shifted so that their centroid lies
  under the centre of mass;
* the rest posture: knees folded to 2.4 rad (or their limit), each foot under its hip;
* everything else scaled from the reference robot, ANYmal C (its shipped profile, tuned on many
  seeds), by dynamic similarity with s = L / L_ref (L: thigh + shank): lengths x s, times and
  gait cycles x sqrt(s) (Froude similarity), speeds x sqrt(s), acceleration gains x 1/s and
  their damping x 1/sqrt(s), joint impedances (swing) also x the leg inertia ratio, forces
  (contact threshold, normal force bounds) x the weight ratio, armature x the knee's inertia ratio;
* torque and velocity limits: the URDF's (a profile value overrides placeholders).
"""
from __future__ import annotations

import dataclasses
import math
import os
from pathlib import Path

import numpy as np

from legato.errors import ModelError
from legato.robots.discover import find_feet, srdf_states
from legato.robots.geometry import Quadruped

__all__ = ["generate_profile", "GeneratedProfile", "REFERENCE_ROBOT"]

REFERENCE_ROBOT = "anymal_c"
#: Vertical distance of a foot below its hip-flexion joint in the nominal posture, over L.
STANDING_EXTENSION = 0.8
#: The walking height command below the nominal posture's height, over L (ANYmal C: 0.049).
WALKING_CROUCH = 0.05
REST_KNEE = 2.4  #: [rad] folded knee (ANYmal C 2.4, HyQ 2.35)


@dataclasses.dataclass
class Entry:
    key: str
    value: object
    comment: str = ""


@dataclasses.dataclass
class GeneratedProfile:
    name: str
    top: list[Entry]
    tables: dict[str, list[Entry]]   #: "locomotion", "gains", "gaits.trot", ..., "simulation"
    header: list[str]

    def value(self, table: str, key: str):
        entries = self.top if table == "" else self.tables[table]
        return next(e.value for e in entries if e.key == key)

    def to_toml(self) -> str:
        lines = [f"# {h}" if h else "#" for h in self.header]
        lines.append("")
        lines += _entries(self.top)
        for table, entries in self.tables.items():
            lines += ["", f"[{table}]"] + _entries(entries)
        return "\n".join(lines) + "\n"


def _fmt(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    x = float(v)
    if x == 0.0:
        return "0.0"
    digits = 4 - int(math.floor(math.log10(abs(x))))
    text = f"{round(x, max(digits, 0)):.{max(digits, 1)}f}".rstrip("0")
    return text + "0" if text.endswith(".") else text


def _entries(entries: list[Entry]) -> list[str]:
    out = []
    for e in entries:
        line = f"{e.key} = {_fmt(e.value)}"
        if e.comment:
            out.append(f"# {e.comment}")
        out.append(line)
    return out


def _reference():
    """The reference robot's profile (joints in its model's order), geometry and nominal posture."""
    from legato.robots import load_robot

    _, p = load_robot(REFERENCE_ROBOT, check=False)
    return p, Quadruped(p.urdf, p.feet), p.nominal_posture


def _knee_signs(robot: Quadruped, seed: np.ndarray | None) -> list[float]:
    """Per leg, the sign of the knee joint's flexion: what the limits allow, else the SRDF's
    standing posture, else knees pointing to the body's centre."""
    signs = []
    for i, leg in enumerate(robot.legs):
        k = leg.q_index[2]
        lo, hi = robot.lower[k], robot.upper[k]
        if hi <= 0.2:
            signs.append(-1.0)
            continue
        if lo >= -0.2:
            signs.append(1.0)
            continue
        if seed is not None and abs(seed[k]) > 0.2:
            signs.append(float(np.sign(seed[k])))
            continue
        best = None
        for s in (-1.0, 1.0):
            q = np.zeros(robot.n)
            q[leg.q_index[1]], q[k] = -0.6 * s, 1.2 * s
            hip, _, knee = robot.joint_positions(q, i)
            foot = robot.feet_base(q)[i]
            inward = (knee[0] - 0.5 * (hip[0] + foot[0])) * -np.sign(leg.hip[0])
            if best is None or inward > best[0]:
                best = (inward, s)
        signs.append(best[1])
    return signs


def _posture(robot: Quadruped, signs, seed: np.ndarray | None) -> tuple[np.ndarray, float]:
    """Nominal posture: feet under the hip-flexion joints at STANDING_EXTENSION L, centroid under the CoM."""
    q = np.zeros(robot.n) if seed is None else seed.copy()
    # Joints outside the legs (an arm): the SRDF's state, else 0, or mid-range where 0 is outside.
    mid = 0.5 * (robot.lower + robot.upper)
    q = np.where((q < robot.lower) | (q > robot.upper), mid, q)
    for i, leg in enumerate(robot.legs):  # a bent start on the chosen side
        hfe, kfe = leg.q_index[1], leg.q_index[2]
        q[leg.q_index[0]] = 0.0
        q[kfe] = float(np.clip(signs[i] * 1.2, robot.lower[kfe], robot.upper[kfe]))
        q[hfe] = float(np.clip(-0.5 * q[kfe], robot.lower[hfe], robot.upper[hfe]))
    shift = np.zeros(2)
    for _ in range(4):
        for i, leg in enumerate(robot.legs):
            flex = robot.joint_positions(q, i)[1]
            plane = q.copy()
            plane[leg.q_index[0]] = 0.0
            y_plane = robot.feet_base(plane)[i][1]
            target = np.array([flex[0] + shift[0], y_plane + shift[1], flex[2] - STANDING_EXTENSION * leg.length])
            q, err = robot.leg_ik(q, i, target)
            if err > 1e-3:
                raise ModelError(f"leg {leg.foot}: the nominal foot position {np.round(target, 3).tolist()} "
                                 f"is out of reach (residual {err:.3f} m) within the joint limits")
        feet = robot.feet_base(q)
        com = robot.com_base(q)
        shift += com[:2] - feet[:, :2].mean(axis=0)
    height = -float(robot.feet_base(q)[:, 2].mean())
    return q, height


def _trunk_bottom(urdf: Path, robot: Quadruped, foot_radius: float, limb_radius: float) -> float | None:
    """The lowest point of the trunk's collision geometry in B [m] (as the simulation builds it),
    or None without MuJoCo."""
    try:
        import mujoco

        from legato.sim.urdf_to_mjspec import SimModelOptions, build_model
    except ImportError:
        return None
    feet = [leg.foot for leg in robot.legs]
    sim = build_model(urdf, robot.joint_names, feet, SimModelOptions(foot_radius=foot_radius, limb_radius=limb_radius,
                                                                     floor=False))
    m = sim.model
    d = mujoco.MjData(m)
    d.qpos[:] = 0.0
    d.qpos[3] = 1.0
    mujoco.mj_kinematics(m, d)
    z0 = d.xpos[sim.root_body][2]
    lows = []
    for g in range(m.ngeom):
        if m.geom_bodyid[g] != sim.root_body or m.geom_contype[g] == 0:
            continue
        centre, half = m.geom_aabb[g][:3], m.geom_aabb[g][3:]
        R = d.geom_xmat[g].reshape(3, 3)
        zc = d.geom_xpos[g][2] + R[2] @ centre
        lows.append(zc - np.abs(R[2]) @ half - z0)
    return float(min(lows)) if lows else None


def _fold(robot: Quadruped, q: np.ndarray, i: int, knee: float, nominal: np.ndarray) -> tuple[float, float]:
    """(hip angle, foot z in B) with the knee at `knee` and the foot under the hip-flexion joint."""
    leg = robot.legs[i]
    hfe, kfe = leg.q_index[1], leg.q_index[2]
    q[kfe] = knee
    # Near the nominal hip angle: wide limits (ANYmal's +-9.42 rad) would allow turns of 2 pi.
    grid = np.linspace(max(robot.lower[hfe], nominal[hfe] - 2.0), min(robot.upper[hfe], nominal[hfe] + 2.0), 401)
    best = None
    for v in grid:
        q[hfe] = v
        flex = robot.joint_positions(q, i)[1]
        foot = robot.feet_base(q)[i]
        if foot[2] > flex[2]:
            continue  # the foot must stay below its hip
        cost = abs(foot[0] - flex[0])
        if best is None or cost < best[0]:
            best = (cost, v, foot[2])
    if best is None:
        raise ModelError(f"leg {leg.foot}: no folded posture within the joint limits keeps the foot below the hip")
    q[hfe] = best[1]
    return best[1], best[2]


def _rest(robot: Quadruped, nominal: np.ndarray, signs, trunk_bottom: float | None, foot_radius: float) -> np.ndarray:
    """Lying posture: each foot under its hip, the knee folded REST_KNEE or, where the trunk
    is shallower than that folded leg, further (to its limit, at most 2.95 rad) until the foot
    is no lower than the trunk's bottom: the robot then lies on its trunk, not on four folded
    legs that give way as soon as it is released (a 2.5 kg Solo-12 splays them flat)."""
    q = nominal.copy()
    ground = None if trunk_bottom is None else trunk_bottom + foot_radius
    for i, leg in enumerate(robot.legs):
        kfe = leg.q_index[2]
        limit = abs(robot.upper[kfe] if signs[i] > 0 else robot.lower[kfe]) - 0.05
        deepest = min(limit, 2.95)
        folds = [min(REST_KNEE, limit)]
        if ground is not None:
            folds += list(np.arange(folds[0] + 0.05, deepest + 1e-9, 0.05))
        for k in folds:
            _, z = _fold(robot, q, i, signs[i] * k, nominal)
            if ground is None or z >= ground - 0.005:
                break
    return q


def _urdf_armature(urdf: Path, joints: list[str]) -> list[float] | None:
    """Rotor inertia from the URDF where every actuated joint gives one: an `armature` attribute of
    the joint or of its <dynamics> element (MuJoCo's URDF extension), or None."""
    import xml.etree.ElementTree as ET

    values = {}
    for j in ET.parse(urdf).getroot().iter("joint"):
        dyn = j.find("dynamics")
        v = j.get("armature") or (dyn.get("armature") if dyn is not None else None)
        if v is not None:
            values[j.get("name")] = float(v)
    if not all(n in values for n in joints):
        return None
    return [values[n] for n in joints]


def _rounded(v, nd=4):
    return [round(float(x), nd) for x in v]


def generate_profile(urdf: str | Path, srdf: str | Path | None = None, name: str | None = None,
                     feet: list[str] | None = None, profile_dir: str | Path | None = None) -> GeneratedProfile:
    """A profile for the quadruped of `urdf`; `profile_dir`: where the file will be written
    (the URDF path is stored relative to it, or as a package of example-robot-data)."""
    from legato.robots import robots_dir

    urdf = Path(urdf).resolve()
    if not urdf.is_file():
        raise ModelError(f"no URDF at {urdf}")
    if srdf is not None and not Path(srdf).is_file():
        raise ModelError(f"no SRDF at {srdf}")
    feet = list(feet) if feet else find_feet(urdf, srdf)
    robot = Quadruped(urdf, feet)
    name = name or urdf.stem
    seed = None
    seed_note = "no SRDF"
    if srdf is not None:
        states = srdf_states(srdf)
        for key in ("standing", "stand", "home", "default", "neutral"):
            state = next((v for k, v in states.items() if k.lower() == key), None)
            if state and all(j in state for j in robot.joint_names):
                seed = np.array([state[j] for j in robot.joint_names])
                seed_note = f"the SRDF's {key!r} state bends the knees"
                break
    signs = _knee_signs(robot, seed)
    nominal, height = _posture(robot, signs, seed)
    ref, ref_robot, ref_posture = _reference()
    s = robot.leg_length / ref_robot.leg_length
    foot_radius, limb_radius = 0.02 * s, 0.03 * s
    trunk = _trunk_bottom(urdf, robot, foot_radius, limb_radius)
    rest = _rest(robot, nominal, signs, trunk, foot_radius)
    rs = math.sqrt(s)
    w = robot.weight / ref_robot.weight
    inertia = robot.leg_inertia(nominal).mean(axis=0)
    ref_inertia = ref_robot.leg_inertia(ref_posture).mean(axis=0)
    ir = inertia / ref_inertia
    loco, gains = ref.locomotion, ref.gains
    com = robot.com_base(nominal)
    sim_ref = ref.simulation

    rel = None
    try:
        rel = urdf.relative_to(robots_dir().resolve())
    except (ValueError, ModelError):
        pass
    top = [Entry("name", name)]
    if rel is not None:
        top += [Entry("urdf_package", rel.parts[0], "example-robot-data's folder"),
                Entry("urdf_path", str(Path(*rel.parts[1:])))]
    else:
        path = os.path.relpath(urdf, Path(profile_dir).resolve()) if profile_dir is not None else str(urdf)
        top.append(Entry("urdf_path", path, "relative to this file" if not Path(path).is_absolute() else ""))
    top += [
        Entry("feet", feet, "LF, RF, LH, RH, ordered by the hips' positions "
              + ("(the SRDF's end effectors / leg groups)" if srdf else "(the kinematic tree's leaf chains)")),
        Entry("joints", robot.joint_names, "the URDF's order; postures follow it"),
        Entry("nominal_posture", _rounded(nominal),
              f"[rad] IK: feet {STANDING_EXTENSION} L = {STANDING_EXTENSION * robot.leg_length:.3f} m under the "
              f"hip-flexion joints, centroid under the CoM ({_fmt(com[0])}, {_fmt(com[1])}) m; knees: "
              + ("the joint limits" if all(robot.upper[leg.q_index[2]] <= 0.2 or robot.lower[leg.q_index[2]] >= -0.2
                                            for leg in robot.legs) else seed_note if seed is not None
                 else "towards the body's centre")),
        Entry("rest_posture", _rounded(rest), f"[rad] feet under the hips, knees folded {REST_KNEE} rad or, to lie on the trunk "
              + ("" if trunk is None else f"(its bottom {trunk:.3f} m in B), ") + "up to 2.95 rad or their limit"),
        Entry("joint_acceleration_limit", ref.joint_acceleration_limit / s,
              f"[rad/s^2] {REFERENCE_ROBOT}'s {ref.joint_acceleration_limit:g} / s"),
        Entry("friction", ref.friction, "the controller's friction cones (Sec. 5)"),
    ]
    eff = robot.effort
    placeholder = eff.max() > 50.0 * robot.weight * robot.leg_length
    tau_stand = np.abs(robot.stance_torques(nominal)).max()
    header = [
        f"{name}: generated by `legato robot init {urdf.name}" + (f" --srdf {Path(srdf).name}`" if srdf else "`")
        + " (legato/robots/generate.py).",
        f"Mass {robot.mass:.2f} kg, leg length L = {robot.leg_length:.3f} m (thigh + shank); reference "
        f"{REFERENCE_ROBOT} ({ref_robot.mass:.1f} kg, L = {ref_robot.leg_length:.3f} m): s = L / L_ref = {s:.3f}, "
        f"weight ratio {w:.3f}, leg inertia ratio (HAA, HFE, KFE) {', '.join(f'{x:.3f}' for x in ir)}.",
        "Scaled values: lengths x s, times x sqrt(s), speeds x sqrt(s), acceleration gains x 1/s (damping x 1/sqrt(s)),",
        "joint impedances also x the inertia ratio, forces x the weight ratio (dynamic similarity, Froude number).",
        f"Torque and velocity limits: the URDF's (effort up to {eff.max():g} N m; standing needs {tau_stand:.1f} N m).",
    ]
    if placeholder:
        header.append(f"The URDF's effort limits ({eff.max():g} N m) look like placeholders (> 50 x weight x L); "
                      "set torque_limit to the actuators' own.")
    from legato.robots.schema import locomotion_fields
    d = locomotion_fields()
    f_min = float(loco.get("min_normal_force", d["min_normal_force"]))
    f_max = float(loco.get("max_normal_force", d["max_normal_force"]))
    loco_entries = [
        Entry("nominal_height", height - WALKING_CROUCH * robot.leg_length,
              f"[m] the nominal posture stands at {height:.3f} m; walking {WALKING_CROUCH} L lower, as {REFERENCE_ROBOT}"),
        Entry("contact_threshold", loco["contact_threshold"] * w,
              f"[N] {REFERENCE_ROBOT}'s {loco['contact_threshold']:g} N x the weight ratio "
              f"({loco['contact_threshold'] / ref_robot.weight:.3f} of the weight)"),
        Entry("min_normal_force", f_min * w, f"[N] {f_min:g} N x the weight ratio"),
        Entry("max_normal_force", f_max * w, f"[N] {f_max:g} N x the weight ratio"),
        Entry("step_height", loco["step_height"] * s, f"[m] {loco['step_height']:g} x s"),
        Entry("clik_gain", loco["clik_gain"] / rs, f"[1/s] {loco['clik_gain']:g} / sqrt(s)"),
        Entry("stand_up_time", loco["stand_up_time"] * rs, f"[s] {loco['stand_up_time']:g} x sqrt(s)"),
        Entry("idle_damping", True, "hold the lying robot with damping_kd before the stand-up (light legs splay "
              "flat unpowered: Solo-12 did)"),
    ]
    for key, kind in (("max_stride", "length"), ("max_stance_lag", "length"), ("foothold_feedback_max", "length"),
                      ("max_height_correction", "length"), ("load_time", "time"), ("stand_down_time", "time"),
                      ("foothold_feedback_gain", "time"), ("height_rate", "speed"), ("height_estimate_rate", "speed"),
                      ("velocity_consensus_gate", "speed"), ("max_command_speed", "speed"),
                      ("max_command_lateral_speed", "speed"), ("torque_limits_speed", "speed"),
                      ("torque_limits_release_error", "speed"), ("torque_limits_saturation_hold", "time"),
                      ("torque_limits_saturation", "fraction"),
                      ("max_command_yaw_rate", "rate_sqrt"), ("yaw_acceleration_limit", "rate"),
                      ("damping_kd", "impedance_d")):
        base = float(loco.get(key, d[key]))
        if not math.isfinite(base):
            continue  # no bound in the reference: none here either
        factor, how = {"fraction": (1.0, "(a fraction of the ticks)"), "length": (s, "x s"), "time": (rs, "x sqrt(s)"), "speed": (rs, "x sqrt(s)"),
                       "rate_sqrt": (1 / rs, "/ sqrt(s)"),
                       "rate": (1 / s, "/ s"), "impedance_d": (ir.mean() / rs, "x inertia ratio / sqrt(s)")}[kind]
        loco_entries.append(Entry(key, base * factor, f"{base:g} {how}"))
    gain_entries = [
        Entry("stance_kp", gains["stance_kp"] / s, f"[1/s^2] {gains['stance_kp']:g} / s"),
        Entry("stance_kd", gains["stance_kd"] / rs, f"[1/s] {gains['stance_kd']:g} / sqrt(s)"),
        Entry("swing_kp", gains["swing_kp"] * ir.mean() / s,
              f"[N m/rad] {gains['swing_kp']:g} x the mean inertia ratio / s"),
        Entry("swing_kd", [gains["swing_kd"][k] * ir[k] / rs for k in range(3)],
              f"[N m s/rad] {gains['swing_kd']} x each joint's inertia ratio / sqrt(s)"),
        Entry("orientation_kp", gains["orientation_kp"] / s, f"[1/s^2] {gains['orientation_kp']:g} / s"),
        Entry("orientation_kd", gains["orientation_kd"] / rs, f"[1/s] {gains['orientation_kd']:g} / sqrt(s)"),
    ]
    tables = {"locomotion": loco_entries}
    for gait, spec in ref.gaits.items():
        entries = [Entry("cycle_time", spec["cycle_time"] * rs, f"[s] {spec['cycle_time']:g} x sqrt(s)"),
                   Entry("duty_factor", spec["duty_factor"], f"{REFERENCE_ROBOT}'s")]
        if "max_speed" in spec:
            entries.append(Entry("max_speed", spec["max_speed"] * rs, f"[m/s] {spec['max_speed']:g} x sqrt(s)"))
        for key, unit in (("fast_speed", "m/s"), ("fast_from_speed", "m/s"), ("fast_cycle_time", "s")):
            if key in spec:
                entries.append(Entry(key, spec[key] * rs, f"[{unit}] {spec[key]:g} x sqrt(s)"))
        if "fast_duty_factor" in spec:
            entries.append(Entry("fast_duty_factor", spec["fast_duty_factor"], f"{REFERENCE_ROBOT}'s"))
        tables[f"gaits.{gait}"] = entries
    tables["gains"] = gain_entries
    arm_ref = float(sim_ref.get("armature", 0.0))
    urdf_armature = _urdf_armature(urdf, robot.joint_names)
    if urdf_armature is not None:
        armature = Entry("armature", urdf_armature, "[kg m^2] the URDF's (armature of each joint's <dynamics>)")
    else:
        armature = Entry("armature", arm_ref * ir[2], f"[kg m^2] {arm_ref:g} x the knee's inertia ratio (the URDF has none)")
    tables["simulation"] = [
        armature,
        Entry("friction", float(sim_ref.get("friction", 0.8)), "the floor's (Sec. 5)"),
        Entry("foot_radius", foot_radius, "[m] where the URDF has no sphere at a foot: 0.02 x s"),
        Entry("limb_radius", limb_radius, "[m] capsules for the links' meshes: 0.03 x s"),
    ]
    return GeneratedProfile(name=name, top=top, tables=tables, header=header)
