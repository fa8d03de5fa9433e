#!/usr/bin/python3
"""The freezing front of the speed-against-accuracy study (study.sh): for the reference run
output-CASE and every variant in output-study-CASE/, the freezing front (the outer edge of
S_c >= 1/2) row by row at t = 0.25 s and 0.5 s. Prints its distance from the source at the depth
of the M probes (y = 6 m) and in the top row, a markdown table, and writes
freeze_thaw_study_front_CASE.png.

usage: plot_front.py [CASE=medium] [FIGURE_DIRECTORY=.]
S_c = 1 - S_l of the particle snapshots. A row without a frozen point is reported as 0, a run
without a snapshot at that time as -.
"""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "cyclic_thermal"))
import vtu  # noqa: E402
from front import row_fronts  # noqa: E402

case = sys.argv[1] if len(sys.argv) > 1 else "medium"
figures = sys.argv[2] if len(sys.argv) > 2 else "."
times = (0.25, 0.5)
os.chdir(here)
runs = [("reference", "output-" + case)]
runs += [(os.path.basename(d), d) for d in sorted(glob.glob(f"output-study-{case}/*"))
         if os.path.isfile(os.path.join(d, "particles.pvd"))]
if not os.path.isfile(os.path.join(runs[0][1], "particles.pvd")):
    sys.exit(f"plot_front.py: no {runs[0][1]}/particles.pvd (run {case}.prm first)")


fig, ax = plt.subplots(1, len(times), figsize=(6 * len(times), 5))
print("| run | " + " | ".join(f"front at y = 6 m, t = {t:g} s (m) | top row (m)"
                               for t in times) + " |")
print("|---|" + "---|---|" * len(times))
for k, (name, directory) in enumerate(runs):
    cells = []
    for a, t in zip(ax, times):
        t_out, x, f = vtu.read_particles(directory, t)
        if abs(t_out - t) > 1e-9:  # a run that stopped or ended earlier
            cells += [np.nan, np.nan]
            continue
        # The front row by row: x of the front against the row's initial height.
        rows, front = row_fronts(x, f)
        cells += [front[np.argmin(np.abs(rows - 6.0))], front[-1]]  # y = 6 m, and the top row
        style = dict(color="k", lw=2.5) if k == 0 else dict(color=plt.cm.tab10(k - 1), lw=1.2)
        a.plot(front, rows, label=name if name != "reference" else f"reference ({case})",
               **style)
        a.plot([0, 0], [3, 9], "k-", lw=4)
        a.set(xlim=(0, 4), ylim=(0, 9), xlabel="front: distance from the source (m)",
              ylabel="initial height of the row (m)",
              title=f"freezing front (S_c = 1/2), t = {t:g} s")
    print(f"| {name} | " + " | ".join("-" if np.isnan(v) else f"{v:.2f}" for v in cells) + " |")
for a in ax:
    a.legend(fontsize=8, loc="lower right")
fig.tight_layout()
path = os.path.join(figures, f"freeze_thaw_study_front_{case}.png")
fig.savefig(path, dpi=100)
print("wrote", path)
