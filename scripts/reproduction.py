#!/usr/bin/env python3
"""Everything under docs/reproduction, made by the current snakesim, and a sample of it checked.

    scripts/reproduction.py regen  --exe build/app/snakesim [--jobs N] [--only NAME,...]
    scripts/reproduction.py sample --exe build/app/snakesim [--work DIR]
    scripts/reproduction.py list

regen   reruns the commands behind every page (PAGES, below) and rewrites the pages: the files a command
        writes itself (reproduce's report, the atlases) and the tables of the hand-written pages, which sit
        between `<!-- begin: scripts/reproduction.py NAME -->` and `<!-- end: ... -->` markers. The prose
        around those tables is a person's reading of the numbers: reread it after a regeneration.
sample  reruns a few entries (SAMPLES: one atlas cell, one table row, one point of a figure's data) with
        the given binary and compares every column with the committed file exactly (wall times aside). It is
        the ctest test `reproduction_sample`: when the program's numbers move, it fails until the pages are
        regenerated (bash scripts/regen_reproduction.sh).

Adding a page: one `Page(...)` entry in PAGES (a name, what it writes, and the function that makes it), and
if its numbers are cheap to rerun, a `Sample(...)` entry (docs/contributing.md, "Docs that cannot go stale").
"""
import argparse
import csv
import io
import math
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPRO = os.path.join(ROOT, "docs", "reproduction")


class Context:
    def __init__(self, exe, jobs, work):
        self.exe, self.jobs, self.work = exe, jobs, work

    def snakesim(self, *args, quiet=True):
        cmd = [self.exe, *map(str, args)]
        print("+ snakesim " + " ".join(map(str, args)), flush=True)
        t = time.time()
        p = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE if quiet else None, stderr=subprocess.STDOUT,
                           text=True)
        if p.returncode not in (0, 3):  # 3: a run diverged, which the pages report
            sys.exit(f"reproduction: `{' '.join(cmd)}` exited with {p.returncode}:\n{p.stdout or ''}")
        print(f"  ({time.time() - t:.1f} s)", flush=True)
        return p.stdout or ""

    def version(self):
        return subprocess.run([self.exe, "--version"], capture_output=True, text=True).stdout.strip()


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    return float(s) if s not in ("", None) else math.nan


def g3(x):
    return "nan" if math.isnan(x) else f"{x:.3g}"


def replace_block(path, name, text):
    """Replaces the lines between the markers of block `name` in the page at `path`."""
    begin, end = f"<!-- begin: scripts/reproduction.py {name} -->", f"<!-- end: scripts/reproduction.py {name} -->"
    with open(path) as f:
        page = f.read()
    if begin not in page or end not in page:
        sys.exit(f"reproduction: {path} has no block {name} ({begin} ... {end})")
    a, b = page.index(begin) + len(begin), page.index(end)
    with open(path, "w") as f:
        f.write(page[:a] + "\n" + text.strip("\n") + "\n" + page[b:])
    print(f"  wrote the block {name} of {os.path.relpath(path, ROOT)}")


# --- the pages ------------------------------------------------------------------------------------------

ATLAS_ARGS = ["--joints", "all", "--times", "0,25,50", "--seeds", "1,2,3",
              "--controllers", "cost_descent,cost_descent_adaptive", "--tracked-below", "0.15"]


def make_report(ctx):
    ctx.snakesim("reproduce", "--out", "docs/reproduction", "--jobs", ctx.jobs)
    # The runs' traces and metrics (docs/reproduction/runs/, hundreds of MB) are not committed: moved into
    # the work directory, where `--work DIR` keeps them.
    runs = os.path.join(REPRO, "runs")
    if os.path.isdir(runs):
        import shutil
        dest = os.path.join(ctx.work, "reproduce_runs")
        shutil.rmtree(dest, ignore_errors=True)
        shutil.move(runs, dest)
        print(f"  moved docs/reproduction/runs to {dest}")


def make_atlas(case):
    def make(ctx):
        ctx.snakesim("atlas", f"{case}_right_turn", *ATLAS_ARGS, "--jobs", ctx.jobs,
                     "--out", f"docs/reproduction/atlas_{case}")
    return make


def make_self_collision(ctx):
    off = {r["scenario"]: r for r in read_csv(os.path.join(REPRO, "table.csv")) if r["plant"] == "box2d"}
    out = os.path.join(ctx.work, "table_self_collision")
    ctx.snakesim("table", "--plants", "box2d", "--set", "plant.box2d.self_collision=true", "--jobs", ctx.jobs,
                 "--out", out)
    on = {r["scenario"]: r for r in read_csv(os.path.join(out, "table.csv"))}
    keys = ["max_err_x", "max_err_y", "mean_err_theta", "max_abs_phi"]
    rows = ["| scenario | max e_x [m] | max e_y [m] | mean e_θ [rad] | max \\|φ\\| [rad] | |",
            "|---|---|---|---|---|---|"]
    for s in sorted(on):
        a, b = off[s], on[s]
        same = all(a[k] == b[k] for k in keys)
        rows.append(f"| {s} | " + " | ".join(f"{g3(num(a[k]))} → {g3(num(b[k]))}" for k in keys)
                    + f" | {'identical' if same else ''} |")
    text = (f"Measured {time.strftime('%Y-%m-%d')} with {ctx.version()} (the same binary for both tables).\n"
            "Cells: off → on.\n\n" + "\n".join(rows))
    replace_block(os.path.join(REPRO, "self_collision.md"), "table", text)


CONTROLLER_CASES = ["case1_right_turn", "case1_sine", "case2_right_turn", "case2_sine", "case3_right_turn",
                    "case3_sine"]
CONTROLLERS = ["cost_descent", "los_path_following", "cost_descent_adaptive"]


def run_metrics(ctx, name, scenario, *sets):
    out = os.path.join(ctx.work, "controllers", name)
    args = [a for s in sets for a in ("--set", s)]
    ctx.snakesim("run", scenario, *args, "--trace", "none", "--out", out)
    import json
    with open(os.path.join(out, "metrics.json")) as f:
        return json.load(f)


def f3(x):
    return "nan" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.3f}"


def make_controllers(ctx):
    page = os.path.join(REPRO, "controllers.md")
    rows = ["| scenario | controller | mean e_pos [m] | max e_pos [m] | mean e_θ [rad] | max e_θ after 10 s [rad] | "
            "max ‖τ‖ [N m] | max abs φ [rad] | diverged at [s] |", "|---|---|---|---|---|---|---|---|---|"]
    for c in CONTROLLER_CASES:
        for ctl in CONTROLLERS:
            m = run_metrics(ctx, f"{c}.{ctl}", c, f"controller.type={ctl}")
            d = m.get("diverged_at")
            rows.append(f"| {c} | {ctl} | {f3(m['mean_err_pos'])} | {f3(m['max_err_pos'])} | {f3(m['mean_err_theta'])} "
                        f"| {f3(m['max_err_theta_after_10s'])} | {g3(m['max_tau_norm'])} | {m['max_abs_phi']:.2f} "
                        f"| {'nan' if d is None else d} |")
    replace_block(page, "cases", "\n".join(rows))
    rows = ["| scenario | failed joint | at [s] | cost_descent mean e_pos [m] | adaptive mean e_pos [m] | "
            "cost_descent max e_pos | adaptive max e_pos | cost_descent mean e_θ | adaptive mean e_θ |",
            "|---|---|---|---|---|---|---|---|---|"]
    summary = {"cost_descent": [], "cost_descent_adaptive": []}
    for c in ["case2_right_turn", "case3_right_turn"]:
        for j in (3, 5, 8):
            for at in (0, 25, 50):
                m = {ctl: run_metrics(ctx, f"fail.{c}.{ctl}.j{j}.t{at}", c, f"controller.type={ctl}",
                                      f"failures.0.joint={j}", f"failures.0.at={at}") for ctl in summary}
                for ctl in summary:
                    summary[ctl].append(m[ctl])
                a, b = m["cost_descent"], m["cost_descent_adaptive"]
                rows.append(f"| {c} | {j} | {at} | {f3(a['mean_err_pos'])} | {f3(b['mean_err_pos'])} | "
                            f"{f3(a['max_err_pos'])} | {f3(b['max_err_pos'])} | {f3(a['mean_err_theta'])} | "
                            f"{f3(b['mean_err_theta'])} |")
    lines = ["\n".join(rows), ""]
    for ctl, ms in summary.items():
        e = sorted(x["mean_err_pos"] for x in ms)
        tracked = sum(1 for x in ms if not x["diverged"] and x["mean_err_pos"] <= 0.15)
        median = (e[len(e) // 2 - 1] + e[len(e) // 2]) / 2 if len(e) % 2 == 0 else e[len(e) // 2]
        lines.append(f"{ctl}: tracked (mean e_pos <= 0.15 m, not diverged) {tracked}/{len(ms)}, mean of mean e_pos "
                     f"{sum(e) / len(e):.3f} m, median {median:.3f} m")
    replace_block(page, "failures", "\n".join(lines))
    replace_block(page, "atlases", atlas_summary())
    replace_block(page, "measured", f"Measured {time.strftime('%Y-%m-%d')} with {ctx.version()}.")


def atlas_summary():
    """The atlases' comparison of the two cost-descent controllers, from their atlas.csv."""
    rows = ["| scenario | controller | baseline mean_err_pos (seeds 1-3) | single failures tracked (≤ 0.15 m) | "
            "mean_err_pos over the 81 failure runs | lower error than the other controller |",
            "|---|---|---|---|---|---|"]
    for case in ("case2", "case3"):
        data = read_csv(os.path.join(REPRO, f"atlas_{case}", "atlas.csv"))
        base = {c: [r for r in data if r["controller"] == c and r["joints"] == ""] for c in ("cost_descent",
                                                                                             "cost_descent_adaptive")}
        fail = {c: {(r["joints"], r["times"], r["seed"]): r for r in data if r["controller"] == c and r["joints"]}
                for c in base}
        for c, other in (("cost_descent", "cost_descent_adaptive"), ("cost_descent_adaptive", "cost_descent")):
            b = [num(r["mean_err_pos"]) for r in base[c]]
            f = fail[c]
            tracked = sum(1 for r in f.values() if r["tracked"] == "1")
            near = sum(1 for r in f.values() if r["diverged"] == "0" and num(r["mean_err_pos"]) <= 0.3)
            lower = sum(1 for k, r in f.items() if num(r["mean_err_pos"]) < num(fail[other][k]["mean_err_pos"]))
            btracked = sum(1 for r in base[c] if r["tracked"] == "1")
            name = c + (" (the paper's)" if c == "cost_descent" else "")
            equal = c != "cost_descent" and all(
                x["mean_err_pos"] == y["mean_err_pos"] for x, y in zip(base[c], base[other]))
            rows.append(f"| {case}_right_turn | {name} | {sum(b) / len(b):.3g} m, {btracked}/{len(b)}"
                        f"{' (bit-equal without failures)' if equal else ''} | "
                        f"{tracked} / {len(f)} ({near} at ≤ 0.3 m) | "
                        f"{sum(num(r['mean_err_pos']) for r in f.values()) / len(f):.3f} m | {lower} / {len(f)} |")
    return "\n".join(rows)


class Page:
    def __init__(self, name, writes, make):
        self.name, self.writes, self.make = name, writes, make


# One entry per page, in the order they must run (controllers reads the atlases; self_collision reads the
# report's table.csv).
PAGES = [
    Page("report", "report.md, summary.md, table.csv, sweep.csv, fig/ (snakesim reproduce)", make_report),
    Page("atlas_case2", "atlas_case2/ (snakesim atlas case2_right_turn " + " ".join(ATLAS_ARGS) + ")",
         make_atlas("case2")),
    Page("atlas_case3", "atlas_case3/ (snakesim atlas case3_right_turn, the same options)", make_atlas("case3")),
    Page("self_collision", "self_collision.md's table (snakesim table --set plant.box2d.self_collision=true)",
         make_self_collision),
    Page("controllers", "controllers.md's tables (snakesim run per case and controller; the atlases' csv)",
         make_controllers),
]


# --- the sample -----------------------------------------------------------------------------------------

class Sample:
    def __init__(self, what, args, out_csv, committed, key):
        self.what, self.args, self.out_csv, self.committed, self.key = what, args, out_csv, committed, key


SAMPLES = [
    Sample("one atlas cell: case2_right_turn, joint 5 failing at 25 s, seed 2, cost_descent",
           ["atlas", "case2_right_turn", "--joints", "5", "--times", "25", "--seeds", "2", "--controllers",
            "cost_descent", "--tracked-below", "0.15"], "atlas.csv", "atlas_case2/atlas.csv",
           {"joints": "5", "times": "25", "seed": "2", "controller": "cost_descent"}),
    Sample("one table row: case1_right_turn on the Box2D plant", ["table", "paper/case1_right_turn", "--plants", "box2d"],
           "table.csv", "table.csv", {"scenario": "case1_right_turn", "plant": "box2d"}),
    Sample("one point of Fig. 11's data: case1_sine at v_x = 0.1",
           ["sweep", "case1_sine", "--param", "reference.vx", "--from", "0.1", "--to", "0.1", "--step", "0.005"],
           "sweep.csv", "sweep.csv", {"reference.vx": "0.1"}),
]
IGNORED = {"wall_seconds"}


def same(a, b):
    if a == b:
        return True
    try:
        x, y = float(a), float(b)
    except ValueError:
        return False
    return x == y or (math.isnan(x) and math.isnan(y))


def find_row(rows, key, where):
    hits = [r for r in rows if all(r.get(k) == v for k, v in key.items())]
    if len(hits) != 1:
        sys.exit(f"reproduction: {where} has {len(hits)} rows with {key}, expected 1")
    return hits[0]


def run_sample(ctx):
    failed = 0
    for s in SAMPLES:
        out = os.path.join(ctx.work, re.sub(r"\W+", "_", s.args[0] + "_" + s.args[1]))
        ctx.snakesim(*s.args, "--jobs", ctx.jobs, "--out", out)
        committed = os.path.join(REPRO, s.committed)
        want = find_row(read_csv(committed), s.key, committed)
        got = find_row(read_csv(os.path.join(out, s.out_csv)), s.key, os.path.join(out, s.out_csv))
        cols = [c for c in want if c not in IGNORED]
        diff = [c for c in cols if not same(want[c], got.get(c))]
        if set(got) - set(want):
            diff += [f"{c} (not in the committed file)" for c in sorted(set(got) - set(want))]
        if diff:
            failed += 1
            print(f"DIFFERS: {s.what}: docs/reproduction/{s.committed} against this binary:")
            for c in diff[:12]:
                print(f"  {c}: committed {want.get(c)!r}, now {got.get(c)!r}")
        else:
            print(f"same: {s.what}: {len(cols)} columns of docs/reproduction/{s.committed}")
    if failed:
        print(f"\nreproduction: {failed} of {len(SAMPLES)} samples differ from docs/reproduction: the pages are stale."
              "\nRegenerate them with: bash scripts/regen_reproduction.sh (minutes; then reread their prose and commit)")
        return 1
    print(f"reproduction: all {len(SAMPLES)} samples equal the committed pages")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["regen", "sample", "list"])
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "app", "snakesim"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", help="regen: a comma-separated list of page names (default: all)")
    ap.add_argument("--work", help="a directory for the runs that are not pages (default: a temporary one)")
    a = ap.parse_args()
    if a.what == "list":
        for p in PAGES:
            print(f"{p.name:16} docs/reproduction/{p.writes}")
        for s in SAMPLES:
            print(f"sample: {s.what} -> docs/reproduction/{s.committed}")
        return 0
    if not os.access(a.exe, os.X_OK):
        sys.exit(f"reproduction: {a.exe} is not an executable (build it: bash scripts/build.sh)")
    with tempfile.TemporaryDirectory(prefix="snakesim-reproduction-") as tmp:
        work = a.work or tmp
        os.makedirs(work, exist_ok=True)
        ctx = Context(os.path.abspath(a.exe), a.jobs, os.path.abspath(work))
        if a.what == "sample":
            return run_sample(ctx)
        only = set(a.only.split(",")) if a.only else None
        unknown = (only or set()) - {p.name for p in PAGES}
        if unknown:
            sys.exit(f"reproduction: no page {', '.join(sorted(unknown))} (pages: {', '.join(p.name for p in PAGES)})")
        for p in PAGES:
            if only is None or p.name in only:
                print(f"== {p.name}: docs/reproduction/{p.writes}", flush=True)
                p.make(ctx)
    return 0


if __name__ == "__main__":
    sys.exit(main())
