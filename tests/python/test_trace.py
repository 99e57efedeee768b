"""read_trace: trace.csv (and trace.h5 once `snakesim run --trace-format h5` exists) as numpy arrays."""
import os

import numpy
import pytest

import snakesim
from conftest import read_csv_columns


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
    pandas = pytest.importorskip("pandas")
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
    help_text = cli("run", "--help").stdout
    if "--trace-format" not in help_text:
        pytest.skip("this snakesim has no `run --trace-format h5` yet (written in parallel; see README)")
    h5py = pytest.importorskip("h5py")
    cli("run", "case1_sine_truth", "--duration", 0.3, "--out", tmp_path / "csv")
    cli("run", "case1_sine_truth", "--duration", 0.3, "--out", tmp_path / "h5", "--trace-format", "h5")
    assert os.path.isfile(tmp_path / "h5" / "trace.h5") and h5py
    want = snakesim.read_trace(tmp_path / "csv" / "trace.csv")
    got = snakesim.read_trace(tmp_path / "h5" / "trace.h5")
    assert list(got) == list(want)
    for c in want:
        numpy.testing.assert_array_equal(got[c], want[c])
    assert list(snakesim.read_trace(tmp_path / "h5")) == list(want)
