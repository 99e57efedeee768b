#!/usr/bin/env python3
"""The EKF's settings against the exact filter over the paper's grid (issue 23, "The estimator first").

For every filter setting given with --filters (mean/jacobian_every, e.g. rk4/1 is the exact filter), runs the
paper's right-turn and sine scenarios on the analytic model plant, for
  n = 10, 15, 20 (--sizes), K_phi = diag(10, 20, ..., 20) at every size (paper eq. 15),
  Case 1 (matched friction, no failure), Case 2 (matched, joint 5 free from t = 0),
  Case 3 (Table II plant against the Table I model, joint 5 free) and Case 3 without its failure,
  seeds 1-10 (--seeds),
each with `snakesim sweep --param seed` (every metric of metrics.json per run in sweep.csv), and writes a
markdown table: per cell the mean over the seeds of mean e_pos, max e_x, max e_y, mean e_theta (tracking) and
rms_est_err_phi (the RMS joint-angle estimation error over every joint, the unmeasured one included) for
each setting, and each setting's ratio to the reference (the first of --filters) per cell and pooled.

Standard library only. Example (the table in docs/reproduction/ekf_accuracy.md):
  nice -n 10 python3 scripts/ekf_accuracy_grid.py --snakesim build/app/snakesim \
      --filters rk4/1,taylor2/8,rk4/1/joseph --jobs 1 --work /tmp/ekf_grid \
      --out docs/reproduction/ekf_accuracy.md
Runs already in --work (a sweep.csv with every seed) are reused, so an interrupted grid resumes.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

CASES = [  # (label, paper file stem prefix, failure kept?)
    ("Case 1", "case1", True),
    ("Case 2", "case2", True),
    ("Case 3", "case3", True),
    ("Case 3, no failure", "case3", False),
]
REFERENCES = ["right_turn", "sine"]
METRICS = [  # (sweep.csv column, table heading)
    ("mean_err_pos", "mean e_pos [m]"),
    ("max_err_x", "max e_x [m]"),
    ("max_err_y", "max e_y [m]"),
    ("mean_err_theta", "mean e_θ [rad]"),
    ("rms_est_err_phi", "RMS φ̂ − φ [rad]"),
]


def scenario_of(root, stem, keep_failure, n, mean, every, extra):
    path = os.path.join(root, "assets", "scenarios", "paper", stem + ".json")
    with open(path) as f:
        s = json.load(f)
    s["name"] = f"{stem}_n{n}_{mean}_{every}" + ("" if keep_failure else "_nofail")
    s["plant"]["type"] = "model"
    s["robot"]["n"] = n
    s["controller"]["gains"]["K_phi"] = [10.0] + [20.0] * (n - 2)
    if not keep_failure:
        s["failures"] = []
    s.setdefault("estimator", {})
    s["estimator"]["mean"] = mean
    s["estimator"]["jacobian_every"] = every
    if extra == "joseph":  # the same filter to rounding (the noise floor of the chaotic closed loop)
        s["estimator"]["covariance_update"] = "joseph"
    return s


def run_cell(args, work, label, stem, keep, n, filt):
    mean, every, *extra = filt.split("/")
    every = int(every)
    extra = extra[0] if extra else ""
    name = f"{stem}_n{n}_{mean}_{every}" + (f"_{extra}" if extra else "") + ("" if keep else "_nofail")
    out = os.path.join(work, name)
    csv_path = os.path.join(out, "sweep.csv")
    seeds = list(range(1, args.seeds + 1))
    if os.path.exists(csv_path):
        with open(csv_path) as f:
            rows = list(csv.DictReader(f))
        if len(rows) == len(seeds):
            return rows
    os.makedirs(out, exist_ok=True)
    spath = os.path.join(out, "scenario.json")
    with open(spath, "w") as f:
        json.dump(scenario_of(args.root, stem, keep, n, mean, every, extra), f, indent=1)
    cmd = [args.snakesim, "sweep", spath, "--param", "seed", "--from", "1", "--to", str(args.seeds),
           "--step", "1", "--jobs", str(args.jobs), "--out", out]
    if args.duration:
        cmd += ["--duration", str(args.duration)]
    t0 = time.time()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    print(f"{name}: {time.time() - t0:.0f} s", file=sys.stderr, flush=True)
    with open(csv_path) as f:
        return list(csv.DictReader(f))


def mean_of(rows, key):
    vals = [float(r[key]) for r in rows if r.get("diverged") in ("0", "false", "False", "")]
    return sum(vals) / len(vals) if vals else math.nan


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--snakesim", default="build/app/snakesim")
    p.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    p.add_argument("--filters", default="rk4/1,taylor2/8",
                   help="mean/jacobian_every[/joseph], the first is the reference")
    p.add_argument("--sizes", default="10,15,20")
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--duration", type=float, default=0., help="override every scenario's duration [s]")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--work", default="/tmp/ekf_grid")
    p.add_argument("--out", default="-")
    args = p.parse_args()
    filters = args.filters.split(",")
    sizes = [int(x) for x in args.sizes.split(",")]
    t_start = time.time()
    cells = []  # (n, case label, reference, {filter: rows})
    for n in sizes:
        for label, prefix, keep in CASES:
            for ref in REFERENCES:
                stem = f"{prefix}_{ref}"
                rows = {f: run_cell(args, args.work, label, stem, keep, n, f) for f in filters}
                cells.append((n, label, ref, rows))
    ref_f = filters[0]
    lines = []
    lines.append(f"Mean over seeds 1-{args.seeds} per cell; in parentheses the ratio to `{ref_f}` "
                 f"(mean/jacobian_every). Model plant, paper noise, 1 ms control step.")
    lines.append("")
    head = "| n | case | reference | filter | " + " | ".join(h for _, h in METRICS) + " | diverged |"
    lines.append(head)
    lines.append("|" + "---|" * (5 + len(METRICS)))
    worst = {f: {k: (0., "") for k, _ in METRICS} for f in filters[1:]}
    pooled = {f: {k: [0., 0.] for k, _ in METRICS} for f in filters}
    for n, label, ref, rows in cells:
        base = {k: mean_of(rows[ref_f], k) for k, _ in METRICS}
        for f in filters:
            vals = []
            for k, _ in METRICS:
                v = mean_of(rows[f], k)
                pooled[f][k][0] += v
                pooled[f][k][1] += 1
                if f == ref_f:
                    vals.append(f"{v:.4g}")
                else:
                    r = v / base[k]
                    vals.append(f"{v:.4g} ({r:.3f})")
                    if r - 1. > worst[f][k][0]:
                        worst[f][k] = (r - 1., f"n = {n}, {label}, {ref}")
            div = sum(1 for r in rows[f] if r.get("diverged") not in ("0", "false", "False", ""))
            lines.append(f"| {n} | {label} | {ref} | `{f}` | " + " | ".join(vals) + f" | {div} |")
    lines.append("")
    lines.append("Pooled (mean of the cells' means) and the worst cell, against `" + ref_f + "`:")
    lines.append("")
    lines.append("| filter | " + " | ".join(h for _, h in METRICS) + " |")
    lines.append("|" + "---|" * (1 + len(METRICS)))
    for f in filters[1:]:
        cells_txt = []
        for k, _ in METRICS:
            r = (pooled[f][k][0] / pooled[f][k][1]) / (pooled[ref_f][k][0] / pooled[ref_f][k][1])
            w, where = worst[f][k]
            cells_txt.append(f"{r:.3f} (worst cell +{100. * w:.1f} %: {where})" if where else f"{r:.3f}")
        lines.append(f"| `{f}` | " + " | ".join(cells_txt) + " |")
    lines.append("")
    lines.append(f"({len(cells) * len(filters) * args.seeds} runs, {time.time() - t_start:.0f} s wall here.)")
    text = "\n".join(lines) + "\n"
    if args.out == "-":
        sys.stdout.write(text)
    else:
        with open(args.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
