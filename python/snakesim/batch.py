"""snakesim.run, snakesim.sweep and snakesim.atlas: the batch commands (batch/run.h, batch/sweep.h,
batch/atlas.h) as functions."""
from . import _snakesim


def run(scenario, out=None, *, duration=None, plant=None, source=None, trace=None, trace_format=None,
        trace_every=None):
    """Runs a scenario headless, as `snakesim run` does, and returns its metrics (the keys of metrics.json).

    scenario: a dict (load_scenario) or a scenario name or path. out: a directory to write trace.csv and
    metrics.json into (None: nothing is written). duration [s] and plant ("box2d" or "model") override the
    scenario's, like the command's --duration and --plant. The trace, as the command's options:
    trace_format "csv" (trace.csv, the default) or "h5" (trace.h5), trace_every K (every K-th control step,
    default 1), trace="none" (metrics.json only; "csv" or "h5" are the same as trace_format, and a trace that
    disagrees with trace_format is an error, as on the command line). Raises InputError for bad input.
    """
    metrics, _trace, _metrics_path, _wall = _snakesim._run(
        scenario, None if out is None else str(out), duration, plant, source, trace, trace_format,
        None if trace_every is None else int(trace_every)
    )
    return metrics


def sweep(scenario, param, values=None, *, start=None, stop=None, step=None, out=None, jobs=0, duration=None,
          plant=None, traces=False, source=None, as_dataframe=False):
    """Runs a scenario once per value of one numeric key, in parallel, as `snakesim sweep` does.

    param: a dotted key of the scenario document ("reference.vx", "controller.gains.K_w2.0"); every value
    goes through the file reader. values: the values, or start, stop (inclusive) and step (sweep_values).
    out: a directory for sweep.csv (and runs/NNN/ with traces=True). jobs: parallel runs (0: every core).
    Returns the columns of sweep.csv: a dict of numpy arrays (failed_joints and divergence as lists of str),
    or a pandas DataFrame with as_dataframe=True.
    """
    if values is None:
        if start is None or stop is None or step is None:
            raise TypeError("sweep: give values, or start, stop and step")
        values = _snakesim.sweep_values(start, stop, step)
    elif start is not None or stop is not None or step is not None:
        raise TypeError("sweep: give values, or start, stop and step, not both")
    columns = _snakesim._sweep(scenario, param, [float(v) for v in values], None if out is None else str(out),
                               int(jobs), duration, plant, bool(traces), source)
    if as_dataframe:
        from .trace import _dataframe

        return _dataframe(columns)
    return columns


def atlas(scenario, *, joints="all", times=(0.0,), pairs=False, seeds=None, controllers=None, modes=None,
          detectors=None, tracked_below=0.15, recovered_within=1.5, duration=None, out=None, jobs=0, source=None,
          as_dataframe=False):
    """The failure atlas, as `snakesim atlas` runs it (batch/atlas.h): the no-failure baseline and every joint
    of `joints` ("all" or a list, 1-based) failing from each time of `times` (with pairs=True every pair too),
    for each seed (None: the scenario's), controller.type of `controllers` (None: the scenario's) and failure
    mode of `modes` (None: ["free"]; "locked", "weak", "intermittent", "sensor_frozen", "sensor_bias"), and
    with `detectors` (None: the scenario's diagnosis.detector; e.g. ["oracle", "residual", "none"]) for each
    detector, each with its own healthy baselines and a "detector" column.
    tracked = not diverged and mean_err_pos <= tracked_below [m]; recovered = not diverged and
    mean_err_pos_after_failure <= recovered_within x the same seed's healthy run over the same time. out: a directory for atlas.csv (the report
    with its figures is the command's). Returns the columns of atlas.csv: a dict of numpy arrays (joints,
    times, controller and divergence as lists of str), or a pandas DataFrame with as_dataframe=True.
    """
    if isinstance(joints, str):
        if joints != "all":
            raise TypeError('atlas: joints must be "all" or a list of joint numbers')
        joints = []
    columns = _snakesim._atlas(scenario, [int(j) for j in joints], [float(t) for t in times], bool(pairs),
                               [int(s) for s in (seeds or [])], [str(c) for c in (controllers or [])],
                               [str(m) for m in (modes or [])], [str(d) for d in (detectors or [])],
                               float(tracked_below), float(recovered_within),
                               duration, None if out is None else str(out), int(jobs),
                               source)
    if as_dataframe:
        from .trace import _dataframe

        return _dataframe(columns)
    return columns
