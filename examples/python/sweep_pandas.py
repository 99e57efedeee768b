"""The Fig. 11 sweep of v_x from Python, into a pandas DataFrame (Debian: python3-pandas).

    PYTHONPATH=build/python python3 examples/python/sweep_pandas.py [--duration 150] [--step 0.01]
        [--csv out/fig11.csv]

snakesim.sweep runs case1_sine (the EKF with the paper's noise) once per reference.vx on every core, as
`snakesim sweep` does, and returns the columns of sweep.csv; pandas then picks the best speed.
"""
import argparse

import snakesim


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="case1_sine")
    p.add_argument("--duration", type=float, default=None, help="default: the scenario's (150 s)")
    p.add_argument("--start", type=float, default=0.01)
    p.add_argument("--stop", type=float, default=0.15)
    p.add_argument("--step", type=float, default=0.01)
    p.add_argument("--csv", default=None, help="also write the table here")
    a = p.parse_args()

    df = snakesim.sweep(a.scenario, "reference.vx", start=a.start, stop=a.stop, step=a.step, duration=a.duration,
                        as_dataframe=True)
    table = df[["reference.vx", "e_p", "e_o", "max_err_pos", "mean_err_theta", "diverged"]]
    print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    best = df.loc[df["e_p"].idxmin()]
    print(f"smallest e_p = {best['e_p']:.4g} at v_x = {best['reference.vx']:.3g} m/s; "
          f"{int(df['diverged'].sum())} of {len(df)} runs diverged")
    if a.csv:
        df.to_csv(a.csv, index=False)
        print(f"wrote {a.csv}")


if __name__ == "__main__":
    main()
