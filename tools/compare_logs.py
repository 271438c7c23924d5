#!/usr/bin/env python3
"""Compare two LAMMPS logs of the same input number by number: thermo rows and FCM_RESULT lines.

usage: compare_logs.py reference.log new.log
Prints the largest relative change |new - ref| / |ref| over the numbers above 1e-9 of the largest in their
line, and where it is; the numbers below that (a PCG residual, a velocity that is zero up to round-off)
are compared by their absolute change relative to that largest number. Lines that are not thermo rows or results (timings,
paths, versions) are skipped. Exit status 1 if the two logs have different shapes."""

import re
import sys

NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def numeric_lines(path):
    rows, in_thermo = [], False
    with open(path) as fh:
        for line in fh:
            words = line.split()
            if words[:1] == ["Step"]:
                in_thermo, header = True, words
                continue
            if in_thermo and words[:1] == ["Loop"]:
                in_thermo = False
                continue
            if in_thermo and words and all(NUMBER.fullmatch(w) for w in words):
                rows.append(("thermo " + " ".join(header), [float(w) for w in words]))
            elif line.startswith("FCM_RESULT"):
                rows.append((" ".join(NUMBER.sub("#", line).split()),
                             [float(w) for w in NUMBER.findall(line)]))
    return rows


def main(ref_path, new_path):
    ref, new = numeric_lines(ref_path), numeric_lines(new_path)
    if len(ref) != len(new) or any(a[0] != b[0] or len(a[1]) != len(b[1]) for a, b in zip(ref, new)):
        print(f"{new_path}: different shape from {ref_path} ({len(ref)} / {len(new)} numeric lines)")
        return 1
    worst, where, noise = 0.0, "", 0.0
    for n, ((key, a), (_, b)) in enumerate(zip(ref, new)):
        top = max(abs(v) for v in a) if a else 0.0
        for k, (x, y) in enumerate(zip(a, b)):
            if abs(x) > 1e-9 * top:
                d = abs(y - x) / abs(x)
                if d > worst:
                    worst, where = d, f"line {n} column {k}: {x!r} -> {y!r}"
            elif top > 0:
                noise = max(noise, abs(y - x) / top)
    print(f"{new_path}: {len(ref)} numeric lines, largest relative change {worst:.2e} {where}; "
          f"round-off-sized numbers changed by at most {noise:.1e} of their line's largest")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
