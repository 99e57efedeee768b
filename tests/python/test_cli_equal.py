"""The module and `snakesim run` give the same numbers to the last bit (the same Session/Simulation code)."""
import math

import numpy
import pytest

import snakesim
from conftest import read_csv_columns, read_json

# A truth run, and a run with the EKF and the paper's noise on the Box2D plant of Table II (Case 3: two noise
# streams from the seed, the estimator, model mismatch), and the analytic model plant.
CASES = [("case1_sine_truth", 3.0, []), ("case3_right_turn", 2.0, []), ("case2_sine_truth", 2.0, ["--plant", "model"])]


def same(a, b):
    a, b = numpy.asarray(a, dtype=float), numpy.asarray(b, dtype=float)
    return a.shape == b.shape and bool(numpy.all((a == b) | (numpy.isnan(a) & numpy.isnan(b))))


@pytest.mark.parametrize("name,duration,extra", CASES)
def test_every_trace_column_equals_the_cli(cli, tmp_path, name, duration, extra):
    out = tmp_path / "cli"
    cli("run", name, "--duration", duration, "--out", out, *extra)
    want = read_csv_columns(out / "trace.csv")
    doc = snakesim.load_scenario(name)
    if extra:
        doc["plant"]["type"] = extra[1]
    sim = snakesim.Simulation(doc, source=snakesim.scenario_path(name))
    got = sim.run(duration, record=True)
    assert list(got) == list(want) == snakesim.trace_columns(sim.n)
    assert len(got["t"]) == len(want["t"]) == round(duration / sim.control_dt)
    for column in want:
        assert same(got[column], want[column]), column
    # metrics.json: the same document (the source names the same file).
    metrics = read_json(out / "metrics.json")
    mine_all = sim.metrics()
    assert list(mine_all) == list(metrics)
    for key, value in metrics.items():
        mine = mine_all[key]
        assert mine == value or (isinstance(value, float) and math.isnan(value) and math.isnan(mine)), key
    # The session's own export writes the same bytes as `snakesim run`.
    trace_path, _ = sim.export(tmp_path / "module")
    assert open(trace_path).read() == open(out / "trace.csv").read()


def test_stepping_from_python_visits_the_cli_states(cli, tmp_path):
    out = tmp_path / "cli"
    cli("run", "case1_right_turn", "--duration", 0.5, "--out", out)
    want = read_csv_columns(out / "trace.csv")
    sim = snakesim.Simulation("case1_right_turn")
    n = sim.n
    q_names = ["x_h", "y_h", "theta_1"] + [f"phi_{i}" for i in range(1, n)]
    qd_names = ["dx_h", "dy_h", "dtheta_1"] + [f"dphi_{i}" for i in range(1, n)]
    tau_names = [f"tau_{i}" for i in range(1, n)]
    hat_names = ["xhat_h", "yhat_h", "thetahat_1"] + [f"phihat_{i}" for i in range(1, n)]
    hat_names += ["dxhat_h", "dyhat_h", "dthetahat_1"] + [f"dphihat_{i}" for i in range(1, n)]
    rows = len(want["t"])
    for k in range(rows):
        # Before step k: the state at t_k and the reference w^r(t_k) of row k.
        assert sim.t == want["t"][k]
        assert same(sim.state(), [want[c][k] for c in q_names + qd_names]), k
        assert same(sim.reference(), [want[c][k] for c in ("xr_h", "yr_h", "thetar_h")]), k
        assert sim.step()
        # After it: row k's estimate and applied torque.
        assert same(sim.estimate(), [want[c][k] for c in hat_names]), k
        assert same(sim.torque(), [want[c][k] for c in tau_names]), k
        assert same(sim.torque(commanded=True), [want[f"tau_cmd_{i}"][k] for i in range(1, n)]), k


def test_run_function_writes_the_clis_files(cli, tmp_path):
    cli("run", "case2_right_turn_truth", "--duration", 1.5, "--out", tmp_path / "cli")
    metrics = snakesim.run("case2_right_turn_truth", tmp_path / "module", duration=1.5)
    assert open(tmp_path / "module" / "trace.csv").read() == open(tmp_path / "cli" / "trace.csv").read()
    assert open(tmp_path / "module" / "metrics.json").read() == open(tmp_path / "cli" / "metrics.json").read()
    assert metrics == read_json(tmp_path / "cli" / "metrics.json")
    assert metrics["failed_joints"] == [5]  # Case 2: joint 5 free from the start
