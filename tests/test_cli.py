"""The README's commands: `legato demo` (HyQ trotting), `legato run`, `legato wbc-demo`."""
import json
from pathlib import Path

import numpy as np

from legato.cli import main
from legato.sim.runner import RunLog


def test_demo_trots_and_writes_its_log(capsys, tmp_path):
    log_path = tmp_path / "demo.npz"
    assert main(["demo", "--duration", "4", "--log", str(log_path)]) == 0
    out = capsys.readouterr().out
    assert "== hyq, stack S1: 4.0 s walking" in out
    assert "falls              none" in out
    log = RunLog.load(log_path)
    summary = json.loads(log_path.with_suffix(".json").read_text())
    assert summary["mean_velocity"]["vx"] > 0.2
    assert log.arrays["qpos"][-1, 0] > 0.8  # walked forward


def test_run_with_a_command_file_and_csv_log(capsys, tmp_path):
    cmd = tmp_path / "cmd.json"
    cmd.write_text(json.dumps([{"t": 0.0, "gait": "trot", "walk": True, "vy": 0.15},
                               {"t": 1.5, "vy": 0.0, "yaw_rate": 0.3}]))
    out_dir = tmp_path / "csv"
    assert main(["run", "--robot", "anymal_c", "--duration", "3", "--commands", str(cmd),
                 "--log", str(out_dir), "--quiet"]) == 0
    assert (out_dir / "summary.json").is_file()
    cmd_log = np.loadtxt(out_dir / "command.csv", delimiter=",", skiprows=1)
    t = cmd_log[:, 0]
    assert cmd_log[t > 3.1, 2].max() == 0.15 and cmd_log[t > 4.6, 3].min() == 0.3  # vy, then yaw rate


def test_viewer_without_display_is_a_clear_error(capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["run", "--viewer", "--duration", "1"]) == 2
    assert "no display" in capsys.readouterr().err


def test_wbc_demo_prints_standing_solves(capsys):
    assert main(["wbc-demo"]) == 0
    out = capsys.readouterr().out
    assert "stack S3" in out and "stack S1" in out
    assert out.count("status: OK") == 2


def test_bench_wbc_compare_and_loop_commands(tmp_path, capsys):
    """`legato bench wbc --compare --dump` and `legato bench loop`: the tables they print."""
    from legato.cli import main

    dump = tmp_path / "qps.bin"
    assert main(["bench", "wbc", "--states", "80", "--duration", "0.5", "--compare", "--dump", str(dump)]) == 0
    out = capsys.readouterr().out
    assert out.count("cold (random states) tick") == 2 and out.count("warm (closed-loop trot") == 2
    for kind in ("cold S1", "warm S1", "cold S3", "warm S3"):
        assert f"{kind}, " in out and "failed 0," in out.split(f"{kind}, ")[1].split("\n")[0]
    assert out.count("    DAQP ") == 4 and out.count("    quadprog ") == 4
    assert dump.stat().st_size > 0
    assert main(["bench", "loop", "--duration", "0.5", "--repeats", "1", "--stacks", "S1"]) == 0
    out = capsys.readouterr().out
    assert "S1    python yes" in out and "C++ loop x" in out
    # benchmarks/ab_installs.py reads the lines `legato bench wbc` prints: its patterns must match.
    import importlib.util

    spec = importlib.util.spec_from_file_location("ab_installs", Path(__file__).parents[1] / "benchmarks" / "ab_installs.py")
    ab = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ab)
    assert main(["bench", "wbc", "--states", "80", "--duration", "0.5"]) == 0
    lines = capsys.readouterr().out.splitlines()
    parsed = {(m.group(1), kind) for line in lines for kind, pat in (("cold", ab.COLD), ("warm", ab.WARM))
              if (m := pat.match(line))}
    assert parsed == {("S1", "cold"), ("S3", "cold"), ("S1", "warm"), ("S3", "warm")}, lines
