#!/usr/bin/env bash
# Iterations and time per step of FCM-LUB for the seed's sheared suspensions (Table 6): phi = 0.3
# (N = 4337, a = 0.16, 128^3) and phi = 0.4 (N = 1458, a = 0.2532, 96^3), L = 2 pi, exponential contact
# tau = 100, F_ref tau = 6 pi mu gammadot a^2, dt = 2e-3, at PCG tolerances 1e-3 and 1e-4.
#   bench/sheared/run.sh [steps] [ranks]      writes doc/bench/sheared_<phi>_tol<t>_np<r>.log
# environment: FCM_LMP (the lmp to run, default build/lmp), FCM_BENCH_OUT (where the logs go, doc/bench)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root="$here/../.."
steps=${1:-10}
np=${2:-1}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
lmp=${FCM_LMP:-$root/build/lmp}
out=${FCM_BENCH_OUT:-$root/doc/bench}
work=$(mktemp -d)
python3 "$root/tools/make_suspension.py" 4337 0.16 6.283185307179586 "$work/phi03.data" --triclinic
python3 "$root/tools/make_suspension.py" 1458 0.2532 6.283185307179586 "$work/phi04.data" --triclinic
for tol in 1e-3 1e-4; do
  sed "s/tol 1e-4/tol $tol/" "$here/in.sheared" > "$work/in.sheared"
  for case in "03 0.16 128" "04 0.2532 96"; do
    set -- $case
    mpirun -np "$np" "$lmp" -in "$work/in.sheared" -var data "$work/phi$1.data" -var a "$2" \
      -var grid "$3" -var steps "$steps" -screen none -log "$out/sheared_0.${1#0}_tol${tol}_np${np}.log"
  done
done
rm -rf "$work"
