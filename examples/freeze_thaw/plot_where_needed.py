"""The RVE zone of 'DEM RVE where needed' next to the freezing front, and the run against the
all-DEM reference (doc/freeze_thaw.md, "A DEM RVE only where needed").

  /usr/bin/python3 plot_where_needed.py RUN REFERENCE OUTDIR

RUN and REFERENCE are output directories of medium.prm with the two models (e.g.
output-study-medium/where_needed and output-medium). Writes OUTDIR/freeze_thaw_where_needed.png:
the points with an RVE and the frozen points (S_l < 1/2) at the particle outputs over the first
cycle, and over time the promoted fraction, the S0 heave and the M0 pore pressure of both runs.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cyclic_thermal"))
import vtu  # noqa: E402

run, reference, outdir = sys.argv[1:4]
times = [0.25, 0.5, 0.75, 1.0]
fig = plt.figure(figsize=(14, 8))
for k, time in enumerate(times):
    ax = fig.add_subplot(2, 4, k + 1)
    t, xyz, f = vtu.read_particles(run, time)
    rve = f["rve"] > 0.5
    frozen = f["Sl"] < 0.5
    ax.scatter(xyz[~rve, 0], xyz[~rve, 1], s=1, c="0.85", label="continuum")
    ax.scatter(xyz[rve, 0], xyz[rve, 1], s=1, c="tab:blue", label="DEM RVE")
    ax.scatter(xyz[frozen, 0], xyz[frozen, 1], s=1, c="tab:red", alpha=0.5, label="S_l < 1/2")
    ax.set_title(f"t = {t:g} s: {rve.sum()} of {rve.size} RVEs")
    ax.set_xlim(0, 12)
    ax.set_ylim(0, 9.4)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    if k == 0:
        ax.set_ylabel("y (m)")
        ax.legend(loc="lower right", markerscale=8, fontsize=7)

r = np.genfromtxt(os.path.join(run, "rves.csv"), delimiter=",", names=True)
ax = fig.add_subplot(2, 3, 4)
ax.plot(r["time"], r["rves"] / r["points"], "tab:blue")
ax.set_xlabel("t (s)")
ax.set_ylabel("points with an RVE")
ax.set_ylim(0, 1)

a = np.genfromtxt(os.path.join(run, "probes.csv"), delimiter=",", names=True, deletechars="")
b = np.genfromtxt(os.path.join(reference, "probes.csv"), delimiter=",", names=True, deletechars="")
b = b[b["time"] <= a["time"][-1] + 1e-9]
ax = fig.add_subplot(2, 3, 5)
ax.plot(b["time"], 1e3 * b["S0:uy"], "k", label="DEM RVE")
ax.plot(a["time"], 1e3 * a["S0:uy"], "tab:blue", ls="--", label="DEM RVE where needed")
ax.set_xlabel("t (s)")
ax.set_ylabel("heave of S0 (mm)")
ax.legend(fontsize=8)
ax = fig.add_subplot(2, 3, 6)
ax.plot(b["time"], 1e-3 * b["M0:p"], "k", label="DEM RVE")
ax.plot(a["time"], 1e-3 * a["M0:p"], "tab:blue", ls="--", label="DEM RVE where needed")
ax.set_xlabel("t (s)")
ax.set_ylabel("p at M0 (kPa)")
fig.tight_layout()
out = os.path.join(outdir, "freeze_thaw_where_needed.png")
fig.savefig(out, dpi=110)
print("wrote", out)
