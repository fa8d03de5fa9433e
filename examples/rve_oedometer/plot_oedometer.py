#!/usr/bin/python3
"""Stress-strain curves of the RVE oedometer test with the fitted moduli and the paper's.

usage: plot_oedometer.py OUTPUT_DIRECTORY [more directories ...]  -> OUTPUT_DIRECTORY/oedometer.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load(directory):
    data = np.genfromtxt(directory + "/rve_test.csv", delimiter=",", names=True, dtype=None,
                         encoding="utf-8")
    return data[(data["stage"] == "loading") | (data["stage"] == "prepared")]


fig, ax = plt.subplots(figsize=(5.5, 4.2))
for directory in sys.argv[1:]:
    d = load(directory)
    e = -(d["eps_yy"] - d["eps_yy"][0])
    syy = -(d["syy"] - d["syy"][0]) / 1e3
    sxx = -(d["sxx"] - d["sxx"][0]) / 1e3
    M = np.polyfit(e, syy, 1)[0] / 1e3
    lam = np.polyfit(e, sxx, 1)[0] / 1e3
    ax.plot(e * 100, syy, "o-", label=f"$\\Delta\\sigma_{{yy}}$: M = {M:.2f} MPa")
    ax.plot(e * 100, sxx, "s-", label=f"$\\Delta\\sigma_{{xx}}$: $\\lambda$ = {lam:.2f} MPa")
e = np.linspace(0, 4e-4, 2)
ax.plot(e * 100, 23.53e3 * e, "k--", lw=1, label="paper: M = 23.53 MPa")
ax.plot(e * 100, 4.41e3 * e, "k:", lw=1, label="paper: $\\lambda$ = 4.41 MPa")
ax.set_xlabel("axial strain $-\\varepsilon_{yy}$ (%)")
ax.set_ylabel("stress increment, compression (kPa)")
ax.legend(fontsize=8)
ax.set_title("RVE oedometer test (400 grains, 100 kPa)")
fig.tight_layout()
fig.savefig(sys.argv[1] + "/oedometer.png", dpi=150)
print("wrote", sys.argv[1] + "/oedometer.png")
