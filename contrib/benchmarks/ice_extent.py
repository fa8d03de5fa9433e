#!/usr/bin/python3
"""How much of a scene holds ice over time: a bound on what an ice-saturation criterion of 'DEM
RVE where needed' can save, with or without demotion.

usage: ice_extent.py DIR [--thresholds 1e-3,1e-2]

DIR holds the particle snapshots particles_t=T.csv of a run (Output/Snapshot times), with the
columns x, y and Sl. For each snapshot time and threshold s it prints the fraction of the points
with S_c = 1 - S_l above s now, and the fraction above s at this or any earlier snapshot (the zone
a one-way promotion would have reached, without the neighbourhood; sampled at the snapshots only,
so a lower bound on it). Last, for each threshold, the time average of the first fraction over the
snapshots (trapezoids, from a zero fraction at t = 0): the DEM work, against the all-DEM run's, of
a model that had an RVE exactly where S_c > s and nowhere else, with no cost for promotion. The
points are matched between snapshots by their position in the file (the snapshots are sorted by
point id).
"""
import argparse
import glob
import os
import re
import sys

import numpy as np


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("directory")
    p.add_argument("--thresholds", default="1e-3,1e-2")
    a = p.parse_args()
    thresholds = [float(x) for x in a.thresholds.split(",")]
    files = {}
    for f in glob.glob(os.path.join(a.directory, "particles_t=*.csv")):
        m = re.search(r"particles_t=([0-9.eE+-]+)\.csv$", f)
        if m:
            files[float(m.group(1))] = f
    if not files:
        sys.exit(f"ice_extent.py: no particles_t=T.csv in {a.directory}")
    times = sorted(files)
    ever = None
    now_fractions = {s: [0.0] for s in thresholds}
    print("# t (s), then for each threshold: fraction with S_c > s now, at any snapshot so far")
    print("# thresholds: " + ", ".join(f"{s:g}" for s in thresholds))
    for t in times:
        d = np.genfromtxt(files[t], delimiter=",", names=True)
        S_c = 1 - d["Sl"]
        above = np.array([S_c > s for s in thresholds])
        if ever is None:
            ever = above.copy()
        elif ever.shape != above.shape:
            sys.exit(f"ice_extent.py: {files[t]} has {above.shape[1]} points, the first "
                     f"snapshot {ever.shape[1]}")
        ever |= above
        row = []
        for k, s in enumerate(thresholds):
            now_fractions[s].append(above[k].mean())
            row += [f"{above[k].mean():.3f}", f"{ever[k].mean():.3f}"]
        print(f"{t:g}  " + "  ".join(row))
    ts = np.array([0.0] + times)
    for s in thresholds:
        f = np.array(now_fractions[s])
        mean = float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(ts))) / (ts[-1] - ts[0])
        print(f"# S_c > {s:g}: time average of the fraction now {mean:.3f}")


if __name__ == "__main__":
    main()
