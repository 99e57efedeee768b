"""Shared fixtures of the snakesim Python tests (run by ctest: tests/CMakeLists.txt sets SNAKESIM_EXE, the
`snakesim` executable, and PYTHONPATH to build/python)."""
import importlib
import json
import os
import subprocess

import pytest

# The Debian package of each optional module the tests use (scripts/setup.sh installs them all).
DEBIAN_PACKAGE = {"pandas": "python3-pandas", "h5py": "python3-h5py", "matplotlib": "python3-matplotlib"}


def require(module):
    """Imports an optional module the test needs. Missing, the test fails naming the Debian package; it skips
    only when SNAKESIM_ALLOW_MISSING_PACKAGES=1 is set (an explicit opt-out: CI never sets it)."""
    try:
        return importlib.import_module(module)
    except ImportError:
        pkg = DEBIAN_PACKAGE.get(module, "python3-" + module)
        msg = f"{module} is missing: install the Debian package {pkg} (apt-get install {pkg}, or bash scripts/setup.sh)"
        if os.environ.get("SNAKESIM_ALLOW_MISSING_PACKAGES") == "1":
            pytest.skip(msg + "; skipped because SNAKESIM_ALLOW_MISSING_PACKAGES=1")
        pytest.fail(msg + " (SNAKESIM_ALLOW_MISSING_PACKAGES=1 skips instead)")


@pytest.fixture(scope="session")
def cli():
    """Runs the snakesim executable; returns the completed process (check=True)."""
    exe = os.environ.get("SNAKESIM_EXE")
    if not exe or not os.path.isfile(exe):
        pytest.fail(f"SNAKESIM_EXE must name the built snakesim executable (is {exe!r}); ctest sets it")

    def run(*args, check=True):
        return subprocess.run([exe, *map(str, args)], check=check, capture_output=True, text=True, timeout=300)

    run.exe = exe
    return run


def read_csv_columns(path):
    """trace.csv or sweep.csv as {column: [float(value) ...]} (shortest round-trip decimals parse exactly)."""
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    return {c: [float(r[i]) for r in rows] for i, c in enumerate(header)}


def read_json(path):
    with open(path) as f:
        return json.load(f)
