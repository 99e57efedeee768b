"""snakesim.tune and snakesim.objective: the command's objective and protocol from Python, and the SciPy
example."""
import json
import os
import subprocess
import sys

import pytest

import snakesim

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")
FAIL = dict(joints=[5], times=[2.0], modes=["free"])


def small_doc():
    doc = snakesim.load_scenario("case2_right_turn_truth")
    doc["duration"] = 4.0
    doc["plant"]["type"] = "model"
    return doc


def test_objective_is_the_tunings_first_evaluation(tmp_path):
    doc = small_doc()
    result = snakesim.tune(doc, [("controller.gains.K_phi", 1.0, 100.0, True, True)], FAIL, tune_seeds=[1],
                           eval_seeds=[2], budget=3, out=tmp_path, jobs=2)
    assert result["tunings"][0]["evaluations"] == 3
    assert result["protocol"]["eval_seeds"] == [2]
    assert (tmp_path / "history.csv").read_text().count("\n") == 4
    # The first evaluation is the scenario's own K_phi (its mean, tied): objective() gives the same number.
    start = result["tunings"][0]["start"]["controller.gains.K_phi"]
    j = snakesim.objective(doc, {"controller.gains.K_phi": start}, failures=FAIL, seeds=[1])
    assert j == result["tunings"][0]["start_objective"]
    # The evaluation's "scenario's" row is the scenario as given (the paper's K_phi), on the evaluation seed.
    d = snakesim.objective(doc, {}, failures=FAIL, seeds=[2], details=True)
    assert d["objective"] == result["evaluation"]["scenario"]["objective"]
    assert d["runs"] == 2 and d["cells"] == 1
    tuned = json.loads((tmp_path / "tuned.json").read_text())
    snakesim.check_scenario(tuned)


def test_bad_input_is_the_commands_error():
    with pytest.raises(snakesim.InputError, match="did you mean 'mean_err_pos_after_failure'"):
        snakesim.objective(small_doc(), {}, failures=FAIL, objective="mean_err_pos_after_failur")
    with pytest.raises(snakesim.InputError, match="seed 1 is also a tuning seed"):
        snakesim.tune(small_doc(), [("controller.gains.K_phi", 1, 100)], FAIL, tune_seeds=[1], eval_seeds=[1],
                      budget=1)
    with pytest.raises(snakesim.InputError, match="joint 12 does not exist"):
        snakesim.objective(small_doc(), {}, failures=dict(joints=[12]))


def test_scipy_example_runs():
    import scipy  # noqa: F401 (scripts/setup.sh installs python3-scipy: missing, this test fails)

    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, "tune_scipy.py"), "--scenario",
                        "case2_right_turn_truth", "--duration", "4", "--at", "2", "--evals", "4", "--eval-seeds", "2"],
                       capture_output=True, text=True, timeout=300, check=True)
    assert "best on the tuning seeds" in p.stdout and "evaluation seeds [2], tuned gains" in p.stdout and "the paper's gains" in p.stdout, p.stdout
