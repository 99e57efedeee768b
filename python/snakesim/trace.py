"""snakesim.read_trace: a trace (trace.csv, or trace.h5 written with --trace-format h5) as numpy arrays."""
import os
import re

from . import _snakesim


def _dataframe(columns):
    try:
        import pandas
    except ImportError as e:
        raise ImportError(
            "as_dataframe=True needs pandas: install the Debian package python3-pandas (apt-get install python3-pandas)"
        ) from e
    return pandas.DataFrame(columns)


def _read_h5(path):
    try:
        import h5py
    except ImportError as e:
        raise ImportError(
            f"{path}: reading an .h5 trace needs h5py: install the Debian package python3-h5py "
            "(apt-get install python3-h5py)"
        ) from e
    import numpy

    with h5py.File(path, "r") as f:
        names = [k for k in f.keys() if isinstance(f[k], h5py.Dataset)]
        if "t" not in names:
            raise _snakesim.InputError(f"{path}: no 't' dataset (is it a snakesim trace.h5?)")
        data = {k: numpy.asarray(f[k][()], dtype=float).reshape(-1) for k in names}
    # The CSV's column order: trace_columns(n) first, anything else after it.
    n = 1 + sum(1 for k in names if re.fullmatch(r"phi_\d+", k))
    order = [c for c in _snakesim.trace_columns(n) if c in data] if n >= 2 else []
    order += sorted(k for k in data if k not in order)
    rows = {len(v) for v in data.values()}
    if len(rows) > 1:
        raise _snakesim.InputError(f"{path}: datasets of different lengths {sorted(rows)}")
    return {k: data[k] for k in order}


def read_trace(path, as_dataframe=False):
    """Reads a trace: a dict of numpy arrays, one per column of trace.csv, in its order.

    path: trace.csv, trace.h5 (needs h5py), or a directory holding one of them (trace.csv first).
    as_dataframe=True returns a pandas DataFrame instead. Raises InputError for a malformed file.
    """
    path = os.fspath(path)
    if os.path.isdir(path):
        for name in ("trace.csv", "trace.h5"):
            if os.path.isfile(os.path.join(path, name)):
                path = os.path.join(path, name)
                break
        else:
            raise _snakesim.InputError(f"{path}: no trace.csv or trace.h5 in this directory")
    if path.endswith((".h5", ".hdf5")):
        columns = _read_h5(path)
    else:
        columns = _snakesim._read_trace_csv(path)
    return _dataframe(columns) if as_dataframe else columns
