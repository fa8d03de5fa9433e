#!/usr/bin/python3
"""Draws the convergence of the heat step with phase change (doc/mpm.md) from the CSV that
freezing_convergence.sh writes (the cooled column in space and time, the Stefan problem, the thaw),
and prints the observed orders.

    /usr/bin/python3 contrib/benchmarks/plot_freezing_convergence.py convergence.csv doc/figures
"""
import csv
import itertools
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_freezing_convergence.py CONVERGENCE.csv FIGURE_DIR")
    rows = list(csv.DictReader(open(sys.argv[1])))
    if not rows:
        sys.exit("plot_freezing_convergence.py: no rows in " + sys.argv[1])

    def pick(study, t):
        return [r for r in rows if r["study"] == study and abs(float(r["t"]) - t) < 1e-9]

    fig, ax = plt.subplots(1, 4, figsize=(17, 4))
    for t, marker in ((0.1, "o"), (0.2, "s"), (0.5, "^")):
        space = pick("space", t)
        h = [float(r["h"]) for r in space]
        e = [float(r["max_error"]) for r in space]
        ax[0].loglog(h, e, marker + "-", label="t = %g s" % t)
        orders = [math.log(e[k] / e[k + 1]) / math.log(h[k] / h[k + 1]) for k in range(len(h) - 1)]
        print("space, t = %g s: errors %s C, orders %s" % (
            t, ", ".join("%.4f" % x for x in e), ", ".join("%.2f" % x for x in orders)))
        time = pick("time", t)
        dt = [float(r["dt"]) for r in time]
        et = [float(r["max_error"]) for r in time]
        ax[1].semilogx(dt, et, marker + "-", label="t = %g s" % t)
        print("time (h = 0.2 m), t = %g s: dt %s, errors %s C" % (
            t, ", ".join("%g" % x for x in dt), ", ".join("%.4f" % x for x in et)))
    h = [float(r["h"]) for r in pick("space", 0.5)]
    ax[0].loglog(h, [0.02 * (x / 0.2) ** 2 for x in h], "k--", label="slope 2")
    ax[0].set_xlabel("cell size h (m)")
    ax[0].set_ylabel("largest |T - T_ref| over the points (C)")
    ax[0].set_title("column cooled from 0 C: cell size\n(dt = 6.25e-6 s)")
    ax[0].legend()
    ax[1].set_xlabel("time step (s)")
    ax[1].set_ylabel("largest |T - T_ref| over the points (C)")
    ax[1].set_title("the same: time step (h = 0.2 m)")
    ax[1].legend()
    for t, marker in ((0.1, "o"), (0.2, "s")):
        stefan = pick("stefan", t)
        h = [float(r["h"]) for r in stefan]
        d = [abs(float(r["front"]) - float(r["front_neumann"])) for r in stefan]
        d_ref = [abs(float(r["front_reference"]) - float(r["front_neumann"])) for r in stefan]
        ax[2].loglog(h, d, marker + "-", label="Frost, t = %g s" % t)
        print("Stefan, t = %g s: |front - X| %s m (reference at 0.02 m: %.4f m)" % (
            t, ", ".join("%.4f" % x for x in d), d_ref[0]))
    ax[2].loglog(h, [x / 2 for x in h], "k--", label="h / 2 (half a cell)")
    ax[2].set_xlabel("cell size h (m)")
    ax[2].set_ylabel("|front - X(t)| (m)")
    ax[2].set_title("Stefan problem: front against Neumann")
    ax[2].legend()
    thaw_times = sorted({float(r["t"]) for r in rows if r["study"] == "thaw"})
    if not thaw_times:
        sys.exit("plot_freezing_convergence.py: no thaw rows in " + sys.argv[1] +
                 " (freezing_convergence.sh writes them)")
    for t, marker in zip(thaw_times, itertools.cycle("osv^")):
        thaw = pick("thaw", t)
        h = [float(r["h"]) for r in thaw]
        e = [float(r["max_error"]) for r in thaw]
        if min(e) <= 0:
            sys.exit("plot_freezing_convergence.py: a thaw error at t = %g s is not positive; "
                     "the orders need positive errors" % t)
        ax[3].loglog(h, e, marker + "-", label="t = %g s" % t)
        orders = [math.log(e[k] / e[k + 1]) / math.log(h[k] / h[k + 1]) for k in range(len(h) - 1)]
        print("thaw, t = %g s: errors %s C, orders %s" % (
            t, ", ".join("%.4f" % x for x in e), ", ".join("%.2f" % x for x in orders)))
    ax[3].axhline(0.15, color="k", ls=":", label="0.15 C")
    ax[3].set_xlabel("cell size h (m)")
    ax[3].set_ylabel("largest |T - T_ref| over the points (C)")
    ax[3].set_title("column thawed from -5 C (top +5 C): cell size\n(dt = 6.25e-6 s)")
    ax[3].legend()
    fig.tight_layout()
    out = sys.argv[2] + "/freezing_convergence.png"
    fig.savefig(out, dpi=110)
    print("wrote " + out)


if __name__ == "__main__":
    main()
