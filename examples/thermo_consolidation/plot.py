#!/usr/bin/python3
"""Plots the paper's Figs. 7 and 8 (Sec. 6.1) from the Frost runs of case1-3.prm, with Eqs. 58-60
over them.

usage: plot.py [RESULTS_DIRECTORY] [FIGURE_DIRECTORY]
RESULTS_DIRECTORY holds output-case1 .. output-case3 (default: this directory); the figures
thermo_consolidation_fig7.png and _fig8.png go to FIGURE_DIRECTORY (default: the same).
"""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import analytical

here = os.path.dirname(os.path.abspath(__file__))
results = sys.argv[1] if len(sys.argv) > 1 else here
figures = sys.argv[2] if len(sys.argv) > 2 else results
TIMES = (0.01, 0.032, 0.1, 0.32, 1.0)
PROBES = (("z04", 0.4), ("z10", 1.0))


def snapshot(case, t):
    path = os.path.join(results, "output-case%d" % case, "particles_t=%g.csv" % t)
    d = np.genfromtxt(path, delimiter=",", names=True)
    depth = analytical.H - (d["y"] - d["uy"])
    order = np.argsort(depth)
    return depth[order], d["T"][order], d["p"][order]


def probes(case):
    path = os.path.join(results, "output-case%d" % case, "probes.csv")
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="")


depths = np.linspace(0, analytical.H, 201)
times = np.geomspace(1e-4, 1, 300)
colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]

# Fig. 7: temperature of case 2 against depth and time; displacement of the top of all cases.
fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
for k, t in enumerate(TIMES):
    depth, T, _ = snapshot(2, t)
    ax[0].plot(T, depth, "o", ms=3, color=colors[k], mfc="none")
    ax[0].plot(analytical.solution(2, t, depths)[0], depths, "-", color=colors[k],
               label="t = %g s" % t)
ax[0].invert_yaxis()
ax[0].set(xlabel="T (C)", ylabel="depth (m)", title="(a) case 2: temperature")
ax[0].legend(fontsize=8)
data = probes(2)
for k, (name, depth) in enumerate(PROBES):
    ax[1].plot(data["time"], data[name + ":T"], "-", lw=3, alpha=0.4, color=colors[k])
    ax[1].plot(times, [analytical.solution(2, t, [depth])[0][0] for t in times], "--",
               color=colors[k], label="depth %g m" % depth)
ax[1].set(xscale="log", xlabel="t (s)", ylabel="T (C)", title="(b) case 2: temperature")
ax[1].legend(fontsize=8)
for case in (1, 2, 3):
    data = probes(case)
    ax[2].plot(data["time"], 1e3 * data["top:uy"], "-", lw=3, alpha=0.4, color=colors[case - 1])
    d_top = 0.005  # the top row of points, half a point spacing below the surface
    ax[2].plot(times, [1e3 * analytical.displacement(case, t, [d_top])[0] for t in times], "--",
               color=colors[case - 1], label="case %d" % case)
ax[2].set(xscale="log", xlabel="t (s)", ylabel="u (mm, up +)",
          title="(c) displacement of the top points")
ax[2].legend(fontsize=8)
fig.suptitle("Frost (thick, symbols) and Eqs. 58-60 (thin): 50 cells, 2x2 GIMP points, dt = 1e-4 s")
fig.tight_layout()
fig.savefig(os.path.join(figures, "thermo_consolidation_fig7.png"), dpi=110)

# Fig. 8: pore pressure against depth and against time, all cases.
fig, ax = plt.subplots(2, 3, figsize=(14, 8))
for case in (1, 2, 3):
    a = ax[0, case - 1]
    for k, t in enumerate(TIMES):
        depth, _, p = snapshot(case, t)
        a.plot(p / 1e3, depth, "o", ms=3, color=colors[k], mfc="none")
        a.plot(analytical.solution(case, t, depths)[1] / 1e3, depths, "-", color=colors[k],
               label="t = %g s" % t)
    a.invert_yaxis()
    a.set(xlabel="p (kPa)", ylabel="depth (m)", title="case %d: pore pressure" % case)
    a.legend(fontsize=8)
    a = ax[1, case - 1]
    data = probes(case)
    for k, (name, depth) in enumerate(PROBES):
        a.plot(data["time"], data[name + ":p"] / 1e3, "-", lw=3, alpha=0.4, color=colors[k])
        a.plot(times, [analytical.solution(case, t, [depth])[1][0] / 1e3 for t in times], "--",
               color=colors[k], label="depth %g m" % depth)
    a.set(xscale="log", xlabel="t (s)", ylabel="p (kPa)", title="case %d: pore pressure" % case)
    a.legend(fontsize=8)
fig.suptitle("Frost (thick, symbols) and Eqs. 58-60 (thin)")
fig.tight_layout()
fig.savefig(os.path.join(figures, "thermo_consolidation_fig8.png"), dpi=110)
print("wrote", os.path.join(figures, "thermo_consolidation_fig7.png"), "and _fig8.png")
