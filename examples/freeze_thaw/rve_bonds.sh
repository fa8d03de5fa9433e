#!/bin/bash
# Does Eq. 45's ice volume in the grains, f, decide whether the bond strength matters? One RVE of
# the scene (420 grains, Table 3's contact and bond laws, under 100 kPa) is frozen to S_c = 0.5
# and thawed back to 0 in the RVE laboratory, for f = 0.083 (the examples) and f = 1 (Eq. 45 as
# printed), weak and strong bonds (Delta C^max = 25 and 100 MPa), at constant pressure (the RVE
# heaves) and at constant volume (a fixed cell). Prints a markdown table of the heave, the stress
# and the bonds broken while freezing and while thawing. About 20 s in all.
#   ./rve_bonds.sh
set -euo pipefail
cd "$(dirname "$0")"
frost=../../build/frost
out=output-rve_bonds
mkdir -p $out
for f in 0.083 1; do
  for c in 25e6 100e6; do
    for condition in "constant pressure" "constant volume"; do
      name=f_${f}-C_${c}-${condition// /_}
      cat > $out/$name.prm <<EOF
set Scene = rve laboratory
subsection RVE laboratory
  set Test                = none
  set Ice saturation      = 0.5
  set Freezing increments = 500
  set Freezing condition  = $condition
  set Confining pressure  = 1e5
  set Thaw                = true
  set Output every        = 10
  set Snapshots           = false
end
subsection DEM RVE
  subsection Contact
    set Young's modulus                     = 6e8
    set Additional frozen modulus           = 3e9
    set Phi shape                           = 2
    set Normal bond strength                = 2e5
    set Tangential bond strength            = 2e5
    set Additional normal bond strength     = $c
    set Additional tangential bond strength = $c
    set Ice volume in the grains            = $f
  end
  subsection Increment
    set DEM steps per increment = 4
    set Relaxation steps        = 4
  end
  subsection Packing
    set Number of grains = 420
  end
end
subsection Output
  set Directory     = $out/$name
  set Overwrite     = true
  set Progress      = false
  set Timer summary = false
end
EOF
      $frost $out/$name.prm > $out/$name.log
    done
  done
done
/usr/bin/python3 - $out <<'PY'
import csv, glob, os, sys
print("| f | Delta C^max | freezing | eps_v at S_c = 0.5 | mean stress at S_c = 0.5 (kPa) | eps_v after the thaw "
      "| bonds formed | broken while freezing: tension / shear | broken while thawing: tension / shear |")
print("|---|---|---|---|---|---|---|---|---|")
for d in sorted(d for d in glob.glob(sys.argv[1] + "/*") if os.path.isdir(d)):
    f, c, condition = os.path.basename(d).split("-")
    rows = list(csv.DictReader(open(d + "/rve_test.csv")))
    frozen = [r for r in rows if r["stage"] == "freezing"][-1]
    thawed = [r for r in rows if r["stage"] == "thawing"][-1]
    v = lambda r, k: float(r[k])
    tension = v(thawed, "broken_tension") - v(frozen, "broken_tension")
    shear = v(thawed, "broken_shear") - v(frozen, "broken_shear")
    print(f"| {f[2:]} | {float(c[2:]) / 1e6:g} MPa | {condition.replace('_', ' ')} "
          f"| {100 * v(frozen, 'eps_v'):.2f}% | {v(frozen, 'sigma_v') / 1e3:.0f} "
          f"| {100 * v(thawed, 'eps_v'):.2f}% | {v(thawed, 'formed'):.0f} "
          f"| {v(frozen, 'broken_tension'):.0f} / {v(frozen, 'broken_shear'):.0f} "
          f"| {tension:.0f} / {shear:.0f} |")
PY
