#!/usr/bin/env bash
# Numerical stability of FCM / FCM-LUB on stiff and extreme cases (doc/stability.md): writes the tables
# (*.tsv, *.txt) into doc/stability/ and, with the section "plot", the figures.
#
#   bench/stability/run_stability.sh [gaps] [phi] [ratio] [tau] [plot]      (default: all five)
#
#   gaps   two spheres and small clusters at reduced gaps 1e-1 .. 1e-8 (static solves, squeeze runs)
#   phi    random suspensions phi 0.1 .. 0.55: static and sheared PCG iterations, FCM-MD and FCM-LUB
#   ratio  size ratios 1.5 .. 4: generated tables, two-sphere squeeze against the exact resistance,
#          bidisperse suspensions
#   tau    two spheres in shear with the exponential contact (eq. 76), tau 10 .. 1000, dt 1e-4 .. 0.2,
#          Euler and AB4 (core, unbounded fluid) and a LAMMPS subset
#   plot   figures doc/stability/*.png and doc/stability/tables.md from the tables
#
# Needs build/lmp, build/tools/fcm_resistance_table, build/src/core/libfcmunbounded.a and libfcmcore.a
# (tools/setup.sh), mpicxx, Eigen and /usr/bin/python3 with numpy and matplotlib. At most FCM_STAB_JOBS (default 2)
# processes at a time; about 15 minutes of CPU on the reference machine (2-core Zen 4).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
out="$root/doc/stability"
lmp="$root/build/lmp"
jobs=${FCM_STAB_JOBS:-2}
sections=("$@")
[ ${#sections[@]} -eq 0 ] && sections=(gaps phi ratio tau plot)
mkdir -p "$out"
[ $# -eq 0 ] && rm -f "$out/failures.txt"     # a full run starts the list afresh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
sum() { python3 "$here/summarize.py" "$@"; }
lmprun() { "$lmp" -screen none "$@" < /dev/null; }      # callers add "|| true": a failed run is recorded
parallel() { xargs -P "$jobs" -I CMD bash -c CMD < "$1"; }
export here root work lmp

# the core helper (references and unbounded-fluid pair runs), compiled against the built core
eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
mpicxx -O2 -march=native -std=c++17 -DNDEBUG $(for d in geometry far_field near_field contact suspension unbounded; do echo -I"$root/src/core/$d"; done) $eigen "$here/stability_core.cpp" \
  "$root/build/src/core/libfcmunbounded.a" "$root/build/src/core/libfcmcore.a" -lfftw3_mpi -lfftw3 \
  -o "$work/stability_core"
core="$work/stability_core"
export core

fref100=$(python3 -c "import math; print(6 * math.pi / 100)")      # F_ref for tau = 100, F_ref tau = 6 pi
eq_table="$root/potentials/fcm_resistance_equal.table"

# a table with lambda = 1, LAMBDA and 1/LAMBDA (fix fcm needs the ratio each pair is seen with, a2/a1 by
# tag order, matched to 1e-9; the generator prints lambda with 6 digits, so the lambda column of the
# generated rows is rewritten at full precision, e.g. 1/3)
both_table() {
  local r
  { cat "$eq_table"
    for r in "$1" "$(python3 -c "print(repr(1 / $1))")"; do
      "$root/build/tools/fcm_resistance_table" "$r" 2>/dev/null |
        python3 -c "import sys; lam = sys.argv[1]; [print(l.split(None, 2)[0], lam, l.split(None, 2)[2], end='')
                     if l[:1] in 'XYZ' else print(l, end='') for l in sys.stdin]" "$r"
    done; } > "$2"
}

# a run that printed no RESULT line, or an ERROR, is listed in failures.txt with its command line
check() {
  if ! grep -q "^RESULT" "$1" || grep -q "^ERROR" "$1"; then
    { echo "$2"; grep -h "^ERROR" "$1" || echo "  (no RESULT line)"; } >> "$out/failures.txt"
  fi
}

gaps() {
  local eps_pos="1e-1 3e-2 1e-2 3e-3 1e-3 3e-4 1e-4 3e-5 1e-5 3e-6 1e-6"
  # 1. two spheres, one static solve per gap
  : > pair.tsv
  local first=--header
  while IFS='|' read -r name mode force pargs; do
    lmprun -in "$here/in.pair_static" -var mode "$mode" -var F "$force" -var pargs "$pargs" -log "pair_$name.log" || true
    check "pair_$name.log" "in.pair_static $name"
    sum results "pair_$name.log" variant="$name" mode="$mode" F="$force" $first >> pair.tsv
    first=""
  done <<EOF
default|force|1.0|2.8
lubgap1e-4|force|1.0|2.8 lubgap 1e-4
md|force|1.0|2.8 lubrication no
contact|force|1.0|2.8 contact exp $fref100 100
contact_F1e4|force|1e4|2.8 contact exp $fref100 100
strain|strain|1.0|2.8
strain_lubgap1e-4|strain|1.0|2.8 lubgap 1e-4
EOF
  cp pair.tsv "$out/gaps_pair.tsv"
  "$core" squeeze "$eq_table" 1 $eps_pos 3e-7 1e-7 1e-8 > "$out/gaps_reference_squeeze.txt"
  "$core" strain "$eq_table" $eps_pos > "$out/gaps_reference_strain.txt"

  # 2. clusters n^3 (simple cubic, all nearest gaps eps): squeeze towards the centre and shear
  : > cluster.tsv
  first=--header
  for n in 2 3 4; do
    for mode in force shear; do
      for tol in 1e-4 1e-6; do
        lmprun -in "$here/in.cluster" -var n $n -var mode $mode -var tol $tol -var maxiter 400 \
          -log "cluster_${n}_${mode}_$tol.log" || true
        check "cluster_${n}_${mode}_$tol.log" "in.cluster n $n mode $mode tol $tol"
        sum results "cluster_${n}_${mode}_$tol.log" mode=$mode tol=$tol $first >> cluster.tsv
        first=""
      done
    done
  done
  cp cluster.tsv "$out/gaps_cluster.tsv"

  # 3. squeeze runs: F = 1 from eps 0.1 without contact (reaches lubgap, then overlaps) and with contact
  lmprun -in "$here/in.pair_run" -var F 1.0 -var dt 0.05 -var steps 1600 -var every 10 -log run_F1.log || true
  sum thermo run_F1.log case=lub_only --header > "$out/gaps_run_F1.tsv"
  lmprun -in "$here/in.pair_run" -var F 1.0 -var dt 0.05 -var steps 400 -var every 10 \
    -var pargs "2.8 contact exp $fref100 100" -log run_F1c.log || true
  sum thermo run_F1c.log case=contact --header > "$out/gaps_run_F1_contact.tsv"
  "$core" squeeze "$eq_table" 1 $(python3 -c "print(' '.join('%.4e' % 10**(-6 + 5 * i / 200) for i in range(201)))") \
    > "$out/gaps_reference_squeeze_dense.txt"

  # 4. time step against the squeeze force: F = 100 from eps 0.1 for t = 0.3 (exact: eps 2e-4 at the end),
  #    with and without contact
  : > sqdt.tsv
  first=--header
  for pc in "none|2.8" "exp100|2.8 contact exp $fref100 100"; do
    for integ in euler ab4; do
      for dt in 0.001 0.002 0.005 0.01 0.02 0.05 0.1; do
        steps=$(python3 -c "print(round(0.3 / $dt))")
        lmprun -in "$here/in.pair_run" -var F 100 -var dt $dt -var steps $steps -var every 1 -var integ $integ \
          -var pargs "${pc#*|}" -log sqdt.log || true
        sum series sqdt.log contact="${pc%%|*}" integ=$integ dt=$dt $first >> sqdt.tsv
        first=""
      done
    done
  done
  cp sqdt.tsv "$out/gaps_squeeze_dt.tsv"

  # 5. overlapping pairs in a pure strain: eps0 = -1e-2, pulled apart (erate 1) or pushed (erate -1)
  : > ovl.tsv
  first=--header
  for pc in "none|2.8" "exp100|2.8 contact exp $fref100 100" \
    "lubgap1e-4|2.8 contact exp $fref100 100 lubgap 1e-4" "lubgap1e-3|2.8 contact exp $fref100 100 lubgap 1e-3"; do
    for erate in 1 -1; do
      lmprun -in "$here/in.pair_run" -var mode strain -var erate $erate -var eps0 -1e-2 -var dt 0.01 \
        -var steps 200 -var every 10 -var pargs "${pc#*|}" -log ovl.log || true
      sum thermo ovl.log contact="${pc%%|*}" erate=$erate $first >> ovl.tsv
      first=""
    done
  done
  cp ovl.tsv "$out/gaps_overlap_strain.tsv"
}

phi() {
  : > static.tsv; : > sheared.tsv; : > gapplace.txt
  local first=--header sfirst=--header
  for phi in 0.1 0.2 0.3 0.4 0.45 0.5 0.55; do
    read -r L grid place < <(python3 -c "import math; L = (250 * 4 * math.pi / (3 * $phi)) ** (1 / 3); \
print(L, 4 * math.ceil(3 * L / 4), 'rsa' if $phi <= 0.35 else 'relax')")
    python3 "$root/tools/make_suspension.py" 250 1.0 "$L" "s$phi.data" --triclinic --placement "$place" > /dev/null
    for lub in no yes; do
      for tm in "1e-4 100" "1e-6 400"; do
        set -- $tm
        lmprun -in "$here/in.suspension" -var data "s$phi.data" -var grid "$grid" -var lub $lub -var tol $1 \
          -var maxiter $2 -log st.log || true
        check st.log "in.suspension phi $phi lub $lub tol $1"
        sum results st.log phi=$phi L="$L" grid="$grid" lub=$lub tol=$1 maxiter=$2 $first >> static.tsv
        first=""
      done
      lmprun -in "$here/in.suspension" -var data "s$phi.data" -var grid "$grid" -var lub $lub -var mode sheared \
        -var steps 20 -log sh.log || true
      sum thermo sh.log phi=$phi lub=$lub $sfirst >> sheared.tsv
      sfirst=""
    done
  done
  # the smallest placement gap at phi = 0.5 (FCM-LUB, static, tol 1e-4): default maxiter, and 1000
  first=--header
  for gap in 1e-2 1e-3 1e-4; do
    L=$(python3 -c "import math; print((250 * 4 * math.pi / (3 * 0.5)) ** (1 / 3))")
    python3 "$root/tools/make_suspension.py" 250 1.0 "$L" "g$gap.data" --triclinic --placement relax --gap $gap > /dev/null
    for maxiter in 100 1000; do
      lmprun -in "$here/in.suspension" -var data "g$gap.data" -var grid 40 -var lub yes -var maxiter $maxiter \
        -log st.log || true
      sum results st.log placement_gap=$gap maxiter=$maxiter $first >> gapplace.txt
      first=""
    done
  done
  # phi = 0.5 sheared further: FCM-MD at smaller time steps (same strain 0.04), FCM-LUB to strain 0.12
  : > long.tsv
  first=--header
  for spec in "no 5e-4 80" "no 1e-4 400" "yes 2e-3 60"; do
    set -- $spec
    lmprun -in "$here/in.suspension" -var data s0.5.data -var grid 40 -var lub $1 -var mode sheared -var dt $2 \
      -var steps $3 -log lg.log || true
    sum thermo lg.log lub=$1 dt=$2 $first >> long.tsv
    first=""
  done
  cp long.tsv "$out/phi_sheared_long.tsv"
  cp static.tsv "$out/phi_static.tsv"; cp sheared.tsv "$out/phi_sheared.tsv"; cp gapplace.txt "$out/phi_placement_gap.txt"
  # what maxiter looks like: phi = 0.55, FCM-LUB, tol 1e-6, maxiter 100, converge warn and error
  {
    for c in warn error; do
      rc=0
      lmprun -in "$here/in.suspension" -var data s0.55.data -var grid 40 -var lub yes -var tol 1e-6 -var maxiter 100 \
        -var converge $c -log cv.log || rc=$?
      echo "converge $c: exit status $rc"
      grep -h -E "^(WARNING|ERROR|RESULT)" cv.log || true
    done
  } > "$out/phi_converge.txt"
}

ratio() {
  : > rpair.tsv; : > rerr.txt
  local first=--header eps="1e-1 1e-2 1e-3 1e-4 1e-5 1e-6"
  for lam in 1.5 2 3 4; do
    both_table $lam "t$lam.table"
    read -r L grid < <(python3 -c "import math; L = 6 * (1 + $lam); print(L, 4 * math.ceil(2.5 * L / 4))")
    "$core" squeeze "t$lam.table" $lam $eps > "ref_$lam.txt"
    sed "s/^/$lam /" "ref_$lam.txt" | grep -v "^$lam #" >> rref.txt
    for order in small_first big_first; do
      if [ $order = small_first ]; then a1=1.0; a2=$lam; else a1=$lam; a2=1.0; fi
      lmprun -in "$here/in.pair_static" -var a1 $a1 -var a2 $a2 -var L "$L" -var grid "$grid" \
        -var pargs "2.8 table $work/t$lam.table" -var eps $eps -log rp.log || true
      check rp.log "in.pair_static lambda $lam $order generated table"
      sum results rp.log lambda=$lam order=$order table=generated $first >> rpair.tsv
      first=""
    done
  done
  # the shipped tables (lambda = 1 and 2, resp. 1 and 4, only): both orders
  for lam in 2 4; do
    for order in small_first big_first; do
      if [ $order = small_first ]; then a1=1.0; a2=$lam; else a1=$lam; a2=1.0; fi
      read -r L grid < <(python3 -c "import math; L = 6 * (1 + $lam); print(L, 4 * math.ceil(2.5 * L / 4))")
      lmprun -in "$here/in.pair_static" -var a1 $a1 -var a2 $a2 -var L "$L" -var grid "$grid" \
        -var pargs "2.8 table fcm_resistance_ratio$lam.table" -var eps 1e-2 -log rp.log || true
      sum results rp.log lambda=$lam order=$order table=shipped >> rpair.tsv
      grep -h "^ERROR" rp.log | sed "s/^/shipped ratio$lam table, $order: /" >> rerr.txt || true
    done
  done
  # a ratio the table does not hold, and a ratio off by 1e-7
  for a2 in 2.5 2.0000002; do
    lmprun -in "$here/in.pair_static" -var a2 $a2 -var L 18 -var grid 48 -var pargs "2.8 table $work/t2.table" \
      -var eps 1e-2 -log rp.log || true
    grep -h "^ERROR" rp.log | sed "s/^/radii 1 and $a2, table of lambda 1, 2, 0.5: /" >> rerr.txt || true
  done
  { echo "# lambda eps exact fcm_lub_unbounded fcm_md_unbounded (approach velocity under F = 1, a1 = 1, mu = 1)"
    cat rref.txt; } > "$out/ratio_reference.txt"
  cp rpair.tsv "$out/ratio_pair.tsv"; cp rerr.txt "$out/ratio_errors.txt"

  # bidisperse suspensions at phi = 0.3 (equal volumes of each size)
  : > bsus.tsv
  first=--header
  for spec in "2 200 25 17.742267 44" "4 256 4 19.263969 48"; do
    set -- $spec
    python3 "$here/make_bidisperse.py" $2 $3 $1 $4 "b$1.data" > /dev/null
    for lub in no yes; do
      lmprun -in "$here/in.suspension" -var data "b$1.data" -var grid $5 -var lub $lub -var table "$work/t$1.table" \
        -log bs.log || true
      check bs.log "in.suspension bidisperse lambda $1 lub $lub generated table"
      sum results bs.log lambda=$1 lub=$lub table=generated $first >> bsus.tsv
      first=""
    done
    lmprun -in "$here/in.suspension" -var data "b$1.data" -var grid $5 -var lub yes \
      -var table "fcm_resistance_ratio$1.table" -log bs.log || true
    grep -h "^ERROR" bs.log | sed "s/^/bidisperse lambda $1, shipped table: /" >> "$out/ratio_errors.txt" || true
    lmprun -in "$here/in.suspension" -var data "b$1.data" -var grid $5 -var lub yes -var table "$work/t$1.table" \
      -var mode sheared -var steps 10 -log bsh.log || true
    sum thermo bsh.log lambda=$1 --header > "$out/ratio_sheared_$1.tsv"
  done
  cp bsus.tsv "$out/ratio_suspension.tsv"
}

tau() {
  # core: unbounded fluid, every combination
  : > core.cmds
  for lub in 1 0; do
    for tau in 10 30 100 300 1000; do
      for dt in 1e-4 2e-4 5e-4 1e-3 2e-3 5e-3 1e-2 2e-2 5e-2 0.1 0.2; do
        for o in 1 4; do
          echo "\"$core\" shear \"$eq_table\" $tau $dt $o $lub > \"$work/core_${lub}_${tau}_${dt}_$o.txt\"" >> core.cmds
        done
      done
    done
  done
  parallel core.cmds
  { echo -e "tau\tdt\torder\tlub\tstatus\teps_min\tdy_final\tsteps\toverlap_steps\tregularised_steps\tmax_speed\treversals"
    cat core_*.txt | tr ' ' '\t' | sort -t$'\t' -k4,4n -k1,1g -k3,3n -k2,2g; } > "$out/tau_core.tsv"

  # LAMMPS (periodic box L = 12 a, flow keyword, grid 24^3): tau 100 and 1000
  : > lmp.cmds
  for lub in yes no; do
    for tau in 100 1000; do
      for integ in ab4 euler; do
        dts="2e-3 5e-3 1e-2 2e-2 5e-2 0.1 0.2"
        [ $lub = no ] && dts="1e-3 $dts"
        for dt in $dts; do
          tag="${lub}_${tau}_${integ}_$dt"
          echo "\"$lmp\" -screen none -in \"$here/in.pair_shear\" -var tau $tau -var dt $dt -var integ $integ -var lub $lub -log \"$work/ps_$tag.log\" > /dev/null 2>&1; python3 \"$here/summarize.py\" pairshear \"$work/ps_$tag.log\" tau=$tau dt=$dt integ=$integ lub=$lub > \"$work/ps_$tag.txt\"" >> lmp.cmds
        done
      done
    done
  done
  parallel lmp.cmds
  { echo -e "tau\tdt\tinteg\tlub\tstatus\teps_min\tdy_final\ttime\tsteps\toverlap_steps\tregularised_steps\treversals\tlast_iter"
    cat ps_*.txt | sort -t$'\t' -k4,4 -k1,1g -k3,3 -k2,2g; } > "$out/tau_lammps.tsv"
}

for s in "${sections[@]}"; do
  case $s in
    gaps) gaps ;;
    phi) phi ;;
    ratio) ratio ;;
    tau) tau ;;
    plot) /usr/bin/python3 "$here/plot_stability.py" "$out" ;;
    *) echo "unknown section '$s' (gaps phi ratio tau plot)" >&2; exit 2 ;;
  esac
done
