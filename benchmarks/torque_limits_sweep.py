"""Clipped torques against the torque limits in the QP, on many samples: lateral kicks at 16 gait
phases, 3 ms of actuation delay under 6 noise seeds, payloads of +50 and +75 % of the mass under 3
noise seeds (trot 0.3 m/s, 20 s), forward trots at 0.45 to 0.75 of the envelope's top speed (7 speeds,
3 noise seeds, 10 s), the 8 posture commands of the envelope.

    python benchmarks/torque_limits_sweep.py [--variants default clip limits limits:1.3 release:0.3 saturation:0.2]
        [--checks kick delay payload speed posture] [--robots hyq anymal_c] [--workers 2]

Variants: `default`, the shipped profile; `clip`, without its saturation trigger and release (the QP
unbounded below torque_limits_speed, its torques clipped to the URDF's efforts);
`limits[:s]`, the limits in every QP at s times the efforts (`torque_limits = true`; s > 1
leaves the simulated actuators, which saturate at the efforts, to clip the rest); `release:e`,
the limits in the QP, released after a push (`torque_limits_release_error = e` m/s);
`saturation:f[:h[:t]]`, the limits engaged while the output saturates on more than a fraction f of
the ticks (`torque_limits_saturation = f`, held h s, 2 by default, after it falls to f/2; filter
time t s, 1 by default); joined by `+`,
`saturation:f[:h]+release:e` is both; `set:KEY=VALUE[,KEY=VALUE]`, the shipped profile with those
LocomotionParameters. Prints, per
check, robot, stack and variant, how many runs fell.
"""
from __future__ import annotations

import argparse
import collections
from concurrent.futures import ProcessPoolExecutor


def controller(robot: str, stack: str, variant: str):
    import numpy as np

    import legato.locomotion as loco

    kind, _, value = variant.partition(":")
    if kind == "default":
        return loco.make_locomotion(robot, stack=stack)
    if kind == "set":  # the shipped profile with parameters set: set:KEY=VALUE[,KEY=VALUE]
        from legato.cli import _setting  # `legato run --set`'s parser

        return loco.make_locomotion(robot, stack=stack, **dict(_setting(item) for item in value.split(",")))
    off = {"torque_limits_saturation": 0.0, "torque_limits_release_error": 0.0}  # the profile's, undone
    if kind == "clip":
        return loco.make_locomotion(robot, stack=stack, **off)
    if kind in ("saturation", "release"):
        kwargs = dict(off)
        for part in variant.split("+"):  # e.g. saturation:0.2:2+release:0.5
            kind, _, value = part.partition(":")
            if kind == "saturation":
                frac, hold, tau = (value.split(":") + ["", ""])[:3]
                kwargs.update(torque_limits_saturation=float(frac), torque_limits_saturation_hold=float(hold or 2.0),
                              torque_limits_saturation_time=float(tau or 1.0))
            elif kind == "release":
                kwargs.update(torque_limits_release_error=float(value))
                if "saturation" not in variant:
                    kwargs["torque_limits"] = True
            else:
                raise SystemExit(f"unknown part {part!r} of {variant!r}: saturation or release")
        return loco.make_locomotion(robot, stack=stack, **kwargs)
    if kind != "limits":
        raise SystemExit(f"unknown variant {variant!r}: default, clip, limits[:scale], release:error, "
                         "saturation:fraction[:hold] or set:KEY=VALUE")
    scale = float(value or 1.0)
    real = loco.load_robot

    def scaled(r):
        model, profile = real(r)
        model.set_joint_torque_limit(np.asarray(model.joint_torque_limit) * scale)
        return model, profile

    loco.load_robot = scaled  # the controller's model only; the plant keeps the URDF's efforts
    try:
        return loco.make_locomotion(robot, stack=stack, torque_limits=True, **off)
    finally:
        loco.load_robot = real


def run(job) -> tuple:
    kind, robot, stack, variant, x = job
    from legato.sim.plant import PlantOptions
    from legato.sim.runner import CommandPoint, CommandSchedule, Disturbance, SensorNoise, Simulation

    ctrl = controller(robot, stack, variant)
    cycle = ctrl.gait.cycle_time
    if kind == "kick":
        dv, phase = x
        log = Simulation(robot, ctrl).run(8.0 + cycle, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.5)]),
                                          disturbances=[Disturbance(t=4.0 + phase * cycle, velocity=(0.0, dv, 0.0))])
    elif kind == "delay":
        ms, seed = x
        sim = Simulation(robot, ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model),
                         plant=PlantOptions(actuation_delay=ms / 1000.0))
        log = sim.run(10.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.5)]))
    elif kind == "speed":
        vx, seed = x
        sim = Simulation(robot, ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model))
        log = sim.run(10.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=vx)]))
    elif kind == "payload":
        fraction, seed = x
        sim = Simulation(robot, ctrl, seed=seed, noise=SensorNoise.realistic(ctrl.model),
                         plant=PlantOptions(payload_kg=fraction * ctrl.model.total_mass))
        log = sim.run(20.0, CommandSchedule([CommandPoint(t=0.0, gait="trot", walk=True, vx=0.3)]))
    else:
        roll, pitch, (vx, vy, wz) = x
        h = ctrl.parameters.nominal_height - 0.05
        log = Simulation(robot, ctrl, seed=7001).run(12.0, CommandSchedule([CommandPoint(
            t=0.0, gait="trot", walk=True, height=h, roll=roll, pitch=pitch, vx=vx, vy=vy, yaw_rate=wz)]))
    s = log.summary
    return kind, robot, stack, variant, x, bool(s["fell"] or s.get("failed"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variants", nargs="+", default=["default", "clip", "limits"])
    ap.add_argument("--checks", nargs="+", default=["kick", "delay", "payload", "speed", "posture"])
    ap.add_argument("--robots", nargs="+", default=["hyq", "anymal_c"])
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    jobs = []
    for variant in args.variants:
        for robot, kicks in (("hyq", (0.8, 1.0)), ("anymal_c", (0.6, 0.8))):
            if robot not in args.robots:
                continue
            for stack in ("S1", "S3"):
                jobs += [("kick", robot, stack, variant, (dv, k / 16)) for dv in kicks for k in range(16)]
                jobs += [("delay", robot, stack, variant, (3, seed)) for seed in range(6)]
                jobs += [("payload", robot, stack, variant, (f, seed)) for f in (0.5, 0.75) for seed in range(3)]
                top = {"hyq": 1.0, "anymal_c": 0.8}[robot]
                jobs += [("speed", robot, stack, variant, (round(top * k / 20, 3), seed)) for k in range(9, 16)
                         for seed in range(3)]
                jobs += [("posture", robot, stack, variant, (r, p, tw)) for r in (-0.1, 0.1) for p in (-0.1, 0.1)
                         for tw in ((0.3, 0.0, 0.2), (0.0, 0.2, -0.3))]
    jobs = [j for j in jobs if j[0] in args.checks]
    falls, total = collections.Counter(), collections.Counter()
    with ProcessPoolExecutor(args.workers) as ex:
        for kind, robot, stack, variant, x, fell in ex.map(run, jobs, chunksize=4):
            key = (f"kick {x[0]} m/s" if kind == "kick" else "delay 3 ms" if kind == "delay"
                   else f"payload +{x[0]:.0%}" if kind == "payload"
                   else "trot at 0.45-0.75 x top speed" if kind == "speed" else kind, robot, stack)
            total[key, variant] += 1
            falls[key, variant] += fell
    print("| check | robot | stack | " + " | ".join(args.variants) + " |")
    print("|---|---|---|" + "---|" * len(args.variants))
    for key in sorted({k for k, _ in total}):
        print(f"| {' | '.join(key)} | " + " | ".join(f"{falls[key, v]} of {total[key, v]}" for v in args.variants) + " |")


if __name__ == "__main__":
    main()
