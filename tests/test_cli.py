"""The README's demo runs and prints a standing solve for each stack."""
from legato.cli import main


def test_demo_prints_standing_solves(capsys):
    assert main(["demo"]) == 0
    out = capsys.readouterr().out
    assert "stack S3" in out and "stack S1" in out
    assert out.count("status: OK") == 2
