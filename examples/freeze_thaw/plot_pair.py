#!/usr/bin/python3
"""Two runs of the freeze-thaw scene side by side, over all the time they share: the heave of S0
and the pore pressure at M0 and M1 of both, and how far the second is from the first (the
reference). Prints the largest and mean deviations and writes FIGURE.

usage: plot_pair.py REFERENCE_OUTPUT OTHER_OUTPUT [FIGURE=freeze_thaw_pair.png]
For example `plot_pair.py output-weak output-dt4e-4_weak ../../doc/figures/freeze_thaw_dt.png`.
The other run is interpolated to the reference's probe times.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

if len(sys.argv) < 3:
    sys.exit(__doc__)
reference, other = sys.argv[1], sys.argv[2]
figure = sys.argv[3] if len(sys.argv) > 3 else "freeze_thaw_pair.png"


def load(directory):
    try:
        return np.genfromtxt(directory + "/probes.csv", delimiter=",", names=True, deletechars="")
    except OSError:
        sys.exit(f"plot_pair.py: no {directory}/probes.csv")


a, b = load(reference), load(other)
a = a[a["time"] <= b["time"][-1] + 1e-9]
t = a["time"]
quantities = (("S0:uy", 1e3, "S0 heave (mm)"), ("M0:p", 1e-3, "p at M0 (kPa)"),
              ("M1:p", 1e-3, "p at M1 (kPa)"))
fig, ax = plt.subplots(2, len(quantities), figsize=(6 * len(quantities), 7), sharex=True)
print(f"| quantity | largest deviation | largest magnitude in {reference} | mean deviation |")
print("|---|---|---|---|")
for j, (key, scale, label) in enumerate(quantities):
    other_values = np.interp(t, b["time"], b[key]) * scale
    values = a[key] * scale
    d = other_values - values
    ax[0, j].plot(t, values, "k-", lw=1.5, label=reference)
    ax[0, j].plot(t, other_values, "-", color="tab:orange", lw=1, label=other)
    ax[0, j].set(ylabel=label)
    ax[0, j].legend(fontsize=8)
    ax[1, j].plot(t, d, "-", color="tab:orange", lw=1)
    ax[1, j].set(xlabel="t (s)", ylabel="deviation, " + label)
    unit = label[label.index("(") + 1:-1]
    print(f"| {label[:label.index(' (')]} | {np.max(np.abs(d)):.3g} {unit} at t = "
          f"{t[np.argmax(np.abs(d))]:.2f} s | {np.max(np.abs(values)):.4g} {unit} "
          f"| {np.mean(np.abs(d)):.3g} {unit} |")
fig.tight_layout()
fig.savefig(figure, dpi=100)
print("wrote", figure)
