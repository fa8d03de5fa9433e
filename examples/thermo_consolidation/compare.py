#!/usr/bin/python3
"""Errors of a Frost run of the 1D consolidation cases against Eqs. 58-60.

usage: compare.py CASE OUTPUT_DIRECTORY [--dem]
Prints, for every snapshot particles_t=TIME.csv from 0.032 s on, the largest pore-pressure error
along the column over the load scale (q_s; for case 2 the peak pressure of the analytical
solution), the largest temperature error over T_s, and the displacement of the top row of points against Eq. 60 at their depth.
Exits with status 1 if any figure is beyond the accuracy the example promises: for MPM 2% (p),
0.5% (T) and 2% (u at t = 1 s); with --dem, for the MPM-DEM runs caseN_dem.prm, 5% (p), 0.5% (T)
and 5% (u, of its largest value) at every snapshot from t = 0.032 s on, and 5% (p) along the
histories of the probes z04 and z10 (probes.csv) from 0.032 s on (issue 5).
"""
import glob
import os
import sys

import numpy as np

import analytical


def load(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data


def top_displacement(data):
    """Mean vertical displacement of the top row of points and their depth (reference
    configuration)."""
    y0 = data["y"] - data["uy"]
    top = y0 > y0.max() - 1e-9
    return float(np.mean(data["uy"][top])), float(analytical.H - np.mean(y0[top]))


def load_scale(case):
    q_s, _ = analytical.CASES[case]
    if q_s > 0:
        return q_s
    depths = np.linspace(0, analytical.H, 201)
    return max(np.max(np.abs(analytical.solution(case, t, depths)[1]))
               for t in np.linspace(1e-3, 1, 400))


def errors(case, directory):
    q_s, T_s = analytical.CASES[case]
    scale = load_scale(case)
    rows = []
    for path in sorted(glob.glob(os.path.join(directory, "particles_t=*.csv")),
                       key=lambda p: float(p.split("=")[1][:-4])):
        t = float(path.split("=")[1][:-4])
        data = load(path)
        depth = analytical.H - (data["y"] - data["uy"])
        T, p, u = analytical.solution(case, t, depth)
        e_p = np.max(np.abs(data["p"] - p)) / scale
        e_T = np.max(np.abs(data["T"] - T)) / T_s if T_s > 0 else 0.0
        # The top row of points lies h / (2 k) below the surface: compare it with Eq. 60 carried
        # down to its depth (the strain of Eqs. 58-59 integrated from the top).
        u_frost, d_top = top_displacement(data)
        u = float(analytical.displacement(case, t, [d_top])[0])
        e_u = abs(u_frost - u) / abs(u)
        rows.append((t, e_p, e_T, u_frost, u, e_u))
    return rows


def probe_errors(case, directory, probes=(("z04", 0.01, 0.6), ("z10", 0.01, 0.0))):
    """Largest pore-pressure error over the load scale of each probe's history (probes.csv) from
    0.032 s on, and its time. A probe is the point nearest to its position at t = 0; its depth is
    that point's reference position y - u_y, taken from the first snapshot."""
    first = load(min(glob.glob(os.path.join(directory, "particles_t=*.csv")),
                     key=lambda p: float(p.split("=")[1][:-4])))
    y0 = first["y"] - first["uy"]
    history = np.genfromtxt(os.path.join(directory, "probes.csv"), delimiter=",", names=True)
    scale = load_scale(case)
    result = {}
    for name, x, y in probes:
        k = np.argmin((first["x"] - x) ** 2 + (y0 - y) ** 2)
        depth = analytical.H - y0[k]
        worst, when = 0.0, 0.0
        for t, p in zip(history["time"], history[name + "p"]):
            if t >= 0.032 - 1e-12:
                e = abs(p - analytical.solution(case, t, np.array([depth]))[1][0]) / scale
                if e > worst:
                    worst, when = e, t
        result[name] = (worst, when, depth)
    return result


if __name__ == "__main__":
    case, directory = int(sys.argv[1]), sys.argv[2]
    dem = "--dem" in sys.argv[3:]
    p_bound, u_bound = (0.05, 0.05) if dem else (0.02, 0.02)
    ok = True
    print("case %d, load scale %.6g Pa" % (case, load_scale(case)))
    print("%8s %12s %12s %14s %14s %10s" % ("t", "p err/scale", "T err/T_s", "u top Frost",
                                           "u top Eq. 60", "u err"))
    rows = errors(case, directory)
    if dem:
        # The surface displacement of case 3 changes sign: measure its error against the largest
        # displacement of the snapshots from 0.032 s on.
        u_scale = max(abs(r[4]) for r in rows if r[0] >= 0.032 - 1e-12)
        rows = [(t, e_p, e_T, u_f, u_a, abs(u_f - u_a) / u_scale)
                for t, e_p, e_T, u_f, u_a, _ in rows]
        print("(--dem: u err is relative to the largest |u| of Eq. 60 from 0.032 s on, %.4e m)"
              % u_scale)
    for t, e_p, e_T, u_f, u_a, e_u in rows:
        print("%8.4g %12.4e %12.4e %14.6e %14.6e %10.4e" % (t, e_p, e_T, u_f, u_a, e_u))
        if t >= 0.032 - 1e-12:
            ok &= e_p <= p_bound and e_T <= 0.005
        if abs(t - 1) < 1e-12 or (dem and t >= 0.032 - 1e-12):
            ok &= e_u <= u_bound
    if dem:
        # Issue 5 states the bound at the two probes: check their histories as well.
        for name, (e, t, depth) in probe_errors(case, directory).items():
            print("probe %s (depth %.4f m): largest p err/scale %.4e at t = %.4g s"
                  % (name, depth, e, t))
            ok &= e <= p_bound
    print("within the promised accuracy" if ok else "NOT within the promised accuracy")
    sys.exit(0 if ok else 1)
