#!/usr/bin/env bash
# The lubricated solve's memory and communication at N ~ 21,000 (and 10^5), phi = 0.4 (doc/bench/memory.md):
# peak resident memory per rank (/usr/bin/time), seconds a step (fix fcm's timing line) and bytes a step
# handed to MPI (bench/memory/mpi_bytes.c through the profiling interface: the difference between a run of
# 3 steps and one of 1 step, over 2).
#
# usage: bench/memory/run.sh out_dir [lmp ...]   (each lmp binary is run in turn, e.g. an old and a new build)
# environment: M (bcc cells per edge, N = 2 M^3; default 22: N = 21296), GRID (96), RANKS ("1 2"),
#              BYTE_RANKS (ranks whose bytes are measured as well, default "4 8", oversubscribed)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
shift
lmps=("$@")
[ ${#lmps[@]} -gt 0 ] || lmps=("$root/build/lmp")
m=${M:-22}
grid=${GRID:-96}
n=$((2 * m * m * m))
L=6.283185307179586
a=$(python3 -c "import math; print((3*0.4*$L**3/(4*math.pi*$n))**(1/3))")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpicc -O2 -shared -fPIC -o "$out/libmpi_bytes.so" "$here/mpi_bytes.c"
data=$out/suspension_$n.data
[ -f "$data" ] || python3 "$root/tools/make_suspension.py" "$n" "$a" "$L" "$data" --triclinic --seed 7 > /dev/null
cp "$here/in.memory" "$out/"
cd "$out"
echo "# N $n a $a grid $grid" | tee results.txt
echo "# build ranks steps peak_rss_MB_per_rank(max) s_per_step pairs bytes_per_step_per_rank(max)" | tee -a results.txt
for build in "${!lmps[@]}"; do
  lmp=${lmps[$build]}
  for np in ${RANKS:-1 2} ${BYTE_RANKS:-4 8}; do
    for steps in 1 3; do
      tag=b$build.np$np.s$steps
      mpirun -np "$np" -x LD_PRELOAD="$out/libmpi_bytes.so" -x MPI_BYTES_OUT="$out/$tag.bytes" \
        /usr/bin/time -f "%M" -o "$out/$tag.rss" --append \
        "$lmp" -in in.memory -var data "$data" -var a "$a" -var grid "$grid" -var steps "$steps" \
        -log "$tag.log" -screen none
    done
    python3 - "$out" "$build" "$np" <<'PY' | tee -a results.txt
import glob, re, sys
out, build, np = sys.argv[1:]
def total(path):
    return sum(float(l.split()[2]) for l in open(path))
per_rank = []
for r in range(int(np)):
    b1 = total(f"{out}/b{build}.np{np}.s1.bytes.{r}")
    b3 = total(f"{out}/b{build}.np{np}.s3.bytes.{r}")
    per_rank.append((b3 - b1) / 2)
rss = max(int(x) for x in open(f"{out}/b{build}.np{np}.s3.rss").read().split()) / 1024
log = open(f"{out}/b{build}.np{np}.s3.log").read()
per = re.search(r"([\d.eE+-]+) s\s+per solve", log)
pairs = re.findall(r"^\s+\d+\s+\S+\s+(\S+)\s+(\S+)", log, re.M)
print(f"{build} {np} 3 {rss:.0f} {per.group(1) if per else 'nan'} {pairs[-1][1] if pairs else 'nan'} {max(per_rank):.4g}")
PY
  done
done
