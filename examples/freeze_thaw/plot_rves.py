#!/usr/bin/python3
"""The paper's Figs. 21-22: the RVEs of S0, S1, M0 and M1 after cycles 1, 3 and 5, as force chains
(line width proportional to the normal force; bonded contacts blue, others red) and as rose
diagrams of the contact normals with the second-order Fourier fit
E(theta) = (1 + a cos 2(theta - theta_a)) / (2 pi).

usage: plot_rves.py [OUTPUT_DIRECTORY=output-medium] [FIGURE_DIRECTORY=.]
Reads OUTPUT_DIRECTORY/rve_PROBE_t=TIME_{grains,contacts,cell}.csv (written by 'Output/Snapshot
times = 1, 3, 5'); writes freeze_thaw_fig21.png and freeze_thaw_fig22.png.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.patches import Circle, Polygon
import numpy as np

directory = sys.argv[1] if len(sys.argv) > 1 else "output-medium"
figures = sys.argv[2] if len(sys.argv) > 2 else "."
probes, times = ("S0", "S1", "M0", "M1"), (1, 3, 5)


def read(probe, t):
    prefix = os.path.join(directory, f"rve_{probe}_t={t:g}_")
    if not os.path.exists(prefix + "grains.csv"):
        return None
    return [np.genfromtxt(prefix + n + ".csv", delimiter=",", names=True)
            for n in ("grains", "contacts", "cell")]


def fabric(contacts):
    """Contact-normal directions in [0, pi), the anisotropy a and its direction theta_a."""
    d = np.stack([contacts["xj"] - contacts["xi"], contacts["yj"] - contacts["yi"]], axis=1)
    n = d / np.linalg.norm(d, axis=1)[:, None]
    F = (n[:, :, None] * n[:, None, :]).mean(axis=0)
    a = np.hypot(2 * (F[0, 0] - F[1, 1]), 4 * F[0, 1])
    theta_a = 0.5 * np.arctan2(4 * F[0, 1], 2 * (F[0, 0] - F[1, 1]))
    return np.mod(np.arctan2(n[:, 1], n[:, 0]), np.pi), a, theta_a


chains = plt.figure(figsize=(12, 15))
roses = plt.figure(figsize=(12, 15))
for i, probe in enumerate(probes):
    for j, t in enumerate(times):
        data = read(probe, t)
        k = 1 + i * len(times) + j
        if data is None:
            continue
        grains, contacts, cell = data
        a = np.array([cell["ax"], cell["ay"]]).ravel()
        b = np.array([cell["bx"], cell["by"]]).ravel()
        ax = chains.add_subplot(len(probes), len(times), k)
        ax.add_patch(Polygon([[0, 0], a, a + b, b], closed=True, fill=False, lw=1, color="k"))
        ax.add_collection(PatchCollection([Circle((x, y), r) for x, y, r in
                                           zip(grains["x"], grains["y"], grains["r"])],
                                          facecolor="0.88", edgecolor="0.6", lw=0.2))
        fn = np.maximum(contacts["fn"], 0)
        ax.add_collection(LineCollection(
            [[(c["xi"], c["yi"]), (c["xj"], c["yj"])] for c in contacts],
            linewidths=0.3 + 3 * fn / max(fn.max(), 1e-30),
            colors=["tab:blue" if c["bonded"] else "tab:red" for c in contacts]))
        ax.set_aspect("equal")
        ax.autoscale()
        ax.set_title(f"{probe}, t = {t} s: {int(contacts['bonded'].sum())} of {len(contacts)} "
                     "contacts bonded", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])

        theta, anis, theta_a = fabric(contacts)
        bins = np.linspace(0, np.pi, 19)
        hist = np.histogram(theta, bins)[0] / len(theta)
        centres, width = 0.5 * (bins[1:] + bins[:-1]), bins[1] - bins[0]
        rose = roses.add_subplot(len(probes), len(times), k, projection="polar")
        for offset in (0, np.pi):  # normals are directions: both halves
            rose.bar(centres + offset, hist, width=width, color="tab:gray", edgecolor="k", lw=0.3)
        s = np.linspace(0, 2 * np.pi, 361)
        rose.plot(s, (1 + anis * np.cos(2 * (s - theta_a))) / (2 * np.pi) * 2 * width, "r-")
        rose.set_title(f"{probe}, t = {t} s: a = {anis:.3f}, "
                       f"theta_a = {np.degrees(theta_a):.0f} deg", fontsize=9)
        rose.set_yticklabels([])
chains.suptitle("RVE force chains after cycles 1, 3, 5 (blue: bonded)")
roses.suptitle("contact normals and Fourier fit after cycles 1, 3, 5")
for fig, name in ((chains, "freeze_thaw_fig21.png"), (roses, "freeze_thaw_fig22.png")):
    fig.tight_layout()
    fig.savefig(os.path.join(figures, name), dpi=90)
    print("wrote", os.path.join(figures, name))
