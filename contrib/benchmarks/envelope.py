#!/usr/bin/python3
"""The stability envelope (doc/extremes.md): scenes at and beyond the edges of Frost's inputs,
each run to its end or refused, with the figures that say whether the run is stable and sensible.

  contrib/benchmarks/envelope.py FROST [--work DIR] [--only GROUP,...] [--markdown FILE]

Every case is a small scene (a soil column, a sealed box, an RVE laboratory test) with a few
entries changed. One row per case: the outcome (ran, refused, stopped; anything else is a
failure), the wall time, the mass the grid holds against the points' (the transfer's
conservation), the change of the grain mass (the mass balance's), the largest |p|, the range of
temperature, the largest displacement, and the RVEs that failed. With --markdown the table is
also written as a Markdown table. Exit status 1 if any case crashed, hung or gave no clear
message.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time

# A soil column frozen from its top: heat with phase change, Darcy flow, momentum balance. 0.1 m
# cells, the quickstart's material (conductivities and k_a scaled by 365 * 86400).
COLUMN = """
set Scene = mpm
subsection Simulation control
  set Start time = 0
  set End time   = 0.1
  set Time step  = 1e-4
end
subsection Grid
  set Lower corner = 0, 0
  set Upper corner = 0.1, 2.2
  set Cells        = 1, 22
end
subsection Material points
  set Region                    = y < 2
  set Points per cell direction = 2
  set Initial temperature       = 1
  set Initial effective stress  = -100e3, -100e3, 0
  set Shape functions           = GIMP
end
subsection Material
  set Porosity               = 0.1633
  set Phase change           = true
  set Hydraulic conductivity = 3.1536e-3
  set Grain conductivity     = 7.56864e7
  set Water conductivity     = 1.89216e7
  set Ice conductivity       = 6.93792e7
  set Lame lambda            = 4.41e6
  set Shear modulus          = 9.56e6
end
subsection Mechanics
  set Enabled        = true
  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0
  set Traction       = top: 0, -100e3
end
subsection Hydraulics
  set Enabled         = true
  set Pore pressure   = where(y > 2 - 1e-9): 0
  set Liquid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0
end
subsection Heat transfer
  set Enabled           = true
  set Fixed temperature = where(y > 2 - 1e-9): -5
end
subsection Output
  set Directory       = out
  set Overwrite       = true
  set Output interval = 1
  set Progress        = false
  set Timer summary   = false
end
"""

# A sealed box: the column's soil filling its grid, held and closed on every face (no flow), with
# every node at -5 C and no thermal expansion: the pore water cannot leave as it freezes.
SEALED = COLUMN.replace("set Upper corner = 0.1, 2.2", "set Upper corner = 0.1, 2").replace(
    "set Cells        = 1, 22", "set Cells        = 1, 20").replace(
    "set Region                    = y < 2", "set Region                    = 1").replace(
    "set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0",
    "set Solid velocity = bottom: x = 0, y = 0; top: x = 0, y = 0; left: x = 0; right: x = 0").replace(
    "set Traction       = top: 0, -100e3", "set Traction =").replace(
    "set Pore pressure   = where(y > 2 - 1e-9): 0", "set Pore pressure =").replace(
    "set Liquid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0",
    "set Liquid velocity = bottom: x = 0, y = 0; top: x = 0, y = 0; left: x = 0; right: x = 0").replace(
    "set Fixed temperature = where(y > 2 - 1e-9): -5",
    "set Fixed temperature = where(y < 3): -5").replace(
    "set Porosity               = 0.1633",
    "set Porosity               = 0.1633\n  set Expansivity factor     = 0")

def sealed_pressure(T=-5.0, K_l=2.2e9, rho_l=1000.0, rho_c=917.0, L=334e3, P0=1e5, lam=0.4):
    """The closed form of the sealed box: with the skeleton held, no flow and no thermal
    expansion, the mass balance (Eq. 17's storage and ice terms) is phi S_l dp / K_l =
    -zeta phi dS_l, so p = -K_l zeta ln S_l(T), with S_l of Eq. 3 and zeta = 1 - rho_c / rho_l."""
    import math
    x = -rho_c * L / P0 * math.log1p(T / 273.15)
    S = (1 + x ** (1 / (1 - lam))) ** (-lam)
    return -K_l * (1 - rho_c / rho_l) * math.log(S), S

# One 100-grain RVE frozen to S_c = 0.5 and loaded in the oedometer (Table 3's medium bonds).
RVE = """
set Scene = rve laboratory
subsection RVE laboratory
  set Test           = oedometer
  set Ice saturation = 0.5
  set Final strain   = 1e-3
  set Snapshots      = false
end
subsection DEM RVE
  subsection Contact
    set Young's modulus                     = 6e8
    set Additional frozen modulus           = 3e9
    set Normal bond strength                = 2e5
    set Tangential bond strength            = 2e5
    set Additional normal bond strength     = 50e6
    set Additional tangential bond strength = 50e6
  end
  subsection Packing
    set Number of grains = 100
  end
end
subsection Output
  set Directory     = out
  set Overwrite     = true
  set Progress      = false
  set Timer summary = false
end
"""

# The column with a DEM RVE at every point (16 grains).
COLUMN_RVE = COLUMN.replace("set Shear modulus          = 9.56e6",
                            "set Shear modulus          = 9.56e6\n"
                            "  set Effective stress model = DEM RVE") + """
subsection DEM RVE
  subsection Contact
    set Young's modulus                     = 6e8
    set Additional frozen modulus           = 3e9
    set Normal bond strength                = 2e5
    set Tangential bond strength            = 2e5
    set Additional normal bond strength     = 50e6
    set Additional tangential bond strength = 50e6
    set Ice volume in the grains            = 0.083
  end
  subsection Packing
    set Number of grains = 16
  end
end
"""

HEAT_ONLY = {"Mechanics/Enabled": "false", "Hydraulics/Enabled": "false"}


def cases():
    c = []

    def add(group, name, base, changes, note=""):
        c.append((group, name, base, changes, note))
    # Hydraulics
    for k in ["1e-14", "1e-9", "3.1536e-3", "1"]:
        add("hydraulics", "k_a = %s m/s" % k, COLUMN, {"Material/Hydraulic conductivity": k})
    for K in ["1e3", "1e6", "1e12"]:
        add("hydraulics", "K_l = %s Pa" % K, COLUMN, {"Material/Water bulk modulus": K})
    add("hydraulics", "frozen at -30 C, k_r -> 0", COLUMN,
        {"Material points/Initial temperature": "-30",
         "Heat transfer/Fixed temperature": "where(y > 2 - 1e-9): -30",
         "Mechanics/Traction": "top: 0, -100e3 - 50e3 * (t > 0.01)"})
    # Frozen in one step (every node at -5 C from the start), and over 0.01 s (a ramp).
    for dt in ["1e-4", "1e-5"]:
        add("hydraulics", "sealed box frozen in one step, dt %s" % dt, SEALED,
            {"Simulation control/End time": "0.02", "Simulation control/Time step": dt},
            "sealed")
    for dt in ["1e-4", "1e-5"]:
        add("hydraulics", "sealed box frozen over 0.01 s, dt %s" % dt, SEALED,
            {"Simulation control/End time": "0.02", "Simulation control/Time step": dt,
             "Heat transfer/Fixed temperature": "where(y < 3): max(-5, -500 * t)"}, "sealed")
    # Heat
    add("heat", "50 C jump at the top", COLUMN,
        {"Material points/Initial temperature": "-25",
         "Heat transfer/Fixed temperature": "where(y > 2 - 1e-9): 25"})
    add("heat", "-40 C top on +90 C soil", COLUMN,
        {"Material points/Initial temperature": "90",
         "Heat transfer/Fixed temperature": "where(y > 2 - 1e-9): -40"})
    add("heat", "latent heat 0", COLUMN, {"Material/Latent heat": "0"})
    add("heat", "latent heat 10 x Table 2", COLUMN, {"Material/Latent heat": "3.34e6"})
    # The limit h^2 (C / kappa)_min / (2 dim) is that of a 2D grid; a column one cell wide
    # conducts in one direction only and is stable up to twice it.
    for f in ["0.5", "0.9", "1.0", "1.1", "1.5", "2.0", "2.2", "3.0"]:
        add("heat", "dt = %s x explicit limit, column" % f, COLUMN,
            dict(HEAT_ONLY, **{"Heat transfer/Allow unstable time step": "true",
                               "Simulation control/End time": "0.5"}), "heat:" + f)
    for f in ["0.9", "1.0", "1.1", "1.5", "2.0", "3.0"]:
        add("heat", "dt = %s x explicit limit, 2D block" % f, COLUMN,
            dict(HEAT_ONLY, **{"Heat transfer/Allow unstable time step": "true",
                               "Simulation control/End time": "0.5",
                               "Grid/Upper corner": "1, 1.1", "Grid/Cells": "10, 11",
                               "Material points/Region": "y < 1",
                               "Heat transfer/Fixed temperature": "where(y > 1 - 1e-9 || x < 1e-9): -5"}),
            "heat2d:" + f)
    add("heat", "dt = 1.1 x explicit limit, not allowed", COLUMN, dict(HEAT_ONLY), "heat:1.1")
    # Mechanics
    for r in ["1", "10", "100"]:
        add("mechanics", "frozen/unfrozen stiffness %s" % r, COLUMN_RVE,
            {"DEM RVE/Contact/Additional frozen modulus": repr(6e8 * (float(r) - 1))})
    add("mechanics", "frozen/unfrozen stiffness 100, dt 2.5e-5", COLUMN_RVE,
        {"DEM RVE/Contact/Additional frozen modulus": repr(6e8 * 99),
         "Simulation control/Time step": "2.5e-5"})
    for f in ["0.9", "1.0", "1.1", "1.25", "1.5"]:
        add("mechanics", "dt = %s x p-wave limit (0.6 x Eq. 20)" % f, COLUMN,
            {"Mechanics/Allow unstable time step": "true",
             "Mechanics/Traction": "top: 0, -100e3 - 10e3 * (t >= 0)",
             "Heat transfer/Enabled": "false"}, "pwave:" + f)
    add("mechanics", "dt = 1.1 x p-wave limit, not allowed", COLUMN,
        {"Heat transfer/Enabled": "false"}, "pwave:1.1")
    add("mechanics", "column lifted 0.15 m at 1.5 m/s: bottom cells emptied", COLUMN,
        {"Grid/Upper corner": "0.1, 2.4", "Grid/Cells": "1, 24",
         "Mechanics/Solid velocity": "bottom: x = 0, y = 1.5 * (t < 0.1); left: x = 0; right: x = 0",
         "Hydraulics/Enabled": "false", "Heat transfer/Enabled": "false",
         "Material points/Initial effective stress": "0, 0, 0",
         "Mechanics/Traction": "", "Simulation control/End time": "0.2"})
    # Frost heave lifts the top points into the empty cell above (0.02 m cells, 12 mm of heave
    # in 0.1 s of freezing), and the thaw settles them out of it again.
    add("mechanics", "heave into the empty cell above, thaw settlement out of it", COLUMN,
        {"Grid/Upper corner": "0.02, 2.1", "Grid/Cells": "1, 105",
         "Simulation control/Time step": "1e-5", "Simulation control/End time": "0.3",
         "Heat transfer/Fixed temperature": "where(y > 2 - 1e-9): 5 - 10 * (t < 0.1)"})
    add("mechanics", "points pushed out of the grid", COLUMN,
        {"Mechanics/Solid velocity": "bottom: x = 0, y = 0.5 * (t > 0); left: x = 0; right: x = 0",
         "Hydraulics/Liquid velocity": "left: x = 0; right: x = 0",
         "Mechanics/Traction": "", "Simulation control/End time": "0.5"})
    # DEM RVE
    for n in ["16", "1000", "4000"]:
        add("DEM RVE", "%s grains" % n, RVE, {"DEM RVE/Packing/Number of grains": n})
    for s in ["0", "1e12"]:
        add("DEM RVE", "bond strength %s Pa" % s, RVE,
            {"DEM RVE/Contact/Normal bond strength": s,
             "DEM RVE/Contact/Tangential bond strength": s,
             "DEM RVE/Contact/Additional normal bond strength": s,
             "DEM RVE/Contact/Additional tangential bond strength": s})
    for m in ["0", "10"]:
        add("DEM RVE", "friction %s" % m, RVE, {"DEM RVE/Contact/Friction coefficient": m})
    add("DEM RVE", "radii 1e-5 m", RVE, {"DEM RVE/Packing/Minimum radius": "0.8e-5",
                                         "DEM RVE/Packing/Maximum radius": "1.2e-5"})
    add("DEM RVE", "radii 1 m", RVE, {"DEM RVE/Packing/Minimum radius": "0.8",
                                      "DEM RVE/Packing/Maximum radius": "1.2"})
    add("DEM RVE", "packing asked to overlap (solid fraction 1.2)", RVE,
        {"DEM RVE/Packing/Initial solid fraction": "1.2"})
    # A prepared packing whose radii are then scaled by 1.3 (overlaps of up to 60% of a radius),
    # loaded as a packing file by the laboratory and by the column with RVEs.
    add("DEM RVE", "100-grain packing file, radii x 1.3, laboratory", RVE,
        {"DEM RVE/Packing/Packing file": "overlapping.state"}, "overlap100")
    add("DEM RVE", "16-grain packing file, radii x 1.3, column", COLUMN_RVE,
        {"DEM RVE/Packing/Packing file": "overlapping.state"}, "overlap16")
    # Geometry
    for n in ["0.01", "0.6"]:
        add("geometry", "porosity %s" % n, COLUMN, {"Material/Porosity": n})
    add("geometry", "cells of 0.01 m", COLUMN,
        {"Grid/Upper corner": "0.01, 0.22", "Grid/Cells": "1, 22",
         "Material points/Region": "y < 0.2",
         "Hydraulics/Pore pressure": "where(y > 0.2 - 1e-9): 0",
         "Heat transfer/Fixed temperature": "where(y > 0.2 - 1e-9): -5",
         "Simulation control/Time step": "1e-6", "Simulation control/End time": "0.002"})
    # Large cells: a column 100 m deep. The variants of the 5 m cells tell what makes the
    # unfrozen soil warm above its initial temperature (doc/extremes.md).
    def large_cells(h, changes=None):
        n = round(100 / h)
        base = {"Grid/Upper corner": "%g, %g" % (h, 100 + 2 * h), "Grid/Cells": "1, %d" % (n + 2),
                "Material points/Region": "y < 100",
                "Hydraulics/Pore pressure": "where(y > 100 - 1e-9): 0",
                "Heat transfer/Fixed temperature": "where(y > 100 - 1e-9): -5",
                "Simulation control/Time step": "%g" % min(5e-3, 2e-3 * h),
                "Simulation control/End time": "5"}
        return dict(base, **(changes or {}))
    for h in [1.25, 2.5, 5, 10]:
        add("geometry", "cells of %g m" % h, COLUMN, large_cells(h))
    add("geometry", "cells of 5 m, k_a / 100", COLUMN,
        large_cells(5, {"Material/Hydraulic conductivity": "3.1536e-5"}))
    add("geometry", "cells of 5 m, FLIP", COLUMN,
        large_cells(5, {"Heat transfer/Temperature transfer": "FLIP"}))
    add("geometry", "cells of 5 m, standard shape functions", COLUMN,
        large_cells(5, {"Material points/Shape functions": "standard"}))
    add("geometry", "cells of 5 m, mechanics off", COLUMN,
        large_cells(5, {"Mechanics/Enabled": "false"}))
    for p in ["1", "8"]:
        add("geometry", "%s points per cell direction" % p, COLUMN,
            {"Material points/Points per cell direction": p})
    return c


def make_overlapping_packing(frost, d, timeout, grains, factor=1.3):
    """Prepares the RVE laboratory's packing of @p grains grains and writes it to D/overlapping.state with
    every radius (r_0 and r) times @p factor and the inverse masses and inertiae to match: the
    state file layout of dem/state_file.cc (magic 8, version 4, byte-order tag 4, 18 contact
    parameters, then 13 arrays of a count and doubles: sx, sy, vx, vy, rotation, omega, r0, r,
    inv_mass, inv_inertia, fx, fy, torque, ..., FNV-1a of the rest)."""
    import struct
    prep = os.path.join(d, "prepare")
    text = apply(RVE, {"RVE laboratory/Test": "none", "RVE laboratory/Ice saturation": "0",
                       "DEM RVE/Packing/Number of grains": grains,
                       "DEM RVE/Packing/Save packing to": "packing.state"})
    run(frost, prep, text, timeout)
    data = bytearray(open(os.path.join(prep, "out", "packing.state"), "rb").read())
    pos = 16 + 18 * 8
    arrays = {}
    for name in ["sx", "sy", "vx", "vy", "rotation", "omega", "r0", "r", "inv_mass",
                 "inv_inertia"]:
        n = struct.unpack_from("<Q", data, pos)[0]
        arrays[name] = pos + 8
        pos += 8 + 8 * n
    scale = {"r0": factor, "r": factor, "inv_mass": factor ** -2, "inv_inertia": factor ** -4}
    for name, f in scale.items():
        for k in range(n):
            at = arrays[name] + 8 * k
            struct.pack_into("<d", data, at, struct.unpack_from("<d", data, at)[0] * f)
    h = 1469598103934665603
    for b in data[:-8]:
        h = ((h ^ b) * 1099511628211) & ((1 << 64) - 1)
    struct.pack_into("<Q", data, len(data) - 8, h)
    os.makedirs(d, exist_ok=True)
    open(os.path.join(d, "overlapping.state"), "wb").write(bytes(data))


def apply(base, changes):
    """Appends the changed entries (a later 'set' overrides an earlier one)."""
    text = base
    for key, value in changes.items():
        *path, name = key.split("/")
        text += "\n" + "".join("subsection %s\n" % s for s in path) + "  set %s = %s\n" % (
            name, value) + "end\n" * len(path)
    return text


def env():
    e = dict(os.environ)
    e.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return e


def run(frost, d, text, timeout):
    os.makedirs(d, exist_ok=True)
    open(os.path.join(d, "case.prm"), "w").write(text)
    t0 = time.time()
    try:
        p = subprocess.run([frost, "case.prm"], cwd=d, capture_output=True, text=True,
                           timeout=timeout, env=env(), errors="replace")
        return p.returncode, p.stdout, p.stderr, time.time() - t0
    except subprocess.TimeoutExpired:
        return None, "", "", time.time() - t0


def critical(stdout, what):
    m = re.search(what + r": critical time step ([0-9.e+-]+) s", stdout)
    return float(m.group(1)) if m else None


def figures(status, out, err):
    f = {}
    m = re.search(r"mass on points ([0-9.e+-]+) kg, on grid ([0-9.e+-]+) kg", out)
    if m:
        a, b = float(m.group(1)), float(m.group(2))
        f["mass"] = "%.1e" % (abs(a - b) / a) if a > 0 else "-"
    m = re.search(r"Grain mass: ([0-9.e+-]+) kg at the start, ([0-9.e+-]+) kg now", out)
    if m:
        a, b = float(m.group(1)), float(m.group(2))
        f["grains"] = "%.1e" % (abs(a - b) / a) if a > 0 else "-"
    m = re.search(r"\|p\| up to ([0-9.e+-]+) Pa", out)
    if m:
        f["p"] = "%.3g" % float(m.group(1))
    m = re.search(r"temperature ([0-9.e+-]+) to ([0-9.e+-]+) C", out)
    if m:
        f["T"] = "%.4g..%.4g" % (float(m.group(1)), float(m.group(2)))
    m = re.search(r"displacement up to ([0-9.e+-]+) m", out)
    if m:
        f["u"] = "%.3g" % float(m.group(1))
    m = re.search(r"RVEs: \d+ \((\d+) failed\)", out)
    if m:
        f["rve"] = m.group(1)
    m = re.search(r"constrained modulus M = ([0-9.e+-]+) Pa", out)
    if m:
        f["M"] = "M = %.3g Pa" % float(m.group(1))
    m = re.search(r"Frozen to S_c = [0-9.]+: eps_v ([0-9.e+-]+), mean stress ([0-9.e+-]+) Pa, (\d+) bonds",
                  out)
    if m:
        f["M"] = f.get("M", "") + ", %s bonds" % m.group(3)
    msgs = [l for l in err.split("\n") if l.startswith("frost: ")]
    if status is None:
        outcome = "HANG"
    elif status == 0:
        outcome = "ran"
    elif status < 0 or status >= 128 or "internal error" in err or len(msgs) != 1:
        outcome = "CRASH"
    elif status == 1:
        outcome = "refused"
    else:
        outcome = "stopped"
    return outcome, f, msgs[0] if msgs else ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frost")
    ap.add_argument("--work", default="/tmp/frost-envelope")
    ap.add_argument("--only", default="")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--markdown", default="")
    args = ap.parse_args()
    frost = os.path.abspath(args.frost)
    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    groups = set(args.only.split(",")) if args.only else None
    rows, bad = [], 0
    head = "%-10s %-40s %-8s %7s %8s %8s %10s %12s %9s %4s  %s" % (
        "group", "case", "outcome", "wall s", "mass", "grains", "max|p| Pa", "T range C",
        "max|u| m", "RVEf", "message")
    print(head)
    limits = {}
    for k, (group, name, base, changes, note) in enumerate(cases()):
        if groups and group not in groups:
            continue
        d = os.path.join(work, "case-%02d" % k)
        changes = dict(changes)
        if note.startswith("overlap"):
            make_overlapping_packing(frost, d, args.timeout, note[len("overlap"):])
        if note == "sealed":
            p, S = sealed_pressure()
            name += " (closed form %.3g Pa)" % p
        elif ":" in note:
            # A time step as a multiple of the limit that Frost prints for the base time step.
            kind, factor = note.split(":")
            what = ("Explicit heat conduction" if kind.startswith("heat")
                    else r"Explicit stress \(p-wave, Eq. 20\)")
            if kind not in limits:
                probe = dict(changes)
                probe.pop("Simulation control/Time step", None)
                probe["Simulation control/End time"] = "1e-4"
                _, out, _, _ = run(frost, d + "-limit", apply(base, probe), args.timeout)
                limits[kind] = critical(out, what)
            if limits[kind]:
                changes["Simulation control/Time step"] = repr(float(factor) * limits[kind])
        status, out, err, wall = run(frost, d, apply(base, changes), args.timeout)
        outcome, f, msg = figures(status, out, err)
        if outcome == "ran" and "T" in f:
            # The maximum principle: no temperature outside the initial and boundary values.
            text = apply(base, changes)
            try:
                T0 = float(re.findall(r"set Initial temperature\s*=\s*(\S+)", text)[-1])
                # The last setting counts; its value after the region's colon.
                fixed = re.findall(r"set Fixed temperature\s*=(.*)$", text, re.M)[-1]
                Tb = float(fixed.rsplit(":", 1)[-1])
            except ValueError:  # an expression: no bound checked
                T0, Tb = -1e300, 1e300
            lo, hi = (float(x) for x in f["T"].split(".."))
            if lo < min(T0, Tb) - 1e-6 * max(1, abs(T0), abs(Tb)) or hi > max(T0, Tb) + 1e-6 * max(1, abs(T0), abs(Tb)):
                outcome = "ran, T out of bounds"
        if note == "sealed" and "p" in f:
            f["p"] += " (%.2f x)" % (float(f["p"]) / sealed_pressure()[0])
        bad += outcome in ("HANG", "CRASH")
        row = (group, name, outcome, "%.1f" % wall, f.get("mass", "-"), f.get("grains", "-"),
               f.get("p", "-"), f.get("T", "-"), f.get("u", "-"), f.get("rve", "-"),
               (f.get("M", "") + " " + msg[:300]).strip())
        rows.append(row)
        print("%-10s %-40s %-8s %7s %8s %8s %10s %12s %9s %4s  %s" % row, flush=True)
    if args.markdown:
        with open(args.markdown, "w") as md:
            md.write("| group | case | outcome | wall s | grid/point mass | grain mass change | "
                     "max abs p (Pa) | T range (C) | max abs u (m) | RVEs failed | message |\n")
            md.write("|" + "---|" * 11 + "\n")
            for r in rows:
                md.write("| " + " | ".join(x.replace("|", "/") for x in r) + " |\n")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
