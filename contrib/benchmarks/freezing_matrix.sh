#!/usr/bin/env bash
# The verification matrix of the heat step with phase change (doc/mpm.md): every physical case
# (step cooling from exactly 0 C, from 1e-6 C, from +2 C and from a partly frozen -0.5 C; a frozen
# column thawed; a sinusoidal top) with every numerical variant (APIC, FLIP and PIC transfers;
# GIMP and standard shape functions; 1 and 5 columns of cells), at 0.2 m cells and dt = 1e-4 s,
# each against the independent enthalpy reference: at 0.04 m (225 cells; converged to 0.002 C in
# cooling, doc/mpm.md), and for the thaw at 0.01 m (900 cells: 225 cells are 0.083 C off a run at
# 1800 cells at t = 0.05 s there, 900 cells 0.0028 C). One line per run: the largest temperature
# error over the points from t = 0.05 s on, and the largest distance between the fronts
# (S_l = 1/2). CASES=name,name... runs only those cases, VARIANTS=name,name... only those variants.
# The variant APIC_GIMP_front2 refines the 0.2 m cells two levels along the front (the S_c band
# 0.05-0.9 and |grad T| > 2 C/m, 'Merge points'), at dt = 2.5e-5 s (0.05 m cells need it).
#
#   contrib/benchmarks/freezing_matrix.sh [BUILD_DIR] [extra key=value for every run]
set -euo pipefail
build=${1:-build}
shift || true
bin="$build/freezing_verification"
[ -x "$bin" ] || { echo "freezing_matrix: $bin not found (build first)" >&2; exit 1; }

cases=(
  "cool_from_0|reference_cells=225 T0=0 top=-5 times=0.05,0.1,0.2,0.5"
  "cool_from_1e-6|reference_cells=225 T0=1e-6 top=-5 times=0.05,0.1,0.2,0.5"
  "cool_from_+2|reference_cells=225 T0=2 top=-5 times=0.05,0.1,0.2,0.5"
  "cool_from_-0.5|reference_cells=225 T0=-0.5 top=-5 times=0.05,0.1,0.2,0.5"
  "thaw_from_-5|reference_cells=900 T0=-5 top=5 times=0.05,0.1,0.2,0.5"
  "sine_top|reference_cells=225 T0=0 top=-5 sine=1 times=0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4,0.45,0.5,0.55,0.6,0.65,0.7,0.75,0.8,0.85,0.9,0.95,1"
)
variants=(
  "APIC_GIMP_1col|transfer=APIC shape=GIMP columns=1"
  "APIC_GIMP_5col|transfer=APIC shape=GIMP columns=5"
  "FLIP_GIMP_1col|transfer=FLIP shape=GIMP columns=1"
  "PIC_GIMP_1col|transfer=PIC shape=GIMP columns=1"
  "APIC_std_1col|transfer=APIC shape=standard columns=1"
  "FLIP_std_1col|transfer=FLIP shape=standard columns=1"
  "APIC_GIMP_front2|transfer=APIC shape=GIMP columns=1 dt=2.5e-5 levels=2 band=0.05,0.9 gradient=2 merge=1"
)
# Refuse a name in CASES or VARIANTS that names no case or variant.
check_names() { # kind selection entries...
  local kind=$1 selection=$2 name entry known
  local -a names
  shift 2
  [ -n "$selection" ] || return 0
  known=$(for entry in "$@"; do printf '%s ' "${entry%%|*}"; done)
  IFS=, read -r -a names <<< "$selection"
  for name in "${names[@]}"; do
    if [[ " $known" != *" $name "* ]]; then
      echo "freezing_matrix: unknown $kind '$name'; known: $known" >&2
      exit 1
    fi
  done
}
check_names case "${CASES:-}" "${cases[@]}"
check_names variant "${VARIANTS:-}" "${variants[@]}"
printf '%-16s %-16s %12s %14s\n' case variant "max|dT| (C)" "max|dfront| (m)"
for c in "${cases[@]}"; do
  if [ -n "${CASES:-}" ] && [[ ",$CASES," != *",${c%%|*},"* ]]; then continue; fi
  for v in "${variants[@]}"; do
    if [ -n "${VARIANTS:-}" ] && [[ ",$VARIANTS," != *",${v%%|*},"* ]]; then continue; fi
    # shellcheck disable=SC2086
    out=$("$bin" ${c#*|} ${v#*|} "$@")
    echo "$out" | awk -v c="${c%%|*}" -v v="${v%%|*}" '
      /^#/ { next }
      { if ($1 >= 0.05 - 1e-12) {
          if ($2 > e) e = $2
          if (($3 ~ /nan/) != ($4 ~ /nan/)) d = 99   # a front in one solution only
          else if ($3 ~ /nan/) d = 0
          else { d = $3 - $4; if (d < 0) d = -d }
          if (d > f) f = d } }
      END { printf "%-16s %-16s %12.4f %14.4f\n", c, v, e, f }'
  done
done
