#!/bin/bash
# The MPM step on 1 and on 2 threads (issue 18, item 7). Two scenes:
# - 'medium': examples/freeze_thaw/medium.prm (10,800 points, heat with phase change, hydraulics,
#   mechanics) with a linear thermo-elastic law, so that the MPM is all there is, for 0.15 s
#   (750 steps of 2e-4 s);
# - 'quickstart': examples/quickstart as it is (864 points, 100-grain DEM RVEs), one cycle.
# Each run is repeated REPEATS times (the machine's timings vary by 10-20% between runs) and the
# fastest is kept. Prints a markdown table: threads, wall time, the MPM's share (the timer sections
# outside the DEM), its cost per point and step, and whether probes.csv is byte-identical to the
# run on one thread.
#   contrib/benchmarks/mpm_threads.sh [BUILD_DIR] [REPEATS]     (defaults: build, 3)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
frost=$(cd "${1:-$root/build}" && pwd)/frost
repeats=${2:-3}
out=$root/output-mpm_threads
mkdir -p "$out"
cat > "$out/medium.prm" <<EOF
include $root/examples/freeze_thaw/medium.prm
subsection Simulation control
  set End time = 0.1
end
subsection Material
  set Effective stress model = linear thermo-elastic
end
subsection Output
  set Directory = $out/medium
  set Progress  = false
end
EOF
cat > "$out/quickstart.prm" <<EOF
include $root/examples/quickstart/quickstart.prm
subsection Output
  set Directory = $out/quickstart
  set Progress  = false
end
EOF
echo "| scene | threads | wall (s) | MPM (s) | MPM per point and step (us) | probes as on 1 thread |"
echo "| --- | --- | --- | --- | --- | --- |"
for scene in medium quickstart; do
  for threads in 1 2; do
    best=""
    for ((r = 0; r < repeats; ++r)); do
      (cd "$root/examples/quickstart" &&
        DEAL_II_NUM_THREADS=$threads "$frost" "$out/$scene.prm" > "$out/$scene-$threads-$r.log" 2>&1)
      [ "$threads" = 1 ] && [ "$r" = 0 ] && cp "$out/$scene/probes.csv" "$out/$scene-probes-1.csv"
      same=$(cmp -s "$out/$scene/probes.csv" "$out/$scene-probes-1.csv" && echo yes || echo no)
      line=$(/usr/bin/python3 - "$out/$scene-$threads-$r.log" "$same" <<'PY'
import re, sys
log = open(sys.argv[1]).read()
wall = float(re.search(r"Total wallclock time elapsed since start\s*\|\s*([0-9.]+)s", log).group(1))
steps = int(re.search(r"Finished: (\d+) steps", log).group(1))
points = int(re.search(r"material points: (\d+)", log).group(1))
# The MPM: every section but the outputs and checkpoints, less the DEM and the RVE exchange
# (timed within "stress update").
mpm = 0.0
for name, t in re.findall(r"^\| ([a-zA-Z ()]+?)\s+\|\s+\d+ \|\s+([0-9.]+)s", log, re.M):
    if name in ("output", "checkpoint"):
        continue
    mpm += -float(t) if name.startswith("DEM") or name.startswith("RVE") else float(t)
print(f"{wall:.1f} {mpm:.2f} {1e6 * mpm / (steps * points):.3f} {sys.argv[2]}")
PY
)
      if [ -z "$best" ] || awk -v a="${line%% *}" -v b="${best%% *}" 'BEGIN { exit !(a < b) }'; then
        best=$line
      fi
    done
    read -r wall mpm per same <<< "$best"
    echo "| $scene | $threads | $wall | $mpm | $per | $same |"
  done
done
