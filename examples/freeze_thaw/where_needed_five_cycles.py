#!/usr/bin/python3
"""'DEM RVE where needed' side by side with the all-DEM run over the five cycles of medium.prm
(issue 18, item 5): a markdown table.

usage: where_needed_five_cycles.py REF_DIR RUN_DIR [REF_LOG RUN_LOG]

Each directory holds a run's probes.csv, rves.csv and particle outputs (particles.pvd); each log,
if given, is the run's output under /usr/bin/time -v. Over every probe record the runs share:
the heave of S0 (largest deviation over the reference's largest heave), the pore pressure at M0
and M1 and eps_v at M0 (mean and largest deviation). Per cycle k: the heave left at t = k, the
peak over k - 1 < t <= k, the front at y = 6 m (the outer edge of S_c >= 1/2, front.py) at
t = k - 0.5 (the end of each freezing half; "-" without that particle output) and the fraction of
the points with an RVE at t = k.
From the logs: RVE steps, grain steps, wall time and the largest resident memory.
"""
import os
import re
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "cyclic_thermal"))
import vtu  # noqa: E402
from front import row_fronts  # noqa: E402


def load(d, name):
    path = os.path.join(d, name)
    if not os.path.isfile(path):
        sys.exit(f"where_needed_five_cycles.py: no {path}")
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="")


def at(data, field, t):
    return data[field][np.argmin(np.abs(data["time"] - t))]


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


def costs(log):
    text = open(log).read()
    steps = re.search(r"RVEs: \d+ \(\d+ failed\), (\d+) DEM steps", text)
    cost = re.search(r"DEM ([\d.]+), exchange [\d.]+; ([\d.e+]+) RVE steps per second, "
                     r"([\d.e+]+) grain steps per second", text)
    memory = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([\d:.]+)", text)
    if not (steps and cost and memory and wall):
        sys.exit(f"where_needed_five_cycles.py: {log} is not the log of a finished run under "
                 "/usr/bin/time -v")
    seconds = 0.0
    for part in wall.group(1).split(":"):
        seconds = 60 * seconds + float(part)
    grain_steps = float(cost.group(1)) * float(cost.group(3))
    return int(steps.group(1)), grain_steps, seconds, int(memory.group(1)) / 1e6


def main():
    if len(sys.argv) not in (3, 5):
        sys.exit(__doc__)
    ref_dir, run_dir = sys.argv[1], sys.argv[2]
    ref, run = load(ref_dir, "probes.csv"), load(run_dir, "probes.csv")
    rves = load(run_dir, "rves.csv")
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
    cycles = [k for k in range(1, 6) if k <= ref["time"][-1] + 1e-9]
    print()
    print("| cycle k | S0 at t = k: all-DEM / where needed (mm) | peak S0 | front at y = 6 m, "
          "t = k - 0.5 (m) | points with an RVE at t = k |")
    print("|---|---|---|---|---|")
    for k in cycles:
        window = (ref["time"] > k - 1 + 1e-9) & (ref["time"] <= k + 1e-9)
        print(f"| {k} | {1e3 * at(ref, 'S0:uy', k):.2f} / {1e3 * at(run, 'S0:uy', k):.2f} | "
              f"{1e3 * ref['S0:uy'][window].max():.2f} / {1e3 * run['S0:uy'][window].max():.2f} | "
              f"{metres(front_at(ref_dir, k - 0.5))} / {metres(front_at(run_dir, k - 0.5))} | "
              f"{at(rves, 'rves', k) / at(rves, 'points', k):.3f} |")
    if len(sys.argv) == 5:
        a, b = costs(sys.argv[3]), costs(sys.argv[4])
        print()
        print("| | RVE steps | grain steps | wall time | largest resident memory |")
        print("|---|---|---|---|---|")
        for name, c in (("all-DEM", a), ("where needed", b)):
            print(f"| {name} | {c[0]:.4g} ({c[0] / a[0]:.2f}) | {c[1]:.4g} | {c[2]:.0f} s "
                  f"({c[2] / a[2]:.2f}) | {c[3]:.2f} GB ({c[3] / a[3]:.2f}) |")


if __name__ == "__main__":
    main()
