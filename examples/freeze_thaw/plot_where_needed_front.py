#!/usr/bin/python3
"""The trade of 'DEM RVE where needed' against the all-DEM run (issue 18): a markdown table and a
figure of the error against the cost.

  plot_where_needed_front.py REF_DIR NAME=DIR [NAME=DIR ...] [--figure FILE]

Each DIR holds a run's probes.csv, and DIR.log its output under /usr/bin/time -v (as
where_needed_front.sh writes them); REF_DIR is the all-DEM run. The DEM work is the runs' RVE
steps ("RVEs: N (F failed), S DEM steps in this run"), the memory the largest resident set size.
The deviations are over every probe record the runs share: S0's heave, largest, over the
reference's largest heave; M0's pore pressure, mean and largest (kPa). The front joins the runs
that no other run beats in both work and heave deviation.
"""
import argparse

import numpy as np

from run_log import read_cost


def load(d):
    return np.genfromtxt(d + "/probes.csv", delimiter=",", names=True, deletechars="")


def costs(d):
    c = read_cost(d + ".log", "plot_where_needed_front.py")
    return c.rves, c.steps, c.memory, c.seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("reference")
    ap.add_argument("runs", nargs="+", help="NAME=DIR")
    ap.add_argument("--figure")
    args = ap.parse_args()
    ref = load(args.reference)
    _, ref_steps, ref_memory, ref_wall = costs(args.reference)
    peak = np.max(np.abs(ref["S0:uy"]))
    rows = []
    print("| run | DEM work (RVE steps) | peak memory | wall time | RVEs at the end | S0 heave: largest "
          "deviation / largest heave | S0 at the end (mm) | M0 p: mean / largest deviation (kPa) |")
    print("|---|---|---|---|---|---|---|---|")
    print("| all-DEM reference | 1 (%.3g) | %.2f GB | %.0f s | - | - | %.2f | - |"
          % (ref_steps, ref_memory, ref_wall, 1e3 * ref["S0:uy"][-1]))
    for item in args.runs:
        name, d = item.split("=", 1)
        run = load(d)
        n = min(len(run), len(ref))
        if not np.allclose(run["time"][:n], ref["time"][:n]):
            raise SystemExit("%s: its probe times are not the reference's" % d)
        rves, steps, memory, wall = costs(d)
        du = np.max(np.abs(run["S0:uy"][:n] - ref["S0:uy"][:n])) / peak
        dp = np.abs(run["M0:p"][:n] - ref["M0:p"][:n]) / 1e3
        rows.append((name, steps / ref_steps, memory / ref_memory, 100 * du, dp.mean(), dp.max()))
        print("| %s | %.2f (%.3g) | %.2f (%.2f GB) | %.2f (%.0f s) | %d | %.2f%% | %.2f | %.1f / %.0f |"
              % (name, steps / ref_steps, steps, memory / ref_memory, memory, wall / ref_wall, wall,
                 rves, 100 * du, 1e3 * run["S0:uy"][n - 1], dp.mean(), dp.max()))
    if not args.figure:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    front = sorted((r for r in rows if not any(o[1] <= r[1] and o[3] < r[3] or o[1] < r[1] and o[3] <= r[3] for o in rows)),
                   key=lambda r: r[1])
    for ax, k, label in [(axes[0], 3, "S0 heave: largest deviation / largest heave (%)"),
                         (axes[1], 4, "M0 pore pressure: mean deviation (kPa)")]:
        for i, r in enumerate(rows):
            ax.plot(r[1], r[k], "o", color="tab:blue")
            ax.annotate("%s (memory %.2f)" % (r[0], r[2]), (r[1], r[k]), fontsize=7,
                        xytext=(6, 6 - 14 * (i % 2)), textcoords="offset points")
        ax.plot([1], [0], "s", color="black")
        ax.annotate(" all-DEM", (1, 0), fontsize=7)
        if k == 3:
            ax.plot([f[1] for f in front] + [1], [f[3] for f in front] + [0], "-", color="tab:blue",
                    alpha=0.5, label="front")
            ax.axhspan(0, 2, xmin=0, xmax=0.25 / 1.05, color="tab:green", alpha=0.15,
                       label="goal of issue 18 (2%, 1/4 of the work)")
            ax.legend(fontsize=8, loc="center right")
        else:
            ax.axhline(20, color="tab:green", alpha=0.5, label="goal: 20 kPa")
            ax.legend(fontsize=8, loc="upper right")
        ax.set_xlim(0, 1.05)
        ax.set_ylim(bottom=0)
        ax.set_xlabel("DEM work (RVE steps) / all-DEM run's")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    fig.suptitle("DEM RVE where needed against the all-DEM run, first cycle of medium.prm")
    fig.tight_layout()
    fig.savefig(args.figure, dpi=130)


if __name__ == "__main__":
    main()
