"""A perturbed fcc lattice of N = 4 n^3 spheres (a = 1) at volume fraction phi in a cubic periodic box,
each sphere displaced by a uniform random vector of at most `amp` per axis (doc/stability.md section 5).

usage: make_fcc.py PHI OUT.data [--seed S] [--amp A] [--cells n]"""

import argparse
import math
import random


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("phi", type=float)
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--amp", type=float, default=0.05)
    ap.add_argument("--cells", type=int, default=3)
    args = ap.parse_args()
    n = args.cells
    count = 4 * n**3
    box = (count * 4.0 * math.pi / 3.0 / args.phi) ** (1.0 / 3.0)
    cell = box / n
    rng = random.Random(args.seed)
    basis = [(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)]
    spheres = []
    for i in range(n):
        for j in range(n):
            for k in range(n):
                for b in basis:
                    spheres.append([(m + bm + 0.25) * cell + rng.uniform(-args.amp, args.amp)
                                    for m, bm in zip((i, j, k), b)])
    gap = min(math.sqrt(sum((d - box * round(d / box)) ** 2 for d in (p[0] - q[0], p[1] - q[1], p[2] - q[2])))
              for s, p in enumerate(spheres) for q in spheres[:s]) - 2.0
    with open(args.out, "w") as f:
        f.write(f"perturbed fcc phi {args.phi} N {count} amp {args.amp} seed {args.seed}, smallest gap {gap:.4f}\n\n")
        f.write(f"{count} atoms\n1 atom types\n\n0 {box!r} xlo xhi\n0 {box!r} ylo yhi\n0 {box!r} zlo zhi\n")
        f.write("0 0 0 xy xz yz\n\nAtoms # sphere\n\n")
        for t, x in enumerate(spheres):
            f.write(f"{t + 1} 1 2.0 1.0 {x[0] % box!r} {x[1] % box!r} {x[2] % box!r}\n")
    print(f"wrote {args.out}: N {count} phi {args.phi} L {box:.6f} smallest gap {gap:.4f}")


if __name__ == "__main__":
    main()
