"""snakesim.tune and snakesim.objective: `snakesim tune` (batch/tune.h) as functions, and its objective on its
own so that any optimiser (SciPy's, examples/python/tune_scipy.py) can search the gains."""
import os
import tempfile

from . import _snakesim


def _failure_set(failures):
    if failures is None:
        return None
    if not isinstance(failures, dict):
        raise TypeError("failures: expected None or a dict(joints=..., times=..., modes=...)")
    return dict(failures)


def objective(scenario, params, failures=None, seeds=None, *, objective="mean_err_pos_after_failure", maxima=None,
              recovered_within=1.5, divergence_penalty=10.0, jobs=0, source=None, details=False):
    """The objective `snakesim tune` minimises, at one point: the scenario with `params` written in ({key: value};
    a number for an array key such as "controller.gains.K_phi" sets every entry), run over the failure set
    `failures` (None: the scenario alone; else dict(joints=[...] or "all", times=[...], modes=[...]), with the
    healthy baseline) once per seed of `seeds` (None: the scenario's), in parallel (jobs: 0 = every core).
    objective: a metric (its mean over the failure runs, a diverged run counting divergence_penalty),
    "recovered" (minus the fraction of recovered cells) or "recovery_ratio"; maxima: {metric: bound}
    constraints, as penalties. Returns the number, or with details=True a dict (objective, penalty,
    mean_err_pos_after_failure, healthy_mean_err_pos, recovered_cells, cells, diverged, runs).
    """
    return _snakesim._objective(scenario, {str(k): float(v) for k, v in dict(params).items()},
                                _failure_set(failures), None if seeds is None else [int(s) for s in seeds],
                                str(objective), {str(k): float(v) for k, v in (maxima or {}).items()},
                                float(recovered_within), float(divergence_penalty), int(jobs), source, bool(details))


def _param(p):
    if isinstance(p, dict):
        lo, hi = p["range"]
        return (str(p["key"]), float(lo), float(hi), bool(p.get("log", False)), bool(p.get("tie", False)))
    key, lo, hi, *rest = p
    return (str(key), float(lo), float(hi), bool(rest[0]) if rest else False, bool(rest[1]) if len(rest) > 1 else False)


def tune(scenario, params, failures=None, *, tune_seeds=None, eval_seeds=None, objective="mean_err_pos_after_failure",
         maxima=None, optimizer="bobyqa", budget=50, initial_step=0.1, per_joint=False, recovered_within=1.5,
         divergence_penalty=10.0,
         out=None, resume=False, jobs=0, source=None):
    """`snakesim tune`: params is a list of dict(key=..., range=(lo, hi), log=False, tie=False) or tuples
    (key, lo, hi[, log[, tie]]); failures, objective and maxima as objective(); tune_seeds (None: the scenario's)
    are what the optimiser sees, eval_seeds (disjoint) what the result is judged on; optimizer one of bobyqa,
    cobyla, neldermead, sbplx, crs2, isres, esch; initial_step: the local ones' first step (a fraction of
    each range); budget: evaluations (per joint with per_joint=True, which
    writes a gain schedule). out: the directory of history.csv, tune.json, tune.md and tuned.json (None: a
    temporary one); resume=True continues the tuning in out from its history. Returns tune.json as a dict.
    """
    plist = [_param(p) for p in params]
    args = (scenario, plist, _failure_set(failures), [int(s) for s in (tune_seeds or [])],
            [int(s) for s in (eval_seeds or [])], str(objective),
            {str(k): float(v) for k, v in (maxima or {}).items()}, str(optimizer), int(budget), float(initial_step),
            bool(per_joint),
            float(recovered_within), float(divergence_penalty))
    if out is None:
        if resume:
            raise TypeError("tune: resume=True needs out=DIR (the tuning to continue)")
        with tempfile.TemporaryDirectory(prefix="snakesim-tune-") as tmp:
            return _snakesim._tune(*args, tmp, False, int(jobs), source)
    return _snakesim._tune(*args, os.fspath(out), bool(resume), int(jobs), source)
