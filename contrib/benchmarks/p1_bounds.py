#!/usr/bin/python3
"""How close a piecewise-linear temperature on cells of size h can bring Frost's points to a
converged reference profile: what the 0.15 C bound of doc/mpm.md asks of the nodal values, apart
from how a scheme finds them.

usage: p1_bounds.py PROFILE.csv [PROFILE.csv ...] [--h 0.2] [--H 9] [--scheme COARSE.csv ...]

PROFILE.csv is a profile of build/freezing_reference (columns depth, T, S_l; depth from the top).
The points sit at a quarter and three quarters of each cell, as Frost's 2 x 2 points per cell;
the node at the top keeps the boundary temperature. For each profile it prints the largest
|T - T_ref| over the points when the nodal values are
  - the reference's own values at the nodes (what a scheme exact at its nodes would give),
  - the L2 projection of the reference onto the piecewise-linear space (with the top node held),
  - the least-squares fit to the reference at the points,
  - the best possible (the minimax over the nodal values, by bisection on the bound: each cell
    couples two neighbouring nodes only, so the set of feasible values of a node given the cells
    above it is an interval, carried down the column).
No scheme that interpolates a piecewise-linear field on these cells, with the top node at the
boundary value, gets below the last figure.

With --scheme, one COARSE.csv per PROFILE.csv (a profile of the reference's own scheme on a coarse
grid, e.g. cells=45 for h = 0.2 m), it also prints how far that profile, interpolated linearly to
the points, is from PROFILE.csv there and at its own nodes.
"""
import os
import sys
import warnings

import numpy as np


def read(path, H=None):
    """A profile's depths (sorted) and temperatures; one line and exit 1 if it cannot be read."""
    me = os.path.basename(sys.argv[0])
    how = "make it with build/freezing_reference column ... profile=FILE"
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # ragged or empty files: an error, not a warning
            d = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True))
    except OSError as e:
        sys.exit(f"{me}: cannot read the profile {path} ({e.strerror or e}); {how}")
    except (ValueError, UserWarning) as e:
        why = " ".join(str(e).split())
        sys.exit(f"{me}: {path} is not a profile of build/freezing_reference ({why}); {how}")
    if d.dtype.names is None or not {"depth", "T"} <= set(d.dtype.names) or len(d) < 2:
        sys.exit(f"{me}: {path} is not a profile of build/freezing_reference (it needs the "
                 f"columns depth and T and at least two rows); {how}")
    order = np.argsort(d["depth"])
    z = d["depth"][order]
    if H is not None and (abs(z[0]) > 1e-9 or abs(z[-1] - H) > 1e-9 * H):
        sys.exit(f"{me}: {path} spans depths {z[0]} to {z[-1]} m, not 0 to {H} m "
                 "(set --H to the column's height)")
    return z, d["T"][order]


def trapezoid(y, x):
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def layout(h, H):
    n = int(round(H / h))
    nodes = np.arange(n + 1) * h
    points = np.concatenate([[k * h + 0.25 * h, k * h + 0.75 * h] for k in range(n)])
    return n, nodes, points


def feasible(top, T_points, n, eps):
    """Whether nodal values exist (the first fixed to top) with every point within eps."""
    lo = hi = top
    for k in range(n):
        # Point weights towards node k + 1: 1/4 and 3/4. Each point asks
        # T_p - eps <= (1 - w) x + w y <= T_p + eps, with x = T_k in [lo, hi], y = T_{k+1}.
        lowers = [(lo, 0.0)]  # x >= c + s y, as (c, s)
        uppers = [(hi, 0.0)]  # x <= c + s y
        for j, w in enumerate((0.25, 0.75)):
            t = T_points[2 * k + j]
            lowers.append(((t - eps) / (1 - w), -w / (1 - w)))
            uppers.append(((t + eps) / (1 - w), -w / (1 - w)))
        y_lo, y_hi = -np.inf, np.inf
        for cl, sl in lowers:
            for cu, su in uppers:
                # cl + sl y <= cu + su y  <=>  (sl - su) y <= cu - cl
                a, b = sl - su, cu - cl
                if a > 0:
                    y_hi = min(y_hi, b / a)
                elif a < 0:
                    y_lo = max(y_lo, b / a)
                elif b < 0:
                    return False
        if y_lo > y_hi:
            return False
        lo, hi = y_lo, y_hi
    return True


def bounds(path, h, H):
    z, T = read(path, H)
    n, nodes, points = layout(h, H)
    T_points = np.interp(points, z, T)
    top = np.interp(0.0, z, T)
    sampled = np.max(np.abs(np.interp(points, nodes, np.interp(nodes, z, T)) - T_points))

    A = np.zeros((len(points), n + 1))
    for p, x in enumerate(points):
        k = min(int(x // h), n - 1)
        w = (x - k * h) / h
        A[p, k], A[p, k + 1] = 1 - w, w
    fit, *_ = np.linalg.lstsq(A[:, 1:], T_points - A[:, 0] * top, rcond=None)
    squares = np.max(np.abs(A[:, 1:] @ fit + A[:, 0] * top - T_points))

    # L2 projection (consistent mass matrix), integrals on a fine grid of the profile.
    per_cell = 2000
    fine = np.linspace(0, H, n * per_cell + 1)
    T_fine = np.interp(fine, z, T)
    M = np.zeros((n + 1, n + 1))
    b = np.zeros(n + 1)
    for k in range(n):
        M[k:k + 2, k:k + 2] += h / 6 * np.array([[2.0, 1.0], [1.0, 2.0]])
        cell = slice(k * per_cell, (k + 1) * per_cell + 1)
        s = (fine[cell] - k * h) / h
        b[k] += trapezoid(T_fine[cell] * (1 - s), fine[cell])
        b[k + 1] += trapezoid(T_fine[cell] * s, fine[cell])
    projected = np.linalg.solve(M[1:, 1:], b[1:] - M[1:, 0] * top)
    projection = np.max(
        np.abs(np.interp(points, nodes, np.concatenate([[top], projected])) - T_points))

    lo, hi = 0.0, squares
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if feasible(top, T_points, n, mid):
            hi = mid
        else:
            lo = mid
    return sampled, projection, squares, hi


def coarse_scheme(path, coarse, h, H):
    """Largest |T_coarse - T_ref| at the points (the coarse profile interpolated linearly) and
    at the coarse profile's own nodes."""
    z, T = read(path, H)
    zc, Tc = read(coarse, H)
    _, _, points = layout(h, H)
    at_points = np.max(np.abs(np.interp(points, zc, Tc) - np.interp(points, z, T)))
    at_nodes = np.max(np.abs(Tc - np.interp(zc, z, T)))
    return at_points, at_nodes


def main(argv):
    h, H, paths, coarse = 0.2, 9.0, [], []
    i = 0
    while i < len(argv):
        if argv[i] in ("--h", "--H", "--scheme") and i + 1 < len(argv):
            if argv[i] == "--h":
                h = float(argv[i + 1])
            elif argv[i] == "--H":
                H = float(argv[i + 1])
            else:
                coarse.append(argv[i + 1])
            i += 2
        else:
            paths.append(argv[i])
            i += 1
    if not paths or (coarse and len(coarse) != len(paths)):
        sys.exit(__doc__)
    print(f"# h = {h} m, H = {H} m; largest |T - T_ref| over the points (C) with the nodal values:")
    print("# profile, reference's at the nodes, L2 projection, least squares at the points, best"
          + (", coarse scheme at the points, at its nodes" if coarse else ""))
    for k, path in enumerate(paths):
        s, p, q, m = bounds(path, h, H)
        line = f"{path}, {s:.3f}, {p:.3f}, {q:.3f}, {m:.3f}"
        if coarse:
            a, b = coarse_scheme(path, coarse[k], h, H)
            line += f", {a:.3f}, {b:.3f}"
        print(line)


if __name__ == "__main__":
    main(sys.argv[1:])
