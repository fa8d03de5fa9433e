#!/usr/bin/python3
"""The pore-pressure spikes at the onset of the thaw in the quickstart (doc/extremes.md): the
lowest and highest p at the probes M0, M1, M2 between t = 0.45 s and 0.75 s (the source's
temperature turns positive at t = 0.5 s), and the lowest p at M0 while M0 thaws (0.49 s < t until
its S_l first exceeds 0.99, the onset of doc/extremes.md; the waves after it do not count), for
time steps and cell sizes halved, with the probes recorded every 1e-3 s. Prints one row per run.

  contrib/benchmarks/thaw_spikes.py FROST [--work DIR] [--runs h:dt,h:dt,...] [--extra KEY=VALUE,...]
                                    [--probe-interval S] [--end S] [--period P]

h is the cell size (0.5 m: the quickstart's grid; 0.25 m: twice the cells per direction); dt
must be at most the p-wave limit of the cells (about 6e-4 s at 0.5 m). --extra sets further
entries of every run (SUBSECTION/ENTRY=VALUE, e.g. Material/Hydraulic conductivity=3.1536e-2).
--probe-interval (default 1e-3 s) and --end (default 1, the quickstart's end, in periods of the
source) set the probes' sampling and the end of every run; each run's probes.csv is kept in the
work directory. --period P (default 1 s, the quickstart's) stretches the scene in time: the source
follows -5 sin(2 pi t / P), the heat and hydraulic conductivities are divided by P, the start is
-0.05 P and the window P times the one above. Heat, Darcy flow, the freezing curve and the
quasi-static mechanics are then the same in t / P, only the inertia of the mixture weighs 1 / P^2
as much: the scene at P = 1 is the paper's time-scaled one (a model second for a year), and
larger P approach the real soil's quasi-static response (doc/extremes.md).
"""

import argparse
import os
import shutil
import subprocess
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
quickstart = os.path.join(root, "examples", "quickstart", "quickstart.prm")


def scene(h, dt, out, extra, probe_interval, end, period):
    text = open(quickstart).read()
    if period != 1:
        material = {}
        for line in text.splitlines():
            words = line.split("=")
            if len(words) == 2 and "conductivity" in words[0]:
                material[words[0].strip()[4:]] = float(words[1]) / period
        text += "\nsubsection Material\n" + "".join(
            "  set %s = %.17g\n" % kv for kv in material.items()) + "end\n"
        text += ("subsection Simulation control\n  set Start time = %.17g\nend\n"
                 "subsection Heat transfer\n  set Fixed temperature = segment(0, 3, 0, 9): "
                 "-5 * sin(2 * pi * t / %.17g) * (t > 0)\nend\n" % (-0.05 * period, period))
    cells = "%d, %d" % (round(6 / h), round(9.5 / h))
    text += ("\nsubsection Simulation control\n  set Time step = %s\n  set End time = %s\nend\n"
             "subsection Grid\n  set Cells = %s\nend\n"
             "subsection Output\n  set Directory = %s\n  set Probe interval = %s\n"
             "  set Output interval = 0\n  set Progress = false\n  set Timer summary = false\n"
             "end\n" % (dt, end * period, cells, out, probe_interval))
    for item in extra:
        key, value = item.split("=", 1)
        *path, name = key.split("/")
        text += "".join("subsection %s\n" % s for s in path) + "  set %s = %s\n" % (
            name, value) + "end\n" * len(path)
    return text


def onset_at_m0(d, period=1):
    """The onset of doc/extremes.md in probes.csv data @p d: M0's lowest p and its time, from
    t = 0.49 P until M0's S_l first exceeds 0.99; None if M0 does not thaw after 0.49 P."""
    t = d["time"]
    thawed = t[(t > 0.49 * period) & (d["M0Sl"] > 0.99)]
    window = (t > 0.49 * period) & (t <= thawed[0]) if len(thawed) else np.zeros(len(t), bool)
    if not window.any():
        return None
    k = np.argmin(d["M0p"][window])
    return d["M0p"][window][k], t[window][k]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frost")
    ap.add_argument("--work", default="/tmp/frost-thaw-spikes")
    ap.add_argument("--runs", default="0.5:5e-4,0.5:2.5e-4,0.5:1.25e-4,0.25:2.5e-4,0.25:1.25e-4")
    ap.add_argument("--extra", default="")
    ap.add_argument("--probe-interval", default="0.001")
    ap.add_argument("--end", type=float, default=1)
    ap.add_argument("--period", type=float, default=1)
    args = ap.parse_args()
    frost = os.path.abspath(args.frost)
    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    extra = [e for e in args.extra.split(",") if e]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    print("%6s %9s %8s | %-26s | %-26s | %-26s | %s" % ("h m", "dt s", "wall s",
                                                        "M0: min p (t), max p", "M1", "M2",
                                                        "M0 while it thaws: min p (t)"))
    results = []
    for run in args.runs.split(","):
        h, dt = (float(x) for x in run.split(":"))
        out = "out-h%g-dt%g" % (h, dt)
        open(os.path.join(work, out + ".prm"), "w").write(scene(h, dt, out, extra, args.probe_interval, args.end,
                                                       args.period))
        t0 = time.time()
        p = subprocess.run([frost, out + ".prm"], cwd=work, capture_output=True, text=True,
                           env=env)
        wall = time.time() - t0
        if p.returncode != 0:
            print("%6g %9g failed: %s" % (h, dt, p.stderr.strip()[:200]))
            continue
        d = np.genfromtxt(os.path.join(work, out, "probes.csv"), delimiter=",", names=True)
        t = d["time"]
        w = (t > 0.45 * args.period) & (t < 0.75 * args.period)
        cols = []
        for m in ("M0", "M1", "M2"):
            pm = d[m + "p"][w]
            k = np.argmin(pm)
            cols.append((pm[k], t[w][k], pm.max()))
        low = onset_at_m0(d, args.period)
        onset = "%9.1f kPa (%.4g)" % (low[0] / 1e3, low[1]) if low else "-"
        results.append((h, dt, cols))
        print("%6g %9g %8.1f | %s | %s" % (h, dt, wall, " | ".join(
            "%9.1f kPa (%.4g) %7.1f" % (c[0] / 1e3, c[1], c[2] / 1e3) for c in cols), onset),
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
