#!/usr/bin/python3
"""Biaxial compression of the frozen RVE: deviatoric stress and broken bonds against axial strain.

usage: plot_biaxial.py OUTPUT_DIRECTORY   (the directory run_all.sh writes) -> DIR/biaxial.png
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

root = sys.argv[1]


def load(case):
    d = np.genfromtxt(f"{root}/{case}/rve_test.csv", delimiter=",", names=True, dtype=None,
                      encoding="utf-8")
    d = d[d["stage"] == "loading"]
    e = -(d["eps_yy"] - d["eps_yy"][0])
    broken = d["broken_tension"] + d["broken_shear"]
    return e, d["sigma_d"], broken - broken[0]


colors = {"weak": "tab:green", "medium": "tab:orange", "strong": "tab:red"}
styles = {"0.25": ":", "0.5": "-"}
fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
e, sd, br = load("unfrozen")
axes[0].plot(e * 100, sd / 1e3, "k-", label="unfrozen, S_c = 0")
axes[1].plot(e * 100, br, "k-", label="unfrozen, S_c = 0")
for bond in ("weak", "medium", "strong"):
    for S in ("0.25", "0.5"):
        case = f"{bond}_S{S}"
        if not os.path.exists(f"{root}/{case}/rve_test.csv"):
            continue
        e, sd, br = load(case)
        axes[0].plot(e * 100, sd / 1e3, styles[S], color=colors[bond], label=f"{bond}, S_c = {S}")
        axes[1].plot(e * 100, br, styles[S], color=colors[bond], label=f"{bond}, S_c = {S}")
    case = f"{bond}_S1_constant_volume"
    if os.path.exists(f"{root}/{case}/rve_test.csv"):
        e, sd, br = load(case)
        axes[2].plot(e * 100, sd / 1e6, "-", color=colors[bond], label=f"{bond}, S_c = 1")
axes[0].set_ylabel("deviatoric stress $\\sigma_d$ (kPa)")
axes[0].set_title("frozen at 100 kPa, lateral stress 100 kPa")
axes[1].set_ylabel("bonds broken during loading")
axes[1].set_title("bond breakage")
axes[2].set_ylabel("deviatoric stress $\\sigma_d$ (MPa)")
axes[2].set_title("frozen at constant volume to S_c = 1")
for ax in axes:
    ax.set_xlabel("axial strain (%)")
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(f"{root}/biaxial.png", dpi=150)
print("wrote", f"{root}/biaxial.png")
