#!/usr/bin/env python3
"""Write a LAMMPS data file (atom_style sphere) of a polydisperse suspension: species of N_k spheres of
radius a_k (atom type k, in the order given) placed in a periodic cube of side L by random sequential
addition, largest first, with a smallest surface gap of gap x a_mean for every pair (a_mean = (a_i +
a_j)/2, the gap scaling of pair_style fcm/lub). Standard library only.

usage: make_polydisperse.py L out.data N1:a1 [N2:a2 ...] [--seed S] [--gap G] [--triclinic]
e.g.   make_polydisperse.py 20 bi.data 400:1.0 50:1.4 --triclinic     # size ratio 1.4, phi = 0.26

Random sequential addition jams near phi = 0.38 for equal spheres (a little higher for mixtures): denser
packings need tools/make_suspension.py's lattice or relax placements, or a compression run. The message
gives each species' volume fraction and the total."""
import argparse
import math
import random
import sys


def species(text):
    try:
        n, a = text.split(":")
        n, a = int(n), float(a)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}': give a species as COUNT:RADIUS, e.g. 400:1.0")
    if n < 0 or not a > 0 or not math.isfinite(a):
        raise argparse.ArgumentTypeError(f"'{text}': the count must be >= 0 and the radius positive")
    return n, a


def place(radii, l, gap, rng, max_tries=20000):
    """Centres for the radii (largest first), each at a surface gap >= gap a_mean from all placed ones."""
    a_max = max(radii)
    nc = max(1, int(l / (2 * a_max * (1 + 0.5 * gap))))    # a cell holds no pair closer than allowed
    cell = l / nc
    cells, xs = {}, []
    for i, a in enumerate(radii):
        for _ in range(max_tries):
            p = [rng.uniform(0, l) for _ in range(3)]
            c = [min(nc - 1, int(p[d] / cell)) for d in range(3)]
            ok = True
            for key in {((c[0] + dx) % nc, (c[1] + dy) % nc, (c[2] + dz) % nc)
                        for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)}:
                for q in cells.get(key, ()):
                    b = radii[q]
                    dmin = (a + b) * (1 + 0.5 * gap)
                    r2 = sum(((p[d] - xs[q][d] + l / 2) % l - l / 2) ** 2 for d in range(3))
                    if r2 < dmin * dmin:
                        ok = False
                        break
                if not ok:
                    break
            if ok:
                cells.setdefault(tuple(c), []).append(i)
                xs.append(p)
                break
        else:
            sys.exit(f"make_polydisperse: could not place sphere {i + 1} (radius {a}) after {max_tries} tries: "
                     f"the packing is too dense for random sequential addition")
    return xs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("l", type=float)
    ap.add_argument("out")
    ap.add_argument("species", type=species, nargs="+")
    ap.add_argument("--seed", type=int, default=2010)
    ap.add_argument("--gap", type=float, default=0.01)
    ap.add_argument("--triclinic", action="store_true")
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    typed = [(a, t + 1) for t, (n, a) in enumerate(args.species) for _ in range(n)]
    typed.sort(key=lambda s: -s[0])    # largest first: small ones fill the gaps
    xs = place([a for a, _ in typed], args.l, args.gap, rng)
    volume = args.l**3
    phis = [n * 4 / 3 * math.pi * a**3 / volume for n, a in args.species]
    with open(args.out, "w") as fh:
        fh.write(f"polydisperse spheres, L = {args.l}, phi = {sum(phis):.4f} "
                 + " ".join(f"{n}:{a}" for n, a in args.species) + "\n\n")
        fh.write(f"{len(xs)} atoms\n{len(args.species)} atom types\n")
        fh.write(f"0 {args.l} xlo xhi\n0 {args.l} ylo yhi\n0 {args.l} zlo zhi\n")
        if args.triclinic:
            fh.write("0 0 0 xy xz yz\n")
        fh.write("\nAtoms # sphere\n\n")
        for i, ((a, t), p) in enumerate(zip(typed, xs), 1):
            fh.write(f"{i} {t} {2 * a} 1.0 {p[0]:.10f} {p[1]:.10f} {p[2]:.10f}\n")
    parts = ", ".join(f"type {t + 1}: {n} of radius {a} (phi {phi:.4f})"
                      for t, ((n, a), phi) in enumerate(zip(args.species, phis)))
    print(f"wrote {args.out}: N {len(xs)} phi {sum(phis):.4f} ({parts})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
