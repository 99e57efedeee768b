#!/usr/bin/env python3
"""Tune the cost-descent gains with SciPy's optimiser instead of NLopt's: snakesim.objective gives the very
objective `snakesim tune` minimises (the failure set run in parallel, divergence a penalty), so any optimiser
can search it. Here: K_phi (all entries one value) and K_w2's x, y entries on a log scale, Nelder-Mead, a
joint failing mid-run, tuned on seed 1 and judged on seeds the optimiser never saw.

    python3 examples/python/tune_scipy.py --scenario case2_right_turn --joint 5 --at 25 --evals 12

Needs Debian's python3-scipy.
"""
import argparse
import math

import numpy
import scipy.optimize

import snakesim


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="case2_right_turn")
    ap.add_argument("--joint", type=int, default=5, help="the joint that fails")
    ap.add_argument("--at", type=float, default=25.0, help="when it fails [s]")
    ap.add_argument("--duration", type=float, default=None, help="shorten the runs [s]")
    ap.add_argument("--tune-seeds", default="1", help="seeds the optimiser sees, e.g. 1,2")
    ap.add_argument("--eval-seeds", default="2,3", help="seeds it is judged on")
    ap.add_argument("--evals", type=int, default=12, help="objective evaluations (SciPy's maxfev)")
    a = ap.parse_args()

    doc = snakesim.load_scenario(a.scenario)
    if a.duration is not None:
        doc["duration"] = a.duration
    failures = dict(joints=[a.joint], times=[a.at], modes=["free"])
    tune_seeds = [int(s) for s in a.tune_seeds.split(",")]
    eval_seeds = [int(s) for s in a.eval_seeds.split(",")]
    keys = ["controller.gains.K_phi", "controller.gains.K_w2.0", "controller.gains.K_w2.1"]
    # The start: the paper's K_w2 (eq. 15) and K_phi = 20 on every joint (the paper's, but 10 on joint 1).
    start = {"controller.gains.K_phi": 20.0, "controller.gains.K_w2.0": 400.0, "controller.gains.K_w2.1": 400.0}

    def params(x):  # x: log10 of the values
        return {k: 10.0 ** v for k, v in zip(keys, x)}

    calls = []

    def f(x):
        value = snakesim.objective(doc, params(x), failures=failures, seeds=tune_seeds)
        calls.append(value)
        shown = ", ".join(f"{k[len('controller.gains.'):]}={v:.4g}" for k, v in params(x).items())
        print(f"  evaluation {len(calls)}: {shown} -> {value:.5f} m")
        return value

    x0 = numpy.log10([start[k] for k in keys])
    print(f"tuning {a.scenario}, joint {a.joint} failing at {a.at} s, seeds {tune_seeds}, {a.evals} evaluations")
    res = scipy.optimize.minimize(f, x0, method="Nelder-Mead", options={"maxfev": a.evals, "xatol": 1e-3})
    best = params(res.x)
    print(f"best on the tuning seeds: {res.fun:.5f} m after the failure (the start: {calls[0]:.5f} m)")
    judged = {name: snakesim.objective(doc, p, failures=failures, seeds=eval_seeds, details=True)
              for name, p in (("the paper's", {}), ("tuned", best))}
    for name, d in judged.items():
        print(f"evaluation seeds {eval_seeds}, {name} gains: mean e_pos after the failure "
              f"{d['mean_err_pos_after_failure']:.5f} m, healthy {d['healthy_mean_err_pos']:.5f} m, "
              f"recovered cells {d['recovered_cells']}/{d['cells']}")
    assert math.isfinite(res.fun)


if __name__ == "__main__":
    main()
