#!/usr/bin/env bash
# Runs the biaxial series from the repository root and plots it:
#   examples/rve_biaxial/run_all.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
frost=${1:-build}/frost
rm -rf output_rve_biaxial
"$frost" "$here/prepare.prm"
for f in "$here"/unfrozen.prm "$here"/*_S*.prm; do
  echo "== $(basename "$f")"
  "$frost" "$f" | grep -E "Frozen|Biaxial"
done
/usr/bin/python3 "$here/plot_biaxial.py" output_rve_biaxial
