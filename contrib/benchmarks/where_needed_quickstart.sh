#!/bin/bash
# 'DEM RVE where needed' against 'DEM RVE' on the quickstart (examples/quickstart, one
# freeze-thaw cycle): runs the all-DEM reference and each variant of the promotion criteria into
# output-where_needed/NAME and prints a markdown table: the largest S0 heave deviation over the
# largest heave, the mean and largest M0 and M1 pore-pressure deviations (kPa), the RVE steps
# (DEM work) against the reference, and the points promoted by the end.
#   contrib/benchmarks/where_needed_quickstart.sh [BUILD_DIR]     (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
frost=$(cd "${1:-$root/build}" && pwd)/frost
out=$root/output-where_needed
mkdir -p "$out"
cd "$root/examples/quickstart"
declare -A variants=(
  [reference]=""
  [sc0.01_d0.5]="set Ice saturation = 0.01\n    set Neighbourhood distance = 0.5"
  [sc0.01_d0]="set Ice saturation = 0.01\n    set Neighbourhood distance = 0"
  [sc0.01_d1]="set Ice saturation = 0.01\n    set Neighbourhood distance = 1"
  [sc0.05_d0.5]="set Ice saturation = 0.05\n    set Neighbourhood distance = 0.5"
  [sc0_d0.5]="set Ice saturation = 0\n    set Neighbourhood distance = 0.5"
)
names=(reference sc0_d0.5 sc0.01_d0.5 sc0.01_d0 sc0.01_d1 sc0.05_d0.5)
for name in "${names[@]}"; do
  prm=$out/$name.prm
  {
    echo "include quickstart.prm"
    if [ "$name" != reference ]; then
      printf 'subsection Material\n  set Effective stress model = DEM RVE where needed\nend\n'
      printf 'subsection DEM RVE\n  subsection Where needed\n    set Criteria = ice saturation\n    %b\n  end\nend\n' "${variants[$name]}"
    fi
    printf 'subsection Output\n  set Directory = %s/%s\n  set Progress = false\nend\n' "$out" "$name"
  } > "$prm"
  "$frost" "$prm" > "$out/$name.log" 2>&1
done
/usr/bin/python3 - "$out" "${names[@]}" <<'PY'
import re, sys
import numpy as np
out, names = sys.argv[1], sys.argv[2:]
def load(name):
    return np.genfromtxt(f"{out}/{name}/probes.csv", delimiter=",", names=True, deletechars="")
def steps(name):
    m = re.search(r"RVEs: (\d+) \(\d+ failed\), (\d+) DEM steps", open(f"{out}/{name}.log").read())
    return int(m.group(2))
ref = load("reference")
print("| variant | S0 heave: largest deviation / largest heave | M0 p: mean / largest deviation (kPa) | M1 p: mean / largest (kPa) | RVE steps (of the reference) | points with an RVE at t = 1 s |")
print("|---|---|---|---|---|---|")
for name in names[1:]:
    run = load(name)
    du = np.max(np.abs(run["S0:uy"] - ref["S0:uy"])) / np.max(np.abs(ref["S0:uy"]))
    p0 = np.abs(run["M0:p"] - ref["M0:p"]) / 1e3
    p1 = np.abs(run["M1:p"] - ref["M1:p"]) / 1e3
    r = np.genfromtxt(f"{out}/{name}/rves.csv", delimiter=",", names=True)
    print(f"| {name} | {100 * du:.2f}% | {p0.mean():.1f} / {p0.max():.1f} | {p1.mean():.1f} / {p1.max():.1f} | {steps(name):.4g} ({steps(name) / steps('reference'):.2f}) | {int(r['rves'][-1])} of {int(r['points'][-1])} |")
PY
