"""examples/python/ run as a user runs them (short runs), and say what they wrote."""
import os
import subprocess
import sys

from conftest import require

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")


def run_example(name, *args):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *map(str, args)], capture_output=True,
                          text=True, timeout=300, check=True, env={**os.environ, "MPLBACKEND": "Agg"})


def test_case1_figure(tmp_path):
    require("matplotlib")
    out = tmp_path / "case1.png"
    p = run_example("case1_figure.py", "--duration", 2, "--fail-at", 1, "--joint", 5, "--out", out)
    assert f"wrote {out}" in p.stdout and "failed joints [5]" in p.stdout, p.stdout + p.stderr
    with open(out, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 20000  # four panels with curves, not an empty canvas


def test_sweep_pandas(tmp_path):
    pandas = require("pandas")
    csv = tmp_path / "fig11.csv"
    p = run_example("sweep_pandas.py", "--duration", 1, "--start", 0.05, "--stop", 0.07, "--step", 0.01, "--csv", csv)
    assert "smallest e_p" in p.stdout and "0 of 3 runs diverged" in p.stdout, p.stdout + p.stderr
    df = pandas.read_csv(csv)
    assert list(df["reference.vx"]) == [0.05, 0.06, 0.07]
