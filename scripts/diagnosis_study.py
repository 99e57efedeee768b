#!/usr/bin/env python3
"""The fault detector's study (issue 23): writes docs/reproduction/diagnosis.md's tables.

1. False alarms on healthy runs: the paper's scenarios with their failures removed (Cases 1-3 and the
   initial-error cases, both references), EKF, both plants, seeds 1-10 (--seeds), 100 s each
   (`snakesim sweep --param seed` per scenario and plant), with `diagnosis.detector: residual` and its
   defaults: false alarms and the largest CUSUM statistic (max_detector_statistic) against the threshold.
2. Failures of each joint 1..n-1 at t = 25 s (--at) in Case 1 and Case 3 (the right turn; Case 3's own
   failure replaced), seeds 1-3 (--failure-seeds), in each mode of --modes, on the scenario's plant (Box2D),
   run with the detectors residual (on_detect --on-detect, cut_power by default: the paper's recipe),
   residual with on_detect adapt (the controller and the filter take the diagnosed mode), oracle and none
   (`snakesim run --trace none` each): isolation (the declared joint and mode), detection delay, and the
   tracking cost after the failure (mean_err_pos_after_failure) of each against the oracle.

Standard library only; runs already in --work are reused (an interrupted study resumes). Example:
  nice -n 10 python3 scripts/diagnosis_study.py --snakesim build/app/snakesim --work /tmp/diag_study \
      --modes free,locked --out docs/reproduction/diagnosis.md
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import time

HEALTHY = ["case1_right_turn", "case1_sine", "case2_right_turn", "case2_sine", "case3_right_turn",
           "case3_sine", "case1_initial_error_right_turn", "case1_initial_error_sine"]
FAILURE_CASES = [("Case 1", "case1_right_turn"), ("Case 3", "case3_right_turn")]


def load(root, stem):
    with open(os.path.join(root, "assets", "scenarios", "paper", stem + ".json")) as f:
        return json.load(f)


def healthy_cell(args, stem, plant):
    out = os.path.join(args.work, "healthy", f"{stem}_{plant}")
    path = os.path.join(out, "sweep.csv")
    if os.path.exists(path):
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if len(rows) == args.seeds:
            return rows
    os.makedirs(out, exist_ok=True)
    s = load(args.root, stem)
    s["failures"] = []
    s["duration"] = args.duration
    s["plant"]["type"] = plant
    s["diagnosis"] = dict(args.diagnosis, detector="residual")
    spath = os.path.join(out, "scenario.json")
    with open(spath, "w") as f:
        json.dump(s, f, indent=1)
    t0 = time.time()
    subprocess.run([args.snakesim, "sweep", spath, "--param", "seed", "--from", "1", "--to", str(args.seeds),
                    "--step", "1", "--jobs", str(args.jobs), "--out", out], check=True,
                   stdout=subprocess.DEVNULL)
    print(f"healthy {stem} {plant}: {time.time() - t0:.0f} s", file=sys.stderr, flush=True)
    with open(path) as f:
        return list(csv.DictReader(f))


def failure_run(args, stem, joint, mode, seed, detector):
    name = f"{stem}_j{joint}_{mode}_s{seed}_{detector}"
    out = os.path.join(args.work, "failures", name)
    mpath = os.path.join(out, "metrics.json")
    if os.path.exists(mpath):
        with open(mpath) as f:
            return json.load(f)
    failure = {"joint": joint, "at": args.at}
    if mode != "free":
        failure["mode"] = mode
    diag = dict(args.diagnosis, detector=detector)
    if detector == "residual_adapt":
        diag = dict(detector="residual", on_detect="adapt")
    cmd = [args.snakesim, "run", stem, "--trace", "none", "--out", out,
           "--set", "failures=" + json.dumps([failure]), "--set", f"seed={seed}",
           "--set", "diagnosis=" + json.dumps(diag)]
    if args.failure_duration > 0:
        cmd += ["--duration", str(args.failure_duration)]
    # (A run that diverges, e.g. with `none`, still writes its metrics and exits 3: kept, marked diverged.)
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL)
    if r.returncode not in (0, 3) or not os.path.exists(mpath):
        raise SystemExit(f"{' '.join(cmd)}: exit {r.returncode}")
    with open(mpath) as f:
        return json.load(f)


def num(x):
    return math.nan if x is None or x == "" else float(x)


def fmt(x, spec=".3g"):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--snakesim", default="build/app/snakesim")
    p.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    p.add_argument("--work", default="/tmp/diag_study")
    p.add_argument("--out", default="-")
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--duration", type=float, default=100.)
    p.add_argument("--failure-seeds", type=int, default=3)
    p.add_argument("--failure-duration", type=float, default=0., help="[s], 0: the scenario's (100 s)")
    p.add_argument("--at", type=float, default=25.)
    p.add_argument("--modes", default="free")
    p.add_argument("--joints", default="", help="comma list (default every joint 1..n-1)")
    p.add_argument("--on-detect", default="cut_power")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--skip-healthy", action="store_true")
    args = p.parse_args()
    args.diagnosis = {"on_detect": args.on_detect}
    t_start = time.time()
    L = []
    L.append("Measured with `scripts/diagnosis_study.py` (the command in its docstring), the residual detector's")
    L.append("defaults (sim/diagnosis_options.h); regenerate with the same command.")
    L.append("")
    if not args.skip_healthy:
        L.append(f"## False alarms on healthy runs ({args.duration:g} s, seeds 1-{args.seeds})")
        L.append("")
        L.append("The paper's scenarios with their failures removed, EKF with the paper's noise; "
                 "`max g` is the largest CUSUM statistic of the run (max_detector_statistic) against the threshold.")
        L.append("")
        L.append("| scenario | plant | runs | false alarms | runs with one | max g (worst seed) | median of the runs' max g |")
        L.append("|---|---|---|---|---|---|---|")
        total_runs = total_alarms = 0
        worst = 0.
        for stem in HEALTHY:
            for plant in ("box2d", "model"):
                rows = healthy_cell(args, stem, plant)
                fa = [num(r["false_alarms"]) for r in rows]
                g = [num(r["max_detector_statistic"]) for r in rows]
                div = sum(1 for r in rows if r["diverged"] not in ("0", ""))
                total_runs += len(rows)
                total_alarms += sum(fa)
                worst = max(worst, max(g))
                L.append(f"| {stem} | {plant} | {len(rows)}{f' ({div} diverged)' if div else ''} | {sum(fa):g} | "
                         f"{sum(1 for x in fa if x > 0)} | {max(g):.1f} (seed {1 + g.index(max(g))}) | "
                         f"{statistics.median(g):.1f} |")
        L.append("")
        L.append(f"In all: {total_runs} runs, {total_alarms:g} false alarms; the largest statistic {worst:.1f} "
                 f"nats against the threshold. (Case 2 without its failure is Case 1's scenario: its rows repeat "
                 f"Case 1's.)")
        L.append("")
    modes = args.modes.split(",")
    for mode in modes:
        L.append(f"## {mode.capitalize()} failures at t = {args.at:g} s (seeds 1-{args.failure_seeds}, "
                 f"{args.failure_duration or 100:g} s runs, on_detect {args.on_detect})")
        L.append("")
        L.append("Per joint: runs isolated to that joint and mode by the residual detector, its detection delay "
                 "(median / worst), false alarms, and the mean e_pos after the failure with each detector.")
        L.append("")
        L.append(f"| case | joint | isolated | delay median / worst [s] | false alarms ({args.on_detect} / adapt) | "
                 f"e_pos after: residual ({args.on_detect}) | residual (adapt) | oracle | none [m] |")
        L.append("|---|---|---|---|---|---|---|---|---|")
        for label, stem in FAILURE_CASES:
            n = load(args.root, stem)["robot"]["n"]
            joints = [int(j) for j in args.joints.split(",")] if args.joints else list(range(1, n))
            all_iso = all_runs = 0
            dets = ("residual", "residual_adapt", "oracle", "none")
            delays, cost = [], {k: [] for k in dets}
            for j in joints:
                iso, d, fa, fa_adapt, e = 0, [], 0, 0, {k: [] for k in dets}
                div = {k: 0 for k in dets}
                for seed in range(1, args.failure_seeds + 1):
                    for det in dets:
                        m = failure_run(args, stem, j, mode, seed, det)
                        e[det].append(num(m.get("mean_err_pos_after_failure")))
                        div[det] += bool(m.get("diverged"))
                        if det == "residual_adapt":
                            fa_adapt += num(m.get("false_alarms"))
                        if det != "residual":
                            continue
                        ok = num(m.get("detected_joint")) == j and num(m.get("detected_mode")) == (
                            1 if mode == "free" else {"locked": 2, "weak": 3}.get(mode, -1))
                        iso += ok
                        if not math.isnan(num(m.get("detect_delay"))):
                            d.append(num(m.get("detect_delay")))
                        fa += num(m.get("false_alarms"))
                all_iso += iso
                all_runs += args.failure_seeds
                delays += d
                for k in cost:
                    cost[k] += e[k]
                med = statistics.median(d) if d else math.nan
                def cell(k):  # (a diverged run's mean is up to its divergence)
                    return fmt(statistics.mean(e[k])) + (f" ({div[k]} diverged)" if div[k] else "")
                L.append(f"| {label} | {j} | {iso}/{args.failure_seeds} | {fmt(med)} / {fmt(max(d) if d else math.nan)} "
                         f"| {fa:g} / {fa_adapt:g} | {cell('residual')} | {cell('residual_adapt')} | {cell('oracle')} | "
                         f"{cell('none')} |")
            med = statistics.median(delays) if delays else math.nan
            mean = {k: statistics.mean(v) for k, v in cost.items()}
            L.append(f"| **{label}** | all | **{all_iso}/{all_runs}** | **{fmt(med)} / "
                     f"{fmt(max(delays) if delays else math.nan)}** | | **{fmt(mean['residual'])}** "
                     f"({mean['residual'] / mean['oracle']:.3f} × oracle) | **{fmt(mean['residual_adapt'])}** "
                     f"({mean['residual_adapt'] / mean['oracle']:.3f} × oracle) | **{fmt(mean['oracle'])}** | "
                     f"**{fmt(mean['none'])}** |")
        L.append("")
    L.append(f"({time.time() - t_start:.0f} s wall for what was not already in {args.work}.)")
    text = "\n".join(L) + "\n"
    if args.out == "-":
        sys.stdout.write(text)
    else:
        with open(args.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
