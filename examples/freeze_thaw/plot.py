#!/usr/bin/python3
"""Figures of the freeze-thaw example (paper Sec. 7), from the runs of weak.prm, medium.prm and
strong.prm (or of their reduced versions):
  freeze_thaw_fig13.png  temperature contours of the first cycle and histories at M0-M3 (medium)
  freeze_thaw_fig14.png  vertical displacement of S0, all cases
  freeze_thaw_fig15.png  vertical displacement contours at t = 0.5, 1.5, 2.5, 3.5 s (medium)
  freeze_thaw_fig16.png  trajectory of M1, all cases
  freeze_thaw_fig17.png  pore-pressure contours at t = 0.25, 0.5, 0.75, 1 s, one row per case
  freeze_thaw_fig19.png  pore pressure at M0 and M1, all cases
  freeze_thaw_fig20.png  eps_v, sigma_v, eps_d, sigma_d at M0 and M1, all cases
  freeze_thaw_bonds.png  intact, broken and melted bonds of all RVEs, all cases

usage: plot.py [PREFIX=output-] [FIGURE_DIRECTORY=.] [RESULTS_DIRECTORY=.]
Reads RESULTS_DIRECTORY/PREFIX{weak,medium,strong}; a missing case is left out. With another
prefix than output- the names carry it: output-reduced_ writes freeze_thaw_reduced_fig13.png, ... Strains and
stresses: expansion and tension positive, eps_v = tr(eps), sigma_v = tr(sigma) / 2 and the
deviatoric invariants as frost writes them (doc/mpm.md).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "cyclic_thermal"))
import vtu  # noqa: E402  (Frost's VTU reader, numpy only)

prefix = sys.argv[1] if len(sys.argv) > 1 else "output-"
figures = sys.argv[2] if len(sys.argv) > 2 else "."
results = sys.argv[3] if len(sys.argv) > 3 else "."
cases = [c for c in ("weak", "medium", "strong")
         if os.path.exists(os.path.join(results, prefix + c, "probes.csv"))]
if not cases:
    sys.exit(f"plot.py: no {prefix}{{weak,medium,strong}}/probes.csv in {results}")
color = {"weak": "tab:orange", "medium": "tab:blue", "strong": "tab:green"}
probes = {c: np.genfromtxt(os.path.join(results, prefix + c, "probes.csv"), delimiter=",",
                           names=True, deletechars="") for c in cases}
main = "medium" if "medium" in cases else cases[0]
variant = prefix[len("output-"):].strip("_") if prefix.startswith("output-") else prefix.strip("-_")
tag = " (%s)" % variant if variant else ""


def save(fig, name):
    """Writes NAME, or freeze_thaw_VARIANT_... for another prefix (output-reduced_: reduced)."""
    fig.tight_layout()
    if variant:
        name = name.replace("freeze_thaw_", "freeze_thaw_%s_" % variant)
    path = os.path.join(figures, name)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print("wrote", path)


def contours(case, field, times, label, scale, ax_row, fig, symmetric=True):
    for a, t in zip(ax_row, times):
        t_out, x, f = vtu.read_particles(os.path.join(results, prefix + case), t)
        v = (f[field][:, 1] if f[field].ndim > 1 else f[field]) * scale
        lim = max(np.max(np.abs(v)), 1e-12)
        levels = np.linspace(-lim, lim, 21) if symmetric else 21
        c = a.tricontourf(x[:, 0], x[:, 1], v, levels=levels,
                          cmap="RdBu_r" if symmetric else "coolwarm")
        fig.colorbar(c, ax=a, label=label)
        a.plot([0, 0], [3, 9], "k-", lw=3)
        a.set(aspect="equal", title=f"{case}, t = {t_out:g} s", xlabel="x (m)", ylabel="y (m)")


# Fig. 13: temperature in the first cycle and at M0-M3.
fig, ax = plt.subplots(1, 5, figsize=(22, 4))
contours(main, "T", (0.25, 0.5, 0.75, 1.0), "T (C)", 1, ax[:4], fig)
d = probes[main]
for p in ("M0", "M1", "M2", "M3"):
    ax[4].plot(d["time"], d[p + ":T"], label=p)
ax[4].set(title=f"{main}: temperature", xlabel="t (s)", ylabel="T (C)")
ax[4].legend(fontsize=8)
save(fig, "freeze_thaw_fig13.png")

# Fig. 14: heave of S0.
fig, ax = plt.subplots(figsize=(7, 4))
for c in cases:
    ax.plot(probes[c]["time"], 1e3 * probes[c]["S0:uy"], color=color[c], label=c)
ax.set(title="vertical displacement of S0" + tag, xlabel="t (s)", ylabel="u_y (mm, heave +)")
ax.legend()
save(fig, "freeze_thaw_fig14.png")

# Fig. 15: vertical displacement contours.
fig, ax = plt.subplots(1, 4, figsize=(18, 4))
contours(main, "u", (0.5, 1.5, 2.5, 3.5), "u_y (mm)", 1e3, ax, fig)
save(fig, "freeze_thaw_fig15.png")

# Fig. 16: trajectory of M1.
fig, ax = plt.subplots(figsize=(5.5, 5))
for c in cases:
    ax.plot(1e3 * probes[c]["M1:ux"], 1e3 * probes[c]["M1:uy"], color=color[c], label=c, lw=1)
ax.set(title="trajectory of M1" + tag, xlabel="u_x (mm)", ylabel="u_y (mm)", aspect="equal")
ax.legend()
save(fig, "freeze_thaw_fig16.png")

# Figs. 17-18: pore-pressure contours.
fig, ax = plt.subplots(len(cases), 4, figsize=(18, 4 * len(cases)), squeeze=False)
for row, c in zip(ax, cases):
    contours(c, "p", (0.25, 0.5, 0.75, 1.0), "p (kPa)", 1e-3, row, fig)
save(fig, "freeze_thaw_fig17.png")

# Fig. 19: pore pressure at M0 and M1.
fig, ax = plt.subplots(1, 2, figsize=(13, 4))
for a, p in zip(ax, ("M0", "M1")):
    for c in cases:
        a.plot(probes[c]["time"], probes[c][p + ":p"] / 1e3, color=color[c], label=c, lw=1)
    a.set(title=f"{p}: pore pressure" + tag, xlabel="t (s)", ylabel="p (kPa)")
    a.legend(fontsize=8)
save(fig, "freeze_thaw_fig19.png")

# Fig. 20: strain and stress invariants at M0 and M1.
fig, ax = plt.subplots(2, 4, figsize=(20, 7))
for i, p in enumerate(("M0", "M1")):
    for j, (field, label, scale) in enumerate((("eps_v", "eps_v (%)", 100),
                                               ("sigma_v", "sigma_v (kPa)", 1e-3),
                                               ("eps_d", "eps_d (%)", 100),
                                               ("sigma_d", "sigma_d (kPa)", 1e-3))):
        for c in cases:
            ax[i, j].plot(probes[c]["time"], scale * probes[c][p + ":" + field], color=color[c],
                          label=c, lw=1)
        ax[i, j].set(title=f"{p}: {field}", xlabel="t (s)", ylabel=label)
        ax[i, j].legend(fontsize=8)
save(fig, "freeze_thaw_fig20.png")

# Bonds.
fig, ax = plt.subplots(1, 3, figsize=(16, 4))
for c in cases:
    r = np.genfromtxt(os.path.join(results, prefix + c, "rves.csv"), delimiter=",", names=True)
    ax[0].plot(r["time"], r["intact_bonds"], color=color[c], label=c)
    ax[1].plot(r["time"], r["broken_tension"] + r["broken_shear"], color=color[c], label=c)
    ax[2].plot(r["time"], r["melted"], color=color[c], label=c)
for a, title in zip(ax, ("intact bonds", "broken bonds (tension + shear)", "melted bonds")):
    a.set(title=title + ", all RVEs" + tag, xlabel="t (s)")
    a.legend(fontsize=8)
save(fig, "freeze_thaw_bonds.png")
