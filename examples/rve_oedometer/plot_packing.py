#!/usr/bin/python3
"""Force chains and contact-normal rose diagram of an RVE snapshot (the paper's Fig. 12).

usage: plot_packing.py OUTPUT_DIRECTORY [SNAPSHOT=rve_before_loading]  -> DIR/SNAPSHOT.png
Line widths are proportional to the normal contact force; bonded contacts are drawn in blue.
The rose diagram shows the fraction of contact normals per 10-degree bin with the second-order
Fourier fit E(theta) = (1 + a cos 2(theta - theta_a)) / (2 pi).
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.patches import Circle, Polygon
import numpy as np

directory = sys.argv[1]
snapshot = sys.argv[2] if len(sys.argv) > 2 else "rve_before_loading"
prefix = f"{directory}/{snapshot}"
grains = np.genfromtxt(prefix + "_grains.csv", delimiter=",", names=True)
contacts = np.genfromtxt(prefix + "_contacts.csv", delimiter=",", names=True)
cell = np.genfromtxt(prefix + "_cell.csv", delimiter=",", names=True)
a = np.array([cell["ax"], cell["ay"]])
b = np.array([cell["bx"], cell["by"]])

fig = plt.figure(figsize=(10, 4.8))
ax = fig.add_subplot(1, 2, 1)
ax.add_patch(Polygon([[0, 0], a, a + b, b], closed=True, fill=False, lw=1, color="k"))
ax.add_collection(PatchCollection([Circle((x, y), r) for x, y, r in
                                   zip(grains["x"], grains["y"], grains["r0"])],
                                  facecolor="0.88", edgecolor="0.6", lw=0.3))
fn = np.maximum(contacts["fn"], 0)
segments = [[(c["xi"], c["yi"]), (c["xj"], c["yj"])] for c in contacts]
colors = ["tab:blue" if c["bonded"] else "tab:red" for c in contacts]
ax.add_collection(LineCollection(segments, linewidths=0.3 + 4 * fn / fn.max(), colors=colors))
ax.set_aspect("equal")
ax.autoscale()
ax.set_title(f"force chains ({len(contacts)} contacts)")
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")

d = np.stack([contacts["xj"] - contacts["xi"], contacts["yj"] - contacts["yi"]], axis=1)
n = d / np.linalg.norm(d, axis=1)[:, None]
theta = np.mod(np.arctan2(n[:, 1], n[:, 0]), np.pi)
F = (n[:, :, None] * n[:, None, :]).mean(axis=0)
anis = np.hypot(2 * (F[0, 0] - F[1, 1]), 4 * F[0, 1])
theta_a = 0.5 * np.arctan2(4 * F[0, 1], 2 * (F[0, 0] - F[1, 1]))
bins = np.linspace(0, np.pi, 19)
hist, _ = np.histogram(theta, bins)
hist = hist / len(theta)
rose = fig.add_subplot(1, 2, 2, projection="polar")
centres = 0.5 * (bins[1:] + bins[:-1])
width = bins[1] - bins[0]
for offset in (0, np.pi):  # normals are directions: show both halves
    rose.bar(centres + offset, hist, width=width, color="tab:gray", edgecolor="k", lw=0.4)
t = np.linspace(0, 2 * np.pi, 361)
rose.plot(t, (1 + anis * np.cos(2 * (t - theta_a))) / (2 * np.pi) * 2 * width, "r-",
          label=f"Fourier fit: a = {anis:.3f}, $\\theta_a$ = {np.degrees(theta_a):.0f}$^\\circ$")
rose.legend(loc="lower center", bbox_to_anchor=(0.5, -0.2), fontsize=8)
rose.set_title("contact normals")
fig.tight_layout()
fig.savefig(prefix + ".png", dpi=150)
print("wrote", prefix + ".png")
