#!/usr/bin/env bash
# PCG tolerance against velocity error and cost in a developed sheared suspension (seed section 5.3: "the
# tolerance 1e-3 - 1e-4 ensures that the error of the particle velocity is O(1e-3 - 1e-4)", 7-8
# iterations a step). From one restart file of examples/sheared_suspension, `steps` steps at each
# tolerance; the velocities are compared with those of tolerance 1e-8 (the reference): after the first
# step (one solve from the same state and warm start) and after the last (the trajectories apart).
#   bench/sheared/tolerance.sh RESTART [a] [grid] [ranks] [steps]   -> doc/bench/tolerance_<restart>.txt
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
restart=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
a=${2:-0.16}
grid=${3:-128}
np=${4:-2}
steps=${5:-10}
out="$root/doc/bench/tolerance_$(basename "$restart" .restart).txt"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
cd "$work"
for tol in 1e-8 1e-2 4e-3 1e-3 4e-4 1e-4; do
  mpirun -np "$np" "${FCM_LMP:-$root/build/lmp}" -in "$here/in.tolerance" -var restart "$restart" -var a "$a" \
    -var grid "$grid" -var tol "$tol" -var steps "$steps" -screen none -log "log.$tol"
done
/usr/bin/python3 "$here/tolerance_report.py" --a "$a" --ranks "$np" --restart "$(basename "$restart")" \
  1e-8 1e-2 4e-3 1e-3 4e-4 1e-4 > "$out"
cat "$out"
rm -rf "$work"
