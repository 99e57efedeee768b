"""snakesim.run's trace options, as `snakesim run`'s: trace_format, trace_every, trace="none"."""
import numpy
import pytest

import snakesim


def test_run_writes_h5_every_kth_step_like_the_cli(cli, tmp_path):
    py, c = tmp_path / "py", tmp_path / "cli"
    snakesim.run("case1_sine_truth", py, duration=0.2, trace_format="h5", trace_every=10)
    cli("run", "case1_sine_truth", "--duration", 0.2, "--trace-format", "h5", "--trace-every", 10, "--out", c)
    assert (py / "trace.h5").is_file() and not (py / "trace.csv").exists()
    got, want = snakesim.read_trace(py / "trace.h5"), snakesim.read_trace(c / "trace.h5")
    assert got["t"].shape == (20,)
    assert list(got) == list(want)
    for col in want:
        numpy.testing.assert_array_equal(got[col], want[col])


def test_run_trace_none_and_h5_shorthand(tmp_path):
    snakesim.run("case1_sine_truth", tmp_path / "none", duration=0.1, trace="none")
    assert (tmp_path / "none" / "metrics.json").is_file()
    assert not (tmp_path / "none" / "trace.csv").exists() and not (tmp_path / "none" / "trace.h5").exists()
    snakesim.run("case1_sine_truth", tmp_path / "h5", duration=0.1, trace="h5")
    assert (tmp_path / "h5" / "trace.h5").is_file()


def test_run_bad_trace_options_are_named(tmp_path):
    with pytest.raises(snakesim.InputError, match="trace_every = 0"):
        snakesim.run("case1_sine_truth", tmp_path, duration=0.1, trace_every=0)
    with pytest.raises(snakesim.InputError, match="trace_format"):
        snakesim.run("case1_sine_truth", tmp_path, duration=0.1, trace_format="parquet")
    with pytest.raises(snakesim.InputError, match="trace xml: must be none, csv or h5"):
        snakesim.run("case1_sine_truth", tmp_path, duration=0.1, trace="xml")
    # One rule with the command line (batch/run.h MakeTraceOptions): a trace and a format that disagree are
    # refused, as `--trace h5 --trace-format csv` is.
    with pytest.raises(snakesim.InputError, match="trace h5 and trace_format csv disagree"):
        snakesim.run("case1_sine_truth", tmp_path, duration=0.1, trace="h5", trace_format="csv")
