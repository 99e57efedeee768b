"""Case 1 of the paper from Python: run it, fail a joint half way, and draw the head path and the errors.

    PYTHONPATH=build/python python3 examples/python/case1_figure.py [--scenario case1_right_turn]
        [--duration 100] [--fail-at 60 --joint 5] [--out case1.png]

Steps the Simulation in Python (one control step at a time, so that a controller or a disturbance could act
between steps) and records the arrays that the figure shows: head path against the reference, e_x, e_y, e_theta
and the joint torques. Matplotlib: Debian's python3-matplotlib.
"""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import snakesim  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="case1_right_turn")
    p.add_argument("--duration", type=float, default=None, help="default: the scenario's")
    p.add_argument("--fail-at", type=float, default=None, help="fail --joint at this time [s] (default: never)")
    p.add_argument("--joint", type=int, default=5)
    p.add_argument("--out", default="case1.png")
    a = p.parse_args()

    sim = snakesim.Simulation(a.scenario)
    duration = a.duration if a.duration is not None else sim.scenario.get("duration", 20.0)
    steps = round(duration / sim.control_dt)
    t = numpy.empty(steps)
    head = numpy.empty((steps, 3))
    ref = numpy.empty((steps, 3))
    tau = numpy.empty((steps, sim.n - 1))
    for k in range(steps):
        if a.fail_at is not None and sim.t >= a.fail_at and not sim.failed()[a.joint - 1]:
            sim.fail_joint(a.joint)
        t[k], head[k], ref[k] = sim.t, sim.state()[:3], sim.reference()
        if not sim.step():
            print(f"diverged: {sim.divergence}")
            t, head, ref, tau = t[:k], head[:k], ref[:k], tau[:k]
            break
        tau[k] = sim.torque()
    e_theta = numpy.arctan2(numpy.sin(head[:, 2] - ref[:, 2]), numpy.cos(head[:, 2] - ref[:, 2]))

    fig, ax = plt.subplots(2, 2, figsize=(11, 7.5), constrained_layout=True)
    ax[0, 0].plot(ref[:, 0], ref[:, 1], "k--", label="reference $w^r$")
    ax[0, 0].plot(head[:, 0], head[:, 1], label="head $p_h$")
    ax[0, 0].set(xlabel="x [m]", ylabel="y [m]", title=f"{a.scenario}: head path", aspect="equal")
    ax[0, 0].legend()
    ax[0, 1].plot(t, head[:, 0] - ref[:, 0], label="$e_x$")
    ax[0, 1].plot(t, head[:, 1] - ref[:, 1], label="$e_y$")
    ax[0, 1].set(xlabel="t [s]", ylabel="[m]", title="position error")
    ax[0, 1].legend()
    ax[1, 0].plot(t, e_theta)
    ax[1, 0].set(xlabel="t [s]", ylabel="[rad]", title=r"heading error $e_\theta$")
    ax[1, 1].plot(t, tau, lw=0.6)
    ax[1, 1].set(xlabel="t [s]", ylabel="[N m]", title=r"joint torques $\tau_i$")
    if a.fail_at is not None:
        for axis in (ax[0, 1], ax[1, 0], ax[1, 1]):
            axis.axvline(a.fail_at, color="r", lw=0.8)
    fig.savefig(a.out, dpi=110)
    m = sim.metrics()
    print(f"{a.scenario}: {sim.t:.3g} s, max e_x {m['max_err_x']:.3f} m, max e_y {m['max_err_y']:.3f} m, "
          f"mean e_theta {m['mean_err_theta']:.4f} rad, failed joints {m['failed_joints']}; wrote {a.out}")
    assert math.isfinite(m["max_err_x"])


if __name__ == "__main__":
    main()
