#!/usr/bin/env bash
# Convergence of the heat step with phase change (doc/mpm.md): the column step-cooled from 0 C
# (APIC, GIMP, 1 column) against the independent enthalpy reference at 0.02 m (450 cells), and
# the Stefan problem (steep SFCC: P0 = 1e3 Pa, lambda = 0.9, from +2 C) against Neumann's
# solution.
# - space: cells of 0.4, 0.2, 0.1 and 0.05 m at dt = 6.25e-6 s (time error negligible);
# - time: 0.2 m cells at dt = 2.5e-4 (0.9 of the limit), 1e-4, 5e-5, 2.5e-5 and 1.25e-5 s;
# - thaw: the column frozen at -5 C with its top at +5 C, the same cells and dt, against the
#   reference at 0.01 m (900 cells: at 450 it is not converged early in the thaw), from 0.05 s.
# Writes CSV lines (study, h, dt, t, max |T - T_ref|, front, reference front, Neumann front) to
# stdout; plot_freezing_convergence.py draws them.
#
#   contrib/benchmarks/freezing_convergence.sh [BUILD_DIR] > convergence.csv
set -euo pipefail
bin="${1:-build}/freezing_verification"
[ -x "$bin" ] || { echo "freezing_convergence: $bin not found (build first)" >&2; exit 1; }
echo "study,h,dt,t,max_error,front,front_reference,front_neumann"
run() { # study h dt extra... (key=value pairs after the defaults: the binary takes the last)
  local study=$1 h=$2 dt=$3
  shift 3
  "$bin" reference_cells=450 h="$h" dt="$dt" times=0.1,0.2,0.5 "$@" |
    awk -v s="$study" -v h="$h" -v dt="$dt" '!/^#/ { printf "%s,%s,%s,%s,%s,%s,%s,%s\n", s, h, dt, $1, $2, $3, $4, (NF >= 9 ? $9 : "") }'
}
for h in 0.4 0.2 0.1 0.05; do run space "$h" 6.25e-6; done
for dt in 2.5e-4 1e-4 5e-5 2.5e-5 1.25e-5; do run time 0.2 "$dt"; done
for h in 0.4 0.2 0.1 0.05; do
  run stefan "$h" 6.25e-6 P0=1e3 lambda=0.9 T0=2 top=-5 neumann=1
done
for h in 0.4 0.2 0.1 0.05; do
  run thaw "$h" 6.25e-6 T0=-5 top=5 reference_cells=900 times=0.05,0.1,0.2,0.5
done
