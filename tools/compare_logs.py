#!/usr/bin/env python3
"""Compare two LAMMPS logs of the same input number by number: thermo rows and FCM_RESULT lines.

usage: compare_logs.py reference.log new.log
Prints the largest relative change |new - ref| / max(|ref|, floor) over all numbers (floor: 1e-12 of the
largest |ref| in the same column), and where it is. Lines that are not thermo rows or results (timings,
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
    scale = {}
    for key, values in ref:
        cur = scale.setdefault((key, len(values)), [0.0] * len(values))
        for k, v in enumerate(values):
            cur[k] = max(cur[k], abs(v))
    worst, where = 0.0, ""
    for n, ((key, a), (_, b)) in enumerate(zip(ref, new)):
        for k, (x, y) in enumerate(zip(a, b)):
            floor = 1e-12 * scale[(key, len(a))][k]
            d = abs(y - x) / max(abs(x), floor) if (x or y) else 0.0
            if d > worst:
                worst, where = d, f"line {n} column {k}: {x!r} -> {y!r}"
    print(f"{new_path}: {len(ref)} numeric lines, largest relative change {worst:.2e} {where}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
