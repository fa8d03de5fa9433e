#!/usr/bin/python3
"""MPM-DEM (caseN_dem.prm), MPM (caseN.prm) and Eqs. 58-60 on the same plots: pore pressure at the
probes 0.4 m and 1 m deep, and the displacement of the top points, for the three cases of Sec. 6.1.

usage: plot_dem.py [RESULTS_DIRECTORY] [FIGURE_DIRECTORY]
RESULTS_DIRECTORY holds output-caseN and output-caseN_dem (default: this directory); the figure
thermo_consolidation_dem.png goes to FIGURE_DIRECTORY (default: the same).
"""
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
PROBES = (("z04", 0.4), ("z10", 1.0))
colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
times = np.geomspace(1e-4, 1, 300)


def probes(name):
    path = os.path.join(results, "output-" + name, "probes.csv")
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="")


fig, ax = plt.subplots(2, 3, figsize=(14, 8))
for case in (1, 2, 3):
    dem, mpm = probes("case%d_dem" % case), probes("case%d" % case)
    a = ax[0, case - 1]
    for k, (name, depth) in enumerate(PROBES):
        a.plot(dem["time"], dem[name + ":p"] / 1e3, "-", lw=3, alpha=0.45, color=colors[k],
               label="MPM-DEM, depth %g m" % depth)
        a.plot(mpm["time"], mpm[name + ":p"] / 1e3, ":", lw=1.5, color=colors[k],
               label="MPM")
        a.plot(times, [analytical.solution(case, t, [depth])[1][0] / 1e3 for t in times], "--",
               lw=0.8, color="k")
    a.set(xscale="log", xlim=(1e-3, 1), xlabel="t (s)", ylabel="p (kPa)",
          title="case %d: pore pressure (dashed: Eqs. 58-60)" % case)
    a.legend(fontsize=7)
    a = ax[1, case - 1]
    a.plot(dem["time"], 1e3 * dem["top:uy"], "-", lw=3, alpha=0.45, color=colors[2],
           label="MPM-DEM")
    a.plot(mpm["time"], 1e3 * mpm["top:uy"], ":", lw=1.5, color=colors[2], label="MPM")
    a.plot(times, [1e3 * analytical.displacement(case, t, [0.005])[0] for t in times], "--",
           lw=0.8, color="k", label="Eq. 60")
    a.set(xscale="log", xlim=(1e-3, 1), xlabel="t (s)", ylabel="u (mm, up +)",
          title="case %d: displacement of the top points" % case)
    a.legend(fontsize=7)
fig.suptitle("MPM-DEM (a 400-grain RVE at each of the 200 points, 1 DEM step per MPM step), MPM "
             "and Eqs. 58-60")
fig.tight_layout()
out = os.path.join(figures, "thermo_consolidation_dem.png")
fig.savefig(out, dpi=110)
print("wrote", out)
