#!/usr/bin/python3
"""Convergence study of case 1 (Terzaghi): 25, 50, 100, 200 cells with the time step halved with
the cell size (square cells: the column is one cell wide), from the steady state of the 100 kPa surcharge (initial effective stress) to
t = 0.1 s. Prints error against cost and the observed order.

usage: convergence.py FROST_EXECUTABLE [WORK_DIRECTORY] [INERTIA_SCALE]

The analytical solution is quasi-static; Frost solves the momentum balance with inertia. With
INERTIA_SCALE s < 1 the densities are multiplied by s and 'Conductivity gravity' divided by s
(the drag rho_l g / k_a and the consolidation coefficient stay), and the time steps by sqrt(s)
(the p-wave limit): the inertial part of the difference then shrinks and the discretisation error
shows.
"""
import math
import os
import subprocess
import sys
import time

import numpy as np

import analytical

frost = os.path.abspath(sys.argv[1])
work = sys.argv[2] if len(sys.argv) > 2 else "convergence"
scale = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
os.makedirs(work, exist_ok=True)
M = analytical.LAMBDA + 2 * analytical.G
TEMPLATE = """set Scene = mpm
subsection Simulation control
  set End time  = 0.1
  set Time step = {dt}
end
subsection Grid
  set Upper corner = {width}, 1
  set Cells        = 1, {cells}
end
subsection Material points
  set Initial effective stress = {sxx}, -100e3, 0
end
subsection Material
  set Grain density        = {rho_s}
  set Water density        = {rho_l}
  set Ice density          = {rho_c}
  set Conductivity gravity = {g}
  set Phase change       = false
  set Grain conductivity = 2.4e6
  set Water conductivity = 0.6e6
  set Ice conductivity   = 2.2e6
end
subsection Mechanics
  set Enabled        = true
  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0
  set Traction       = top: 0, -110e3
end
subsection Hydraulics
  set Enabled         = true
  set Pore pressure   = top: 0
  set Liquid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0
end
subsection Output
  set Directory      = {directory}
  set Overwrite      = true
  set Progress       = false
  set Timer summary  = false
  set Snapshot times = 0.1
end
"""

rows = []
for cells in (25, 50, 100, 200):
    dt = 1e-4 * 50 / cells * math.sqrt(scale)
    directory = os.path.join(work, "cells-%d" % cells)
    prm = os.path.join(work, "cells-%d.prm" % cells)
    with open(prm, "w") as f:
        f.write(TEMPLATE.format(dt=dt, cells=cells, width=1.0 / cells, rho_s=2650 * scale,
                                rho_l=1000 * scale, rho_c=917 * scale, g=9.81 / scale,
                                sxx=-100e3 * analytical.LAMBDA / M,
                                directory=directory))
    start = time.time()
    subprocess.run([frost, prm], check=True, stdout=subprocess.DEVNULL)
    wall = time.time() - start
    d = np.genfromtxt(os.path.join(directory, "particles_t=0.1.csv"), delimiter=",", names=True)
    depth = analytical.H - (d["y"] - d["uy"])
    _, p, _ = analytical.solution(1, 0.1, depth)
    e_max = np.max(np.abs(d["p"] - p)) / 10e3
    e_rms = math.sqrt(np.mean((d["p"] - p) ** 2)) / 10e3
    y0 = d["y"] - d["uy"]
    top = y0 > y0.max() - 1e-9
    u = float(np.mean(d["uy"][top]))
    u_exact = float(analytical.displacement(1, 0.1, [analytical.H - y0.max()])[0])
    rows.append((cells, dt, int(round(0.1 / dt)), wall, e_max, e_rms, abs(u / u_exact - 1)))

print("inertia scale %g" % scale)
print("| cells | dt (s) | steps | wall (s) | max p error / q_s | RMS p error / q_s | order (RMS) "
      "| top displacement error |")
print("|---|---|---|---|---|---|---|---|")
for k, (cells, dt, steps, wall, e_max, e_rms, e_u) in enumerate(rows):
    order = "" if k == 0 else "%.2f" % math.log2(rows[k - 1][5] / e_rms)
    print("| %d | %.3g | %d | %.2f | %.3e | %.3e | %s | %.3e |" % (cells, dt, steps, wall, e_max,
                                                               e_rms, order, e_u))
