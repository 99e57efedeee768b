#!/usr/bin/env python3
"""The tables of docs/reproduction/failure_modes.md from an atlas.csv (snakesim atlas ... --modes free,locked,weak).

    python3 docs/reproduction/failure_modes/tables.py docs/reproduction/failure_modes/case2_right_turn/atlas.csv

Every figure is computed from the csv: the mean e_pos after the failure (mean_err_pos_after_failure, docs/model.md
R1) over the failed runs, diverged runs included with their value up to the divergence; recovered and tracked as
the atlas defines them (`recovered`, `tracked` columns); a cell (joint, time, mode) recovered when >= 70 % of
its seeds are; the most critical joint has the most diverged runs, then the largest mean after the failure."""
import csv
import math
import sys
from collections import defaultdict


def mean(xs):
    xs = [x for x in xs if not math.isnan(x)]
    return sum(xs) / len(xs) if xs else float("nan")


def main(path):
    rows = list(csv.DictReader(open(path)))
    base = [r for r in rows if r["joints"] == ""]
    fail = [r for r in rows if r["joints"] != "" and "," not in r["joints"]]
    f = lambda r, k: float(r[k])
    ctrls = sorted({r["controller"] for r in fail}, key=lambda c: (len(c), c))
    modes = [m for m in ("free", "locked", "weak", "intermittent", "sensor_frozen", "sensor_bias")
             if any(r["mode"] == m for r in fail)]
    joints = sorted({int(r["joints"]) for r in fail})
    times = sorted({float(r["times"]) for r in fail})
    ft = lambda t: f"{t:g}"
    print("| controller | mode | healthy mean e_pos [m] | mean e_pos after failure [m] | max ‖τ‖ [N m] | "
          "recovered cells (of %d) | recovered runs | tracked runs (≤ 0.15 m) | diverged runs | "
          "most critical joint (mean after failure) |" % (len(joints) * len(times)))
    print("|---|---|---|---|---|---|---|---|---|---|")
    per_joint = {}
    for c in ctrls:
        healthy = mean([f(r, "mean_err_pos") for r in base if r["controller"] == c])
        for m in modes:
            rs = [r for r in fail if r["controller"] == c and r["mode"] == m]
            cells = defaultdict(list)
            for r in rs:
                cells[(r["joints"], r["times"])].append(r)
            rec_cells = sum(1 for v in cells.values() if sum(int(r["recovered"]) for r in v) >= 0.7 * len(v))
            pj = {}
            for j in joints:
                jr = [r for r in rs if int(r["joints"]) == j]
                pj[j] = (mean([f(r, "mean_err_pos_after_failure") for r in jr]), sum(int(r["diverged"]) for r in jr))
            per_joint[(c, m)] = pj
            worst = max(joints, key=lambda j: (pj[j][1], pj[j][0]))  # most diverged runs, then the largest mean
            wd = f", {pj[worst][1]} diverged" if pj[worst][1] else ""
            print(f"| {c} | {m} | {healthy:.3f} | {mean([f(r, 'mean_err_pos_after_failure') for r in rs]):.3f} | "
                  f"{max(f(r, 'max_tau_norm') for r in rs):.2f} | {rec_cells} | "
                  f"{sum(int(r['recovered']) for r in rs)}/{len(rs)} | {sum(int(r['tracked']) for r in rs)}/{len(rs)} | "
                  f"{sum(int(r['diverged']) for r in rs)} | {worst} ({pj[worst][0]:.3f} m{wd}) |")
    print()
    print("| joint | " + " | ".join(f"{c.replace('cost_descent_adaptive', 'adaptive')} {m}" for c in ctrls for m in modes) + " |")
    print("|---|" + "---|" * (len(ctrls) * len(modes)))
    for j in joints:
        cells = []
        for c in ctrls:
            for m in modes:
                v, d = per_joint[(c, m)][j]
                cells.append(f"{v:.3f}" + (f" ({d} div)" if d else ""))
        print(f"| {j} | " + " | ".join(cells) + " |")
    print()
    print("| controller | mode | " + " | ".join(f"t = {ft(t)}" for t in times) + " |")
    print("|---|---|" + "---|" * len(times))
    for c in ctrls:
        for m in modes:
            vals = [mean([f(r, "mean_err_pos_after_failure") for r in fail
                          if r["controller"] == c and r["mode"] == m and float(r["times"]) == t]) for t in times]
            print(f"| {c} | {m} | " + " | ".join(f"{v:.3f}" for v in vals) + " |")
    print()
    # Rows where the two controllers differ (same joint, time, mode, seed).
    key = lambda r: (r["joints"], r["times"], r["mode"], r["seed"])
    if len(ctrls) == 2:
        a = {key(r): r for r in fail if r["controller"] == ctrls[0]}
        b = {key(r): r for r in fail if r["controller"] == ctrls[1]}
        skip = {"controller", "wall_seconds"}
        for m in modes:
            ks = [k for k in a if k[2] == m and k in b]
            same = sum(1 for k in ks if all(a[k][x] == b[k][x] for x in a[k] if x not in skip))
            print(f"mode {m}: {same}/{len(ks)} rows equal between {ctrls[0]} and {ctrls[1]} (every metric)")


if __name__ == "__main__":
    main(sys.argv[1])
