#!/bin/bash
# Cost of 'Grid/Rank-independent results': the cyclic thermal MPM scene (examples/cyclic_thermal/
# mpm.prm, 60 x 45 cells, 10,800 points, heat + Darcy + mechanics) for 0.5 s (1,100 steps), on
# one and on two ranks, with the option on and off. Prints the wall time of each run, its
# "particle to grid", "grid to particles", "PPE assembly" and "PPE solve" sections (before
# issue 17 the transfers were one section, "transfers"), and the deviation of the probes between
# the rank counts (doc/design_decisions.md, "Rank-independent results").
# usage: contrib/benchmarks/rank_independence_cost.sh [FROST_EXECUTABLE]  (from the source dir)
set -e
frost=$(realpath "${1:-build/frost}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd examples/cyclic_thermal
for on in true false; do
  for n in 1 2; do
    dir="$work/$on-$n"
    cat mpm.prm > "$dir.prm"
    cat >> "$dir.prm" <<PRM
subsection Grid
  set Rank-independent results = $on
end
subsection Simulation control
  set End time = 0.5
end
subsection Output
  set Directory = $dir
  set Output interval = 0
  set Progress = false
  set Snapshot times =
end
PRM
    start=$(date +%s.%N)
    mpirun -np $n "$frost" "$dir.prm" > "$dir.log"
    end=$(date +%s.%N)
    printf "rank-independent %-5s ranks %d: wall %6.1f s;" $on $n "$(echo "$end - $start" | bc)"
    grep -E "^\| (particle to grid|grid to particles|PPE assembly|PPE solve) " "$dir.log" |
      awk -F'|' '{gsub(/ +/," ",$2); gsub(/ /,"",$4); printf " %s %s", $2, $4}'
    grep -o "[0-9.]* CG iterations per solve" "$dir.log" | sed 's/^/;/' | tr -d '\n'
    echo
  done
  /usr/bin/python3 - "$work/$on-1/probes.csv" "$work/$on-2/probes.csv" <<'PY'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
worst = 0.0
for f in a[0]:
    scale = max(abs(float(r[f])) for r in a)
    if scale > 0:
        worst = max(worst, max(abs(float(x[f]) - float(y[f])) / scale for x, y in zip(a, b)))
print("  probes, 1 against 2 ranks: largest deviation / largest value %.2e, files %s" %
      (worst, "identical" if open(sys.argv[1]).read() == open(sys.argv[2]).read() else "differ"))
PY
done
