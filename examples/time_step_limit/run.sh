#!/bin/sh
# Where does the explicit stress update become unstable? Runs the column (with and without
# hydraulics, GIMP and standard weights) and the 2D block at time steps given as fractions of
# the p-wave scale h sqrt(rho_sc / M) of Eq. 20, and prints the largest displacement of a probe
# near the loaded top: about 1e-5 m when stable, far larger or 'nan' when not.
# usage: examples/time_step_limit/run.sh [FROST_EXECUTABLE]   (from the repository root)
set -e
frost=${1:-build/frost}
here=$(dirname "$0")
work=${TMPDIR:-/tmp}/frost_time_step_limit
mkdir -p "$work"
scale() { /usr/bin/python3 -c "print($1 * $2 * (0.8353 * 2650 / 23.53e6) ** 0.5)"; }
largest() {
  /usr/bin/python3 -c "
import numpy as np
d = np.genfromtxt('$1/probes.csv', delimiter=',', names=True, deletechars='')
u = d['c:uy']
print('%.3e' % (np.max(np.abs(u)) if np.all(np.isfinite(u)) else float('nan')))"
}
for case in "column GIMP true" "column GIMP false" "column standard true" "block GIMP true"; do
  set -- $case
  for f in 0.6 0.7 0.8 0.9 1.0; do
    h=0.02; [ "$1" = block ] && h=0.1
    dt=$(scale "$f" "$h")
    out="$work/$1-$2-$3-$f"
    sed "s|DT|$dt|; s|OUT|$out|; s|SHAPE|$2|; s|HYDRAULICS|$3|" "$here/$1.prm.in" > "$out.prm"
    "$frost" "$out.prm" > /dev/null 2>&1 || true
    echo "$1 shape=$2 hydraulics=$3 dt/(h sqrt(rho_sc/M)) = $f: max |uy| = $(largest "$out")"
  done
done
