#!/usr/bin/env bash
# Dense shear to strain 5 (doc/stability.md section 5): perturbed fcc and relaxed random suspensions of 108
# spheres at phi = 0.5 and 0.55, 2500 steps each (about 7 minutes a case on one core), then the summary
# doc/stability/dense_shear.txt (summarize_dense.py). Usage: bench/stability/dense_shear.sh [LMP]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
lmp="${1:-$root/build/lmp}"
work="$(mktemp -d)"
cd "$work"
for phi in 0.5 0.55; do
  /usr/bin/python3 "$here/make_fcc.py" "$phi" "fcc$phi.data" > /dev/null
  L=$(/usr/bin/python3 -c "import math; print((108 * 4 * math.pi / (3 * $phi)) ** (1 / 3))")
  /usr/bin/python3 "$root/tools/make_suspension.py" 108 1.0 "$L" "random$phi.data" --triclinic --placement relax > /dev/null
done
logs=()
for case in fcc0.55 random0.55 fcc0.5 random0.5; do
  "$lmp" -in "$here/in.dense_shear" -var data "$case.data" -log "$case.log" -screen none
  logs+=("$case.log")
done
/usr/bin/python3 "$here/summarize_dense.py" "${logs[@]}" > "$root/doc/stability/dense_shear.txt"
echo "logs in $work; summary in doc/stability/dense_shear.txt"
