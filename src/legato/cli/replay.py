"""`legato replay RUN [RUN ...] [--video OUT.mp4] [--viewer] [--web]`: renders saved runs."""
from __future__ import annotations

import os

from legato.errors import InvalidParameterError


def replay_command(args) -> int:
    import legato.sim  # noqa: F401  (sets MUJOCO_GL for a headless machine before MuJoCo renders)
    from legato.sim.overlays import parse_overlays
    from legato.sim.replay import ReplayScene, load_run, replay_video

    overlays = parse_overlays(args.overlays)
    if args.web:
        if len(args.runs) != 1:
            raise InvalidParameterError("--web shows one run; --video puts several side by side")
        from legato.sim.web import WebReplay

        view = WebReplay(args.runs[0], host=args.host, port=args.port, speed=args.speed, start=args.start,
                         overlays=overlays)
        print(f"legato replay --web: open {view.url} (Ctrl-C stops)", flush=True)
        view.run()
        return 0
    if args.viewer:
        if len(args.runs) != 1:
            raise InvalidParameterError("--viewer shows one run; --video puts several side by side")
        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise InvalidParameterError("--viewer needs a display (none here): use --video OUT.mp4")
        import time

        import mujoco.viewer

        scene = ReplayScene(load_run(args.runs[0]))
        t, t_end = args.start, args.end if args.end is not None else scene.duration
        with mujoco.viewer.launch_passive(scene.model, scene.data) as v:
            wall0 = time.perf_counter()
            while v.is_running() and t <= t_end:
                k = scene.pose(t)
                if overlays:
                    with v.lock():
                        v.user_scn.ngeom = 0
                        scene.overlay(v.user_scn, k, overlays)
                v.sync()
                time.sleep(1.0 / 60.0)
                t = args.start + (time.perf_counter() - wall0) * args.speed
        return 0
    out = args.video or "runs/replay.mp4"
    res = replay_video(args.runs, out, fps=args.fps, start=args.start, end=args.end, overlays=overlays)
    print(f"{res['frames']} frames ({res['duration']:.1f} s of {len(args.runs)} run"
          f"{'s side by side' if len(args.runs) > 1 else ''}) written to {res['path']}")
    return 0
