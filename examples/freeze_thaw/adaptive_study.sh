#!/bin/bash
# The first cycle (t <= END, default 1 s) of the Sec. 7 scene with its DEM RVEs on adaptive grids
# against the uniform 0.2 m grid on the same 12 m x 9.6 m domain (medium.prm with 60 x 48 cells),
# one after the other, each under /usr/bin/time, into output-study-adaptive/NAME. Then prints a
# markdown table of the S0 heave, the pore pressure at M0 and M1, the front (the outer edge of
# S_c >= 1/2 at y = 6 m) and the cells, points, RVEs, wall time and peak memory of the runs.
# Every adaptive run is adaptive_medium.prm's scene; all but local_thawed start from the grid
# that file had first, 'adaptive': 0.4 m cells (30 x 24) refined once, to 0.2 m, by the S_c band
# 0.02-0.98, a temperature change above 2 C/m across a cell and the surface region
# 8.4 < y < 9.2, without merging. On it: 'merging' narrows the band to 0.02-0.6 (the front, not
# the frozen zone) and sets 'Merge points' (the points of coarsened cells merge, keeping one
# RVE); 'narrow' is that with the temperature-gradient threshold raised from 2 to 5 C/m; 'front'
# refines by the narrowed band and the surface region only (no temperature gradient), with
# merging. 'fine' refines one level further, to 0.1 m cells where the indicators ask (Maximum
# level = 2, two initial cycles), at dt = 1e-4 s (half the explicit limit of 0.1 m cells, as
# 2e-4 s is of 0.2 m cells) and every 100 steps (the same 0.01 s between adaptations);
# 'adaptive_dt' is 'adaptive' at that time step, so that 'fine' against it shows the cell size
# alone (each RVE takes one DEM step per MPM step, so the time step changes the RVEs' loading
# rate too). 'deep' starts from 0.8 m cells (15 x 12) and refines two levels, to the same 0.2 m,
# so that the far field has a quarter of the points; its surface region is 7.9 < y < 9.3, which
# holds the centres of the 0.8 m cells 8.0-8.8 and 8.8-9.6 (the region tests a cell's centre:
# the 0.4 m cells' region has them on its edges); 'deep_merging' is that with the narrowed band
# and merging, as 'merging'. 'local' and 'local_merging' are 'deep' and 'deep_merging' with the
# surface strip held at 0.2 m within 3.2 m of the source only and at 0.4 m beyond (the level
# function (y > 7.9 & y < 9.3) * (1 + (x < 3.3)) in place of the region): 0.4 m cells still put
# the ground surface at y = 9 (0.8 m cells would put it at 8.8 m), and the probes S0 and S1 stay
# in 0.2 m cells. 'local_thawed' is adaptive_medium.prm as it is now: 'local' with 'Merge points'
# and the full band, so that only the soil that has thawed again (S_c below 0.02) coarsens and
# merges; 'local_thawed_lean' is that with the strip at 0.2 m for x < 1.6 m only (S0 and S1) and
# the gradient threshold raised to 5 C/m, so that thawed soil whose temperature still changes
# coarsens as well.
#   [FROST=path/to/frost] ./adaptive_study.sh [END [RUN ...]]
# RUN: uniform, adaptive, merging, narrow, front, fine, adaptive_dt, deep, deep_merging, local,
# local_merging, local_thawed, local_thawed_lean; by
# default uniform and adaptive.
# A run whose log already says "Finished" is not run again (delete its directory to redo it).
set -euo pipefail
cd "$(dirname "$0")"
end=${1:-1}
shift || true
frost=${FROST:-../../build/frost}
study=output-study-adaptive
mkdir -p "$study"
runs=("$@")
[ ${#runs[@]} -gt 0 ] || runs=(uniform adaptive)
# adaptive_medium.prm's first grid, under every adaptive run but local_thawed (the file's grid now).
grid04="subsection Grid\n  set Cells = 30, 24\n  subsection Adaptive refinement\n    set Indicators = ice saturation band, temperature gradient, region\n    set Region = y > 8.4 & y < 9.2\n    set Maximum level = 1\n    set Initial cycles = 1\n    set Merge points = false\n  end\nend\n"
common="subsection Simulation control\n  set End time = $end\nend\nsubsection Checkpoint\n  set Interval = 0\nend\n"
# refine [CELLS] ENTRIES: a Grid subsection setting 'Cells' (if given) and the adaptive entries.
refine() {
  local cells=""
  [ $# -lt 2 ] || { cells="  set Cells = $1\n"; shift; }
  printf '%s' "subsection Grid\n${cells}  subsection Adaptive refinement\n$1  end\nend\n"
}
dt4="subsection Simulation control\n  set Time step = 1e-4\nend\n"
narrowed="    set Ice saturation band = 0.02, 0.6\n    set Merge points = true\n"
two_levels="    set Maximum level = 2\n    set Initial cycles = 2\n"
deep_region="    set Region = y > 7.9 & y < 9.3\n$two_levels"
strip="    set Indicators = ice saturation band, temperature gradient, level function\n    set Level function = (y > 7.9 & y < 9.3) * (1 + (x < 3.3))\n$two_levels"
for name in "${runs[@]}"; do
  case $name in
    uniform) base=medium.prm; extra="subsection Grid\n  set Upper corner = 12, 9.6\n  set Cells = 60, 48\nend\n" ;;
    adaptive) base=adaptive_medium.prm; extra="${grid04}" ;;
    merging) base=adaptive_medium.prm; extra="${grid04}$(refine "$narrowed")" ;;
    narrow) base=adaptive_medium.prm; extra="${grid04}$(refine "    set Ice saturation band = 0.02, 0.6\n    set Temperature gradient = 5\n    set Merge points = true\n")" ;;
    front) base=adaptive_medium.prm; extra="${grid04}$(refine "    set Indicators = ice saturation band, region\n$narrowed")" ;;
    fine) base=adaptive_medium.prm; extra="${grid04}${dt4}$(refine "${two_levels}    set Interval = 100\n")" ;;
    adaptive_dt) base=adaptive_medium.prm; extra="${grid04}${dt4}$(refine "    set Interval = 100\n")" ;;
    deep) base=adaptive_medium.prm; extra="${grid04}$(refine "15, 12" "$deep_region")" ;;
    deep_merging) base=adaptive_medium.prm; extra="${grid04}$(refine "15, 12" "$deep_region$narrowed")" ;;
    local) base=adaptive_medium.prm; extra="${grid04}$(refine "15, 12" "$strip")" ;;
    local_merging) base=adaptive_medium.prm; extra="${grid04}$(refine "15, 12" "$strip$narrowed")" ;;
    local_thawed) base=adaptive_medium.prm; extra="" ;;
    local_thawed_lean) base=adaptive_medium.prm; extra="${grid04}$(refine "15, 12" "${strip/x < 3.3/x < 1.7}    set Temperature gradient = 5\n    set Merge points = true\n")" ;;
    *) echo "adaptive_study.sh: unknown run '$name' (allowed: uniform, adaptive, merging, narrow, front, fine, adaptive_dt, deep, deep_merging, local, local_merging, local_thawed, local_thawed_lean)" >&2; exit 2 ;;
  esac
  if [ -f "$study/$name.log" ] && grep -q "^Finished" "$study/$name.log"; then
    continue
  fi
  printf 'include %s\n%b%b' "$base" "$extra" "$common" > "$study/$name.prm"
  printf 'subsection Output\n  set Directory = %s/%s\n  set Progress = false\n  set Snapshot times = 0.25, 0.5, %s\nend\n' \
    "$study" "$name" "$end" >> "$study/$name.prm"
  # A run that stops (an RVE failure, say) is reported and the others still run and are tabled.
  /usr/bin/time -f "wall %e s, peak memory %M kB" $frost "$study/$name.prm" > "$study/$name.log" 2>&1 ||
    echo "adaptive_study.sh: run '$name' did not finish (see $study/$name.log)" >&2
done
/usr/bin/python3 - "$study" "$end" <<'PY'
import re
import sys
import numpy as np
study, end = sys.argv[1], float(sys.argv[2])
def probes(name):
    return np.genfromtxt(f"{study}/{name}/probes.csv", delimiter=",", names=True, deletechars="")
def at(p, column, t):
    return float(np.interp(t, p["time"], p[column]))
def front(name, t):
    try:
        d = np.genfromtxt(f"{study}/{name}/particles_t={t:g}.csv", delimiter=",", names=True)
    except OSError:
        return float("nan")
    row = (abs(d["y"] - 6) < 0.2) & (1 - d["Sl"] >= 0.5)
    return float(d["x"][row].max()) if row.any() else 0.0
def report(name, pattern):
    m = re.search(pattern, open(f"{study}/{name}.log").read())
    return m.groups() if m else None
import os
runs = [n for n in ("uniform", "adaptive", "merging", "narrow", "front", "fine", "adaptive_dt", "deep", "deep_merging", "local", "local_merging", "local_thawed", "local_thawed_lean") if os.path.exists(f"{study}/{n}/probes.csv")]
p = {n: probes(n) for n in runs}
print("| t (s) | S0 heave (mm) | M0 p (kPa) | M1 p (kPa) | front at y = 6 m (m) |")
print("|---|---|---|---|---|")
for t in (0.1, 0.25, 0.45, 0.5, 0.75, 1.0):
    if t > end + 1e-9:
        continue
    cells = [" / ".join(f"{f(n):.{k}f}" for n in runs) for f, k in (
        (lambda n: 1e3 * at(p[n], "S0:uy", t), 2),
        (lambda n: 1e-3 * at(p[n], "M0:p", t), 1),
        (lambda n: 1e-3 * at(p[n], "M1:p", t), 1),
        (lambda n: front(n, t) if t in (0.25, 0.5, end) else float("nan"), 2))]
    print(f"| {t:g} | " + " | ".join(cells) + " |")
print("(" + " / ".join(runs) + ")")
print()
print("| run | cells | points | RVEs | wall, peak memory |")
print("|---|---|---|---|---|")
for n in runs:
    log = open(f"{study}/{n}.log").read()
    adaptive = report(n, r"Adaptive refinement: (\d+) adaptations; now (\d+) cells \(at most (\d+)\) to level \d+, (\d+) points \(at most (\d+)\)")
    rves = report(n, r"RVEs: (\d+) \(")
    time = report(n, r"wall ([\d.]+) s, peak memory (\d+) kB")
    if adaptive:
        cells = f"{adaptive[1]} at the end, at most {adaptive[2]} ({adaptive[0]} adaptations)"
        points = f"{adaptive[3]} at the end, at most {adaptive[4]}"
    else:
        c = report(n, r"Grid: (\d+) cells")
        cells = c[0] if c else "-"
        pts = report(n, r"material points: (\d+)")
        points = pts[0] if pts else "-"
    print(f"| {n} | {cells} | {points} | {rves[0] if rves else '-'} | "
          f"{float(time[0]):.0f} s, {int(time[1]) / 1024:.0f} MB |" if time else "| - |")
PY
