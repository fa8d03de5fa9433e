"""The grid following the front: the cells of FOLDER/solution-*.vtu drawn with their mesh lines
and coloured by the mean of their nodal temperatures, at t = 0, 0.25, 0.5 and 0.75 s (the outputs
at those times, found in solution.pvd), with the points where S_l < 1/2 (frozen) marked and the
line source (x = 0, 3 m <= y <= 9 m) in green. Writes FIGURE (default FOLDER/adaptive_front.png).

usage: plot.py [FOLDER=output-adaptive] [FIGURE]
(for example ../freeze_thaw/output-study-adaptive/local_thawed ../../doc/figures/adaptive_medium.png)
"""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cyclic_thermal"))
import vtu  # noqa: E402

folder = sys.argv[1] if len(sys.argv) > 1 else "output-adaptive"
out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(folder, "adaptive_front.png")
# The output number of each time, from the collection file.
numbers = {}
for time, number in re.findall(r'timestep="([^"]+)"[^>]*file="solution-(\d+)\.pvtu"',
                               open(os.path.join(folder, "solution.pvd")).read()):
    numbers[round(float(time), 9)] = int(number)
times = [0, 0.25, 0.5, 0.75]
frames = [numbers[t] for t in times]
first, _ = vtu.read_piece(os.path.join(folder, "solution-%05d.0000.vtu" % frames[0]))
width, height = first[:, 0].max(), first[:, 1].max()
fig, axes = plt.subplots(1, len(frames), figsize=(3.2 * len(frames) * width / 6, 4.6 * height / 9.5),
                         sharey=True)
for ax, k, t in zip(axes, frames, times):
    xyz, fields = vtu.read_piece(os.path.join(folder, "solution-%05d.0000.vtu" % k))
    # deal.II writes each cell's four vertices in turn (lexicographic order).
    corners = xyz[:, :2].reshape(-1, 4, 2)
    T = np.asarray(fields["T"]).reshape(-1, 4).mean(axis=1)
    quads = corners[:, [0, 1, 3, 2], :]
    collection = PolyCollection(quads, array=T, cmap="coolwarm", edgecolors="k", linewidths=0.3)
    collection.set_clim(-5, 5)
    ax.add_collection(collection)
    p, pf = vtu.read_piece(os.path.join(folder, "particles-%05d.0000.vtu" % k))
    frozen = np.asarray(pf["Sl"]) < 0.5
    ax.plot(p[frozen, 0], p[frozen, 1], ".", color="navy", markersize=1.2)
    ax.plot([0, 0], [3, 9], color="lime", linewidth=2)
    ax.set_xlim(0, width)
    ax.set_ylim(0, height)
    ax.set_aspect("equal")
    ax.set_title("t = %.2f s: %d cells" % (t, len(T)))
    ax.set_xlabel("x (m)")
axes[0].set_ylabel("y (m)")
fig.colorbar(collection, ax=axes, shrink=0.8, label="mean nodal T of the cell (C)")
fig.savefig(out, dpi=110, bbox_inches="tight")
print("wrote", out)
