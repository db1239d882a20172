"""`legato robustness`: the robustness battery (legato.eval.robustness), in parallel, with a
progress line; results.md, results.json and margins.png in --out."""

from __future__ import annotations

import json
import sys
from pathlib import Path


def checks() -> list[str]:
    from legato.eval.robustness import CHECKS

    return list(CHECKS)


def robustness_command(args) -> int:
    from legato.errors import InvalidParameterError, UnknownNameError
    from legato.eval.robustness import SAMPLED_CHECKS, plot_margins, results_markdown, run_battery
    from legato.robots import available_robots

    robots = [r.strip() for r in args.robot.split(",") if r.strip()]
    unknown = [r for r in robots if r not in available_robots()]
    if unknown or not robots:
        raise UnknownNameError(f"--robot: unknown robots {unknown or [args.robot]}; known robots are {available_robots()}")
    stacks = [s.strip().upper() for s in args.stack.split(",") if s.strip()]
    if not stacks or any(s not in ("S1", "S3") for s in stacks):
        raise InvalidParameterError(f"--stack must be S1, S3 or S1,S3, got {args.stack!r}")
    selected = [c.strip() for c in args.checks.split(",")] if args.checks else None
    if args.samples < 1:
        raise InvalidParameterError(f"--samples must be >= 1, got {args.samples}")
    if args.workers is not None and args.workers < 1:
        raise InvalidParameterError(f"--workers must be >= 1, got {args.workers}")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    def progress(done, total, rec):
        width = 30
        bar = "#" * int(width * done / total)
        mark = "ok" if rec.get("ok") else ("ERROR" if "error" in rec else "FELL")
        if "margin" in rec:
            mark = f"margin {rec['margin']}"
        line = f"[{bar:<{width}}] {done}/{total}  {rec['robot']} {rec['stack']} {rec['check']} {rec['params'] or ''} {mark}"
        print(("\r" if sys.stdout.isatty() else "") + line[:150], end="" if sys.stdout.isatty() else "\n", flush=True)

    from legato.cli import overrides

    settings = {}
    for r in robots:
        settings = overrides(r, getattr(args, "settings", None))
    report = run_battery(robots, stacks, quick=args.quick, workers=args.workers, checks=selected, progress=progress,
                         ray=args.ray, overrides=settings, samples=args.samples)
    if sys.stdout.isatty():
        print()
    table = results_markdown(report)
    if args.samples > 1:
        table = (f"{', '.join(c for c in SAMPLED_CHECKS)}: each setting on {args.samples} seeds with realistic "
                 "sensor noise\n\n" + table)
    if settings:
        table = "controller settings: " + ", ".join(f"{k} = {v}" for k, v in settings.items()) + "\n\n" + table
    (out / "results.md").write_text(table + "\n")
    (out / "results.json").write_text(json.dumps(report, indent=2))
    if any(r["check"] == "kick" for r in report["results"]):
        plot_margins(report, out / "margins.png")
    print(table)
    n_bad = sum(1 for r in report["results"] if not r.get("ok"))
    print(f"{len(report['results'])} trials in {report['wall_s']:.1f} s with {report['workers']} workers, "
          f"{n_bad} not ok; results in {out / 'results.md'} and {out / 'results.json'}")
    return 1 if n_bad else 0
