"""`legato robot init` and `legato robot check`: robot profiles from a URDF, and their checks."""

from __future__ import annotations

import sys
import warnings
from pathlib import Path


def init_command(args) -> int:
    from legato.errors import InvalidParameterError
    from legato.robots import load_robot
    from legato.robots.generate import generate_profile

    out = Path(args.output)
    if out.suffix != ".toml":
        raise InvalidParameterError(f"-o must name a .toml file, got {str(out)!r}")
    if out.exists() and not args.force:
        raise InvalidParameterError(f"{out} exists; give --force to overwrite it")
    feet = args.feet.split(",") if args.feet else None
    if feet is not None and len(feet) != 4:
        raise InvalidParameterError(f"--feet needs 4 frames (LF,RF,LH,RH), got {feet}")
    gen = generate_profile(args.urdf, args.srdf, name=args.name, feet=feet, profile_dir=out.parent)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(gen.to_toml())
    print(f"wrote {out}: feet {gen.value('', 'feet')}, nominal height {gen.value('locomotion', 'nominal_height'):.3f} m, "
          f"trot cycle {gen.value('gaits.trot', 'cycle_time'):.3f} s")
    return _report(lambda: load_robot(str(out)))


def check_command(args) -> int:
    from legato.robots import load_robot
    return _report(lambda: load_robot(args.profile))


def _report(load) -> int:
    """Loads (and so checks) a profile; prints its warnings and errors. 0: no error."""
    from legato.errors import LegatoError
    from legato.robots.checks import ProfileWarning, check_robot

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ProfileWarning)
        try:
            model, profile = load()
        except LegatoError as exc:
            print(f"FAILED: {exc}", file=sys.stderr)
            return 1
    for w in caught:
        if issubclass(w.category, ProfileWarning):
            print(f"warning: {w.message}")
    from legato.locomotion import envelope

    env = envelope(profile)
    for name, g in env["gaits"].items():
        lateral = f", sideways <= {g['lateral_speed']:.2f} m/s" if g["lateral_speed"] < g["speed"] else ""
        timing = f"cycle {g['cycle_time']:.3f} s, duty {g['duty_factor']:.2f}"
        if "fast" in g:
            f = g["fast"]
            timing += (f"; from {f['from_speed']:.2f} to {f['speed']:.2f} m/s to {f['cycle_time']:.3f} s, "
                       f"duty {f['duty_factor']:.2f}")
        print(f"envelope {name:6s} |v| + |yaw rate| x {env['hip_radius']:.3f} m <= {g['reach']:.2f} m/s, "
              f"|v| <= {g['speed']:.2f} m/s{lateral}, |yaw rate| <= {g['yaw_rate']:.2f} rad/s ({timing})")
    lo, hi = env["height"]
    print(f"envelope height {lo:.3f} to {hi:.3f} m (nominal {env['nominal_height']:.3f}), roll and pitch offsets "
          f"+-{env['tilt']:.2f} rad, step height {env['step_height'][0]:.3f} m (at most {env['step_height'][1]:.2f})")
    n = len(check_robot(model, profile))
    print(f"ok: {profile.name} ({model.total_mass:.2f} kg, {model.n_joints} joints, feet {list(profile.feet)}): "
          f"schema and physical checks passed" + (f", {n} warning(s)" if n else ""))
    return 0
