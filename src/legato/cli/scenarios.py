"""`legato scenario` and `legato scenarios`: the paper's experiments as data, one or all."""

from __future__ import annotations

import json
import time
from pathlib import Path


def scenario_command(args) -> int:
    from legato.eval.metrics import table3_markdown
    from legato.scenarios import available_scenarios, load_scenario, matrix_scenarios, run_scenario

    if args.list or not args.name:
        print("scenarios: " + ", ".join(available_scenarios()))
        print("matrix:    " + ", ".join(s.name for s in matrix_scenarios()))
        return 0
    sc = load_scenario(args.name)
    if args.duration:
        sc = sc.shortened(args.duration)
    if args.stack:
        sc.stack = args.stack.upper()
    print(f"scenario {sc.name}: {sc.description}", flush=True)
    from legato.sim.overlays import parse_overlays

    m = run_scenario(sc, args.out, video=args.video, overlays=parse_overlays(args.overlays))
    print(f"  distance {m['distance_m']:.2f} m, falls {m['falls']}, velocity error vx {m['velocity_error']['vx']:.3f} m/s, "
          f"controller {m['controller_us']['median']:.1f} us median, real-time factor {m['real_time_factor']:.1f}")
    if sc.table3:
        print(table3_markdown(m))
    print(f"  run directory: {m['run_dir']}")
    return 1 if m["falls"] or m.get("failed") or m.get("safe_mode") else 0


def scenarios_command(args) -> int:
    from legato.scenarios import available_scenarios, load_scenario, matrix_scenarios, results_markdown, run_many

    scenarios = []
    if args.only in ("all", "named"):
        scenarios += [load_scenario(n) for n in available_scenarios()]
    if args.only in ("all", "matrix"):
        scenarios += matrix_scenarios()
    if args.duration:
        scenarios = [s.shortened(args.duration) for s in scenarios]
    t0 = time.perf_counter()
    results = run_many(scenarios, args.out, workers=args.workers, video=args.video, ray=args.ray)
    wall = time.perf_counter() - t0
    table = results_markdown(results)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.md").write_text(table + "\n")
    (out / "results.json").write_text(json.dumps({"wall_s": wall, "workers": args.workers, "ray": args.ray, "results": results}, indent=2))
    print(table)
    print(f"{len(results)} scenarios in {wall:.1f} s; results in {out / 'results.md'} and {out / 'results.json'}")
    return 1 if any("error" in r for r in results) else 0
