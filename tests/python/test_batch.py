"""snakesim.run and snakesim.sweep as functions: the batch commands' results and files."""
import numpy
import pytest

import snakesim
from conftest import require


def test_run_function_returns_metrics_json_keys(tmp_path):
    m = snakesim.run("case1_sine_truth", duration=0.5, plant="model")
    assert list(m)[:6] == ["scenario", "source", "plant", "n", "estimator", "seed"]
    assert m["plant"] == "model" and m["duration"] == pytest.approx(0.5)
    assert set(snakesim.metric_names()) <= set(m)
    with pytest.raises(snakesim.InputError, match="plant = 'rk4'"):
        snakesim.run("case1_sine_truth", plant="rk4")
    doc = snakesim.load_scenario("case1_sine_truth")
    doc["reference"]["vx"] = -1.0
    with pytest.raises(snakesim.InputError, match="reference.vx"):
        snakesim.run(doc)


def test_sweep_equals_the_cli_sweep(cli, tmp_path):
    cli("sweep", "case1_sine_truth", "--param", "reference.vx", "--from", 0.04, "--to", 0.06, "--step", 0.01,
        "--duration", 0.5, "--out", tmp_path / "cli")
    want = read_csv_columns_sweep(tmp_path / "cli" / "sweep.csv")
    got = snakesim.sweep("case1_sine_truth", "reference.vx", start=0.04, stop=0.06, step=0.01, duration=0.5,
                         out=tmp_path / "module")
    assert list(got) == list(want)
    for c in want:
        if c == "wall_seconds":
            continue
        if c in ("failed_joints", "divergence"):
            assert got[c] == want[c], c
        else:
            numpy.testing.assert_array_equal(numpy.asarray(got[c], dtype=float), numpy.asarray(want[c], dtype=float))
    numpy.testing.assert_array_equal(got["reference.vx"], [0.04, 0.05, 0.06])
    assert (tmp_path / "module" / "sweep.csv").is_file()
    # values= gives the same runs as start/stop/step; as_dataframe a DataFrame of the same columns.
    again = snakesim.sweep("case1_sine_truth", "reference.vx", [0.04, 0.05, 0.06], duration=0.5, jobs=1)
    numpy.testing.assert_array_equal(again["mean_err_pos"], got["mean_err_pos"])
    pandas = require("pandas")
    df = snakesim.sweep("case1_sine_truth", "reference.vx", [0.05], duration=0.2, as_dataframe=True)
    assert isinstance(df, pandas.DataFrame) and len(df) == 1 and list(df.columns) == list(got)


def test_sweep_checks_every_value_first():
    with pytest.raises(snakesim.InputError, match=r"reference.vx = -0.01"):
        snakesim.sweep("case1_sine_truth", "reference.vx", [0.05, -0.01], duration=0.1)
    with pytest.raises(TypeError):
        snakesim.sweep("case1_sine_truth", "reference.vx")
    with pytest.raises(snakesim.InputError, match="step"):
        snakesim.sweep_values(0.1, 0.2, 0.0)


def read_csv_columns_sweep(path):
    """sweep.csv: numbers, failed_joints ("2;5") and the quoted divergence message."""
    import csv

    with open(path) as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    out = {}
    for i, c in enumerate(header):
        values = [r[i] for r in rows]
        out[c] = values if c in ("failed_joints", "divergence") else [float(v) for v in values]
    return out

