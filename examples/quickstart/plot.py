#!/usr/bin/python3
"""The quickstart's figure: heave of the ground (S0, S1), pore pressure and temperature next to the
source (M0, M1, M2), and the ice bonds of all RVEs, over the freeze-thaw cycle.

usage: plot.py [OUTPUT_DIRECTORY] [FIGURE]
OUTPUT_DIRECTORY is what quickstart.prm wrote (default: output-quickstart); FIGURE defaults to
OUTPUT_DIRECTORY/quickstart.png.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

directory = sys.argv[1] if len(sys.argv) > 1 else "output-quickstart"
figure = sys.argv[2] if len(sys.argv) > 2 else os.path.join(directory, "quickstart.png")
probes = np.genfromtxt(os.path.join(directory, "probes.csv"), delimiter=",", names=True)
rves = np.genfromtxt(os.path.join(directory, "rves.csv"), delimiter=",", names=True)
t = probes["time"]

fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
for name in ("S0", "S1"):
    ax[0, 0].plot(t, 100 * probes[name + "uy"], label=name)
ax[0, 0].set_ylabel("vertical displacement (cm, heave +)")
ax[0, 0].set_title("heave of the ground")
for name in ("M0", "M1", "M2"):
    ax[0, 1].plot(t, probes[name + "p"] / 1e3, label=name)
    ax[1, 0].plot(t, probes[name + "T"], label=name)
ax[0, 1].set_ylabel("pore pressure (kPa)")
ax[0, 1].set_title("pore pressure next to the source")
ax[1, 0].set_ylabel("T (C)")
ax[1, 0].set_title("temperature")
ax[1, 1].plot(rves["time"], rves["intact_bonds"], label="intact")
ax[1, 1].plot(rves["time"], rves["broken_tension"] + rves["broken_shear"], label="broken")
ax[1, 1].plot(rves["time"], rves["melted"], label="melted")
ax[1, 1].set_ylabel("ice bonds, all RVEs")
ax[1, 1].set_title("bonds")
for a in ax.flat:
    a.grid(alpha=0.3)
    a.legend(fontsize=8)
for a in ax[1]:
    a.set_xlabel("t (s; one second stands for a year)")
fig.suptitle("Frost quickstart: one freeze-thaw cycle, medium ice bonds, a 100-grain RVE at each point")
fig.tight_layout()
fig.savefig(figure, dpi=110)
print("wrote", figure)
