#!/usr/bin/python3
"""The figure of doc/extremes.md on the thaw-onset pressures (doc/figures/thaw_spikes.png).

  contrib/benchmarks/plot_thaw_spikes.py FIGURE --column DIR [--cells DIR]... [--strip DIR]...
                                         WORK [WORK ...]

Each WORK is a work directory of thaw_spikes.py (one --period, h = 0.5 m, several dt); its
period is read from the runs' parameter files. --column is the directory of the test
mpm/undrained_wave (build/tests/mpm/undrained_wave.release), whose columns ran at dt = 4e-6,
1.6e-5 and 3.2e-5 s. Panels: (a) the bottom pressure of the undrained column against
d'Alembert's square wave; (b) the pressure at M0 around the thaw onset of the quickstart
(P = 1 s) for the time steps of the first WORK; (c) the same at the smallest dt of every WORK,
against t / P; (d) the lowest p at M0 in the onset (0.49 P < t < 0.52 P, solid) and the rms of
p at M0 after it (0.52 P < t < 0.75 P, dashed), against dt / P for every WORK. Each --cells
names a work directory of thaw_spikes.py runs at P = 1 s; their cell sizes differ, and the runs
at the smallest dt they all have give (e) the pressure at M0 around the onset for each h and (f)
the lowest p at M0, M1 and M2 in the onset against h. Each --strip names a work directory of one
thaw_spikes.py run whose grid was refined next to the source ('Grid/Adaptive refinement'); its
cell size there, h / 2^L with L its 'Maximum level', places it in (e) and (f) (M0 only: M1 and M2
lie in its coarse cells). The onset at M0 is its lowest p between t = 0.49 s and the moment M0
has thawed (S_l > 0.99), so that the waves after it do not count.
"""

import argparse
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import thaw_spikes  # the onset's definition; this script's directory is on the path


def runs(work):
    """(dt, period, probes) of every run in WORK on the 0.5 m grid, smallest dt first."""
    out = []
    for prm in glob.glob(os.path.join(work, "out-h0.5-dt*.prm")):
        text = open(prm).read()
        dt = float(re.findall(r"set Time step = (\S+)", text)[-1])
        m = re.search(r"sin\(2 \* pi \* t / (\S+)\)", text)
        period = float(m.group(1)) if m else 1.0
        csv = os.path.join(prm[:-4], "probes.csv")
        if os.path.exists(csv):
            out.append((dt, period, np.genfromtxt(csv, delimiter=",", names=True)))
    return sorted(out, key=lambda r: r[0])


def onset_at_m0(d):
    """The lowest p at M0 (kPa, as a positive suction) while M0 thaws (thaw_spikes.onset_at_m0);
    if M0 does not thaw after t = 0.49 s, the window 0.49-0.515 s of the other probes, with a
    warning."""
    low = thaw_spikes.onset_at_m0(d)
    if low:
        return -low[0] / 1e3
    print("plot_thaw_spikes.py: M0 does not thaw after t = 0.49 s in a run; its onset is read "
          "over 0.49-0.515 s", file=sys.stderr)
    return -d["M0p"][(d["time"] > 0.49) & (d["time"] < 0.515)].min() / 1e3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("figure")
    ap.add_argument("--column", required=True)
    ap.add_argument("--cells", action="append", default=[])
    ap.add_argument("--strip", action="append", default=[])
    ap.add_argument("work", nargs="+")
    args = ap.parse_args()

    fig, axes = plt.subplots(2, 3, figsize=(15, 8.4))
    ax = axes.flatten()

    # (a) The undrained column: c_u and p_u as in the test.
    phi, M, K_l = 0.1647, 4.41e6 + 2 * 9.56e6, 2.2e9
    rho = (1 - phi) * 2650 + phi * 1000
    c_u = np.sqrt((M + K_l / phi) / rho)
    p_u = 10e3 / (1 + phi * M / K_l)
    t = np.linspace(0, 0.012, 4000)
    phase = (t - 0.995 / c_u) % (4 / c_u)
    exact = np.where((t > 0.995 / c_u) & (phase < 2 / c_u), 2 * p_u, 0)
    ax[0].plot(t * 1e3, exact / p_u, "k-", lw=0.8, label="d'Alembert, c_u = %.0f m/s" % c_u)
    for dt in ("4.0e-06", "1.6e-05", "3.2e-05"):
        csv = os.path.join(args.column, "wave_dt%s" % dt, "probes.csv")
        if os.path.exists(csv):
            d = np.genfromtxt(csv, delimiter=",", names=True)
            ax[0].plot(d["time"] * 1e3, d["z10p"] / p_u, lw=1, label="Frost, dt = %s s" % dt)
    ax[0].set_xlabel("t (ms)")
    ax[0].set_ylabel("p / p_u at the bottom")
    ax[0].set_title("(a) undrained column, 10 kPa on its top at t = 0")
    ax[0].legend(fontsize=7, loc="lower right")

    # (b) The quickstart at P = 1 s around the thaw onset.
    for dt, period, d in runs(args.work[0]):
        w = (d["time"] > 0.49 * period) & (d["time"] < 0.56 * period)
        ax[1].plot((d["time"][w] - 0.5 * period) * 1e3, d["M0p"][w] / 1e3, lw=0.9,
                   label="dt = %.3g s" % dt)
    ax[1].set_xlabel("t - P/2 (ms), P = 1 s")
    ax[1].set_ylabel("p at M0 (kPa)")
    ax[1].set_title("(b) quickstart, linear thermo-elastic, h = 0.5 m")
    ax[1].legend(fontsize=7)

    # (c) Every period at its smallest dt, against t / P.
    for work in args.work:
        r = runs(work)
        if r:
            dt, period, d = r[0]
            w = (d["time"] > 0.49 * period) & (d["time"] < 0.56 * period)
            ax[2].plot(d["time"][w] / period, d["M0p"][w] / 1e3, lw=0.9,
                       label="P = %g s, dt = %.3g s" % (period, dt))
    ax[2].set_xlabel("t / P")
    ax[2].set_ylabel("p at M0 (kPa)")
    ax[2].set_title("(c) inertia weighing 1 / P^2")
    ax[2].legend(fontsize=7)

    # (d) The onset's lowest p and the ringing after it, against dt / P.
    for k, work in enumerate(args.work):
        r = runs(work)
        if not r:
            continue
        period = r[0][1]
        x, low, rms = [], [], []
        for dt, _, d in r:
            t = d["time"] / period
            onset = (t > 0.49) & (t < 0.52)
            after = (t > 0.52) & (t < 0.75)
            x.append(dt / period)
            low.append(-d["M0p"][onset].min() / 1e3)
            rms.append(d["M0p"][after].std() / 1e3)
        color = "C%d" % k
        if max(low) > 0:
            ax[3].loglog([a for a, b in zip(x, low) if b > 0], [b for b in low if b > 0], "o-",
                         color=color, label="P = %g s: onset, -min p" % period)
        if min(low) <= 0:
            ax[3].text(0.03, 0.05 + 0.07 * k, "P = %g s: no suction at the onset" % period,
                       color=color, fontsize=7, transform=ax[3].transAxes)
        ax[3].loglog(x, rms, "s--", color=color, label="P = %g s: after, rms" % period)
    ax[3].set_xlabel("dt / P")
    ax[3].set_ylabel("kPa")
    ax[3].set_title("(d) against the step")
    ax[3].legend(fontsize=7)
    ax[3].grid(True, which="both", lw=0.3)

    # (e), (f) The cell size, at the smallest dt that every --cells run shares.
    by_h = {}
    for work in args.cells:
        for prm in glob.glob(os.path.join(work, "out-h*-dt*.prm")):
            h, dt = re.match(r"out-h(\S+)-dt(\S+)\.prm", os.path.basename(prm)).groups()
            csv = os.path.join(prm[:-4], "probes.csv")
            if os.path.exists(csv):
                by_h.setdefault(float(h), {})[float(dt)] = csv
    strips = []  # (h at the source, dt, probes)
    for work in args.strip:
        for prm in glob.glob(os.path.join(work, "out-h*-dt*.prm")):
            text = open(prm).read()
            levels = re.findall(r"set Maximum level = (\d+)", text)
            h, dt = re.match(r"out-h(\S+)-dt(\S+)\.prm", os.path.basename(prm)).groups()
            csv = os.path.join(prm[:-4], "probes.csv")
            if levels and os.path.exists(csv):
                strips.append((float(h) / 2 ** int(levels[-1]), float(dt),
                               np.genfromtxt(csv, delimiter=",", names=True)))
    strips.sort(key=lambda r: -r[0])
    if strips and not by_h:
        print("plot_thaw_spikes.py: --strip runs are drawn only next to --cells runs; none given",
              file=sys.stderr)
    if by_h:
        common = set.intersection(*(set(v) for v in by_h.values()))
        if not common:
            raise SystemExit("plot_thaw_spikes.py: the --cells runs share no time step")
        dt = min(common)
        hs, low = sorted(by_h), {"M0": [], "M1": [], "M2": []}
        for h in hs:
            d = np.genfromtxt(by_h[h][dt], delimiter=",", names=True)
            w = (d["time"] > 0.49) & (d["time"] < 0.56)
            ax[4].plot((d["time"][w] - 0.5) * 1e3, d["M0p"][w] / 1e3, lw=0.9, label="h = %g m" % h)
            onset = (d["time"] > 0.49) & (d["time"] < 0.515)
            low["M0"].append(onset_at_m0(d))
            for probe in ("M1", "M2"):
                low[probe].append(-d[probe + "p"][onset].min() / 1e3)
        for h_strip, dt_strip, d in strips:
            if dt_strip != dt:
                print("plot_thaw_spikes.py: a --strip run at dt = %g s left out: the --cells runs "
                      "share dt = %g s" % (dt_strip, dt), file=sys.stderr)
                continue
            w = (d["time"] > 0.49) & (d["time"] < 0.56)
            ax[4].plot((d["time"][w] - 0.5) * 1e3, d["M0p"][w] / 1e3, lw=0.9,
                       label="h = %g m next to the source" % h_strip)
        ax[4].set_xlabel("t - P/2 (ms), P = 1 s")
        ax[4].set_ylabel("p at M0 (kPa)")
        ax[4].set_title("(e) quickstart, linear thermo-elastic, dt = %.3g s" % dt)
        ax[4].legend(fontsize=7)
        for probe, v in low.items():
            pos = [(h, x) for h, x in zip(hs, v) if x > 0]
            ax[5].loglog([a for a, _ in pos], [b for _, b in pos], "o-",
                         label=probe + (": while M0 thaws, -min p" if probe == "M0" else
                                        ": 0.49-0.515 s, -min p"))
        local = [(h_strip, onset_at_m0(d)) for h_strip, dt_strip, d in strips if dt_strip == dt]
        if local:
            ax[5].loglog([a for a, _ in local], [b for _, b in local], "D", color="C0", mfc="none",
                         ms=8, label="M0, grid refined next to the source")
        h = np.array(sorted(set(hs) | {a for a, _ in local}))
        ax[5].loglog(h, low["M0"][-1] * h / hs[-1], "k:", lw=0.8, label="slope 1")
        ax[5].set_xlabel("h (m; next to the source for the refined grids)")
        ax[5].set_ylabel("kPa")
        ax[5].set_title("(f) the onset against the cell size")
        ax[5].legend(fontsize=7)
        ax[5].grid(True, which="both", lw=0.3)
    else:
        ax[4].axis("off")
        ax[5].axis("off")

    fig.tight_layout()
    fig.savefig(args.figure, dpi=110)
    print("wrote", args.figure)


if __name__ == "__main__":
    main()
