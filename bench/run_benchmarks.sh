#!/usr/bin/env bash
# Regenerate the benchmark reports in doc/bench/ (run from anywhere after tools/setup.sh).
#   bench/run_benchmarks.sh [apply|accuracy|scaling|threads|all]     default: all
# Timings depend on the machine and its load: compare ratios within one run, not across files.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out="$root/doc/bench"
bin="$root/build/bench"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$out"
what=${1:-all}

if [[ $what == apply || $what == all ]]; then
  # the seed's phi = 0.3 case: N = 4337, a = 0.16, L = 2 pi, 128^3; truncation 5 (default) and 4
  for t in 5 4; do
    FCM_BENCH_OUT="$out/apply_128_t$t.txt" "$bin/bench_apply" 4337 0.16 6.283185307179586 128 $t 10
    FCM_BENCH_OUT="$out/apply_128_t${t}_np2.txt" mpirun -np 2 "$bin/bench_apply" 4337 0.16 6.283185307179586 128 $t 10
  done
  # the same on a sheared grid (tilt xy = 0.3 L, a state of the section-5.3 runs between flips)
  FCM_BENCH_OUT="$out/apply_128_t5_tilt0.3.txt" "$bin/bench_apply" 4337 0.16 6.283185307179586 128 5 10 0.3
fi

if [[ $what == threads || $what == all ]]; then
  # one node's two cores as 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1 thread: one apply
  # (F, T, S -> V, Omega, E, envelope split) and the bare FFT pair, at the seed's phi = 0.3 case (128^3)
  # and at N = 20000, phi = 0.3 on 192^3 (a/dx 2.9). One rank runs without mpirun, whose default
  # binding to one core would put both threads on it. Threads wait passively and are not bound: on a
  # machine shared with other jobs a spinning or pinned thread waits for a descheduled sibling.
  report="$out/threads.txt"
  {
    echo "# layout (ranks x threads), seconds per apply by phase, the bare FFT pair (3 components), and"
    echo "# rank 0's processor seconds per apply (all its threads: on a busy machine, the work done apart"
    echo "# from the waiting)"
    echo "# load before: $(uptime)"
    printf "%-8s %-10s %8s %8s %8s %8s %8s %8s %8s %8s %8s\n" grid layout spread fwd_fft project bwd_fft \
      integrate reduce total fft_pair cpu
    for c in "4337 0.16 128 10" "20000 0.0961 192 5"; do
      read -r n a g reps <<< "$c"
      for layout in "1 1" "1 2" "2 1"; do
        read -r np nt <<< "$layout"
        launch=()
        ((np == 1)) || launch=(mpirun -np "$np")
        OMP_NUM_THREADS=$nt OMP_WAIT_POLICY=passive FCM_BENCH_OUT=/tmp/fcm_threads.txt \
          "${launch[@]}" "$bin/bench_apply" "$n" "$a" 6.283185307179586 "$g" 5 "$reps" > /dev/null
        awk -v g="$g^3" -v l="${np}x${nt}" '
          /^spread/{s=$2} /^forward_fft/{f=$2} /^project/{p=$2} /^backward_fft/{b=$2}
          /^integrate/{i=$2} /^reduce/{r=$2} /^total/{t=$2} /^bare_fft_pair/{bf=$2} /^cpu_per/{c=$2}
          END{printf "%-8s %-10s %8s %8s %8s %8s %8s %8s %8s %8s %8s\n", g, l, s, f, p, b, i, r, t, bf, c}' \
          /tmp/fcm_threads.txt
      done
    done
    echo "# load after: $(uptime)"
  } | tee "$report"
fi

if [[ $what == accuracy || $what == all ]]; then
  FCM_BENCH_OUT="$out/accuracy.tsv" "$bin/bench_accuracy" 500 0.3
  /usr/bin/python3 "$root/tools/plot_accuracy.py" "$out/accuracy.tsv" "$out/accuracy.png"
fi

if [[ $what == scaling || $what == all ]]; then
  # phi = 0.3, a/dx ~ 3.2: the box grows with N at fixed a = 0.16
  {
    echo "# N grid ranks spread forward_fft project backward_fft integrate total bare_fft (s per apply)"
    for n in 500 1000 2000 4337 8000 16000 35000; do
      l=$(/usr/bin/python3 -c "import math; print((${n}*4/3*math.pi*0.16**3/0.3)**(1/3))")
      g=$(/usr/bin/python3 -c "import math; g=round(${l}/0.16*3.26/8)*8; print(g)")
      for np in 1 2; do
        FCM_BENCH_OUT=/tmp/fcm_scaling.txt mpirun -np $np "$bin/bench_apply" $n 0.16 "$l" "$g" 5 5 > /dev/null
        awk -v n=$n -v g=$g -v np=$np '
          /^spread/{s=$2} /^forward_fft/{f=$2} /^project/{p=$2} /^backward_fft/{b=$2}
          /^integrate/{i=$2} /^total/{t=$2} /^bare_fft_pair/{bf=$2}
          END{print n, g, np, s, f, p, b, i, t, bf}' /tmp/fcm_scaling.txt
      done
    done
  } | tee "$out/scaling.txt"
  /usr/bin/python3 "$root/tools/plot_scaling.py" "$out/scaling.txt" "$out/scaling.png"
fi
