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

_here = _os.path.dirname(_os.path.abspath(__file__))
# An installed package carries the scenario files (cmake --install); the build tree reads the source tree's.
if "SNAKESIM_ASSETS" not in _os.environ and _os.path.isdir(_os.path.join(_here, "assets", "scenarios")):
    _os.environ["SNAKESIM_ASSETS"] = _os.path.join(_here, "assets")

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
]
