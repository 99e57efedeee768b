"""snakesim.atlas as a function: the same runs and numbers as `snakesim atlas`'s atlas.csv."""
import csv

import numpy
import pytest

import snakesim
from conftest import require


def test_atlas_equals_the_cli_atlas(cli, tmp_path):
    cli("atlas", "case1_right_turn_truth", "--joints", "2,6", "--times", "0,1", "--seeds", "1,2", "--duration", 2,
        "--out", tmp_path / "cli")
    with open(tmp_path / "cli" / "atlas.csv") as f:
        rows = list(csv.DictReader(f))
    got = snakesim.atlas("case1_right_turn_truth", joints=[2, 6], times=[0, 1], seeds=[1, 2], duration=2,
                         out=tmp_path / "module")
    assert len(rows) == 10 and len(got["seed"]) == 10  # per seed: the baseline, 2 joints x 2 times
    assert got["joints"] == [r["joints"] for r in rows]
    assert got["times"] == [r["times"] for r in rows]
    assert got["controller"] == [r["controller"] for r in rows]
    numpy.testing.assert_array_equal(got["seed"], [int(r["seed"]) for r in rows])
    numpy.testing.assert_array_equal(got["tracked"], [r["tracked"] == "1" for r in rows])
    numpy.testing.assert_array_equal(got["recovered"], [r["recovered"] == "1" for r in rows])
    numpy.testing.assert_array_equal(got["recovery_ratio"], [float(r["recovery_ratio"]) for r in rows])
    assert got["mode"] == [r["mode"] for r in rows] == ["free"] * 10
    for name in snakesim.metric_names():
        numpy.testing.assert_array_equal(got[name], [float(r[name]) for r in rows], err_msg=name)
    assert (tmp_path / "module" / "atlas.csv").is_file()
    with pytest.raises(snakesim.InputError, match="joint 12 does not exist"):
        snakesim.atlas("case1_right_turn_truth", joints=[12], duration=1)
    with pytest.raises(snakesim.InputError, match="did you mean 'locked'"):
        snakesim.atlas("case1_right_turn_truth", joints=[3], modes=["lockd"], duration=1)
    pandas = require("pandas")
    df = snakesim.atlas("case1_right_turn_truth", joints=[3], times=[0], duration=0.5, as_dataframe=True)
    assert isinstance(df, pandas.DataFrame) and list(df["joints"]) == ["", "3"]
    assert "detector" not in df.columns  # only with detectors=


def test_atlas_detectors_add_a_detector_column():
    got = snakesim.atlas("case1_right_turn", joints=[5], times=[1], duration=2, detectors=["oracle", "residual"])
    # per detector: the baseline, joint 5 failing at 1 s
    assert got["detector"] == ["oracle", "oracle", "residual", "residual"]
    assert got["joints"] == ["", "5", "", "5"]
    assert got["detect_delay"][1] == 0.0  # the oracle is told at the failure
    assert 0.0 < got["detect_delay"][3] < 1.0 and got["detected_joint"][3] == 5.0
    assert numpy.isnan(got["detect_delay"][0]) and numpy.isnan(got["detect_delay"][2])
    with pytest.raises(snakesim.InputError, match="did you mean 'residual'"):
        snakesim.atlas("case1_right_turn", joints=[5], detectors=["residul"], duration=1)
