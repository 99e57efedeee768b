"""read_trace: trace.csv and trace.h5 (`snakesim run --trace-format h5`) as numpy arrays."""
import os

import numpy
import pytest

import snakesim
from conftest import read_csv_columns, require


def test_read_trace_csv_equals_the_file(cli, tmp_path):
    cli("run", "case2_right_turn", "--duration", 0.5, "--out", tmp_path)
    want = read_csv_columns(tmp_path / "trace.csv")
    got = snakesim.read_trace(tmp_path / "trace.csv")
    assert list(got) == list(want)
    for c in want:
        assert got[c].dtype == numpy.float64 and got[c].shape == (500,)
        numpy.testing.assert_array_equal(got[c], want[c])
    # A directory reads its trace.csv.
    numpy.testing.assert_array_equal(snakesim.read_trace(str(tmp_path))["tau_5"], want["tau_5"])


def test_read_trace_as_dataframe(tmp_path):
    pandas = require("pandas")
    snakesim.run("case1_sine_truth", tmp_path, duration=0.2)
    df = snakesim.read_trace(tmp_path / "trace.csv", as_dataframe=True)
    assert isinstance(df, pandas.DataFrame) and df.shape == (200, len(snakesim.trace_columns(10)))
    assert list(df.columns) == snakesim.trace_columns(10)


def test_bad_traces_name_the_file(tmp_path):
    with pytest.raises(snakesim.InputError, match="cannot read the trace"):
        snakesim.read_trace(tmp_path / "missing.csv")
    bad = tmp_path / "ragged.csv"
    bad.write_text("t,x_h\n0,1\n0.1\n")
    with pytest.raises(snakesim.InputError, match=r"ragged.csv:3: 1 values, expected 2"):
        snakesim.read_trace(bad)
    with pytest.raises(snakesim.InputError, match="no trace.csv or trace.h5"):
        snakesim.read_trace(tmp_path)


def test_read_trace_h5(cli, tmp_path):
    assert "--trace-format" in cli("run", "--help").stdout
    h5py = require("h5py")
    cli("run", "case1_sine_truth", "--duration", 0.3, "--out", tmp_path / "csv")
    cli("run", "case1_sine_truth", "--duration", 0.3, "--out", tmp_path / "h5", "--trace-format", "h5")
    assert os.path.isfile(tmp_path / "h5" / "trace.h5") and h5py
    want = snakesim.read_trace(tmp_path / "csv" / "trace.csv")
    got = snakesim.read_trace(tmp_path / "h5" / "trace.h5")
    assert list(got) == list(want)
    for c in want:
        numpy.testing.assert_array_equal(got[c], want[c])
    assert list(snakesim.read_trace(tmp_path / "h5")) == list(want)


def test_trace_h5_layout_for_h5py_pandas_and_matlab(cli, tmp_path):
    """trace.h5: plain 1-D float64 datasets named as the csv columns, units and the scenario as attributes."""
    h5py = require("h5py")
    cli("run", "case2_right_turn", "--duration", 0.25, "--out", tmp_path / "csv")
    cli("run", "case2_right_turn", "--duration", 0.25, "--trace-format", "h5", "--set", "seed=3",
        "--out", tmp_path / "h5")
    want = read_csv_columns(tmp_path / "csv" / "trace.csv")
    with h5py.File(tmp_path / "h5" / "trace.h5", "r") as f:
        assert sorted(f.keys()) == sorted(want)
        assert f.attrs["columns"].decode().split(",") == list(want)
        for c in want:
            d = f[c]
            assert d.dtype == numpy.float64 and d.ndim == 1 and d.shape == (250,), c
            assert "units" in d.attrs, c
        assert f["t"].attrs["units"] == b"s" and f["tau_3"].attrs["units"] == b"N m"
        assert f["x_h"].attrs["units"] == b"m" and f["dphi_2"].attrs["units"] == b"rad/s"
        scenario = __import__("json").loads(f.attrs["scenario"].decode())
        assert scenario["duration"] == 0.25 and scenario["seed"] == 3
        assert f.attrs["scenario_name"] == b"case2_right_turn"
        assert int(f.attrs["n"]) == 10 and int(f.attrs["trace_every"]) == 1
        # --set seed=3 may change the run: of that file compare only the time column...
        numpy.testing.assert_array_equal(f["t"][()], want["t"])
    # ...and bit-equal numbers for the same command line in both formats.
    cli("run", "case2_right_turn", "--duration", 0.25, "--trace-format", "h5", "--out", tmp_path / "h5b")
    got = snakesim.read_trace(tmp_path / "h5b" / "trace.h5")
    for c in want:
        numpy.testing.assert_array_equal(got[c], want[c])
    pandas = require("pandas")
    with h5py.File(tmp_path / "h5b" / "trace.h5", "r") as f:
        df = pandas.DataFrame({c: f[c][()] for c in f.attrs["columns"].decode().split(",")})
    assert df.shape == (250, len(want)) and list(df.columns) == list(want)
