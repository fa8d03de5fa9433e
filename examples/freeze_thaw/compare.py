#!/usr/bin/python3
"""The paper's Sec. 7 figures of merit, for the runs of this example, as a markdown table.

usage: compare.py [PREFIX=output-] [RESULTS_DIRECTORY=.]
Reads RESULTS_DIRECTORY/PREFIX{weak,medium,strong}/probes.csv (a missing case is left out) and
prints, per case:
- Stage I peak pore pressure at M0: the largest p in the first freezing quarter (t <= 0.25 s);
- the smallest pore pressure at M0 in the first cycle and over the run;
- eps_v at M0: the mean over the frozen plateau of the first cycle (0.1 s <= t <= 0.4 s), and the
  residual at the end of each thaw (t = 1, 2, ... s);
- the heave of S0 at the end of each cycle;
- the signs of p at M0 and M1 at t = 0.25 and 0.75 s.
"""
import os
import sys

import numpy as np

prefix = sys.argv[1] if len(sys.argv) > 1 else "output-"
results = sys.argv[2] if len(sys.argv) > 2 else "."


def at(d, field, t):
    return d[field][np.argmin(np.abs(d["time"] - t))]


def sign(v):
    return "+" if v > 0 else "-"


rows = []
for case in ("weak", "medium", "strong"):
    path = os.path.join(results, prefix + case, "probes.csv")
    if not os.path.exists(path):
        continue
    d = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    t = d["time"]
    end = t[-1]
    cycles = [c for c in range(1, 6) if c <= end + 1e-9]
    stage_1 = d["M0:p"][t <= 0.25].max()
    plateau = d["M0:eps_v"][(t >= 0.1) & (t <= 0.4)].mean()
    first = t <= 1 + 1e-9
    rows.append((case, end, stage_1, d["M0:p"][first].min(), d["M0:p"].min(), t[np.argmin(d["M0:p"])], plateau,
                 [at(d, "M0:eps_v", c) for c in cycles], [at(d, "S0:uy", c) for c in cycles],
                 "".join(sign(at(d, p + ":p", tt)) for p in ("M0", "M1") for tt in (0.25, 0.75))))

print("| case | run to (s) | Stage I peak p at M0 (kPa) | min p at M0, cycle 1 (kPa) | min p at M0 (kPa, at t) | eps_v at M0, "
      "frozen plateau | eps_v at M0 after each thaw | S0 heave after each cycle (mm) | sign of p: "
      "M0 at 0.25, 0.75 s; M1 at 0.25, 0.75 s |")
print("|---|---|---|---|---|---|---|---|---|")
for case, end, s1, pmin1, pmin, tmin, plateau, eps, heave, signs in rows:
    print(f"| {case} | {end:g} | {s1 / 1e3:.1f} | {pmin1 / 1e3:.1f} | {pmin / 1e3:.1f} ({tmin:.2f} s) | "
          f"{100 * plateau:.2f}% | {', '.join('%.2f%%' % (100 * e) for e in eps)} | "
          f"{', '.join('%.1f' % (1e3 * h) for h in heave)} | {signs[:2]}, {signs[2:]} |")
