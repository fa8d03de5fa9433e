#!/bin/bash
# The trade of 'DEM RVE where needed' (issue 18) over the first cycle of medium.prm: each variant
# runs medium.prm to t = 1 s with the model and one change of its criteria, under
# /usr/bin/time -v, into output-front/VARIANT (log: output-front/VARIANT.log); 'dem' is the
# all-DEM reference. Then plot_where_needed_front.py prints the table (DEM work, peak memory and
# wall time against the reference; largest S0 heave deviation over the largest heave; mean and
# largest M0 pore-pressure deviation) and draws the front. Each run takes 10-15 min alone (the
# reference 12-20 min); run them one at a time.
#   ./where_needed_front.sh [VARIANT ...]     (default: all, the reference first)
set -euo pipefail
cd "$(dirname "$0")"
frost=../../build/frost
out=output-front
mkdir -p "$out"
where="subsection Material\n  set Effective stress model = DEM RVE where needed\nend"
declare -A variants=(
  [dem]=""
  [defaults]="$where"
  [neighbourhood_1m]="$where\nsubsection DEM RVE\n  subsection Where needed\n    set Neighbourhood distance = 1\n  end\nend"
  [ice_1e-3]="$where\nsubsection DEM RVE\n  subsection Where needed\n    set Ice saturation = 1e-3\n  end\nend"
  [ice_1e-3_1m]="$where\nsubsection DEM RVE\n  subsection Where needed\n    set Ice saturation = 1e-3\n    set Neighbourhood distance = 1\n  end\nend"
  [no_relaxation]="$where\nsubsection DEM RVE\n  subsection Where needed\n    set Relaxation steps = 0\n  end\nend"
  [softening]="$where\nsubsection DEM RVE\n  subsection Where needed\n    set Softening shear strain = 1e-3\n  end\nend"
  [region_2.5m]="$where\nsubsection DEM RVE\n  subsection Where needed\n    set Criteria = ice saturation, region\n    set Region = x < 2.5\n  end\nend"
  [region_6m]="$where\nsubsection DEM RVE\n  subsection Where needed\n    set Criteria = ice saturation, region\n    set Region = x < 6\n  end\nend"
)
names=("$@")
[ ${#names[@]} -gt 0 ] || names=(dem defaults neighbourhood_1m ice_1e-3 ice_1e-3_1m no_relaxation softening region_2.5m region_6m)
for name in "${names[@]}"; do
  [ -n "${variants[$name]+x}" ] || { echo "where_needed_front.sh: no variant '$name'" >&2; exit 1; }
  prm=$out/$name.prm
  printf 'include medium.prm\n%b\nsubsection Simulation control\n  set End time = 1\nend\nsubsection Checkpoint\n  set Interval = 0\nend\nsubsection Output\n  set Directory = %s/%s\n  set Progress = false\n  set Output interval = 0\n  set Snapshot times = 0.1, 0.25, 0.4, 0.5, 0.75, 0.85, 0.92, 1\nend\n' \
    "${variants[$name]}" "$out" "$name" > "$prm"
  /usr/bin/time -v $frost "$prm" > "$out/$name.log" 2>&1
done
args=()
for name in defaults neighbourhood_1m ice_1e-3 ice_1e-3_1m no_relaxation softening region_2.5m region_6m; do
  [ -f "$out/$name/probes.csv" ] && args+=("$name=$out/$name")
done
/usr/bin/python3 plot_where_needed_front.py "$out/dem" "${args[@]}" --figure "$out/where_needed_front.png"
