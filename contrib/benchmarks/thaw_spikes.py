#!/usr/bin/python3
"""The pore-pressure spikes at the onset of the thaw in the quickstart (doc/extremes.md): the
largest |p| at the probes M0, M1, M2 between t = 0.45 s and 0.75 s (the source's temperature
turns positive at t = 0.5 s), for time steps and cell sizes halved, with the probes recorded
every 1e-3 s. Prints one row per run and the rows' largest |p| against the finest run.

  contrib/benchmarks/thaw_spikes.py FROST [--work DIR] [--runs h:dt,h:dt,...] [--extra KEY=VALUE,...]

h is the cell size (0.5 m: the quickstart's grid; 0.25 m: twice the cells per direction); dt
must be at most the p-wave limit of the cells (about 6e-4 s at 0.5 m). --extra sets further
entries of every run (SUBSECTION/ENTRY=VALUE, e.g. Material/Hydraulic conductivity=3.1536e-2).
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


def scene(h, dt, out, extra):
    text = open(quickstart).read()
    cells = "%d, %d" % (round(6 / h), round(9.5 / h))
    text += ("\nsubsection Simulation control\n  set Time step = %s\nend\n"
             "subsection Grid\n  set Cells = %s\nend\n"
             "subsection Output\n  set Directory = %s\n  set Probe interval = 0.001\n"
             "  set Output interval = 0\n  set Progress = false\n  set Timer summary = false\n"
             "end\n" % (dt, cells, out))
    for item in extra:
        key, value = item.split("=", 1)
        *path, name = key.split("/")
        text += "".join("subsection %s\n" % s for s in path) + "  set %s = %s\n" % (
            name, value) + "end\n" * len(path)
    return text


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frost")
    ap.add_argument("--work", default="/tmp/frost-thaw-spikes")
    ap.add_argument("--runs", default="0.5:5e-4,0.5:2.5e-4,0.5:1.25e-4,0.25:2.5e-4,0.25:1.25e-4")
    ap.add_argument("--extra", default="")
    args = ap.parse_args()
    frost = os.path.abspath(args.frost)
    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    extra = [e for e in args.extra.split(",") if e]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    print("%6s %9s %8s | %-26s | %-26s | %-26s" % ("h m", "dt s", "wall s", "M0: min p (t), max p",
                                                   "M1", "M2"))
    results = []
    for run in args.runs.split(","):
        h, dt = (float(x) for x in run.split(":"))
        out = "out-h%g-dt%g" % (h, dt)
        open(os.path.join(work, out + ".prm"), "w").write(scene(h, dt, out, extra))
        t0 = time.time()
        p = subprocess.run([frost, out + ".prm"], cwd=work, capture_output=True, text=True,
                           env=env)
        wall = time.time() - t0
        if p.returncode != 0:
            print("%6g %9g failed: %s" % (h, dt, p.stderr.strip()[:200]))
            continue
        d = np.genfromtxt(os.path.join(work, out, "probes.csv"), delimiter=",", names=True)
        t = d["time"]
        w = (t > 0.45) & (t < 0.75)
        cols = []
        for m in ("M0", "M1", "M2"):
            pm = d[m + "p"][w]
            k = np.argmin(pm)
            cols.append((pm[k], t[w][k], pm.max()))
        results.append((h, dt, cols))
        print("%6g %9g %8.1f | %s" % (h, dt, wall, " | ".join(
            "%9.1f kPa (%.3f) %7.1f" % (c[0] / 1e3, c[1], c[2] / 1e3) for c in cols)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
