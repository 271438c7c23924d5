"""Summarises bench/sheared/developed.sh's logs: one row per state, tolerance, preconditioner and layout."""
import glob
import os
import re
import sys


def summarise(path, skip=2):
    text = open(path).read()
    head = re.search(r"^\s*Step\s+CPU.*$", text, re.M)
    rows = []
    for line in text[head.end():].splitlines()[1:]:
        parts = line.split()
        if not parts or not re.match(r"^\d+$", parts[0]):
            break
        rows.append([float(v) for v in parts])
    warm = rows[1 + skip:]
    seconds = (warm[-1][1] - rows[skip][1]) / len(warm)
    iterations = sum(r[2] for r in warm) / len(warm)
    per_solve = re.search(r"per solve: spread ([\d.e-]+) s, forward FFT ([\d.e-]+), projection ([\d.e-]+), "
                          r"inverse FFT ([\d.e-]+), integrate ([\d.e-]+)", text)
    applies = float(re.search(r"and ([\d.]+) mobility applies per solve", text).group(1))
    spread, fwd, proj, inv, integ = (float(v) for v in per_solve.groups())
    fft_pair = (fwd + inv) / applies
    apply = (spread + fwd + proj + inv + integ) / applies
    return iterations, seconds, fft_pair, apply, min(r[5] for r in rows)


def main():
    logs = sys.argv[1]
    title = sys.argv[2] if len(sys.argv) > 2 else "steps 3-12 from bench/sheared/developed_phi*.data (strain 5)"
    print(f"# bench/sheared/developed.sh: {title}")
    print("# iterations = PCG iterations a step; s/step = CPU seconds a step; FFT pair = forward + inverse")
    print("# FFT of one apply in the same run; apply = one mobility apply; step/FFT = s/step over FFT pair")
    print(f"{'phi':>4} {'tol':>5} {'precondition':>12} {'layout':>6} {'iterations':>10} {'s/step':>8} "
          f"{'FFT pair':>9} {'apply':>8} {'step/FFT':>8} {'eps_min':>9}")
    for path in sorted(glob.glob(os.path.join(logs, "phi*.log"))):
        m = re.match(r"phi([\d.]+)_tol([\de.-]+)_(\w+)_(\dx\d)\.log", os.path.basename(path))
        phi, tol, pc, layout = m.groups()
        it, sec, fft, apply, eps = summarise(path)
        print(f"{phi:>4} {tol:>5} {pc:>12} {layout:>6} {it:10.1f} {sec:8.3f} {fft:9.4f} {apply:8.4f} "
              f"{sec / fft:8.1f} {eps:9.2e}")


if __name__ == "__main__":
    main()
