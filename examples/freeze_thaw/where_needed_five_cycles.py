#!/usr/bin/python3
"""'DEM RVE where needed' side by side with the all-DEM run over the five cycles of medium.prm
(issue 18, item 5): a markdown table.

usage: where_needed_five_cycles.py REF_DIR RUN_DIR [REF_LOG RUN_LOG]

Each directory holds a run's probes.csv, rves.csv and particle outputs (particles.pvd); each log,
if given, is the run's output under /usr/bin/time -v. Over every probe record the runs share:
the heave of S0 (largest deviation over the reference's largest heave), the pore pressure at M0
and M1 and eps_v at M0 (mean and largest deviation; for M0 also where the largest is, and the
share of records more than 20 kPa off). Per cycle k: the heave left at t = k, the peak over
k - 1 < t <= k, the largest heave deviation and M0's mean deviation over the cycle, M0's p at
t = k + 0.4 s ("nan" past the end), the front at y = 6 m (the outer edge of S_c >= 1/2, front.py) at
t = k - 0.5 (the end of each freezing half; "-" without that particle output) and the fraction of
the points with an RVE at t = k (their number for a run whose rves.csv does not count the points).
From the logs: RVE steps, grain steps, wall time and the largest resident memory.
"""
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "cyclic_thermal"))
import vtu  # noqa: E402
from front import row_fronts  # noqa: E402
from run_log import read_cost  # noqa: E402


def load(d, name, columns):
    path = os.path.join(d, name)
    if not os.path.isfile(path):
        sys.exit(f"where_needed_five_cycles.py: no {path}")
    data = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True, deletechars=""))
    missing = [c for c in columns if data.dtype.names is None or c not in data.dtype.names]
    if missing or data.size < 2:
        sys.exit(f"where_needed_five_cycles.py: {path} needs at least two records with the "
                 f"columns {', '.join(columns)}" + (f" (missing: {', '.join(missing)})"
                                                   if missing else ""))
    return data


def at(data, field, t):
    """The value of @p field at time @p t; NaN where no record lies within 1e-6 s of it."""
    i = np.argmin(np.abs(data["time"] - t))
    return data[field][i] if abs(data["time"][i] - t) < 1e-6 else np.nan


def front_at(d, t):
    if not os.path.isfile(os.path.join(d, "particles.pvd")):
        return np.nan
    t_out, x, f = vtu.read_particles(d, t)
    if abs(t_out - t) > 1e-9:
        return np.nan
    rows, front = row_fronts(x, f)
    return front[np.argmin(np.abs(rows - 6.0))]


def metres(v):
    return "-" if np.isnan(v) else f"{v:.2f}"


def main():
    if len(sys.argv) not in (3, 5):
        sys.exit(__doc__)
    ref_dir, run_dir = sys.argv[1], sys.argv[2]
    probes = ["time", "S0:uy", "M0:p", "M1:p", "M0:eps_v"]
    ref, run = load(ref_dir, "probes.csv", probes), load(run_dir, "probes.csv", probes)
    rves = load(run_dir, "rves.csv", ["time", "rves"])

    def promoted(t):
        # An all-DEM run's rves.csv has no 'points' column: its count, then.
        if "points" in rves.dtype.names:
            return f"{at(rves, 'rves', t) / at(rves, 'points', t):.3f}"
        return f"{at(rves, 'rves', t):.0f} RVEs"

    n = min(len(ref), len(run))
    if not np.allclose(ref["time"][:n], run["time"][:n]):
        sys.exit("where_needed_five_cycles.py: the runs' probe times differ")
    ref, run = ref[:n], run[:n]
    peak = np.max(np.abs(ref["S0:uy"]))
    print(f"Over {n} probe records to t = {ref['time'][-1]:g} s:")
    print(f"- S0 heave: largest deviation {1e3 * np.max(np.abs(run['S0:uy'] - ref['S0:uy'])):.2f}"
          f" mm, {100 * np.max(np.abs(run['S0:uy'] - ref['S0:uy'])) / peak:.2f}% of the "
          f"reference's largest heave ({1e3 * peak:.2f} mm)")
    for field, unit, scale in (("M0:p", "kPa", 1e-3), ("M1:p", "kPa", 1e-3),
                               ("M0:eps_v", "", 1.0)):
        dev = np.abs(run[field] - ref[field]) * scale
        def show(v):
            return f"{v:.1f} {unit}" if unit else f"{v:.2e}"
        print(f"- {field}: mean deviation {show(dev.mean())}, largest {show(dev.max())}")
    dp = np.abs(run["M0:p"] - ref["M0:p"])
    worst = np.argmax(dp)
    print(f"- M0:p: the largest deviation at t = {ref['time'][worst]:g} s (all-DEM "
          f"{ref['M0:p'][worst] / 1e3:.1f} kPa, where needed {run['M0:p'][worst] / 1e3:.1f} kPa); "
          f"{100 * np.mean(dp > 2e4):.1f}% of the records more than 20 kPa off")
    cycles = [k for k in range(1, 6) if k <= ref["time"][-1] + 1e-9]
    print()
    print("| cycle k | S0 at t = k: all-DEM / where needed (mm) | peak S0 | largest S0 deviation "
          "(mm, at t) | M0 p: mean deviation (kPa) / at t = k + 0.4 s | front at y = 6 m, "
          "t = k - 0.5 (m) | points with an RVE at t = k |")
    print("|---|---|---|---|---|---|---|")
    for k in cycles:
        window = (ref["time"] > k - 1 + 1e-9) & (ref["time"] <= k + 1e-9)
        du = np.abs(run["S0:uy"] - ref["S0:uy"])[window]
        print(f"| {k} | {1e3 * at(ref, 'S0:uy', k):.2f} / {1e3 * at(run, 'S0:uy', k):.2f} | "
              f"{1e3 * ref['S0:uy'][window].max():.2f} / {1e3 * run['S0:uy'][window].max():.2f} | "
              f"{1e3 * du.max():.2f} ({ref['time'][window][np.argmax(du)]:g} s) | "
              f"{dp[window].mean() / 1e3:.1f} / {at(ref, 'M0:p', k + 0.4) / 1e3:.0f} and "
              f"{at(run, 'M0:p', k + 0.4) / 1e3:.0f} | "
              f"{metres(front_at(ref_dir, k - 0.5))} / {metres(front_at(run_dir, k - 0.5))} | "
              f"{promoted(k)} |")
    if len(sys.argv) == 5:
        a = read_cost(sys.argv[3], "where_needed_five_cycles.py")
        b = read_cost(sys.argv[4], "where_needed_five_cycles.py")
        print()
        print("| | RVE steps | grain steps | wall time | largest resident memory |")
        print("|---|---|---|---|---|")
        for name, c in (("all-DEM", a), ("where needed", b)):
            grains = "-" if c.grain_steps is None else f"{c.grain_steps:.4g}"
            print(f"| {name} | {c.steps:.4g} ({c.steps / a.steps:.2f}) | {grains} | "
                  f"{c.seconds:.0f} s ({c.seconds / a.seconds:.2f}) | {c.memory:.2f} GB "
                  f"({c.memory / a.memory:.2f}) |")


if __name__ == "__main__":
    main()
