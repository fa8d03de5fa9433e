#!/usr/bin/python3
"""Figures of the cyclic thermal example (paper Sec. 6.2): pore-pressure contours of the first cycle
(Fig. 10) and histories of pore pressure and vertical displacement at M0, B6 and M6 (Fig. 11),
MPM-DEM against MPM.

usage: plot.py [RESULTS_DIRECTORY] [FIGURE_DIRECTORY]
RESULTS_DIRECTORY holds output-mpm and output-mpm_dem (default: this directory); the figures
cyclic_thermal_fig10.png and cyclic_thermal_fig11.png go to FIGURE_DIRECTORY (default: the same).
A missing run is left out.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import vtu

here = os.path.dirname(os.path.abspath(__file__))
results = sys.argv[1] if len(sys.argv) > 1 else here
figures = sys.argv[2] if len(sys.argv) > 2 else results
runs = [(name, label) for name, label in (("mpm", "MPM"), ("mpm_dem", "MPM-DEM"))
        if os.path.exists(os.path.join(results, "output-" + name, "probes.csv"))]
colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]

# Fig. 10: pore pressure in the first cycle.
times = (0.25, 0.5, 0.75)
fig, ax = plt.subplots(len(runs), len(times), figsize=(13, 3.6 * len(runs)), squeeze=False)
for i, (name, label) in enumerate(runs):
    for j, t in enumerate(times):
        t_out, x, f = vtu.read_particles(os.path.join(results, "output-" + name), t)
        a = ax[i, j]
        lim = np.max(np.abs(f["p"])) / 1e3
        c = a.tricontourf(x[:, 0], x[:, 1], f["p"] / 1e3, levels=np.linspace(-lim, lim, 21),
                          cmap="RdBu_r")
        fig.colorbar(c, ax=a, label="p (kPa)")
        a.plot([0, 0], [3, 9], "k-", lw=3)
        a.set(aspect="equal", title="%s, t = %g s" % (label, t_out), xlabel="x (m)",
              ylabel="y (m)")
fig.tight_layout()
fig.savefig(os.path.join(figures, "cyclic_thermal_fig10.png"), dpi=100)

# Fig. 11: histories at the probes.
fig, ax = plt.subplots(2, 3, figsize=(14, 7))
for i, (name, label) in enumerate(runs):
    d = np.genfromtxt(os.path.join(results, "output-" + name, "probes.csv"), delimiter=",",
                      names=True, deletechars="")
    style = dict(lw=2.5, alpha=0.5) if name == "mpm_dem" else dict(lw=1, ls="--", color="k")
    for j, probe in enumerate(("M0", "B6", "M6")):
        ax[0, j].plot(d["time"], d[probe + ":p"] / 1e3, label=label,
                      **(dict(style, color=colors[j]) if name == "mpm_dem" else style))
        ax[1, j].plot(d["time"], 1e3 * d[probe + ":uy"], label=label,
                      **(dict(style, color=colors[j]) if name == "mpm_dem" else style))
        ax[0, j].set(title="%s: pore pressure" % probe, xlabel="t (s)", ylabel="p (kPa)")
        ax[1, j].set(title="%s: vertical displacement" % probe, xlabel="t (s)",
                     ylabel="u_y (mm)")
for a in ax.flat:
    a.legend(fontsize=8)
fig.suptitle("Cyclic thermal loading (Sec. 6.2): T_b = 5 - 5 sin(2 pi t) C on x = 0, 3 m < y < 9 m")
fig.tight_layout()
fig.savefig(os.path.join(figures, "cyclic_thermal_fig11.png"), dpi=100)
print("wrote", os.path.join(figures, "cyclic_thermal_fig10.png"), "and _fig11.png")
