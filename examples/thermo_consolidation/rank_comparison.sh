#!/bin/bash
# case1_dem.prm with one 100-grain packing (0.5 s stage, then 0.1 s), on one and on two MPI ranks, the PPE solved
# to 1e-12: the largest deviation of the probe values by time window (doc/coupling.md,
# "Distribution over MPI ranks").
# usage: rank_comparison.sh [FROST_EXECUTABLE]
set -e
frost=${1:-../../build/frost}
here=$(dirname "$0")
mkdir -p output-ranks
for n in 1 2; do
  sed -e "s/set End time   = 1/set End time   = 0.1/" \
      -e "s#output-case1_dem#output-ranks/run$n#" \
      -e "s/set Output interval = 0.1/set Output interval = 0\n  set Probe interval = 1e-3/" \
      -e "/Snapshot times/d" \
      -e "s/  set Liquid velocity = bottom/  set Solver tolerance = 1e-12\n  set Liquid velocity = bottom/" \
      -e "s/    set Number of packings = 3/    set Number of packings = 1\n    set Number of grains = 100/" \
      "$here/case1_dem.prm" > "output-ranks/run$n.prm"
done
"$frost" output-ranks/run1.prm > output-ranks/run1.log
mpirun -np 2 "$frost" output-ranks/run2.prm > output-ranks/run2.log
/usr/bin/python3 - <<'PY'
import csv
a = list(csv.DictReader(open("output-ranks/run1/probes.csv")))
b = list(csv.DictReader(open("output-ranks/run2/probes.csv")))
fields = [f for f in a[0] if f != "time"]
scale = {f: max(abs(float(r[f])) for r in a) for f in fields}
for t0, t1 in [(0, 1e-4), (1e-4, 0.0201), (0.0201, 0.0501), (0.0501, 0.11)]:
    worst, where = 0.0, ""
    for x, y in zip(a, b):
        if t0 <= float(x["time"]) < t1:
            for f in fields:
                if scale[f] > 0:
                    d = abs(float(x[f]) - float(y[f])) / scale[f]
                    if d > worst:
                        worst, where = d, f
    print("t in [%g, %g): largest relative deviation %.2e (%s)" % (t0, t1, worst, where))
PY
for f in probes.csv rves.csv; do
  if cmp -s "output-ranks/run1/$f" "output-ranks/run2/$f"; then
    echo "$f: byte-identical on 1 and 2 ranks"
  else
    echo "$f: differs between 1 and 2 ranks"
  fi
done
