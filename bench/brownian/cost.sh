#!/usr/bin/env bash
# A Brownian step against a deterministic one, same case, same machine, one program run each, on 1 rank x
# 1 thread and 1 rank x 2 threads (issue 14's target: at most 1.3x). Writes doc/bench/brownian_cost.txt.
# Run it on a quiet machine.   bench/brownian/cost.sh [steps]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
steps=${1:-40}
lmp=${FCM_LMP:-$root/build/lmp}
out="$root/doc/bench/brownian_cost.txt"
cd "$(mktemp -d)"
{
  echo "# bench/brownian/cost.sh: $steps steps of bench/brownian/in.cost (N = 2000 requested, 96^3, one apply a step)"
  echo "# layout  thermal                 loop_s   s/step   ratio"
  for threads in 1 2; do
    base=""
    for thermal in "" "temp 1.0 seed 9"; do
      OMP_NUM_THREADS=$threads OMP_WAIT_POLICY=passive "$lmp" -in "$here/in.cost" -var thermal "$thermal" \
        -var steps "$steps" -screen none -log log.cost > /dev/null
      loop=$(awk '/^Loop time/ {print $4}' log.cost)
      [ -z "$base" ] && base=$loop
      awk -v t="$threads" -v th="${thermal:-deterministic}" -v l="$loop" -v n="$steps" -v b="$base" \
        'BEGIN { printf "1x%-6s %-22s %8.3f %8.4f %7.2f\n", t, th, l, l / n, l / b }'
    done
  done
} > "$out"
cat "$out"
