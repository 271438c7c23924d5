#!/usr/bin/python3
"""Summary of a sheared-suspension log (in.sheared_suspension): cost, solver, contacts, flips and stress.

usage: /usr/bin/python3 summary_sheared_suspension.py [log ...] [--from-strain S] [--blocks B]
       (default log: log.18Dec26.sheared_suspension.g++.1 next to this script; S: the start of the statistics
       window, default the one the log's FCM_RESULT line names; several logs are the parts of one run in
       order, each continued from a restart file of the one before: a part's rows from the next part's
       first step on are dropped, as that part ran past the restart file it was continued from; B: also
       the standard errors of the means from B consecutive blocks of the window)

Prints the seconds per step (LAMMPS's loop time over the steps), the PCG iterations and mobility applies
per step, the smallest reduced gap eps_min = min (r - 2a)/a over the run (pair fcm/lub's c_cp[3]) with the
step where it occurred, the largest overlap and regularised-pair counts (c_cp[1], c_cp[2]), the atoms at the
start and the end, the box flips, and the mean particle stress (sigma_xy, N1, N2) over the window: the total
(f_hydro[11..16]) when the log has it, and the stresslet part of eq. 78 (f_hydro[3..8])."""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
from fcm_analysis import thermo_rows  # noqa: E402  (one thermo parser for the project's scripts)


def main(argv):
    options = {"--from-strain", "--blocks"}
    args = [a for k, a in enumerate(argv) if not a.startswith("--") and (k == 0 or argv[k - 1] not in options)]
    logs = args or [os.path.join(HERE, "log.18Dec26.sheared_suspension.g++.1")]
    texts = [open(log).read() for log in logs]
    text = "\n".join(texts)
    rows = []
    for part in texts:
        later = thermo_rows(part)
        if later:
            rows = [r for r in rows if r["Step"] < later[0]["Step"]] + later
    blocks = int(argv[argv.index("--blocks") + 1]) if "--blocks" in argv else 0
    if not rows:
        raise SystemExit(f"{log}: no thermo table")
    start = None
    if "--from-strain" in argv:
        start = float(argv[argv.index("--from-strain") + 1])
    else:
        m = re.search(r"^FCM_RESULT .* statistics from strain (\S+)", text, re.M)
        start = float(m.group(1)) if m else 0.0

    loops = re.findall(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text, re.M)
    for t, procs, steps, atoms in loops:
        if int(steps) > 0:
            print(f"{steps} steps, {atoms} atoms, {procs} rank(s): {float(t):.1f} s, "
                  f"{float(t) / int(steps):.3f} s per step")
    run = rows[1:] if len(rows) > 1 else rows    # step 0 is the cold start
    its = [r["f_hydro[1]"] for r in run]
    applies = [r["f_hydro[9]"] for r in run]
    print(f"PCG iterations per step: mean {sum(its) / len(its):.2f}, min {min(its):g}, max {max(its):g} "
          f"(cold start at step {rows[0]['Step']:g}: {rows[0]['f_hydro[1]']:g}); mobility applies mean "
          f"{sum(applies) / len(applies):.2f}; lubrication pairs {rows[0]['f_hydro[10]']:g} -> "
          f"{rows[-1]['f_hydro[10]']:g}")
    worst = min(rows, key=lambda r: r["v_epsmin"])
    print(f"smallest gap eps_min = {worst['v_epsmin']:.6g} at step {worst['Step']:g} (strain "
          f"{worst['v_strain']:.4g}); overlapping pairs at most {max(r['c_cp[1]'] for r in rows):g}, "
          f"regularised pairs at most {max(r['c_cp[2]'] for r in rows):g}")
    print(f"atoms {rows[0]['Atoms']:g} -> {rows[-1]['Atoms']:g}; thermo rows {len(rows)}, steps "
          f"{rows[0]['Step']:g} to {rows[-1]['Step']:g} (strain {rows[0]['v_strain']:g} to {rows[-1]['v_strain']:g})")
    flips = [rows[i]["Step"] for i in range(1, len(rows)) if rows[i]["v_tilt"] < rows[i - 1]["v_tilt"] - 0.5]
    print(f"box flips seen between thermo rows: {len(flips)} (before steps {', '.join(f'{s:g}' for s in flips)})")
    window = [r for r in rows if r["v_strain"] >= start - 1e-12]
    if window:
        n = len(window)
        # the total particle stress f_hydro[11..16] (stresslets and contacts); a log written before fix fcm
        # had it holds the stresslet part f_hydro[3..8] alone
        parts = [(3, "stresslet part of eq. 78")]
        if all("f_hydro[11]" in r for r in window):
            parts.insert(0, (11, "total: stresslets and contact forces"))
        for first, what in parts:
            xx, yy, zz, xy = (f"f_hydro[{first + k}]" for k in range(4))
            series = {"sigma_xy": [r[xy] for r in window], "N1 = sxx - syy": [r[xx] - r[yy] for r in window],
                      "N2 = syy - szz": [r[yy] - r[zz] for r in window]}
            means = []
            for name, values in series.items():
                mean = sum(values) / n
                text_mean = f"{name} {mean:.5g}"
                if blocks > 1:    # block averages: the rows within a block are correlated, the blocks not
                    size = n // blocks
                    block_means = [sum(values[b * size:(b + 1) * size]) / size for b in range(blocks)]
                    centre = sum(block_means) / blocks
                    spread = sum((m - centre) ** 2 for m in block_means) / (blocks - 1)
                    text_mean += f" +- {(spread / blocks) ** 0.5:.2g}"
                means.append(text_mean)
            print(f"strain >= {start:g} ({n} rows{f', {blocks} blocks' if blocks > 1 else ''}): mean "
                  f"{', '.join(means)} ({what}, units mu gammadot)")
    m = re.search(r"^FCM_RESULT .*$", text, re.M)
    if m:
        print(m.group(0))


if __name__ == "__main__":
    main(sys.argv[1:])
