"""snakesim: a planar snake robot tracking a head trajectory (Ariizumi et al.), from Python.

The engine is the C++ Session every snakesim front end drives; numbers equal `snakesim run` to the last bit.

    import snakesim
    doc = snakesim.load_scenario("case1_sine_truth")     # the scenario file's JSON document, as a dict
    doc["reference"]["vx"] = 0.08
    sim = snakesim.Simulation(doc)
    sim.run(5.0)
    sim.state(), sim.reference(), sim.torque(), sim.metrics()

Functions: load_scenario, list_scenarios, scenario_path, check_scenario, run, sweep, sweep_values, atlas,
tune, objective, read_trace, trace_columns, metric_names. Classes: Simulation, Env (Gymnasium-shaped), InputError (ValueError).
"""
import os as _os
import sys as _sys

from . import _build_info

__version__ = _build_info.VERSION

_here = _os.path.dirname(_os.path.abspath(__file__))
# The assets (scenarios, the report's template): SNAKESIM_ASSETS if set; else an installed package's, under
# the install prefix (PREFIX/lib/python3*/dist-packages/snakesim -> PREFIX/share/snakesim/assets, the .deb and
# `cmake --install`), or a copy inside the package; else, in the build tree, the source tree's.
if "SNAKESIM_ASSETS" not in _os.environ:
    for _c in (
        _os.path.join(_here, "..", "..", "..", "..", "share", "snakesim", "assets"),
        _os.path.join(_here, "assets"),
        _os.path.join(_build_info.SOURCE_DIR, "assets"),
    ):
        if _os.path.isdir(_os.path.join(_c, "scenarios")):
            _os.environ["SNAKESIM_ASSETS"] = _os.path.normpath(_c)
            break

try:
    import numpy as _numpy  # noqa: F401
except ImportError as _e:
    raise ImportError(
        f"snakesim needs numpy, which {_sys.executable} does not have: install Debian's python3-numpy, and use "
        f"the interpreter snakesim was built for ({_build_info.PYTHON})"
    ) from _e

try:
    from ._snakesim import (  # noqa: F401
        InputError,
        Simulation,
        assets_dir,
        check_scenario,
        list_scenarios,
        load_scenario,
        metric_names,
        scenario_path,
        sweep_values,
        trace_columns,
        wrap_angle,
    )
except ImportError as _e:
    raise ImportError(
        f"snakesim's C++ module was built for {_build_info.PYTHON} (Python {_build_info.PYTHON_VERSION}); "
        f"this is {_sys.executable} (Python {_sys.version_info[0]}.{_sys.version_info[1]}): {_e}"
    ) from _e

from .batch import atlas, run, sweep  # noqa: E402,F401
from .tune import objective, tune  # noqa: E402,F401
from .env import Env  # noqa: E402,F401
from .trace import read_trace  # noqa: E402,F401

__all__ = [
    "Env",
    "atlas",
    "InputError",
    "Simulation",
    "assets_dir",
    "check_scenario",
    "list_scenarios",
    "load_scenario",
    "metric_names",
    "objective",
    "read_trace",
    "run",
    "scenario_path",
    "sweep",
    "sweep_values",
    "trace_columns",
    "tune",
    "wrap_angle",
]
