#!/usr/bin/python3
"""The quickstart's results read from HDF5 with h5py: the temperature of every material point at
the last field output (particles-NNNNN.h5, the file particles.xdmf names last), and the heave of
the ground above the source and the temperature next to it over time (records.h5, probes S0 and
M0).

usage: plot_hdf5.py [OUTPUT_DIRECTORY] [FIGURE]
OUTPUT_DIRECTORY is what quickstart_hdf5.prm wrote (default: output-quickstart-hdf5); FIGURE
defaults to OUTPUT_DIRECTORY/quickstart_hdf5.png. Needs Debian's python3-h5py.
"""
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

directory = sys.argv[1] if len(sys.argv) > 1 else "output-quickstart-hdf5"
figure = sys.argv[2] if len(sys.argv) > 2 else os.path.join(directory, "quickstart_hdf5.png")

# The outputs in the order particles.xdmf lists them, with their times.
with open(os.path.join(directory, "particles.xdmf")) as f:
    xdmf = f.read()
times = [float(t) for t in re.findall(r'<Time Value="([^"]*)"', xdmf)]
files = list(dict.fromkeys(re.findall(r"(particles-\d{5}\.h5):/", xdmf)))

with h5py.File(os.path.join(directory, files[-1]), "r") as points:
    xy = points["nodes"][:]  # one row per material point: x, y
    T = points["T"][:].ravel()
with h5py.File(os.path.join(directory, "records.h5"), "r") as records:
    columns = {p: records["probes/" + p].attrs["columns"].decode().split(",") for p in ("S0", "M0")}
    S0 = records["probes/S0"][:]
    M0 = records["probes/M0"][:]
uy = S0[:, columns["S0"].index("uy")]
T0 = M0[:, columns["M0"].index("T")]

print(f"last output: {files[-1]} at t = {times[-1]:g} s, {len(T)} points, "
      f"T from {T.min():.4f} to {T.max():.4f} C")
print(f"probes: {len(uy)} records, S0 uy = {uy[-1]:.6e} m and M0 T = {T0[-1]:.6f} C "
      f"at t = {S0[-1, 0]:g} s")

fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
shown = ax[0].scatter(xy[:, 0], xy[:, 1], c=T, s=12, cmap="coolwarm")
fig.colorbar(shown, ax=ax[0], label="T (C)")
ax[0].set_aspect("equal")
ax[0].set_xlabel("x (m)")
ax[0].set_ylabel("y (m)")
ax[0].set_title(f"material points at t = {times[-1]:g} s")
ax[1].plot(S0[:, 0], 1e3 * uy, label="S0 heave (mm)")
ax[1].plot(M0[:, 0], T0, label="M0 temperature (C)")
ax[1].set_xlabel("t (s)")
ax[1].legend()
ax[1].set_title("probes (records.h5)")
fig.tight_layout()
fig.savefig(figure, dpi=110)
print("wrote", figure)
