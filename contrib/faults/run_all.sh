#!/usr/bin/env bash
# Every fault campaign of doc/extremes.md, one after the other, each printing its table:
#   kill_restart.py  20 kills -9 of a reduced freeze-thaw run (the quickstart), restarted each time
#                    from the last checkpoint; the final probes.csv bitwise that of a run without
#                    (on 1 rank, and with --ranks 2 under mpirun)
#   full_disk.py     a disk that fills while a checkpoint (or a result) is written (needs a tmpfs)
#   mutate.py        1000 mutations each of a parameter file, a packing file and a checkpoint
# Takes about 27 minutes on 2 cores. Exit status 0 if every campaign passed (a full-disk campaign
# that cannot mount its tmpfs is reported as skipped).
#
#   contrib/faults/run_all.sh [BUILD_DIR] [N_MUTATIONS]
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${1:-$here/../../build}
n=${2:-1000}
frost="$build/frost"
[ -x "$frost" ] || { echo "run_all.sh: $frost not found (build first)" >&2; exit 1; }
status=0
run() {
  echo "== $*"
  "$@"
  local rc=$?
  if [ $rc -eq 77 ]; then echo "(skipped)"; elif [ $rc -ne 0 ]; then status=1; fi
  echo
}
run "$here/kill_restart.py" "$frost" -n 20 --seed 1
run "$here/kill_restart.py" "$frost" -n 20 --seed 1 --ranks 2 --work /tmp/frost-kill-campaign-2
run "$here/full_disk.py" "$frost"
for kind in prm packing checkpoint; do
  run "$here/mutate.py" "$frost" --kind "$kind" -n "$n" --seed 1
done
exit $status
