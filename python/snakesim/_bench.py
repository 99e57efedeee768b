"""py_step_us for `snakesim bench` (bench/python_bench.cpp runs this as a child process):

    python3 -m snakesim._bench [--n 10] [--repeats 5] [--batch-seconds 0.2]

prints "py_step_us <median µs>" for one Simulation.step() called from Python, on the scenario of the C++
figure step_us.loop_truth.n<N> (bench/loop_bench.cpp: cost_descent on the sine reference, Box2D, true state,
serpenoid start at theta_1 = pi + pi/6, 1 ms steps), restarted every 20 simulated seconds. Time is this
thread's CPU time (time.thread_time, CLOCK_THREAD_CPUTIME_ID, as the C++ figures), median of the batches.
"""
import argparse
import math
import sys
import time


def bench_scenario(n):
    return {
        "name": f"bench_n{n}",
        "duration": 20.0,
        "robot": {"n": n},
        "plant": {"type": "box2d", "dt": 0.001},
        "controller": {"type": "cost_descent"},
        "reference": {"type": "sine"},
        "initial": {"theta_1": math.pi + math.pi / 6.0, "shape": "serpenoid"},
    }


def step_microseconds(n, repeats, batch_seconds):
    import snakesim

    sim = snakesim.Simulation(bench_scenario(n))
    step = sim.step

    def batch(calls):
        t0 = time.thread_time()
        done = 0
        while done < calls:
            chunk = min(1000, calls - done)
            for _ in range(chunk):
                if not step():
                    sim.reset()
            done += chunk
            if sim.t > 20.0:
                sim.reset()
        return time.thread_time() - t0

    calls = 1000
    while True:  # calibrate the batch size, as bench/bench_parts.cpp does
        s = batch(calls)
        if s > 0.02:
            calls = max(1000, int(calls * batch_seconds / s))
            break
        calls *= 4
    per_call = sorted(1e6 * batch(calls) / calls for _ in range(repeats))
    return per_call[len(per_call) // 2]


def main(argv):
    p = argparse.ArgumentParser(prog="python3 -m snakesim._bench")
    p.add_argument("--n", type=int, default=10)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--batch-seconds", type=float, default=0.2)
    a = p.parse_args(argv)
    print(f"py_step_us {step_microseconds(a.n, a.repeats, a.batch_seconds):.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
