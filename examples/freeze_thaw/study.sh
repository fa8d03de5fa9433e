#!/bin/bash
# Speed against accuracy for the freeze-thaw scene, over the freezing half of the first cycle
# (t <= END, default 0.5 s): each variant changes one setting of CASE.prm (CASE = medium unless
# set in the environment) and runs into output-study-CASE/VARIANT. Its S0 heave and M0 pore
# pressure are compared with the reference run (CASE.prm itself, whose output-CASE/ must exist
# and reach END: run it first). Prints a markdown table: wall time, and the deviation from the
# reference over 0 <= t <= END of S0's heave (largest, over the largest heave) and of M0's pore
# pressure (mean and largest, in kPa: the pressure swings by hundreds of kPa within a few probes,
# so a relative measure would be set by the swings alone).
#   [CASE=weak] ./study.sh [END [VARIANT ...]]     (default: all variants below)
set -euo pipefail
cd "$(dirname "$0")"
end=${1:-0.5}
case=${CASE:-medium}
[ -f "$case.prm" ] || { echo "study.sh: no parameter file $case.prm (CASE is weak, medium or strong)" >&2; exit 1; }
shift || true
frost=../../build/frost
study=output-study-$case
mkdir -p "$study"
rm -f "$study/wall.txt"
declare -A variants=(
  [grains_100]="subsection DEM RVE\n  subsection Packing\n    set Number of grains = 100\n  end\nend"
  [grains_200]="subsection DEM RVE\n  subsection Packing\n    set Number of grains = 200\n  end\nend"
  [points_1]="subsection Material points\n  set Points per cell direction = 1\nend"
  [cells_0.5]="subsection Grid\n  set Upper corner = 12, 9.5\n  set Cells = 24, 19\nend\nsubsection Simulation control\n  set Time step = 5e-4\nend"
  [dt_4e-4]="subsection Simulation control\n  set Time step = 4e-4\nend"
  [dem_steps_2]="subsection DEM RVE\n  subsection Increment\n    set DEM steps per increment = 2\n  end\nend"
  [where_needed]="subsection Material\n  set Effective stress model = DEM RVE where needed\nend"
  [where_needed_1m]="subsection Material\n  set Effective stress model = DEM RVE where needed\nend\nsubsection DEM RVE\n  subsection Where needed\n    set Neighbourhood distance = 1\n  end\nend"
)
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(grains_100 grains_200 points_1 cells_0.5 dt_4e-4 dem_steps_2 where_needed where_needed_1m)
for name in "${names[@]}"; do
  prm=$study/$name.prm
  printf 'include %s.prm\n%b\nsubsection Simulation control\n  set End time = %s\nend\nsubsection Checkpoint\n  set Interval = 0\nend\nsubsection Output\n  set Directory = %s/%s\n  set Progress = false\nend\n' \
    "$case" "${variants[$name]}" "$end" "$study" "$name" > "$prm"
  start=$(date +%s.%N)
  status=completed
  $frost "$prm" > "$study/$name.log" 2>&1 || status=stopped
  echo "$name $(echo "$(date +%s.%N) - $start" | bc) $status" >> "$study/wall.txt"
done
/usr/bin/python3 - "$end" "$case" "$study" <<'PY'
import sys
import numpy as np
end = float(sys.argv[1])
def load(d):
    p = np.genfromtxt(d + "/probes.csv", delimiter=",", names=True, deletechars="")
    return p[p["time"] <= end + 1e-9]
ref = load("output-" + sys.argv[2])
import re
def dem_steps(name):
    # "RVEs: N (F failed), S DEM steps in this run" of the run's summary: the DEM work.
    m = re.search(r"RVEs: \d+ \(\d+ failed\), (\d+) DEM steps", open(sys.argv[3] + "/" + name + ".log").read())
    return int(m.group(1)) if m else 0
print("| variant | wall time (s) | run | S0 heave: largest deviation / largest heave | M0 pore pressure: mean and largest deviation (kPa) | RVE steps |")
print("|---|---|---|---|---|---|")
for line in open(sys.argv[3] + "/wall.txt"):
    name, wall, status = line.split()
    run = load(sys.argv[3] + "/" + name)
    r = ref[ref["time"] <= run["time"][-1] + 1e-9]  # a stopped run: up to where it got
    u = np.interp(r["time"], run["time"], run["S0:uy"])
    p = np.interp(r["time"], run["time"], run["M0:p"])
    du = np.max(np.abs(u - r["S0:uy"])) / np.max(np.abs(ref["S0:uy"]))
    dp = np.abs(p - r["M0:p"]) / 1e3
    what = status if status == "completed" else "stopped at t = %g s" % run["time"][-1]
    print(f"| {name} | {float(wall):.0f} | {what} | {100 * du:.1f}% | {dp.mean():.0f} / {dp.max():.0f} | {dem_steps(name):.3e} |")
PY
